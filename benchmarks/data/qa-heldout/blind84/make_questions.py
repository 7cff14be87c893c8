"""Write questions.jsonl of the blind84 held-out set (run from this folder). Expectations follow docs/ and `kb show`."""

import json
from pathlib import Path


def prod(*yes, no=()):
    e = {"pattern": "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in yes)}
    if no:
        e["none"] = list(no)
    return e


Q = [
    # first_last
    ("first_last", "Which operation opens the DHR4 routing?", {"all": ["Press roller bearing"]}),
    ("first_last", "What is the final operation on the landing button LBT2?", {"all": ["Function test"]}),
    ("first_last", "On the rope clamp RCL6, what gets done first?", {"all": ["Place clamp body"]}),
    ("first_last", "Please confirm the last step of RCL6.", {"all": ["Visual check"]}),
    ("first_last", "Where does assembly of the LDL5 door lock start?", {"all": ["Mount lock base"]}),
    ("first_last", "What does the door hanger roller end with?", {"all": ["Spin test"]}),
    # product_tools
    ("product_tools", "List every tool needed to build DHR4.",
     {"all": ["bearing press", "torque wrench", "tyre press", "open-end spanner", "roller test rig"]}),
    ("product_tools", "Which tools does the LBT2 landing button require?",
     {"all": ["housing nest", "ESD tweezers", "soldering iron", "snap fixture", "torque driver", "button tester"]}),
    ("product_tools", "What equipment is used across the whole RCL6 instruction?",
     {"all": ["clamp fixture", "rubber mallet", "torque wrench", "tag pliers", "go/no-go gauge"]}),
    ("product_tools", "Give me the complete tool list for the landing door lock.",
     {"all": ["lock fixture", "bearing press", "ESD tweezers", "spring hook", "torque driver", "contact tester"]}),
    ("product_tools", "what tooling does an operator need at hand for the door hanger roller, all of it",
     {"all": ["bearing press", "torque wrench", "tyre press", "open-end spanner", "roller test rig"]}),
    # product_parts
    ("product_parts", "Which parts make up DHR4?",
     {"ids": ["p7701", "p7702", "p7703", "p7704", "p7705", "p7706", "p7707"]}),
    ("product_parts", "Give the full bill of material of the landing button LBT2.",
     {"ids": ["p7711", "p7712", "p7713", "p7714", "p7715", "p7716", "p7717"]}),
    ("product_parts", "What part numbers are consumed by the rope clamp?",
     {"ids": ["p7721", "p7722", "p7723", "p7724", "p7725", "p7707"]}),
    ("product_parts", "list all components of LDL5",
     {"ids": ["p7731", "p7732", "p7733", "p7734", "p7735", "p7736", "p7717"]}),
    # before_after
    ("before_after", "What has to be finished directly before the lock nut is tightened on DHR4?",
     {"all": ["Mount polyurethane tyre", "Fit eccentric cam"], "none": ["Spin test"]}),
    ("before_after", "On LBT2, which operation follows op 60 immediately?",
     {"all": ["Function test"], "none": ["Place button housing"]}),
    ("before_after", "Must the microswitch be inserted before the push cap goes in on LBT2?", {"yes": True}),
    ("before_after", "Is fitting the LED ring a prerequisite for soldering the switch leads on LBT2?", {"yes": False}),
    ("before_after", "Which step comes right after Fit U-bolts on RCL6?",
     {"all": ["Tighten hex nuts"], "none": ["Attach rope tag"]}),
    ("before_after", "On LDL5, what must be done immediately before the hook spring is hung?",
     {"all": ["Fit latch hook"], "none": ["Install contact bridge"]}),
    ("before_after", "Name everything that has to be completed before the spin test of DHR4, not just the step before it.",
     {"all": ["Press roller bearing", "Fit axle bolt", "Mount polyurethane tyre", "Fit eccentric cam",
              "Tighten lock nut"]}),
    # times
    ("times", "How long does step 3 of DHR4 take?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "What is the total cycle time of the landing button?", {"pattern": r"\b210\b|3\.5 min"}),
    ("times", "Time allowed for soldering the switch leads on LBT2?", {"pattern": r"\b40\b"}),
    ("times", "How much time is planned for putting the contact bridge into the LDL5 lock?",
     {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "Sum of all step times for LDL5, please.", {"pattern": r"\b390\b|6\.5 min"}),
    ("times", "What's the overall assembly time of the door hanger roller DHR4?", {"pattern": r"\b350\b"}),
    ("times", "Step 6 of LDL5 - how long is it?", {"pattern": r"\b120\b|\b2 min"}),
    # counts
    ("counts", "How many steps does LBT2 have?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Number of operations in the rope clamp instruction?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools are used on DHR4?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many distinct part numbers go into LDL5?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many washers are fitted on one RCL6 rope clamp?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "Counting each tool once, how many tools does the LBT2 routing call for?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "Which products use a torque wrench?", prod("dhr4", "rcl6", no=["LBT2", "LDL5"])),
    ("products_using", "Where is the torque driver needed?", prod("lbt2", "ldl5", no=["DHR4", "RCL6"])),
    ("products_using", "Which assemblies take part p7707?", prod("dhr4", "rcl6", no=["LBT2", "LDL5"])),
    ("products_using", "Which products need ESD tweezers?", prod("lbt2", "ldl5", no=["DHR4", "RCL6"])),
    ("products_using", "On which products is the bearing press used?", prod("dhr4", "ldl5", no=["LBT2", "RCL6"])),
    ("products_using", "What products are the M3 screws p7717 built into?", prod("lbt2", "ldl5", no=["DHR4", "RCL6"])),
    # loose_step
    ("loose_step", "On DHR4, which tool is used for the bit where the tyre goes onto the rim?", {"all": ["tyre press"]}),
    ("loose_step", "In the landing button, which step is the one where the little spring goes in under the cap?",
     {"all": ["Insert push cap"]}),
    ("loose_step", "For RCL6, what tool do they use for knocking the wedges in?", {"all": ["rubber mallet"]}),
    ("loose_step", "LDL5: which part goes in when the safety contact is set into its carrier?", {"ids": ["p7734"]}),
    ("loose_step", "On the door hanger roller, how long does putting on the height-adjustment cam take?",
     {"pattern": r"\b45\b"}),
    ("loose_step", "On RCL6, what do they do right after crimping the tag on?", {"all": ["Visual check"]}),
    # part_ref
    ("part_ref", "What is p7705?", {"all": ["eccentric cam"]}),
    ("part_ref", "How many of p7724 go into RCL6?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Which step fits part p7713?", {"all": ["Fit LED ring"]}),
    ("part_ref", "In which operation of LDL5 is p7735 used?", {"all": ["Hang hook spring"]}),
    ("part_ref", "How many p7717 screws does LDL5 need?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "How long does it take to insert the wedges on RCL6?", {"refuse": True}),
    ("refuse", "What is the total assembly time of the rope clamp?", {"refuse": True}),
    ("refuse", "What torque is the axle bolt on DHR4 tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the microswitch for the landing button?", {"refuse": True}),
    ("refuse", "What does the braille plate of LBT2 cost?", {"refuse": True}),
    ("refuse", "What test voltage does the electrical safety test of LDL5 use?", {"refuse": True}),
    ("refuse", "How many landing buttons are built per shift?", {"refuse": True}),
    ("refuse", "What material is the RCL6 clamp body made of?", {"refuse": True}),
]

if __name__ == "__main__":
    out = Path(__file__).resolve().parent / "questions.jsonl"
    with out.open("w") as f:
        for c, q, e in Q:
            f.write(json.dumps({"category": c, "question": q, "expect": e}) + "\n")
    print(len(Q), "questions")
