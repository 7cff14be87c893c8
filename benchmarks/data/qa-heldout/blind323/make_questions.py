"""Write questions.jsonl of the blind323 held-out set (run from this folder).

    python make_questions.py

Expectations follow the committed document docs/data_connector.txt (the paper's connector routings, cm1-cm19)
and what `kb show cmN --json` stores: steps in document order, a chain precedence, no times anywhere.
Times are therefore asked only as refusals; before/after only in document-order terms.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*want, avoid=()):
    """A pattern that needs every product in want as a whole word, and none of avoid."""
    pos = "".join(rf"(?=.*\b{p}\b)" for p in want)
    neg = "".join(rf"(?!.*\b{p}\b)" for p in avoid)
    return "(?s)^" + pos + neg


Q = [
    # first_last ---------------------------------------------------------------------------------
    ("first_last", "Which operation opens the routing for connector cm16?", {"pattern": r"break[- ]?off"}),
    ("first_last", "Please state the final operation recorded for cm13.", {"all": ["withstand voltage"]}),
    ("first_last", "For cm19, what is performed before anything else?", {"pattern": r"carrier tape"}),
    ("first_last", "Confirm whether the cm5 routing opens with laser marking.", {"yes": False}),
    ("first_last", "What is the concluding step in the cm14 assembly process?", {"all": ["withstand voltage"]}),
    ("first_last", "What is the very first operation carried out on cm1?", {"all": ["socket part"]}),
    # product_tools ------------------------------------------------------------------------------
    ("product_tools", "List all tools and tooling called for in the cm14 process.",
     {"all": ["electric screwdriver", "wrench", "positioning plate", "withstand voltage fixture"]}),
    ("product_tools", "Which fixtures and tooling does the cm7 work instruction require?",
     {"all": ["foolproof positioning post", "foolproof base", "claw check"]}),
    ("product_tools", "Enumerate the equipment an operator needs to build cm8.",
     {"all": ["pneumatic press", "inspection plate"]}),
    ("product_tools", "For the audit record: every gauge, fixture or machine used on cm17, please.",
     {"all": ["go/no-go gauge", "test fixture", "DP series"]}),
    ("product_tools", "What tools are specified anywhere in the cm9 routing?",
     {"all": ["flat rivet punch", "hand press", "inspection plate"]}),
    # product_parts ------------------------------------------------------------------------------
    ("product_parts", "Give the complete list of part numbers that go into cm13.",
     {"ids": ["p12", "p56", "p2", "p84"]}),
    ("product_parts", "Not counting the inspection plate, which part numbers make up connector cm3?",
     {"ids": ["p35", "p32", "p44", "p51"]}),
    ("product_parts", "Which component part numbers are assembled in cm6? Leave out the claw check tooling.",
     {"ids": ["p27", "p47", "p58"]}),
    ("product_parts", "I need every part ID consumed by cm12, excluding tooling.",
     {"ids": ["p26", "p50", "p42"]}),
    # before_after -------------------------------------------------------------------------------
    ("before_after", "In the cm2 sequence, which operation directly follows the press-fit?",
     {"all": ["laser marking"], "none": ["air blow"]}),
    ("before_after", "On cm5, what operation is listed immediately ahead of the laser marking?",
     {"all": ["template inspection"], "none": ["air blow"]}),
    ("before_after", "Name all operations that precede the snap-fit on cm6.",
     {"all": ["laser marking", "positioning spring", "check"], "none": ["claw check", "air blow"]}),
    ("before_after", "After the CCD inspection of cm15, what is the next operation?",
     {"all": ["TPA"], "none": ["laser marking"]}),
    ("before_after", "What remains to be done on cm1 once the insulation button has been installed?",
     {"all": ["insulation plate", "screw", "air blow"], "none": ["locking plate", "wire pressing"]}),
    ("before_after", "Is the post-snap claw check on cm10 carried out before the snap-fit?", {"yes": False}),
    ("before_after", "On cm13, does the high-pressure air blow come before the withstand voltage test?",
     {"yes": True}),
    # times (none stated: refusals) --------------------------------------------------------------
    ("times", "How many seconds does the press-fit on cm2 take?", {"refuse": True}),
    ("times", "What is the total cycle time for building one cm1 connector?", {"refuse": True}),
    ("times", "State the standard time of step 4 in the cm18 routing.", {"refuse": True}),
    ("times", "How long is allotted to the laser marking on cm9?", {"refuse": True}),
    ("times", "What is the combined time of the two positioning spring installations on cm6?", {"refuse": True}),
    ("times", "Duration of the CCD inspection for cm15, please.", {"refuse": True}),
    ("times", "Expressed in minutes, what is the overall assembly time of cm16?", {"refuse": True}),
    # counts -------------------------------------------------------------------------------------
    ("counts", "How many operations does the cm16 routing contain in total?", {"pattern": r"\b28\b"}),
    ("counts", "What is the number of process steps listed for cm1?", {"pattern": r"\b(9|nine)\b"}),
    ("counts", "Does cm12 require 12 positioning springs?", {"yes": False}),
    ("counts", "Across both spring installation steps, how many positioning springs does cm6 receive?",
     {"pattern": r"\b(4|four)\b"}),
    ("counts", "How many threaded open socket parts are fitted in cm14?", {"pattern": r"\b(12|twelve)\b"}),
    ("counts", "How many separate check operations named simply 'Check' appear in the cm6 routing?",
     {"pattern": r"\b(2|two)\b"}),
    # products_using -----------------------------------------------------------------------------
    ("products_using", "Which connectors call for an electric screwdriver?",
     {"pattern": products("cm1", "cm13", "cm14", avoid=("cm2", "cm18"))}),
    ("products_using", "In which products is the foolproof base used?",
     {"pattern": products("cm7", "cm10", "cm11", avoid=("cm12", "cm6"))}),
    ("products_using", "Identify all products whose routing uses inspection plate p63.",
     {"pattern": products("cm8", "cm9", avoid=("cm2", "cm3", "cm5"))}),
    ("products_using", "Which connectors have the pan head screws p84 fitted?",
     {"pattern": products("cm13", "cm14", avoid=("cm1",))}),
    ("products_using", "List every product where a hand press is used.",
     {"pattern": products("cm9", "cm16", "cm18", "cm19", avoid=("cm8",))}),
    ("products_using", "Which products are inspected with inspection plate p60?",
     {"pattern": products("cm2", "cm3", avoid=("cm5", "cm8", "cm9"))}),
    # loose_step ---------------------------------------------------------------------------------
    ("loose_step", "On cm14, at which step does the part get dunked in oil, and which oil is it?",
     {"all": ["p83"], "pattern": r"\b2\b"}),
    ("loose_step", "Which step number of cm19 is the one where the pin part barb is turned round?",
     {"pattern": r"\b15\b"}),
    ("loose_step", "On cm16, what is used to knock the insulation plate flush with the end face?",
     {"all": ["rubber hammer"]}),
    ("loose_step", "In cm1, which screw gets driven in when the screws are tightened down?",
     {"all": ["p17"]}),
    ("loose_step", "For cm15, what device is used where the claws are checked under the camera?",
     {"all": ["p85"]}),
    ("loose_step", "On cm4, which plate is pressed on with the press after the pin part goes in?",
     {"all": ["p45"]}),
    # part_ref -----------------------------------------------------------------------------------
    ("part_ref", "What is p72, and in which product is it used?", {"all": ["guide pin"], "pattern": r"\bcm14\b"}),
    ("part_ref", "Identify part p85.", {"all": ["CCD"]}),
    ("part_ref", "How many of p28 are installed on cm15?", {"pattern": r"\b(3|three)\b"}),
    ("part_ref", "At which step of cm18 is p82 used?", {"pattern": r"\b18\b"}),
    ("part_ref", "Is p53 the insulation button of cm1?", {"yes": True}),
    # refuse -------------------------------------------------------------------------------------
    ("refuse", "What tightening torque is specified for the M4 screws on cm1?", {"refuse": True}),
    ("refuse", "Who supplies the electronic oil used on cm14?", {"refuse": True}),
    ("refuse", "What test voltage is applied during the withstand voltage test on cm13?", {"refuse": True}),
    ("refuse", "What is the allowable scrap rate for cm9?", {"refuse": True}),
    ("refuse", "How many operators staff the cm2 assembly line?", {"refuse": True}),
    ("refuse", "What press force is required for the press-fit on cm3?", {"refuse": True}),
    ("refuse", "What is the unit cost of a finished cm8 connector?", {"refuse": True}),
    ("refuse", "Describe the assembly process for connector cm20.", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    print(f"{len(Q)} questions")


if __name__ == "__main__":
    main()
