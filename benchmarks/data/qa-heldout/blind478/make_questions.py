"""Write questions.jsonl of the blind478 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
Products are matched by whole-word lookahead patterns, every product named in any order.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*names: str) -> str:
    return "(?s)" + "".join(rf"(?=.*\b{n}\b)" for n in names)


ALL = ("SKM6", "IML9", "TAK5", "RKC3")


def using(*names: str) -> dict:
    return {"pattern": prods(*names), "none": [p for p in ALL if p not in names]}


SKM6_TOOLS = ["key vise", "hinge tube reamer", "pad heater", "spring hook", "contact glue dispenser",
              "pivot screwdriver", "leak light"]
IML9_TOOLS = ["ligature mandrel", "soldering iron", "M3 tap", "watchmaker screwdriver", "buffing wheel"]
TAK5_TOOLS = ["key vise", "pad heater", "parallel pliers", "spring hook", "contact glue dispenser",
              "pivot screwdriver", "feeler gauge"]
RKC3_TOOLS = ["joint cradle", "parallel pliers", "pivot screwdriver", "pad heater", "spring hook",
              "watchmaker screwdriver", "contact glue dispenser", "leak light"]

Q = [
    # first_last
    ("first_last", "What is the first operation when building the speaker key mechanism SKM6?",
     {"all": ["Clamp speaker key"]}),
    ("first_last", "Which step closes out the IML9 routing sheet?", {"all": ["Pack with cap"]}),
    ("first_last", "On TAK5, which operation comes last?",
     {"all": ["Regulate key opening"]}),
    ("first_last", "Where does assembly of the ring key cluster RKC3 begin?", {"all": ["Cradle lower joint"]}),
    ("first_last", "What is the last thing done to an RKC3?", {"all": ["Leak test"]}),
    ("first_last", "Please state the opening operation of the inverted metal ligature routing.",
     {"all": ["Load ligature band"]}),
    # product_tools
    ("product_tools", "List every tool required to assemble SKM6.", {"all": SKM6_TOOLS}),
    ("product_tools", "Which tools does the IML9 routing call for?", {"all": IML9_TOOLS}),
    ("product_tools", "Give the complete set of tools used across the throat A key mechanism TAK5.",
     {"all": TAK5_TOOLS}),
    ("product_tools", "What tooling must be at the station to build the ring key cluster RKC3? I need all of it.",
     {"all": RKC3_TOOLS}),
    ("product_tools", "Does any SKM6 step require a feeler gauge?", {"yes": False}),
    # product_parts
    ("product_parts", "Which part numbers go into the speaker key mechanism?",
     {"ids": ["p13320", "p13321", "p13322", "p13323", "p13324"]}),
    ("product_parts", "Give me the bill of materials for one IML9, by part number.",
     {"ids": ["p13325", "p13326", "p13327", "p13328", "p13329", "p13330"]}),
    ("product_parts", "What parts are consumed when assembling TAK5?",
     {"ids": ["p13331", "p13332", "p13333", "p13322", "p13334"]}),
    ("product_parts", "List all the components of RKC3 with their part numbers.",
     {"ids": ["p13335", "p13336", "p13323", "p13337", "p13322", "p13338", "p13339"]}),
    # before_after
    ("before_after", "On SKM6, which operations have to be finished directly before Mount on posts?",
     {"all": ["Fit needle spring", "Glue thumb cork"],
      "none": ["Clamp speaker key", "Ream hinge tube", "Seat speaker pad", "Leak test"]}),
    ("before_after", "In the IML9 routing, which operation immediately follows Tap barrel threads?",
     {"all": ["Drive tension screws"], "none": ["Buff band", "Pack with cap"]}),
    ("before_after", "For TAK5, list every operation, all the way back, that must be complete before Glue bumper cork can start.",
     {"all": ["Clamp A key", "Fit hinge rod", "Set needle spring"],
      "none": ["Seat A key pad", "Mount on upper joint", "Regulate key opening"]}),
    ("before_after", "Is Fit hinge rod a prerequisite for Seat A key pad on TAK5?", {"yes": False}),
    ("before_after", "In RKC3, what is done right after the ring key pads are seated?",
     {"all": ["Hook needle springs"], "none": ["Set adjusting screw", "Drive pivot screws"]}),
    ("before_after", "Which SKM6 operation depends directly on Seat speaker pad?",
     {"all": ["Glue thumb cork"], "none": ["Fit needle spring", "Ream hinge tube"]}),
    ("before_after", "Everything downstream of Ream hinge tube on SKM6, please: which steps come after it, directly or indirectly?",
     {"all": ["Fit needle spring", "Mount on posts", "Leak test"],
      "none": ["Seat speaker pad", "Glue thumb cork", "Clamp speaker key"]}),
    # times
    ("times", "How long does step 3 of SKM6 take?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "What do the step times of SKM6 add up to?", {"pattern": r"\b405\b|\b6\.75\s*min|6\s*min\w*\s*45"}),
    ("times", "What is the cycle time for soldering the screw barrels on the ligature IML9?",
     {"pattern": r"\b75\b|\b1\.25\s*min|1\s*min\w*\s*15"}),
    ("times", "Sum of all operation times on the IML9 routing sheet?", {"pattern": r"\b250\b"}),
    ("times", "How much time is allowed for mounting the A key on the upper joint?",
     {"pattern": r"\b75\b|\b1:15\b|1\s*min\w*\s*15|\b1\.25\s*min"}),
    ("times", "Is the key opening regulation on TAK5 given three minutes?", {"yes": True}),
    ("times", "Total the step times of TAK5 in seconds.", {"pattern": r"\b430\b"}),
    # counts
    ("counts", "How many steps are in the SKM6 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations make up the RKC3 instruction?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many distinct tools does IML9 need?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many silencing corks are glued on an RKC3?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many different part numbers are there in TAK5?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "What is the number of pivot screws driven on SKM6?", {"pattern": r"\b2\b|\btwo\b|\bboth\b"}),
    # products_using
    ("products_using", "Which products use the pad heater?", using("SKM6", "TAK5", "RKC3")),
    ("products_using", "Where is a watchmaker screwdriver needed? Name the products.", using("IML9", "RKC3")),
    ("products_using", "Which products contain part p13322?", using("SKM6", "TAK5", "RKC3")),
    ("products_using", "Which assemblies call for the leak light?", using("SKM6", "RKC3")),
    ("products_using", "In which products is p13323 built in?", using("SKM6", "RKC3")),
    ("products_using", "Which of our products need parallel pliers?", using("TAK5", "RKC3")),
    # loose_step
    ("loose_step", "On SKM6, which step is the one where the pad gets floated in on shellac?",
     {"all": ["Seat speaker pad"]}),
    ("loose_step", "On the ligature, which operation cuts the threads in the barrels?", {"all": ["Tap barrel threads"]}),
    ("loose_step", "Which TAK5 step sets how far the pad opens?", {"all": ["Regulate key opening"]}),
    ("loose_step", "For RKC3, what is the step where the little corks get stuck under the ring arms, and with what tool?",
     {"all": ["Glue silencing corks", "contact glue dispenser"]}),
    ("loose_step", "What tool is used on SKM6 where the lever's hinge tube is opened up to pivot size?",
     {"all": ["hinge tube reamer"]}),
    ("loose_step", "TAK5: the step where the rod is pushed through the hinge tube — what is it called and how long does it take?",
     {"all": ["Fit hinge rod"], "pattern": r"\b40\b"}),
    # part_ref
    ("part_ref", "What is p13327 used for?", {"all": ["pressure rail"], "pattern": r"\bIML9\b"}),
    ("part_ref", "How many of part p13339 go into RKC3?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Which step of TAK5 uses p13333?", {"all": ["Fit hinge rod"]}),
    ("part_ref", "Is p13320 the base part of SKM6?", {"yes": True}),
    ("part_ref", "How many p13326 does the IML9 routing need, and at which operation?",
     {"all": ["Solder screw barrels"], "pattern": r"\b2\b|\btwo\b|\bboth\b"}),
    # refuse
    ("refuse", "What torque are the pivot screws on SKM6 tightened to?", {"refuse": True}),
    ("refuse", "How long does the leak test on RKC3 take?", {"refuse": True}),
    ("refuse", "What is the total assembly time of the ring key cluster RKC3?", {"refuse": True}),
    ("refuse", "Who supplies the ligature band used on IML9?", {"refuse": True}),
    ("refuse", "At what temperature is the shellac held on the pad heater for TAK5?", {"refuse": True}),
    ("refuse", "What is the first step in building the bass clarinet octave key BOK2?", {"refuse": True}),
    ("refuse", "What plating thickness is specified for the IML9 band?", {"refuse": True}),
    ("refuse", "How many TAK5 units per shift does the line produce?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
