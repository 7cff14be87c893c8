"""Write questions.jsonl of the blind517 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

FLK3_TOOLS = ["latch fixture", "assembly pliers", "arbor press", "spring hook", "torque driver", "latch test rig"]
SCB6_TOOLS = ["clamp nest", "arbor press", "feeler gauge", "assembly pliers", "pin punch", "torque driver", "force gauge"]
FHC9_TOOLS = ["hinge fixture", "arbor press", "alignment mandrel", "torque driver", "play gauge"]
QRC4_TOOLS = ["collar fixture", "arbor press", "nut runner", "assembly pliers", "force gauge"]

Q = [
    # first_last
    ("first_last", "flk3 first op?", {"all": ["Fix latch housing"]}),
    ("first_last", "SCB6 - what do they start the routing with", {"all": ["Load clamp body"]}),
    ("first_last", "last op on fhc9 pls", {"all": ["Fold check"]}),
    ("first_last", "qrc4 final step before unit comes off stn", {"all": ["Set clamp force"]}),
    ("first_last", "what closes out the FLK3 line", {"all": ["Latch function test"]}),
    ("first_last", "Qrc4 op that kicks it off?", {"all": ["Clamp split collar"]}),
    # product_tools
    ("product_tools", "tooling list for the twin-hook folding latch", {"all": FLK3_TOOLS}),
    ("product_tools", "scb6 all tools needed at stn", {"all": SCB6_TOOLS}),
    ("product_tools", "which tools do i need to stage for FHC9", {"all": FHC9_TOOLS}),
    ("product_tools", "QRC4 tools, full list", {"all": QRC4_TOOLS}),
    ("product_tools", "scb6 ops 10 thru 40 - what tools get used",
     {"all": ["clamp nest", "arbor press", "feeler gauge", "assembly pliers"],
      "none": ["pin punch", "torque driver", "force gauge"]}),
    # product_parts
    ("product_parts", "pn list for flk3, all parts",
     {"ids": ["p13960", "p13961", "p13962", "p13963", "p13964", "p13965", "p13966"]}),
    ("product_parts", "SCB6 BOM? every pn", {"ids": ["p13964", "p13967", "p13968", "p13969", "p13970", "p13971", "p13972"]}),
    ("product_parts", "what parts go into fhc9", {"ids": ["p13964", "p13973", "p13974", "p13975", "p13976", "p13977"]}),
    ("product_parts", "qrc4 - list part numbers used", {"ids": ["p13968", "p13970", "p13978", "p13979"]}),
    # before_after
    ("before_after", "flk3: which ops feed directly into mount release button",
     {"all": ["Press pivot pin", "Fit torsion spring"], "none": ["Screw cover plate", "Latch function test"]}),
    ("before_after", "FLK3 everything that has to be finished before the cover plate gets screwed on",
     {"all": ["Fix latch housing", "Insert latch hook", "Press pivot pin", "Fit torsion spring", "Mount release button"],
      "none": ["Latch function test"]}),
    ("before_after", "scb6 what can start right after op 10",
     {"all": ["Press bushing", "Fit cam lever"], "none": ["Fit safety clip", "Clamp force test"]}),
    ("before_after", "SCB6 op 60 prereqs - the ops immediately before it",
     {"all": ["Insert clamp shim", "Insert lever pin"], "none": ["Fit safety clip", "Clamp force test"]}),
    ("before_after", "fhc9 next op after tighten lock nut?",
     {"all": ["Attach safety catch"], "none": ["Mount hinge block", "Press hinge bushings", "Insert hinge bolt"]}),
    ("before_after", "qrc4 - what all has to be done before the cam lever is fitted",
     {"all": ["Clamp split collar", "Press bushing", "Thread tension nut"], "none": ["Set clamp force"]}),
    ("before_after", "qrc4 does threading the tension nut need the bushing pressed in first?", {"yes": False}),
    # times
    ("times", "flk3 step 4 time?", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "total cycle time FLK3", {"pattern": r"\b360\b|\b6\s*min"}),
    ("times", "how long is op 50 on scb6", {"pattern": r"\b35\b"}),
    ("times", "scb6 sum of all op times?", {"pattern": r"\b270\b|\b4\.5\s*min"}),
    ("times", "QRC4 how long to run the tension nut on", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "qrc4 total time start to finish", {"pattern": r"\b330\b|\b5\.5\s*min"}),
    ("times", "time for the latch cycling test on flk3", {"pattern": r"\b120\b|\b2\s*min"}),
    # counts
    ("counts", "no. of steps flk3", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "scb6 how many ops in the routing", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Step count fhc9?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "qrc4 - how many different pns", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "how many distinct tools on SCB6", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "fhc9 number of different tools", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using
    ("products_using", "arbor press - which products use it", {"all": ["FLK3", "SCB6", "FHC9", "QRC4"]}),
    ("products_using", "torque driver used on which lines?", {"all": ["FLK3", "SCB6", "FHC9"], "none": ["QRC4"]}),
    ("products_using", "where is pn p13964 used", {"all": ["FLK3", "SCB6", "FHC9"], "none": ["QRC4"]}),
    ("products_using", "which products take the bronze bushing", {"all": ["SCB6", "QRC4"], "none": ["FLK3", "FHC9"]}),
    ("products_using", "force gauge needed for what products", {"all": ["SCB6", "QRC4"], "none": ["FLK3", "FHC9"]}),
    ("products_using", "Assembly pliers - which products", {"all": ["FLK3", "SCB6", "QRC4"], "none": ["FHC9"]}),
    # loose_step
    ("loose_step", "flk3 the step where the spring gets hooked over the boss, what tool", {"all": ["spring hook"]}),
    ("loose_step", "scb6 the op where the screws get torqued crosswise - how long", {"pattern": r"\b60\b|\b1\s*min"}),
    ("loose_step", "fhc9 when the bolt goes thru the stem fork what do they use", {"all": ["alignment mandrel"]}),
    ("loose_step", "qrc4 dialing in the lever closing force - tool?", {"all": ["force gauge"]}),
    ("loose_step", "FLK3 the bit where the button clicks onto the hook tail, which pn", {"ids": ["p13965"]}),
    ("loose_step", "scb6 where the shim gets laid in the bore - tool used", {"all": ["feeler gauge"]}),
    # part_ref
    ("part_ref", "what is p13963", {"all": ["torsion spring"]}),
    ("part_ref", "qty of p13974 per fhc9", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p13964 how many on scb6", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "P13979 - what part is that", {"all": ["tension nut"]}),
    ("part_ref", "whats p13969 for", {"all": ["clamp shim"]}),
    # refuse (the documents cannot answer these)
    ("refuse", "fhc9 total cycle time?", {"refuse": True}),
    ("refuse", "how long does the fold check take on fhc9", {"refuse": True}),
    ("refuse", "torque spec for the M5 screws on the flk3 cover plate?", {"refuse": True}),
    ("refuse", "who supplies the cam lever", {"refuse": True}),
    ("refuse", "which operators are certified for stn L2", {"refuse": True}),
    ("refuse", "flk3 locking force min in N?", {"refuse": True}),
    ("refuse", "what grease goes on the fhc9 hinge bolt", {"refuse": True}),
    ("refuse", "scb6 clamp force test pass/fail limit?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
