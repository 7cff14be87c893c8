"""Write questions.jsonl of the blind684 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

GLA7_TOOLS = ["press nest", "arbor press", "circlip pliers", "washer jig", "torque wrench", "grease gun",
              "taper plug gauge"]
APB3_TOOLS = ["pivot fixture", "arbor press", "spring tweezers", "washer jig", "torque wrench", "grease gun",
              "swing test rig"]
GLR2_TOOLS = ["press nest", "arbor press", "O-ring cone", "circlip pliers", "marking stamp", "go/no-go gauge"]
SPB6_TOOLS = ["pivot fixture", "arbor press", "hex key", "shaft guide", "torque wrench", "swing test rig"]

PRODUCTS = ["GLA7", "APB3", "GLR2", "SPB6"]


def using(*names):
    return {"all": list(names), "none": [p for p in PRODUCTS if p not in names]}


Q = [
    # first_last
    ("first_last", "Name the first operation on the GLA7 gas lift adapter.",
     {"all": ["Load adapter plate"], "none": ["Gauge taper depth"]}),
    ("first_last", "What's the very last thing done when building an APB3?",
     {"all": ["Swing test"], "none": ["Clamp pivot block"]}),
    ("first_last", "GLR2 reducer adapter - which step do you start with?",
     {"all": ["Seat reducer body"], "none": ["Gauge liner bore"]}),
    ("first_last", "State the final operation in the SPB6 work instruction.",
     {"all": ["Swivel test"], "none": ["Clamp swivel block"]}),
    ("first_last", "Fill in the blank: the GLA7 routing finishes with the ______ operation.",
     {"all": ["Gauge taper depth"], "none": ["Load adapter plate"]}),
    ("first_last", "which check closes out the GLR2 job?",
     {"all": ["Gauge liner bore"], "none": ["Seat reducer body"]}),
    # product_tools
    ("product_tools", "List every tool needed to build GLA7.", {"all": GLA7_TOOLS}),
    ("product_tools", "Which tools does the APB3 armrest pivot block routing call for?", {"all": APB3_TOOLS}),
    ("product_tools", "Name the tools a new operator needs at hand for the GLR2.", {"all": GLR2_TOOLS}),
    ("product_tools", "What tooling goes into SPB6 assembly? Give all of it.", {"all": SPB6_TOOLS}),
    ("product_tools", "Does any step of GLR2 need a torque wrench?", {"yes": False}),
    # product_parts
    ("product_parts", "List all the part numbers that go into GLA7.",
     {"ids": ["p16740", "p16741", "p16742", "p16743", "p16744", "p16745"]}),
    ("product_parts", "Which parts does an APB3 consume? Part numbers please.",
     {"ids": ["p16750", "p16751", "p16752", "p16753", "p16754", "p16755", "p16756", "p16745"]}),
    ("product_parts", "Name every component of the GLR2 reducer adapter with its part number.",
     {"ids": ["p16746", "p16747", "p16748", "p16742"]}),
    ("product_parts", "What's on the SPB6 parts list, by number?",
     {"ids": ["p16757", "p16758", "p16759", "p16749", "p16756"]}),
    # before_after
    ("before_after", "On GLA7, which steps must be complete immediately before the taper bore gets greased?",
     {"all": ["Insert retaining ring", "Drive mounting bolts"], "none": ["Gauge taper depth"]}),
    ("before_after", "What comes directly after Press bronze bushing on APB3?",
     {"all": ["Insert pivot pin"], "none": ["Insert detent spring", "Swing test"]}),
    ("before_after",
     "Before the friction washers go on an APB3, list all the operations that have to be done already.",
     {"all": ["Clamp pivot block", "Press bronze bushing", "Insert detent spring", "Seat detent ball",
              "Insert pivot pin"],
      "none": ["Tighten lock nut", "Grease pivot", "Swing test"]}),
    ("before_after", "SPB6: name all the steps that must be finished before the lock nut is tightened.",
     {"all": ["Clamp swivel block", "Press swivel bearing", "Screw in index plunger", "Fit pivot shaft"],
      "none": ["Swivel test"]}),
    ("before_after", "Which operations can start as soon as the swivel bearing is pressed in on SPB6?",
     {"all": ["Screw in index plunger", "Fit pivot shaft"], "none": ["Tighten lock nut", "Swivel test"]}),
    ("before_after", "On GLR2, what's the step after Fit O-ring?",
     {"all": ["Insert retaining ring"], "none": ["Press polymer liner", "Gauge liner bore"]}),
    ("before_after",
     "In GLA7, which operations depend on the spacer washers being fitted, directly or further down the line?",
     {"all": ["Drive mounting bolts", "Grease taper bore", "Gauge taper depth"],
      "none": ["Load adapter plate", "Press taper sleeve", "Insert retaining ring"]}),
    # times
    ("times", "How long does step 5 of GLA7 take?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "State the total assembly time for one GLA7.", {"pattern": r"\b370\b"}),
    ("times", "Time allowed for op 60 on the APB3 sheet?", {"pattern": r"\b25\b"}),
    ("times", "What do all the APB3 operation times add up to?", {"pattern": r"\b235\b"}),
    ("times", "How long is screwing the index plunger into the SPB6 block supposed to take?",
     {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "Total time to build an SPB6, start to finish?", {"pattern": r"\b390\b|\b6\.5\s*min"}),
    ("times", "How many seconds for putting the detent ball in on APB3?", {"pattern": r"\b15\b"}),
    # counts
    ("counts", "How many steps are in the GLA7 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Count the operations on APB3.", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "How many different tools does GLR2 need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many spacer washers go on one GLA7?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many different part numbers does SPB6 use?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "Number of distinct tools in the APB3 routing, each counted once?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Which products use the arbor press?", using("GLA7", "APB3", "GLR2", "SPB6")),
    ("products_using", "Name the products whose routing calls for a torque wrench.", using("GLA7", "APB3", "SPB6")),
    ("products_using", "Which products take part p16745?", using("GLA7", "APB3")),
    ("products_using", "The M8 nylon lock nut - which products is it fitted on?", using("APB3", "SPB6")),
    ("products_using", "List the products that need the swing test rig.", using("APB3", "SPB6")),
    ("products_using", "Where is the press nest used? Give the products.", using("GLA7", "GLR2")),
    # loose_step
    ("loose_step", "In GLA7, which tool is used for the bit where the four bolts get driven in?",
     {"all": ["torque wrench"]}),
    ("loose_step", "On APB3, what's the step called where the little ball goes on top of the spring?",
     {"all": ["Seat detent ball"]}),
    ("loose_step", "GLR2: what do you use to roll the rubber seal into the outer groove?",
     {"all": ["O-ring cone"]}),
    ("loose_step", "For SPB6, name the operation where the shaft is pushed through the bearing.",
     {"all": ["Fit pivot shaft"]}),
    ("loose_step", "Which part goes in when the bushing is pressed into the APB3 bore?",
     {"ids": ["p16751"]}),
    ("loose_step", "What's the operation where the flange gets marked on the GLR2?",
     {"all": ["Stamp size code"]}),
    # part_ref
    ("part_ref", "What is p16743 used for?", {"all": ["spacer washer"]}),
    ("part_ref", "How many of p16744 go into a GLA7?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Which step installs p16759?", {"all": ["index plunger"]}),
    ("part_ref", "how many p16755 does one APB3 need", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p16747 - what is it, and which product is it in?", {"all": ["polymer liner", "GLR2"]}),
    # refuse
    ("refuse", "How long does it take to stamp the size code on GLR2?", {"refuse": True}),
    ("refuse", "What torque setting is the wrench set to for the GLA7 mounting bolts?", {"refuse": True}),
    ("refuse", "Which supplier makes the bronze bushing for APB3?", {"refuse": True}),
    ("refuse", "How many seconds does a whole GLR2 build take?", {"refuse": True}),
    ("refuse", "What colour is the O-ring on the GLR2?", {"refuse": True}),
    ("refuse", "How many SPB6 blocks does the line turn out per shift?", {"refuse": True}),
    ("refuse", "What grade of steel is the GLA7 adapter plate made from?", {"refuse": True}),
    ("refuse", "How many detent clicks should the APB3 swing test count?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q), "questions")
