"""Write questions.jsonl of the blind312 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` reads them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids):
    """Whole-word pattern: every product ID named, in any order, across lines."""
    return "^" + "".join(rf"(?=[\s\S]*\b{i}\b)" for i in ids)


RPF2_TOOLS = ["focuser fixture", "bearing press", "drawtube gauge", "hex key set", "torque driver",
              "strap wrench", "travel test rig"]
DVS8_TOOLS = ["clamp vise", "jaw guide", "spring hook", "bearing press", "torque driver", "hex key set",
              "label applicator", "pull tester"]
DSF5_TOOLS = ["focuser fixture", "grease brush", "hex key set", "strap wrench", "travel test rig"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building an RPF2?", {"all": ["Mount focuser body"]}),
    ("first_last", "Which op closes out the DVS8 routing?", {"all": ["Clamp function test"]}),
    ("first_last", "DSF5 - what operation is done last?", {"all": ["Focus travel check"]}),
    ("first_last", "Where does assembly of the dovetail saddle clamp begin?", {"all": ["Load clamp body"]}),
    ("first_last", "final operation on the rack-and-pinion focuser?", {"all": ["Travel test"]}),
    ("first_last", "On the dual-speed focuser, which step do you start with?", {"all": ["Mount focuser housing"]}),
    # product_tools
    ("product_tools", "List every tool needed to build RPF2.", {"all": RPF2_TOOLS}),
    ("product_tools", "What tooling does the DVS8 line need across all of its ops?", {"all": DVS8_TOOLS}),
    ("product_tools", "which tools get used putting a DSF5 together", {"all": DSF5_TOOLS}),
    ("product_tools", "Which tool do I pick up for op 30 on DVS8?", {"all": ["spring hook"]}),
    ("product_tools", "On DSF5, what do you use to put the eyepiece adapter on?", {"all": ["strap wrench"]}),
    # product_parts
    ("product_parts", "Give me the complete parts list for RPF2 with part numbers.",
     {"ids": ["p10540", "p10541", "p10542", "p10543", "p10544", "p10545", "p10546", "p10547"]}),
    ("product_parts", "Which part numbers go into a DVS8 clamp?",
     {"ids": ["p10550", "p10551", "p10552", "p10553", "p10554", "p10546", "p10555", "p10556"]}),
    ("product_parts", "every part the DSF5 consumes?",
     {"ids": ["p10557", "p10558", "p10559", "p10548", "p10546", "p10549"]}),
    ("product_parts", "Which parts are fitted in step 5 of RPF2?", {"ids": ["p10545", "p10546"]}),
    # before_after
    ("before_after", "On RPF2, what has to be done, directly or indirectly, before the tension screw can be adjusted?",
     {"all": ["Mount focuser body", "Press pinion bushings", "Insert drawtube", "Fit pinion shaft"],
      "none": ["Attach compression ring", "Travel test"]}),
    ("before_after", "RPF2: which step immediately follows Fit pinion shaft?",
     {"all": ["Adjust tension screw"], "none": ["Mount focuser body"]}),
    ("before_after", "For RPF2, does the drawtube have to be inserted before the pinion shaft is fitted?", {"yes": False}),
    ("before_after", "DVS8: list all the ops that come after pressing the locating pins, right through to the end.",
     {"all": ["Thread clamp knob", "Fit safety screw", "Apply scale label", "Clamp function test"],
      "none": ["Load clamp body", "Insert clamp jaw", "Fit jaw springs"]}),
    ("before_after", "What are the immediate predecessors of op 50 on DVS8?",
     {"all": ["Fit jaw springs", "Press locating pins"], "none": ["Fit safety screw", "Apply scale label"]}),
    ("before_after", "DSF5: everything that has to happen before the fine focus knob goes on?",
     {"all": ["Mount focuser housing", "Grease shaft bore", "Insert reduction unit"],
      "none": ["Attach eyepiece adapter", "Focus travel check"]}),
    ("before_after", "On the dual-speed focuser, which operations follow greasing the shaft bore?",
     {"all": ["Insert reduction unit", "Fit fine focus knob", "Attach eyepiece adapter", "Focus travel check"],
      "none": ["Mount focuser housing"]}),
    # times
    ("times", "How long does step 2 on RPF2 take?", {"pattern": r"\b90\b|\b1[.,]5 ?min"}),
    ("times", "What's the standard time for the RPF2 travel test?", {"pattern": r"\b180\b|\b3 ?min"}),
    ("times", "Total assembly time for one RPF2?", {"pattern": r"\b540\b|\b9 ?min"}),
    ("times", "how many seconds is op 50 on the DVS8", {"pattern": r"\b60\b"}),
    ("times", "DVS8 - time allowed to apply the scale label?", {"pattern": r"\b15\b"}),
    ("times", "What's the total work content of DVS8, in seconds?", {"pattern": r"\b320\b"}),
    ("times", "On the rack-and-pinion focuser, how long does fitting the pinion shaft take?",
     {"pattern": r"\b120\b|\b2 ?min"}),
    # counts
    ("counts", "How many steps does RPF2 have?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Number of operations in the DVS8 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "DSF5 — how many assembly steps in total?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does the DVS8 clamp need?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many distinct part numbers appear in the DSF5 instruction?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many different tools are used across the DSF5 build", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using
    ("products_using", "Which products use the bearing press?", {"pattern": both("RPF2", "DVS8"), "none": ["DSF5"]}),
    ("products_using", "Where is the strap wrench needed - which products?", {"pattern": both("RPF2", "DSF5"), "none": ["DVS8"]}),
    ("products_using", "Which products take part p10546?", {"pattern": both("RPF2", "DVS8", "DSF5")}),
    ("products_using", "Which assemblies go through the travel test rig?", {"pattern": both("RPF2", "DSF5"), "none": ["DVS8"]}),
    ("products_using", "What products is the focuser fixture used for?", {"pattern": both("RPF2", "DSF5"), "none": ["DVS8"]}),
    ("products_using", "Is the hex key set used on more than one product? Which ones?", {"pattern": both("RPF2", "DVS8", "DSF5")}),
    # loose_step
    ("loose_step", "On DSF5, which step is the one where the lubricant goes into the bore?", {"all": ["Grease shaft bore"]}),
    ("loose_step", "RPF2: what's the operation where the knobs end up on the shaft?", {"all": ["Fit pinion shaft"]}),
    ("loose_step", "In the DVS8 routing, which op puts the springs in behind the jaw?", {"all": ["Fit jaw springs"]}),
    ("loose_step", "On the saddle clamp, where do we check it actually holds, and with what tool?",
     {"all": ["Clamp function test", "pull tester"]}),
    ("loose_step", "RPF2, the bit where the brass ring gets screwed on the end of the tube: which tool is that?",
     {"all": ["strap wrench"]}),
    ("loose_step", "DVS8: how long is the job of pressing the dowels into the base?", {"pattern": r"\b35\b"}),
    # part_ref
    ("part_ref", "What is p10553 used for?", {"all": ["dowel pin"]}),
    ("part_ref", "How many of p10544 go into one RPF2?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which step installs p10549?", {"all": ["Attach eyepiece adapter"]}),
    ("part_ref", "what is part p10558", {"all": ["grease"]}),
    ("part_ref", "How many p10552 does a DVS8 need, and in which op?", {"all": ["Fit jaw springs"], "pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "What torque is the tension screw on RPF2 tightened to?", {"refuse": True}),
    ("refuse", "What viscosity is the grease used on the DSF5?", {"refuse": True}),
    ("refuse", "What holding force does the DVS8 have to reach in its function test?", {"refuse": True}),
    ("refuse", "How long does the focus travel check on DSF5 take?", {"refuse": True}),
    ("refuse", "Who supplies the pinion bushings for RPF2?", {"refuse": True}),
    ("refuse", "What material is the DVS8 clamp body made of?", {"refuse": True}),
    ("refuse", "What's the backlash tolerance for the DSF5 fine focus knob?", {"refuse": True}),
    ("refuse", "How much does it cost to build one DVS8?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
