"""The arm controller: inverse kinematics, collision-free joint interpolation, attachments.

Motions are kinematic: a `mov` solves the goal configuration by pybullet's damped
least-squares IK (refined from the current and the ready configuration, the better kept),
then walks a joint-space path in small steps (at most `STEP_RAD` per joint), setting the
joints and the bodies the arm carries at every waypoint and asking pybullet for the closest
points between the moving bodies and everything near the arm. A straight joint path that
collides is retried through lifted via-points (a retreat up along z from the start, a
hover above the goal), the simple planner the replay needs at a workstation. Dynamics run
only where they decide the outcome: a released body settles under gravity while every arm
holds its joints by position control.

Simulated time of a motion: each segment takes max_j |dq_j| / (SPEED_FRACTION x vmax_j),
plus `SEGMENT_OVERHEAD` for acceleration and settling of the controller.
"""

from __future__ import annotations

import math
import random
import time
from dataclasses import dataclass, field
from typing import Iterable, Optional

from assemplanner.sim.cell import Body, Cell, RobotModel

STEP_RAD = 0.02  # joint-space resolution of a checked path
SPEED_FRACTION = 0.5  # of each joint's URDF velocity limit
SEGMENT_OVERHEAD = 0.3  # seconds per path segment
LIFT = 0.15  # metres: height of the via-points of the retry path
NEAR = 1.6  # metres: bodies this close to the arm base are checked for contact
RANDOM_SEEDS = 16  # IK restarts from random configurations after the structured seeds
PENETRATION = 0.001  # metres: a closer approach than -1 mm between bodies not meant to touch is a collision


Pose = tuple[tuple[float, float, float], tuple[float, float, float, float]]


@dataclass
class Contact:
    a: str
    b: str
    depth: float  # metres, positive = penetration

    def text(self) -> str:
        return f"{self.a} penetrates {self.b} by {self.depth * 1000:.1f} mm"


@dataclass
class Attached:
    body: int
    constraint: int
    rel: Pose  # the body's pose in the TCP frame
    link: int


@dataclass
class Arm:
    """One workstation's robot and what it carries."""

    cell: Cell
    model: RobotModel
    held: Optional[Attached] = None
    tool: Optional[Attached] = None  # the mounted tool
    allowed: set[frozenset] = field(default_factory=set)  # body-id pairs that may touch
    pace: float = 0.0  # seconds to sleep per waypoint (the --gui window shows the motion)

    @property
    def pb(self):
        return self.cell.pb

    # ------------------------------------------------------------------ state
    def joints(self) -> list[float]:
        return [s[0] for s in self.pb.getJointStates(self.model.body, self.model.arm_joints)]

    def set_joints(self, q: Iterable[float]) -> None:
        pb, m = self.pb, self.model
        for j, v in zip(m.arm_joints, q):
            pb.resetJointState(m.body, j, v)
        self._carry()

    def hold_position(self) -> None:
        """Position control at the present joints, so the arm holds still while dynamics run."""
        pb, m = self.pb, self.model
        q = self.joints()
        pb.setJointMotorControlArray(m.body, m.arm_joints, pb.POSITION_CONTROL, targetPositions=q,
                                     forces=[500.0] * len(q))
        if m.finger_joints:
            fq = [s[0] for s in pb.getJointStates(m.body, m.finger_joints)]
            pb.setJointMotorControlArray(m.body, m.finger_joints, pb.POSITION_CONTROL, targetPositions=fq,
                                         forces=[50.0] * len(fq))

    def set_fingers(self, opening: float) -> None:
        """Both fingers to `opening` metres apart (clamped to the joint range)."""
        pb, m = self.pb, self.model
        for j in m.finger_joints:
            info = pb.getJointInfo(m.body, j)
            pb.resetJointState(m.body, j, min(max(opening / 2, info[8]), info[9]))

    def tcp(self) -> Pose:
        s = self.pb.getLinkState(self.model.body, self.model.tcp_link, computeForwardKinematics=True)
        return tuple(s[4]), tuple(s[5])

    def _link_pose(self, link: int) -> Pose:
        s = self.pb.getLinkState(self.model.body, link, computeForwardKinematics=True)
        return tuple(s[4]), tuple(s[5])

    def _carry(self) -> None:
        for att in (self.held, self.tool):
            if att is None:
                continue
            pos, orn = self._link_pose(att.link)
            p, o = self.pb.multiplyTransforms(pos, orn, att.rel[0], att.rel[1])
            self.pb.resetBasePositionAndOrientation(att.body, p, o)
            self.pb.resetBaseVelocity(att.body, (0, 0, 0), (0, 0, 0))

    # ------------------------------------------------------------------ attachments
    def attach(self, body: int, as_tool: bool = False, rel: Optional[Pose] = None) -> Attached:
        """Fix `body` to the gripper (a fixed constraint) at its present pose, or at `rel` (TCP frame)."""
        pb, m = self.pb, self.model
        link = m.tcp_link
        lpos, lorn = self._link_pose(link)
        if rel is None:
            bpos, born = pb.getBasePositionAndOrientation(body)
            ipos, iorn = pb.invertTransform(lpos, lorn)
            rel = pb.multiplyTransforms(ipos, iorn, bpos, born)
        cid = pb.createConstraint(m.body, link, body, -1, pb.JOINT_FIXED, (0, 0, 0), rel[0], (0, 0, 0),
                                  parentFrameOrientation=rel[1])
        pb.changeConstraint(cid, maxForce=500.0)
        att = Attached(body, cid, (tuple(rel[0]), tuple(rel[1])), link)
        if as_tool:
            self.tool = att
        else:
            self.held = att
        self._carry()
        return att

    def detach(self, as_tool: bool = False) -> Optional[int]:
        att = self.tool if as_tool else self.held
        if att is None:
            return None
        self.pb.removeConstraint(att.constraint)
        if as_tool:
            self.tool = None
        else:
            self.held = None
        return att.body

    def moving(self) -> list[int]:
        return [self.model.body] + [a.body for a in (self.held, self.tool) if a is not None]

    # ------------------------------------------------------------------ inverse kinematics
    def solve(self, position, orientation) -> tuple[list[float], float, float]:
        """Joint goal for a TCP pose: (q, position error m, orientation error degrees); joints left as they were."""
        pb, m = self.pb, self.model
        start = self.joints()
        ranges = [hi - lo for lo, hi in zip(m.lower, m.upper)]
        best: Optional[tuple[list[float], float, float]] = None
        for seed in self._seeds(start, position):
            self._set_raw(seed)
            q = list(seed)
            for _ in range(8):
                sol = pb.calculateInverseKinematics(
                    m.body, m.tcp_link, list(position), list(orientation), lowerLimits=m.lower, upperLimits=m.upper,
                    jointRanges=ranges, restPoses=list(seed), maxNumIterations=200, residualThreshold=1e-6)
                q = [min(max(v, lo), hi) for v, lo, hi in zip(sol[:len(m.arm_joints)], m.lower, m.upper)]
                self._set_raw(q)
                perr, oerr = pose_error(self.tcp(), (position, orientation))
                if perr < 1e-4 and oerr < 0.05:
                    break
            if best is None or (perr + oerr * 0.001) < (best[1] + best[2] * 0.001):
                best = (q, perr, oerr)
            if perr < 1e-4 and oerr < 0.05:
                break
        self._set_raw(start)
        assert best is not None
        return best

    def _seeds(self, start, position):
        """Start configurations for the IK: the present one, the ready pose, then the ready pose turned to face
        the target with the wrist at several angles (damped least squares stalls at a wrist limit otherwise)."""
        yield start
        m = self.model
        yield list(m.ready)
        if len(m.ready) < 7:
            return
        base_pos, base_orn = self.cell.base_frame(m.body)
        inv = self.pb.invertTransform(base_pos, base_orn)
        local = self.pb.multiplyTransforms(inv[0], inv[1], position, (0, 0, 0, 1))[0]
        facing = math.atan2(local[1], local[0])
        for wrist in (m.ready[-1], m.ready[-1] - 1.6, m.ready[-1] + 1.6, m.ready[-1] - 2.4, m.ready[-1] + 2.0):
            seed = list(m.ready)
            seed[0] = min(max(facing, m.lower[0]), m.upper[0])
            seed[-1] = min(max(wrist, m.lower[-1]), m.upper[-1])
            yield seed
        # Then random restarts (a fixed generator: the same program replays the same way).
        rng = random.Random(7)
        for _ in range(RANDOM_SEEDS):
            seed = [rng.uniform(lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo)) for lo, hi in zip(m.lower, m.upper)]
            seed[0] = min(max(facing + rng.uniform(-0.6, 0.6), m.lower[0]), m.upper[0])
            yield seed

    def _set_raw(self, q) -> None:
        for j, v in zip(self.model.arm_joints, q):
            self.pb.resetJointState(self.model.body, j, v)

    def within_limits(self, q, slack: float = 1e-6) -> Optional[str]:
        m = self.model
        for k, (v, lo, hi) in enumerate(zip(q, m.lower, m.upper)):
            if v < lo - slack or v > hi + slack:
                return f"joint {k + 1} at {v:.3f} rad is outside [{lo:.3f}, {hi:.3f}]"
        return None

    # ------------------------------------------------------------------ collision
    def candidates(self) -> list[Body]:
        base = self.cell.pose(self.model.body)[0]
        mine = set(self.moving())
        out = []
        for b in self.cell.bodies.values():
            if b.id in mine or b.kind in ("room",):
                continue
            if b.kind == "floor":
                out.append(b)
                continue
            pos = self.cell.pose(b.id)[0]
            if math.dist(pos[:2], base[:2]) < NEAR + max(b.size[:2] if b.size else (0,)) / 2:
                out.append(b)
        return out

    def contacts(self, candidates: list[Body], ignore: set[int] = frozenset()) -> list[Contact]:
        """Penetrations deeper than PENETRATION between what the arm moves and everything else."""
        pb = self.pb
        out = []
        table = self.cell.station_box(self.model.station, "table").id
        for mb in self.moving():
            for b in candidates:
                if b.id in ignore or frozenset((mb, b.id)) in self.allowed:
                    continue
                for cp in pb.getClosestPoints(mb, b.id, 0.0):
                    depth = -cp[8]
                    if depth <= PENETRATION:
                        continue
                    if mb == self.model.body and b.id == table and cp[3] in (-1, 0):
                        continue  # the arm's base stands on its table
                    out.append(Contact(self._label(mb, cp[3]), self._label(b.id, cp[4]), depth))
                    break
        return out

    def _label(self, body: int, link: int) -> str:
        b = self.cell.bodies.get(body)
        if b is None:
            return f"body {body}"
        if b.kind == "robot":
            return f"{self.cell.robots[b.station].name} {self.cell.robots[b.station].links.get(link, 'base')}"
        return f"{b.kind} {b.name}"

    # ------------------------------------------------------------------ motion
    def path_time(self, path: list[list[float]]) -> float:
        m = self.model
        t = 0.0
        for a, b in zip(path, path[1:]):
            t += max(abs(y - x) / (SPEED_FRACTION * v) for x, y, v in zip(a, b, m.max_velocity)) + SEGMENT_OVERHEAD
        return t

    def walk(self, path: list[list[float]], ignore: set[int] = frozenset(), frames=None) -> Optional[list[Contact]]:
        """Move along `path` (joint configurations) in checked steps; the contacts that stopped it, or None."""
        cands = self.candidates()
        for a, b in zip(path, path[1:]):
            n = max(1, math.ceil(max(abs(y - x) for x, y in zip(a, b)) / STEP_RAD))
            for k in range(1, n + 1):
                q = [x + (y - x) * k / n for x, y in zip(a, b)]
                self.set_joints(q)
                hits = self.contacts(cands, ignore)
                if hits:
                    return hits
                if self.pace:
                    time.sleep(self.pace)
        return None

    def move_to(self, q_goal: list[float], ignore: set[int] = frozenset()) -> tuple[Optional[list[Contact]], float, int]:
        """Collision-free joint motion to `q_goal`: (contacts if every path collided, time, segments)."""
        start = self.joints()
        tries = [[start, q_goal]]
        up_start = self._lifted(start)
        up_goal = self._lifted(q_goal)
        if up_start is not None and up_goal is not None:
            tries.append([start, up_start, up_goal, q_goal])
        first_hits: Optional[list[Contact]] = None
        for path in tries:
            self.set_joints(start)
            hits = self.walk(path, ignore)
            if not hits:
                return None, self.path_time(path), len(path) - 1
            first_hits = first_hits or hits
        self.set_joints(start)
        return first_hits, 0.0, 0

    def _lifted(self, q) -> Optional[list[float]]:
        """The configuration LIFT metres above `q`'s TCP with the same orientation (None if unreachable)."""
        keep = self.joints()
        self._set_raw(q)
        pos, orn = self.tcp()
        self._set_raw(keep)
        goal, perr, oerr = self.solve((pos[0], pos[1], pos[2] + LIFT), orn)
        return goal if perr < 0.01 and oerr < 5.0 else None

    def cartesian(self, direction, distance: float, step: float = 0.001, stop=None, ignore: set[int] = frozenset()):
        """Guarded straight-line TCP motion: steps of `step` m until `stop()` returns a value or `distance` is done.

        Returns (travelled m, stop value or None, contacts that broke off the motion or None, joints error msg).
        """
        pos, orn = self.tcp()
        cands = self.candidates()
        n = max(1, math.ceil(distance / step))
        travelled = 0.0
        for k in range(1, n + 1):
            d = min(distance, k * step)
            target = tuple(p + u * d for p, u in zip(pos, direction))
            q, perr, oerr = self.solve(target, orn)
            if perr > 0.002 or oerr > 2.0:
                return travelled, None, None, f"the guarded move leaves the arm's reach after {travelled * 1000:.0f} mm"
            self.set_joints(q)
            travelled = d
            hit = stop() if stop else None
            if hit is not None:
                return travelled, hit, None, None
            hits = self.contacts(cands, ignore)
            if hits:
                return travelled, None, hits, None
        return travelled, None, None, None


def quat_angle_deg(q1, q2) -> float:
    """Angle between two orientations, degrees (q and -q are the same rotation)."""
    dot = abs(sum(a * b for a, b in zip(q1, q2)))
    n1 = math.sqrt(sum(a * a for a in q1)) or 1.0
    n2 = math.sqrt(sum(a * a for a in q2)) or 1.0
    return math.degrees(2 * math.acos(min(1.0, dot / (n1 * n2))))


def pose_error(actual: Pose, target) -> tuple[float, float]:
    return math.dist(actual[0], target[0]), quat_angle_deg(actual[1], target[1])
