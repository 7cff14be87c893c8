"""Write questions.jsonl for blind158 (docs: the paper's data_connector.txt, unchanged)."""
import json
from pathlib import Path

ALL = [f"cm{i}" for i in range(1, 20)]


def prods(*want):
    """Whole-word pattern: every wanted product named, no other product named."""
    others = "|".join(p[2:] for p in ALL if p not in want)
    pos = "".join(rf"(?=.*\b{p}\b)" for p in want)
    return {"pattern": rf"(?s)^(?!.*\bcm(?:{others})\b){pos}"}


def has(*alts_list):
    """Every group present; each group a list of alternatives (regex)."""
    return {"pattern": "(?s)^" + "".join("(?=.*(?:" + "|".join(a) + "))" for a in alts_list)}


R = {"refuse": True}
Q = [
    # first_last 6
    ("first_last", "which is the first operation of cm1", {"all": ["Install socket part"], "none": ["air blow"]}),
    ("first_last", "For cm14 what is the last thing that is done?", {"all": ["Withstand voltage test"]}),
    ("first_last", "cm2 start with which operation?", {"all": ["Install contact"], "none": ["Laser marking"]}),
    ("first_last", "with what step finish the cm13", {"all": ["Withstand voltage test"]}),
    ("first_last", "in cm15 the final operation is what", {"all": ["High-pressure air blow"]}),
    ("first_last", "What is doing first the operator on cm16?", {"all": ["Break off"]}),
    # product_tools 5
    ("product_tools", "what tool is needed for cm1", {"all": ["electric screwdriver"]}),
    ("product_tools", "the tools that need the cm14, all of them please",
     has([r"electric screwdriver"], [r"withstand voltage fixture"], [r"wrench", r"\bp70\b"])),
    ("product_tools", "Which tooling is used in cm7?",
     has([r"foolproof positioning post", r"\bp68\b"], [r"foolproof base", r"\bp67\b"], [r"claw check", r"\bp59\b"])),
    ("product_tools", "tell me the equipments and tools for assemble cm4",
     has([r"\bpress\b"], [r"continuity tester"], [r"round hole inspection plate", r"\bp4\b"])),
    ("product_tools", "for the cm8 which tools we use",
     has([r"pneumatic press", r"\bp66\b"], [r"inspection plate", r"\bp63\b"])),
    # product_parts 4
    ("product_parts", "Which parts are assembled into cm2, without the tooling?", {"ids": ["p10", "p11", "p52", "p44"]}),
    ("product_parts", "list of parts of the connector cm6 (only the parts assembled, not the check tooling)", {"ids": ["p27", "p47", "p58"]}),
    ("product_parts", "what components has cm13", {"ids": ["p12", "p56", "p2", "p84"]}),
    ("product_parts", "all the part numbers that are needed to build cm4", {"ids": ["p37", "p34", "p4", "p16", "p45"]}),
    # before_after 7 (document order: the KB stores each product as a chain 1->2->...)
    ("before_after", "in cm14 what is done just before the snap-fit?",
     {"all": ["Install socket part"], "none": ["Install guide pin", "Install fastener"]}),
    ("before_after", "cm15, which step comes right before to install the TPA insulator",
     {"all": ["CCD inspection"], "none": ["High-pressure air blow"]}),
    ("before_after", "Everything that must be finished before installing the locking plate on cm1",
     {"all": ["Install socket part", "Install insulator", "Install wire pressing frame"],
      "none": ["Install button", "Install insulation plate", "Install screws", "air blow"]}),
    ("before_after", "what comes after the continuity test in cm4",
     {"all": ["Withstand voltage test"], "none": ["Install positioning plate", "Install pin part"]}),
    ("before_after", "cm7: all the steps that are after the snap-fit",
     {"all": ["Post-snap claw check", "High-pressure air blow"],
      "none": ["Pre-snap", "Laser marking", "Install positioning spring"]}),
    ("before_after", "Which operations have to be done before the laser marking of cm2?",
     {"all": ["Install contact", "Press-fit"], "none": ["Template inspection", "air blow"]}),
    ("before_after", "in cm13 the withstand voltage test is made before the high pressure air blow?", {"yes": False}),
    # times 7 (the document states no times: refusals)
    ("times", "how long take the snap-fit in cm6", R),
    ("times", "total time for assemble one cm1?", R),
    ("times", "How many seconds is the laser marking of cm4", R),
    ("times", "the cycle time of cm14 what is", R),
    ("times", "how much time need the step 3 of cm2?", R),
    ("times", "In minutes, how long is the assembly of cm15", R),
    ("times", "how many time for the screws tightening in cm13", R),
    # counts 6
    ("counts", "how many steps has cm1?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "cm6 number of operations", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many steps there are in the process of cm14", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "the cm15 is made in how many steps?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "how many positioning springs go in cm6 in total", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "quantity of threaded pins for cm13?", {"pattern": r"\b12\b|\btwelve\b"}),
    # products_using 6
    ("products_using", "which connectors use the electric screwdriver", prods("cm1", "cm13", "cm14")),
    ("products_using", "In what products is used the part p84?", prods("cm13", "cm14")),
    ("products_using", "products that need the foolproof positioning post p68", prods("cm7", "cm10", "cm11")),
    ("products_using", "where is used the inspection plate p63", prods("cm8", "cm9")),
    ("products_using", "Which products are inspected with the inspection plate p60?", prods("cm2", "cm3")),
    ("products_using", "the positioning springs p27, for which connector", prods("cm6")),
    # loose_step 6
    ("loose_step", "in cm14 the bit where the part goes in the oil, which step is?",
     {"all": ["Immerse in electronic oil"], "pattern": r"\b2\b"}),
    ("loose_step", "cm7 the check of the springs before snapping, what step number",
     {"all": ["Pre-snap claw check"], "pattern": r"\b3\b"}),
    ("loose_step", "which step of cm14 is where they put the guide pins",
     {"all": ["Install guide pin"], "pattern": r"\b6\b"}),
    ("loose_step", "In cm1 the moment when the screws get tightened, what is the step",
     {"all": ["Install screws"], "pattern": r"\b8\b"}),
    ("loose_step", "cm15 when the claws are looked at under the camera",
     {"all": ["CCD inspection"], "pattern": r"\b3\b"}),
    ("loose_step", "the part of cm4 where they put the pin inside the insulator",
     {"all": ["Install pin part"], "pattern": r"\b4\b"}),
    # part_ref 5
    ("part_ref", "what is p17 for", {"all": ["screw"]}),
    ("part_ref", "how many of part p29 are needed", {"pattern": r"\b6\b|\bsix\b"}),
    ("part_ref", "p72 what is it?", {"all": ["guide pin"]}),
    ("part_ref", "How many p28 go into the plug insulator", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "the p83 is what thing and where is used", {"all": ["electronic oil"], "pattern": r"\bcm14\b"}),
    # refuse 8 (no part ID in the question)
    ("refuse", "what torque must have the screws of cm1", R),
    ("refuse", "who is the supplier of the insulation plate for cm6?", R),
    ("refuse", "Which operator does the laser marking of cm2", R),
    ("refuse", "how much costs one cm15 connector", R),
    ("refuse", "which is the first operation of cm25", R),
    ("refuse", "at what temperature is made the press-fit of cm8?", R),
    ("refuse", "what air pressure use the high pressure air blow on cm7", R),
    ("refuse", "how many connectors cm3 are produced per shift", R),
]

out = Path(__file__).with_name("questions.jsonl")
with out.open("w", encoding="utf-8") as f:
    for cat, q, e in Q:
        f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
print(len(Q), "questions ->", out)
