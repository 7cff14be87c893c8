"""Write questions.jsonl of the blind236 held-out set (run from this folder)."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids):
    return "".join(rf"(?=[\s\S]*\b{i}\b)" for i in ids)


BLA4 = ["p1580", "p1581", "p1582", "p1583", "p1584", "p1585", "p1586", "p1587"]
HDS7 = ["p1585", "p1588", "p1589", "p1590", "p1591", "p1592", "p1593", "p1594", "p1595"]
BRA3 = ["p1596", "p1597", "p1581", "p1584", "p1585", "p1598", "p1599"]

Q = [
    # first_last
    ("first_last", "What's the first thing done when building the BLA4 lift actuator?", {"all": ["Mount motor housing"]}),
    ("first_last", "hds7 - which op closes out the build?", {"all": ["Function test"]}),
    ("first_last", "Where does assembly of the backrest actuator BRA3 begin?", {"all": ["Clamp gearbox housing"]}),
    ("first_last", "Last operation on BLA4 before it leaves the line?", {"all": ["Load test"]}),
    ("first_last", "Which step starts the HDS7 handset?", {"all": ["Place front shell"]}),
    ("first_last", "What does BRA3 finish with?", {"all": ["Stroke test"]}),
    # product_tools
    ("product_tools", "Which tools does the BLA4 line need?", {"all": ["actuator fixture", "bearing press", "spindle gauge", "nut runner", "torque driver", "ESD tweezers", "load test rig"]}),
    ("product_tools", "List the equipment used to put the HDS7 handset together.", {"all": ["handset nest", "ESD tweezers", "torque driver", "grommet pliers", "soldering iron", "overlay roller", "handset tester"]}),
    ("product_tools", "what tooling is needed for bra3", {"all": ["actuator fixture", "gear press", "grease dispenser", "bearing press", "torque driver", "snap fixture", "load test rig"]}),
    ("product_tools", "Does the HDS7 handset need a bearing press at any step?", {"yes": False}),
    ("product_tools", "Is a soldering iron used anywhere on BRA3?", {"yes": False}),
    # product_parts
    ("product_parts", "Give me every part that goes into BLA4.", {"ids": BLA4}),
    ("product_parts", "Which parts make up the bed handset HDS7?", {"ids": HDS7}),
    ("product_parts", "Full parts list for the backrest actuator, please.", {"ids": BRA3}),
    ("product_parts", "What parts are consumed building HDS7, and which one is the base part?", {"ids": HDS7, "all": ["p1588"]}),
    # before_after
    ("before_after", "On BLA4, what has to be finished before the inner tube can go on?", {"all": ["Fit spindle nut", "Mount DC motor"], "none": ["Fit limit switches", "Load test"]}),
    ("before_after", "Which step comes straight after pressing the spindle bearing in BLA4?", {"all": ["Insert lead screw"], "none": ["Mount DC motor", "Load test"]}),
    ("before_after", "For HDS7, what must be done before the coiled cable is soldered, all the way back?", {"all": ["Place front shell", "Fit keypad membrane", "Mount control PCB", "Insert cable grommet"], "none": ["Close rear shell", "Function test"]}),
    ("before_after", "What directly follows step 1 on the handset HDS7?", {"all": ["Fit keypad membrane", "Insert cable grommet"], "none": ["Solder coiled cable", "Function test"]}),
    ("before_after", "Which step has to be done before the DC motor goes on the BLA4 housing?", {"all": ["Mount motor housing"], "none": ["Insert lead screw", "Press spindle bearing", "Fit spindle nut"]}),
    ("before_after", "In BRA3, what is done right after the gearbox is greased?", {"all": ["Press spindle bearing"], "none": ["Fit gearbox cover", "Stroke test"]}),
    ("before_after", "What comes after the rear shell is closed on HDS7, up to the end?", {"all": ["Apply button overlay", "Function test"], "none": ["Mount control PCB", "Insert cable grommet"]}),
    # times
    ("times", "How long is step 5 of BLA4?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "Total assembly time for BLA4?", {"pattern": r"\b520\b"}),
    ("times", "How many seconds does the HDS7 build take altogether?", {"pattern": r"\b255\b"}),
    ("times", "How long does soldering the cable onto the handset PCB take?", {"pattern": r"\b60\b|1 min"}),
    ("times", "BLA4's load test - how long is it, and how long is the lead screw step?", {"pattern": r"(?=[\s\S]*(\b180\b|3 min))(?=[\s\S]*(\b60\b|1 min))"}),
    ("times", "What's the time allowed for the keypad membrane on HDS7?", {"pattern": r"\b25\b"}),
    ("times", "Time for step 7 of the handset?", {"pattern": r"\b20\b"}),
    # counts
    ("counts", "How many steps are in the BLA4 routing?", {"pattern": r"\b8\b|eight"}),
    ("counts", "How many different parts does HDS7 use?", {"pattern": r"\b9\b|nine"}),
    ("counts", "How many different tools does BRA3 call for?", {"pattern": r"\b7\b|seven"}),
    ("counts", "How many operations does the backrest actuator have?", {"pattern": r"\b8\b|eight"}),
    ("counts", "How many distinct part numbers are on BLA4?", {"pattern": r"\b8\b|eight"}),
    ("counts", "How many M3 screws go into one BLA4?", {"pattern": r"\b4\b|four"}),
    # products_using
    ("products_using", "Which products use the torque driver?", {"pattern": both("BLA4", "HDS7", "BRA3")}),
    ("products_using", "Where is the bearing press needed?", {"pattern": both("BLA4", "BRA3"), "none": ["HDS7"]}),
    ("products_using", "Which products need part p1585?", {"pattern": both("BLA4", "HDS7", "BRA3")}),
    ("products_using", "What products is the spindle bearing p1581 fitted to?", {"pattern": both("BLA4", "BRA3"), "none": ["HDS7"]}),
    ("products_using", "Which assemblies go on the load test rig?", {"pattern": both("BLA4", "BRA3"), "none": ["HDS7"]}),
    ("products_using", "Which products use ESD tweezers?", {"pattern": both("BLA4", "HDS7"), "none": ["BRA3"]}),
    # loose_step
    ("loose_step", "On BLA4, which tool do we use for the bit where the little limit switches get clipped in?", {"all": ["ESD tweezers"]}),
    ("loose_step", "What tool is used when the strain relief goes into the handset shell?", {"all": ["grommet pliers"]}),
    ("loose_step", "In the backrest actuator, which step number is the greasing one?", {"pattern": r"\b3\b"}),
    ("loose_step", "What part goes in when the handset's printed overlay is rolled on?", {"ids": ["p1595"]}),
    ("loose_step", "For BLA4, which tool runs the nut onto the screw?", {"all": ["nut runner"]}),
    ("loose_step", "Which tool snaps the cover over the gears on BRA3?", {"all": ["snap fixture"]}),
    # part_ref
    ("part_ref", "What is p1593?", {"all": ["coiled cable"]}),
    ("part_ref", "How many of p1587 does one BLA4 need?", {"pattern": r"\b2\b|two"}),
    ("part_ref", "What's p1597 and which step uses it?", {"all": ["worm gear", "Insert worm gear"]}),
    ("part_ref", "How many p1591 screws go into the handset?", {"pattern": r"\b3\b|three"}),
    ("part_ref", "p1599 - what is it for?", {"all": ["end cap"]}),
    # refuse
    ("refuse", "What torque are the motor screws on BLA4 tightened to?", {"refuse": True}),
    ("refuse", "How long does the BRA3 stroke test take?", {"refuse": True}),
    ("refuse", "Who supplies the DC motor?", {"refuse": True}),
    ("refuse", "What grease type is used on the backrest gearbox?", {"refuse": True}),
    ("refuse", "What does the HDS7 handset cost to build?", {"refuse": True}),
    ("refuse", "What is the cycle time of the whole backrest actuator?", {"refuse": True}),
    ("refuse", "What solder alloy is used on the handset cable?", {"refuse": True}),
    ("refuse", "How many BLA4 units come off the line per shift?", {"refuse": True}),
]

with open(HERE / "questions.jsonl", "w") as f:
    for c, q, e in Q:
        f.write(json.dumps({"category": c, "question": q, "expect": e}) + "\n")
print(len(Q))
