"""Problem model, metrics and checker on hand-made cases."""

from __future__ import annotations

import math

import pytest

from assemplanner.balance import checker, metrics
from assemplanner.balance.problem import Problem, Task
from assemplanner.balance.solution import Solution, Station
from assemplanner.balance.solvers import make_solution
from assemplanner.errors import CheckFailed, InputError
from assemplanner.knowledge.model import Product, Step


def small(**kw) -> Problem:
    tasks = [
        Task("a", 5, tools=["press"]),
        Task("b", 3, tools=["screw"]),
        Task("c", 4, tools=["press"]),
        Task("d", 2),
    ]
    return Problem(tasks=tasks, precedence=[("a", "b"), ("b", "c"), ("a", "d")], **kw)


def plan(problem: Problem, *stations: list[str]) -> Solution:
    return make_solution(problem, "salbp2", "test", [list(s) for s in stations])


# ---------------------------------------------------------------------------- metrics

def test_metrics_by_hand():
    p = small()
    sol = plan(p, ["a", "d"], ["b", "c"])
    m = sol.metrics
    assert m["CT"] == 7
    assert m["NWU"] == 2
    assert m["LBR"] == pytest.approx(14 / (2 * 7))
    assert m["idle_time"] == 0
    assert m["smoothness_index"] == 0
    # station 1: press (1 load), d has no tool; station 2: screw then press = 2 loads
    assert m["TCT"] == 3
    assert m["NITC"] == 1


def test_metrics_unbalanced_and_smoothness():
    p = small()
    sol = plan(p, ["a", "b", "c"], ["d"])
    m = sol.metrics
    assert m["CT"] == 12
    assert m["idle_time"] == 10
    assert m["smoothness_index"] == pytest.approx(10.0)
    assert m["LBR"] == pytest.approx(14 / 24)
    # press, screw, press: switching back to the press is another load
    assert m["TCT"] == 3


def test_tool_loads_definition():
    assert metrics.tool_loads([]) == 0
    assert metrics.tool_loads([["x"], ["x"], []]) == 1
    assert metrics.tool_loads([["x"], ["y"], ["x"]]) == 3
    assert metrics.tool_loads([[], ["x"], [], ["x"], ["y"]]) == 2
    assert metrics.tool_loads([["x", "y"], ["y"]]) == 2


def test_valve_lbr_matches_paper_definition():
    # The paper's LineBalanceAgent: 1135 s of work on 5 stations at CT 247 s -> 91.9 %.
    loads = [247, 230, 220, 218, 220]
    m = metrics.compute([[str(i)] for i in range(5)], {str(i): v for i, v in enumerate(loads)}, {})
    assert round(m["LBR"] * 100, 1) == 91.9
    assert m["idle_time"] == 5 * 247 - sum(loads)
    assert m["smoothness_index"] == pytest.approx(math.sqrt(sum((247 - x) ** 2 for x in loads)))


# ---------------------------------------------------------------------------- checker

def test_checker_accepts_valid_plan():
    p = small(cycle_time=7)
    assert checker.violations(p, plan(p, ["a", "d"], ["b", "c"])) == []


@pytest.mark.parametrize(
    "stations, needle",
    [
        ((["a", "d"], ["b"]), "task c is on no station"),
        ((["a", "d", "c"], ["b", "c"]), "again on station"),
        ((["a", "d", "x"], ["b", "c"]), "not in the problem"),
        ((["b", "c"], ["a", "d"]), "must come before task b"),
        ((["a", "d", "c", "b"],), "station 1 runs it after"),
    ],
)
def test_checker_rejects(stations, needle):
    p = small()
    found = checker.violations(p, plan(p, *stations))
    assert any(needle in v for v in found), found


def test_checker_cycle_time_and_reported_loads():
    p = small(cycle_time=6)
    sol = plan(p, ["a", "d"], ["b", "c"])
    assert any("above the cycle-time limit 6 s" in v for v in checker.violations(p, sol))
    sol2 = plan(small(), ["a", "d"], ["b", "c"])
    sol2.stations[0].load = 1
    assert any("reports load 1 s" in v for v in checker.violations(small(), sol2))
    with pytest.raises(CheckFailed, match="invalid"):
        checker.verify(p, sol)


def test_checker_station_counts():
    p = small(stations=3)
    found = checker.violations(p, plan(p, ["a", "d"], ["b", "c"]))
    assert any("the problem fixes 3" in v for v in found)
    p = small(max_stations=1)
    found = checker.violations(p, plan(p, ["a", "d"], ["b", "c"]))
    assert any("more than the maximum 1" in v for v in found)


def test_checker_tool_rules():
    p = small(tool_copies={"press": 1})
    found = checker.violations(p, plan(p, ["a", "d"], ["b", "c"]))
    assert any("'press' is needed on 2 stations" in v for v in found)
    p = small(station_tools={2: ["screw"]})
    found = checker.violations(p, plan(p, ["a", "d"], ["b", "c"]))
    assert any("station 2 has no press" in v for v in found)
    p = small(max_tools_per_station=1)
    found = checker.violations(p, plan(p, ["a", "d"], ["b", "c"]))
    assert any("needs 2 tools" in v for v in found)
    sol = plan(small(), ["a", "d"], ["b", "c"])
    sol.stations[1].tools = ["screw"]
    assert any("does not list tool(s) press" in v for v in checker.violations(small(), sol))


def test_checker_share_rules():
    p = small(must_share=[["a", "b"]])
    assert any("must share a station" in v for v in checker.violations(p, plan(p, ["a", "d"], ["b", "c"])))
    p = small(must_not_share=[["b", "c"]])
    assert any("must not share" in v for v in checker.violations(p, plan(p, ["a", "d"], ["b", "c"])))
    assert checker.violations(p, plan(p, ["a", "d", "b"], ["c"])) == []


# ---------------------------------------------------------------------------- problem model

def test_problem_json_round_trip():
    p = small(cycle_time=7.5, stations=2, tool_copies={"press": 2}, station_tools={1: ["press"]},
              max_tools_per_station=2, must_share=[["a", "d"]], must_not_share=[["b", "c"]], name="t")
    q = Problem.from_dict(p.to_dict())
    assert q.to_dict() == p.to_dict()
    assert q.station_tools == {1: ["press"]}


@pytest.mark.parametrize(
    "data, needle",
    [
        ({"tasks": []}, "non-empty list"),
        ({"tasks": [{"id": "1", "time": 1}, {"id": "1", "time": 2}]}, "appears twice"),
        ({"tasks": [{"id": "1", "time": -1}]}, "no valid time"),
        ({"tasks": [{"id": "1", "time": "x"}]}, "must be a number"),
        ({"tasks": [{"id": "1", "time": 1}], "precedence": [["1", "2"]]}, "does not exist"),
        ({"tasks": [{"id": "1", "time": 1}, {"id": "2", "time": 1}], "precedence": [["1", "2"], ["2", "1"]]}, "cycle"),
        ({"tasks": [{"id": "1", "time": 1}], "colour": 1}, "unknown key 'colour'"),
        ({"tasks": [{"id": "1", "time": 1}], "must_share": [["1"]]}, "two or more"),
        ({"tasks": [{"id": "1", "time": 1}], "stations": 0}, "positive integer"),
        ({"tasks": [{"id": "1", "time": 3e9}]}, r"add up to 3e\+09 s, more than the solvers handle \(2147483647 s"),
        ({"tasks": [{"id": "1", "time": 2.25}, {"id": "2", "time": 3e7}]}, r"\(21474836.47 s at a resolution of 1/100 s\)"),
        ({"tasks": [{"id": "1", "time": 5}], "cycle_time": 8e9}, "cycle time 8e\\+09 s is more than the solvers handle"),
    ],
)
def test_problem_rejects(data, needle):
    with pytest.raises(InputError, match=needle):
        Problem.from_dict(data, where="p.json")


def test_from_product():
    product = Product(id="v1", steps=[
        Step(index=1, operation="Fit O-ring", duration=10, tools=["O-ring tool"]),
        Step(index=2, operation="Press", duration=20.5, tools=["pressing tool"], predecessors=[1]),
        Step(index=3, operation="Check", duration=5, predecessors=[1]),
    ])
    p = Problem.from_product(product)
    assert p.ids() == ["1", "2", "3"]
    assert [t.time for t in p.tasks] == [10, 20.5, 5]
    assert p.tasks[1].tools == ["pressing tool"]
    assert sorted(p.precedence) == [("1", "2"), ("1", "3")]
    assert p.scale() == 10


def test_from_product_without_duration_names_step():
    product = Product(id="v2", steps=[Step(index=1, operation="Fit", duration=3), Step(index=2, operation="Press")])
    with pytest.raises(InputError, match="step 2 .*Press.* of product v2 has no duration"):
        Problem.from_product(product)


def test_solution_json_round_trip():
    p = small()
    sol = plan(p, ["a", "d"], ["b", "c"])
    again = Solution.from_dict(sol.to_dict())
    assert again.to_dict() == sol.to_dict()
    assert isinstance(again.stations[0], Station)
