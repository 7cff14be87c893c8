"""Write questions.jsonl of the blind615 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids: str) -> str:
    """A pattern matching an answer that names every product ID as a whole word."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


SRB4_TOOLS = ["base fixture", "contact press", "coding pin gauge", "crimp tool", "snap fixture",
              "torque driver", "insulation tester"]
PMC8_TOOLS = ["crank fixture", "bearing press", "hand reamer", "grip press", "pin punch", "torque driver",
              "grease gun", "torque test stand"]
PRB2_TOOLS = ["base fixture", "contact press", "crimp tool", "key setting gauge", "torque driver",
              "continuity tester"]
SRB4_PARTS = [f"p1560{i}" for i in range(7)]
PMC8_PARTS = ["p15605", "p15610", "p15611", "p15612", "p15613", "p15614", "p15615"]
PRB2_PARTS = ["p15605", "p15607", "p15616", "p15617", "p15618", "p15619"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building an SRB4?", {"all": ["Load base moulding"]}),
    ("first_last", "Which operation finishes off the signal relay base?", {"all": ["Insulation test"]}),
    ("first_last", "How does work on the PMC8 crank start?", {"all": ["Clamp crank arm"]}),
    ("first_last", "last op on pmc8?", {"all": ["Slip torque test"]}),
    ("first_last", "What do I begin with on the plug-in relay base?", {"all": ["Seat base frame"]}),
    ("first_last", "When a PRB2 is nearly done, what's the final step it goes through?", {"all": ["Continuity test"]}),
    # product_tools
    ("product_tools", "What tools do I need to build SRB4?", {"all": SRB4_TOOLS}),
    ("product_tools", "Can you list every tool used on the PMC8?", {"all": PMC8_TOOLS}),
    ("product_tools", "Which tools does the PRB2 station need?", {"all": PRB2_TOOLS}),
    ("product_tools", "I'm setting up a bench for the point machine clutch crank - what tooling has to be there?",
     {"all": PMC8_TOOLS}),
    ("product_tools", "what equipment is used to put the plug-in relay base together", {"all": PRB2_TOOLS}),
    # product_parts
    ("product_parts", "Which parts go into the SRB4?", {"ids": SRB4_PARTS}),
    ("product_parts", "Give me all the part numbers for the PMC8 crank.", {"ids": PMC8_PARTS}),
    ("product_parts", "What parts does a PRB2 consist of?", {"ids": PRB2_PARTS}),
    ("product_parts", "Bill of materials for the signal relay base, please.", {"ids": SRB4_PARTS}),
    # before_after
    ("before_after", "On SRB4, which steps have to be finished directly before the cover plate is screwed on?",
     {"all": ["Crimp terminal lugs", "Mount retaining clip"], "none": ["Insulation test"]}),
    ("before_after", "On the SRB4, what comes right after the coding pins are fitted?",
     {"all": ["Mount retaining clip"], "none": ["Crimp terminal lugs", "Insulation test"]}),
    ("before_after", "Everything that must already be done on PMC8 before the clutch plate can go on?",
     {"all": ["Clamp crank arm", "Press bronze bush", "Ream bush", "Fit handle grip", "Drive locking pin"],
      "none": ["Grease clutch", "Slip torque test"]}),
    ("before_after", "What's the next operation after fitting the handle grip on the PMC8?",
     {"all": ["Drive locking pin"], "none": ["Press bronze bush", "Ream bush"]}),
    ("before_after", "Does reaming the bush on PMC8 have to wait until the handle grip is on?", {"yes": False}),
    ("before_after", "On PRB2 what is done just before the polarising key goes in?",
     {"all": ["Crimp wire tails"], "none": ["Close rear cover", "Continuity test"]}),
    ("before_after", "Which SRB4 steps depend on the contact springs being in, directly or further down the line?",
     {"all": ["Crimp terminal lugs", "Screw cover plate", "Insulation test"],
      "none": ["Fit coding pins", "Mount retaining clip"]}),
    # times
    ("times", "How long does step 4 on SRB4 take?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "What's the total assembly time for one SRB4?", {"pattern": r"\b420\b|\b7\s*min"}),
    ("times", "How much time goes into greasing the clutch on the PMC8?", {"pattern": r"\b15\b"}),
    ("times", "Total work content of the PMC8 crank?", {"pattern": r"\b305\b"}),
    ("times", "how long is the insulation test on the signal relay base", {"pattern": r"\b90\b|\b1[.,]5\s*min"}),
    ("times", "Time for op 30 on the point machine crank?", {"pattern": r"\b55\b"}),
    ("times", "How many seconds does pressing in the bronze bush take?", {"pattern": r"\b40\b"}),
    # counts
    ("counts", "How many steps are there in the SRB4 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations does it take to build a PMC8?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different parts are used on PRB2?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Number of tools needed for the PMC8?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many contact springs go into one SRB4?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many M4 screws does a PRB2 take?", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?", {"pattern": both("srb4", "pmc8", "prb2")}),
    ("products_using", "What do we build with the crimp tool?", {"pattern": both("srb4", "prb2"), "none": ["PMC8"]}),
    ("products_using", "Which products is the base fixture used on?", {"pattern": both("srb4", "prb2"), "none": ["PMC8"]}),
    ("products_using", "Is the bearing press needed for any product, and which?", {"pattern": both("pmc8"),
     "none": ["SRB4", "PRB2"]}),
    ("products_using", "Which assemblies take part p15605?", {"pattern": both("srb4", "pmc8", "prb2")}),
    ("products_using", "where do we use the contact press", {"pattern": both("srb4", "prb2"), "none": ["PMC8"]}),
    # loose_step
    ("loose_step", "On SRB4, which step is the one where the little pins that set the relay type go in?",
     {"all": ["Fit coding pins"]}),
    ("loose_step", "Which PMC8 operation is where the bush gets opened up to its final size?", {"all": ["Ream bush"]}),
    ("loose_step", "What tool is used where the pin gets knocked through the grip on the PMC8?", {"all": ["pin punch"]}),
    ("loose_step", "Which step on PRB2 is the one that stops the wrong relay from being plugged in?",
     {"all": ["Fit polarising key"]}),
    ("loose_step", "On SRB4, the step where the clip holding the relay gets snapped on - what is it called?",
     {"all": ["Mount retaining clip"]}),
    ("loose_step", "On the plug-in relay base, which step is the one where the wires get crimped onto the sockets?",
     {"all": ["Crimp wire tails"]}),
    # part_ref
    ("part_ref", "What is p15617?", {"all": ["contact socket"]}),
    ("part_ref", "How many of p15601 go into an SRB4?", {"pattern": r"\b8\b|\beight\b"}),
    ("part_ref", "Which step uses p15614?", {"all": ["Mount clutch plate"]}),
    ("part_ref", "What's part p15611?", {"all": ["bronze bush"]}),
    ("part_ref", "How many p15605 does the PMC8 crank need?", {"pattern": r"\b4\b|\bfour\b"}),
    # refuse
    ("refuse", "What torque are the cover plate screws on SRB4 tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the contact springs for the SRB4?", {"refuse": True}),
    ("refuse", "How long does the continuity test on PRB2 take?", {"refuse": True}),
    ("refuse", "What type of grease is used on the PMC8 clutch?", {"refuse": True}),
    ("refuse", "What test voltage is used for the PRB2 continuity check?", {"refuse": True}),
    ("refuse", "How much does a finished SRB4 weigh?", {"refuse": True}),
    ("refuse", "How many PRB2 bases do we build per shift?", {"refuse": True}),
    ("refuse", "What slip torque does the PMC8 clutch have to reach in the test?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
