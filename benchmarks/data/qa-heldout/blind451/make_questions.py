"""Write questions.jsonl of the blind451 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(yes, no=()):
    """A pattern naming every product in yes as a whole word, and a none list for the others."""
    pat = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in yes)
    return {"pattern": pat, "none": list(no)} if no else {"pattern": pat}


def num(n, *words):
    alts = [rf"\b{n}\b"] + list(words)
    return {"pattern": "|".join(alts)}


RTN2_TOOLS = ["neck fixture", "liner pusher", "sleeve expander", "torque wrench", "tip wrench", "hex key", "leak tester"]
SGN5_TOOLS = ["collet chuck", "arbor press", "crimping pliers", "O-ring pick", "spray gun", "plug gauge"]
BTN3_TOOLS = ["bending fixture", "arbor press", "sleeve expander", "hex key", "flow meter"]
GLN9_TOOLS = ["soft jaw vice", "arbor press", "O-ring pick", "gasket tweezers", "torque wrench", "flow meter"]

Q = [
    # first_last
    ("first_last", "whats the first thing u do on rtn2?", {"all": ["Clamp neck tube"]}),
    ("first_last", "last step for the sgn5 spatter nozzle?", {"all": ["Gauge check"]}),
    ("first_last", "how does btn3 start", {"all": ["Clamp flex core"]}),
    ("first_last", "What do you finish GLN9 off with", {"all": ["Argon flow test"]}),
    ("first_last", "final operation on the bendable neck BTN3?", {"all": ["Gas flow test"]}),
    ("first_last", "sgn5 - where do i begin", {"all": ["Clamp nozzle body"]}),
    # product_tools
    ("product_tools", "what tools do i need for rtn2", {"all": RTN2_TOOLS}),
    ("product_tools", "list the tooling for sgn5 pls", {"all": SGN5_TOOLS}),
    ("product_tools", "tools for btn3?", {"all": BTN3_TOOLS}),
    ("product_tools", "Which tools does the gas lens nozzle GLN9 need", {"all": GLN9_TOOLS}),
    ("product_tools", "wat do i have to grab off the tool wall to build the robot torch neck", {"all": RTN2_TOOLS}),
    # product_parts
    ("product_parts", "what parts go into rtn2", {"ids": ["p12860", "p12861", "p12862", "p12863", "p12864", "p12865", "p12866"]}),
    ("product_parts", "parts list for sgn5?", {"ids": ["p12867", "p12868", "p12869", "p12870"]}),
    ("product_parts", "which components make up btn3", {"ids": ["p12871", "p12872", "p12873", "p12874", "p12866"]}),
    ("product_parts", "all the bits that go in GLN9 please", {"ids": ["p12875", "p12876", "p12877", "p12878", "p12870"]}),
    # before_after
    ("before_after", "what comes right after the contact tip goes in on rtn2",
     {"all": ["Mount clamping collar"], "none": ["Insert wire liner", "Clamp neck tube"]}),
    ("before_after", "before i screw the diffuser on rtn2 what has to be done",
     {"all": ["Insert wire liner", "Slide insulating sleeve"], "none": ["Fit contact tip", "Mount clamping collar", "Leak test"]}),
    ("before_after", "what must be finished before fitting the rear adapter on btn3?",
     {"all": ["Press torch head", "Pull silicone jacket"], "none": ["Bend test", "Gas flow test"]}),
    ("before_after", "btn3: after the bend test whats next", {"all": ["Gas flow test"], "none": ["Clamp flex core", "Press torch head"]}),
    ("before_after", "on gln9 can the o-ring go in after the cup is already on?", {"yes": False}),
    ("before_after", "what needs doing before the gasket gets laid on in gln9",
     {"all": ["Fit O-ring"], "none": ["Press mesh screens", "Screw on cup", "Argon flow test"]}),
    ("before_after", "sgn5, which step comes after pressing the insulator in?",
     {"all": ["Fit spatter shield"], "none": ["Gauge check", "Coat nozzle bore"]}),
    # times
    ("times", "how long does the leak test take on rtn2", num(120, r"\b2 min")),
    ("times", "rtn2 the collar step with the set screws, how long is that", num(90, r"1\.5 min")),
    ("times", "total time to build one rtn2?", num(425)),
    ("times", "whats the overall time for sgn5", num(165)),
    ("times", "how long to coat the bore on the sgn5", num(20)),
    ("times", "how long is step 2 on gln9", num(45)),
    ("times", "GLN9 total assembly time", num(190)),
    # counts
    ("counts", "how many steps in rtn2", num(7, r"\bseven\b")),
    ("counts", "number of operations for btn3?", num(6, r"\bsix\b")),
    ("counts", "how many diffrent parts does sgn5 have", num(4, r"\bfour\b")),
    ("counts", "how many tools does gln9 use", num(6, r"\bsix\b")),
    ("counts", "how many different tools does btn3 need", num(5, r"\bfive\b")),
    ("counts", "how many mesh screens go into a gln9", num(3, r"\bthree\b")),
    # products_using
    ("products_using", "which products use the arbor press", prods(["SGN5", "BTN3", "GLN9"], ["RTN2"])),
    ("products_using", "which products is the sleeve expander used on", prods(["RTN2", "BTN3"], ["SGN5", "GLN9"])),
    ("products_using", "wich products need the flow meter", prods(["BTN3", "GLN9"], ["RTN2", "SGN5"])),
    ("products_using", "which products need p12866", prods(["RTN2", "BTN3"], ["SGN5", "GLN9"])),
    ("products_using", "the o-ring p12870 - what products is it in?", prods(["SGN5", "GLN9"], ["RTN2", "BTN3"])),
    ("products_using", "torque wrench is used on which products", prods(["RTN2", "GLN9"], ["SGN5", "BTN3"])),
    # loose_step
    ("loose_step", "rtn2 - which step is the one where the liner gets pushed thru", {"pattern": r"Insert wire liner|step 2\b"}),
    ("loose_step", "in sgn5 which step is the spray one", {"pattern": r"Coat nozzle bore|step 5\b"}),
    ("loose_step", "what tool for the bit where u bend the btn3 neck back and forth", {"all": ["bending fixture"]}),
    ("loose_step", "gln9 - when do i put the ceramic cup on, which step", {"pattern": r"Screw on cup|step 5\b"}),
    ("loose_step", "sgn5 what step number is crimping the shield on", {"pattern": r"Fit spatter shield|step 3\b"}),
    ("loose_step", "what do i use to pull the rubber jacket over the core on btn3", {"all": ["sleeve expander"]}),
    # part_ref
    ("part_ref", "what is p12863 for", {"all": ["gas diffuser"]}),
    ("part_ref", "how many of p12876 do i need", num(3, r"\bthree\b")),
    ("part_ref", "p12874 what is it", {"all": ["rear adapter"]}),
    ("part_ref", "how many p12866 per rtn2", num(2, r"\btwo\b")),
    ("part_ref", "which step uses p12869?", {"pattern": r"Fit spatter shield|step 3\b"}),
    # refuse
    ("refuse", "how long does it take to assemble btn3", {"refuse": True}),
    ("refuse", "what torque setting for the gas diffuser on rtn2", {"refuse": True}),
    ("refuse", "who supplies the ceramic insulator", {"refuse": True}),
    ("refuse", "how much does the spatter shield cost", {"refuse": True}),
    ("refuse", "what colour is the silicone jacket on btn3", {"refuse": True}),
    ("refuse", "what argon flow rate should the gln9 show on the test", {"refuse": True}),
    ("refuse", "how many rtn2 necks do we build per shift", {"refuse": True}),
    ("refuse", "whats the part number of the tungsten electrode for gln9", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
