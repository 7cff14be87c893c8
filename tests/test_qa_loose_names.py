"""A product named by a run of its kind's words, and "where used" asked in words the grammar has no entry for,
on documents the test writes (qa/parse.py `_find_product`, `_asks_where_used`):

- "the window frame" for the display window frame WF3, "the rotor hub" for the centrifuge rotor hub RH3, even
  where the same words also make a part's name ("rotor hub body");
- "where-used for p9603", "hex key products", "P9603 GOES INTO WHICH ASSYS", "which of our units need the
  torque driver": the products that use the one part or tool named; a question that also asks how many or
  when is not read that way;
- claims to confirm ("is it correct that ...", "please confirm which ...") read as the question they stand for;
- "the cycle time of the step where ..." is that step's time or a refusal, never the product's total;
- a bare joining verb ("which components get fitted") names no step; an operation done twice is the one the
  question counts to ("the last O-ring"), else refused;
- "is p9612 the ball bearing": yes or no, with the part's names.
"""

from __future__ import annotations

import pytest

from assemplanner.knowledge.ingest import ingest_paths
from assemplanner.knowledge.qa import QAEngine
from assemplanner.knowledge.store import LocalKnowledgeBase

_FRAME = """# Assembly routing — display window frame WF3

| Op | Operation | Description | Tool | Parts | Time | After |
|----|-----------|-------------|------|-------|------|-------|
| 10 | Load frame | Put the display window frame in the frame fixture. | frame fixture | 1 display window frame p9601 (base) | 15 | |
| 20 | Dispense adhesive | Run an adhesive bead around the window rebate. | adhesive dispenser | 1 PU adhesive p9602 | 35 | 10 |
| 30 | Screw bracket | Fix the mounting bracket with two screws. | torque driver | 1 mounting bracket p9604; 2 M3 screws p9603 | 40 | 20 |
"""

_HUB = """# Assembly routing — centrifuge rotor hub RH3

| Step | Operation | Description | Tool | Parts | Time | After |
|---|---|---|---|---|---|---|
| 1 | Clean hub bore | Wipe the hub bore. | solvent dispenser | 1 rotor hub body p9611 (base) | 30 s | |
| 2 | Press bearing | Press the bearing into the hub. | arbor press | 1 ball bearing p9612 | 45 s | 1 |
| 3 | Fit cover | Screw the cover on with four screws. | torque driver | 1 cover p9613; 4 M3 screws p9603 | 1 min | 2 |
| 4 | Tighten set screw | Tighten the set screw. | hex key | 1 set screw p9614 | 20 s | 3 |
"""


_VALVE = """# Assembly routing — ball valve VB2

| Step | Operation | Description | Tool | Parts | Time | After |
|---|---|---|---|---|---|---|
| 1 | Load body | Put the valve body in the nest. | valve nest | 1 valve body p9621 (base) | 10 s | |
| 2 | Fit O-ring | Roll the small O-ring onto the stem. | cone A | 1 small O-ring p9622 | 20 s | 1 |
| 3 | Fit O-ring | Roll the large O-ring onto the cap. | cone B | 1 large O-ring p9623 | 25 s | 2 |
| 4 | Leak test | Pressurise and check for leaks. | leak tester | | 60 s | 3 |
"""


@pytest.fixture(scope="module")
def engine(tmp_path_factory):
    folder = tmp_path_factory.mktemp("loose_names")
    docs = folder / "docs"
    docs.mkdir()
    (docs / "wf3.md").write_text(_FRAME, encoding="utf-8")
    (docs / "rh3.md").write_text(_HUB, encoding="utf-8")
    (docs / "vb2.md").write_text(_VALVE, encoding="utf-8")
    with LocalKnowledgeBase(folder / "kb", write=True) as kb:
        results = ingest_paths(kb, [docs])
    assert all(r.status == "added" for r in results), [r.error for r in results]
    kb = LocalKnowledgeBase(folder / "kb")
    yield QAEngine(kb)
    kb.close()


@pytest.mark.parametrize("question,must,must_not", [
    # a run of the kind's words names the product
    ("what's the total work content on the window frame", ["90 s", "WF3"], []),
    ("How many distinct tools does the rotor hub need?", ["4 different tools", "RH3"], []),
    ("All the equipment that goes into the rotor hub, start to finish?", ["arbor press", "hex key"], ["frame fixture"]),
    # where used, in words the grammar has no entry for
    ("Where-used for P/N p9603?", ["2 products", "WF3 (step 3)", "RH3 (step 3)"], []),
    ("P9603 GOES INTO WHICH ASSYS", ["WF3", "RH3"], []),
    ("hex key products", ["1 product", "RH3 (step 4)"], ["WF3"]),
    ("Which of our units need the torque driver?", ["WF3 (step 3)", "RH3 (step 3)"], []),
    ("What is the PU adhesive used on?", ["WF3 (step 2)"], ["RH3"]),
    ("Where is the arbor press needed - which product?", ["RH3 (step 2)"], ["WF3"]),
    # claims to confirm
    ("Is it correct that a torque driver is used somewhere on WF3?", ["Yes"], []),
    ("Is it correct that a hex key is used on WF3?", ["No"], []),
    ("Please confirm which tool is used on RH3 when the bearing is pressed into the hub.", ["arbor press"], ["torque driver"]),
    ("Is it correct that RH3 is finished off with tightening the set screw?", ["Yes", "last step"], []),
    # a step's time by its description, never the total
    ("Cycle time of the step where the bearing gets pressed on RH3?", ["45 s"], ["total"]),
    # a bare joining verb names no step; one operation done twice
    ("Which components get fitted on RH3?", ["p9611", "p9612", "p9614"], []),
    ("What tool is used for the last O-ring fitting on VB2?", ["cone B"], ["cone A"]),
    # a part's name claimed
    ("Quick check: is p9612 the ball bearing?", ["Yes", "ball bearing"], []),
    ("is p9612 the cover?", ["No", "ball bearing, not the cover"], []),
    # a kind's word in the plural beside another of its words is the product's, not a step's
    ("What tools do I need to put together the WF3 display window frames?", ["3 tools"], []),
])
def test_loose_names(engine, question, must, must_not):
    a = engine.ask(question)
    assert a.answerable, (question, a.text)
    for s in must:
        assert s in a.text, (question, s, a.text)
    for s in must_not:
        assert s not in a.text, (question, s, a.text)


@pytest.mark.parametrize("question", [
    "how many hex keys products",  # asks a count, not where
    "when is the torque driver used",  # asks a step, with no product named
])
def test_not_read_as_where_used(engine, question):
    a = engine.ask(question)
    assert a.intent != "products_requiring", (question, a.text)


@pytest.mark.parametrize("question,must", [
    ("Cycle time of the step where the lid gets painted on RH3?", "painted"),  # no such step: refused, not the total
    ("What tool is used for the O-ring fitting on VB2?", "say which step"),  # steps 2 and 3 alike
])
def test_refused_not_guessed(engine, question, must):
    a = engine.ask(question)
    assert not a.answerable and must in a.text, (question, a.text)
