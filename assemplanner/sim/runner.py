"""Executing robot programs in the built cell and checking every instruction (issue 11).

Order of work, as the line runs one unit: station by station, first the carrier (the work
piece arrives from the previous station's fixture; tools and parts come from their shelf
slots to the rack and tray), then the station's arm runs its instructions. A failed check
stops that station's arm (its remaining instructions are `skipped`); the other stations
still run, so one report shows every station. Semantics of each op: docs/replay.md.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Optional

from assemplanner.errors import InputError
from assemplanner.scene.model import Scene, item_key
from assemplanner.sim.arm import PENETRATION, Arm, pose_error
from assemplanner.sim.bodies import body_kind
from assemplanner.sim.cell import Body, Cell, build_cell
from assemplanner.sim.checks import TOLERANCES, Check, Report, StationVerdict, Verdict
from assemplanner.sim.program import DOWN, Carry, Instruction, Program

DT = 1.0 / 240.0
SETTLE_MAX = 2.0  # seconds of dynamics at most after a release or a carrier placement
SETTLE_QUIET = 0.1  # seconds the body must stay under the rest speed
CARRIER_SPEED = 0.5  # m/s
CARRIER_HANDLING = 2.0  # seconds to pick up and set down
GRIPPER_MAX = 0.08  # Panda opening, metres
FINGER_TIP = 0.011  # the Panda's fingertips reach this far below its TCP
DEFAULTS = {"grasp_s": 0.5, "release_s": 0.5, "press_speed": 0.01, "press_travel": 0.03, "press_dwell_s": 1.0,
            "screw_turns": 3.0, "screw_rps": 1.0, "screw_dwell_s": 1.0, "tool_change_s": 5.0}


def grasp_height(body_size) -> float:
    """Where the TCP holds a body above its bottom: its mid-height, but at least 12 mm (the fingertips
    reach 11 mm below the Panda's TCP)."""
    return max(body_size[2] / 2, 0.012)


@dataclass
class Options:
    frames: Optional[Path] = None
    gif: Optional[Path] = None
    gui: bool = False
    frame_size: tuple[int, int] = (480, 360)
    progress: Optional[Callable[[str], None]] = None


@dataclass
class _State:
    cell: Cell
    arms: dict[int, Arm]
    workpiece: Optional[int] = None
    assembly: list[int] = field(default_factory=list)  # bodies fused onto the work piece
    taken: dict[str, int] = field(default_factory=dict)  # item key -> units taken from stock
    tool_home: dict[int, tuple] = field(default_factory=dict)  # tool body -> pose it was mounted from
    new_on_work: list[int] = field(default_factory=list)  # parts set on the work piece in this subtask
    spots: dict[tuple[int, str], tuple[float, float, float]] = field(default_factory=dict)  # grounded destinations
    seq: int = 0


class Replay:
    def __init__(self, scene: Scene, program: Program, options: Optional[Options] = None, *,
                 loads: Optional[dict[int, float]] = None, input_kind: str = "program", mapping: str = ""):
        self.scene = scene
        self.program = program
        self.options = options or Options()
        self.loads = loads or {}
        self.input_kind = input_kind
        self.mapping = mapping
        self.frames: list[str] = []
        self.gif_frames: list[Any] = []
        self.notes: list[str] = list(program.notes)

    # ================================================================== driver
    def run(self) -> Report:
        t0 = time.perf_counter()
        for st in self.program.stations:
            if st.index not in {w.index for w in self.scene.workstations}:
                raise InputError(f"the program names workstation {st.index}, which the scene {self.scene.name} "
                                 f"does not have (it has {len(self.scene.workstations)})",
                                 f"{self.program.source}: stations")
        cell = build_cell(self.scene, gui=self.options.gui)
        try:
            return self._run(cell, t0)
        finally:
            cell.close()

    def _run(self, cell: Cell, t0: float) -> Report:
        s = _State(cell=cell, arms={i: Arm(cell, m, pace=0.01 if self.options.gui else 0.0) for i, m in cell.robots.items()})
        bodies = {k: len(cell.of_kind(k)) for k in ("floor", "room", "shelf", "table", "fixture", "tray", "tool_rack",
                                                    "robot", "part", "tool")}
        bodies["total"] = len(cell.bodies)
        self.state = s
        setup_v: list[Verdict] = []
        inst_v: list[Verdict] = []
        stations: list[StationVerdict] = []
        sim_total = 0.0
        first = self.program.stations[0].index if self.program.stations else 1
        self._make_workpiece(first)
        prev: Optional[int] = None
        for st in self.program.stations:
            if prev is not None:
                setup_v.append(self._transfer(prev, st.index))
                sim_total += setup_v[-1].sim_time
            for carry in self._setup_for(st):
                v = self._carry(carry)
                setup_v.append(v)
                sim_total += v.sim_time
            self._frame(f"s{st.index}-setup", st.index)
            arm = s.arms.get(st.index)
            vs: list[Verdict] = []
            stopped = False
            station_time = 0.0
            last_subtask = None
            for ins in st.instructions:
                v = Verdict(id=ins.id, station=st.index, op=ins.op, subtask=ins.subtask, object=ins.object)
                s.seq += 1
                v.seq = s.seq
                if stopped:
                    v.status = "skipped"
                elif arm is None:
                    v.add(Check("robot", False, f"workstation {st.index} has no robot in the scene"))
                else:
                    if last_subtask is not None and ins.subtask != last_subtask:
                        self._end_subtask()
                        self._frame(f"s{st.index}-{last_subtask}", st.index)
                    last_subtask = ins.subtask
                    self._execute(arm, ins, v)
                    station_time += v.sim_time
                if v.status == "fail":
                    stopped = True
                    if self.options.progress:
                        c = v.failed_check()
                        self.options.progress(f"{v.id}: {c.name if c else '?'} failed")
                vs.append(v)
            if last_subtask is not None:
                if not stopped:
                    self._end_subtask()
                self._frame(f"s{st.index}-{last_subtask}", st.index)
            inst_v.extend(vs)
            sim_total += station_time
            load = st.load if st.load is not None else self.loads.get(st.index)
            tcheck = None
            if load is not None and load > 0:
                limit = TOLERANCES["station_time_ratio"] * load
                tcheck = Check("station_time", station_time <= limit,
                               f"simulated {station_time:.1f} s against the planned load {load:g} s "
                               f"(limit {limit:.1f} s)", value=station_time, limit=round(limit, 3), unit="s")
            failed = sum(v.status == "fail" for v in vs)
            status = "fail" if failed or (tcheck is not None and not tcheck.passed) or any(
                v.status == "fail" for v in setup_v if v.station == st.index) else "pass"
            stations.append(StationVerdict(index=st.index, robot=st.robot or (arm.model.name if arm else None),
                                           instructions=len(vs), passed=sum(v.status == "pass" for v in vs),
                                           failed=failed, skipped=sum(v.status == "skipped" for v in vs),
                                           sim_time=station_time, load=load, time_check=tcheck, status=status))
            prev = st.index
        gif = self._write_gif()
        return Report(product=self.program.product, source=self.program.source, scene=self.scene.name,
                      input=self.input_kind, mapping=self.mapping, verdicts=inst_v, setup=setup_v, stations=stations,
                      sim_time=sim_total, wall_time=time.perf_counter() - t0, frames=self.frames, gif=gif,
                      notes=self.notes, bodies=bodies)

    # ================================================================== carrier
    def _make_workpiece(self, station: int) -> None:
        cell = self.state.cell
        fixture = cell.station_box(station, "fixture")
        top = _top(cell, fixture.id)
        wp = cell.add_item("workpiece", self.program.product or "workpiece", "workpiece", top, station=station)
        self.state.workpiece = wp.id
        self._settle([wp.id])

    def _transfer(self, src: int, dst: int) -> Verdict:
        s = self.state
        cell = s.cell
        v = Verdict(id=f"transfer {src}->{dst}", station=dst, op="transfer", object=self.program.product or "workpiece")
        s.seq += 1
        v.seq = s.seq
        wp = s.workpiece
        if wp is None:
            return v
        for arm in s.arms.values():
            if arm.held is not None and arm.held.body == wp:
                v.add(Check("free", False, f"the work piece is still held by {arm.model.name}"))
                return v
        fixture = cell.station_box(dst, "fixture")
        dest = _top(cell, fixture.id)
        src_rest = cell.rest_point(wp)
        wpos, worn = cell.pose(wp)
        inv = cell.pb.invertTransform(wpos, worn)
        rel = {b: cell.pb.multiplyTransforms(inv[0], inv[1], *cell.pose(b)) for b in s.assembly}
        new_pos = (dest[0], dest[1], dest[2] + cell.bodies[wp].size[2] / 2 + 0.001)
        new_orn = cell.pb.getQuaternionFromEuler((0, 0, 0))
        cell.pb.resetBasePositionAndOrientation(wp, new_pos, new_orn)
        for b, (p, o) in rel.items():
            cell.pb.resetBasePositionAndOrientation(b, *cell.pb.multiplyTransforms(new_pos, new_orn, p, o))
        cell.bodies[wp].station = dst
        v.sim_time = _carrier_time(src_rest, dest)
        self._place_checks(v, [wp, *s.assembly], wp, dest)
        return v

    def _setup_for(self, st) -> list[Carry]:
        """The carrier moves that bring station `st` what its arm will use."""
        if self.program.setup is not None:
            return [c for c in self.program.setup if c.station == st.index]
        # Implied: the first grasp or tool change of each item not yet at the station; it is put on the
        # surface below where the arm reaches for it.
        out: list[Carry] = []
        seen: set[str] = set()
        tcp: Optional[tuple] = None
        for ins in st.instructions:
            if ins.op == "mov":
                tcp = ins.position
            if ins.op not in ("grasp", "tool_change") or not ins.object:
                continue
            key = item_key(ins.object)
            if key in seen or self._is_workpiece(ins.object):
                continue
            seen.add(key)
            pos = ins.position or tcp
            kind = "tool" if ins.op == "tool_change" else self._kind_of(ins.object)
            out.append(Carry(id=f"setup {st.index}:{ins.object}", station=st.index, item=ins.object, kind=kind,
                             dest=None if pos is None else tuple(pos), target="below", subtask=ins.subtask))
        return out

    def _kind_of(self, item: str) -> str:
        kinds = {s.kind for s in self.scene.stock if item_key(s.item) == item_key(item)}
        return "tool" if kinds == {"tool"} else "part"

    def _is_workpiece(self, name: str) -> bool:
        key = item_key(name)
        return key in ("workpiece", "work piece") or (bool(self.program.product) and key == item_key(self.program.product))

    def _carry(self, c: Carry) -> Verdict:
        s = self.state
        cell = s.cell
        v = Verdict(id=c.id, station=c.station, op="carry", subtask=c.subtask, object=c.item)
        s.seq += 1
        v.seq = s.seq
        stock = [st for st in self.scene.stock if item_key(st.item) == item_key(c.item)]
        if not stock:
            v.add(Check("stock", False, f"the scene holds no {c.item!r}"))
            return v
        key = item_key(c.item)
        total = None if any(st.quantity is None for st in stock) else sum(st.quantity or 0 for st in stock)
        if total is not None and s.taken.get(key, 0) >= total:
            v.add(Check("stock", False, f"the scene holds {total} of {c.item!r} and all are taken", value=total))
            return v
        s.taken[key] = s.taken.get(key, 0) + 1
        slot_body = next((b for b in cell.items(c.item) if b.slot is not None), None)
        src = slot_body and cell.rest_point(slot_body.id)
        kind = c.kind if c.kind in ("part", "tool") else stock[0].kind
        name = stock[0].name or c.item
        bk = body_kind(kind, name)
        dest = c.dest
        if c.target == "below" and dest is not None:
            dest = self._surface_below(dest)
            if dest is None:
                v.add(Check("surface", False, f"nothing lies below {list(map(lambda x: round(x, 3), c.dest))} "
                                              f"to put {c.item!r} on"))
                return v
        if dest is None:
            dest = self._free_spot(c.station, c.target or ("tool_rack" if kind == "tool" else "tray"), bk.size)
        remaining = None if total is None else total - s.taken[key]
        if slot_body is not None and remaining == 0:
            body = slot_body  # the last unit leaves its slot
            body.slot = None
            cell.pb.resetBasePositionAndOrientation(body.id, (dest[0], dest[1], dest[2] + bk.height / 2 + 0.001),
                                                    (0, 0, 0, 1))
        else:
            body = cell.add_item(kind, stock[0].item, name, (dest[0], dest[1], dest[2] + 0.001))
        body.station = c.station
        v.sim_time = _carrier_time(src or dest, dest)
        self._place_checks(v, [body.id], body.id, dest)
        return v

    def _place_checks(self, v: Verdict, bodies: list[int], body: int, dest) -> None:
        cell = self.state.cell
        hits = self._penetrations(bodies)
        v.add(Check("collision", not hits, "; ".join(hits) or "placed without penetrating anything",
                    value=None, limit=PENETRATION, unit="m"))
        t, speed = self._settle(bodies)
        v.sim_time += t
        v.add(Check("at_rest", speed < TOLERANCES["rest_speed_m_s"], f"{speed * 1000:.2f} mm/s after {t:.2f} s",
                    value=speed, limit=TOLERANCES["rest_speed_m_s"], unit="m/s"))
        err = math.dist(cell.rest_point(body), dest)
        v.add(Check("at_target", err <= TOLERANCES["release_position_m"],
                    f"rests {err * 1000:.1f} mm from {[round(x, 3) for x in dest]}", value=err,
                    limit=TOLERANCES["release_position_m"], unit="m"))

    def _penetrations(self, bodies: list[int]) -> list[str]:
        cell = self.state.cell
        out = []
        mine = set(bodies)
        for b in bodies:
            pos = cell.pose(b)[0]
            for other in cell.bodies.values():
                if other.id in mine or other.kind == "room":
                    continue
                if other.kind not in ("floor", "shelf") and math.dist(cell.pose(other.id)[0][:2], pos[:2]) > 1.5:
                    continue
                for cp in cell.pb.getClosestPoints(b, other.id, 0.0):
                    if -cp[8] > PENETRATION:
                        out.append(f"{cell.bodies[b].kind} {cell.bodies[b].name} penetrates {other.kind} {other.name} "
                                   f"by {-cp[8] * 1000:.1f} mm")
                        break
        return out

    def _surface_below(self, point) -> Optional[tuple[float, float, float]]:
        """The top of the first static surface (table, tray, rack, fixture, work piece) below `point`."""
        cell = self.state.cell
        hits = cell.pb.rayTestBatch([(point[0], point[1], point[2] + 0.02)], [(point[0], point[1], point[2] - 1.0)])
        for h in hits:
            if h[0] >= 0:
                return (point[0], point[1], h[3][2])
        return None

    def _free_spot(self, station: int, target: str, size) -> tuple[float, float, float]:
        """A spot on a station's tray/rack/fixture clear of what lies there (10 cm apart along x)."""
        cell = self.state.cell
        box = cell.station_box(station, target if target in ("tray", "tool_rack", "fixture") else "tray")
        top = _top(cell, box.id)
        spots = spot_grid(box.size, size)
        taken = [cell.pose(b.id)[0] for b in cell.bodies.values() if b.kind in ("part", "tool") and b.slot is None]
        for dx, dy in spots:
            p = (top[0] + dx, top[1] + dy, top[2])
            if all(math.dist(p[:2], q[:2]) > 0.04 or abs(q[2] - p[2]) > 0.2 for q in taken):
                return p
        return top

    def _settle(self, bodies: list[int], limit: float = SETTLE_MAX) -> tuple[float, float]:
        """Run dynamics until `bodies` rest (speed < the rest tolerance for SETTLE_QUIET s): (time, last speed)."""
        cell = self.state.cell
        pb = cell.pb
        for arm in self.state.arms.values():
            arm.hold_position()
        quiet_needed = int(SETTLE_QUIET / DT)
        quiet = 0
        speed = 0.0
        steps = 0
        for steps in range(1, max(1, int(min(limit, SETTLE_MAX) / DT)) + 1):
            pb.stepSimulation()
            if self.options.gui:
                time.sleep(DT)
            speed = max(_speed(pb, b) for b in bodies)
            quiet = quiet + 1 if speed < TOLERANCES["rest_speed_m_s"] else 0
            if quiet >= quiet_needed and steps >= quiet_needed:
                break
        return steps * DT, speed

    # ================================================================== the arm
    def _execute(self, arm: Arm, ins: Instruction, v: Verdict) -> None:
        handler = getattr(self, f"_op_{ins.op}")
        try:
            if self.program.grounding:
                ins = self._ground(arm, ins, v)
            if ins.position is not None:
                v.target = list(ins.position)
            handler(arm, ins, v)
        except InputError:
            raise
        except Exception as exc:  # pybullet errors become a failed check, not a traceback
            v.add(Check("simulation", False, f"pybullet: {exc}"))

    # ------------------------------------------------------------------ grounding (sim.ground)
    def _place_at(self, station: int, pos) -> Optional[tuple[str, Body, float]]:
        """(which, box body, clearance) when `pos` is a station place's top face or straight above it."""
        cell = self.state.cell
        for which in ("tray", "tool_rack", "fixture"):
            try:
                box = cell.station_box(station, which)
            except InputError:
                continue
            top = _top(cell, box.id)
            if math.dist(top[:2], pos[:2]) < 0.002 and pos[2] >= top[2] - 0.002:
                return which, box, pos[2] - top[2]
        return None

    def _stack_top(self, x: float, y: float, exclude: set[int]) -> float:
        """Height of the top of the work piece's stack (or the fixture) at (x, y)."""
        s = self.state
        cell = s.cell
        best = None
        for b in [s.workpiece, *s.assembly]:
            if b is None or b in exclude:
                continue
            lo, hi = cell.pb.getAABB(b)
            if lo[0] - 0.005 <= x <= hi[0] + 0.005 and lo[1] - 0.005 <= y <= hi[1] + 0.005:
                top = cell.rest_point(b)[2] + (cell.bodies[b].size or (0, 0, 0))[2]
                best = top if best is None else max(best, top)
        return best if best is not None else -math.inf

    def _ground(self, arm: Arm, ins: Instruction, v: Verdict) -> Instruction:
        from dataclasses import replace

        s = self.state
        cell = s.cell
        if ins.op in ("press", "screw"):
            return replace(ins, position=None)  # guarded along the tool axis from where the arm is
        if ins.position is None:
            return ins
        place = self._place_at(arm.model.station, ins.position)
        if place is None:
            return ins
        which, box, clearance = place
        top = _top(cell, box.id)
        new = None
        if arm.held is not None and ins.op in ("mov", "release"):
            held = arm.held.body
            hang = arm.tcp()[0][2] - cell.rest_point(held)[2]
            if which == "fixture":
                surface = max(top[2], self._stack_top(top[0], top[1], {held}))
                new = (top[0], top[1], surface + hang + 0.001 + clearance)
            else:
                key = (arm.model.station, f"{held}")
                spot = s.spots.get(key) or self._free_spot(arm.model.station, which, cell.bodies[held].size)
                s.spots[key] = spot
                new = (spot[0], spot[1], spot[2] + hang + 0.001 + clearance)
        elif ins.op == "tool_change":
            name = ins.object or ins.params.get("tool")
            if name is None or item_key(str(name)) == item_key(self.program.home_tool):
                if arm.tool is not None and arm.tool.body in s.tool_home:
                    home = s.tool_home[arm.tool.body]
                    size = cell.bodies[arm.tool.body].size
                    new = (home[0][0], home[0][1], home[0][2] - size[2] / 2 + grasp_height(size) + clearance)
                else:
                    new = None
                    ins = replace(ins, position=None)  # nothing to put back: the arm stays
            else:
                body, _ = self._find(arm, str(name), kinds=("tool",), station=arm.model.station)
                if body is not None:
                    r = cell.rest_point(body.id)
                    new = (r[0], r[1], r[2] + grasp_height(body.size) + clearance)
        elif ins.object:
            on_work = self._is_workpiece(ins.object) or any(
                cell.bodies[b].item and item_key(cell.bodies[b].item) == item_key(ins.object) for b in s.assembly)
            if on_work and which == "fixture":
                surface = max(top[2], self._stack_top(top[0], top[1], set()))
                new = (top[0], top[1], surface + FINGER_TIP + 0.01 + clearance)
            else:
                body, _ = self._find(arm, ins.object, station=arm.model.station)
                if body is not None:
                    r = cell.rest_point(body.id)
                    new = (r[0], r[1], r[2] + grasp_height(body.size) + clearance)
        if new is None:
            return ins
        v.program_target = list(ins.position) if ins.position is not None else None
        return replace(ins, position=tuple(new))

    def _orientation(self, ins: Instruction) -> tuple:
        return ins.orientation or DOWN

    def _reach(self, arm: Arm, v: Verdict, position, orientation) -> Optional[list[float]]:
        q, perr, oerr = arm.solve(position, orientation)
        ok = perr <= TOLERANCES["ik_position_m"] and oerr <= TOLERANCES["ik_orientation_deg"]
        v.add(Check("reachable", ok, f"IK error {perr * 1000:.2f} mm, {oerr:.2f} deg for {[round(x, 4) for x in position]}",
                    value=perr, limit=TOLERANCES["ik_position_m"], unit="m"))
        if not ok:
            return None
        bad = arm.within_limits(q)
        v.add(Check("joint_limits", bad is None, bad or "every joint inside its URDF limits"))
        return q if bad is None else None

    def _op_mov(self, arm: Arm, ins: Instruction, v: Verdict) -> None:
        joints = ins.params.get("joints")
        if joints is not None:  # a joint-space move (MOVJ): the program gives the configuration itself
            if len(joints) != len(arm.model.arm_joints):
                v.add(Check("joint_limits", False, f"{len(joints)} joint angles for an arm with "
                                                   f"{len(arm.model.arm_joints)} joints"))
                return
            q = [float(x) for x in joints]
            bad = arm.within_limits(q)
            v.add(Check("joint_limits", bad is None, bad or "every joint inside its URDF limits"))
            if bad is not None:
                return
        else:
            q = self._reach(arm, v, ins.position, self._orientation(ins))
        if q is None:
            return
        hits, t, segments = arm.move_to(q, ignore=self._intended(arm, ins))
        v.add(Check("collision", hits is None,
                    "; ".join(h.text() for h in hits[:3]) if hits else
                    f"collision-free ({'direct' if segments == 1 else 'via lifted points'})",
                    value=max((h.depth for h in hits), default=0.0) if hits else 0.0, limit=PENETRATION, unit="m"))
        v.sim_time = t

    def _intended(self, arm: Arm, ins: Instruction) -> set[int]:
        """Bodies a motion may touch: none, unless the program names them (params.contact)."""
        names = ins.params.get("contact") if isinstance(ins.params, dict) else None
        if not names:
            return set()
        names = [names] if isinstance(names, str) else list(names)
        return {b.id for n in names for b in self.state.cell.items(str(n))}

    def _find(self, arm: Arm, name: str, kinds=("part", "tool", "workpiece"),
              station: Optional[int] = None) -> tuple[Optional[Body], float]:
        """The nearest free body of item `name` to the TCP, and its gap to the TCP (m)."""
        cell = self.state.cell
        tcp = arm.tcp()[0]
        if self._is_workpiece(name) and self.state.workpiece is not None:
            cands = [cell.bodies[self.state.workpiece]]
        else:
            cands = [b for b in cell.items(name) if b.kind in kinds and b.slot is None]
        held = {a.held.body for a in self.state.arms.values() if a.held} | {a.tool.body for a in self.state.arms.values() if a.tool}
        cands = [b for b in cands if b.id not in held and (station is None or b.station == station)]
        best, gap = None, math.inf
        for b in cands:
            lo, hi = cell.pb.getAABB(b.id)
            d = math.dist(tcp, [min(max(t, l), h) for t, l, h in zip(tcp, lo, hi)])
            if d < gap:
                best, gap = b, d
        return best, gap

    def _op_grasp(self, arm: Arm, ins: Instruction, v: Verdict) -> None:
        s = self.state
        if not ins.object:
            v.add(Check("object", False, "a grasp names no object"))
            return
        if arm.held is not None:
            v.add(Check("object", False, f"the gripper already holds {s.cell.bodies[arm.held.body].name}"))
            return
        if not self._is_workpiece(ins.object) and not any(item_key(st.item) == item_key(ins.object) for st in self.scene.stock):
            v.add(Check("object", False, f"the scene holds no {ins.object!r}"))
            return
        body, gap = self._find(arm, ins.object)
        if body is None:
            v.add(Check("object", False, f"no {ins.object!r} has been brought to workstation {arm.model.station}"))
            return
        ok = gap <= TOLERANCES["grasp_reach_m"]
        v.add(Check("object", ok, f"{ins.object} is {gap * 1000:.1f} mm from the TCP", value=gap,
                    limit=TOLERANCES["grasp_reach_m"], unit="m"))
        if not ok:
            return
        width = min(body.size[0], body.size[1]) if body.size else 0.0
        if width > GRIPPER_MAX:
            v.add(Check("object", False, f"{ins.object} is {width * 1000:.0f} mm wide; the gripper opens {GRIPPER_MAX * 1000:.0f} mm"))
            return
        if body.id in s.assembly:
            s.assembly.remove(body.id)
        arm.set_fingers(width)
        arm.attach(body.id)
        arm.allowed.add(frozenset((arm.model.body, body.id)))
        if arm.tool is not None:
            arm.allowed.add(frozenset((arm.tool.body, body.id)))
        v.sim_time = float(ins.params.get("duration", DEFAULTS["grasp_s"]))

    def _op_release(self, arm: Arm, ins: Instruction, v: Verdict) -> None:
        s = self.state
        cell = s.cell
        if arm.held is None:
            v.add(Check("held", False, "the gripper holds nothing to release"))
            return
        held = arm.held
        if ins.position is not None:
            p, o = cell.pb.multiplyTransforms(ins.position, self._orientation(ins), held.rel[0], held.rel[1])
        else:
            p, o = cell.pose(held.body)
        body = arm.detach()
        assert body is not None
        arm.set_fingers(GRIPPER_MAX)
        t, speed = self._settle([body], float(ins.params.get("settle", SETTLE_MAX)))
        perr, oerr = pose_error(cell.pose(body), (p, o))
        ok = perr <= TOLERANCES["release_position_m"] and oerr <= TOLERANCES["release_orientation_deg"]
        v.add(Check("at_target", ok, f"{cell.bodies[body].name} rests {perr * 1000:.1f} mm and {oerr:.1f} deg from "
                                     "where the program put it", value=perr, limit=TOLERANCES["release_position_m"],
                    unit="m"))
        v.add(Check("at_rest", speed < TOLERANCES["rest_speed_m_s"], f"{speed * 1000:.2f} mm/s after {t:.2f} s",
                    value=speed, limit=TOLERANCES["rest_speed_m_s"], unit="m/s"))
        # The gripper stays clear of the released body while the arm leaves it.
        arm.allowed.discard(frozenset((arm.model.body, body)))
        if s.workpiece is not None and body != s.workpiece and self._on_workpiece(body):
            s.assembly.append(body)
            s.new_on_work.append(body)
        cell.bodies[body].station = arm.model.station
        assemble = ins.params.get("assemble")
        if assemble:
            self._assemble(assemble)
        v.sim_time = float(ins.params.get("duration", DEFAULTS["release_s"])) + t

    def _on_workpiece(self, body: int) -> bool:
        s = self.state
        cell = s.cell
        near = {s.workpiece, *s.assembly}
        wp_fixture = [b.id for b in cell.of_kind("fixture")]
        for other in [*near, *wp_fixture]:
            if other is not None and cell.pb.getClosestPoints(body, other, 0.002):
                return True
        return False

    def _end_subtask(self) -> None:
        """With `merge_steps`, the parts set on the work piece in the subtask that ends join it."""
        s = self.state
        if not self.program.merge_steps:
            return
        for b in list(s.assembly):
            if b in s.new_on_work:
                s.assembly.remove(b)
                s.cell.remove(b)
        s.new_on_work.clear()

    def _assemble(self, names) -> None:
        """Parts joined to the work piece at the end of their step: the work piece body stands for them from now."""
        s = self.state
        names = [names] if isinstance(names, str) else list(names)
        keys = {item_key(str(n)) for n in names}
        for b in list(s.assembly):
            body = s.cell.bodies.get(b)
            if body is not None and body.item and item_key(body.item) in keys:
                s.assembly.remove(b)
                s.cell.remove(b)

    def _guarded(self, arm: Arm, ins: Instruction, v: Verdict, what: str) -> Optional[float]:
        """Approach along the TCP's +z until the gripper, its load or its tool touches the work: travelled m."""
        reopen = arm.held is None
        if reopen:
            arm.set_fingers(0.0)  # a closed gripper is the press ram
        try:
            return self._guarded_move(arm, ins, v, what)
        finally:
            if reopen:
                arm.set_fingers(GRIPPER_MAX)

    def _guarded_move(self, arm: Arm, ins: Instruction, v: Verdict, what: str) -> Optional[float]:
        s = self.state
        cell = s.cell
        pos, orn = arm.tcp()
        axis = cell.pb.multiplyTransforms((0, 0, 0), orn, (0, 0, 1), (0, 0, 0, 1))[0]
        if ins.position is not None:
            ahead = sum((t - p) * a for t, p, a in zip(ins.position, pos, axis))
            travel = max(0.0, ahead) + 0.005
        else:
            travel = float(ins.params.get("travel", DEFAULTS["press_travel"]))
        work: set[int] = set()
        if ins.object and not self._is_workpiece(ins.object):
            work |= {b.id for b in cell.items(ins.object)}
        if s.workpiece is not None:
            work |= {s.workpiece, *s.assembly}
        moving = arm.moving()
        if arm.held is not None:
            work.discard(arm.held.body)

        def touching():
            for m in moving:
                for w in work:
                    if cell.pb.getClosestPoints(m, w, 0.0005):
                        return w
            return None

        already = touching()
        if already is not None:
            travelled, hit, hits, err = 0.0, already, None, None
        else:
            travelled, hit, hits, err = arm.cartesian(axis, travel, step=0.0005, stop=touching, ignore=work)
        if err:
            v.add(Check("reachable", False, err))
            return None
        if hits:
            v.add(Check("collision", False, "; ".join(h.text() for h in hits[:3]), value=hits[0].depth,
                        limit=PENETRATION, unit="m"))
            return None
        v.add(Check("contact", hit is not None,
                    f"{what} met {cell.bodies[hit].name} after {travelled * 1000:.1f} mm" if hit is not None else
                    f"{what} met nothing within {travel * 1000:.0f} mm along the tool axis",
                    value=travelled, limit=travel, unit="m"))
        return travelled if hit is not None else None

    def _op_press(self, arm: Arm, ins: Instruction, v: Verdict) -> None:
        travelled = self._guarded(arm, ins, v, "the press")
        if travelled is None:
            return
        speed = float(ins.params.get("speed", DEFAULTS["press_speed"]))
        v.sim_time = travelled / max(speed, 1e-4) + float(ins.params.get("dwell", DEFAULTS["press_dwell_s"]))
        if ins.params.get("assemble"):
            self._assemble(ins.params["assemble"])

    def _op_screw(self, arm: Arm, ins: Instruction, v: Verdict) -> None:
        travelled = self._guarded(arm, ins, v, "the screwdriver")
        if travelled is None:
            return
        turns = float(ins.params.get("turns", DEFAULTS["screw_turns"]))
        m = arm.model
        q0 = arm.joints()
        wrist = len(q0) - 1
        hi = m.upper[wrist]
        remaining = abs(turns) * 2 * math.pi
        strokes = 0
        cands = arm.candidates()
        ignore = {arm.held.body} if arm.held else set()
        while remaining > 1e-6:
            room = hi - q0[wrist] - 0.01
            if room < 0.2:
                v.add(Check("joint_limits", False, f"the wrist has {room:.2f} rad left before its limit {hi:.2f}"))
                return
            stroke = min(remaining, room)
            n = max(1, math.ceil(stroke / 0.1))
            for k in range(1, n + 1):
                q = list(q0)
                q[wrist] = q0[wrist] + stroke * k / n
                arm.set_joints(q)
                hits = arm.contacts(cands, ignore=ignore | {self.state.workpiece or -1, *self.state.assembly})
                if hits:
                    v.add(Check("collision", False, "; ".join(h.text() for h in hits[:3])))
                    return
            # Re-grip: the wrist turns back with the part left where it is.
            if arm.held is not None:
                body = arm.held.body
                arm.detach()
                arm.set_joints(q0)
                arm.attach(body)
            else:
                arm.set_joints(q0)
            remaining -= stroke
            strokes += 1
        bad = arm.within_limits(arm.joints())
        v.add(Check("joint_limits", bad is None, bad or f"{turns:g} turns in {strokes} wrist strokes inside the limits"))
        rps = float(ins.params.get("speed_rps") or (float(ins.params["speed"]) / 60 if isinstance(
            ins.params.get("speed"), (int, float)) else DEFAULTS["screw_rps"]))
        v.sim_time = travelled / DEFAULTS["press_speed"] + abs(turns) / max(rps, 1e-3) + float(
            ins.params.get("dwell", DEFAULTS["screw_dwell_s"]))
        if ins.params.get("assemble"):
            self._assemble(ins.params["assemble"])

    def _op_tool_change(self, arm: Arm, ins: Instruction, v: Verdict) -> None:
        s = self.state
        cell = s.cell
        name = ins.object or ins.params.get("tool")
        if not name:
            v.add(Check("tool", False, "a tool_change names no tool (object)"))
            return
        to_gripper = item_key(str(name)) == item_key(self.program.home_tool)
        if not to_gripper and not any(item_key(st.item) == item_key(str(name)) and st.kind == "tool"
                                      for st in self.scene.stock):
            v.add(Check("tool", False, f"the scene holds no tool {name!r}"))
            return
        if ins.position is not None:  # the change happens at this pose: the arm goes there first
            self._op_mov(arm, ins, v)
            if v.status == "fail":
                return
            t_move = v.sim_time
        else:
            t_move = 0.0
        rack = cell.station_box(arm.model.station, "tool_rack")
        tcp = arm.tcp()[0]
        rpos = cell.pose(rack.id)[0]
        d = math.dist(tcp[:2], rpos[:2])
        limit = TOLERANCES["rack_reach_m"] + max(rack.size[0], rack.size[1]) / 2
        if not (to_gripper and arm.tool is None):
            v.add(Check("at_rack", d <= limit, f"the TCP is {d * 1000:.0f} mm from the tool rack's centre", value=d,
                        limit=round(limit, 4), unit="m"))
            if d > limit:
                return
        mounted = cell.bodies[arm.tool.body].item if arm.tool is not None else None
        if to_gripper and mounted is None or (mounted and item_key(mounted) == item_key(str(name))):
            v.add(Check("tool", True, f"{name} is already on the arm"))
            v.sim_time = t_move
            return
        body = None
        if not to_gripper:
            body, gap = self._find(arm, str(name), kinds=("tool",), station=arm.model.station)
            if body is None:
                v.add(Check("tool", False, f"no {name!r} has been brought to workstation {arm.model.station}"))
                return
            if gap > TOLERANCES["rack_reach_m"]:
                v.add(Check("tool", False, f"{name} lies {gap * 1000:.0f} mm from the TCP", value=gap,
                            limit=TOLERANCES["rack_reach_m"], unit="m"))
                return
        if arm.tool is not None:  # put the mounted tool back where it came from
            old = arm.tool.body
            arm.detach(as_tool=True)
            arm.allowed.discard(frozenset((arm.model.body, old)))
            home = s.tool_home.pop(old, None)
            if home is not None:
                cell.pb.resetBasePositionAndOrientation(old, *home)
        if body is not None:
            s.tool_home[body.id] = cell.pose(body.id)
            # Mounted beside the hand (7.5 cm off the finger plane, 5 cm back from the TCP): it rides along and is
            # checked for contact with the cell like the arm itself, but it leaves the fingers free.
            arm.attach(body.id, as_tool=True, rel=((0.0, 0.075, -0.05), (0, 0, 0, 1)))
            arm.allowed.add(frozenset((arm.model.body, body.id)))
            if arm.held is not None:
                arm.allowed.add(frozenset((arm.held.body, body.id)))
        v.add(Check("tool", True, f"{'the gripper' if body is None else name} is on the arm"
                                  + (f", {mounted} is back on the rack" if mounted else "")))
        hits = arm.contacts(arm.candidates())
        v.add(Check("collision", not hits, "; ".join(h.text() for h in hits[:3]) or "the mounted tool is clear"))
        v.sim_time = t_move + float(ins.params.get("duration", DEFAULTS["tool_change_s"]))

    def _op_wait(self, arm: Arm, ins: Instruction, v: Verdict) -> None:
        for key in ("duration", "seconds", "duration_s", "time"):
            value = ins.params.get(key)
            if isinstance(value, (int, float)) and not isinstance(value, bool):
                v.sim_time = max(0.0, float(value))
                break
        if ins.params.get("assemble"):
            self._assemble(ins.params["assemble"])

    # ================================================================== pictures
    def _frame(self, label: str, station: int) -> None:
        if self.options.frames is None and self.options.gif is None:
            return
        from assemplanner.sim.render import snapshot

        cell = self.state.cell
        w, h = self.options.frame_size
        image = snapshot(cell, station, w, h)
        if self.options.frames is not None:
            self.options.frames.mkdir(parents=True, exist_ok=True)
            safe = "".join(ch if ch.isalnum() or ch in "-_." else "_" for ch in label)
            path = self.options.frames / f"{len(self.frames) + 1:04d}-{safe}.png"
            image.save(path)
            self.frames.append(str(path))
        if self.options.gif is not None:
            self.gif_frames.append(image.convert("P", palette=1, colors=128) if False else image)

    def _write_gif(self) -> Optional[str]:
        if self.options.gif is None or not self.gif_frames:
            return None
        path = Path(self.options.gif)
        path.parent.mkdir(parents=True, exist_ok=True)
        first, *rest = self.gif_frames
        first.save(path, save_all=True, append_images=rest, duration=400, loop=0)
        return str(path)


def spot_grid(box_size, item_size) -> list[tuple[float, float]]:
    """Offsets on a box's top for items, best first: a grid 10 cm apart (the open gripper spans 12 cm across
    its fingers), then the spots of a denser grid (8 cm across y) for a crowded tray."""
    out: list[tuple[float, float]] = []
    for pitch_x, pitch_y in ((0.10, 0.10), (0.10, 0.08)):
        nx = max(1, int((box_size[0] - item_size[0]) / pitch_x + 1e-9) + 1)
        ny = max(1, int((box_size[1] - item_size[1]) / pitch_y + 1e-9) + 1)
        for ky in range(ny):
            for kx in range(nx):
                spot = (round((-(nx - 1) / 2 + kx) * pitch_x, 4), round((-(ny - 1) / 2 + ky) * pitch_y, 4))
                if spot not in out:
                    out.append(spot)
    return out


def _top(cell: Cell, body: int) -> tuple[float, float, float]:
    pos, _ = cell.pose(body)
    size = cell.bodies[body].size or (0, 0, 0)
    return (pos[0], pos[1], pos[2] + size[2] / 2)


def _speed(pb, body: int) -> float:
    lin, _ = pb.getBaseVelocity(body)
    return math.sqrt(sum(v * v for v in lin))


def _carrier_time(src, dst) -> float:
    return math.dist(src, dst) / CARRIER_SPEED + CARRIER_HANDLING
