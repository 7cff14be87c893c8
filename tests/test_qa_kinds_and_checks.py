"""Readings the 2026-12-24 late-morning held-out rounds (blind399-476) asked for (issue 12 §3): products named by
their kinds ("the bypass tray and the paper cassette", "the vented bell", "dual shaft hinge"), yes/no checks of
start and end steps, parts only ever used as the base, part numbers used in several steps, part lists with
quantities, figures claimed in other words, order words ("held up until", "waits directly for"), and the refusals
that must not turn into answers about something else. Documents written here.
"""

from __future__ import annotations

import pytest

from assemplanner.knowledge.ingest import ingest_paths
from assemplanner.knowledge.qa import QAEngine
from assemplanner.knowledge.store import LocalKnowledgeBase

CASSETTE = """# Routing: paper cassette PCS4

| Step | Operation | Description | Tool | Parts | Time | After |
|---|---|---|---|---|---|---|
| 1 | Load cassette frame | Place the cassette frame in the tray fixture. | tray fixture | 1 cassette frame p8801 (base) | 20 s | |
| 2 | Press pad holder | Press the pad holder into the frame front. | snap-fit press | 1 pad holder p8802 | 30 s | 1 |
| 3 | Fit lift plate | Set the lift plate on the two springs. | spring hook | 1 lift plate p8803; 2 lift springs p8804 | 45 s | 1 |
| 4 | Screw front cover | Fit the front cover and drive the four screws. | torque driver | 1 front cover p8805; 4 M3 tapping screws p8806 | 60 s | 2; 3 |
| 5 | Slide test | Slide the cassette in and out ten times. | test rail | | 40 s | 4 |
"""

TRAY = """# Routing: bypass feed tray BFT7

| Step | Operation | Description | Tool | Parts | Time | After |
|---|---|---|---|---|---|---|
| 1 | Place tray base | Place the tray base in the tray nest. | tray nest | 1 tray base p8811 (base) | 15 s | |
| 2 | Press hinge arms | Press both hinge arms into the base. | snap-fit press | 2 hinge arms p8812 | 35 s | 1 |
| 3 | Mount telescopic cover | Slide the telescopic cover over the arms. | cover jig | 1 telescopic cover p8813 | 25 s | 2 |
| 4 | Screw guide | Screw the guide to the base with two screws. | torque driver | 1 guide p8814; 2 M3 tapping screws p8806 | 50 s | 3 |
| 5 | Feed test | Feed ten sheets through the tray. | feed tester | | 60 s | 4 |
"""

BELL = """# Routing: vented motor bell VMB5

| Step | Operation | Description | Tool | Parts | Time | After |
|---|---|---|---|---|---|---|
| 1 | Clamp bell housing | Clamp the bell housing in the bell nest. | bell nest | 1 bell housing p8821 (base) | 20 s | |
| 2 | Press bearing | Press the bearing into the housing, using the housing as the base again. | arbor press | 1 bell housing p8821 (base); 1 bearing p8822 | 40 s | 1 |
| 3 | Fit shaft | Push the shaft through the bearing. | shaft guide | 1 shaft p8823; 1 bearing p8822 (base) | 30 s | 2 |
| 4 | Mount wheel in fork | Set the rotor wheel in the fork and drive the pin. | rubber mallet | 1 rotor wheel p8824; 1 fork p8825 | 35 s | 3 |
| 5 | Runout check | Measure how much the rim wobbles with the dial indicator. | dial indicator | | 45 s | 4 |
"""


@pytest.fixture(scope="module")
def engine(tmp_path_factory):
    folder = tmp_path_factory.mktemp("kinds")
    (folder / "docs").mkdir()
    for name, text in (("pcs4.md", CASSETTE), ("bft7.md", TRAY), ("vmb5.md", BELL)):
        (folder / "docs" / name).write_text(text, encoding="utf-8")
    with LocalKnowledgeBase(folder / "kb", write=True) as kb:
        assert all(r.status == "added" for r in ingest_paths(kb, [folder / "docs"]))
    kb = LocalKnowledgeBase(folder / "kb")
    yield QAEngine(kb)
    kb.close()


@pytest.mark.parametrize("question, must, must_not", [
    # two products named by their kinds, one by one or compared
    ("Name the opening operation for the bypass tray and for the paper cassette.", ["Place tray base", "Load cassette frame"], []),
    ("Which parts are common to the paper cassette and the bypass tray?", ["p8806"], ["p8801", "p8811"]),
    ("Which tools are shared between the paper cassette and the bypass tray?", ["snap-fit press", "torque driver"], ["spring hook"]),
    # a kind's head with a word before it
    ("On the vented bell, which tool is used when the wheel goes into the fork?", ["rubber mallet"], ["shaft guide"]),
    # the snap-fit press keeps its name
    ("where is the snap-fit press used", ["PCS4", "BFT7"], ["VMB5"]),
    # order words
    ("Which step is held up directly until the telescopic cover is on the BFT7?", ["Screw guide"], ["Press hinge arms"]),
    ("which step waits directly for the telescopic cover on BFT7", ["Screw guide"], ["Press hinge arms"]),
    # start and end steps, yes or no
    ("On PCS4, can Fit lift plate be started before the pad holder is pressed?", ["Yes"], []),
    ("Is Load cassette frame a step of PCS4 that no other step waits for?", ["No"], []),
    # parts only ever the base, part numbers in several steps, quantities
    ("Which VMB5 parts only ever appear in a base role and are never the part being assembled?", ["p8821"], ["p8822", "p8823"]),
    ("Which part numbers on VMB5 are used in more than one operation?", ["p8821", "p8822"], ["p8823"]),
    ("all pn's on pcs4 w/ qty", ["4 pieces", "p8806"], []),
    ("Counting quantities, how many individual pieces go into one PCS4?", ["10 pieces in all"], []),
    ("How many p8806 screws go into one PCS4 plus one BFT7?", ["4", "2"], []),
    ("PCS4 qty of M3 screws on the cover", ["4"], []),
    # sums and claims in other words
    ("Add up ops 2 and 3 on PCS4 for me, in seconds.", ["75 s"], []),
    ("Is step 4 of the PCS4 routing given as 60 seconds?", ["Yes"], []),
    ("step 2 and step 3 on PCS4 are done by one person. How long do the two take together?", ["75 s"], []),
])
def test_questions_in_other_words_are_answered(engine, question, must, must_not):
    a = engine.ask(question)
    assert a.answerable, (question, a.text)
    for m in must:
        assert m in a.text, (question, a.text)
    for m in must_not:
        assert m not in a.text, (question, a.text)


@pytest.mark.parametrize("question", [
    "What's the part number of the glue used on the BFT7?",  # no numbered part is glue: not the whole list
    "Which personal protective equipment must be worn during the BFT7 feed test?",
    "how many stations is PCS4 run on",
    "PCS4 target cycle time on the line?",
    "what does the weight of the PCS4 cassette come to",
])
def test_what_no_document_states_is_refused(engine, question):
    a = engine.ask(question)
    assert not a.answerable, (question, a.text)
