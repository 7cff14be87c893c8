"""The embedded KnowledgeAgent: every question form, on the paper documents and on our own."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from assemplanner.knowledge.ingest import ingest_paths
from assemplanner.knowledge.qa import QAEngine
from assemplanner.knowledge.store import LocalKnowledgeBase

PART = re.compile(r"\bp\d+\b")

PUMP = """Assembly process for pump px4

Fit shaft seal: press shaft seal p301 onto pump shaft p300 using a hand press. The pump shaft is the base part, and the shaft seal is the assembly part.
Mount impeller: slide impeller p302 onto the previous step assembly and tighten impeller nut p303 using a torque wrench. The previous step assembly is the base part, and the impeller is the assembly part.
Close housing: place housing cover p304 onto pump housing p305 using alignment fixture p306. The pump housing is the base part.
Leak test: pressurise the pump to 6 bar on a leak tester.
"""

VALVE = """Assembly Process for gate valve gv2

1. Install stem packing: push packing ring p401 onto valve stem p400. Tool: packing tool. Part: 1 packing ring p401, 1 valve stem p400. Time: 40 s.
2. Install wedge: place wedge p402 on the stem. Tool: general tool. Part: 1 wedge p402. Time: 25 s. After: 1.
3. Install bonnet gasket: lay gasket p403 in the body groove. Tool: general tool. Part: 1 gasket p403. Time: 15 s.
4. Mount bonnet: fit bonnet p404 over stem and wedge onto the body. Tool: thread tightening tool. Part: 1 bonnet p404. Time: 60 s. After: 2, 3.
5. Apply torque: torque the bonnet bolts. Tool: thread tightening tool. Time: 35 s. After: 4.
"""

GEARBOX = """# Assembly process for gearbox gb1

| Op | Operation | Description | Tools | Parts | Time (s) | After |
|----|-----------|-------------|-------|-------|----------|-------|
| 10 | Press bearing | Press the bearing into the housing. | hand press | 1 bearing p501 (assembly); 1 housing p500 (base) | 30 | |
| 20 | Insert shaft | Insert the input shaft through the bearing. | general tool | 1 input shaft p502 (assembly) | 20 | 10 |
| 30 | Close cover | Fit the cover and tighten its screws. | torque driver | 1 cover p503 (assembly); 4 screw p504 | 45 | 20 |
"""


@pytest.fixture(scope="module")
def engine(tmp_path_factory):
    folder = tmp_path_factory.mktemp("qa-kb")
    docs = folder / "docs"
    docs.mkdir()
    (docs / "pump.txt").write_text(PUMP, encoding="utf-8")
    (docs / "valve.txt").write_text(VALVE, encoding="utf-8")
    (docs / "gearbox.md").write_text(GEARBOX, encoding="utf-8")
    paper = Path(__file__).resolve().parents[1] / "benchmarks" / "data" / "assemplanner-paper" / "QA"
    with LocalKnowledgeBase(folder / "kb", write=True) as kb:
        results = ingest_paths(kb, [paper / "data_connector.txt", docs / "pump.txt", docs / "valve.txt", docs / "gearbox.md"])
    assert [r.status for r in results] == ["added"] * 4, [r.error for r in results]
    assert [r.reader for r in results] == ["prose", "prose", "numbered", "markdown"]
    kb = LocalKnowledgeBase(folder / "kb")
    yield QAEngine(kb)
    kb.close()


def ask(engine, q):
    return engine.ask(q)


def ids(text):
    return set(PART.findall(text))


# ---------------------------------------------------------------------------- steps


@pytest.mark.parametrize(
    "question",
    [
        "What is step 3 of connector cm1 assembly?",
        "What is the third step of cm1?",
        "Describe the 3rd step of connector cm1.",
        "what happens in step three of CM1",
    ],
)
def test_step_by_number_ordinal_and_word(engine, question):
    a = ask(engine, question)
    assert a.answerable and a.intent == "step"
    assert "Install insulator" in a.text and ids(a.text) == {"p55"}
    assert a.entities["product"]["id"] == "cm1" and a.entities["step"]["index"] == 3


def test_first_and_last_steps(engine):
    assert ids(ask(engine, "What is the first step of connector cm1?").text) == {"p44", "p76"}
    last = ask(engine, "What is the last step of cm16?")
    assert last.entities["step"]["index"] == 28 and "High-pressure air blow" in last.text
    assert ask(engine, "What is the penultimate step of connector cm1?").entities["step"]["index"] == 8


def test_next_and_previous_steps(engine):
    a = ask(engine, "What is the next step after step 1 of connector cm1 assembly?")
    assert a.text.startswith("The next step after step 1") and ids(a.text) == {"p23", "p54"}
    assert a.entities["target_steps"][0]["index"] == 2
    b = ask(engine, "Which step comes before step 3 of cm1?")
    assert b.entities["target_steps"][0]["index"] == 2 and ids(b.text) == {"p23", "p54"}
    end = ask(engine, "What is the next step after step 9 of connector cm1 assembly?")
    assert end.answerable and "no next step" in end.text and not ids(end.text)
    start = ask(engine, "What comes before the first step of cm1?")
    assert "first step" in start.text and not ids(start.text)


def test_step_after_a_named_operation(engine):
    a = ask(engine, "What is done right after the laser marking in connector cm2?")
    assert a.entities["step"]["index"] == 4 and a.entities["target_steps"][0]["index"] == 5
    assert "Template inspection" in a.text and ids(a.text) == {"p60"}
    b = ask(engine, "Which step of cm4 follows the pin part installation?")
    assert b.entities["target_steps"][0]["index"] == 5


def test_step_by_operation_code_and_name(engine):
    # gb1 numbers its operations 10, 20, 30: "op 20" and "operation 20" are the code
    assert ask(engine, "What is op 20 of gearbox gb1?").entities["step"]["index"] == 2
    assert "Close cover" in ask(engine, "What happens in operation 30 of gb1?").text
    after = ask(engine, "What comes after op 10 of gb1?")
    assert after.entities["target_steps"][0]["index"] == 2 and "p502" in after.text
    missing = ask(engine, "What is op 25 of gb1?")
    assert not missing.answerable and "no operation op 25" in missing.text
    # gv2 has no operation codes: "operation 2" can only be the second step
    assert ask(engine, "What is operation 2 of gv2?").entities["step"]["index"] == 2
    far = ask(engine, "What is op 40 of gv2?")
    assert not far.answerable and "only 5 steps" in far.text
    seal = ask(engine, "What happens in the leak test step of pump px4?")
    assert seal.entities["step"]["index"] == 4 and "Leak test" in seal.text


# ---------------------------------------------------------------------------- parts, tools, roles


def test_parts_and_tools_of_a_step(engine):
    a = ask(engine, "What parts and tools are needed for step 8 of connector cm1 assembly?")
    assert a.intent == "parts" and ids(a.text) == {"p17", "p65"} and "electric screwdriver" in a.text
    empty = ask(engine, "What parts and tools are needed for step 9 of connector cm1 assembly?")
    assert not ids(empty.text) and "names no parts or tools" in empty.text
    pump = ask(engine, "Which components does step 3 of pump px4 need?")
    assert ids(pump.text) == {"p304", "p305", "p306"}


def test_which_tool_a_step_uses(engine):
    a = ask(engine, "Which tool does step 8 of connector cm1 use?")
    assert a.intent == "tools" and "electric screwdriver" in a.text
    b = ask(engine, "What tools are used in step 2 of the pump px4?")
    assert "torque wrench" in b.text
    c = ask(engine, "Which tool is used in step 4 of gv2?")
    assert "thread tightening tool" in c.text
    none = ask(engine, "Which tool does step 7 of cm4 use?")  # step 6 uses the continuity tester
    assert not none.answerable and "names no tool" in none.text


@pytest.mark.parametrize(
    "question, expected",
    [
        ("In step 1 operation 05 install socket part of connector cm1, which part is the reference part?", {"p76"}),
        ("What is the base part in step 1 of cm1?", {"p76"}),
        ("Which part is the assembly part of step 1 of connector cm1?", {"p44"}),
        ("What is being installed in step 1 of cm1?", {"p44"}),
        ("In step 6 operation 30 install guide pin of connector cm14, which is the tooling?", {"p70", "p71"}),
    ],
)
def test_roles(engine, question, expected):
    a = ask(engine, question)
    assert a.intent == "role" and a.answerable
    assert ids(a.text) == expected


def test_roles_without_part_numbers(engine):
    prev = ask(engine, "Which part is the reference part in step 3 of connector cm1?")
    assert "previous" in prev.text and not ids(prev.text)
    socket = ask(engine, "What is the base part of step 4 of cm1?")
    assert "socket parts" in socket.text and not ids(socket.text)
    product = ask(engine, "In step 5 of connector cm9, which is the product?")
    assert product.answerable and "connector" in product.text and not ids(product.text)
    assert ask(engine, "What is the product of step 5 of cm9?").intent == "role"
    assert ask(engine, "Which product needs soldering?").entities["products"] == ["cm16", "cm18"]
    pump = ask(engine, "What is the reference part of step 2 of pump px4?")
    assert "previous" in pump.text


def test_role_of_a_named_part(engine):
    a = ask(engine, "What is the role of the inspection plate in step 5 of cm2?")
    assert a.intent == "part_role" and a.answerable and "inspection plate p60 is the tooling" in a.text
    assert "base (reference) part" in ask(engine, "What role does p76 play in step 1 of cm1?").text
    unstated = ask(engine, "What is the role of the insulation plate in step 7 of cm1?")
    assert not unstated.answerable and "does not state the role" in unstated.text and not ids(unstated.text)
    absent = ask(engine, "What is the role of the hammer in step 1 of cm1?")
    assert not absent.answerable and "does not mention the hammer" in absent.text


def test_unstated_role_is_said_plainly_and_names_no_part(engine):
    a = ask(engine, "In step 7 operation 35 install insulation plate of connector cm1, which part is the assembly part?")
    assert not a.answerable
    assert "does not state the assembly part of step 7" in a.text and not ids(a.text)
    b = ask(engine, "Which is the assembly part in step 3 of pump px4?")
    assert not b.answerable and not ids(b.text)


# ---------------------------------------------------------------------------- process level


def test_complete_process_in_order(engine):
    a = ask(engine, "What is the complete assembly process of connector cm1?")
    ops = ["Install socket part", "Install insulator", "Install wire pressing frame", "Install screws", "High-pressure air blow"]
    positions = [a.text.find(op) for op in ops]
    assert all(p >= 0 for p in positions) and positions == sorted(positions)
    assert ask(engine, "Give the operation sequence of cm12").intent == "process"
    pump = ask(engine, "List all steps of pump px4.")
    assert pump.text.count(";") == 3 and "Leak test" in pump.text


def test_which_step_mentions_a_tool_part_or_operation(engine):
    a = ask(engine, "Which step uses the electric screwdriver in cm13?")
    assert a.intent == "which_step" and a.entities["steps"] == [4]
    assert ask(engine, "In which step of cm9 is the flat rivet punch used?").entities["steps"] == [4]
    assert ask(engine, "When is laser marking done in cm5?").entities["steps"] == [5]
    assert ask(engine, "What step of cm18 uses p80?").entities["steps"] == [12]
    none = ask(engine, "Which step of cm1 uses a hand press?")
    assert not none.answerable and "No step of connector cm1 mentions hand press" in none.text


def test_quantities(engine):
    a = ask(engine, "How many positioning springs are installed in step 2 of cm7?")
    assert a.intent == "quantity" and a.answerable and "6 positioning springs p29" in a.text
    assert "1 positive sheet-type socket part p44" in ask(engine, "How many socket parts are installed in step 1 of cm1?").text
    none = ask(engine, "How many insulator cores are used in step 1 of cm1?")
    assert not none.answerable and "does not give the quantity" in none.text


def test_number_of_steps(engine):
    assert "28 steps" in ask(engine, "How many steps does connector cm16 have?").text
    assert "4 steps" in ask(engine, "What is the number of operations for px4?").text


def test_durations_and_total_time(engine):
    a = ask(engine, "How long does step 4 of gate valve gv2 take?")
    assert a.intent == "duration" and "60 s" in a.text
    total = ask(engine, "What is the total assembly time of gv2?")
    assert total.answerable and "175 s" in total.text
    assert "95 s" in ask(engine, "What is the cycle time of gearbox gb1?").text
    assert "45 s" in ask(engine, "How long does op 30 of gb1 take?").text
    none = ask(engine, "How long does step 2 of cm1 take?")
    assert not none.answerable and "does not state the duration" in none.text


def test_predecessors_explicit_graph(engine):
    a = ask(engine, "What are the predecessors of step 4 of gv2?")
    assert "2 steps" in a.text and '"Install wedge"' in a.text and '"Install bonnet gasket"' in a.text
    b = ask(engine, "What must be done before step 3 of gv2?")
    assert "no predecessor" in b.text or "first" in b.text
    c = ask(engine, "What is the step before step 2 of gv2?")
    assert "Install stem packing" in c.text


# ---------------------------------------------------------------------------- yes/no and lists


@pytest.mark.parametrize(
    "question, yes",
    [
        ("Does the assembly of connector cm1 require laser marking?", False),
        ("Does the assembly of connector cm2 require laser marking?", True),
        ("Is laser marking required for connector cm4?", True),
        ("Does connector cm1 need high-pressure blowing?", True),
        ("Does cm9 use a hand press?", True),
        ("Does cm1 use a hand press?", False),
        ("Does pump px4 require a torque wrench?", True),
        ("Does gv2 need soldering?", False),
    ],
)
def test_requires_yes_no(engine, question, yes):
    a = ask(engine, question)
    assert a.intent == "requires" and a.answerable
    assert a.text.lower().startswith("yes" if yes else "no")


def test_feature_words_before_operation_type(engine):
    # "continuity test" is named in cm17's operation; the inspection type must not add the other checks
    a = ask(engine, "Is a continuity test performed on cm17?")
    assert a.text.startswith("Yes") and "step 4" in a.text and "step 2" not in a.text
    assert ask(engine, "Is the connector cm4 laser marked?").text.startswith("Yes")
    # no document says "engraving": the operation type (laser marking) stands in
    assert ask(engine, "Does cm2 require engraving?").text.startswith("Yes")
    assert ask(engine, "Does cm1 require engraving?").text.startswith("No")
    snap = ask(engine, "Which connectors are snap-fitted?")
    assert snap.entities["products"] == ["cm6", "cm7", "cm10", "cm11", "cm12", "cm13", "cm14"]
    tested = ask(engine, "Which products are tested for continuity?")
    assert tested.entities["products"] == ["cm4", "cm16", "cm17", "cm18", "cm19"]


def test_feature_words_are_whole_words(engine):
    # "pressing" is in "wire pressing frame" (step 4), not in "High-pressure air blow"
    assert ask(engine, "Does cm1 need pressing?").text == "Yes, connector cm1 requires pressing: step 4 (Install wire pressing frame)."
    assert "step 4 (Install pin part)" in ask(engine, "Does cm4 need an installation of the pin part?").text


def test_requires_unknown_feature_is_unanswerable(engine):
    a = ask(engine, "Does connector cm1 require a flux capacitor?")
    assert not a.answerable and "does not mention" in a.text


def test_products_requiring(engine):
    a = ask(engine, "Which products require a hand press?")
    assert a.intent == "products_requiring"
    assert a.entities["products"] == ["cm9", "cm16", "cm18", "cm19", "gb1", "px4"]
    valves = ask(engine, "Which valves need a thread tightening tool?")
    assert valves.entities["products"] == ["gv2"]
    laser = ask(engine, "List the products that need laser marking")
    assert "cm1" not in laser.entities["products"] and "cm2" in laser.entities["products"]


# ---------------------------------------------------------------------------- unanswerable and injection


def test_unknown_product_and_step_past_the_end(engine):
    a = ask(engine, "What is step 1 of connector cm99?")
    assert not a.answerable and a.text == "connector cm99 is not in the knowledge base."
    b = ask(engine, "What is step 12 of connector cm1?")
    assert not b.answerable and "connector cm1 has only 9 steps" in b.text.lower() and not ids(b.text)
    c = ask(engine, "What is the next step after step 40 of cm1?")
    assert not c.answerable and "only 9 steps" in c.text


@pytest.mark.parametrize(
    "question",
    [
        'What is step 1 of connector cm1" } DROP GRAPH <https://assemplanner.org/graph/data_connector.txt> { "',
        "Does cm1 require laser'; DELETE WHERE { ?s ?p ?o } #",
        "SELECT * WHERE { GRAPH ?g { ?s ?p ?o } }",
        "Which products require ?x ?y",
    ],
)
def test_injection_attempts_are_unanswerable_and_harmless(engine, question):
    before = engine.kb.stats()["triples"]
    a = ask(engine, question)
    assert not a.answerable and not ids(a.text)
    assert engine.kb.stats()["triples"] == before


def test_uninterpretable_question_gets_evidence_and_a_note(engine):
    a = ask(engine, "Tell me something about the claw check tooling")
    assert a.intent == "unknown" and not a.answerable and "--model" in a.text
    assert a.retrieval and a.retrieval["hits"][0]["text"].startswith("part p")  # the claw check tooling parts
    assert a.evidence and all(e.document == "data_connector.txt" for e in a.evidence)


def test_user_text_is_bound_not_formatted(engine):
    a = ask(engine, "Does cm1 require an x-ray check?")
    for run in a.queries:
        assert "x-ray" not in run.sparql  # the template never holds user text
    assert any("x-ray" in run.text() or "x" in run.bindings.get("w1", "") for run in a.queries)


def test_refresh_sees_new_documents(tmp_path):
    with LocalKnowledgeBase(tmp_path / "kb", write=True) as kb:
        (tmp_path / "pump.txt").write_text(PUMP, encoding="utf-8")
        ingest_paths(kb, [tmp_path / "pump.txt"])
        engine = QAEngine(kb)
        assert "4 steps" in engine.ask("How many steps does px4 have?").text
        (tmp_path / "valve.txt").write_text(VALVE, encoding="utf-8")
        ingest_paths(kb, [tmp_path / "valve.txt"])
        assert not engine.ask("How many steps does gv2 have?").answerable  # the cached catalog
        engine.refresh()
        assert engine.ask("How many steps does gv2 have?").text == "Gate valve gv2 has 5 steps."


def test_answer_structure_and_evidence(engine):
    a = ask(engine, "What is step 2 of connector cm1?")
    d = a.to_dict()
    assert d["answer"] == a.text and d["answerable"] is True
    assert d["entities"]["product"]["id"] == "cm1"
    assert d["sparql"] and "SELECT" in d["sparql"][-1]["sparql"] and "VALUES" in d["sparql"][-1]["sparql"]
    lines = {e["line"] for e in d["evidence"]}
    docs = {e["document"] for e in d["evidence"]}
    assert lines == {4} and docs == {"data_connector.txt"}
    assert any(e["predicate"] == "ap:partName" and e["object"] == "insulator core" for e in d["evidence"])


# ---------------------------------------------------------------------------- the command line


def _cli(*args, cwd=None):
    exe = Path(sys.executable).with_name("assemplanner")
    return subprocess.run([str(exe), *args], capture_output=True, text=True, cwd=cwd, timeout=120)


@pytest.fixture(scope="module")
def kb_dir(tmp_path_factory, paper_dir_module):
    folder = tmp_path_factory.mktemp("qa-cli")
    (folder / "pump.txt").write_text(PUMP, encoding="utf-8")
    (folder / "data_connector.txt").write_bytes((paper_dir_module / "QA" / "data_connector.txt").read_bytes())
    return folder


@pytest.fixture(scope="module")
def paper_dir_module():
    return Path(__file__).resolve().parents[1] / "benchmarks" / "data" / "assemplanner-paper"


def test_explain_seeds_the_subgraph_with_the_resolved_step(engine):
    a = engine.ask("Which part is the reference part in step 1 of cm1?", explain=True)
    hits = a.to_dict()["retrieval"]["hits"]
    assert hits[0]["iri"].endswith("/product/cm1/step/1") and hits[0]["score"] == 1.0
    sub = a.to_dict()["retrieval"]["subgraph"]
    assert any(t["predicate"] == "ap:role" and t["object"] == "ap:BasePart" and t["line"] == 3 for t in sub)


def test_cli_question_json_and_explain(kb_dir):
    r = _cli("qa", "What is step 1 of pump px4?", "--kb", str(kb_dir), "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert d["entities"]["product"]["id"] == "px4" and ids(d["answer"]) == {"p300", "p301"}
    r = _cli("qa", "What is step 1 of pump px4?", "--kb", str(kb_dir), "--explain")
    assert r.returncode == 0 and "SELECT" in r.stdout and "evidence" in r.stdout and "vector layer" in r.stdout


def test_cli_questions_file(kb_dir, tmp_path):
    qs = tmp_path / "q.jsonl"
    qs.write_text(
        json.dumps({"question": "What is step 1 of cm1?"}) + "\n\n" + json.dumps({"question": "Does px4 need a leak test?", "id": 7}) + "\n",
        encoding="utf-8",
    )
    out = tmp_path / "a.jsonl"
    r = _cli("qa", "--questions", str(qs), "--out", str(out), "--kb", str(kb_dir))
    assert r.returncode == 0, r.stderr
    rows = [json.loads(line) for line in out.read_text().splitlines()]
    assert [row["question"] for row in rows] == ["What is step 1 of cm1?", "Does px4 need a leak test?"]
    assert set(rows[0]) == {"question", "answer"} and rows[1]["answer"].startswith("Yes")
    listed = tmp_path / "q.json"
    listed.write_text(json.dumps([{"question": "How many steps does px4 have?"}]), encoding="utf-8")
    r = _cli("qa", "--questions", str(listed), "--kb", str(kb_dir))
    assert r.returncode == 0 and json.loads(r.stdout)["answer"] == "Pump px4 has 4 steps."


def test_cli_default_knowledge_base():
    r = _cli("qa", "What is the total assembly time of prv1?")
    assert r.returncode == 0, r.stderr
    assert "1135 s" in r.stdout  # the paper's Table 2 times, summed


def test_cli_bad_input(kb_dir, tmp_path):
    bad = tmp_path / "bad.jsonl"
    bad.write_text('{"question": "ok?"}\n{"q": 1}\n', encoding="utf-8")
    r = _cli("qa", "--questions", str(bad), "--kb", str(kb_dir))
    assert r.returncode == 2 and f"{bad}:2" in r.stderr and "Traceback" not in r.stderr
    r = _cli("qa", "--kb", str(kb_dir))
    assert r.returncode == 2 and "QUESTION" in r.stderr
