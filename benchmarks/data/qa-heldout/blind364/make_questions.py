"""Write questions.jsonl of the blind364 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

HKB5_TOOLS = ["block fixture", "bearing press", "soft-face mallet", "chain hoist", "torque wrench",
              "circlip pliers", "load test rig"]
SGD4_TOOLS = ["guard fixture", "torque wrench", "edge strip roller", "rivet gun", "feeler gauge"]
BHB9_TOOLS = ["block fixture", "bearing press", "soft-face mallet", "chain hoist", "torque wrench", "circlip pliers"]
RKG3_TOOLS = ["guard fixture", "bearing press", "ratchet spanner", "edge strip roller", "feeler gauge"]

HKB5_PARTS = [f"p{n}" for n in range(11420, 11432)]
SGD4_PARTS = ["p11432", "p11433", "p11429", "p11434", "p11435", "p11436", "p11437"]
BHB9_PARTS = ["p11420", "p11421", "p11422", "p11423", "p11424", "p11425", "p11426", "p11427", "p11431"]
RKG3_PARTS = ["p11439", "p11438", "p11422", "p11429", "p11434", "p11437"]

ALL = ["HKB5", "SGD4", "BHB9", "RKG3"]


def products(*ids):
    """Whole-word pattern for every product in ids, `none` for the others."""
    pattern = "(?s)" + "".join(rf"(?=.*\b{i.lower()}\b)" for i in ids)
    return {"pattern": pattern, "none": [p for p in ALL if p not in ids]}


Q = [
    # first_last
    ("first_last", "I'm starting an HKB5 hook block on the stand - what's the very first thing I do?",
     {"all": ["Mount side plates"]}),
    ("first_last", "Which operation closes out the routing for crane hook block HKB5?",
     {"all": ["Proof load test"]}),
    ("first_last", "Building a sheave guard SGD4 from bare parts, which op do I begin with?",
     {"all": ["Position guard shell"]}),
    ("first_last", "What's the last op on the SGD4 before the guard leaves the bench?",
     {"all": ["Check rope clearance"]}),
    ("first_last", "On the BHB9 bottom block, what do we finish up with?",
     {"all": ["Fit safety latch"]}),
    ("first_last", "First job when you put together a rope keeper guard RKG3?",
     {"all": ["Clamp keeper bracket"]}),
    # product_tools
    ("product_tools", "I'm pulling tools from the crib for an HKB5 hook block - what does the whole routing need?",
     {"all": HKB5_TOOLS}),
    ("product_tools", "Which tools does the sheave guard SGD4 call for, start to finish?",
     {"all": SGD4_TOOLS, "none": ["bearing press", "ratchet spanner"]}),
    ("product_tools", "Packing a tool trolley for the bottom hook block BHB9, list every tool the process uses.",
     {"all": BHB9_TOOLS, "none": ["load test rig"]}),
    ("product_tools", "What tooling has to be at the bench to assemble the rope keeper guard RKG3?",
     {"all": RKG3_TOOLS, "none": ["torque wrench"]}),
    ("product_tools", "Is a torque wrench used anywhere on the RKG3 keeper guard?",
     {"yes": False}),
    # product_parts
    ("product_parts", "Kitting one HKB5 crane hook block - which part numbers go into it?",
     {"ids": HKB5_PARTS}),
    ("product_parts", "Give me the full parts list for the sheave guard SGD4.",
     {"ids": SGD4_PARTS}),
    ("product_parts", "What parts does a BHB9 bottom hook block consume?",
     {"ids": BHB9_PARTS}),
    ("product_parts", "Which part numbers do I draw from stores to build an RKG3?",
     {"ids": RKG3_PARTS}),
    # before_after
    ("before_after", "On the HKB5, what has to be finished before the side plates get bolted together?",
     {"all": ["Insert sheave pin", "Tighten hook nut"], "none": ["Fit safety latch", "Proof load test"]}),
    ("before_after", "Does fitting the crosshead on the HKB5 have to wait until the sheave bearings are pressed?",
     {"yes": False}),
    ("before_after", "Once the hook nut is tightened on an HKB5, what's the next operation?",
     {"all": ["Bolt side plates"], "none": ["Mount hook", "Fit crosshead"]}),
    ("before_after", "Before I can hang the inspection cover on the SGD4, which ops need to be done?",
     {"all": ["Fit edge strip", "Rivet hinge"], "none": ["Apply warning label", "Check rope clearance"]}),
    ("before_after", "Does the edge strip on the SGD4 guard depend on the retaining bar being bolted on first?",
     {"yes": False}),
    ("before_after", "On the RKG3, what's waiting on the roller gap being set?",
     {"all": ["Apply warning label"],
      "none": ["Bolt keeper roller", "Fit edge strip", "Clamp keeper bracket", "Press roller bearings"]}),
    ("before_after", "For the BHB9 bottom block, which step comes just before mounting the hook?",
     {"all": ["Fit crosshead"], "none": ["Tighten hook nut", "Fit safety latch"]}),
    # times
    ("times", "How long does the proof load test on the HKB5 take?",
     {"pattern": r"\b240\b|\b4 ?min"}),
    ("times", "Step 2 on the HKB5 hook block - how many seconds is that?",
     {"pattern": r"\b90\b"}),
    ("times", "What's the total work content of one HKB5 crane hook block?",
     {"pattern": r"\b970\b"}),
    ("times", "How long should bolting the retaining bar take on a SGD4?",
     {"pattern": r"\b60\b|\b1 ?min"}),
    ("times", "Adding up every op, what's the total time for the sheave guard SGD4?",
     {"pattern": r"\b240\b|\b4 ?min"}),
    ("times", "Setting the roller gap on the RKG3 - how much time is allowed for it?",
     {"pattern": r"\b150\b|\b2\.5 ?min"}),
    ("times", "Overall, how long does it take to assemble a rope keeper guard RKG3?",
     {"pattern": r"\b540\b|\b9 ?min"}),
    # counts
    ("counts", "How many steps are there in the HKB5 routing?",
     {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "Number of operations on the SGD4 sheave guard?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does an HKB5 job need?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct part numbers show up in the BHB9 process?",
     {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "How many steps does the bottom hook block BHB9 have?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many tools in total for the RKG3 keeper guard?",
     {"pattern": r"\b5\b|\bfive\b"}),
    # products_using
    ("products_using", "Which of our products need the torque wrench?", products("HKB5", "SGD4", "BHB9")),
    ("products_using", "Where does the feeler gauge get used - on which products?", products("SGD4", "RKG3")),
    ("products_using", "The M16 hex bolts p11429 are running low; which products use them?",
     products("HKB5", "SGD4", "RKG3")),
    ("products_using", "Which assemblies take roller bearing p11422?", products("HKB5", "BHB9", "RKG3")),
    ("products_using", "If the chain hoist is down for repair, which products are stuck?", products("HKB5", "BHB9")),
    ("products_using", "Which products is the edge strip roller needed for?", products("SGD4", "RKG3")),
    # loose_step
    ("loose_step", "On the HKB5, the bit where the bearings get pushed into the sheaves - what tool is that done with?",
     {"all": ["bearing press"]}),
    ("loose_step", "HKB5: when the latch goes across the hook mouth, what tool do I grab?",
     {"all": ["circlip pliers"]}),
    ("loose_step", "How long is the job where the rubber gets rolled round the rim of the SGD4 shell?",
     {"pattern": r"\b45\b"}),
    ("loose_step", "On the SGD4, when we stick the keep-hands-clear sticker on, which part number is that?",
     {"ids": ["p11437"]}),
    ("loose_step", "On the RKG3, what happens right before we spin the roller by hand?",
     {"all": ["Apply warning label"]}),
    ("loose_step", "For the BHB9, when the pin gets knocked through the plates and sheave, what's used to do it?",
     {"all": ["soft-face mallet"]}),
    # part_ref
    ("part_ref", "What is p11430 used for?", {"all": ["spacer tube"]}),
    ("part_ref", "How many of p11429 go into one HKB5?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Part p11438 - what is it, and which product is it on?", {"all": ["keeper roller", "RKG3"]}),
    ("part_ref", "How many p11422 bearings does one RKG3 take?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Someone left a bin labelled p11423 - what's in it?", {"all": ["sheave pin"]}),
    # refuse
    ("refuse", "What torque should the HKB5 hook nut be tightened to?", {"refuse": True}),
    ("refuse", "What proof load is applied in the HKB5 load test?", {"refuse": True}),
    ("refuse", "Which grease goes on the sheave bearing of the BHB9?", {"refuse": True}),
    ("refuse", "What gap do we set the RKG3 roller to with the feeler gauge?", {"refuse": True}),
    ("refuse", "How long does fitting the crosshead take on the bottom hook block BHB9?", {"refuse": True}),
    ("refuse", "What's the total assembly time for a BHB9?", {"refuse": True}),
    ("refuse", "Who supplies the rubber edge strip for the sheave guard?", {"refuse": True}),
    ("refuse", "How heavy is a finished SGD4 sheave guard?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, question, expect in Q:
            f.write(json.dumps({"category": cat, "question": question, "expect": expect}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
