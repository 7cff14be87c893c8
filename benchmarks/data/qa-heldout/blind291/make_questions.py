"""Write questions.jsonl of the blind291 held-out set (run from this folder)."""

import json
from pathlib import Path

B, C, H = r"\bBRU4\b", r"\bCGR6\b", r"\bHPR5\b"
BRU4_PARTS = ["p10200", "p10201", "p10202", "p10203", "p10204", "p10205", "p10206"]
CGR6_PARTS = ["p10205", "p10207", "p10208", "p10209", "p10210", "p10211", "p10212"]
HPR5_PARTS = ["p10205", "p10213", "p10214", "p10215", "p10216", "p10217"]

Q = [
    # first_last
    ("first_last", "What's the very first thing you do when building the BRU4 brew unit?", {"all": ["Load brew housing"]}),
    ("first_last", "Which operation closes out the BRU4 routing?", {"all": ["Leak test"]}),
    ("first_last", "On the CGR6 grinder, where does assembly start?", {"all": ["Load grinder body"]}),
    ("first_last", "what is the last step for cgr6", {"all": ["Calibrate grind"]}),
    ("first_last", "HPR5 hopper - which operation comes first?", {"all": ["Load hopper base"]}),
    ("first_last", "How does the HPR5 instruction end, what's the final operation?", {"all": ["Visual inspection"]}),
    # product_tools
    ("product_tools", "Which tools do I need to build a BRU4?",
     {"all": ["brew fixture", "piston guide", "seal press", "bearing press", "torque driver", "grease dispenser", "leak tester"]}),
    ("product_tools", "List all the equipment used across the CGR6 assembly.",
     {"all": ["grinder fixture", "bearing press", "carrier tool", "burr gauge", "torque driver"]}),
    ("product_tools", "What tooling has to be at the station for the HPR5 dosing hopper?",
     {"all": ["hopper nest", "seal press", "slide jig", "torque driver", "snap fixture", "inspection lamp"]}),
    ("product_tools", "What tool is used when the ring burr gets fitted on CGR6?", {"all": ["burr gauge"]}),
    ("product_tools", "For BRU4, what do we use to put the lip seal on the piston?", {"all": ["seal press"]}),
    # product_parts
    ("product_parts", "Give me the full parts list for BRU4.", {"ids": BRU4_PARTS}),
    ("product_parts", "Which part numbers go into the conical burr grinder CGR6?", {"ids": CGR6_PARTS}),
    ("product_parts", "What components does HPR5 consist of?", {"ids": HPR5_PARTS}),
    ("product_parts", "Which parts are installed in the adjustment ring step of CGR6?", {"ids": ["p10205", "p10212"]}),
    # before_after
    ("before_after", "On BRU4, which operations feed directly into mounting the shower screen?",
     {"all": ["Press piston seal", "Fit drive crank"], "none": ["Grease guide rails", "Leak test"]}),
    ("before_after", "After the brew housing is loaded on BRU4, what can be done next?",
     {"all": ["Insert brew piston", "Fit drive crank"], "none": ["Press piston seal", "Leak test"]}),
    ("before_after", "Everything that has to be finished before greasing the guide rails on the BRU4?",
     {"all": ["Load brew housing", "Insert brew piston", "Press piston seal", "Fit drive crank", "Mount shower screen"],
      "none": ["Leak test"]}),
    ("before_after", "What are the direct predecessors of fixing the adjustment ring on CGR6?",
     {"all": ["Insert burr carrier", "Fit ring burr"], "none": ["Calibrate grind"]}),
    ("before_after", "Before I can put the burr carrier in on CGR6, what has to be done?",
     {"all": ["Load grinder body", "Press motor bearing"], "none": ["Fit ring burr", "Fix adjustment ring", "Calibrate grind"]}),
    ("before_after", "On the HPR5, which step follows pressing in the shutter seal?",
     {"all": ["Insert shutter slide"], "none": ["Attach hopper lid", "Visual inspection"]}),
    ("before_after", "What all needs to be complete before the lid goes on the HPR5 hopper?",
     {"all": ["Load hopper base", "Press shutter seal", "Insert shutter slide", "Fit bean container"],
      "none": ["Visual inspection"]}),
    # times
    ("times", "How long is step 6 on BRU4?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "What's the total assembly time for one BRU4 brew unit?", {"pattern": r"\b435\b"}),
    ("times", "How much time does calibrating the grind take on CGR6?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "Total time to assemble a CGR6 grinder?", {"pattern": r"\b260\b"}),
    ("times", "How long does the BRU4 leak test run?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "Time for step 3 of the CGR6?", {"pattern": r"\b55\b"}),
    ("times", "how many seconds does pressing the crank onto the shaft take on bru4", {"pattern": r"\b60\b|\b1 min"}),
    # counts
    ("counts", "How many steps are in the BRU4 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Number of operations for CGR6?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does the CGR6 assembly use?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many distinct part numbers are there in HPR5?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Count the tools on the BRU4 brew unit for me.", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different parts make up the BRU4?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?", {"all": ["BRU4", "CGR6", "HPR5"]}),
    ("products_using", "Where is the bearing press needed?", {"pattern": B + "(?s:.*)" + C + "|" + C + "(?s:.*)" + B, "none": ["HPR5"]}),
    ("products_using", "Which assemblies need the seal press?", {"pattern": B + "(?s:.*)" + H + "|" + H + "(?s:.*)" + B, "none": ["CGR6"]}),
    ("products_using", "What products are the M3 screws p10205 used in?", {"all": ["BRU4", "CGR6", "HPR5"]}),
    ("products_using", "Is the burr gauge used on anything besides the grinder? Which products use it?", {"pattern": C, "none": ["BRU4", "HPR5"]}),
    ("products_using", "Which product needs the grease dispenser?", {"pattern": B, "none": ["CGR6", "HPR5"]}),
    # loose_step
    ("loose_step", "On BRU4, which step is the one where the lip seal gets pushed into the piston groove?", {"all": ["Press piston seal"]}),
    ("loose_step", "Which BRU4 operation is it where the unit gets pressurised to 12 bar?", {"all": ["Leak test"]}),
    ("loose_step", "On the CGR6, what's the step where you set the zero point of the burrs called?", {"all": ["Calibrate grind"]}),
    ("loose_step", "HPR5: which operation is the one where the hinged lid gets clipped on?", {"all": ["Attach hopper lid"]}),
    ("loose_step", "The part of the HPR5 job where the O-ring goes into the shutter guide - what's that operation?", {"all": ["Press shutter seal"]}),
    ("loose_step", "Which step on CGR6 is where the ball bearing goes into the motor seat?", {"all": ["Press motor bearing"]}),
    # part_ref
    ("part_ref", "What is p10211 for?", {"all": ["ring burr"]}),
    ("part_ref", "How many of p10205 go into one CGR6?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "Which product is p10216 used in?", {"pattern": H}),
    ("part_ref", "what is part p10202", {"all": ["lip seal"]}),
    ("part_ref", "In which operation is p10203 fitted?", {"pattern": r"Fit drive crank"}),
    # refuse
    ("refuse", "How long does fitting the bean container take on HPR5?", {"refuse": True}),
    ("refuse", "What's the total assembly time of the HPR5 hopper?", {"refuse": True}),
    ("refuse", "What torque should the shower screen screws on BRU4 be tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the conical burr for the CGR6?", {"refuse": True}),
    ("refuse", "What does the ring burr on CGR6 cost per piece?", {"refuse": True}),
    ("refuse", "How many CGR6 grinders are built per shift?", {"refuse": True}),
    ("refuse", "What material is the BRU4 brew piston made of?", {"refuse": True}),
    ("refuse", "What burr gap in millimetres should the CGR6 have after calibration?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(Path(__file__).resolve().parent / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q))
