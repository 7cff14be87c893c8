"""Does `assemplanner balance --time-limit` hold for the whole command? (issue 14, item 3)

    python benchmarks/bench_time_limit.py [--salbp DIR] [--out FILE]

Runs the installed console script (beside this Python) on the issue's reproductions and
measures each process's wall time from outside: a random 1000-task line (times 1-100, each
task 0-2 predecessors among the 50 before it, random.seed(7)) at cycle time 101 with limits
0.3, 1 and 5 s; the 12-task valve on 11 stations with and without the tie-breakers; and a
34-station Scholl SALBP-2 row (BARTHOL2, from the shared SALBP data when present) with and
without them. A run keeps its limit when its wall time is at most the limit plus
max(10 %, 0.5 s). Writes benchmarks/results/time_limit.json.

With --scholl-all it instead runs `balance FILE --stations m --time-limit 10` on every Scholl
SALBP-2 row with a known optimum (the issue's second reproduction) and counts the rows that
use the whole limit, those proven optimal, and the time the tie-breakers took. Writes
benchmarks/results/time_limit_scholl2.json.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
EXE = Path(sys.executable).with_name("assemplanner")


def random_line(path: Path) -> Path:
    random.seed(7)
    n = 1000
    tasks = [{"id": str(i + 1), "time": random.randint(1, 100)} for i in range(n)]
    prec = []
    for j in range(n):
        k = random.randint(0, 2)
        cands = list(range(max(0, j - 50), j))
        for i in random.sample(cands, min(k, len(cands))):
            prec.append([str(i + 1), str(j + 1)])
    path.write_text(json.dumps({"name": "random1000", "tasks": tasks, "precedence": prec}), encoding="utf-8")
    return path


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    shared = Path(os.environ.get("ASSEMPLANNER_SHARED", REPO.parent / "shared"))
    ap.add_argument("--salbp", type=Path, default=shared / "datasets" / "salbp")
    ap.add_argument("--out", type=Path, default=None)
    ap.add_argument("--scholl-all", action="store_true", help="every Scholl SALBP-2 row with a known optimum")
    ap.add_argument("--limit", type=float, default=10.0, help="--time-limit for --scholl-all (s)")
    args = ap.parse_args()
    work = Path(tempfile.mkdtemp())
    if args.scholl_all:
        return scholl_all(args.salbp, args.limit, args.out or HERE / "results" / "time_limit_scholl2.json", work)
    args.out = args.out or HERE / "results" / "time_limit.json"
    line = random_line(work / "random1000.json")
    valve = REPO / "benchmarks" / "data" / "valve" / "valve_table2.json"
    cases = [(f"random 1000 tasks, c = 101, limit {t:g} s", [str(line), "--cycle-time", "101", "--time-limit", str(t)], t)
             for t in (0.3, 1.0, 5.0)]
    cases += [("valve, 11 stations", [str(valve), "--stations", "11"], 10.0),
              ("valve, 11 stations, --no-tie-break", [str(valve), "--stations", "11", "--no-tie-break"], 10.0)]
    barthol2 = args.salbp / "scholl" / "instances" / "BARTHOL2.IN2"
    if barthol2.is_file():
        cases += [("BARTHOL2, 34 stations", [str(barthol2), "--stations", "34", "--time-limit", "10"], 10.0),
                  ("BARTHOL2, 34 stations, --no-tie-break",
                   [str(barthol2), "--stations", "34", "--time-limit", "10", "--no-tie-break"], 10.0)]
    else:
        print(f"(no shared SALBP data at {args.salbp}: the Scholl row is left out)")
    env = dict(os.environ, ASSEMPLANNER_HOME=str(work / "home"))
    rows = []
    for label, argv, limit in cases:
        start = time.monotonic()
        r = subprocess.run([str(EXE), "balance", *argv, "--json"], capture_output=True, text=True, env=env)
        wall = time.monotonic() - start
        data = json.loads(r.stdout) if r.returncode == 0 else {}
        ok = wall <= limit + max(0.1 * limit, 0.5)
        rows.append({"case": label, "limit_s": limit, "wall_s": round(wall, 3), "kept": ok, "exit": r.returncode,
                     "status": data.get("status"), "value": data.get("cycle_time") if "--stations" in argv else
                     len(data.get("stations", [])), "solve_s": data.get("time_seconds"),
                     "tie_break": data.get("tie_break"), "tie_break_s": data.get("tie_break_seconds")})
        print(f"{label:42} limit {limit:5.1f} s  wall {wall:6.2f} s  {'kept' if ok else 'OVER'}  "
              f"{data.get('status', r.stderr.strip()[:60])}, tie-break {data.get('tie_break', '-')} "
              f"({data.get('tie_break_seconds', '-')} s)", flush=True)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps({"rows": rows}, indent=2) + "\n", encoding="utf-8")
    return 0 if all(r["kept"] for r in rows) else 1


def scholl_all(salbp: Path, limit: float, out: Path, work: Path) -> int:
    import statistics

    from assemplanner.bench.salbp import load_cases

    folder = salbp / "scholl" / "instances"
    cases = [c for c in load_cases(folder, salbp / "scholl" / "salbp2_optima.csv", "salbp2") if c.known is not None]
    env = dict(os.environ, ASSEMPLANNER_HOME=str(work / "home"))
    rows = []
    for n, case in enumerate(cases, 1):
        start = time.monotonic()
        r = subprocess.run([str(EXE), "balance", str(case.path), "--stations", str(case.stations),
                            "--time-limit", f"{limit:g}", "--json"], capture_output=True, text=True, env=env)
        wall = time.monotonic() - start
        data = json.loads(r.stdout) if r.returncode == 0 else {}
        rows.append({"case": case.label, "known": case.known, "wall_s": round(wall, 3), "exit": r.returncode,
                     "status": data.get("status"), "value": data.get("cycle_time"),
                     "matched": data.get("cycle_time") == case.known, "solve_s": data.get("time_seconds"),
                     "tie_break": data.get("tie_break"), "tie_break_s": data.get("tie_break_seconds"),
                     "full_limit": wall >= 0.95 * limit,
                     "kept": wall <= limit + max(0.1 * limit, 0.5)})
        print(f"[{n}/{len(cases)}] {case.label:22} wall {wall:6.2f} s  {data.get('status', r.stderr.strip()[:60])} "
              f"{data.get('cycle_time')} (known {case.known})", flush=True)
    optimal = [r for r in rows if r["status"] == "optimal"]
    summary = {"rows": len(rows), "limit_s": limit, "full_limit": sum(r["full_limit"] for r in rows),
               "full_limit_while_optimal": sum(r["full_limit"] for r in optimal), "optimal": len(optimal),
               "matched": sum(r["matched"] for r in rows), "over_limit": sum(not r["kept"] for r in rows),
               "median_wall_s": round(statistics.median(r["wall_s"] for r in rows), 3),
               "median_wall_optimal_s": round(statistics.median(r["wall_s"] for r in optimal), 3) if optimal else None,
               "load_average": list(os.getloadavg())}
    print(json.dumps(summary))
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"summary": summary, "rows": rows}, indent=2) + "\n", encoding="utf-8")
    return 0 if summary["over_limit"] == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
