"""The prv1 plan end to end, as a user runs it from the installed console script: plan, skills map, replay."""

from __future__ import annotations

import copy
import json

import pytest

from kbtools import cli


@pytest.fixture(scope="module")
def prv1(tmp_path_factory):
    """A fresh home (the store is built from the packaged KB), the plan and its skills program."""
    home = tmp_path_factory.mktemp("replay-home")
    env = {"ASSEMPLANNER_HOME": str(home)}
    plan = home / "plan.json"
    res = cli("plan", "assemble one valve", "--json", env=env)
    assert res.returncode == 0, res.stderr
    plan.write_text(res.stdout)
    program = home / "program.json"
    res = cli("skills", "map", str(plan), "-o", str(program), env=env)
    assert res.returncode == 0, res.stderr
    return home, env, plan, program


def test_prv1_plan_replays_with_every_check_passing(prv1):
    home, env, plan, _ = prv1
    report = home / "report.json"
    res = cli("replay", str(plan), "--report", str(report), env=env)
    assert res.returncode == 0, res.stdout + res.stderr
    assert "every check passed" in res.stdout
    d = json.loads(report.read_text())
    assert d["passed"] and d["input"] == "plan" and d["mapping"] == "skills"
    assert [s["index"] for s in d["stations"]] == [1, 2, 3, 4, 5]
    assert all(s["status"] == "pass" and s["time_check"]["passed"] for s in d["stations"])
    planned = json.loads(plan.read_text())
    assert [s["load"] for s in d["stations"]] == [s["load"] for s in planned["stations"]]
    # Every part of every step reached the line: one delivery per plan place subtask.
    places = [t for t in planned["subtasks"] if t["action"] == "place"]
    deliveries = [v for v in d["setup"] if v["op"] == "carry"]
    assert len(deliveries) == len(places) and all(v["status"] == "pass" for v in d["setup"])
    ops = {v["op"] for v in d["instructions"]}
    assert {"mov", "grasp", "release", "press", "screw", "tool_change"} <= ops
    assert d["real_time_factor"] > 1


def test_prv1_program_replays_and_the_direct_reading_agrees(prv1):
    _, env, plan, program = prv1
    res = cli("replay", str(program), "--json", env=env)
    assert res.returncode == 0, res.stderr
    d = json.loads(res.stdout)
    assert d["passed"] and d["input"] == "program"
    assert [s["load"] for s in d["stations"]] == [226, 240, 205, 237, 227]  # from the plan the program names
    res = cli("replay", str(plan), "--mapping", "direct", "--json", env=env)
    assert res.returncode == 0, res.stderr
    assert json.loads(res.stdout)["mapping"] == "direct"


def test_a_broken_skills_program_fails_at_the_right_instruction(prv1):
    home, env, _, program = prv1
    data = json.loads(program.read_text())
    broken = copy.deepcopy(data)
    st = broken["stations"][1]
    # The first move of station 2's first process subtask: out of the arm's reach.
    process = {s["id"] for s in broken["subtasks"] if s["action"] == "process"}
    target = next(i for i in st["instructions"] if i["subtask"] in process and i["op"] == "mov")
    target["target"]["position"] = [st["robot_base"]["position"][0], 1.5, 0.9]
    path = home / "broken.json"
    path.write_text(json.dumps(broken))
    res = cli("replay", str(path), "--json", env=env)
    assert res.returncode == 1
    d = json.loads(res.stdout)
    assert d["first_failure"]["id"] == target["id"] and d["first_failure"]["check"] == "reachable"
    assert f"instruction {target['id']}" in res.stderr
    # The other stations still ran and passed.
    assert [s["status"] for s in d["stations"]] == ["pass", "fail", "pass", "pass", "pass"]
