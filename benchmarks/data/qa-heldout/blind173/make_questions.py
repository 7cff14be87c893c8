"""Write questions.jsonl of the blind173 held-out set (run from this folder): python make_questions.py

Expectations follow docs/ as `kb show <ID>` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prod(*names):
    """Whole-word match of every product, by ID or kind, anywhere in the answer."""
    return "(?s)" + "".join(f"(?=.*(?:{n}))" for n in names)


IAJ4 = r"\biaj4\b|instrument arm joint"
SPV2 = r"\bspv2\b|spittoon valve"
HRL8 = r"\bhrl8\b|headrest lock"
FPC6 = r"\bfpc6\b|foot control"

Q = [
    # first_last
    ("first_last", "Fill in: the first step of the instrument arm joint IAJ4 is ___.", {"all": ["Clamp joint housing"]}),
    ("first_last", "what's the last thing done on the spittoon valve SPV2?", {"all": ["Leak test"]}),
    ("first_last", "Which operation starts off the headrest lock HRL8?", {"all": ["Place lock base"]}),
    ("first_last", "How does the FPC6 procedure end? Name the final step.", {"all": ["Switch test"]}),
    ("first_last", "Name the closing operation for IAJ4.", {"all": ["Swivel test"]}),
    ("first_last", "SPV2 - which op opens the routing?", {"all": ["Mount valve body"]}),
    # product_tools
    ("product_tools", "List every tool needed to build IAJ4.",
     {"all": ["arm fixture", "arbor press", "rubber mallet", "hex key", "hose guide", "torque driver", "torque gauge"]}),
    ("product_tools", "Which tools show up in the spittoon valve routing?",
     {"all": ["valve fixture", "seal press", "torque driver", "open-end spanner", "crimping pliers", "leak tester"]}),
    ("product_tools", "What do I need on the bench, tool-wise, for the HRL8 headrest lock?",
     {"all": ["assembly nest", "bolt pusher", "spring hook", "torque driver", "push-pull gauge"]}),
    ("product_tools", "give me the full tool list for FPC6",
     {"all": ["assembly fixture", "spring hook", "ESD tweezers", "soldering iron", "torque driver", "multimeter"]}),
    ("product_tools", "Is a seal press used anywhere in the SPV2 routing?", {"yes": True}),
    # product_parts
    ("product_parts", "Which parts go into IAJ4? Part numbers please.",
     {"ids": ["p8780", "p8781", "p8782", "p8783", "p8785", "p8786", "p8787"]}),
    ("product_parts", "List the part numbers the spittoon valve SPV2 consumes.",
     {"ids": ["p8788", "p8789", "p8790", "p8791", "p8792", "p8793", "p8787"]}),
    ("product_parts", "What parts make up HRL8?", {"ids": ["p8794", "p8795", "p8796", "p8797", "p8787"]}),
    ("product_parts", "Bill of materials for the foot control FPC6, please.",
     {"ids": ["p8798", "p8796", "p8799", "p8793", "p8784", "p8787"]}),
    # before_after
    ("before_after", "In IAJ4, which steps come directly before routing the hose bundle?",
     {"all": ["Insert pivot shaft", "Fit brake pad"], "none": ["Fit cover cap", "Swivel test"]}),
    ("before_after", "Which ops feed straight into Connect drain elbow on SPV2?",
     {"all": ["Fit solenoid coil", "Press in O-rings"], "none": ["Crimp cable connector", "Leak test"]}),
    ("before_after", "On HRL8, what step follows inserting the locking bolt?",
     {"all": ["Fit compression spring"], "none": ["Function test"]}),
    ("before_after", "FPC6: what comes right after the potentiometer has been installed?",
     {"all": ["Solder cable connector"], "none": ["Switch test"]}),
    ("before_after", "Must the pivot bushings be pressed before the cover cap goes on the IAJ4 joint?", {"yes": True}),
    ("before_after", "Does the return-spring step of FPC6 have to be done before the potentiometer goes in?", {"yes": False}),
    ("before_after", "Once the O-rings are pressed in on the spittoon valve, what's the next operation?",
     {"all": ["Connect drain elbow"], "none": ["Leak test", "Crimp cable connector"]}),
    # times
    ("times", "How long does routing the hose bundle take on IAJ4?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "Total assembly time for the instrument arm joint?", {"pattern": r"\b435\b"}),
    ("times", "SPV2 op 70 - how many seconds are allowed?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "How long is the whole spittoon valve routing, in seconds?", {"pattern": r"\b255\b"}),
    ("times", "what's the time for fastening the release lever on the headrest lock", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "What does HRL8 add up to, time-wise?", {"pattern": r"\b225\b"}),
    ("times", "How long is the swing/holding-torque check at the end of IAJ4?", {"pattern": r"\b90\b|\b1\.5 min"}),
    # counts
    ("counts", "How many steps does IAJ4 have?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Number of operations in the FPC6 work instruction?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Count the steps on the headrest lock for me.", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many different tools does the SPV2 routing use?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct part numbers go into HRL8?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many O-rings does one spittoon valve need?", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "Which products use a torque driver?", {"pattern": prod(IAJ4, SPV2, HRL8, FPC6)}),
    ("products_using", "Where is the spring hook needed - which products?",
     {"pattern": prod(HRL8, FPC6), "none": ["iaj4", "spv2"]}),
    ("products_using", "Which products is part p8796 built into?",
     {"pattern": prod(HRL8, FPC6), "none": ["iaj4", "spv2"]}),
    ("products_using", "Name the products that take the cable connector p8793.",
     {"pattern": prod(SPV2, FPC6), "none": ["iaj4", "hrl8"]}),
    ("products_using", "Which product needs a seal press?", {"pattern": prod(SPV2), "none": ["iaj4", "hrl8", "fpc6"]}),
    ("products_using", "The M3 screws p8787 - which products use them?", {"pattern": prod(IAJ4, SPV2, HRL8, FPC6)}),
    # loose_step
    ("loose_step", "Which step is the one where the O-rings get squeezed into their grooves on the spittoon valve?",
     {"all": ["Press in O-rings"]}),
    ("loose_step", "On the arm joint, what's the step called where you tap the shaft through with a mallet?",
     {"all": ["Insert pivot shaft"]}),
    ("loose_step", "Name the HRL8 step where the spring gets hooked in.", {"all": ["Fit compression spring"]}),
    ("loose_step", "On FPC6, which step is the soldering job on the connector leads?", {"all": ["Solder cable connector"]}),
    ("loose_step", "What tool is used when the connector gets crimped onto the coil leads of SPV2?",
     {"all": ["crimping pliers"]}),
    ("loose_step", "Name the IAJ4 step where the friction pad goes into the side pocket.", {"all": ["Fit brake pad"]}),
    # part_ref
    ("part_ref", "What is p8791 used for?", {"all": ["o-ring"]}),
    ("part_ref", "How many of p8787 does the foot control need?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Which step uses part p8799?", {"all": ["Install potentiometer"]}),
    ("part_ref", "what is part p8784", {"all": ["pedal cover"]}),
    ("part_ref", "How many p8781 go into one IAJ4?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "How long does the FPC6 switch test take?", {"refuse": True}),
    ("refuse", "What torque setting is used on the IAJ4 cover cap screws?", {"refuse": True}),
    ("refuse", "Who supplies the solenoid coil for the spittoon valve?", {"refuse": True}),
    ("refuse", "What colour is the release lever on the headrest lock?", {"refuse": True}),
    ("refuse", "What is the total assembly time of the foot control FPC6?", {"refuse": True}),
    ("refuse", "Which grease goes on the pivot shaft of the instrument arm joint?", {"refuse": True}),
    ("refuse", "What water pressure is used for the SPV2 leak test?", {"refuse": True}),
    ("refuse", "What's the first step of the dental chair armrest hinge?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
