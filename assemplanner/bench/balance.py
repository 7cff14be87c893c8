"""The harness behind `assemplanner bench balance`: the paper's Table 3 on the valve case.

Columns as in the paper (§4.3, Table 3): NITC, NWU, CT, TCT, LBR. Our rows come from
`assemplanner.balance.solvers.solve` on the 12-operation valve with 5 stations and a 250 s
cycle-time limit, once with the precedence of the paper's Table 2 and once with the
precedence stated in the paper's released LineBalancing dataset (they differ). The paper's
rows are quoted, not recomputed; only the figures the paper states are filled in.
"""

from __future__ import annotations

import time as _time
from pathlib import Path
from typing import Any, Optional


VARIANTS = {
    "table2": ("valve_table2.json", "precedence of the paper's Table 2"),
    "dataset": ("valve_dataset_json.json", "precedence of the paper's line_balance_dataset.json"),
}

# Quoted from the paper (Table 3 and §4.3) as restated in issue 4; None = not stated there.
PAPER_ROWS = [
    {"method": "LineBalanceAgent (paper)", "NITC": 8, "NWU": 5, "CT": 247, "TCT": None, "LBR": 0.919},
    {"method": "DQN (paper)", "NITC": None, "NWU": 5, "CT": 243, "TCT": None, "LBR": 0.934},
]


def run(solvers: tuple[str, ...] = ("exact", "heuristic"), stations: int = 5, cycle_time: float = 250,
        time_limit: float = 10.0, data_dir: Optional[Path] = None, **options: Any) -> dict[str, Any]:
    from assemplanner.balance.formats import read_problem
    from assemplanner.balance.solvers import solve

    try:  # keep the one-off import of OR-Tools out of the measured solve time
        import ortools.sat.python.cp_model  # noqa: F401
    except ImportError:
        pass
    from assemplanner.bench.data import data_dir as bench_data

    base = Path(data_dir) if data_dir else bench_data() / "valve"
    rows = []
    for key, (fname, desc) in VARIANTS.items():
        problem = read_problem(base / fname).copy_with(stations=stations, cycle_time=cycle_time)
        for solver in solvers:
            start = _time.monotonic()
            sol = solve(problem, objective="salbp2", solver=solver, time_limit=time_limit, **options)
            elapsed = _time.monotonic() - start
            m = sol.metrics
            rows.append({
                "variant": key, "precedence": desc, "method": solver, "status": sol.status,
                "NITC": m["NITC"], "NWU": m["NWU"], "CT": m["CT"], "TCT": m["TCT"], "LBR": m["LBR"],
                "lower_bound": sol.lower_bound, "smoothness_index": m["smoothness_index"],
                "time_seconds": round(elapsed, 4),
                "stations": [s.tasks for s in sol.stations],
            })
    return {"stations": stations, "cycle_time_limit": cycle_time, "time_limit": time_limit, "rows": rows, "paper": PAPER_ROWS}
