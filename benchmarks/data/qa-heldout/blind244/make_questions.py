"""Write questions.jsonl of the blind244 held-out set (run from this folder).

Expectations follow the documents in docs/ and what `kb show <ID> --json` prints (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

PJG7_TOOLS = ["assembly fixture", "seal press", "torque driver", "sensor setting gauge", "grip force gauge"]
TCM9_TOOLS = ["assembly fixture", "seal press", "ball loading funnel", "torque driver", "electric screwdriver",
              "leak tester"]
SFG3_TOOLS = ["assembly fixture", "finger mounting mandrel", "crimping pliers", "torque driver", "pressure test unit"]
PJG7_PARTS = ["p2180", "p2181", "p2182", "p2183", "p2184", "p2185", "p2186"]
TCM9_PARTS = ["p2182", "p2186", "p2187", "p2188", "p2189", "p2190", "p2191", "p2192", "p2193"]
SFG3_PARTS = ["p2194", "p2195", "p2196", "p2197", "p2198", "p2186"]

Q = [
    # first_last
    ("first_last", "What's the very first operation when building the PJG7 gripper?", {"all": ["Mount gripper housing"]}),
    ("first_last", "Which step closes out the TCM9 master module build?", {"all": ["Leak test"]}),
    ("first_last", "On SFG3, what do you start with?", {"all": ["Mount hub"]}),
    ("first_last", "Last thing done on the soft gripper SFG3 before it leaves the station?", {"all": ["Inflation test"]}),
    ("first_last", "PJG7: which operation sits at the end of the routing?", {"all": ["Grip force test"]}),
    ("first_last", "Where does the TCM9 assembly begin?", {"all": ["Clamp master body"]}),
    # product_tools
    ("product_tools", "List every tool I need on the line for PJG7.", {"all": PJG7_TOOLS}),
    ("product_tools", "What's the tool list for the TCM9 tool changer master module?", {"all": TCM9_TOOLS}),
    ("product_tools", "Tooling for the soft gripper SFG3 - what has to be at the station?", {"all": SFG3_TOOLS}),
    ("product_tools", "Does the PJG7 build need an electric screwdriver anywhere?", {"yes": False}),
    ("product_tools", "Does any SFG3 step call for a torque driver?", {"yes": True}),
    # product_parts
    ("product_parts", "Give me the full bill of parts for PJG7 with part numbers.", {"ids": PJG7_PARTS}),
    ("product_parts", "Which part numbers go into the TCM9 master module?", {"ids": TCM9_PARTS}),
    ("product_parts", "What parts get consumed when we build SFG3?", {"ids": SFG3_PARTS}),
    ("product_parts", "Parts list for the parallel jaw gripper, please.", {"ids": PJG7_PARTS}),
    # before_after
    ("before_after", "Which operations feed straight into Mount fingers on PJG7?",
     {"all": ["Fit jaw guides", "Install proximity sensor"], "none": ["Grip force test"]}),
    ("before_after", "Does installing the proximity sensor on PJG7 depend on the piston seal step?", {"yes": False}),
    ("before_after", "TCM9: what has to be done, directly or indirectly, before the cover plate can be closed?",
     {"all": ["Clamp master body", "Insert locking piston", "Load locking balls", "Fit signal module",
              "Mount air coupling"], "none": ["Leak test"]}),
    ("before_after", "Which steps can start right after Clamp master body on TCM9?",
     {"all": ["Insert locking piston", "Fit signal module", "Mount air coupling"],
      "none": ["Load locking balls", "Close cover plate", "Leak test"]}),
    ("before_after", "Once the locking balls are loaded on TCM9, which operation directly follows in the precedence?",
     {"all": ["Close cover plate"], "none": ["Fit signal module", "Mount air coupling"]}),
    ("before_after", "On PJG7, what depends on Fit jaw guides, directly or further down the line?",
     {"all": ["Mount fingers", "Grip force test"], "none": ["Install proximity sensor", "Press in piston seal"]}),
    ("before_after", "SFG3: what comes right after crimping the finger clamps?",
     {"all": ["Screw in air fitting"], "none": ["Attach silicone fingers"]}),
    # times
    ("times", "How long is step 3 on PJG7?", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "Total assembly time for PJG7, all operations added up?", {"pattern": r"\b530\b"}),
    ("times", "How many seconds does the TCM9 leak test take?", {"pattern": r"\b120\b"}),
    ("times", "Summed over every operation, how long does TCM9 take to put together?", {"pattern": r"\b380\b"}),
    ("times", "On TCM9, how much time is planned for screwing the air coupling on?", {"pattern": r"\b35\b"}),
    ("times", "How long does the grip force test on PJG7 run?", {"pattern": r"\b180\b|\b3(\.0)? ?min"}),
    ("times", "PJG7 step 4 - what's its time?", {"pattern": r"\b45\b"}),
    # counts
    ("counts", "How many operations are in the TCM9 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Number of steps for SFG3?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct part numbers does PJG7 use?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools show up in the TCM9 instruction?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many tools does SFG3 need altogether?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many different part numbers are on the TCM9 bill of materials?", {"pattern": r"\b9\b|\bnine\b"}),
    # products_using
    ("products_using", "Which products use the seal press?", {"pattern": r"(?s)(?=.*\bPJG7\b)(?=.*\bTCM9\b)", "none": ["SFG3"]}),
    ("products_using", "Where is the torque driver used - which products?", {"pattern": r"(?s)(?=.*\bPJG7\b)(?=.*\bTCM9\b)(?=.*\bSFG3\b)"}),
    ("products_using", "Which assemblies consume part p2186?", {"pattern": r"(?s)(?=.*\bPJG7\b)(?=.*\bTCM9\b)(?=.*\bSFG3\b)"}),
    ("products_using", "Which products have the piston seal p2182 in their parts list?",
     {"pattern": r"(?s)(?=.*\bPJG7\b)(?=.*\bTCM9\b)", "none": ["SFG3"]}),
    ("products_using", "Which products need the crimping pliers?", {"pattern": r"(?s)(?=.*\bSFG3\b)", "none": ["PJG7", "TCM9"]}),
    ("products_using", "Is the electric screwdriver used on more than one product, and on which?",
     {"pattern": r"(?s)(?=.*\bTCM9\b)", "none": ["PJG7", "SFG3"]}),
    # loose_step
    ("loose_step", "On PJG7, which tool is used when the sensor gets slotted in?", {"all": ["sensor setting gauge"]}),
    ("loose_step", "The TCM9 step where the balls go into the cage - what tool do they use?",
     {"all": ["ball loading funnel"]}),
    ("loose_step", "On SFG3, what do they use to push the silicone fingers on?", {"all": ["finger mounting mandrel"]}),
    ("loose_step", "How long does it take on TCM9 to put the cover on and screw it down?", {"pattern": r"\b45\b"}),
    ("loose_step", "Which parts go in at the PJG7 step where the fingers are bolted to the jaws?",
     {"ids": ["p2185", "p2186"]}),
    ("loose_step", "On SFG3, what is the operation called where the robot flange gets fixed to the hub?",
     {"all": ["Attach mounting flange"]}),
    # part_ref
    ("part_ref", "What is p2189 used for?", {"all": ["locking ball"]}),
    ("part_ref", "How many of p2186 go into PJG7?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "How many p2186 screws does one TCM9 take?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "What's p2184?", {"all": ["proximity sensor"]}),
    ("part_ref", "Quantity of p2195 per SFG3?", {"pattern": r"\b3\b|\bthree\b"}),
    # refuse
    ("refuse", "What torque should the finger screws on PJG7 be tightened to?", {"refuse": True}),
    ("refuse", "How long does the inflation test on SFG3 take?", {"refuse": True}),
    ("refuse", "Who supplies the proximity sensor for PJG7?", {"refuse": True}),
    ("refuse", "Which grease type is specified for the TCM9 locking balls?", {"refuse": True}),
    ("refuse", "What's the rated payload of the TCM9 tool changer?", {"refuse": True}),
    ("refuse", "What leak rate is acceptable in the TCM9 leak test?", {"refuse": True}),
    ("refuse", "What shore hardness are the SFG3 silicone fingers?", {"refuse": True}),
    ("refuse", "How many operators staff the PJG7 assembly cell?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
