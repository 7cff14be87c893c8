"""Write questions.jsonl for the blind119 held-out set (written blind; expectations from the documents / kb show)."""
import json
from pathlib import Path


def w(name: str) -> str:
    return rf"\b{name}\b"


def using(yes, no=()):
    """Pattern: every product in `yes` named as a whole word, none of `no`."""
    head = "^" + "".join(rf"(?![\s\S]*\b{n}\b)" for n in no)
    return head + "".join(rf"(?=[\s\S]*\b{y}\b)" for y in yes)


Q = [
    # first_last (6)
    ("first_last", "What's the very first thing you do when building connector cm4?", {"all": ["Laser marking"]}),
    ("first_last", "cm16 - which operation starts the whole process?", {"pattern": r"break[- ]?off"}),
    ("first_last", "Which step closes out the cm13 sequence?", {"all": ["Withstand voltage test"]}),
    ("first_last", "On the relief valve cn9, what's the last job before it's done?", {"all": ["lock nut"]}),
    ("first_last", "How does cn14 begin - what's step one?", {"all": ["Install spring"]}),
    ("first_last", "what do they finish the cn7 check valve with", {"all": ["valve sleeve"]}),
    # product_tools (5)
    ("product_tools", "List every tool I need to have at the station for cn1.",
     {"all": ["O-ring tool", "general tool", "thread tightening tool", "O-ring installation tool"]}),
    ("product_tools", "What tools and equipment show up anywhere in the cm16 process?",
     {"all": ["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"]}),
    ("product_tools", "Which tools does cn14 call for?", {"all": ["general tool", "pressing tool"]}),
    ("product_tools", "I'm setting up for cm17 - what gauges and test gear will I need?",
     {"all": ["go/no-go gauge", "test fixture", "DP series"]}),
    ("product_tools", "Give me the full tool list for connector cm14.",
     {"all": ["electric screwdriver", "wrench", "withstand voltage fixture"]}),
    # product_parts (4)
    ("product_parts", "Which part numbers go into check valve cn1?",
     {"ids": ["p175", "p111", "p113", "p109", "p115", "p167"]}),
    ("product_parts", "Can you give me the bill of materials for cm13, part numbers only?",
     {"ids": ["p12", "p56", "p2", "p84"]}),
    ("product_parts", "What components does cn18 use?", {"ids": ["p94", "p148", "p92", "p95", "p100", "p146"]}),
    ("product_parts", "All the parts for the relief valve cn10, please.",
     {"ids": ["p176", "p138", "p166", "p145", "p181", "p140", "p142", "p139", "p141", "p143", "p144", "p162", "p157"]}),
    # before_after (7)
    ("before_after", "On cn1, once the valve core is in, what's the next operation?",
     {"all": ["Install spring"], "none": ["Pre-tighten", "Apply torque"]}),
    ("before_after", "What has to be finished on cm1 before the screws get tightened?",
     {"all": ["Install socket part", "Install insulator", "wire pressing frame", "locking plate", "Install button",
              "Install insulation plate"], "none": ["air blow"]}),
    ("before_after", "cm14: what comes straight after the snap-fit?",
     {"all": ["Install fastener"], "none": ["guide pin", "electronic oil"]}),
    ("before_after", "After the CCD inspection on cm15, what steps are still left?",
     {"all": ["plug TPA insulator", "air blow"], "none": ["positioning claw", "Laser marking"]}),
    ("before_after", "Which step comes right before the high-pressure air blow on cm5?",
     {"all": ["Laser marking"], "none": ["Install socket part"]}),
    ("before_after", "Is the laser marking on cm2 done before the press-fit?", {"yes": False}),
    ("before_after", "On cn10, does the connecting rod get fitted before the torque is applied?", {"yes": True}),
    # times (7) - the documents give no times
    ("times", "How long does step 3 of cm1 take?", {"refuse": True}),
    ("times", "What's the total assembly time for the cn9 relief valve?", {"refuse": True}),
    ("times", "How many seconds does the laser marking on cm4 take?", {"refuse": True}),
    ("times", "What's the cycle time of the snap-fit on cm10?", {"refuse": True}),
    ("times", "Roughly how long do all the O-ring steps on cn18 take together?", {"refuse": True}),
    ("times", "What's the takt time for building cn14?", {"refuse": True}),
    ("times", "how long is the soldering step on cm16 in minutes", {"refuse": True}),
    # counts (6)
    ("counts", "How many steps are in the cm16 process?", {"pattern": r"\b28\b"}),
    ("counts", "How many operations does cn9 have in total?", {"pattern": r"\b10\b"}),
    ("counts", "How many positioning springs go into cm12?", {"pattern": r"\b14\b"}),
    ("counts", "Number of threaded open socket parts on cm14?", {"pattern": r"\b12\b"}),
    ("counts", "How many set screws does cn10 take?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "how many positioning claws are fitted on cm15", {"pattern": r"\b3\b|\bthree\b"}),
    # products_using (6)
    ("products_using", "Which valves use O-ring p175?",
     {"pattern": using(["cn1", "cn9", "cn11", "cn12", "cn13", "cn16"], ["cn2", "cn17", "cn19"])}),
    ("products_using", "Which products is the electric screwdriver used on?",
     {"pattern": using(["cm1", "cm13", "cm14"], ["cm16", "cm18"])}),
    ("products_using", "Which connectors need the foolproof positioning post p68?",
     {"pattern": using(["cm7", "cm10", "cm11"], ["cm6", "cm12"])}),
    ("products_using", "What products use the pressing tool?",
     {"pattern": using(["cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"], ["cn1", "cn9"])}),
    ("products_using", "Is the conical spring p122 shared between products? Which ones?",
     {"pattern": using(["cn5", "cn8"], ["cn6", "cn7"])}),
    ("products_using", "Which connectors get screws p84?", {"pattern": using(["cm13", "cm14"], ["cm1"])}),
    # loose_step (6)
    ("loose_step", "On cm14 there's a step where the part gets dunked in oil - what oil is that, part number?",
     {"pattern": r"\bp83\b"}),
    ("loose_step", "For cn10, what's the part number of the little pin that gets pushed through the connecting rod's side hole?",
     {"pattern": r"\bp162\b"}),
    ("loose_step", "What tool do they use to put the screws and hex nuts on cm13?", {"all": ["electric screwdriver"]}),
    ("loose_step", "cn5: the bit where the threaded plug gets pressed home - which step number is that?",
     {"pattern": r"\b3\b|third"}),
    ("loose_step", "On cm9, the step with the flat rivet punch - what machine is the punch used on?",
     {"all": ["hand press"]}),
    ("loose_step", "In cn9, when the retaining ring goes into the groove, what tool is used?",
     {"all": ["O-ring installation tool"]}),
    # part_ref (5)
    ("part_ref", "what is p17 for", {"all": ["screw"], "pattern": r"\bcm1\b|install screws"}),
    ("part_ref", "What's p159?", {"all": ["valve body"]}),
    ("part_ref", "How many of p157 are needed?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p85 - what is that and where is it used?", {"all": ["CCD"], "pattern": w("cm15")}),
    ("part_ref", "Which product is part p97 in, and what is it?", {"all": ["lock nut"], "pattern": w("cn9")}),
    # refuse (8)
    ("refuse", "What torque value do they apply on cn1 during the torque step?", {"refuse": True}),
    ("refuse", "Who supplies the O-rings for cn2?", {"refuse": True}),
    ("refuse", "What's the hourly output of the cm3 line?", {"refuse": True}),
    ("refuse", "What material is the valve housing of cn11 made of?", {"refuse": True}),
    ("refuse", "What steps are in connector cm20?", {"refuse": True}),
    ("refuse", "How much does it cost to build one cn9 relief valve?", {"refuse": True}),
    ("refuse", "What cleanroom class does cm8 have to be built in?", {"refuse": True}),
    ("refuse", "How heavy is a finished cm15 connector?", {"refuse": True}),
]

out = Path(__file__).with_name("questions.jsonl")
with out.open("w") as f:
    for cat, q, e in Q:
        f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
print(len(Q), "questions ->", out)
