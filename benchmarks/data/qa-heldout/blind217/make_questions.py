"""Write questions.jsonl for the held-out set blind217 (written blind, from docs/data_connector.txt and kb show)."""
import json
from pathlib import Path


def products(*ids):
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "On cm13, what's the very last thing done before it leaves the cell?",
     {"all": ["withstand voltage"], "none": ["laser marking"]}),
    ("first_last", "cm14 finishes with which operation?", {"all": ["withstand voltage"]}),
    ("first_last", "What do we start with when building cm16?", {"all": ["break off"]}),
    ("first_last", "first op for cm19 please", {"all": ["carrier tape"]}),
    ("first_last", "Which step opens the cm3 sequence?", {"all": ["install contact"], "none": ["press-fit"]}),
    ("first_last", "For connector cm1, what's the final operation?", {"all": ["air blow"], "none": ["locking plate"]}),
    # product_tools
    ("product_tools", "Which tools do I need to have at the cell for cm16?",
     {"all": ["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"]}),
    ("product_tools", "What equipment does the cm17 routing call for?",
     {"all": ["go/no-go gauge", "test fixture", "DP series"]}),
    ("product_tools", "List the tooling used on cm8.", {"all": ["pneumatic press", "inspection plate"]}),
    ("product_tools", "Tools for cm14, all of them?",
     {"all": ["electric screwdriver", "wrench", "withstand voltage fixture"]}),
    ("product_tools", "What does the robot or operator use as tools across the whole cm4 job?",
     {"all": ["continuity tester", "inspection plate"]}),
    # product_parts
    ("product_parts", "Give me every part number that goes into cm13.", {"ids": ["p12", "p56", "p2", "p84"]}),
    ("product_parts", "Which part numbers are actually assembled into cm10? Leave out the fixtures and check tooling.",
     {"ids": ["p25", "p9", "p48"]}),
    ("product_parts", "What components make up cm3 (not counting the inspection plate)?",
     {"ids": ["p35", "p32", "p51", "p44"]}),
    ("product_parts", "cm12 bill of parts, no tooling please", {"ids": ["p26", "p50", "p42"]}),
    # before_after
    ("before_after", "On cm6, what happens right after the snap-fit?",
     {"pattern": r"claw check|p76", "none": ["High-pressure"]}),
    ("before_after", "cm2: which operation comes immediately before the template inspection?",
     {"all": ["laser marking"]}),
    ("before_after", "Everything that has to be finished on cm7 before the insulator part is snapped onto the plate?",
     {"all": ["laser marking", "positioning spring", "pre-snap"], "none": ["post-snap", "air blow"]}),
    ("before_after", "After the CCD check on cm15, what's next?", {"all": ["TPA"], "none": ["laser marking"]}),
    ("before_after", "Which test is run just before the withstand voltage test on cm4?",
     {"all": ["continuity test"], "none": ["template inspection"]}),
    ("before_after", "Once the screws and nuts are on cm14, what step follows?",
     {"all": ["guide pin"], "none": ["laser marking"]}),
    ("before_after", "What's left to do on cm1 once the locking plate is in?",
     {"all": ["button", "insulation plate", "screw", "air blow"], "none": ["wire pressing"]}),
    # times (the document states no step times)
    ("times", "What's the cycle time for cm1 overall?", {"refuse": True}),
    ("times", "How many seconds does step 3 on cm2 take?", {"refuse": True}),
    ("times", "How long does snapping the insulator onto the plate take for cm12?", {"refuse": True}),
    ("times", "Total build time for cm16 in minutes?", {"refuse": True}),
    ("times", "How long is the laser marking on cm9?", {"refuse": True}),
    ("times", "How much time should I budget for the CCD inspection on cm15?", {"refuse": True}),
    ("times", "Sum of the step times for cm19?", {"refuse": True}),
    # counts
    ("counts", "How many steps does cm16 have?", {"pattern": r"\b28\b"}),
    ("counts", "Number of operations in the cm18 process?", {"pattern": r"\b22\b"}),
    ("counts", "How many steps are there for cm1?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "How many positioning springs get put into cm12?", {"pattern": r"\b14\b|\bfourteen\b"}),
    ("counts", "cm14 - how many threaded open socket parts go in?", {"pattern": r"\b12\b|\btwelve\b"}),
    ("counts", "How many positioning claws does cm15 take?", {"pattern": r"\b3\b|\bthree\b"}),
    # products_using
    ("products_using", "Which connectors need the electric screwdriver?", {"pattern": products("cm1", "cm13", "cm14")}),
    ("products_using", "Where is the foolproof base p67 used?", {"pattern": products("cm7", "cm10", "cm11")}),
    ("products_using", "Which products have part p44 in them?", {"pattern": products("cm1", "cm2", "cm3")}),
    ("products_using", "inspection plate p63 - which connectors use it?", {"pattern": products("cm8", "cm9")}),
    ("products_using", "What products are the p84 pan head screws used on?", {"pattern": products("cm13", "cm14")}),
    ("products_using", "Which connectors go through a hand press?", {"pattern": products("cm9", "cm16", "cm18", "cm19")}),
    # loose_step
    ("loose_step", "When they shrink the tubing on cm19, what temperature does the equipment get preheated to?",
     {"pattern": r"\b290\b"}),
    ("loose_step", "For cm16, how hot is the iron when the stripped wires get tinned?", {"pattern": r"420.{0,12}450"}),
    ("loose_step", "On cm15, what device is used to see that the claws sit right inside the insulator cavity?",
     {"pattern": r"p85|CCD inspection device"}),
    ("loose_step", "cm16: what do they knock the insulation plate flush with?", {"all": ["rubber hammer"]}),
    ("loose_step", "How tall are the characters when cm2 gets marked?", {"pattern": r"1\.8"}),
    ("loose_step", "Which tooling checks the springs after the snap on cm7?", {"all": ["p59"], "none": ["p64"]}),
    # part_ref
    ("part_ref", "what is p17 for", {"all": ["screw"], "pattern": r"\bM4\b"}),
    ("part_ref", "How many of part p27 go into cm6 altogether?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "What's p49?", {"all": ["TPA"]}),
    ("part_ref", "p83 on cm14 - what is that?", {"all": ["electronic oil"]}),
    ("part_ref", "What does part p72 do?", {"all": ["guide pin"]}),
    # refuse
    ("refuse", "What torque are the screws on cm1 tightened to?", {"refuse": True}),
    ("refuse", "Which gripper picks the contacts on cm8?", {"refuse": True}),
    ("refuse", "What laser power is used to mark cm4?", {"refuse": True}),
    ("refuse", "Who supplies the insulation plate for cm12?", {"refuse": True}),
    ("refuse", "What press force does the press-fit on cm3 need?", {"refuse": True}),
    ("refuse", "How many operators are needed to run cm16?", {"refuse": True}),
    ("refuse", "What voltage is applied in the withstand voltage test on cm13?", {"refuse": True}),
    ("refuse", "What air pressure does the blow-off on cm7 use?", {"refuse": True}),
]

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    with out.open("w") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    print(len(Q), "questions ->", out)
