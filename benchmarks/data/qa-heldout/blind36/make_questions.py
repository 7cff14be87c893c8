"""Write questions.jsonl of the blind36 held-out set (run from anywhere).

Expectations follow the committed documents in docs/ as `kb show` prints them: times in seconds,
counts as tolerant patterns, part lists as exact `ids`, before/after with `none` for the steps that
must not be named. Scoring rules: HELDOUT_RULES in assemplanner/bench/qa.py.
"""
from __future__ import annotations

import json
from pathlib import Path

OUT = Path(__file__).resolve().parent / "questions.jsonl"


def secs(n: int) -> dict:
    return {"pattern": rf"\b{n}\s*(s\b|sec|seconds)"}


def count(n: int, words: str) -> dict:
    return {"pattern": rf"\b{n}\b.*({words})"}


RCA7_TOOLS = ["soft-jaw vise", "seal installation cone", "rod guide sleeve", "torque wrench", "pin punch",
              "fill and bleed rig", "actuator test stand"]
GLT3_TOOLS = ["latch assembly nest", "pin press", "spring hook", "circlip pliers", "electric screwdriver",
              "latch test gauge"]
TBH5_TOOLS = ["head fixture", "arbor press", "torque wrench", "pin punch", "spring compressor", "grease gun",
              "tow bar load tester"]
CRU6_TOOLS = ["roller frame jig", "arbor press", "circlip pliers", "open-end spanner", "ratchet wrench"]

Q = [
    # first_last
    ("first_last", "whats the very first thing done on an RCA7?", {"all": ["Mount cylinder tube"]}),
    ("first_last", "Last operation on the seat recline actuator before it leaves the bench?", {"all": ["Stroke test"]}),
    ("first_last", "galley latch - which step do they start with", {"all": ["Place latch housing"]}),
    ("first_last", "How does the GLT3 routing finish up, what's the final step?", {"all": ["Function check"]}),
    ("first_last", "opening op for the tow bar head?", {"all": ["Clamp head casting"]}),
    ("first_last", "what do we close out TBH5 with", {"all": ["Load test"]}),
    ("first_last", "Cargo roller unit: what is step one?", {"all": ["Set roller frame"]}),
    # product_tools
    ("product_tools", "Which tools do I need on the station to build the RCA7?", {"all": RCA7_TOOLS}),
    ("product_tools", "tooling list for the galley latch pls", {"all": GLT3_TOOLS}),
    ("product_tools", "What equipment is used across the whole tow bar head routing?", {"all": TBH5_TOOLS}),
    ("product_tools", "tools for cru6?", {"all": CRU6_TOOLS}),
    ("product_tools", "On the galley latch, what do they use to get the torsion spring on?", {"all": ["spring hook"]}),
    ("product_tools", "tow bar head op 90 - which tool?", {"all": ["grease gun"]}),
    # product_parts
    ("product_parts", "List all the part numbers in the GLT3.",
     {"ids": ["p4421", "p4422", "p4408", "p4423", "p4424", "p4425", "p4426", "p4427", "p4428", "p4429"]}),
    ("product_parts", "what components go into a cargo roller unit",
     {"ids": ["p4461", "p4462", "p4463", "p4464", "p4465", "p4454", "p4466", "p4467", "p4468"]}),
    ("product_parts", "Parts consumed at op 60 on the tow bar head?", {"ids": ["p4448", "p4449", "p4450"]}),
    ("product_parts", "bill of materials for the recline actuater, part numbers only",
     {"ids": ["p4401", "p4402", "p4403", "p4404", "p4405", "p4406", "p4407", "p4408", "p4409", "p4410", "p4411"]}),
    ("product_parts", "which parts get fitted in step 2 of CRU6?", {"ids": ["p4462", "p4463"]}),
    # before_after
    ("before_after", "What comes directly after op 40 on the RCA7?",
     {"all": ["Fit release lever"], "none": ["Close end cap", "Fill and bleed", "Stroke test"]}),
    ("before_after", "RCA7: which steps feed directly into closing the end cap?",
     {"all": ["Insert piston rod", "Fit release lever"], "none": ["Fill and bleed", "Fit rod end", "Stroke test"]}),
    ("before_after", "on the tow bar head, everything that has to be complete before the shear pins go in, all the way back",
     {"all": ["Clamp head casting", "Press swivel bushings", "Install swivel yoke", "Fit towing jaws",
              "Install jaw springs", "Mount locking handle"],
      "none": ["Attach safety lanyard", "Grease pivots", "Load test"]}),
    ("before_after", "what does step 5 of the galley latch wait on directly",
     {"all": ["Fit torsion spring", "Mount turn knob"], "none": ["Fit cover plate", "Function check"]}),
    ("before_after", "After the turn knob is mounted on the GLT3, what's the next step?",
     {"all": ["Attach cam"], "none": ["Fit cover plate", "Function check"]}),
    ("before_after", "TBH5 - once op 40 is done, which ops are downstream of it, directly or later?",
     {"all": ["Install jaw springs", "Mount locking handle", "Insert shear pins", "Attach safety lanyard",
              "Grease pivots", "Load test"],
      "none": ["Clamp head casting", "Press swivel bushings", "Install swivel yoke"]}),
    ("before_after", "cru6, what comes immediately before step 4",
     {"all": ["Insert axle"], "none": ["Press bearings", "Set roller frame"]}),
    ("before_after", "On the tow bar head does op 20 have to be finished before op 70 can start?", {"yes": True}),
    ("before_after", "Is Fill and bleed a prerequisite for fitting the rod end on the RCA7?", {"yes": False}),
    # times
    ("times", "how long is op 60 on the recline actuator", secs(90)),
    ("times", "Time allowed for the fill and bleed on RCA7?", secs(120)),
    ("times", "RCA7 total assembly time", secs(500)),
    ("times", "GLT3 step 6, how long does it take?", secs(40)),
    ("times", "how many seconds for the function check on the galley latch", secs(45)),
    ("times", "What's the total time for the galley latch, all steps added up?", secs(210)),
    ("times", "tow bar head: duration of the load test?", secs(180)),
    ("times", "std time for TBH5 op 30", secs(120)),
    ("times", "Whole tow bar head - total work content?", secs(780)),
    # counts
    ("counts", "How many steps are in the RCA7 routing?", count(9, "steps|operations|ops")),
    ("counts", "number of distinct part numbers on the galley latch", count(10, "parts|part numbers|components|items")),
    ("counts", "how many different tools does the GLT3 need", count(6, "tools|tooling|equipment")),
    ("counts", "How many ops does the tow bar head have?", count(10, "steps|operations|ops")),
    ("counts", "cargo roller unit, how many different part numbers?", count(9, "parts|part numbers|components|items")),
    ("counts", "count of tools used on the seat recline actuator", count(7, "tools|tooling|equipment")),
    ("counts", "qty of socket head cap screws that go on the RCA7?", {"pattern": r"\b(4|four)\b"}),
    # products_using
    ("products_using", "Which products use the torque wrench?", {"all": ["RCA7", "TBH5"], "none": ["GLT3", "CRU6"]}),
    ("products_using", "where is the pin punch needed, which products", {"all": ["RCA7", "TBH5"], "none": ["GLT3", "CRU6"]}),
    ("products_using", "who uses circlip pliers?", {"all": ["GLT3", "CRU6"], "none": ["RCA7", "TBH5"]}),
    ("products_using", "Which of our products need the arbor press?", {"all": ["TBH5", "CRU6"], "none": ["RCA7", "GLT3"]}),
    ("products_using", "what products is p4408 fitted in", {"all": ["RCA7", "GLT3"], "none": ["TBH5", "CRU6"]}),
    ("products_using", "p4454 - which assemblies take it?", {"all": ["TBH5", "CRU6"], "none": ["RCA7", "GLT3"]}),
    ("products_using", "which products are built with an electric screwdriver",
     {"all": ["GLT3"], "none": ["RCA7", "TBH5", "CRU6"]}),
    ("products_using", "Which products have lock nuts going into them?", {"all": ["TBH5", "CRU6"], "none": ["RCA7", "GLT3"]}),
    # loose_step
    ("loose_step", "which step on the RCA7 takes care of getting the air out", {"all": ["Fill and bleed"]}),
    ("loose_step", "At what point do the seals go onto the piston on the recline actuator?", {"all": ["Fit piston seals"]}),
    ("loose_step", "galley latch: where does the spring get hooked on", {"all": ["Fit torsion spring"]}),
    ("loose_step", "TBH5, where do the towing jaws go in?", {"all": ["Fit towing jaws"]}),
    ("loose_step", "When does the greasing happen on the tow bar head?", {"all": ["Grease pivots"]}),
    ("loose_step", "cru6 which step is the bearing pressing", {"all": ["Press bearings"]}),
    ("loose_step", "On the cargo roller unit, where do the brackets get bolted on?", {"all": ["Attach mounting brackets"]}),
    # part_ref
    ("part_ref", "what is p4406 and which product is it on?", {"all": ["lock valve cartridge", "RCA7"]}),
    ("part_ref", "p4427 - what part is that and at which step does it go in?", {"all": ["retaining ring", "Attach cam"]}),
    ("part_ref", "How many p4451 go into one tow bar head?", {"all": ["shear pin"], "pattern": r"\b(2|two)\b"}),
    ("part_ref", "Where is p4464 used?", {"all": ["CRU6", "Insert axle"]}),
    ("part_ref", "in which operation is p4409 installed", {"all": ["Close end cap"]}),
    ("part_ref", "which cru6 step takes p4454?", {"all": ["Fit grease nipple"], "none": ["Grease pivots"]}),
    # refuse
    ("refuse", "What torque is the jam nut on the RCA7 tightened to?", {"refuse": True}),
    ("refuse", "what colour is the turn knob on the galley latch", {"refuse": True}),
    ("refuse", "Who supplies the head casting for the tow bar head?", {"refuse": True}),
    ("refuse", "how much does a cargo roller unit cost to build", {"refuse": True}),
    ("refuse", "Which grade of hydraulic fluid goes into the recline actuator?", {"refuse": True}),
    ("refuse", "first step on the GOH4 oven door hinge?", {"refuse": True}),
    ("refuse", "what happens in step 12 of the galley latch", {"refuse": True}),
    ("refuse", "rated towing load for the TBH5 in kN?", {"refuse": True}),
    ("refuse", "How many operators staff the CRU6 station?", {"refuse": True}),
    ("refuse", "what is op 110 on the tow bar head", {"refuse": True}),
]


if __name__ == "__main__":
    with OUT.open("w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q), "questions written to", OUT)
