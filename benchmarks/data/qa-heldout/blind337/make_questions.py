"""Write questions.jsonl of the blind337 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
OTHERS = ["QCS5", "TCN8", "TDC3", "HDP2"]


def products(*ids):
    """Whole-word pattern that needs every product named, and `none` for the others."""
    pat = "(?s)^" + "".join(rf"(?=.*\b{i}\b)" for i in ids)
    return {"pattern": pat, "none": [o for o in OTHERS if o not in ids]}


Q = [
    # first_last
    ("first_last", "Which operation opens the assembly routing of the coupler socket QCS5?", {"all": ["Clamp socket body"]}),
    ("first_last", "What is the final operation carried out on TCN8?", {"all": ["Final inspection"]}),
    ("first_last", "With which step does the tethered dust cap TDC3 begin?", {"all": ["Load cap shell"]}),
    ("first_last", "Please name the last step in the HDP2 hinged dust plug process.", {"all": ["Visual inspection"]}),
    ("first_last", "Is the leak test the last operation performed on QCS5?", {"yes": True}),
    ("first_last", "Does the assembly of HDP2 start with fitting the O-ring?", {"yes": False}),
    # product_tools
    ("product_tools", "List every tool required to assemble the hydraulic coupler socket QCS5.",
     {"all": ["vise fixture", "poppet pusher", "spring guide", "O-ring pick", "ball press", "sleeve tool",
              "torque wrench", "leak test rig"]}),
    ("product_tools", "Which tools and fixtures does the TCN8 routing sheet call for?",
     {"all": ["nest fixture", "valve inserter", "O-ring pick", "torque wrench", "ring press", "leak test rig",
              "laser marker", "thread gauge"]}),
    ("product_tools", "What equipment is needed at the station building TDC3 dust caps?",
     {"all": ["cap fixture", "disc press", "snap press", "crimping pliers", "pad printer", "force gauge"]}),
    ("product_tools", "Give me the complete tool list for HDP2.",
     {"all": ["O-ring pick", "snap press", "crimping pliers", "inspection magnifier"]}),
    ("product_tools", "Is a ball press needed anywhere in the TCN8 process?", {"yes": False}),
    # product_parts
    ("product_parts", "Which part numbers make up the QCS5 coupler socket?",
     {"ids": ["p10960", "p10961", "p10962", "p10963", "p10964", "p10965", "p10966", "p10967"]}),
    ("product_parts", "Provide the full bill of parts for the thread-to-connect coupler TCN8.",
     {"ids": ["p10968", "p10969", "p10963", "p10970", "p10971", "p10972"]}),
    ("product_parts", "What components are consumed when assembling one TDC3?",
     {"ids": ["p10973", "p10974", "p10975", "p10976", "p10977"]}),
    ("product_parts", "Which parts does the hinged dust plug consist of?",
     {"ids": ["p10978", "p10979", "p10975", "p10977"]}),
    # before_after
    ("before_after", "Which operations, directly or indirectly, must be complete before the locking sleeve is mounted on QCS5?",
     {"all": ["Press locking balls", "Clamp socket body"],
      "none": ["Insert valve poppet", "Fit poppet spring", "Install seal O-ring", "Leak test"]}),
    ("before_after", "What are the immediate prerequisites for screwing in the end adapter on QCS5?",
     {"all": ["Fit poppet spring", "Install seal O-ring", "Mount locking sleeve"], "none": ["Leak test"]}),
    ("before_after", "On TCN8, what has to be done directly before the sleeve nut is tightened?",
     {"all": ["Fit valve O-ring", "Fit backup rings"], "none": ["Leak test", "Laser marking", "Press retaining ring"]}),
    ("before_after", "Once the retaining ring has been pressed in on TCN8, which operations may follow straight away?",
     {"all": ["Leak test", "Laser marking"], "none": ["Final inspection"]}),
    ("before_after", "For TDC3, may the pull test be started before the logo has been pad printed?", {"yes": False}),
    ("before_after", "Which TDC3 steps depend on the seal disc having been inserted, whether directly or further down the line?",
     {"all": ["Pad print logo", "Pull test"], "none": ["Fit tether ring", "Attach tether strap", "Load cap shell"]}),
    ("before_after", "In the HDP2 sequence, which operation is performed immediately before the hinge strap is crimped?",
     {"all": ["Snap tether ring"], "none": ["Visual inspection"]}),
    # times
    ("times", "How long does step 5 of QCS5 take?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "What is the total assembly time of the QCS5 socket?", {"pattern": r"\b435\b|\b7\.25\s*min|\b7\s*min\w*\s*(and\s*)?15\b"}),
    ("times", "How many seconds are allowed for the leak test on TCN8?", {"pattern": r"\b90\b"}),
    ("times", "What is the summed work content of the TCN8 routing?", {"pattern": r"\b335\b"}),
    ("times", "How much time is allotted to crimping the hinge strap on the HDP2 plug?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "If all HDP2 operation times are added up, what do we get?", {"pattern": r"\b235\b"}),
    ("times", "Is the seal O-ring on QCS5 installed in 40 seconds?", {"yes": True}),
    # counts
    ("counts", "How many steps does the QCS5 routing comprise?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "What is the number of operations on the TCN8 routing sheet?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "How many distinct tools are needed for TDC3?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different part numbers are used on HDP2?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "Count the different tools used on TCN8, please.", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Does the HDP2 dust plug have five assembly steps?", {"yes": True}),
    # products_using
    ("products_using", "Which products require the torque wrench?", products("QCS5", "TCN8")),
    ("products_using", "In which products' processes is the O-ring pick used?", products("QCS5", "TCN8", "HDP2")),
    ("products_using", "Which assemblies need the snap press?", products("TDC3", "HDP2")),
    ("products_using", "Which products is part p10963 built into?", products("QCS5", "TCN8")),
    ("products_using", "Where are the crimp ferrules p10977 used, product by product?", products("TDC3", "HDP2")),
    ("products_using", "Apart from QCS5, does any other product use the leak test rig?", {"yes": True, "pattern": r"\bTCN8\b"}),
    # loose_step
    ("loose_step", "On QCS5, what tool do you use for the bit where the little balls are pressed into the neck?", {"all": ["ball press"]}),
    ("loose_step", "TCN8: which tool is used where the part number and date code get put on the nut?", {"all": ["laser marker"]}),
    ("loose_step", "How many seconds does TCN8 allow for doing the nut up to torque?", {"pattern": r"\b50\b"}),
    ("loose_step", "For TDC3, which part goes in when the rubber disc is pushed into the cap?", {"ids": ["p10974"]}),
    ("loose_step", "On TDC3, what do we use when the strap gets hooked to the ring and crimped?", {"all": ["crimping pliers"]}),
    ("loose_step", "How long does it take on HDP2 to get the O-ring onto the spigot?", {"pattern": r"\b30\b"}),
    # part_ref
    ("part_ref", "What is p10964 used for?", {"all": ["locking ball"]}),
    ("part_ref", "How many of part p10970 does one TCN8 coupler need?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "In which step of the hinged dust plug is p10975 fitted?", {"all": ["Snap tether ring"]}),
    ("part_ref", "What is part number p10967?", {"all": ["end adapter"]}),
    ("part_ref", "Is p10976 the tether strap of the TDC3 cap?", {"yes": True}),
    # refuse
    ("refuse", "What cycle time is specified for the pull test on TDC3?", {"refuse": True}),
    ("refuse", "Which supplier delivers the locking balls for QCS5?", {"refuse": True}),
    ("refuse", "What material is the QCS5 socket body made from?", {"refuse": True}),
    ("refuse", "How many operators staff the TCN8 line?", {"refuse": True}),
    ("refuse", "What is the unit cost of an HDP2 dust plug?", {"refuse": True}),
    ("refuse", "What shelf life do the TDC3 seal discs have?", {"refuse": True}),
    ("refuse", "What scrap rate does the TCN8 leak test have?", {"refuse": True}),
    ("refuse", "In what colour is the HDP2 plug body moulded?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
