"""Write questions.jsonl of the blind333 held-out set (run from this folder).

    python3 make_questions.py

Every expectation follows the committed documents as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def has(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, in any order."""
    return "".join(rf"(?=[\s\S]*\b{i}\b)" for i in ids)


PHD6_TOOLS = ["collet fixture", "arbor press", "threadlocker dispenser", "hex driver", "torque driver",
              "prop balancer", "laser marker"]
FAH2_TOOLS = ["hinge fixture", "spring tweezers", "grease brush", "alignment pin", "arbor press",
              "circlip pliers", "fold test rig"]
QPH5_TOOLS = ["collet fixture", "ball tweezers", "grease brush", "ring press", "torque driver",
              "prop balancer", "release test gauge"]
AHK9_TOOLS = ["hinge fixture", "arbor press", "spring tweezers", "torque driver", "fold test rig"]

Q = [
    # first_last
    ("first_last", "What's the very first thing you do when building a PHD6 hub?", {"all": ["Clamp hub body"]}),
    ("first_last", "Which operation closes out the PHD6 routing?", {"all": ["Mark serial number"]}),
    ("first_last", "Where does the FAH2 hinge assembly start?", {"all": ["Load hinge base"]}),
    ("first_last", "what is the final op on the folding arm hinge FAH2", {"all": ["Fold test"]}),
    ("first_last", "Last step for the quick-release hub QPH5?", {"all": ["Release test"]}),
    ("first_last", "On AHK9, which operation comes first?", {"all": ["Load bracket"]}),
    # product_tools
    ("product_tools", "Which tools do I need to have at the station to build a PHD6?",
     {"all": PHD6_TOOLS, "none": ["hinge fixture", "ring press"]}),
    ("product_tools", "List all the tooling used on the folding arm hinge FAH2.",
     {"all": FAH2_TOOLS, "none": ["torque driver", "collet fixture"]}),
    ("product_tools", "What equipment does the QPH5 assembly call for?",
     {"all": QPH5_TOOLS, "none": ["arbor press", "hex driver"]}),
    ("product_tools", "tools for AHK9?", {"all": AHK9_TOOLS, "none": ["grease brush", "circlip pliers"]}),
    ("product_tools", "Does the FAH2 hinge need a torque driver anywhere?", {"yes": False}),
    # product_parts
    ("product_parts", "Give me the full parts list for the drone propeller hub PHD6.",
     {"ids": [f"p109{n:02d}" for n in range(0, 9)]}),
    ("product_parts", "Which part numbers go into an FAH2?", {"ids": [f"p109{n}" for n in range(10, 16)]}),
    ("product_parts", "What parts are consumed when assembling one QPH5?",
     {"ids": ["p10916", "p10917", "p10918", "p10905", "p10908"]}),
    ("product_parts", "Bill of materials for AHK9, please.",
     {"ids": ["p10919", "p10912", "p10913", "p10906", "p10905"]}),
    # before_after
    ("before_after", "On PHD6, what has to be finished immediately before the spinner cap can be fitted?",
     {"all": ["Insert shaft adapter", "Mount propeller blades"], "none": ["Balance hub", "Mark serial number"]}),
    ("before_after", "For FAH2, list everything that must already be done before the hinge pin gets pressed in.",
     {"all": ["Load hinge base", "Insert detent spring", "Mount locking lever", "Grease knuckle", "Align knuckle"],
      "none": ["Fit retaining clip", "Fold test"]}),
    ("before_after", "Once the threadlocker has been dosed on a PHD6, which step follows it?",
     {"all": ["Mount propeller blades"], "none": ["Press bearings", "Insert shaft adapter", "Clamp hub body"]}),
    ("before_after", "After the locking balls are in on QPH5, what operations are still left to do?",
     {"all": ["Mount lock ring", "Fasten lock ring", "Balance hub", "Release test"],
      "none": ["Grease centre bore", "Clamp quick-release base"]}),
    ("before_after", "What does the AHK9 operator do right after pressing the hinge pin?",
     {"all": ["Insert detent spring"], "none": ["Load bracket", "Fold test"]}),
    ("before_after", "On the FAH2 line, does greasing the knuckle have to wait until the detent spring is in?",
     {"yes": False}),
    ("before_after", "Which steps need to be complete before the lock ring is mounted on QPH5?",
     {"all": ["Insert locking balls", "Grease centre bore"], "none": ["Fasten lock ring", "Balance hub", "Release test"]}),
    # times
    ("times", "How long does step 5 on PHD6 take?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "What's the total assembly time for one PHD6 propeller hub?", {"pattern": r"\b405\b|\b6\.75\s*min"}),
    ("times", "How much time is allowed for op 50 on the FAH2?", {"pattern": r"\b45\b"}),
    ("times", "Adding up all the operations, how long does an FAH2 take to build?", {"pattern": r"\b290\b"}),
    ("times", "How long is the fold test on the AHK9 arm hinge?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "Total build time for AHK9?", {"pattern": r"\b245\b"}),
    ("times", "On PHD6, how many seconds does balancing the hub take?", {"pattern": r"\b120\b|\b2\s*min"}),
    # counts
    ("counts", "How many steps are in the PHD6 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many operations does the AHK9 process have?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many different part numbers does QPH5 use?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many distinct tools are needed for the FAH2 hinge?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many propeller blades go on one PHD6?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "Number of steps to assemble QPH5?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Which products are built with the torque driver?",
     {"pattern": has("PHD6", "QPH5", "AHK9"), "none": ["FAH2"]}),
    ("products_using", "Where is the arbor press used - which assemblies?",
     {"pattern": has("PHD6", "FAH2", "AHK9"), "none": ["QPH5"]}),
    ("products_using", "Which products contain part p10905?",
     {"pattern": has("PHD6", "QPH5", "AHK9"), "none": ["FAH2"]}),
    ("products_using", "What do we use the grease brush on?",
     {"pattern": has("FAH2", "QPH5"), "none": ["PHD6", "AHK9"]}),
    ("products_using", "Which of our products have a hinge pin in them?",
     {"pattern": has("FAH2", "AHK9"), "none": ["PHD6", "QPH5"]}),
    ("products_using", "Balance stickers - which products need them?",
     {"pattern": has("PHD6", "QPH5"), "none": ["FAH2", "AHK9"]}),
    # loose_step
    ("loose_step", "On PHD6, which step is where the bearings get pushed into the hub?", {"all": ["Press bearings"]}),
    ("loose_step", "In the FAH2 routing, what's the op where the little clip snaps onto the end of the pin?",
     {"all": ["Fit retaining clip"]}),
    ("loose_step", "Which QPH5 step is the one where the balls get dropped into the holes?",
     {"all": ["Insert locking balls"]}),
    ("loose_step", "For AHK9, which operation is the one where the screws get threadlocker and are done up?",
     {"all": ["Tighten clamp screws"]}),
    ("loose_step", "What tool do I use on PHD6 for the part where the serial gets lasered onto the flange?",
     {"all": ["laser marker"]}),
    ("loose_step", "On FAH2, what's used when you line the knuckle up with the base lugs?",
     {"all": ["alignment pin"]}),
    # part_ref
    ("part_ref", "What is p10907?", {"all": ["spinner cap"]}),
    ("part_ref", "How many p10918 go into a QPH5?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "what's part p10915 for", {"all": ["retaining clip"]}),
    ("part_ref", "How many of the p10905 screws does one PHD6 take?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Which FAH2 step uses p10911?", {"all": ["Grease knuckle"]}),
    # refuse
    ("refuse", "How long does it take to assemble a QPH5?", {"refuse": True}),
    ("refuse", "What torque do the M2 screws on the PHD6 spinner cap get tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the ball bearings for the propeller hub?", {"refuse": True}),
    ("refuse", "What does one PHD6 hub cost to make?", {"refuse": True}),
    ("refuse", "How many FAH2 hinges are we supposed to build per shift?", {"refuse": True}),
    ("refuse", "What material are the PHD6 propeller blades made of?", {"refuse": True}),
    ("refuse", "What's the maximum allowed imbalance when balancing the QPH5?", {"refuse": True}),
    ("refuse", "What press force is used for the hinge pin on FAH2?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
