"""Helpers for the balance tests (the valve case, an independent brute-force optimum, random
instances, a plan check) and their own check."""

from __future__ import annotations

import random
from itertools import combinations

from assemplanner.balance.graph import Instance
from assemplanner.balance.problem import Problem, Task

VALVE_TIMES = [124, 82, 71, 94, 72, 67, 78, 102, 138, 102, 147, 58]
# Paper Table 2: 2 after 1; 3 after 12; 5 after 3 and 4; 6, 7 after 5; 9 after 8; 11 after 9, 10; 12 after 11.
VALVE_TABLE2 = [(1, 2), (12, 3), (3, 5), (4, 5), (5, 6), (5, 7), (8, 9), (9, 11), (10, 11), (11, 12)]


def valve_problem(**kw):

    tasks = [Task(id=str(i + 1), time=t) for i, t in enumerate(VALVE_TIMES)]
    return Problem(tasks=tasks, precedence=[(str(a), str(b)) for a, b in VALVE_TABLE2], **kw)


def min_stations_brute(times: list[int], prec: list[tuple[int, int]], c: int) -> int:
    """Fewest stations with loads <= c, by breadth-first search over precedence-closed task sets.

    Independent of the package: stations are filled one after another, each with any set of
    tasks whose predecessors are already placed (on earlier stations or the same one).
    """
    n = len(times)
    preds = [0] * n
    for a, b in prec:
        preds[b - 1] |= 1 << (a - 1)
    full = (1 << n) - 1
    frontier = {0}
    seen = {0}
    k = 0
    while frontier:
        if full in frontier:
            return k
        k += 1
        nxt = set()
        for done in frontier:
            rest = [i for i in range(n) if not done >> i & 1]
            for r in range(1, len(rest) + 1):
                for combo in combinations(rest, r):
                    if sum(times[i] for i in combo) > c:
                        continue
                    mask = done
                    for i in combo:
                        mask |= 1 << i
                    # closed: every task's predecessors are in `mask`
                    if all(preds[i] & ~mask == 0 for i in combo) and mask not in seen:
                        seen.add(mask)
                        nxt.add(mask)
        frontier = nxt
    raise ValueError("no plan")


def min_cycle_brute(times: list[int], prec: list[tuple[int, int]], m: int) -> int:
    c = max(times)
    while min_stations_brute(times, prec, c) > m:
        c += 1
    return c


def random_instance(rng: random.Random, n: int, density: float) -> Instance:
    times = [rng.choice([rng.randint(1, 5), rng.randint(5, 30)]) for _ in range(n)]
    prec = [(i, j) for i in range(n) for j in range(i + 1, n) if rng.random() < density]
    perm = list(range(n))
    rng.shuffle(perm)  # task numbering unrelated to the topological order
    p = Problem(tasks=[Task(f"t{perm[i]}", times[i]) for i in range(n)],
                precedence=[(f"t{perm[a]}", f"t{perm[b]}") for a, b in prec])
    return Instance.from_problem(p)


def assert_plan(inst: Instance, plan: list[list[int]], c: int, m: int) -> None:
    assert len([st for st in plan if st]) <= m
    assert sorted(i for st in plan for i in st) == list(range(inst.n))
    assert all(sum(inst.times[i] for i in st) <= c for st in plan)
    where = {i: k for k, st in enumerate(plan) for i in st}
    assert all(where[a] <= where[b] for a in range(inst.n) for b in inst.succs[a])


def test_brute_force_reference_on_hand_cases():
    # chain 1 -> 2 -> 3 with times 4, 4, 4 at c = 8: {1, 2}, {3}
    assert min_stations_brute([4, 4, 4], [(1, 2), (2, 3)], 8) == 2
    # no precedence, times 5, 5, 3, 3 at c = 8: two stations
    assert min_stations_brute([5, 5, 3, 3], [], 8) == 2
    assert min_stations_brute([5, 5, 3, 3], [], 7) == 3
    assert min_cycle_brute([5, 5, 3, 3], [], 2) == 8
    # a chain 5 -> 1 -> 5 on two stations: the 1 s task joins one of the 5 s tasks
    assert min_cycle_brute([5, 1, 5], [(1, 2), (2, 3)], 2) == 6
