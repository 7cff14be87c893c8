"""The line-balancing problem: tasks, precedence and constraints (one schema, JSON in and out).

A problem is the Simple Assembly Line Balancing Problem (SALBP; Baybars 1986, Scholl 1993)
extended with the side constraints the LineBalanceAgent issue asks for: tools needed per
task, tools available only at some stations or in a limited number of copies, a cap on
distinct tools per station, and tasks that must or must not share a station.

JSON problem format (see docs/balance.md)::

    {
      "name": "prv1",
      "tasks": [{"id": "1", "name": "Install O-ring", "time": 124, "tools": ["O-ring tool"]}, ...],
      "precedence": [["1", "2"], ...],          # (before, after) pairs of task IDs
      "cycle_time": 250,                         # optional: cycle-time limit (SALBP-1 needs it)
      "stations": 5,                             # optional: exact number of stations (SALBP-2 needs it)
      "max_stations": 6,                         # optional: at most this many stations
      "tool_copies": {"pressing tool": 2},       # optional: a tool sits at <= k stations
      "station_tools": {"1": ["general tool"]},  # optional: tools available at a station (1-based);
                                                 # stations not listed have every tool
      "max_tools_per_station": 2,                # optional: distinct tools a station may hold
      "must_share": [["5", "6"]],                # optional: groups of tasks on one station
      "must_not_share": [["9", "11"]]            # optional: groups of tasks pairwise apart
    }

Times are non-negative numbers (seconds). Solvers work with integers: fractional times are
scaled by a common power of ten (`Problem.scale`) and scaled back in the solution.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional

from assemplanner.errors import InputError


@dataclass
class Task:
    id: str
    time: float
    name: str = ""
    tools: list[str] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        d: dict[str, Any] = {"id": self.id, "time": _num(self.time)}
        if self.name:
            d["name"] = self.name
        if self.tools:
            d["tools"] = list(self.tools)
        return d


@dataclass
class Problem:
    tasks: list[Task]
    precedence: list[tuple[str, str]] = field(default_factory=list)
    cycle_time: Optional[float] = None
    stations: Optional[int] = None
    max_stations: Optional[int] = None
    tool_copies: dict[str, int] = field(default_factory=dict)
    station_tools: dict[int, list[str]] = field(default_factory=dict)
    max_tools_per_station: Optional[int] = None
    must_share: list[list[str]] = field(default_factory=list)
    must_not_share: list[list[str]] = field(default_factory=list)
    name: str = ""
    source: str = ""

    # ------------------------------------------------------------------ derived views
    def __post_init__(self) -> None:
        self.precedence = [(str(a), str(b)) for a, b in self.precedence]

    @property
    def n(self) -> int:
        return len(self.tasks)

    def ids(self) -> list[str]:
        return [t.id for t in self.tasks]

    def index(self) -> dict[str, int]:
        return {t.id: i for i, t in enumerate(self.tasks)}

    def task(self, task_id: str) -> Task:
        return self.tasks[self.index()[task_id]]

    @property
    def has_side_constraints(self) -> bool:
        return bool(
            self.tool_copies or self.station_tools or self.max_tools_per_station is not None
            or self.must_share or self.must_not_share
        )

    @property
    def has_tools(self) -> bool:
        return any(t.tools for t in self.tasks)

    def total_time(self) -> float:
        return sum(t.time for t in self.tasks)

    def copy_with(self, **changes: Any) -> "Problem":
        d = {k: getattr(self, k) for k in self.__dataclass_fields__}
        d.update(changes)
        return Problem(**d)

    # ------------------------------------------------------------------ validation
    def validate(self) -> None:
        """Raise InputError for a problem no solver can read (duplicate IDs, unknown names, cycles)."""
        where = self.source or None
        if not self.tasks:
            raise InputError("the problem has no tasks", where)
        seen: set[str] = set()
        for t in self.tasks:
            if not t.id:
                raise InputError("a task has an empty ID", where)
            if t.id in seen:
                raise InputError(f"task ID {t.id} appears twice", where)
            seen.add(t.id)
            if (t.time is None or isinstance(t.time, bool) or not isinstance(t.time, (int, float))
                    or not _finite(t.time) or t.time < 0):
                raise InputError(f"task {t.id} has no valid time (need a finite number >= 0, got {t.time!r})", where)
        for a, b in self.precedence:
            for x in (a, b):
                if x not in seen:
                    raise InputError(f"precedence names task {x}, which does not exist", where)
            if a == b:
                raise InputError(f"task {a} is its own predecessor", where)
        from assemplanner.knowledge.model import find_cycle

        cycle = find_cycle(self.precedence)
        if cycle:
            raise InputError(f"precedence cycle: tasks {' -> '.join(cycle)}", where)
        for group_name in ("must_share", "must_not_share"):
            for group in getattr(self, group_name):
                if len(group) < 2:
                    raise InputError(f"{group_name} groups need two or more tasks, got {group}", where)
                for x in group:
                    if x not in seen:
                        raise InputError(f"{group_name} names task {x}, which does not exist", where)
        if self.cycle_time is not None and (isinstance(self.cycle_time, bool) or not isinstance(self.cycle_time, (int, float))
                                            or not _finite(self.cycle_time) or self.cycle_time <= 0):
            raise InputError(f"cycle time must be a finite positive number, got {self.cycle_time!r}", where or "--cycle-time")
        for key in ("stations", "max_stations", "max_tools_per_station"):
            v = getattr(self, key)
            if v is not None and (isinstance(v, bool) or not isinstance(v, int) or v < 1):
                raise InputError(f"{key} must be a positive integer, got {v!r}"[:200], where)
            if v is not None and v > 10**6:
                raise InputError(f"{key} must be at most 1000000, got {v}"[:200], where)
        for tool, k in self.tool_copies.items():
            if isinstance(k, bool) or not isinstance(k, int) or k < 0:
                raise InputError(f"tool_copies for {tool!r} must be an integer >= 0, got {k!r}"[:200], where)
        for k in self.station_tools:
            if not isinstance(k, int) or k < 1:
                raise InputError(f"station_tools keys are 1-based station numbers, got {k!r}", where)
        # The solvers count in integer units of 1/scale s, in 32-bit integers (the compiled
        # search) and as squared loads in CP-SAT's 64-bit ones: bound the total and the limit.
        s = self.scale()
        most = (2**31 - 1) / s
        if self.total_time() > most:
            raise InputError(f"the task times add up to {self.total_time():g} s, more than the solvers handle "
                             f"({most:.10g} s at a resolution of 1/{s} s)", where)
        if self.cycle_time is not None and self.cycle_time > most:
            raise InputError(f"cycle time {self.cycle_time:g} s is more than the solvers handle "
                             f"({most:.10g} s at a resolution of 1/{s} s)", where or "--cycle-time")

    # ------------------------------------------------------------------ JSON
    def to_dict(self) -> dict[str, Any]:
        d: dict[str, Any] = {}
        if self.name:
            d["name"] = self.name
        d["tasks"] = [t.to_dict() for t in self.tasks]
        d["precedence"] = [[a, b] for a, b in self.precedence]
        for key in ("cycle_time", "stations", "max_stations", "max_tools_per_station"):
            v = getattr(self, key)
            if v is not None:
                d[key] = _num(v)
        if self.tool_copies:
            d["tool_copies"] = dict(self.tool_copies)
        if self.station_tools:
            d["station_tools"] = {str(k): list(v) for k, v in sorted(self.station_tools.items())}
        if self.must_share:
            d["must_share"] = [list(g) for g in self.must_share]
        if self.must_not_share:
            d["must_not_share"] = [list(g) for g in self.must_not_share]
        return d

    @classmethod
    def from_dict(cls, data: Any, where: str = "") -> "Problem":
        """Build and validate a problem from the JSON schema above; errors name `where` (file:line if known).

        Every value is type-checked here (a JSON file can hold anything in any key), so that a
        wrong type is an input error naming the key, never a TypeError further on."""
        loc = where or None
        if not isinstance(data, dict):
            raise InputError("a problem file holds one JSON object", loc)
        known = {"name", "tasks", "precedence", "cycle_time", "stations", "max_stations", "tool_copies",
                 "station_tools", "max_tools_per_station", "must_share", "must_not_share", "description", "source"}
        unknown = sorted(set(data) - known, key=str)
        if unknown:
            raise InputError(f"unknown key {unknown[0]!r} (expected one of {', '.join(sorted(known))})", loc)
        raw_tasks = data.get("tasks")
        if not isinstance(raw_tasks, list) or not raw_tasks:
            raise InputError("'tasks' must be a non-empty list", loc)
        tasks = []
        for i, t in enumerate(raw_tasks, start=1):
            if not isinstance(t, dict) or "time" not in t:
                raise InputError(f"task #{i} must be an object with 'id' and 'time'", loc)
            tools = t.get("tools", [])
            if isinstance(tools, str):
                tools = [tools]
            if not isinstance(tools, list) or not all(isinstance(x, str) for x in tools):
                raise InputError(f"task #{i}: 'tools' must be a list of names", loc)
            time = _number(t["time"], f"task #{i}: 'time'", loc)
            name = t.get("name", "")
            if not isinstance(name, (str, int, float)) or isinstance(name, bool):
                raise InputError(f"task #{i}: 'name' must be text", loc)
            tasks.append(Task(id=_ident(t.get("id", i), f"task #{i}: 'id'", loc), time=time, name=str(name), tools=list(tools)))
        prec = []
        raw_prec = data.get("precedence") or []
        if not isinstance(raw_prec, list):
            raise InputError("'precedence' must be a list of [before, after] pairs", loc)
        for pair in raw_prec:
            if not isinstance(pair, (list, tuple)) or len(pair) != 2:
                raise InputError(f"precedence entries are [before, after] pairs, got {pair!r}", loc)
            prec.append((_ident(pair[0], "precedence", loc), _ident(pair[1], "precedence", loc)))
        station_tools: dict[int, list[str]] = {}
        raw_st = data.get("station_tools") or {}
        if not isinstance(raw_st, dict):
            raise InputError("'station_tools' must map station numbers to lists of tools", loc)
        for k, v in raw_st.items():
            try:
                key = int(k)
            except (TypeError, ValueError):
                raise InputError(f"station_tools keys are station numbers, got {k!r}", loc) from None
            if isinstance(v, str):
                v = [v]
            if not isinstance(v, list) or not all(isinstance(x, str) for x in v):
                raise InputError(f"station_tools for station {k}: a list of tool names, got {v!r}", loc)
            station_tools[key] = list(v)
        copies = data.get("tool_copies") or {}
        if not isinstance(copies, dict):
            raise InputError("'tool_copies' must map tool names to counts", loc)
        groups = {}
        for key in ("must_share", "must_not_share"):
            raw = data.get(key) or []
            if not isinstance(raw, list) or not all(isinstance(g, list) for g in raw):
                raise InputError(f"'{key}' must be a list of lists of task IDs", loc)
            groups[key] = [[_ident(x, key, loc) for x in g] for g in raw]
        cycle = data.get("cycle_time")
        name = data.get("name", "")
        p = cls(
            tasks=tasks,
            precedence=prec,
            cycle_time=None if cycle is None else _number(cycle, "'cycle_time'", loc),
            stations=data.get("stations"),
            max_stations=data.get("max_stations"),
            tool_copies={str(k): v for k, v in copies.items()},
            station_tools=station_tools,
            max_tools_per_station=data.get("max_tools_per_station"),
            must_share=groups["must_share"],
            must_not_share=groups["must_not_share"],
            name=name if isinstance(name, str) else str(name),
            source=where,
        )
        p.validate()
        return p

    @classmethod
    def from_product(cls, product: Any) -> "Problem":
        """A problem from a knowledge-base Product: one task per step, ID = step index, time = duration."""
        tasks = []
        for step in product.steps:
            if step.duration is None:
                raise InputError(
                    f"step {step.index} ({step.operation}) of product {product.id} has no duration; "
                    "line balancing needs a time for every step",
                    f"product {product.id}",
                )
            tasks.append(Task(id=str(step.index), time=step.duration, name=step.operation, tools=list(step.tools)))
        prec = [(str(a), str(b)) for a, b in product.precedence()]
        p = cls(tasks=tasks, precedence=prec, name=product.id, source=f"product {product.id}")
        p.validate()
        return p

    # ------------------------------------------------------------------ integer view
    def scale(self) -> int:
        """Smallest power of ten (<= 1000) that makes every time and the cycle time integral."""
        values = [t.time for t in self.tasks] + ([self.cycle_time] if self.cycle_time is not None else [])
        for s in (1, 10, 100, 1000):
            if all(abs(v * s - round(v * s)) < 1e-9 for v in values):
                return s
        return 1000


def _finite(v: float) -> bool:
    try:
        return math.isfinite(v)
    except OverflowError:  # an int beyond any float
        return False


def _number(v: Any, what: str, where: Optional[str]) -> float:
    """A JSON number as a finite float or int (no bools, strings, or ints beyond a float)."""
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise InputError(f"{what} must be a number, got {v!r}"[:200], where)
    try:
        f = float(v)
    except OverflowError:
        raise InputError(f"{what} is too large: {str(v)[:20]}...", where) from None
    if not math.isfinite(f):
        raise InputError(f"{what} must be a finite number, got {v!r}", where)
    return v


def _ident(v: Any, what: str, where: Optional[str]) -> str:
    """A task ID: text or a whole number (as JSON files write either)."""
    if isinstance(v, bool) or not isinstance(v, (str, int)):
        raise InputError(f"{what}: a task ID is text or a whole number, got {v!r}"[:200], where)
    return str(v)


def _num(v: float) -> float | int:
    return int(v) if isinstance(v, float) and v.is_integer() else v


def dumps(problem: Problem) -> str:
    return json.dumps(problem.to_dict(), indent=2, ensure_ascii=False) + "\n"


def write(problem: Problem, path: Path) -> None:
    Path(path).write_text(dumps(problem), encoding="utf-8")
