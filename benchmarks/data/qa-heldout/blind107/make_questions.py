"""Write questions.jsonl for held-out set blind107 (written blind; facts checked against `kb show`)."""
import json
from pathlib import Path


def allp(*prods, notp=()):
    """Whole-word pattern: every product in prods named, none in notp."""
    neg = "".join(rf"(?!.*\b{p}\b)" for p in notp)
    pos = "".join(rf"(?=.*\b{p}\b)" for p in prods)
    return "(?s)^" + neg + pos


R = {"refuse": True}
Q = [
    # first_last
    ("first_last", "For connector cm1, which operation opens the assembly sequence?", {"all": ["Install socket part"]}),
    ("first_last", "What is the very first thing the operator does when building connector cm16?", {"pattern": r"break.?off"}),
    ("first_last", "Could you tell me which operation the cm19 routing begins with, before any contact goes into the insulator?", {"pattern": r"carrier tape|break.?off"}),
    ("first_last", "Which operation concludes the process for connector cm13?", {"all": ["withstand voltage test"]}),
    ("first_last", "In the documented process for cm14, what is the final operation before the product leaves the station?", {"all": ["withstand voltage test"]}),
    ("first_last", "What is the last step carried out on connector cm7?", {"pattern": r"air blow"}),
    # product_tools
    ("product_tools", "Please list every tool or piece of equipment that the cm13 process calls for.", {"all": ["electric screwdriver", "withstand voltage fixture"]}),
    ("product_tools", "Which gauges, fixtures and inspection equipment are needed across the whole of the cm17 process?", {"all": ["go/no-go gauge", "test fixture", "DP series"]}),
    ("product_tools", "For the cm16 connector, I would like a complete list of the tools used at any step, from the first press-fit through soldering to final testing.", {"all": ["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"]}),
    ("product_tools", "What tooling does an operator need at hand to build connector cm14 from start to finish?", {"all": ["electric screwdriver", "wrench", "withstand voltage fixture"]}),
    ("product_tools", "Which tools and test equipment appear in the routing for cm4?", {"all": ["press", "continuity tester", "round hole inspection plate"]}),
    # product_parts
    ("product_parts", "Give me all the part numbers that make up connector cm13.", {"ids": ["p12", "p56", "p2", "p84"]}),
    ("product_parts", "Which parts, by number, are handled in the cm1 assembly process, including the base parts and the screw bottoming tooling the document names as base?", {"ids": ["p44", "p76", "p23", "p54", "p55", "p2", "p30", "p53", "p46", "p17", "p65"]}),
    ("product_parts", "List the components of cm4 by part number.", {"ids": ["p37", "p34", "p16", "p4", "p45"]}),
    ("product_parts", "Leaving the inspection plate aside, which part numbers are assembled into connector cm3?", {"ids": ["p35", "p32", "p44", "p51"]}),
    # before_after
    ("before_after", "On cm1, which operation follows immediately once the locking plate has been installed?", {"all": ["Install button"], "none": ["Install screws"]}),
    ("before_after", "What is done on cm2 directly before the laser marking?", {"all": ["press-fit"], "none": ["template inspection"]}),
    ("before_after", "Before the socket insulator can be snapped onto the insulation plate on cm6, which operations must already have been completed?", {"all": ["laser marking", "install positioning spring"], "none": ["air blow"]}),
    ("before_after", "Once the CCD inspection on cm15 is done, which operations still remain?", {"all": ["plug TPA insulator", "air blow"], "none": ["laser marking", "positioning claw"]}),
    ("before_after", "In the cm13 sequence, which operation comes right before the withstand voltage test?", {"all": ["air blow"]}),
    ("before_after", "For cm10, what step immediately precedes the post-snap claw check?", {"all": ["snap-fit"], "none": ["air blow"]}),
    ("before_after", "Is the continuity test on cm4 performed before the withstand voltage test?", {"yes": True}),
    # times (the document states no times: all refusals)
    ("times", "How long does the press-fit of the contacts and the positioning plate take on cm2?", R),
    ("times", "What is the total cycle time for assembling one cm1 connector?", R),
    ("times", "How many seconds are allotted to step 4 of cm16?", R),
    ("times", "What time is planned for the snap-fit operation on connector cm12?", R),
    ("times", "How much time should be budgeted for the withstand voltage test at the end of the cm14 routing?", R),
    ("times", "What is the duration of the CCD inspection in the cm15 process?", R),
    ("times", "How long does laser marking take on cm7, in seconds or minutes?", R),
    # counts
    ("counts", "How many steps does the cm16 process consist of?", {"pattern": r"\b28\b"}),
    ("counts", "What is the number of operations listed for connector cm19?", {"pattern": r"\b23\b"}),
    ("counts", "How many steps are there in the assembly process of cm1?", {"pattern": r"\b9\b"}),
    ("counts", "How many positioning springs go into the insulation plate on cm12?", {"pattern": r"\b14\b"}),
    ("counts", "Counting both installation steps, how many positioning springs are fitted in total on connector cm6?", {"pattern": r"\b4\b"}),
    ("counts", "How many positioning claws are installed on cm15?", {"pattern": r"\b3\b"}),
    # products_using
    ("products_using", "Which connectors make use of the foolproof base?", {"pattern": allp("cm7", "cm10", "cm11", notp=("cm12", "cm6"))}),
    ("products_using", "In which products does part p44 appear?", {"pattern": allp("cm1", "cm2", "cm3")}),
    ("products_using", "Which connectors are fastened with the stainless steel cross recessed pan head screws?", {"pattern": allp("cm13", "cm14", notp=("cm1",))}),
    ("products_using", "Across all the connector processes, where is an electric screwdriver required?", {"pattern": allp("cm1", "cm13", "cm14")}),
    ("products_using", "Which products are inspected with inspection plate p63?", {"pattern": allp("cm8", "cm9", notp=("cm2", "cm3"))}),
    ("products_using", "Which connector processes use the inspection plate p60 for their template inspection?", {"pattern": allp("cm2", "cm3", notp=("cm8", "cm9"))}),
    # loose_step
    ("loose_step", "On cm14 there is a step where the part gets dunked in oil; what exactly does that step involve?", {"pattern": r"immers|electronic oil"}),
    ("loose_step", "Which step number on cm7 is the one where the product is held under the bench and spun while the air gun points down?", {"pattern": r"\b6\b"}),
    ("loose_step", "In cm19, at which step is the barb of the pin part turned round half a turn?", {"pattern": r"\b15\b"}),
    ("loose_step", "What does the operator use to drive the screws home on cm1?", {"all": ["electric screwdriver"]}),
    ("loose_step", "What is used on cm16 to knock the insulation plate down flush with the end face of the insulator?", {"all": ["rubber hammer"]}),
    ("loose_step", "On cm6, which step number is the one where the socket insulator gets clipped onto the plate?", {"pattern": r"\b5\b"}),
    # part_ref
    ("part_ref", "What is p17 for?", {"pattern": r"screw"}),
    ("part_ref", "How many of part p27 are needed per cm6 connector?", {"pattern": r"\b4\b"}),
    ("part_ref", "What is p85, and at which operation is it used?", {"all": ["CCD"]}),
    ("part_ref", "Please describe part p72 and say how many of them are fitted.", {"all": ["guide pin"], "pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "What is p83?", {"all": ["electronic oil"]}),
    # refuse
    ("refuse", "What tightening torque is specified for the screws on cm1?", R),
    ("refuse", "What laser power setting is used for marking connector cm2?", R),
    ("refuse", "At what air pressure is the high-pressure air blow on cm7 carried out?", R),
    ("refuse", "Which supplier delivers the positioning springs used on cm12?", R),
    ("refuse", "What test voltage is applied during the withstand voltage test on cm13?", R),
    ("refuse", "What is the first operation of connector cm20?", R),
    ("refuse", "What hourly output is the cm9 line designed for?", R),
    ("refuse", "How much does the rectangular insulator used on cm3 cost per piece?", R),
]

out = Path(__file__).with_name("questions.jsonl")
with out.open("w") as f:
    for cat, q, e in Q:
        f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
print(len(Q), "questions ->", out)
