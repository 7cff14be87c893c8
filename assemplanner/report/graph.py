"""A small layered ("Sugiyama") layout of the precedence graph: layers, order, coordinates.

Why our own and not graphviz: `dot` is a system binary (a pip install cannot bring it, and
the page must be built offline on any machine the package installs on), and the layout a
precedence graph needs is the textbook one (Sugiyama, Tagawa and Toda 1981), which fits in
this module and is deterministic, so tests can check it.

1. Layers: longest path from the sources (a step sits one layer right of its latest
   predecessor), so every edge points from left to right; a step without predecessors then
   moves right to just before its earliest successor.
2. An edge that spans several layers gets a dummy node in each layer it crosses, so edges
   bend around nodes instead of crossing them.
3. Order within a layer: barycentre sweeps, alternately left to right and right to left,
   keeping the order with the fewest crossings seen (Sugiyama et al. 1981; the crossing
   count is the inversion count of the edges between two adjacent layers).
4. Coordinates: each node wants the mean position of its neighbours; the positions that keep
   the order, keep nodes `gap` apart and are closest to those wishes (least squares) are an
   isotonic regression, solved by pool-adjacent-violators. A few rounds in both directions.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Hashable, Sequence

SWEEPS = 12
ROUNDS = 6


@dataclass
class Layout:
    layer: dict[Hashable, int]  # real node -> layer (0 = sources)
    pos: dict[Hashable, float]  # real node -> position across its layer (0 = top), in units of `gap`
    edges: list[tuple[Hashable, Hashable, list[tuple[int, float]]]] = field(default_factory=list)
    # each edge: (source, target, [(layer, position) of the dummy nodes it passes])
    layers: int = 0
    crossings: int = 0


def _layers(nodes: Sequence[Hashable], preds: dict[Hashable, list[Hashable]]) -> dict[Hashable, int]:
    """Longest-path layering in topological order (Kahn); a cycle is a ValueError."""
    succ: dict[Hashable, list[Hashable]] = {n: [] for n in nodes}
    waiting = {n: len(preds.get(n, ())) for n in nodes}
    for n in nodes:
        for p in preds.get(n, ()):
            succ[p].append(n)
    layer = {n: 0 for n in nodes}
    ready = [n for n in nodes if waiting[n] == 0]
    done = 0
    while ready:
        n = ready.pop(0)
        done += 1
        for m in succ[n]:
            layer[m] = max(layer[m], layer[n] + 1)
            waiting[m] -= 1
            if waiting[m] == 0:
                ready.append(m)
    if done < len(nodes):
        stuck = next(n for n in nodes if waiting[n] > 0)
        raise ValueError(f"the precedence graph has a cycle through {stuck!r}")
    # A step nothing precedes sits just left of its earliest successor, not in the first
    # column with a long edge to the far right (a part prepared apart, like a sub-assembly).
    for n in nodes:
        if not preds.get(n) and succ[n]:
            layer[n] = min(layer[m] for m in succ[n]) - 1
    return layer


def _crossings(upper: list, lower_pos: dict, up_pos: dict, down: dict) -> int:
    pairs = sorted((up_pos[u], lower_pos[v]) for u in upper for v in down.get(u, ()))
    count = 0
    seen: list[float] = []
    import bisect

    for _, b in pairs:
        # edges already seen with a larger lower position cross this one
        i = bisect.bisect_right(seen, b)
        count += len(seen) - i
        bisect.insort(seen, b)
    return count


def _isotonic(wish: list[float], gap: list[float]) -> list[float]:
    """Positions p_i >= p_{i-1} + gap_i closest (least squares) to `wish`."""
    offsets = [0.0]
    for g in gap[1:]:
        offsets.append(offsets[-1] + g)
    values = [w - o for w, o in zip(wish, offsets)]
    blocks: list[list[float]] = []  # [sum, count]
    for v in values:
        blocks.append([v, 1.0])
        while len(blocks) > 1 and blocks[-2][0] / blocks[-2][1] > blocks[-1][0] / blocks[-1][1]:
            s, c = blocks.pop()
            blocks[-1][0] += s
            blocks[-1][1] += c
    fitted: list[float] = []
    for s, c in blocks:
        fitted.extend([s / c] * int(c))
    return [f + o for f, o in zip(fitted, offsets)]


def layered_layout(nodes: Sequence[Hashable], edges: Sequence[tuple[Hashable, Hashable]],
                   dummy_gap: float = 0.4) -> Layout:
    """Lay out a DAG left to right. Positions are in units of one node's slot (1.0 apart)."""
    nodes = list(dict.fromkeys(nodes))
    known = set(nodes)
    edges = [(a, b) for a, b in dict.fromkeys(edges) if a in known and b in known and a != b]
    preds: dict[Hashable, list[Hashable]] = {n: [] for n in nodes}
    for a, b in edges:
        preds[b].append(a)
    layer = _layers(nodes, preds)
    depth = 1 + max(layer.values(), default=-1)

    # Dummy nodes: ("~", edge number, layer).
    rank: list[list[Hashable]] = [[] for _ in range(depth)]
    for n in nodes:
        rank[layer[n]].append(n)
    down: dict[Hashable, list[Hashable]] = {}
    up: dict[Hashable, list[Hashable]] = {}
    chains: list[list[Hashable]] = []
    dummies: set[Hashable] = set()
    for e, (a, b) in enumerate(edges):
        chain = [a]
        for L in range(layer[a] + 1, layer[b]):
            d = ("~", e, L)
            dummies.add(d)
            rank[L].append(d)
            chain.append(d)
        chain.append(b)
        chains.append(chain)
        for u, v in zip(chain, chain[1:]):
            down.setdefault(u, []).append(v)
            up.setdefault(v, []).append(u)

    def positions(order: list[list[Hashable]]) -> dict[Hashable, int]:
        return {n: i for level in order for i, n in enumerate(level)}

    def total_crossings(order: list[list[Hashable]]) -> int:
        pos = positions(order)
        return sum(_crossings(order[L], pos, pos, down) for L in range(len(order) - 1))

    order = [list(level) for level in rank]
    best = [list(level) for level in order]
    best_count = total_crossings(order)
    for sweep in range(SWEEPS):
        if best_count == 0:
            break
        pos = positions(order)
        rng = range(1, depth) if sweep % 2 == 0 else range(depth - 2, -1, -1)
        neighbours = up if sweep % 2 == 0 else down
        for L in rng:
            def key(n: Hashable, _pos=pos) -> tuple[float, int]:
                ns = neighbours.get(n, ())
                bary = sum(_pos[m] for m in ns) / len(ns) if ns else _pos[n]
                return (bary, _pos[n])

            order[L].sort(key=key)
            for i, n in enumerate(order[L]):
                pos[n] = i
        count = total_crossings(order)
        if count < best_count:
            best_count = count
            best = [list(level) for level in order]
    order = best

    def gap(a: Hashable, b: Hashable) -> float:
        """Distance between neighbours in a layer: a node's slot, less where dummies meet."""
        if a in dummies and b in dummies:
            return dummy_gap
        if a in dummies or b in dummies:
            return (1.0 + dummy_gap) / 2
        return 1.0

    # Coordinates.
    coord: dict[Hashable, float] = {}
    for level in order:
        y = 0.0
        for i, n in enumerate(level):
            if i:
                y += gap(level[i - 1], n)
            coord[n] = y
    for r in range(ROUNDS):
        rng = range(depth) if r % 2 == 0 else range(depth - 1, -1, -1)
        for L in rng:
            level = order[L]
            if not level:
                continue
            wish = []
            for n in level:
                ns = up.get(n, []) + down.get(n, [])
                wish.append(sum(coord[m] for m in ns) / len(ns) if ns else coord[n])
            gaps = [0.0] + [gap(a, b) for a, b in zip(level, level[1:])]
            for n, y in zip(level, _isotonic(wish, gaps)):
                coord[n] = y
    low = min(coord.values(), default=0.0)
    for n in coord:
        coord[n] -= low

    out = Layout(layer=dict(layer), pos={n: coord[n] for n in nodes}, layers=depth, crossings=best_count)
    for (a, b), chain in zip(edges, chains):
        out.edges.append((a, b, [(d[2], coord[d]) for d in chain[1:-1]]))
    return out
