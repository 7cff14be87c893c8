"""Side constraints in index form, and the contraction of must-share groups into units.

Tasks that must share a station are merged into one unit, together with every task that
lies on a precedence path between two members (station(a) <= station(x) <= station(b) =
station(a) forces it onto the same station). The heuristic and local search work on units;
the exact model works on tasks and states the rules directly.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from assemplanner.balance.graph import Instance
from assemplanner.balance.problem import Problem
from assemplanner.errors import CheckFailed


@dataclass
class Side:
    tools: list[frozenset[str]]  # tools per task
    tool_order: list[tuple[str, ...]]  # tools per task, as listed
    copies: dict[str, int] = field(default_factory=dict)
    station_tools: dict[int, frozenset[str]] = field(default_factory=dict)
    max_tools: int | None = None
    conflicts: list[set[int]] = field(default_factory=list)  # must-not-share partners per task
    share_groups: list[list[int]] = field(default_factory=list)

    @classmethod
    def from_problem(cls, problem: Problem) -> "Side":
        idx = problem.index()
        conflicts: list[set[int]] = [set() for _ in range(problem.n)]
        for group in problem.must_not_share:
            ids = [idx[t] for t in group]
            for a in ids:
                for b in ids:
                    if a != b:
                        conflicts[a].add(b)
        return cls(
            tools=[frozenset(t.tools) for t in problem.tasks],
            tool_order=[tuple(t.tools) for t in problem.tasks],
            copies=dict(problem.tool_copies),
            station_tools={k: frozenset(v) for k, v in problem.station_tools.items()},
            max_tools=problem.max_tools_per_station,
            conflicts=conflicts,
            share_groups=[[idx[t] for t in g] for g in problem.must_share],
        )

    @property
    def trivial(self) -> bool:
        return not (self.copies or self.station_tools or self.max_tools is not None
                    or any(self.conflicts) or self.share_groups)


@dataclass
class Units:
    members: list[list[int]]  # tasks per unit, in a topological order
    of_task: list[int]
    inst: Instance  # the contracted graph (unit times, unit precedence)
    tools: list[frozenset[str]]
    conflicts: list[set[int]]


def make_units(inst: Instance, side: Side, ids: list[str]) -> Units:
    n = inst.n
    parent = list(range(n))

    def find(x: int) -> int:
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    def union(a: int, b: int) -> None:
        ra, rb = find(a), find(b)
        if ra != rb:
            parent[max(ra, rb)] = min(ra, rb)

    for g in side.share_groups:
        for x in g[1:]:
            union(g[0], x)
    # Close each group under "on a path between two members", until nothing changes.
    changed = True
    while changed:
        changed = False
        groups: dict[int, int] = {}
        for i in range(n):
            groups[find(i)] = groups.get(find(i), 0) | (1 << i)
        for root, mask in groups.items():
            if mask & (mask - 1) == 0:
                continue
            succ_union = 0
            pred_union = 0
            m = mask
            while m:
                low = m & -m
                i = low.bit_length() - 1
                succ_union |= inst.all_succs[i]
                pred_union |= inst.all_preds[i]
                m ^= low
            between = succ_union & pred_union & ~mask
            while between:
                low = between & -between
                union(root, low.bit_length() - 1)
                between ^= low
                changed = True
    roots = sorted({find(i) for i in range(n)})
    unit_of_root = {r: k for k, r in enumerate(roots)}
    of_task = [unit_of_root[find(i)] for i in range(n)]
    topo_pos = {t: k for k, t in enumerate(inst.topo)}
    members: list[list[int]] = [[] for _ in roots]
    for i in range(n):
        members[of_task[i]].append(i)
    for mem in members:
        mem.sort(key=topo_pos.__getitem__)
    u = len(roots)
    preds: list[set[int]] = [set() for _ in range(u)]
    succs: list[set[int]] = [set() for _ in range(u)]
    for j in range(n):
        for i in inst.preds[j]:
            a, b = of_task[i], of_task[j]
            if a != b:
                preds[b].add(a)
                succs[a].add(b)
    uinst = Instance(
        times=[sum(inst.times[i] for i in mem) for mem in members],
        preds=[sorted(p) for p in preds],
        succs=[sorted(s) for s in succs],
        scale=inst.scale,
    )
    tools = [frozenset().union(*(side.tools[i] for i in mem)) for mem in members]
    conflicts: list[set[int]] = [set() for _ in range(u)]
    for i in range(n):
        for j in side.conflicts[i]:
            a, b = of_task[i], of_task[j]
            if a == b:
                raise CheckFailed(
                    f"tasks {ids[i]} and {ids[j]} must not share a station, but the must-share rules "
                    "and the precedence between them put them on one station"
                )
            conflicts[a].add(b)
    return Units(members=members, of_task=of_task, inst=uinst, tools=tools, conflicts=conflicts)
