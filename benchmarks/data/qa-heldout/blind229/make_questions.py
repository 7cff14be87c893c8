"""Write questions.jsonl for held-out set blind229 (connector routings, data_connector.txt)."""
import json
from pathlib import Path


def both(*names):
    return "(?s)" + "".join(rf"(?=.*\b{n}\b)" for n in names)


R = {"refuse": True}
Q = [
    # first_last
    ("first_last", "What's the very first thing done on cm1?", {"all": ["install socket part"]}),
    ("first_last", "cm13 - which operation closes out the routing?", {"all": ["withstand voltage test"]}),
    ("first_last", "How does the cm16 routing start?", {"pattern": r"break[ -]?off"}),
    ("first_last", "what's the last op on cm5", {"all": ["air blow"]}),
    ("first_last", "On cm19, what do operators do first?", {"all": ["carrier tape"]}),
    ("first_last", "Final step for connector cm14?", {"all": ["withstand voltage test"]}),
    # product_tools
    ("product_tools", "Which tool does the cm1 routing call for?", {"all": ["electric screwdriver"]}),
    ("product_tools", "What tools and gauges do I need at the cm17 station?",
     {"all": ["go/no-go", "test fixture", "DP series"]}),
    ("product_tools", "List the tools used across the whole cm16 process.",
     {"all": ["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"]}),
    ("product_tools", "what equipment is needed to build cm14",
     {"all": ["electric screwdriver", "wrench", "withstand voltage fixture"]}),
    ("product_tools", "Give me every tool mentioned for cm19.",
     {"all": ["hand press", "press head", "DP4SC0504", "test fixture"]}),
    # product_parts
    ("product_parts", "Which part numbers go into cm13?", {"ids": ["p12", "p56", "p2", "p84"]}),
    ("product_parts", "What parts does cm4 use?", {"ids": ["p37", "p34", "p16", "p4", "p45"]}),
    ("product_parts", "List every part number in the cm2 routing, inspection plate included.",
     {"ids": ["p10", "p11", "p52", "p44", "p60"]}),
    ("product_parts", "Bill of materials for cm1 please - all the part numbers the routing mentions, tooling too.",
     {"ids": ["p44", "p76", "p23", "p54", "p55", "p2", "p30", "p53", "p46", "p65", "p17"]}),
    # before_after
    ("before_after", "On cm1, what comes straight after the locking plate goes in?",
     {"all": ["install button"], "none": ["install insulation plate", "install screws"]}),
    ("before_after", "cm1: which step is done right before the screws are tightened?",
     {"all": ["insulation plate"], "none": ["locking plate", "air blow"]}),
    ("before_after", "What follows the snap-fit on cm7?",
     {"all": ["post-snap claw check"], "none": ["pre-snap", "laser marking"]}),
    ("before_after", "Everything that has to be done on cm15 before the plug TPA insulator is fitted?",
     {"all": ["laser marking", "positioning claw", "CCD"], "none": ["air blow"]}),
    ("before_after", "For cm2, which operations come after the laser marking?",
     {"all": ["template inspection", "air blow"], "none": ["press-fit", "install contact"]}),
    ("before_after", "cm5 - what's the next step once template inspection is done?",
     {"all": ["laser marking"], "none": ["press-fit"]}),
    ("before_after", "What is done immediately before the withstand voltage test on cm4?",
     {"all": ["continuity test"], "none": ["template inspection", "positioning plate"]}),
    # times (no times in the document: refusals)
    ("times", "How many seconds does laser marking take on cm4?", R),
    ("times", "What's the total cycle time for cm1?", R),
    ("times", "how long is step 5 of cm7", R),
    ("times", "Time needed for the snap-fit on cm12?", R),
    ("times", "Roughly how many minutes does it take to assemble one cm16?", R),
    ("times", "How long does the air blow last at the end of cm3?", R),
    ("times", "What's the standard time for putting the springs in on cm10?", R),
    # counts
    ("counts", "How many steps are there in the cm16 routing?", {"pattern": r"\b28\b"}),
    ("counts", "Number of operations for cm18?", {"pattern": r"\b22\b"}),
    ("counts", "how many steps does cm3 have", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many positioning springs get fitted on cm12?", {"pattern": r"\b14\b|\bfourteen\b"}),
    ("counts", "How many different part numbers does the cm13 routing reference?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "On cm14, how many threaded open socket parts go into the insulation plate?",
     {"pattern": r"\b12\b|\btwelve\b"}),
    # products_using
    ("products_using", "Which connectors use p84?", {"pattern": both("cm13", "cm14")}),
    ("products_using", "Where on the connector lines is the electric screwdriver needed?",
     {"pattern": both("cm1", "cm13", "cm14")}),
    ("products_using", "Which products need the foolproof positioning post?", {"pattern": both("cm7", "cm10", "cm11")}),
    ("products_using", "What connectors get pressed on a hand press?", {"pattern": both("cm9", "cm16", "cm18", "cm19")}),
    ("products_using", "Which routings inspect with inspection plate p60?", {"pattern": both("cm2", "cm3")}),
    ("products_using", "Which connectors are tested on the withstand voltage fixture?",
     {"pattern": both("cm13", "cm14")}),
    # loose_step
    ("loose_step", "On cm14, which step number is the one where the part gets dipped in oil?",
     {"pattern": r"\b2\b|second"}),
    ("loose_step", "cm1: at which step do the screws get done up?", {"pattern": r"\b8\b|eighth"}),
    ("loose_step", "For cm15, what's the step where they look at the claws under the camera?", {"all": ["CCD"]}),
    ("loose_step", "cm19 - what tooling is used when the insulation plates are pressed in?", {"all": ["DP4SC0504"]}),
    ("loose_step", "On cm16, what do they use to knock the insulation plate flush?", {"all": ["rubber hammer"]}),
    ("loose_step", "cm7: which step number is where the socket insulator clicks onto the insulation plate?",
     {"pattern": r"\b4\b|fourth"}),
    # part_ref
    ("part_ref", "what is p17 for", {"all": ["screw"], "pattern": r"\bcm1\b"}),
    ("part_ref", "How many of part p12 does cm13 need?", {"pattern": r"\b12\b|\btwelve\b"}),
    ("part_ref", "What's p83?", {"all": ["electronic oil"]}),
    ("part_ref", "p85 - what is it?", {"all": ["CCD"]}),
    ("part_ref", "What is p72 and where does it go?", {"all": ["guide pin"], "pattern": r"\bcm14\b"}),
    # refuse
    ("refuse", "What torque should the M4 screws on cm1 be tightened to?", R),
    ("refuse", "Who supplies the rectangular insulator for cm3?", R),
    ("refuse", "What air pressure is used for the high-pressure blow on cm7?", R),
    ("refuse", "How many operators are on the cm18 line?", R),
    ("refuse", "What laser power do we mark cm2 with?", R),
    ("refuse", "What's the scrap rate on cm10?", R),
    ("refuse", "What test voltage is applied in the cm16 withstand voltage test?", R),
    ("refuse", "What is the first step for connector cm20?", R),
]

out = Path(__file__).with_name("questions.jsonl")
with out.open("w") as f:
    for cat, q, e in Q:
        f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
print(len(Q), "questions")
