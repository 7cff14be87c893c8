"""The integer view of a problem that every solver shares: times, precedence graph, closures.

Tasks are renumbered 0..n-1 in the problem's order; times are scaled to integers
(`Problem.scale`). Transitive predecessor/successor sets are Python int bitmasks because
the bounds (head/tail time sums, Scholl & Klein 1997) and the heuristics test them often.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

from assemplanner.balance.problem import Problem


@dataclass
class Instance:
    times: list[int]
    preds: list[list[int]]  # direct predecessors
    succs: list[list[int]]  # direct successors
    scale: int = 1

    @classmethod
    def from_problem(cls, problem: Problem) -> "Instance":
        s = problem.scale()
        idx = problem.index()
        n = problem.n
        preds: list[list[int]] = [[] for _ in range(n)]
        succs: list[list[int]] = [[] for _ in range(n)]
        for a, b in set(problem.precedence):
            i, j = idx[a], idx[b]
            preds[j].append(i)
            succs[i].append(j)
        for lst in preds + succs:
            lst.sort()
        return cls(times=[int(round(t.time * s)) for t in problem.tasks], preds=preds, succs=succs, scale=s)

    @property
    def n(self) -> int:
        return len(self.times)

    @cached_property
    def total(self) -> int:
        return sum(self.times)

    @cached_property
    def tmax(self) -> int:
        return max(self.times) if self.times else 0

    @cached_property
    def topo(self) -> list[int]:
        indeg = [len(p) for p in self.preds]
        order = [i for i in range(self.n) if indeg[i] == 0]
        k = 0
        while k < len(order):
            i = order[k]
            k += 1
            for j in self.succs[i]:
                indeg[j] -= 1
                if indeg[j] == 0:
                    order.append(j)
        return order

    @cached_property
    def topo_index(self) -> dict[int, int]:
        """Each task's position in `topo` (computed once: sequencing asks it per station)."""
        return {x: p for p, x in enumerate(self.topo)}

    @cached_property
    def all_preds(self) -> list[int]:
        """Bitmask of transitive predecessors of each task."""
        masks = [0] * self.n
        for i in self.topo:
            m = 0
            for p in self.preds[i]:
                m |= masks[p] | (1 << p)
            masks[i] = m
        return masks

    @cached_property
    def all_succs(self) -> list[int]:
        masks = [0] * self.n
        for i in reversed(self.topo):
            m = 0
            for s in self.succs[i]:
                m |= masks[s] | (1 << s)
            masks[i] = m
        return masks

    def mask_sum(self, mask: int) -> int:
        total = 0
        t = self.times
        while mask:
            low = mask & -mask
            total += t[low.bit_length() - 1]
            mask ^= low
        return total

    def mask_times(self, mask: int) -> list[int]:
        out = []
        t = self.times
        while mask:
            low = mask & -mask
            out.append(t[low.bit_length() - 1])
            mask ^= low
        return out

    @cached_property
    def head(self) -> list[int]:
        """t_i plus the time of all transitive predecessors."""
        return [self.times[i] + self.mask_sum(self.all_preds[i]) for i in range(self.n)]

    @cached_property
    def tail(self) -> list[int]:
        """t_i plus the time of all transitive successors."""
        return [self.times[i] + self.mask_sum(self.all_succs[i]) for i in range(self.n)]

    @cached_property
    def positional_weight(self) -> list[int]:
        return self.tail

    def reversed(self) -> "Instance":
        return Instance(times=list(self.times), preds=[list(s) for s in self.succs], succs=[list(p) for p in self.preds], scale=self.scale)
