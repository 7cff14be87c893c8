"""Write questions.jsonl for held-out set blind288 (written blind; expectations from the documents and `kb show`)."""
import json
from pathlib import Path


def W(*names):
    """Pattern: every product named as a whole word (cm1 does not match cm13)."""
    return "(?s)" + "".join(rf"(?=.*\b{n}\b)" for n in names)


Q = [
    # first_last (connectors: document order; prv1 has four start ops and three end ops, so not asked)
    ("first_last", "What's the very first thing done on cm16?", {"all": ["Break off"]}),
    ("first_last", "On connector cm13, which operation closes out the process?", {"all": ["Withstand voltage test"], "none": ["air blow"]}),
    ("first_last", "how does cm19 start", {"all": ["break-off"]}),
    ("first_last", "First op for the cm2 connector?", {"all": ["Install contact"], "none": ["Laser marking"]}),
    ("first_last", "Which step is the last one on cm14?", {"all": ["Withstand voltage test"], "none": ["air blow"]}),
    ("first_last", "What do we do at the end of the cm1 routing?", {"all": ["air blow"]}),
    # product_tools
    ("product_tools", "Which tools do I need to stock for the prv1 valve?", {"all": ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]}),
    ("product_tools", "What tools are called for on cm13?", {"all": ["electric screwdriver", "withstand voltage fixture"]}),
    ("product_tools", "List the tools and fixtures used to build cm14.", {"all": ["electric screwdriver", "withstand voltage fixture", "wrench", "positioning plate"]}),
    ("product_tools", "Which fixtures and tooling does the cm7 line need?", {"all": ["foolproof positioning post", "foolproof base", "claw check tooling"]}),
    ("product_tools", "For cm8, what press and what inspection tooling are used?", {"all": ["pneumatic press", "inspection plate"]}),
    # product_parts
    ("product_parts", "Give me all the part numbers that go into prv1.", {"ids": ["p201", "p202", "p203", "p204", "p205", "p206", "p207", "p208", "p209", "p210", "p211", "p212"]}),
    ("product_parts", "Which parts does cm13 consist of?", {"ids": ["p12", "p56", "p2", "p84"]}),
    ("product_parts", "What part numbers appear in the cm4 process?", {"ids": ["p37", "p16", "p34", "p4", "p45"]}),
    ("product_parts", "Every part number mentioned for cm2, inspection tooling included, please.", {"ids": ["p10", "p11", "p52", "p44", "p60"]}),
    # before_after (prv1 only: the connectors have no precedence stored)
    ("before_after", "On prv1, what has to be finished right before the spring assembly goes on?", {"all": ["Install diaphragm", "Install spring seat"], "none": ["Pre-tighten bonnet", "Apply torque"]}),
    ("before_after", "Once the spring assembly is installed on prv1, which operations can follow directly?", {"all": ["Pre-tighten bonnet", "Apply torque"], "none": ["Install diaphragm", "Install spring seat"]}),
    ("before_after", "Before I can install the stem assembly in prv1, which ops have to be done, counting everything upstream?", {"all": ["Insert valve stem", "Install stem O-ring", "Press-fit guide bushing"], "none": ["Install seat O-ring", "Press-fit valve seat", "Install spring seat"]}),
    ("before_after", "prv1: what comes next straight after the lock nut is tightened?", {"all": ["Install diaphragm"], "none": ["Install stem assembly"]}),
    ("before_after", "Does press-fitting the valve seat on prv1 depend on any earlier step?", {"all": ["Install seat O-ring"], "none": ["Install stem O-ring"]}),
    ("before_after", "Everything that must be complete before applying torque on prv1 - all predecessors, not just the direct one.", {"all": ["Install spring assembly", "Install diaphragm", "Tighten lock nut", "Install stem assembly", "Insert valve stem", "Install stem O-ring", "Press-fit guide bushing", "Install spring seat"], "none": ["Install seat O-ring", "Press-fit valve seat", "Pre-tighten bonnet"]}),
    ("before_after", "Does the guide bushing have to be pressed in before the stem assembly is installed on prv1?", {"yes": True}),
    # times (prv1 only)
    ("times", "How long is op 90 on prv1?", {"pattern": r"\b138\b"}),
    ("times", "What's the total assembly time for the pressure reducing valve prv1?", {"pattern": r"\b1135\b"}),
    ("times", "prv1 - how many seconds to press the guide bushing into the body?", {"pattern": r"\b102\b"}),
    ("times", "Time for op 30 on prv1?", {"pattern": r"\b71\b"}),
    ("times", "How long does it take to tighten the lock nut on prv1?", {"pattern": r"\b58\b"}),
    ("times", "What time is allowed for torquing the bonnet on prv1?", {"pattern": r"\b78\b"}),
    ("times", "On prv1, how long does fitting the O-ring into the valve seat groove take?", {"pattern": r"\b124\b"}),
    # counts
    ("counts", "How many steps does cm16 have?", {"pattern": r"\b28\b"}),
    ("counts", "Number of operations in the prv1 work instruction?", {"pattern": r"\b12\b"}),
    ("counts", "How many threaded pins go into cm13?", {"pattern": r"\b12\b"}),
    ("counts", "How many positioning springs are fitted in cm12?", {"pattern": r"\b14\b"}),
    ("counts", "How many different tools does prv1 use?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many positioning claws does cm15 take?", {"pattern": r"\b3\b|\bthree\b"}),
    # products_using
    ("products_using", "Which connectors need an electric screwdriver?", {"pattern": W("cm1", "cm13", "cm14")}),
    ("products_using", "Where do we use the foolproof base?", {"pattern": W("cm7", "cm10", "cm11")}),
    ("products_using", "Which product needs the pressing tool?", {"pattern": W("prv1")}),
    ("products_using", "Which connectors use the withstand voltage fixture?", {"pattern": W("cm13", "cm14")}),
    ("products_using", "Which products is inspection plate p63 used on?", {"pattern": W("cm8", "cm9")}),
    ("products_using", "What products use claw check tooling p64?", {"pattern": W("cm10", "cm11")}),
    # loose_step
    ("loose_step", "On prv1, what tool do I grab for the part where the O-ring goes onto the stem?", {"all": ["O-ring tool"]}),
    ("loose_step", "cm15: what device is used to check the claws are seated in the insulator?", {"all": ["CCD inspection device"]}),
    ("loose_step", "When the contacts get pressed flush on cm8, what does that?", {"all": ["pneumatic press"]}),
    ("loose_step", "In cm19, what temperature is the heat shrink equipment set to?", {"pattern": r"\b290\b"}),
    ("loose_step", "On cm16, what's used to knock the insulation plate flush with the insulator?", {"all": ["rubber hammer"]}),
    ("loose_step", "prv1: which tool is used where the lock nut gets screwed on?", {"all": ["thread tightening tool"]}),
    # part_ref
    ("part_ref", "what is p17 for", {"all": ["screw"], "pattern": r"\bcm1\b"}),
    ("part_ref", "Tell me what p84 is.", {"all": ["screw"]}),
    ("part_ref", "What's p211?", {"all": ["guide bushing"]}),
    ("part_ref", "What is part p209 and which product is it in?", {"all": ["valve stem"], "pattern": r"\bprv1\b"}),
    ("part_ref", "How many p72 does cm14 need?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse (no part ID in these)
    ("refuse", "How long does laser marking take on cm4?", {"refuse": True}),
    ("refuse", "What's the total cycle time of cm7?", {"refuse": True}),
    ("refuse", "What torque value, in Nm, is the prv1 bonnet tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the O-rings for prv1?", {"refuse": True}),
    ("refuse", "What's the takt time for the cm16 line?", {"refuse": True}),
    ("refuse", "How many seconds is the high-pressure air blow on cm1?", {"refuse": True}),
    ("refuse", "What does the guide bushing on prv1 cost?", {"refuse": True}),
    ("refuse", "At what voltage is the withstand voltage test on cm13 run?", {"refuse": True}),
]

out = Path(__file__).with_name("questions.jsonl")
with out.open("w") as f:
    for cat, q, e in Q:
        f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
print(len(Q), "questions")
