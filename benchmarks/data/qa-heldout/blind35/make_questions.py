"""Write questions.jsonl of the blind35 held-out set (run from this folder).

    ../../../../.venv/bin/python make_questions.py

Expectations follow the committed documents in docs/ (times in seconds as the knowledge base
stores them; counts as tolerant patterns; part lists as exact `ids`; before/after with `none`
for steps that must not be named).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def sec(n: int) -> dict:
    """A time in seconds: '90 s', '90 sec', '90 seconds'."""
    return {"pattern": rf"\b{n}\b\s*(s\b|sec|second)"}


def cnt(n: int, words: str) -> dict:
    """A count: 'n <word>' or '<word>: n', the words a regex alternation."""
    return {"pattern": rf"(\b{n}\b[^.\n]*\b({words}))|(\b({words})\w*\W+{n}\b)"}


RDM8_TOOLS = ["nest fixture", "snap-in press", "nut driver", "soldering iron", "electric screwdriver",
              "cover press", "dimmer test rig"]
SBA6_TOOLS = ["housing fixture", "clip pliers", "board gripper", "soldering iron", "ESD tweezers",
              "electric screwdriver", "label applicator", "actuator test bench"]
EMR2_TOOLS = ["assembly nest", "hand press", "ESD tweezers", "soldering iron", "torque screwdriver",
              "sealing pliers", "calibration bench"]
KWM3_TOOLS = ["workholder", "insertion tool", "electric screwdriver", "crimping pliers", "trimming screwdriver",
              "dark chamber tester"]

RDM8_PARTS = [f"p{n}" for n in range(4301, 4310)]
SBA6_PARTS = ["p4311", "p4319", "p4312", "p4313", "p4314", "p4307", "p4315", "p4316", "p4317", "p4318"]
EMR2_PARTS = [f"p{n}" for n in range(4321, 4329)]
KWM3_PARTS = [f"p{n}" for n in range(4341, 4349)]

Q = [
    # first_last (7)
    ("first_last", "What's the first operation on the rotary dimmer RDM8?", {"all": ["Load mounting frame"]}),
    ("first_last", "Which step closes out the SBA6 routing?", {"all": ["Run output test"]}),
    ("first_last", "How does the energy meter job start?", {"all": ["Place meter base"]}),
    ("first_last", "last step for KWM3", {"all": ["Light response test"]}),
    ("first_last", "What do we finish the dimmer with?", {"all": ["Function test"]}),
    ("first_last", "Could you tell me which operation comes first on the shutter actuator?",
     {"all": ["Place housing base"]}),
    ("first_last", "final operation on EMR2, please", {"all": ["Calibrate meter"]}),
    # product_tools (6)
    ("product_tools", "Which tools do I need to build RDM8?", {"all": RDM8_TOOLS}),
    ("product_tools", "What tooling is used on the twilight switch line?", {"all": KWM3_TOOLS}),
    ("product_tools", "list the tools for SBA6", {"all": SBA6_TOOLS}),
    ("product_tools", "I'm setting up a bench for the EMR2 energy meter. What tools and equipment will it need?",
     {"all": EMR2_TOOLS}),
    ("product_tools", "Tools required for the DIN rail energy meter?", {"all": EMR2_TOOLS}),
    ("product_tools", "Does KWM3 need anything special tool-wise? Give me the full list.", {"all": KWM3_TOOLS}),
    # product_parts (5)
    ("product_parts", "Which part numbers go into RDM8?", {"ids": RDM8_PARTS}),
    ("product_parts", "Give me the bill of parts for the shutter actuator SBA6.", {"ids": SBA6_PARTS}),
    ("product_parts", "what components does the EMR2 use", {"ids": EMR2_PARTS}),
    ("product_parts", "List every part number in the twilight switch.", {"ids": KWM3_PARTS}),
    ("product_parts", "Parts list for the dimmer, please.", {"ids": RDM8_PARTS}),
    # before_after (9)
    ("before_after", "What comes directly before step 4 on RDM8?",
     {"all": ["Fit power module", "Mount potentiometer"], "none": ["Load mounting frame"]}),
    ("before_after", "Which operations follow op 40 directly on SBA6?",
     {"all": ["Mount bus coupler", "Fit terminal screws"], "none": ["Insert light guide", "Close housing"]}),
    ("before_after", "Which operations feed directly into Close housing on the shutter actuator?",
     {"all": ["Fit DIN rail clip", "Fit terminal screws", "Insert light guide"],
      "none": ["Solder relays", "Mount bus coupler", "Insert relay board"]}),
    ("before_after", "Everything that has to be finished before the LCD display goes on the EMR2 - what is it?",
     {"all": ["Place meter base", "Fit current transformer", "Mount measuring board", "Solder CT leads"],
      "none": ["Close meter cover", "Seal cover", "Calibrate meter"]}),
    ("before_after", "On KWM3, what's the next step after Mount control board?",
     {"all": ["Connect photocell"], "none": ["Preset threshold", "Close lid", "Light response test"]}),
    ("before_after", "On the dimmer, list all the steps that come after the lead soldering.",
     {"all": ["Fit terminal block", "Attach cover plate", "Push on knob", "Function test"],
      "none": ["Load mounting frame", "Fit power module", "Mount potentiometer"]}),
    ("before_after", "Which step immediately precedes step 7 of EMR2?",
     {"all": ["Close meter cover"], "none": ["Fit LCD display", "Calibrate meter"]}),
    ("before_after", "What does op 10 lead to directly on SBA6?",
     {"all": ["Fit DIN rail clip", "Insert relay board"], "none": ["Solder relays", "Close housing"]}),
    ("before_after", "List all operations upstream of op 70 on the shutter actuator.",
     {"all": ["Mount bus coupler", "Solder relays", "Insert relay board", "Place housing base"],
      "none": ["Fit DIN rail clip", "Fit terminal screws", "Close housing"]}),
    # times (9)
    ("times", "How long does step 4 take on the dimmer?", sec(90)),
    ("times", "time for op 30 on SBA6?", sec(45)),
    ("times", "How long is the calibration on EMR2?", sec(180)),
    ("times", "What's the total assembly time for RDM8?", sec(405)),
    ("times", "Total work content of the shutter actuator SBA6, all operations added up?", sec(410)),
    ("times", "How much time does it take to build one EMR2 energy meter, summed over all steps?", sec(465)),
    ("times", "How long does Fit LCD display take on the energy meter?", sec(45)),
    ("times", "Standard time for Push on knob on the dimmer?", sec(15)),
    ("times", "How many seconds is Apply label on SBA6?", sec(10)),
    # counts (7)
    ("counts", "How many steps does the RDM8 have?", cnt(8, "step|operation")),
    ("counts", "Number of operations in the SBA6 routing?", cnt(10, "step|operation|op")),
    ("counts", "How many distinct part numbers are in the twilight switch?",
     cnt(8, "part|part number|component")),
    ("counts", "How many different tools are used on EMR2?", cnt(7, "tool")),
    ("counts", "How many different part numbers does the dimmer RDM8 use?", cnt(9, "part|part number|component")),
    ("counts", "KWM3 - how many tools in total?", cnt(6, "tool")),
    ("counts", "How many work steps does the energy meter EMR2 go through?", cnt(8, "step|operation")),
    # products_using (8)
    ("products_using", "Which products use the electric screwdriver?",
     {"all": ["RDM8", "SBA6", "KWM3"], "none": ["EMR2"]}),
    ("products_using", "Which products need the terminal screws p4307?",
     {"all": ["RDM8", "SBA6"], "none": ["EMR2", "KWM3"]}),
    ("products_using", "Who uses ESD tweezers?", {"all": ["SBA6", "EMR2"], "none": ["RDM8", "KWM3"]}),
    ("products_using", "Which of our products is the soldering iron needed for?",
     {"all": ["RDM8", "SBA6", "EMR2"], "none": ["KWM3"]}),
    ("products_using", "Which assemblies call for the calibration bench?",
     {"all": ["EMR2"], "none": ["RDM8", "SBA6", "KWM3"]}),
    ("products_using", "In which products do we fit p4319?", {"all": ["SBA6"], "none": ["RDM8", "EMR2", "KWM3"]}),
    ("products_using", "Which products are built with crimping pliers?",
     {"all": ["KWM3"], "none": ["RDM8", "SBA6", "EMR2"]}),
    ("products_using", "what products consume part p4322", {"all": ["EMR2"], "none": ["RDM8", "SBA6", "KWM3"]}),
    # loose_step (7)
    ("loose_step", "Where does the knob get fitted on RDM8?", {"all": ["Push on knob"]}),
    ("loose_step", "Which step handles the DIN rail clip on the shutter actuator?", {"all": ["Fit DIN rail clip"]}),
    ("loose_step", "At what point is the lead seal put on the energy meter?", {"all": ["Seal cover"]}),
    ("loose_step", "Which operation takes care of the gasket on KWM3?", {"all": ["Close lid"]}),
    ("loose_step", "When does the bus coupler go in on SBA6?", {"all": ["Mount bus coupler"]}),
    ("loose_step", "Where is the factory lux setting made on the twilight switch?", {"all": ["Preset threshold"]}),
    ("loose_step", "Which step puts the current transformer in on EMR2?", {"all": ["Fit current transformer"]}),
    # part_ref (6)
    ("part_ref", "What is p4303 and where is it used?", {"all": ["potentiometer", "RDM8"]}),
    ("part_ref", "How many of p4313 does one SBA6 need?", {"pattern": r"\b(2|two)\b"}),
    ("part_ref", "Which step uses p4346?", {"all": ["Connect photocell"]}),
    ("part_ref", "p4327 - what is it and which product is it for?", {"all": ["cover screw", "EMR2"]}),
    ("part_ref", "In which step of the dimmer is p4306 fitted?", {"all": ["Fit terminal block"]}),
    ("part_ref", "What's part p4316?", {"all": ["front cover", "SBA6"]}),
    # refuse (10)
    ("refuse", "What torque are the cover screws on the EMR2 tightened to?", {"refuse": True}),
    ("refuse", "What colour is the control knob on the rotary dimmer?", {"refuse": True}),
    ("refuse", "Who supplies the relay board for SBA6?", {"refuse": True}),
    ("refuse", "What does the photocell of the twilight switch cost?", {"refuse": True}),
    ("refuse", "What's the first step of the motion detector BWM4?", {"refuse": True}),
    ("refuse", "How long does step 12 of the shutter actuator take?", {"refuse": True}),
    ("refuse", "Which solder alloy is used on the dimmer leads?", {"refuse": True}),
    ("refuse", "How long does the Preset threshold step take on KWM3?", {"refuse": True}),
    ("refuse", "At what temperature should the soldering iron be set for EMR2?", {"refuse": True}),
    ("refuse", "What IP rating does the twilight switch enclosure reach?", {"refuse": True}),
]


if __name__ == "__main__":
    with (HERE / "questions.jsonl").open("w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    counts: dict[str, int] = {}
    for cat, _, _ in Q:
        counts[cat] = counts.get(cat, 0) + 1
    print(len(Q), counts)
