"""A line-balancing solution: stations with their tasks in execution order, and how it was found.

`Solution.to_dict` is the JSON that `assemplanner balance --json` prints: status,
cycle_time, stations (index, tasks in order, load, tools), metrics, lower_bound.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Optional

STATUSES = ("optimal", "feasible", "infeasible", "unknown")


@dataclass
class Station:
    index: int  # 1-based
    tasks: list[str]  # task IDs in execution order
    load: float = 0.0
    tools: list[str] = field(default_factory=list)  # distinct tools, in the order first loaded

    def to_dict(self) -> dict[str, Any]:
        return {"index": self.index, "tasks": list(self.tasks), "load": _num(self.load), "tools": list(self.tools)}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "Station":
        return cls(index=int(d["index"]), tasks=[str(t) for t in d["tasks"]], load=d.get("load", 0.0), tools=list(d.get("tools", [])))


@dataclass
class Solution:
    status: str  # optimal | feasible | infeasible | unknown
    objective: str  # salbp1 | salbp2
    solver: str
    stations: list[Station] = field(default_factory=list)
    cycle_time: Optional[float] = None  # max station load (CT)
    cycle_time_limit: Optional[float] = None
    lower_bound: Optional[float] = None  # proven bound on the objective (stations for salbp1, seconds for salbp2)
    lower_bound_reason: str = ""
    iterations: int = 1  # NITC: iterations the method needed to reach its final answer
    time_seconds: float = 0.0
    message: str = ""
    tie_break: str = ""  # optimal | feasible | skipped: status of the tool-change / evenness stages
    metrics: dict[str, Any] = field(default_factory=dict)
    tie_break_seconds: Optional[float] = None  # the part of time_seconds the tie-breakers took

    @property
    def value(self) -> Optional[float]:
        """The objective value: stations used (salbp1) or the cycle time (salbp2)."""
        if not self.stations:
            return None
        if self.objective == "salbp1":
            return sum(1 for s in self.stations if s.tasks)
        return self.cycle_time

    @property
    def gap(self) -> Optional[float]:
        v = self.value
        if v is None or self.lower_bound is None or v == 0:
            return None
        return max(0.0, (v - self.lower_bound) / v)

    def assignment(self) -> dict[str, int]:
        return {t: s.index for s in self.stations for t in s.tasks}

    def to_dict(self) -> dict[str, Any]:
        d: dict[str, Any] = {
            "status": self.status,
            "objective": self.objective,
            "solver": self.solver,
            "cycle_time": _num(self.cycle_time) if self.cycle_time is not None else None,
            "cycle_time_limit": _num(self.cycle_time_limit) if self.cycle_time_limit is not None else None,
            "stations": [s.to_dict() for s in self.stations],
            "metrics": dict(self.metrics),
            "lower_bound": _num(self.lower_bound) if self.lower_bound is not None else None,
            "lower_bound_reason": self.lower_bound_reason,
            "gap": round(self.gap, 6) if self.gap is not None else None,
            "iterations": self.iterations,
            "time_seconds": round(self.time_seconds, 4),
        }
        if self.tie_break:
            d["tie_break"] = self.tie_break
        if self.tie_break_seconds is not None:
            d["tie_break_seconds"] = round(self.tie_break_seconds, 4)
        if self.message:
            d["message"] = self.message
        return d

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "Solution":
        return cls(
            status=d.get("status", "feasible"),
            objective=d.get("objective", "salbp2"),
            solver=d.get("solver", ""),
            stations=[Station.from_dict(s) for s in d.get("stations", [])],
            cycle_time=d.get("cycle_time"),
            cycle_time_limit=d.get("cycle_time_limit"),
            lower_bound=d.get("lower_bound"),
            lower_bound_reason=d.get("lower_bound_reason", ""),
            iterations=int(d.get("iterations", 1)),
            time_seconds=float(d.get("time_seconds", 0.0)),
            message=d.get("message", ""),
            tie_break=d.get("tie_break", ""),
            metrics=dict(d.get("metrics", {})),
            tie_break_seconds=d.get("tie_break_seconds"),
        )


@dataclass
class Progress:
    """What a solver reports while it runs (through a `progress` callback; the CLI renders it):
    the stage ("search" or "tie-break"), the best value found so far and the proven bound
    (stations for SALBP-1, seconds for SALBP-2; best is None before the first plan), the
    seconds since the solver started, and the checks made."""

    stage: str
    objective: str
    best: Optional[float]
    bound: Optional[float]
    unit: str
    elapsed: float
    iterations: int = 0


def _num(v: Any) -> Any:
    if isinstance(v, float):
        r = round(v, 6)
        return int(r) if r.is_integer() else r
    return v
