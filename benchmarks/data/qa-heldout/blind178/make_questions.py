"""Write questions.jsonl of the blind178 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` stores them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids):
    """Whole-word pattern that needs every product ID named."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


CPC4_TOOLS = ["carriage fixture", "bearing press", "torque wrench", "hex key", "grease gun", "test rail"]
SAJ5_TOOLS = ["assembly fixture", "rubber mallet", "torque wrench", "spring pliers", "bearing press", "hex key",
              "go/no-go gauge"]
WSP2_TOOLS = ["bench vise", "bearing press", "glue dispenser", "torque wrench", "grease gun", "go/no-go gauge"]
CPC4_PARTS = [f"p{n}" for n in range(6180, 6189)]
SAJ5_PARTS = [f"p{n}" for n in range(6189, 6195)] + ["p6184"]
WSP2_PARTS = [f"p{n}" for n in range(6195, 6200)] + ["p6188"]

Q = [
    # first_last
    ("first_last", "CPC4 first op?", {"all": ["Clamp carriage plate"]}),
    ("first_last", "how does SAJ5 end", {"all": ["Function check"]}),
    ("first_last", "wsp2 opening step", {"all": ["Load pin body"]}),
    ("first_last", "last thing on cpc4?", {"all": ["Roll test"]}),
    ("first_last", "SAJ5 starts with?", {"all": ["Mount seat rail"]}),
    ("first_last", "final op WSP2", {"all": ["Gauge check"]}),
    # product_tools
    ("product_tools", "tools CPC4", {"all": CPC4_TOOLS}),
    ("product_tools", "SAJ5 tooling?", {"all": SAJ5_TOOLS}),
    ("product_tools", "what tools for wsp2", {"all": WSP2_TOOLS}),
    ("product_tools", "weight stack pin tools?", {"all": WSP2_TOOLS}),
    ("product_tools", "seat adjuster tool list", {"all": SAJ5_TOOLS}),
    # product_parts
    ("product_parts", "CPC4 parts", {"ids": CPC4_PARTS}),
    ("product_parts", "parts list saj5", {"ids": SAJ5_PARTS}),
    ("product_parts", "WSP2 bill of materials", {"ids": WSP2_PARTS}),
    ("product_parts", "cable pulley carriage parts?", {"ids": CPC4_PARTS}),
    # before_after
    ("before_after", "after seat rail mounted?", {"all": ["Insert slider block", "Press end caps"]}),
    ("before_after", "before the adjuster knob?", {"all": ["Install detent spring", "Press end caps"],
                                                  "none": ["Function check"]}),
    ("before_after", "CPC4 what precedes greasing", {"all": ["Mount pulley", "Attach cable clamp"],
                                                     "none": ["Roll test"]}),
    ("before_after", "after pulley bearings pressed?", {"all": ["Mount pulley"],
                                                        "none": ["Bolt guide rollers", "Attach cable clamp",
                                                                 "Clamp carriage plate"]}),
    ("before_after", "cable clamp prerequisites", {"all": ["Bolt guide rollers"],
                                                  "none": ["Press pulley bearings", "Mount pulley",
                                                           "Grease rollers", "Roll test"]}),
    ("before_after", "spring needed before end caps?", {"yes": False}),
    ("before_after", "WSP2 after bond magnet?", {"all": ["Screw on grip knob"],
                                                "none": ["Load pin body", "Press ball detent"]}),
    # times (seconds as stored)
    ("times", "CPC4 op 3 time", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "how long to mount the pulley", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "cpc4 total time", {"pattern": r"\b405\b|\b6\.75 ?min|\b6 ?min(utes)? 45"}),
    ("times", "WSP2 cycle time?", {"pattern": r"\b150\b|\b2\.5 ?min"}),
    ("times", "greasing the shank, seconds?", {"pattern": r"\b15\b"}),
    ("times", "step 3 wsp2 duration", {"pattern": r"\b50\b"}),
    ("times", "roll test how long", {"pattern": r"\b60\b|\b1 ?min"}),
    # counts
    ("counts", "how many steps CPC4", {"pattern": r"\b7\b"}),
    ("counts", "WSP2 step count", {"pattern": r"\b6\b"}),
    ("counts", "number of tools SAJ5", {"pattern": r"\b7\b"}),
    ("counts", "bolts needed on cpc4?", {"pattern": r"\b6\b"}),
    ("counts", "distinct parts in wsp2", {"pattern": r"\b6\b"}),
    ("counts", "how many guide rollers", {"pattern": r"\b4\b"}),
    # products_using
    ("products_using", "who uses the bearing press?", {"pattern": both("cpc4", "saj5", "wsp2")}),
    ("products_using", "products with the M8 hex bolts", {"pattern": both("cpc4", "saj5"), "none": ["WSP2"]}),
    ("products_using", "grease gun used where", {"pattern": both("cpc4", "wsp2"), "none": ["SAJ5"]}),
    ("products_using", "which need the go/no-go gauge", {"pattern": both("saj5", "wsp2"), "none": ["CPC4"]}),
    ("products_using", "hex key products", {"pattern": both("cpc4", "saj5"), "none": ["WSP2"]}),
    ("products_using", "bearing grease goes into?", {"pattern": both("cpc4", "wsp2"), "none": ["SAJ5"]}),
    # loose_step
    ("loose_step", "the bit where the magnet gets glued", {"all": ["Bond magnet"]}),
    ("loose_step", "step fixing wheels to plate corners", {"all": ["Bolt guide rollers"]}),
    ("loose_step", "step where spring drops into housing", {"all": ["Install detent spring"]}),
    ("loose_step", "step with the lock nut", {"all": ["Mount pulley"]}),
    ("loose_step", "holding force checked when?", {"all": ["Gauge check"]}),
    ("loose_step", "slider pushed onto rail step", {"all": ["Insert slider block"]}),
    # part_ref
    ("part_ref", "p6181 where?", {"all": ["Press pulley bearings"]}),
    ("part_ref", "what is p6192", {"all": ["detent spring"]}),
    ("part_ref", "how many p6182", {"pattern": r"\b2\b"}),
    ("part_ref", "qty of p6193?", {"pattern": r"\b2\b"}),
    ("part_ref", "p6198 which product", {"pattern": r"\bwsp2\b"}),
    # refuse (no part ID in these)
    ("refuse", "SAJ5 total time?", {"refuse": True}),
    ("refuse", "torque for the cpc4 bolts", {"refuse": True}),
    ("refuse", "grip knob cost?", {"refuse": True}),
    ("refuse", "who supplies the magnet", {"refuse": True}),
    ("refuse", "CPC4 bearing size?", {"refuse": True}),
    ("refuse", "SAJ5 detent spring time?", {"refuse": True}),
    ("refuse", "operators on CPC4?", {"refuse": True}),
    ("refuse", "LPD9 first step", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    print(len(Q))
