"""Write questions.jsonl of the blind344 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

WDH61_TOOLS = ["hinge fixture", "arbor press", "riveting machine", "spring hook", "damper press",
               "circlip pliers", "hinge cycle tester"]
LMA47_TOOLS = ["housing nest", "arbor press", "shaft press", "ESD tweezers", "grease dispenser",
               "snap fixture", "torque driver", "motor test rig"]
HRX93_TOOLS = ["hinge fixture", "arbor press", "lever gauge", "circlip pliers", "torque driver", "go/no-go gauge"]
SCL58_TOOLS = ["housing nest", "arbor press", "shaft press", "snap fixture", "soldering iron", "torque driver",
               "motor test rig"]

WDH61_PARTS = ["p11080", "p11081", "p11082", "p11083", "p11084", "p11085", "p11086"]
LMA47_PARTS = ["p11087", "p11088", "p11089", "p11090", "p11091", "p11092", "p11093", "p11094"]
HRX93_PARTS = ["p11095", "p11096", "p11097", "p11086", "p11098", "p11094"]
SCL58_PARTS = ["p11099", "p11088", "p11089", "p11092", "p11093", "p11094"]

ALL = ["WDH61", "LMA47", "HRX93", "SCL58"]


def using(*products):
    return {"all": list(products), "none": [p for p in ALL if p not in products]}


Q = [
    # first_last
    ("first_last", "whats the first thing u do on wdh61", {"all": ["Clamp hinge bracket"]}),
    ("first_last", "last step on the oven hinge wdh61 before it goes off the cell", {"all": ["Cycle test"]}),
    ("first_last", "lma47 where do i start", {"all": ["Load gear housing"]}),
    ("first_last", "hrx93 final op?", {"all": ["Check lever travel"]}),
    ("first_last", "starting operation for the self clean lock motor", {"all": ["Load lock housing"]}),
    ("first_last", "scl58 what do we end with", {"all": ["Stroke test"]}),
    # product_tools
    ("product_tools", "which tools do i need for wdh61", {"all": WDH61_TOOLS}),
    ("product_tools", "tool list lma47 pls", {"all": LMA47_TOOLS}),
    ("product_tools", "what tools r used on the door hinge receiver", {"all": HRX93_TOOLS}),
    ("product_tools", "scl58 tooling, all of it", {"all": SCL58_TOOLS}),
    ("product_tools", "going to build the latch motor lma47 tomorrow, what tools do i have to get ready",
     {"all": LMA47_TOOLS}),
    # product_parts
    ("product_parts", "all part numbers for wdh61", {"ids": WDH61_PARTS}),
    ("product_parts", "bill of parts for the oven door latch motor", {"ids": LMA47_PARTS}),
    ("product_parts", "which parts go into hrx93", {"ids": HRX93_PARTS}),
    ("product_parts", "scl58 parts list", {"ids": SCL58_PARTS}),
    # before_after
    ("before_after", "wdh61 what has to be done right before mount cam roller",
     {"all": ["Rivet hinge arm", "Insert soft-close damper"], "none": ["Cycle test"]}),
    ("before_after", "after i hook the balance spring on wdh61 whats next",
     {"all": ["Insert soft-close damper"], "none": ["Press pivot pin", "Rivet hinge arm", "Clamp hinge bracket"]}),
    ("before_after", "lma47 everything that must be finished before grease gear train, all the way back",
     {"all": ["Load gear housing", "Press in motor", "Fit worm gear", "Insert cam wheel"],
      "none": ["Mount lock switch", "Close housing", "Function test"]}),
    ("before_after", "what follows op 40 on lma47",
     {"all": ["Grease gear train"], "none": ["Fit worm gear", "Press in motor", "Load gear housing"]}),
    ("before_after", "hrx93 what needs doing befor clip lever pivot",
     {"all": ["Press guide bushing", "Fit locking lever"], "none": ["Screw mounting plate", "Check lever travel"]}),
    ("before_after", "on hrx93 does fit locking lever have to wait for the guide bushing to be pressed",
     {"yes": False}),
    ("before_after", "scl58 what do i do right after the microswitch is in",
     {"all": ["Solder motor leads"], "none": ["Fit worm gear", "Mount motor", "Load lock housing"]}),
    # times
    ("times", "how long does it take to rivet the arm on wdh61", {"pattern": r"\b60\b|\b1 ?min"}),
    ("times", "wdh61 total time", {"pattern": r"\b350\b"}),
    ("times", "lma47 op 30 time", {"pattern": r"\b45\b|0\.75 ?min"}),
    ("times", "how many secs for the whole lma47 routing", {"pattern": r"\b420\b|\b7 ?min"}),
    ("times", "scl58 step 5 duration", {"pattern": r"\b60\b|\b1 ?min"}),
    ("times", "total build time scl58", {"pattern": r"\b325\b"}),
    ("times", "how long is the stroke test on the lock motor", {"pattern": r"\b90\b|1\.5 ?min"}),
    # counts
    ("counts", "hwo many steps wdh61", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "number of ops on the lma47 sheet", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "hrx93 how many steps is it", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many different part numbers go into hrx93", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many tools does scl58 need", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "lma47 how many diff tools", {"pattern": r"\b8\b|\beight\b"}),
    # products_using
    ("products_using", "which products use the arbor press", using("WDH61", "LMA47", "HRX93", "SCL58")),
    ("products_using", "hinge fixture is used on what products", using("WDH61", "HRX93")),
    ("products_using", "where do we need the torque driver", using("LMA47", "HRX93", "SCL58")),
    ("products_using", "what products get tested on the motor test rig", using("LMA47", "SCL58")),
    ("products_using", "which products take p11094", using("LMA47", "HRX93", "SCL58")),
    ("products_using", "what builds use the retaining clips", using("WDH61", "HRX93")),
    # loose_step
    ("loose_step", "on wdh61 the bit where the damper gets pushed in, what tool is that", {"all": ["damper press"]}),
    ("loose_step", "lma47 the step where grease goes on the gears, how long", {"pattern": r"\b30\b|0\.5 ?min"}),
    ("loose_step", "hrx93 when u snap the clips on the lever which tool", {"all": ["circlip pliers"]}),
    ("loose_step", "scl58 the soldering one, what step number is it", {"pattern": r"\b5\b|\bfive\b"}),
    ("loose_step", "wdh61 where the arm gets riveted on, which part number goes in", {"ids": ["p11082"]}),
    ("loose_step", "in lma47 which op is it where the microswitch gets snapped in",
     {"pattern": r"mount lock switch|op ?60"}),
    # part_ref
    ("part_ref", "what is p11084", {"pattern": r"soft.?close damper"}),
    ("part_ref", "how many p11094 on scl58", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "qty of p11086 for wdh61", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p11097 which step uses it", {"all": ["Fit locking lever"]}),
    ("part_ref", "p11091 what product is that in", {"all": ["LMA47"], "none": ["WDH61", "HRX93", "SCL58"]}),
    # refuse
    ("refuse", "how long does hrx93 take in total", {"refuse": True}),
    ("refuse", "torque spec for the m4 screws on the latch motor", {"refuse": True}),
    ("refuse", "whats the rivet force on wdh61", {"refuse": True}),
    ("refuse", "who supplies the synchronous motor", {"refuse": True}),
    ("refuse", "closing force limit for the wdh61 cycle test?", {"refuse": True}),
    ("refuse", "what temp should the soldering iron be at for scl58", {"refuse": True}),
    ("refuse", "first step for the door glass pack dgp5", {"refuse": True}),
    ("refuse", "how much does the hinge bracket cost", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, expect in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": expect}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
