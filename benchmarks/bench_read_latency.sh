#!/usr/bin/env bash
# Read latency during and after a large ingest, and after a writer killed before its flush.
# TRIPLES=N (default 1000000). Writes benchmarks/results/read_latency.json.
set -euo pipefail
cd "$(dirname "$0")/.."
EXE="${ASSEMPLANNER:-$(command -v assemplanner)}"
PY="$(dirname "$EXE")/python"
[ -x "$PY" ] || PY=python3
exec "$PY" benchmarks/bench_read_latency.py --triples "${TRIPLES:-1000000}"
