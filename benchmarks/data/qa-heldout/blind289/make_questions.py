"""Write questions.jsonl of the blind289 held-out set (run from this folder).

Facts checked with `kb show <ID> --json` on the committed docs:
PGL3 parallel gripper (Markdown): 7 steps, 440 s; 1 -> 2 -> 3 -> 5 -> 6, 1 -> 4 -> 6, 6 -> 7.
RSW5 rotary swivel unit (xlsx): 8 steps, 465 s, document order 1..8.
AGR9 angular gripper (numbered .txt): 6 steps, no times; 1 -> 2, 1 -> 3, 2/3 -> 4 -> 5 -> 6.
"""
import json
from pathlib import Path


def both(*words):
    return "(?s)" + "".join(f"(?=.*{w})" for w in words)


PGL3_TOOLS = ["assembly fixture", "seal installation cone", "arbor press", "torque driver", "grease gun", "leak tester"]
RSW5_TOOLS = ["assembly fixture", "arbor press", "seal installation cone", "torque driver", "angle gauge",
              "leak tester", "pneumatic test stand"]
AGR9_TOOLS = ["bench vise", "seal installation cone", "arbor press", "jaw pliers", "torque driver", "pneumatic test stand"]
PGL3_PARTS = [f"p{n}" for n in range(10160, 10168)]
RSW5_PARTS = ["p10165"] + [f"p{n}" for n in range(10170, 10177)]
AGR9_PARTS = ["p10177", "p10178", "p10162", "p10179", "p10164", "p10166", "p10165"]

Q = [
    # first_last
    ("first_last", "What's the very first thing we do when building the PGL3 parallel gripper?", {"all": ["Mount gripper body"]}),
    ("first_last", "Which operation closes out the PGL3 routing?", {"all": ["Leak test"], "none": ["Grease jaw guides"]}),
    ("first_last", "For the swivel unit RSW5, how does the routing start and how does it end?", {"all": ["Mount housing", "Cycle test"]}),
    ("first_last", "AGR9 - what's step one?", {"all": ["Clamp body"]}),
    ("first_last", "What is the last job on the angular gripper before it leaves the station?", {"all": ["Function test"]}),
    ("first_last", "Do PGL3 and RSW5 finish with the same operation?", {"yes": False}),
    # product_tools
    ("product_tools", "Give me the full tool list for the parallel gripper PGL3.", {"all": PGL3_TOOLS}),
    ("product_tools", "Which tools does the RSW5 line need?", {"all": RSW5_TOOLS}),
    ("product_tools", "What equipment do I have to put at the AGR9 station?", {"all": AGR9_TOOLS}),
    ("product_tools", "Which tools are needed for AGR9 that the PGL3 doesn't use at all?", {"all": ["bench vise", "jaw pliers", "pneumatic test stand"]}),
    ("product_tools", "Is there a grease gun anywhere in the RSW5 process?", {"yes": False}),
    # product_parts
    ("product_parts", "List every part number that goes into PGL3.", {"ids": PGL3_PARTS}),
    ("product_parts", "what parts make up the rotary swivel unit RSW5", {"ids": RSW5_PARTS}),
    ("product_parts", "Bill of materials for the angular gripper AGR9, please - part numbers only is fine.", {"ids": AGR9_PARTS}),
    ("product_parts", "Which parts are common to the PGL3 and the AGR9 grippers?", {"ids": ["p10162", "p10164", "p10165", "p10166"]}),
    # before_after
    ("before_after", "On PGL3, everything that has to be finished before the end cap can be pressed in?",
     {"all": ["Mount gripper body", "Insert piston", "Press wedge hook"], "none": ["Mount jaws", "Grease jaw guides"]}),
    ("before_after", "What are the immediate predecessors of greasing the jaw guides on PGL3?", {"all": ["Mount jaws", "Press end cap"], "none": ["Leak test"]}),
    ("before_after", "Once the jaws are mounted on the PGL3, what's the next operation?",
     {"all": ["Grease jaw guides"], "none": ["Press wedge hook", "Insert piston"]}),
    ("before_after", "Does mounting the jaws on PGL3 have to wait for the wedge hook to be pressed?", {"yes": False}),
    ("before_after", "AGR9: which steps must be done directly before the jaws go on?",
     {"all": ["Insert rack piston", "Press pivot pins"], "none": ["Screw on end cap", "Function test"]}),
    ("before_after", "In the RSW5 sequence, what comes right before the leak test?", {"all": ["Set swivel angle"], "none": ["Cycle test"]}),
    ("before_after", "What follows mounting the cover on the swivel unit?", {"all": ["Set swivel angle"], "none": ["Fit stop bolts", "Press bearings"]}),
    # times
    ("times", "How long is step 4 on the PGL3?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "Total assembly time for one PGL3?", {"pattern": r"\b440\b"}),
    ("times", "What's the summed work content of the RSW5 swivel unit?", {"pattern": r"\b465\b"}),
    ("times", "How many seconds does the leak test take on RSW5?", {"pattern": r"\b90\b"}),
    ("times", "On PGL3, how long does pressing the wedge hook take, and how long is the leak test?", {"pattern": both(r"(\b60\b|\b1 min)", r"(\b120\b|\b2 min)")}),
    ("times", "Time for fitting the stop bolts on RSW5?", {"pattern": r"\b65\b"}),
    ("times", "Which takes longer to build in total, the parallel gripper PGL3 or the swivel unit RSW5, and by how much?", {"pattern": both(r"\bRSW5\b", r"(\b25\b|\b465\b)")}),
    # counts
    ("counts", "How many operations are there in the PGL3 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does RSW5 use?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct part numbers are in the AGR9 build?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Number of steps on the angular gripper?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Which has more steps, RSW5 or PGL3? Give me both counts.", {"pattern": both(r"\b8\b|\beight\b", r"\b7\b|\bseven\b")}),
    ("counts", "How many tools in total for the PGL3 parallel gripper?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "Which products go through the leak tester?", {"pattern": both(r"\bPGL3\b", r"\bRSW5\b"), "none": ["AGR9"]}),
    ("products_using", "Who else uses the pneumatic test stand besides RSW5?", {"pattern": r"\bAGR9\b", "none": ["PGL3"]}),
    ("products_using", "Which of our products use the M3 screws p10165?", {"pattern": both(r"\bPGL3\b", r"\bRSW5\b", r"\bAGR9\b")}),
    ("products_using", "The piston seal p10162 - which products is it in?", {"pattern": both(r"\bPGL3\b", r"\bAGR9\b"), "none": ["RSW5"]}),
    ("products_using", "If the arbor press breaks down, which products are affected?", {"pattern": both(r"\bPGL3\b", r"\bRSW5\b", r"\bAGR9\b")}),
    ("products_using", "Where do we use the angle gauge?", {"pattern": r"\bRSW5\b", "none": ["PGL3", "AGR9"]}),
    # loose_step
    ("loose_step", "On the parallel gripper, the step where the piston seals go in - what tool is used there?", {"all": ["seal installation cone"]}),
    ("loose_step", "RSW5: how long does the part where the shock absorbers get screwed in take?", {"pattern": r"\b65\b"}),
    ("loose_step", "AGR9, the bit where the pins for the jaws are pressed through the body: which tool?", {"all": ["arbor press"]}),
    ("loose_step", "Which step number on PGL3 is the greasing?", {"pattern": r"\b6\b|\bsix\b"}),
    ("loose_step", "When we adjust the end stops to 180 degrees on the swivel unit, what do we measure it with?", {"all": ["angle gauge"]}),
    ("loose_step", "Which parts are needed where the cap gets screwed onto the angular gripper?", {"ids": ["p10166", "p10165"]}),
    # part_ref
    ("part_ref", "What is p10163?", {"all": ["wedge hook"]}),
    ("part_ref", "How many p10165 go into one RSW5?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "p10171 - what is it and how many per swivel unit?", {"all": ["ball bearing"], "pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "At which step of AGR9 is p10179 fitted?", {"pattern": r"Press pivot pins|step 3\b"}),
    ("part_ref", "what's p10167 used for on the PGL3", {"all": ["O-ring"]}),
    # refuse
    ("refuse", "How long does it take to assemble one AGR9 angular gripper?", {"refuse": True}),
    ("refuse", "What's the cycle time of the jaw mounting step on the angular gripper?", {"refuse": True}),
    ("refuse", "What tightening torque do the M3 screws on the parallel gripper get?", {"refuse": True}),
    ("refuse", "Who supplies the vane seal for the swivel unit?", {"refuse": True}),
    ("refuse", "Which grease grade goes on the PGL3 jaw guides?", {"refuse": True}),
    ("refuse", "What gripping force does the PGL3 reach at 6 bar?", {"refuse": True}),
    ("refuse", "What does one RSW5 cost us in material?", {"refuse": True}),
    ("refuse", "What shore hardness are the piston seals?", {"refuse": True}),
]

if __name__ == "__main__":
    out = Path(__file__).resolve().parent / "questions.jsonl"
    with out.open("w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
