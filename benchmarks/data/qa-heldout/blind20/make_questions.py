"""Write questions.jsonl of the blind20 held-out set (run from this folder: python make_questions.py).

Expectations follow the committed documents in docs/ as `kb show` lists them: times in seconds,
counts as tolerant patterns, part lists as `ids`, before/after with `none` for the steps that must
not be named. Scoring rules: HELDOUT_RULES in assemplanner/bench/qa.py.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def secs(n: int) -> str:
    return rf"\b{n}\s*(s\b|sec|second)"


def count(n: int, what: str) -> str:
    return rf"\b{n}\b.*({what})"


MPT5_TOOLS = ["pipette fixture", "grease dispenser", "seal mounting cone", "adjustment key", "tweezers",
              "arbor press", "analytical balance"]
PHB3_TOOLS = ["assembly nest", "electric screwdriver", "ESD vacuum pen", "soldering iron", "hex key", "buffer test set"]
MST6_TOOLS = ["stage fixture", "Torx screwdriver", "arbor press", "hex key", "dial gauge"]
MSR2_TOOLS = ["electric screwdriver", "shaft press", "nut driver"]

MPT5_PARTS = [f"p{n}" for n in range(3601, 3615)]
MSR2_PARTS = ["p3628"] + [f"p{n}" for n in range(3661, 3672)]
MST6_PARTS = [f"p{n}" for n in range(3641, 3652)]

Q = [
    # first_last (7)
    ("first_last", "first op on MPT5?", {"all": ["Place handle shell"]}),
    ("first_last", "ph meter PHB3 - which stp comes last", {"all": ["Calibration test"]}),
    ("first_last", "MST6 starts w/ what operation", {"all": ["Mount stage plate"]}),
    ("first_last", "last thing done on the stirer MSR2?", {"all": ["Stirring test"]}),
    ("first_last", "micropipette final op?", {"all": ["Calibrate volume"]}),
    ("first_last", "opening step for asm of phb3?", {"all": ["Place housing bottom"]}),
    ("first_last", "microscope stage - whats the last stp", {"all": ["Travel check"]}),
    # product_tools (6)
    ("product_tools", "tools for asm of MPT5?", {"all": MPT5_TOOLS}),
    ("product_tools", "PHB3 tooling list pls", {"all": PHB3_TOOLS}),
    ("product_tools", "which tl needed to build the microscope stage", {"all": MST6_TOOLS}),
    ("product_tools", "stirrer MSR2 tools?", {"all": MSR2_TOOLS}),
    ("product_tools", "tool at op 40 on PHB3?", {"all": ["soldering iron"], "none": ["electric screwdriver"]}),
    ("product_tools", "MST6 stp 2 tl?", {"all": ["Torx screwdriver"], "none": ["hex key", "arbor press"]}),
    # product_parts (5)
    ("product_parts", "parts list MPT5?", {"ids": MPT5_PARTS}),
    ("product_parts", "which part numbers go into the stirrer", {"ids": MSR2_PARTS}),
    ("product_parts", "MST6 components for full asm?", {"ids": MST6_PARTS}),
    ("product_parts", "PHB3 op 20 parts?", {"ids": ["p3622", "p3634"]}),
    ("product_parts", "parts in stp 5 of the micropipette", {"ids": ["p3608", "p3609"]}),
    # before_after (9)
    ("before_after", "PHB3 op 60 comes directly after which ops?",
     {"all": ["Mount main board", "Install BNC socket"], "none": ["Place housing bottom"]}),
    ("before_after", "what follows stp 5 on MPT5 directly",
     {"all": ["Press tip cone", "Fit tip ejector"], "none": ["Attach push button", "Calibrate volume"]}),
    ("before_after", "MPT5 all stps that must be finished before Install plunger springs?",
     {"all": ["Place handle shell", "Insert piston", "Fit piston seal", "Mount volume adjuster"],
      "none": ["Press tip cone", "Fit tip ejector", "Attach push button", "Calibrate volume"]}),
    ("before_after", "immediate predecessor(s) of Close housing on the ph meter?",
     {"all": ["Fit LCD module", "Insert keypad", "Connect power jack"],
      "none": ["Place housing bottom", "Mount main board", "Install BNC socket"]}),
    ("before_after", "MST6 what comes right after insert X rack",
     {"all": ["Mount specimen holder"], "none": ["Fit Y carriage", "Install coaxial drive"]}),
    ("before_after", "stirrer: step just before attach control knob?",
     {"all": ["Insert potentiometer"], "none": ["Install control board", "Close top plate"]}),
    ("before_after", "everything downstream of op 70 on phb3?",
     {"all": ["Fit electrode holder arm", "Calibration test"],
      "none": ["Fit LCD module", "Insert keypad", "Connect power jack", "Mount main board"]}),
    ("before_after", "MPT5 stp 4 waits on which step directly",
     {"all": ["Place handle shell"], "none": ["Insert piston", "Fit piston seal"]}),
    ("before_after", "mst6 - all steps ahead of stp 4?",
     {"all": ["Mount stage plate", "Fit dovetail guide", "Insert X rack"],
      "none": ["Fit Y carriage", "Install coaxial drive", "Adjust backlash", "Travel check"]}),
    # times (9)
    ("times", "ph meter op 20 time?", {"pattern": secs(90)}),
    ("times", "how long is stp 9 on MPT5", {"pattern": secs(240)}),
    ("times", "MST6 install coaxial drive duration?", {"pattern": secs(120)}),
    ("times", "total asm time PHB3?", {"pattern": secs(785)}),
    ("times", "micropipete total time, all steps", {"pattern": secs(510)}),
    ("times", "fit tip ejector takes how long", {"pattern": secs(45)}),
    ("times", "MST6 stp 7 how many sec", {"pattern": secs(50)}),
    ("times", "mst6 overall build time?", {"pattern": secs(495)}),
    ("times", "calbration test on PHB3 - time?", {"pattern": secs(300)}),
    # counts (7)
    ("counts", "how many stps MPT5", {"pattern": count(9, "step|operation|op")}),
    ("counts", "no. of parts in PHB3?", {"pattern": count(14, "part|component")}),
    ("counts", "tool count MST6", {"pattern": count(5, "tool")}),
    ("counts", "MSR2 how many ops", {"pattern": count(8, "step|operation|op")}),
    ("counts", "qty rubber feet on the stirrer?", {"pattern": r"\b(4|four)\b"}),
    ("counts", "how many diff tools does the micropipette need", {"pattern": count(7, "tool")}),
    ("counts", "control knobs qty MST6 stp 6?", {"pattern": r"\b(2|two)\b"}),
    # products_using (8)
    ("products_using", "which products use the arbor press?", {"all": ["MPT5", "MST6"], "none": ["PHB3", "MSR2"]}),
    ("products_using", "products w/ part p3628?", {"all": ["PHB3", "MSR2"], "none": ["MPT5", "MST6"]}),
    ("products_using", "electric screwdriver - on which asms", {"all": ["PHB3", "MSR2"], "none": ["MPT5", "MST6"]}),
    ("products_using", "hex key needed for what products", {"all": ["PHB3", "MST6"], "none": ["MPT5", "MSR2"]}),
    ("products_using", "soldering iron is used on which product", {"all": ["PHB3"], "none": ["MPT5", "MST6", "MSR2"]}),
    ("products_using", "what do we build with tweezers", {"all": ["MPT5"], "none": ["PHB3", "MST6", "MSR2"]}),
    ("products_using", "does MST6 use the arbor press?", {"yes": True}),
    ("products_using", "is p3628 fitted on the microscope stage?", {"yes": False}),
    # loose_step (7)
    ("loose_step", "micropipette: which stp puts the springs in", {"all": ["Install plunger springs"]}),
    ("loose_step", "phb3 where does the display get fitted", {"all": ["Fit LCD module"]}),
    ("loose_step", "which step handles the knobs on MST6", {"all": ["Install coaxial drive"]}),
    ("loose_step", "stirrer - when do the feet go on", {"all": ["Fit rubber feet"]}),
    ("loose_step", "ph meter electrode socket goes in at which op", {"all": ["Install BNC socket"]}),
    ("loose_step", "micropipette where's the ejector mounted", {"all": ["Fit tip ejector"]}),
    ("loose_step", "MSR2 which step fits the magnet", {"all": ["Mount magnet carrier"]}),
    # part_ref (6)
    ("part_ref", "p3610 goes in at which stp?", {"pattern": r"(step\s*6\b|Press tip cone)"}),
    ("part_ref", "whats p3649", {"all": ["coaxial drive"]}),
    ("part_ref", "p3625 used in which product + op", {"all": ["PHB3"], "pattern": r"(op\s*40\b|step\s*4\b|Install BNC socket)"}),
    ("part_ref", "qty of p3670 on the stirrer?", {"pattern": r"\b(4|four)\b"}),
    ("part_ref", "p3662 role?", {"pattern": r"base\s*(\(reference\)\s*)?part|reference part"}),
    ("part_ref", "p3643 name and step?", {"all": ["countersunk screw"], "pattern": r"(step\s*2\b|Fit dovetail guide)"}),
    # refuse (10)
    ("refuse", "torque for the housing screws on PHB3?", {"refuse": True}),
    ("refuse", "colour of the push button on MPT5?", {"refuse": True}),
    ("refuse", "who supplies the LCD module for the ph meter", {"refuse": True}),
    ("refuse", "cost of the coaxial drive MST6?", {"refuse": True}),
    ("refuse", "MSR2 total asm time?", {"refuse": True}),
    ("refuse", "tools needed for centrifuge CFG4?", {"refuse": True}),
    ("refuse", "MST6 stp 11 time?", {"refuse": True}),
    ("refuse", "grease type for insert piston on the micropipette?", {"refuse": True}),
    ("refuse", "how many operators does the MST6 line need", {"refuse": True}),
    ("refuse", "thread size of the PCB screws PHB3?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")


if __name__ == "__main__":
    main()
