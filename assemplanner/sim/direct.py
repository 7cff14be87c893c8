"""A plan's subtasks read directly as robot programs: the replay's own minimal interpretation.

Used for a PLAN.json when the skills library (issue 10) does not map it. It is deliberately
plain and documented in docs/replay.md:

- pick/place subtasks are carrier moves: each item goes from its scene slot to a spot of its
  station's tray (parts) or tool rack (tools), spots 10 cm apart along x (the gripper closes
  along y), in the order the plan places them;
- a process subtask runs on the arm: a tool change at the rack when the step's first tool is not
  the mounted one; for each of the step's parts that waits on this station's tray: approach,
  grasp, lift, carry over the work piece, set down on one of its two spots, release, retreat;
  then the step's operation on the work piece: `press` for a press fit, `screw` for a screw or
  torque step, else a `wait` of `PROCESS_DWELL` s (O-ring fitting, insertion, placing);
  the step's parts join the work piece when it ends (`params.assemble`);
- transfer subtasks are the carrier moving the work piece to the next fixture (the replay
  does that between stations by itself).

Poses: the TCP pointing down ([1, 0, 0, 0]); a body is held at `grasp_height` above its
bottom; approaches and retreats are `HOVER` m above.
"""

from __future__ import annotations

import math
from typing import Any, Optional

from assemplanner.errors import InputError
from assemplanner.scene.model import Scene, item_key
from assemplanner.sim.bodies import WORKPIECE, body_kind
from assemplanner.sim.program import Carry, Instruction, Program, Station
from assemplanner.sim.runner import grasp_height, spot_grid

HOVER = 0.10
PROCESS_DWELL = 2.0
FINGER_TIP = 0.011  # the Panda's fingertips reach this far below its TCP
WORK_SPOTS = ((-0.025, 0.0), (0.025, 0.0))  # on the work piece's top, from its centre


def radial_down(base, pos) -> tuple[float, float, float, float]:
    """The TCP pointing down with the fingers closing across the line from the arm's base to `pos`.

    The Panda's last joint cannot reach every yaw over the far corners of its table; facing the
    target keeps the wrist mid-range everywhere on the tray, the rack and the fixture.
    """
    yaw = math.atan2(pos[1] - base[1], pos[0] - base[0]) - math.pi / 2
    # Down (180 degrees about x), then yaw about the world z: q = (cos(y/2), sin(y/2) about z) * (1, 0, 0, 0).
    c, s = math.cos(yaw / 2), math.sin(yaw / 2)
    return (c, s, 0.0, 0.0)


def _op_for(op_type: str) -> str:
    t = (op_type or "").lower()
    if "press" in t or "rivet" in t:
        return "press"
    if "screw" in t or "tighten" in t or "torque" in t:
        return "screw"
    return "wait"


def program_from_plan(plan: dict[str, Any], scene: Scene, source: str = "PLAN.json") -> Program:
    subtasks = plan.get("subtasks")
    if not isinstance(subtasks, list):
        raise InputError("a plan needs its 'subtasks' list", source)
    steps = {s.get("index"): s for s in plan.get("steps") or [] if isinstance(s, dict)}
    stations_idx = sorted({int(t["station"]) for t in subtasks if isinstance(t, dict) and t.get("station")})
    setup: list[Carry] = []
    spots: dict[tuple[int, str], list[tuple[float, float]]] = {}
    where: dict[tuple[int, str], tuple[float, float, float]] = {}  # (station, item key) -> rest point
    names = {item_key(s.item): (s.name or s.item) for s in scene.stock}
    for t in subtasks:
        if not isinstance(t, dict) or t.get("action") != "place":
            continue
        st = int(t["station"])
        kind = t.get("kind") or "part"
        target = (t.get("to") or {}).get("target") or ("tool_rack" if kind == "tool" else "tray")
        ws = scene.workstation(st)
        box = getattr(ws, target, None) if target in ("tray", "tool_rack", "fixture") else None
        if box is None:
            raise InputError(f"subtask {t.get('id')} places {t.get('item')} on {target!r}, which workstation {st} "
                             "does not have", source)
        bk = body_kind(kind, names.get(item_key(str(t.get("item"))), str(t.get("item"))))
        free = spots.setdefault((st, target), list(spot_grid(box.size, (0.035, 0.035))))
        if not free:
            raise InputError(f"workstation {st}'s {target} has no free spot left for {t.get('item')}", source)
        dx, dy = free.pop(0)
        top = box.top
        rest = (round(top[0] + dx, 5), round(top[1] + dy, 5), top[2])
        where[(st, item_key(str(t["item"])))] = rest
        setup.append(Carry(id=str(t.get("id")), station=st, item=str(t["item"]), kind=kind,
                           slot=(t.get("from") or {}).get("slot"), dest=rest, target=target, subtask=str(t.get("id"))))
        del bk
    programs: dict[int, list[Instruction]] = {s: [] for s in stations_idx}
    mounted: dict[int, Optional[str]] = {s: None for s in stations_idx}
    assembled: set[str] = set()
    for t in subtasks:
        if not isinstance(t, dict) or t.get("action") != "process":
            continue
        st = int(t["station"])
        step = steps.get(t.get("step")) or {}
        prog = programs[st]
        sid = str(t.get("id"))
        ws = scene.workstation(st)
        fixture_top = ws.fixture.top if ws.fixture else ws.top
        work_top = fixture_top[2] + WORKPIECE.height

        base = ws.robot.position if ws.robot else ws.position

        def emit(op: str, pos=None, obj=None, **params):
            prog.append(Instruction(id=f"{st}.{len(prog) + 1}", op=op, station=st, subtask=sid,
                                    skill=step.get("op_type"), position=pos,
                                    orientation=radial_down(base, pos) if pos else None, object=obj, params=params))

        tools = t.get("tools") or step.get("tools") or []
        if tools and (mounted[st] is None or item_key(tools[0]) != item_key(mounted[st])):
            tool = tools[0]
            rest = where.get((st, item_key(tool)))
            if rest is not None:
                z = rest[2] + grasp_height(body_kind("tool").size)
                emit("mov", (rest[0], rest[1], z + HOVER))
                emit("mov", (rest[0], rest[1], z))
                emit("tool_change", obj=tool)
                emit("mov", (rest[0], rest[1], z + HOVER))
                mounted[st] = tool
        placed: list[str] = []
        for part in t.get("parts") or [u.get("part_number") for u in step.get("parts") or []]:
            if not part:
                continue
            key = item_key(str(part))
            rest = where.get((st, key))
            if rest is None or key in assembled or part in placed:
                continue
            if len(placed) >= len(WORK_SPOTS):
                raise InputError(f"step {t.get('step')} places more than {len(WORK_SPOTS)} parts at once; the direct "
                                 "interpretation has no spot for the rest", f"{source}: {sid}")
            size = body_kind("part", names.get(key, str(part))).size
            gz = rest[2] + grasp_height(size)
            emit("mov", (rest[0], rest[1], gz + HOVER))
            emit("mov", (rest[0], rest[1], gz))
            emit("grasp", obj=str(part))
            emit("mov", (rest[0], rest[1], gz + HOVER))
            dx, dy = WORK_SPOTS[len(placed)]
            px, py = fixture_top[0] + dx, fixture_top[1] + dy
            pz = work_top + grasp_height(size) + 0.001
            emit("mov", (px, py, pz + HOVER))
            emit("mov", (px, py, pz))
            emit("release", (px, py, pz))
            emit("mov", (px, py, pz + HOVER))
            placed.append(str(part))
            where.pop((st, key), None)
        op = _op_for(step.get("op_type") or "")
        joins = [p for p in placed]
        if op in ("press", "screw"):
            last = placed[-1] if placed else None
            if last is not None:
                size = body_kind("part", names.get(item_key(last), last)).size
                dx, dy = WORK_SPOTS[len(placed) - 1]
                top_z = work_top + size[2]
            else:
                dx, dy, top_z = 0.0, 0.0, work_top
            x, y = fixture_top[0] + dx, fixture_top[1] + dy
            start = top_z + FINGER_TIP + 0.02
            emit("mov", (x, y, start))
            params: dict[str, Any] = {"travel": 0.04, "assemble": joins}
            if op == "screw":
                params["turns"] = 3
            emit(op, obj=last, **params)
            emit("mov", (x, y, start + HOVER))
        else:
            emit("wait", duration=PROCESS_DWELL, assemble=joins)
        assembled.update(item_key(p) for p in placed)
    loads = {int(s["index"]): float(s["load"]) for s in plan.get("stations") or []
             if isinstance(s, dict) and isinstance(s.get("load"), (int, float))}
    robots = {int(s["index"]): s.get("robot") for s in plan.get("stations") or [] if isinstance(s, dict)}
    stations = [Station(index=s, robot=robots.get(s), instructions=programs[s], load=loads.get(s)) for s in stations_idx]
    return Program(product=str(plan.get("product") or ""), stations=stations, setup=setup, source=source,
                   cycle_time=plan.get("cycle_time"),
                   notes=["the plan was read by the replay's direct interpretation (no skills mapping)"])
