"""The tabu search that finds tight plans for the exact solver: both engines, against the
complete search's optima; it never returns a wrong plan and never claims one it lacks."""

from __future__ import annotations

import random

import pytest
from test_balance_helpers import assert_plan, random_instance

from assemplanner.balance import exact, search, tabu

ENGINES = [pytest.param("compiled", marks=pytest.mark.skipif(tabu._tabu is None, reason="the C tabu core was not built")),
           "python"]


def _tight_case(seed: int):
    """A random line, m stations, its optimal cycle time c* (by the complete search) and a
    plan at a few units above c*: the tabu search's job in the exact solver."""
    rng = random.Random(500 + seed)
    inst = random_instance(rng, rng.randint(14, 24), rng.choice([0.05, 0.15, 0.3]))
    m = rng.randint(3, 5)
    c = max(inst.tmax, -(-inst.total // m))
    while search.feasible(inst, c, m, time_limit=60)[0] != "feasible":
        c += 1
    loose = None
    for extra in range(3, 40):
        status, loose = search.feasible(inst, c + extra, m, time_limit=60, strategy="lazy")
        if max(sum(inst.times[i] for i in st) for st in loose) > c:
            break
    return inst, m, c, loose


@pytest.mark.parametrize("engine", ENGINES)
@pytest.mark.parametrize("seed", range(10))
def test_tabu_reaches_the_optimum_from_a_looser_plan(seed, engine):
    inst, m, c, loose = _tight_case(seed)
    assert max(sum(inst.times[i] for i in st) for st in loose) > c  # there is something to find
    plan = tabu.search(inst, c, m, loose, time_limit=20, engine=engine)
    assert plan is not None, (seed, c, m)
    assert len(plan) == m
    assert_plan(inst, plan, c, m)


@pytest.mark.parametrize("engine", ENGINES)
@pytest.mark.parametrize("seed", range(4))
def test_tabu_finds_nothing_below_the_optimum(seed, engine):
    inst, m, c, loose = _tight_case(seed)
    if c == inst.tmax or inst.total > m * (c - 1):
        assert tabu.search(inst, c - 1, m, loose, time_limit=0.2, engine=engine) is None  # refused at once
        return
    assert search.feasible(inst, c - 1, m, time_limit=60)[0] == "infeasible"
    assert tabu.search(inst, c - 1, m, loose, time_limit=0.3, engine=engine) is None


def test_a_line_too_large_for_the_tables_is_skipped_not_an_error(monkeypatch):
    inst, m, c, loose = _tight_case(0)
    monkeypatch.setattr(tabu, "MAX_TASKS_TIMES_STATIONS", inst.n * m - 1)
    assert tabu.search(inst, c, m, loose, time_limit=5) is None


def test_start_stations_merge_the_lightest_neighbours_and_pad():
    inst = random_instance(random.Random(3), 6, 0.0)
    t = inst.times
    plan = [[0], [1], [2], [3, 4], [5]]
    loads = [t[0], t[1], t[2], t[3] + t[4], t[5]]
    k = min(range(4), key=lambda q: loads[q] + loads[q + 1])
    merged = tabu.start_stations(inst, plan, 4)
    assert max(merged) == 3
    assert merged[plan[k][0]] == merged[plan[k + 1][0]] == k
    assert tabu.start_stations(inst, plan, 7) == [0, 1, 2, 3, 3, 4]


@pytest.mark.skipif(tabu._tabu is None, reason="the C tabu core was not built")
def test_compiled_tabu_rejects_bad_input_and_stops_when_flagged():
    times, preds = [3, 4, 5], [[], [0], [1]]
    core = tabu._tabu
    with pytest.raises(ValueError, match="break precedence"):
        core.search(times, preds, 2, 10, [1, 0, 1], 1.0)
    with pytest.raises(ValueError, match="out of range"):
        core.search(times, preds, 2, 10, [0, 0, 2], 1.0)
    with pytest.raises(ValueError, match="out of range"):
        core.search(times, [[], [5], [1]], 2, 10, [0, 0, 1], 1.0)
    with pytest.raises(ValueError, match="same length"):
        core.search(times, preds[:2], 2, 10, [0, 0, 1], 1.0)
    with pytest.raises(ValueError, match="positive"):
        core.search(times, preds, 0, 10, [0, 0, 0], 1.0)
    with pytest.raises(ValueError, match="32-bit range"):
        core.search([3, 2**31, 5], preds, 2, 10, [0, 0, 1], 1.0)
    with pytest.raises(MemoryError, match="tasks times stations"):
        core.search([1], [[]], tabu.MAX_TASKS_TIMES_STATIONS + 1, 10, [0], 1.0)
    overload, stations, _ = core.search(times, preds, 2, 7, [0, 0, 0], 1.0)
    assert overload == 0 and stations == [0, 0, 1]
    # Impossible (each of 3 tasks alone exceeds c = 2 on 3 stations): only the flag or the
    # time limit ends it, with the best overload reached and a state that keeps precedence.
    overload, stations, _ = core.search(times, preds, 3, 2, [0, 0, 0], 30.0, stop=bytearray(b"\x01"))
    assert overload > 0 and stations[0] <= stations[1] <= stations[2]


def test_rotation_boosts_the_last_decisive_search_variant_after_the_tabu_search():
    rot = exact.Rotation()
    assert rot.order(True) == [(False, "tabu", 1.0)] + rot.variants
    assert rot.order(False) == rot.variants
    rot.decided(True, "lazy")
    rot.decided(False, "tabu")  # the tabu search proves nothing: it is not remembered
    tabu_first, boosted, *rest = rot.order(True)
    assert tabu_first == (False, "tabu", 1.0)
    assert boosted == (True, "lazy", 3.0)
    assert (True, "lazy", 1.0) not in rest and len(rest) == len(rot.variants) - 1
    assert rot.order(False)[0] == (True, "lazy", 3.0)


def test_rotation_computes_each_lines_priority_orders_once():
    inst = random_instance(random.Random(11), 18, 0.15)
    rot = exact.Rotation()
    first = rot.lines(inst)
    assert rot.lines(inst) is first
    line, rev, fwd, bwd = first
    assert line is inst and fwd == search.priority_order(inst) and bwd == search.priority_order(rev)
    other = random_instance(random.Random(12), 10, 0.1)
    assert rot.lines(other)[0] is other  # a new line gets its own
