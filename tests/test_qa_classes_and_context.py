"""Readings the held-out rounds at the end of the morning of 2026-12-24 (blind507-614) asked for (issue 12 §3): a class
of steps named by the words their operation names share ("the press-fit operations", "the two torque wrench ops"), the
parts of a family ("which O-rings"), two products compared by one figure, a step named in another sentence of the
message ("he's allowed to do that", "there"), a step found by a figure its instruction quotes, "which step ... and how
long does it take", a fixture asked for, and sums over several products. Documents written here; 18 of the 23 cases
fail on c646cb0, the engine at the start of that session.
"""

from __future__ import annotations

import pytest

from assemplanner.knowledge.ingest import ingest_paths
from assemplanner.knowledge.qa import QAEngine
from assemplanner.knowledge.store import LocalKnowledgeBase

VALVE = """# Routing: gate valve GTV3

| Step | Operation | Description | Tool | Parts | Time | After |
|---|---|---|---|---|---|---|
| 1 | Install seat O-ring | Fit the O-ring into the seat groove. | O-ring cone | 1 seat O-ring p9901; 1 valve seat p9902 (base) | 30 s | |
| 2 | Press-fit valve seat | Press the seat into the body. | arbor press | 1 valve body p9903 (base); 1 valve seat p9902 | 45 s | 1 |
| 3 | Insert gate | Slide the gate into the body guide. | gate fixture | 1 gate p9904 | 35 s | 2 |
| 4 | Install stem O-ring | Fit the O-ring onto the stem. | O-ring cone | 1 stem O-ring p9905; 1 valve stem p9906 (base) | 25 s | |
| 5 | Press-fit guide bushing | Press the guide bushing into the bonnet. | arbor press | 1 guide bushing p9907; 1 bonnet p9908 (base) | 40 s | 4 |
| 6 | Tighten bonnet | Tighten the bonnet to 12-14 N-m on the body. | torque wrench | 1 bonnet p9908 | 50 s | 3; 5 |
| 7 | Fit pressure spring | Set the pressure spring and its spring seat on the stem. | spring hook | 1 pressure spring p9909; 1 spring seat p9910 | 20 s | 6 |
| 8 | Tighten gland nut | Tighten the gland nut over the stem. | torque wrench | 1 gland nut p9911 | 30 s | 7 |
| 9 | Leak test | Pressurise the valve and watch the gauge. | leak tester | | 60 s | 8 |
"""

CLIP = """# Routing: hose clip HCL2

| Step | Operation | Description | Tool | Parts | Time | After |
|---|---|---|---|---|---|---|
| 1 | Load clip band | Place the clip band in the clip nest. | clip nest | 1 clip band p9921 (base) | 15 s | |
| 2 | Rivet screw housing | Rivet the screw housing to the band. | rivet press | 1 screw housing p9922 | 40 s | 1 |
| 3 | Insert worm screw | Drop the worm screw and its spring into the housing bore. | tweezers | 1 worm screw p9923; 1 screw spring p9924 | 25 s | 2 |
| 4 | Fit end cap | Press the end cap over the housing. | arbor press | 1 end cap p9925 | 20 s | 3 |
| 5 | Leak test | Close the clip on the test mandrel and check it holds air. | test mandrel | | 30 s | 4 |
"""


@pytest.fixture(scope="module")
def engine(tmp_path_factory):
    folder = tmp_path_factory.mktemp("classes")
    (folder / "docs").mkdir()
    for name, text in (("gtv3.md", VALVE), ("hcl2.md", CLIP)):
        (folder / "docs" / name).write_text(text, encoding="utf-8")
    with LocalKnowledgeBase(folder / "kb", write=True) as kb:
        assert all(r.status == "added" for r in ingest_paths(kb, [folder / "docs"]))
    kb = LocalKnowledgeBase(folder / "kb")
    yield QAEngine(kb)
    kb.close()


@pytest.mark.parametrize("question, must, must_not", [
    # a class of steps by their operation names, or by the tool they use
    ("How many press-fit operations does GTV3 have?", ["2"], []),
    ("Which parts do the press-fit operations on GTV3 use?", ["p9902", "p9903", "p9907", "p9908"], ["p9901", "p9905"]),
    ("What parts are handled in the two O-ring operations of GTV3?", ["p9901", "p9905"], ["p9907"]),
    ("On GTV3, what do the two torque wrench operations take together?", ["80 s"], []),
    ("How many seconds do the GTV3 steps on the arbor press add up to?", ["85 s"], []),
    ("Which parts get put on with the arbor press on HCL2?", ["p9925"], ["p9923"]),
    ("For GTV3, add up ops (1, 2 and 4) - how many seconds is that?", ["100 s"], []),
    ("What do the step times of HCL2 add up to?", ["130 s"], []),
    # the parts of one family: the head of the part's name
    ("Which O-rings does GTV3 use? Part numbers, please.", ["p9901", "p9905"], ["p9902"]),
    ("which springs go into GTV3?", ["p9909"], ["p9910"]),
    # two products compared by one figure
    ("Which takes longer to build, GTV3 or HCL2, and by how much?", ["335 s", "130 s", "205 s"], []),
    ("Does HCL2 have more steps than GTV3?", ["No."], []),
    # a step named in another sentence of the message
    ("He wants to fit the pressure spring on the GTV3 and asked what all has to be finished before he's allowed to do that.",
     ["Install seat O-ring", "Tighten bonnet"], ["Tighten gland nut", "Leak test"]),
    ("HCL2: she's at the step where the screw and its little spring drop into the housing bore. Which parts go in there?",
     ["p9923", "p9924"], ["p9921", "p9925"]),
    ("HCL2 tech just riveted the screw housing. What's the very next operation he does?", ["Insert worm screw"], ["Fit end cap"]),
    # a figure the instruction quotes picks the step
    ("In GTV3 there's a step where 12-14 N-m goes onto the bonnet. What number is that step?", ["Step 6"], ["Step 5 "]),
    # which step, then "it"
    ("which step of HCL2 is the riveting one, and how long does it take", ["Rivet screw housing", "40 s"], ["130 s"]),
    # a fixture asked for is not just any tool
    ("On HCL2, what fixture does the band sit in when the screw housing gets riveted?", ["no fixture"], []),
    # figures of several products added up
    ("Leak test on the GTV3 plus leak test on the HCL2: how many seconds is that together?", ["90 s"], []),
    ("If we build one each of GTV3 and HCL2, how many steps is that in total?", ["14"], []),
])
def test_readings_of_blind507_614(engine, question, must, must_not):
    a = engine.ask(question)
    assert a.answerable or any("no fixture" in m for m in must), a.text
    for word in must:
        assert word in a.text, (word, a.text)
    for word in must_not:
        assert word not in a.text, (word, a.text)


@pytest.mark.parametrize("question", [
    # a number said that the class does not have: the words name other steps than the asker means
    "the three press-fit ops on GTV3 together, how long is that",
    # a comparison by two figures at once
    "which has more steps and more tools, GTV3 or HCL2?",
    # "which step ... and how long does it take" where no one step is found
    "which step of HCL2 is the welding one, and how long does it take",
])
def test_readings_that_must_stay_refused(engine, question):
    a = engine.ask(question)
    assert not a.answerable, a.text
