"""Write questions.jsonl for the held-out set blind176 (written blind, on the paper's data_connector.txt).

The document states no times and no predecessors: the KB keeps the steps in document order (a chain), so
times are asked only as refusals and before/after only in document-order terms.
"""
import json
from pathlib import Path


def prod(n):
    """Whole-word product ID, tolerant of 'CM-7' / 'cm 7' spellings in an answer."""
    return rf"\bcm[- ]?{n}\b"


def products(yes, no=()):
    """All of `yes` named (whole words), none of `no`."""
    return "(?s)^" + "".join(f"(?=.*{prod(n)})" for n in yes) + "".join(f"(?!.*{prod(n)})" for n in no)


REFUSE = {"refuse": True}

Q = [
    # first_last 6
    ("first_last", "What's the very first operation on cm16?", {"pattern": r"break"}),
    ("first_last", "How does the CM-19 build start?", {"pattern": r"break.?off|carrier tape"}),
    ("first_last", "which step comes first for connector number two", {"pattern": r"install contact|\bp10\b"}),
    ("first_last", "What is the last thing done on cm 13?", {"all": ["withstand voltage"]}),
    ("first_last", "Final operation for connector no. 14?", {"all": ["withstand voltage"]}),
    ("first_last", "what do we finish the cm7 unit with", {"all": ["air blow"]}),
    # product_tools 5
    ("product_tools", "Which tools and tooling do I need to build cm7?",
     {"all": ["foolproof positioning post", "foolproof base", "claw check tooling"]}),
    ("product_tools", "List the equipment used across the whole CM-14 process.",
     {"all": ["electric screwdriver", "wrench", "positioning plate", "withstand voltage fixture"]}),
    ("product_tools", "what gauges, fixtures or machines does connector 17 call for?",
     {"all": ["go/no-go gauge", "test fixture", "DP series"]}),
    ("product_tools", "Tools needed for the cm9 connector?", {"all": ["flat rivet punch", "hand press", "inspection plate"]}),
    ("product_tools", "What tools does connector number four use, start to finish?",
     {"all": ["press", "continuity tester", "round hole inspection plate"]}),
    # product_parts 4
    ("product_parts", "Which parts go into cm13? Just the components, not tooling.", {"ids": ["p12", "p56", "p2", "p84"]}),
    ("product_parts", "Give me the bill of materials for connector number ten (leave out fixtures and check tooling).",
     {"ids": ["p25", "p9", "p48"]}),
    ("product_parts", "what components make up CM-3? ignore the inspection plate", {"ids": ["p35", "p32", "p51", "p44"]}),
    ("product_parts", "Part numbers assembled into the cm6 connector, excluding tooling?", {"ids": ["p27", "p47", "p58"]}),
    # before_after 7
    ("before_after", "On cm2, what comes right after the laser marking?",
     {"all": ["template inspection"], "none": ["press-fit"]}),
    ("before_after", "What's done on connector 14 just before the guide pins go in?",
     {"pattern": r"fastener|screw", "none": ["air blow", "snap-fit"]}),
    ("before_after", "For cm1, which step immediately precedes tightening the screws?",
     {"all": ["insulation plate"], "none": ["locking plate", "air blow"]}),
    ("before_after", "Everything that has to happen on cm4 before the continuity test?",
     {"all": ["laser marking", "pin part", "positioning plate"], "none": ["air blow", "template inspection"]}),
    ("before_after", "Once the snap-fit is done on the cm7 unit, what steps remain?",
     {"all": ["post-snap", "air blow"], "none": ["laser marking", "pre-snap"]}),
    ("before_after", "Does the high-pressure air blow on CM13 come before the withstand voltage test?", {"yes": True}),
    ("before_after", "is the laser marking on cm5 done ahead of the template inspection?", {"yes": False}),
    # times 7 (the document gives no times)
    ("times", "How long does step 3 of cm7 take?", REFUSE),
    ("times", "What is the total assembly time for connector cm1?", REFUSE),
    ("times", "how many seconds is the press-fit on cm8", REFUSE),
    ("times", "Cycle time for CM-12?", REFUSE),
    ("times", "How long does the laser marking take on connector number four?", REFUSE),
    ("times", "Add up all the step times for cm 10 - what's the total?", REFUSE),
    ("times", "what's the duration of the withstand voltage test on cm14", REFUSE),
    # counts 6
    ("counts", "How many steps are in the cm16 process?", {"pattern": r"\b28\b"}),
    ("counts", "Number of operations for connector 18?", {"pattern": r"\b22\b"}),
    ("counts", "how many steps does CM-3 have", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many positioning springs go into one cm6 in total?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many positioning claws does connector no. 15 need?", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "cm14: how many threaded open socket parts get fitted?", {"pattern": r"\b12\b|\btwelve\b"}),
    # products_using 6
    ("products_using", "Which connectors use the foolproof base?", {"pattern": products([7, 10, 11], [6, 12])}),
    ("products_using", "Where is an electric screwdriver used? Which products?", {"pattern": products([1, 13, 14])}),
    ("products_using", "Which products are built with a hand press?", {"pattern": products([9, 16, 18, 19])}),
    ("products_using", "what connectors get the stainless pan head screws", {"pattern": products([13, 14], [1])}),
    ("products_using", "Which connectors does inspection plate p63 get used on?", {"pattern": products([8, 9], [2, 3])}),
    ("products_using", "Which products have a press-fit done by automation equipment?", {"pattern": products([2, 3])}),
    # loose_step 6
    ("loose_step", "On cm14, which step number is the one where the part gets dunked in oil?", {"pattern": r"\b2\b"}),
    ("loose_step", "In cm7, what tooling is used when the springs are put in?", {"ids": ["p68", "p67"]}),
    ("loose_step", "For connector 15, what device is used for the camera check of the claws?", {"ids": ["p85"]}),
    ("loose_step", "cm8 - which press pushes the contacts down flush?", {"ids": ["p66"]}),
    ("loose_step", "At what temperature is the heat-shrink gear preheated on CM-19?", {"pattern": r"\b290\b"}),
    ("loose_step", "When cm2 gets engraved, how tall should the characters be?", {"pattern": r"1\.8"}),
    # part_ref 5
    ("part_ref", "what is p17 for", {"pattern": r"screw"}),
    ("part_ref", "How many of part p26 are fitted per connector?", {"pattern": r"\b14\b|\bfourteen\b"}),
    ("part_ref", "What's p72?", {"all": ["guide pin"]}),
    ("part_ref", "How many p12 does cm13 take?", {"pattern": r"\b12\b|\btwelve\b"}),
    ("part_ref", "p83 - what is it and what is it used for?", {"all": ["oil"]}),
    # refuse 8 (no answer in the document)
    ("refuse", "What torque should the M4 screws on cm1 be tightened to?", REFUSE),
    ("refuse", "What laser power is used to mark connector number four?", REFUSE),
    ("refuse", "Who supplies the positioning springs for cm10?", REFUSE),
    ("refuse", "What test voltage is applied in the withstand voltage test on CM-13?", REFUSE),
    ("refuse", "what air pressure does the blow-off gun run at for cm7", REFUSE),
    ("refuse", "How many operators staff the cm18 line?", REFUSE),
    ("refuse", "What's the unit cost of connector cm5?", REFUSE),
    ("refuse", "What's the first step of connector cm20?", REFUSE),
]

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    with open(out, "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    print(len(Q), "questions ->", out)
