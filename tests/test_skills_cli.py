"""`assemplanner skills map|export|rules` as a user runs them (the real console script)."""

from __future__ import annotations

import json

import pytest
from kbtools import cli
from skills_plans import PRV1_STATIONS, make_plan, prv1_steps, step

from assemplanner.scene import load_scene, scene_path


@pytest.fixture(scope="module")
def plan_file(tmp_path_factory):
    scene = load_scene()
    plan = make_plan(prv1_steps(), PRV1_STATIONS, scene, scene_source=scene_path())
    path = tmp_path_factory.mktemp("skills") / "PLAN.json"
    path.write_text(json.dumps(plan))
    return path


def test_map_writes_the_program_and_prints_a_summary(plan_file, tmp_path):
    out = tmp_path / "PROGRAM.json"
    res = cli("skills", "map", str(plan_file), "-o", str(out))
    assert res.returncode == 0, res.stderr
    program = json.loads(out.read_text())
    assert program["format"] == "assemplanner-program/1" and program["product"] == "prv1"
    assert [st["index"] for st in program["stations"]] == [1, 2, 3, 4, 5]
    red = program["redundancy"]
    assert f"saved {red['saved']} of {red['before']}" in res.stdout
    ins = program["stations"][0]["instructions"][0]
    assert set(ins) >= {"id", "subtask", "skill", "op", "target", "object", "params"}
    assert set(ins["target"]) == {"position", "orientation"}


def test_map_json_and_text(plan_file):
    res = cli("skills", "map", str(plan_file), "--json")
    assert res.returncode == 0, res.stderr
    program = json.loads(res.stdout)
    res = cli("skills", "map", str(plan_file), "--text")
    assert res.returncode == 0, res.stderr
    lines = res.stdout.splitlines()
    assert lines[0].startswith("; robot program for prv1")
    n = sum(1 for line in lines if line.startswith("  I"))
    assert n == program["redundancy"]["after"]
    assert any(" screw " in line and "torque=" in line for line in lines)


def test_export_cypher_both_dialects_and_rules(plan_file, tmp_path):
    for dialect in ("neo4j", "kuzu"):
        out = tmp_path / f"plan-{dialect}.cypher"
        res = cli("skills", "export", str(plan_file), "--format", "cypher", "--dialect", dialect, "-o", str(out))
        assert res.returncode == 0, res.stderr
        text = out.read_text(encoding="utf-8")
        assert ("CREATE NODE TABLE" in text) == (dialect == "kuzu")
        assert "MATCH (a:Workstation {key: 'prv1/W1'}), (b:Instruction {key: 'prv1/I0001'})" in text
    program = tmp_path / "PROGRAM.json"
    assert cli("skills", "map", str(plan_file), "-o", str(program)).returncode == 0
    res = cli("skills", "export", str(program), "--dialect", "kuzu")
    assert res.returncode == 0 and res.stdout == (tmp_path / "plan-kuzu.cypher").read_text(encoding="utf-8")
    res = cli("skills", "export", "--format", "rules")
    assert res.returncode == 0, res.stderr
    assert res.stdout.count("MERGE (s)-[:USES_SKILL]->(k)") >= 20


def test_rules_table(tmp_path):
    res = cli("skills", "rules")
    assert res.returncode == 0, res.stderr
    for rule in ("press-fit", "rubber-ring", "screw", "pre-tighten", "transfer", "inspect"):
        assert rule in res.stdout
    res = cli("skills", "rules", "--json")
    data = json.loads(res.stdout)
    assert data["rules"][0]["id"] == "pick-tool" and "screw" in data["skills"]
    (tmp_path / "skill_rules.json").write_text(json.dumps({"rules": [
        {"id": "mine", "match": {"action": "process", "op_type": "insertion"}, "skill": "press_fit"}]}))
    data = json.loads(cli("skills", "rules", "--kb", str(tmp_path), "--json").stdout)
    assert data["rules"][0]["id"] == "mine"


def test_errors_are_one_line_and_exit_2(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text("{\n  nope")
    res = cli("skills", "map", str(bad))
    assert res.returncode == 2 and res.stderr.startswith(f"error: {bad}:2:") and "Traceback" not in res.stderr
    plan = {"format": "assemplanner-plan/1", "product": "x", "steps": [step(1, "Weld-free thing", "other")],
            "stations": [{"index": 1, "steps": [1]}],
            "subtasks": [{"id": "S001", "station": 1, "action": "process", "step": 1}]}
    path = tmp_path / "p.json"
    path.write_text(json.dumps(plan))
    res = cli("skills", "map", str(path))
    assert res.returncode == 2 and "S001 (step 1 'Weld-free thing')" in res.stderr and "Traceback" not in res.stderr
    res = cli("skills", "export", str(path), "--dialect", "gremlin")
    assert res.returncode == 2 and "--dialect" in res.stderr
