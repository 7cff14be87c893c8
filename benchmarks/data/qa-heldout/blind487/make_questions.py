"""Write questions.jsonl of the blind487 held-out set (run from this folder).

    python make_questions.py

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids):
    """A pattern that needs every product ID as a whole word, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


HST62_TOOLS = ["hot knife", "bar-tack sewing machine", "threading hook", "roller press", "clip pliers",
               "stretch gauge"]
PTB48_TOOLS = ["assembly nest", "cell insertion jig", "arbor press", "spot welder", "snap fixture",
               "soldering iron", "torque driver", "label applicator", "battery tester"]
HBP15_TOOLS = ["assembly fixture", "cell insertion jig", "soldering iron", "torque driver", "clip pliers",
               "battery tester"]
HHS27_TOOLS = ["hot knife", "threading hook", "bar-tack sewing machine", "clip pliers", "stretch gauge"]

HST62_PARTS = ["p13460", "p13461", "p13462", "p13463", "p13464", "p13465"]
PTB48_PARTS = ["p13466", "p13467", "p13468", "p13469", "p13470", "p13471", "p13472", "p13473", "p13474"]
HBP15_PARTS = ["p13475", "p13467", "p13476", "p13477", "p13478", "p13473", "p13465"]
HHS27_PARTS = ["p13479", "p13461", "p13463", "p13465"]

Q = [
    # first_last (6)
    ("first_last", "Name the very first operation on the HST62 headlamp strap.", {"all": ["Cut elastic band"]}),
    ("first_last", "What is the final operation on the PTB48 battery pack?", {"all": ["Charge-discharge test"]}),
    ("first_last", "Which step gets the HBP15 assembly started?", {"all": ["Place battery box"]}),
    ("first_last", "State the closing operation for the helmet strap HHS27.", {"all": ["Stretch test"]}),
    ("first_last", "what does the operator do last on HST62", {"all": ["Stretch inspection"]}),
    ("first_last", "HHS27 - what gets done first?", {"all": ["Cut rubber band"]}),
    # product_tools (5)
    ("product_tools", "List every tool you need to build an HHS27.", {"all": HHS27_TOOLS}),
    ("product_tools", "Which tools does the HBP15 battery pack call for?", {"all": HBP15_TOOLS}),
    ("product_tools", "Name all the tools an operator will handle on the HST62 strap.", {"all": HST62_TOOLS}),
    ("product_tools", "What equipment is used across the whole PTB48 routing?", {"all": PTB48_TOOLS}),
    ("product_tools", "Does the helmet strap HHS27 need the roller press at any point?", {"yes": False}),
    # product_parts (4)
    ("product_parts", "Which part numbers go into HST62?", {"ids": HST62_PARTS}),
    ("product_parts", "Give me the full parts list for the PTB48 power tool pack.", {"ids": PTB48_PARTS}),
    ("product_parts", "What parts get fitted on the HBP15 headlamp battery pack?", {"ids": HBP15_PARTS}),
    ("product_parts", "Name every part in the HHS27 helmet strap, with its number.", {"ids": HHS27_PARTS}),
    # before_after (7)
    ("before_after", "On HST62, what has to be finished immediately before the grip strip is pressed in?",
     {"all": ["Thread lamp bracket", "Sew reflective tab"], "none": ["Attach cable clips", "Stretch inspection"]}),
    ("before_after", "On the PTB48 routing, which operation comes directly after the nickel strips are welded?",
     {"all": ["Solder BMS board"], "none": ["Press upper cell holder", "Insert cells", "Load lower cell holder"]}),
    ("before_after", "List all operations that must be complete, directly or indirectly, before the BMS board "
     "is soldered on PTB48.",
     {"all": ["Load lower cell holder", "Insert cells", "Press upper cell holder", "Weld nickel strips",
              "Snap contact block"],
      "none": ["Close housing", "Apply rating label", "Charge-discharge test"]}),
    ("before_after", "In HBP15, which steps does connecting the lamp lead wait on directly?",
     {"all": ["Insert cells", "Solder charge socket"], "none": ["Close lid", "Clip lead to strap", "Charge test"]}),
    ("before_after", "Once the lid is closed on an HBP15, what is the next step?",
     {"all": ["Clip lead to strap"], "none": ["Insert cells", "Solder charge socket"]}),
    ("before_after", "For HHS27, which step follows sewing on the reflective tab?",
     {"all": ["Attach cable clips"], "none": ["Fit slide buckle", "Cut rubber band"]}),
    ("before_after", "Which HST62 operations can only start once the reflective tab has been sewn on?",
     {"all": ["Press in grip strip", "Attach cable clips", "Stretch inspection"],
      "none": ["Thread lamp bracket", "Sew buckle loop", "Cut elastic band"]}),
    # times (7)
    ("times", "How long does step 4 of HST62 take?", {"pattern": r"\b40\b"}),
    ("times", "State the time allowed for spot-welding the nickel strips on PTB48.",
     {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "What is the total assembly time of the HST62 strap?", {"pattern": r"\b340\b|5 min 40|5\.67 min"}),
    ("times", "Total work content for one PTB48, please.", {"pattern": r"\b510\b|\b8\.5 min|8 min 30"}),
    ("times", "How many seconds does the stretch test on the helmet strap HHS27 take?", {"pattern": r"\b90\b"}),
    ("times", "What's the cycle time of op 60 on the PTB48 sheet?", {"pattern": r"\b75\b"}),
    ("times", "Add up all the step times for HHS27 - what do you get?", {"pattern": r"\b235\b|3 min 55"}),
    # counts (6)
    ("counts", "How many steps are in the PTB48 routing?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "Count the operations for HHS27.", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many different tools does the HST62 strap need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many lithium-ion cells go into one PTB48 pack?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many distinct part numbers does HBP15 use?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many cable clips are fitted on the helmet strap HHS27?", {"pattern": r"\b3\b|\bthree\b"}),
    # products_using (6)
    ("products_using", "Which products use the clip pliers?",
     {"pattern": prods("HST62", "HBP15", "HHS27"), "none": ["PTB48"]}),
    ("products_using", "For which products is the soldering iron needed?",
     {"pattern": prods("PTB48", "HBP15"), "none": ["HST62", "HHS27"]}),
    ("products_using", "Which products have the self-tapping screws in them?",
     {"pattern": prods("PTB48", "HBP15"), "none": ["HST62", "HHS27"]}),
    ("products_using", "Name the products where the hot knife is used.",
     {"pattern": prods("HST62", "HHS27"), "none": ["PTB48", "HBP15"]}),
    ("products_using", "Which products is the lithium-ion cell built into?",
     {"pattern": prods("PTB48", "HBP15"), "none": ["HST62", "HHS27"]}),
    ("products_using", "Is the reflective tab used on more than one product? Which ones?",
     {"pattern": prods("HST62", "HHS27"), "none": ["PTB48", "HBP15"]}),
    # loose_step (6)
    ("loose_step", "On HST62, which step is the bit where the grippy silicone goes on the inside of the strap?",
     {"all": ["Press in grip strip"]}),
    ("loose_step", "Which PTB48 operation joins the battery management electronics on, and with what tool?",
     {"all": ["Solder BMS board", "soldering iron"]}),
    ("loose_step", "In HBP15, what's the step called where the USB-C port gets attached?",
     {"all": ["Solder charge socket"]}),
    ("loose_step", "HHS27: which step is the one where the reflector patch gets stitched on?",
     {"all": ["Sew reflective tab"]}),
    ("loose_step", "Which step on the PTB48 is where the sticker with the ratings goes on the housing?",
     {"all": ["Apply rating label"]}),
    ("loose_step", "On HBP15, name the step where the lamp cable gets fixed along the strap.",
     {"all": ["Clip lead to strap"]}),
    # part_ref (5)
    ("part_ref", "What is p13464 for?", {"all": ["grip strip"]}),
    ("part_ref", "How many of part p13469 does one PTB48 need?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Which step installs p13476?", {"all": ["Solder charge socket"]}),
    ("part_ref", "What is part p13479 and which product is it in?",
     {"all": ["rubber helmet band"], "pattern": r"\bHHS27\b"}),
    ("part_ref", "How many of p13473 does an HBP15 take?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse (8)
    ("refuse", "How long does the charge test on HBP15 take?", {"refuse": True}),
    ("refuse", "What is the total assembly time for the HBP15 battery pack?", {"refuse": True}),
    ("refuse", "What torque are the HBP15 lid screws tightened to?", {"refuse": True}),
    ("refuse", "What is the capacity in mAh of the PTB48 pack?", {"refuse": True}),
    ("refuse", "Who supplies the elastic band for HST62?", {"refuse": True}),
    ("refuse", "What welding current is set on the spot welder for the nickel strips?", {"refuse": True}),
    ("refuse", "What colour is the reflective tab on the HST62 strap?", {"refuse": True}),
    ("refuse", "What is the first operation for the bike light mount BLM3?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for category, question, expect in Q:
            fh.write(json.dumps({"category": category, "question": question, "expect": expect}) + "\n")


if __name__ == "__main__":
    main()
