"""The compiled search core against the pure-Python fallback on the same decision checks.

For a sample of Scholl SALBP-1 instances on the larger graphs, each engine answers "do m
stations suffice at cycle time c?" at the known optimum m (feasible) and at m - 1
(infeasible, a proof), in the same order (lazy depth-first, forwards). Reports per check the
time of each engine and the ratio (checks both decide, with the compiled core above 1 ms:
below that the call overhead is what is measured), then the median ratio.
Usage: python benchmarks/bench_engines.py [SALBP_DIR] [TIME_LIMIT]   (writes
benchmarks/results/engines.json)
"""

from __future__ import annotations

import csv
import json
import statistics
import sys
import time
from pathlib import Path

from assemplanner.balance import search
from assemplanner.balance.formats import read_problem
from assemplanner.balance.graph import Instance

ROOT = Path(__file__).resolve().parent
DATA = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT.parents[1] / "shared" / "datasets" / "salbp"
LIMIT = float(sys.argv[2]) if len(sys.argv) > 2 else 30.0
GRAPHS = ("TONGE70", "WEE-MAG", "ARC83", "LUTZ2", "MUKHERJE", "ARC111", "BARTHOL2", "SCHOLL")


def timed(inst: Instance, c: int, m: int, engine: str) -> tuple[str, float]:
    start = time.perf_counter()
    status, _ = search.feasible(inst, c, m, LIMIT, engine=engine, strategy="lazy")
    return status, time.perf_counter() - start


def main() -> None:
    if search.ENGINE != "compiled":
        sys.exit("the compiled core is not installed: nothing to compare")
    with open(DATA / "scholl" / "salbp1_optima.csv", newline="") as fh:
        rows = [r for r in csv.DictReader(fh) if r["instance"] in GRAPHS and r["optimal_stations"]]
    checks = []
    for r in rows[::4]:
        inst = Instance.from_problem(read_problem(DATA / "scholl" / "instances" / f"{r['instance']}.IN2"))
        c, m = int(r["cycle_time"]), int(r["optimal_stations"])
        for mm in (m, m - 1):
            fast, tf = timed(inst, c, mm, "compiled")
            slow, ts = timed(inst, c, mm, "python")
            row = {"instance": r["instance"], "c": c, "m": mm, "compiled": fast, "python": slow,
                   "compiled_s": round(tf, 5), "python_s": round(ts, 5),
                   "ratio": round(ts / tf, 1) if fast == slow != "unknown" and tf > 1e-3 else None}
            checks.append(row)
            print(f"{r['instance']:10} c={c:<5} m={mm:<3} compiled {fast:10} {tf:8.4f}s  python {slow:10} {ts:8.4f}s"
                  + (f"  x{row['ratio']}" if row["ratio"] else ""), flush=True)
    ratios = [x["ratio"] for x in checks if x["ratio"]]
    summary = {"checks": len(checks), "both_decided": len(ratios), "median_ratio": statistics.median(ratios) if ratios else None,
               "python_undecided": sum(x["python"] == "unknown" for x in checks),
               "compiled_undecided": sum(x["compiled"] == "unknown" for x in checks), "time_limit": LIMIT}
    print(json.dumps(summary))
    (ROOT / "results").mkdir(exist_ok=True)
    (ROOT / "results" / "engines.json").write_text(json.dumps({"summary": summary, "checks": checks}, indent=1) + "\n")


if __name__ == "__main__":
    main()
