"""Write questions.jsonl of the blind99 held-out set (run from this folder).

Every expectation follows the committed documents as `kb show <ID> --json` prints them
(times in seconds as stored). Products are matched as whole words.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


FHX4_TOOLS = ["soft-jaw vise", "bearing press", "grease brush", "pawl tweezers", "alignment arbor",
              "seal driver", "dial indicator"]
JKW2_TOOLS = ["press nest", "bearing press", "bushing punch", "deburring tool", "cap pliers", "torque wrench",
              "spin test arbor"]
DPS6_TOOLS = ["post fixture", "cartridge inserter", "bushing driver", "torque wrench", "cable crimper",
              "stroke test rig"]
BBK7_TOOLS = ["soft-jaw vise", "grease brush", "bearing press", "alignment arbor", "seal driver", "torque wrench",
              "dial indicator"]
FHX4_PARTS = ["p8601", "p8602", "p8603", "p8604", "p8605", "p8606", "p8607"]
JKW2_PARTS = ["p8621", "p8622", "p8623", "p8624", "p8625", "p8626", "p8627"]
DPS6_PARTS = ["p8641", "p8642", "p8643", "p8644", "p8645", "p8627", "p8646", "p8647", "p8648", "p8649"]
BBK7_PARTS = ["p8661", "p8603", "p8602", "p8662", "p8663", "p8664"]

Q = [
    # first_last
    ("first_last", "whats the very first thing you do on the FHX4 freehub?", {"all": ["Clamp freehub shell"]}),
    ("first_last", "FHX4 - what does the routing finish with?", {"all": ["Spin check"]}),
    ("first_last", "where do I start on a jockey wheel JKW2", {"all": ["Load wheel blank"]}),
    ("first_last", "Last op on the jkw2 before it goes in the bin?", {"all": ["Spin test"]}),
    ("first_last", "dropper post DPS6, which operation comes first?", {"all": ["Clamp lower tube"]}),
    ("first_last", "what's the final step when building the bottom bracket cartridge", {"all": ["Check rotation"]}),
    # product_tools
    ("product_tools", "What tools do I need to build the FHX4 freehub body?", {"all": FHX4_TOOLS}),
    ("product_tools", "tool list for jkw2 pls", {"all": JKW2_TOOLS}),
    ("product_tools", "Which tools have to be at the bench for the dropper seatpost?", {"all": DPS6_TOOLS}),
    ("product_tools", "what do i need tool-wise for a BBK7 bottom braket", {"all": BBK7_TOOLS}),
    ("product_tools", "do I need a torque wrench anywhere on the FHX4?", {"yes": False}),
    # product_parts
    ("product_parts", "What parts go into one FHX4?", {"ids": FHX4_PARTS}),
    ("product_parts", "parts list for the jockey wheel?", {"ids": JKW2_PARTS}),
    ("product_parts", "which parts does the DPS6 post take, all of them", {"ids": DPS6_PARTS}),
    ("product_parts", "Everything I have to pull from stores for one BBK7?", {"ids": BBK7_PARTS}),
    # before_after
    ("before_after", "On the FHX4, what has to be done right before the end cap seal goes on?",
     {"all": ["Fit pawls and springs", "Insert axle sleeve"], "none": ["Spin check"]}),
    ("before_after", "freehub body: what comes after greasing the pawl seats?",
     {"all": ["Fit pawls and springs"],
      "none": ["Press drive-side bearing", "Press non-drive bearing", "Insert axle sleeve"]}),
    ("before_after", "jkw2 - which steps all have to be finished before I can fit the dust caps? not just the one right before",
     {"all": ["Load wheel blank", "Press bearing", "Insert bushing", "Deburr teeth"],
      "none": ["Mount pivot bolt", "Spin test"]}),
    ("before_after", "on the jockey wheel can the teeth get deburred before the bearing is pressed in?", {"yes": True}),
    ("before_after", "DPS6: does the saddle clamp have to be mounted before the actuator cable gets connected?",
     {"yes": False}),
    ("before_after", "what needs doing before the stanchion can go in on the dropper seatpost?",
     {"all": ["Clamp lower tube", "Install cartridge", "Fit keyed bushings"],
      "none": ["Fit seal head", "Mount saddle clamp", "Connect actuator cable", "Stroke test"]}),
    ("before_after", "BBK7, once the spindle is in what's the next step?",
     {"all": ["Fit dust seals"], "none": ["Press non-drive bearing", "Grease bores", "Mount sleeve"]}),
    # times
    ("times", "how long does fitting the pawls and springs take on the FHX4?", {"pattern": r"\b75\b"}),
    ("times", "FHX4 freehub, what do all the step times add up to?", {"pattern": r"\b335\b|\b5:35\b"}),
    ("times", "How long is op 60 on the freehub body?", {"pattern": r"\b25\b"}),
    ("times", "time for step 4 of the jockey wheel?", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "total work content on the JKW2, every step added together?", {"pattern": r"\b305\b|\b5:05\b"}),
    ("times", "how long does step 6 take on the dropper post", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "whats the total time of all steps for DPS6", {"pattern": r"\b690\b|11\.5 ?min"}),
    # counts
    ("counts", "how many steps in the FHX4 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does the jockey wheel need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "number of operations for the bottom bracket cartridge?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many different part numbers are on the DPS6?", {"pattern": r"\b10\b|\bten\b"}),
    ("counts", "How many different tools for the dropper seatpost?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many pieces in total go into one JKW2, counting each dust cap?", {"pattern": r"\b8\b|\beight\b"}),
    # products_using
    ("products_using", "which products use the bearing press?",
     {"pattern": products("FHX4", "JKW2", "BBK7"), "none": ["DPS6"]}),
    ("products_using", "what do we build that needs a torque wrench?",
     {"pattern": products("JKW2", "DPS6", "BBK7"), "none": ["FHX4"]}),
    ("products_using", "p8602, which products is that in?",
     {"pattern": products("FHX4", "BBK7"), "none": ["JKW2", "DPS6"]}),
    ("products_using", "Which builds use threadlocker?",
     {"pattern": products("JKW2", "DPS6"), "none": ["FHX4", "BBK7"]}),
    ("products_using", "what products is the dial indicator used on",
     {"pattern": products("FHX4", "BBK7"), "none": ["JKW2", "DPS6"]}),
    ("products_using", "which products take bearing grease?",
     {"pattern": products("FHX4", "BBK7"), "none": ["JKW2", "DPS6"]}),
    # loose_step
    ("loose_step", "jockey wheel: the bit where you clean the flash off the teeth, what tool is that?",
     {"all": ["deburring tool"]}),
    ("loose_step", "on the freehub, when the little pawls and their springs go in, what parts do I grab?",
     {"ids": ["p8604", "p8605"]}),
    ("loose_step", "DPS6 - the step where the cable gets hooked up to the cartridge, which tool?",
     {"all": ["cable crimper"]}),
    ("loose_step", "bbk7: when the seals go over the ends of the spindle, what tool do I use?",
     {"all": ["seal driver"]}),
    ("loose_step", "FHX4, the step where the labyrinth seal gets pressed on - how long is it?",
     {"pattern": r"\b35\b"}),
    ("loose_step", "what tool and parts do I need for the bit where the seal head gets screwed onto the lower tube on the dropper?",
     {"all": ["torque wrench"], "ids": ["p8645", "p8627"]}),
    # part_ref
    ("part_ref", "what is p8605 for?", {"all": ["pawl spring"]}),
    ("part_ref", "how many p8643 go in a dropper post?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "how many of p8602 does one FHX4 freehub take altogether?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p8663 - what is it and where does it go?", {"all": ["dust seal"], "pattern": r"\bBBK7\b"}),
    ("part_ref", "which step uses p8626?", {"all": ["Mount pivot bolt"]}),
    # refuse
    ("refuse", "What torque do the retaining rings on the BBK7 get tightened to?", {"refuse": True}),
    ("refuse", "how long does pressing the bearings take on the bottom bracket cartridge?", {"refuse": True}),
    ("refuse", "who supplies the pawls for the freehub body?", {"refuse": True}),
    ("refuse", "how much travel does the DPS6 dropper have?", {"refuse": True}),
    ("refuse", "what colour is the jockey wheel supposed to be", {"refuse": True}),
    ("refuse", "What's step 9 on the jockey wheel?", {"refuse": True}),
    ("refuse", "which tools do I need to put a crankset together?", {"refuse": True}),
    ("refuse", "how many teeth does the JKW2 pulley wheel have?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
