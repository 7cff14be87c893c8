"""Write questions.jsonl of the blind710 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*want, absent=()):
    """A pattern that needs every product ID in `want` as a whole word, in any order."""
    return {"pattern": "".join(rf"(?=[\s\S]*\b{p}\b)" for p in want), "none": list(absent)}


Q = [
    # first_last
    ("first_last", "what's the very first thing you do when building the ibl7 height lock?", {"all": ["Clamp lock housing"]}),
    ("first_last", "how does the irb3 bracket job finish up?", {"all": ["Load test"]}),
    ("first_last", "LTC6 leg latch - where do I start?", {"all": ["Position latch body"]}),
    ("first_last", "last job on the swivel iron rest SWR9?", {"all": ["Swivel check"]}),
    ("first_last", "on IBL7 what's the final thing done before it's finished", {"all": ["Lock function test"]}),
    ("first_last", "whats the opening op for the iron rest bracket irb3", {"all": ["Load bracket frame"]}),
    # product_tools
    ("product_tools", "what tools do I need for the whole ibl7 lock?",
     {"all": ["housing fixture", "pin press", "spring tweezers", "rivet press", "torque driver", "test rack"]}),
    ("product_tools", "Which tools go into building the SWR9 swivel rest",
     {"all": ["plate fixture", "bushing press", "pad roller", "torque driver", "angle gauge"]}),
    ("product_tools", "list me every tool for the leg latch ltc6 pls",
     {"all": ["assembly fixture", "pawl guide", "spring hook", "rivet press", "push gauge"]}),
    ("product_tools", "I'm on the IRB3 rest bracket today, what equipment will I be using?",
     {"all": ["bracket nest", "spot welder", "shield clip tool", "pad roller", "torque driver", "load gauge"]}),
    ("product_tools", "is a rivet press needed anywhere on the swr9 build?", {"yes": False}),
    # product_parts
    ("product_parts", "what parts go into ibl7?",
     {"ids": ["p17180", "p17182", "p17183", "p17184", "p17185", "p17186", "p17187"]}),
    ("product_parts", "full parts list for IRB3 please",
     {"ids": ["p17180", "p17181", "p17188", "p17189", "p17190", "p17191"]}),
    ("product_parts", "what components does the leg latch ltc6 take",
     {"ids": ["p17186", "p17192", "p17193", "p17194", "p17195"]}),
    ("product_parts", "which bits do I have to pick from the shelf for the swr9 swivel rest?",
     {"ids": ["p17181", "p17196", "p17197", "p17198", "p17199"]}),
    # before_after
    ("before_after", "on ibl7, what has to be done right before the lid plate goes on and gets screwed down?",
     {"all": ["Fit compression spring", "Rivet release lever"], "none": ["Lock function test"]}),
    ("before_after", "in ibl7 once the lever is riveted on, what's left to do after that, all of it?",
     {"all": ["Screw cover plate", "Lock function test"], "none": ["Fit compression spring", "Insert detent pin"]}),
    ("before_after", "for irb3, which step has to be done just before I can put the silicone pads on?",
     {"all": ["Clip heat shield"], "none": ["Spot weld mounting tabs"]}),
    ("before_after", "on the IRB3 bracket, everything that has to happen before the weight test, all the way back to the start?",
     {"all": ["Load bracket frame", "Spot weld mounting tabs", "Clip heat shield", "Press silicone pads", "Screw mounting plate"]}),
    ("before_after", "swr9: what needs doing directly before you can fit the swivel arm",
     {"all": ["Press swivel bushing"], "none": ["Apply silicone pads"]}),
    ("before_after", "SWR9 - once the rest plate is clamped in, which steps can I go to straight away?",
     {"all": ["Press swivel bushing", "Apply silicone pads"], "none": ["Swivel check"]}),
    ("before_after", "on the ltc6 latch, what do I do next after hooking the spring on?",
     {"all": ["Rivet pawl axle"], "none": ["Insert latch pawl"]}),
    # times
    ("times", "how long does step 4 of ibl7 take?", {"pattern": r"\b90\b|1\.5\s*min"}),
    ("times", "if I add up all the step times for the IBL7 height lock, what do I get?",
     {"pattern": r"\b350\b|5\s*min\w*\s*(and\s*)?50"}),
    ("times", "how many seconds is the welding on irb3?", {"pattern": r"\b40\b"}),
    ("times", "if one person did every step of irb3 by themselves, how much time is that in total?",
     {"pattern": r"\b240\b|\b4\s*min"}),
    ("times", "how long does it take to put the swivel arm on for swr9", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "what's the time for op 50 on IRB3?", {"pattern": r"\b50(\.0)?\s*(s\b|sec)"}),
    ("times", "total time for the swivel iron rest, all steps together?", {"pattern": r"\b360\b|\b6\s*min"}),
    # counts
    ("counts", "how many steps are there in ibl7", {"pattern": r"\b(6|six)\b"}),
    ("counts", "number of operations for SWR9?", {"pattern": r"\b(5|five)\b"}),
    ("counts", "how many different tools does the leg latch ltc6 need?", {"pattern": r"\b(5|five)\b"}),
    ("counts", "how many silicone pads go on the irb3 bracket", {"pattern": r"\b(4|four)\b"}),
    ("counts", "how many different part numbers are in the swr9 rest?", {"pattern": r"\b(5|five)\b"}),
    ("counts", "how many screws does the height lock IBL7 take?", {"pattern": r"\b(2|two)\b"}),
    # products_using
    ("products_using", "which products use the torque driver?", products("ibl7", "irb3", "swr9", absent=["ltc6"])),
    ("products_using", "where else is the rivet press used - which products?", products("ibl7", "ltc6", absent=["irb3", "swr9"])),
    ("products_using", "what products have the pad roller in their process", products("irb3", "swr9", absent=["ibl7", "ltc6"])),
    ("products_using", "which products need part p17180", products("ibl7", "irb3", absent=["ltc6", "swr9"])),
    ("products_using", "the silicone pads, which assemblies are they used on?", products("irb3", "swr9", absent=["ibl7", "ltc6"])),
    ("products_using", "p17186 shows up in which products?", products("ibl7", "ltc6", absent=["irb3", "swr9"])),
    # loose_step
    ("loose_step", "on ibl7, which step is the one where the little pin gets pushed into the housing?", {"all": ["Insert detent pin"]}),
    ("loose_step", "what's the step called on the ibl7 lock where you close it up with the lid and the screws", {"all": ["Screw cover plate"]}),
    ("loose_step", "irb3, the bit where the little tabs get welded on - what's that step and what tool is it?",
     {"all": ["Spot weld mounting tabs", "spot welder"]}),
    ("loose_step", "in irb3 which step puts the aluminium cover thing onto the frame?", {"all": ["Clip heat shield"]}),
    ("loose_step", "ltc6, which step has you checking the button springs back properly?", {"all": ["Snap test"]}),
    ("loose_step", "swr9 - what's the step where the rubbery feet go on, and how long does it take?",
     {"all": ["Apply silicone pads"], "pattern": r"\b90\b|1\.5\s*min"}),
    # part_ref
    ("part_ref", "what is p17183?", {"all": ["detent pin"]}),
    ("part_ref", "how many of p17189 go into the irb3?", {"pattern": r"\b(2|two)\b"}),
    ("part_ref", "what's part p17199 used for", {"all": ["arm bolt"]}),
    ("part_ref", "p17194 - which step uses it?", {"all": ["Hook torsion spring"]}),
    ("part_ref", "how many p17181 does the swivel rest swr9 need", {"pattern": r"\b(3|three)\b"}),
    # refuse
    ("refuse", "what torque do the cover plate screws on ibl7 get tightened to?", {"refuse": True}),
    ("refuse", "what does an IRB3 bracket cost to make?", {"refuse": True}),
    ("refuse", "how long does it take to build one ltc6 leg latch?", {"refuse": True}),
    ("refuse", "what colour is the release button on the ltc6 latch?", {"refuse": True}),
    ("refuse", "what weld current do we use for the tabs on irb3?", {"refuse": True}),
    ("refuse", "how long is the snap test on the leg latch?", {"refuse": True}),
    ("refuse", "what is the swivel arm on swr9 made of?", {"refuse": True}),
    ("refuse", "how much weight can the swr9 swivel rest hold before it breaks?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    print(len(Q), "questions")
