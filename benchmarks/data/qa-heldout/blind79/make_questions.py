"""Write questions.jsonl for held-out set blind79 (written blind; expectations from the documents and `kb show`)."""
import json
from pathlib import Path


def allp(*ids):
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last (connectors: document order)
    ("first_last", "On connector cm13, what's the very last thing done to it?", {"all": ["Withstand voltage"]}),
    ("first_last", "cm16 - which operation starts the whole job?", {"all": ["Break off"]}),
    ("first_last", "I'm setting up the cm19 station. What's step one?", {"all": ["carrier tape"]}),
    ("first_last", "what do we begin with on cm2", {"all": ["Install contact"]}),
    ("first_last", "Final operation for the cm14 connector, please.", {"all": ["Withstand voltage"]}),
    ("first_last", "For cm1, which step comes first in the process?", {"all": ["Install socket part"]}),
    # product_tools
    ("product_tools", "We're kitting the prv1 cell. Which tools does the whole valve assembly need?",
     {"all": ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]}),
    ("product_tools", "What equipment do I need at hand for cm13?", {"all": ["electric screwdriver", "withstand voltage fixture"]}),
    ("product_tools", "List the tooling used across the cm7 process.", {"all": ["foolproof positioning post", "foolproof base", "claw check"]}),
    ("product_tools", "cm8: which tools and fixtures come into it?", {"all": ["pneumatic press", "inspection plate"]}),
    ("product_tools", "Tools for building cm14, all of them?", {"all": ["electric screwdriver", "wrench", "withstand voltage fixture"]}),
    # product_parts
    ("product_parts", "Give me every part that goes into the pressure reducing valve prv1.",
     {"ids": [f"p{n}" for n in range(201, 213)]}),
    ("product_parts", "Which parts make up connector cm3? Leave the inspection tooling out.", {"ids": ["p35", "p32", "p51", "p44"]}),
    ("product_parts", "Part numbers I need to stock for cm6 (parts only, not the check tooling)?", {"ids": ["p27", "p47", "p58"]}),
    ("product_parts", "what components are in the cm13 build", {"ids": ["p12", "p56", "p2", "p84"]}),
    # before_after
    ("before_after", "On prv1, what has to be finished directly before op 50, the spring assembly?",
     {"all": ["Install diaphragm", "Install spring seat"], "none": ["Pre-tighten bonnet", "Apply torque"]}),
    ("before_after", "Once the stem assembly is in the valve body (prv1), what's the next operation?",
     {"all": ["Tighten lock nut"], "none": ["Press-fit guide bushing", "Insert valve stem"]}),
    ("before_after", "Before anyone tightens the lock nut on prv1, which operations must be done, going all the way back?",
     {"all": ["Install stem assembly", "Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"],
      "none": ["Install seat O-ring", "Press-fit valve seat", "Apply torque", "Pre-tighten bonnet"]}),
    ("before_after", "prv1: which operations are waiting on the spring assembly step and can only start after it?",
     {"all": ["Pre-tighten bonnet", "Apply torque"], "none": ["Tighten lock nut", "Install diaphragm"]}),
    ("before_after", "After the CCD inspection on cm15, what comes next?", {"all": ["TPA"], "none": ["Laser marking"]}),
    ("before_after", "In the cm4 sequence, which step sits right before the withstand voltage test?", {"all": ["Continuity"]}),
    ("before_after", "cm14: the parts come out of the electronic oil - then what do we do?", {"all": ["Install socket part"]}),
    # times (prv1 only; seconds as stored)
    ("times", "How long is op 90 on the reducing valve?", {"pattern": r"\b138\b|2 min\w* 18"}),
    ("times", "prv1 - time allowed for pressing the guide bushing into the body?", {"pattern": r"\b102\b"}),
    ("times", "What's the total assembly time for prv1 if you add up every operation?", {"pattern": r"\b1,?135\b"}),
    ("times", "Operation 110 on prv1, how many seconds?", {"pattern": r"\b147\b"}),
    ("times", "Our operator says the seat O-ring takes forever. What's the standard time for fitting it on prv1?",
     {"pattern": r"\b124\b|2 min\w* 4\b"}),
    ("times", "step 7 of prv1, duration?", {"pattern": r"\b78\b"}),
    ("times", "How much time is planned for putting the spring seat on the pressure spring (prv1)?", {"pattern": r"\b94\b"}),
    # counts
    ("counts", "How many operations are in the prv1 work instruction?", {"pattern": r"\b12\b"}),
    ("counts", "How many steps does cm16 have?", {"pattern": r"\b28\b"}),
    ("counts", "cm19 is a long one - how many steps is it in total?", {"pattern": r"\b23\b"}),
    ("counts", "How many different tools does prv1 use?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many positioning springs go into one cm7?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "On cm13, how many threaded pins get fitted into the insulation plate?", {"pattern": r"\b12\b|\btwelve\b"}),
    # products_using
    ("products_using", "Which connectors need the electric screwdriver?", {"pattern": allp("cm1", "cm13", "cm14")}),
    ("products_using", "Where is p44 used?", {"pattern": allp("cm1", "cm2", "cm3")}),
    ("products_using", "We have one foolproof base p67 left. Which products call for it?", {"pattern": allp("cm7", "cm10", "cm11")}),
    ("products_using", "The M2x16 pan head screws p84 - which connectors use them?", {"pattern": allp("cm13", "cm14")}),
    ("products_using", "which products are checked with inspection plate p63", {"pattern": allp("cm8", "cm9")}),
    ("products_using", "Who uses the thread tightening tool?", {"pattern": r"\bprv1\b"}),
    # loose_step
    ("loose_step", "prv1: which tool is used where the valve seat gets pushed into the body?", {"all": ["pressing tool"]}),
    ("loose_step", "On the valve, when the stem goes into the core, which part numbers are involved?", {"ids": ["p209", "p210"]}),
    ("loose_step", "What's the op number for screwing on the lock nut in prv1?", {"pattern": r"\b120\b"}),
    ("loose_step", "On prv1, what must happen right before the diaphragm is put on?", {"all": ["Tighten lock nut"]}),
    ("loose_step", "cm14, when the guide pins go in - what tooling do they use?", {"all": ["wrench", "positioning plate"]}),
    ("loose_step", "For cm1, the bit where the screws get tightened: which screw part number is it?", {"pattern": r"\bp17\b"}),
    # part_ref
    ("part_ref", "what is p17 for?", {"pattern": r"screw"}),
    ("part_ref", "What's p211?", {"all": ["guide bushing"]}),
    ("part_ref", "Someone left a drum labelled p83 at the line. What is it used for?", {"all": ["electronic oil"]}),
    ("part_ref", "How many of part p26 does cm12 take?", {"pattern": r"\b14\b|\bfourteen\b"}),
    ("part_ref", "p28 - how many of those per cm15?", {"pattern": r"\b3\b|\bthree\b"}),
    # refuse (the documents give no answer; no part ID in the question)
    ("refuse", "How long does the laser marking take on cm4?", {"refuse": True}),
    ("refuse", "What's the total cycle time of cm16?", {"refuse": True}),
    ("refuse", "How many seconds is the snap-fit on cm10?", {"refuse": True}),
    ("refuse", "What torque value is the bonnet tightened to on prv1?", {"refuse": True}),
    ("refuse", "Who supplies the O-rings for the reducing valve?", {"refuse": True}),
    ("refuse", "How many operators does the cm19 line need?", {"refuse": True}),
    ("refuse", "What test voltage is used in the withstand voltage test on cm13?", {"refuse": True}),
    ("refuse", "What air pressure should the high-pressure air blow on cm7 run at?", {"refuse": True}),
]

out = Path(__file__).with_name("questions.jsonl")
with out.open("w", encoding="utf-8") as f:
    for cat, q, e in Q:
        f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
print(len(Q), "questions ->", out)
