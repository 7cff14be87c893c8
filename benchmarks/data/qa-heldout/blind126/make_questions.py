"""Write questions.jsonl of the blind126 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID>` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def every(*ids):
    """Whole-word match of every product ID, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


LDM7_TOOLS = ["mount fixture", "paste dispenser", "diode press", "ESD tweezers", "torque driver",
              "soldering iron", "lens tweezers", "laser power meter"]
LHQ5_TOOLS = ["assembly fixture", "lens tweezers", "lens suction cup", "spanner wrench", "O-ring pick",
              "torque driver", "inspection microscope"]
KMM6_TOOLS = ["mount fixture", "bearing press", "hex key", "spring hook", "adhesive dispenser",
              "torque driver", "autocollimator"]
LDM7_PARTS = ["p1310", "p1311", "p1312", "p1313", "p1314", "p1315", "p1316", "p1317"]
LHQ5_PARTS = ["p1320", "p1321", "p1322", "p1323", "p1324", "p1326", "p1315"]
KMM6_PARTS = ["p1330", "p1331", "p1332", "p1325", "p1333", "p1334", "p1335", "p1336", "p1315"]

Q = [
    # first_last (6)
    ("first_last", "On the LDM7 laser diode mount, which operation opens the routing?",
     {"all": ["Clamp mount body"]}),
    ("first_last", "What's the final operation an LDM7 goes through before it leaves the cell?",
     {"all": ["Power-on test"]}),
    ("first_last", "For the lens holder LHQ5, what is the very first thing the operator does to the part?",
     {"all": ["Clamp holder barrel"]}),
    ("first_last", "Which step closes out the LHQ5 sequence?",
     {"all": ["Optical inspection"]}),
    ("first_last", "kmm6 kinematic mirror mount - first assembly operation please",
     {"all": ["Place front plate"]}),
    ("first_last", "In the work instruction for the kinematic mirror mount, which operation is the terminal one, "
     "i.e. the one with no successor?",
     {"all": ["Check tilt range"]}),
    # product_tools (5)
    ("product_tools", "List every tool required to build one LDM7, across all of its operations.",
     {"all": LDM7_TOOLS}),
    ("product_tools", "I'm setting up a kitting cart for the lens holder line. Give me the complete set of tools "
     "LHQ5 calls for.",
     {"all": LHQ5_TOOLS}),
    ("product_tools", "What tooling and test equipment does the KMM6 mirror mount process use?",
     {"all": KMM6_TOOLS}),
    ("product_tools", "Is a soldering iron needed anywhere in the KMM6 process?",
     {"yes": False}),
    ("product_tools", "Does the LHQ5 lens holder use a torque driver at any step?",
     {"yes": True}),
    # product_parts (4)
    ("product_parts", "Give me the full bill of materials for the laser diode mount LDM7, by part number.",
     {"ids": LDM7_PARTS}),
    ("product_parts", "Which part numbers make up an LHQ5 lens holder?",
     {"ids": LHQ5_PARTS}),
    ("product_parts", "For costing I need every component that goes into KMM6 - list the part IDs.",
     {"ids": KMM6_PARTS}),
    ("product_parts", "Leaving out the base part, which part numbers get fitted onto the LHQ5 barrel?",
     {"ids": [p for p in LHQ5_PARTS if p != "p1320"]}),
    # before_after (7)
    ("before_after", "What are the direct predecessors of Screw retaining ring on the LDM7?",
     {"all": ["Press laser diode", "Fit thermistor"], "none": ["Solder diode leads", "Power-on test"]}),
    ("before_after", "Before the diode leads can be soldered on LDM7, which operations must all be complete? "
     "I want the full transitive set, not just the immediate predecessor.",
     {"all": ["Clamp mount body", "Apply thermal paste", "Press laser diode", "Fit thermistor",
              "Screw retaining ring"], "none": ["Mount collimating lens", "Power-on test"]}),
    ("before_after", "Does fitting the thermistor on LDM7 have to wait until the thermal paste has been applied?",
     {"yes": False}),
    ("before_after", "In LHQ5, which operations can only start once the O-rings have been fitted?",
     {"all": ["Mount clamp plate", "Optical inspection"],
      "none": ["Insert spacer ring", "Seat lens", "Clamp holder barrel"]}),
    ("before_after", "On the lens holder, what has to be finished immediately before Mount clamp plate?",
     {"all": ["Screw retaining ring", "Fit O-rings"], "none": ["Optical inspection", "Insert spacer ring"]}),
    ("before_after", "LHQ5: is the lens required to be seated before the O-rings go on? We want to run them in "
     "parallel on two benches.",
     {"yes": False}),
    ("before_after", "In KMM6, which step directly follows Hook extension springs?",
     {"all": ["Bond mirror"], "none": ["Fit cover plate", "Check tilt range"]}),
    # times (7)
    ("times", "What is the total work content of one LDM7 laser diode mount, in seconds?",
     {"pattern": r"\b440\b"}),
    ("times", "How much time is allotted to soldering the diode leads on LDM7?",
     {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "Sum of all operation times for the lens holder LHQ5?",
     {"pattern": r"\b405\b|6\.75 min|6 min(ute)?s? (and )?45"}),
    ("times", "What's the standard time for step 3 of LHQ5?",
     {"pattern": r"\b60\b|\b1 min"}),
    ("times", "On the lens holder, how long does it take to put the clamp plate on and screw it down?",
     {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "Which operation is the longest on the LDM7 routing, and how long is it? I'm looking for the "
     "critical step for line balancing.",
     {"all": ["Power-on test"], "pattern": r"\b120\b|\b2 min"}),
    ("times", "Step 2 of the laser diode mount - how many seconds does it take?",
     {"pattern": r"\b35\b"}),
    # counts (6)
    ("counts", "How many operations are in the LDM7 routing?",
     {"pattern": r"\b(8|eight)\b"}),
    ("counts", "Number of steps to assemble the LHQ5 lens holder?",
     {"pattern": r"\b(7|seven)\b"}),
    ("counts", "How many different tools does the KMM6 mirror mount require?",
     {"pattern": r"\b(7|seven)\b"}),
    ("counts", "How many distinct part numbers are on the LDM7 bill of materials?",
     {"pattern": r"\b(8|eight)\b"}),
    ("counts", "How many steps does the kinematic mirror mount instruction have?",
     {"pattern": r"\b(7|seven)\b"}),
    ("counts", "How many screws go in when the clamp plate is mounted on LHQ5?",
     {"pattern": r"\b(2|two)\b"}),
    # products_using (6)
    ("products_using", "Which products need a torque driver?",
     {"pattern": every("ldm7", "lhq5", "kmm6")}),
    ("products_using", "Across our optical products, where are lens tweezers used?",
     {"pattern": every("ldm7", "lhq5"), "none": ["KMM6"]}),
    ("products_using", "Which of our assemblies are built up in the mount fixture?",
     {"pattern": every("ldm7", "kmm6"), "none": ["LHQ5"]}),
    ("products_using", "The M2 screws p1315 are on allocation. Which products consume them?",
     {"pattern": every("ldm7", "lhq5", "kmm6")}),
    ("products_using", "Which product needs the autocollimator?",
     {"pattern": every("kmm6"), "none": ["LDM7", "LHQ5"]}),
    ("products_using", "If the soldering iron is down for calibration, which product's assembly stops?",
     {"pattern": every("ldm7"), "none": ["LHQ5", "KMM6"]}),
    # loose_step (6)
    ("loose_step", "On LDM7, which operation is the one where the thermal grease goes into the bore?",
     {"all": ["Apply thermal paste"]}),
    ("loose_step", "On the lens holder, in which step do the rubber seals go into the grooves on the outside, "
     "and with what tool?",
     {"all": ["Fit O-rings", "O-ring pick"]}),
    ("loose_step", "KMM6: which operation is the gluing-in of the mirror?",
     {"all": ["Bond mirror"]}),
    ("loose_step", "What tool does the LDM7 operator use when putting the collimation optic in at the front?",
     {"all": ["lens tweezers"]}),
    ("loose_step", "The bit on the mirror mount where the springs get hooked between the two plates - "
     "which tool is that done with?",
     {"all": ["spring hook"]}),
    ("loose_step", "LHQ5: how long is the step where the threaded ring is turned down onto the lens?",
     {"pattern": r"\b45\b"}),
    # part_ref (5)
    ("part_ref", "What is p1313 used for?",
     {"all": ["thermistor"]}),
    ("part_ref", "How many of p1331 go into one KMM6?",
     {"pattern": r"\b(3|three)\b"}),
    ("part_ref", "p1324 - how many per lens holder, and at which step?",
     {"pattern": r"\b(2|two)\b", "all": ["Fit O-rings"]}),
    ("part_ref", "Which component is p1336 and which product is it part of?",
     {"all": ["cover plate"], "pattern": r"\bkmm6\b"}),
    ("part_ref", "How many of part p1315 does one LDM7 take?",
     {"pattern": r"\b(2|two)\b"}),
    # refuse (8)
    ("refuse", "What is the total assembly time of the KMM6 mirror mount?",
     {"refuse": True}),
    ("refuse", "How long does step 4 of the kinematic mirror mount take?",
     {"refuse": True}),
    ("refuse", "What torque setting is specified for the torque driver when the retaining ring is screwed "
     "down on LDM7?",
     {"refuse": True}),
    ("refuse", "What emission wavelength does the LDM7 laser diode have?",
     {"refuse": True}),
    ("refuse", "What drive current in milliamps is used for the LDM7 power-on test?",
     {"refuse": True}),
    ("refuse", "How long must the epoxy cure in the KMM6 before the cover plate can go on?",
     {"refuse": True}),
    ("refuse", "What first-pass yield do we get at the LHQ5 optical inspection?",
     {"refuse": True}),
    ("refuse", "Give me the assembly sequence of the fibre collimator FCX3.",
     {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
