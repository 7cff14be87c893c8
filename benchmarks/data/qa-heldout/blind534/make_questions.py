"""Write questions.jsonl of the blind534 held-out set (run from this folder).

Facts come from the documents in docs/ as `kb show <ID> --json` reads them (times in seconds as stored).
Product questions use whole-word lookahead patterns ((?s) so they span lines) and `none` for the others.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids):
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


ALL = ("drs8", "lps6", "cbp2", "flp9")


def using(*ids):
    return {"pattern": products(*ids), "none": [p for p in ALL if p not in ids]}


def secs(n, minutes=None):
    p = rf"\b{n}(\.0)?\s*(s\b|sec)"
    if minutes:
        p += "|" + minutes
    return {"pattern": p}


Q = [
    # first_last
    ("first_last", "drs8 - last op before it ships?", {"all": ["Swivel test"]}),
    ("first_last", "LPS6 what op do we start with", {"all": ["Load swivel housing"]}),
    ("first_last", "lps6 final operation in the routing", {"all": ["Check swivel torque"]}),
    ("first_last", "cbp2 opening step?", {"all": ["Clamp pad carrier"]}),
    ("first_last", "what's the end of the line op for CBP2 pads", {"all": ["Hardness check"]}),
    ("first_last", "flp9 1st thing the operator does", {"all": ["Place pad shoe"]}),
    # product_tools
    ("product_tools", "tools reqd for DRS8, full list",
     {"all": ["swivel fixture", "ball loader", "grease gun", "swivel press", "yoke tongs", "torque wrench",
              "swivel tester"]}),
    ("product_tools", "lps6 tooling - everything used across all ops",
     {"all": ["housing nest", "swivel press", "bearing pick", "alignment pins", "grease gun", "bolt guide",
              "torque wrench", "swivel tester"]}),
    ("product_tools", "which tools does the cbp2 build need",
     {"all": ["pad fixture", "glue brush", "lining cutter", "bonding press", "pin punch", "spring hook", "durometer"],
      "none": ["spring pliers", "lock test rig"]}),
    ("product_tools", "Flp9 tool list pls",
     {"all": ["pad fixture", "bonding press", "spring pliers", "torque wrench", "pin punch", "lock test rig"]}),
    ("product_tools", "cbp2 - torque wrench needed on any op?", {"yes": False}),
    # product_parts
    ("product_parts", "pn list drs8", {"ids": ["p14240", "p14241", "p14242", "p14243", "p14244", "p14245", "p14246"]}),
    ("product_parts", "all parts going into an LPS6 w/ qty", {"ids": ["p14247", "p14248", "p14249", "p14250", "p14251",
                                                                      "p14245"]}),
    ("product_parts", "what components make up cbp2", {"ids": ["p14252", "p14254", "p14255", "p14256"]}),
    ("product_parts", "flp9 bom - part numbers", {"ids": ["p14257", "p14254", "p14258", "p14259", "p14253", "p14255"]}),
    # before_after
    ("before_after", "drs8: what has to be finished directly before seat swivel yoke can go",
     {"all": ["Grease raceway", "Press dust seal"], "none": ["Load lower balls", "Rivet centre pin"]}),
    ("before_after", "LPS6 op 60 - which ops feed straight into it",
     {"all": ["Fit mounting plate", "Grease thrust bearing"], "none": ["Tighten lock nut", "Check swivel torque"]}),
    ("before_after", "lps6 once the bearing cup is pressed, what op follows",
     {"all": ["Insert thrust bearing"], "none": ["Fit mounting plate"]}),
    ("before_after", "cbp2 everything that must be done (all the way back) before the return springs get hooked",
     {"all": ["Clamp pad carrier", "Apply adhesive", "Cut friction lining", "Press lining", "Cure bond",
              "Fit wear pin"], "none": ["Hardness check"]}),
    ("before_after", "CBP2 carrier clamped - which ops can start right after",
     {"all": ["Apply adhesive", "Cut friction lining", "Fit wear pin"], "none": ["Hook return springs", "Hardness check"]}),
    ("before_after", "flp9 step after screw pedal tab?", {"all": ["Fit wear pin"], "none": ["Insert lock springs"]}),
    ("before_after", "drs8 - does pressing the dust seal have to wait till the upper balls are loaded", {"yes": False}),
    # times
    ("times", "time on drs8 stp 7?", secs(120, r"\b2(\.0)?\s*min")),
    ("times", "total time to build one DRS8", secs(530, r"\b530\b|8\s*min\w*\W*(and\s*)?50")),
    ("times", "lps6 op 80 how long", secs(45)),
    ("times", "how long does greasing the thrust brg take on lps6", secs(20)),
    ("times", "LPS6 sum of all op times?", secs(240, r"\b240\b|\b4(\.0)?\s*min")),
    ("times", "flp9 time to bond the lining on", secs(120, r"\b2(\.0)?\s*min")),
    ("times", "flp9 whole job time", secs(350, r"\b350\b|5\s*min\w*\W*(and\s*)?50")),
    # counts
    ("counts", "# of steps drs8", {"pattern": r"\b(9|nine)\b"}),
    ("counts", "cbp2 how many ops", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "step count for flp9?", {"pattern": r"\b(6|six)\b"}),
    ("counts", "how many different tools on the lps6 line", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "drs8 - no. of distinct part numbers", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "CBP2 count of different tools", {"pattern": r"\b(7|seven)\b"}),
    # products_using
    ("products_using", "which products use the torque wrench", using("drs8", "lps6", "flp9")),
    ("products_using", "swivel press - what builds is it on", using("drs8", "lps6")),
    ("products_using", "bonding press used for which pads", using("cbp2", "flp9")),
    ("products_using", "where else is the pin punch needed, which products", using("cbp2", "flp9")),
    ("products_using", "pn p14245 goes in which products", using("drs8", "lps6")),
    ("products_using", "p14254 - used on what products", using("cbp2", "flp9")),
    # loose_step
    ("loose_step", "drs8 the bit where the seal goes in round the centre hole - which op is that",
     {"all": ["Press dust seal"]}),
    ("loose_step", "lps6 - when the plate gets lined up on the housing lugs, what tool do they use",
     {"all": ["alignment pins"]}),
    ("loose_step", "cbp2 step where the rubber gets cut to shape?", {"all": ["Cut friction lining"]}),
    ("loose_step", "flp9 putting the springs in the shoe pockets - tool?", {"all": ["spring pliers"]}),
    ("loose_step", "cbp2 the op where the pad sits in the hot press till the glue sets", {"all": ["Cure bond"]}),
    ("loose_step", "lps6 which op measures the starting torque of the swivel", {"all": ["Check swivel torque"]}),
    # part_ref
    ("part_ref", "what is p14249", {"all": ["thrust bearing"]}),
    ("part_ref", "qty of p14241 in a drs8", {"pattern": r"\b24\b"}),
    ("part_ref", "cbp2 how many p14256 per pad", {"pattern": r"\b(2|two)\b"}),
    ("part_ref", "flp9 p14253 - which op uses it", {"all": ["Screw pedal tab"]}),
    ("part_ref", "is p14255 in the drs8 at all", {"yes": False}),
    # refuse
    ("refuse", "cbp2 cure time?", {"refuse": True}),
    ("refuse", "total build time CBP2", {"refuse": True}),
    ("refuse", "drs8 who supplies the swivel yoke", {"refuse": True}),
    ("refuse", "ball loader calibration interval on drs8?", {"refuse": True}),
    ("refuse", "flp9 lock test - which stn is it done at", {"refuse": True}),
    ("refuse", "cbp2 durometer pass limit for the lining", {"refuse": True}),
    ("refuse", "lps6 grease grade for the thrust bearing", {"refuse": True}),
    ("refuse", "routing for swivel head drs9", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
