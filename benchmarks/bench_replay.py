"""Replay benchmark: the prv1 plan in pybullet, headless, as a user runs it (issue 11's 60 s target).

Plans "assemble one valve" once, maps it once with `skills map`, then replays the plan (mapped
through the skills library), the program and the plan by the direct reading, RUNS times each,
each in its own process through the console script (so the wall time includes start-up, the
cell build and the skills mapping). Reports per input the median wall time, the simulated time
and the real-time factor (simulated / wall, from the report), and one run with `--frames`.

Usage: .venv/bin/python benchmarks/bench_replay.py [RUNS]   (default 3)
Writes benchmarks/results/replay.json.
"""

from __future__ import annotations

import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
EXE = shutil.which("assemplanner", path=os.path.dirname(sys.executable)) or "assemplanner"


def run(*args: str, env: dict) -> tuple[float, subprocess.CompletedProcess]:
    t0 = time.perf_counter()
    res = subprocess.run([EXE, *args], capture_output=True, text=True, env=env)
    return time.perf_counter() - t0, res


def main() -> int:
    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    home = Path(tempfile.mkdtemp(prefix="bench-replay-"))
    env = dict(os.environ, ASSEMPLANNER_HOME=str(home), COLUMNS="120")
    _, res = run("plan", "assemble one valve", "--json", env=env)
    if res.returncode:
        sys.stderr.write(res.stderr)
        return 1
    plan = home / "plan.json"
    plan.write_text(res.stdout)
    program = home / "program.json"
    _, res = run("skills", "map", str(plan), "-o", str(program), env=env)
    if res.returncode:
        sys.stderr.write(res.stderr)
        return 1
    cases = {"plan (skills mapping)": [str(plan)], "program (skills map -o)": [str(program)],
             "plan (direct reading)": [str(plan), "--mapping", "direct"]}
    results = {}
    for name, args in cases.items():
        walls, reports = [], []
        for _ in range(runs):
            wall, res = run("replay", *args, "--json", env=env)
            if res.returncode not in (0, 1):
                sys.stderr.write(res.stderr)
                return 1
            walls.append(wall)
            reports.append(json.loads(res.stdout))
        r = reports[-1]
        sim = r["sim_time"]
        results[name] = {
            "passed": all(x["passed"] for x in reports),
            "instructions": r["counts"]["instructions"], "carrier_moves": r["counts"]["carrier_moves"],
            "wall_s_median": round(statistics.median(walls), 2), "wall_s_max": round(max(walls), 2),
            "replay_s_median": round(statistics.median(x["wall_time"] for x in reports), 2),
            "sim_s": sim, "real_time_factor": round(sim / statistics.median(walls), 1),
            "real_time_factor_replay_only": round(statistics.median(x["real_time_factor"] for x in reports), 1),
        }
    frames = home / "frames"
    wall, res = run("replay", str(plan), "--frames", str(frames), "--json", env=env)
    results["plan with --frames"] = {"wall_s": round(wall, 2), "frames": len(list(frames.glob("*.png")))}
    out = {"benchmark": "replay prv1", "runs": runs, "cpus": os.cpu_count(), "results": results,
           "note": "wall = the whole command (start-up, cell build, mapping, replay); replay = the report's wall_time"}
    (ROOT / "benchmarks" / "results").mkdir(parents=True, exist_ok=True)
    (ROOT / "benchmarks" / "results" / "replay.json").write_text(json.dumps(out, indent=2) + "\n")
    print(json.dumps(out, indent=2))
    shutil.rmtree(home, ignore_errors=True)
    return 0 if all(v.get("passed", True) for v in results.values()) else 1


if __name__ == "__main__":
    raise SystemExit(main())
