#!/usr/bin/env bash
# The held-out QA sets (benchmarks/data/qa-heldout/: documents in layouts the paper never uses and questions in a
# process engineer's own words), embedded engine, no model. dev..blind4 were each fixed after their first run;
# blind5..blind8 were written blind and never tuned on, except one general change (qa/partinfo.py, see README).
# Scored by the rules in assemplanner/bench/qa.py (HELDOUT_RULES). Writes
# benchmarks/results/qa-heldout.json (one `bench qa --set` result per set) and qa-heldout.txt.
set -euo pipefail
cd "$(dirname "$0")/.."
EXE="${ASSEMPLANNER:-$(command -v assemplanner)}"
mkdir -p benchmarks/results
SETS=()
for name in dev blind blind2 blind3 dev2 blind4 blind5 blind6 blind7 blind8; do SETS+=(--set "benchmarks/data/qa-heldout/$name"); done
"$EXE" bench qa "${SETS[@]}" --json > benchmarks/results/qa-heldout.json
"$EXE" bench qa "${SETS[@]}" --failures 20 > benchmarks/results/qa-heldout.txt
cat benchmarks/results/qa-heldout.txt
