"""The solver registry behind `--solver`, and the one path every solver's answer takes.

A solver is a callable ``solve(problem, objective, time_limit, **options) -> Solution``
where `objective` is "salbp1" or "salbp2" (already resolved). Entries are either callables
or "module:function" strings resolved on first use, so heavy or optional solvers (CP-SAT,
the LLM reflexion loop) cost nothing until asked for.

`solve()` resolves the objective, calls the solver, and passes the plan through the checker
(`assemplanner.balance.checker.verify`) and the metrics module before returning it; no
solver output reaches the user unchecked. Solvers build their Solution with
`make_solution`, which computes loads, tools and metrics in one place.
"""

from __future__ import annotations

import importlib
import time as _time
from typing import Any, Callable, Optional, Sequence, Union

from assemplanner.balance import checker, metrics
from assemplanner.balance.problem import Problem
from assemplanner.balance.solution import Solution, Station
from assemplanner.errors import InputError

SolverFn = Callable[..., Solution]

SOLVERS: dict[str, Union[SolverFn, str]] = {
    "exact": "assemplanner.balance.exact:solve",
    "heuristic": "assemplanner.balance.heuristic_solver:solve",
    "reflexion": "assemplanner.balance.reflexion:solve",
}


def register(name: str, fn: Union[SolverFn, str]) -> None:
    SOLVERS[name] = fn


def get_solver(name: str) -> SolverFn:
    entry = SOLVERS.get(name)
    if entry is None:
        raise InputError(f"unknown solver {name!r} (expected one of {', '.join(SOLVERS)})", "--solver")
    if isinstance(entry, str):
        module, _, attr = entry.partition(":")
        try:
            mod = importlib.import_module(module)
        except ModuleNotFoundError as exc:
            if exc.name == module:
                raise InputError(f"solver {name!r} is not installed ({module} is missing)", "--solver") from None
            raise
        entry = getattr(mod, attr)
        SOLVERS[name] = entry
    return entry


def solve(problem: Problem, objective: Optional[str] = None, solver: str = "exact", time_limit: float = 10.0, **options: Any) -> Solution:
    """Solve, check and measure. Raises InputError / CheckFailed (infeasible, invalid plan)."""
    from assemplanner.balance.spec import infer_objective

    obj = infer_objective(problem, objective)
    fn = get_solver(solver)
    start = _time.monotonic()
    sol = fn(problem, objective=obj, time_limit=time_limit, **options)
    if not sol.time_seconds:
        sol.time_seconds = _time.monotonic() - start
    check_problem = _normalised(problem, obj)
    if sol.stations:
        checker.verify(check_problem, sol, who=solver)
        sol.metrics = metrics.for_solution(check_problem, sol)
    return sol


def _normalised(problem: Problem, objective: str) -> Problem:
    if objective == "salbp1" and problem.stations is not None:
        cap = problem.stations if problem.max_stations is None else min(problem.stations, problem.max_stations)
        return problem.copy_with(stations=None, max_stations=cap)
    return problem


def make_solution(
    problem: Problem,
    objective: str,
    solver: str,
    stations: Sequence[Sequence[str]],
    status: str = "feasible",
    lower_bound: Optional[float] = None,
    lower_bound_reason: str = "",
    iterations: int = 1,
    time_seconds: float = 0.0,
    message: str = "",
    tie_break: str = "",
) -> Solution:
    """A Solution from station task lists (task IDs in execution order); loads, tools, metrics filled in."""
    times = {t.id: t.time for t in problem.tasks}
    tools = {t.id: t.tools for t in problem.tasks}
    out = []
    for k, st in enumerate(stations, start=1):
        st = [str(t) for t in st]
        out.append(Station(
            index=k,
            tasks=st,
            load=sum(times.get(t, 0.0) for t in st),
            tools=metrics.station_tool_order([tools.get(t, ()) for t in st]),
        ))
    ct = max((s.load for s in out), default=None)
    sol = Solution(
        status=status,
        objective=objective,
        solver=solver,
        stations=out,
        cycle_time=ct,
        cycle_time_limit=problem.cycle_time,
        lower_bound=lower_bound,
        lower_bound_reason=lower_bound_reason,
        iterations=iterations,
        time_seconds=time_seconds,
        message=message,
        tie_break=tie_break,
    )
    if out:
        sol.metrics = metrics.compute([s.tasks for s in out], times, tools, iterations)
    return sol
