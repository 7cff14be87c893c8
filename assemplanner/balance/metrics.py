"""The line-balancing metrics, computed in one place (the paper's Table 3, §4.3, plus two classics).

Definitions (docs/balance.md repeats them):

- CT (cycle time): the largest station load, in seconds. Not the cycle-time limit.
- NWU (number of workstations used): stations with at least one task.
- LBR (line balance rate): sum of loads / (stations x CT), where stations is the number of
  stations in the plan (the fixed count for SALBP-2). 1135 s on 5 stations at CT 247 s gives
  91.9%, the paper's figure for its LineBalanceAgent.
- TCT (tool changes): tool loads a station needs when it runs its tasks in the given order.
  Walking a station's tasks in order, each tool a task needs that is not the tool currently
  held is one load (the first tool of a station counts as one); a task without tools keeps
  the current tool. TCT is the sum over stations.
- NITC (iterations to converge): iterations the method needed to reach its final answer
  (1 for a one-shot solver, the loop count for reflexion).
- idle time: sum over stations of (CT - load).
- smoothness index (Moodie & Young 1965): sqrt(sum over stations of (CT - load)^2).
"""

from __future__ import annotations

import math
from typing import Any, Iterable, Mapping, Sequence


def tool_loads(task_tools: Iterable[Sequence[str]]) -> int:
    """Tool loads for one station running tasks with these tool lists, in this order."""
    current = None
    loads = 0
    for tools in task_tools:
        for tool in tools:
            if tool != current:
                loads += 1
                current = tool
    return loads


def station_tool_order(task_tools: Iterable[Sequence[str]]) -> list[str]:
    """Distinct tools of a station in the order they are first loaded."""
    seen: list[str] = []
    for tools in task_tools:
        for tool in tools:
            if tool not in seen:
                seen.append(tool)
    return seen


def compute(stations: Sequence[Sequence[str]], times: Mapping[str, float], tools: Mapping[str, Sequence[str]], iterations: int = 1) -> dict[str, Any]:
    """Metrics of a plan: `stations` lists task IDs per station in order."""
    loads = [sum(times.get(t, 0.0) for t in st) for st in stations]
    m = len(stations)
    ct = max(loads) if loads else 0.0
    total = sum(loads)
    idle = sum(ct - x for x in loads)
    return {
        "CT": _num(ct),
        "NWU": sum(1 for st in stations if st),
        "LBR": round(total / (m * ct), 6) if m and ct else None,
        "TCT": sum(tool_loads([tools.get(t, ()) for t in st]) for st in stations),
        "NITC": iterations,
        "idle_time": _num(idle),
        "smoothness_index": round(math.sqrt(sum((ct - x) ** 2 for x in loads)), 6),
        "total_time": _num(total),
        "stations": m,
    }


def for_solution(problem: Any, solution: Any) -> dict[str, Any]:
    times = {t.id: t.time for t in problem.tasks}
    tools = {t.id: t.tools for t in problem.tasks}
    return compute([s.tasks for s in solution.stations], times, tools, solution.iterations)


def _num(v: float) -> float | int:
    v = round(float(v), 6)
    return int(v) if v.is_integer() else v
