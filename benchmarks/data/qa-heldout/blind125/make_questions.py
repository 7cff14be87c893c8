"""Write questions.jsonl for held-out set blind125 (written blind against docs/data_connector.txt)."""
import json
from pathlib import Path


def prods(*want, avoid=()):
    """Whole-word pattern: every product in want is named (cm1 does not match cm13), none in avoid."""
    look = "".join(rf"(?=.*\b{p}\b)" for p in want) + "".join(rf"(?!.*\b{p}\b)" for p in avoid)
    return {"pattern": "(?s)^" + look}


Q = [
    # first_last
    ("first_last", "What's the very last thing done on a cm13?", {"all": ["withstand voltage"]}),
    ("first_last", "cm16 - what do we start with?", {"all": ["break off"]}),
    ("first_last", "First op on the cm19 line?", {"all": ["carrier tape"]}),
    ("first_last", "what operation opens the cm1 routing", {"all": ["socket part"]}),
    ("first_last", "Which step finishes off the cm14 connector?", {"all": ["withstand voltage"]}),
    ("first_last", "On cm5, what's the final job before it leaves?", {"all": ["air blow"]}),
    # product_tools
    ("product_tools", "What tools and fixtures do I need to set out for cm8?", {"all": ["pneumatic press", "inspection plate"]}),
    ("product_tools", "Which tooling does a cm10 need, all of it?", {"all": ["foolproof positioning post", "foolproof base", "claw check"]}),
    ("product_tools", "list every tool used building cm14", {"all": ["screwdriver", "wrench", "withstand voltage fixture"]}),
    ("product_tools", "For cm17, what gauges and test kit get used?", {"all": ["go/no-go", "test fixture", "DP series"]}),
    ("product_tools", "what equipment does the cm4 go through, tools-wise?", {"all": ["press", "continuity tester", "round hole inspection plate"]}),
    # product_parts (tooling left out in the question itself)
    ("product_parts", "Which part numbers end up in a cm13?", {"ids": ["p12", "p56", "p2", "p84"]}),
    ("product_parts", "Give me the part numbers that actually get built into cm3 - leave out the inspection plate.", {"ids": ["p35", "p32", "p51", "p44"]}),
    ("product_parts", "cm7 bill of parts please, just the components, not the fixtures or check tooling", {"ids": ["p29", "p8", "p13"]}),
    ("product_parts", "What components go into cm12? Not the claw check tooling, only what stays in the connector.", {"ids": ["p26", "p50", "p42"]}),
    # before_after (document order; the KB chains the steps)
    ("before_after", "On cm7, what comes right after the snap-fit?", {"all": ["post-snap"], "none": ["laser marking"]}),
    ("before_after", "cm2: what's done immediately before the laser marking?", {"all": ["press-fit"], "none": ["template", "air blow"]}),
    ("before_after", "Before the guide pins go into cm14, what all has to be done already?",
     {"all": ["laser marking", "oil", "socket part", "snap-fit", "fastener"], "none": ["air blow", "withstand"]}),
    ("before_after", "cm15 - once the CCD check is done, what's next?", {"all": ["TPA"], "none": ["laser marking"]}),
    ("before_after", "Is the cm2 laser marking done before the contacts get pressed in?", {"yes": False}),
    ("before_after", "After the screws are in on cm13, what's still left to do?",
     {"all": ["air blow", "withstand voltage"], "none": ["snap-fit", "laser marking"]}),
    ("before_after", "what step on cm4 comes just ahead of the continuity test", {"all": ["positioning plate"], "none": ["withstand", "air blow"]}),
    # times: the document gives no step times at all -> refusals
    ("times", "How long does the snap-fit take on cm7?", {"refuse": True}),
    ("times", "What's the total cycle time to build one cm1?", {"refuse": True}),
    ("times", "How many seconds is the laser marking at the start of cm4?", {"refuse": True}),
    ("times", "how long is step 3 on cm14", {"refuse": True}),
    ("times", "Start to finish, how many minutes does a cm16 take?", {"refuse": True}),
    ("times", "cm8, the press bit - how long does that take?", {"refuse": True}),
    ("times", "What time do the two claw checks on cm11 add up to?", {"refuse": True}),
    # counts
    ("counts", "How many steps in the cm16 process?", {"pattern": r"\b(28|twenty-eight)\b"}),
    ("counts", "how many operations does cm18 have", {"pattern": r"\b(22|twenty-two)\b"}),
    ("counts", "How many positioning springs go into a cm12?", {"pattern": r"\b(14|fourteen)\b"}),
    ("counts", "Total positioning springs in one cm6, both spring steps together?", {"pattern": r"(?<!holes 1 and )\b(4|four)\b"}),
    ("counts", "how many threaded pins does cm13 take", {"pattern": r"\b(12|twelve)\b"}),
    ("counts", "cm15 - how many positioning claws get fitted?", {"pattern": r"\b(3|three)\b"}),
    # products_using
    ("products_using", "Which connectors use claw check tooling?", prods("cm6", "cm7", "cm10", "cm11", "cm12")),
    ("products_using", "Which products need the electric screwdriver?", prods("cm1", "cm13", "cm14")),
    ("products_using", "where is p44 used?", prods("cm1", "cm2", "cm3")),
    ("products_using", "Which connectors go on the foolproof base p67?", prods("cm7", "cm10", "cm11")),
    ("products_using", "what products are checked with inspection plate p63", prods("cm8", "cm9")),
    ("products_using", "Which connectors need a hand press somewhere in the process?", prods("cm9", "cm16", "cm18", "cm19")),
    # loose_step
    ("loose_step", "On cm14, what's the oil they dip it in - which part number?", {"pattern": r"\bp83\b"}),
    ("loose_step", "cm7, the check after it's snapped together - which tooling do I grab?", {"pattern": r"\bp59\b", "none": ["p64", "p73", "p76"]}),
    ("loose_step", "cm19, where the tubes get shrunk - what temperature is the equipment set to?", {"pattern": r"\b290\b"}),
    ("loose_step", "When the wires get tinned on cm16, how hot?", {"pattern": r"\b420\b"}),
    ("loose_step", "On cm9, the press bit - what punch do we use?", {"all": ["rivet"], "pattern": r"\bp13\b"}),
    ("loose_step", "cm2 marking: how tall do the characters have to be?", {"pattern": r"1\.8"}),
    # part_ref
    ("part_ref", "what is p17 for", {"all": ["screw"], "pattern": r"\bcm1\b"}),
    ("part_ref", "How many of p72 go into cm14?", {"all": ["guide pin"], "pattern": r"\b(2|two)\b"}),
    ("part_ref", "What's p2?", {"all": ["wire pressing frame", "insulation plate"]}),
    ("part_ref", "p84 - what is it and which connectors is it on?", {"all": ["pan head"], **prods("cm13", "cm14")}),
    ("part_ref", "how many p29 springs does a cm7 take", {"pattern": r"\b(6|six)\b"}),
    # refuse (no part ID in the question)
    ("refuse", "What torque do the screws on cm1 get tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the rectangular insulators?", {"refuse": True}),
    ("refuse", "What test voltage is used on the cm13 withstand voltage test?", {"refuse": True}),
    ("refuse", "How many cm7 do we build per shift?", {"refuse": True}),
    ("refuse", "What air pressure for the blow-off on cm3?", {"refuse": True}),
    ("refuse", "What are the steps for connector cm20?", {"refuse": True}),
    ("refuse", "What does one cm4 cost us?", {"refuse": True}),
    ("refuse", "What laser power is set for the marking on cm9?", {"refuse": True}),
]

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    with out.open("w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q), "questions ->", out)
