#!/usr/bin/env bash
# The held-out QA sets (benchmarks/data/qa-heldout/{dev,blind,blind2,blind3,dev2}: documents in layouts the paper
# never uses and questions in a process engineer's own words), embedded engine, no model.
# Scored by the rules in assemplanner/bench/qa.py (HELDOUT_RULES). Writes
# benchmarks/results/qa-heldout.json (one `bench qa --set` result per set) and qa-heldout.txt.
set -euo pipefail
cd "$(dirname "$0")/.."
EXE="${ASSEMPLANNER:-$(command -v assemplanner)}"
mkdir -p benchmarks/results
SETS=(--set benchmarks/data/qa-heldout/dev --set benchmarks/data/qa-heldout/blind --set benchmarks/data/qa-heldout/blind2 --set benchmarks/data/qa-heldout/blind3 --set benchmarks/data/qa-heldout/dev2)
"$EXE" bench qa "${SETS[@]}" --json > benchmarks/results/qa-heldout.json
"$EXE" bench qa "${SETS[@]}" --failures 20 > benchmarks/results/qa-heldout.txt
cat benchmarks/results/qa-heldout.txt
