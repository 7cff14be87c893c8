"""Write questions.jsonl of the blind507 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
ALL = ["RBK3", "TSA5", "TRB6", "ESA7"]


def prods(*yes):
    """Whole-word patterns for the products that use something; the others must not be named."""
    return {"all": list(yes), "none": [p for p in ALL if p not in yes]}


def both(a, b):
    return {"pattern": rf"(?s)^(?=.*\b{a}\b)(?=.*\b{b}\b)"}


Q = [
    # first_last 6
    ("first_last", "what's the first thing done on RBK3?", {"all": ["Load bracket plate"]}),
    ("first_last", "TSA5 - which op closes it out", {"all": ["Final inspection"]}),
    ("first_last", "Where do we start on the adjustable top bracket?", {"all": ["Clamp bracket base"]}),
    ("first_last", "last step on esa7?", {"all": ["Pull test"]}),
    ("first_last", "What does the bottom roller bracket finish with", {"all": ["Spin test"]}),
    ("first_last", "first op on TSA5 and what's the last one", {"all": ["Load anchor plate", "Final inspection"]}),
    # product_tools 5
    ("product_tools", "which tools do I need to build RBK3",
     {"all": ["bracket jig", "arbor press", "roller fixture", "impact driver", "grease gun", "roller test stand"]}),
    ("product_tools", "Tool list for TSA5 please",
     {"all": ["anchor nest", "arbor press", "cone gauge", "impact driver", "torque wrench", "label applicator",
              "go/no-go gauge"]}),
    ("product_tools", "what tooling goes on the bench for trb6?",
     {"all": ["bracket jig", "arbor press", "roller fixture", "impact driver", "roller test stand"]}),
    ("product_tools", "Which tools are used across the extension spring anchor job",
     {"all": ["anchor nest", "clip pliers", "impact driver", "torque wrench", "label applicator", "pull tester"]}),
    ("product_tools", "all the tools for the bottom roller bracket?",
     {"all": ["bracket jig", "arbor press", "roller fixture", "impact driver", "grease gun", "roller test stand"]}),
    # product_parts 4
    ("product_parts", "what parts go into RBK3", {"ids": ["p13803", "p13804", "p13805", "p13806", "p13800", "p13801"]}),
    ("product_parts", "Give me the full parts list for the spring anchor plate",
     {"ids": ["p13808", "p13809", "p13810", "p13802", "p13811", "p13812"]}),
    ("product_parts", "which part numbers do I pull for TRB6?",
     {"ids": ["p13813", "p13814", "p13804", "p13815", "p13800", "p13801"]}),
    ("product_parts", "esa7 parts?", {"ids": ["p13816", "p13817", "p13802", "p13818", "p13812"]}),
    # before_after 7
    ("before_after", "On RBK3, what has to be finished right before the hinge leaf gets bolted?",
     {"all": ["Insert roller", "Fit hinge leaf"], "none": ["Grease roller", "Spin test"]}),
    ("before_after", "what comes straight after pressing the bushing in on RBK3",
     {"all": ["Insert roller"], "none": ["Fit hinge leaf", "Grease roller"]}),
    ("before_after", "TSA5: which ops need to be done before op 50",
     {"all": ["Fit winding cone", "Start lag screws"], "none": ["Apply warning label", "Final inspection"]}),
    ("before_after", "Everything that has to happen before the warning label goes on TSA5?",
     {"all": ["Load anchor plate", "Press centre bearing", "Fit winding cone", "Start lag screws",
              "Tighten set screws"], "none": ["Final inspection"]}),
    ("before_after", "what needs doing before the spin test on trb6, directly before it",
     {"all": ["Insert long-stem roller", "Fasten slide plate"], "none": ["Clamp bracket base"]}),
    ("before_after", "After the slide plate is fitted on TRB6 what can come next",
     {"all": ["Press roller bushing", "Fasten slide plate"], "none": ["Spin test", "Clamp bracket base"]}),
    ("before_after", "ESA7 - what's the next step once the lag screws are driven",
     {"all": ["Attach cable eye bolt"], "none": ["Pull test", "Fit spring clip"]}),
    # times 7
    ("times", "how long is step 4 on RBK3?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "Total time for the bottom roller bracket", {"pattern": r"\b320\b"}),
    ("times", "How many seconds does op 40 take on TSA5", {"pattern": r"\b50\b"}),
    ("times", "what's the full cycle for TSA5, all ops added up", {"pattern": r"\b225\b"}),
    ("times", "esa7 pull test - how long", {"pattern": r"\b180\b|\b3 min"}),
    ("times", "Total time for ESA7?", {"pattern": r"\b510\b|\b8\.5 min"}),
    ("times", "on TSA5 how long for fitting the cone and how long for the lag screws", both(30, 50)),
    # counts 6
    ("counts", "how many steps in RBK3", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "ESA7 has how many operations?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does TSA5 need", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "number of distinct tools on trb6?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "how many different part numbers are on the ESA7 sheet", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "TRB6: how many steps and how many different part numbers", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using 6
    ("products_using", "which products use the impact driver?", prods("RBK3", "TSA5", "TRB6", "ESA7")),
    ("products_using", "What do we build that needs the arbor press", prods("RBK3", "TSA5", "TRB6")),
    ("products_using", "which products take the nylon bushing p13804", prods("RBK3", "TRB6")),
    ("products_using", "where does part p13812 get used", prods("TSA5", "ESA7")),
    ("products_using", "Which jobs need the torque wrench?", prods("TSA5", "ESA7")),
    ("products_using", "roller test stand - what products is it used on", prods("RBK3", "TRB6")),
    # loose_step 6
    ("loose_step", "the bit where the roller gets its grease on RBK3, which step is that",
     {"all": ["Grease roller"]}),
    ("loose_step", "TSA5, the step where the bearing is pushed into the plate - what's it called",
     {"all": ["Press centre bearing"]}),
    ("loose_step", "which step on ESA7 is where the clip gets snapped in", {"all": ["Fit spring clip"]}),
    ("loose_step", "On trb6 which step puts the bolts through the slot?", {"all": ["Fasten slide plate"]}),
    ("loose_step", "what tool do I use on RBK3 when the hinge gets bolted on", {"all": ["impact driver"]}),
    ("loose_step", "ESA7 - what tool for putting the eye bolt on", {"all": ["torque wrench"]}),
    # part_ref 5
    ("part_ref", "what is p13815 for", {"all": ["long-stem roller"]}),
    ("part_ref", "How many of p13802 go into TSA5?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "what's p13809", {"all": ["centre bearing"]}),
    ("part_ref", "which step on ESA7 uses p13817", {"all": ["Fit spring clip"]}),
    ("part_ref", "how many p13800 on an RBK3", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse 8
    ("refuse", "how long does the spin test take on TRB6?", {"refuse": True}),
    ("refuse", "What's the total cycle time for the adjustable top bracket", {"refuse": True}),
    ("refuse", "what torque do the set screws on TSA5 get tightened to", {"refuse": True}),
    ("refuse", "ESA7 pull test - what force in newtons?", {"refuse": True}),
    ("refuse", "which supplier do the nylon bushings come from", {"refuse": True}),
    ("refuse", "How much does a hinge leaf cost", {"refuse": True}),
    ("refuse", "first step of the opener rail GDO2?", {"refuse": True}),
    ("refuse", "what colour is the TSA5 anchor plate painted", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
