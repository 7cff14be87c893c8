"""Write questions.jsonl of the blind495 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

TSH4_PARTS = ["p13600", "p13601", "p13602", "p13603", "p13604", "p13605", "p13606"]
NPA9_PARTS = ["p13607", "p13608", "p13609", "p13610", "p13611", "p13606"]
RLM3_PARTS = ["p13612", "p13613", "p13614", "p13605", "p13615", "p13616", "p13617", "p13602"]
FSH8_PARTS = ["p13615", "p13618", "p13605", "p13606", "p13619"]

Q = [
    # first_last
    ("first_last", "what is first thing to do on TSH4?", {"all": ["Clamp frame front"]}),
    ("first_last", "NPA9 - which operation is at the end?", {"all": ["Final inspection"]}),
    ("first_last", "How we start the RLM3 lens mount?", {"all": ["Clamp lens"]}),
    ("first_last", "last step of fsh8 please", {"all": ["Fold test"]}),
    ("first_last", "temple hinge TSH4, with what operation we are finish?", {"all": ["Check temple swing"]}),
    ("first_last", "npa9 begin with which step", {"all": ["Load bridge"]}),
    # product_tools
    ("product_tools", "Which tools I need for TSH4?",
     {"all": ["hinge fixture", "cartridge pusher", "grease dispenser", "micro tweezers",
              "precision screwdriver", "glue dispenser", "hinge force gauge"]}),
    ("product_tools", "give me the tool list for nose pad arm bridge NPA9",
     {"all": ["bridge nest", "micro soldering station", "pad arm pliers", "micro tweezers",
              "precision screwdriver", "glue dispenser", "magnifier lamp"]}),
    ("product_tools", "RLM3 all the tools used, together?",
     {"all": ["lens holder", "bushing press", "precision screwdriver", "nut driver", "magnifier lamp"]}),
    ("product_tools", "FSH8 need what tools on the bench",
     {"all": ["folding fixture", "micro tweezers", "precision screwdriver", "glue dispenser", "cap press",
              "hinge force gauge"]}),
    ("product_tools", "for the rimless lens mount, what tooling must be ready?",
     {"all": ["lens holder", "bushing press", "precision screwdriver", "nut driver", "magnifier lamp"],
      "none": ["glue dispenser", "hinge force gauge"]}),
    # product_parts
    ("product_parts", "what parts go in the TSH4?", {"ids": TSH4_PARTS}),
    ("product_parts", "all part numbers of the nose pad arm bridge", {"ids": NPA9_PARTS}),
    ("product_parts", "RLM3 parts list pls", {"ids": RLM3_PARTS}),
    ("product_parts", "which parts are needed to build one FSH8", {"ids": FSH8_PARTS}),
    # before_after
    ("before_after", "In TSH4 what must be done just before Drive hinge screw?",
     {"all": ["Grease hinge knuckle", "Fit hinge washers"], "none": ["Apply thread lock", "Check temple swing"]}),
    ("before_after", "NPA9: everything that have to be finish before Mount nose pads, all of them",
     {"all": ["Load bridge", "Solder pad arms", "Bend pad arms", "Prepare nose pads"],
      "none": ["Apply thread lock", "Align nose pads", "Final inspection"]}),
    ("before_after", "what comes direct after op 10 on NPA9?",
     {"all": ["Solder pad arms", "Prepare nose pads"], "none": ["Bend pad arms", "Mount nose pads"]}),
    ("before_after", "RLM3 after the lock nuts are tight, what is still left to do?",
     {"all": ["Attach temple", "Check lens fit"],
      "none": ["Mount endpiece", "Mount bridge half", "Press lens bushings", "Clamp lens"]}),
    ("before_after", "fsh8, when the centre screw is in, what is the next one?",
     {"all": ["Apply thread lock"], "none": ["Insert fold spring", "Clamp bridge halves"]}),
    ("before_after", "on TSH4 can I put the hinge washers before the spring cartridge is inserted?",
     {"yes": True}),
    ("before_after", "which steps of TSH4 are depending on Insert spring cartridge, direct or not direct?",
     {"all": ["Grease hinge knuckle", "Drive hinge screw", "Apply thread lock", "Check temple swing"],
      "none": ["Fit hinge washers", "Clamp frame front"]}),
    # times
    ("times", "How long is step 5 of TSH4?", {"pattern": r"\b90\b|\b1[.,]5\s*min"}),
    ("times", "TSH4 total time for one piece?", {"pattern": r"\b345\b|\b5[.,]75\s*min"}),
    ("times", "the soldering of the pad arms on NPA9 take how many seconds", {"pattern": r"\b60\b"}),
    ("times", "time of op 70 in npa9?", {"pattern": r"\b45\b"}),
    ("times", "How much time NPA9 need all together?", {"pattern": r"\b330\b|\b5[.,]5\s*min"}),
    ("times", "the folding test on FSH8, how long it is?", {"pattern": r"\b150\b|\b2[.,]5\s*min"}),
    ("times", "whole FSH8 cycle is how many seconds", {"pattern": r"\b320\b"}),
    # counts
    ("counts", "how many steps has NPA9?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "TSH4 number of operations?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many different tools FSH8 use?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many different part numbers there is in RLM3?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "for one RLM3 how many hinge screws I take?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "NPA9 uses how many kinds of tool? pliers count only one time", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "which products use the hinge screw p13605?",
     {"all": ["TSH4", "RLM3", "FSH8"], "none": ["NPA9"]}),
    ("products_using", "thread locker p13606 is in what products",
     {"all": ["TSH4", "NPA9", "FSH8"], "none": ["RLM3"]}),
    ("products_using", "Where we use the magnifier lamp?",
     {"all": ["NPA9", "RLM3"], "none": ["TSH4", "FSH8"]}),
    ("products_using", "hinge force gauge - which product need it",
     {"all": ["TSH4", "FSH8"], "none": ["NPA9", "RLM3"]}),
    ("products_using", "what products have a temple arm inside?",
     {"all": ["TSH4", "RLM3"], "none": ["NPA9", "FSH8"]}),
    ("products_using", "micro tweezers are used for which products?",
     {"all": ["TSH4", "NPA9", "FSH8"], "none": ["RLM3"]}),
    # loose_step
    ("loose_step", "in TSH4 which step is the one where grease goes on?", {"all": ["Grease hinge knuckle"]}),
    ("loose_step", "NPA9, when the pads get the metal insert pushed in, which tool is for that?",
     {"all": ["micro tweezers"]}),
    ("loose_step", "RLM3 the nuts behind the lens, with what tool they are tighten?", {"all": ["nut driver"]}),
    ("loose_step", "FSH8, the bit where spring is put between the knuckles, how long?", {"pattern": r"\b40\b"}),
    ("loose_step", "rimless lens mount: the step where the bridge is screwed on the lens, which parts?",
     {"ids": ["p13615", "p13616"]}),
    ("loose_step", "TSH4 the test with open and close the temple many times, what step is this?",
     {"all": ["Check temple swing"]}),
    # part_ref
    ("part_ref", "what is p13611?", {"all": ["pad screw"]}),
    ("part_ref", "how many of p13604 go in TSH4?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p13619 is used in which step?", {"all": ["Fit decor cap"]}),
    ("part_ref", "what for is p13615", {"pattern": r"bridge hal(f|ves)"}),
    ("part_ref", "p13613 how much pieces are needed?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "What torque for the hinge screw on TSH4?", {"refuse": True}),
    ("refuse", "How long does one RLM3 take to build?", {"refuse": True}),
    ("refuse", "which brand of glue is used for thread lock in NPA9?", {"refuse": True}),
    ("refuse", "how long is step 2 of RLM3", {"refuse": True}),
    ("refuse", "What colour are the silicone nose pads?", {"refuse": True}),
    ("refuse", "who is the operator on the FSH8 line?", {"refuse": True}),
    ("refuse", "what temperature is the soldering station set for NPA9?", {"refuse": True}),
    ("refuse", "How many FSH8 we make in one shift?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
