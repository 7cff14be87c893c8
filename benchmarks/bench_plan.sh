#!/usr/bin/env bash
# SchedAgent: the paper's Tables 4 and 5 scored by `assemplanner check` (`bench plan`), and the
# time of the main command, `plan "assemble one valve"`, from a fresh home (the default KB is
# built on first use) and warm, as medians of 5 runs and as ratios to `assemplanner --help`.
# Writes benchmarks/results/plan.json, plan.txt and plan_startup.json.
set -euo pipefail
cd "$(dirname "$0")/.."
EXE="${ASSEMPLANNER:-$(command -v assemplanner)}"
PY="$(dirname "$EXE")/python"
[ -x "$PY" ] || PY=python3
export LITELLM_LOCAL_MODEL_COST_MAP=True
mkdir -p benchmarks/results
"$EXE" bench plan --json > benchmarks/results/plan.json
COLUMNS=200 "$EXE" bench plan > benchmarks/results/plan.txt 2>/dev/null
"$PY" - "$EXE" <<'PY'
import json, os, statistics, subprocess, sys, tempfile, time
exe = sys.argv[1]
def timed(args, env):
    t = time.perf_counter()
    subprocess.run([exe, *args], env=env, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t
env = dict(os.environ)
help_s, fresh_s, warm_s = [], [], []
for _ in range(5):
    help_s.append(timed(["--help"], env))
    home = tempfile.mkdtemp()
    fresh_s.append(timed(["plan", "assemble one valve", "--json"], {**env, "ASSEMPLANNER_HOME": home}))
    warm_s.append(timed(["plan", "assemble one valve", "--json"], {**env, "ASSEMPLANNER_HOME": home}))
m = {k: statistics.median(v) for k, v in (("help", help_s), ("fresh", fresh_s), ("warm", warm_s))}
out = {"help_s": round(m["help"], 3), "plan_fresh_home_s": round(m["fresh"], 3), "plan_warm_s": round(m["warm"], 3),
       "fresh_over_help": round(m["fresh"] / m["help"], 1), "warm_over_help": round(m["warm"] / m["help"], 1),
       "runs": 5, "note": "medians; shared 2-core machine"}
json.dump(out, open("benchmarks/results/plan_startup.json", "w"), indent=2)
print(json.dumps(out))
PY
cat benchmarks/results/plan.txt
