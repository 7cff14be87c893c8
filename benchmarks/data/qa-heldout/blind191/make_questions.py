"""Write questions.jsonl of the blind191 held-out set (run from this folder). Expectations follow docs/ and `kb show`."""

import json
from pathlib import Path

G, P, C, S = r"\bGFJ3\b", r"\bPPH9\b", r"\bCSU5\b", r"\bSWU6\b"


def every(*ps):
    """A pattern that matches when every whole-word product ID is named, in any order."""
    return "(?s)" + "".join(f"(?=.*{p})" for p in ps)


Q = [
    # first_last (6)
    ("first_last", "Given product GFJ3, which operation comes first?", {"all": ["Clamp jaw body"]}),
    ("first_last", "Expected: the final step of the piston housing PPH9 routing is ...?", {"all": ["Leak test"]}),
    ("first_last", "what do you start with when building the collision sensor CSU5", {"all": ["Mount sensor base"]}),
    ("first_last", "Check: last operation on csu5?", {"all": ["Trip test"]}),
    ("first_last", "SWU6 swivel unit - opening operation?", {"all": ["Place swivel housing"]}),
    ("first_last", "Which op finishes off the finger jaw GFJ3?", {"all": ["Check jaw parallelism"]}),
    # product_tools (5)
    ("product_tools", "List every tool needed for GFJ3.",
     {"all": ["jaw fixture", "arbor press", "adhesive dispenser", "plastic mallet", "torque driver", "dial gauge"]}),
    ("product_tools", "Which tools does the PPH9 line have to be equipped with?",
     {"all": ["housing nest", "seal cone", "arbor press", "O-ring pick", "torque driver", "open-end wrench", "leak tester"]}),
    ("product_tools", "Tooling list for collision sensor unit CSU5, please",
     {"all": ["assembly fixture", "arbor press", "ESD tweezers", "soldering iron", "torque driver", "force gauge", "signal tester"]}),
    ("product_tools", "what tools do I need at the station to build SWU6",
     {"all": ["swivel fixture", "arbor press", "rotor guide", "O-ring pick", "hex key", "leak tester"]}),
    ("product_tools", "Check: does step 6 of GFJ3 use the torque driver?", {"yes": True}),
    # product_parts (4)
    ("product_parts", "Give me the full parts list of GFJ3.",
     {"ids": ["p7140", "p7141", "p7142", "p7143", "p7144", "p7145", "p7146"]}),
    ("product_parts", "Which part numbers go into the pneumatic piston housing PPH9?",
     {"ids": ["p7150", "p7151", "p7152", "p7153", "p7154", "p7155", "p7156", "p7145", "p7157"]}),
    ("product_parts", "BOM for CSU5?", {"ids": ["p7160", "p7161", "p7162", "p7163", "p7164", "p7165"]}),
    ("product_parts", "Expected: all parts consumed when assembling the swivel unit",
     {"ids": ["p7170", "p7171", "p7172", "p7156", "p7173", "p7174"]}),
    # before_after (7)
    ("before_after", "Given GFJ3, which step comes directly before Fit wear pad?",
     {"all": ["Press dowel pins"], "none": ["Bond gripping insert", "Bolt mounting plate"]}),
    ("before_after", "On GFJ3, what has to be finished before the mounting plate can be bolted on?",
     {"all": ["Bond gripping insert", "Fit wear pad"], "none": ["Check jaw parallelism"]}),
    ("before_after", "PPH9: which operations must be complete before Mount end cap (op 60)?",
     {"all": ["Insert piston rod", "Fit O-rings"], "none": ["Leak test", "Screw in air fittings"]}),
    ("before_after", "What is the very next operation after the rod bushing is pressed on PPH9?",
     {"all": ["Fit O-rings"], "none": ["Fit piston seal", "Insert piston rod"]}),
    ("before_after", "csu5 - when the cable has been soldered, what is the next step?",
     {"all": ["Fit breakaway plate"], "none": ["Trip test", "Place switch board"]}),
    ("before_after", "For CSU5, list everything that has to happen before Solder cable, directly or indirectly.",
     {"all": ["Place switch board", "Mount sensor base"], "none": ["Insert spring plungers", "Fit breakaway plate", "Trip test"]}),
    ("before_after", "In the SWU6 instruction, what do you do right after fitting the O-rings?",
     {"all": ["Mount vane"], "none": ["Leak test"]}),
    # times (7)
    ("times", "How long does step 3 of GFJ3 take?", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "Expected total assembly time for GFJ3 (all steps)?", {"pattern": r"\b390\b|6\.5 ?min"}),
    ("times", "Time for the leak test on PPH9?", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "PPH9 - add up all the op times, what's the sum", {"pattern": r"\b300\b|(?<![\d.])5 ?min"}),
    ("times", "how many seconds to press the dowel pins in on the finger jaw", {"pattern": r"\b30\b"}),
    ("times", "What is the duration of step 3 on SWU6?", {"pattern": r"\b60\b|\b1 ?min"}),
    ("times", "Overall work content of swivel unit SWU6?", {"pattern": r"\b285\b|4\.75 ?min"}),
    # counts (6)
    ("counts", "Expected: the number of steps of GFJ3", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations are on the PPH9 routing sheet?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "count of steps in the CSU5 instruction?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does SWU6 need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct parts go into CSU5?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools are used on PPH9?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using (6)
    ("products_using", "Which products use the torque driver?", {"pattern": every(G, P, C), "none": ["SWU6"]}),
    ("products_using", "Where is the leak tester needed - which products?", {"pattern": every(P, S), "none": ["GFJ3", "CSU5"]}),
    ("products_using", "Which assemblies need the arbor press?", {"pattern": every(G, P, C, S)}),
    ("products_using", "Which products contain the M4 socket screws?", {"pattern": every(G, P), "none": ["CSU5", "SWU6"]}),
    ("products_using", "Which products use part p7156?", {"pattern": every(P, S), "none": ["GFJ3", "CSU5"]}),
    ("products_using", "O-ring pick - which products is it used for?", {"pattern": every(P, S), "none": ["GFJ3", "CSU5"]}),
    # loose_step (6)
    ("loose_step", "On GFJ3, which step is the bit where the rubbery insert gets glued into the pocket?", {"all": ["Bond gripping insert"]}),
    ("loose_step", "PPH9: which op is the one where the seal goes onto the piston?", {"all": ["Fit piston seal"]}),
    ("loose_step", "Given CSU5, when the spring force at which the plate trips is set, which step is that?", {"all": ["Adjust trigger force"]}),
    ("loose_step", "which swivel unit step is where the shaft is slid through the bearing", {"all": ["Insert rotor shaft"]}),
    ("loose_step", "On the piston housing, which op is the one where the air connectors get screwed in?", {"all": ["Screw in air fittings"]}),
    ("loose_step", "CSU5: in which step does the connector cable get soldered on?", {"all": ["Solder cable"]}),
    # part_ref (5)
    ("part_ref", "what is p7142 for", {"all": ["gripping insert"]}),
    ("part_ref", "How many of part p7161 go into CSU5?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "Which step uses p7153?", {"all": ["Insert piston rod"]}),
    ("part_ref", "how many p7145 screws does GFJ3 need", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "What is part p7174 and how many are used?", {"all": ["set screw"], "pattern": r"\b2\b|\btwo\b"}),
    # refuse (8)
    ("refuse", "What is the assembly time of CSU5?", {"refuse": True}),
    ("refuse", "How long does the trip test on the collision sensor take?", {"refuse": True}),
    ("refuse", "What tightening torque is specified for the socket screws on GFJ3?", {"refuse": True}),
    ("refuse", "Which supplier delivers the piston seals for PPH9?", {"refuse": True}),
    ("refuse", "What is the first step of the vacuum ejector VE4?", {"refuse": True}),
    ("refuse", "How many swivel units SWU6 are produced per shift?", {"refuse": True}),
    ("refuse", "What is the unit cost of the breakaway plate?", {"refuse": True}),
    ("refuse", "Which operator qualification is required for the soldering on CSU5?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(Path(__file__).resolve().parent / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
