"""Questions about several products at once, and the readings the 2026-12-24 held-out rounds (blind231-260) asked
for (issue 12 §3): each product of a question asked in turn (engine._each_product, compound.per_product), what they
have in common, sums across them; a material's wait is no step time; a value asked in its unit; a step's object
placed by the question; a joining verb said of other work; components without tooling. Documents written here.
"""

from __future__ import annotations

import pytest


from assemplanner.knowledge.ingest import ingest_paths
from assemplanner.knowledge.qa import QAEngine
from assemplanner.knowledge.qa.answer import Answer
from assemplanner.knowledge.store import LocalKnowledgeBase

LATCH = """# Routing: charge plug latch CPL3

| Step | Operation | Description | Tool | Parts | Time | After |
|---|---|---|---|---|---|---|
| 1 | Load latch housing | Place the latch housing in the latch fixture. | latch fixture | 1 latch housing p5901 (base) | 20 s | |
| 2 | Insert pawl | Drop the latch pawl into its pocket. | assembly tweezers | 1 latch pawl p5902 | 30 s | 1 |
| 3 | Press pivot pin | Press the pivot pin through the pawl. | pin press | 1 pivot pin p5903 | 40 s | 2 |
| 4 | Glue cover | Apply adhesive and lay the cover on the housing. | glue dispenser | 1 cover p5904 | 60 s | 3 |
| 5 | Screw cover | Drive in the two M2 screws. | torque driver | 2 M2 screws p5905 | 45 s | 4 |
| 6 | Pull test | Pull the latch with 50 N and check it holds. | force tester | | 90 s | 5 |
"""

BOOT = """# Routing: charging cable boot CCB8

| Step | Operation | Description | Tool | Parts | Time | After |
|---|---|---|---|---|---|---|
| 1 | Seat boot shell | Set the boot shell in the boot fixture. | boot fixture | 1 boot shell p5911 (base) | 25 s | |
| 2 | Press stem bearings | Press the two stem bearings into the shell. | bearing press | 2 stem bearings p5912 | 40 s | 1 |
| 3 | Insert swivel stem | Slide the swivel stem up through both stem bearings. | stem guide | 1 swivel stem p5913 | 25 s | 2 |
| 4 | Grease ball socket | Apply grease to the socket cup of the shell. | grease syringe | | 20 s | 1 |
| 5 | Insert ball stud | Drop the ball stud into the greased socket. | soft-jaw pliers | 1 ball stud p5914 | 25 s | 4 |
| 6 | Tighten clamp screws | Drive in the two clamp screws. | torque driver | 2 M2 screws p5905 | 35 s | 3, 5 |
| 7 | Leak test | Pressurise the boot to 0.5 bar and hold it for 30 s. | leak tester | | 60 s | 6 |
"""


@pytest.fixture(scope="module")
def engine(tmp_path_factory):
    folder = tmp_path_factory.mktemp("several")
    (folder / "docs").mkdir()
    (folder / "docs" / "cpl3.md").write_text(LATCH, encoding="utf-8")
    (folder / "docs" / "ccb8.md").write_text(BOOT, encoding="utf-8")
    with LocalKnowledgeBase(folder / "kb", write=True) as kb:
        assert all(r.status == "added" for r in ingest_paths(kb, [folder / "docs"]))
    kb = LocalKnowledgeBase(folder / "kb")
    yield QAEngine(kb)
    kb.close()


@pytest.mark.parametrize("question, wants", [
    ("Comparing routings: how many steps does CPL3 have, and how many does CCB8 have?", ["CPL3 has 6 steps", "CCB8 has 7 steps"]),
    ("Last operation on CPL3 and on CCB8, please.", ["Pull test", "Leak test"]),
    ("what is the opening operation of each (CPL3, CCB8)?", ["Load latch housing", "Seat boot shell"]),
    ("If I build one CPL3 and one CCB8, how much assembly time is that together?", ["285 s", "230 s", "Together: 515 s"]),
    ("does CPL3 or CCB8 need a pin press?", ["Yes, charge plug latch CPL3", "No, charging cable boot CCB8"]),
    ("What goes first on CPL3, and what's the final step on CCB8?", ["Load latch housing", "Leak test"]),
])
def test_a_question_about_several_products_is_answered_for_each(engine, question, wants):
    a = engine.ask(question)
    assert a.answerable, a.text
    for want in wants:
        assert want in a.text, (want, a.text)


def test_what_several_products_have_in_common_is_the_intersection(engine):
    a = engine.ask("Which tools are common to both CPL3 and CCB8?")
    assert a.answerable and a.intent == "common_tools", a.text
    assert "torque driver" in a.text and "pin press" not in a.text and "leak tester" not in a.text, a.text
    a = engine.ask("Which parts does the CCB8 have in common with the CPL3?")
    assert a.answerable and "p5905" in a.text and "p5901" not in a.text and "p5911" not in a.text, a.text


@pytest.mark.parametrize("question", [
    "what is different between CPL3 and CCB8",  # a comparison no answer about each one answers
    "which has more steps and more tools, CPL3 or CCB8?",  # two figures compared at once
])
def test_products_compared_are_refused(engine, question):
    assert not engine.ask(question).answerable


def test_two_products_compared_by_one_figure(engine):
    """Each product's figure asked on its own, then compared; a yes/no comparison says yes or no first."""
    steps = {pid: len(engine.outline(engine.catalog()[pid], Answer(question="", text="", answerable=False, intent="")))
             for pid in ("CPL3", "CCB8")}
    more, fewer = sorted(steps, key=steps.get, reverse=True)
    a = engine.ask("which has more steps, CPL3 or CCB8?")
    assert a.answerable and a.intent == "contrasted", a.text
    if steps[more] != steps[fewer]:
        assert a.text.split(".")[-2].lower().strip().startswith(engine.catalog()[more].label.lower()), a.text
    a = engine.ask(f"Does {fewer} have more steps than {more}?")
    assert a.answerable and a.text.startswith("No."), a.text  # fewer, or as many
    a = engine.ask("Which takes longer to build, CPL3 or CCB8, and by how much?")
    assert a.answerable and a.entities["measure"] == "time" and " s" in a.text, a.text


def test_a_wait_the_material_needs_is_not_the_step_time(engine):
    a = engine.ask("How long must the glue on the CPL3 cover cure before the pull test?")
    assert not a.answerable and "60 s" not in a.text, a.text
    a = engine.ask("how long does gluing the cover take on CPL3?")  # the step itself still has its time
    assert a.answerable and "60 s" in a.text, a.text


def test_a_value_asked_in_its_unit_is_a_stated_value(engine):
    a = engine.ask("what force should the CPL3 latch hold, in newtons?")
    assert a.answerable and "50 N" in a.text, a.text  # quoted from the step that states it
    a = engine.ask("what tension is the CCB8 clamp screw set to, in newtons?")
    assert not a.answerable, a.text


def test_the_object_a_question_places_counts_against_that_step(engine):
    # "through the bearings" places the bearings: not "Press stem bearings"
    a = engine.ask("on CCB8, when the stem is slid up through the bearings, what tool is used?")
    assert not (a.answerable and "bearing press" in a.text), a.text
    a = engine.ask("CCB8 when we put the ball into the socket, what tool?")  # a joining verb: not the greasing
    assert a.answerable and "soft-jaw pliers" in a.text, a.text


def test_a_bare_next_question_takes_its_step_from_the_sentence_before(engine):
    a = engine.ask("I've just fitted the pawl on a CPL3. What's the next operation?")
    assert a.answerable and "Press pivot pin" in a.text, a.text


def test_end_to_end_is_the_whole_build_and_a_things_end_is_no_last_step(engine):
    a = engine.ask("how much time does the whole CCB8 build take end to end?")
    assert a.answerable and "230 s" in a.text, a.text
    a = engine.ask("on CPL3, what tool is used when the screws are driven into the cover ends?")
    assert "force tester" not in a.text, a.text


def test_what_one_product_has_and_another_lacks_is_the_difference(engine):
    a = engine.ask("Which tools does the CCB8 need that the CPL3 doesn't use?")
    assert a.answerable and a.intent == "only_tools", a.text
    assert "leak tester" in a.text and "torque driver" not in a.text and "pin press" not in a.text, a.text
    a = engine.ask("which parts are in CPL3 but not in CCB8")
    assert a.answerable and "p5901" in a.text and "p5905" not in a.text, a.text


@pytest.mark.parametrize("question, want", [
    ("Add up the CPL3 step times for me.", "285 s"),
    ("sum of time for CCB8", "230 s"),
    ("What's the CPL3 total, from loading the housing to the pull test?", "285 s"),
    ("Adding everything up, how long does it take to assemble a CCB8?", "230 s"),
])
def test_a_total_in_other_words(engine, question, want):
    a = engine.ask(question)
    assert a.answerable and want in a.text, a.text


def test_a_part_asked_by_number_is_named_where_it_is_used(engine):
    a = engine.ask("Found a bin of p5913 on the floor - what is it and what product is it for?")
    assert a.answerable and "swivel stem" in a.text and "CCB8" in a.text, a.text


def test_the_final_step_before_the_product_is_done_is_the_last_step(engine):
    a = engine.ask("What is the final step before a CPL3 latch is done?")
    assert a.answerable and "Pull test" in a.text and "Screw cover" not in a.text, a.text
