"""What a solve call is asked to do: objective, station count, cycle-time limit, proven bounds.

`prepare` normalises the request every solver shares, and rejects an infeasible request
with the bound that proves it ("cycle time 140 s is below the longest task, 147 s";
"5 stations need at least 227 s").
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

from assemplanner.balance import bounds
from assemplanner.balance.graph import Instance
from assemplanner.balance.problem import Problem
from assemplanner.errors import CheckFailed, InputError

OBJECTIVES = ("salbp1", "salbp2")


@dataclass
class Spec:
    problem: Problem  # normalised (salbp1: a station count is a maximum)
    objective: str
    inst: Instance
    c: Optional[int]  # scaled cycle-time limit
    m: Optional[int]  # salbp2: number of stations; salbp1: maximum, or None
    fixed: bool  # salbp2 with a fixed station count (no station may stay empty)
    lb: int  # scaled: stations (salbp1) or cycle time (salbp2)
    lb_reason: str

    def seconds(self, v: int) -> float:
        return v / self.inst.scale


def infer_objective(problem: Problem, objective: Optional[str]) -> str:
    if objective is not None:
        obj = objective.lower().replace("-", "").replace("_", "")
        if obj not in OBJECTIVES:
            raise InputError(f"unknown objective {objective!r} (expected salbp1 or salbp2)", "--objective")
        return obj
    if problem.stations is not None:
        return "salbp2"
    if problem.cycle_time is not None:
        return "salbp1"
    if problem.max_stations is not None:
        return "salbp2"
    raise InputError("say what to optimise: give a cycle-time limit (SALBP-1, fewest stations) "
                     "or a number of stations (SALBP-2, shortest cycle time)", "--cycle-time/--stations")


def _s(v: float) -> str:
    return f"{v:g} s"


def prepare(problem: Problem, objective: Optional[str]) -> Spec:
    problem.validate()
    obj = infer_objective(problem, objective)
    if obj == "salbp1" and problem.stations is not None:
        cap = problem.stations if problem.max_stations is None else min(problem.stations, problem.max_stations)
        problem = problem.copy_with(stations=None, max_stations=cap)
    inst = Instance.from_problem(problem)
    scale = inst.scale
    c = int(round(problem.cycle_time * scale)) if problem.cycle_time is not None else None
    longest = max(range(problem.n), key=lambda i: inst.times[i])
    if c is not None and c < inst.tmax:
        raise CheckFailed(
            f"cycle time {_s(problem.cycle_time)} is below the longest task, "
            f"{_s(inst.tmax / scale)} (task {problem.tasks[longest].id})",
            "--cycle-time",
        )
    if obj == "salbp1":
        if c is None:
            raise InputError("SALBP-1 needs a cycle-time limit", "--cycle-time")
        m = problem.max_stations
        b = bounds.stations_lb(inst, c)
        if m is not None and b.value > m:
            raise CheckFailed(
                f"with cycle time {_s(c / scale)} the line needs at least {b.value} stations ({b.reason}), "
                f"more than the {m} allowed",
                "--stations",
            )
        return Spec(problem, obj, inst, c, m, False, b.value, b.reason)
    m = problem.stations if problem.stations is not None else problem.max_stations
    if m is None:
        raise InputError("SALBP-2 needs a number of stations", "--stations")
    fixed = problem.stations is not None
    if fixed and m > problem.n:
        raise InputError(f"{m} stations cannot all be used by {problem.n} tasks", "--stations")
    b = bounds.cycle_lb(inst, m, upper=c)
    if c is not None and b.value > c:
        raise CheckFailed(
            f"{m} stations need at least {_s(b.value / scale)} ({b.reason}), "
            f"above the cycle-time limit {_s(c / scale)}",
            "--cycle-time",
        )
    return Spec(problem, obj, inst, c, m, fixed, b.value, b.reason)
