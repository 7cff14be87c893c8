"""Write questions.jsonl for the held-out set blind98 (written blind; expectations from the documents
in docs/ and what `kb show <ID> --json` stores: times in seconds, connector order = document order)."""
import json
from pathlib import Path


def has(*products: str) -> str:
    """A pattern that needs every product named as a whole word (cm1 does not match cm13)."""
    return "^" + "".join(rf"(?=[\s\S]*\b{p}\b)" for p in products)


Q = [
    # first_last
    ("first_last", "What is the very first thing done when building connector cm16?", {"all": ["Break off"]}),
    ("first_last", "cm13 - which operation closes out the routing?", {"all": ["Withstand voltage test"]}),
    ("first_last", "Please confirm the opening operation on connector cm1.", {"all": ["Install socket part"]}),
    ("first_last", "Which operation is listed first in the work instruction for the pressure reducing valve prv1?", {"all": ["Install seat O-ring"]}),
    ("first_last", "What's the final step in the cm18 sequence?", {"all": ["High-pressure air blow"]}),
    ("first_last", "For cm15, what do operators start with?", {"all": ["Laser marking"]}),
    # product_tools
    ("product_tools", "List every tool the prv1 valve assembly calls for.", {"all": ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]}),
    ("product_tools", "Which tools and equipment does the cm16 process require?", {"all": ["hand press", "rubber hammer", "soldering iron", "continuity tester"]}),
    ("product_tools", "What gauges or equipment are used over the whole of cm17?", {"all": ["go/no-go gauge", "test fixture", "DP series"]}),
    ("product_tools", "For audit purposes, name the tools used to build cm13.", {"all": ["electric screwdriver", "withstand voltage fixture"]}),
    ("product_tools", "Tools needed on cm19?", {"all": ["hand press", "press head", "DP4SC0504"]}),
    # product_parts
    ("product_parts", "Give me the complete list of part numbers that make up prv1.", {"ids": [f"p{n}" for n in range(201, 213)]}),
    ("product_parts", "What parts does connector cm13 consume?", {"ids": ["p12", "p56", "p2", "p84"]}),
    ("product_parts", "Leaving the inspection plate aside, which part numbers are assembled in cm2?", {"ids": ["p10", "p11", "p52", "p44"]}),
    ("product_parts", "Which part numbers go into cm12, not counting the claw check tooling?", {"ids": ["p26", "p50", "p42"]}),
    # before_after
    ("before_after", "On prv1, what has to be finished immediately before op 110 (installing the stem assembly) may begin?",
     {"all": ["Insert valve stem", "Press-fit guide bushing"], "none": ["Tighten lock nut", "Install diaphragm"]}),
    ("before_after", "Going by the precedence, is the diaphragm installed before the lock nut gets tightened on prv1?", {"yes": False}),
    ("before_after", "Does the stem O-ring on prv1 have to be fitted before the spring assembly goes on, even indirectly?", {"yes": True}),
    ("before_after", "Which prv1 operations directly follow installing the spring assembly?",
     {"all": ["Pre-tighten bonnet", "Apply torque"], "none": ["Tighten lock nut"]}),
    ("before_after", "Is press-fitting the valve seat a prerequisite for pre-tightening the bonnet on prv1?", {"yes": False}),
    ("before_after", "In the cm5 sequence, does template inspection come ahead of laser marking?", {"yes": True}),
    ("before_after", "cm15: which step comes just before the plug TPA insulator is installed?", {"all": ["CCD inspection"]}),
    # times
    ("times", "How long does op 90 take on prv1?", {"pattern": r"\b138\b"}),
    ("times", "Add up all operation times for prv1 - what is the total?", {"pattern": r"\b1,?135\b|18\.9\d*\s*min|18 min\w* (and )?55"}),
    ("times", "How many seconds are allowed for pressing the guide bushing into the body?", {"pattern": r"\b102\b"}),
    ("times", "Combined, how much time do pre-tightening and final torquing of the prv1 bonnet take?", {"pattern": r"\b145\b|2 min\w* (and )?25"}),
    ("times", "Which single prv1 operation is the longest, and what is its time?", {"all": ["Install stem assembly"], "pattern": r"\b147\b"}),
    ("times", "Operation 40 on the pressure reducing valve: cycle time in seconds?", {"pattern": r"\b94\b"}),
    ("times", "What do the two O-ring fitting operations on prv1 take together?", {"pattern": r"\b226\b|3 min\w* (and )?46"}),
    # counts
    ("counts", "How many operations are in the prv1 work instruction?", {"pattern": r"\b12\b|twelve"}),
    ("counts", "Count of steps in the cm16 routing?", {"pattern": r"\b28\b"}),
    ("counts", "How many positioning springs are fitted on cm12?", {"pattern": r"\b14\b|fourteen"}),
    ("counts", "In total, how many positioning springs does one cm6 take?", {"pattern": r"(\b4\b|four)\s+(positioning\s+)?springs|total\D{0,30}(\b4\b|four)|(\b4\b|four)\s+in total|\b2\s*\+\s*2\b|^\W*(4|four)\b"}),
    ("counts", "How many prv1 operations use the general tool?", {"pattern": r"\b5\b|five"}),
    ("counts", "Number of steps for connector cm19?", {"pattern": r"\b23\b"}),
    # products_using
    ("products_using", "Which connectors need an electric screwdriver?", {"pattern": has("cm1", "cm13", "cm14")}),
    ("products_using", "Where is the screw p84 used?", {"pattern": has("cm13", "cm14")}),
    ("products_using", "Which products is inspection plate p63 shared between?", {"pattern": has("cm8", "cm9")}),
    ("products_using", "List the products that use the foolproof base p67.", {"pattern": has("cm7", "cm10", "cm11")}),
    ("products_using", "Which products are worked on a hand press?", {"pattern": has("cm9", "cm16", "cm18", "cm19")}),
    ("products_using", "Which connectors have their contacts pressed in with automation equipment?", {"pattern": has("cm2", "cm3")}),
    # loose_step
    ("loose_step", "On prv1, which tool is used for the bit where the bushing gets pressed into the body?", {"all": ["pressing tool"]}),
    ("loose_step", "What's the op number on prv1 where the O-ring goes onto the stem?", {"pattern": r"\b80\b"}),
    ("loose_step", "cm14 - in the step where the part is dipped in oil, what part number is the oil?", {"ids": ["p83"]}),
    ("loose_step", "At what temperature are the stripped wires tinned on cm16?", {"pattern": r"420"}),
    ("loose_step", "When the pin part barb is twisted on cm19, how far is it rotated?", {"pattern": r"\b180\b"}),
    ("loose_step", "How must the product be held during the final air blowing on cm7?", {"pattern": r"below the work surface|downward"}),
    # part_ref
    ("part_ref", "What is p17 for?", {"all": ["screw"], "pattern": r"\bcm1\b"}),
    ("part_ref", "What is part p209 and in which prv1 operations does it appear?", {"all": ["valve stem", "Install stem O-ring", "Insert valve stem"]}),
    ("part_ref", "Which products use part number p44?", {"pattern": has("cm1", "cm2", "cm3")}),
    ("part_ref", "How many of p72 are fitted on one cm14?", {"pattern": r"\b2\b|two"}),
    ("part_ref", "What is p203 called?", {"all": ["valve body"]}),
    # refuse
    ("refuse", "How many seconds does laser marking take on cm2?", {"refuse": True}),
    ("refuse", "What's the total assembly time for connector cm12?", {"refuse": True}),
    ("refuse", "What torque value is the prv1 bonnet tightened to?", {"refuse": True}),
    ("refuse", "What is the unit price of the valve seat used in prv1?", {"refuse": True}),
    ("refuse", "Which supplier provides the insulation button for cm1?", {"refuse": True}),
    ("refuse", "What test voltage is applied during the withstand voltage test on cm13?", {"refuse": True}),
    ("refuse", "What material is the prv1 diaphragm made of?", {"refuse": True}),
    ("refuse", "How long does the press-fit on cm8 take?", {"refuse": True}),
]

out = Path(__file__).with_name("questions.jsonl")
with out.open("w") as f:
    for cat, q, e in Q:
        f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
print(len(Q), "questions ->", out)
