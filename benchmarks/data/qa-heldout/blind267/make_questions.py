"""Write questions.jsonl of the blind267 held-out set (run from this folder): python make_questions.py

Expectations follow the documents in docs/ as `kb show` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(a, b):
    return rf"(?s)(?=.*\b{a}\b)(?=.*\b{b}\b)"


HPJ3_TOOLS = ["pump body fixture", "piston press", "torque wrench", "spring compressor",
              "oil filling station", "pressure test rig"]
LRW6_TOOLS = ["roller nest", "bearing press", "spacer guide", "axle press", "circlip pliers",
              "grease gun", "spin test stand"]
STW8_TOOLS = ["hub fixture", "bearing press", "axle press", "circlip pliers", "torque wrench",
              "grease gun", "spin test stand"]
HPJ3_PARTS = [f"p{n}" for n in range(5760, 5768)]
LRW6_PARTS = [f"p{n}" for n in range(5770, 5776)]
STW8_PARTS = ["p5776", "p5771", "p5777", "p5774", "p5778", "p5779", "p5775"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building the HPJ3 pump?", {"all": ["Clamp pump body"]}),
    ("first_last", "Which operation finishes off the HPJ3 routing?", {"all": ["Pressure test"]}),
    ("first_last", "How does assembly of the LRW6 load roller begin?", {"all": ["Place roller"]}),
    ("first_last", "what is the final operation on LRW6", {"all": ["Spin check"]}),
    ("first_last", "Where do I start on the STW8 steer wheel?", {"all": ["Place wheel hub"]}),
    ("first_last", "And the last step for STW8 - what is it?", {"all": ["Spin check"]}),
    # product_tools
    ("product_tools", "What tools do I need to build HPJ3?", {"all": HPJ3_TOOLS}),
    ("product_tools", "List every tool used on the LRW6 roller.", {"all": LRW6_TOOLS, "none": ["torque wrench"]}),
    ("product_tools", "Which tools does the steer wheel STW8 call for?", {"all": STW8_TOOLS, "none": ["roller nest", "spacer guide"]}),
    ("product_tools", "I'm setting up the bench for the pallet truck pump unit. What tooling has to be there?", {"all": HPJ3_TOOLS}),
    ("product_tools", "What equipment do I need, step by step, for the polyurethane steer wheel?", {"all": STW8_TOOLS}),
    # product_parts
    ("product_parts", "Which parts go into HPJ3?", {"ids": HPJ3_PARTS}),
    ("product_parts", "Give me the full parts list for the LRW6 load roller.", {"ids": LRW6_PARTS}),
    ("product_parts", "What part numbers do I need to pick for one STW8?", {"ids": STW8_PARTS}),
    ("product_parts", "Which components make up the fork load roller?", {"ids": LRW6_PARTS}),
    # before_after
    ("before_after", "What has to be finished before the pump cover can go on HPJ3?",
     {"all": ["Fit release valve", "Insert return spring"], "none": ["Fill hydraulic oil", "Pressure test"]}),
    ("before_after", "On HPJ3, which step follows directly after the pump piston is inserted?",
     {"all": ["Insert return spring"], "none": ["Fit release valve"]}),
    ("before_after", "Does the release valve need to be fitted before the return spring goes in on HPJ3?", {"yes": False}),
    ("before_after", "Which operations come right after op 40 on LRW6?",
     {"all": ["Fit circlips", "Grease bearings"], "none": ["Press bearings", "Insert spacer tube", "Place roller"]}),
    ("before_after", "What must be done before the axle can be pressed into the LRW6 roller?",
     {"all": ["Press bearings", "Insert spacer tube"], "none": ["Fit circlips", "Grease bearings", "Spin check"]}),
    ("before_after", "List all the operations that have to be completed, directly or indirectly, before the LRW6 spin check.",
     {"all": ["Place roller", "Press bearings", "Insert spacer tube", "Insert axle", "Fit circlips", "Grease bearings"]}),
    ("before_after", "For STW8, which steps all have to be done at some point before the bearings get greased?",
     {"all": ["Place wheel hub", "Press bearings", "Insert axle sleeve", "Fit circlips", "Mount wheel fork"],
      "none": ["Spin check"]}),
    # times
    ("times", "How long does step 5 on HPJ3 take?", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "How much time is allowed for filling the oil on the pump unit?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "What's the total assembly time for HPJ3?", {"pattern": r"\b545\b|\b9 ?min(ute)?s?,? (and )?5 ?s"}),
    ("times", "how long is op 60 on the LRW6 roller", {"pattern": r"\b18\b"}),
    ("times", "How many seconds does it take to press the axle into the load roller?", {"pattern": r"\b35\b"}),
    ("times", "Add up all the step times for LRW6 - what do you get?", {"pattern": r"\b183\b"}),
    ("times", "What's the time for the spin check on LRW6?", {"pattern": r"\b25\b"}),
    # counts
    ("counts", "How many steps are in the HPJ3 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does LRW6 need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many circlips go into one STW8 wheel?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "How many cap screws hold the cover on the HPJ3 pump?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many distinct part numbers are used on STW8?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Number of tools used to build the HPJ3?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "Which products use the bearing press?", {"pattern": both("LRW6", "STW8"), "none": ["HPJ3"]}),
    ("products_using", "Which products is the torque wrench used on?", {"pattern": both("HPJ3", "STW8"), "none": ["LRW6"]}),
    ("products_using", "Which products need the piston press?", {"pattern": r"\bHPJ3\b", "none": ["LRW6", "STW8"]}),
    ("products_using", "Which assemblies contain p5774?", {"pattern": both("LRW6", "STW8"), "none": ["HPJ3"]}),
    ("products_using", "What products are built with the 6204 ball bearings?", {"pattern": both("LRW6", "STW8"), "none": ["HPJ3"]}),
    ("products_using", "Which of our products go through the spin test stand?", {"pattern": both("LRW6", "STW8"), "none": ["HPJ3"]}),
    # loose_step
    ("loose_step", "On HPJ3, which step is the one where the spring gets squeezed and slipped over the rod?", {"all": ["Insert return spring"]}),
    ("loose_step", "In the pump routing, at which step do we check for leaks at 200 bar?", {"all": ["Pressure test"]}),
    ("loose_step", "Which LRW6 operation is the bit where the spacer goes in between the bearing seats?", {"all": ["Insert spacer tube"]}),
    ("loose_step", "On the load roller, when do the clips get snapped onto the axle ends?", {"all": ["Fit circlips"]}),
    ("loose_step", "Which step on STW8 is where the fork gets bolted on?", {"all": ["Mount wheel fork"]}),
    ("loose_step", "What step number on the steer wheel is the one where the sleeve is pushed through the bearings?",
     {"all": ["axle sleeve"], "pattern": r"\b3\b"}),
    # part_ref
    ("part_ref", "What is p5763 for?", {"all": ["release valve"]}),
    ("part_ref", "How many of p5766 does one HPJ3 need?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "what's part p5779", {"all": ["fork bolt"]}),
    ("part_ref", "In which step is p5772 used?", {"all": ["Insert spacer tube"]}),
    ("part_ref", "How many p5771 go into a single STW8 steer wheel?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "What torque should the HPJ3 cover screws be tightened to?", {"refuse": True}),
    ("refuse", "How long does the bearing pressing step take on STW8?", {"refuse": True}),
    ("refuse", "What's the total assembly time of the steer wheel STW8?", {"refuse": True}),
    ("refuse", "Which supplier delivers the polyurethane rollers?", {"refuse": True}),
    ("refuse", "What grade of hydraulic oil goes into the HPJ3 pump?", {"refuse": True}),
    ("refuse", "What does it cost to build one pallet truck pump unit?", {"refuse": True}),
    ("refuse", "How many operators work on the LRW6 line?", {"refuse": True}),
    ("refuse", "What is the rated load of the LRW6 roller?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
