"""Write questions.jsonl of the blind284 held-out set (run from this folder). Facts from kb show of docs/."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids: str) -> str:
    """Whole-word match of every product ID, anywhere in the answer."""
    return "^" + "".join(rf"(?=[\s\S]*\b{i}\b)" for i in ids)


CRF4_TOOLS = ["focuser fixture", "bearing press", "drawtube guide", "hex key", "torque driver", "dial gauge"]
GEM7_TOOLS = ["mount fixture", "bearing press", "torque driver", "hex key", "strap wrench", "dial gauge"]
HLF3_TOOLS = ["focuser fixture", "grease brush", "strap wrench", "hex key", "dial gauge"]
CRF4_PARTS = ["p10080", "p10081", "p10082", "p10083", "p10084", "p10085", "p10086", "p10090"]
GEM7_PARTS = ["p10087", "p10088", "p10089", "p10091", "p10092", "p10093", "p10094", "p10095"]
HLF3_PARTS = ["p10096", "p10097", "p10098", "p10099", "p10090"]

Q = [
    # first_last
    ("first_last", "What's the very first thing you do when building the CRF4 focuser?", {"all": ["Mount focuser body"]}),
    ("first_last", "How does the GEM7 mount build finish up? what's the final op?", {"all": ["Backlash test"]}),
    ("first_last", "which step starts off the helical focuser HLF3?", {"all": ["Mount focuser barrel"]}),
    ("first_last", "Last job on the HLF3 before it's done?", {"all": ["Rotation check"]}),
    ("first_last", "On the GEM7, what operation comes first?", {"all": ["Mount RA housing"]}),
    ("first_last", "what do you wrap up the Crayford focuser CRF4 with?", {"all": ["Travel check"]}),
    # product_tools
    ("product_tools", "What tools do I need on the bench to put together a CRF4?", {"all": CRF4_TOOLS}),
    ("product_tools", "Which tools does the GEM7 routing call for?", {"all": GEM7_TOOLS}),
    ("product_tools", "Tool list for the helical focuser HLF3, please", {"all": HLF3_TOOLS}),
    ("product_tools", "Do I need a torque driver anywhere for the HLF3?", {"yes": False}),
    ("product_tools", "Is a bearing press used in the GEM7 build?", {"yes": True}),
    # product_parts
    ("product_parts", "Which parts go into the CRF4?", {"ids": CRF4_PARTS}),
    ("product_parts", "Give me the full parts list for the GEM7 mount", {"ids": GEM7_PARTS}),
    ("product_parts", "what parts does the HLF3 helical focuser use?", {"ids": HLF3_PARTS}),
    ("product_parts", "Which part is the base part that the GEM7 is built up on?", {"ids": ["p10087"], "all": ["RA housing"]}),
    # before_after
    ("before_after", "On the CRF4, what has to be done right before the tension screw gets set?",
     {"all": ["Insert drawtube", "Attach focus knobs"], "none": ["Travel check"]}),
    ("before_after", "CRF4: once the pinion shaft is fitted, what's the next step?",
     {"all": ["Attach focus knobs"], "none": ["Insert drawtube", "Press roller bearings", "Travel check"]}),
    ("before_after", "For the GEM7, which ops feed directly into mounting the Dec axis?",
     {"all": ["Insert RA worm", "Fit latitude bolts"], "none": ["Attach counterweight shaft", "Backlash test"]}),
    ("before_after", "GEM7: is it OK to fit the latitude bolts before the RA bearings are pressed in?", {"yes": True}),
    ("before_after", "Does the drawtube on the CRF4 have to go in before the focus knobs are put on?", {"yes": False}),
    ("before_after", "what comes after greasing the thread on the HLF3?",
     {"all": ["Thread inner tube"], "none": ["Mount focuser barrel", "Rotation check"]}),
    ("before_after", "On the HLF3, list everything that has to be finished before the stop ring goes on",
     {"all": ["Mount focuser barrel", "Grease helical thread", "Thread inner tube"], "none": ["Rotation check"]}),
    # times (seconds as stored; minute form where natural)
    ("times", "How long does pressing the roller bearings take on the CRF4?", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "What's the total build time for a CRF4?", {"pattern": r"\b425\b"}),
    ("times", "how long is step 6 of the CRF4?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "GEM7 total assembly time, start to finish?", {"pattern": r"\b655\b"}),
    ("times", "How much time does the backlash test on the GEM7 take?", {"pattern": r"\b180\b|\b3\s*min"}),
    ("times", "GEM7 op 30 - how long does it take?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "How long does it take to screw the counterweight shaft onto the GEM7?", {"pattern": r"\b40\b"}),
    # counts
    ("counts", "How many steps are in the CRF4 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many operations does the HLF3 have altogether?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many different tools does the GEM7 need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many roller bearings go into one CRF4?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "When the Dec axis is bolted down on the GEM7, how many M6 screws does that use?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many different part numbers are on the HLF3 parts list?", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using
    ("products_using", "Which products use the hex key?", {"pattern": prods("CRF4", "GEM7", "HLF3")}),
    ("products_using", "Where does the strap wrench get used?", {"pattern": prods("GEM7", "HLF3"), "none": ["CRF4"]}),
    ("products_using", "which builds need the bearing press?", {"pattern": prods("CRF4", "GEM7"), "none": ["HLF3"]}),
    ("products_using", "What products are the grub screws p10090 fitted in?", {"pattern": prods("CRF4", "HLF3"), "none": ["GEM7"]}),
    ("products_using", "Which products are clamped in the focuser fixture?", {"pattern": prods("CRF4", "HLF3"), "none": ["GEM7"]}),
    ("products_using", "Which of the products need a dial gauge?", {"pattern": prods("CRF4", "GEM7", "HLF3")}),
    # loose_step
    ("loose_step", "On the CRF4, which step is the one where the knobs get pushed onto the shaft?", {"all": ["Attach focus knobs"]}),
    ("loose_step", "GEM7 - what's the op called where the worm gets meshed with the wheel?", {"all": ["Insert RA worm"]}),
    ("loose_step", "HLF3: what's the name of the step where you put grease on the threads?", {"all": ["Grease helical thread"]}),
    ("loose_step", "What tool do I use on the CRF4 when I'm sliding the tube in?", {"all": ["drawtube guide"]}),
    ("loose_step", "GEM7: which parts go on when the declination axis is bolted down?", {"ids": ["p10093", "p10094"]}),
    ("loose_step", "On the HLF3, what tool is used for screwing the inner tube in?", {"all": ["strap wrench"]}),
    # part_ref
    ("part_ref", "what is p10086?", {"all": ["tension screw"]}),
    ("part_ref", "How many of p10088 does the GEM7 take?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "What's part p10097 used for?", {"all": ["grease", "thread"]}),
    ("part_ref", "Which step is p10083 fitted in?", {"all": ["Fit pinion shaft"]}),
    ("part_ref", "what's p10094, and how many go on?", {"all": ["M6 screw"], "pattern": r"\b4\b|\bfour\b"}),
    # refuse (no part ID in the question)
    ("refuse", "How long does the HLF3 helical focuser take to build?", {"refuse": True}),
    ("refuse", "What torque should the tension screw on the CRF4 be set to?", {"refuse": True}),
    ("refuse", "Which brand of grease goes on the HLF3 thread?", {"refuse": True}),
    ("refuse", "What does a GEM7 mount cost to make?", {"refuse": True}),
    ("refuse", "How many GEM7 mounts does the line ship per week?", {"refuse": True}),
    ("refuse", "What's the payload capacity of the GEM7 mount?", {"refuse": True}),
    ("refuse", "Who is the operator assigned to the CRF4 travel check?", {"refuse": True}),
    ("refuse", "What temperature should the focuser grease be when it's brushed on the HLF3?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
