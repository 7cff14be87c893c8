"""Write questions.jsonl of the blind436 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_questions.py

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def w(*names):
    """Every product named, whole words, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{n}\b)" for n in names)


SFC40_TOOLS = ["caster fixture", "grease gun", "riveting press", "arbor press", "rubber mallet",
               "torque wrench", "swivel tester"]
PTW31_TOOLS = ["bonding fixture", "primer brush", "arbor press", "tread expander", "curing oven",
               "grease gun", "rubber mallet", "runout gauge"]
SWB6_TOOLS = ["brake fixture", "needle-nose pliers", "spring hook", "pin punch", "torque wrench",
              "cordless screwdriver", "brake tester"]
DLK5_TOOLS = ["lock fixture", "needle-nose pliers", "spring hook", "grease gun", "cordless screwdriver",
              "swivel tester"]

Q = [
    # first_last
    ("first_last", "What is the very first operation on the scaffold caster SFC40?",
     {"all": ["Clamp top plate"]}),
    ("first_last", "Which job closes out the PTW31 routing sheet?", {"all": ["Runout check"]}),
    ("first_last", "On the SWB6 swivel brake, what does the operator start with?",
     {"all": ["Clamp brake housing"]}),
    ("first_last", "last thing done when building a DLK5 directional lock?", {"all": ["Engagement test"]}),
    ("first_last", "For the audit record: is the swivel test the final operation of SFC40?", {"yes": True}),
    ("first_last", "Does the PTW31 wheel routing begin with applying the primer?", {"yes": False}),

    # product_tools
    ("product_tools", "List every tool needed to assemble SFC40.",
     {"all": SFC40_TOOLS, "none": ["brake tester", "runout gauge"]}),
    ("product_tools", "Which tools does the polyurethane tread wheel PTW31 call for, all of them please?",
     {"all": PTW31_TOOLS, "none": ["swivel tester", "torque wrench"]}),
    ("product_tools", "What tooling has to be at the station to build the swivel brake SWB6?",
     {"all": SWB6_TOOLS, "none": ["grease gun", "arbor press"]}),
    ("product_tools", "DLK5: give me the full tool list.",
     {"all": DLK5_TOOLS, "none": ["torque wrench", "brake tester"]}),
    ("product_tools", "Audit check: does the directional lock DLK5 use a torque wrench at any step?",
     {"yes": False}),

    # product_parts
    ("product_parts", "Which part numbers go into the SFC40 scaffold caster?",
     {"ids": ["p12620", "p12621", "p12622", "p12623", "p12624", "p12625", "p12626", "p12627"]}),
    ("product_parts", "Give the complete bill of parts for PTW31.",
     {"ids": ["p12624", "p12628", "p12629", "p12630", "p12631"]}),
    ("product_parts", "What parts does one SWB6 consume? Part numbers, every one.",
     {"ids": ["p12626", "p12632", "p12633", "p12634", "p12635", "p12636", "p12637", "p12638"]}),
    ("product_parts", "list all the components of directional lock DLK5",
     {"ids": ["p12634", "p12635", "p12638", "p12639"]}),

    # before_after
    ("before_after", "On the directional lock DLK5, what is done directly after the return spring is fitted?",
     {"all": ["Grease pawl guide"], "none": ["Close housing", "Engagement test"]}),
    ("before_after", "Which steps feed directly into Mount wheel on SFC40?",
     {"all": ["Rivet centre bolt", "Press wheel bearings"], "none": ["Tighten lock nut", "Swivel test"]}),
    ("before_after", "Does Load raceway balls on SFC40 have to be finished before the wheel gets mounted?",
     {"yes": True}),
    ("before_after", "SFC40: must Press wheel bearings wait until the caster fork has been set?",
     {"yes": False}),
    ("before_after", "What has to be complete immediately before the hub caps go on a PTW31?",
     {"all": ["Cure bond", "Grease bearings"], "none": ["Runout check"]}),
    ("before_after", "Which PTW31 operation lists Press bearings as its preceding op?",
     {"all": ["Grease bearings"], "none": ["Fit tread", "Runout check", "Cure bond"]}),
    ("before_after", "Before the cover plate is fastened on SWB6, which steps have to be done? "
     "All of them, not only the direct ones.",
     {"all": ["Clamp brake housing", "Insert locking pawl", "Hook return spring", "Mount brake pedal",
              "Secure pivot pin"], "none": ["Brake function test"]}),

    # times
    ("times", "How long is step 2 of SFC40?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "What's the total assembly time of one SFC40 scaffold caster?", {"pattern": r"\b490\b"}),
    ("times", "How long does the tread bond take to cure on the PTW31 wheel?", {"pattern": r"\b300\b|\b5 min"}),
    ("times", "Sum of all operation times for the tread wheel PTW31?", {"pattern": r"\b660\b|\b11 min"}),
    ("times", "How many seconds are allowed for op 30 on PTW31?", {"pattern": r"\b70\b"}),
    ("times", "how long does it take to close the DLK5 housing with its screws", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "What is the combined time of all DLK5 steps?", {"pattern": r"\b270\b|\b4\.5 min"}),

    # counts
    ("counts", "How many steps are in the SFC40 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Does the SWB6 instruction have exactly seven operations?", {"yes": True}),
    ("counts", "How many raceway balls go into an SFC40?", {"pattern": r"\b48\b"}),
    ("counts", "Number of M6 screws in one SWB6 brake?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many different tools are used on PTW31?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Count of distinct part numbers on the DLK5 directional lock?", {"pattern": r"\b4\b|\bfour\b"}),

    # products_using
    ("products_using", "Which products use the grease gun?",
     {"pattern": w("SFC40", "PTW31", "DLK5"), "none": ["SWB6"]}),
    ("products_using", "Where is the arbor press used, which products?",
     {"pattern": w("SFC40", "PTW31"), "none": ["SWB6", "DLK5"]}),
    ("products_using", "Which products need part p12624?",
     {"pattern": w("SFC40", "PTW31"), "none": ["SWB6", "DLK5"]}),
    ("products_using", "What products is the M12 lock nut p12626 fitted to?",
     {"pattern": w("SFC40", "SWB6"), "none": ["PTW31", "DLK5"]}),
    ("products_using", "Which products call for a spring hook?",
     {"pattern": w("SWB6", "DLK5"), "none": ["SFC40", "PTW31"]}),
    ("products_using", "Which assemblies need the torque wrench?",
     {"pattern": w("SFC40", "SWB6"), "none": ["PTW31", "DLK5"]}),

    # loose_step
    ("loose_step", "On SFC40, which step is the one where the steel balls get packed into the raceway?",
     {"pattern": r"Load raceway balls"}),
    ("loose_step", "What tool is used on PTW31 when the polyurethane tread is stretched onto the rim?",
     {"all": ["tread expander"]}),
    ("loose_step", "SWB6: which parts go in where the pedal is put on and pinned?",
     {"ids": ["p12633", "p12636"]}),
    ("loose_step", "For DLK5, when they screw the housing shut, what tool do they use?",
     {"all": ["cordless screwdriver"]}),
    ("loose_step", "In the SFC40 routing, how long is the bit where the wheel gets its bearings pressed in?",
     {"pattern": r"\b75\b"}),
    ("loose_step", "On PTW31, which tool is used to knock the hub caps on?", {"all": ["rubber mallet"]}),

    # part_ref
    ("part_ref", "What is p12621 used for?", {"pattern": w("SFC40") + "(?=.*Load raceway balls)"}),
    ("part_ref", "How many of part p12631 does PTW31 need?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which SWB6 step uses p12637?", {"pattern": r"Fasten cover plate"}),
    ("part_ref", "what's part p12639?", {"all": ["lock housing"], "pattern": r"\bDLK5\b"}),
    ("part_ref", "Quantity of p12624 in the SFC40 scaffold caster?", {"pattern": r"\b2\b|\btwo\b"}),

    # refuse (the documents do not say)
    ("refuse", "What torque should the lock nut on the SFC40 axle be tightened to?", {"refuse": True}),
    ("refuse", "How long does the brake function test take on SWB6?", {"refuse": True}),
    ("refuse", "Who supplies the polyurethane tread for PTW31?", {"refuse": True}),
    ("refuse", "What is the load rating of the SFC40 scaffold caster in kilograms?", {"refuse": True}),
    ("refuse", "Which revision is the DLK5 assembly document at?", {"refuse": True}),
    ("refuse", "What grease grade goes into the SFC40 raceway?", {"refuse": True}),
    ("refuse", "What's the total assembly time for one SWB6 swivel brake?", {"refuse": True}),
    ("refuse", "How many operators staff the PTW31 wheel line?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
