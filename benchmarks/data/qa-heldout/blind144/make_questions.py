"""Write questions.jsonl of the blind144 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
P = ["AKP31", "CWX27", "TKQ19", "GLV53"]


def others(*keep):
    return [p for p in P if p not in keep]


Q = [
    # first_last
    ("first_last", "whats the very first thing i do on the armrest pad AKP31?", {"all": ["Place base plate"]}),
    ("first_last", "CWX27 - which operation is the last one before the castor is done?", {"all": ["Spin test"]}),
    ("first_last", "how do I start on the tilt knob tkq19, what op comes first?", {"all": ["Clamp tension rod"]}),
    ("first_last", "and the final operation on glv53, the one that finishes it off?", {"all": ["Leak test"]}),
    ("first_last", "I'm new on the seat height cylinder line. What do I do first?", {"all": ["Clamp outer tube"]}),
    ("first_last", "What do we finish the tilt knob with? I think it's the cap?", {"all": ["Fit knob cap"]}),
    # product_tools
    ("product_tools", "Which tools do I need to build an AKP31 armrest pad?",
     {"all": ["pad fixture", "glue gun", "cover stretcher", "insert press", "torque driver", "rubber mallet", "rail gauge"]}),
    ("product_tools", "what tools should be at the station for the twin castor cwx27",
     {"all": ["press nest", "arbor press", "tread spreader", "grease dispenser", "torque driver", "spin tester"]}),
    ("product_tools", "list every tool for TKQ19 please",
     {"all": ["bench vise", "spring compressor", "assembly tweezers", "arbor press", "knob wrench", "rubber mallet"]}),
    ("product_tools", "What equipment is used to put together the seat height cylinder GLV53?",
     {"all": ["tube fixture", "rod guide", "grease dispenser", "seal press", "gas filling station", "torque driver", "leak tester"]}),
    ("product_tools", "on cwx27 which tool do i use for op 50?", {"all": ["grease dispenser"]}),
    # product_parts
    ("product_parts", "what parts go into the armrest pad AKP31?",
     {"ids": ["p5060", "p5061", "p5062", "p5063", "p5064", "p5065", "p5066"]}),
    ("product_parts", "Which parts do I have to pick for one CWX27 castor?",
     {"ids": ["p5060", "p5070", "p5071", "p5072", "p5073", "p5075", "p5076", "p5077", "p5078"]}),
    ("product_parts", "tkq19 parts list?", {"ids": ["p5080", "p5081", "p5082", "p5083", "p5084", "p5085"]}),
    ("product_parts", "What components does the seat height cylinder need?",
     {"ids": ["p5060", "p5090", "p5091", "p5092", "p5093", "p5094"]}),
    # before_after
    ("before_after", "On AKP31, what has to be done right before the end caps get snapped on?",
     {"all": ["Stretch cover", "Fit slide rail"], "none": ["Final inspection"]}),
    ("before_after", "cwx27: after pressing the bearings in, whats the next step?",
     {"all": ["Insert axle"], "none": ["Fit tread rings", "Load swivel balls", "Spin test"]}),
    ("before_after", "Do I have to insert the piston rod before I press the rod seal in on GLV53?", {"yes": True}),
    ("before_after", "armrest pad: does the foam need to be glued before the end caps go on?", {"yes": True}),
    ("before_after", "On the AKP31, do the threaded inserts have to wait until the foam insert is glued?", {"yes": False}),
    ("before_after", "what must be finished before the fork is mounted on the twin castor?",
     {"all": ["Fit tread rings", "Insert axle", "Load swivel balls"], "none": ["Press stem", "Spin test"]}),
    ("before_after", "tkq19 - I've set the thrust washer, what do I do next?",
     {"all": ["Press brass insert"], "none": ["Fit tension spring", "Fit knob cap"]}),
    # times
    ("times", "how long is step 3 on akp31?", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "What's the total time to build one armrest pad?", {"pattern": r"\b405\b|6\.75 ?min|6 min(utes)? 45"}),
    ("times", "AKP31 - how long does gluing the foam take?", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "all the steps of cwx27 together, how much time is that?", {"pattern": r"\b240\b|\b4(\.0)? ?min"}),
    ("times", "How many seconds is op 30 on the twin castor?", {"pattern": r"\b45\b"}),
    ("times", "tilt knob: how long to press the brass insert in?", {"pattern": r"\b30\b"}),
    ("times", "How long does a whole TKQ19 take to assemble?", {"pattern": r"\b105\b|1\.75 ?min"}),
    # counts
    ("counts", "How many steps are there for the armrest pad?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "cwx27 how many operations in total?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many steps does the tilt knob have", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does GLV53 use?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many distinct tools do I need for the twin castor?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many parts go into one TKQ19?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?",
     {"all": ["AKP31", "CWX27", "GLV53"], "none": ["TKQ19"]}),
    ("products_using", "what do we build with the arbor press?", {"all": ["CWX27", "TKQ19"], "none": others("CWX27", "TKQ19")}),
    ("products_using", "is the rubber mallet needed on more than one product? which ones?",
     {"all": ["AKP31", "TKQ19"], "none": others("AKP31", "TKQ19")}),
    ("products_using", "Which products need the grease dispenser?", {"all": ["CWX27", "GLV53"], "none": others("CWX27", "GLV53")}),
    ("products_using", "the M6 hex screws p5060, which products take them?",
     {"all": ["AKP31", "CWX27", "GLV53"], "none": ["TKQ19"]}),
    ("products_using", "which product needs the spin tester?", {"all": ["CWX27"], "none": others("CWX27")}),
    # loose_step
    ("loose_step", "on GLV53 which step is the bit where the seal gets pushed into the tube mouth?",
     {"all": ["Press in rod seal"]}),
    ("loose_step", "armrest pad, what tool is used where the cover gets pulled over the foam?", {"all": ["cover stretcher"]}),
    ("loose_step", "cwx27, the part where the rubber tyres get stretched onto the hub, how long is that?",
     {"pattern": r"\b45\b"}),
    ("loose_step", "on the tilt knob, when you screw the knob onto the rod, what tool is that?", {"all": ["knob wrench"]}),
    ("loose_step", "AKP31 the step where the rail gets screwed on underneath - how many screws?",
     {"pattern": r"\b4\b|\bfour\b"}),
    ("loose_step", "twin castor, the greasing step - what do I put in there?", {"all": ["steel balls"]}),
    # part_ref
    ("part_ref", "what is p5064 for?", {"all": ["threaded insert"]}),
    ("part_ref", "how many of p5075 do I need for one castor?", {"pattern": r"\b12\b|\btwelve\b"}),
    ("part_ref", "Which step uses p5084?", {"all": ["Press brass insert"]}),
    ("part_ref", "what is part p5093?", {"all": ["release valve"]}),
    ("part_ref", "how many p5060 go into one AKP31?", {"pattern": r"\b4\b|\bfour\b"}),
    # refuse
    ("refuse", "How long does the leak test take on GLV53?", {"refuse": True}),
    ("refuse", "what torque do I set for the slide rail screws on the armrest pad?", {"refuse": True}),
    ("refuse", "What colour is the PU cover on AKP31?", {"refuse": True}),
    ("refuse", "how much nitrogen pressure do I charge the seat height cylinder to?", {"refuse": True}),
    ("refuse", "whats the total assembly time for glv53?", {"refuse": True}),
    ("refuse", "Who supplies the ball bearings for the twin castor?", {"refuse": True}),
    ("refuse", "which type of grease goes on the rod seal, is it silicone?", {"refuse": True}),
    ("refuse", "how many castors go on one chair base?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
