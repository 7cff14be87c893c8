"""Tabu search for a plan of pure SALBP (m stations, every load <= c) near a given plan.

The exact solver's searches (`search`, CP-SAT) prove; this one only finds, and it finds the
tight plans they miss: a plan one or two seconds above the target is usually a few task
moves from one at the target (the MUKHERJE lines of the Scholl set at their bound).

A state gives every task a station and always respects precedence; its cost is the
overload, the sum over stations of max(0, load - c). Each iteration applies the best move
of a task on an overloaded station (when none of those can move: on a station next to
one): a shift to a station its predecessors and successors allow, or a swap with a shorter
task there that is not its direct neighbour in the graph. Moves are ranked by the change in
overload, then in the sum of squared loads (even loads leave room), then at random. A task
that left a station may not return for a random tenure of 5-15 iterations unless that
reaches a new best overload (after Scholl & Voss's tabu search for SALBP-2, 1996). Runs
restart from the start plan with a new seed after 5000 x Luby(r) iterations: the search is
heavy-tailed, most seeds succeed soon or not at all.

Two engines run the same search: the compiled `_tabu.c` (built at install time with the
search core) and this module's Python search (the fallback; slower).
"""

from __future__ import annotations

import random
import time as _time
from typing import Optional

from assemplanner.balance.graph import Instance

try:
    from assemplanner.balance import _tabu
except ImportError:  # installed without a C compiler
    _tabu = None

ENGINE = "compiled" if _tabu is not None else "python"
RESTART_ITERATIONS = 5000
MAX_TASKS_TIMES_STATIONS = 10**7  # the compiled core's tables hold 12 bytes per (task, station)


def start_stations(inst: Instance, plan: list[list[int]], m: int) -> list[int]:
    """The station of each task in `plan` fitted to m stations: empty ones added at the end,
    or the lightest pair of neighbouring stations merged while there are too many (merging
    neighbours keeps precedence)."""
    loads = [[sum(inst.times[i] for i in st), list(st)] for st in plan]
    while len(loads) > m:
        k = min(range(len(loads) - 1), key=lambda q: loads[q][0] + loads[q + 1][0])
        loads[k] = [loads[k][0] + loads[k + 1][0], loads[k][1] + loads[k + 1][1]]
        del loads[k + 1]
    stations = [0] * inst.n
    for k, (_, tasks) in enumerate(loads):
        for i in tasks:
            stations[i] = k
    return stations


def search(inst: Instance, c: int, m: int, plan: list[list[int]], time_limit: float,
           stop: Optional[bytearray] = None, seed: int = 0,
           engine: Optional[str] = None) -> Optional[list[list[int]]]:
    """A plan (tasks per station, m stations) with every load <= c found from `plan` (a valid
    plan on any number of stations), or None when the time runs out, `stop[0]` is set, or
    the line is too large for the search's tables (more than MAX_TASKS_TIMES_STATIONS)."""
    engine = engine or ENGINE
    if engine == "compiled" and _tabu is None:
        raise RuntimeError("the compiled tabu search is not installed")
    if m <= 0 or inst.tmax > c or inst.total > m * c or inst.n * m > MAX_TASKS_TIMES_STATIONS:
        return None
    start = start_stations(inst, plan, m)
    deadline = _time.monotonic() + time_limit
    run = 0
    while True:
        left = deadline - _time.monotonic()
        if left <= 0 or (stop is not None and stop[0]):
            return None
        run += 1
        limit = RESTART_ITERATIONS * _luby(run)
        if engine == "compiled":
            overload, stations, _ = _tabu.search(inst.times, inst.preds, m, c, start, left, seed=seed * 7919 + run,
                                                 stop=stop, iter_limit=limit)
        else:
            overload, stations = _search_python(inst, m, c, start, left, seed * 7919 + run, stop, limit)
        if overload == 0:
            out: list[list[int]] = [[] for _ in range(m)]
            for i in inst.topo:
                out[stations[i]].append(i)
            return out


def _luby(i: int) -> int:
    """The Luby sequence 1, 1, 2, 1, 1, 2, 4, ... (i >= 1): restart lengths with a bounded
    loss against the best fixed length."""
    k = 1
    while (1 << k) - 1 < i:
        k += 1
    if (1 << k) - 1 == i:
        return 1 << (k - 1)
    return _luby(i - (1 << (k - 1)) + 1)


def _search_python(inst: Instance, m: int, c: int, start: list[int], time_limit: float, seed: int,
                   stop: Optional[bytearray], iter_limit: int) -> tuple[int, list[int]]:
    """The compiled search's moves in Python: (best overload, its stations)."""
    rng = random.Random(seed)
    t, preds, succs = inst.times, inst.preds, inst.succs
    st = list(start)
    load = [0] * m
    members: list[set[int]] = [set() for _ in range(m)]
    for i, k in enumerate(st):
        load[k] += t[i]
        members[k].add(i)
    neighbours = [set(preds[i]) | set(succs[i]) for i in range(inst.n)]

    def over(x: int) -> int:
        return x - c if x > c else 0

    def window(i: int) -> tuple[int, int]:
        return max((st[p] for p in preds[i]), default=0), min((st[q] for q in succs[i]), default=m - 1)

    f = sum(over(x) for x in load)
    best, best_st = f, list(st)
    tabu: dict[tuple[int, int], int] = {}  # (task, station) -> last iteration it may not enter
    deadline = _time.monotonic() + time_limit
    it = 0
    while f > 0 and it < iter_limit:
        if it % 64 == 0 and (_time.monotonic() > deadline or (stop is not None and stop[0])):
            break
        it += 1
        chosen = None
        for wide in (False, True):
            for k in range(m):
                if load[k] <= c and not (wide and ((k > 0 and load[k - 1] > c) or (k + 1 < m and load[k + 1] > c))):
                    continue
                for i in members[k]:
                    lo, hi = window(i)
                    for k2 in range(lo, hi + 1):
                        if k2 == k:
                            continue
                        L, L2, ti = load[k], load[k2], t[i]
                        tabu_in = tabu.get((i, k2), 0) > it
                        d = over(L - ti) - over(L) + over(L2 + ti) - over(L2)
                        if not tabu_in or f + d < best:
                            key = (d, 2 * ti * (L2 - L + ti), rng.random())
                            if chosen is None or key < chosen[0]:
                                chosen = (key, i, k2, -1)
                        for j in members[k2]:
                            delta = ti - t[j]
                            if delta <= 0 or j in neighbours[i]:
                                continue
                            lo2, hi2 = window(j)
                            if not lo2 <= k <= hi2:
                                continue
                            d = over(L - delta) - over(L) + over(L2 + delta) - over(L2)
                            if (tabu_in or tabu.get((j, k), 0) > it) and f + d >= best:
                                continue
                            key = (d, 2 * delta * (L2 - L + delta), rng.random())
                            if chosen is None or key < chosen[0]:
                                chosen = (key, i, k2, j)
            if chosen is not None:
                break
        if chosen is None:  # every move is tabu: forget them all
            tabu.clear()
            continue
        (d, _, _), i, k2, j = chosen
        k = st[i]
        for task, dest in ((i, k2), (j, k)) if j >= 0 else ((i, k2),):
            load[st[task]] -= t[task]
            members[st[task]].discard(task)
            tabu[task, st[task]] = it + 5 + rng.randrange(11)
            st[task] = dest
            load[dest] += t[task]
            members[dest].add(task)
        f += d
        if f < best:
            best, best_st = f, list(st)
    return best, best_st
