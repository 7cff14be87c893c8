"""Questions that leave something out, claims to check, and products named the way plants write them, on
documents the test writes (qa/parse.py `_besides`, engine.py `_leave_out` and the product finders, focus.claim):

- a product left out of "which products use X" ("anything other than the frame feeder", "where else besides SB3");
- a tool, part or step left out of a product's lists, a step count, a total time, the first or last step; any
  other question that leaves something out is refused, not answered as if it left nothing out;
- "So X before Y, right?", "I reckon ...?", "the test is done before ...?": yes/no about the order;
- "FF-6", "ff 6", "frame feeder number six"; a product found by a step's whole name or by names only it has;
- two questions in one ("how many steps ... and which one is the last"): both answered (qa/compound.py);
- a step with neither a source line nor a numbered part still counts in the process listing (an xlsx test step).
"""

from __future__ import annotations

import pytest

from assemplanner.knowledge.ingest import ingest_paths
from assemplanner.knowledge.qa import QAEngine
from assemplanner.knowledge.store import LocalKnowledgeBase

_FEEDER = """# Frame feeder FF6

| Op | Operation | Description | Tool | Parts | Time | After |
|----|-----------|-------------|------|-------|------|-------|
| 10 | Load feeder box | Place the feeder box in the nest. | assembly nest | 1 feeder box p9501 (base) | 20 | |
| 20 | Insert float ladder | Tap the float ladder into the box. | rubber mallet | 1 float ladder p9502 | 30 | 10 |
| 30 | Fit top bar | Knock the top bar onto the box ends. | rubber mallet | 1 top bar p9503 | 40 | 20 |
| 40 | Staple mesh | Staple the bee mesh over the opening. | staple gun | 1 bee mesh p9504; 6 staples p9505 | 50 | 30 |
| 50 | Screw hanging lugs | Screw the two hanging lugs to the top bar. | cordless screwdriver | 2 hanging lugs p9506; 4 M5 screws p9507 | 60 | 40 |
| 60 | Fill test | Fill the feeder with water and check for drips. | measuring jug | | 45 | 50 |
"""

_BELLOWS = """Assembly process for smoker bellows SB3

1. Clamp front board: clamp the front board p9511 in the fixture. Tool: clamp fixture. Time: 20 s.
2. Staple bellows leather: staple the leather p9512 to the boards with 8 staples p9505. Tool: staple gun. Time: 90 s.
3. Fit nozzle: screw the nozzle p9513 on with 2 M5 screws p9507. Tool: torque driver. Time: 30 s.
4. Attach back board: staple the back board p9514 to the leather. Tool: staple gun. Time: 40 s.
"""

_GEARBOX_ROWS = [
    [10, "Load gear housing", "Put the housing in the nest.", "housing nest", "1 gear housing p9521 (base)", 20, None],
    [20, "Insert drive pinion", "Push the pinion into its bore.", "pinion press", "1 drive pinion p9522", 30, 10],
    [30, "Function test", "Turn the handle through all positions.", "test rig", None, 60, 20],
]


def _write_gearbox(path):
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Tilt-turn gear box TG8"])
    ws.append([])
    ws.append(["Op", "Operation", "Description", "Tools", "Parts", "Time (s)", "After"])
    for row in _GEARBOX_ROWS:
        ws.append(row)
    wb.save(path)


@pytest.fixture(scope="module")
def engine(tmp_path_factory):
    folder = tmp_path_factory.mktemp("leave_out")
    docs = folder / "docs"
    docs.mkdir()
    (docs / "ff6.md").write_text(_FEEDER, encoding="utf-8")
    (docs / "sb3.txt").write_text(_BELLOWS, encoding="utf-8")
    _write_gearbox(docs / "tg8.xlsx")
    with LocalKnowledgeBase(folder / "kb", write=True) as kb:
        results = ingest_paths(kb, [docs])
    assert all(r.status == "added" for r in results), [r.error for r in results]
    kb = LocalKnowledgeBase(folder / "kb")
    yield QAEngine(kb)
    kb.close()


@pytest.mark.parametrize("question,must,must_not", [
    # a product left out
    ("Is the rubber mallet used on anything other than the frame feeder?", ["No", "besides frame feeder FF6"], ["Yes"]),
    ("Where else is the staple gun used besides the smoker bellows?", ["1 product besides smoker bellows SB3", "frame feeder FF6 (step 4)"],
     ["SB3 (step"]),
    ("Apart from FF6, which products use the M5 screws?", ["smoker bellows SB3 (step 3)"], ["FF6 (step"]),
    # a tool, part or step left out of a product's lists
    ("which tools besides the rubber mallet does FF6 need", ["staple gun", "Left out, as asked: rubber mallet"], ["rubber mallet (step"]),
    ("FF6 parts other than the screws?", ["p9506", "Left out, as asked: M5 screws"], ["p9507"]),
    ("Which parts make up FF6? Leave the staples and the screws out.", ["p9504"], ["p9505", "p9507"]),
    ("What tools does FF6 need, not counting the fill test?", ["cordless screwdriver"], ["measuring jug"]),
    ("How many steps does FF6 have, leaving out the fill test?", ["6 steps", ", 5."], []),
    ("What's the total time of FF6 if you leave out the fill test?", ["200 s"], []),
    ("Not counting the fill test, what's the last operation on FF6?", ["Screw hanging lugs"], ["Fill test"]),
    # claims to check
    ("So the mesh gets stapled before the hanging lugs are screwed on FF6, right?", ["Yes"], []),
    ("I think on FF6 the top bar goes in before the float ladder, yes?", ["No"], []),
    ("on FF6 the fill test is done before the top bar is fitted?", ["No"], []),
    # products named the way plants write them
    ("how many steps does FF-6 have", ["6 steps"], []),
    ("what is the last step of ff 6", ["Fill test"], []),
    ("what is the first step of frame feeder number six", ["Load feeder box"], []),
    ('Does "Fit top bar" have to wait for the float ladder?', ["Yes", "frame feeder FF6"], []),
    ("how many hanging lugs", ["2"], []),
    # two questions in one: both answered
    ("how many steps does FF6 have and which one is the last", ["6 steps", "Fill test"], []),
    ("step 3 of FF6 - how many seconds, and with what tool?", ["40 s", "rubber mallet"], []),
    ("FF6: times for op 10 and op 20?", ["20 s", "30 s"], []),
    # words of the last round
    ("How long is the whole FF6 job, all steps added up?", ["245 s"], []),
    ("What do ops 20 and 30 on FF6 take together?", ["70 s together"], []),
    ("Check: does step 4 of FF6 use the staple gun?", ["Yes"], []),
    # an office step with no numbered part and no source line is still a step
    ("list the operations of TG8", ["3 steps", "Function test"], []),
])
def test_leave_out_claims_and_names(engine, question, must, must_not):
    a = engine.ask(question)
    assert a.answerable, (question, a.text)
    for s in must:
        assert s in a.text, (question, s, a.text)
    for s in must_not:
        assert s not in a.text, (question, s, a.text)


@pytest.mark.parametrize("question", [
    "which step besides step 2 uses the rubber mallet on FF6",  # leaving a step out of "which step" is not supported
    "What is the first step of FF6, not counting the paint booth?",  # names nothing of FF6: nothing to leave out
    "which tools does the feeder box need",  # a part where a product belongs: no product found by its part names
])
def test_leave_out_refused(engine, question):
    a = engine.ask(question)
    assert not a.answerable, (question, a.text)
