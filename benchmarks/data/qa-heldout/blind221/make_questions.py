"""Write questions.jsonl of the blind221 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(yes, no=()):
    """Whole-word pattern: every product in yes named; none in no."""
    pat = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in yes)
    return {"pattern": pat, "none": list(no)}


HCL8_TOOLS = ["column fixture", "spindle wrench", "grease gun", "arbor press", "torque driver",
              "cable clip pliers", "column test stand"]
KTS5_TOOLS = ["rail jig", "grease gun", "rivet press", "carriage insertion tool", "torque driver",
              "cordless screwdriver", "force gauge"]
SDS2_TOOLS = ["seat fixture", "rivet press", "arbor press", "grease gun", "lever pliers", "force gauge"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building the desk height column HCL8?",
     {"all": ["Clamp outer tube"]}),
    ("first_last", "Which operation closes out the KTS5 keyboard tray?", {"all": ["Slide check"]}),
    ("first_last", "Last step on SDS2?", {"all": ["Depth function check"]}),
    ("first_last", "how does the flip-top hinge FTH6 job start", {"all": ["Clamp hinge base"]}),
    ("first_last", "On the keyboard tray slide, which op do we begin with?", {"all": ["Load rail frame"]}),
    ("first_last", "What is the final operation on the height column before it leaves the cell?",
     {"all": ["Stroke test"]}),
    # product_tools
    ("product_tools", "What tools do I need to stage at the station for the HCL8 column?", {"all": HCL8_TOOLS}),
    ("product_tools", "list every tool used on the keyboard tray slide KTS5", {"all": KTS5_TOOLS}),
    ("product_tools", "Which tooling does the seat depth slider build call for?", {"all": SDS2_TOOLS}),
    ("product_tools", "Tools for FTH6, please.",
     {"all": ["hinge fixture", "rivet press", "detent gauge", "torque driver", "flip test rig"]}),
    ("product_tools", "Does the seat depth slider need a torque driver anywhere?", {"yes": False}),
    # product_parts
    ("product_parts", "Give me the full parts list for HCL8 with part numbers.",
     {"ids": ["p7180", "p7181", "p7182", "p7183", "p7184", "p7185", "p7186"]}),
    ("product_parts", "Which part numbers go into the keyboard tray slide?",
     {"ids": ["p7187", "p7188", "p7182", "p7189", "p7190", "p7191", "p7192", "p7186", "p7193", "p7194"]}),
    ("product_parts", "what parts does one seat depth slider consume",
     {"ids": ["p7195", "p7196", "p7190", "p7183", "p7182", "p7197"]}),
    ("product_parts", "Bill of material for the flip-top table hinge?", {"ids": ["p7198", "p7199", "p7190", "p7194"]}),
    # before_after
    ("before_after", "Which steps feed directly into putting the middle tube in on HCL8?",
     {"all": ["Grease spindle", "Press slide pads"], "none": ["Mount gear motor", "Route motor cable", "Stroke test"]}),
    ("before_after", "Does pressing the slide pads on the height column have to wait until the spindle is installed?",
     {"yes": False}),
    ("before_after", "What comes right after op 50 on the keyboard tray slide?",
     {"all": ["Screw end stops"], "none": ["Fix keyboard plate", "Slide check"]}),
    ("before_after", "On KTS5, everything that has to be done before the tray carriage goes in - all of it, not just the last op",
     {"all": ["Load rail frame", "Insert ball cages", "Grease ball tracks", "Rivet tilt bracket"],
      "none": ["Screw end stops", "Fix keyboard plate", "Slide check"]}),
    ("before_after", "On SDS2, which steps have to be complete before the depth function check can start?",
     {"all": ["Press slide pads", "Grease rails", "Fit release lever"]}),
    ("before_after", "Which SDS2 steps wait directly on the slider rails being riveted?",
     {"all": ["Press slide pads", "Grease rails"], "none": ["Fit release lever", "Fix seat plate", "Depth function check"]}),
    ("before_after", "flip-top hinge: what's done immediately before the mounting screws get started?",
     {"all": ["Set lock detent"], "none": ["Flip test", "Clamp hinge base"]}),
    # times
    ("times", "How long does mounting the gear motor take on HCL8?", {"pattern": r"\b90\b|1\.5\s*min"}),
    ("times", "Total build time for one desk height column?",
     {"pattern": r"\b430\b|7\s*min\w*\s*(and\s*)?10\s*s"}),
    ("times", "What's the standard time for op 40 on the keyboard tray?", {"pattern": r"\b35\b"}),
    ("times", "Add up all the op times for KTS5 for me", {"pattern": r"\b295\b|4\s*min\w*\s*(and\s*)?55\s*s"}),
    ("times", "How much time is allowed for setting the lock detent on the flip-top hinge?",
     {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "FTH6 start to finish, how many seconds of work?", {"pattern": r"\b235\b"}),
    ("times", "Time for step 2 of the HCL8 routing?", {"pattern": r"\b45\b"}),
    # counts
    ("counts", "How many steps are in the HCL8 routing?", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "Number of operations on the keyboard tray routing sheet?", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "SDS2 - how many steps in total?", {"pattern": r"\b(6|six)\b"}),
    ("counts", "How many different tools does the flip-top hinge need?", {"pattern": r"\b(5|five)\b"}),
    ("counts", "How many different part numbers are on the seat depth slider?", {"pattern": r"\b(6|six)\b"}),
    ("counts", "How many rivets does one seat depth slider take?", {"pattern": r"\b(4|four)\b"}),
    # products_using
    ("products_using", "Which products use the rivet press?", prods(["KTS5", "SDS2", "FTH6"], ["HCL8"])),
    ("products_using", "where is the torque driver used", prods(["HCL8", "KTS5", "FTH6"], ["SDS2"])),
    ("products_using", "What products call for the grease gun?", prods(["HCL8", "KTS5", "SDS2"], ["FTH6"])),
    ("products_using", "which assemblies is the force gauge needed for?", prods(["KTS5", "SDS2"], ["HCL8", "FTH6"])),
    ("products_using", "Is the arbor press used on more than one product? Which ones?",
     prods(["HCL8", "SDS2"], ["KTS5", "FTH6"])),
    ("products_using", "Which of our products take the M5 screws?", prods(["KTS5", "FTH6"], ["HCL8", "SDS2"])),
    # loose_step
    ("loose_step", "On the height column, which step is the one where the motor wire gets clipped in?",
     {"all": ["Route motor cable"]}),
    ("loose_step", "KTS5: the op where we shove the carriage into the rails - what's it called?",
     {"all": ["Insert tray carriage"]}),
    ("loose_step", "What tool is used for the bit where the pads get pushed into the seat rails?",
     {"all": ["arbor press"]}),
    ("loose_step", "Which parts go in at the step where the flip arm gets riveted on?", {"ids": ["p7199", "p7190"]}),
    ("loose_step", "On the keyboard tray, which op is the one where the rails get lubed?",
     {"all": ["Grease ball tracks"]}),
    ("loose_step", "How long is the part of the HCL8 job where the column gets run up and down?",
     {"pattern": r"\b120\b|\b2\s*min"}),
    # part_ref
    ("part_ref", "what is p7185?", {"all": ["gear motor"]}),
    ("part_ref", "How many of p7183 go into one HCL8?", {"pattern": r"\b(4|four)\b"}),
    ("part_ref", "Which products is part p7190 used in?", prods(["KTS5", "SDS2", "FTH6"], ["HCL8"])),
    ("part_ref", "p7194 - what is it, and how many per flip-top hinge?",
     {"all": ["M5 screw"], "pattern": r"\b(3|three)\b"}),
    ("part_ref", "At which step on the keyboard tray does p7191 get fitted?", {"all": ["Insert tray carriage"]}),
    # refuse
    ("refuse", "Who supplies the gear motor for the height column?", {"refuse": True}),
    ("refuse", "What torque should the end stop screws on the keyboard tray be tightened to?", {"refuse": True}),
    ("refuse", "How long does greasing the rails take on the seat depth slider?", {"refuse": True}),
    ("refuse", "What's the first operation on the chair tilt lock CTL9?", {"refuse": True}),
    ("refuse", "How much does a finished desk height column weigh?", {"refuse": True}),
    ("refuse", "What colour is the keyboard plate on KTS5?", {"refuse": True}),
    ("refuse", "What's the maximum stroke of the HCL8 column in millimetres?", {"refuse": True}),
    ("refuse", "What do the rivets on the seat slider cost each?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
