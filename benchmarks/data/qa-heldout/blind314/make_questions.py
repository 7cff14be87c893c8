"""Write questions.jsonl of the blind314 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` reads them: times in seconds as stored,
part lists as exact ID sets, products as whole-word patterns.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


RDC61_TOOLS = ["chuck fixture", "jaw insertion gauge", "arbor press", "nut pliers", "torque driver", "runout gauge"]
SLC27_TOOLS = ["hub nest", "disc stacking pin", "ball feeder", "arbor press", "spring compressor", "torque driver",
               "torque test bench"]
HDC38_TOOLS = ["chuck fixture", "jaw insertion gauge", "grease dispenser", "arbor press", "chuck key"]
TCL52_TOOLS = ["housing fixture", "cam gripper", "ball feeder", "spring compressor", "torque driver",
               "grease dispenser", "torque test bench"]

Q = [
    # first_last
    ("first_last", "wats the 1st op on rdc61?", {"all": ["Clamp chuck body"]}),
    ("first_last", "slc27 - what do we end with", {"all": ["Slip torque test"]}),
    ("first_last", "last job on the hdc38 chuck?", {"all": ["Check jaw travel"]}),
    ("first_last", "tcl52 kicks off w/ which op", {"all": ["Mount gearbox housing"]}),
    ("first_last", "keyed chuck hdc38, what gets done first", {"all": ["Clamp chuck body"]}),
    ("first_last", "final step tcl52??", {"all": ["Clutch slip test"]}),
    # product_tools
    ("product_tools", "what tools do i need at the station for rdc61, all of em", {"all": RDC61_TOOLS}),
    ("product_tools", "tool list slc27 pls", {"all": SLC27_TOOLS}),
    ("product_tools", "hdc38 - which tools r used", {"all": HDC38_TOOLS}),
    ("product_tools", "gimme every bit of tooling for the tcl52 clutch", {"all": TCL52_TOOLS}),
    ("product_tools", "does rdc61 need the grease dispenser anywhere?", {"yes": False}),
    # product_parts
    ("product_parts", "parts list for rdc61?", {"ids": ["p10580", "p10581", "p10582", "p10583", "p10584", "p10585"]}),
    ("product_parts", "which part numbers go into slc27",
     {"ids": ["p10586", "p10587", "p10588", "p10589", "p10590", "p10591", "p10592"]}),
    ("product_parts", "hdc38 what parts do we kit", {"ids": ["p10594", "p10595", "p10593", "p10582", "p10596"]}),
    ("product_parts", "full bom tcl52",
     {"ids": ["p10598", "p10599", "p10588", "p10590", "p10597", "p10592", "p10593"]}),
    # before_after
    ("before_after", "rdc61 what has to be done b4 we fit the split nut",
     {"all": ["Insert jaws", "Press thrust bearing"], "none": ["Press outer sleeve", "Drive retaining screw", "Runout test"]}),
    ("before_after", "rdc61: once the jaws r in whats next", {"all": ["Fit split nut"], "none": ["Clamp chuck body"]}),
    ("before_after", "slc27 can the pressure plate go on before the balls are in?", {"yes": False}),
    ("before_after", "everything that has to be finished before the slip torque test on slc27",
     {"all": ["Load clutch hub", "Stack friction discs", "Insert steel balls", "Press pressure plate",
              "Set clutch spring", "Fit adjusting ring"]}),
    ("before_after", "tcl52 what comes right after the spring goes in",
     {"all": ["Fit clutch cover"], "none": ["Insert clutch cam", "Insert steel balls"]}),
    ("before_after", "tcl52 does the cam have to be in before the steel balls", {"yes": False}),
    ("before_after", "hdc38 whats the step just before pressing the gear ring",
     {"all": ["Press thrust bearing"], "none": ["Check jaw travel"]}),
    # times
    ("times", "how long is step 5 on rdc61", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "rdc61 total time start to end?", {"pattern": r"\b405\b|\b6\.75 ?min"}),
    ("times", "runout check on rdc61, how many secs", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "slc27 op 60 time?", {"pattern": r"\b55\b"}),
    ("times", "whats the total cycle for one slc27", {"pattern": r"\b300\b|\b5 ?min"}),
    ("times", "tcl52 how long does the slip test take", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "whole tcl52 job in seconds", {"pattern": r"\b330\b"}),
    # counts
    ("counts", "how many steps rdc61", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "# of ops on hdc38?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many diff tools on slc27", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many part numbers in the tcl52", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many steel balls go in a slc27", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "hdc38 how many different tools all up", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using
    ("products_using", "which products use the arbor press",
     {"pattern": prods("rdc61", "slc27", "hdc38"), "none": ["TCL52"]}),
    ("products_using", "torque driver - what products is it on",
     {"pattern": prods("rdc61", "slc27", "tcl52"), "none": ["HDC38"]}),
    ("products_using", "wheres the ball feeder used", {"pattern": prods("slc27", "tcl52"), "none": ["RDC61", "HDC38"]}),
    ("products_using", "which products need p10593", {"pattern": prods("hdc38", "tcl52"), "none": ["RDC61", "SLC27"]}),
    ("products_using", "what builds use part p10582", {"pattern": prods("rdc61", "hdc38"), "none": ["SLC27", "TCL52"]}),
    ("products_using", "chuck fixture - which products is it for",
     {"pattern": prods("rdc61", "hdc38"), "none": ["SLC27", "TCL52"]}),
    # loose_step
    ("loose_step", "rdc61 the bit where the sleeve gets pressed on, which step is that", {"all": ["Press outer sleeve"]}),
    ("loose_step", "on slc27 when the discs get stacked up what tool", {"all": ["disc stacking pin"]}),
    ("loose_step", "tcl52 the greasing step - what's it called", {"all": ["Lubricate gears"]}),
    ("loose_step", "hdc38 where the jaw guides get greased, what do we put on", {"all": ["lithium grease"]}),
    ("loose_step", "slc27 the adjusting ring screws, what do they get driven with", {"all": ["torque driver"]}),
    ("loose_step", "rdc61 the step where the nut halves go round the body, name of it", {"all": ["Fit split nut"]}),
    # part_ref
    ("part_ref", "whats p10587 for", {"all": ["friction disc"]}),
    ("part_ref", "how many of p10592 on a tcl52", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "p10599 - what is it", {"all": ["clutch cam"]}),
    ("part_ref", "qty of p10581 per rdc61?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "p10584 goes in at which step", {"all": ["outer sleeve"]}),
    # refuse
    ("refuse", "how long does an hdc38 take start to finish", {"refuse": True}),
    ("refuse", "what torque do we set for the retaining screw on rdc61", {"refuse": True}),
    ("refuse", "who supplies the friction discs", {"refuse": True}),
    ("refuse", "slc27 whats the slip torque spec, min/max", {"refuse": True}),
    ("refuse", "calibration interval on the torque test bench?", {"refuse": True}),
    ("refuse", "whats the max runout allowed on rdc61", {"refuse": True}),
    ("refuse", "which station does slc27 run on", {"refuse": True}),
    ("refuse", "jaw travel check on hdc38 - how many secs", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
