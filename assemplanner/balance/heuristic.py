"""Priority-rule heuristics and local search for SALBP-1/-2 with side constraints.

Construction is station-oriented (Scholl & Voss 1996; Scholl & Becker 2006, §4.1): open a
station, repeatedly add the highest-priority available task that still fits, close it when
none fits. Rules: ranked positional weight (Helgeson & Birnie 1961), task time, number of
followers, tail bound, and randomised variants; each rule also runs on the reversed graph
(backward assignment). SALBP-2 is solved by bisection on the cycle time over SALBP-1
constructions, then a local search that shifts and swaps tasks between neighbouring stations
to lower the largest load. A final local search applies the tie-breakers (fewer tool-station
pairs, then a smaller sum of squared loads) without raising the cycle time or station count.
Tasks inside a station are ordered to minimise tool loads (exact DP for small stations).
"""

from __future__ import annotations

import random
import time as _time
from dataclasses import dataclass
from functools import lru_cache
from typing import Optional

from assemplanner.balance.graph import Instance
from assemplanner.balance.side import Side, Units, make_units

Plan = list[list[int]]  # stations of units (construction) or of tasks (final)


@dataclass
class Context:
    inst: Instance
    side: Side
    units: Units
    ids: list[str]

    @classmethod
    def build(cls, problem) -> "Context":
        inst = Instance.from_problem(problem)
        side = Side.from_problem(problem)
        return cls(inst=inst, side=side, units=make_units(inst, side, problem.ids()), ids=problem.ids())


# ---------------------------------------------------------------------------- construction

def _rules(u: Instance) -> dict[str, list[float]]:
    n = u.n
    followers = [bin(u.all_succs[i]).count("1") for i in range(n)]
    return {
        "rpw": [u.tail[i] * 1.0 + u.times[i] * 1e-6 for i in range(n)],
        "time": [u.times[i] + u.tail[i] * 1e-9 for i in range(n)],
        "followers": [followers[i] + u.times[i] * 1e-9 for i in range(n)],
        "time_x_followers": [u.times[i] * (1 + followers[i]) for i in range(n)],
    }


def construct(ctx: Context, c: int, max_stations: Optional[int], prio: list[float], reverse: bool = False) -> Optional[Plan]:
    """Stations of units for cycle time c, or None if it needs more than max_stations."""
    U = ctx.units
    u = U.inst.reversed() if reverse else U.inst
    side = ctx.side
    n = u.n
    times = u.times
    remaining = [len(p) for p in u.preds]
    available = {i for i in range(n) if remaining[i] == 0}
    tool_use: dict[str, int] = {}
    stations: Plan = []
    limit = max_stations if max_stations is not None else n + len(side.station_tools) + 1
    done = 0
    while done < n:
        k = len(stations) + 1
        if k > limit:
            return None
        allowed = side.station_tools.get(k) if not reverse else None
        load = 0
        st_tools: set[str] = set()
        st_conf: set[int] = set()
        cur: list[int] = []
        while True:
            best = None
            best_p = None
            for i in available:
                if load + times[i] > c or i in st_conf:
                    continue
                tl = U.tools[i]
                if tl:
                    if allowed is not None and not tl <= allowed:
                        continue
                    new = tl - st_tools
                    if new:
                        if side.max_tools is not None and len(st_tools) + len(new) > side.max_tools:
                            continue
                        if side.copies and any(tool_use.get(t, 0) >= side.copies[t] for t in new if t in side.copies):
                            continue
                p = prio[i]
                if best_p is None or p > best_p:
                    best, best_p = i, p
            if best is None:
                break
            i = best
            cur.append(i)
            load += times[i]
            for t in U.tools[i] - st_tools:
                tool_use[t] = tool_use.get(t, 0) + 1
            st_tools |= U.tools[i]
            st_conf |= U.conflicts[i]
            available.discard(i)
            done += 1
            for j in u.succs[i]:
                remaining[j] -= 1
                if remaining[j] == 0:
                    available.add(j)
        stations.append(cur)
        if not cur and not side.station_tools:
            return None  # nothing fits an empty station: more stations cannot help
    if reverse:
        stations = [list(reversed(st)) for st in reversed(stations)]
    return stations


def best_construction(ctx: Context, c: int, max_stations: Optional[int], rng: Optional[random.Random] = None, tries: int = 0,
                      hard_deadline: Optional[float] = None) -> Optional[Plan]:
    """Fewest stations over all rules, both directions, and `tries` randomised runs. Past
    `hard_deadline` (the caller's whole time limit) it returns the first plan it has."""
    u = ctx.units.inst
    rules = _rules(u)
    directions = (False,) if ctx.side.station_tools or ctx.side.copies else (False, True)
    best: Optional[Plan] = None
    for prio in rules.values():
        for rev in directions:
            if best is not None and hard_deadline is not None and _time.monotonic() > hard_deadline:
                return best
            plan = construct(ctx, c, max_stations, prio, rev)
            if plan is not None and (best is None or len(plan) < len(best)):
                best = plan
                max_stations = len(plan)  # later runs only need to beat it
    if rng is not None:
        base = rules["rpw"]
        span = max(base) - min(base) + 1
        for _ in range(tries):
            noisy = [p + rng.random() * span * 0.3 for p in base]
            plan = construct(ctx, c, max_stations, noisy, rng.random() < 0.5 and len(directions) == 2)
            if plan is not None and (best is None or len(plan) < len(best)):
                best = plan
                max_stations = len(plan)
    return best


# ---------------------------------------------------------------------------- plans of tasks

def expand(ctx: Context, plan: Plan) -> Plan:
    return [[t for unit in st for t in ctx.units.members[unit]] for st in plan]


def loads(ctx: Context, plan: Plan) -> list[int]:
    return [sum(ctx.inst.times[i] for i in st) for st in plan]


class Assignment:
    """Units -> station numbers (0-based), with the checks a move must pass."""

    def __init__(self, ctx: Context, plan: Plan, m: int):
        self.ctx = ctx
        self.m = m
        U = ctx.units
        self.st = [0] * U.inst.n
        for k, s in enumerate(plan):
            for i in s:
                self.st[i] = k
        self.load = [0] * m
        for i, k in enumerate(self.st):
            self.load[k] += U.inst.times[i]
        self.members: list[set[int]] = [set() for _ in range(m)]
        for i, k in enumerate(self.st):
            self.members[k].add(i)

    def window(self, i: int) -> tuple[int, int]:
        u = self.ctx.units.inst
        lo = max((self.st[p] for p in u.preds[i]), default=0)
        hi = min((self.st[s] for s in u.succs[i]), default=self.m - 1)
        return lo, hi

    def tools_at(self, k: int, without: tuple[int, ...] = (), adding: tuple[int, ...] = ()) -> set[str]:
        T = self.ctx.units.tools
        out: set[str] = set()
        for i in self.members[k]:
            if i not in without:
                out |= T[i]
        for i in adding:
            out |= T[i]
        return out

    def station_ok(self, k: int, without: tuple[int, ...], adding: tuple[int, ...]) -> bool:
        ctx = self.ctx
        side = ctx.side
        for i in adding:
            if ctx.units.conflicts[i] & (self.members[k] - set(without)):
                return False
        if not (side.station_tools or side.max_tools is not None):
            return True
        tools = self.tools_at(k, without, adding)
        allowed = side.station_tools.get(k + 1)
        if allowed is not None and not tools <= allowed:
            return False
        if side.max_tools is not None and len(tools) > side.max_tools:
            return False
        return True

    def copies_ok(self) -> bool:
        copies = self.ctx.side.copies
        if not copies:
            return True
        for tool, k in copies.items():
            if sum(1 for s in range(self.m) if any(tool in self.ctx.units.tools[i] for i in self.members[s])) > k:
                return False
        return True

    def move(self, i: int, k: int) -> None:
        t = self.ctx.units.inst.times[i]
        old = self.st[i]
        self.load[old] -= t
        self.members[old].discard(i)
        self.st[i] = k
        self.load[k] += t
        self.members[k].add(i)

    def plan(self) -> Plan:
        topo = {x: p for p, x in enumerate(self.ctx.units.inst.topo)}
        return [sorted(self.members[k], key=topo.__getitem__) for k in range(self.m)]


def improve_max_load(ctx: Context, plan: Plan, m: int, deadline: float) -> Plan:
    """Shift/swap units between neighbouring stations while the (max load, #max stations) falls."""
    plan = plan + [[] for _ in range(m - len(plan))]
    a = Assignment(ctx, plan, m)
    times = ctx.units.inst.times

    def score() -> tuple[int, int]:
        mx = max(a.load)
        return mx, a.load.count(mx)

    cur = score()
    improved = True
    while improved and _time.monotonic() < deadline:
        improved = False
        mx = cur[0]
        for k in [s for s in range(m) if a.load[s] == mx]:
            for i in sorted(a.members[k], key=lambda x: -times[x]):
                lo, hi = a.window(i)
                for dest in range(lo, hi + 1):
                    if dest == k or a.load[dest] + times[i] >= mx:
                        continue
                    if not a.station_ok(dest, (), (i,)):
                        continue
                    a.move(i, dest)
                    if a.copies_ok() and score() < cur:
                        cur = score()
                        improved = True
                        break
                    a.move(i, k)
                if improved:
                    break
                # swap with a shorter unit on a neighbouring station
                for dest in (k - 1, k + 1):
                    if not 0 <= dest < m:
                        continue
                    for j in list(a.members[dest]):
                        if times[j] >= times[i] or a.load[dest] - times[j] + times[i] >= mx:
                            continue
                        a.move(i, dest)
                        a.move(j, k)
                        ok = (a.window(i)[0] <= dest <= a.window(i)[1] and a.window(j)[0] <= k <= a.window(j)[1]
                              and a.station_ok(dest, (i,), (i,)) and a.station_ok(k, (j,), (j,)) and a.copies_ok())
                        if ok and score() < cur:
                            cur = score()
                            improved = True
                            break
                        a.move(i, k)
                        a.move(j, dest)
                    if improved:
                        break
                if improved:
                    break
            if improved:
                break
    return a.plan()


def improve_ties(ctx: Context, plan: Plan, cap: int, deadline: float, keep_empty: bool = True) -> Plan:
    """Lower (tool-station pairs, sum of squared loads) keeping every load <= cap and the station count."""
    m = len(plan)
    a = Assignment(ctx, plan, m)
    times = ctx.units.inst.times

    def pairs() -> int:
        return sum(len(a.tools_at(k)) for k in range(m))

    def score() -> tuple[int, int]:
        return pairs(), sum(x * x for x in a.load)

    cur = score()
    improved = True
    while improved and _time.monotonic() < deadline:
        improved = False
        for i in range(len(a.st)):
            k = a.st[i]
            if len(a.members[k]) == 1 and keep_empty:
                continue  # never empty a station: the station count is fixed
            lo, hi = a.window(i)
            for dest in range(lo, hi + 1):
                if dest == k or a.load[dest] + times[i] > cap or not a.station_ok(dest, (), (i,)):
                    continue
                a.move(i, dest)
                if a.copies_ok() and score() < cur:
                    cur = score()
                    improved = True
                    break
                a.move(i, k)
            if _time.monotonic() > deadline:
                break
    return a.plan()


# ---------------------------------------------------------------------------- sequencing

def sequence_station(ctx: Context, tasks: list[int]) -> list[int]:
    """Order a station's tasks (precedence first) to minimise tool loads."""
    if len(tasks) <= 1:
        return list(tasks)
    side = ctx.side
    inst = ctx.inst
    order = side.tool_order
    if not any(order[i] for i in tasks):
        return sorted(tasks, key=inst.topo_index.__getitem__)
    pos = {t: k for k, t in enumerate(tasks)}
    need = [0] * len(tasks)
    for k, t in enumerate(tasks):
        for p in inst.preds[t]:
            if p in pos:
                need[k] |= 1 << pos[p]
    full = (1 << len(tasks)) - 1

    def cost(cur: Optional[str], tools: tuple[str, ...]) -> tuple[int, Optional[str]]:
        c = 0
        for tl in tools:
            if tl != cur:
                c += 1
                cur = tl
        return c, cur

    if len(tasks) <= 12:
        @lru_cache(maxsize=None)
        def best(mask: int, cur: Optional[str]) -> tuple[int, tuple[int, ...]]:
            if mask == full:
                return 0, ()
            out = None
            for k in range(len(tasks)):
                if mask >> k & 1 or need[k] & ~mask:
                    continue
                c, nxt = cost(cur, order[tasks[k]])
                rest, seq = best(mask | 1 << k, nxt)
                if out is None or c + rest < out[0]:
                    out = (c + rest, (k,) + seq)
            assert out is not None
            return out

        return [tasks[k] for k in best(0, None)[1]]
    # Greedy for large stations: keep the current tool as long as some ready task uses it.
    mask = 0
    cur: Optional[str] = None
    seq = []
    while mask != full:
        ready = [k for k in range(len(tasks)) if not mask >> k & 1 and not need[k] & ~mask]
        ready.sort(key=lambda k: (cost(cur, order[tasks[k]])[0], k))
        k = ready[0]
        cur = cost(cur, order[tasks[k]])[1]
        seq.append(tasks[k])
        mask |= 1 << k
    return seq


# ---------------------------------------------------------------------------- drivers

def salbp1(ctx: Context, c: int, max_stations: Optional[int], budget: float, seed: int = 0,
           lower: Optional[int] = None, patience: int = 10, hard_deadline: Optional[float] = None) -> Optional[Plan]:
    """A plan of units with few stations for cycle time c (stops early at `lower`)."""
    rng = random.Random(seed)
    deadline = _time.monotonic() + budget
    best = best_construction(ctx, c, max_stations, hard_deadline=hard_deadline)
    stale = 0
    while (_time.monotonic() < deadline and stale < patience
           and not (best is not None and lower is not None and len(best) <= lower)):
        stale += 1
        cand = best_construction(ctx, c, len(best) - 1 if best else max_stations, rng, tries=20)
        if cand is not None and (best is None or len(cand) < len(best)):
            best = cand
            stale = 0
    return best


def salbp2(ctx: Context, m: int, lo: int, hi: Optional[int], budget: float, seed: int = 0,
           lower: Optional[int] = None, patience: int = 10, hard_deadline: Optional[float] = None) -> Optional[Plan]:
    """A plan of units on at most m stations with a small cycle time, searching c in [lo, hi]."""
    deadline = _time.monotonic() + budget
    u = ctx.units.inst
    lo = max(lo, u.tmax)
    best: Optional[Plan] = None
    best_c = None
    # Find a feasible cycle time, then bisect downwards over constructions.
    c = max(lo, -(-u.total // m))
    while True:
        plan = best_construction(ctx, c, m, hard_deadline=hard_deadline)
        if plan is not None:
            best, best_c = plan, max(loads_of_units(ctx, plan))
            break
        if c >= u.total:
            return None
        # Step up past `top` if need be: a plan above the limit still seeds the local search.
        c = min(u.total, c + max(1, (c + 9) // 10))
    low = lo
    high = best_c - 1
    while low <= high and _time.monotonic() < deadline:
        mid = (low + high) // 2
        plan = best_construction(ctx, mid, m)
        if plan is not None:
            best, best_c = plan, max(loads_of_units(ctx, plan))
            high = best_c - 1
        else:
            low = mid + 1
    if lower is not None and best_c is not None and best_c <= lower:
        return best
    best = improve_max_load(ctx, best, m, deadline)
    best_c = max(loads_of_units(ctx, best))
    rng = random.Random(seed)
    # Randomised restarts at the next smaller cycle time until the budget is spent or
    # `patience` rounds in a row bring nothing.
    stale = 0
    while _time.monotonic() < deadline and (lower is None or best_c > lower) and stale < patience:
        stale += 1
        plan = best_construction(ctx, best_c - 1, m, rng, tries=10)
        if plan is None:
            continue
        plan = improve_max_load(ctx, plan, m, deadline)
        c2 = max(loads_of_units(ctx, plan))
        if c2 < best_c:
            best, best_c = plan, c2
            stale = 0
    return best


def loads_of_units(ctx: Context, plan: Plan) -> list[int]:
    t = ctx.units.inst.times
    return [sum(t[i] for i in st) for st in plan]


def finish(ctx: Context, unit_plan: Plan) -> Plan:
    """Units -> tasks, each station sequenced for the fewest tool loads."""
    return [sequence_station(ctx, st) for st in expand(ctx, unit_plan)]

