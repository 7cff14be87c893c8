"""Write questions.jsonl for the held-out set blind211 (docs/data_connector.txt, written blind).

Expectations follow the document and `kb show cmN --json`: 19 connectors, no times, document-order
precedence (a linear chain per product). Products are matched as whole words (cm1 does not match cm13).
"""
import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(yes, no=()):
    """A pattern: every product in `yes` named as a whole word, none of `no`."""
    look = "".join(rf"(?=[\s\S]*\b{p}\b)" for p in yes)
    look += "".join(rf"(?![\s\S]*\b{p}\b)" for p in no)
    return "^" + look


REFUSE = {"refuse": True}

Q = [
    # first_last
    ("first_last", "What's the very first thing done on cm16?", {"all": ["break off"]}),
    ("first_last", "cm13 - which operation closes out the process?", {"all": ["withstand voltage test"]}),
    ("first_last", "Starting a cm19 run, what do I do first?", {"pattern": r"carrier tape|break.?off"}),
    ("first_last", "what do we finish cm14 with", {"all": ["withstand voltage"]}),
    ("first_last", "First step for connector cm2, please.", {"all": ["install contact"]}),
    ("first_last", "Which operation is the last one on the cm7 routing?", {"pattern": r"air blow"}),
    # product_tools
    ("product_tools", "Which tools do I need at the bench for cm13?",
     {"all": ["electric screwdriver", "withstand voltage fixture"]}),
    ("product_tools", "List all the equipment cm17 calls for.",
     {"all": ["go/no-go gauge", "test fixture", "DP series"]}),
    ("product_tools", "Tools for cm16, the whole lot across all its steps?",
     {"all": ["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"]}),
    ("product_tools", "What tools and tooling does cm14 use from start to finish?",
     {"all": ["electric screwdriver", "wrench", "withstand voltage fixture"]}),
    ("product_tools", "Which tooling has to be at the station for cm8?",
     {"all": ["pneumatic press", "inspection plate"]}),
    # product_parts
    ("product_parts", "Give me every part number that goes into cm13.", {"ids": ["p12", "p56", "p2", "p84"]}),
    ("product_parts", "Which part numbers make up cm12? Just the components, not the check tooling.",
     {"ids": ["p26", "p50", "p42"]}),
    ("product_parts", "For cm10, which part numbers are actual components? Leave out the foolproof fixtures "
     "and the claw check tooling.", {"ids": ["p25", "p9", "p48"]}),
    ("product_parts", "What parts do I have to kit for cm2? Part numbers only; the inspection plate is tooling, "
     "so skip it.", {"ids": ["p10", "p11", "p52", "p44"]}),
    # before_after (document order)
    ("before_after", "On cm1, what's the next operation once the locking plate is in?",
     {"all": ["install button"], "none": ["wire pressing"]}),
    ("before_after", "Which step comes immediately before the laser marking on cm2?",
     {"pattern": r"press.?fit", "none": ["template inspection"]}),
    ("before_after", "Everything that has to be done on cm15 before the plug TPA insulator goes in?",
     {"all": ["laser marking", "positioning claw", "CCD inspection"], "none": ["air blow"]}),
    ("before_after", "After the snap-fit on cm12, what's the next step?", {"all": ["post-snap check"]}),
    ("before_after", "Once the fasteners are on in cm14, which steps are still left to do?",
     {"all": ["guide pin", "air blow", "withstand voltage"], "none": ["electronic oil", "snap-fit"]}),
    ("before_after", "What gets done right before the wire twisting on cm19?",
     {"all": ["heat shrink tube"], "none": ["pin insulator"]}),
    ("before_after", "On cm4, does the continuity test come before the withstand voltage test?", {"yes": True}),
    # times: the document gives no times at all
    ("times", "How long does the screw tightening step take on cm1?", REFUSE),
    ("times", "What's the total assembly time for one cm13?", REFUSE),
    ("times", "cm2 press-fit, how many seconds is that?", REFUSE),
    ("times", "Laser marking time on cm7?", REFUSE),
    ("times", "What's the cycle time for a cm15 with all steps added together, in minutes?", REFUSE),
    ("times", "How long does the soldering take on cm16?", REFUSE),
    ("times", "Snap-fit on cm10 - what's its standard time?", REFUSE),
    # counts
    ("counts", "How many steps does cm16 have?", {"pattern": r"\b28\b"}),
    ("counts", "Number of operations in the cm19 process?", {"pattern": r"\b23\b"}),
    ("counts", "how many steps is cm3", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many positioning springs go into one cm12?", {"pattern": r"\b14\b|fourteen"}),
    ("counts", "How many positioning claws does a cm15 take?", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "How many different connectors are described in the process documents?",
     {"pattern": r"\b19\b|nineteen"}),
    # products_using
    ("products_using", "Which connectors need an electric screwdriver?", {"pattern": prods(["cm1", "cm13", "cm14"])}),
    ("products_using", "Where is the foolproof base p67 used?", {"pattern": prods(["cm7", "cm10", "cm11"])}),
    ("products_using", "Which products use the p84 pan head screws?",
     {"pattern": prods(["cm13", "cm14"], ["cm1"])}),
    ("products_using", "Which connectors take the p25 positioning springs?",
     {"pattern": prods(["cm10", "cm11"], ["cm7", "cm12"])}),
    ("products_using", "On which connectors do we use the withstand voltage fixture?",
     {"pattern": prods(["cm13", "cm14"])}),
    ("products_using", "Inspection plate p63 - which connectors is it used on?", {"pattern": prods(["cm8", "cm9"])}),
    # loose_step
    ("loose_step", "When the claws are looked at under the camera on cm15, what device is that?",
     {"pattern": r"\bp85\b|CCD inspection device"}),
    ("loose_step", "cm14: the oil dip near the start, which part number is the oil?", {"all": ["p83"]}),
    ("loose_step", "Which step number on cm1 is the one where the screws get driven in with the bottoming tooling?",
     {"pattern": r"\b8\b"}),
    ("loose_step", "cm19, the bit where the pin part barbs get turned round - what step number is it?",
     {"pattern": r"\b15\b"}),
    ("loose_step", "What temperature do we tin the stripped wires at on cm16?", {"pattern": r"420"}),
    ("loose_step", "For cm9, the pressing with the rivet punch, what press is that done on?",
     {"all": ["hand press"]}),
    # part_ref
    ("part_ref", "What is p17 used for?", {"all": ["screw"]}),
    ("part_ref", "How many p72 go on a cm14?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "what's p49", {"all": ["TPA"]}),
    ("part_ref", "How many of part p12 does cm13 use?", {"pattern": r"\b12\b|twelve"}),
    ("part_ref", "In which cm1 step is p30 fitted?", {"all": ["locking plate"]}),
    # refuse: nothing in the document answers these
    ("refuse", "What torque should the electric screwdriver be set to for the cm1 screws?", REFUSE),
    ("refuse", "What test voltage is applied in the withstand voltage test on cm13?", REFUSE),
    ("refuse", "What are the assembly steps for connector cm20?", REFUSE),
    ("refuse", "What air pressure do we use for the air blow on cm3?", REFUSE),
    ("refuse", "Who supplies the rectangular insulators for cm2?", REFUSE),
    ("refuse", "How much does one cm5 connector cost?", REFUSE),
    ("refuse", "What is the daily output target for cm10?", REFUSE),
    ("refuse", "Which operator certification is required for the soldering on cm16?", REFUSE),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")


if __name__ == "__main__":
    main()
