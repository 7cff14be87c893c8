#!/usr/bin/env bash
# Ingest speed and memory: the paper's two documents (fresh and unchanged), a generated document of
# about a million triples end to end with its peak resident memory, and pyoxigraph's own Store.extend
# of the same quads in the same run, reported as a ratio. Each measurement runs in a fresh process.
# TRIPLES=N (default 1000000), R=runs of the paper documents (3), BIG_R=runs of the large ones (1).
# Writes benchmarks/results/ingest.json.
set -euo pipefail
cd "$(dirname "$0")/.."
EXE="${ASSEMPLANNER:-$(command -v assemplanner)}"
PY="$(dirname "$EXE")/python"
[ -x "$PY" ] || PY=python3
exec "$PY" benchmarks/bench_ingest.py --triples "${TRIPLES:-1000000}" --runs "${R:-3}" --big-runs "${BIG_R:-1}"
