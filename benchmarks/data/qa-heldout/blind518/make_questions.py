"""Write questions.jsonl of the blind518 held-out set (run from this folder; any Python 3).

Facts checked against `kb show BKS5|WHA3|RBB8 --json` in a private store (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*want, absent=()):
    """Whole-word product pattern: every product in `want` named, none of `absent`."""
    look = "".join(rf"(?=.*\b{p}\b)" for p in want)
    neg = "".join(rf"(?!.*\b{p}\b)" for p in absent)
    return {"pattern": "(?s)^" + neg + look}


BKS5_TOOLS = ["buckle fixture", "latch press", "spring hook", "riveting press", "snap fixture",
              "torque driver", "latch test rig"]
WHA3_TOOLS = ["rail fixture", "assembly pliers", "riveting press", "torque driver", "spring hook",
              "snap fixture", "force gauge"]
RBB8_TOOLS = ["buckle fixture", "latch press", "spring hook", "riveting press", "torque driver",
              "label applicator", "latch test rig"]
BKS5_PARTS = [f"p{n}" for n in range(13980, 13989)]
WHA3_PARTS = ["p13990", "p13991", "p13993", "p13995", "p13988", "p13992", "p13994", "p13996"]
RBB8_PARTS = ["p13980", "p13997", "p13982", "p13998", "p13984", "p13999", "p13988", "p13989"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done on the BKS5 stalk buckle?", {"all": ["Clamp buckle frame"]}),
    ("first_last", "BKS5 - which op closes out the routing?", {"all": ["Latch test"]}),
    ("first_last", "where does assembly of WHA3 start", {"all": ["Mount guide rail"]}),
    ("first_last", "Last operation on the webbing height adjuster?", {"all": ["Slide force check"]}),
    ("first_last", "On RBB8, which step do the operators begin with?", {"all": ["Load buckle frame"]}),
    ("first_last", "What's the final job on the rear bench buckle?", {"all": ["Release test"]}),
    # product_tools
    ("product_tools", "List every tool I need at the BKS5 station.", {"all": BKS5_TOOLS}),
    ("product_tools", "which tools does the WHA3 adjuster call for", {"all": WHA3_TOOLS}),
    ("product_tools", "What tooling has to be on hand to build an RBB8 buckle?", {"all": RBB8_TOOLS}),
    ("product_tools", "Does building WHA3 involve the riveting press at all?", {"yes": True}),
    ("product_tools", "Do I need a force gauge for the rear bench buckle RBB8?", {"yes": False}),
    # product_parts
    ("product_parts", "Give me the full parts list for BKS5, with part numbers.", {"ids": BKS5_PARTS}),
    ("product_parts", "Which part numbers go into the WHA3 height adjuster?", {"ids": WHA3_PARTS}),
    ("product_parts", "what parts get used up building one RBB8", {"ids": RBB8_PARTS}),
    ("product_parts", "What's the base part the RBB8 is built on?", {"all": ["buckle frame"], "ids": ["p13980"]}),
    # before_after
    ("before_after", "On BKS5, what has to be finished directly before the release button can be snapped on?",
     {"all": ["Fit ejector spring", "Rivet stalk cable"], "none": ["Close buckle housing", "Latch test"]}),
    ("before_after", "Everything on BKS5 that depends, directly or not, on riveting the stalk cable?",
     {"all": ["Snap release button", "Close buckle housing", "Latch test"],
      "none": ["Insert latch plate", "Fit ejector spring", "Clamp buckle frame"]}),
    ("before_after", "On BKS5 does the latch plate have to go in before the stalk cable is riveted?", {"yes": False}),
    ("before_after", "WHA3: which steps must be done right before the detent spring is fitted?",
     {"all": ["Insert slider carriage", "Press locking pin"],
      "none": ["Fit end stop", "Snap adjuster button", "Slide force check"]}),
    ("before_after", "For the height adjuster, what is held up until the end stop is on?",
     {"all": ["Snap adjuster button"], "none": ["Fit detent spring", "Insert slider carriage", "Press locking pin"]}),
    ("before_after", "Which operations does the WHA3 button snap step wait for, all the way back to the start?",
     {"all": ["Mount guide rail", "Insert slider carriage", "Press locking pin", "Fit end stop", "Fit detent spring"],
      "none": ["Slide force check"]}),
    ("before_after", "RBB8 - what comes right after the ejector spring is inserted?",
     {"all": ["Rivet webbing strap"], "none": ["Load buckle frame", "Press locking latch"]}),
    # times
    ("times", "How long is step 4 on BKS5?", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "How long does closing the housing take on the stalk buckle?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "total work content of BKS5, all steps added up", {"pattern": r"\b380\b|\b6\s*min\w*\s*(and\s*)?20\b"}),
    ("times", "What's the standard time for op 6 of RBB8?", {"pattern": r"\b10\b"}),
    ("times", "How much time does the release test on the rear bench buckle take?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "Sum of all the step times on RBB8, please.", {"pattern": r"\b285\b|\b4\s*min\w*\s*(and\s*)?45\b"}),
    ("times", "If I put steps 2 and 3 of BKS5 on one station, how many seconds is that?", {"pattern": r"\b60\b"}),
    # counts
    ("counts", "How many steps are in the BKS5 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many different part numbers does WHA3 use", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Number of distinct tools needed for RBB8?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many housing screws go into one BKS5?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "Counting quantities, how many pieces in total get fitted on one BKS5?", {"pattern": r"\b11\b|\beleven\b"}),
    ("counts", "How many rivets does an RBB8 take?", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "Which products use the riveting press?", prods("BKS5", "WHA3", "RBB8")),
    ("products_using", "Where is the snap fixture used?", prods("BKS5", "WHA3", absent=("RBB8",))),
    ("products_using", "Which assemblies need the latch test rig?", prods("BKS5", "RBB8", absent=("WHA3",))),
    ("products_using", "Which products is part p13988 fitted in?", prods("BKS5", "WHA3", "RBB8")),
    ("products_using", "what products take the ejector spring p13982", prods("BKS5", "RBB8", absent=("WHA3",))),
    ("products_using", "Which of our products need the buckle fixture?", prods("BKS5", "RBB8", absent=("WHA3",))),
    # loose_step
    ("loose_step", "On BKS5, the step where the cable gets riveted on - which step number is that?",
     {"pattern": r"\b4\b"}),
    ("loose_step", "What tool is used on WHA3 for the bit where the spring goes in between the carriage and the pin?",
     {"all": ["spring hook"]}),
    ("loose_step", "RBB8, the part where they stick the sticker on the housing - how long does that take?",
     {"pattern": r"\b10\b"}),
    ("loose_step", "For the stalk buckle, the step where the two housing halves get screwed together: which parts go in?",
     {"ids": ["p13986", "p13987", "p13988"]}),
    ("loose_step", "Which tool do they use on WHA3 when the carriage is slid onto the rail?", {"all": ["assembly pliers"]}),
    ("loose_step", "RBB8: how long is the job where the strap gets fixed to the frame?", {"pattern": r"\b60\b|\b1\s*min"}),
    # part_ref
    ("part_ref", "What is p13983?", {"all": ["stalk cable"]}),
    ("part_ref", "How many of p13984 go into RBB8?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "what's p13996 and which step puts it on", {"all": ["cover cap", "Snap adjuster button"]}),
    ("part_ref", "Which step of RBB8 uses p13997?", {"all": ["Press locking latch"]}),
    ("part_ref", "p13992 - what part is that?", {"all": ["detent spring"]}),
    # refuse
    ("refuse", "How long does a WHA3 take to build in total?", {"refuse": True}),
    ("refuse", "What's the time for the slide force check on the webbing height adjuster?", {"refuse": True}),
    ("refuse", "What torque are the housing screws on BKS5 tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the webbing strap for RBB8?", {"refuse": True}),
    ("refuse", "What release force does the BKS5 latch test have to reach to pass?", {"refuse": True}),
    ("refuse", "What does the RBB8 buckle housing cost?", {"refuse": True}),
    ("refuse", "How many RBB8 buckles are built per shift?", {"refuse": True}),
    ("refuse", "What colour is the WHA3 adjuster button?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
