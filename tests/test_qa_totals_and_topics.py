"""Readings the held-out rounds of the afternoon of 2026-12-24 (blind615-650) asked for (issue 12 §3): a product's
total said in total words only, the steps that start or end the process counted and named by their table ("nothing
in their After column", "the very last row"), a step topic and the "it" of the question after it, a part claimed by
its name and its use, two products compared in the rewrites' words, a kit of two operations named in the context,
plural things fitted as a class of steps, and sums of "those two" steps refused rather than answered with the total.
Documents written here, and the toolkit's own prv1; most cases fail on 8ababf6, the engine at the start of that session.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from assemplanner.knowledge.ingest import ingest_paths
from assemplanner.knowledge.qa import QAEngine
from assemplanner.knowledge.store import LocalKnowledgeBase

PRV1 = Path(__file__).resolve().parents[1] / "kb" / "prv1.md"

VALVE = """# Routing: gate valve GTV3

| Step | Operation | Description | Tool | Parts | Time | After |
|---|---|---|---|---|---|---|
| 1 | Install seat O-ring | Fit the O-ring into the seat groove. | O-ring cone | 1 seat O-ring p9931; 1 valve seat p9932 (base) | 30 s | |
| 2 | Press-fit valve seat | Press the seat into the body. | arbor press | 1 valve body p9933 (base); 1 valve seat p9932 | 45 s | 1 |
| 3 | Insert gate | Slide the gate into the body guide. | gate fixture | 1 gate p9934 | 35 s | 2 |
| 4 | Install stem O-ring | Fit the O-ring onto the stem. | O-ring cone | 1 stem O-ring p9935; 1 valve stem p9936 (base) | 25 s | |
| 5 | Press-fit guide bushing | Press the guide bushing into the bonnet. | arbor press | 1 guide bushing p9937; 1 bonnet p9938 (base) | 40 s | 4 |
| 6 | Tighten bonnet | Tighten the bonnet onto the body. | torque wrench | 1 bonnet p9938 | 50 s | 3; 5 |
| 7 | Tighten gland nut | Tighten the gland nut over the stem. | torque wrench | 1 gland nut p9939 | 30 s | 6 |
| 8 | Leak test | Pressurise the valve and watch the gauge. | leak tester | | 60 s | 7 |
"""

CLIP = """# Routing: hose clip HCL2

| Step | Operation | Description | Tool | Parts | Time | After |
|---|---|---|---|---|---|---|
| 1 | Load clip band | Place the clip band in the clip nest. | clip nest | 1 clip band p9941 (base) | 15 s | |
| 2 | Rivet screw housing | Rivet the screw housing to the band. | rivet press | 1 screw housing p9942 | 40 s | 1 |
| 3 | Insert worm screw | Drop the worm screw and its spring into the housing bore. | tweezers | 1 worm screw p9943; 1 screw spring p9944 | 25 s | 2 |
| 4 | Fit end cap | Press the end cap over the housing. | arbor press | 1 end cap p9945 | 20 s | 3 |
| 5 | Leak test | Close the clip on the test mandrel and check it holds air. | test mandrel | | 30 s | 4 |
"""


@pytest.fixture(scope="module")
def engine(tmp_path_factory):
    folder = tmp_path_factory.mktemp("totals")
    (folder / "docs").mkdir()
    for name, text in (("gtv3.md", VALVE), ("hcl2.md", CLIP), ("prv1.md", PRV1.read_text(encoding="utf-8"))):
        (folder / "docs" / name).write_text(text, encoding="utf-8")
    with LocalKnowledgeBase(folder / "kb", write=True) as kb:
        assert all(r.status == "added" for r in ingest_paths(kb, [folder / "docs"]))
    kb = LocalKnowledgeBase(folder / "kb")
    yield QAEngine(kb)
    kb.close()


@pytest.mark.parametrize("question, must, must_not", [
    # a product's total in total words alone
    ("GTV3 total, all steps added up", ["315 s"], []),
    ("What does a complete HCL2 take, time-wise?", ["130 s"], []),
    ("How much labour time is in one HCL2, all steps together?", ["130 s"], []),
    # the steps that start or end the process, named, counted, and by the document's table
    ("how many ops on GTV3 have no predecessor", ["2 steps"], []),
    ("which ops can we start on straight away on GTV3", ["Install seat O-ring", "Install stem O-ring"], ["Insert gate"]),
    ("do we open GTV3 with the seat O-ring?", ["Yes"], []),
    ("Which prv1 operations have nothing in their After column?", ["Install seat O-ring", "Press-fit guide bushing"], ["Apply torque"]),
    ("Which operations of prv1 are not a prerequisite of any other operation?", ["Press-fit valve seat", "Apply torque"], ["Tighten lock nut"]),
    ("Reading down the prv1 table, which operation sits in the very last row?", ["Tighten lock nut"], []),
    ("kicking off a prv1, whats op 1", ["Install seat O-ring"], []),
    # a step as the topic, and the question's "it" after it
    ("The HCL2 step where the end cap is pressed over the housing - what is it and how long does it take?",
     ["Fit end cap", "20 s"], ["130 s"]),
    ("The operation where the diaphragm is laid on bead side up: what is it called and what's its op number on prv1?",
     ["Install diaphragm", "op 30"], ["12 steps"]),
    # the parts of two operations the context names, and things fitted in several steps
    ("I am preparing the kit for operations 40 and 50 of prv1. Which parts does that kit need, counting both operations?",
     ["p205", "p206", "p207"], ["p201"]),
    ("how many o-rings on prv1 and what are their part nos", ["p201", "p208"], ["p203"]),
    ("Which tool is used to fit the O-rings on prv1?", ["O-ring tool"], []),
    ("Does the stem O-ring (op 80) have to be fitted before the lock nut is tightened in op 120 on prv1, even if not directly?", ["Yes"], []),
    # a part claimed by its name and its use
    ("Is it correct that p9934 is the gate slid into the body guide on GTV3?", ["Yes"], []),
    # two products, in the rewrites' words or with one left out
    ("Are there any tools GTV3 and HCL2 both use?", ["arbor press"], ["O-ring cone"]),
    ("Which tool does GTV3 need that the HCL2 hose clip doesn't use at all?", ["O-ring cone", "torque wrench"], ["arbor press"]),
    ("Which products are using the arbor press?", ["GTV3", "HCL2"], []),
    ("Who's using the rivet press?", ["HCL2"], ["GTV3"]),
    # a tool used in more than one step, said with a number
    ("On HCL2 one tool is used in two different operations. Which one?", ["No tool"], []),
    ("which tool is used in two steps of GTV3", ["O-ring cone", "arbor press", "torque wrench"], []),
    # steps that list no part; a second half about the step the first found
    ("prv1: how many steps don't list any parts at all", ["2 steps", "Pre-tighten bonnet", "Apply torque"], []),
    ("what's p212 and how long is the step it goes in", ["lock nut", "58 s"], ["1135"]),
    ("Which op number is the one where we put the o-ring on the stem of prv1, and how long is it", ["op 80", "102 s"], ["1135"]),
])
def test_readings_of_blind615_650(engine, question, must, must_not):
    a = engine.ask(question)
    assert a.answerable, a.text
    for word in must:
        assert word in a.text, (word, a.text)
    for word in must_not:
        assert word not in a.text, (word, a.text)


@pytest.mark.parametrize("question", [
    # "those two" of a context sentence: some steps, not the product's total
    "The bonnet and the gland nut are tightened in two operations on GTV3. How much time do those two take together?",
    # a length, not a time
    "How long is the worm screw on HCL2, in mm?",
    # the name fits, the use is not the document's
    "Is it correct that p9934 is the gate pressed into the bonnet on GTV3?",
    # the step is not described in these words: no whole-process listing instead
    "On HCL2, what's the step where the ribbon cable gets plugged onto the motor?",
    # a thing the product does not have: no parts list instead
    "what's the part number for the pressure gauge on prv1",
])
def test_readings_that_must_stay_refused(engine, question):
    a = engine.ask(question)
    assert not a.answerable, a.text
