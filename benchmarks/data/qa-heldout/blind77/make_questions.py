"""Write questions.jsonl of the blind77 held-out set (run from this folder). Expectations follow the
documents in docs/ as `kb show <ID> --json` reads them (times in seconds)."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def every(*ids):
    """A pattern that needs every product ID as a whole word, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


SGB4_TOOLS = ["bearing press", "shaft fixture", "arbor press", "torque driver", "sun gear tool",
              "grease dispenser", "backlash tester"]
GPF2_TOOLS = ["finger fixture", "arbor press", "adhesive dispenser", "pin punch", "torque driver",
              "cable comb", "calibration rig"]
CCL8_TOOLS = ["link fixture", "arbor press", "pin punch", "separator gauge", "snap fixture",
              "torque driver", "bend radius gauge"]
SGB4_PARTS = ["p7201", "p7202", "p7203", "p7204", "p7205", "p7206", "p7207", "p7208", "p7209", "p7220"]
GPF2_PARTS = ["p7211", "p7212", "p7213", "p7214", "p7215", "p7216", "p7217", "p7218", "p7220"]
CCL8_PARTS = ["p7221", "p7222", "p7223", "p7224", "p7225", "p7226", "p7220", "p7218"]

Q = [
    # first_last
    ("first_last", "Which operation opens the SGB4 servo gearbox routing?", {"all": ["Press output bearing"]}),
    ("first_last", "what's the final op on the gripper finger GPF2", {"all": ["Calibrate force sensor"]}),
    ("first_last", "On CCL8, what do you start with?", {"all": ["Load side plates"]}),
    ("first_last", "Last thing done to a cable carrier link CCL8 before it leaves the cell?", {"all": ["Flex check"]}),
    ("first_last", "GPF2 - first operation?", {"all": ["Clamp finger body"]}),
    ("first_last", "How does the servo gearbox routing end, which step closes it out?", {"all": ["Backlash test"]}),
    # product_tools
    ("product_tools", "Which tools do I need on the bench to build an SGB4?", {"all": SGB4_TOOLS}),
    ("product_tools", "List the tooling for the gripper finger GPF2.", {"all": GPF2_TOOLS}),
    ("product_tools", "what equipment does the whole CCL8 link process call for", {"all": CCL8_TOOLS}),
    ("product_tools", "Does the cable carrier link CCL8 need a torque driver anywhere?", {"yes": True}),
    ("product_tools", "Is a bearing press part of the GPF2 tool set?", {"yes": False}),
    # product_parts
    ("product_parts", "Give me the full BOM of the servo gearbox SGB4 with part numbers.", {"ids": SGB4_PARTS}),
    ("product_parts", "Which parts go into one gripper finger GPF2?", {"ids": GPF2_PARTS}),
    ("product_parts", "parts list for CCL8 please", {"ids": CCL8_PARTS}),
    ("product_parts", "What parts are consumed at op 50 of GPF2?", {"ids": ["p7216", "p7220"]}),
    # before_after
    ("before_after", "What are the direct predecessors of Grease gear train on SGB4?",
     {"all": ["Fit planet carrier", "Insert sun gear"], "none": ["Close cover", "Backlash test"]}),
    ("before_after", "Which operation is the successor of Close cover in the SGB4 routing?",
     {"all": ["Backlash test"], "none": ["Grease gear train"]}),
    ("before_after", "On GPF2, which ops immediately precede Mount force sensor?",
     {"all": ["Bond fingertip pad", "Insert jaw pin"], "none": ["Route sensor cable", "Calibrate force sensor"]}),
    ("before_after", "Everything that must already be done on the SGB4 gearbox before the sun gear goes in?",
     {"all": ["Mount motor flange", "Press output bearing"], "none": ["Insert output shaft", "Fit planet carrier", "Grease gear train"]}),
    ("before_after", "On the gripper finger, does Insert jaw pin have to wait for Bond fingertip pad?", {"yes": False}),
    ("before_after", "Can the backlash test on SGB4 only happen once the planet carrier has been fitted?", {"yes": True}),
    ("before_after", "In CCL8, what comes straight after the crossbar is pressed?",
     {"all": ["Insert hinge pins"], "none": ["Load side plates"]}),
    # times
    ("times", "Cycle time of step 3 on SGB4?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "How long does the backlash test on the servo gearbox take?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "What's the total work content of SGB4?", {"pattern": r"\b460\b"}),
    ("times", "total assembly time for one gripper finger GPF2", {"pattern": r"\b250\b"}),
    ("times", "How many seconds are planned for op 30 on GPF2?", {"pattern": r"\b50\b"}),
    ("times", "How long is the greasing on the SGB4?", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "Duration of the jaw pin insertion on GPF2?", {"pattern": r"\b15\b"}),
    # counts
    ("counts", "How many steps does the SGB4 routing have?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "number of operations in the GPF2 process?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many planet gears does one SGB4 take?", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "How many M3 screws in total go into one SGB4 gearbox?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools are needed for the cable carrier link CCL8?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct part numbers are on the GPF2 BOM?", {"pattern": r"\b9\b|\bnine\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?", {"pattern": every("sgb4", "gpf2", "ccl8")}),
    ("products_using", "Where is the arbor press needed - in which products?", {"pattern": every("sgb4", "gpf2", "ccl8")}),
    ("products_using", "which products need a pin punch", {"pattern": every("gpf2", "ccl8"), "none": ["SGB4"]}),
    ("products_using", "Which products consume the M3 screws p7220?", {"pattern": every("sgb4", "gpf2", "ccl8")}),
    ("products_using", "What products have cable ties in their BOM?", {"pattern": every("gpf2", "ccl8"), "none": ["SGB4"]}),
    ("products_using", "Which product is the bearing press used for?", {"pattern": every("sgb4"), "none": ["GPF2", "CCL8"]}),
    # loose_step
    ("loose_step", "On SGB4, which step is the one where the grease goes onto the gears?", {"all": ["Grease gear train"]}),
    ("loose_step", "What tool is used on GPF2 for gluing the pad onto the fingertip?", {"all": ["adhesive dispenser"]}),
    ("loose_step", "In CCL8, which tool do you use when the bridge gets clipped on?", {"all": ["snap fixture"]}),
    ("loose_step", "Which parts go in when the motor flange is bolted on (SGB4)?", {"ids": ["p7206", "p7220"]}),
    ("loose_step", "On the gripper finger, which operation is the one where the cable is laid in the comb?", {"all": ["Route sensor cable"]}),
    ("loose_step", "For the CCL8 link, what part goes in when the pins are driven through the plate eyes?", {"ids": ["p7223"]}),
    # part_ref
    ("part_ref", "What is p7205?", {"all": ["planet gear"]}),
    ("part_ref", "How many of part p7223 go into one CCL8?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "In which GPF2 step is p7214 consumed?", {"all": ["Bond fingertip pad"]}),
    ("part_ref", "what's p7226 for", {"all": ["strain relief clamp"]}),
    ("part_ref", "Is p7209 the gearbox cover?", {"yes": True}),
    # refuse
    ("refuse", "What is the cycle time of the flex check on CCL8?", {"refuse": True}),
    ("refuse", "What torque are the gearbox cover screws on SGB4 tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the force sensor for the gripper finger?", {"refuse": True}),
    ("refuse", "How much does the gear grease cost per gearbox?", {"refuse": True}),
    ("refuse", "What's the total assembly time of the cable carrier link CCL8?", {"refuse": True}),
    ("refuse", "Which workstation number runs the backlash test on SGB4?", {"refuse": True}),
    ("refuse", "Which operation starts the harmonic drive HD3?", {"refuse": True}),
    ("refuse", "What grit of abrasive is used to deburr the CCL8 crossbar?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
