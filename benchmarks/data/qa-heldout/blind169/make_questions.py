"""Write questions.jsonl for blind169 (data_connector.txt, connectors cm1-cm19; document order, no times)."""
import json
from pathlib import Path


def prods(*ps):
    """Whole-word pattern that needs every product (cm1 must not match cm13)."""
    return "^" + "".join(rf"(?=[\s\S]*\b{p}\b)" for p in ps)


R = {"refuse": True}
Q = [
    # first_last
    ("first_last", "What's the very first thing done when building connector cm1?", {"all": ["Install socket part"]}),
    ("first_last", "cm13 - which operation closes out the routing?", {"all": ["Withstand voltage test"]}),
    ("first_last", "what do you start with on cm16", {"all": ["Break off"]}),
    ("first_last", "Opening operation for the cm19 connector?", {"all": ["Carrier tape break-off"]}),
    ("first_last", "What is the final op on cm14?", {"all": ["Withstand voltage test"], "none": ["Install guide pin"]}),
    ("first_last", "On cm3, what's the last step before it's finished?", {"all": ["High-pressure air blow"]}),
    # product_tools
    ("product_tools", "Which tools and test gear are needed for cm4?", {"all": ["press", "continuity tester", "inspection plate"]}),
    ("product_tools", "List the tooling used to build cm9.", {"all": ["hand press", "flat rivet punch", "inspection plate"]}),
    ("product_tools", "what equipment does the cm14 line need", {"all": ["electric screwdriver", "wrench", "withstand voltage fixture"]}),
    ("product_tools", "Tools for connector cm17, please.", {"all": ["go/no-go", "test fixture", "DP series"]}),
    ("product_tools", "What do I need on the bench, tool-wise, for cm13?", {"all": ["electric screwdriver", "withstand voltage fixture"]}),
    # product_parts
    ("product_parts", "Give me every part number that goes into cm13.", {"ids": ["p12", "p56", "p2", "p84"]}),
    ("product_parts", "Which parts make up cm8? Leave the press and the inspection plate out.", {"ids": ["p40", "p41", "p15"]}),
    ("product_parts", "What components are assembled in cm7, not counting fixtures or check tooling?", {"ids": ["p29", "p8", "p13"]}),
    ("product_parts", "parts list for cm12 (components only, no claw check tooling)", {"ids": ["p26", "p50", "p42"]}),
    # before_after
    ("before_after", "On cm1, what comes straight after the locking plate goes in?", {"all": ["button"], "none": ["Install insulation plate", "Install screws"]}),
    ("before_after", "What's done immediately before the laser marking on cm2?", {"all": ["Press-fit"], "none": ["Template inspection"]}),
    ("before_after", "cm15: which step sits right before fitting the TPA insulator?", {"all": ["CCD inspection"], "none": ["Laser marking", "High-pressure air blow"]}),
    ("before_after", "Everything that has to be finished before the snap-fit on cm6?", {"all": ["Laser marking", "Install positioning spring", "Check"], "none": ["High-pressure air blow"]}),
    ("before_after", "Once the guide pins are in on cm14, what's still left to do?", {"all": ["High-pressure air blow", "Withstand voltage test"], "none": ["Install fastener", "Snap-fit"]}),
    ("before_after", "cm4 - what follows the continuity test directly?", {"all": ["Withstand voltage test"], "none": ["Template inspection"]}),
    ("before_after", "For cm13, which op comes just ahead of the air blow?", {"all": ["Install fastener"], "none": ["Withstand voltage test"]}),
    # times (the document states no times: refusals)
    ("times", "How long does the third step of cm1 take?", R),
    ("times", "What's the total cycle time for cm2?", R),
    ("times", "how many seconds is the laser marking on cm4", R),
    ("times", "Duration of the snap-fit on cm6?", R),
    ("times", "What does the whole cm14 process add up to in minutes?", R),
    ("times", "How long is step number five of cm12?", R),
    ("times", "Time needed for the second-to-last operation on cm16?", R),
    # counts
    ("counts", "How many steps are in the cm16 routing?", {"pattern": r"\b28\b"}),
    ("counts", "Number of operations for cm18?", {"pattern": r"\b22\b"}),
    ("counts", "how many positioning springs go into a cm12", {"pattern": r"\b14\b"}),
    ("counts", "How many positioning claws does cm15 get?", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "cm7 has how many steps in total?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different part numbers appear in cm13?", {"pattern": r"\b4\b|\bfour\b"}),
    # products_using
    ("products_using", "Which connectors need the electric screwdriver?", {"pattern": prods("cm1", "cm13", "cm14")}),
    ("products_using", "Where is p84 used?", {"pattern": prods("cm13", "cm14")}),
    ("products_using", "Which products use the foolproof base p67?", {"pattern": prods("cm7", "cm10", "cm11")}),
    ("products_using", "What connectors get checked with inspection plate p63?", {"pattern": prods("cm8", "cm9")}),
    ("products_using", "Which ones use p60?", {"pattern": prods("cm2", "cm3")}),
    ("products_using", "which connectors have a hand press step", {"pattern": prods("cm9", "cm16", "cm18", "cm19")}),
    # loose_step
    ("loose_step", "On cm1, what step number is the one where the insulation button goes in?", {"pattern": r"\b6\b|\bsixth\b"}),
    ("loose_step", "What's the oil the cm14 part gets dunked in?", {"pattern": r"electronic oil|\bp83\b"}),
    ("loose_step", "cm6: what do they check the springs with once the snap-fit is done?", {"pattern": r"claw check tooling|\bp76\b"}),
    ("loose_step", "What do we look at the claws with on cm15?", {"all": ["CCD"]}),
    ("loose_step", "What's used for the pressing bit on cm9?", {"all": ["flat rivet punch", "hand press"]}),
    ("loose_step", "In cm16, what knocks the insulation plate flush?", {"all": ["rubber hammer"]}),
    # part_ref
    ("part_ref", "What is p17 in cm1?", {"all": ["M4"]}),
    ("part_ref", "How many p27 go into cm6 altogether?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "what's p49", {"all": ["TPA"]}),
    ("part_ref", "How many of p12 are fitted on cm13?", {"pattern": r"\b12\b|\btwelve\b"}),
    ("part_ref", "At which step of cm14 is p72 used?", {"all": ["guide pin"]}),
    # refuse (no part ID in the question)
    ("refuse", "What torque are the M4 screws on cm1 tightened to?", R),
    ("refuse", "Who supplies the positioning springs for cm12?", R),
    ("refuse", "What does a cm3 connector cost?", R),
    ("refuse", "What air pressure is used for the blow-off on cm7?", R),
    ("refuse", "What's the first step for connector cm20?", R),
    ("refuse", "How many operators staff the cm18 line?", R),
    ("refuse", "What test voltage is used for the withstand voltage test on cm13?", R),
    ("refuse", "What laser power does the marking on cm2 use?", R),
]

out = Path(__file__).with_name("questions.jsonl")
with out.open("w") as f:
    for c, q, e in Q:
        f.write(json.dumps({"category": c, "question": q, "expect": e}) + "\n")
print(len(Q), "questions")
