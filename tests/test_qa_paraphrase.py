"""The gold questions reworded: the engine must not depend on the paper's templates.

Every answerable gold row is asked again in other words (several templates per question type)
and scored by the same gold rules as `bench qa`.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from assemplanner.bench.qa import score
from assemplanner.knowledge.ingest import ingest_paths
from assemplanner.knowledge.qa import QAEngine
from assemplanner.knowledge.qa.parse import ORDINALS
from assemplanner.knowledge.store import LocalKnowledgeBase

ORD = {n: w for w, n in ORDINALS.items()}
ROLE = {"reference": ["reference part", "base part", "datum part"], "assembly": ["assembly part"], "tooling": ["tooling", "fixture"]}

TEMPLATES = {
    1: [
        "Describe step {k} of {pid}.",
        "What happens in the {ord} step of connector {pid}?",
        "In connector {pid}, what is done in step number {k}?",
        "Tell me about the {ord} operation of the {pid} assembly",
    ],
    2: [
        "Which parts and tools does step {k} of connector {pid} need?",
        "List the components required for the {ord} step of {pid}.",
        "What do I need for step {k} of {pid}?",
    ],
    3: [
        "What is the {role} in step {k} of connector {pid}?",
        "In connector {pid} step {k}, which part is the {role}?",
        "For the {ord} step of {pid}, name the {role}.",
    ],
    4: [
        "List all the steps of connector {pid} in order.",
        "How is connector {pid} assembled?",
        "Give me the whole assembly sequence for {pid}.",
    ],
    5: [
        "What comes after step {k} of connector {pid}?",
        "Which step follows step {k} in {pid}?",
        "After the {ord} step of {pid}, what is done next?",
    ],
    6: [
        "Is {feature} required for connector {pid}?",
        "Does {pid} need {feature}?",
        "Is there a {feature} step in connector {pid}?",
    ],
}
FEATURE = {"laser marking": "laser marking", "air blow": "high-pressure air blowing"}


@pytest.fixture(scope="module")
def engine(tmp_path_factory):
    paper = Path(__file__).resolve().parents[1] / "benchmarks" / "data" / "assemplanner-paper"
    folder = tmp_path_factory.mktemp("paraphrase")
    with LocalKnowledgeBase(folder, write=True) as kb:
        ingest_paths(kb, [paper / "QA" / "data_connector.txt"])
    kb = LocalKnowledgeBase(folder)
    yield QAEngine(kb)
    kb.close()


def _rows():
    paper = Path(__file__).resolve().parents[1] / "benchmarks" / "data" / "assemplanner-paper"
    with open(paper / "gold" / "connector_qa_gold.jsonl", encoding="utf-8") as fh:
        return [json.loads(line) for line in fh if line.strip()]


def _reworded(row: dict) -> list[str]:
    t = row["qtype"]
    k = row.get("step")
    fields = {"pid": row["product"], "k": k, "ord": ORD.get(k, f"{k}th") if k else ""}
    out = []
    for template in TEMPLATES[t]:
        if t == 3:
            for role in ROLE[row["role"]] if row["role"] in ROLE else []:
                out.append(template.format(role=role, **fields))
        elif t == 6:
            out.append(template.format(feature=FEATURE[row["feature"]], **fields))
        else:
            out.append(template.format(**fields))
    return out


@pytest.mark.parametrize("qtype", [1, 2, 3, 4, 5, 6])
def test_reworded_gold_questions(engine, qtype):
    wrong = []
    asked = 0
    for row in _rows():
        if row["qtype"] != qtype or row.get("answerable") is False:
            continue
        for question in _reworded(row):
            asked += 1
            answer = engine.ask(question).text
            if not score({**row, "question": question}, answer):
                wrong.append((question, answer))
    assert asked > 0
    assert wrong == [], f"{len(wrong)} of {asked} reworded questions wrong, e.g. {wrong[:3]}"


# ---------------------------------------------------------------------------- new forms on documents written here
# (issue 12 §3): a plant's own layouts, asked in sloppy words. Products not in any benchmark set.

_MIXER = """# Work instruction: kitchen mixer KM4 (rev. A)

| Op | Operation | Description | Tools | Parts | Time | After |
|----|-----------|-------------|-------|-------|------|-------|
| 10 | Press motor bearings | Press both bearings into the motor housing. | arbor press | 2 motor bearings p3001 (assembly); 1 motor housing p3000 (base) | 30 | |
| 20 | Insert rotor | Slide the rotor through the bearings. | general tool | 1 rotor p3002 (assembly) | 20 | 10 |
| 30 | Fit gear train | Place the gear train on the rotor shaft. | gear gauge | 1 gear train p3003; 3 gear pins p3004 | 45 | 20 |
| 40 | Mount speed switch | Clip the speed switch into the housing. | general tool | 1 speed switch p3005 | 15 | 10 |
| 50 | Close shell | Screw the upper shell on with 6 screws. | electric screwdriver | 1 upper shell p3006; 6 shell screws p3007 | 40 | 30, 40 |
| 60 | Run test | Run the mixer at all speeds. | test stand | | 60 | 50 |
"""

_KETTLE = """Assembly process for electric kettle ek2

1. Fit heating plate: place the heating plate p3021 into the kettle body p3020. Tool: general tool. Part: 1 heating plate p3021, 1 kettle body p3020. Time: 25 s.
2. Mount thermostat: screw the thermostat p3022 onto the plate. Tool: torque screwdriver. Part: 1 thermostat p3022, 2 screws p3007. Time: 35 s. After: 1.
3. Attach lid hinge: rivet the lid hinge p3023 to the body. Tool: riveting tool. Part: 1 lid hinge p3023. Time: 30 s. After: 1.
4. Leak test: fill with water and check the seams. Tool: leak tester. Time: 90 s. After: 2, 3.
"""


@pytest.fixture(scope="module")
def plant(tmp_path_factory):
    folder = tmp_path_factory.mktemp("paraphrase-plant")
    docs = folder / "docs"
    docs.mkdir()
    (docs / "km4.md").write_text(_MIXER, encoding="utf-8")
    (docs / "ek2.txt").write_text(_KETTLE, encoding="utf-8")
    with LocalKnowledgeBase(folder / "kb", write=True) as kb:
        results = ingest_paths(kb, [docs])
    assert all(r.status == "added" for r in results), [r.error for r in results]
    kb = LocalKnowledgeBase(folder / "kb")
    yield QAEngine(kb)
    kb.close()


@pytest.mark.parametrize("question,must,must_not", [
    # contractions, "op"/"ops", polite preambles, no question mark
    ("whats the 1st step for km4", ["Press motor bearings"], []),
    ("could you tell me which op wraps up km4?", ["Run test"], []),
    ("which op closes out the ek2 routing", ["Leak test"], []),
    ("how is the kettle finished off", ["Leak test"], []),
    ("what comes second on km4", ["Insert rotor"], []),
    ("what's the step before last on km4", ["Close shell"], []),
    ("what is the second last step of km4", ["Close shell"], ["Run test"]),
    ("walk me through ek2", ["Fit heating plate", "Mount thermostat", "Attach lid hinge", "Leak test"], []),
    ("give me the routing for km4", ["Press motor bearings", "Run test"], []),
    ("how many ops does km4 have", ["6 steps"], []),
    ("how many secs does the run test take on km4", ["60 s"], ["210"]),
    # the product named by its kind alone, when one product has it
    ("what tools does the kettle need", ["general tool", "torque screwdriver", "riveting tool", "leak tester"], []),
    # an operation named loosely, with grammar words inside
    ("what must be complete before we can close the shell on km4", ["Press motor bearings", "Insert rotor", "Fit gear train", "Mount speed switch"], ["Run test"]),
    ("what can start once the rotor is inserted on km4", ["Fit gear train"], ["Run test"]),
    ("what needs doing before the shell is closed on km4", ["Press motor bearings", "Fit gear train", "Mount speed switch"], ["Run test"]),
    ("which steps are downstream of the gear train fitting on km4", ["Close shell", "Run test"], ["Mount speed switch"]),
    ("what does the thermostat mounting in ek2 involve", ["Mount thermostat"], []),
    # a part put first, a part named alone, passive and wh-in-situ forms
    ("part p3005 - which km4 step is it used in", ["Mount speed switch"], []),
    ("which step is item p3023 needed for", ["ek2", "Attach lid hinge"], []),
    ("p3022 is used in which product", ["ek2"], ["km4"]),
    ("which product is the riveting tool needed for", ["ek2"], ["km4"]),
    ("what gets assembled with the arbor press?", ["km4"], ["ek2"]),
    ("which product has part p3003 in it", ["km4"], ["ek2"]),
    ("what products need part p3007", ["km4", "ek2"], []),
    # the product from an operation only one product has
    ("what comes before the run test", ["Close shell"], []),
    # bom, work content, counts of one step, quantities over a product
    ("total work content of km4", ["210 s"], []),
    ("how many parts go into op 50 of km4", ["2 different parts", "7 pieces"], []),
    ("how many gear pins does km4 use", ["3 gear pins"], []),
    ("the first two steps of km4", ["Press motor bearings", "Insert rotor"], ["Fit gear train"]),
    # neither one step nor the total: the two steps' times, added up
    ("how long do the first two steps of km4 take", ["30 s", "20 s", "50 s together"], ["210"]),
    ("how many products are there", ["2 products"], []),
    # a step by what it uses, a unique verb alone
    ("how long does the step using the riveting tool take on ek2", ["30 s"], ["180"]),
    ("what comes after the step that uses p3003", ["Close shell"], []),
    ("what tools are needed for the riveting on ek2", ["riveting tool"], ["leak tester"]),
    ("is a riveting tool used on the kettle", ["yes"], []),
    ("what comes after the rotor is inserted", ["Fit gear train"], []),
])
def test_new_forms_on_a_plants_documents(plant, question, must, must_not):
    a = plant.ask(question)
    assert a.answerable, (question, a.text)
    for s in must:
        assert s.lower() in a.text.lower(), (question, a.text)
    for s in must_not:
        assert s.lower() not in a.text.lower(), (question, a.text)


@pytest.mark.parametrize("question,yes", [
    ("does the mounting of the thermostat on ek2 use a riveting tool", False),
    ("does the lid hinge attachment of ek2 need a riveting tool", True),
    ("do any products use a leak tester", True),
    ("is p3000 the base part of step 1 of km4", True),
    ("is the rotor the base part in op 20 of km4", False),
])
def test_yes_no_new_forms(plant, question, yes):
    a = plant.ask(question)
    assert a.answerable, (question, a.text)
    assert a.text.lower().startswith("yes" if yes else "no"), (question, a.text)


@pytest.mark.parametrize("question", [
    "what parts go into the test",  # no product, and "test" is a step of both
    "which step uses p3007",  # two products use p3007
    "which tools does the kettle body need",  # a part of the kettle, not the kettle
    "what is the rated power of the mixer km4",
    "who supplies the shell screws of km4",
    "what is step 9 of ek2",
    "what parts does the painting of km4 need",  # no such step: not every part of km4
    "which tools are needed for welding on ek2",
    "why is the rotor inserted before the gear train on km4",
    "does km4 have times",  # about the document, not a feature of a step
    "what step is the last one that uses a general tool on km4",
    "how many steps take more than 30 s on km4",
    "what comes two steps after op 10 on km4",
    "what is different between km4 and ek2",
])
def test_new_forms_refused(plant, question):
    a = plant.ask(question)
    assert not a.answerable, (question, a.text)
    assert not re.search(r"\bp\d{4}\b", a.text), (question, a.text)
