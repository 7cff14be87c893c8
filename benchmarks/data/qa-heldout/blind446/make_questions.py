"""Write questions.jsonl of the blind446 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
Products: LHC27 laptop hinge clutch (md), DBZ38 display bezel (xlsx), DHS14 dual-shaft hinge (txt, no times,
document order).
"""

import json
import re
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids):
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


LHC27_TOOLS = ["clutch fixture", "grease dispenser", "washer stacking jig", "torque driver", "arbor press",
               "torque wrench", "hinge torque tester"]
DBZ38_TOOLS = ["bezel nest", "tape applicator", "window press", "ESD tweezers", "magnet inserter",
               "torque driver", "light table"]
DHS14_TOOLS = ["hinge fixture", "arbor press", "grease dispenser", "washer stacking jig", "torque driver",
               "hinge torque tester"]
LHC27_PARTS = ["p12780", "p12781", "p12782", "p12783", "p12784", "p12785", "p12786", "p12787"]
DBZ38_PARTS = ["p12790", "p12791", "p12792", "p12793", "p12794", "p12795", "p12796", "p12785"]
DHS14_PARTS = ["p12797", "p12798", "p12799", "p12786", "p12782", "p12788", "p12785"]

Q = [
    # first_last
    ("first_last", "what do we start with on lhc27", {"all": ["Clamp hinge bracket"]}),
    ("first_last", "last op on the hinge clutch?", {"all": ["Torque check"]}),
    ("first_last", "dbz38 first thing to do", {"all": ["Load bezel frame"]}),
    ("first_last", "whats the final step for the dispaly bezel", {"all": ["Final inspection"]}),
    ("first_last", "how does dhs14 begin", {"all": ["Mount hinge leaf"]}),
    ("first_last", "dual shaft hinge - what do we finish on", {"all": ["Cycle test"]}),
    # product_tools
    ("product_tools", "list all tools for lhc27 pls", {"all": LHC27_TOOLS}),
    ("product_tools", "what tooling do i need at the station for the bezel dbz38", {"all": DBZ38_TOOLS}),
    ("product_tools", "tools needed dhs14", {"all": DHS14_TOOLS}),
    ("product_tools", "which tool gets used twice on dbz38", {"all": ["ESD tweezers"]}),
    ("product_tools", "do i need the arbor press for the display bezel", {"yes": False}),
    # product_parts
    ("product_parts", "all part numbers for lhc27", {"ids": LHC27_PARTS}),
    ("product_parts", "parts list dbz38?", {"ids": DBZ38_PARTS}),
    ("product_parts", "what parts go into the dual-shaft hinge", {"ids": DHS14_PARTS}),
    ("product_parts", "whats the base part on the bezel", {"ids": ["p12790"], "all": ["bezel frame"]}),
    # before_after
    ("before_after", "lhc27 what has to be done right before the clutch nut gets tightened",
     {"all": ["Fit stop plate", "Press spring discs"], "none": ["Torque check"]}),
    ("before_after", "everything that must be finished before pressing the spring discs on lhc27",
     {"all": ["Clamp hinge bracket", "Grease clutch shaft", "Stack friction washers"],
      "none": ["Fit stop plate", "Tighten clutch nut"]}),
    ("before_after", "after greasing the clutch shaft what comes next", {"all": ["Stack friction washers"],
                                                                          "none": ["Fit stop plate"]}),
    ("before_after", "dbz38 op 30 done, whats next", {"all": ["Fit light shield"], "none": ["Install lid magnets"]}),
    ("before_after", "which ops have to be complete before the rubber bumpers go in",
     {"all": ["Fit light shield", "Install lid magnets"], "none": ["Screw cover bracket"]}),
    ("before_after", "on dbz38 does the webcam window have to be in before the magnets", {"yes": False}),
    ("before_after", "dhs14 step right after grease gear train", {"all": ["Fit friction washers"],
                                                                  "none": ["Cycle test"]}),
    # times (seconds as stored; minutes accepted where natural)
    ("times", "how long is step 3 on lhc27", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "time for tightning the clutch nut", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "total time lhc27 all steps", {"pattern": r"\b410\b|\b6 min 50"}),
    ("times", "dbz38 op 20 how many seconds", {"pattern": r"\b50\b"}),
    ("times", "whole dbz38 takes how long", {"pattern": r"\b300\b|\b5 min"}),
    ("times", "how much time does the final inspection on the bezel take", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "torque check duration on the clutch", {"pattern": r"\b120\b|\b2 min"}),
    # counts
    ("counts", "how many stpes in lhc27", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "number of ops for dbz38", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "dhs14 how many steps total", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many different tools does the display bezel use", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many friction washers go on the lhc27 shaft", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "count of different part numbers in dhs14", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "which products need the torque driver", {"pattern": both("lhc27", "dbz38", "dhs14")}),
    ("products_using", "what products is the arbor press used on",
     {"pattern": both("lhc27", "dhs14"), "none": ["dbz38"]}),
    ("products_using", "which products use p12785", {"pattern": both("lhc27", "dbz38", "dhs14")}),
    ("products_using", "p12786 goes in which products", {"pattern": both("lhc27", "dhs14"), "none": ["dbz38"]}),
    ("products_using", "who uses the esd tweezers", {"pattern": r"\bdbz38\b", "none": ["lhc27", "dhs14"]}),
    ("products_using", "which assemblies get friction washers", {"pattern": both("lhc27", "dhs14"), "none": ["dbz38"]}),
    # loose_step
    ("loose_step", "lhc27 the step where the nut gets torqued down, what tool",
     {"all": ["torque wrench"], "none": ["torque driver"]}),
    ("loose_step", "on the bezel which step is the foam going behind the camera", {"all": ["Fit light shield"]}),
    ("loose_step", "dbz38 the one where magnets get pushed into the side pockets, which step is that",
     {"all": ["Install lid magnets"]}),
    ("loose_step", "dhs14 when the gear teeth get greased what parts are used", {"ids": ["p12799", "p12786"]}),
    ("loose_step", "what do i screw the cover on the dual shaft hinge with", {"all": ["torque driver"]}),
    ("loose_step", "how long for putting the grease on the shaft on lhc27", {"pattern": r"\b35\b"}),
    # part_ref
    ("part_ref", "what is p12787 for", {"all": ["clutch nut"]}),
    ("part_ref", "how many p12795 go on the bezel", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "where does p12793 get used", {"all": ["Fit light shield"]}),
    ("part_ref", "p12798 what is it", {"all": ["pivot shaft"]}),
    ("part_ref", "how many of p12782 on dhs14", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse (the documents cannot answer; no part ID in the question)
    ("refuse", "what torque do i set the clutch nut to on lhc27, in Nm", {"refuse": True}),
    ("refuse", "who supplies the adhesive tape for dbz38", {"refuse": True}),
    ("refuse", "how long does the cycle test take on dhs14", {"refuse": True}),
    ("refuse", "what colour is the dbz38 bezel", {"refuse": True}),
    ("refuse", "how many lhc27 do we build per shift", {"refuse": True}),
    ("refuse", "steps for the touchpad bracket tpb3", {"refuse": True}),
    ("refuse", "which grease brand goes on the dhs14 gears", {"refuse": True}),
    ("refuse", "whats the max opening torque allowed at the lhc27 torque check", {"refuse": True}),
]

if __name__ == "__main__":
    for cat, q, e in Q:
        if cat == "refuse":
            assert not re.search(r"\bp\d+\b", q, re.I), q
        if "pattern" in e:
            re.compile(e["pattern"])
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
