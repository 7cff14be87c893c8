"""Write questions.jsonl of the blind454 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` reads them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids):
    """A pattern matching every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


FWF3_TOOLS = ["fork fixture", "bearing press", "arbor press", "torque wrench", "hex key", "spin test rig"]
RWF7_TOOLS = ["fork fixture", "arbor press", "riveting tool", "wheel cradle", "rubber mallet", "torque wrench",
              "spin test rig"]
RBP6_TOOLS = ["pedal fixture", "spring hook", "rubber mallet", "arbor press", "hex key", "brake test stand"]
BPL9_TOOLS = ["linkage jig", "arbor press", "cable pliers", "riveting tool", "hex key", "grease gun",
              "brake test stand"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building the FWF3 front fork?", {"all": ["Clamp fork body"]}),
    ("first_last", "Which operation closes out the RWF7 rear fork?", {"all": ["Spin check"]}),
    ("first_last", "On the parking brake pedal RBP6, what does the operator start with?", {"all": ["Mount pedal housing"]}),
    ("first_last", "last op on the BPL9 linkage sheet?", {"all": ["Brake force test"]}),
    ("first_last", "what's the final step for rbp6", {"all": ["Function check"]}),
    ("first_last", "Where does the job begin on the rear wheel fork RWF7?", {"all": ["Clamp fork leg"]}),
    # product_tools
    ("product_tools", "List every tool I need at the station to build an FWF3.",
     {"all": FWF3_TOOLS, "none": ["riveting tool", "wheel cradle", "grease gun"]}),
    ("product_tools", "What tooling does the RWF7 rear fork call for?", {"all": RWF7_TOOLS, "none": ["bearing press"]}),
    ("product_tools", "Which tools go into assembling the RBP6 brake pedal?",
     {"all": RBP6_TOOLS, "none": ["torque wrench", "riveting tool"]}),
    ("product_tools", "BPL9 brake linkage - all the tools used, please", {"all": BPL9_TOOLS, "none": ["torque wrench"]}),
    ("product_tools", "Is a hex key used anywhere on the parking brake pedal?", {"yes": True}),
    # product_parts
    ("product_parts", "Give me the full parts list for the FWF3 front wheel fork.",
     {"ids": ["p12920", "p12921", "p12922", "p12923", "p12924", "p12925", "p12926", "p12927", "p12928"]}),
    ("product_parts", "What's on the bill of materials for RWF7?",
     {"ids": ["p12938", "p12922", "p12929", "p12939", "p12925", "p12926"]}),
    ("product_parts", "Which part numbers do I need to kit for one RBP6?",
     {"ids": ["p12930", "p12931", "p12932", "p12933", "p12934", "p12926", "p12928", "p12935"]}),
    ("product_parts", "parts that go into the brake linkage BPL9?",
     {"ids": ["p12936", "p12922", "p12937", "p12933", "p12929", "p12926"]}),
    # before_after
    ("before_after", "On FWF3, what has to be finished immediately before the spin test can start?",
     {"all": ["Mount front wheel", "Fit swivel lock"]}),
    ("before_after", "Does fitting the swivel lock on FWF3 depend on the axle bushings being pressed in first?",
     {"yes": False}),
    ("before_after", "Before the front wheel goes on the FWF3, which operations must all be done, counting indirect ones too?",
     {"all": ["Clamp fork body", "Press swivel bearing", "Press axle bushings", "Insert swivel stem"],
      "none": ["Fit swivel lock", "Spin test"]}),
    ("before_after", "RBP6: what does inserting the lock spring wait on directly?",
     {"all": ["Fit pedal lever"], "none": ["Hook return spring", "Press pivot pin"]}),
    ("before_after", "On the brake pedal RBP6, which step waits directly on pressing the pivot pin?",
     {"all": ["Attach brake cam"], "none": ["Insert lock spring", "Hook return spring"]}),
    ("before_after", "On the BPL9 linkage, which ops feed straight into tightening the cable clamps?",
     {"all": ["Crimp cable barrels", "Rivet pivot pin"], "none": ["Grease pivots", "Brake force test"]}),
    ("before_after", "What comes right after the rivets are set on the rear fork RWF7?",
     {"all": ["Fit rear wheel"], "none": ["Spin check", "Clamp fork leg"]}),
    # times
    ("times", "How long does step 4 on FWF3 take?", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "Time allowed for pressing in the swivel bearing on the front fork?", {"pattern": r"\b45\b"}),
    ("times", "the second and third operations of RWF7 together, how many seconds?", {"pattern": r"\b100\b"}),
    ("times", "What's the total work content of the BPL9 brake linkage?", {"pattern": r"\b325\b"}),
    ("times", "How many seconds does the riveting op on BPL9 take?", {"pattern": r"\b75\b"}),
    ("times", "Total assembly time for one FWF3 fork?", {"pattern": r"\b410\b|6 ?min(utes)?,? (and )?50"}),
    ("times", "If I add mounting the front wheel and the spin test on FWF3, what do I get?",
     {"pattern": r"\b210\b|3\.5 ?min"}),
    # counts
    ("counts", "How many steps are in the RBP6 work instruction?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does the parking brake pedal need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Number of distinct part numbers on the FWF3?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "how many lock nuts go into one FWF3", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "How many rivets does a BPL9 linkage take?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many operations are on the BPL9 routing sheet?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Which products use the lock nut p12926?", {"pattern": both("FWF3", "RWF7", "RBP6", "BPL9")}),
    ("products_using", "Which of our products need the riveting tool?",
     {"pattern": both("RWF7", "BPL9"), "none": ["FWF3", "RBP6"]}),
    ("products_using", "Where is the brake test stand used?",
     {"pattern": both("RBP6", "BPL9"), "none": ["FWF3", "RWF7"]}),
    ("products_using", "Which products get checked on the spin test rig?",
     {"pattern": both("FWF3", "RWF7"), "none": ["RBP6", "BPL9"]}),
    ("products_using", "The pivot pin p12933 - which products is it in?",
     {"pattern": both("RBP6", "BPL9"), "none": ["FWF3", "RWF7"]}),
    ("products_using", "What products get a rubber mallet?",
     {"pattern": both("RWF7", "RBP6"), "none": ["FWF3", "BPL9"]}),
    # loose_step
    ("loose_step", "On FWF3, which step is the one where the pin and its spring go into the crown bore?",
     {"all": ["Fit swivel lock"]}),
    ("loose_step", "RWF7: how long does it take to do up the nuts on the axle ends?", {"pattern": r"\b80\b"}),
    ("loose_step", "For the brake pedal, what tool is used when the cam goes on the end of the pin?",
     {"all": ["hex key"]}),
    ("loose_step", "How long is the crimping of the cable barrels on the linkage?", {"pattern": r"\b40\b"}),
    ("loose_step", "On RBP6, which step has the operator tapping the lever into the housing slot?",
     {"all": ["Fit pedal lever"]}),
    ("loose_step", "FWF3: what part is used where the stem gets pushed through the bearing?", {"ids": ["p12923"]}),
    # part_ref
    ("part_ref", "What is p12933?", {"all": ["pivot pin"]}),
    ("part_ref", "How many of p12922 go into one BPL9?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "what's part p12935 for", {"all": ["pedal cover"]}),
    ("part_ref", "Which FWF3 step uses p12927?", {"all": ["Fit swivel lock"]}),
    ("part_ref", "How many p12929 does the rear fork RWF7 take?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "How long does snapping the pedal cover on RBP6 take?", {"refuse": True}),
    ("refuse", "What's the total cycle time of the parking brake pedal RBP6?", {"refuse": True}),
    ("refuse", "What torque are the FWF3 axle nuts tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the swivel bearing for the front fork?", {"refuse": True}),
    ("refuse", "Which grease is specified for the BPL9 pivots?", {"refuse": True}),
    ("refuse", "How many steps does the stroller canopy hinge CH4 have?", {"refuse": True}),
    ("refuse", "What rivet diameter is used on the RWF7 rear fork?", {"refuse": True}),
    ("refuse", "What holding force must the BPL9 linkage reach in the brake force test?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, question, expect in Q:
            fh.write(json.dumps({"category": cat, "question": question, "expect": expect}) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
