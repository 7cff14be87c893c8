"""Yes/no questions about the order of two steps, and whether a step is the first or the last (qa/sequence.py),
answered from the precedence graph of a document the test writes (a fork after op 10, a join at op 50)."""

from __future__ import annotations

import pytest

from assemplanner.knowledge.ingest import ingest_paths
from assemplanner.knowledge.qa import QAEngine
from assemplanner.knowledge.store import LocalKnowledgeBase

_PUMP = """# Dosing pump DP7

| Op | Operation | Description | Tools | Parts | Time | After |
|----|-----------|-------------|-------|-------|------|-------|
| 10 | Clamp pump body | Clamp the pump body in the fixture. | assembly fixture | 1 pump body p9100 (base) | 20 | |
| 20 | Press shaft bearing | Press the bearing onto the drive shaft. | bearing press | 1 shaft bearing p9101 | 40 | 10 |
| 30 | Insert diaphragm | Lay the diaphragm into the pump head. | general tool | 1 diaphragm p9102 | 30 | 20 |
| 40 | Fit check valves | Screw both check valves into the head. | torque driver | 2 check valves p9103 | 35 | 10 |
| 50 | Close pump head | Bolt the head onto the body. | torque driver | 4 head screws p9104 | 45 | 30, 40 |
| 60 | Leak test | Pressurise and watch the gauge. | leak tester | | 60 | 50 |
"""


_VALVE = """Assembly process for float valve fv2

1. Install seat O-ring: fit the O-ring p9111 onto the valve seat. Tool: O-ring tool. Time: 30 s.
2. Press-fit valve seat: press the valve seat p9112 into the body. Tool: seat press. Time: 40 s.
3. Install stem O-ring: fit the O-ring p9113 onto the stem. Tool: O-ring tool. Time: 45 s.
"""


@pytest.fixture(scope="module")
def engine(tmp_path_factory):
    folder = tmp_path_factory.mktemp("sequence")
    (folder / "docs").mkdir()
    (folder / "docs" / "dp7.md").write_text(_PUMP, encoding="utf-8")
    (folder / "docs" / "fv2.txt").write_text(_VALVE, encoding="utf-8")
    with LocalKnowledgeBase(folder / "kb", write=True) as kb:
        ingest_paths(kb, [folder / "docs"])
    kb = LocalKnowledgeBase(folder / "kb")
    yield QAEngine(kb)
    kb.close()


@pytest.mark.parametrize("question,verdict", [
    ("is step 2 of dp7 before step 5?", "yes"),  # through step 3
    ("does op 50 of dp7 wait for op 40", "yes"),
    ("on dp7, does the diaphragm have to go in before the check valves are fitted", "no"),  # separate branches
    ("can the check valves be fitted before the shaft bearing is pressed on dp7", "yes"),  # allowed: neither waits
    ("is it correct that the leak test on dp7 comes after closing the pump head?", "yes"),
    ("must step 6 of dp7 be done before step 5", "no"),  # the other way round
    ("does step 5 of dp7 follow step 2 directly", "no"),  # only through step 3
    ("is it correct that close pump head on dp7 cannot start until both op 30 and op 40 are finished", "yes"),
    ("can you confirm that dp7 starts by clamping the pump body", "yes"),
    ("is it correct that the leak test is the last thing done on dp7?", "yes"),
    ("is fitting the check valves the first step of dp7", "no"),
])
def test_two_steps_yes_no(engine, question, verdict):
    a = engine.ask(question)
    assert a.answerable, (question, a.text)
    assert a.text.lower().startswith(verdict), (question, a.text)


def test_before_or_after_names_the_order(engine):
    a = engine.ask("is step 3 of dp7 before or after step 4?")
    assert a.answerable and a.text.startswith("Neither"), a.text
    a = engine.ask("is step 6 of dp7 before or after step 2?")
    assert a.answerable and a.text.startswith("After") and "step 2" in a.text, a.text


@pytest.mark.parametrize("question", [
    "is step 2 of dp7 before the painting",  # no step is painting: refused, not answered for another step
    "does step 5 of dp7 wait for step 5",  # one step on both sides
    "is step 9 of dp7 before step 2",  # no such step
])
def test_unclear_pairs_refused(engine, question):
    a = engine.ask(question)
    assert not a.answerable, (question, a.text)


def test_other_yes_no_questions_are_not_order_checks(engine):
    a = engine.ask("does the first step of dp7 use the assembly fixture?")
    assert a.answerable and a.text.lower().startswith("yes"), a.text
    assert a.intent != "order_check"


@pytest.mark.parametrize("question,verdict", [
    ("dp7 can i fit the check valves before the shaft bearing is in?", "yes"),  # a product code first, no comma
    ("pump: does closing the pump head depend on the diaphragm going in first?", "yes"),  # a two-word topic first
    ("is pressing the shaft bearing a prerequisite for fitting the check valves on dp7?", "no"),
    ("is the diaphragm a prerequisite for closing the pump head on dp7?", "yes"),
])
def test_order_in_other_words(engine, question, verdict):
    a = engine.ask(question)
    assert a.answerable and a.intent == "order_check", (question, a.text)
    assert a.text.lower().startswith(verdict), (question, a.text)


@pytest.mark.parametrize("question,total", [
    ("dp7 step 2 + step 3 time", "70 s"),
    ("how long do op 20 and op 30 take together on dp7", "70 s"),
    ("On dp7, pressing the bearing plus the leak test, both times summed, how many seconds?", "100 s"),
    ("The two O-ring fitting jobs on fv2 - how much time do they come to together?", "75 s"),  # both steps that name it
])
def test_two_step_times_added(engine, question, total):
    a = engine.ask(question)
    assert a.answerable and a.intent == "summed_time", (question, a.text)
    assert a.text.endswith(f"{total} together."), (question, a.text)


@pytest.mark.parametrize("question", [
    "sum of all step times for dp7",  # the total, not two steps
    "the painting plus the leak test on dp7, both times summed",  # one side names no step
])
def test_summed_time_only_for_two_named_steps(engine, question):
    a = engine.ask(question)
    if a.answerable:
        assert a.intent == "total_time" and "230 s" in a.text, (question, a.text)
    else:
        assert a.intent == "summed_time", (question, a.text)
