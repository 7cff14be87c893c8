"""Write questions.jsonl of the blind551 held-out set (run from this folder).

    python make_questions.py

Each expectation follows the documents in docs/ as `kb show <ID> --json` reads them
(times in seconds as stored; CPP9 has no times; TSP4 has no predecessors, so document order).
"""

import json
import re
from pathlib import Path

HERE = Path(__file__).resolve().parent

NDV6_TOOLS = ["soft-jaw vise", "stem guide", "O-ring cone", "arbor press", "magnetic pick", "torque wrench",
              "hex key", "pressure test rig"]
BSV2_TOOLS = ["holding fixture", "arbor press", "magnetic pick", "O-ring cone", "torque wrench",
              "pressure test rig", "paint marker"]
CPP9_TOOLS = ["collet fixture", "seal installer", "arbor press", "circlip pliers", "ring gauge"]
TSP4_TOOLS = ["bench vise", "seal installer", "pick tool", "oil brush", "test bore gauge"]


def sec(n: int, minutes: str | None = None) -> str:
    """A time answer: the seconds as stored, or the minute form when a person would give it."""
    p = rf"\b{n}(\.0)?\b"
    if minutes:
        p += rf"|\b{re.escape(minutes)} ?min"
    return p


def num(n: int, word: str) -> str:
    return rf"\b{n}\b|\b{word}\b"


Q = [
    # first_last
    ("first_last", "What's the very first job when building NDV6?", {"all": ["Clamp valve body"]}),
    ("first_last", "Which operation closes out the BSV2 routing?", {"all": ["Mark setting"]}),
    ("first_last", "On the chrome-plated pump piston, where do we start?", {"all": ["Clamp piston rod"]}),
    ("first_last", "last thing done on tsp4?", {"all": ["Stroke test"]}),
    ("first_last", "Which step finishes off the CPP9 work instruction?", {"all": ["Gauge check"]}),
    ("first_last", "What does the ball-seat release valve sheet begin with?", {"all": ["Load valve housing"]}),
    # product_tools
    ("product_tools", "List every tool I need to stage at the bench for NDV6.", {"all": NDV6_TOOLS}),
    ("product_tools", "What tooling has to be on the cart for the BSV2 valve?", {"all": BSV2_TOOLS}),
    ("product_tools", "Which tools does the CPP9 piston call for?", {"all": CPP9_TOOLS}),
    ("product_tools", "Tools for the twin-seal pump piston - all of them please.", {"all": TSP4_TOOLS}),
    ("product_tools", "Do I need a hex key anywhere on BSV2?", {"yes": False}),
    # product_parts
    ("product_parts", "Give me the full parts list for the needle-type release valve NDV6.",
     {"ids": ["p14520", "p14521", "p14522", "p14523", "p14524", "p14525", "p14526", "p14527"]}),
    ("product_parts", "Which part numbers do I have to kit for BSV2?",
     {"ids": ["p14528", "p14529", "p14530", "p14521", "p14531"]}),
    ("product_parts", "what parts go into CPP9", {"ids": ["p14532", "p14533", "p14534", "p14535", "p14536"]}),
    ("product_parts", "Bill of materials for TSP4, please.", {"ids": ["p14537", "p14538", "p14535", "p14539"]}),
    # before_after
    ("before_after", "On NDV6, what does step 6 wait on directly?",
     {"all": ["Fit stem O-rings", "Drop check ball"], "none": ["Fit release knob", "Leak test"]}),
    ("before_after", "Once the seat insert is pressed into the NDV6 body, which step follows straight after it?",
     {"all": ["Drop check ball"], "none": ["Insert needle stem", "Fit stem O-rings"]}),
    ("before_after", "BSV2: can op 50 be started before the O-ring has been fitted?", {"yes": False}),
    ("before_after", "For BSV2, what all has to be done before the pressure test, going all the way back?",
     {"all": ["Load valve housing", "Press ball seat", "Insert release ball", "Fit O-ring",
              "Screw in release screw"], "none": ["Mark setting"]}),
    ("before_after", "On CPP9, what can't start until the wiper bushing has been pressed on?",
     {"all": ["Secure retaining clip"], "none": ["Fit cup seal", "Fit backup ring"]}),
    ("before_after", "CPP9 step 4 - what is it waiting for?",
     {"all": ["Fit cup seal"], "none": ["Press wiper bushing", "Secure retaining clip"]}),
    ("before_after", "Which operation comes right after the backup rings go on, on TSP4?",
     {"all": ["Fit upper seal"], "none": ["Mount piston blank"]}),
    # times
    ("times", "How long is step 3 on NDV6?", {"pattern": sec(60, "1")}),
    ("times", "How much time do we allow for screwing the gland nut down on the needle valve?",
     {"pattern": sec(90, "1.5")}),
    ("times", "What's the total assembly time for one NDV6?", {"pattern": sec(460)}),
    ("times", "How many seconds does op 60 take on BSV2?", {"pattern": sec(90)}),
    ("times", "BSV2 - what does it add up to in time, end to end?", {"pattern": sec(255)}),
    ("times", "How long does it take to oil the seals on TSP4?", {"pattern": sec(15)}),
    ("times", "Overall time to build the twin-seal pump piston?", {"pattern": sec(290)}),
    # counts
    ("counts", "How many steps are there in the NDV6 routing?", {"pattern": num(8, "eight")}),
    ("counts", "How many different tools does BSV2 use?", {"pattern": num(7, "seven")}),
    ("counts", "Counting each tool once, how many tools are needed for CPP9?", {"pattern": num(5, "five")}),
    ("counts", "How many different part numbers does TSP4 use?", {"pattern": num(4, "four")}),
    ("counts", "How many operations make up the chrome-plated piston job?", {"pattern": num(6, "six")}),
    ("counts", "number of steps for TSP4?", {"pattern": num(6, "six")}),
    # products_using
    ("products_using", "Which products use the arbor press?",
     {"all": ["NDV6", "BSV2", "CPP9"], "none": ["TSP4"]}),
    ("products_using", "Which assemblies need a torque wrench?",
     {"all": ["NDV6", "BSV2"], "none": ["CPP9", "TSP4"]}),
    ("products_using", "The seal installer - which products is it on?",
     {"all": ["CPP9", "TSP4"], "none": ["NDV6", "BSV2"]}),
    ("products_using", "Which products call for part p14521?",
     {"all": ["NDV6", "BSV2"], "none": ["CPP9", "TSP4"]}),
    ("products_using", "What builds is the backup ring p14535 used in?",
     {"all": ["CPP9", "TSP4"], "none": ["NDV6", "BSV2"]}),
    ("products_using", "Which products go through the pressure test rig?",
     {"all": ["NDV6", "BSV2"], "none": ["CPP9", "TSP4"]}),
    # loose_step
    ("loose_step", "On NDV6, what tool is used for the bit where the brass seat gets pressed in?",
     {"all": ["arbor press"]}),
    ("loose_step", "In BSV2, how long is the step where the ball is set down on the seat?",
     {"pattern": r"\b10(\.0)? ?(s\b|sec)"}),
    ("loose_step", "For TSP4, which part goes in when the top lip seal is rolled into its groove?",
     {"ids": ["p14539"]}),
    ("loose_step", "On CPP9, the step where the clip gets snapped in - what does it wait for?",
     {"all": ["Press wiper bushing", "Fit backup ring"], "none": ["Gauge check"]}),
    ("loose_step", "How long does the NDV6 leak check take?", {"pattern": sec(150, "2.5")}),
    ("loose_step", "BSV2: what do they use when the screw is backed off and its position painted?",
     {"all": ["paint marker"]}),
    # part_ref
    ("part_ref", "What is p14524 for?", {"all": ["check ball"]}),
    ("part_ref", "How many of p14521 does one NDV6 take?", {"pattern": num(2, "two")}),
    ("part_ref", "What's part p14531 and where does it go?", {"all": ["release screw"]}),
    ("part_ref", "how many p14535 go into a TSP4", {"pattern": num(2, "two")}),
    ("part_ref", "Which step fits p14533?", {"all": ["Fit cup seal"]}),
    # refuse (no part IDs)
    ("refuse", "What torque should the NDV6 gland nut be tightened to?", {"refuse": True}),
    ("refuse", "How long does fitting the cup seal take on CPP9?", {"refuse": True}),
    ("refuse", "What's the total cycle time for the chrome-plated pump piston?", {"refuse": True}),
    ("refuse", "Which grade of hydraulic oil gets brushed on in TSP4?", {"refuse": True}),
    ("refuse", "Who supplies the valve housing for BSV2?", {"refuse": True}),
    ("refuse", "At what pressure is the NDV6 leak test run?", {"refuse": True}),
    ("refuse", "How many operators staff the BSV2 station?", {"refuse": True}),
    ("refuse", "What's the first step on the JRC5 bypass cartridge?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
