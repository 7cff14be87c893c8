"""The tabu search on the tight SALBP-2 plans it was built for, compiled core and Python.

For Scholl SALBP-2 rows whose known optimum c* is hard to reach by the complete search
(MUKHERJE at its bound, plus rows of other graphs), the start is the first plan the lazy
forward search finds at c* + 2, c* + 3, ...; each engine then looks for a plan at c* with
several seeds (the search is randomised). Reports per row and engine how many seeds found
one and the median time of those that did, and, for the rows both engines solved, the ratio
of the medians.
Usage: python benchmarks/bench_tabu.py [SALBP_DIR] [TIME_LIMIT] [SEEDS]   (writes
benchmarks/results/tabu.json)
"""

from __future__ import annotations

import csv
import json
import statistics
import sys
import time
from pathlib import Path

from assemplanner.balance import search, tabu
from assemplanner.balance.formats import read_problem
from assemplanner.balance.graph import Instance

ROOT = Path(__file__).resolve().parent
DATA = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT.parents[1] / "shared" / "datasets" / "salbp"
LIMIT = float(sys.argv[2]) if len(sys.argv) > 2 else 10.0
SEEDS = int(sys.argv[3]) if len(sys.argv) > 3 else 5
ROWS = [("MUKHERJE", m) for m in (16, 18, 20, 23, 24, 25)] + [("ARC83", 8), ("ARC111", 11), ("SCHOLL", 46),
                                                              ("BARTHOL2", 30), ("WEE-MAG", 20)]


def main() -> None:
    if tabu.ENGINE != "compiled":
        sys.exit("the compiled tabu core is not installed: nothing to compare")
    with open(DATA / "scholl" / "salbp2_optima.csv", newline="") as fh:
        table = {(r["instance"], int(r["stations"])): r for r in csv.DictReader(fh)}
    out = []
    for graph, m in ROWS:
        row = table.get((graph, m))
        if row is None or not row.get("optimal_cycle_time"):
            continue
        inst = Instance.from_problem(read_problem(DATA / "scholl" / "instances" / f"{graph}.IN2"))
        c = int(row["optimal_cycle_time"])
        start = None
        for above in range(2, 200):
            status, start = search.feasible(inst, c + above, m, 2.0, strategy="lazy")
            if status == "feasible":
                break
        if start is None:
            continue
        start_c = max(sum(inst.times[i] for i in st) for st in start)
        rec = {"instance": graph, "m": m, "optimum": c, "start": start_c}
        for engine in ("compiled", "python"):
            found = []
            for seed in range(SEEDS):
                t = time.perf_counter()
                plan = tabu.search(inst, c, m, start, LIMIT, seed=seed, engine=engine)
                if plan is not None:
                    found.append(time.perf_counter() - t)
            rec[engine] = {"found": len(found), "median_s": round(statistics.median(found), 4) if found else None}
        a, b = rec["compiled"]["median_s"], rec["python"]["median_s"]
        rec["ratio"] = round(b / a, 1) if a and b and a > 1e-3 else None
        out.append(rec)
        print(f"{graph:9} m={m:<3} c*={c:<6} start {start_c:<6} compiled {rec['compiled']['found']}/{SEEDS} "
              f"{a if a is not None else '-':>8}s  python {rec['python']['found']}/{SEEDS} {b if b is not None else '-':>8}s"
              + (f"  x{rec['ratio']}" if rec["ratio"] else ""), flush=True)
    ratios = [r["ratio"] for r in out if r["ratio"]]
    summary = {"rows": len(out), "seeds": SEEDS, "time_limit": LIMIT,
               "compiled_found": sum(r["compiled"]["found"] for r in out),
               "python_found": sum(r["python"]["found"] for r in out),
               "median_ratio": statistics.median(ratios) if ratios else None}
    print(json.dumps(summary))
    (ROOT / "results").mkdir(exist_ok=True)
    (ROOT / "results" / "tabu.json").write_text(json.dumps({"summary": summary, "rows": out}, indent=1) + "\n")


if __name__ == "__main__":
    main()
