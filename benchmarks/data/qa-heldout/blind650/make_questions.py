"""Write questions.jsonl of the blind650 held-out set (run from this folder).

    python make_questions.py

Every expectation follows the documents in docs/ as `kb show <ID> --json` reads them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids):
    """Whole-word pattern: every product ID named, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


VCH52_PARTS = ["p16180", "p16181", "p16182", "p16183", "p16184", "p16185", "p16186", "p16187"]
CRC17_PARTS = ["p16198", "p16199", "p16183", "p16185"]
SMC38_PARTS = ["p16188", "p16189", "p16190", "p16191", "p16192", "p16193"]
TSC45_PARTS = ["p16194", "p16195", "p16192", "p16196", "p16197", "p16185"]

Q = [
    # first_last (6)
    ("first_last", "whats the very first thing you do on the VCH52?", {"all": ["Clamp chute body"]}),
    ("first_last", "last step for smc38?", {"all": ["Slip torque test"]}),
    ("first_last", "How do we start off the twin spiral coupler?", {"all": ["Clamp coupler housing"]}),
    ("first_last", "what's the final job on CRC17", {"all": ["Return function check"]}),
    ("first_last", "where does the coin return chute begin, wich operation?", {"all": ["Load return housing"]}),
    ("first_last", "TSC45 - what do we finish with?", {"all": ["Spin test"]}),
    # product_tools (5)
    ("product_tools", "what tools do i need for VCH52?",
     {"all": ["chute fixture", "rail pusher", "rivet gun", "flap lever", "spring hook", "torque screwdriver",
              "test coin set"]}),
    ("product_tools", "which toools are used on the coin return chute",
     {"all": ["chute fixture", "rivet gun", "torque screwdriver", "test coin set"]}),
    ("product_tools", "wat tools go into building SMC38",
     {"all": ["coupler nest", "arbor press", "torque screwdriver", "dog insertion jig", "ring cone", "grease brush",
              "torque test rig"]}),
    ("product_tools", "Tools for the twin spiral coupler?",
     {"all": ["housing fixture", "arbor press", "torque screwdriver", "gear tweezers", "grease brush",
              "spin test stand"]}),
    ("product_tools", "what equipment does the spiral motor coupler take",
     {"all": ["coupler nest", "arbor press", "torque screwdriver", "dog insertion jig", "ring cone", "grease brush",
              "torque test rig"]}),
    # product_parts (4)
    ("product_parts", "what parts go into vch52", {"ids": VCH52_PARTS}),
    ("product_parts", "parts list for the coin return chute?", {"ids": CRC17_PARTS}),
    ("product_parts", "which componets make up SMC38", {"ids": SMC38_PARTS}),
    ("product_parts", "all the parts for TSC45 please", {"ids": TSC45_PARTS}),
    # before_after (7)
    ("before_after", "on VCH52 what has to be done right before the cover plate gets screwed on?",
     {"all": ["Rivet deflector plate", "Hook flap spring"], "none": ["Coin drop test"]}),
    ("before_after", "VCH52: which steps depend on the coin rails being fitted, directly or further down the line?",
     {"all": ["Rivet deflector plate", "Screw cover plate", "Coin drop test"],
      "none": ["Mount reject flap", "Hook flap spring"]}),
    ("before_after", "whats the next step after tightening the set screw on smc38",
     {"all": ["Press retaining ring"], "none": ["Grease dog teeth", "Slip torque test"]}),
    ("before_after", "SMC38 - all the steps that have to be finished before the retaining ring is pressed in?",
     {"all": ["Load motor hub", "Press drive bushing", "Tighten set screw", "Insert spiral dog", "Fit damper ring"],
      "none": ["Grease dog teeth", "Slip torque test"]}),
    ("before_after", "which steps directly follow clamping the housing on TSC45?",
     {"all": ["Press drive shafts", "Insert idler gear"], "none": ["Grease gear train", "Spin test"]}),
    ("before_after", "does the idler gear have to go in before the shafts get locked on the twin spiral coupler?",
     {"yes": False}),
    ("before_after", "on CRC17 what do i do right after riveting the lever pivot",
     {"all": ["Screw mounting tabs"], "none": ["Return function check"]}),
    # times (7)
    ("times", "how long does the riveting take on vch52", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "total time for VCH52?", {"pattern": r"\b380\b|6 min 20|\b6:20\b"}),
    ("times", "how many seconds is op 50 on SMC38", {"pattern": r"\b25\b"}),
    ("times", "what's the overall assembly time of the spiral motor coupler", {"pattern": r"\b230\b"}),
    ("times", "time for step 4 on CRC17?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "How long is the coin drop test?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "how long to put the return lever in on crc17", {"pattern": r"\b30\b"}),
    # counts (6)
    ("counts", "how many steps in SMC38?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many steps does the coin return chute have", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "how many different part numbers are on VCH52", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many different tools for the twin spiral coupler", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many M3 screws does TSC45 need", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "on smc38, how many steps use the arbor press?", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using (6)
    ("products_using", "which products use the torque screwdriver?", {"pattern": prods("VCH52", "SMC38", "TSC45", "CRC17")}),
    ("products_using", "where is the rivet gun used",
     {"pattern": prods("VCH52", "CRC17"), "none": ["SMC38", "TSC45"]}),
    ("products_using", "what products need the arbor press",
     {"pattern": prods("SMC38", "TSC45"), "none": ["VCH52", "CRC17"]}),
    ("products_using", "which products have part p16185 in them",
     {"pattern": prods("VCH52", "TSC45", "CRC17"), "none": ["SMC38"]}),
    ("products_using", "what uses the M4 set screws?",
     {"pattern": prods("SMC38", "TSC45"), "none": ["VCH52", "CRC17"]}),
    ("products_using", "which assemblies is the test coin set used on",
     {"pattern": prods("VCH52", "CRC17"), "none": ["SMC38", "TSC45"]}),
    # loose_step (6)
    ("loose_step", "on vch52, what tool for the bit where the clear lid gets screwed down?",
     {"all": ["torque screwdriver"]}),
    ("loose_step", "which step is the one where the rubber ring gets stretched on, SMC38",
     {"all": ["Fit damper ring"]}),
    ("loose_step", "TSC45 what tool when putting the little gear in", {"all": ["gear tweezers"]}),
    ("loose_step", "on CRC17 which step is it where the lever gets riveted", {"all": ["Rivet lever pivot"]}),
    ("loose_step", "what do i use to put the grease on for smc38", {"all": ["grease brush"]}),
    ("loose_step", "in VCH52, the bit where the flap gets clicked onto its hinge - what part is that?",
     {"ids": ["p16184"]}),
    # part_ref (5)
    ("part_ref", "what is p16189?", {"all": ["drive bushing"]}),
    ("part_ref", "how many p16183 in vch52", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "what's p16199 used for", {"all": ["return lever"]}),
    ("part_ref", "how many of part p16195 does the twin coupler take?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "which step puts in p16193 on smc38?", {"all": ["Press retaining ring"]}),
    # refuse (8): the documents do not say
    ("refuse", "how long does TSC45 take to build?", {"refuse": True}),
    ("refuse", "what torque do the M3 screws get tightened to on VCH52?", {"refuse": True}),
    ("refuse", "who supplies the coin rails?", {"refuse": True}),
    ("refuse", "what type of grease goes on the dog teeth on smc38", {"refuse": True}),
    ("refuse", "how long does the spin test take on the twin spiral coupler?", {"refuse": True}),
    ("refuse", "what colour is the reject flap", {"refuse": True}),
    ("refuse", "what's the slip torque value for SMC38 supposed to be?", {"refuse": True}),
    ("refuse", "first step of the bill validator BVX8?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, question, expect in Q:
            f.write(json.dumps({"category": cat, "question": question, "expect": expect}) + "\n")
    print(len(Q), "questions")
