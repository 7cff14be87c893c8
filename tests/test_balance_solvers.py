"""Real solves: each objective, every constraint kind, infeasible inputs, tie-breakers, the registry."""

from __future__ import annotations

import random

import pytest
from test_balance_helpers import VALVE_TABLE2, VALVE_TIMES, min_cycle_brute, min_stations_brute, valve_problem

from assemplanner.balance import solvers
from assemplanner.balance.formats import read_problem
from assemplanner.balance.problem import Problem, Task
from assemplanner.balance.solvers import make_solution, solve
from assemplanner.errors import CheckFailed, InputError

from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def four(times, tools=None, **kw) -> Problem:
    tools = tools or [[] for _ in times]
    tasks = [Task(id=k, time=t, tools=tl) for k, t, tl in zip("abcd", times, tools)]
    return Problem(tasks=tasks, **kw)


# ---------------------------------------------------------------------------- the valve case

def test_valve_table2_optimum_is_proven_and_correct():
    sol = solve(valve_problem(stations=5, cycle_time=250), solver="exact", time_limit=30)
    assert sol.status == "optimal"
    assert sol.objective == "salbp2"
    # an independent breadth-first search agrees: 239 s needs 6 stations, 240 s fits 5
    assert min_stations_brute(VALVE_TIMES, VALVE_TABLE2, 239) == 6
    assert min_stations_brute(VALVE_TIMES, VALVE_TABLE2, 240) == 5
    assert sol.cycle_time == 240
    assert sol.lower_bound == 240 and sol.gap == 0
    assert round(sol.metrics["LBR"], 4) == round(1135 / 1200, 4)
    assert sol.metrics["NWU"] == 5


def test_valve_dataset_precedence_optimum():
    p = read_problem(REPO / "benchmarks" / "data" / "valve" / "valve_dataset_json.json")
    sol = solve(p, solver="exact", time_limit=30)
    prec = [(int(a), int(b)) for a, b in p.precedence]
    assert sol.status == "optimal"
    assert sol.cycle_time == min_cycle_brute(VALVE_TIMES, prec, 5)


def test_valve_heuristic_is_valid_and_not_better_than_optimum():
    sol = solve(valve_problem(stations=5, cycle_time=250), solver="heuristic", time_limit=5)
    assert sol.cycle_time >= 240
    assert sol.status in ("feasible", "optimal")
    assert sol.status != "optimal" or sol.cycle_time == 240


def test_valve_salbp1():
    p = valve_problem(cycle_time=250)
    sol = solve(p, objective="salbp1", solver="exact", time_limit=30)
    assert sol.status == "optimal"
    assert sol.value == min_stations_brute(VALVE_TIMES, VALVE_TABLE2, 250)
    assert sol.metrics["CT"] <= 250


# ---------------------------------------------------------------------------- random agreement with brute force

def random_instance(rng: random.Random, n: int) -> tuple[list[int], list[tuple[int, int]]]:
    times = [rng.randint(1, 20) for _ in range(n)]
    prec = [(i, j) for i in range(1, n + 1) for j in range(i + 1, n + 1) if rng.random() < 0.25]
    return times, prec


def as_problem(times, prec, **kw) -> Problem:
    return Problem(tasks=[Task(str(i + 1), t) for i, t in enumerate(times)], precedence=[(str(a), str(b)) for a, b in prec], **kw)


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("solver", ["exact", "heuristic"])
def test_random_salbp1_against_brute_force(seed, solver):
    rng = random.Random(seed)
    times, prec = random_instance(rng, 9)
    c = max(times) + rng.randint(0, 15)
    best = min_stations_brute(times, prec, c)
    sol = solve(as_problem(times, prec, cycle_time=c), objective="salbp1", solver=solver, time_limit=20)
    assert sol.value >= best
    if solver == "exact":
        assert sol.status == "optimal" and sol.value == best
    if sol.status == "optimal":
        assert sol.value == best


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("solver", ["exact", "heuristic"])
def test_random_salbp2_against_brute_force(seed, solver):
    rng = random.Random(100 + seed)
    times, prec = random_instance(rng, 9)
    m = rng.randint(2, 4)
    best = min_cycle_brute(times, prec, m)
    sol = solve(as_problem(times, prec, stations=m), solver=solver, time_limit=20)
    assert sol.value >= best
    assert len(sol.stations) == m
    if solver == "exact":
        assert sol.status == "optimal" and sol.value == best
    if sol.status == "optimal":
        assert sol.value == best


# ---------------------------------------------------------------------------- constraint kinds

@pytest.mark.parametrize("solver", ["exact", "heuristic"])
def test_tool_copies(solver):
    base = four([6, 6, 4, 4], [["press"], ["press"], [], []], stations=2)
    assert solve(base, solver="exact").cycle_time == 10
    sol = solve(base.copy_with(tool_copies={"press": 1}), solver=solver)
    assert sol.cycle_time == 12
    st = sol.assignment()
    assert st["a"] == st["b"]


@pytest.mark.parametrize("solver", ["exact", "heuristic"])
def test_station_tools(solver):
    p = four([5, 3, 4, 1], [["press"], [], [], []], precedence=[("a", "b")], stations=2)
    free = solve(p, solver="exact")
    sol = solve(p.copy_with(station_tools={1: ["screwdriver"]}), solver=solver)
    assert sol.assignment()["a"] == 2 and sol.assignment()["b"] == 2
    assert sol.cycle_time >= free.cycle_time
    if solver == "exact":
        assert free.cycle_time == 7  # {a, d}, {b, c}
        assert sol.cycle_time == 8  # a, and so b, on station 2: {c, d}, {a, b}


@pytest.mark.parametrize("solver", ["exact", "heuristic"])
def test_max_tools_per_station(solver):
    p = four([6, 6, 4, 4], [["x"], ["x"], ["y"], ["y"]], stations=2)
    assert solve(p, solver="exact").cycle_time == 10
    sol = solve(p.copy_with(max_tools_per_station=1), solver=solver)
    assert sol.cycle_time == 12
    assert all(len(s.tools) <= 1 for s in sol.stations)


@pytest.mark.parametrize("solver", ["exact", "heuristic"])
def test_must_share(solver):
    p = four([6, 6, 4, 4], stations=2, must_share=[["a", "b"]])
    sol = solve(p, solver=solver)
    assert sol.cycle_time == 12 and sol.assignment()["a"] == sol.assignment()["b"]


def test_must_share_pulls_in_tasks_between():
    # a -> b -> c with a and c sharing a station forces b there too
    p = Problem(tasks=[Task("a", 2), Task("b", 2), Task("c", 2), Task("d", 5)], precedence=[("a", "b"), ("b", "c")],
                stations=2, must_share=[["a", "c"]])
    for solver in ("exact", "heuristic"):
        sol = solve(p, solver=solver)
        st = sol.assignment()
        assert st["a"] == st["b"] == st["c"]
        assert sol.cycle_time == 6


@pytest.mark.parametrize("solver", ["exact", "heuristic"])
def test_must_not_share(solver):
    p = four([6, 4, 6, 4], stations=2)
    assert solve(p, solver="exact").cycle_time == 10
    sol = solve(p.copy_with(must_not_share=[["a", "b"], ["a", "d"]]), solver=solver)
    st = sol.assignment()
    assert st["a"] != st["b"] and st["a"] != st["d"]
    assert sol.cycle_time == 12


def test_conflicting_share_rules_are_infeasible():
    p = four([1, 1, 1, 1], stations=2, must_share=[["a", "b"]], must_not_share=[["a", "b"]])
    for solver in ("exact", "heuristic"):
        with pytest.raises(CheckFailed, match="must not share"):
            solve(p, solver=solver)


def test_max_stations_salbp1():
    p = four([5, 5, 5, 5], cycle_time=10, max_stations=2)
    sol = solve(p, objective="salbp1")
    assert sol.value == 2 and sol.status == "optimal"
    with pytest.raises(CheckFailed, match="needs at least 2 stations .* more than the 1 allowed"):
        solve(p.copy_with(max_stations=1), objective="salbp1")


def test_fixed_stations_are_all_used():
    p = four([1, 1, 1, 1], stations=4)
    for solver in ("exact", "heuristic"):
        sol = solve(p, solver=solver)
        assert sol.metrics["NWU"] == 4 and sol.cycle_time == 1


def test_fractional_times():
    p = Problem(tasks=[Task("a", 1.5), Task("b", 1.25), Task("c", 0.75)], stations=2)
    sol = solve(p)
    assert sol.cycle_time == pytest.approx(2.0)
    assert sol.status == "optimal"


def test_constrained_infeasible_is_reported():
    # two press tasks, one press, but a precedence chain forces them onto different stations
    p = Problem(tasks=[Task("a", 5, tools=["press"]), Task("b", 5), Task("c", 5, tools=["press"])],
                precedence=[("a", "b"), ("b", "c")], cycle_time=10, max_stations=3, tool_copies={"press": 1})
    with pytest.raises(CheckFailed):
        solve(p, objective="salbp1", solver="exact")


# ---------------------------------------------------------------------------- infeasible inputs

def test_cycle_time_below_longest_task():
    with pytest.raises(CheckFailed, match=r"cycle time 140 s is below the longest task, 147 s \(task 11\)"):
        solve(valve_problem(cycle_time=140), objective="salbp1")


def test_stations_need_more_time():
    with pytest.raises(CheckFailed, match=r"5 stations need at least 227 s .* above the cycle-time limit 220 s"):
        solve(valve_problem(stations=5, cycle_time=220))


def test_missing_objective_data():
    with pytest.raises(InputError, match="say what to optimise"):
        solve(valve_problem())
    with pytest.raises(InputError, match="SALBP-2 needs a number of stations"):
        solve(valve_problem(cycle_time=300), objective="salbp2")
    with pytest.raises(InputError, match="unknown objective"):
        solve(valve_problem(cycle_time=300), objective="salbp3")
    with pytest.raises(InputError, match="13 stations cannot all be used"):
        solve(valve_problem(stations=13))


# ---------------------------------------------------------------------------- tie-breakers

def test_tie_break_fewest_tool_changes():
    p = four([5, 5, 5, 5], [["x"], ["y"], ["x"], ["y"]], stations=2)
    sol = solve(p, solver="exact")
    assert sol.cycle_time == 10
    assert sol.metrics["TCT"] == 2
    assert sol.tie_break == "optimal"
    assert sorted(sorted(s.tasks) for s in sol.stations) == [["a", "c"], ["b", "d"]]


def test_tie_break_sequences_tasks_inside_a_station():
    # one station: x, y, x without precedence can run as x, x, y (2 loads instead of 3)
    p = Problem(tasks=[Task("a", 1, tools=["x"]), Task("b", 1, tools=["y"]), Task("c", 1, tools=["x"])], stations=1)
    sol = solve(p)
    assert sol.metrics["TCT"] == 2
    # with b between a and c by precedence, 3 loads are unavoidable and the order is kept
    p2 = p.copy_with(precedence=[("a", "b"), ("b", "c")])
    sol2 = solve(p2)
    assert sol2.stations[0].tasks == ["a", "b", "c"] and sol2.metrics["TCT"] == 3


def test_tie_break_even_loads():
    p = four([5, 5, 3, 3], cycle_time=10)
    sol = solve(p, objective="salbp1", solver="exact")
    assert sol.value == 2
    assert sorted(s.load for s in sol.stations) == [8, 8]
    plain = solve(p, objective="salbp1", solver="exact", tie_break=False)
    assert plain.value == 2 and plain.tie_break == ""


# ---------------------------------------------------------------------------- registry

def test_unknown_solver():
    with pytest.raises(InputError, match="unknown solver 'magic'"):
        solve(valve_problem(stations=5), solver="magic")


def test_lazy_registry_entries():
    solvers.register("lazy-heuristic", "assemplanner.balance.heuristic_solver:solve")
    solvers.register("missing", "assemplanner.balance.no_such_module:solve")
    try:
        assert callable(solvers.get_solver("lazy-heuristic"))
        with pytest.raises(InputError, match="not installed"):
            solvers.get_solver("missing")
    finally:
        solvers.SOLVERS.pop("lazy-heuristic", None)
        solvers.SOLVERS.pop("missing", None)
    assert isinstance(solvers.SOLVERS["reflexion"], str) or callable(solvers.SOLVERS["reflexion"])


def test_every_solver_output_is_checked():
    def bad(problem, objective, time_limit, **_):
        ids = problem.ids()
        return make_solution(problem, objective, "bad", [list(reversed(ids))], status="optimal")

    solvers.register("bad", bad)
    try:
        p = Problem(tasks=[Task("a", 1), Task("b", 1)], precedence=[("a", "b")], stations=1)
        with pytest.raises(CheckFailed, match="the bad plan is invalid: task a must come before task b"):
            solve(p, solver="bad")
    finally:
        solvers.SOLVERS.pop("bad", None)
