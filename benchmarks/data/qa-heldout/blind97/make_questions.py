"""Write questions.jsonl of the blind97 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids):
    """Whole-word pattern that needs every product ID somewhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


ALL = ["BCP6", "TLA3", "KHL9", "HMD5"]


def others(*ids):
    return [p for p in ALL if p not in ids]


Q = [
    # first_last
    ("first_last", "ok so on the BCP6 coupling, what's the very first thing I do?",
     {"all": ["Mount coupling hub"]}),
    ("first_last", "what's the last job on the toaster lever TLA3 before it leaves my bench?",
     {"all": ["Lever cycle test"]}),
    ("first_last", "starting on the kettle lid hinge today, where do I begin?",
     {"all": ["Clamp lid frame"]}),
    ("first_last", "hmd5 - which step wraps it up at the end?",
     {"all": ["Beater eject test"]}),
    ("first_last", "What do I finish the blender coupling off with?",
     {"all": ["Spin test"]}),
    ("first_last", "first op on the hand mixer drive?",
     {"all": ["Place gear housing"]}),
    # product_tools
    ("product_tools", "what tools do I need to have at hand for BCP6?",
     {"all": ["locating fixture", "arbor press", "cushion pliers", "assembly tweezers", "grease dispenser",
              "torque driver", "run-out gauge"]}),
    ("product_tools", "Which tools go into building the KHL9 hinge? all of them please",
     {"all": ["lid fixture", "arbor press", "seal roller", "pin pusher", "spring hook", "assembly tweezers",
              "torque driver", "opening gauge"]}),
    ("product_tools", "I'm setting up the station for the hand mixer, what tools should be laid out?",
     {"all": ["drive fixture", "arbor press", "shaft guide", "gear tweezers", "grease dispenser", "socket press",
              "torque driver", "test motor"]}),
    ("product_tools", "can you list every tool I'll use on the toaster lever",
     {"all": ["carriage fixture", "rod pusher", "spring hook", "torque driver", "snap fixture", "knob press",
              "feeler gauge", "cycle tester"]}),
    ("product_tools", "on KHL9 when I push the hinge pin through, what do I use for that?",
     {"all": ["pin pusher"]}),
    # product_parts
    ("product_parts", "what parts go into BCP6?",
     {"ids": ["p8501", "p8502", "p8503", "p8504", "p8505", "p8506", "p8590", "p8591"]}),
    ("product_parts", "give me the full parts list for the toaster lever",
     {"ids": ["p8511", "p8512", "p8513", "p8514", "p8515", "p8516", "p8517", "p8518", "p8590"]}),
    ("product_parts", "which parts do I need to pull from stores for the kettle lid hinge KHL9?",
     {"ids": ["p8521", "p8522", "p8523", "p8524", "p8525", "p8526", "p8527", "p8528", "p8529", "p8530"]}),
    ("product_parts", "what gets built into HMD5? part numbers if you have them",
     {"ids": ["p8531", "p8532", "p8533", "p8534", "p8535", "p8536", "p8590", "p8591"]}),
    # before_after
    ("before_after", "what do I have to have done before I press the coupling onto the motor shaft on BCP6?",
     {"all": ["Insert drive dogs", "Grease spline"], "none": ["Fasten retaining washer", "Spin test"]}),
    ("before_after", "I've just greased the spline on the blender coupling, what comes right after that?",
     {"all": ["Press onto motor shaft"], "none": ["Insert drive dogs", "Fit rubber cushion"]}),
    ("before_after", "do I have to press the drive pin in before the drive dogs go into BCP6?",
     {"yes": False}),
    ("before_after", "on the toaster lever, before I set the latch gap what has to be finished?",
     {"all": ["Hook return spring", "Screw latch magnet", "Push on lever knob"], "none": ["Lever cycle test"]}),
    ("before_after", "TLA3: which step is waiting on me screwing the latch magnet on?",
     {"all": ["Adjust latch gap"], "none": ["Clip lever arm", "Hook return spring", "Lever cycle test"]}),
    ("before_after", "does the hinge pin need to be in already before I screw the cover plate onto the kettle hinge?",
     {"yes": True}),
    ("before_after", "after I've pushed the beater sockets on the hand mixer, what do I do next?",
     {"all": ["Screw gear cover"], "none": ["Grease gear train", "Mount worm gears"]}),
    # times
    ("times", "how long is step 4 on BCP6 supposed to take?",
     {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "how long does the whole blender coupling take if you add every step up?",
     {"pattern": r"\b375\b|6\.25 ?min|6 ?min\w* (and )?15"}),
    ("times", "how much time do I get for hooking the return spring on TLA3?",
     {"pattern": r"\b25\b"}),
    ("times", "total build time for the toaster lever?",
     {"pattern": r"\b265\b|4 ?min\w* (and )?25"}),
    ("times", "how long should greasing the gears take me on the hand mixer",
     {"pattern": r"\b45\b"}),
    ("times", "HMD5 start to finish, how many seconds all in?",
     {"pattern": r"\b420\b"}),
    ("times", "whats the time for putting the gear cover on and screwing it down, hmd5?",
     {"pattern": r"\b90\b|1\.5 ?min"}),
    # counts
    ("counts", "how many steps are there on the toaster lever?",
     {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "KHL9 - how many operations in total?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many screws do I drive into the hand mixer gear cover?",
     {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "how many different tools does the blender coupling need?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many different part numbers are on the kettle lid hinge?",
     {"pattern": r"\b10\b|\bten\b"}),
    ("counts", "number of distinct tools for TLA3?",
     {"pattern": r"\b8\b|\beight\b"}),
    # products_using
    ("products_using", "which products use the torque driver?",
     {"pattern": prods("BCP6", "TLA3", "KHL9", "HMD5")}),
    ("products_using", "which products is the arbor press used on?",
     {"pattern": prods("BCP6", "KHL9", "HMD5"), "none": others("BCP6", "KHL9", "HMD5")}),
    ("products_using", "which of our products need the spring hook?",
     {"pattern": prods("TLA3", "KHL9"), "none": others("TLA3", "KHL9")}),
    ("products_using", "which products take the M3 screws p8590?",
     {"pattern": prods("BCP6", "TLA3", "HMD5"), "none": others("BCP6", "TLA3", "HMD5")}),
    ("products_using", "the food-grade grease - which products does it go into?",
     {"pattern": prods("BCP6", "HMD5"), "none": others("BCP6", "HMD5")}),
    ("products_using", "where do we use the assembly tweezers? which products",
     {"pattern": prods("BCP6", "KHL9"), "none": others("BCP6", "KHL9")}),
    # loose_step
    ("loose_step", "on the blender coupling, which step is the one where I stretch the rubber ring over the hub?",
     {"pattern": r"Fit rubber cushion|step 3\b"}),
    ("loose_step", "when I thread the carriage onto the rod on the toaster lever, what tool do I use?",
     {"all": ["carriage fixture"]}),
    ("loose_step", "the bit where the silicone seal gets rolled into the groove on KHL9 - what tool is that?",
     {"all": ["seal roller"]}),
    ("loose_step", "when I'm putting the two worm gears on their studs in HMD5, what's the part number?",
     {"ids": ["p8534"]}),
    ("loose_step", "on BCP6 the check where I spin it at 1000 rpm, what do I measure with?",
     {"all": ["run-out gauge"]}),
    ("loose_step", "TLA3, when I clip the arm onto the carriage tab, which step number is that?",
     {"pattern": r"\b6\b"}),
    # part_ref
    ("part_ref", "what is p8524 for?", {"all": ["hinge pin"]}),
    ("part_ref", "how many of p8504 go in?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "what's p8515?", {"all": ["latch electromagnet"]}),
    ("part_ref", "which step uses p8535?", {"all": ["Fit beater sockets"]}),
    ("part_ref", "how many p8530 screws go into the hinge?", {"pattern": r"\b3\b|\bthree\b"}),
    # refuse
    ("refuse", "how long does it take to build the KHL9 kettle hinge?", {"refuse": True}),
    ("refuse", "what torque do I set the driver to for the retaining washer screws on BCP6?", {"refuse": True}),
    ("refuse", "which brand of grease goes into the hand mixer?", {"refuse": True}),
    ("refuse", "what's the spring rate on the toaster lever return spring?", {"refuse": True}),
    ("refuse", "how many toaster levers does line 4 make per shift?", {"refuse": True}),
    ("refuse", "what glue do I use to hold the kettle lid seal in?", {"refuse": True}),
    ("refuse", "what speed do I run the hand mixer at during the eject test?", {"refuse": True}),
    ("refuse", "what's the first step on the juicer cone JCX4?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
