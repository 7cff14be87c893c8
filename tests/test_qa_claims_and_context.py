"""Readings the 2026-12-24 morning held-out rounds (blind303-338) asked for (issue 12 §3): a claimed figure checked
(claims.py), how a step is done quoted from its instruction, tools used in more than one step, a step named by
what the sentence before says is being done, a step named with one word the documents do not use, and the
refusals these must not turn into wrong answers. Documents written here.
"""

from __future__ import annotations

import pytest

from assemplanner.knowledge.ingest import ingest_paths
from assemplanner.knowledge.qa import QAEngine
from assemplanner.knowledge.store import LocalKnowledgeBase

GEARBOX = """# Routing: side brush gearbox SBG3

| Step | Operation | Description | Tool | Parts | Time | After |
|---|---|---|---|---|---|---|
| 1 | Clamp gearbox base | Clamp the gearbox base in the assembly fixture, bearing seat up. | assembly fixture | 1 gearbox base p7701 (base) | 20 s | |
| 2 | Insert brush motor | Press the brush motor into the motor pocket of the base until it bottoms. | motor press | 1 brush motor p7702 | 40 s | 1 |
| 3 | Place worm gear | Push the worm gear onto the motor shaft. | gear tweezers | 1 worm gear p7703 | 30 s | 2 |
| 4 | Secure worm gear | Snap the retaining clip into the shaft groove. | clip pliers | 1 retaining clip p7704 | 25 s | 3 |
| 5 | Fit seal ring | Roll the seal ring into the lid groove, bead side up. | seal pick | 1 seal ring p7705 | 35 s | 1 |
| 6 | Close gearbox lid | Set the lid on the base and drive the three M2 screws. | torque driver | 1 gearbox lid p7706, 3 M2 screws p7707 | 60 s | 4, 5 |
| 7 | Spin test | Run the gearbox at rated voltage and listen for gear noise. | test stand | | 90 s | 6 |
"""

CLAMP = """# Routing: rail end clamp REC5

| Step | Operation | Description | Tool | Parts | Time | After |
|---|---|---|---|---|---|---|
| 1 | Load clamp body | Set the clamp body in the clamp nest. | clamp nest | 1 clamp body p7711 (base) | 15 s | |
| 2 | Press pivot pin | Press the pivot pin through the body. | pin press | 1 pivot pin p7712 | 30 s | 1 |
| 3 | Fit end cap | Tap the end cap on with the mallet. | rubber mallet | 1 end cap p7713 | 20 s | 1 |
| 4 | Press lock pin | Press the lock pin into the cap. | pin press | 1 lock pin p7714 | 30 s | 2, 3 |
| 5 | Continuity check | Measure the resistance from body to cap. | multimeter | | 45 s | 4 |
"""


@pytest.fixture(scope="module")
def engine(tmp_path_factory):
    folder = tmp_path_factory.mktemp("claims")
    (folder / "docs").mkdir()
    (folder / "docs" / "sbg3.md").write_text(GEARBOX, encoding="utf-8")
    (folder / "docs" / "rec5.md").write_text(CLAMP, encoding="utf-8")
    with LocalKnowledgeBase(folder / "kb", write=True) as kb:
        assert all(r.status == "added" for r in ingest_paths(kb, [folder / "docs"]))
    kb = LocalKnowledgeBase(folder / "kb")
    yield QAEngine(kb)
    kb.close()


@pytest.mark.parametrize("question, yes, figure", [
    ("Does SBG3 consist of seven steps?", True, "7 steps"),
    ("Does REC5 have 6 steps?", False, "5 steps"),
    ("Is the total work content of SBG3 300 seconds?", True, "300 s"),
    ("Is SBG3's total time under 4 minutes?", False, "300 s"),
    ("Does step 7 of SBG3 take one and a half minutes?", None, None),  # "one and a half" is read as no one figure
    ("Does step 7 of SBG3 take 1.5 min?", True, "90 s"),
    ("Closing the gearbox lid on SBG3 takes 50 s, right?", False, "60 s"),
    ("Someone wrote 45 s for the continuity check on REC5. Is that right?", True, "45 s"),
    ("Does SBG3 need more than 5 tools?", True, "7 different tools"),
    ("Does SBG3 take 3 M2 screws?", True, "3 M2 screws"),
    ("Am I right that REC5 is a 5-step process?", True, "5 steps"),
])
def test_a_claimed_figure_is_checked_against_the_documents(engine, question, yes, figure):
    a = engine.ask(question)
    if yes is None:
        assert not (a.answerable and a.intent == "figure_check"), a.text
        return
    assert a.answerable and a.intent == "figure_check", a.text
    assert a.text.startswith("Yes" if yes else "No"), a.text
    assert figure in a.text, a.text


def test_a_vague_figure_is_not_checked(engine):
    a = engine.ask("Does SBG3 take about 5 minutes?")
    assert a.intent != "figure_check", a.text


def test_how_a_step_is_done_is_its_instruction(engine):
    a = engine.ask("When the seal ring goes into the SBG3 lid, which way up does it have to sit?")
    assert a.answerable and "bead side up" in a.text, a.text  # the step described, its instruction quoted
    a = engine.ask("On SBG3, for the step where the motor gets pushed into the base, how far do we press it?")
    assert a.answerable and "until it bottoms" in a.text, a.text
    # no step named: refused, not the product described
    assert not engine.ask("How should the SBG3 operator be trained?").answerable


def test_tools_used_in_more_than_one_step(engine):
    a = engine.ask("On REC5, which tool gets picked up in more than one step?")
    assert a.answerable and "pin press" in a.text and "rubber mallet" not in a.text, a.text
    a = engine.ask("sbg3: is any tool used on more than one step?")
    assert a.answerable and a.text.startswith("No"), a.text


@pytest.mark.parametrize("question, want, never", [
    ("Caller wants to fit the end cap on his REC5 early. What must be done before that step?", "Load clamp body", "Press pivot pin"),
    ("REC5 again: the end cap is on and tapped down. What comes straight after that?", "Press lock pin", "Continuity check"),
    ("The installer is about to press the lock pin on a REC5. Which steps feed directly into that?", "Fit end cap", "Load clamp body"),
    ("He's just placed the worm gear on an SBG3. What's the next operation?", "Secure worm gear", "Fit seal ring"),
    ("The tech is on step 5 of the SBG3 routing. How long should that take?", "35 s", "60 s"),
])
def test_the_step_the_sentence_before_describes(engine, question, want, never):
    a = engine.ask(question)
    assert a.answerable and want in a.text and never not in a.text, a.text


def test_a_step_with_one_word_the_documents_do_not_use(engine):
    # "tweak" is no word of the documents; "pivot pin" and "press" name step 2 far ahead of any other
    a = engine.ask("On REC5, the part where they tweak and press the pivot pin through: which tool?")
    assert a.answerable and "pin press" in a.text, a.text
    # an order question's own words never pass as that one word
    a = engine.ask("On REC5, the pressing of the pivot pin is followed by which operation?")
    assert "Press lock pin" in a.text or not a.answerable, a.text


def test_a_verb_of_the_steps_own_kind_counts_for_it(engine):
    # "clipped" is the snap fit of step 4, not the placing of step 3: never step 3's tool
    a = engine.ask("SBG3: when the gear on the motor shaft gets clipped so it can't come off, what tool is that?")
    assert "gear tweezers" not in a.text, a.text


def test_a_tool_no_document_names_is_not_among_the_products_tools(engine):
    a = engine.ask("Do we need a soldering iron anywhere on REC5?")
    assert a.answerable and a.text.startswith("No") and "pin press" in a.text, a.text
    a = engine.ask("Is there a tool on REC5 that is used by an operator?")  # no plain tool name: never "No"
    assert not a.text.startswith("No, rail end clamp"), a.text


def test_a_part_number_asked_where_the_step_gives_none_is_refused(engine):
    a = engine.ask("What's the part number of the test stand cable used in the SBG3 spin test?")
    assert not a.answerable, a.text


def test_which_products_are_affected_by_the_thing_the_context_names(engine):
    a = engine.ask("Pivot pins are on back order. Which products are affected?")
    assert a.answerable and "REC5" in a.text and "SBG3" not in a.text, a.text


@pytest.mark.parametrize("question", [
    "p7705 how many needed",  # a quantity with no thing named raised TypeError (blind362, in the engine since before 2026-12-24)
    "how many needed", "how many", "", "???", "then what?", "x, then what", "counting every", "if so, which products?",
])
def test_odd_questions_never_raise(engine, question):
    a = engine.ask(question)
    assert isinstance(a.text, str) and a.text, question
