"""Write questions.jsonl of the blind504 held-out set (run from this folder).

    python make_questions.py

Every expectation follows the documents in docs/ as `kb show <ID>` prints them (times in seconds as stored).
"""

import json
import re
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*yes, no=()):
    """Whole-word pattern that needs every product in `yes`; `none` for the ones that must not be named."""
    pat = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in yes)
    e = {"pattern": pat}
    if no:
        e["none"] = list(no)
    return e


Q = [
    # first_last
    ("first_last", "I'm setting up the station for the CRD7 cable reel drum. What's the very first thing that gets done on it?",
     {"all": ["Mount drum core"]}),
    ("first_last", "On the MRD2 motor-driven reel, which operation closes out the build?",
     {"all": ["Load test"]}),
    ("first_last", "Slip ring housing SRH4 - what op does the routing start with?",
     {"all": ["Clamp housing body"]}),
    ("first_last", "What's the last thing that happens to an SRC6 capsule before it leaves the bench?",
     {"all": ["Insulation test"]}),
    ("first_last", "Which step finishes off a CRD7 drum?",
     {"all": ["Continuity test"]}),
    ("first_last", "If I'm starting an MRD2 from a bare bench, where do I begin?",
     {"all": ["Mount gear housing"]}),

    # product_tools
    ("product_tools", "I'm packing a tool kit to rebuild a CRD7 cable reel drum in the field. Which tools does its routing call for?",
     {"all": ["assembly stand", "bearing press", "rubber mallet", "torque wrench", "crimping tool", "winding machine",
              "continuity tester"]}),
    ("product_tools", "What tooling do I need for the whole MRD2 assembly?",
     {"all": ["assembly stand", "torque wrench", "chain hoist", "crimping tool", "jog controller", "load test rig"]}),
    ("product_tools", "List every tool used on the SRH4 slip ring housing, please.",
     {"all": ["housing fixture", "bearing press", "rotor guide sleeve", "torque wrench", "spring gauge", "seal press",
              "insulation tester"]}),
    ("product_tools", "Bench 3 builds the SRC6 capsule. What tools have to be at that bench?",
     {"all": ["capsule nest", "seal press", "arbor press", "soldering station", "crimping tool", "dispensing gun",
              "insulation tester"]}),
    ("product_tools", "On the SRH4 routing, which tool is op 60 done with?",
     {"all": ["seal press"]}),

    # product_parts
    ("product_parts", "Give me the full parts list for one CRD7 drum, with part numbers.",
     {"ids": ["p13744", "p13741", "p13745", "p13746", "p13740", "p13747", "p13742", "p13748"]}),
    ("product_parts", "Which parts go into an MRD2 motor reel?",
     {"ids": ["p13749", "p13750", "p13740", "p13751", "p13742", "p13752"]}),
    ("product_parts", "I need to order a kit of everything that goes into one SRH4 housing. What part numbers are on it?",
     {"ids": ["p13753", "p13741", "p13754", "p13755", "p13757", "p13743", "p13756"]}),
    ("product_parts", "What components does the SRC6 slip ring capsule consist of?",
     {"ids": ["p13758", "p13743", "p13759", "p13742"]}),

    # before_after
    ("before_after", "On CRD7 the cable can't be wound until which steps are done? Only the ones it waits on directly.",
     {"all": ["Bolt side flanges", "Connect cable cores"], "none": ["Continuity test"]}),
    ("before_after", "Before anyone crimps the cable cores on a CRD7, what all has to be finished, all the way back to the start?",
     {"all": ["Mount drum core", "Press hub bearings", "Insert drum shaft", "Press slip ring unit"],
      "none": ["Bolt side flanges", "Wind cable"]}),
    ("before_after", "MRD2: what is the slip clutch fitting waiting on?",
     {"all": ["Fit gear motor", "Mount reel drum"], "none": ["Wire motor leads", "Check rotation direction"]}),
    ("before_after", "Once the reel drum is on the spindle of an MRD2, which steps depend on that, directly or further down the line?",
     {"all": ["Fit slip clutch", "Check rotation direction", "Load test"], "none": ["Wire motor leads", "Fit gear motor"]}),
    ("before_after", "On SRH4, does adjusting the brush contact have to wait until the brush holder is mounted?",
     {"yes": True}),
    ("before_after", "SRH4 op 60, the shaft seal: what comes immediately after it?",
     {"all": ["Close housing lid"], "none": ["Insulation test"]}),
    ("before_after", "On the SRC6 capsule, what has to be done right before the lead ends get crimped?",
     {"all": ["Solder lead wires"], "none": ["Pot wire exit"]}),

    # times
    ("times", "How long is pressing the hub bearings into a CRD7 drum core supposed to take?",
     {"pattern": r"\b90\b|\b1[.,]5\s*min"}),
    ("times", "What's the total build time of one CRD7, all steps added up?",
     {"pattern": r"\b825\b|\b13[.,]75\s*min"}),
    ("times", "SRH4 op 80, how long is the insulation test?",
     {"pattern": r"\b150\b|\b2[.,]5\s*min"}),
    ("times", "Adding up every op on the SRH4 routing sheet, what's the total time?",
     {"pattern": r"\b620\b"}),
    ("times", "How much time is given for step 4 of the SRC6 instruction?",
     {"pattern": r"\b240\b|\b4\s*min"}),
    ("times", "What's the whole SRC6 capsule assembly going to take me in total?",
     {"pattern": r"\b685\b"}),
    ("times", "How long should winding the cable onto a CRD7 drum take?",
     {"pattern": r"\b240\b|\b4\s*min"}),

    # counts
    ("counts", "How many steps are there in the CRD7 routing?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many operations does the MRD2 instruction have?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different part numbers appear on the SRH4 routing sheet?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct tools does the SRC6 instruction call for?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many M6 hex bolts go into one CRD7?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Count of tools needed for an MRD2 build?",
     {"pattern": r"\b6\b|\bsix\b"}),

    # products_using
    ("products_using", "We're short of torque wrenches. Which products need one?",
     products("CRD7", "MRD2", "SRH4", no=["SRC6"])),
    ("products_using", "Where is the crimping tool used, on which assemblies?",
     products("CRD7", "MRD2", "SRC6", no=["SRH4"])),
    ("products_using", "Which of our products take part p13742?",
     products("CRD7", "MRD2", "SRC6", no=["SRH4"])),
    ("products_using", "The sealed ball bearing p13741 is on back order. Which products does that hit?",
     products("CRD7", "SRH4", no=["MRD2", "SRC6"])),
    ("products_using", "The insulation tester is going out for calibration. Which builds need it?",
     products("SRH4", "SRC6", no=["CRD7", "MRD2"])),
    ("products_using", "Which products use the M6 hex bolts?",
     products("CRD7", "MRD2", no=["SRH4", "SRC6"])),

    # loose_step
    ("loose_step", "On CRD7, which step is the one where the cable actually goes onto the drum?",
     {"all": ["Wind cable"]}),
    ("loose_step", "The bit on the SRC6 where resin gets squirted into the wire exit - what's that step called?",
     {"all": ["Pot wire exit"]}),
    ("loose_step", "In the MRD2 build, which operation is where you bump the motor to see which way the drum turns?",
     {"all": ["Check rotation direction"]}),
    ("loose_step", "SRH4: which op is where someone sets how hard the brushes press on the rings?",
     {"all": ["Adjust brush contact"]}),
    ("loose_step", "Which CRD7 step has the slip ring pushed onto the end of the shaft?",
     {"all": ["Press slip ring unit"]}),
    ("loose_step", "On an MRD2, at which step does the motor get bolted onto the housing flange?",
     {"all": ["Fit gear motor"]}),

    # part_ref
    ("part_ref", "What is p13747 for?",
     {"all": ["slip ring unit"]}),
    ("part_ref", "How many of p13742 does one SRC6 use?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("part_ref", "Found a bag labelled p13752 on the bench. What is it and where does it go?",
     {"all": ["slip clutch"]}),
    ("part_ref", "How many p13757 screws go in at op 40 on the SRH4?",
     {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "p13759, which product is that in and what is it?",
     {"all": ["ring stack"], "pattern": r"\bSRC6\b"}),

    # refuse
    ("refuse", "What torque do the flange bolts on the CRD7 get tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the gear motor for the MRD2?", {"refuse": True}),
    ("refuse", "How long does the load test on an MRD2 take?", {"refuse": True}),
    ("refuse", "What grade of potting resin is specified for the SRC6 wire exit?", {"refuse": True}),
    ("refuse", "What insulation resistance does an SRH4 have to reach to pass the test?", {"refuse": True}),
    ("refuse", "How much does a finished CRD7 drum weigh?", {"refuse": True}),
    ("refuse", "What's the rated current of the slip rings in the SRH4 housing?", {"refuse": True}),
    ("refuse", "What's the first operation on the WRX9 cable winder?", {"refuse": True}),
]


def main() -> None:
    part = re.compile(r"\bp\d+\b", re.IGNORECASE)
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            if e.get("refuse"):
                assert not part.search(q), q
            if "pattern" in e:
                re.compile(e["pattern"])
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    print(len(Q), "questions")


if __name__ == "__main__":
    main()
