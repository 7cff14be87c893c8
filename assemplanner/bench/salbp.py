"""The SALBP benchmark harness behind `assemplanner bench salbp DIR`.

Instances: Scholl (1993) `.IN2` graphs with the cycle times (SALBP-1) or station counts
(SALBP-2) listed in the data set's tables, and Otto, Otto & Scholl (2013) `.alb` files
(SALBP-1, cycle time in the file). The optimum tables are read for two purposes only: an
`.IN2` graph needs the table's c or m to become an instance, and the known optimum (or the
open [LB, UB] range) is compared with what the solver returned. The solver never sees the
optimum or the bounds of the table.
"""

from __future__ import annotations

import csv
import statistics
import time as _time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any, Callable, Optional

from assemplanner.errors import InputError


@dataclass
class Case:
    instance: str  # file stem
    path: Path
    objective: str  # salbp1 | salbp2
    cycle_time: Optional[int] = None
    stations: Optional[int] = None
    known: Optional[int] = None  # the table's optimum, when proven
    known_lb: Optional[int] = None
    known_ub: Optional[int] = None

    @property
    def label(self) -> str:
        if self.objective == "salbp2":
            return f"{self.instance} m={self.stations}"
        if self.path.suffix.lower() == ".in2":
            return f"{self.instance} c={self.cycle_time}"
        return self.instance


@dataclass
class Result:
    instance: str
    label: str
    objective: str
    parameter: int  # c (salbp1) or m (salbp2)
    status: str
    value: Optional[float]
    lower_bound: Optional[float]
    known: Optional[int]
    known_range: Optional[list[int]]
    matched: Optional[bool]  # value equals the known optimum (None when the table has none)
    wrong: bool  # claimed optimal but contradicts the table
    time_seconds: float
    error: str = ""

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def _int(v: str) -> Optional[int]:
    v = (v or "").strip()
    return int(float(v)) if v else None


def load_cases(folder: Path, optima: Optional[Path], objective: Optional[str]) -> list[Case]:
    folder = Path(folder)
    if not folder.is_dir():
        raise InputError(f"not a folder: {folder}", "DIR")
    files = sorted([p for p in folder.iterdir() if p.suffix.lower() in (".in2", ".alb")], key=_natural)
    if not files:
        raise InputError(f"no .IN2 or .alb files in {folder}", "DIR")
    kind = files[0].suffix.lower()
    if optima is None:
        optima = _default_optima(folder, kind, objective)
    table: list[dict[str, str]] = []
    if optima is not None:
        if not Path(optima).is_file():
            raise InputError(f"no such optima table: {optima}", "--optima")
        with open(optima, newline="", encoding="utf-8") as fh:
            table = list(csv.DictReader(fh))
        _check_columns(Path(optima), table, kind)
    by_stem = {p.stem.lower(): p for p in files}
    cases: list[Case] = []
    if kind == ".in2":
        if not table:
            raise InputError("an .IN2 graph needs a table of cycle times or station counts (give --optima CSV)", "--optima")
        cols = set(table[0])
        obj = "salbp2" if "optimal_cycle_time" in cols else "salbp1"
        if objective and objective != obj:
            raise InputError(f"the table {optima} is a {obj.upper()} table", "--objective")
        for row in table:
            p = by_stem.get(row["instance"].lower())
            if p is None:
                continue
            if obj == "salbp1":
                cases.append(Case(p.stem, p, obj, cycle_time=_int(row["cycle_time"]), known=_int(row["optimal_stations"]),
                                  known_lb=_int(row.get("lower_bound", "")), known_ub=_int(row.get("upper_bound", ""))))
            else:
                cases.append(Case(p.stem, p, obj, stations=_int(row["stations"]), known=_int(row["optimal_cycle_time"]),
                                  known_lb=_int(row.get("lower_bound", "")), known_ub=_int(row.get("upper_bound", ""))))
        return cases
    known = {row["instance"].lower(): row for row in table}
    for p in files:
        row = known.get(p.stem.lower())
        case = Case(p.stem, p, "salbp1")
        if row:
            case.known = _int(row.get("optimal_stations", ""))
            case.known_lb = _int(row.get("lower_bound", ""))
            case.known_ub = _int(row.get("upper_bound", ""))
        cases.append(case)
    return cases


def _check_columns(path: Path, table: list[dict[str, str]], kind: str) -> None:
    """One clear error for a table the harness cannot read (wrong file, wrong delimiter)."""
    cols = set(table[0]) if table else set()
    if kind == ".in2":
        need = [("instance", "cycle_time", "optimal_stations"), ("instance", "stations", "optimal_cycle_time")]
    else:
        need = [("instance",)]
    if not any(set(n) <= cols for n in need):
        wanted = " or ".join(", ".join(n) for n in need)
        raise InputError(f"{path}:1: the optima table needs the columns {wanted}", "--optima")


def _natural(p: Path) -> tuple:
    import re

    return tuple(int(x) if x.isdigit() else x for x in re.split(r"(\d+)", p.name.lower()))


def _default_optima(folder: Path, kind: str, objective: Optional[str]) -> Optional[Path]:
    names = ["salbp2_optima.csv"] if objective == "salbp2" else ["salbp1_optima.csv"]
    for base in (folder, folder.parent):
        for name in names:
            if (base / name).is_file():
                return base / name
    return None


def run_case(case: Case, time_limit: float, solver: str = "exact", **options: Any) -> Result:
    from assemplanner.balance.formats import read_problem
    from assemplanner.balance.solvers import solve
    from assemplanner.errors import AssemPlannerError

    start = _time.monotonic()
    param = case.cycle_time if case.objective == "salbp1" else case.stations
    known_range = [case.known_lb, case.known_ub] if case.known is None and case.known_lb is not None else None
    try:
        problem = read_problem(case.path)
        if case.objective == "salbp1":
            if case.cycle_time is not None:
                problem = problem.copy_with(cycle_time=case.cycle_time)
            param = int(problem.cycle_time)
        else:
            problem = problem.copy_with(stations=case.stations, cycle_time=None)
        sol = solve(problem, objective=case.objective, solver=solver, time_limit=time_limit, tie_break=False, **options)
        value = sol.value
        status = sol.status
        lb = sol.lower_bound
        err = ""
    except AssemPlannerError as exc:
        value, status, lb, err = None, "error", None, str(exc)
    elapsed = _time.monotonic() - start
    matched = None
    wrong = False
    if case.known is not None and value is not None:
        matched = value == case.known
        wrong = status == "optimal" and not matched
    if value is not None and status == "optimal" and known_range:
        wrong = not (known_range[0] <= value <= known_range[1])
    if lb is not None and case.known is not None and lb > case.known:
        wrong = True  # a lower bound above the known optimum would be a wrong proof
    return Result(case.instance, case.label, case.objective, param, status, value, lb, case.known, known_range,
                  matched, wrong, round(elapsed, 4), err)


def summarise(results: list[Result], time_limit: float) -> dict[str, Any]:
    from assemplanner.balance import search, tabu

    times = [r.time_seconds for r in results]
    with_known = [r for r in results if r.known is not None]
    return {
        "instances": len(results),
        "time_limit": time_limit,
        "optimal": sum(r.status == "optimal" for r in results),
        "feasible_only": sum(r.status == "feasible" for r in results),
        "errors": sum(r.status == "error" for r in results),
        "with_known_optimum": len(with_known),
        "matched_known_optimum": sum(bool(r.matched) for r in with_known),
        "optimal_on_known": sum(r.status == "optimal" for r in with_known),
        "wrong_optimal": sum(r.wrong for r in results),
        "time_median": round(statistics.median(times), 4) if times else None,
        "time_mean": round(statistics.fmean(times), 4) if times else None,
        "time_max": round(max(times), 4) if times else None,
        "solved_within_1s": sum(r.status == "optimal" and r.time_seconds <= 1 for r in results),
        "time_quartiles": [round(q, 4) for q in statistics.quantiles(times, n=4)] if len(times) > 1 else None,
        # compiled cores or the pure-Python fallbacks (both are built, or neither, at install)
        "search_engine": search.ENGINE if search.ENGINE == tabu.ENGINE else f"search {search.ENGINE}, tabu {tabu.ENGINE}",
    }


def run(cases: list[Case], time_limit: float, progress: Optional[Callable[[Result], None]] = None, **options: Any) -> tuple[list[Result], dict[str, Any]]:
    results = []
    for case in cases:
        r = run_case(case, time_limit, **options)
        results.append(r)
        if progress is not None:
            progress(r)
    return results, summarise(results, time_limit)
