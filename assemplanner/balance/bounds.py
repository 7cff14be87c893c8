"""Lower bounds and station windows for SALBP (Scholl & Klein 1997, SALOME; Scholl & Becker 2006).

- Bin-packing bounds on the number of stations for cycle time c: LB1 = ceil(sum t / c);
  LB2 counts tasks longer than c/2 (no two share a station); LB3 weights tasks by thirds
  (> 2c/3: 1, = 2c/3: 2/3, in (c/3, 2c/3): 1/2, = c/3: 1/3); Martello & Toth's L2 (1990):
  for every threshold k <= c/2, the tasks above c - k and those in (c/2, c - k] each need a
  station, and the tasks in [k, c/2] that do not fit the latter's idle time need more.
- Station windows: task i cannot sit before station E_i = LB(i and its predecessors) nor
  after L_i = m + 1 - LB(i and its successors); a task with E_i > L_i proves m too small.
  Also m >= E_i - 1 + LB(i and its successors) for every i (the precedence-path bound).
- SALBP-2 (m stations): c >= max(t_max, ceil(sum t / m)); the pigeonhole bound (among the
  k*m + 1 longest tasks some station holds k + 1, so c is at least the sum of the k + 1
  smallest of them); and the smallest c whose SALBP-1 bound above is <= m, found by bisection
  since every SALBP-1 bound falls as c grows.
The bounds ignore side constraints (tools, share rules), which can only raise the optimum,
so they stay valid lower bounds for every problem.
"""

from __future__ import annotations

from dataclasses import dataclass

from assemplanner.balance.graph import Instance


def _ceil_div(a: int, b: int) -> int:
    return -(-a // b)


def bin_lb(times: list[int], c: int) -> int:
    """max(LB1, LB2, LB3) for these task times and cycle time c (c >= every time)."""
    if not times:
        return 0
    lb1 = _ceil_div(sum(times), c)
    big = half = 0
    w6 = 0  # LB3 weights in sixths
    for t in times:
        if 2 * t > c:
            big += 1
        elif 2 * t == c:
            half += 1
        if 3 * t > 2 * c:
            w6 += 6
        elif 3 * t == 2 * c:
            w6 += 4
        elif 3 * t > c:
            w6 += 3
        elif 3 * t == c:
            w6 += 2
    lb2 = big + _ceil_div(half, 2)
    lb3 = _ceil_div(w6, 6)
    return max(lb1, lb2, lb3, martello_toth_l2(times, c))


def martello_toth_l2(times: list[int], c: int) -> int:
    """L2 for item sizes `times` (each <= c) and bin capacity c."""
    a = sorted(times, reverse=True)
    r = len(a)
    ps = [0]
    for v in a:
        ps.append(ps[-1] + v)
    ph = 0
    while ph < r and 2 * a[ph] > c:
        ph += 1
    best, p1, p3 = 0, 0, r
    for k in [0] + sorted({v for v in a[ph:]}):
        while p1 < ph and a[p1] > c - k:
            p1 += 1
        while p3 > ph and a[p3 - 1] < k:
            p3 -= 1
        free2 = (ph - p1) * c - (ps[ph] - ps[p1])
        extra = (ps[p3] - ps[ph]) - free2
        best = max(best, ph + (_ceil_div(extra, c) if extra > 0 else 0))
    return best


@dataclass
class Windows:
    earliest: list[int]  # E_i, 1-based
    latest: list[int]  # L_i, 1-based (for the given m)
    head_lb: list[int]  # LB(i and predecessors)
    tail_lb: list[int]  # LB(i and successors)


def windows(inst: Instance, c: int, m: int) -> Windows:
    head = [bin_lb(inst.mask_times(inst.all_preds[i] | (1 << i)), c) for i in range(inst.n)]
    tail = [bin_lb(inst.mask_times(inst.all_succs[i] | (1 << i)), c) for i in range(inst.n)]
    return Windows(earliest=head, latest=[m + 1 - t for t in tail], head_lb=head, tail_lb=tail)


@dataclass
class StationBound:
    value: int
    reason: str


def stations_lb(inst: Instance, c: int) -> StationBound:
    """A lower bound on the number of stations for cycle time c (c >= t_max)."""
    best = StationBound(_ceil_div(inst.total, c), "total time / cycle time")
    lb = bin_lb(inst.times, c)
    if lb > best.value:
        best = StationBound(lb, "bin-packing bound on long tasks")
    w = windows(inst, c, 0)
    for i in range(inst.n):
        v = w.head_lb[i] - 1 + w.tail_lb[i]
        if v > best.value:
            best = StationBound(v, "precedence path bound")
    return best


@dataclass
class CycleBound:
    value: int
    reason: str


def cycle_lb(inst: Instance, m: int, upper: int | None = None) -> CycleBound:
    """A lower bound on the cycle time with m stations."""
    t = sorted(inst.times, reverse=True)
    best = CycleBound(inst.tmax, "the longest task")
    v = _ceil_div(inst.total, m)
    if v > best.value:
        best = CycleBound(v, f"total time over {m} stations")
    k = 1
    while k * m + 1 <= len(t):
        v = sum(t[k * m - k: k * m + 1])
        if v > best.value:
            best = CycleBound(v, f"the {k * m + 1} longest tasks on {m} stations")
        k += 1
    hi = upper if upper is not None else max(best.value, inst.total)
    lo = best.value
    if stations_lb(inst, lo).value <= m:
        return best
    if stations_lb(inst, hi).value > m:
        return CycleBound(hi + 1, "bin-packing and precedence bounds")
    while lo < hi:  # smallest c in (lo, hi] with stations_lb(c) <= m
        mid = (lo + hi) // 2
        if stations_lb(inst, mid).value <= m:
            hi = mid
        else:
            lo = mid + 1
    return CycleBound(lo, "bin-packing and precedence bounds")
