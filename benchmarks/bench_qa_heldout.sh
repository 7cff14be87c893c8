#!/usr/bin/env bash
# The held-out QA sets (benchmarks/data/qa-heldout/: documents in layouts the paper never uses and questions in a
# process engineer's own words), embedded engine, no model: every set under benchmarks/data/qa-heldout/. Each was
# written blind and measured once before anyone who changed the engine read it; those first runs are kept in
# benchmarks/results/qa-heldout-*-first*.json and summarised in qa-heldout-first-runs.json (docs/qa.md).
# Scored by the rules in assemplanner/bench/qa.py (HELDOUT_RULES). Writes
# benchmarks/results/qa-heldout.json (one `bench qa --set` result per set) and qa-heldout.txt.
set -euo pipefail
cd "$(dirname "$0")/.."
EXE="${ASSEMPLANNER:-$(command -v assemplanner)}"
mkdir -p benchmarks/results
SETS=()
for dir in $(ls -d benchmarks/data/qa-heldout/*/ | sort -V); do SETS+=(--set "${dir%/}"); done
"$EXE" bench qa "${SETS[@]}" --json > benchmarks/results/qa-heldout.json
"$EXE" bench qa "${SETS[@]}" --failures 20 > benchmarks/results/qa-heldout.txt
cat benchmarks/results/qa-heldout.txt
