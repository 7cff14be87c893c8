#!/usr/bin/env bash
# SALBP benchmark sets from ../shared/datasets/salbp (Scholl 1993; Otto et al. 2013).
# One set at a time, never two benchmark processes at once (the machine is shared).
#   benchmarks/bench_salbp.sh SET [TIME_LIMIT] [EVERY]
#   SET: scholl1 | scholl2 | otto20 | otto50 | otto100
# Writes benchmarks/results/salbp_<SET>_t<TIME>_e<EVERY>.json (updated after each instance) and .txt.
set -euo pipefail
cd "$(dirname "$0")/.."
DATA="${SALBP_DATA:-../shared/datasets/salbp}"
SET="${1:?set: scholl1|scholl2|otto20|otto50|otto100}"
T="${2:-10}"
EVERY="${3:-1}"
case "$SET" in
  scholl1) ARGS=("$DATA/scholl/instances" --optima "$DATA/scholl/salbp1_optima.csv") ;;
  scholl2) ARGS=("$DATA/scholl/instances" --optima "$DATA/scholl/salbp2_optima.csv") ;;
  otto20)  ARGS=("$DATA/otto2013/small_n20" --optima "$DATA/otto2013/salbp1_optima.csv") ;;
  otto50)  ARGS=("$DATA/otto2013/medium_n50" --optima "$DATA/otto2013/salbp1_optima.csv") ;;
  otto100) ARGS=("$DATA/otto2013/large_n100_subset50" --optima "$DATA/otto2013/salbp1_optima.csv") ;;
  *) echo "unknown set $SET" >&2; exit 2 ;;
esac
mkdir -p benchmarks/results
OUT="benchmarks/results/salbp_${SET}_t${T}_e${EVERY}"
COLUMNS=120 assemplanner bench salbp "${ARGS[@]}" --time-limit "$T" --every "$EVERY" --out "$OUT.json" > "$OUT.txt"
tail -3 "$OUT.txt"
