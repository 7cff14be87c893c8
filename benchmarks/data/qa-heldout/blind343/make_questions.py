"""Write questions.jsonl of the blind343 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*yes, no=()):
    """Whole-word pattern for every product in yes, none of no named."""
    pat = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in yes)
    exp = {"pattern": pat}
    if no:
        exp["none"] = list(no)
    return exp


HPP4_TOOLS = ["housing fixture", "seal press", "piston guide sleeve", "ball magnet", "torque wrench",
              "spring compressor", "oil filling station", "pressure test rig"]
QLP2_TOOLS = ["housing fixture", "seal press", "piston guide sleeve", "ball magnet", "torque wrench",
              "oil filling station", "pressure test rig"]
NSW5_TOOLS = ["hub fixture", "bearing press", "axle press", "circlip pliers", "grease gun", "spin test stand"]
RSW7_TOOLS = ["hub fixture", "bearing press", "seal press", "torque wrench", "axle press", "circlip pliers",
              "spin test stand"]

Q = [
    # first_last
    ("first_last", "What's the opening operation on the HPP4 pump unit?", {"all": ["Clamp pump housing"]}),
    ("first_last", "HPP4 - which operation closes out the routing?", {"all": ["Pressure test"]}),
    ("first_last", "Where does assembly of QLP2 start, i.e. what is op 10?", {"all": ["Load pump body"]}),
    ("first_last", "last thing done on the nylon steering wheel NSW5?", {"all": ["Spin check"]}),
    ("first_last", "Which step comes first when building the RSW7 wheel?", {"all": ["Clamp wheel rim"]}),
    ("first_last", "What is the final operation for RSW7 before it leaves the station?", {"all": ["Runout check"]}),
    # product_tools
    ("product_tools", "I need to kit the bench for HPP4. Which tools does the whole routing call for?",
     {"all": HPP4_TOOLS}),
    ("product_tools", "List every tool used on QLP2.", {"all": QLP2_TOOLS, "none": ["spring compressor"]}),
    ("product_tools", "What equipment do I need to assemble the nylon steering wheel NSW5 from start to finish?",
     {"all": NSW5_TOOLS, "none": ["torque wrench", "seal press"]}),
    ("product_tools", "tools required for rubber steering wheel RSW7, all steps", {"all": RSW7_TOOLS,
                                                                                   "none": ["grease gun"]}),
    ("product_tools", "Does the RSW7 routing use a grease gun anywhere?", {"yes": False}),
    # product_parts
    ("product_parts", "Give me the full parts list, with part numbers, for HPP4.",
     {"ids": ["p11060", "p11061", "p11062", "p11063", "p11064", "p11065", "p11066"]}),
    ("product_parts", "Which part numbers go into a QLP2 quick-lift pump unit?",
     {"ids": ["p11061", "p11063", "p11066", "p11067", "p11068", "p11069", "p11070", "p11071", "p11072"]}),
    ("product_parts", "What parts are consumed building one NSW5?", {"ids": ["p11074", "p11075", "p11076", "p11077"]}),
    ("product_parts", "bill of materials for RSW7 please",
     {"ids": ["p11072", "p11073", "p11075", "p11076", "p11077", "p11078", "p11079"]}),
    # before_after
    ("before_after", "On HPP4, what's the step immediately following the check valve balls?",
     {"all": ["Install release valve"], "none": ["Mount return spring", "Press piston seal"]}),
    ("before_after", "Before oil can be filled on HPP4, which operations all have to be complete?",
     {"all": ["Clamp pump housing", "Press piston seal", "Insert pump piston", "Fit check valve balls",
              "Install release valve", "Mount return spring"], "none": ["Pressure test"]}),
    ("before_after", "HPP4: what has to be done, directly or indirectly, before the return spring can be mounted?",
     {"all": ["Insert pump piston", "Press piston seal", "Clamp pump housing"],
      "none": ["Fit check valve balls", "Install release valve"]}),
    ("before_after", "Which ops are the direct predecessors of op 60 on QLP2?",
     {"all": ["Insert pistons", "Install bypass valve"], "none": ["Fit check balls", "Press piston seals"]}),
    ("before_after", "Once the check balls are fitted on QLP2, which operations still follow from it down to the end?",
     {"all": ["Install bypass valve", "Bolt piston cover", "Fill hydraulic oil", "Pressure test"],
      "none": ["Insert pistons", "Press piston seals", "Load pump body"]}),
    ("before_after", "For RSW7, everything downstream of fitting the hub cover?",
     {"all": ["Insert axle", "Fit circlips", "Runout check"], "none": ["Press bearings", "Fit dust caps"]}),
    ("before_after", "NSW5: after the circlips are snapped on, what's the next operation?",
     {"all": ["Grease bearings"], "none": ["Insert axle", "Press bearings"]}),
    # times
    ("times", "How long is step 3 of HPP4?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "Total assembly time for one HPP4, all steps added up?", {"pattern": r"\b530\b|8 min\w* 50"}),
    ("times", "What's the time allowed for op 70 on QLP2?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "sum of all step times on the quick-lift pump unit QLP2", {"pattern": r"\b495\b|8 min\w* 15"}),
    ("times", "RSW7: how many seconds for fitting the dust caps?", {"pattern": r"\b45\b|0\.75 min"}),
    ("times", "What does the complete RSW7 work instruction add up to in time?", {"pattern": r"\b435\b|7 min\w* 15|7\.25 min"}),
    ("times", "How long does the HPP4 pressure test take?", {"pattern": r"\b150\b|2\.5 min"}),
    # counts
    ("counts", "How many operations are in the HPP4 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Number of steps for NSW5?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does RSW7 need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct part numbers appear on the QLP2 routing sheet?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "Count of distinct tools across the HPP4 steps?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "On QLP2, in how many operations is the torque wrench used?", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "Which products need the torque wrench?", products("HPP4", "QLP2", "RSW7", no=["NSW5"])),
    ("products_using", "Where else is the bearing press used - which products?", products("NSW5", "RSW7", no=["HPP4", "QLP2"])),
    ("products_using", "Which products is part p11061 built into?", products("HPP4", "QLP2", no=["NSW5", "RSW7"])),
    ("products_using", "which products take the circlips p11077", products("NSW5", "RSW7", no=["HPP4", "QLP2"])),
    ("products_using", "What products have a step that uses the seal press?", products("HPP4", "QLP2", "RSW7", no=["NSW5"])),
    ("products_using", "The M6 cap screws p11072 - which assemblies use them?", products("QLP2", "RSW7", no=["HPP4", "NSW5"])),
    # loose_step
    ("loose_step", "On HPP4, which tool does the job where the U-cup goes into the bore?", {"all": ["seal press"]}),
    ("loose_step", "QLP2: what parts are needed where the cover gets bolted down over the two bores?",
     {"ids": ["p11071", "p11072"]}),
    ("loose_step", "RSW7 - how long is the bit where the caps go over the bearings?", {"pattern": r"\b45\b|0\.75 min"}),
    ("loose_step", "What do we push the axle through the bearings with on NSW5?", {"all": ["axle press"]}),
    ("loose_step", "HPP4: which part goes in when the release cartridge is screwed into the side port?", {"ids": ["p11064"]}),
    ("loose_step", "How long does the leak check take on the quick-lift pump QLP2?", {"pattern": r"\b120\b|\b2 min"}),
    # part_ref
    ("part_ref", "What is p11064?", {"all": ["release valve"]}),
    ("part_ref", "How many of p11072 does one RSW7 take?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "part p11079 - what is it and where is it used?", {"all": ["dust cap", "RSW7"]}),
    ("part_ref", "How many p11063 go into a QLP2?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "In which NSW5 operation does p11077 get fitted?", {"all": ["Fit circlips"]}),
    # refuse
    ("refuse", "What torque are the cap screws on the QLP2 piston cover tightened to?", {"refuse": True}),
    ("refuse", "How long does greasing the bearings take on NSW5?", {"refuse": True}),
    ("refuse", "Who supplies the piston seals?", {"refuse": True}),
    ("refuse", "Which grade of hydraulic oil is filled into HPP4?", {"refuse": True}),
    ("refuse", "What colour is the tyre on the RSW7 wheel?", {"refuse": True}),
    ("refuse", "How much does the steering axle weigh?", {"refuse": True}),
    ("refuse", "What is the total assembly time of one NSW5 wheel?", {"refuse": True}),
    ("refuse", "What is the last operation on the pump unit HPP9?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
