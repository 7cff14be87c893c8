"""Write questions.jsonl of the blind106 held-out set (run from this folder). Facts from docs/ and `kb show`."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(a, b):
    return rf"(?s)(?=.*\b{a}\b)(?=.*\b{b}\b)"


DCL4_TOOLS = ["collar fixture", "arbor press", "assembly pliers", "torque wrench", "pad roller", "force gauge"]
RWH8_TOOLS = ["handle jig", "sleeve expander", "rubber mallet", "bench drill", "arbor press", "torque wrench",
              "assembly pliers", "force gauge"]
TMR2_TOOLS = ["roller fixture", "arbor press", "bearing press", "circlip pliers", "hex key", "balancing stand"]
DCL4_PARTS = [f"p{n}" for n in range(9501, 9508)]
RWH8_PARTS = [f"p{n}" for n in range(9521, 9528)] + ["p9506"]
TMR2_PARTS = [f"p{n}" for n in range(9541, 9549)]

Q = [
    # first_last
    ("first_last", "whats the first op on dcl4", {"all": ["Clamp collar body"]}),
    ("first_last", "rwh8 last step?", {"all": ["Pull test"]}),
    ("first_last", "tmr2 what do we start with", {"all": ["Clamp roller tube"]}),
    ("first_last", "final operation on the treadmill roller tmr2, what is it", {"all": ["Balance check"]}),
    ("first_last", "dcl4 collar - whats the very last thing we do before it ships", {"all": ["Clamp force test"]}),
    ("first_last", "Which operation opens the rowing handle RWH8 routing?", {"all": ["Load handle tube"]}),
    # product_tools
    ("product_tools", "what tools do i need for dcl4", {"all": DCL4_TOOLS}),
    ("product_tools", "list every tool on rwh8 pls", {"all": RWH8_TOOLS}),
    ("product_tools", "tools for tmr2?", {"all": TMR2_TOOLS}),
    ("product_tools", "gotta set up the cell for the rowing handel rwh8, which tooling", {"all": RWH8_TOOLS}),
    ("product_tools", "what equipment is needed to build the treadmill roller, all of it", {"all": TMR2_TOOLS}),
    # product_parts
    ("product_parts", "all parts for dcl4 w/ part numbers", {"ids": DCL4_PARTS}),
    ("product_parts", "rwh8 parts list", {"ids": RWH8_PARTS}),
    ("product_parts", "what parts go into tmr2", {"ids": TMR2_PARTS}),
    ("product_parts", "which components does the dumbbell collar dcl4 need, give me the p numbers", {"ids": DCL4_PARTS}),
    # before_after
    ("before_after", "dcl4 what comes right after fit cam lever", {"all": ["Press hinge pin"], "none": ["Apply grip pad", "Clamp force test"]}),
    ("before_after", "everything that has to be finished before screw clamp bolt on dcl4?",
     {"all": ["Clamp collar body", "Insert rubber liner", "Fit cam lever", "Press hinge pin"], "none": ["Apply grip pad", "Clamp force test"]}),
    ("before_after", "rwh8 does drill swivel bore have to wait for the end caps", {"yes": False}),
    ("before_after", "on rwh8 which steps come immediatly before mount swivel eye",
     {"all": ["Fit end caps", "Press swivel bushing"], "none": ["Attach strap clip", "Pull test"]}),
    ("before_after", "rwh8 once the bore is drilled whats the next op", {"all": ["Press swivel bushing"], "none": ["Slide grip sleeves", "Fit end caps"]}),
    ("before_after", "tmr2 after press bearings, next?", {"all": ["Fit retaining rings"], "none": ["Press right end plug", "Insert axle"]}),
    ("before_after", "Is the rubber liner on DCL4 required to be in before the grip pad goes on?", {"yes": True}),
    # times
    ("times", "how long is step 4 on dcl4", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "dcl4 total time", {"pattern": r"\b340\b"}),
    ("times", "rwh8 whole cycle how many secs", {"pattern": r"\b455\b"}),
    ("times", "time for drilling the swivel bore, rowing handle", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "pull test duration rwh8?", {"pattern": r"\b180\b|\b3\s*min"}),
    ("times", "how long does it take to roll the grip pad on, dcl4", {"pattern": r"\b25\b"}),
    ("times", "rwh8 step 2 time", {"pattern": r"\b50\b"}),
    # counts
    ("counts", "how many steps dcl4", {"pattern": r"\b7\b"}),
    ("counts", "# of operations in the rwh8 routing", {"pattern": r"\b8\b"}),
    ("counts", "how many diff tools on the dcl4", {"pattern": r"\b6\b"}),
    ("counts", "tmr2 - number of tools needed?", {"pattern": r"\b6\b"}),
    ("counts", "How many distinct part numbers does the rowing handle use?", {"pattern": r"\b8\b"}),
    ("counts", "how many foam grip sleeves go on one rwh8", {"pattern": r"\b2\b"}),
    # products_using
    ("products_using", "which products use the arbor press",
     {"pattern": r"(?s)(?=.*\bdcl4\b)(?=.*\brwh8\b)(?=.*\btmr2\b)"}),
    ("products_using", "torque wrench is used on what products?", {"pattern": both("dcl4", "rwh8"), "none": ["tmr2"]}),
    ("products_using", "what products need the force gauge", {"pattern": both("dcl4", "rwh8"), "none": ["tmr2"]}),
    ("products_using", "who uses the spring washers p9506", {"pattern": both("dcl4", "rwh8"), "none": ["tmr2"]}),
    ("products_using", "assembly pliers, which products r they for", {"pattern": both("dcl4", "rwh8"), "none": ["tmr2"]}),
    ("products_using", "bearing press used on which product", {"pattern": r"\btmr2\b", "none": ["dcl4", "rwh8"]}),
    # loose_step
    ("loose_step", "dcl4 the bit where the rubber goes into the bore, what tool", {"all": ["arbor press"]}),
    ("loose_step", "rwh8 when the foam grips get pushed on the tube ends, which tool do they use", {"all": ["sleeve expander"]}),
    ("loose_step", "tmr2 the step where the rings snap into the axle grooves - tool?", {"all": ["circlip pliers"]}),
    ("loose_step", "on the treadmill roller, the pulley step, what parts", {"ids": ["p9547", "p9548"]}),
    ("loose_step", "rwh8 when we hook the clip onto the eye, what part number is that", {"ids": ["p9527"]}),
    ("loose_step", "tmr2 spinning it on the stand to check runout, which step number", {"pattern": r"\b8\b"}),
    # part_ref
    ("part_ref", "what is p9504", {"all": ["hinge pin"]}),
    ("part_ref", "how many p9545 in a tmr2", {"pattern": r"\b2\b"}),
    ("part_ref", "p9526 what is it and where does it go", {"all": ["lock nut"]}),
    ("part_ref", "which step uses p9502", {"all": ["Insert rubber liner"]}),
    ("part_ref", "qty of p9506 on dcl4?", {"pattern": r"\b2\b"}),
    # refuse
    ("refuse", "how long does tmr2 take in total", {"refuse": True}),
    ("refuse", "tmr2 step 5 time?", {"refuse": True}),
    ("refuse", "what torque do we set for the clamp bolt on dcl4", {"refuse": True}),
    ("refuse", "which supplier makes the foam grip sleeves for rwh8", {"refuse": True}),
    ("refuse", "whats the max load the dcl4 collar is rated for", {"refuse": True}),
    ("refuse", "who's the operator on the rwh8 drill station tonight", {"refuse": True}),
    ("refuse", "drill bit size for the swivel bore?", {"refuse": True}),
    ("refuse", "what grease goes on the tmr2 bearings", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
