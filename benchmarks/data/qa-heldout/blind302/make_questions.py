"""Write questions.jsonl of the blind302 held-out set (run from this folder).

Expectations follow the documents in docs/ and `kb show <ID>` (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*want: str, absent: tuple[str, ...] = ()) -> dict:
    e = {"pattern": "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in want)}
    if absent:
        e["none"] = list(absent)
    return e


SWF4_TOOLS = ["bearing press", "tyre spreader", "axle guide", "torque driver", "circlip pliers", "spin test stand"]
FLJ7_TOOLS = ["joint fixture", "spring tweezers", "pawl press", "grease dispenser", "torque driver",
              "snap fixture", "fold test rig"]
BRW5_TOOLS = ["wheel nest", "bearing press", "torque driver", "tyre spreader", "snap fixture", "brake gauge"]
SWF4_PARTS = ["p10380", "p10381", "p10382", "p10383", "p10384", "p10385", "p10386", "p10387", "p10388"]
FLJ7_PARTS = ["p10389", "p10390", "p10391", "p10392", "p10393", "p10394", "p10385", "p10395"]
BRW5_PARTS = ["p10396", "p10381", "p10397", "p10385", "p10398", "p10399"]

Q = [
    # first_last (6)
    ("first_last", "Hi, tech wants to know what's the very first thing you do when building SWF4?",
     {"all": ["Press hub bearings"]}),
    ("first_last", "what's the final op on FLJ7 before it's done?", {"all": ["Fold cycle test"]}),
    ("first_last", "Which step does the BRW5 rear wheel start with?", {"all": ["Load wheel rim"]}),
    ("first_last", "Last operation on the brake rear wheel, please", {"all": ["Brake function check"]}),
    ("first_last", "What job closes out the stroller swivel front wheel?", {"all": ["Spin test"]}),
    ("first_last", "On the fold lock joint, what do they do first of all?", {"all": ["Load hinge housing"]}),
    # product_tools (5)
    ("product_tools", "Can you list every tool needed to assemble SWF4?", {"all": SWF4_TOOLS}),
    ("product_tools", "My technician is setting up the FLJ7 station - which tools does he need for the whole job?",
     {"all": FLJ7_TOOLS}),
    ("product_tools", "what equipment is used across all of BRW5's steps", {"all": BRW5_TOOLS}),
    ("product_tools", "Does the FLJ7 joint need circlip pliers anywhere?", {"yes": False}),
    ("product_tools", "Is a torque driver used on the swivel front wheel at all?", {"yes": True}),
    # product_parts (4)
    ("product_parts", "Give me all the part numbers that go into SWF4.", {"ids": SWF4_PARTS}),
    ("product_parts", "which parts do I have to pick for one fold lock joint FLJ7?", {"ids": FLJ7_PARTS}),
    ("product_parts", "Parts list for BRW5, with part numbers please", {"ids": BRW5_PARTS}),
    ("product_parts", "What parts get used when the swivel fork is mounted on SWF4?", {"ids": ["p10384", "p10385"]}),
    # before_after (7)
    ("before_after", "On SWF4, which steps feed directly into mounting the swivel fork?",
     {"all": ["Fit rubber tyre", "Insert wheel axle"], "none": ["Press swivel bearing", "Fit swivel pin", "Spin test"]}),
    ("before_after", "FLJ7: once the pivot disc is greased, what's the next step?",
     {"all": ["Close hinge cover"], "none": ["Attach release button", "Fold cycle test", "Insert lock spring"]}),
    ("before_after", "Everything that has to be finished before the hinge cover can be closed on FLJ7 - not just the last one, all of them",
     {"all": ["Load hinge housing", "Insert lock spring", "Fit lock pawl", "Grease pivot disc"],
      "none": ["Attach release button", "Fold cycle test"]}),
    ("before_after", "After the brake disc is fitted on BRW5, what comes next?",
     {"all": ["Mount foam tyre"], "none": ["Load wheel rim", "Press rim bearings"]}),
    ("before_after", "Does the axle insertion on SWF4 have to wait until the tyre is on?", {"yes": False}),
    ("before_after", "What does fitting the lock pawl on the FLJ7 depend on directly?",
     {"all": ["Insert lock spring"], "none": ["Grease pivot disc", "Close hinge cover"]}),
    ("before_after", "On the brake rear wheel, which steps all have to be done before the hub cap goes on?",
     {"all": ["Load wheel rim", "Press rim bearings", "Fit brake disc", "Mount foam tyre"],
      "none": ["Brake function check"]}),
    # times (7)
    ("times", "How long does step 2 on SWF4 take?", {"pattern": r"\b60\b|\b1(\.0)?\s*min"}),
    ("times", "what's the total build time for one swivel front wheel SWF4", {"pattern": r"\b350\b"}),
    ("times", "Customer asks: how long is the fold cycle test on FLJ7?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "Total assembly time of the FLJ7 fold lock joint?", {"pattern": r"\b270\b|\b4\.5\s*min"}),
    ("times", "How many seconds does it take to grease the pivot disc (FLJ7)?", {"pattern": r"\b35\b"}),
    ("times", "On SWF4 how long is spent pressing in the swivel bearing?", {"pattern": r"\b40\b"}),
    ("times", "time for step 5 of FLJ7?", {"pattern": r"\b55\b"}),
    # counts (6)
    ("counts", "How many steps are there in the BRW5 instruction?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many operations does the FLJ7 joint have in total?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools are needed for SWF4?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many M5 screws go into one BRW5 wheel?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many different part numbers does the fold lock joint use?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many ball bearings does a SWF4 front wheel take", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using (6)
    ("products_using", "Which of our products use the torque driver?", prods("SWF4", "FLJ7", "BRW5")),
    ("products_using", "Which products need the bearing press?", prods("SWF4", "BRW5", absent=("FLJ7",))),
    ("products_using", "The tyre spreader is broken - which products does that hold up?",
     prods("SWF4", "BRW5", absent=("FLJ7",))),
    ("products_using", "What products is the snap fixture used on?", prods("FLJ7", "BRW5", absent=("SWF4",))),
    ("products_using", "Which products is part p10385 built into?", prods("SWF4", "FLJ7", "BRW5")),
    ("products_using", "where is p10381 used, which products?", prods("SWF4", "BRW5", absent=("FLJ7",))),
    # loose_step (6)
    ("loose_step", "On SWF4, which step is the one where the tyre gets stretched over the rim?",
     {"all": ["Fit rubber tyre"]}),
    ("loose_step", "What tool do they use on FLJ7 for dropping the spring into its pocket?",
     {"all": ["spring tweezers"]}),
    ("loose_step", "BRW5 - the part where the brake disc gets screwed onto the rim, what step number is that?",
     {"pattern": r"\b3\b"}),
    ("loose_step", "For the swivel front wheel, how long does the bit take where the pin goes through the bearing and gets clipped?",
     {"pattern": r"\b35\b"}),
    ("loose_step", "Which FLJ7 step is where the button gets snapped onto the cover?",
     {"all": ["Attach release button"]}),
    ("loose_step", "On the brake rear wheel, what tool is used when the cap is clicked over the hub?",
     {"all": ["snap fixture"]}),
    # part_ref (5)
    ("part_ref", "What is p10397?", {"all": ["brake disc"]}),
    ("part_ref", "How many of p10385 go into one FLJ7?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "tech found a tub labelled p10393, what is it used for?", {"all": ["grease"]}),
    ("part_ref", "In which SWF4 step does p10387 get used?", {"all": ["Fit swivel pin"]}),
    ("part_ref", "How many p10381 per BRW5 wheel?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse (8)
    ("refuse", "How long does mounting the foam tyre take on BRW5?", {"refuse": True}),
    ("refuse", "What's the total cycle time of the brake rear wheel BRW5?", {"refuse": True}),
    ("refuse", "What torque should the swivel fork screws on SWF4 be tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the hinge grease we use on FLJ7?", {"refuse": True}),
    ("refuse", "What load in kg is the SWF4 front wheel rated for?", {"refuse": True}),
    ("refuse", "How many FLJ7 joints does the line build per shift?", {"refuse": True}),
    ("refuse", "What colour is the release button on the fold lock joint?", {"refuse": True}),
    ("refuse", "What is the outer diameter of the foam tyre on BRW5?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
