"""Write questions.jsonl of the blind283 held-out set (run from this folder). Expectations follow
docs/ as `kb show` reads them (times in seconds as stored)."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*names):
    return {"pattern": "(?s)" + "".join(rf"(?=.*\b{n}\b)" for n in names)}


def prods_only(names, others):
    e = prods(*names)
    e["none"] = list(others)
    return e


PLY4_PARTS = ["p10060", "p10061", "p10062", "p10063", "p10064", "p10065", "p10066", "p10067"]
CRG6_PARTS = ["p10068", "p10069", "p10070", "p10071", "p10067", "p10072", "p10065", "p10073"]
SWB3_PARTS = ["p10074", "p10075", "p10076", "p10077", "p10078", "p10067", "p10064", "p10065", "p10079"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building a PLY4?", {"all": ["Clamp left side plate"]}),
    ("first_last", "Which operation closes out the CRG6 carriage routing?", {"all": ["Slide test"]}),
    ("first_last", "how does the SWB3 assembly start", {"all": ["Clamp swivel housing"]}),
    ("first_last", "Last step on the swivel pulley bracket?", {"all": ["Swivel check"]}),
    ("first_last", "What do we finish the pulley block PLY4 off with?", {"all": ["Spin test"]}),
    ("first_last", "Where does the build of the weight-stack carriage begin?", {"all": ["Mount carriage frame"]}),
    # product_tools
    ("product_tools", "List every tool I need to build PLY4.",
     {"all": ["pulley fixture", "bearing press", "axle guide pin", "hex key", "torque wrench", "spin test stand"]}),
    ("product_tools", "What tooling has to be at the station for CRG6?",
     {"all": ["carriage jig", "bearing press", "grease gun", "torque wrench", "hex key", "wiper tool",
              "guide rod test rig"]}),
    ("product_tools", "Which tools does the SWB3 instruction call for?",
     {"all": ["bracket vise", "bearing press", "circlip pliers", "torque wrench", "hex key", "label roller",
              "swivel gauge"]}),
    ("product_tools", "Which tools do PLY4 and SWB3 have in common?",
     {"all": ["bearing press", "hex key", "torque wrench"],
      "none": ["pulley fixture", "spin test stand", "bracket vise", "swivel gauge", "circlip pliers",
               "label roller", "axle guide pin"]}),
    ("product_tools", "Is a grease gun needed anywhere on the swivel bracket SWB3?", {"yes": False}),
    # product_parts
    ("product_parts", "Give me the full parts list for PLY4.", {"ids": PLY4_PARTS}),
    ("product_parts", "which parts go into a CRG6 carriage", {"ids": CRG6_PARTS}),
    ("product_parts", "What components does the swivel pulley bracket consume?", {"ids": SWB3_PARTS}),
    ("product_parts", "Which part numbers are shared between PLY4 and CRG6?", {"ids": ["p10065", "p10067"]}),
    # before_after
    ("before_after", "On PLY4, what has to be finished before the right side plate can be closed?",
     {"all": ["Clamp left side plate", "Press sheave bearings", "Insert axle bolt", "Fit cable guard"],
      "none": ["Spin test"]}),
    ("before_after", "What comes directly after the bushings are pressed in on the CRG6?",
     {"all": ["Grease bushings"], "none": ["Slide test", "Mount top sheave", "Snap rod wipers"]}),
    ("before_after", "Which CRG6 operations need to be done before the rod wipers can go on?",
     {"all": ["Mount carriage frame", "Press linear bushings", "Grease bushings", "Mount top sheave",
              "Fit selector bracket"], "none": ["Slide test"]}),
    ("before_after", "Can the cable guard on PLY4 be fitted before the sheave bearings are pressed?", {"yes": True}),
    ("before_after", "On the pulley block, what step comes immediately before the spin test?",
     {"all": ["Close right side plate"], "none": ["Fit cable guard", "Insert axle bolt"]}),
    ("before_after", "In SWB3, what's the next step once the pulley fork is mounted?",
     {"all": ["Fit fork guard"], "none": ["Swivel check", "Stick rating label"]}),
    ("before_after", "What must already be done on CRG6 before the selector bracket is fitted?",
     {"all": ["Mount top sheave", "Mount carriage frame"],
      "none": ["Press linear bushings", "Grease bushings", "Snap rod wipers", "Slide test"]}),
    # times
    ("times", "How long is step 2 on PLY4?", {"pattern": r"\b50\b"}),
    ("times", "what's the time allowed for greasing the bushings on CRG6", {"pattern": r"\b60\b|\b1(\.0)?\s*min"}),
    ("times", "Total assembly time for one CRG6?", {"pattern": r"\b450\b|\b7\.5\s*min"}),
    ("times", "How long does the whole PLY4 routing take start to finish?", {"pattern": r"\b295\b"}),
    ("times", "If we build one PLY4 and one CRG6, how much time is that altogether?", {"pattern": r"\b745\b"}),
    ("times", "How long does the spin test take on the pulley block?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "How much time goes into pressing the linear bushings into the carriage frame?",
     {"pattern": r"\b120\b|\b2\s*min"}),
    # counts
    ("counts", "How many steps are in the PLY4 routing?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many operations does SWB3 have?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools are used on CRG6?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct part numbers does the PLY4 pulley block use?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many button head screws does one CRG6 take?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many steps do PLY4 and CRG6 have between them?", {"pattern": r"\b13\b|\bthirteen\b"}),
    # products_using
    ("products_using", "Which products use the bearing press?", prods("PLY4", "CRG6", "SWB3")),
    ("products_using", "Where is the hex key used?", prods("PLY4", "CRG6", "SWB3")),
    ("products_using", "Which products need the cable guard p10064?", prods_only(["PLY4", "SWB3"], ["CRG6"])),
    ("products_using", "What do we build that uses nylock nuts?", prods("PLY4", "CRG6", "SWB3")),
    ("products_using", "which products require the grease gun", prods_only(["CRG6"], ["PLY4", "SWB3"])),
    ("products_using", "Which assemblies use part p10062?", prods_only(["PLY4"], ["CRG6", "SWB3"])),
    # loose_step
    ("loose_step", "On PLY4, which step is the one where the bearings get pushed into the sheave?",
     {"all": ["Press sheave bearings"]}),
    ("loose_step", "In CRG6, what tool is used when the wipers get snapped on?", {"all": ["wiper tool"]}),
    ("loose_step", "Which step of SWB3 is where the circlip goes on, and with what tool?",
     {"all": ["Insert swivel shaft", "circlip pliers"]}),
    ("loose_step", "On the carriage, which step number is the greasing?", {"pattern": r"\b3\b"}),
    ("loose_step", "For PLY4, what parts go in at the step where the right-hand plate is put on?",
     {"ids": ["p10066", "p10067"]}),
    ("loose_step", "On SWB3, what tool do they use for the bit where the label gets stuck on?",
     {"all": ["label roller"]}),
    # part_ref
    ("part_ref", "What is p10069?", {"all": ["linear bushing"]}),
    ("part_ref", "How many of p10062 does one PLY4 need?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "what's part p10078 and which product is it in", {"all": ["pulley fork", "SWB3"]}),
    ("part_ref", "At which step is p10070 used on CRG6?", {"all": ["Grease bushings"]}),
    ("part_ref", "How many p10065 screws go into an SWB3?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "How long does it take to assemble an SWB3?", {"refuse": True}),
    ("refuse", "What torque should the axle nut on PLY4 be tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the nylon sheave for the pulley block?", {"refuse": True}),
    ("refuse", "How long does the swivel check on SWB3 take?", {"refuse": True}),
    ("refuse", "What grade of grease goes on the CRG6 bushings?", {"refuse": True}),
    ("refuse", "What's the unit cost of the weight-stack carriage?", {"refuse": True}),
    ("refuse", "What is the maximum cable load the SWB3 bracket is rated for?", {"refuse": True}),
    ("refuse", "What material is the CRG6 carriage frame made of?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
