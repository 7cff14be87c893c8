"""Write questions.jsonl of the blind399 held-out set (run from this folder)."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids):
    return "".join(rf"(?=[\s\S]*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "ekb29 first op?", {"all": ["Place base housing"]}),
    ("first_last", "whats the very last thing done on EKB29 before it leaves stn 2", {"all": ["Hipot test"]}),
    ("first_last", "TSW73 - which op starts it off", {"all": ["Load switch housing"]}),
    ("first_last", "tsw73 final op?", {"all": ["Calibrate trip point"]}),
    ("first_last", "kpb61 what do we begin with", {"all": ["Seat protector body"]}),
    ("first_last", "closing step on the KPB61 protector", {"all": ["Continuity check"]}),
    # product_tools
    ("product_tools", "list all tools needed for ekb29",
     {"all": ["assembly nest", "arbor press", "cable pliers", "crimping tool", "torque driver", "feet applicator",
              "hipot tester"]}),
    ("product_tools", "tooling reqd to build TSW73, whole routing",
     {"all": ["switch fixture", "disc tweezers", "spring hook", "arbor press", "torque driver", "calibration oven"]}),
    ("product_tools", "Kpb61 tool list pls",
     {"all": ["holding jig", "disc tweezers", "lever clip tool", "crimping tool", "torque driver", "multimeter"]}),
    ("product_tools", "what tool at op 30 tsw73", {"all": ["spring hook"]}),
    ("product_tools", "ekb29 stp 2 - tool?", {"all": ["arbor press"]}),
    # product_parts
    ("product_parts", "all pn's on ekb29 w/ qty",
     {"ids": ["p12000", "p12001", "p12002", "p12003", "p12004", "p12005", "p12006", "p12007"]}),
    ("product_parts", "BOM for TSW73",
     {"ids": ["p12006", "p12008", "p12009", "p12010", "p12011", "p12012", "p12013", "p12014"]}),
    ("product_parts", "kpb61 - every part that goes in it",
     {"ids": ["p12004", "p12006", "p12015", "p12016", "p12017", "p12018", "p12019"]}),
    ("product_parts", "which pns get fitted at tsw73 op 30", {"ids": ["p12010", "p12011"]}),
    # before_after
    ("before_after", "ekb29: what has to be finished right before crimping the cord terminals",
     {"all": ["Press power connector", "Route mains cord"],
      "none": ["Screw bottom plate", "Stick rubber feet", "Hipot test"]}),
    ("before_after", "TSW73 which ops can start directly once op 10 is done",
     {"all": ["Insert bimetal disc", "Fit contact spring"],
      "none": ["Rivet terminal tabs", "Set push rod", "Screw switch cover", "Calibrate trip point"]}),
    ("before_after", "tsw73 everything that must be complete before the push rod goes in (incl. indirect)",
     {"all": ["Load switch housing", "Insert bimetal disc", "Fit contact spring", "Rivet terminal tabs"],
      "none": ["Screw switch cover", "Calibrate trip point"]}),
    ("before_after", "EKB29 next op directly after the bottom plate is screwed down?",
     {"all": ["Stick rubber feet"], "none": ["Crimp cord terminals", "Route mains cord", "Press power connector"]}),
    ("before_after", "kpb61 all steps that come before crimping the lead wires",
     {"all": ["Seat protector body", "Insert thermal disc", "Clip reset lever"],
      "none": ["Screw retaining plate", "Continuity check"]}),
    ("before_after", "tsw73 - after rivet terminal tabs, which ops follow, all the way to the end",
     {"all": ["Set push rod", "Screw switch cover", "Calibrate trip point"],
      "none": ["Insert bimetal disc", "Load switch housing", "Fit contact spring"]}),
    ("before_after", "ekb29 does the cord routing depend on the power connector press?",
     {"yes": False}),
    # times
    ("times", "ekb29 step 5 time?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "how long is the hipot test on EKB29", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "total cycle time ekb29, all steps", {"pattern": r"\b415\b"}),
    ("times", "TSW73 sum of op times", {"pattern": r"\b225\b"}),
    ("times", "tsw73 op 40 duration", {"pattern": r"\b40\s*(s\b|sec)"}),
    ("times", "how long does the trip point calibration take, tsw73", {"pattern": r"\b60\s*(s\b|sec)|\b1\s*min"}),
    ("times", "time allowed for laying the mains cord ekb29", {"pattern": r"\b60\b|\b1\s*min"}),
    # counts
    ("counts", "how many steps ekb29", {"pattern": r"\b7\b"}),
    ("counts", "no. of ops on kpb61", {"pattern": r"\b6\b"}),
    ("counts", "TSW73 count of distinct part numbers", {"pattern": r"\b8\b"}),
    ("counts", "how many different tools for a kpb61", {"pattern": r"\b6\b"}),
    ("counts", "qty ST3.5 screws per EKB29", {"pattern": r"\b4\b"}),
    ("counts", "crimp terminals per kpb61, how many", {"pattern": r"\b2\b"}),
    # products_using
    ("products_using", "which products use the torque driver", {"pattern": prods("EKB29", "TSW73", "KPB61")}),
    ("products_using", "arbor press - on which products?", {"pattern": prods("EKB29", "TSW73"), "none": ["KPB61"]}),
    ("products_using", "where is p12006 used (which products)", {"pattern": prods("EKB29", "TSW73", "KPB61")}),
    ("products_using", "what products need disc tweezers", {"pattern": prods("TSW73", "KPB61"), "none": ["EKB29"]}),
    ("products_using", "crimping tool is used on which builds", {"pattern": prods("EKB29", "KPB61"), "none": ["TSW73"]}),
    ("products_using", "pn p12004 goes into which products", {"pattern": prods("EKB29", "KPB61"), "none": ["TSW73"]}),
    # loose_step
    ("loose_step", "ekb29 which op is it where the rubber feet go on", {"all": ["Stick rubber feet"]}),
    ("loose_step", "tsw73 the op where the ceramic rod is put in - tool?", {"all": ["disc tweezers"]}),
    ("loose_step", "KPB61 where the reset lever gets clipped on, what tool", {"all": ["lever clip tool"]}),
    ("loose_step", "ekb29 the high voltage leakage check - what equipment", {"all": ["hipot tester"]}),
    ("loose_step", "what's the oven op called on tsw73", {"all": ["Calibrate trip point"]}),
    ("loose_step", "kpb61 the step where the retaining plate is fixed, parts used?", {"ids": ["p12019", "p12006"]}),
    # part_ref
    ("part_ref", "what is p12013 for", {"all": ["push rod"]}),
    ("part_ref", "how many p12007 per ekb29", {"pattern": r"\b4\b"}),
    ("part_ref", "P12011 - what is it, which op", {"all": ["silver contact rivet", "Fit contact spring"]}),
    ("part_ref", "qty of p12012 in tsw73", {"pattern": r"\b2\b"}),
    ("part_ref", "p12016 fitted at which step of kpb61", {"all": ["Insert thermal disc"]}),
    # refuse
    ("refuse", "torque setting for the ekb29 bottom plate screws?", {"refuse": True}),
    ("refuse", "kpb61 how long does the continuity check take", {"refuse": True}),
    ("refuse", "supplier of the mains cord on EKB29", {"refuse": True}),
    ("refuse", "tsw73 trip temp in degC?", {"refuse": True}),
    ("refuse", "kpb61 total cycle time", {"refuse": True}),
    ("refuse", "which operator is qualified to run the tsw73 calibration", {"refuse": True}),
    ("refuse", "crimp height spec for the ekb29 cord terminals", {"refuse": True}),
    ("refuse", "scrap rate on tsw73 last month", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
