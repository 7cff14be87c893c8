"""Agreement with the published optima on small instances of the shared SALBP data set,
and the station-oriented search against CP-SAT and brute force."""

from __future__ import annotations

import csv
import random
from pathlib import Path

import pytest
from test_balance_helpers import assert_plan, min_stations_brute, random_instance

from assemplanner.balance import exact, search
from assemplanner.balance.formats import read_problem
from assemplanner.balance.graph import Instance
from assemplanner.balance.heuristic import Context
from assemplanner.balance.problem import Problem, Task
from assemplanner.balance.solvers import solve

from shared_data import SALBP, needs_shared
needs_data = needs_shared("salbp")

SMALL = ("MERTENS", "BOWMAN8", "JAESCHKE", "JACKSON")


def _rows(path: Path) -> list[dict[str, str]]:
    with open(path, newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


@needs_data
@pytest.mark.parametrize("graph", SMALL)
def test_scholl_salbp1_small_graphs(graph):
    rows = [r for r in _rows(SALBP / "scholl" / "salbp1_optima.csv") if r["instance"] == graph]
    assert rows, f"{graph} has no rows in the table"
    base = read_problem(SALBP / "scholl" / "instances" / f"{graph}.IN2")
    for r in rows:
        sol = solve(base.copy_with(cycle_time=int(r["cycle_time"])), objective="salbp1", time_limit=20, tie_break=False)
        assert sol.status == "optimal", r
        assert sol.value == int(r["optimal_stations"]), r


@needs_data
@pytest.mark.parametrize("graph", SMALL)
def test_scholl_salbp2_small_graphs_match_salbp1_table(graph):
    # The table has no SALBP-2 rows for these graphs; its SALBP-1 rows still pin the optimum:
    # with m* stations at cycle time c, the SALBP-2 optimum for m* is at most c, and with
    # the smallest c listed for m*, feasibility at c' < c is checked by brute force.
    rows = [r for r in _rows(SALBP / "scholl" / "salbp1_optima.csv") if r["instance"] == graph]
    base = read_problem(SALBP / "scholl" / "instances" / f"{graph}.IN2")
    times = [int(t.time) for t in base.tasks]
    prec = [(int(a), int(b)) for a, b in base.precedence]
    for m in sorted({int(r["optimal_stations"]) for r in rows})[:2]:
        sol = solve(base.copy_with(stations=m), time_limit=20, tie_break=False)
        assert sol.status == "optimal"
        c = int(sol.value)
        assert min_stations_brute(times, prec, c) <= m
        assert c == max(times) or min_stations_brute(times, prec, c - 1) > m


@needs_data
def test_scholl_salbp2_sample():
    rows = [r for r in _rows(SALBP / "scholl" / "salbp2_optima.csv") if r["instance"] in ("BUXEY", "SAWYER30", "LUTZ1")][::3]
    assert rows
    for r in rows:
        base = read_problem(SALBP / "scholl" / "instances" / f"{r['instance']}.IN2")
        sol = solve(base.copy_with(stations=int(r["stations"])), time_limit=30, tie_break=False)
        if sol.status == "optimal":
            assert sol.value == int(r["optimal_cycle_time"]), r
        else:  # never a wrong bound
            assert sol.lower_bound <= int(r["optimal_cycle_time"]) <= sol.value


@needs_data
def test_otto_n20_sample():
    rows = {r["instance"]: r for r in _rows(SALBP / "otto2013" / "salbp1_optima.csv") if r["n"] == "20"}
    for k in (1, 50, 97, 200, 333, 525):
        r = rows[f"instance_n=20_{k}"]
        sol = solve(read_problem(SALBP / "otto2013" / r["file"]), objective="salbp1", time_limit=20, tie_break=False)
        if r["optimal_stations"]:
            assert sol.status == "optimal"
            assert sol.value == int(r["optimal_stations"])
        else:
            assert int(r["lower_bound"]) <= sol.value <= int(r["upper_bound"]) or sol.status != "optimal"


ENGINES = [pytest.param("compiled", marks=pytest.mark.skipif(search._bbr is None, reason="the C search core was not built")),
           "python"]


@pytest.mark.parametrize("engine", ENGINES)
@pytest.mark.parametrize("seed", range(8))
def test_search_agrees_with_cp_sat_and_brute_force(seed, engine):
    rng = random.Random(seed)
    n = 10
    times = [rng.randint(1, 12) for _ in range(n)]
    prec = [(i, j) for i in range(1, n + 1) for j in range(i + 1, n + 1) if rng.random() < 0.2]
    p = Problem(tasks=[Task(str(i + 1), t) for i, t in enumerate(times)], precedence=[(str(a), str(b)) for a, b in prec])
    inst = Instance.from_problem(p)
    c = max(times) + rng.randint(0, 8)
    best = min_stations_brute(times, prec, c)
    ctx = Context.build(p)
    for m in (best - 1, best):
        if m < 1:
            continue
        status, plan = search.feasible(inst, c, m, time_limit=30, engine=engine)
        cp = exact.feasible(ctx, c, m, False, 30, 1, portfolio=False)
        expected = "feasible" if m >= best else "infeasible"
        assert status == expected
        assert cp.status == expected
        if plan is not None:
            assert sorted(i for st in plan for i in st) == list(range(n))
            assert all(sum(times[i] for i in st) <= c for st in plan)
            where = {i: k for k, st in enumerate(plan) for i in st}
            assert all(where[a - 1] <= where[b - 1] for a, b in prec)


@pytest.mark.skipif(search._bbr is None, reason="the C search core was not built")
@pytest.mark.parametrize("seed", range(12))
def test_compiled_and_python_search_agree(seed):
    """Both engines are complete, so they must give the same answer at every (c, m) near
    the optimum; the compiled one prunes more (dominance, sink stations, L2), which must
    never cost a solution."""
    rng = random.Random(1000 + seed)
    inst = random_instance(rng, rng.randint(14, 24), rng.choice([0.05, 0.15, 0.3]))
    c = inst.tmax + rng.randint(0, 25)
    lb = -(-inst.total // c)
    for m in (lb, lb + 1, lb + 2):
        fast, plan = search.feasible(inst, c, m, time_limit=60, engine="compiled")
        slow, _ = search.feasible(inst, c, m, time_limit=60, engine="python")
        assert fast == slow, (seed, c, m)
        assert fast in ("feasible", "infeasible")
        if plan is not None:
            assert_plan(inst, plan, c, m)


@pytest.mark.skipif(search._bbr is None, reason="the C search core was not built")
def test_compiled_core_rejects_bad_input():
    times, preds = [3, 4, 5], [[], [0], [1]]
    with pytest.raises(ValueError, match="topological"):
        search._bbr.feasible(times, preds, [2, 1, 0], 10, 2, 1.0)
    with pytest.raises(ValueError, match="permutation"):
        search._bbr.feasible(times, preds, [0, 0, 1], 10, 2, 1.0)
    with pytest.raises(ValueError, match="same length"):
        search._bbr.feasible(times, preds[:2], [0, 1, 2], 10, 2, 1.0)
    with pytest.raises(ValueError, match="32-bit range"):
        search._bbr.feasible([3, 2**31, 5], preds, [0, 1, 2], 10, 2, 1.0)
    with pytest.raises(ValueError, match="positive"):
        search._bbr.feasible(times, preds, [0, 1, 2], 0, 2, 1.0)
    assert search._bbr.feasible(times, preds, [0, 1, 2], 12, 1, 1.0)[:2] == (1, [[0, 1, 2]])
    assert search._bbr.feasible(times, preds, [0, 1, 2], 11, 1, 1.0)[0] == 0
    assert search._bbr.feasible([], [], [], 5, 0, 1.0)[:2] == (1, [])


@needs_data
@pytest.mark.skipif(search._bbr is None, reason="the C search core was not built")
def test_compiled_core_stops_when_flagged():
    """The exact solver races CP-SAT and sets the flag when CP-SAT answers first; a search
    that needs more than a few thousand nodes (WEE-MAG at c = 49 on its bound, 31 stations,
    is infeasible only by a long proof) must then answer 'unknown', not 'infeasible'."""
    inst = Instance.from_problem(read_problem(SALBP / "scholl" / "instances" / "WEE-MAG.IN2"))
    flag = bytearray(b"\x01")
    assert search.feasible(inst, 49, 31, time_limit=60, stop=flag, engine="compiled") == ("unknown", None)
    assert search.feasible(inst, 49, 31, time_limit=60, node_limit=5000, engine="compiled") == ("unknown", None)
