"""Writes questions.jsonl for held-out set blind258 (written blind; expectations from kb show)."""
import json
from pathlib import Path


def cms(yes, no=()):
    """Whole-word pattern: every product in yes named, none in no."""
    return "(?s)^" + "".join(rf"(?=.*\b{c}\b)" for c in yes) + "".join(rf"(?!.*\b{c}\b)" for c in no)


Q = [
    # first_last (connectors: document order)
    ("first_last", "What's the very first thing we do on a cm2?", {"all": ["Install contact"], "none": ["Laser marking"]}),
    ("first_last", "cm13 - which operation closes out the routing?", {"all": ["Withstand voltage test"]}),
    ("first_last", "Where does the cm1 sheet start, which op?", {"all": ["Install socket part"]}),
    ("first_last", "last operation on cm7 please", {"all": ["air blow"]}),
    ("first_last", "For cm14, what is done first?", {"all": ["Laser marking"]}),
    ("first_last", "What's the final step listed for connector cm14?", {"all": ["Withstand voltage test"]}),
    # product_tools
    ("product_tools", "Which tools do I need to stage at the station for prv1?", {"all": ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]}),
    ("product_tools", "What tools does the cm13 routing call for?", {"all": ["electric screwdriver", "withstand voltage fixture"]}),
    ("product_tools", "Tooling list for cm4 - which tools show up?", {"all": ["withstand voltage continuity tester", "press"]}),
    ("product_tools", "what tool is used anywhere in cm1?", {"all": ["electric screwdriver"]}),
    ("product_tools", "Do I need any special equipment for cm2? Which tools are named?", {"all": ["automation equipment"]}),
    # product_parts
    ("product_parts", "Give me every part number that goes into prv1.", {"ids": [f"p{n}" for n in range(201, 213)]}),
    ("product_parts", "Which part numbers does cm13 use?", {"ids": ["p12", "p56", "p2", "p84"]}),
    ("product_parts", "List all part numbers on the cm15 sheet, tooling and fixtures included.", {"ids": ["p28", "p24", "p1", "p49", "p85"]}),
    ("product_parts", "I need the full part number list for cm1, including the screw bottoming tooling.", {"ids": ["p44", "p76", "p23", "p54", "p55", "p2", "p30", "p53", "p46", "p65", "p17"]}),
    # before_after
    ("before_after", "On prv1, what has to be finished right before op 50 can start?", {"all": ["Install diaphragm", "Install spring seat"], "none": ["Press-fit valve seat", "Apply torque"]}),
    ("before_after", "Everything that must be done, directly or indirectly, before we install the spring assembly on prv1?", {"all": ["Install diaphragm", "Install spring seat", "Tighten lock nut", "Install stem assembly", "Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"], "none": ["Press-fit valve seat", "Install seat O-ring", "Pre-tighten bonnet", "Apply torque"]}),
    ("before_after", "prv1: once the spring assembly is in, which operations can follow immediately?", {"all": ["Pre-tighten bonnet", "Apply torque"], "none": ["Tighten lock nut", "Install diaphragm"]}),
    ("before_after", "Which ops feed straight into op 110 on prv1, i.e. what has to be done just before it?", {"all": ["Insert valve stem", "Press-fit guide bushing"], "none": ["Install seat O-ring", "Tighten lock nut"]}),
    ("before_after", "Which prv1 operations all come after installing the stem assembly, all the way down?", {"all": ["Tighten lock nut", "Install diaphragm", "Install spring assembly", "Pre-tighten bonnet", "Apply torque"], "none": ["Install seat O-ring", "Press-fit valve seat", "Install spring seat", "Install stem O-ring", "Insert valve stem", "Press-fit guide bushing"]}),
    ("before_after", "What must be done before the valve seat is press-fitted on prv1?", {"all": ["Install seat O-ring"], "none": ["Install diaphragm", "Tighten lock nut", "Install stem O-ring"]}),
    ("before_after", "On cm13, what comes right after the snap-fit?", {"all": ["Install fastener"], "none": ["Laser marking"]}),
    # times (prv1 only)
    ("times", "How long is op 90 on prv1?", {"pattern": r"\b138\b"}),
    ("times", "What's the total assembly time for a prv1, all twelve ops?", {"pattern": r"\b1135\b|\b18[.,]9\b"}),
    ("times", "how many seconds for putting the stem assembly through the bushing into the body (prv1)?", {"pattern": r"\b147\b"}),
    ("times", "Time for the torque step on the prv1 bonnet?", {"pattern": r"\b78\b"}),
    ("times", "prv1 step 4 - how long does it take?", {"pattern": r"\b94\b"}),
    ("times", "What's the cycle time of the lock nut tightening on prv1?", {"pattern": r"\b58\b"}),
    ("times", "If one operator does both the seat O-ring and the seat press-fit on prv1, how much time is that together?", {"pattern": r"\b206\b"}),
    # counts
    ("counts", "How many operations are in the prv1 routing?", {"pattern": r"\b12\b|\btwelve\b"}),
    ("counts", "How many steps does cm1 have?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "Number of positioning springs going into a cm12?", {"pattern": r"\b14\b|\bfourteen\b"}),
    ("counts", "How many different tools are used on prv1?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many steps are on the cm16 sheet?", {"pattern": r"\b28\b"}),
    ("counts", "cm7 - how many springs do we put in?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "Which connectors need the electric screwdriver?", {"pattern": cms(["cm1", "cm13", "cm14"], ["cm2", "cm4", "cm16", "cm19"])}),
    ("products_using", "Where is the withstand voltage fixture used?", {"pattern": cms(["cm13", "cm14"], ["cm1", "cm4", "cm16"])}),
    ("products_using", "Which products use part p84?", {"pattern": cms(["cm13", "cm14"], ["cm1", "cm12"])}),
    ("products_using", "Inspection plate p60 - which products is it on?", {"pattern": cms(["cm2", "cm3"], ["cm8", "cm9"])}),
    ("products_using", "What products take the foolproof positioning post p68?", {"pattern": cms(["cm7", "cm10", "cm11"], ["cm12", "cm6"])}),
    ("products_using", "Which products is the pressing tool needed for?", {"pattern": cms(["prv1"], ["cm1", "cm13"])}),
    # loose_step
    ("loose_step", "On prv1, which op number is the one where the diaphragm goes on?", {"pattern": r"\b30\b"}),
    ("loose_step", "prv1: what tool for the part where the lock nut gets screwed down?", {"all": ["thread tightening tool"]}),
    ("loose_step", "cm15 - what's the step called where they look at the claws under the camera?", {"all": ["CCD inspection"]}),
    ("loose_step", "Which step on cm14 is the oil dip?", {"all": ["Immerse in electronic oil"]}),
    ("loose_step", "How long is the bit where the bushing gets pushed into the valve body on prv1?", {"pattern": r"\b102\b"}),
    ("loose_step", "What do we use to drive the pan head screws in on cm13?", {"all": ["electric screwdriver"]}),
    # part_ref
    ("part_ref", "what is p17 for?", {"all": ["screw"], "pattern": r"\bcm1\b"}),
    ("part_ref", "How many of part p12 go into cm13?", {"pattern": r"\b12\b|\btwelve\b"}),
    ("part_ref", "What is part p209?", {"all": ["valve stem"]}),
    ("part_ref", "p85 - what is that and where is it used?", {"all": ["CCD inspection device"], "pattern": r"\bcm15\b"}),
    ("part_ref", "How many p72 do I need per cm14?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "How long does the laser marking take on cm6?", {"refuse": True}),
    ("refuse", "What torque value is the prv1 bonnet tightened to?", {"refuse": True}),
    ("refuse", "What's the total cycle time of a cm15?", {"refuse": True}),
    ("refuse", "Which workstation does the cm2 press-fit run at?", {"refuse": True}),
    ("refuse", "Who is the responsible operator for prv1 on the night shift?", {"refuse": True}),
    ("refuse", "What air pressure do we set for the air blow on cm7?", {"refuse": True}),
    ("refuse", "How many seconds does the soldering take on cm16?", {"refuse": True}),
    ("refuse", "What's the takt time target for cm3?", {"refuse": True}),
]

out = Path(__file__).with_name("questions.jsonl")
with out.open("w") as f:
    for cat, q, e in Q:
        f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
print(len(Q), "questions")
