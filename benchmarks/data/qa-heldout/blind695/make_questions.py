"""Write questions.jsonl for the held-out set blind695 (written blind; facts checked with `kb show`)."""
import json
from pathlib import Path

ALL = [f"cm{i}" for i in range(1, 20)]


def products(*names):
    """Whole-word pattern: every named product present, no other connector named."""
    pos = "".join(f"(?=.*\\b{n}\\b)" for n in names)
    neg = "".join(f"(?!.*\\b{n}\\b)" for n in ALL if n not in names)
    return {"pattern": f"(?s)^{pos}{neg}"}


R = {"refuse": True}
Q = [
    # first_last
    ("first_last", "whats the very first thing u do on cm1?", {"all": ["Install socket part"]}),
    ("first_last", "cm4 - which op starts it off", {"all": ["Laser marking"]}),
    ("first_last", "what do we start with when building cm16", {"pattern": r"break[- ]?off"}),
    ("first_last", "first step for the cm19 connector?", {"pattern": r"carrier tape break[- ]?off"}),
    ("first_last", "what's the final job on cm13", {"all": ["Withstand voltage test"]}),
    ("first_last", "how does cm14 finish, last operation?", {"all": ["Withstand voltage test"]}),
    # product_tools
    ("product_tools", "what tools do i need for cm17?", {"all": ["go/no-go gauge", "test fixture", "DP series"]}),
    ("product_tools", "which tools are used building cm13", {"all": ["electric screwdriver", "withstand voltage fixture"]}),
    ("product_tools", "list the tools for connector cm16 pls", {"all": ["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"]}),
    ("product_tools", "tooling on cm10?", {"all": ["foolproof positioning post", "foolproof base", "claw check tooling"]}),
    ("product_tools", "what equipment is needed for cm14", {"all": ["electric screwdriver", "wrench", "withstand voltage fixture"]}),
    # product_parts
    ("product_parts", "which parts go into cm2?", {"ids": ["p10", "p11", "p44", "p52"]}),
    ("product_parts", "what parts make up cm6", {"ids": ["p27", "p47", "p58"]}),
    ("product_parts", "parts list for cm12 please", {"ids": ["p26", "p50", "p42"]}),
    ("product_parts", "give me all the parts in the cm13 connector", {"ids": ["p12", "p56", "p2", "p84"]}),
    # before_after (document order: every product's steps run in order)
    ("before_after", "on cm2 what's done just before the laser marking?", {"pattern": r"press.?fit", "none": ["Template inspection", "air blow"]}),
    ("before_after", "cm14: after dipping it in the oil what comes next", {"all": ["socket part"], "none": ["Snap-fit", "guide pin", "Laser marking"]}),
    ("before_after", "what has to be done before the TPA insulator goes in on cm15?", {"all": ["Laser marking", "positioning claw", "CCD inspection"], "none": ["air blow"]}),
    ("before_after", "cm7 once the snap fit is done whats left to do", {"all": ["Post-snap claw check", "air blow"], "none": ["Laser marking", "Pre-snap"]}),
    ("before_after", "what step comes right before the withstand voltage test in cm13", {"all": ["air blow"], "none": ["Install fastener", "Snap-fit"]}),
    ("before_after", "for cm4 which steps come before the continuity test", {"all": ["Laser marking", "Install contact", "pin part", "positioning plate"], "none": ["Template inspection", "air blow"]}),
    ("before_after", "cm1 after the locking plate is in, whats the next step", {"all": ["button"], "none": ["insulation plate", "screws", "air blow"]}),
    # times (no times anywhere in the document: refusals)
    ("times", "how long does step 4 on cm6 take?", R),
    ("times", "total assembly time for cm3", R),
    ("times", "how many seconds is the laser marking on cm9", R),
    ("times", "whats the cycle time of cm17", R),
    ("times", "how long to press the contacts in on cm8?", R),
    ("times", "cm12 total time in minutes?", R),
    ("times", "how much time does the air blow take at the end of cm1", R),
    # counts
    ("counts", "how many steps does cm16 have", {"pattern": r"\b28\b"}),
    ("counts", "number of operations on cm18?", {"pattern": r"\b22\b"}),
    ("counts", "cm3 how many steps in total", {"pattern": r"\b(5|five)\b"}),
    ("counts", "how many positioning springs go into cm12", {"pattern": r"\b14\b"}),
    ("counts", "how many springs altogether in cm6?", {"pattern": r"\b(4|four)\b"}),
    ("counts", "how many diffrent tools are used on cm17", {"pattern": r"\b(3|three)\b"}),
    # products_using
    ("products_using", "which connectors use the electric screwdriver?", products("cm1", "cm13", "cm14")),
    ("products_using", "where is the hand press used, which products", products("cm9", "cm16", "cm18", "cm19")),
    ("products_using", "what products need the claw check tooling", products("cm6", "cm7", "cm10", "cm11", "cm12")),
    ("products_using", "which connectors is p25 used in", products("cm10", "cm11")),
    ("products_using", "p68 - which products use it?", products("cm7", "cm10", "cm11")),
    ("products_using", "what connectors have the p84 screws", products("cm13", "cm14")),
    # loose_step
    ("loose_step", "on cm14 which step number is the oil dip", {"all": ["electronic oil"], "pattern": r"\b2\b"}),
    ("loose_step", "in cm19 what step is it where the wire gets twisted", {"pattern": r"\b15\b"}),
    ("loose_step", "cm16, the bit where you knock the insulation plate flush with the rubber hammer, what step is that?", {"pattern": r"\b17\b"}),
    ("loose_step", "which step on cm15 is the one where the claws get looked at under the camera", {"all": ["CCD"], "pattern": r"\b3\b"}),
    ("loose_step", "cm9 the step with the rivet punch - which number?", {"pattern": r"\b4\b"}),
    ("loose_step", "what do you use to tighten the screws on cm1", {"all": ["electric screwdriver"]}),
    # part_ref
    ("part_ref", "what is p17 for", {"all": ["screw"], "pattern": r"\bcm1\b"}),
    ("part_ref", "whats p83?", {"all": ["electronic oil"]}),
    ("part_ref", "how many of p72 go on", {"all": ["guide pin"], "pattern": r"\b(2|two)\b"}),
    ("part_ref", "how many p29 do i need for one cm7", {"pattern": r"\b(6|six)\b"}),
    ("part_ref", "what is part p49", {"all": ["TPA"]}),
    # refuse (the document cannot answer; no part ID in the question)
    ("refuse", "what torque do the M4 screws on cm1 get tightened to?", R),
    ("refuse", "what voltage is used in the withstand voltage test on cm13", R),
    ("refuse", "who supplies the rectangular insulator for cm3", R),
    ("refuse", "what's the first step of cm20?", R),
    ("refuse", "how much does one cm5 connector cost", R),
    ("refuse", "how many cm2 do we build per shift", R),
    ("refuse", "what air pressure should the air gun be set to on cm7", R),
    ("refuse", "what colour are the positioning springs on cm12?", R),
]

out = Path(__file__).with_name("questions.jsonl")
with out.open("w") as f:
    for cat, q, e in Q:
        f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
print(len(Q), "questions written to", out)
