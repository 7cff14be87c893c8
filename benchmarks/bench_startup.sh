#!/usr/bin/env bash
# Cold start of the CLI: `assemplanner --help` (and `kb --help`) against `python -c pass`.
# Medians over N runs; writes benchmarks/results/startup.json. Target: under 0.3 s.
set -euo pipefail
cd "$(dirname "$0")/.."
N="${N:-21}"
EXE="${ASSEMPLANNER:-$(command -v assemplanner)}"
PY="$(dirname "$EXE")/python"
[ -x "$PY" ] || PY=python3
mkdir -p benchmarks/results
"$PY" - "$EXE" "$N" <<'PY'
import json, statistics, subprocess, sys, time, platform
exe, n = sys.argv[1], int(sys.argv[2])
def median(cmd):
    times = []
    for _ in range(n):
        t = time.perf_counter()
        subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
        times.append(time.perf_counter() - t)
    return statistics.median(times)
base = median([sys.executable, "-c", "pass"])
rows = {"python -c pass": base}
for args in (["--help"], ["kb", "--help"], ["balance", "--help"], ["qa", "--help"]):
    try:
        rows["assemplanner " + " ".join(args)] = median([exe, *args])
    except subprocess.CalledProcessError:
        pass
result = {"runs": n, "python": platform.python_version(), "median_s": rows,
          "ratio_to_python": {k: round(v / base, 1) for k, v in rows.items()}}
print(f"{'command':32} {'median':>9} {'x python':>9}")
for k, v in rows.items():
    print(f"{k:32} {v*1000:7.1f}ms {v/base:8.1f}x")
json.dump(result, open("benchmarks/results/startup.json", "w"), indent=2)
PY
