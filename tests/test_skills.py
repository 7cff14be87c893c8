"""Skill mapping (paper §4.4): rules per family, unmapped operations, parameters, redundancy removal."""

from __future__ import annotations

import json

import pytest
from skills_plans import FAMILIES, PRV1_STATIONS, make_plan, process_plan, prv1_steps, step

from assemplanner.errors import InputError
from assemplanner.scene import load_scene
from assemplanner.skills import load_rules, map_plan, to_text
from assemplanner.skills.params import extract


@pytest.fixture(scope="module")
def scene():
    return load_scene()


def instructions(program, subtask):
    return [i for st in program["stations"] for i in st["instructions"] if i["subtask"] == subtask]




@pytest.mark.parametrize("operation,description,op_type,tool,skill,core,params", FAMILIES, ids=[f[4] + ":" + f[0] for f in FAMILIES])
def test_each_rule_family_maps_to_its_skill_with_its_values(scene, operation, description, op_type, tool, skill, core, params):
    steps = [step(1, "Load base", "insertion", ["general tool"], [("b1", "base", 1, "base")]),
             step(2, operation, op_type, [tool] if tool else [], [], duration=12, description=description)]
    program = map_plan(process_plan(steps), scene)
    sub = program["subtasks"][1]
    assert sub["skill"] == skill
    ins = instructions(program, sub["id"])
    assert ins, "every subtask yields instructions"
    last_core = [i for i in ins if i["op"] == core][-1]
    for name, value in params.items():
        assert last_core["params"][name] == value, (name, last_core["params"])
    assert all(set(i["target"]) == {"position", "orientation"} and len(i["target"]["position"]) == 3
               and len(i["target"]["orientation"]) == 4 for i in ins)


def test_values_say_where_they_came_from(scene):
    steps = [step(1, "Apply torque", "screw_tightening", ["thread tightening tool"], [], duration=40,
                  description="Tighten to 25 N-m."),
             step(2, "Press-fit bushing", "press_fit", ["pressing tool"], [], description="Press it home.")]
    program = map_plan(process_plan(steps), scene)
    screw = next(i for i in instructions(program, "S001") if i["op"] == "screw")
    assert screw["params"]["torque"] == 25 and screw["sources"]["torque"] == "text"
    assert screw["sources"]["speed"] == "default"
    press = next(i for i in instructions(program, "S002") if i["op"] == "press")
    assert press["params"] == {"force": 500} and "depth" not in press["params"]  # optional, not said: left out


def test_value_patterns():
    rules = load_rules()
    p = rules.patterns
    assert extract(p["torque"], "tighten to 25 N-m") == 25
    assert extract(p["torque"], "torque 2.5 N·m") == 2.5
    assert extract(p["torque"], "at 12 Nm") == 12
    assert extract(p["force"], "tighten to 25 N-m") is None  # a torque is not a force
    assert extract(p["force"], "press with 1.5 kN") == 1500
    assert extract(p["depth"], "to 0.4 cm") == 4
    assert extract(p["pressure"], "blow at 500 kPa") == 5


def test_an_operation_no_rule_maps_is_an_error_naming_the_step(scene):
    steps = [step(1, "Insert pin", "insertion", ["general tool"]),
             step(2, "Frobnicate the flange", "other", ["general tool"])]
    with pytest.raises(InputError) as err:
        map_plan(process_plan(steps), scene, where="plan.json")
    msg = str(err.value)
    assert "S002" in msg and "step 2" in msg and "Frobnicate the flange" in msg and "'other'" in msg
    assert err.value.where == "plan.json"


def test_a_missing_required_value_is_an_error_naming_the_subtask_and_parameter(scene, tmp_path):
    # A knowledge base that demands a stated torque (no default): a step that states none fails.
    (tmp_path / "skill_rules.json").write_text(json.dumps({"skills": {"screw_stated": {
        "label": "Screw (torque from the document)", "base": "screw",
        "params": {"torque": {"from": ["text"], "pattern": "torque", "required": True, "unit": "N·m"}}}},
        "rules": [{"id": "screw-stated", "match": {"action": "process", "op_type": "screw_tightening"}, "skill": "screw_stated"}]}))
    rules = load_rules(tmp_path)
    ok = [step(1, "Apply torque", "screw_tightening", ["driver"], [], description="Tighten to 8 N-m.")]
    program = map_plan(process_plan(ok), scene, rules)
    assert next(i for i in instructions(program, "S001") if i["op"] == "screw")["params"]["torque"] == 8
    bad = [step(1, "Insert pin", "insertion", ["general tool"]),
           step(2, "Apply torque", "screw_tightening", ["driver"], [], description="Tighten the bonnet.")]
    with pytest.raises(InputError) as err:
        map_plan(process_plan(bad), scene, rules)
    msg = str(err.value)
    assert "S002" in msg and "'torque'" in msg and "Apply torque" in msg


def test_a_duration_is_required_for_a_dwell(scene):
    s = step(1, "CCD inspection", "inspection", ["camera"])
    s["duration"] = None
    with pytest.raises(InputError, match=r"S001 .*'duration'"):
        map_plan(process_plan([s]), scene)


def test_a_pose_the_scene_lacks_is_an_error_naming_the_subtask(scene):
    plan = make_plan(prv1_steps(), PRV1_STATIONS, scene)
    pick = next(s for s in plan["subtasks"] if s["action"] == "pick")
    pick["from"]["slot"] = "shelf-9-slot-99"
    with pytest.raises(InputError, match=rf"{pick['id']} .*'target'.*shelf-9-slot-99"):
        map_plan(plan, scene)
    # a station the scene has no workstation for
    steps = [step(1, "Insert pin", "insertion", ["general tool"])]
    plan = process_plan(steps * 1, stations=[[1]])
    plan["stations"] = [{"index": 9, "steps": [1]}]
    plan["subtasks"][0]["station"] = 9
    with pytest.raises(InputError, match=r"S001 .*'target'.*no workstation 9"):
        map_plan(plan, scene)


def test_redundancy_removal_counts_on_a_hand_made_plan(scene):
    steps = [step(1, "Insert pin", "insertion", ["general tool"], [("b1", "block", 1, "base"), ("a1", "pin", 1, "assembly")]),
             step(2, "Press pin", "press_fit", ["general tool"], [("b1", "block", 1, "base")]),
             step(3, "Tighten", "screw_tightening", ["driver"], [("b1", "block", 1, "base")], description="to 25 N-m")]
    program = map_plan(process_plan(steps), scene)
    # Expanded: S001 1 + 2 parts x 5 + 3 + 1 = 15, S002 1 + 3 + 1 = 5, S003 5: 25.
    # Tool changes to the gripper already held (2) and to the general tool kept (1): 3.
    # End/Start on the same base part b1 between S001/S002 and S002/S003: 2 x 2 = 4.
    # S002's move to the fixture the arm reached in S001: 1.
    red = program["redundancy"]
    assert red["before"] == 25
    assert red["removed"] == {"tool_change": 3, "end_start": 4, "same_pose": 1}
    assert red["after"] == 17 == len(program["stations"][0]["instructions"])
    assert red["saved"] == 8
    ops = [i["op"] for i in program["stations"][0]["instructions"]]
    assert ops == ["mov", "mov", "grasp", "mov", "release", "mov", "grasp", "mov", "release", "tool_change", "mov", "press",
                   "press", "tool_change", "mov", "screw", "mov"]
    assert ops.count("tool_change") == 2


def test_a_different_base_part_keeps_the_end_and_start(scene):
    steps = [step(1, "Insert pin", "insertion", ["general tool"], [("b1", "block", 1, "base")]),
             step(2, "Insert pin", "insertion", ["general tool"], [("b2", "other block", 1, "base")])]
    program = map_plan(process_plan(steps), scene)
    assert program["redundancy"]["removed"]["end_start"] == 0
    # the re-approach to the same pose still goes, as a move to where the arm is
    assert program["redundancy"]["removed"]["same_pose"] >= 1


def test_prv1_every_subtask_maps_and_every_instruction_has_its_parameters(scene):
    plan = make_plan(prv1_steps(), PRV1_STATIONS, scene)
    program = map_plan(plan, scene)
    assert [s["id"] for s in program["subtasks"]] == [s["id"] for s in plan["subtasks"]]
    assert all(s["skill"] for s in program["subtasks"])
    procs = {s["step"]: s["skill"] for s in program["subtasks"] if s["action"] == "process"}
    assert procs[1] == "rubber_ring_assembly" and procs[2] == "press_fit" and procs[6] == "pre_tighten" and procs[7] == "screw"
    ids = [i["id"] for st in program["stations"] for i in st["instructions"]]
    assert ids == [f"I{k:04d}" for k in range(1, len(ids) + 1)]
    for st in program["stations"]:
        assert st["robot"] == f"Robot {st['index']}" and st["robot_model"]
        for ins in st["instructions"]:
            assert ins["op"] in ("mov", "grasp", "release", "press", "screw", "tool_change", "wait")
            assert set(ins) >= {"id", "subtask", "skill", "op", "target", "object", "params"}
            if ins["op"] in ("press", "screw", "tool_change", "grasp", "release"):
                assert ins["params"], ins
    red = program["redundancy"]
    assert red["after"] < red["before"] and red["after"] == len(ids)
    assert sum(st["redundancy"]["after"] for st in program["stations"]) == red["after"]
    # poses come from the scene: the pick of a part rests where its slot is
    pick = next(s for s in plan["subtasks"] if s["action"] == "pick" and s["kind"] == "part")
    grasp = next(i for i in instructions(program, pick["id"]) if i["op"] == "grasp")
    assert grasp["target"]["position"] == [round(x, 4) for x in scene.slot(pick["from"]["slot"]).position]
    place = next(s for s in plan["subtasks"] if s["action"] == "place" and s["kind"] == "part")
    release = next(i for i in instructions(program, place["id"]) if i["op"] == "release")
    assert release["target"]["position"] == [round(x, 4) for x in scene.workstation(place["station"]).tray.top]
    text = to_text(program)
    assert "STATION 5" in text and "screw" in text and "torque=5" in text


def test_a_knowledge_base_rule_is_tried_first(scene, tmp_path):
    (tmp_path / "skill_rules.json").write_text(json.dumps({"rules": [
        {"id": "o-ring-by-press", "match": {"action": "process", "op_type": "oring_fitting", "tool": "o-ring"},
         "skill": "press_fit", "defaults": {"force": 75}}]}))
    rules = load_rules(tmp_path)
    assert rules.rules[0].id == "o-ring-by-press" and rules.rules[0].source.endswith("skill_rules.json")
    steps = [step(1, "Install O-ring", "oring_fitting", ["O-ring tool"])]
    program = map_plan(process_plan(steps), scene, rules)
    assert program["subtasks"][0]["skill"] == "press_fit" and program["subtasks"][0]["rule"] == "o-ring-by-press"
    press = next(i for i in instructions(program, "S001") if i["op"] == "press")
    assert press["params"]["force"] == 75


def test_bad_rule_files_are_input_errors(tmp_path):
    bad = tmp_path / "skill_rules.json"
    bad.write_text('{"rules": [{"id": "x", "skill": "nope", "match": {}}]}')
    with pytest.raises(InputError, match="nope"):
        load_rules(bad)
    bad.write_text('{"rules": [{"id": "x", "skill": "pick", "match": {"colour": "red"}}]}')
    with pytest.raises(InputError, match="colour"):
        load_rules(bad)
    bad.write_text('{"skills": {"s": {"start": [{"op": "fly"}], "operation": [], "end": []}}}')
    with pytest.raises(InputError, match="fly"):
        load_rules(bad)
    bad.write_text("{not json")
    with pytest.raises(InputError) as err:
        load_rules(bad)
    assert err.value.where.startswith(str(bad))


def test_the_packaged_rules_cover_every_operation_type():
    from assemplanner.knowledge.optypes import types

    rules = load_rules()
    for op_type in types():
        facts = {"action": "process", "kind": None, "op_type": op_type, "operation": "", "tool": None}
        rule = rules.find(facts)
        if op_type == "other":
            assert rule is None  # deliberately unmapped: an error, not a silent default
        else:
            assert rule is not None, op_type
