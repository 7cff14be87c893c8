"""The replay's checks, their tolerances, and the verdicts they add up to (the report's JSON).

Each instruction gets the checks its op calls for; each check says what it measured, the limit
and whether it held. An instruction passes when all its checks do; a workstation when all its
instructions and its time check do; the replay when every workstation and every carrier move
does. The tolerances are the issue's (docs/replay.md lists them with what each means).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Optional

TOLERANCES = {
    "ik_position_m": 0.005,  # reachable: TCP position error of the IK solution
    "ik_orientation_deg": 5.0,  # reachable: TCP orientation error
    "penetration_m": 0.001,  # collision: deeper approach between bodies not meant to touch
    "release_position_m": 0.005,  # at_target: released body's pose against the pose the program put it in
    "release_orientation_deg": 5.0,
    "rest_speed_m_s": 0.003,  # at_rest: body speed after settling
    "grasp_reach_m": 0.01,  # object: gap between the TCP and the body to grasp
    "rack_reach_m": 0.15,  # tool_change: TCP within this horizontal distance of the rack
    "station_time_ratio": 1.10,  # station_time: simulated time <= 1.10 x planned load
}
REPORT_FORMAT = "assemplanner-replay/1"


@dataclass
class Check:
    name: str
    passed: bool
    detail: str = ""
    value: Optional[float] = None
    limit: Optional[float] = None
    unit: str = ""

    def to_dict(self) -> dict[str, Any]:
        d: dict[str, Any] = {"name": self.name, "passed": self.passed, "detail": self.detail}
        if self.value is not None:
            d["value"] = round(self.value, 6)
        if self.limit is not None:
            d["limit"] = self.limit
        if self.unit:
            d["unit"] = self.unit
        return d


@dataclass
class Verdict:
    """One instruction's (or one carrier move's) outcome."""

    id: str
    station: int
    op: str
    subtask: Optional[str] = None
    object: Optional[str] = None
    checks: list[Check] = field(default_factory=list)
    sim_time: float = 0.0
    status: str = "pass"  # pass | fail | skipped
    seq: int = 0  # execution order across carrier moves and instructions
    target: Optional[list[float]] = None  # the TCP position used (after grounding)
    program_target: Optional[list[float]] = None  # the position the program wrote, when grounding changed it

    def add(self, check: Check) -> Check:
        self.checks.append(check)
        if not check.passed:
            self.status = "fail"
        return check

    @property
    def passed(self) -> bool:
        return self.status == "pass"

    def failed_check(self) -> Optional[Check]:
        return next((c for c in self.checks if not c.passed), None)

    def to_dict(self) -> dict[str, Any]:
        d = {"id": self.id, "station": self.station, "op": self.op, "subtask": self.subtask, "object": self.object,
             "status": self.status, "sim_time": round(self.sim_time, 3), "checks": [c.to_dict() for c in self.checks]}
        if self.target is not None:
            d["target"] = [round(x, 5) for x in self.target]
        if self.program_target is not None:
            d["program_target"] = [round(x, 5) for x in self.program_target]
        return d


@dataclass
class StationVerdict:
    index: int
    robot: Optional[str]
    instructions: int
    passed: int
    failed: int
    skipped: int
    sim_time: float
    load: Optional[float]
    time_check: Optional[Check]
    status: str

    def to_dict(self) -> dict[str, Any]:
        return {"index": self.index, "robot": self.robot, "instructions": self.instructions, "passed": self.passed,
                "failed": self.failed, "skipped": self.skipped, "sim_time": round(self.sim_time, 3),
                "load": self.load, "time_check": self.time_check.to_dict() if self.time_check else None,
                "status": self.status}


@dataclass
class Report:
    product: str
    source: str
    scene: str
    input: str  # program | plan
    mapping: str  # how a plan became programs ("skills" or "direct"), "" for a program
    verdicts: list[Verdict]
    setup: list[Verdict]
    stations: list[StationVerdict]
    sim_time: float
    wall_time: float
    frames: list[str] = field(default_factory=list)
    gif: Optional[str] = None
    notes: list[str] = field(default_factory=list)
    bodies: dict[str, int] = field(default_factory=dict)

    @property
    def passed(self) -> bool:
        return all(v.passed for v in self.verdicts) and all(v.passed for v in self.setup) and all(
            s.status == "pass" for s in self.stations)

    def first_failure(self) -> Optional[tuple[Verdict, Check]]:
        """The first failed carrier move or instruction, in execution order, and its failed check."""
        order = sorted([*self.setup, *self.verdicts], key=lambda v: v.seq)
        for v in order:
            c = v.failed_check()
            if c is not None:
                return v, c
        for s in self.stations:
            if s.time_check is not None and not s.time_check.passed:
                return Verdict(id=f"station {s.index}", station=s.index, op="station", checks=[s.time_check],
                               status="fail"), s.time_check
        return None

    @property
    def real_time_factor(self) -> float:
        return self.sim_time / self.wall_time if self.wall_time > 0 else 0.0

    def to_dict(self) -> dict[str, Any]:
        ff = self.first_failure()
        return {
            "format": REPORT_FORMAT,
            "product": self.product,
            "source": self.source,
            "scene": self.scene,
            "input": self.input,
            "mapping": self.mapping,
            "passed": self.passed,
            "first_failure": None if ff is None else {"id": ff[0].id, "station": ff[0].station, "op": ff[0].op,
                                                      "subtask": ff[0].subtask, "check": ff[1].name,
                                                      "detail": ff[1].detail},
            "counts": {"instructions": len(self.verdicts),
                       "passed": sum(v.status == "pass" for v in self.verdicts),
                       "failed": sum(v.status == "fail" for v in self.verdicts),
                       "skipped": sum(v.status == "skipped" for v in self.verdicts),
                       "carrier_moves": len(self.setup),
                       "carrier_failed": sum(v.status == "fail" for v in self.setup)},
            "sim_time": round(self.sim_time, 3),
            "wall_time": round(self.wall_time, 3),
            "real_time_factor": round(self.real_time_factor, 2),
            "tolerances": TOLERANCES,
            "bodies": self.bodies,
            "stations": [s.to_dict() for s in self.stations],
            "setup": [v.to_dict() for v in self.setup],
            "instructions": [v.to_dict() for v in self.verdicts],
            "frames": self.frames,
            "gif": self.gif,
            "notes": self.notes,
        }
