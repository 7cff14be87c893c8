"""Write questions.jsonl of the blind643 held-out set (run from this folder): python make_questions.py

Expectations follow the committed documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids):
    """A pattern that needs every product ID, each as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


FPH2_TOOLS = ["hub fixture", "arbor press", "grip jig", "threadlocker dispenser", "torque driver", "balancing stand"]
LGS8_TOOLS = ["strut fixture", "spring guide", "oil syringe", "seal cone", "arbor press", "torque driver",
              "rubber mallet", "load tester"]
SLS7_TOOLS = ["strut fixture", "arbor press", "damper pliers", "nut runner", "rubber mallet", "load tester"]

Q = [
    # first_last
    ("first_last", "Which operation opens the LGS8 routing sheet?", {"all": ["Clamp outer tube"]}),
    ("first_last", "Please confirm: the skid landing strut SLS7 finishes with the load test, correct?", {"yes": True}),
    ("first_last", "What is the very last thing done when assembling TPH4?", {"all": ["Runout check"]}),
    ("first_last", "Is the balance check the first operation on the folding propeller hub?", {"yes": False}),
    ("first_last", "name the starting step of the SLS7 process", {"all": ["Clamp skid tube"]}),
    ("first_last", "FPH2 - which operation closes out the routing?", {"all": ["Balance check"]}),
    # product_tools
    ("product_tools", "List every tool the FPH2 routing calls for.", {"all": FPH2_TOOLS}),
    ("product_tools", "Which tools do I need at the line to build the landing gear strut LGS8?", {"all": LGS8_TOOLS}),
    ("product_tools", "Does the TPH4 instruction require a torque driver anywhere?", {"yes": True}),
    ("product_tools", "For the audit: is a torque driver used at any point in the SLS7 process?", {"yes": False}),
    ("product_tools", "Give me the complete tool list for the skid landing strut.", {"all": SLS7_TOOLS}),
    # product_parts
    ("product_parts", "Which part numbers go into FPH2?",
     {"ids": ["p16060", "p16061", "p16062", "p16063", "p16064", "p16065", "p16066"]}),
    ("product_parts", "Complete parts list of the tri-blade hub TPH4 with part numbers, please.",
     {"ids": ["p16073", "p16074", "p16075", "p16076", "p16066", "p16064"]}),
    ("product_parts", "What parts are consumed building one LGS8 strut?",
     {"ids": ["p16067", "p16068", "p16069", "p16070", "p16071", "p16072", "p16066"]}),
    ("product_parts", "SLS7 bill of materials - which parts?",
     {"ids": ["p16077", "p16078", "p16079", "p16066", "p16071"]}),
    # before_after
    ("before_after", "On FPH2, what has to be finished before the hub cap gets screwed on?",
     {"all": ["Fit blade grips", "Apply threadlocker"], "none": ["Balance check"]}),
    ("before_after", "Which operation directly follows Press pivot pins on the FPH2?",
     {"all": ["Fit blade grips"], "none": ["Insert centre bushing", "Apply threadlocker", "Balance check"]}),
    ("before_after", "Does applying the threadlocker on FPH2 depend on the pivot pins having been pressed?",
     {"yes": False}),
    ("before_after", "For LGS8, which operations must be completed immediately before the piston rod is inserted?",
     {"all": ["Fill damping oil", "Prepare piston rod"],
      "none": ["Compression test", "Fit clamp collar", "Fit foot pad"]}),
    ("before_after", "Once the piston rod is in on LGS8, what comes next?",
     {"all": ["Fit clamp collar", "Fit foot pad"],
      "none": ["Fill damping oil", "Insert damper spring", "Clamp outer tube"]}),
    ("before_after", "TPH4: is Press bearing a prerequisite for inserting the blades?", {"yes": False}),
    ("before_after", "On SLS7, what is done right after the saddle screws are tightened?",
     {"all": ["Fit foot pads"], "none": ["Insert rubber dampers", "Press strut leg", "Clamp skid tube"]}),
    # times
    ("times", "How long does step 6 of FPH2 take?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "What is the total assembly time for FPH2?", {"pattern": r"\b410\b"}),
    ("times", "How many seconds are allowed for op 80 on the LGS8?", {"pattern": r"\b90\b"}),
    ("times", "Total work content of the landing gear strut LGS8, in seconds?", {"pattern": r"\b355\b"}),
    ("times", "Is the foot pad on LGS8 fitted in 30 seconds?", {"yes": False}),
    ("times", "how long does pressing the strut leg into the saddle take on SLS7", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "Sum of all the operation times for the skid landing strut?", {"pattern": r"\b370\b"}),
    ("times", "Check: the SLS7 load test is given two minutes, right?", {"yes": True}),
    # counts
    ("counts", "How many operations are in the FPH2 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Count the steps on the LGS8 sheet.", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Does the TPH4 instruction have exactly six steps?", {"yes": True}),
    ("counts", "How many different tools does SLS7 use?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct part numbers are listed for FPH2?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Is it true that the LGS8 routing has nine operations?", {"yes": False}),
    # products_using
    ("products_using", "Which products use the arbor press?", {"pattern": products("FPH2", "LGS8", "TPH4", "SLS7")}),
    ("products_using", "Which of our products need the torque driver?",
     {"pattern": products("FPH2", "LGS8", "TPH4"), "none": ["SLS7"]}),
    ("products_using", "Where is the hub fixture used?",
     {"pattern": products("FPH2", "TPH4"), "none": ["LGS8", "SLS7"]}),
    ("products_using", "Which products call for the load tester?",
     {"pattern": products("LGS8", "SLS7"), "none": ["FPH2", "TPH4"]}),
    ("products_using", "Which products is part p16071 built into?",
     {"pattern": products("LGS8", "SLS7"), "none": ["FPH2", "TPH4"]}),
    ("products_using", "Which assemblies consume the threadlocker p16064?",
     {"pattern": products("FPH2", "TPH4"), "none": ["LGS8", "SLS7"]}),
    # loose_step
    ("loose_step", "In FPH2, which tool is used when the pins the blades swivel on go through the hub?",
     {"all": ["arbor press"]}),
    ("loose_step", "In the LGS8 routing, at which operation is the oil poured in?",
     {"pattern": r"fill damping oil|\bop\s*30\b|\bstep\s*3\b"}),
    ("loose_step", "How long is the part of SLS7 where the rubber dampers get squeezed in between leg and saddle?",
     {"pattern": r"\b45\b"}),
    ("loose_step", "On TPH4, what tool is used for sliding the blades into their slots?", {"all": ["blade jig"]}),
    ("loose_step", "For FPH2, which part goes in when the bushing is pushed into the motor shaft bore?",
     {"ids": ["p16063"]}),
    ("loose_step", "LGS8: what tool do they use where the seal is rolled onto the rod?", {"all": ["seal cone"]}),
    # part_ref
    ("part_ref", "What is p16074?", {"all": ["propeller blade"]}),
    ("part_ref", "How many of p16066 does the FPH2 hub cap take?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "what is part p16079 and how many go into SLS7", {"all": ["rubber damper"], "pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which LGS8 operation uses p16072?", {"all": ["Fit clamp collar"]}),
    ("part_ref", "Is p16068 the guide seal?", {"yes": True}),
    # refuse
    ("refuse", "How long does the TPH4 runout check take?", {"refuse": True}),
    ("refuse", "What torque are the FPH2 cap screws tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the outer tube for LGS8?", {"refuse": True}),
    ("refuse", "What's the total assembly time of TPH4?", {"refuse": True}),
    ("refuse", "What spring rate does the LGS8 compression test have to reach to pass?", {"refuse": True}),
    ("refuse", "What is the maximum imbalance allowed at the FPH2 balance check?", {"refuse": True}),
    ("refuse", "What does one SLS7 skid tube weigh?", {"refuse": True}),
    ("refuse", "Which grade of threadlocker is specified for the TPH4 screw heads?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
