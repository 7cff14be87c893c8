"""Write questions.jsonl of the blind647 held-out set (run from this folder).

    python make_questions.py

Document: docs/data_connector.txt (the paper's connector processes cm1-cm19, copied unchanged). The document
states no times and no predecessors: the readers store document order as a chain, so before/after questions are
asked in document-order terms and every time question is a refusal. Expectations follow `kb show cmN --json`.
"""

import json
import re
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(want, unwanted=()):
    """A pattern: every product in want named as a whole word, none of unwanted (so cm1 does not match cm13)."""
    pos = "".join(rf"(?=.*\b{p}\b)" for p in want)
    neg = "".join(rf"(?!.*\b{p}\b)" for p in unwanted)
    return r"(?s)^" + pos + neg


def number(n, word=None):
    return rf"\b{n}\b" if word is None else rf"\b({n}|{word})\b"


Q = [
    # first_last
    ("first_last", "Which operation opens the assembly process for connector cm16?", {"all": ["Break off"]}),
    ("first_last", "On cm13, what is the final step of the routing?", {"all": ["Withstand voltage test"]}),
    ("first_last", "What is done first when building cm19?", {"all": ["carrier tape"]}),
    ("first_last", "Name the last operation listed for cm14.", {"all": ["Withstand voltage test"]}),
    ("first_last", "Is laser marking the first step on cm2?", {"yes": False}),
    ("first_last", "Where does the cm1 process begin?", {"all": ["socket part"]}),
    # product_tools
    ("product_tools", "List every tool the cm17 process calls for.",
     {"all": ["gauge", "test fixture", "DP series"]}),
    ("product_tools", "What equipment and hand tools are needed to build cm16, start to finish?",
     {"all": ["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"]}),
    ("product_tools", "Which tools appear in the cm13 work sequence?",
     {"all": ["electric screwdriver", "withstand voltage fixture"]}),
    ("product_tools", "Give me the complete tool list for cm18.",
     {"all": ["feeler gauge", "pneumatic press", "hand press", "assembly tooling", "continuity tester"]}),
    ("product_tools", "For cm14, what tools does the operator need?",
     {"all": ["electric screwdriver", "wrench", "withstand voltage fixture"]}),
    # product_parts
    ("product_parts", "Which part numbers make up connector cm13?", {"ids": ["p12", "p56", "p2", "p84"]}),
    ("product_parts", "Please give the full list of part numbers referenced in the cm4 process.",
     {"ids": ["p37", "p34", "p16", "p4", "p45"]}),
    ("product_parts", "Leaving out the claw check tooling, which numbered components are assembled in cm6?",
     {"ids": ["p27", "p47", "p58"]}),
    ("product_parts", "What part numbers does the cm3 process use, the inspection plate included?",
     {"ids": ["p35", "p32", "p44", "p51", "p60"]}),
    # before_after (document order: the readers store each product as a chain)
    ("before_after", "In cm2, which step follows straight after the press-fit?",
     {"all": ["Laser marking"], "none": ["Install contact"]}),
    ("before_after", "What comes immediately before the laser marking on cm5?",
     {"all": ["Template inspection"], "none": ["air blow"]}),
    ("before_after", "What is the step right before the CCD inspection on cm15?",
     {"all": ["positioning claw"], "none": ["TPA"]}),
    ("before_after", "List all operations that precede the snap-fit on cm6.",
     {"all": ["Laser marking", "positioning spring", "Check"], "none": ["air blow"]}),
    ("before_after", "Once the insulator has been snapped onto the plate in cm13, what steps remain?",
     {"all": ["fastener", "air blow", "Withstand voltage"], "none": ["Laser marking", "positioning spring"]}),
    ("before_after", "Does the insulation plate go on before the screws are tightened in cm1?", {"yes": True}),
    ("before_after", "Which steps come ahead of the CCD inspection for cm17?",
     {"all": ["Laser marking", "Thread inspection", "Terminal inspection", "Continuity withstand voltage test"],
      "none": ["air blow"]}),
    # times: the document states none, so every one is a refusal
    ("times", "How long does the laser marking take on cm4?", {"refuse": True}),
    ("times", "What's the total assembly time for connector cm1?", {"refuse": True}),
    ("times", "Cycle time for step 5 of cm13, in seconds?", {"refuse": True}),
    ("times", "How many seconds are allotted to snapping the insulator onto the plate in cm12?", {"refuse": True}),
    ("times", "What duration is given for the withstand voltage test in cm14?", {"refuse": True}),
    ("times", "Add up the step times for cm16 - what is the total in minutes?", {"refuse": True}),
    ("times", "How long should pressing the contacts and positioning plate into the insulator take on cm3?",
     {"refuse": True}),
    # counts
    ("counts", "How many steps does the cm16 routing have?", {"pattern": number(28)}),
    ("counts", "Number of operations in cm18?", {"pattern": number(22)}),
    ("counts", "How many positioning springs go into cm12?", {"pattern": number(14, "fourteen")}),
    ("counts", "What is the count of threaded pins installed on cm13?", {"pattern": number(12, "twelve")}),
    ("counts", "How many positioning claws does cm15 receive?", {"pattern": number(3, "three")}),
    ("counts", "Is it right that cm3 has five steps?", {"yes": True}),
    # products_using
    ("products_using", "Which connectors use an electric screwdriver?",
     {"pattern": products(["cm1", "cm13", "cm14"], ["cm18"])}),
    ("products_using", "On which products is the foolproof positioning post used?",
     {"pattern": products(["cm7", "cm10", "cm11"], ["cm12"])}),
    ("products_using", "Which connectors need claw check tooling?",
     {"pattern": products(["cm6", "cm7", "cm10", "cm11", "cm12"], ["cm15"])}),
    ("products_using", "Which products take part p84?", {"pattern": products(["cm13", "cm14"], ["cm1"])}),
    ("products_using", "Where is inspection plate p63 used?",
     {"pattern": products(["cm8", "cm9"], ["cm2", "cm3"])}),
    ("products_using", "Which of the connectors call for a hand press?",
     {"pattern": products(["cm9", "cm16", "cm18", "cm19"], ["cm8"])}),
    # loose_step
    ("loose_step", "In cm14, which step number is the dip in electronic oil?", {"pattern": number(2, "second")}),
    ("loose_step", "On cm16, what do they knock the insulation plate flush with?", {"all": ["rubber hammer"]}),
    ("loose_step", "How far is the pin barb turned on cm19 when the wire is twisted?", {"pattern": number(180)}),
    ("loose_step", "What temperature range is specified for tinning the stripped wires on cm16?",
     {"pattern": r"420\D{0,6}450"}),
    ("loose_step", "How high must the characters be in the cm2 marking?", {"pattern": r"\b1\.8\b"}),
    ("loose_step", "Describe how the final air blow is carried out on cm7.", {"pattern": r"(?s)^(?=.*down)(?=.*rotat)"}),
    # part_ref
    ("part_ref", "What is p17 and where is it used?", {"all": ["M4", "screw"], "pattern": r"\bcm1\b"}),
    ("part_ref", "How many of p84 go into cm14?", {"pattern": number(2, "two")}),
    ("part_ref", "What is p83 for?", {"all": ["electronic oil"]}),
    ("part_ref", "Is p72 the guide pin on cm14?", {"yes": True}),
    ("part_ref", "How many p29 springs are fitted to cm7?", {"pattern": number(6, "six")}),
    # refuse: the documents cannot answer these (no part ID in the question)
    ("refuse", "What torque are the screws on cm13 tightened to?", {"refuse": True}),
    ("refuse", "Which supplier provides the insulation plates for cm12?", {"refuse": True}),
    ("refuse", "What test voltage is applied in the withstand voltage test on cm4?", {"refuse": True}),
    ("refuse", "What air pressure is used for the high-pressure air blow on cm7?", {"refuse": True}),
    ("refuse", "What material is the rectangular insulator of cm3 made from?", {"refuse": True}),
    ("refuse", "Who is the operator responsible for the press-fit on cm9?", {"refuse": True}),
    ("refuse", "Give me the assembly steps for connector cm20.", {"refuse": True}),
    ("refuse", "What is the unit cost of connector cm5?", {"refuse": True}),
]


def main() -> None:
    for cat, q, e in Q:
        if "pattern" in e:
            re.compile(e["pattern"])
        if cat == "refuse" or e.get("refuse"):
            assert not re.search(r"\bp\d+\b", q, re.I), q
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    print(len(Q), "questions")


if __name__ == "__main__":
    main()
