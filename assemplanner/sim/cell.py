"""The cell in pybullet, built from a scene graph (assemplanner.scene.Scene).

One pybullet body per scene object, at the scene's positions and sizes (frame: see
assemplanner.scene.model): the floor; a visual floor mark per room; a shelf per scene shelf
(side panels, a back panel and a board at each slot level, one multi-shape body); per
workstation a table, its fixture, parts tray and tool rack (static boxes) and its robot arm
from `pybullet_data`; one body per stock entry resting in its slot (a representative unit:
more units are made when one is taken). Parts and tools are boxes sized by
assemplanner.sim.bodies.

pybullet is imported here, inside `build_cell`, never at module import.
"""

from __future__ import annotations

import contextlib
import math
import os
import sys
from dataclasses import dataclass, field
from typing import Any, Optional

from assemplanner.errors import InputError
from assemplanner.scene.model import Box, Scene, Workstation, item_key
from assemplanner.sim.bodies import WORKPIECE, BodyKind, body_kind

STATIC_COLOURS = {
    "floor": (0.92, 0.92, 0.9, 1.0),
    "room": (0.8, 0.85, 0.9, 0.35),
    "shelf": (0.55, 0.42, 0.3, 1.0),
    "table": (0.75, 0.72, 0.65, 1.0),
    "fixture": (0.35, 0.35, 0.4, 1.0),
    "tray": (0.3, 0.6, 0.35, 1.0),
    "tool_rack": (0.45, 0.3, 0.55, 1.0),
}
PANEL = 0.02  # shelf panels and boards, metres
# A ready pose for the Panda (arm folded above the table, gripper down).
PANDA_READY = (0.0, -0.6, 0.0, -2.4, 0.0, 1.8, 0.785)


@dataclass
class Body:
    """A pybullet body and what it stands for in the scene."""

    id: int
    name: str  # the scene object's id, or the item name for parts and tools
    kind: str  # floor | room | shelf | table | fixture | tray | tool_rack | robot | part | tool | workpiece
    station: Optional[int] = None
    size: Optional[tuple[float, float, float]] = None
    item: Optional[str] = None  # parts and tools: the item as the KB writes it
    slot: Optional[str] = None  # stock: the slot it rests in


@dataclass
class RobotModel:
    """What the controller needs to know of an arm loaded from a URDF."""

    body: int
    station: int
    name: str
    arm_joints: list[int]
    finger_joints: list[int]
    tcp_link: int
    lower: list[float]
    upper: list[float]
    max_velocity: list[float]
    ready: list[float]
    links: dict[int, str] = field(default_factory=dict)


@dataclass
class Cell:
    """The built cell: the pybullet client and every body by scene id."""

    pb: Any  # a pybullet_utils.bullet_client.BulletClient
    scene: Scene
    bodies: dict[int, Body] = field(default_factory=dict)
    robots: dict[int, RobotModel] = field(default_factory=dict)  # station index -> arm

    def add(self, body: Body) -> Body:
        self.bodies[body.id] = body
        return body

    def of_kind(self, *kinds: str) -> list[Body]:
        return [b for b in self.bodies.values() if b.kind in kinds]

    def named(self, name: str) -> Body:
        for b in self.bodies.values():
            if b.name == name:
                return b
        raise KeyError(name)

    def station_box(self, station: int, which: str) -> Body:
        """The body of a workstation's table, fixture, tray or tool_rack."""
        for b in self.bodies.values():
            if b.station == station and b.kind == which:
                return b
        raise InputError(f"the scene's workstation {station} has no {which}")

    def items(self, item: str, kind: Optional[str] = None) -> list[Body]:
        key = item_key(item)
        return [b for b in self.bodies.values()
                if b.item is not None and item_key(b.item) == key and (kind is None or b.kind == kind)]

    def pose(self, body: int) -> tuple[tuple[float, ...], tuple[float, ...]]:
        return self.pb.getBasePositionAndOrientation(body)

    def base_frame(self, body: int) -> tuple[tuple[float, ...], tuple[float, ...]]:
        """The body's URDF origin (pybullet's base pose is its centre of mass, offset for a loaded robot)."""
        pos, orn = self.pose(body)
        info = self.pb.getDynamicsInfo(body, -1)
        inv = self.pb.invertTransform(info[3], info[4])
        p, o = self.pb.multiplyTransforms(pos, orn, inv[0], inv[1])
        return tuple(p), tuple(o)

    def rest_point(self, body: int) -> tuple[float, float, float]:
        """The centre of a free body's bottom face (its reference point, see sim.bodies)."""
        pos, orn = self.pose(body)
        size = self.bodies[body].size or (0, 0, 0)
        down = self.pb.multiplyTransforms(pos, orn, (0, 0, -size[2] / 2), (0, 0, 0, 1))[0]
        return tuple(down)

    def add_item(self, kind: str, item: str, name: str, rest: tuple[float, float, float], *, yaw: float = 0.0,
                 station: Optional[int] = None, slot: Optional[str] = None) -> Body:
        """A free part, tool or work piece resting with its bottom centre at `rest`."""
        bk = body_kind(kind, name or item)
        bid = _box(self.pb, bk.size, (rest[0], rest[1], rest[2] + bk.height / 2), bk.color, mass=bk.mass,
                   yaw=yaw)
        self.pb.changeDynamics(bid, -1, lateralFriction=0.9, spinningFriction=0.001, rollingFriction=0.0,
                               restitution=0.0, linearDamping=0.2, angularDamping=0.2)
        return self.add(Body(bid, item, kind, station=station, size=bk.size, item=item, slot=slot))

    def remove(self, body: int) -> None:
        self.pb.removeBody(body)
        self.bodies.pop(body, None)

    def close(self) -> None:
        try:
            self.pb.disconnect()
        except Exception:  # already disconnected: nothing to release
            pass


def _quat_yaw(pb, yaw_rad: float):
    return pb.getQuaternionFromEuler((0.0, 0.0, yaw_rad))


def _box(pb, size, centre, color, mass: float = 0.0, yaw: float = 0.0, collide: bool = True) -> int:
    half = [s / 2 for s in size]
    col = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=half) if collide else -1
    vis = pb.createVisualShape(pb.GEOM_BOX, halfExtents=half, rgbaColor=color)
    return pb.createMultiBody(baseMass=mass, baseCollisionShapeIndex=col, baseVisualShapeIndex=vis,
                              basePosition=list(centre), baseOrientation=_quat_yaw(pb, yaw))


def _shelf_parts(shelf: Box, levels: list[float]) -> list[tuple[tuple[float, float, float], tuple[float, float, float]]]:
    """(half extents, offset from the shelf centre) of each panel and board of an open shelf."""
    (sx, sy, sz), cz = shelf.size, shelf.position[2]
    parts = [
        ((PANEL / 2, sy / 2, sz / 2), (-sx / 2 + PANEL / 2, 0.0, 0.0)),  # left side
        ((PANEL / 2, sy / 2, sz / 2), (sx / 2 - PANEL / 2, 0.0, 0.0)),  # right side
        ((sx / 2, PANEL / 2, sz / 2), (0.0, sy / 2 - PANEL / 2, 0.0)),  # back (the +y wall side)
        ((sx / 2, sy / 2, PANEL / 2), (0.0, 0.0, sz / 2 - PANEL / 2)),  # top
    ]
    for top in levels:
        # A board whose top face is the level where the slot's items rest.
        parts.append(((sx / 2 - PANEL, sy / 2 - PANEL, PANEL / 2), (0.0, -PANEL / 2, top - PANEL / 2 - cz)))
    return parts


def _add_shelf(pb, shelf: Box, levels: list[float]) -> int:
    parts = _shelf_parts(shelf, levels)
    halves = [list(h) for h, _ in parts]
    offsets = [list(o) for _, o in parts]
    n = len(parts)
    col = pb.createCollisionShapeArray([pb.GEOM_BOX] * n, halfExtents=halves, collisionFramePositions=offsets)
    vis = pb.createVisualShapeArray([pb.GEOM_BOX] * n, halfExtents=halves, visualFramePositions=offsets,
                                    rgbaColors=[STATIC_COLOURS["shelf"]] * n)
    return pb.createMultiBody(baseMass=0, baseCollisionShapeIndex=col, baseVisualShapeIndex=vis,
                              basePosition=list(shelf.position))


def _robot(pb, ws: Workstation) -> RobotModel:
    import os

    import pybullet_data

    robot = ws.robot
    assert robot is not None
    path = os.path.join(pybullet_data.getDataPath(), robot.model)
    if not os.path.isfile(path):
        raise InputError(f"robot {robot.name!r} of {ws.name} names the model {robot.model!r}, which pybullet_data "
                         "does not ship (for example franka_panda/panda.urdf, kuka_iiwa/model.urdf)",
                         "scene")
    body = pb.loadURDF(path, basePosition=list(robot.position), baseOrientation=_quat_yaw(pb, math.radians(robot.yaw)),
                       useFixedBase=True, flags=pb.URDF_ENABLE_CACHED_GRAPHICS_SHAPES)
    arm, fingers, lower, upper, vmax, links = [], [], [], [], [], {}
    tcp = -1
    for j in range(pb.getNumJoints(body)):
        info = pb.getJointInfo(body, j)
        jname, jtype, link = info[1].decode(), info[2], info[12].decode()
        links[j] = link
        if "grasptarget" in link or "tcp" in link.lower():
            tcp = j
        if jtype not in (pb.JOINT_REVOLUTE, pb.JOINT_PRISMATIC):
            continue
        if "finger" in jname or "gripper" in jname:
            fingers.append(j)
            continue
        arm.append(j)
        lo, hi = info[8], info[9]
        if hi <= lo:  # continuous joint
            lo, hi = -2 * math.pi, 2 * math.pi
        lower.append(lo)
        upper.append(hi)
        vmax.append(info[11] if info[11] > 0 else 1.0)
    if tcp < 0:
        tcp = pb.getNumJoints(body) - 1
    if len(arm) == 7 and "panda" in robot.model:
        ready = list(PANDA_READY)
    else:
        ready = [min(max(0.0, lo), hi) for lo, hi in zip(lower, upper)]
        if len(ready) >= 4:
            ready[1], ready[3] = min(max(0.5, lower[1]), upper[1]), min(max(1.2, lower[3]), upper[3])
    for j, q in zip(arm, ready):
        pb.resetJointState(body, j, q)
    for j in fingers:
        pb.resetJointState(body, j, 0.04)
    return RobotModel(body=body, station=ws.index, name=robot.name, arm_joints=arm, finger_joints=fingers,
                      tcp_link=tcp, lower=lower, upper=upper, max_velocity=vmax, ready=ready, links=links)


def slot_levels(scene: Scene, shelf_id: str) -> list[float]:
    return sorted({round(s.position[2], 4) for s in scene.slots if s.shelf == shelf_id})


@contextlib.contextmanager
def quiet_stdio():
    """pybullet's C code writes banners ("pybullet build time", "argv[0]=") straight to fds 1 and 2,
    which would corrupt `--json` output."""
    saved: list[tuple[int, int]] = []
    try:
        for stream in (sys.stdout, sys.stderr):
            try:
                fd = stream.fileno()
            except (AttributeError, OSError, ValueError):
                continue
            stream.flush()
            saved.append((fd, os.dup(fd)))
        with open(os.devnull, "w") as null:
            for fd, _ in saved:
                os.dup2(null.fileno(), fd)
            yield
    finally:
        for fd, copy in saved:
            os.dup2(copy, fd)
            os.close(copy)


def build_cell(scene: Scene, gui: bool = False) -> Cell:
    """Connect a pybullet client (DIRECT unless `gui`) and build `scene` in it."""
    if gui and sys.platform.startswith("linux") and not os.environ.get("DISPLAY"):
        # pybullet's GUI ends the whole process when it finds no X server, so ask first.
        raise InputError("--gui needs a display and DISPLAY is not set; run headless (the default) and look at "
                         "--frames DIR or --gif FILE instead", "--gui")
    with quiet_stdio():
        import pybullet
        import pybullet_data
        from pybullet_utils.bullet_client import BulletClient

        if gui:
            try:
                pb = BulletClient(connection_mode=pybullet.GUI)
            except Exception as exc:  # no display
                raise InputError(f"the pybullet window could not open ({exc}); run without --gui", "--gui") from exc
        else:
            pb = BulletClient(connection_mode=pybullet.DIRECT)
    pb.setAdditionalSearchPath(pybullet_data.getDataPath())
    pb.setGravity(0, 0, -9.81)
    pb.setPhysicsEngineParameter(fixedTimeStep=1.0 / 240.0, numSolverIterations=50)
    cell = Cell(pb=pb, scene=scene)

    # The floor spans the scene with a margin.
    boxes: list[Box] = [*scene.rooms, *scene.shelves, *scene.workstations]
    xs = [b.position[0] + s * b.size[0] / 2 for b in boxes for s in (-1, 1)] or [0.0]
    ys = [b.position[1] + s * b.size[1] / 2 for b in boxes for s in (-1, 1)] or [0.0]
    fx, fy = (max(xs) - min(xs)) + 4.0, (max(ys) - min(ys)) + 4.0
    floor = _box(pb, (fx, fy, 0.02), ((max(xs) + min(xs)) / 2, (max(ys) + min(ys)) / 2, -0.01), STATIC_COLOURS["floor"])
    cell.add(Body(floor, "floor", "floor", size=(fx, fy, 0.02)))
    for room in scene.rooms:
        # A floor mark only: the room's walls would enclose the shelves, and nothing moves through them here.
        bid = _box(pb, (room.size[0], room.size[1], 0.002), (room.position[0], room.position[1], 0.001),
                   STATIC_COLOURS["room"], collide=False)
        cell.add(Body(bid, room.id, "room", size=room.size))
    for shelf in scene.shelves:
        bid = _add_shelf(pb, shelf, slot_levels(scene, shelf.id))
        cell.add(Body(bid, shelf.id, "shelf", size=shelf.size))
    for ws in scene.workstations:
        bid = _box(pb, ws.size, ws.position, STATIC_COLOURS["table"])
        cell.add(Body(bid, ws.id, "table", station=ws.index, size=ws.size))
        for which in ("fixture", "tray", "tool_rack"):
            box = getattr(ws, which)
            if box is None:
                continue
            bid = _box(pb, box.size, box.position, STATIC_COLOURS[which])
            cell.add(Body(bid, box.id, which, station=ws.index, size=box.size))
        if ws.robot is not None:
            model = _robot(pb, ws)
            cell.robots[ws.index] = model
            cell.add(Body(model.body, ws.robot.id, "robot", station=ws.index))
    for st in scene.stock:
        slot = scene.slot(st.slot)
        cell.add_item(st.kind, st.item, st.name, slot.position, slot=st.slot)
    return cell


def workpiece_kind() -> BodyKind:
    return WORKPIECE
