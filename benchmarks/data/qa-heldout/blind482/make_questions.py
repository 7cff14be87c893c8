"""Write questions.jsonl of the blind482 held-out set (run from this folder).

Facts checked against `kb show <ID> --json` after `kb ingest docs/` in a private store:
KCA7 8 steps 410 s (branch after 1: 2 / 4, join at 6); TPB3 8 steps 230 s (branch after op 10:
20 / 50, join at op 60); FSA5 7 steps, no times (branch after 1: 2 / 3, join at 4); BPB8 6 steps
185 s, document order.
"""

import json
from pathlib import Path


def both(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i.lower()}\b)" for i in ids)


KCA7_TOOLS = ["arm fixture", "arbor press", "damper insertion jig", "spring hook", "rivet press",
              "rubber mallet", "torque driver", "cycle test rig"]
TPB3_TOOLS = ["bracket nest", "arbor press", "staking tool", "marking laser", "rivet press", "grease gun",
              "swing gauge"]
FSA5_TOOLS = ["arm fixture", "damper insertion jig", "pin punch", "assembly pliers", "torque driver",
              "rubber mallet", "cycle test rig"]
BPB8_TOOLS = ["bracket nest", "arbor press", "washer pliers", "torque driver", "rubber mallet", "height gauge"]

Q = [
    # first_last
    ("first_last", "What's the very first thing that gets done on a KCA7 closer arm?", {"all": ["Clamp arm body"]}),
    ("first_last", "Which operation wraps up the top pivot bracket?", {"all": ["Swing check"]}),
    ("first_last", "how does assembly of the FSA5 start", {"all": ["Clamp stay housing"]}),
    ("first_last", "Last step on bpb8?", {"all": ["Final inspection"]}),
    ("first_last", "For TPB3 and BPB8, what's the opening operation on each of them?",
     {"all": ["Load bracket blank", "Place base plate"]}),
    ("first_last", "What do KCA7 and FSA5 finish with at the end of the line?", {"all": ["Cycle test"]}),
    # product_tools
    ("product_tools", "List every tool I need at the stations to build KCA7.", {"all": KCA7_TOOLS}),
    ("product_tools", "What tools does the bottom pivot bracket take?", {"all": BPB8_TOOLS}),
    ("product_tools", "Which tools go into putting together the flap stay arm FSA5?", {"all": FSA5_TOOLS}),
    ("product_tools", "tpb3 - full tool list please", {"all": TPB3_TOOLS}),
    ("product_tools", "Which tools do TPB3 and BPB8 have in common?",
     {"all": ["bracket nest", "arbor press"],
      "none": ["staking tool", "marking laser", "rivet press", "grease gun", "swing gauge", "washer pliers",
               "torque driver", "rubber mallet", "height gauge"]}),
    # product_parts
    ("product_parts", "Which part numbers go into one KCA7?",
     {"ids": ["p13380", "p13381", "p13382", "p13383", "p13384", "p13385", "p13386", "p13387"]}),
    ("product_parts", "Give me the parts list for the top pivot bracket.",
     {"ids": ["p13390", "p13391", "p13381", "p13392", "p13393", "p13385"]}),
    ("product_parts", "What parts does an FSA5 use up?",
     {"ids": ["p13394", "p13382", "p13395", "p13396", "p13387", "p13389"]}),
    ("product_parts", "Which parts are shared between the KCA7 arm and the TPB3 bracket?",
     {"ids": ["p13381", "p13385"]}),
    # before_after
    ("before_after", "Before the cover cap can be snapped onto KCA7, which steps have to be finished directly before it?",
     {"all": ["Insert damper cartridge", "Rivet link plate"], "none": ["Set closing speed", "Cycle test"]}),
    ("before_after", "On KCA7, everything that has to be done before we set the closing speed - what is it?",
     {"all": ["Clamp arm body", "Press pivot bushings", "Insert damper cartridge", "Hook return spring",
              "Rivet link plate", "Snap cover cap"], "none": ["Cycle test"]}),
    ("before_after", "What must be complete before op 60 on TPB3 can start?",
     {"all": ["Stake cam plate", "Mark bracket"], "none": ["Grease pivot", "Swing check"]}),
    ("before_after", "Once the bracket has been marked on TPB3, what's the next operation?",
     {"all": ["Rivet cover plate"], "none": ["Grease pivot", "Swing check"]}),
    ("before_after", "On the flap stay arm, what needs doing before the lever can be coupled to the damper?",
     {"all": ["Insert damper cartridge", "Mount stay lever"], "none": ["Set lift force", "Press end caps", "Cycle test"]}),
    ("before_after", "bpb8: which step comes straight after the spring washer goes on?",
     {"all": ["Drive fixing screws"], "none": ["Snap pivot cap", "Final inspection"]}),
    ("before_after", "What's the step just before the cycle test, on KCA7 and on FSA5?",
     {"all": ["Set closing speed", "Press end caps"], "none": ["Snap cover cap", "Set lift force"]}),
    # times
    ("times", "How long does putting the damper cartridge into the KCA7 take?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "What's the total assembly time for one KCA7?", {"pattern": r"\b410\b|\b6\s*min\w*\s*(and\s*)?50\s*s"}),
    ("times", "Time for op 40 on the TPB3?", {"pattern": r"\b45\b"}),
    ("times", "If we build one TPB3 and one BPB8, how many seconds of work is that altogether?", {"pattern": r"\b415\b"}),
    ("times", "How long is step 4 on bpb8?", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "How much time is planned for cycling the KCA7 arm on the test rig?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "Start to finish, how long does a bottom pivot bracket take to assemble?",
     {"pattern": r"\b185\b|\b3\s*min\w*\s*(and\s*)?5\s*s"}),
    # counts
    ("counts", "How many steps are in the KCA7 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many operations does the FSA5 instruction have?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does TPB3 need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "KCA7 plus BPB8 - how many steps is that in total?", {"pattern": r"\b14\b|\bfourteen\b"}),
    ("counts", "How many distinct part numbers are on the bottom pivot bracket?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many steps do TPB3 and FSA5 each have?", {"pattern": r"(?s)(?=.*\b(8|eight)\b)(?=.*\b(7|seven)\b)"}),
    # products_using
    ("products_using", "Which products use the torque driver?",
     {"pattern": both("KCA7", "FSA5", "BPB8"), "none": ["TPB3"]}),
    ("products_using", "On which products do we need the arbor press?",
     {"pattern": both("KCA7", "TPB3", "BPB8"), "none": ["FSA5"]}),
    ("products_using", "Which of our products have p13382 in them?",
     {"pattern": both("KCA7", "FSA5"), "none": ["TPB3", "BPB8"]}),
    ("products_using", "what products is the pivot pin p13391 built into",
     {"pattern": both("TPB3", "BPB8"), "none": ["KCA7", "FSA5"]}),
    ("products_using", "Which products go through the rivet press?",
     {"pattern": both("KCA7", "TPB3"), "none": ["FSA5", "BPB8"]}),
    ("products_using", "The rubber mallet - which products is it used on?",
     {"pattern": both("KCA7", "FSA5", "BPB8"), "none": ["TPB3"]}),
    # loose_step
    ("loose_step", "What tool do they use when the return spring goes onto the KCA7 arm?", {"all": ["spring hook"]}),
    ("loose_step", "On TPB3, which step number is the one where the pin gets greased?", {"pattern": r"\b(7|70)\b"}),
    ("loose_step", "Which part goes on when the cam gets staked on the top pivot bracket?", {"ids": ["p13392"]}),
    ("loose_step", "On FSA5, what do they knock the lever pin in with?", {"all": ["pin punch"]}),
    ("loose_step", "On BPB8, the bit where the plastic cap gets snapped over the pin - how long does it take?",
     {"pattern": r"\b25\b"}),
    ("loose_step", "What's the operation on the flap stay where the holding force gets adjusted?",
     {"all": ["Set lift force"]}),
    # part_ref
    ("part_ref", "What is p13383 used for?", {"pattern": r"Hook return spring|torsion spring"}),
    ("part_ref", "How many p13388 go into one BPB8?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "How many of p13385 do one KCA7 and one TPB3 use between them?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "what's p13396", {"all": ["lever pin"]}),
    ("part_ref", "Which step is p13393 fitted in?", {"all": ["Rivet cover plate"]}),
    # refuse
    ("refuse", "What torque is the adjusting screw on the KCA7 tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the damper cartridges?", {"refuse": True}),
    ("refuse", "What does one KCA7 cost to build?", {"refuse": True}),
    ("refuse", "How long does step 3 on FSA5 take?", {"refuse": True}),
    ("refuse", "Which grease type goes on the TPB3 pivot?", {"refuse": True}),
    ("refuse", "How many TPB3 brackets do we build per shift?", {"refuse": True}),
    ("refuse", "What's the total assembly time of the flap stay arm?", {"refuse": True}),
    ("refuse", "What material is the BPB8 base plate made of?", {"refuse": True}),
]

if __name__ == "__main__":
    out = Path(__file__).resolve().parent / "questions.jsonl"
    with out.open("w", encoding="utf-8") as f:
        for category, question, expect in Q:
            f.write(json.dumps({"category": category, "question": question, "expect": expect}) + "\n")
    print(len(Q), "questions")
