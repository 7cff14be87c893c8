#!/usr/bin/env bash
# The paper's Table 1 (KnowledgeAgent QA) on its 559 connector questions, embedded engine, no model.
# Scored by the structured gold rules (benchmarks/data/assemplanner-paper/gold/README.md).
# Writes benchmarks/results/qa.json (the `bench qa --json` result plus the wall time of the whole
# command, start-up included) and benchmarks/results/qa.txt (the table as printed).
set -euo pipefail
cd "$(dirname "$0")/.."
EXE="${ASSEMPLANNER:-$(command -v assemplanner)}"
mkdir -p benchmarks/results
start=$(date +%s.%N)
"$EXE" bench qa --json > benchmarks/results/qa.raw.json
end=$(date +%s.%N)
"$EXE" bench qa > benchmarks/results/qa.txt
PY="$(dirname "$EXE")/python"
[ -x "$PY" ] || PY=python3
"$PY" - "$start" "$end" <<'PY'
import json, platform, sys
start, end = map(float, sys.argv[1:3])
data = json.load(open("benchmarks/results/qa.raw.json"))
data["wall_s_including_startup"] = round(end - start, 3)
data["python"] = platform.python_version()
json.dump(data, open("benchmarks/results/qa.json", "w"), indent=2)
lat = data["latency_ms"]
print(f"PTWA {data['PTWA']:.3f}  SHA {data['SHA']:.3f}  MHA {data['MHA']:.3f}  "
      f"median {lat['median']:.2f} ms  whole run {data['wall_s_including_startup']:.2f} s")
PY
rm -f benchmarks/results/qa.raw.json
cat benchmarks/results/qa.txt
