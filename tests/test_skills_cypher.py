"""The Cypher export, loaded into a real embedded Cypher engine (LadybugDB, the maintained fork of Kùzu).

Counts and order in the graph are checked against the program JSON, and the process steps
against what SPARQL says about the same product in the knowledge graph.
"""

from __future__ import annotations

import json
import re

import pytest
from skills_plans import FAMILIES, PRV1_STATIONS, make_plan, process_plan, prv1_steps, step

from assemplanner.errors import InputError
from assemplanner.scene import load_scene
from assemplanner.skills import load_rules, map_plan
from assemplanner.skills.cypher import (
    NODES,
    RELS,
    literal,
    load_into_kuzu,
    open_engine,
    program_cypher,
    rules_cypher,
    statements,
)

pytest.importorskip("ladybug", reason="the embedded Cypher engine (pip install ladybug) is a test dependency")


@pytest.fixture(scope="module")
def scene():
    return load_scene()


@pytest.fixture(scope="module")
def prv1_program(scene):
    return map_plan(make_plan(prv1_steps(), PRV1_STATIONS, scene), scene)


def rows(conn, query):
    res = conn.execute(query)
    out = []
    while res.has_next():
        out.append(res.get_next())
    return out


def walk(conn, start: str, label: str, ret: str):
    """Follow NEXT from the node `start` matches (as b), one relationship at a time, to the end of the chain."""
    out = []
    found = rows(conn, start + f"RETURN b.key, {ret}")
    seen = set()
    while found:
        assert len(found) == 1, "a NEXT chain never forks"
        key, *values = found[0]
        assert key not in seen, "a NEXT chain never loops"
        seen.add(key)
        out.append(values)
        found = rows(conn, f"MATCH (a:{label} {{key: {literal(key)}}})-[:NEXT]->(b:{label}) RETURN b.key, {ret}")
    return out


def loaded(program, **kw):
    _db, conn = open_engine()
    load_into_kuzu(program_cypher(program, "kuzu", **kw), conn)
    return _db, conn


def test_prv1_round_trips_with_the_counts_and_order_of_the_program(prv1_program):
    program = prv1_program
    db, conn = loaded(program)
    n_ins = sum(len(st["instructions"]) for st in program["stations"])
    expected = {"Product": 1, "Workstation": len(program["stations"]), "Subtask": len(program["subtasks"]),
                "Skill": len(program["skills"]), "Rule": len(program["rules"]), "Instruction": n_ins}
    for label, n in expected.items():
        assert rows(conn, f"MATCH (n:{label}) RETURN count(n)") == [[n]], label
    expected_rels = {
        "HAS_STATION": len(program["stations"]), "HAS_SUBTASK": len(program["subtasks"]),
        "USES_SKILL": len(program["subtasks"]), "MAPPED_BY": len(program["subtasks"]), "YIELDS": len(program["rules"]),
        "HAS_INSTRUCTION": n_ins, "FIRST": sum(1 for st in program["stations"] if st["instructions"]),
        "NEXT": (len(program["subtasks"]) - 1) + sum(max(0, len(st["instructions"]) - 1) for st in program["stations"]),
    }
    for rel, n in expected_rels.items():
        assert rows(conn, f"MATCH ()-[r:{rel}]->() RETURN count(r)") == [[n]], rel
    # each station's instructions, walked from FIRST along NEXT, are the program's, in its order
    for st in program["stations"]:
        walked = walk(conn, f"MATCH (w:Workstation {{number: {st['index']}}})-[:FIRST]->(b:Instruction) ", "Instruction",
                      "b.id, b.op, b.position, b.params")
        assert [r[0] for r in walked] == [i["id"] for i in st["instructions"]]
        assert [r[1] for r in walked] == [i["op"] for i in st["instructions"]]
        assert [r[2] for r in walked] == [[float(x) for x in i["target"]["position"]] for i in st["instructions"]]
        assert [json.loads(r[3]) for r in walked] == [i["params"] for i in st["instructions"]]
        # and the chain is exactly as long: nothing leads out of the last one
        last = st["instructions"][-1]["id"]
        assert rows(conn, f"MATCH (a:Instruction {{id: '{last}'}})-[:NEXT]->(b) RETURN count(b)") == [[0]]
    # the subtasks' order and their skills
    subs = rows(conn, "MATCH (s:Subtask)-[:USES_SKILL]->(k:Skill) RETURN s.id, k.name, s.station ORDER BY s.seq")
    assert subs == [[s["id"], s["skill"], s["station"]] for s in program["subtasks"]]
    chain = walk(conn, "MATCH (b:Subtask {seq: 1}) ", "Subtask", "b.id")
    assert [r[0] for r in chain] == [s["id"] for s in program["subtasks"]]

def test_the_graph_agrees_with_sparql_about_the_product(prv1_program):
    from assemplanner.knowledge import vocab as v
    from assemplanner.knowledge.store import open_knowledge_base

    with open_knowledge_base() as kb:
        steps = kb.select(v.SPARQL_PREFIXES + """
            SELECT ?index ?type WHERE { GRAPH ?g { ?p a ap:Product ; ap:productId "prv1" ; ap:hasStep ?s .
                                                    ?s ap:stepIndex ?index ; ap:operationType ?type } }""")
        preds = kb.select(v.SPARQL_PREFIXES + """
            SELECT ?a ?b WHERE { GRAPH ?g { ?p a ap:Product ; ap:productId "prv1" ; ap:hasStep ?s, ?t .
                                            ?t ap:predecessor ?s . ?s ap:stepIndex ?a . ?t ap:stepIndex ?b } }""")
    sparql_steps = {int(r["index"].value): r["type"].value for r in steps}
    assert len(sparql_steps) == 12
    db, conn = loaded(prv1_program)
    graph_steps = {r[0]: r[1] for r in rows(conn, "MATCH (s:Subtask {action: 'process'}) RETURN s.step, s.op_type")}
    assert graph_steps == sparql_steps  # every step of the product is one process subtask, of the same type
    seq = {r[0]: r[1] for r in rows(conn, "MATCH (s:Subtask {action: 'process'}) RETURN s.step, s.seq")}
    assert preds and all(seq[int(r["a"].value)] < seq[int(r["b"].value)] for r in preds)  # precedence holds in the NEXT order
    # every step's instructions come after its predecessors' on the line (station, then order)
    first = {r[0]: (r[1], r[2]) for r in rows(conn, "MATCH (s:Subtask {action: 'process'})-[:HAS_INSTRUCTION]->(i:Instruction) "
                                                  "RETURN s.step, min(i.station), min(i.seq)")}
    assert all(first[int(r["a"].value)] < first[int(r["b"].value)] for r in preds)


HOSTILE = ["it's", 'say "hi"', "back\\slash", "tab\there", "new\nline", "cr\rhere", "ünïcödé Ω 漢字 😀",
           "\\'; MATCH (n) DETACH DELETE n; //", "}) RETURN 1 //", "nul\x00bell\x07", "line\u2028sep", "trailing\\"]


def test_hostile_strings_survive_the_export(scene):
    parts = [(f"p{k}", name, 1, "assembly") for k, name in enumerate(HOSTILE)]
    steps = [step(1, "Insert «all» the 'parts'", "insertion", ["tool \"X\" \\ 2"], [("b0", "base\\'", 1, "base"), *parts],
                  description="Insert them; then 'press'.")]
    plan = {"format": "assemplanner-plan/1", "product": "prv'1\\😀", "product_kind": "valve \"kind\"\n",
            "instruction": "assemble 'one'\t\\ valve", "status": "complete", "steps": steps,
            "stations": [{"index": 1, "steps": [1], "workstation": "Work'station\\1", "robot": "Robot \"1\""}],
            "subtasks": [{"id": "S'001\\", "station": 1, "action": "process", "step": 1, "text": HOSTILE[-5]}]}
    program = map_plan(plan, scene)
    script = program_cypher(program, "kuzu")
    assert all(line.endswith(";") or line.startswith("//") for line in script.splitlines())
    db, conn = loaded(program)
    assert rows(conn, "MATCH (p:Product) RETURN p.id, p.kind, p.instruction") == [
        [program["product"], program["product_kind"], program["instruction"]]]
    assert rows(conn, "MATCH (w:Workstation) RETURN w.name, w.robot") == [["Work'station\\1", 'Robot "1"']]
    assert rows(conn, "MATCH (s:Subtask) RETURN s.id, s.text, s.operation, s.tool") == [
        ["S'001\\", HOSTILE[-5], "Insert «all» the 'parts'", 'tool "X" \\ 2']]
    objects = [r[0] for r in rows(conn, "MATCH (i:Instruction) WHERE i.op = 'grasp' RETURN i.object ORDER BY i.seq")]
    assert objects == ["b0"] + [f"p{k}" for k in range(len(HOSTILE))]
    tools = rows(conn, "MATCH (i:Instruction) WHERE i.op = 'tool_change' RETURN i.params")
    assert [json.loads(r[0]) for r in tools] == [{"tool": 'tool "X" \\ 2'}]
    # the literal itself, for each hostile string, round-trips alone
    for text in HOSTILE:
        assert rows(conn, f"RETURN {literal(text)}") == [[text]], repr(text)


def test_the_neo4j_dialect_escapes_the_same_way_and_merges(prv1_program):
    script = program_cypher(prv1_program, "neo4j")
    lines = list(statements(script))
    assert lines[0].startswith("CREATE CONSTRAINT product_key IF NOT EXISTS FOR (n:Product) REQUIRE n.key IS UNIQUE")
    assert sum(1 for s in lines if s.startswith("MERGE (n:")) == 1 + len(prv1_program["stations"]) + len(
        prv1_program["subtasks"]) + len(prv1_program["skills"]) + len(prv1_program["rules"]) + prv1_program["redundancy"]["after"]
    assert all(" CREATE (a)" not in s for s in lines)
    assert literal("a'b\\c\nd\x01") == "'a\\'b\\\\c\\nd\\u0001'"
    with pytest.raises(InputError):
        program_cypher(prv1_program, "gremlin")


def test_the_rules_as_cypher_map_the_graph_as_the_mapper_does(prv1_program, scene):
    db, conn = loaded(prv1_program, skills=False)
    assert rows(conn, "MATCH ()-[r:USES_SKILL]->() RETURN count(r)") == [[0]]
    load_into_kuzu(rules_cypher(load_rules(), "kuzu"), conn)
    got = rows(conn, "MATCH (s:Subtask)-[:USES_SKILL]->(k:Skill) RETURN s.id, k.name ORDER BY s.seq")
    assert got == [[s["id"], s["skill"]] for s in prv1_program["subtasks"]]
    got = rows(conn, "MATCH (s:Subtask)-[:MAPPED_BY]->(r:Rule) RETURN s.id, r.id ORDER BY s.seq")
    assert got == [[s["id"], s["rule"]] for s in prv1_program["subtasks"]]


def test_the_rules_as_cypher_cover_every_family(scene):
    steps = [step(k, op, op_type, [tool] if tool else [], [], duration=5, description=desc)
             for k, (op, desc, op_type, tool, *_rest) in enumerate(FAMILIES, 1)]
    program = map_plan(process_plan(steps), scene)
    assert [s["skill"] for s in program["subtasks"]] == [f[4] for f in FAMILIES]
    db, conn = loaded(program, skills=False)
    load_into_kuzu(rules_cypher(load_rules(), "kuzu"), conn)
    got = rows(conn, "MATCH (s:Subtask)-[:USES_SKILL]->(k:Skill) RETURN k.name ORDER BY s.seq")
    assert [r[0] for r in got] == [f[4] for f in FAMILIES]


def test_the_schema_declares_every_label_and_relationship():
    script = program_cypher({"product": "x", "stations": [], "subtasks": [], "skills": {}, "rules": []}, "kuzu")
    for label in NODES:
        assert re.search(rf"CREATE NODE TABLE IF NOT EXISTS {label}\(", script)
    for rel in RELS:
        assert f"CREATE REL TABLE IF NOT EXISTS {rel}(" in script
    db, conn = open_engine()
    load_into_kuzu(script, conn)
    assert rows(conn, "MATCH (p:Product) RETURN p.id") == [["x"]]
