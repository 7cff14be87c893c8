"""Write questions.jsonl of the blind257 held-out set (run from this folder)."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids):
    """Pattern: every product named as a whole word, in any order."""
    return "(?s)^" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


LCY4_TOOLS = ["cylinder fixture", "plug insertion tool", "pin tweezers", "ESD tweezers", "torque driver", "lock tester"]
KPD7_TOOLS = ["keypad nest", "mat press", "ESD tweezers", "torque driver", "gasket applicator", "snap fixture",
              "keypad tester"]
ECY2_TOOLS = ["cylinder fixture", "contact pliers", "ESD tweezers", "torque driver", "seal press", "lock tester"]
LCY4_PARTS = [f"p{n}" for n in range(4860, 4868)]
KPD7_PARTS = [f"p{n}" for n in range(4867, 4875)]
ECY2_PARTS = ["p4875", "p4876", "p4864", "p4877", "p4867", "p4878"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done on the LCY4 cylinder?", {"all": ["Mount cylinder housing"]}),
    ("first_last", "How does the KPD7 keypad build end?", {"all": ["Keypad test"]}),
    ("first_last", "which step starts off the ECY2 knob cylinder", {"all": ["Clamp knob cylinder body"]}),
    ("first_last", "Last operation for ECY2?", {"all": ["Function test"]}),
    ("first_last", "What do we open the KPD7 routing with?", {"all": ["Load front bezel"]}),
    ("first_last", "What's the final job on an LCY4 before it leaves the bench?", {"all": ["Function test"]}),
    # product_tools
    ("product_tools", "Which tools do I need to build the LCY4?", {"all": LCY4_TOOLS}),
    ("product_tools", "List every tool used on the KPD7 keypad.", {"all": KPD7_TOOLS}),
    ("product_tools", "What tooling does the ECY2 line need?", {"all": ECY2_TOOLS}),
    ("product_tools", "Do we need a seal press for the LCY4?", {"yes": False}),
    ("product_tools", "Which tools does the KPD7 need that the LCY4 doesn't use?",
     {"all": ["keypad nest", "mat press", "gasket applicator", "snap fixture", "keypad tester"],
      "none": ["lock tester", "pin tweezers", "cylinder fixture", "plug insertion tool"]}),
    # product_parts
    ("product_parts", "Which parts go into an LCY4?", {"ids": LCY4_PARTS}),
    ("product_parts", "Give me the parts list for the KPD7 keypad.", {"ids": KPD7_PARTS}),
    ("product_parts", "what components does the ECY2 consume", {"ids": ECY2_PARTS}),
    ("product_parts", "Which parts do the ECY2 and the LCY4 have in common?", {"ids": ["p4864", "p4867"]}),
    # before_after
    ("before_after", "Which steps feed directly into screwing down the cam cover on LCY4?",
     {"all": ["Load pin stacks", "Connect flex cable"], "none": ["Function test"]}),
    ("before_after", "Does fitting the motor actuator on the LCY4 have to wait until the pin stacks are loaded?",
     {"yes": False}),
    ("before_after", "On LCY4, what comes right after the cylinder plug is inserted?",
     {"all": ["Load pin stacks"], "none": ["Fit motor actuator", "Function test"]}),
    ("before_after", "Everything that has to be done before the PCB gets mounted on the KPD7?",
     {"all": ["Load front bezel", "Insert key mat", "Place backlight film", "Fit NFC antenna"],
      "none": ["Apply rear gasket", "Snap back cover", "Keypad test"]}),
    ("before_after", "On the KPD7, what's the next op once the rear gasket is in?",
     {"all": ["Snap back cover"], "none": ["Mount keypad PCB"]}),
    ("before_after", "Does the NFC antenna on the KPD7 need the key mat to be in first?", {"yes": False}),
    ("before_after", "On ECY2, what is done just before the knob seal gets pressed in?",
     {"all": ["Mount thumb-turn knob"], "none": ["Insert battery"]}),
    # times
    ("times", "How long does loading the pin stacks take on the LCY4?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "Total assembly time for one LCY4?", {"pattern": r"\b425\b"}),
    ("times", "How many seconds is op 50 on the KPD7?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "what's the total build time of a KPD7 keypad", {"pattern": r"\b275\b"}),
    ("times", "How long is step 7 on the LCY4?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "Time needed to fit the NFC antenna on the keypad?", {"pattern": r"\b35\b"}),
    ("times", "If we build one LCY4 and one KPD7, how long is that altogether?", {"pattern": r"\b700\b"}),
    # counts
    ("counts", "How many steps are in the LCY4 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations does the KPD7 keypad have?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does the ECY2 need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different part numbers go into the KPD7?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "count of tools on the LCY4?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many steps does it take to put an ECY2 together?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?", {"pattern": prods("LCY4", "KPD7", "ECY2")}),
    ("products_using", "Which of our products need the lock tester?",
     {"pattern": prods("LCY4", "ECY2"), "none": ["KPD7"]}),
    ("products_using", "Where is part p4864 used?", {"pattern": prods("LCY4", "ECY2"), "none": ["KPD7"]}),
    ("products_using", "Which builds clamp their body in the cylinder fixture?",
     {"pattern": prods("LCY4", "ECY2"), "none": ["KPD7"]}),
    ("products_using", "who uses the ESD tweezers", {"pattern": prods("LCY4", "KPD7", "ECY2")}),
    ("products_using", "Which products consume p4867?", {"pattern": prods("LCY4", "KPD7", "ECY2")}),
    # loose_step
    ("loose_step", "On the LCY4, which step is the one where the pins and springs get dropped in?",
     {"all": ["Load pin stacks"]}),
    ("loose_step", "The keypad step where the rubber keys get pushed into the front - what is it called?",
     {"all": ["Insert key mat"]}),
    ("loose_step", "On the ECY2, which step puts the O-ring in?", {"all": ["Press in knob seal"]}),
    ("loose_step", "What tool is used when the contactless coil is stuck into the KPD7 bezel?",
     {"all": ["ESD tweezers"]}),
    ("loose_step", "On LCY4, what's the step where the ribbon cable gets plugged onto the motor?",
     {"all": ["Connect flex cable"]}),
    ("loose_step", "How long does snapping the rear cover on take for the keypad?", {"pattern": r"\b20\b"}),
    # part_ref
    ("part_ref", "What is p4873 for?", {"all": ["gasket"]}),
    ("part_ref", "How many of p4867 go into one KPD7?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "how many p4862 does an LCY4 take", {"pattern": r"\b5\b|\bfive\b"}),
    ("part_ref", "What is part p4876?", {"all": ["battery"]}),
    ("part_ref", "In which LCY4 step is p4866 fitted?", {"all": ["Screw cam cover"]}),
    # refuse
    ("refuse", "How long does it take to assemble an ECY2?", {"refuse": True}),
    ("refuse", "What torque do the cam cover screws on the LCY4 get?", {"refuse": True}),
    ("refuse", "What's the unit price of the NFC antenna?", {"refuse": True}),
    ("refuse", "Who supplies the micro motor actuator?", {"refuse": True}),
    ("refuse", "How long does putting the battery into the ECY2 take?", {"refuse": True}),
    ("refuse", "Which firmware version gets flashed onto the KPD7?", {"refuse": True}),
    ("refuse", "How many LCY4 cylinders do we build per shift?", {"refuse": True}),
    ("refuse", "What voltage does the keypad tester apply?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
