"""Write questions.jsonl of the blind165 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` stores them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

PHC4_TOOLS = ["carriage fixture", "bushing press", "torque driver", "ESD tweezers", "carriage test rail"]
LRH8_TOOLS = ["holder nest", "bushing press", "spindle guide", "adapter mandrel", "torque driver", "snap fixture",
              "torque gauge"]
ICD2_TOOLS = ["dock fixture", "pin press", "spring hook", "torque driver", "seal press", "snap fixture",
              "continuity tester"]
PHC4_PARTS = ["p9880", "p9881", "p9882", "p9883", "p9884", "p9885", "p9886"]
LRH8_PARTS = ["p9887", "p9888", "p9889", "p9890", "p9891", "p9892", "p9883"]
ICD2_PARTS = ["p9893", "p9894", "p9895", "p9896", "p9897", "p9898", "p9899", "p9883"]

Q = [
    # first_last (6)
    ("first_last", "What is the first thing to do on PHC4?", {"all": ["Mount carriage frame"]}),
    ("first_last", "With which operation ends the label roll holder LRH8?", {"all": ["Spin check"]}),
    ("first_last", "what comes as last step at ICD2", {"all": ["Contact test"]}),
    ("first_last", "In what step do we start the lrh8 holder?", {"all": ["Load holder base"]}),
    ("first_last", "Which operation closes off the print head carriage?", {"all": ["Travel test"]}),
    ("first_last", "what is done first for the ink cartridge dock", {"all": ["Mount dock housing"]}),
    # product_tools (5)
    ("product_tools", "Which tools are needed at PHC4?", {"all": PHC4_TOOLS}),
    ("product_tools", "give me all tools for the label roll holder", {"all": LRH8_TOOLS}),
    ("product_tools", "What tooling do I need to have ready to build an ICD2 dock?", {"all": ICD2_TOOLS}),
    ("product_tools", "Is it so that the ink cartridge dock needs a torque driver?", {"yes": True}),
    ("product_tools", "does the PHC4 carriage need a snap fixture somewhere?", {"yes": False}),
    # product_parts (4)
    ("product_parts", "which parts go into PHC4", {"ids": PHC4_PARTS}),
    ("product_parts", "List me the parts of the label roll holder please", {"ids": LRH8_PARTS}),
    ("product_parts", "What parts do I need for one ICD2?", {"ids": ICD2_PARTS}),
    ("product_parts", "what is the bill of parts for the print head carriage", {"ids": PHC4_PARTS}),
    # before_after (7)
    ("before_after", "What must be done directly before Plug head connector on PHC4?",
     {"all": ["Fit print head", "Route flex cable"], "none": ["Mount belt clamp", "Travel test"]}),
    ("before_after", "Which step comes directly after pressing the linear bushings at PHC4?",
     {"all": ["Fit print head"], "none": ["Route flex cable", "Mount belt clamp", "Travel test"]}),
    ("before_after", "Is it so that on PHC4 the flex cable has to be routed before the print head is fitted?",
     {"yes": False}),
    ("before_after", "everything that has to be finished before the ink seal is fitted on ICD2, what is that?",
     {"all": ["Mount dock housing", "Insert contact pins", "Fit latch lever", "Mount contact board"],
      "none": ["Snap dock cover", "Contact test"]}),
    ("before_after", "what comes straight after Fit latch lever in the ICD2",
     {"all": ["Fit ink seal"], "none": ["Insert contact pins", "Mount contact board", "Snap dock cover"]}),
    ("before_after", "LRH8: what do we do right after the spindle bearing is pressed?",
     {"all": ["Insert roll spindle"], "none": ["Load holder base", "Fit core adapter"]}),
    ("before_after", "Can the side guides on the LRH8 be clipped on before the brake spring is mounted?",
     {"yes": False}),
    # times (7)
    ("times", "how long lasts step 3 of PHC4", {"pattern": r"\b90\b"}),
    ("times", "What is the total time of the print head carriage?", {"pattern": r"\b475\b"}),
    ("times", "How much time takes the mounting of the belt clamp on PHC4?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "what is the time for op 30 at lrh8", {"pattern": r"\b25\b"}),
    ("times", "total assembly time of the label roll holder?", {"pattern": r"\b245\b"}),
    ("times", "How long does the spin check on LRH8 take", {"pattern": r"\b45\b"}),
    ("times", "the travel test of the carriage PHC4, how long is that", {"pattern": r"\b90\b|\b1\.5 min"}),
    # counts (6)
    ("counts", "what is the amount of steps for PHC4", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many steps has the ink cartridge dock?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many different tools does LRH8 need", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many contact pins go in the ICD2?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "how many tools are used on the print head carriage", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many different part numbers has the ink cartridge dock?", {"pattern": r"\b8\b|\beight\b"}),
    # products_using (6)
    ("products_using", "Which products use the torque driver?", {"all": ["PHC4", "LRH8", "ICD2"]}),
    ("products_using", "in which products is the bushing press used", {"all": ["PHC4", "LRH8"], "none": ["ICD2"]}),
    ("products_using", "which products need a snap fixture", {"all": ["LRH8", "ICD2"], "none": ["PHC4"]}),
    ("products_using", "where is part p9883 used, in what products?", {"all": ["PHC4", "LRH8", "ICD2"]}),
    ("products_using", "Which products do use ESD tweezers", {"all": ["PHC4"], "none": ["LRH8", "ICD2"]}),
    ("products_using", "What products have the continuity tester in them?", {"all": ["ICD2"], "none": ["PHC4", "LRH8"]}),
    # loose_step (6)
    ("loose_step", "in what step comes the rubber seal into the needle port on ICD2", {"all": ["Fit ink seal"]}),
    ("loose_step", "which tool do I use for the bit where the bushings get pressed in on the carriage PHC4",
     {"all": ["bushing press"]}),
    ("loose_step", "what tool is needed when the cover gets snapped on the dock ICD2", {"all": ["snap fixture"]}),
    ("loose_step", "In LRH8, which step is the one where the roll spindle is pushed through the bearing?",
     {"all": ["Insert roll spindle"]}),
    ("loose_step", "how long takes the part where the flex cable is plugged in at PHC4", {"pattern": r"\b30\b"}),
    ("loose_step", "which parts are used when the brake spring gets fixed on lrh8", {"ids": ["p9891", "p9883"]}),
    # part_ref (5)
    ("part_ref", "what is p9882 for", {"all": ["thermal print head"]}),
    ("part_ref", "how many of part p9894 are needed", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "In which step is p9890 built in?", {"all": ["Fit core adapter"]}),
    ("part_ref", "what is part p9898", {"all": ["ink seal"]}),
    ("part_ref", "How many p9881 go in the carriage?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse (8)
    ("refuse", "how long does the ICD2 take in total", {"refuse": True}),
    ("refuse", "what is the time of the contact test on the ink cartridge dock", {"refuse": True}),
    ("refuse", "What torque must the M2 screws on the print head carriage get?", {"refuse": True}),
    ("refuse", "Which supplier delivers the thermal print head?", {"refuse": True}),
    ("refuse", "what is the cycle time of the ribbon rewinder RWD5", {"refuse": True}),
    ("refuse", "How much does the core adapter cost?", {"refuse": True}),
    ("refuse", "Which operator is qualified for the spin check at LRH8?", {"refuse": True}),
    ("refuse", "What is the weight of a finished label roll holder?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
