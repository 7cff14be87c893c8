"""The replay's cell: one pybullet body per scene object, where the scene graph puts it."""

from __future__ import annotations

import math

import pytest

from assemplanner.scene import load_scene
from assemplanner.scene.layout import Item, lay_out
from assemplanner.sim.bodies import body_kind, table
from assemplanner.sim.cell import build_cell


def _close(a, b, tol=1e-3):
    return math.dist(a, b) <= tol


@pytest.fixture(scope="module")
def valve():
    scene = load_scene()
    cell = build_cell(scene)
    yield scene, cell
    cell.close()


def test_body_count_matches_the_scene(valve):
    scene, cell = valve
    counts = {k: len(cell.of_kind(k)) for k in ("floor", "room", "shelf", "table", "fixture", "tray", "tool_rack",
                                                "robot", "part", "tool")}
    assert counts == {
        "floor": 1, "room": len(scene.rooms), "shelf": len(scene.shelves), "table": len(scene.workstations),
        "fixture": len(scene.workstations), "tray": len(scene.workstations), "tool_rack": len(scene.workstations),
        "robot": len(scene.workstations),
        "part": sum(s.kind == "part" for s in scene.stock), "tool": sum(s.kind == "tool" for s in scene.stock),
    }
    assert counts["robot"] == 5 and counts["part"] == 12 and counts["tool"] == 4
    # pybullet holds exactly these bodies, nothing else.
    assert cell.pb.getNumBodies() == len(cell.bodies)


def test_positions_match_the_scene(valve):
    scene, cell = valve
    for ws in scene.workstations:
        assert _close(cell.pose(cell.named(ws.id).id)[0], ws.position)
        for box in (ws.fixture, ws.tray, ws.tool_rack):
            body = cell.named(box.id)
            assert _close(cell.pose(body.id)[0], box.position)
            lo, hi = cell.pb.getAABB(body.id)
            # The box's extents (pybullet pads AABBs by a small collision margin).
            assert all(abs((h - l) - s) < 0.01 for l, h, s in zip(lo, hi, box.size))
        robot = cell.robots[ws.index]
        origin, orn = cell.base_frame(robot.body)
        assert _close(origin, ws.robot.position)
        yaw = cell.pb.getEulerFromQuaternion(orn)[2]
        assert abs(math.degrees(yaw) - ws.robot.yaw) < 0.01
        assert robot.name == ws.robot.name
    for shelf in scene.shelves:
        body = cell.named(shelf.id)
        assert _close(cell.pose(body.id)[0], shelf.position)
        lo, hi = cell.pb.getAABB(body.id)
        assert all(abs((h - l) - s) < 0.01 for l, h, s in zip(lo, hi, shelf.size))


def test_stock_rests_in_its_slots_and_stays_there(valve):
    scene, cell = valve
    for _ in range(240):  # a second of dynamics: nothing on the shelves moves
        cell.pb.stepSimulation()
    for st in scene.stock:
        body = next(b for b in cell.items(st.item) if b.slot == st.slot)
        assert _close(cell.rest_point(body.id), scene.slot(st.slot).position, 0.002), st.item
        assert body.size == body_kind(st.kind, st.name).size


def test_a_generated_scene_builds_the_same_way():
    items = [Item("drill", "tool", 1), Item("A1", "part", 5, "washer"), Item("A2", "part", None, "housing body")]
    scene = lay_out("tiny", "two stations", 2, items)
    cell = build_cell(scene)
    try:
        assert len(cell.robots) == 2
        assert len(cell.of_kind("part")) == 2 and len(cell.of_kind("tool")) == 1
        assert len(cell.of_kind("shelf")) == len(scene.shelves)
        housing = cell.items("A2")[0]
        assert housing.size == body_kind("part", "housing body").size != body_kind("part", "washer").size
    finally:
        cell.close()


def test_size_table_is_documented():
    rows = table()
    assert {"part (default)", "tool", "workpiece"} <= {r["kind"] for r in rows}
    for r in rows:
        assert all(0 < s <= 0.1 for s in r["size"]) and r["mass"] > 0
        if r["kind"] != "workpiece":  # the work piece stays on the fixture; the rest must fit the gripper
            assert max(r["size"][:2]) < 0.08  # the Panda's gripper opens 8 cm
