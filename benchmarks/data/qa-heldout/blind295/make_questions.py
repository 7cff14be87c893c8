"""Write questions.jsonl of the blind295 held-out set (run from this folder)."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prod(yes, no=()):
    pat = "".join(rf"(?=.*\b{p}\b)" for p in yes)
    q = {"pattern": "(?s)" + pat}
    if no:
        q["none"] = list(no)
    return q


BAH4_TOOLS = ["bearing press", "shaft guide", "seal press", "pulley fixture", "torque wrench", "grease gun",
              "spin test stand"]
MDK7_TOOLS = ["deck fixture", "rivet tool", "torque wrench", "blade wrench", "grease gun", "balance gauge"]
BSA3_TOOLS = ["spacer nest", "pin press", "bearing press", "torque wrench", "deburring tool", "inspection lamp"]

Q = [
    ("first_last", "What's the very first thing done on BAH4?", {"all": ["Press hub bearing"]}),
    ("first_last", "Which job closes out the MDK7 deck?", {"all": ["Blade balance check"]}),
    ("first_last", "Where does BSA3 assembly start?", {"all": ["Load spacer ring"]}),
    ("first_last", "last operation on the blade adapter hub BAH4?", {"all": ["Spin test"]}),
    ("first_last", "What do we open MDK7 with?", {"all": ["Load deck shell"]}),
    ("first_last", "How does the BSA3 spacer adapter finish, what's the final op?", {"all": ["Visual inspection"]}),

    ("product_tools", "List every tool I need on the BAH4 line.", {"all": BAH4_TOOLS}),
    ("product_tools", "Which tools does MDK7 call for?", {"all": MDK7_TOOLS}),
    ("product_tools", "what tooling goes into building a BSA3", {"all": BSA3_TOOLS}),
    ("product_tools", "Which tools do BAH4 and MDK7 have in common?",
     {"all": ["torque wrench", "grease gun"], "none": ["deck fixture", "seal press"]}),
    ("product_tools", "Is a bearing press needed for the MDK7 deck?", {"yes": False}),

    ("product_parts", "Give me the full parts list for BAH4.",
     {"ids": [f"p{n}" for n in range(10260, 10269)]}),
    ("product_parts", "What parts go into MDK7?",
     {"ids": ["p10269", "p10270", "p10271", "p10272", "p10267", "p10273", "p10274", "p10275", "p10276", "p10268"]}),
    ("product_parts", "Which parts does BSA3 consume?", {"ids": ["p10277", "p10278", "p10279", "p10266", "p10267"]}),
    ("product_parts", "Which part numbers show up in both BAH4 and BSA3?", {"ids": ["p10266", "p10267"]}),

    ("before_after", "What has to be finished before the adapter plate gets bolted on in BAH4?",
     {"all": ["Install shaft seal", "Mount drive pulley"]}),
    ("before_after", "Which step comes right after Fit spindle shaft on BAH4?",
     {"all": ["Install shaft seal"], "none": ["Mount drive pulley"]}),
    ("before_after", "On MDK7, what directly follows loading the deck shell?",
     {"all": ["Rivet mulching baffle", "Fit height adjusters"]}),
    ("before_after", "Does the height adjuster step on MDK7 need the spindle housing mounted first?", {"yes": False}),
    ("before_after", "Must the mulching baffle be riveted before the blade goes on in MDK7?", {"yes": True}),
    ("before_after", "In BSA3, what comes next after pressing the locating pins?",
     {"all": ["Insert centre bushing"], "none": ["Deburr edges"]}),
    ("before_after", "Which BAH4 steps all have to be done before the spin test can run?",
     {"all": ["Press hub bearing", "Fit spindle shaft", "Install shaft seal", "Mount drive pulley",
              "Attach adapter plate", "Grease spindle"]}),

    ("times", "How long does step 4 on BAH4 take?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "total cycle time for BAH4?", {"pattern": r"\b405\b"}),
    ("times", "How many seconds does riveting the baffle take on MDK7?", {"pattern": r"\b55\b"}),
    ("times", "If I build one BAH4 and one MDK7, what's the combined time?", {"pattern": r"\b655\b"}),
    ("times", "How long does the BAH4 spin test run?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "What does MDK7 add up to in time, start to finish?", {"pattern": r"\b250\b"}),
    ("times", "How long is the spindle greasing on MDK7?", {"pattern": r"\b15\b"}),

    ("counts", "How many steps in BSA3?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many M8 bolts does MDK7 take?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "BAH4 and MDK7 together, how many steps is that?", {"pattern": r"\b14\b|\bfourteen\b"}),
    ("counts", "How many rivets go into one MDK7 deck?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does BAH4 use?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Number of distinct parts on BSA3?", {"pattern": r"\b5\b|\bfive\b"}),

    ("products_using", "Which products use the torque wrench?", prod(["BAH4", "MDK7", "BSA3"])),
    ("products_using", "Which products need lithium grease?", prod(["BAH4", "MDK7"], ["BSA3"])),
    ("products_using", "where is the bearing press used?", prod(["BAH4", "BSA3"], ["MDK7"])),
    ("products_using", "Which products take p10267?", prod(["BAH4", "MDK7", "BSA3"])),
    ("products_using", "What products need the grease gun?", prod(["BAH4", "MDK7"], ["BSA3"])),
    ("products_using", "Is the adapter plate p10266 used anywhere besides BAH4?", prod(["BSA3"], ["MDK7"])),

    ("loose_step", "In BAH4, which step is where the lip seal gets pressed in over the shaft?",
     {"all": ["Install shaft seal"]}),
    ("loose_step", "Which MDK7 step puts the blade on?", {"all": ["Install mulching blade"]}),
    ("loose_step", "On BSA3, what step knocks the sharp edges off?", {"all": ["Deburr edges"]}),
    ("loose_step", "on MDK7 which step fits the levers for the cutting height", {"all": ["Fit height adjusters"]}),
    ("loose_step", "Which BAH4 step is the one with the woodruff key?", {"all": ["Mount drive pulley"]}),
    ("loose_step", "BSA3: which step is the bushing going into the ring bore?", {"all": ["Insert centre bushing"]}),

    ("part_ref", "What is p10263?", {"all": ["shaft seal"]}),
    ("part_ref", "How many of p10278 are used in BSA3?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "what's p10275 for", {"all": ["mulching blade"]}),
    ("part_ref", "Which step uses p10265?", {"all": ["Mount drive pulley"]}),
    ("part_ref", "How many p10273 go on an MDK7?", {"pattern": r"\b2\b|\btwo\b"}),

    ("refuse", "What torque should the MDK7 blade bolt be tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the hub bearing for BAH4?", {"refuse": True}),
    ("refuse", "What is the BSA3 cycle time?", {"refuse": True}),
    ("refuse", "What does an MDK7 deck cost to build?", {"refuse": True}),
    ("refuse", "What paint colour is the MDK7 deck shell?", {"refuse": True}),
    ("refuse", "How long does step 3 of BSA3 take?", {"refuse": True}),
    ("refuse", "What's the maximum runout allowed in the BAH4 spin test?", {"refuse": True}),
    ("refuse", "How many BAH4 hubs do we build per shift?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for c, q, e in Q:
            f.write(json.dumps({"category": c, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
