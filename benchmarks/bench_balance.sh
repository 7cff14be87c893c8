#!/usr/bin/env bash
# The paper's Table 3 layout on the 12-operation valve (5 stations, CT limit 250 s).
# Writes benchmarks/results/balance_valve.json and .txt. Usage: benchmarks/bench_balance.sh [extra options]
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p benchmarks/results
assemplanner bench balance --json "$@" > benchmarks/results/balance_valve.json
COLUMNS=120 assemplanner bench balance "$@" > benchmarks/results/balance_valve.txt
cat benchmarks/results/balance_valve.txt
