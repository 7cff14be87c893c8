"""Robot programs as the replay reads them (the program JSON of issue 10, `skills map -o PROGRAM.json`).

```
{"product", "stations": [{"index", "robot", "load"?, "instructions": [
   {"id", "subtask", "skill", "op": "mov"|"grasp"|"release"|"press"|"screw"|"tool_change"|"wait",
    "target": {"position": [x, y, z], "orientation": [qx, qy, qz, qw]}, "object", "params": {...}}]}],
 "setup"?: [{"id", "station", "item", "kind", "from": {"slot"?, "position"}, "to": {"target", "position"}}],
 "transfers"?: [{"id", "from_station", "to_station"}]}
```

`target` is the pose of the tool centre point (TCP, between the gripper's fingertips; its +z
is the approach axis, so "gripper down" is [1, 0, 0, 0]). `setup` and `transfers` are the
carrier's work (the plan's pick/place and transfer subtasks); a program without them gets
them implied: every item a station grasps or mounts is brought from its scene slot to where
the station first reaches for it, and the work piece is carried along the line.

Reading checks the shape only, with a location for every error (file: stations[i].instructions[j].field);
whether the arm can do it is the replay's business.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional

from assemplanner.errors import InputError

OPS = ("mov", "grasp", "release", "press", "screw", "tool_change", "wait")
NEEDS_TARGET = ("mov",)
DOWN = (1.0, 0.0, 0.0, 0.0)  # TCP pointing down (180 degrees about x)


@dataclass
class Instruction:
    id: str
    op: str
    station: int
    subtask: Optional[str] = None
    skill: Optional[str] = None
    position: Optional[tuple[float, float, float]] = None
    orientation: Optional[tuple[float, float, float, float]] = None
    object: Optional[str] = None
    params: dict[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        target = None
        if self.position is not None:
            target = {"position": [round(v, 5) for v in self.position],
                      "orientation": [round(v, 6) for v in (self.orientation or DOWN)]}
        return {"id": self.id, "subtask": self.subtask, "skill": self.skill, "op": self.op, "target": target,
                "object": self.object, "params": self.params}


@dataclass
class Carry:
    """A carrier move: an item from a scene slot to a workstation (or the work piece along the line)."""

    id: str
    station: int
    item: str
    kind: str  # part | tool | workpiece
    source: Optional[tuple[float, float, float]] = None  # where it rests now (None: its scene slot)
    slot: Optional[str] = None
    dest: Optional[tuple[float, float, float]] = None  # where it should rest (None: chosen on the station)
    target: Optional[str] = None  # tray | tool_rack | fixture
    subtask: Optional[str] = None
    name: str = ""

    def to_dict(self) -> dict[str, Any]:
        r = (lambda v: None if v is None else [round(x, 5) for x in v])
        return {"id": self.id, "station": self.station, "item": self.item, "kind": self.kind, "slot": self.slot,
                "from": r(self.source), "to": {"target": self.target, "position": r(self.dest)}, "subtask": self.subtask}


@dataclass
class Station:
    index: int
    robot: Optional[str]
    instructions: list[Instruction]
    load: Optional[float] = None  # planned load, seconds


@dataclass
class Program:
    product: str
    stations: list[Station]
    setup: Optional[list[Carry]] = None  # None: implied from the instructions
    transfers: Optional[list[Carry]] = None
    source: str = ""
    cycle_time: Optional[float] = None
    notes: list[str] = field(default_factory=list)
    grounding: bool = False  # targets name scene places, grounded at run time (sim.ground)
    merge_steps: bool = False  # parts set on the work piece join it when their process subtask ends
    home_tool: str = "gripper"  # the tool_change object that means "the bare gripper"

    def instructions(self) -> list[Instruction]:
        return [i for s in self.stations for i in s.instructions]

    def to_dict(self) -> dict[str, Any]:
        d: dict[str, Any] = {"product": self.product, "stations": [
            {"index": s.index, "robot": s.robot, "load": s.load, "instructions": [i.to_dict() for i in s.instructions]}
            for s in self.stations]}
        if self.setup is not None:
            d["setup"] = [c.to_dict() for c in self.setup]
        return d


def _num_list(v: Any, n: int, where: str) -> tuple[float, ...]:
    if not isinstance(v, (list, tuple)) or len(v) != n or not all(
            isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) for x in v):
        raise InputError(f"expected {n} numbers, got {json.dumps(v)[:80]}", where)
    return tuple(float(x) for x in v)


def _quat(v: Any, where: str) -> tuple[float, float, float, float]:
    q = _num_list(v, 4, where)
    norm = math.sqrt(sum(x * x for x in q))
    if norm < 1e-6:
        raise InputError("the orientation quaternion is zero", where)
    return tuple(x / norm for x in q)  # type: ignore[return-value]


def parse_program(data: Any, source: str = "PROGRAM.json") -> Program:
    """A Program from the JSON of issue 10 (see the module docstring)."""
    if not isinstance(data, dict) or not isinstance(data.get("stations"), list):
        raise InputError("a robot program is an object with a 'stations' list", source)
    stations = []
    seen: set[str] = set()
    for si, st in enumerate(data["stations"]):
        at = f"{source}: stations[{si}]"
        if not isinstance(st, dict):
            raise InputError("a station is an object", at)
        index = st.get("index")
        if not isinstance(index, int) or isinstance(index, bool) or index < 1:
            raise InputError(f"'index' must be a workstation number (1, 2, ...), got {index!r}", at)
        raw = st.get("instructions")
        if not isinstance(raw, list):
            raise InputError("'instructions' must be a list", at)
        out = []
        for ii, ins in enumerate(raw):
            iat = f"{at}.instructions[{ii}]"
            if not isinstance(ins, dict):
                raise InputError("an instruction is an object", iat)
            op = ins.get("op")
            if op not in OPS:
                raise InputError(f"'op' must be one of {', '.join(OPS)}, got {op!r}", iat)
            iid = str(ins.get("id") or f"{index}.{ii + 1}")
            if iid in seen:
                raise InputError(f"instruction id {iid!r} is used twice", iat)
            seen.add(iid)
            target = ins.get("target")
            pos = orn = None
            if target is not None:
                if not isinstance(target, dict):
                    raise InputError("'target' must be an object with 'position' and 'orientation'", iat)
                if target.get("position") is not None:
                    pos = _num_list(target["position"], 3, f"{iat}.target.position")
                if target.get("orientation") is not None:
                    orn = _quat(target["orientation"], f"{iat}.target.orientation")
            params = ins.get("params") or {}
            if not isinstance(params, dict):
                raise InputError("'params' must be an object", iat)
            if params.get("joints") is not None:
                if not isinstance(params["joints"], list) or not all(
                        isinstance(x, (int, float)) and not isinstance(x, bool) for x in params["joints"]):
                    raise InputError("'params.joints' must be a list of joint angles (rad)", f"{iat}.params.joints")
            elif op in NEEDS_TARGET and pos is None:
                raise InputError(f"a {op} needs a target position (or params.joints)", f"{iat}.target")
            obj = ins.get("object")
            if isinstance(obj, dict):  # tolerate {"item": ...} / {"name": ...}
                obj = obj.get("item") or obj.get("name") or obj.get("id")
            out.append(Instruction(id=iid, op=op, station=index, subtask=ins.get("subtask"), skill=ins.get("skill"),
                                   position=pos, orientation=orn, object=None if obj is None else str(obj),
                                   params=params))
        load = st.get("load")
        stations.append(Station(index=index, robot=st.get("robot"), instructions=out,
                                load=float(load) if isinstance(load, (int, float)) and not isinstance(load, bool) else None))
    indices = [s.index for s in stations]
    dup = next((i for i in indices if indices.count(i) > 1), None)
    if dup is not None:
        raise InputError(f"workstation {dup} appears twice", f"{source}: stations")
    setup = None
    if isinstance(data.get("setup"), list):
        setup = [_carry(c, f"{source}: setup[{k}]") for k, c in enumerate(data["setup"])]
    ct = data.get("cycle_time")
    return Program(product=str(data.get("product") or ""), stations=sorted(stations, key=lambda s: s.index),
                   setup=setup, source=source, cycle_time=float(ct) if isinstance(ct, (int, float)) else None)


def _carry(c: Any, where: str) -> Carry:
    if not isinstance(c, dict):
        raise InputError("a set-up entry is an object", where)
    for key in ("station", "item"):
        if c.get(key) is None:
            raise InputError(f"a set-up entry needs '{key}'", where)
    src = c.get("from") or {}
    dst = c.get("to") or {}
    return Carry(id=str(c.get("id") or c.get("subtask") or where), station=int(c["station"]), item=str(c["item"]),
                 kind=str(c.get("kind") or "part"), slot=src.get("slot"),
                 source=_num_list(src["position"], 3, f"{where}.from.position") if src.get("position") else None,
                 dest=_num_list(dst["position"], 3, f"{where}.to.position") if dst.get("position") else None,
                 target=dst.get("target"), subtask=c.get("subtask"))


def read_program_file(path: Path) -> dict[str, Any]:
    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as exc:
        raise InputError(f"cannot read {path}: {exc.strerror}", str(path)) from exc
    except UnicodeDecodeError as exc:
        raise InputError(f"not UTF-8 text (byte {exc.start}); expected a plan or program JSON", str(path)) from None
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise InputError(f"not JSON: {exc.msg}", f"{path}:{exc.lineno}") from exc
