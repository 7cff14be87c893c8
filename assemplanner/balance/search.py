"""Station-oriented branch-and-bound with memory for pure SALBP feasibility: m stations, cycle c.

After Scholl & Klein's SALOME (1997) and Sewell & Jacobson's branch, bound and remember
(BB&R, 2012): stations are filled one after another; each station takes a *maximal* load
(no further available task fits; valid for SALBP because any plan can be shifted to one
where every station is maximal); the idle time left for the remaining stations is the
budget m*c - sum t, so every station needs load >= c - idle left; a task whose latest
station L_i (from its tail bound) has passed prunes the branch; the remaining tasks must
fit the remaining stations by the bin-packing bounds LB1-LB3; and every set of assigned
tasks that failed is remembered with the station count it failed at, so it is never
searched again (BB&R's memory). Station subsets are enumerated once each, in a
topological order that puts high positional weight first, so the first dive is the
ranked-positional-weight heuristic.

The search is complete: "infeasible" is a proof. It handles only pure SALBP (no side
constraints); the exact solver uses CP-SAT for the rest and when this search runs out of time.

Two engines run the method: the compiled core `_bbr.c` (built at install time when a C
compiler is there; it adds Jackson's task dominance, the sink-station rule and the L2 bound,
and searches in three orders, see `feasible`) and this module's pure-Python search, the
fallback (the lazy depth-first order). `ENGINE` says which one `feasible` uses.
"""

from __future__ import annotations

import time as _time
from typing import Optional

from assemplanner.balance import bounds
from assemplanner.balance.graph import Instance

FEASIBLE, INFEASIBLE, UNKNOWN = "feasible", "infeasible", "unknown"


try:
    from assemplanner.balance import _bbr
except ImportError:  # installed without a C compiler
    _bbr = None

ENGINE = "compiled" if _bbr is not None else "python"
STRATEGIES = ("depth-first", "best-first", "lazy")  # the compiled core's codes 0, 1, 2


class _Timeout(Exception):
    pass


def feasible(inst: Instance, c: int, m: int, time_limit: float, node_limit: Optional[int] = None,
             stop: Optional[bytearray] = None, engine: Optional[str] = None,
             strategy: str = "depth-first", order: Optional[list[int]] = None) -> tuple[str, Optional[list[list[int]]]]:
    """('feasible', stations) | ('infeasible', None) | ('unknown', None).

    `stop`: a one-byte flag another thread sets to end the search early (answer 'unknown').
    `engine`: 'compiled' or 'python'; default `ENGINE`. `strategy` (compiled engine; the
    Python one is lazy depth-first only): 'depth-first' (each station's loads generated, then
    tried fullest first), 'best-first' (cyclic best-first over the same states) or 'lazy'
    (depth-first, each load followed as soon as it is enumerated). All three are complete;
    which finds a plan first depends on the line. `order`: `priority_order(inst)`, when the
    caller has it already (it costs 20 ms on a 300-task line, and the exact solver asks
    the same line many times)."""
    engine = engine or ENGINE
    if engine == "compiled":
        if _bbr is None:
            raise RuntimeError("the compiled search core is not installed")
        order = order if order is not None else priority_order(inst)
        code, plan, _nodes = _bbr.feasible(inst.times, inst.preds, order, c, m, time_limit, stop=stop,
                                           node_limit=node_limit or 0, strategy=STRATEGIES.index(strategy))
        if code == 1:
            return FEASIBLE, plan
        return (INFEASIBLE, None) if code == 0 else (UNKNOWN, None)
    return _feasible_python(inst, c, m, time_limit, node_limit, stop, order)


def priority_order(inst: Instance) -> list[int]:
    """Positional weight descending, kept topological (the order loads are enumerated in)."""
    topo_pos = {x: k for k, x in enumerate(inst.topo)}
    order = sorted(range(inst.n), key=lambda i: (-inst.tail[i], topo_pos[i]))
    # A predecessor's tail is strictly larger when times > 0; zero-time tasks can tie, so
    # fix with a stable topological pass.
    return _topological_by(inst, order)


def _feasible_python(inst: Instance, c: int, m: int, time_limit: float, node_limit: Optional[int],
                     stop: Optional[bytearray], order: Optional[list[int]] = None) -> tuple[str, Optional[list[list[int]]]]:
    n = inst.n
    t = inst.times
    total = inst.total
    if inst.tmax > c or total > m * c:
        return INFEASIBLE, None
    w = bounds.windows(inst, c, m)
    if any(w.earliest[i] > w.latest[i] for i in range(n)):
        return INFEASIBLE, None
    order = order if order is not None else priority_order(inst)
    rank = {x: k for k, x in enumerate(order)}
    pred_mask = [0] * n
    for j in range(n):
        for i in inst.preds[j]:
            pred_mask[j] |= 1 << i
    # deadline_mask[k]: tasks that must be on stations 1..k (L_i <= k)
    deadline_mask = [0] * (m + 2)
    for i in range(n):
        li = max(1, w.latest[i])
        for k in range(li, m + 2):
            deadline_mask[k] |= 1 << i
    big_mask = 0
    half_mask = 0
    # LB3 classes (weights in sixths): > 2c/3: 6, = 2c/3: 4, in (c/3, 2c/3): 3, = c/3: 2
    w6_masks = [0, 0, 0, 0]
    for i in range(n):
        if 2 * t[i] > c:
            big_mask |= 1 << i
        elif 2 * t[i] == c:
            half_mask |= 1 << i
        if 3 * t[i] > 2 * c:
            w6_masks[0] |= 1 << i
        elif 3 * t[i] == 2 * c:
            w6_masks[1] |= 1 << i
        elif 3 * t[i] > c:
            w6_masks[2] |= 1 << i
        elif 3 * t[i] == c:
            w6_masks[3] |= 1 << i
    earliest = w.earliest
    full = (1 << n) - 1
    idle_budget = m * c - total
    failed: dict[int, int] = {}  # assigned mask -> smallest station count it failed with
    deadline = _time.monotonic() + time_limit
    nodes = [0]
    solution: list[list[int]] = []

    def lb_rest(assigned: int, rest_time: int) -> int:
        rest = full & ~assigned
        big = bin(rest & big_mask).count("1")
        half = bin(rest & half_mask).count("1")
        w6 = (6 * bin(rest & w6_masks[0]).count("1") + 4 * bin(rest & w6_masks[1]).count("1")
              + 3 * bin(rest & w6_masks[2]).count("1") + 2 * bin(rest & w6_masks[3]).count("1"))
        return max(-(-rest_time // c), big + (half + 1) // 2, -(-w6 // 6))

    def station(k: int, assigned: int, used_time: int) -> bool:
        """Fill stations k, k+1, ... given the assigned set; True if a plan is found."""
        if assigned == full:
            return True
        if k > m:
            return False
        prev = failed.get(assigned)
        if prev is not None and prev <= k:
            return False
        nodes[0] += 1
        if nodes[0] & 1023 == 0 and (_time.monotonic() > deadline or (stop is not None and stop[0])):
            raise _Timeout
        if node_limit is not None and nodes[0] > node_limit:
            raise _Timeout
        rest_time = total - used_time
        if lb_rest(assigned, rest_time) > m - k + 1:
            failed[assigned] = k
            return False
        idle_used = (k - 1) * c - used_time
        min_load = c - (idle_budget - idle_used)
        # Enumerate maximal station loads in increasing `order` rank.
        avail = [i for i in order if not assigned >> i & 1 and pred_mask[i] & ~assigned == 0]
        stack_tasks: list[int] = []

        def extend(smask: int, load: int, last_rank: int, cand: list[int]) -> bool:
            # cand: available tasks (rank order) given assigned | smask
            nodes[0] += 1
            if nodes[0] & 4095 == 0 and (_time.monotonic() > deadline or (stop is not None and stop[0])):
                raise _Timeout
            fits_any = False
            for i in cand:
                if load + t[i] <= c and earliest[i] <= k:
                    fits_any = True
                    if rank[i] > last_rank:
                        nm = smask | 1 << i
                        new_cand = [j for j in cand if j != i]
                        for s in inst.succs[i]:
                            if pred_mask[s] & ~(assigned | nm) == 0:
                                new_cand.append(s)
                        new_cand.sort(key=rank.__getitem__)
                        stack_tasks.append(i)
                        if extend(nm, load + t[i], rank[i], new_cand):
                            return True
                        stack_tasks.pop()
            if fits_any or load < min_load or not smask:
                return False  # not maximal, or too much idle time
            na = assigned | smask
            if deadline_mask[k] & ~na:
                return False
            if station(k + 1, na, used_time + load):
                solution.append(list(stack_tasks))
                return True
            return False

        ok = extend(0, 0, -1, avail)
        if not ok:
            failed[assigned] = k
        return ok

    import sys

    limit = sys.getrecursionlimit()
    sys.setrecursionlimit(max(limit, 20000))
    try:
        found = station(1, 0, 0)
    except _Timeout:
        return UNKNOWN, None
    finally:
        sys.setrecursionlimit(limit)
    if not found:
        return INFEASIBLE, None
    plan = list(reversed(solution))
    return FEASIBLE, plan + [[] for _ in range(m - len(plan))]


def _topological_by(inst: Instance, preferred: list[int]) -> list[int]:
    """A topological order that follows `preferred` whenever precedence allows."""
    import heapq

    pos = {x: k for k, x in enumerate(preferred)}
    indeg = [len(p) for p in inst.preds]
    heap = [pos[i] for i in range(inst.n) if indeg[i] == 0]
    heapq.heapify(heap)
    out = []
    while heap:
        i = preferred[heapq.heappop(heap)]
        out.append(i)
        for j in inst.succs[i]:
            indeg[j] -= 1
            if indeg[j] == 0:
                heapq.heappush(heap, pos[j])
    return out
