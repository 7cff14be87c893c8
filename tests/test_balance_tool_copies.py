"""Tool-copy limits with a fixed number of stations: the plans the solvers return keep them.

Filling the empty stations of a fixed-m plan used to cut a station whatever its tools, so a
tool with one copy ended on two stations and the checker rejected the solver's own plan
("the exact plan is invalid"). The planner's tool-copy conflict path depends on this.
"""

from __future__ import annotations

import random

import pytest

from assemplanner.balance.problem import Problem, Task
from assemplanner.balance.solvers import solve
from assemplanner.errors import CheckFailed

# prv1 (kb/prv1.md): times, tools and precedence.
TIMES = [124, 82, 71, 94, 72, 67, 78, 102, 138, 102, 147, 58]
TOOLS = ["O-ring tool", "pressing tool", "general tool", "general tool", "general tool", "thread tightening tool",
         "thread tightening tool", "O-ring tool", "general tool", "pressing tool", "general tool", "thread tightening tool"]
PREC = [(1, 2), (12, 3), (3, 5), (4, 5), (5, 6), (5, 7), (8, 9), (9, 11), (10, 11), (11, 12)]


def valve(**changes):
    tasks = [Task(str(i + 1), t, tools=[tool]) for i, (t, tool) in enumerate(zip(TIMES, TOOLS))]
    return Problem(tasks=tasks, precedence=[(str(a), str(b)) for a, b in PREC], stations=5, **changes)


@pytest.mark.parametrize("solver", ["exact", "heuristic"])
@pytest.mark.parametrize("copies", [{"thread tightening tool": 1}, {"pressing tool": 1, "thread tightening tool": 1},
                                    {"O-ring tool": 1, "pressing tool": 2, "general tool": 3, "thread tightening tool": 1}])
def test_one_copy_of_a_tool_keeps_its_steps_on_one_station(solver, copies):
    sol = solve(valve(tool_copies=copies), solver=solver, time_limit=5)  # solve() checks the plan itself
    for tool, k in copies.items():
        assert sum(1 for st in sol.stations if any(tool in TOOLS[int(t) - 1] for t in st.tasks)) <= k
    if solver == "exact":
        assert sol.status == "optimal" and sol.cycle_time == 346  # 12, 3, 5, 6, 7 must share a station


def test_random_lines_with_tool_limits_never_get_an_invalid_plan():
    rng = random.Random(11)
    for _ in range(12):
        n = rng.randint(6, 12)
        tools = ["a", "b", "c"]
        tasks = [Task(str(i), rng.randint(1, 30), tools=[rng.choice(tools)]) for i in range(1, n + 1)]
        prec = [(str(j), str(i)) for i in range(2, n + 1) for j in range(1, i) if rng.random() < 0.2]
        m = rng.randint(2, min(5, n))
        problem = Problem(tasks=tasks, precedence=prec, stations=m, tool_copies={t: rng.randint(1, 2) for t in tools})
        try:
            solve(problem, solver="exact", time_limit=3)
        except CheckFailed as exc:
            assert "is invalid" not in exc.message, exc.message
