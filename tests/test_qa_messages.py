"""Questions in the words of e-mails, phone notes and tickets, on documents the test writes: the question inside
a message (greeting, reported ask, "that step"), the whole product's tools or parts, parts without tooling,
quantities, spoken fillers, a step whose time is asked as a cycle time, a product found from its step's words,
and the refusals that must stay refusals (qa/focus.py, engine.py, parts.py, grammar.json)."""

from __future__ import annotations

import re

import pytest

from assemplanner.knowledge.ingest import ingest_paths
from assemplanner.knowledge.qa import QAEngine
from assemplanner.knowledge.store import LocalKnowledgeBase

_HUMIDISTAT = """# Duct humidistat HS4

| Op | Operation | Description | Tool | Parts | Time | After |
|----|-----------|-------------|------|-------|------|-------|
| 10 | Load housing base | Place the housing base in the nest. | housing nest | 1 housing base p9201 (base) | 15 | |
| 20 | Insert sensing element | Fit the humidity element into the probe tube. | element gripper | 1 humidity element p9202 | 50 | 10 |
| 30 | Seal probe tube | Press the O-ring seal onto the probe tube. | seal press | 1 O-ring seal p9203 | 25 | 20 |
| 40 | Mount setpoint dial | Push the setpoint dial onto its shaft. | dial press | 1 setpoint dial p9204 | 30 | 10 |
| 50 | Solder element leads | Solder the element leads to the circuit board. | soldering iron | 1 circuit board p9205 | 70 | 30, 40 |
| 60 | Bolt cylinder cover | Put the cylinder cover on and tighten the four bolts crosswise. | torque wrench | 1 cylinder cover p9206; 4 M6 bolts p9207 | 40 | 50 |
| 70 | Check claws | Check the claws with the claw check tooling p9208. | | 1 claw check tooling p9208 (tooling) | 20 | 60 |
| 80 | Flash firmware | Load the firmware through the test port. | programming station | | 60 | 70 |
"""

_PUMP = """Assembly process for condensate pump cp9

1. Clamp pump body: clamp the pump body p9301 in the holding fixture. Tool: holding fixture. Time: 20 s.
2. Press check valve: press the check valve p9302 into the outlet port. Tool: valve press. Time: 40 s.
3. Fit float switch: clip the float switch p9303 into the reservoir. Tool: general tool. Time: 30 s.
4. Leak test: pressurise the pump at 2 bar and watch the gauge. Tool: leak tester. Time: 45 s.
"""


@pytest.fixture(scope="module")
def engine(tmp_path_factory):
    folder = tmp_path_factory.mktemp("messages")
    (folder / "docs").mkdir()
    (folder / "docs" / "hs4.md").write_text(_HUMIDISTAT, encoding="utf-8")
    (folder / "docs" / "cp9.txt").write_text(_PUMP, encoding="utf-8")
    with LocalKnowledgeBase(folder / "kb", write=True) as kb:
        results = ingest_paths(kb, [folder / "docs"])
    assert all(r.status == "added" for r in results), [r.error for r in results]
    kb = LocalKnowledgeBase(folder / "kb")
    yield QAEngine(kb)
    kb.close()


@pytest.mark.parametrize("question,must,must_not", [
    # the question inside a message
    ("Dear colleague, the incoming inspection asks what part p9205 actually is. Could you tell me?", ["circuit board"], []),
    ("Hi, there is an open requisition for p9204 and I don't recognise the number. What is that part?", ["setpoint dial"], []),
    ("Hi, I need to estimate how many units one operator can do per shift. What is the total time for HS4?", ["310 s"], []),
    ("Hello, the station where the O-ring goes onto the probe is being re-equipped. Which tool is used for that step on HS4?",
     ["seal press"], ["torque wrench"]),
    ("HS4: the bit where the element leads get soldered - which parts are used?", ["p9205"], ["p9201", "p9207"]),
    # the whole product, whatever other words the question holds
    ("What tools does the HS4 instruction need, from the first step to the last?", ["housing nest", "programming station"], []),
    ("list every tool the operators will handle on HS4", ["housing nest", "torque wrench", "programming station"], []),
    # parts without tooling, quantities
    ("HS4 part numbers? just the parts, not the check tooling", ["p9201", "p9207"], ["p9208"]),
    ("how many of the M6 bolts go into one HS4", ["4"], []),
    ("p9207 how many of those do we need for one", ["4"], []),
    # spoken fillers
    ("um is there like a seal press used anywhere on the HS4 or not", ["yes"], []),
    ("um can you give me like every tool they need for the HS4 the whole list of them", ["seal press", "soldering iron"], []),
    # a step's time asked as a cycle time; a step named by a synonym alone or by the object of a closing verb
    ("cycle time for bolting the cyl cover on HS4", ["40 s"], ["310"]),
    ("on HS4 which step is where the software goes on", ["Flash firmware"], []),
    # order: the words of the step's own name are no order words ("block"), "prerequisite", "wait until"
    ("what's the prerequisite for sealing the probe tube on HS4", ["Insert sensing element"], ["Load housing base"]),
    ("Which steps of HS4 need to wait until the setpoint dial is mounted?", ["Solder element leads", "Flash firmware"], ["Seal probe tube"]),
    ("Everything that has to be finished before the element leads are soldered on HS4 - what is it, including the indirect steps?",
     ["Load housing base", "Insert sensing element", "Seal probe tube", "Mount setpoint dial"], ["Bolt cylinder cover"]),
    # no product named: the one product with a step all the words fit
    ("time for pressing the check valve into the outlet port?", ["40 s"], []),
    # what is needed on the bench: tools and parts
    ("what do I need on the bench to put together a cp9", ["holding fixture", "valve press", "p9301", "p9303"], []),
    # 2026-12-23: a format request is no reach; the end of the process in other words; a request reported of others
    ("For HS4, which step is the one where the dial gets pushed onto its shaft? Just the step name please.", ["Mount setpoint dial"], []),
    ("Quick one about HS4: what is the very last thing done before it leaves the station?", ["Flash firmware"], ["Check claws"]),
    ("Purchasing wants the complete parts list for HS4, with part numbers please.", ["p9201", "p9207"], []),
    ("hs4 m6 bolts qty", ["4"], []),
    ("seal probe tube time on hs4", ["25 s"], ["310"]),
    # "pressurised" is no "press" (Press check valve): the leak test pressurises the pump
    ("cp9 when the pump gets pressurised what do we use", ["leak tester"], ["valve press"]),
    # blind87-92: "station" for a step when it is asked like one; the operator as the one doing the work
    ("What's the very first station on HS4?", ["Load housing base"], []),
    ("How many stations does the HS4 routing have?", ["8 steps"], []),
    ("What does the operator finish HS4 with?", ["Flash firmware"], []),
    ("Found a bag of p9204 on the floor, what are they?", ["setpoint dial"], []),
    ("what does HS4 take start to finish if you add every step together?", ["310 s"], []),
    ("The customer wants to confirm: on HS4, is the dial mounted before the leads are soldered?", ["yes"], []),
    ("If op 20 on HS4 slips, which later operations are held up, directly or down the line?",
     ["Seal probe tube", "Solder element leads", "Flash firmware"], ["Mount setpoint dial"]),
    # blind99-104: an addition is no SPARQL update; piece counts; the kind's last word beside the ID; "that one"
    ("Hello, what is the total assembly time of one HS4 if you add all its steps up?", ["310 s"], []),
    ("Counting every piece, how many parts go into one HS4?", ["11 pieces"], []),
    ("does the HS4 humidistat use a torque wrench anywhere?", ["yes"], []),
    ("Hi, on HS4 the dial gets pushed onto its shaft in step 4. Which steps feed directly into that one?", ["Load housing base"], ["Seal probe tube"]),
    ("Count the M6 bolts on HS4 for me.", ["4"], []),
    ("what parts is cp9 made of", ["p9301", "p9302", "p9303"], []),
    ("They're asking whether the dial on HS4 is mounted ahead of the element leads being soldered.", ["yes"], []),
    ("In HS4 there is a step in which the dial is pushed onto its shaft; which part number is used there?", ["p9204"], ["p9201"]),
    ("HS4: when the O-ring goes onto the probe tube, what tool is that and how long does it take?", ["seal press", "25 s"], []),
    # blind105-110: relayed questions, German-English "working step", "describe part", an inspected-with product list
    ("Customer asks: 'we are quoting the HS4, can you send every tool in its routing?'", ["housing nest", "programming station"], []),
    ("Question from the dealer - what is p9206 for?", ["cylinder cover"], []),
    ("Which working step follows directly on the dial mounting at HS4?", ["Solder element leads"], ["Flash firmware"]),
    ("Please describe part p9203 and say how many of them are fitted.", ["O-ring seal"], []),
    ("What follows straight after the dial is pushed on at HS4?", ["Solder element leads"], ["Seal probe tube"]),
    # blind111-116: a claim in the context confirmed; singular and plural names alike; a base-parts clause in a parts list
    ("Hi, the line lead says the dial on HS4 has to be mounted before the leads are soldered. Is that right?", ["yes"], []),
    ("list every product that gets an M6 bolt", ["HS4"], []),
    ("Hello, I need every part number in the HS4 process, base parts and the check tooling included.", ["p9201", "p9207", "p9208"], []),
    ("Please confirm the quantity of p9207 per HS4.", ["4"], []),
    ("Which operation closes the HS4 process?", ["Flash firmware"], []),
    # blind117-122: a ticket subject; a product code as topic before a yes/no; "that O-ring" of the context's part number
    ("Re: HS4 tooling - does any step of the humidistat use the torque wrench?", ["yes"], []),
    ("HS4: is the seal press needed anywhere on the humidistat?", ["yes"], []),
    ("Supplier change on O-ring seal p9203 - where is that O-ring seal used?", ["HS4"], []),
    # blind123-128: "as soon as" is directly; "what is it and which ..." of a part; two asks of a part's step
    ("On HS4, which steps can start as soon as the housing base is loaded?", ["Insert sensing element", "Mount setpoint dial"],
     ["Seal probe tube"]),
    ("p9204 - what is it and which products is it on?", ["setpoint dial"], []),
    ("p9206 - what op is it fitted in and with what tool", ["Bolt cylinder cover", "torque wrench"], []),
    # blind129-134: "the <kind> job" is the product; "once" after "directly"; another step's object is no match for this one
    ("how many distinct tools on the humidistat job?", ["7 different tools"], []),
    ("Which operations can start directly once the housing base (op 10) is in on HS4?", ["Insert sensing element", "Mount setpoint dial"],
     ["Seal probe tube"]),
    # blind147-152: numbers said in words; "X, then what"; "what does the whole P add up to, time-wise"
    ("how long does op fifty take on the humidistat", ["70 s"], []),
    ("uh which operation does the hs four routing open with", ["Load housing base"], []),
    ("what does the whole HS4 add up to, time-wise?", ["310 s"], []),
])
def test_message_forms(engine, question, must, must_not):
    a = engine.ask(question)
    assert a.answerable, (question, a.text)
    for s in must:
        assert s.lower() in a.text.lower(), (question, s, a.text)
    for s in must_not:
        assert s.lower() not in a.text.lower(), (question, s, a.text)


@pytest.mark.parametrize("question", [
    "whats the material of the cylinder cover on HS4",  # no document states a material
    "brake block material for HS4?",
    "what is the torque for the M6 bolts on HS4",
    "which tools does the pump body need",  # a part, not a product or a step
    "Which station does step 2 of HS4 run on?",  # a station of a line: no document assigns one
    "what is the leak test reject limit on cp9",  # a value of the step, not the step
    "which tool is used to laser-mark the serial number on the HS4 housing?",  # no step marks: not "Load housing base"
    "How long does the leak test on HS4 take?",  # no leak test on HS4: not its total time
    "What torque setting is specified for the torque wrench when the cover is bolted on HS4?",  # a value, not the step
    "What is the maximum permissible leak rate for cp9?",
    "HS4 - which tool is used when the dial is pushed onto the sensing element tube?",  # not "Insert sensing element"
])
def test_still_refused(engine, question):
    a = engine.ask(question)
    assert not a.answerable, (question, a.text)
    assert not re.search(r"\bp\d{4}\b", a.text), (question, a.text)


def test_a_range_of_steps_is_answered_step_by_step(engine):
    # a range of steps: those steps' tools, not the whole product's (this had been refused before 2026-12-24)
    a = engine.ask("Which tools are needed across ops 20 to 40 on HS4?")
    assert a.answerable and all(t in a.text for t in ("element gripper", "seal press", "dial press")), a.text
    assert "housing nest" not in a.text and "soldering iron" not in a.text, a.text


def test_a_stated_value_is_quoted_not_guessed(engine):
    a = engine.ask("what is the test pressure for cp9")
    assert a.answerable and "2 bar" in a.text and "Leak test" in a.text, a.text
    a = engine.ask("what temperature is the float switch fitted at on cp9")  # no step states a temperature
    assert not a.answerable, a.text


def test_bill_of_materials_is_a_parts_list(engine):
    a = engine.ask("bill of materials for HS4")
    assert a.answerable and "p9201" in a.text, a.text
