"""`--solver heuristic`: priority rules plus local search (see assemplanner.balance.heuristic).

No optimality proof beyond the bounds: the status is "optimal" only when the plan meets the
lower bound of `assemplanner.balance.bounds`, else "feasible".
"""

from __future__ import annotations

import time as _time
from typing import Any, Optional

from assemplanner.balance import heuristic as H
from assemplanner.balance.problem import Problem
from assemplanner.balance.solution import Solution
from assemplanner.balance.spec import Spec, prepare
from assemplanner.errors import CheckFailed


def unit_plan(spec: Spec, ctx: H.Context, budget: float, hard_deadline: Optional[float] = None) -> Optional[H.Plan]:
    """The heuristic's best plan of units, or None when it finds none."""
    if spec.objective == "salbp1":
        return H.salbp1(ctx, spec.c, spec.m, budget, lower=spec.lb, hard_deadline=hard_deadline)
    plan = H.salbp2(ctx, spec.m, spec.lb, spec.c, budget, lower=spec.lb, hard_deadline=hard_deadline)
    if plan is not None and spec.c is not None and max(H.loads_of_units(ctx, plan)) > spec.c:
        return None  # above the cycle-time limit
    return plan


def pad(plan: H.Plan, spec: Spec) -> H.Plan:
    if spec.objective == "salbp2":
        plan = [list(s) for s in plan]
        plan += [[] for _ in range(spec.m - len(plan))]
    return plan


def value_of(plan: H.Plan, spec: Spec, ctx: H.Context) -> int:
    if spec.objective == "salbp1":
        return sum(1 for s in plan if s)
    return max(H.loads_of_units(ctx, plan))


def solve(problem: Problem, objective: str, time_limit: float = 10.0, tie_break: bool = True,
          budget: Optional[float] = None, **_: Any) -> Solution:
    from assemplanner.balance.solvers import make_solution

    start = _time.monotonic()
    spec = prepare(problem, objective)
    ctx = H.Context.build(spec.problem)
    budget = min(time_limit, 1.0) if budget is None else budget
    plan = unit_plan(spec, ctx, budget * 0.7)
    if plan is None:
        raise CheckFailed("the heuristic found no plan that meets the constraints (the exact solver may: try --solver exact)")
    plan = pad(plan, spec)
    if spec.fixed and any(not s for s in plan):
        plan = _fill_empty(ctx, plan)
    val = value_of(plan, spec, ctx)
    tb = ""
    if tie_break:
        cap = val if spec.objective == "salbp2" else spec.c
        plan = H.improve_ties(ctx, plan, cap, start + budget)
        tb = "feasible"
    tasks = H.finish(ctx, plan)
    status = "optimal" if val <= spec.lb else "feasible"
    lb = spec.lb if spec.objective == "salbp1" else spec.seconds(spec.lb)
    ids = ctx.ids
    return make_solution(
        spec.problem, spec.objective, "heuristic", [[ids[i] for i in st] for st in tasks], status=status,
        lower_bound=lb, lower_bound_reason=spec.lb_reason, time_seconds=_time.monotonic() - start, tie_break=tb,
    )


def _fill_empty(ctx: H.Context, plan: H.Plan) -> H.Plan:
    """Split stations so that none of a fixed number stays empty (loads only fall).

    A station's units are kept in topological order, so cutting it in two keeps precedence.
    A cut that would put a tool on more stations than it has copies is not taken: the
    heaviest station is cut nearest its middle among the cuts the tool copies allow.
    """
    m = len(plan)
    plan = [list(s) for s in plan if s]
    topo = {x: p for p, x in enumerate(ctx.units.inst.topo)}
    t = ctx.units.inst.times
    tools = ctx.units.tools
    copies = ctx.side.copies

    def stations_with(tool: str) -> int:
        return sum(1 for st in plan if any(tool in tools[u] for u in st))

    def allowed(head: list[int], tail: list[int]) -> bool:
        both = set().union(*(tools[u] for u in head)) & set().union(*(tools[u] for u in tail))
        return all(stations_with(tool) < copies[tool] for tool in both if tool in copies)

    while len(plan) < m:
        best = None
        for k in sorted((k for k in range(len(plan)) if len(plan[k]) > 1), key=lambda k: -sum(t[i] for i in plan[k])):
            st = sorted(plan[k], key=topo.__getitem__)
            total = sum(t[i] for i in st)
            acc, cuts = 0, []
            for j in range(len(st) - 1):
                acc += t[st[j]]
                cuts.append((abs(2 * acc - total), j + 1))
            for _gap, cut in sorted(cuts):
                if allowed(st[:cut], st[cut:]):
                    best = (k, st, cut)
                    break
            if best is not None:
                break
        if best is None:
            raise CheckFailed(f"the tasks cannot fill all {m} stations (tasks that must share a station, or tools "
                              "with few copies, leave too few groups)")
        k, st, cut = best
        plan[k:k + 1] = [st[:cut], st[cut:]]
    return plan
