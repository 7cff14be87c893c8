"""Write questions.jsonl of the blind268 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids):
    """Whole-word pattern: every product ID must appear (any order, across lines)."""
    return "(?s)^" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


ALL_P = ["CFM8", "DCM6", "GLK9", "LKT4"]


def uses(*ids):
    return {"pattern": both(*ids), "none": [p for p in ALL_P if p not in ids]}


Q = [
    # first_last 6
    ("first_last", "The installer asks what the very first job is when you build a CFM8 fan motor.", {"all": ["Mount stator"]}),
    ("first_last", "Which operation closes out the DCM6 routing?", {"all": ["Speed test"]}),
    ("first_last", "hi, caller building the LKT4 light kit wants to know what they should start with", {"all": ["Mount light plate"]}),
    ("first_last", "What's the last thing done on the GLK9 glass bowl kit before it's finished?", {"all": ["Light test"]}),
    ("first_last", "On the brushless motor DCM6, where does assembly begin, i.e. which op comes first?", {"all": ["Load motor base"]}),
    ("first_last", "Is the spin test the final step for the CFM8 motor?", {"yes": True}),
    # product_tools 5
    ("product_tools", "The installer asks for a list of every tool they'll need to put a GLK9 together.",
     {"all": ["assembly fixture", "wire crimper", "snap fixture", "torque driver", "shade holder", "lux meter"]}),
    ("product_tools", "What tooling does the CFM8 motor routing call for, all of it please?",
     {"all": ["shaft fixture", "bearing press", "rotor hoist", "soldering iron", "torque driver", "wire crimper", "motor test bench"]}),
    ("product_tools", "Caller on the LKT4 kit: which tools are used across the whole job?",
     {"all": ["assembly fixture", "ESD tweezers", "wire crimper", "torque driver", "lux meter"]}),
    ("product_tools", "Can you tell me the equipment needed for the DCM6 DC fan motor, start to finish?",
     {"all": ["shaft fixture", "bearing press", "stator jig", "ESD tweezers", "magnet gauge", "torque driver", "motor test bench"]}),
    ("product_tools", "Does the LKT4 light kit need a soldering iron anywhere?", {"yes": False}),
    # product_parts 4
    ("product_parts", "The installer wants the full parts list for the CFM8 motor, every part number.",
     {"ids": ["p5780", "p5781", "p5782", "p5783", "p5784", "p5785", "p5786", "p5787"]}),
    ("product_parts", "Which parts go into a DCM6? Part numbers are fine.",
     {"ids": ["p5788", "p5789", "p5790", "p5791", "p5792", "p5786"]}),
    ("product_parts", "what components are in the GLK9 bowl light kit", {"ids": ["p5798", "p5799", "p5787", "p5796", "p5797"]}),
    ("product_parts", "Give me the bill of materials for LKT4, please, the caller is checking the box contents.",
     {"ids": ["p5793", "p5794", "p5795", "p5796", "p5797"]}),
    # before_after 7
    ("before_after", "On CFM8, what has to be done right before the wiring block gets connected?",
     {"all": ["Solder capacitor leads", "Screw top cover"], "none": ["Spin test"]}),
    ("before_after", "The installer is about to screw the rotor cover on a DCM6. Which steps must be finished directly before that?",
     {"all": ["Fit driver board", "Bond rotor magnets"], "none": ["Speed test"]}),
    ("before_after", "After the lamp sockets are wired on the GLK9, what comes next?",
     {"all": ["Screw socket bracket"], "none": ["Mount fitter ring", "Light test"]}),
    ("before_after", "Installer on a CFM8 asks: does soldering the capacitor leads have to wait until the rotor housing is fitted?",
     {"yes": False}),
    ("before_after", "On the LKT4, which step follows fitting the LED module?",
     {"all": ["Connect pull-chain switch"], "none": ["Light test", "Mount light plate"]}),
    ("before_after", "The caller on DCM6 asks: which operations all have to be complete, directly or indirectly, before the rotor magnets are bonded?",
     {"all": ["Load motor base", "Press hub bearing", "Mount stator"], "none": ["Fit driver board", "Screw rotor cover", "Speed test"]}),
    ("before_after", "On the GLK9, everything that must already be done before the glass shade is hung — the whole chain, not just the last one.",
     {"all": ["Mount fitter ring", "Wire lamp sockets", "Fit wiring block", "Screw socket bracket"], "none": ["Light test"]}),
    # times 7
    ("times", "How long does step 3 of the CFM8 routing take?", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "What's the total build time for a DCM6 motor, all ops added up?", {"pattern": r"\b410\b"}),
    ("times", "Installer wants to know how long bonding the magnets into the rotor ring takes on the DCM6.", {"pattern": r"\b150\b|2\.5 ?min"}),
    ("times", "How much time is allowed for the light test on GLK9?", {"pattern": r"\b60\b|\b1 ?min"}),
    ("times", "Add up every step of the GLK9 kit for me: how long is the whole job?", {"pattern": r"\b275\b"}),
    ("times", "On CFM8, the spin test at the end, how long is it?", {"pattern": r"\b120\b|2 ?min"}),
    ("times", "Total cycle time for the CFM8 fan motor if you did all steps one after the other?", {"pattern": r"\b470\b"}),
    # counts 6
    ("counts", "How many steps are there in the CFM8 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many rotor magnets does one DCM6 need?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "The installer counted the screws for the socket bracket on a GLK9 — how many should there be?", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "How many different tools does the DCM6 routing use?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many operations in the LKT4 light kit instruction", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct part numbers make up the GLK9?", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using 6
    ("products_using", "Which of our products use the bearing press?", uses("CFM8", "DCM6")),
    ("products_using", "The lux meter is out for calibration. Which products can't be finished without it?", uses("GLK9", "LKT4")),
    ("products_using", "Which products need ESD tweezers?", uses("DCM6", "LKT4")),
    ("products_using", "Where is the M5 cover screw used, which products?", uses("CFM8", "DCM6")),
    ("products_using", "The caller has a crate of wiring blocks — which products take one?", uses("CFM8", "GLK9")),
    ("products_using", "Which products call for the wire crimper somewhere in their steps?", uses("CFM8", "GLK9", "LKT4")),
    # loose_step 6
    ("loose_step", "On the CFM8, the bit where the top bearing gets pushed into the cover — which tool is that done with?", {"all": ["bearing press"]}),
    ("loose_step", "For GLK9, when the little block for the wires snaps into the ring, what tool do they use?", {"all": ["snap fixture"]}),
    ("loose_step", "DCM6: the step where the circuit board clips into the base — what part number goes in there?", {"ids": ["p5791"]}),
    ("loose_step", "On LKT4, at the point where the shade gets twisted on, what's the tool?", {"all": ["assembly fixture"]}),
    ("loose_step", "CFM8, the part where the big housing is lowered over the windings: how long should that take?", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("loose_step", "On DCM6, when the stator is slid onto the hub, which tool is used?", {"all": ["stator jig"]}),
    # part_ref 5
    ("part_ref", "What is p5785 for?", {"all": ["capacitor"]}),
    ("part_ref", "How many of part p5786 go into one CFM8?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "The installer is holding a p5799 — what is it and how many per GLK9?", {"all": ["lamp socket"], "pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which step of the LKT4 uses p5795?", {"all": ["Connect pull-chain switch"]}),
    ("part_ref", "what's part p5792 and which product uses it", {"all": ["magnet", "DCM6"]}),
    # refuse 8
    ("refuse", "What torque should the M5 cover screws on the CFM8 be tightened to?", {"refuse": True}),
    ("refuse", "Which supplier makes the LED module for the LKT4 light kit?", {"refuse": True}),
    ("refuse", "How long does the LKT4 light test take?", {"refuse": True}),
    ("refuse", "What wattage bulbs should be used in the GLK9 glass bowl kit?", {"refuse": True}),
    ("refuse", "The installer asks what the blade span is for the DCM6 fan and how many blades it ships with.", {"refuse": True}),
    ("refuse", "What's the rated capacitance of the run capacitor in the CFM8?", {"refuse": True}),
    ("refuse", "How much does the frosted glass shade cost?", {"refuse": True}),
    ("refuse", "What's the warranty period on the brushless DC motor?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
