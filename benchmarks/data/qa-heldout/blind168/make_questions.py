"""Write questions.jsonl of the blind168 held-out set (run from this folder).

Expectations follow docs/ and `kb show <ID> --json` (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

GFL4_TOOLS = ["assembly fixture", "pin press", "strut mounting jig", "hex key", "torque driver",
              "snap fixture", "cycle tester"]
CCR6_TOOLS = ["column nest", "bearing press", "torque driver", "hex key", "snap fixture", "spring hook",
              "rotation gauge"]
CDD3_TOOLS = ["assembly fixture", "oil dispenser", "rod guide", "seal press", "spring hook", "buffer press",
              "crimping tool", "damping tester"]
PTL8_TOOLS = ["latch fixture", "pin press", "spring hook", "tweezers", "torque driver", "buffer press",
              "release tester"]
GFL4_PARTS = ["p8140", "p8141", "p8142", "p8143", "p8144", "p8145", "p8146", "p8147"]
CCR6_PARTS = ["p8150", "p8151", "p8152", "p8144", "p8153", "p8154", "p8156", "p8157"]
CDD3_PARTS = ["p8160", "p8161", "p8162", "p8163", "p8164", "p8165", "p8166"]
PTL8_PARTS = ["p8170", "p8171", "p8172", "p8173", "p8174", "p8175", "p8177", "p8166"]
ALL = ["GFL4", "CCR6", "CDD3", "PTL8"]


def using(*ps):
    return {"all": list(ps), "none": [p for p in ALL if p not in ps]}


Q = [
    # first_last
    ("first_last", "G'day mate, what's the very first job on the GFL4 flap lift?", {"all": ["Clamp stay housing"]}),
    ("first_last", "What do we wrap the CCR6 carousel up with?", {"all": ["Rotation test"]}),
    ("first_last", "Reckon you could tell me what kicks off a CDD3 door damper?", {"all": ["Load damper cylinder"]}),
    ("first_last", "Last thing that gets done on a PTL8 latch before it's off the bench?", {"all": ["Release test"]}),
    ("first_last", "On the damper CDD3, what's the final op, mate?", {"all": ["Damping test"]}),
    ("first_last", "Which op gets the corner carousel started?", {"all": ["Set centre column"]}),
    # product_tools
    ("product_tools", "What tools do I need to grab before I start on the GFL4?", {"all": GFL4_TOOLS}),
    ("product_tools", "Mate, can you list me every tool used on the push-to-open latch?", {"all": PTL8_TOOLS}),
    ("product_tools", "What gear's needed at the bench to build a CDD3?", {"all": CDD3_TOOLS}),
    ("product_tools", "Which tools get used across the whole CCR6 build?", {"all": CCR6_TOOLS}),
    ("product_tools", "Setting up a station for the door damper this arvo, what tooling has to be there?",
     {"all": CDD3_TOOLS}),
    # product_parts
    ("product_parts", "What parts go into a GFL4, all of 'em?", {"ids": GFL4_PARTS}),
    ("product_parts", "Give us the full parts list for the corner carousel, would ya", {"ids": CCR6_PARTS}),
    ("product_parts", "Which parts does the CDD3 damper take?", {"ids": CDD3_PARTS}),
    ("product_parts", "What bits and pieces end up in a PTL8?", {"ids": PTL8_PARTS}),
    # before_after
    ("before_after", "On the GFL4, what's gotta be done right before the cover cap gets snapped on?",
     {"all": ["Fit force adjuster", "Screw mounting plate"], "none": ["Cycle test"]}),
    ("before_after", "Once the stay housing's clamped on the flap lift, which ops come straight after it?",
     {"all": ["Press pivot pins", "Screw mounting plate"], "none": ["Mount gas strut", "Fit force adjuster"]}),
    ("before_after", "Does the gas strut have to be on the GFL4 before the mounting plate gets screwed on?",
     {"yes": False}),
    ("before_after", "Before the rim guards go on the CCR6, what's all the work that has to be finished, "
     "right back to the start?",
     {"all": ["Set centre column", "Press thrust bearing", "Mount lower shelf", "Fit height clamp",
              "Mount upper shelf"], "none": ["Set detent spring", "Rotation test"]}),
    ("before_after", "Can I fit the height clamp on the carousel before the thrust bearing's been pressed?",
     {"yes": True}),
    ("before_after", "What comes directly after the heart cam goes in on the PTL8?",
     {"all": ["Screw rear cover"], "none": ["Fit plunger buffer", "Release test", "Fit compression spring"]}),
    ("before_after", "On the CDD3, what do you do straight after pressing the rod seal in?",
     {"all": ["Fit return spring"], "none": ["Fit rod buffer", "Crimp end cap"]}),
    # times
    ("times", "How long's step 3 take on the GFL4?", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "What's the total time for a whole GFL4 flap lift, start to finish?", {"pattern": r"\b345\b|5\.75"}),
    ("times", "How long does it take to press the thrust bearing on the carousel?", {"pattern": r"\b40\b"}),
    ("times", "All up, how long's a CCR6 take to build?", {"pattern": r"\b300\b|\b5\s*min"}),
    ("times", "How long's it take to fit the heart cam on the PTL8?", {"pattern": r"\b90\b|1\.5\s*min"}),
    ("times", "Reckon you can tell me the total build time for a push-to-open latch?",
     {"pattern": r"\b420\b|\b7\s*min"}),
    ("times", "How long is op 70 on the corner carousel?", {"pattern": r"\b20\b"}),
    # counts
    ("counts", "How many steps are there in the CDD3 damper?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many ops on the GFL4, mate?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different part numbers go into a PTL8?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many tools does the CCR6 need all up?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many rim guards go on each carousel?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many M4 screws does a GFL4 flap lift take?", {"pattern": r"\b4\b|\bfour\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?", using("GFL4", "CCR6", "PTL8")),
    ("products_using", "What jobs need the spring hook?", using("CCR6", "CDD3", "PTL8")),
    ("products_using", "The M4 screws p8144, which products are they used in?", using("GFL4", "CCR6")),
    ("products_using", "Which products need the pin press, reckon?", using("GFL4", "PTL8")),
    ("products_using", "Where's the rubber buffer used, which products?", using("CDD3", "PTL8")),
    ("products_using", "What gets built with the assembly fixture?", using("GFL4", "CDD3")),
    # loose_step
    ("loose_step", "What's the go with the bit where the oil goes into the damper, what tool's that?",
     {"all": ["oil dispenser"]}),
    ("loose_step", "On the flap lift, the bit where the strut gets hooked on, which step number's that?",
     {"pattern": r"\b3\b"}),
    ("loose_step", "What parts go in when the seal gets pressed into the CDD3?", {"ids": ["p8163"]}),
    ("loose_step", "The carousel bit where the top shelf goes on, what tool do I use for that?",
     {"all": ["torque driver"]}),
    ("loose_step", "On the latch, when the spring gets popped in behind the plunger, what's the tool?",
     {"all": ["spring hook"]}),
    ("loose_step", "How long's the bit where the back cover gets screwed down on the PTL8?",
     {"pattern": r"\b60\b|\b1\s*min"}),
    # part_ref
    ("part_ref", "What's p8146 for?", {"all": ["force adjuster"]}),
    ("part_ref", "How many of p8156 go on a carousel?", {"pattern": r"\b6\b|\bsix\b"}),
    ("part_ref", "Which step uses part p8173?", {"all": ["Fit heart cam"]}),
    ("part_ref", "What is p8161, mate?", {"all": ["silicone oil"]}),
    ("part_ref", "How many p8143 do I need for one GFL4?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "How long does it take to crimp the end cap on the CDD3?", {"refuse": True}),
    ("refuse", "What's the total cycle time on the CDD3 damper?", {"refuse": True}),
    ("refuse", "What torque do the M4 screws on the flap lift get done up to?", {"refuse": True}),
    ("refuse", "Who supplies the gas struts for the GFL4?", {"refuse": True}),
    ("refuse", "What's a corner carousel cost us to make, roughly?", {"refuse": True}),
    ("refuse", "How many CCR6s do we knock out in an arvo shift?", {"refuse": True}),
    ("refuse", "What colour's the rubber buffer on the push-to-open latch?", {"refuse": True}),
    ("refuse", "What's the first step on the soft-close hinge SCH2?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
