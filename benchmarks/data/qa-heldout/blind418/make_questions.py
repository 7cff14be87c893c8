"""Write questions.jsonl of the blind418 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them: times in seconds,
counts and part lists as stored, products by ID or kind as whole words.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

NAMES = {
    "PNH5": r"\bpnh5\b|panoramic head",
    "CPL8": r"\bcpl8\b|camera plate",
    "TWH2": r"\btwh2\b|three-way head",
    "GMH9": r"\bgmh9\b|gimbal head",
}


def products(*ids):
    """Every one of the products named (by ID or kind), none of the others."""
    pattern = "(?s)^" + "".join(f"(?=.*(?:{NAMES[i]}))" for i in ids)
    others = [o for o in NAMES if o not in ids]
    return {"pattern": pattern, "none": others}


PNH5_TOOLS = ["assembly fixture", "arbor press", "detent gauge", "dispensing gun", "torque wrench", "hex key"]
CPL8_TOOLS = ["assembly fixture", "roller press", "arbor press", "slotted screwdriver", "torque screwdriver",
              "laser marker", "go/no-go clamp gauge"]
TWH2_TOOLS = ["assembly fixture", "arbor press", "torque wrench", "dispensing gun", "hex key", "friction tester"]
GMH9_TOOLS = ["assembly fixture", "arbor press", "torque wrench", "hex key", "torque screwdriver", "balance gauge"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building the PNH5 panoramic head?",
     {"all": ["Mount rotator base"]}),
    ("first_last", "How does the CPL8 process end, what's the final operation?", {"all": ["Final inspection"]}),
    ("first_last", "which operation opens the TWH2 build", {"all": ["Mount head housing"]}),
    ("first_last", "Last job on the gimbal head?", {"all": ["Balance check"]}),
    ("first_last", "Where does assembly of the camera plate start?", {"all": ["Clamp plate body"]}),
    ("first_last", "What step wraps up the panoramic head before it leaves the line?", {"all": ["Rotation test"]}),
    # product_tools
    ("product_tools", "List every tool needed to build a TWH2.", {"all": TWH2_TOOLS}),
    ("product_tools", "What equipment does the gimbal head need, start to finish?", {"all": GMH9_TOOLS}),
    ("product_tools", "Which tools show up anywhere in the CPL8 routing?", {"all": CPL8_TOOLS}),
    ("product_tools", "I need the full tool list for the panoramic head please", {"all": PNH5_TOOLS}),
    ("product_tools", "Do we use a friction tester anywhere on GMH9?", {"yes": False}),
    # product_parts
    ("product_parts", "Which part numbers go into the PNH5?",
     {"ids": ["p12320", "p12321", "p12322", "p12323", "p12324", "p12325", "p12326"]}),
    ("product_parts", "Give me the complete bill of materials for the camera plate, part numbers are enough.",
     {"ids": ["p12327", "p12328", "p12329", "p12330", "p12331"]}),
    ("product_parts", "what parts does the three-way head consume?",
     {"ids": ["p12332", "p12333", "p12334", "p12335", "p12323", "p12336", "p12325", "p12326"]}),
    ("product_parts", "Parts list for GMH9?",
     {"ids": ["p12337", "p12338", "p12339", "p12325", "p12326", "p12331"]}),
    # before_after
    ("before_after", "On PNH5, which steps come immediately before the horizontal rail gets bolted on?",
     {"all": ["Fit detent plate", "Glue bubble level"], "none": ["Rotation test", "Fit rail clamp"]}),
    ("before_after", "Before the rotation test on the panoramic head can happen, what all has to be done?",
     {"all": ["Mount rotator base", "Press indexing bearing", "Fit detent plate", "Glue bubble level",
              "Bolt horizontal rail", "Fit rail clamp"]}),
    ("before_after", "Does gluing in the bubble level on the PNH5 have to wait for the detent plate?", {"yes": False}),
    ("before_after", "On the TWH2, what comes right after the pan bearing is pressed in?",
     {"all": ["Glue bubble level"], "none": ["Press tilt axle", "Screw on pan handle"]}),
    ("before_after", "Which operations of the three-way head must be finished before the camera platform is bolted on?",
     {"all": ["Mount head housing", "Press pan bearing", "Press tilt axle", "Screw on pan handle",
              "Glue bubble level"], "none": ["Fit rail clamp", "Friction check"]}),
    ("before_after", "On the gimbal head, what does driving the stop screws directly depend on?",
     {"all": ["Fit rail clamp"], "none": ["Bolt swing arm", "Press swing bearings", "Balance check"]}),
    ("before_after", "Once the camera screw is in on CPL8, what's the next operation?",
     {"all": ["Drive stop screws"], "none": ["Clamp plate body", "Apply rubber pad", "Press anti-twist pins"]}),
    # times
    ("times", "How long does pressing the indexing bearing take on PNH5?", {"pattern": r"\b45\b"}),
    ("times", "Total assembly time for one panoramic head?", {"pattern": r"\b405\b|\b6\.75\s*min"}),
    ("times", "How much time is allowed for step 5 of the gimbal head?", {"pattern": r"\b30\b|\b0\.5\s*min"}),
    ("times", "what's the overall time to build a GMH9, all steps added up", {"pattern": r"\b375\b|\b6\.25\s*min"}),
    ("times", "How long does the laser marking take on the camera plate?", {"pattern": r"\b50\b"}),
    ("times", "If I sum the step times of CPL8, what do I get?", {"pattern": r"\b215\b"}),
    ("times", "How long does it take to bolt the swing arm on the gimbal head?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    # counts
    ("counts", "How many steps are in the TWH2 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many operations does the gimbal head take", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools are used on the camera plate?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many M5 cap screws go into one panoramic head?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "By how many steps is the three-way head longer than the gimbal head?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "How many distinct part numbers does GMH9 use?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "Which products need the dispensing gun?", products("PNH5", "TWH2")),
    ("products_using", "What products is the torque screwdriver used on?", products("CPL8", "GMH9")),
    ("products_using", "Where do we use part p12331?", products("CPL8", "GMH9")),
    ("products_using", "Which assemblies take the bubble level p12323?", products("PNH5", "TWH2")),
    ("products_using", "Which of our heads and plates use the M5 cap screws p12325?",
     products("PNH5", "TWH2", "GMH9")),
    ("products_using", "Which products call for a hex key?", products("PNH5", "TWH2", "GMH9")),
    # loose_step
    ("loose_step", "On the camera plate, what's the step called where the rubber gets stuck on top?",
     {"all": ["Apply rubber pad"]}),
    ("loose_step", "In the panoramic head, which step is the one where the little spirit level is glued in?",
     {"all": ["Glue bubble level"]}),
    ("loose_step", "For the three-way head, which operation pushes the axle through the housing?",
     {"all": ["Press tilt axle"]}),
    ("loose_step", "What tool do they use when the centimetre scale is put on the CPL8?", {"all": ["laser marker"]}),
    ("loose_step", "On GMH9, which part goes on when the clamp is slid onto the foot of the base arm?",
     {"ids": ["p12326"]}),
    ("loose_step", "TWH2: the bit where the handle gets screwed onto the axle, what tool is that?",
     {"all": ["torque wrench"]}),
    # part_ref
    ("part_ref", "What is p12329 used for?", {"all": ["anti-twist pin"]}),
    ("part_ref", "How many of part p12338 does the gimbal head need?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "what is p12336", {"all": ["camera platform"]}),
    ("part_ref", "In which step does p12322 get fitted?", {"all": ["Fit detent plate"]}),
    ("part_ref", "How many p12325 go into one TWH2?", {"pattern": r"\b4\b|\bfour\b"}),
    # refuse
    ("refuse", "How long does the friction check take on the three-way head?", {"refuse": True}),
    ("refuse", "What torque are the cap screws on the panoramic head tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the rubber pad for the camera plate?", {"refuse": True}),
    ("refuse", "What's the total assembly time of a TWH2?", {"refuse": True}),
    ("refuse", "How much does a finished gimbal head weigh?", {"refuse": True}),
    ("refuse", "Which adhesive, by brand or type, is used for the bubble level on PNH5?", {"refuse": True}),
    ("refuse", "What is the first step of the levelling base LVB3?", {"refuse": True}),
    ("refuse", "How heavy is the test weight loaded during the GMH9 balance check, in kg?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, question, expect in Q:
            fh.write(json.dumps({"category": cat, "question": question, "expect": expect}) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
