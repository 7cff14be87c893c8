"""Questions the engine answered with another question's answer (issue 12 §3: precision first).

A question about one part number and nothing else is answered about that part (qa/partinfo.py):
"part p17" was "not mentioned", and "what is part p2305" listed every part of the product. A
question about the order of steps that the parser read as a plain step lookup is refused, not
answered with the step itself. Documents written here.
"""

from __future__ import annotations

import pytest

from assemplanner.knowledge.ingest import ingest_paths
from assemplanner.knowledge.qa import QAEngine
from assemplanner.knowledge.store import LocalKnowledgeBase

SPRAYER = """# Work instruction: garden sprayer GS9

| Step | Operation | Description | Tool | Parts | Time (s) |
|---|---|---|---|---|---|
| 1 | Fit tank base | Place the tank base in the fixture | | 1 tank base p9001 (base) | 20 |
| 2 | Insert plunger | Push the plunger with its seal into the pump tube | | 1 plunger p9002; 1 piston seal p9003 | 35 |
| 3 | Attach handle | Screw the handle to the pump tube | electric screwdriver | 2 self-tapping screws p9009 | 40 |
"""
DETECTOR = """Smoke detector SD4
1. Seat sensor: place the sensor board in the housing. Part: 1 sensor board p9101, 1 housing p9102. Time: 30 s.
2. Close cover: screw the cover on. Tool: electric screwdriver. Part: 1 cover p9103, 3 self-tapping screws p9009. Time: 45 s.
"""


@pytest.fixture(scope="module")
def engine(tmp_path_factory):
    folder = tmp_path_factory.mktemp("partinfo")
    (folder / "docs").mkdir()
    (folder / "docs" / "gs9.md").write_text(SPRAYER, encoding="utf-8")
    (folder / "docs" / "sd4.txt").write_text(DETECTOR, encoding="utf-8")
    with LocalKnowledgeBase(folder / "kb", write=True) as kb:
        assert all(r.status == "added" for r in ingest_paths(kb, [folder / "docs"]))
    kb = LocalKnowledgeBase(folder / "kb")
    yield QAEngine(kb)
    kb.close()


@pytest.mark.parametrize("question", [
    "part p9003?", "what is part p9003", "part p9003", "what's p9003", "where is p9003 used",
    "p9003 where does it go", "tell me about component p9003", "which product uses item p9003",
])
def test_a_question_about_one_part_is_answered_about_that_part(engine, question):
    a = engine.ask(question)
    assert a.answerable and a.intent == "part_profile"
    assert "piston seal" in a.text and "step 2 (Insert plunger" in a.text and "GS9" in a.text
    assert "p9001" not in a.text and "p9002" not in a.text  # not the product's other parts


def test_a_parts_role_is_named_as_the_other_answers_name_it(engine):
    a = engine.ask("what is part p9001")
    assert a.answerable and "step 1 (Fit tank base, 1 piece, base part)" in a.text


def test_a_part_two_products_use_names_both(engine):
    a = engine.ask("what is part p9009")
    assert a.answerable and "GS9 in step 3 (Attach handle, 2 pieces (2 self-tapping screws))" in a.text and "SD4 in step 2 (Close cover, 3 pieces (3 self-tapping screws))" in a.text


@pytest.mark.parametrize("question", [
    "what is part p9999", "what's the torque for p9003", "who supplies p9003", "what colour is part p9003",
])
def test_what_the_documents_do_not_say_about_a_part_is_refused(engine, question):
    a = engine.ask(question)
    assert not a.answerable and "p9003" not in a.text


def test_other_part_questions_keep_their_family(engine):
    assert engine.ask("which step of gs9 uses p9003").intent == "which_step"
    assert engine.ask("does sd4 need p9003").intent == "requires"


@pytest.mark.parametrize("question", [
    "gs9 step 3 - its direct predecessors?",
    "which ops feed directly into attach handle on gs9",
])
def test_order_questions_read_as_a_plain_step_are_answered_as_order_questions(engine, question):
    # Refused at first (the step itself was the answer); qa/order.py now reads their direction and step.
    a = engine.ask(question)
    assert a.answerable and "Insert plunger" in a.text and "Fit tank base" not in a.text


@pytest.mark.parametrize("question", [
    "gs9 which steps precede and follow attach handle",
    "which ops feed into and follow attach handle on gs9",
])
def test_order_questions_with_both_directions_are_refused(engine, question):
    a = engine.ask(question)
    assert not a.answerable and "Attach handle" not in a.text


def test_order_questions_the_parser_reads_are_still_answered(engine):
    a = engine.ask("what comes before step 3 of gs9")
    assert a.answerable and "Insert plunger" in a.text
