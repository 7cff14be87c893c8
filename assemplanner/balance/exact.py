"""`--solver exact`: OR-Tools CP-SAT with bounds, station windows, warm start and symmetry breaking.

Method (after Scholl & Klein 1997, SALOME, and Scholl & Becker 2006, §3-4):
1. Lower bound from `assemplanner.balance.bounds` (bin-packing LB1-LB3, precedence path bound;
   for SALBP-2 the pigeonhole bound and the smallest c whose SALBP-1 bound fits m).
2. Upper bound from the priority-rule heuristic (`assemplanner.balance.heuristic`); when it
   meets the lower bound the plan is optimal without calling CP-SAT.
3. Otherwise a sequence of CP-SAT *feasibility* models, one per candidate value: SALBP-1
   tries m = LB, LB+1, ... (the first feasible m is optimal); SALBP-2 tests c = LB, then
   bisects between LB and the incumbent (each feasible answer lowers the incumbent to its
   real cycle time). Each model only has x[i,k] for k in the window [E_i, L_i] computed for
   that (c, m), so most assignments never exist; the heuristic plan is the hint; identical
   tasks (same time, tools and direct neighbours) are ordered to break symmetry; each
   station's load is at least total - (m - 1) c.
4. Tie-breakers on the optimal (c, m): fewest tool-station pairs (each distinct tool at a
   station is loaded at least once, so this is the TCT lower bound that the per-station
   sequencer then meets where precedence allows), then the smallest sum of squared loads
   (the most even loads; for a fixed total it also minimises the smoothness index).
Status "optimal" means CP-SAT proved every smaller value infeasible (or the bound was met);
"feasible" means a plan within the time limit and the best bound proven so far.
"""

from __future__ import annotations

import time as _time
from dataclasses import dataclass
from typing import Any, Callable, Optional

from assemplanner.balance import bounds
from assemplanner.balance import heuristic as H
from assemplanner.balance.graph import Instance
from assemplanner.balance.problem import Problem
from assemplanner.balance.solution import Progress, Solution
from assemplanner.balance.spec import Spec, prepare
from assemplanner.errors import CheckFailed

FEASIBLE, INFEASIBLE, UNKNOWN = "feasible", "infeasible", "unknown"
SPECULATIVE_SHARE = 0.5  # of the time left, for a SALBP-2 check below incumbent - 1
# The tie-breakers' own budget (seconds), taken out of the time limit: they polish a plan
# whose objective value is already fixed, so a proof of it must not wait on them.
TIE_BREAK_TIME = 1.0


class Aborted(Exception):
    """A model build was cancelled (the check it was for has been decided, or time is up)."""


_cp_import: dict[str, Any] = {}


def cp_model_ready(deadline: Optional[float] = None, start: bool = True) -> bool:
    """Import OR-Tools' CP-SAT in a background thread (once per process; `start=False`: only
    if it is under way already) and wait for it until `deadline` (None: do not wait). The
    import takes 0.5-1.5 s cold (it pulls in pandas), more than a short time limit has; a
    check or tie-break that cannot wait for it goes without."""
    import sys
    import threading

    th = _cp_import.get("thread")
    if th is None:
        if "ortools.sat.python.cp_model" in sys.modules:
            return True  # imported by someone else, and so complete
        if not start:
            return False

        def load() -> None:
            try:
                from ortools.sat.python import cp_model  # noqa: F401
            except BaseException:  # re-raised by the import in Model, in the caller's thread
                pass

        th = _cp_import["thread"] = threading.Thread(target=load, name="import-cp-sat", daemon=True)
        th.start()
    if deadline is not None:
        th.join(max(0.0, deadline - _time.monotonic()))
    return not th.is_alive()


def finish_reserve(n: int) -> float:
    """Seconds kept back from the search for what follows it: sequencing each station, the
    checker and the metrics (about 0.1 ms a task on this machine, measured on 1000 tasks)."""
    return 0.02 + 2e-4 * n


@dataclass
class Check:
    status: str
    plan: Optional[list[list[int]]] = None  # stations of tasks (0-based indices), unordered


def _symmetric_pairs(ctx: H.Context) -> list[tuple[int, int]]:
    inst, side = ctx.inst, ctx.side
    in_group = {i for g in side.share_groups for i in g}
    groups: dict[tuple, list[int]] = {}
    for i in range(inst.n):
        if i in in_group or side.conflicts[i]:
            continue
        key = (inst.times[i], tuple(inst.preds[i]), tuple(inst.succs[i]), side.tools[i])
        groups.setdefault(key, []).append(i)
    return [(g[k], g[k + 1]) for g in groups.values() for k in range(len(g) - 1)]


class Model:
    """One CP-SAT model of 'tasks on m stations, every load <= c' with all side constraints."""

    def __init__(self, ctx: H.Context, c: int, m: int, nonempty: bool, tie_tools: bool = False,
                 abort: Optional[Any] = None):
        """`abort()` is asked while the model is built (in Python, seconds on a 1000-task line):
        when it says True the build stops with `Aborted`, so no check outlives its time."""
        from ortools.sat.python import cp_model

        def poll(k: int) -> None:
            if abort is not None and k % 32 == 0 and abort():
                raise Aborted

        self.cp_model = cp_model
        self.solver = None
        self.stopped = False
        self.ctx, self.c, self.m = ctx, c, m
        inst, side = ctx.inst, ctx.side
        n = inst.n
        self.model = model = cp_model.CpModel()
        self.trivially_infeasible = inst.total > m * c or inst.tmax > c
        if self.trivially_infeasible:
            return
        w = bounds.windows(inst, c, m)
        dom: list[list[int]] = []
        for i in range(n):
            lo, hi = max(1, w.earliest[i]), min(m, w.latest[i])
            ks = [k for k in range(lo, hi + 1)
                  if not (side.tools[i] and k in side.station_tools and not side.tools[i] <= side.station_tools[k])]
            if not ks:
                self.trivially_infeasible = True
                return
            dom.append(ks)
        self.dom = dom
        self.x = x = {}
        for i in range(n):
            poll(i)
            for k in dom[i]:
                x[i, k] = model.NewBoolVar(f"x{i}_{k}")
        self.s = s = []
        for i in range(n):
            poll(i)
            model.AddExactlyOne(x[i, k] for k in dom[i])
            v = model.NewIntVar(dom[i][0], dom[i][-1], f"s{i}")
            model.Add(v == sum(k * x[i, k] for k in dom[i]))
            s.append(v)
        for j in range(n):
            for i in inst.preds[j]:
                model.Add(s[i] <= s[j])
        by_station: dict[int, list[int]] = {k: [] for k in range(1, m + 1)}
        for (i, k) in x:
            by_station[k].append(i)
        self.loads = []
        floor = max(0, inst.total - (m - 1) * c)
        for k in range(1, m + 1):
            poll(k)
            expr = sum(inst.times[i] * x[i, k] for i in by_station[k])
            load = model.NewIntVar(floor, c, f"load{k}")
            model.Add(load == expr)
            self.loads.append(load)
            if nonempty:
                model.AddBoolOr([x[i, k] for i in by_station[k]] or [model.NewConstant(0)])
        for a, b in _symmetric_pairs(ctx):
            model.Add(s[a] <= s[b])
        for g in side.share_groups:
            for t in g[1:]:
                model.Add(s[g[0]] == s[t])
        seen_conf = set()
        for i in range(n):
            for j in side.conflicts[i]:
                if (j, i) in seen_conf:
                    continue
                seen_conf.add((i, j))
                for k in set(dom[i]) & set(dom[j]):
                    model.AddBoolOr([x[i, k].Not(), x[j, k].Not()])
        need_y = bool(side.copies or side.max_tools is not None or tie_tools)
        self.y = {}
        if need_y:
            tools = sorted(set().union(*side.tools)) if side.tools else []
            for t_no, tool in enumerate(tools):
                poll(t_no)
                users = [i for i in range(n) if tool in side.tools[i]]
                for k in range(1, m + 1):
                    here = [i for i in users if (i, k) in x]
                    if not here:
                        continue
                    yv = model.NewBoolVar(f"y{k}_{tool}")
                    for i in here:
                        model.AddImplication(x[i, k], yv)
                    model.AddBoolOr([x[i, k] for i in here] + [yv.Not()])  # y only when used
                    self.y[k, tool] = yv
            for tool, copies in side.copies.items():
                model.Add(sum(v for (k, t), v in self.y.items() if t == tool) <= copies)
            if side.max_tools is not None:
                for k in range(1, m + 1):
                    model.Add(sum(v for (kk, t), v in self.y.items() if kk == k) <= side.max_tools)

    def hint(self, plan: Optional[list[list[int]]]) -> None:
        if not plan or self.trivially_infeasible:
            return
        where = {i: k + 1 for k, st in enumerate(plan) for i in st}
        if any((i, where.get(i)) not in self.x for i in range(self.ctx.inst.n)):
            return
        for (i, k), v in self.x.items():
            self.model.AddHint(v, 1 if where[i] == k else 0)

    def run(self, time_limit: float, workers: int) -> tuple[str, Any]:
        if self.trivially_infeasible:
            return INFEASIBLE, None
        solver = self.solver = self.cp_model.CpSolver()
        if self.stopped:
            return UNKNOWN, None
        solver.parameters.max_time_in_seconds = max(0.01, time_limit)
        solver.parameters.num_workers = workers
        st = solver.Solve(self.model)
        if st == self.cp_model.OPTIMAL or st == self.cp_model.FEASIBLE:
            return (FEASIBLE if st == self.cp_model.FEASIBLE or not self.model.HasObjective() else "optimal"), solver
        if st == self.cp_model.INFEASIBLE:
            return INFEASIBLE, solver
        if st == self.cp_model.MODEL_INVALID:  # a bug in this module, never the user's input
            raise RuntimeError(f"CP-SAT rejected the model: {self.model.Validate()}")
        return UNKNOWN, solver

    def stop(self) -> None:
        self.stopped = True
        if self.solver is not None:
            self.solver.StopSearch()

    def plan_from(self, solver) -> list[list[int]]:
        plan: list[list[int]] = [[] for _ in range(self.m)]
        for (i, k), v in self.x.items():
            if solver.BooleanValue(v):
                plan[k - 1].append(i)
        return plan


def feasible(ctx: H.Context, c: int, m: int, nonempty: bool, time_limit: float, workers: int,
             hint: Optional[list[list[int]]] = None, portfolio: bool = True,
             rotation: Optional[Rotation] = None) -> Check:
    """Is there a plan on m stations with loads <= c? For pure SALBP the station-oriented
    search races CP-SAT (`_portfolio`); with side constraints CP-SAT decides alone."""
    if ctx.side.trivial and portfolio:
        return _portfolio(ctx, c, m, nonempty, time_limit, hint, rotation)
    deadline = _time.monotonic() + time_limit
    if not cp_model_ready(deadline):
        return Check(UNKNOWN)
    try:
        model = Model(ctx, c, m, nonempty, abort=lambda: _time.monotonic() > deadline)
    except Aborted:
        return Check(UNKNOWN)
    model.hint(hint)
    status, solver = model.run(deadline - _time.monotonic(), workers)
    if status in (FEASIBLE, "optimal"):
        return Check(FEASIBLE, model.plan_from(solver))
    return Check(status)


def _portfolio(ctx: H.Context, c: int, m: int, nonempty: bool, time_limit: float,
               hint: Optional[list[list[int]]], rotation: Optional[Rotation] = None) -> Check:
    """CP-SAT (one worker, in a thread: it releases the GIL) races the station-oriented search
    (this thread); the first decisive answer stops the other. The thread also builds the
    model (half a second on a 300-task line), so the search starts at once. Here CP-SAT's
    part is proofs (on every fourth row of the Scholl SALBP-2 set it decided 45 checks, all
    infeasible; the searches found every plan), and a hint slows those: ARC83 m = 11 at
    c = 7083 takes 2 s without one and 1 to 9 s with a plan at 7084..7090 as the hint. So
    `hint` goes to the tabu search only. Nor does the model require every station to be used
    (14 s instead of 2 s there): a plan with empty stations is split to fill them, as the
    search's are."""
    import threading

    from assemplanner.balance import search

    deadline = _time.monotonic() + time_limit
    result: dict[str, Any] = {}
    done = bytearray(1)  # set when CP-SAT has answered: the search then stops
    lock = threading.Lock()
    cancelled = False

    def cp() -> None:
        try:
            if not cp_model_ready(deadline):
                return
            try:
                model = Model(ctx, c, m, False, abort=lambda: cancelled or _time.monotonic() > deadline)
            except Aborted:
                return
            with lock:
                if cancelled:
                    return
                result["model"] = model
            status, solver = model.run(deadline - _time.monotonic(), 1)
            result["status"] = status
            if status in (FEASIBLE, "optimal"):
                result["plan"] = model.plan_from(solver)
        finally:
            done[0] = 1

    def stop_cp(wait: Optional[float] = None) -> None:
        nonlocal cancelled
        with lock:
            cancelled = True
            if "model" in result:
                result["model"].stop()
        # The thread may be importing OR-Tools (half a second, once per process), which cannot
        # be interrupted: past the deadline wait only briefly; it returns on its own after.
        th.join(wait)

    th = threading.Thread(target=cp, daemon=True)
    th.start()
    try:
        status, plan = _search_both_ways(ctx, c, m, time_limit, done, hint, rotation)
    except BaseException:
        stop_cp()
        raise
    if status in (search.FEASIBLE, search.INFEASIBLE):
        stop_cp()
    elif done[0]:
        th.join()
        status, plan = result.get("status", UNKNOWN), result.get("plan")
        status = FEASIBLE if status == "optimal" else status
    else:
        # Time is up and CP-SAT has not answered (on a long line it may still be building
        # its model): stop it rather than wait for it.
        stop_cp(wait=0.05)
        status, plan = result.get("status", UNKNOWN), result.get("plan")
        status = FEASIBLE if status == "optimal" else status
    if status == FEASIBLE and nonempty and any(not st for st in plan):
        plan = _split_to_fill(ctx, plan, m)
        if plan is None:
            status = UNKNOWN
    if status == FEASIBLE:
        return Check(FEASIBLE, plan)
    return Check(INFEASIBLE if status == INFEASIBLE else UNKNOWN)


class Rotation:
    """The variants of the pure-SALBP search (direction, order, share of a slice) and which
    search variant decided the last check of this solve. Checks of one line at nearby values
    tend to be decided by the same variant (a proof that is immediate forwards can take
    minutes backwards), so that one gets a triple share, right after the tabu search (which
    takes one share: it finds a plan near the incumbent within a few hundredths of a second
    or seldom at all, and proves nothing, so it is never the one remembered)."""

    def __init__(self) -> None:
        from assemplanner.balance import search

        self.variants = [(False, "lazy", 1.0), (True, "lazy", 1.0)]
        if search.ENGINE == "compiled":
            self.variants += [(False, "depth-first", 1.0), (True, "depth-first", 1.0),
                              (False, "best-first", 0.5), (True, "best-first", 0.5)]
        self.last: Optional[tuple[bool, str]] = None
        self._lines: Optional[tuple[Instance, Instance, list[int], list[int]]] = None

    def lines(self, inst: Instance) -> tuple[Instance, Instance, list[int], list[int]]:
        """The line and its reversal with their priority orders, computed once per solve."""
        from assemplanner.balance import search

        if self._lines is None or self._lines[0] is not inst:
            rev = inst.reversed()
            self._lines = (inst, rev, search.priority_order(inst), search.priority_order(rev))
        return self._lines

    def order(self, with_tabu: bool) -> list[tuple[bool, str, float]]:
        out = list(self.variants)
        for k, (backwards, strategy, share) in enumerate(out):
            if (backwards, strategy) == self.last:
                out = [(backwards, strategy, 3 * share)] + out[:k] + out[k + 1:]
                break
        return ([(False, "tabu", 1.0)] if with_tabu else []) + out

    def decided(self, backwards: bool, strategy: str) -> None:
        if strategy != "tabu":
            self.last = (backwards, strategy)


def _search_both_ways(ctx: H.Context, c: int, m: int, time_limit: float, stop: bytearray,
                      hint: Optional[list[list[int]]] = None,
                      rotation: Optional[Rotation] = None) -> tuple[str, Optional[list[list[int]]]]:
    """The station-oriented search forwards and on the reversed graph (often far easier one
    way, Scholl & Klein 1997) and, with the compiled engine, in its three orders (lazy and
    sorted depth-first, cyclic best-first), plus the tabu search from `hint` (a plan at a
    larger c or on more stations), in rounds of slices that double in length. Each order
    finds plans soonest on some lines (lazy where stations take many tasks, sorted where the
    fullest loads matter, best-first on some long lines, tabu where the plan is tight); the
    three orders prove infeasibility alike, so best-first, which holds the most memory, gets
    the smaller slices. `rotation` carries what answered the previous check."""
    from assemplanner.balance import search, tabu

    rotation = rotation or Rotation()
    deadline = _time.monotonic() + time_limit
    inst, rev, order_fwd, order_bwd = rotation.lines(ctx.inst)
    variants = rotation.order(hint is not None)
    slice_ = 0.1
    rounds = 0
    while True:
        rounds += 1
        for backwards, strategy, share in variants:
            left = deadline - _time.monotonic()
            if left <= 0 or stop[0]:
                return search.UNKNOWN, None
            budget = min(slice_ * share, left)
            if strategy == "tabu":
                status = search.UNKNOWN
                plan = tabu.search(inst, c, m, hint, budget, stop=stop, seed=rounds)
                if plan is not None:
                    status = search.FEASIBLE
            else:
                status, plan = search.feasible(rev if backwards else inst, c, m, budget, stop=stop,
                                               strategy=strategy, order=order_bwd if backwards else order_fwd)
                if status == search.FEASIBLE and backwards:
                    plan = [list(reversed(st)) for st in reversed(plan)]
            if status != search.UNKNOWN:
                rotation.decided(backwards, strategy)
                return status, plan
        slice_ *= 2


def run_tie_break(ctx: H.Context, plan: list[list[int]], c: int, nonempty: bool, deadline: float, workers: int) -> tuple[list[list[int]], str]:
    """Fewest tool-station pairs, then the smallest sum of squared loads, at fixed (c, m).
    "optimal" when both stages were proven, "feasible" when a stage ran out of time (the plan
    is then the best found), "skipped" when there was no time to build the models."""
    try:
        return _tie_break(ctx, plan, c, nonempty, deadline, workers)
    except Aborted:
        return plan, "skipped"


def _tie_break(ctx: H.Context, plan: list[list[int]], c: int, nonempty: bool, deadline: float, workers: int) -> tuple[list[list[int]], str]:
    m = len(plan)
    stages_ok = True
    has_tools = any(ctx.side.tools)
    late = lambda: _time.monotonic() > deadline  # noqa: E731
    if not cp_model_ready(deadline, start=deadline - _time.monotonic() >= 0.5):
        return plan, "skipped"  # OR-Tools is not loaded, and importing it takes longer than is left
    if has_tools:
        model = Model(ctx, c, m, nonempty, tie_tools=True, abort=late)
        model.hint(plan)
        model.model.Minimize(sum(model.y.values()))
        status, solver = model.run(deadline - _time.monotonic(), workers)
        if status in (FEASIBLE, "optimal"):
            plan = model.plan_from(solver)
            best_pairs = int(round(solver.ObjectiveValue()))
            stages_ok = status == "optimal"
        else:
            return plan, "feasible"
    else:
        best_pairs = None
    if _time.monotonic() >= deadline:
        return plan, "feasible"
    try:
        model = Model(ctx, c, m, nonempty, tie_tools=has_tools, abort=late)
    except Aborted:
        return plan, "feasible" if has_tools else "skipped"
    model.hint(plan)
    if best_pairs is not None:
        model.model.Add(sum(model.y.values()) <= best_pairs)
    sq = []
    for k, load in enumerate(model.loads):
        v = model.model.NewIntVar(0, c * c, f"sq{k}")
        model.model.AddMultiplicationEquality(v, [load, load])
        sq.append(v)
    model.model.Minimize(sum(sq))
    status, solver = model.run(deadline - _time.monotonic(), workers)
    if status in (FEASIBLE, "optimal"):
        plan = model.plan_from(solver)
        stages_ok = stages_ok and status == "optimal"
    else:
        stages_ok = False
    return plan, "optimal" if stages_ok else "feasible"


def solve(problem: Problem, objective: str, time_limit: float = 10.0, workers: int = 2,
          tie_break_stages: bool = True, tie_break: Optional[bool] = None,
          tie_break_time: Optional[float] = None, progress: Optional[Callable[[Progress], None]] = None,
          **_: Any) -> Solution:
    """`time_limit` covers the whole call: set-up, search, tie-breakers, sequencing (the
    checker and metrics that `solvers.solve` runs after are in `finish_reserve`). The
    tie-breakers get their own budget, `tie_break_time` (default `TIE_BREAK_TIME`, at most a
    quarter of the limit), kept back from the search; a search that ends early does not
    hand them the rest. `progress` is called after the warm start and after every check."""
    from assemplanner.balance.heuristic_solver import pad, unit_plan, _fill_empty
    from assemplanner.balance.solvers import make_solution

    if tie_break is not None:
        tie_break_stages = tie_break
    start = _time.monotonic()
    end = start + time_limit - min(finish_reserve(problem.n), 0.2 * time_limit)
    tb_budget = 0.0
    if tie_break_stages:
        tb_budget = min(TIE_BREAK_TIME if tie_break_time is None else max(0.0, tie_break_time), 0.25 * time_limit)
    deadline = end - tb_budget  # the search's
    if tb_budget >= 0.5:
        cp_model_ready()  # start the import now (it takes 0.5 s or more): the tie-breakers need it
    spec = prepare(problem, objective)
    ctx = H.Context.build(spec.problem)
    inst = ctx.inst
    unit = "stations" if spec.objective == "salbp1" else "s"

    def report(stage: str, best: Optional[float], bound: float) -> None:
        if progress is not None:
            progress(Progress(stage=stage, objective=spec.objective, best=best, bound=bound, unit=unit,
                              elapsed=_time.monotonic() - start, iterations=iterations))

    # Heuristic incumbent: a small share of the budget, it is only a warm start.
    uplan = unit_plan(spec, ctx, min(0.3, 0.05 * time_limit), hard_deadline=deadline)
    plan: Optional[list[list[int]]] = None
    if uplan is not None:
        uplan = pad(uplan, spec)
        if spec.fixed and any(not s for s in uplan):
            try:
                uplan = _fill_empty(ctx, uplan)
            except CheckFailed:
                uplan = None
    if uplan is not None:
        plan = H.expand(ctx, uplan)
        if spec.problem.station_tools and not _station_tools_ok(ctx, plan):
            plan = None
    lb = spec.lb
    status = "feasible"
    iterations = 0
    rotation = Rotation()
    if spec.objective == "salbp1":
        c = spec.c
        ub = len([s for s in plan if s]) if plan is not None else None
        report("search", ub, lb)
        top = (ub - 1) if ub is not None else (spec.m if spec.m is not None else inst.n + len(spec.problem.station_tools))
        # Downwards from the incumbent: each feasible answer is a better plan at once, and the
        # first infeasible m proves m + 1 optimal (feasibility is monotone in m).
        m = top
        while m >= lb and _time.monotonic() < deadline:
            iterations += 1
            left = deadline - _time.monotonic()
            res = feasible(ctx, c, m, False, left if m == lb else left * 0.5, workers, hint=plan, rotation=rotation)
            if res.status == FEASIBLE:
                plan = [s for s in res.plan if s]
                m = len(plan) - 1
                report("search", len(plan), lb)
                continue
            if res.status == INFEASIBLE:
                lb = m + 1
                break  # m + 1 is optimal
            # Undecided: spend what is left proving the bound upwards (lb, lb + 1, ...).
            while plan is not None and lb < len(plan) and _time.monotonic() < deadline:
                iterations += 1
                res = feasible(ctx, c, lb, False, deadline - _time.monotonic(), workers, hint=plan, rotation=rotation)
                if res.status == INFEASIBLE:
                    lb += 1
                    report("search", len(plan), lb)
                elif res.status == FEASIBLE:
                    plan = [s for s in res.plan if s]
                    break
                else:
                    break
            break
        if plan is None:
            if lb > top:
                raise CheckFailed(f"no plan meets the constraints with cycle time {spec.seconds(c):g} s"
                                  + (f" on at most {spec.m} stations" if spec.m else ""))
            raise CheckFailed(f"no plan found within the time limit of {time_limit:g} s (lower bound {lb} stations)", "--time-limit")
        value = len(plan)
        status = "optimal" if value <= lb else "feasible"
        cap = c
    else:
        m = spec.m
        nonempty = spec.fixed
        ub = max(sum(inst.times[i] for i in st) for st in plan) if plan is not None else None
        hi = spec.c if spec.c is not None else inst.total  # the largest c to try when there is no plan
        proven = lb  # every c below `proven` is infeasible
        best = ub  # the incumbent's cycle time

        def check(cv: int, budget: float) -> str:
            nonlocal plan, best, proven, iterations
            iterations += 1
            res = feasible(ctx, cv, m, nonempty, budget, workers, hint=plan, rotation=rotation)
            if res.status == FEASIBLE:
                plan = res.plan
                best = max(sum(inst.times[i] for i in st) for st in plan)
            elif res.status == INFEASIBLE:
                proven = max(proven, cv + 1)  # feasibility is monotone in c
            report("search", spec.seconds(best) if best is not None else None, spec.seconds(proven))
            return res.status

        report("search", spec.seconds(best) if best is not None else None, spec.seconds(proven))

        # 1. The bound itself: often optimal, and then a plan there ends the search.
        bound_check = UNKNOWN
        if best is None or proven < best:
            bound_check = check(proven, (deadline - _time.monotonic()) * (0.25 if best is not None else 1.0))
        # 2. Close the gap from both ends. The lowest open value gets one check with a fair
        #    share each time the bound rises (a proof there is often immediate one way round
        #    the graph, and a plan there is optimal); the rest goes to checks below the
        #    incumbent whose step doubles while they keep finding plans (a plan only one
        #    below the last is common, and each check costs a set-up), back to 1 after an
        #    undecided or infeasible one; an undecided check at incumbent - 1 ends the search.
        step, low_tried = 1, bound_check == UNKNOWN  # an undecided bound check was that check
        # The largest value whose check was undecided (proven - 1 while there is none): values
        # up to it are checked again only as incumbent - 1 (a second try at a hard value rarely
        # decides it, while the values between it and the incumbent are often easy; ARC83
        # m = 8 has its optimum there).
        hard = proven if bound_check == UNKNOWN else proven - 1
        while best is not None and proven < best and deadline - _time.monotonic() > 0.05:
            left = deadline - _time.monotonic()
            if not low_tried and best - 1 > proven:
                low_tried = True
                if proven > hard:
                    if check(proven, left * 0.3) == UNKNOWN:
                        hard = proven
                    continue
            cv = max(proven, best - step)
            if cv <= hard < best - 1:
                cv = hard + 1
            status = check(cv, left if cv in (proven, best - 1) else left * SPECULATIVE_SHARE)
            if status == FEASIBLE:
                step *= 2
            elif status == INFEASIBLE:
                step, low_tried = 1, False
            elif cv == best - 1:
                break
            else:
                step, hard = 1, max(hard, cv)
        while best is None and proven <= hi and _time.monotonic() < deadline:
            # No plan yet (side constraints): look upwards from the bound.
            if check(proven, deadline - _time.monotonic()) == UNKNOWN:
                break
        if plan is None:
            if proven > hi:
                raise CheckFailed(f"no plan meets the constraints on {m} stations"
                                  + (f" within cycle time {spec.seconds(spec.c):g} s" if spec.c is not None else ""))
            raise CheckFailed(f"no plan found within the time limit of {time_limit:g} s", "--time-limit")
        value = max(sum(inst.times[i] for i in st) for st in plan)
        status = "optimal" if value <= proven else "feasible"
        lb = min(proven, value)
        cap = value
    tb = ""
    tb_start = _time.monotonic()
    if tie_break_stages and tb_budget > 0.01:
        # The tie-breakers' budget starts once CP-SAT is loaded: the one-off import (0.5-1.5 s,
        # begun with the solve) may take what the limit has left, not the tie-breakers' share.
        cp_model_ready(end, start=end - tb_start >= 0.5)
        tb_start = _time.monotonic()
    tb_deadline = min(tb_start + tb_budget, end)
    if tie_break_stages and tb_deadline - _time.monotonic() > 0.01:
        report("tie-break", value if spec.objective == "salbp1" else spec.seconds(value),
               lb if spec.objective == "salbp1" else spec.seconds(lb))
        plan, tb = run_tie_break(ctx, plan, cap, spec.fixed, tb_deadline, workers)
    elif tie_break_stages:
        tb = "skipped"
    tb_seconds = _time.monotonic() - tb_start if tie_break_stages else None
    tasks = [H.sequence_station(ctx, st) for st in plan]
    ids = ctx.ids
    lb_out = lb if spec.objective == "salbp1" else spec.seconds(lb)
    sol = make_solution(
        spec.problem, spec.objective, "exact", [[ids[i] for i in st] for st in tasks], status=status,
        lower_bound=lb_out, lower_bound_reason=spec.lb_reason if lb == spec.lb else _proof(spec, lb),
        iterations=max(1, iterations), time_seconds=_time.monotonic() - start, tie_break=tb,
    )
    sol.tie_break_seconds = tb_seconds
    return sol


def _station_tools_ok(ctx: H.Context, plan: list[list[int]]) -> bool:
    st_tools = ctx.side.station_tools
    for k, st in enumerate(plan, start=1):
        if k in st_tools and any(not ctx.side.tools[i] <= st_tools[k] for i in st):
            return False
    return True


def _proof(spec: Spec, lb: int) -> str:
    if spec.objective == "salbp1":
        return f"CP-SAT proved {lb - 1} stations infeasible"
    return f"CP-SAT proved cycle time {spec.seconds(lb - 1):g} s infeasible"


def _split_to_fill(ctx: H.Context, plan: list[list[int]], m: int) -> Optional[list[list[int]]]:
    """Cut stations so that all m are used (pure SALBP: cutting a station in topological order keeps precedence)."""
    topo = {x: p for p, x in enumerate(ctx.inst.topo)}
    plan = [sorted(st, key=topo.__getitem__) for st in plan if st]
    t = ctx.inst.times
    while len(plan) < m:
        k = max((k for k in range(len(plan)) if len(plan[k]) > 1), key=lambda k: sum(t[i] for i in plan[k]), default=None)
        if k is None:
            return None
        st = plan[k]
        half, acc, cut = sum(t[i] for i in st) / 2, 0, 1
        for j in range(len(st) - 1):
            acc += t[st[j]]
            cut = j + 1
            if acc >= half:
                break
        plan[k:k + 1] = [st[:cut], st[cut:]]
    return plan
