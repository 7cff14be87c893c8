"""Write questions.jsonl of the blind138 held-out set (run from this folder)."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
CPK3, DRL6, MHC9 = r"\bcpk3\b", r"\bdrl6\b", r"\bmhc9\b"

Q = [
    # first_last
    ("first_last", "what is first thing to do on capo clamp CPK3?", {"all": ["Mount capo body"]}),
    ("first_last", "CPK3 routing, with which operation it is finishing", {"all": ["Clamp force test"]}),
    ("first_last", "Hi, for the drum lug DRL6 which op we start with?", {"all": ["Load lug casing"]}),
    ("first_last", "last operation of DRL6 please", {"all": ["Thread check"]}),
    ("first_last", "mic clip MHC9 - what operation come at very beginning", {"all": ["Mount clip body"]}),
    ("first_last", "What is the final step when we assemble MHC9?", {"all": ["Hold test"]}),
    # product_tools
    ("product_tools", "which tools I need for whole CPK3 capo?",
     {"all": ["assembly fixture", "arbor press", "spring hook", "glue dispenser", "torque driver", "force gauge"]}),
    ("product_tools", "Give me all the tooling for drum lug DRL6",
     {"all": ["lug fixture", "nut pliers", "arbor press", "gasket roller", "torque driver", "badge press", "thread gauge"]}),
    ("product_tools", "tools list for microphone clip MHC9",
     {"all": ["assembly fixture", "torque driver", "arbor press", "snap fixture", "nut driver", "force gauge"]}),
    ("product_tools", "We set up new station for the mic clip, what tools must be on the bench for MHC9?",
     {"all": ["assembly fixture", "torque driver", "arbor press", "snap fixture", "nut driver", "force gauge"]}),
    ("product_tools", "For the capo clamp which equipment is used in all the steps",
     {"all": ["assembly fixture", "arbor press", "spring hook", "glue dispenser", "torque driver", "force gauge"]}),
    # product_parts
    ("product_parts", "what parts go in the capo CPK3, all of them with number",
     {"ids": ["p2010", "p2011", "p2012", "p2013", "p2014", "p2015", "p2016", "p2017"]}),
    ("product_parts", "Bill of material of DRL6 lug?",
     {"ids": ["p2020", "p2021", "p2022", "p2023", "p2024", "p2025", "p2017"]}),
    ("product_parts", "which components are needed for build one MHC9",
     {"ids": ["p2030", "p2031", "p2032", "p2033", "p2034", "p2035"]}),
    ("product_parts", "I must order material for the microphone clip, list me every part number",
     {"ids": ["p2030", "p2031", "p2032", "p2033", "p2034", "p2035"]}),
    # before_after
    ("before_after", "On CPK3 what has to be done right before mounting the clamp arm?",
     {"all": ["Fit torsion spring", "Glue silicone pad"], "none": ["Screw tension knob", "Clamp force test"]}),
    ("before_after", "capo clamp: after spring pin is pressed, what is the next step",
     {"all": ["Fit torsion spring"], "none": ["Glue silicone pad"]}),
    ("before_after", "Is it required that the silicone pad is glued before the clamp force test on CPK3?",
     {"yes": True}),
    ("before_after", "in CPK3 must the spring pin be pressed before we glue the silicone pad",
     {"yes": False}),
    ("before_after", "DRL6: which all operations must be finished before we can bolt the mounting plate",
     {"all": ["Load lug casing", "Insert swivel nuts", "Press nylon inserts", "Fit rubber gasket"],
      "none": ["Press lug badge", "Thread check"]}),
    ("before_after", "drum lug, what step follows directly after fitting the rubber gasket?",
     {"all": ["Bolt mounting plate"], "none": ["Press nylon inserts", "Insert swivel nuts"]}),
    ("before_after", "For the mic clip, what operation is done just before the wing nut is tightened",
     {"all": ["Snap jaw inserts"], "none": ["Hold test"]}),
    # times
    ("times", "how long take step 3 of CPK3?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "What is total assembly time of capo clamp CPK3", {"pattern": r"\b370\b"}),
    ("times", "CPK3 the force test at the end, how much time it is", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "how many seconds for gluing the pad in the capo", {"pattern": r"\b45\b"}),
    ("times", "Time of the hold test on MHC9?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "sum of all step times for the microphone clip MHC9", {"pattern": r"\b260\b"}),
    ("times", "mic clip step 5 duration", {"pattern": r"\b25\b"}),
    # counts
    ("counts", "How many steps has the CPK3 routing", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "number of operations in DRL6?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many steps is MHC9 assembly", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does the drum lug need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "count of distinct part numbers in the mic clip", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many different tools are used on the capo clamp", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "which products use the arbor press?",
     {"all": ["CPK3", "DRL6", "MHC9"]}),
    ("products_using", "In what products a torque driver is needed",
     {"all": ["CPK3", "DRL6", "MHC9"]}),
    ("products_using", "force gauge is used for which product",
     {"all": ["CPK3", "MHC9"], "none": ["DRL6"]}),
    ("products_using", "Hello, which of our products are using the assembly fixture?",
     {"all": ["CPK3", "MHC9"], "none": ["DRL6"]}),
    ("products_using", "where do we use the M3 screws, in which products",
     {"all": ["CPK3", "DRL6"], "none": ["MHC9"]}),
    ("products_using", "which product needs the spring hook",
     {"pattern": CPK3, "none": ["DRL6", "MHC9"]}),
    # loose_step
    ("loose_step", "capo: the step where glue goes in the groove and the pad is pushed in, which tool?",
     {"all": ["glue dispenser"]}),
    ("loose_step", "on drum lug, what tool for putting the chrome badge into the casing",
     {"all": ["badge press"]}),
    ("loose_step", "mic clip, the part where rubber inserts are snapped in jaws - what is that operation called",
     {"all": ["Snap jaw inserts"]}),
    ("loose_step", "DRL6 the bit where the nuts are dropped in the casing ends, which tool they use",
     {"all": ["nut pliers"]}),
    ("loose_step", "in CPK3 when the torsion spring is hooked on, which tool is for that?",
     {"all": ["spring hook"]}),
    ("loose_step", "for MHC9 when the brass adapter is screwed into the foot, how long it takes",
     {"pattern": r"\b40\b"}),
    # part_ref
    ("part_ref", "what is p2022 for", {"all": ["nylon insert"]}),
    ("part_ref", "how many of p2033 go in the mic clip?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p2017 quantity in CPK3", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "In which step of the capo is the p2015 used", {"all": ["Mount clamp arm"]}),
    ("part_ref", "p2034, what is this part", {"all": ["jaw insert"]}),
    # refuse
    ("refuse", "What torque value for the screws of the tension knob on CPK3?", {"refuse": True}),
    ("refuse", "which glue type we use for the silicone pad", {"refuse": True}),
    ("refuse", "how long does the thread check on DRL6 take", {"refuse": True}),
    ("refuse", "total time of drum lug DRL6 assembly?", {"refuse": True}),
    ("refuse", "who is the supplier of the swivel nuts for the drum lug", {"refuse": True}),
    ("refuse", "what minimum clamping force must the capo reach in the force test", {"refuse": True}),
    ("refuse", "how many operators work on the MHC9 line", {"refuse": True}),
    ("refuse", "What is the cost of one microphone clip", {"refuse": True}),
]

with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
    for cat, q, e in Q:
        f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
print(len(Q))
