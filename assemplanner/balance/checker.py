"""The one checker every line-balancing plan goes through, whichever solver (or LLM) made it.

It verifies: every task exactly once and no unknown task; precedence across stations
(a predecessor never on a later station) and within a station (a predecessor runs first);
station loads as reported and within the cycle-time limit; the station count (fixed or
maximum); tools (a station offers what its tasks need, limited copies, distinct tools per
station); tasks that must or must not share a station.
"""

from __future__ import annotations

from assemplanner.balance.problem import Problem
from assemplanner.balance.solution import Solution
from assemplanner.errors import CheckFailed

EPS = 1e-6


def violations(problem: Problem, solution: Solution) -> list[str]:
    """Every rule the plan breaks, one sentence each; empty when the plan is valid."""
    out: list[str] = []
    times = {t.id: t.time for t in problem.tasks}
    tools = {t.id: t.tools for t in problem.tasks}
    where: dict[str, int] = {}
    position: dict[str, int] = {}
    for s_pos, st in enumerate(solution.stations, start=1):
        if st.index != s_pos:
            out.append(f"station {st.index} is listed in position {s_pos}; stations are numbered 1, 2, ... in line order")
        for k, t in enumerate(st.tasks):
            if t not in times:
                out.append(f"station {st.index} holds task {t}, which is not in the problem")
                continue
            if t in where:
                out.append(f"task {t} is on station {where[t]} and again on station {st.index}")
                continue
            where[t] = st.index
            position[t] = k
    for t in times:
        if t not in where:
            out.append(f"task {t} is on no station")

    for a, b in problem.precedence:
        if a in where and b in where:
            if where[a] > where[b]:
                out.append(f"task {a} must come before task {b}, but it is on station {where[a]}, after station {where[b]}")
            elif where[a] == where[b] and position[a] > position[b]:
                out.append(f"task {a} must come before task {b}, but station {where[a]} runs it after {b}")

    m = len(solution.stations)
    loads = []
    for st in solution.stations:
        load = sum(times.get(t, 0.0) for t in st.tasks)
        loads.append(load)
        if abs(load - st.load) > EPS:
            out.append(f"station {st.index} reports load {st.load:g} s but its tasks take {load:g} s")
        if problem.cycle_time is not None and load > problem.cycle_time + EPS:
            out.append(f"station {st.index} has load {load:g} s, above the cycle-time limit {problem.cycle_time:g} s")
        needed = [tool for t in st.tasks for tool in tools.get(t, ())]
        missing = sorted(set(needed) - set(st.tools))
        if missing:
            out.append(f"station {st.index} does not list tool(s) {', '.join(missing)} that its tasks need")
        if st.index in problem.station_tools:
            absent = sorted(set(needed) - set(problem.station_tools[st.index]))
            if absent:
                out.append(f"station {st.index} has no {', '.join(absent)} (it offers {', '.join(problem.station_tools[st.index]) or 'no tools'})")
        if problem.max_tools_per_station is not None and len(set(needed)) > problem.max_tools_per_station:
            out.append(f"station {st.index} needs {len(set(needed))} tools, more than the {problem.max_tools_per_station} allowed per station")
    if solution.cycle_time is not None and loads and abs(max(loads) - solution.cycle_time) > EPS:
        out.append(f"the plan reports cycle time {solution.cycle_time:g} s but its largest load is {max(loads):g} s")

    used = sum(1 for st in solution.stations if st.tasks)
    if problem.stations is not None and m != problem.stations:
        out.append(f"the plan has {m} stations; the problem fixes {problem.stations}")
    if problem.stations is not None and problem.n >= problem.stations and used != m:
        out.append(f"the plan leaves {m - used} of the {problem.stations} fixed stations empty")
    if problem.max_stations is not None and used > problem.max_stations:
        out.append(f"the plan uses {used} stations, more than the maximum {problem.max_stations}")

    for tool, copies in problem.tool_copies.items():
        at = [st.index for st in solution.stations if any(tool in tools.get(t, ()) for t in st.tasks)]
        if len(at) > copies:
            out.append(f"tool {tool!r} is needed on {len(at)} stations ({', '.join(map(str, at))}) but the line has {copies} {'copy' if copies == 1 else 'copies'}")

    for group in problem.must_share:
        stations = sorted({where[t] for t in group if t in where})
        if len(stations) > 1:
            out.append(f"tasks {', '.join(group)} must share a station but are on stations {', '.join(map(str, stations))}")
    for group in problem.must_not_share:
        seen: dict[int, str] = {}
        for t in group:
            if t in where:
                if where[t] in seen:
                    out.append(f"tasks {seen[where[t]]} and {t} must not share a station but both are on station {where[t]}")
                else:
                    seen[where[t]] = t
    return out


def verify(problem: Problem, solution: Solution, who: str = "") -> None:
    """Raise CheckFailed naming the first broken rule (and how many more)."""
    found = violations(problem, solution)
    if found:
        more = f" (and {len(found) - 1} more)" if len(found) > 1 else ""
        origin = f"the {who} plan" if who else "the plan"
        raise CheckFailed(f"{origin} is invalid: {found[0]}{more}", problem.source or None)
