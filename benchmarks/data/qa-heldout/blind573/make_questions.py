"""Write questions.jsonl of the blind573 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID> --json` reads them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*want):
    """Whole-word lookaheads: every product in `want` must be named."""
    return "^" + "".join(rf"(?=[\s\S]*\b{p}\b)" for p in want)


Q = [
    # first_last
    ("first_last", "whats the first thing you do on the FCB3?", {"all": ["Clamp base plate"]}),
    ("first_last", "last step for mcb8?", {"all": ["Pull test"]}),
    ("first_last", "Where do I start with the bow fairlead roller", {"all": ["Load frame"]}),
    ("first_last", "what's the final job on sfr2", {"all": ["Rotation check"]}),
    ("first_last", "how does the mooring cleat base start off", {"all": ["Mount base casting"]}),
    ("first_last", "BFR8 - what do we end with?", {"all": ["Spin check"]}),
    # product_tools
    ("product_tools", "what tools do i need for fcb3",
     {"all": ["deck fixture", "arbor press", "soft-face mallet", "spring tweezers", "torque driver",
              "gasket roller", "latch gauge"]}),
    ("product_tools", "which tools go with the mooring cleat base?",
     {"all": ["deck fixture", "locating pins", "torque driver", "lifting clamp", "torque wrench",
              "gasket roller", "pull tester"]}),
    ("product_tools", "tool list for BFR8 pls",
     {"all": ["frame jig", "arbor press", "torque driver", "roller guide", "soft-face mallet",
              "split-pin pliers", "grease gun", "spin tester"]}),
    ("product_tools", "wat tools does the sheave fairlead roller take",
     {"all": ["bench vise", "arbor press", "sheave guide", "soft-face mallet", "split-pin pliers",
              "grease gun", "feeler gauge"]}),
    ("product_tools", "do i need a torque wrench for the fcb3 at all?", {"yes": False}),
    # product_parts
    ("product_parts", "what parts go into fcb3",
     {"ids": ["p14900", "p14901", "p14902", "p14903", "p14904", "p14905", "p14906", "p14907"]}),
    ("product_parts", "parts list for the mooring cleat base",
     {"ids": ["p14904", "p14907", "p14908", "p14909", "p14911", "p14912"]}),
    ("product_parts", "which bits do I have to pick to build a bow fairlead roller",
     {"ids": ["p14904", "p14910", "p14914", "p14915", "p14916", "p14917", "p14919"]}),
    ("product_parts", "sfr2 parts?", {"ids": ["p14910", "p14913", "p14916", "p14918", "p14919"]}),
    # before_after
    ("before_after", "what has to be done before the gasket gets stuck on, fcb3",
     {"all": ["Fit folding horn", "Screw cover plate"], "none": ["Fold test"]}),
    ("before_after", "on fcb3 what comes straight after clamping the base plate?",
     {"all": ["Press hinge bushes", "Insert detent spring"], "none": ["Bond gasket", "Fold test"]}),
    ("before_after", "fcb3: can i put the detent spring in before the horn is fitted?", {"yes": True}),
    ("before_after", "before i tighten the horn bolts on mcb8 what needs doing",
     {"all": ["Set horn body"], "none": ["Fit backing plate", "Screw backing plate", "Apply gasket", "Pull test"]}),
    ("before_after", "what do I have to finish before the nylon roller goes in (bfr8)",
     {"all": ["Press roller bushings", "Fit cheek plates"],
      "none": ["Push axle", "Fit split pin", "Grease roller", "Spin check"]}),
    ("before_after", "everything that comes after pushing the axle in on the bow fairlead roller?",
     {"all": ["Fit split pin", "Grease roller", "Spin check"],
      "none": ["Load frame", "Press roller bushings", "Fit cheek plates", "Insert nylon roller"]}),
    ("before_after", "on the sfr2 which step comes rigth after setting the sheave",
     {"all": ["Drive axle"], "none": ["Fit split pins", "Grease sheave", "Rotation check"]}),
    # times (seconds as stored)
    ("times", "how long does the fold test take on fcb3", {"pattern": r"\b120\b|(?<![.\d])2 ?min"}),
    ("times", "time for step 3 of bfr8?", {"pattern": r"\b70\b|\b1 ?min\w* (and )?10\b"}),
    ("times", "total time to build one fcb3", {"pattern": r"\b415\b|\b6 ?min\w* (and )?55\b"}),
    ("times", "whats the total cycle for a bow fairlead roller", {"pattern": r"\b280\b|\b4 ?min\w* (and )?40\b"}),
    ("times", "how many secs to press the hinge bushes in on the folding cleat base", {"pattern": r"\b45\b"}),
    ("times", "sfr2 start to finish, how long?", {"pattern": r"\b300\b|(?<![.\d])5 ?min"}),
    ("times", "how long do the split pins take on sfr2", {"pattern": r"\b60\b|(?<![.\d])1 ?min"}),
    # counts
    ("counts", "how many steps in mcb8", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many operations has the bow fairlead roller got", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "number of diferent tools for fcb3", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many different part numbers are on the sfr2", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "how many split pins go in one sfr2", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "count of tools used on bfr8?", {"pattern": r"\b8\b|\beight\b"}),
    # products_using
    ("products_using", "which products use the arbor press",
     {"pattern": products("FCB3", "BFR8", "SFR2"), "none": ["MCB8"]}),
    ("products_using", "wich products need the gasket roller",
     {"pattern": products("FCB3", "MCB8"), "none": ["BFR8", "SFR2"]}),
    ("products_using", "where is p14904 used", {"pattern": products("FCB3", "MCB8", "BFR8"), "none": ["SFR2"]}),
    ("products_using", "what do we build with the split-pin pliers?",
     {"pattern": products("BFR8", "SFR2"), "none": ["FCB3", "MCB8"]}),
    ("products_using", "which products take a roller axle",
     {"pattern": products("BFR8", "SFR2"), "none": ["FCB3", "MCB8"]}),
    ("products_using", "the torque driver - what products is it for",
     {"pattern": products("FCB3", "MCB8", "BFR8"), "none": ["SFR2"]}),
    # loose_step
    ("loose_step", "on fcb3 which step is it where the little spring drops into the pocket",
     {"all": ["Insert detent spring"]}),
    ("loose_step", "mcb8, the bit where the horn gets bolted down tight - what tool is that",
     {"all": ["torque wrench"], "none": ["torque driver"]}),
    ("loose_step", "bfr8 step where you bolt the side plates on, what's it called",
     {"all": ["Fit cheek plates"]}),
    ("loose_step", "sfr2, when you bend the pin legs open, which part is that", {"ids": ["p14919"]}),
    ("loose_step", "on the folding cleat what do i use to put the rubber pad on underneath",
     {"all": ["gasket roller"]}),
    ("loose_step", "sfr2 - the check where you turn it by hand to see it runs free, how long is it",
     {"pattern": r"\b90\b|1\.5 ?min"}),
    # part_ref
    ("part_ref", "what is p14918 for", {"all": ["sheave"], "pattern": r"\bSFR2\b"}),
    ("part_ref", "how many p14904 go in the mcb8", {"pattern": r"\b6\b|\bsix\b"}),
    ("part_ref", "whats p14901", {"all": ["hinge bush"]}),
    ("part_ref", "p14912 - how many do i need for one mooring cleat?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "which step uses p14916 on the sheave roller", {"all": ["Drive axle"], "none": ["Push axle"]}),
    # refuse: the documents do not say
    ("refuse", "how long does the pull test take on mcb8", {"refuse": True}),
    ("refuse", "what torque do the horn bolts on the mooring cleat get", {"refuse": True}),
    ("refuse", "how heavy is a finished bow fairlead roller", {"refuse": True}),
    ("refuse", "which grease goes in the sfr2", {"refuse": True}),
    ("refuse", "who supplies the nylon rollers", {"refuse": True}),
    ("refuse", "how many fcb3 do we do per shift", {"refuse": True}),
    ("refuse", "what is the folding horn made of", {"refuse": True}),
    ("refuse", "what pull force do we test the mcb8 horn to?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
