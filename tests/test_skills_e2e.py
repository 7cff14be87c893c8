"""End to end: the planner's real plans (prv1, and products of the paper's documents) to robot programs and Cypher."""

from __future__ import annotations

import json
import shutil

import pytest
from kbtools import cli

from assemplanner.skills import map_plan
from assemplanner.skills.cypher import load_into_kuzu, open_engine, program_cypher


def rows(conn, query):
    res = conn.execute(query)
    out = []
    while res.has_next():
        out.append(res.get_next())
    return out


def assert_round_trip(program):
    pytest.importorskip("ladybug")
    _db, conn = open_engine()
    load_into_kuzu(program_cypher(program, "kuzu"), conn)
    n_ins = sum(len(st["instructions"]) for st in program["stations"])
    assert rows(conn, "MATCH (n:Instruction) RETURN count(n)") == [[n_ins]]
    assert rows(conn, "MATCH (n:Subtask) RETURN count(n)") == [[len(program["subtasks"])]]
    succ = dict(map(tuple, rows(conn, "MATCH (a:Instruction)-[:NEXT]->(b:Instruction) RETURN a.id, b.id")))
    first = dict(map(tuple, rows(conn, "MATCH (w:Workstation)-[:FIRST]->(i:Instruction) RETURN w.number, i.id")))
    for st in program["stations"]:
        walked, cur = [], first.get(st["index"])
        while cur is not None:
            walked.append(cur)
            cur = succ.get(cur)
        assert walked == [i["id"] for i in st["instructions"]]


def assert_complete(plan, program):
    assert [s["id"] for s in program["subtasks"]] == [s["id"] for s in plan["subtasks"]]
    assert all(s["skill"] and s["rule"] for s in program["subtasks"])
    assert {s["step"] for s in program["subtasks"] if s["action"] == "process"} == {s["index"] for s in plan["steps"]}
    for st in program["stations"]:
        for ins in st["instructions"]:
            assert len(ins["target"]["position"]) == 3 and len(ins["target"]["orientation"]) == 4
            assert ins["params"] or ins["op"] == "mov", ins
    red = program["redundancy"]
    assert red["after"] < red["before"] and red["after"] == sum(len(st["instructions"]) for st in program["stations"])


def test_plan_writes_programs_that_skills_map_agrees_with(tmp_path):
    plan_file, program_file = tmp_path / "PLAN.json", tmp_path / "PROGRAM.json"
    res = cli("plan", "assemble one valve", "-o", str(plan_file), "--program", str(program_file))
    assert res.returncode == 0, res.stderr
    plan = json.loads(plan_file.read_text())
    program = json.loads(program_file.read_text())
    assert program["product"] == "prv1" and len(program["stations"]) == len(plan["stations"])
    assert_complete(plan, program)
    again = tmp_path / "again.json"
    res = cli("skills", "map", str(plan_file), "-o", str(again))
    assert res.returncode == 0, res.stderr
    assert json.loads(again.read_text())["stations"] == program["stations"]
    assert_round_trip(program)
    # step 7 of prv1 is "Apply torque": a screw with the default torque, said to be one
    screw = next(i for st in program["stations"] for i in st["instructions"]
                 if i["op"] == "screw" and i["subtask"] in {s["id"] for s in program["subtasks"] if s["step"] == 7})
    assert screw["params"]["torque"] == 5 and screw["sources"]["torque"] == "default"


@pytest.fixture(scope="module")
def paper_kb(tmp_path_factory, request):
    from assemplanner.knowledge.store import open_knowledge_base

    paper = request.config.rootpath / "benchmarks" / "data" / "assemplanner-paper" / "QA"
    folder = tmp_path_factory.mktemp("paper-kb")
    for name in ("data_valve.txt", "data_connector.txt"):
        shutil.copyfile(paper / name, folder / name)
    with open_knowledge_base(kb_dir=folder) as kb:
        yield kb, folder


@pytest.mark.parametrize("pid", ["cm1", "cm16", "cn1", "cn10"])
def test_products_of_the_paper_plan_map_and_round_trip(paper_kb, pid):
    from assemplanner.plan.agent import Request
    from assemplanner.plan.planner import make_plan
    from assemplanner.plan.scenes import generate_scene

    kb, folder = paper_kb
    product = kb.load_product(pid)
    scene = generate_scene([product], 5, f"test-{pid}")
    kind = next(p["kind"] for p in kb.products() if p["id"] == pid)
    plan = make_plan(Request(f"assemble one {kind} {pid}"), kb, scene, kb_dir=folder).plan
    assert plan["status"] == "complete"
    program = map_plan(plan, scene)
    assert_complete(plan, program)
    assert_round_trip(program)
