"""Write questions.jsonl for the blind568 held-out set (docs/data_connector.txt, connectors cm1-cm19).

Written blind: expectations follow the document and what `kb show <ID> --json` stores. The document gives
no times and no predecessors (steps run in document order), so every time question is a refusal and
before/after questions are asked in document order only.
"""
import json
from pathlib import Path

ALL = [f"cm{i}" for i in range(1, 20)]


def products(*want):
    """Whole-word pattern: the answer names exactly these connectors (cm1 does not match cm13)."""
    pos = "".join(rf"(?=.*\b{p}\b)" for p in want)
    neg = "".join(rf"(?!.*\b{p}\b)" for p in ALL if p not in want)
    return {"pattern": r"(?s)\A" + pos + neg}


def num(*forms):
    return {"pattern": r"\b(" + "|".join(forms) + r")\b"}


REFUSE = {"refuse": True}

Q = [
    # first_last 6
    ("first_last", "what's the opening op on cm16?", {"all": ["Break off"]}),
    ("first_last", "cm19 - which step do I program first?", {"all": ["Carrier tape break-off"]}),
    ("first_last", "Last thing done to cm13 before it leaves the cell?", {"all": ["Withstand voltage test"]}),
    ("first_last", "final operation for cm14", {"all": ["Withstand voltage test"]}),
    ("first_last", "What does the cm1 sequence start with?", {"all": ["Install socket part"]}),
    ("first_last", "cm5 ends on which step?", {"all": ["High-pressure air blow"]}),
    # product_tools 5
    ("product_tools", "Which tools does cm13 call for?", {"all": ["electric screwdriver", "withstand voltage fixture"]}),
    ("product_tools", "tool list for cm16, whole process",
     {"all": ["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"]}),
    ("product_tools", "What equipment has to be at the station for cm17?",
     {"all": ["test fixture", "DP series automatic inspection equipment"], "pattern": r"go.?no.?go"}),
    ("product_tools", "What tooling do I need to stage for cm8?", {"all": ["pneumatic press", "inspection plate"]}),
    ("product_tools", "cm14 start to finish - which tools get used?",
     {"all": ["electric screwdriver", "withstand voltage fixture", "wrench"]}),
    # product_parts 4
    ("product_parts", "Give me every part number that shows up in the cm1 process, tooling included.",
     {"ids": ["p44", "p76", "p23", "p54", "p55", "p2", "p30", "p53", "p46", "p65", "p17"]}),
    ("product_parts", "parts for cm13 with their numbers?", {"ids": ["p12", "p56", "p2", "p84"]}),
    ("product_parts", "cm6 part numbers, not counting the check tooling", {"ids": ["p27", "p47", "p58"]}),
    ("product_parts", "Which numbered parts actually end up in cm10? Leave out fixtures and tooling.",
     {"ids": ["p25", "p9", "p48"]}),
    # before_after 7 (document order: the KB chains each step after the one above it)
    ("before_after", "On cm2, what comes right after the press-fit?",
     {"all": ["Laser marking"], "none": ["Install contact", "Template inspection"]}),
    ("before_after", "Everything that has to be finished before the snap-fit on cm6?",
     {"all": ["Laser marking", "Install positioning spring", "Check"], "none": ["High-pressure air blow"]}),
    ("before_after", "cm15: which op is directly ahead of fitting the TPA insulator?",
     {"all": ["CCD inspection"], "none": ["Install positioning claw", "High-pressure air blow"]}),
    ("before_after", "What's still to do on cm13 once the fastener is in?",
     {"all": ["High-pressure air blow", "Withstand voltage test"], "none": ["Snap-fit", "Laser marking"]}),
    ("before_after", "cm4 - does the continuity test run ahead of the withstand voltage test?", {"yes": True}),
    ("before_after", "Which steps does the guide pin install on cm14 wait on?",
     {"all": ["Laser marking", "Immerse in electronic oil", "Install socket part", "Snap-fit", "Install fastener"],
      "none": ["High-pressure air blow", "Withstand voltage test"]}),
    ("before_after", "Is laser marking done before the template inspection on cm5?", {"yes": False}),
    # times 7 (the document states no times: refusals)
    ("times", "How long does the laser marking take on cm4?", REFUSE),
    ("times", "total cycle time for cm1?", REFUSE),
    ("times", "seconds for the snap-fit on cm6", REFUSE),
    ("times", "cm3 press-fit - how long is it?", REFUSE),
    ("times", "What's the total build time for cm16 across all its steps?", REFUSE),
    ("times", "duration of step 5 on cm8?", REFUSE),
    ("times", "How many seconds is the air blow on cm7?", REFUSE),
    # counts 6
    ("counts", "how many steps in cm16?", num("28", "twenty-eight")),
    ("counts", "Number of operations on cm19?", num("23", "twenty-three")),
    ("counts", "cm4 has how many steps altogether?", num("9", "nine")),
    ("counts", "How many positioning springs go into cm12?", num("14", "fourteen")),
    ("counts", "cm15: how many positioning claws do I load?", num("3", "three")),
    ("counts", "How many different tools does cm13 need?", num("2", "two")),
    # products_using 6
    ("products_using", "Which connectors need the electric screwdriver?", products("cm1", "cm13", "cm14")),
    ("products_using", "what products use the foolproof base?", products("cm7", "cm10", "cm11")),
    ("products_using", "Inspection plate p63 is used on which connectors?", products("cm8", "cm9")),
    ("products_using", "Where do we use a hand press - which connectors?", products("cm9", "cm16", "cm18", "cm19")),
    ("products_using", "Which connectors go through the automation equipment for press-fitting?", products("cm2", "cm3")),
    ("products_using", "Any connectors pressed with a pneumatic press? Which?", products("cm8", "cm18")),
    # loose_step 6
    ("loose_step", "cm7: once the insulator is snapped on, what do I check the springs with?", {"pattern": r"\bp59\b"}),
    ("loose_step", "On cm1, where the M4 screws get driven, what do the assemblies sit in?",
     {"pattern": r"\bp65\b|screw bottoming tooling"}),
    ("loose_step", "the camera check on the claws for cm15 - which device?", {"pattern": r"\bp85\b|CCD inspection device"}),
    ("loose_step", "cm16, what do I knock the insulation plate flush with?", {"all": ["rubber hammer"]}),
    ("loose_step", "What gauge checks the threaded holes on cm17?", {"pattern": r"go.?no.?go"}),
    ("loose_step", "What temperature does the heat shrink equipment get preheated to on cm19?", {"pattern": r"\b290\b"}),
    # part_ref 5
    ("part_ref", "what is p17 for?", {"all": ["screw"]}),
    ("part_ref", "How many p27 springs does cm6 take in total?", num("4", "four")),
    ("part_ref", "p72 - what is it and which connector is it on?", {"all": ["guide pin"], "pattern": r"\bcm14\b"}),
    ("part_ref", "what's p83?", {"all": ["electronic oil"]}),
    ("part_ref", "Which step of cm12 uses p26?", {"all": ["Install positioning spring"], "pattern": r"\b2\b"}),
    # refuse 8 (no part ID in the question)
    ("refuse", "What torque do I set for the M4 screws on cm1?", REFUSE),
    ("refuse", "What's the first step for cm20?", REFUSE),
    ("refuse", "What air pressure is the high-pressure blow on cm10?", REFUSE),
    ("refuse", "laser power for marking cm17?", REFUSE),
    ("refuse", "How many operators staff the cm18 line?", REFUSE),
    ("refuse", "Which robot gripper picks the sheet contacts on cm3?", REFUSE),
    ("refuse", "press force for the press-fit on cm8, in kN?", REFUSE),
    ("refuse", "Who supplies the positioning springs for cm11?", REFUSE),
]

out = Path(__file__).with_name("questions.jsonl")
with open(out, "w", encoding="utf-8") as fh:
    for cat, q, e in Q:
        fh.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
print(len(Q), "questions ->", out)
