"""Each replay check passing and failing on hand-made programs (the program JSON of issue 10)."""

from __future__ import annotations

import json
import os
import struct
import subprocess
from pathlib import Path

import pytest

from assemplanner.errors import InputError
from assemplanner.scene import load_scene
from assemplanner.sim import Options, replay
from assemplanner.sim.program import parse_program
from kbtools import EXE, cli

SCENE = load_scene()
WS = SCENE.workstation(1)
DOWN = [1.0, 0.0, 0.0, 0.0]
TRAY = WS.tray.top
RACK = WS.tool_rack.top
FIX = WS.fixture.top
SPOT = (TRAY[0] - 0.1, TRAY[1], TRAY[2])  # where the carrier puts the valve seat
SEAT_H = 0.03  # p202 "valve seat": the default part box (sim.bodies)
GRASP_Z = SPOT[2] + SEAT_H / 2
WORK_TOP = FIX[2] + 0.02  # the work piece plate on the fixture


def mov(i, x, y, z, **params):
    return {"id": i, "op": "mov", "target": {"position": [x, y, z], "orientation": DOWN}, "params": params}


def pick_and_place(release_z=None, settle=None):
    """Valve seat from the tray onto the work piece; `release_z` lets go of it elsewhere."""
    place_z = WORK_TOP + SEAT_H / 2 + 0.001
    rz = place_z if release_z is None else release_z
    rel = {"id": "1.7", "op": "release", "target": {"position": [FIX[0], FIX[1], rz], "orientation": DOWN},
           "params": {} if settle is None else {"settle": settle}}
    return [
        mov("1.1", SPOT[0], SPOT[1], GRASP_Z + 0.1),
        mov("1.2", SPOT[0], SPOT[1], GRASP_Z),
        {"id": "1.3", "op": "grasp", "object": "p202"},
        mov("1.4", SPOT[0], SPOT[1], GRASP_Z + 0.1),
        mov("1.5", FIX[0], FIX[1], place_z + 0.1),
        mov("1.6", FIX[0], FIX[1], rz),
        rel,
        mov("1.8", FIX[0], FIX[1], place_z + 0.1),
    ]


def program(instructions, load=None, setup=True):
    station = {"index": 1, "robot": "Robot 1", "instructions": instructions}
    if load is not None:
        station["load"] = load
    data = {"product": "prv1", "stations": [station]}
    if setup:
        data["setup"] = [{"id": "C1", "station": 1, "item": "p202", "kind": "part",
                          "to": {"target": "tray", "position": list(SPOT)}}]
    return data


def run(data, **kw):
    return replay(parse_program(data, "test.json"), SCENE, Options(**kw))


def failure(report):
    ff = report.first_failure()
    assert ff is not None, "expected a failed check"
    return ff[0].id, ff[1].name


def checks_of(report, iid):
    v = next(v for v in report.verdicts if v.id == iid)
    return {c.name: c.passed for c in v.checks}


# ---------------------------------------------------------------------------------------- passing


def test_pick_and_place_passes_every_check():
    r = run(program(pick_and_place(), load=60))
    assert r.passed, r.first_failure()
    assert checks_of(r, "1.2") == {"reachable": True, "joint_limits": True, "collision": True}
    assert checks_of(r, "1.3") == {"object": True}
    assert checks_of(r, "1.7") == {"at_target": True, "at_rest": True}
    assert [v.status for v in r.setup] == ["pass"]
    assert {c.name for c in r.setup[0].checks} == {"collision", "at_rest", "at_target"}
    st = r.stations[0]
    assert st.time_check.passed and 0 < st.sim_time < 60
    d = r.to_dict()
    assert d["format"] == "assemplanner-replay/1" and d["passed"] and d["first_failure"] is None
    assert d["tolerances"]["ik_position_m"] == 0.005 and d["tolerances"]["release_orientation_deg"] == 5.0
    assert d["counts"] == {"instructions": 8, "passed": 8, "failed": 0, "skipped": 0, "carrier_moves": 1,
                           "carrier_failed": 0}
    json.dumps(d)


def test_an_implied_set_up_puts_the_item_under_the_first_grasp():
    r = run(program(pick_and_place(), setup=False))
    assert r.passed, r.first_failure()
    assert r.setup[0].object == "p202"


def test_tool_change_press_and_screw():
    z_tool = RACK[2] + 0.03
    tools = [
        mov("1.1", RACK[0], RACK[1], z_tool + 0.1),
        mov("1.2", RACK[0], RACK[1], z_tool),
        {"id": "1.3", "op": "tool_change", "object": "pressing tool"},
        mov("1.4", RACK[0], RACK[1], z_tool + 0.1),
    ]
    place = [dict(i, id=f"2.{k}") for k, i in enumerate(pick_and_place(), 1)]
    top = WORK_TOP + SEAT_H
    work = [
        mov("3.1", FIX[0], FIX[1], top + 0.03),
        {"id": "3.2", "op": "press", "object": "p202", "params": {"travel": 0.04}},
        mov("3.3", FIX[0], FIX[1], top + 0.03),
        {"id": "3.4", "op": "screw", "object": "p202", "params": {"travel": 0.04, "turns": 2}},
        mov("3.5", FIX[0], FIX[1], top + 0.1),
    ]
    data = program(tools + place + work)
    data["setup"].append({"id": "C2", "station": 1, "item": "pressing tool", "kind": "tool",
                          "to": {"target": "tool_rack", "position": list(RACK)}})
    r = run(data)
    assert r.passed, r.first_failure()
    assert checks_of(r, "1.3") == {"at_rack": True, "tool": True, "collision": True}
    assert checks_of(r, "3.2") == {"contact": True}
    assert checks_of(r, "3.4") == {"contact": True, "joint_limits": True}


# ---------------------------------------------------------------------------------------- failing


def test_unreachable_target_fails_reachable_at_that_instruction():
    steps = pick_and_place()
    steps.insert(4, mov("1.4b", FIX[0], 1.4, 0.9))  # 1.65 m from the arm's base
    r = run(program(steps))
    assert failure(r) == ("1.4b", "reachable")
    assert [v.status for v in r.verdicts][5:] == ["skipped"] * 4


def test_collision_with_the_table_fails_collision():
    steps = pick_and_place()
    steps.insert(0, mov("1.0", WS.position[0] + 0.25, -0.05, WS.position[2] * 2 - 0.01))  # TCP 1 cm into the table top
    r = run(program(steps))
    assert failure(r) == ("1.0", "collision")
    detail = next(c for c in r.verdicts[0].checks if c.name == "collision").detail
    assert "penetrates table ws1" in detail


def test_carrying_a_part_through_the_fixture_fails_collision():
    steps = pick_and_place()
    steps[5] = mov("1.6", FIX[0], FIX[1], FIX[2] - 0.01)  # the held seat would end up inside the fixture
    r = run(program(steps))
    assert failure(r) == ("1.6", "collision")


def test_release_off_target_fails_at_target():
    r = run(program(pick_and_place(release_z=WORK_TOP + SEAT_H / 2 + 0.05)))  # let go 5 cm above the work piece
    assert failure(r) == ("1.7", "at_target")
    assert checks_of(r, "1.7")["at_rest"]


def test_release_that_has_not_settled_fails_at_rest():
    r = run(program(pick_and_place(release_z=WORK_TOP + SEAT_H / 2 + 0.05, settle=0.05)))
    assert not checks_of(r, "1.7")["at_rest"]


def test_joint_limits():
    ok = run(program([{"id": "1.1", "op": "mov", "params": {"joints": [0, -0.5, 0, -2.0, 0, 1.6, 0.8]}}], setup=False))
    assert ok.passed, ok.first_failure()
    bad = run(program([{"id": "1.1", "op": "mov", "params": {"joints": [0, -0.5, 0, 0.5, 0, 1.6, 0.8]}}], setup=False))
    assert failure(bad) == ("1.1", "joint_limits")


def test_grasp_checks_the_object():
    far = pick_and_place()
    far[1] = mov("1.2", SPOT[0], SPOT[1], GRASP_Z + 0.05)  # 3.5 cm above the seat
    assert failure(run(program(far))) == ("1.3", "object")
    missing = pick_and_place()
    missing[2] = {"id": "1.3", "op": "grasp", "object": "p999"}
    r = run(program(missing))
    assert failure(r) == ("1.3", "object")
    assert "holds no 'p999'" in r.verdicts[2].checks[0].detail


def test_press_into_thin_air_fails_contact():
    steps = [mov("1.1", FIX[0], FIX[1], WORK_TOP + 0.15), {"id": "1.2", "op": "press", "params": {"travel": 0.03}}]
    assert failure(run(program(steps, setup=False))) == ("1.2", "contact")


def test_tool_change_away_from_the_rack_fails():
    steps = [mov("1.1", FIX[0], FIX[1], WORK_TOP + 0.1), {"id": "1.2", "op": "tool_change", "object": "pressing tool"}]
    assert failure(run(program(steps, setup=False))) == ("1.2", "at_rack")


def test_station_time_against_the_planned_load():
    steps = [{"id": "1.1", "op": "wait", "params": {"duration": 30}}]
    assert run(program(steps, load=30, setup=False)).passed
    r = run(program(steps, load=20, setup=False))
    assert failure(r) == ("station 1", "station_time")


def test_bad_programs_are_input_errors():
    with pytest.raises(InputError, match=r"stations\[0\]\.instructions\[0\]"):
        parse_program({"stations": [{"index": 1, "instructions": [{"op": "fly"}]}]}, "p.json")
    with pytest.raises(InputError, match="target"):
        parse_program({"stations": [{"index": 1, "instructions": [{"op": "mov"}]}]}, "p.json")
    with pytest.raises(InputError, match="workstation 9"):
        run({"stations": [{"index": 9, "instructions": []}]})


# ---------------------------------------------------------------------------------------- the command


def _png_size(path: Path):
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", data[16:24])


def test_cli_report_frames_and_gif(tmp_path):
    prog = tmp_path / "program.json"
    prog.write_text(json.dumps(program(pick_and_place())))
    res = cli("replay", str(prog), "--report", str(tmp_path / "r.json"), "--frames", str(tmp_path / "frames"),
              "--gif", str(tmp_path / "run.gif"), "--size", "160x120")
    assert res.returncode == 0, res.stderr
    assert "every check passed" in res.stdout
    report = json.loads((tmp_path / "r.json").read_text())
    assert report["passed"] and len(report["instructions"]) == 8
    frames = sorted((tmp_path / "frames").glob("*.png"))
    assert frames and report["frames"] == [str(f) for f in frames]
    assert _png_size(frames[-1]) == (160, 120)
    from PIL import Image

    with Image.open(frames[-1]) as im:
        im.load()
        colours = im.convert("RGB").getcolors(maxcolors=1 << 16)
        assert colours is None or len(colours) > 20  # a rendered scene, not a blank picture
    with Image.open(tmp_path / "run.gif") as gif:
        assert gif.format == "GIF" and gif.n_frames == len(frames)


def test_cli_failure_names_instruction_and_check(tmp_path):
    steps = pick_and_place()
    steps.insert(4, mov("1.4b", FIX[0], 1.4, 0.9))
    prog = tmp_path / "unreachable.json"
    prog.write_text(json.dumps(program(steps)))
    res = cli("replay", str(prog), "--json")
    assert res.returncode == 1
    assert "instruction 1.4b" in res.stderr and "reachable" in res.stderr
    assert "Traceback" not in res.stderr
    d = json.loads(res.stdout)  # stdout is only the report, no pybullet banner
    assert d["first_failure"]["id"] == "1.4b" and d["first_failure"]["check"] == "reachable"


def test_cli_bad_input_exits_2(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"stations": [\n  {"index": 1,\n')
    res = cli("replay", str(bad))
    assert res.returncode == 2 and "bad.json:" in res.stderr and "Traceback" not in res.stderr
    res = cli("replay", str(tmp_path / "nope.json"))
    assert res.returncode == 2


def test_carrier_checks_the_stock():
    data = program([{"id": "1.1", "op": "wait"}])
    data["setup"] = [{"id": "C1", "station": 1, "item": "p999", "kind": "part", "to": {"target": "tray"}}]
    assert failure(run(data)) == ("C1", "stock")
    # The valve cell holds one O-ring tool: a second delivery of it has nothing left to take.
    data["setup"] = [{"id": f"C{k}", "station": 1, "item": "O-ring tool", "kind": "tool", "to": {"target": "tool_rack"}}
                     for k in (1, 2)]
    r = run(data)
    assert failure(r) == ("C2", "stock") and r.setup[0].passed


def test_tool_change_needs_the_tool_at_the_station():
    z_tool = RACK[2] + 0.03
    steps = [mov("1.1", RACK[0], RACK[1], z_tool), {"id": "1.2", "op": "tool_change", "object": "pressing tool"}]
    r = run(program(steps, setup=True))  # only the valve seat was delivered
    assert failure(r) == ("1.2", "tool")
    assert "has been brought" in r.verdicts[1].failed_check().detail


def test_gui_without_a_display_is_an_input_error(tmp_path):
    prog = tmp_path / "p.json"
    prog.write_text(json.dumps(program([{"id": "1.1", "op": "wait"}], setup=False)))
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    res = subprocess.run([EXE, "replay", str(prog), "--gui"], env=env, capture_output=True, text=True, timeout=120)
    assert res.returncode == 2 and "--gui" in res.stderr and "display" in res.stderr
