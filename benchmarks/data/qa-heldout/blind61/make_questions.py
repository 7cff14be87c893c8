"""Writes questions.jsonl for held-out set blind61 (written blind; expectations from the documents and `kb show`)."""
import json
from pathlib import Path


def both(*prods):
    """Whole-word pattern: every product named (cm1 does not match cm13)."""
    return "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in prods)


Q = [
    # first_last (connectors: document order)
    ("first_last", "On cm13, what's the very last thing done?", {"all": ["Withstand voltage test"]}),
    ("first_last", "what does the cm16 process start with", {"all": ["Break off"]}),
    ("first_last", "Which operation opens the routing for connector cm19?", {"all": ["break-off"]}),
    ("first_last", "cm14: which operation wraps the process up?", {"all": ["Withstand voltage"]}),
    ("first_last", "What is the first step when building cm1?", {"all": ["Install socket part"]}),
    ("first_last", "For cm5 what do the operators do first?", {"all": ["socket part"]}),
    # product_tools
    ("product_tools", "Which tools do I have to stage at the station for the pressure reducing valve prv1?",
     {"all": ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]}),
    ("product_tools", "what equipment is needed to build cm13", {"all": ["electric screwdriver", "withstand voltage fixture"]}),
    ("product_tools", "List the gauges and test gear used on connector cm17.",
     {"all": ["go/no-go", "test fixture", "DP series"]}),
    ("product_tools", "Give me all the tools the cm16 connector needs, presses and soldering kit included.",
     {"all": ["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"]}),
    ("product_tools", "What tooling does cm18 call for across its steps?",
     {"all": ["feeler gauge", "pneumatic press", "hand press", "continuity tester"]}),
    # product_parts
    ("product_parts", "Which part numbers make up prv1?",
     {"ids": [f"p{n}" for n in range(201, 213)]}),
    ("product_parts", "what parts go into cm13", {"ids": ["p12", "p56", "p2", "p84"]}),
    ("product_parts", "List every part number that appears in the cm1 assembly process.",
     {"ids": ["p44", "p76", "p23", "p54", "p55", "p2", "p30", "p53", "p46", "p65", "p17"]}),
    ("product_parts", "Which numbered items does the cm3 routing reference?", {"ids": ["p35", "p32", "p51", "p44", "p60"]}),
    # before_after (prv1 precedence; one connector in document order)
    ("before_after", "On prv1, what has to be finished right before the spring assembly goes in?",
     {"all": ["diaphragm", "spring seat"], "none": ["Pre-tighten", "Apply torque"]}),
    ("before_after", "What can we do on prv1 straight after installing the spring assembly?",
     {"all": ["Pre-tighten bonnet", "Apply torque"], "none": ["lock nut"]}),
    ("before_after", "prv1: which operations feed directly into installing the stem assembly?",
     {"all": ["Insert valve stem", "guide bushing"], "none": ["diaphragm", "Tighten lock nut"]}),
    ("before_after", "Everything that must already be done on prv1 before the diaphragm can be placed?",
     {"all": ["lock nut", "stem assembly", "Insert valve stem", "stem O-ring", "guide bushing"],
      "none": ["seat O-ring", "spring seat", "Press-fit valve seat"]}),
    ("before_after", "Once the O-ring is in the valve seat groove on prv1, what's next?", {"all": ["Press-fit valve seat"]}),
    ("before_after", "Does pre-tightening the bonnet on prv1 have to wait for the diaphragm to go in?", {"yes": True}),
    ("before_after", "In cm7, which check comes right after the snap-fit?", {"all": ["Post-snap claw check"]}),
    # times (prv1 only; seconds as stored)
    ("times", "How long does the whole prv1 valve take to assemble?", {"pattern": r"\b1,?135\b"}),
    ("times", "time for inserting the valve stem into the core on prv1?", {"pattern": r"\b138\b"}),
    ("times", "What is the assembly time of operation 50 on prv1?", {"pattern": r"\b72\b"}),
    ("times", "How many seconds does tightening the lock nut take on the pressure reducing valve?", {"pattern": r"\b58\b"}),
    ("times", "prv1 seat O-ring fitting - how long?", {"pattern": r"\b124\b"}),
    ("times", "How much time is budgeted for torquing the bonnet on prv1?", {"pattern": r"\b78\b"}),
    ("times", "how long is step 3 of prv1 (the diaphragm)?", {"pattern": r"\b71\b"}),
    # counts
    ("counts", "How many operations are in the prv1 work instruction?", {"pattern": r"\b12\b|\btwelve\b"}),
    ("counts", "cm16 has how many steps?", {"pattern": r"\b28\b"}),
    ("counts", "Count of steps for connector cm18?", {"pattern": r"\b22\b"}),
    ("counts", "How many steps does it take to assemble cm14?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools are used on prv1?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many threaded pins go into the cm13 insulation plate?", {"pattern": r"\b12\b|\btwelve\b"}),
    # products_using
    ("products_using", "Which connectors need an electric screwdriver?", {"pattern": both("cm1", "cm13", "cm14")}),
    ("products_using", "Where do we use the withstand voltage fixture?", {"pattern": both("cm13", "cm14")}),
    ("products_using", "which products are press-fitted with automation equipment", {"pattern": both("cm2", "cm3")}),
    ("products_using", "Which connectors use the foolproof base when fitting positioning springs?",
     {"pattern": both("cm7", "cm10", "cm11")}),
    ("products_using", "What products use the stainless steel pan head screws?", {"pattern": both("cm13", "cm14")}),
    ("products_using", "Which connectors get a hand press somewhere in their process?",
     {"pattern": both("cm9", "cm16", "cm18", "cm19")}),
    # loose_step
    ("loose_step", "On prv1, what tool do I grab for the bit where the bushing gets pushed into the body?",
     {"all": ["pressing tool"]}),
    ("loose_step", "which op number is the one where the O-ring goes on the stem in prv1",
     {"pattern": r"\b80\b|stem O-ring"}),
    ("loose_step", "cm14 - what's the step called where the part gets dunked in oil?", {"all": ["Immerse"]}),
    ("loose_step", "For cm19, what temperature is the heat shrink equipment preheated to?", {"pattern": r"\b290\b"}),
    ("loose_step", "In cm18, which feeler gauges are used when checking the gap between the resistor cylinder and the board?",
     {"all": ["0.5 mm", "1.6 mm"]}),
    ("loose_step", "On cm16, how hot is the iron when the stripped wires get tinned?", {"all": ["420"]}),
    # part_ref
    ("part_ref", "what is p17", {"pattern": r"M4|slot screw"}),
    ("part_ref", "How many of part p26 are needed for cm12?", {"pattern": r"\b14\b|\bfourteen\b"}),
    ("part_ref", "Which step on prv1 installs p211?", {"pattern": r"guide bushing|\b100\b"}),
    ("part_ref", "What's p83 used for?", {"all": ["electronic oil"]}),
    ("part_ref", "how many p28 go into cm15", {"pattern": r"\b3\b|\bthree\b"}),
    # refuse (nothing in the documents answers these)
    ("refuse", "How long does laser marking take on cm4?", {"refuse": True}),
    ("refuse", "What's the total assembly time for cm16?", {"refuse": True}),
    ("refuse", "What torque value is the bonnet tightened to on prv1?", {"refuse": True}),
    ("refuse", "Who supplies the valve body for prv1?", {"refuse": True}),
    ("refuse", "How much does a cm13 connector cost to build?", {"refuse": True}),
    ("refuse", "What test voltage is applied in the cm14 withstand voltage test?", {"refuse": True}),
    ("refuse", "How many operators staff the cm19 line?", {"refuse": True}),
    ("refuse", "How many seconds does the screw tightening on cm1 take?", {"refuse": True}),
]

out = Path(__file__).with_name("questions.jsonl")
with out.open("w") as f:
    for cat, q, e in Q:
        f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
print(len(Q), "questions ->", out)
