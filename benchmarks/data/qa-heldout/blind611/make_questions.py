"""Write questions.jsonl of the blind611 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` reads them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(yes, no=()):
    """Whole-word pattern that every product in `yes` is named; `no` products go to none."""
    pat = "(?s)^" + "".join(rf"(?=.*\b{p}\b)" for p in yes)
    e = {"pattern": pat}
    if no:
        e["none"] = list(no)
    return e


BLM4_TOOLS = ["stator press", "rotor guide", "torque screwdriver", "bearing press", "gearbox fixture",
              "crimping pliers", "motor test rig"]
HHS6_TOOLS = ["housing nest", "ESD tweezers", "magnet inserter", "soldering station", "snap fixture",
              "potting dispenser", "torque screwdriver", "calibration gauge"]
UHS3_TOOLS = ["assembly fixture", "ring mandrel", "ESD tweezers", "soldering station", "connector pliers",
              "torque screwdriver", "echo test target"]
TLD5_TOOLS = ["stator press", "rotor guide", "snap fixture", "spindle wrench", "connector pliers", "grease gun",
              "motor test rig"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building a BLM4?", {"all": ["Press stator"]}),
    ("first_last", "And what's the last operation on BLM4 before it leaves the cell?", {"all": ["Run test"]}),
    ("first_last", "Where do I begin on the hall height sensor HHS6?", {"all": ["Load sensor housing"]}),
    ("first_last", "Which operation closes out the HHS6 routing?", {"all": ["Calibrate output"]}),
    ("first_last", "how does the UHS3 assembly start", {"all": ["Mount transducer"]}),
    ("first_last", "What do we finish the telescopic leg drive with?", {"all": ["Load test"]}),
    # product_tools
    ("product_tools", "Which tools do I need to put together BLM4?", {"all": BLM4_TOOLS}),
    ("product_tools", "List every tool used on the HHS6 hall sensor.", {"all": HHS6_TOOLS}),
    ("product_tools", "what tooling does UHS3 call for?", {"all": UHS3_TOOLS}),
    ("product_tools", "Tools for the telescopic leg drive TLD5, please.", {"all": TLD5_TOOLS}),
    ("product_tools", "Is the torque screwdriver needed anywhere on TLD5?", {"yes": False}),
    # product_parts
    ("product_parts", "Which parts go into BLM4?",
     {"ids": ["p15520", "p15521", "p15522", "p15523", "p15524", "p15525", "p15526", "p15527"]}),
    ("product_parts", "Give me the bill of materials for the hall height sensor.",
     {"ids": ["p15523", "p15524", "p15528", "p15529", "p15530", "p15531", "p15532", "p15533"]}),
    ("product_parts", "What components end up in a UHS3?",
     {"ids": ["p15524", "p15530", "p15533", "p15534", "p15535", "p15536", "p15537"]}),
    ("product_parts", "parts list for TLD5?",
     {"ids": ["p15521", "p15522", "p15523", "p15527", "p15538", "p15539"]}),
    # before_after
    ("before_after", "What are the direct predecessors of step 4 on BLM4?",
     {"all": ["Insert rotor", "Fit hall board"], "none": ["Mount gearbox", "Connect motor cable", "Run test"]}),
    ("before_after", "On BLM4, once the end shield is pressed on, which steps can start next?",
     {"all": ["Mount gearbox", "Connect motor cable"], "none": ["Insert rotor", "Fit hall board"]}),
    ("before_after", "Could the gearbox be mounted on BLM4 before the hall board is fitted?", {"yes": False}),
    ("before_after", "What does op 50 on HHS6 have to wait for directly?",
     {"all": ["Insert target magnet", "Solder sensor cable"],
      "none": ["Pot electronics", "Close cover", "Calibrate output"]}),
    ("before_after", "Everything that has to be done before the electronics are potted on HHS6, all the way back?",
     {"all": ["Load sensor housing", "Place hall board", "Insert target magnet", "Solder sensor cable",
              "Fit magnet carrier"], "none": ["Close cover", "Calibrate output"]}),
    ("before_after", "Before I solder the transducer leads on UHS3, what needs to be finished?",
     {"all": ["Fit damping ring", "Place driver board"],
      "none": ["Connect sensor cable", "Close housing", "Echo test"]}),
    ("before_after", "What comes straight after connecting the sensor cable on the UHS3?",
     {"all": ["Close housing"], "none": ["Solder transducer leads", "Mount transducer"]}),
    ("before_after", "On TLD5, which operations are still left to do once the lead screw is threaded in?",
     {"all": ["Connect motor cable", "Grease lead screw", "Load test"],
      "none": ["Press stator", "Insert rotor", "Snap hall board"]}),
    # times
    ("times", "How long does step 5 of BLM4 take?", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "total build time for one BLM4 motor?", {"pattern": r"\b565\b|\b9 ?min\w*,? (and )?25"}),
    ("times", "How much time is given for pressing the end shield on the BLM4?", {"pattern": r"\b40\b"}),
    ("times", "On HHS6, how long does teaching the zero point take?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "What's the time for op 40 on the HHS6 sheet?", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "How long is the whole HHS6 routing, added up?", {"pattern": r"\b320\b|\b5 ?min\w*,? (and )?20"}),
    ("times", "How long do we spend greasing the lead screw on TLD5?", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    # counts
    ("counts", "How many steps are there in the BLM4 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many operations does HHS6 have", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different part numbers does the UHS3 use?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Number of distinct tools on the hall height sensor?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different parts go into TLD5?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "BLM4: how many distinct parts in total?", {"pattern": r"\b8\b|\beight\b"}),
    # products_using
    ("products_using", "Which products use the torque screwdriver?", products(["BLM4", "HHS6", "UHS3"], ["TLD5"])),
    ("products_using", "Which products are the ESD tweezers needed for?",
     products(["HHS6", "UHS3"], ["BLM4", "TLD5"])),
    ("products_using", "What assemblies call for the connector pliers?", products(["TLD5", "UHS3"], ["BLM4", "HHS6"])),
    ("products_using", "Which products is part p15523 built into?", products(["BLM4", "HHS6", "TLD5"], ["UHS3"])),
    ("products_using", "Which products take a sensor cable?", products(["HHS6", "UHS3"], ["BLM4", "TLD5"])),
    ("products_using", "Is the rotor p15522 shared between products? Which ones use it?",
     products(["BLM4", "TLD5"], ["HHS6", "UHS3"])),
    # loose_step
    ("loose_step", "On BLM4, which step is the one where the wires get crimped?", {"all": ["Connect motor cable"]}),
    ("loose_step", "The bit on HHS6 where the board cavity gets filled up with resin - which operation is that?",
     {"all": ["Pot electronics"]}),
    ("loose_step", "In UHS3, which step has the foam ring going on?", {"all": ["Fit damping ring"]}),
    ("loose_step", "What tool do I use when greasing up the thread on TLD5?", {"all": ["grease gun"]}),
    ("loose_step", "What part goes on when the gearbox is put onto the BLM4 motor?", {"ids": ["p15526"]}),
    ("loose_step", "which tool do I pick up for laying the driver board into the UHS3 housing",
     {"all": ["ESD tweezers"]}),
    # part_ref
    ("part_ref", "What is p15536?", {"all": ["damping ring"]}),
    ("part_ref", "How many p15524 go into one UHS3?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "what's part p15539 for?", {"all": ["lead screw"]}),
    ("part_ref", "How many of part p15524 does the HHS6 need?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p15531 - which step puts that in?", {"all": ["Fit magnet carrier"]}),
    # refuse
    ("refuse", "What torque should the torque screwdriver be set to for BLM4?", {"refuse": True}),
    ("refuse", "How long does it take to close the housing on UHS3?", {"refuse": True}),
    ("refuse", "What's the total assembly time of the ultrasonic height sensor?", {"refuse": True}),
    ("refuse", "Who supplies the planetary gearbox?", {"refuse": True}),
    ("refuse", "What is the maximum stroke of the telescopic leg drive?", {"refuse": True}),
    ("refuse", "Which grease type is specified for the TLD5 lead screw?", {"refuse": True}),
    ("refuse", "What's the first step for the DSK8 desk frame?", {"refuse": True}),
    ("refuse", "How much does it cost to build one BLM4?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
