"""Write questions.jsonl of the blind196 held-out set (run from this folder)."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
HTA7_PARTS = ["p7460", "p7461", "p7462", "p7463", "p7464", "p7465", "p7466", "p7467", "p7468"]
XGB3_PARTS = ["p7470", "p7471", "p7472", "p7463", "p7474", "p7475", "p7476", "p7477", "p7478", "p7468"]
BLN5_PARTS = ["p7480", "p7481", "p7482", "p7483", "p7484"]

Q = [
    # first_last
    ("first_last", "ok so what's the very first thing I do on the HTA7 hotend?", {"all": ["Clamp heater block"]}),
    ("first_last", "Last job on the HTA7 before it's done?", {"all": ["Hot tighten nozzle"]}),
    ("first_last", "Where do I kick off the XGB3 gear block build?", {"all": ["Mount gear housing"]}),
    ("first_last", "what wraps up the extruder gear block XGB3?", {"all": ["Feed test"]}),
    ("first_last", "Starting on a BLN5 knob, which operation comes first?", {"all": ["Place knob body"]}),
    ("first_last", "final step for the bed leveling knob BLN5?", {"all": ["Check turning torque"]}),
    # product_tools
    ("product_tools", "What tools do I need to grab for the whole HTA7 hotend bit?",
     {"all": ["hotend vise", "nozzle wrench", "hex key", "torque wrench"]}),
    ("product_tools", "list every tool used on XGB3 pls",
     {"all": ["assembly fixture", "bearing press", "hex key", "pin punch", "spring hook", "torque wrench",
              "filament gauge"]}),
    ("product_tools", "Gearing up to build a few BLN5 knobs - which tools should be on the bench?",
     {"all": ["knob fixture", "arbor press", "glue dispenser", "hex key", "spring hook", "torque gauge"]}),
    ("product_tools", "On HTA7, what do I use to screw the heat break in?", {"all": ["torque wrench"]}),
    ("product_tools", "which tool is it for putting the thermistor in on the hotend HTA7?", {"all": ["hex key"]}),
    # product_parts
    ("product_parts", "What parts go into an HTA7 hotend, all of them?", {"ids": HTA7_PARTS}),
    ("product_parts", "Full parts list for the XGB3 extruder gear block?", {"ids": XGB3_PARTS}),
    ("product_parts", "what bits and pieces make up a BLN5 knob?", {"ids": BLN5_PARTS}),
    ("product_parts", "Which parts get fitted at step 6 on the HTA7?", {"ids": ["p7467", "p7468"]}),
    # before_after
    ("before_after", "On the hotend HTA7, what has to be done right before I screw the heat break in?",
     {"all": ["Thread nozzle"], "none": ["Insert thermistor", "Insert heater cartridge", "Mount heatsink"]}),
    ("before_after", "HTA7: once the heatsink is mounted, what's next?",
     {"all": ["Hot tighten nozzle"], "none": ["Clamp heater block", "Thread nozzle"]}),
    ("before_after", "what all needs finishing before I can do the hot tightening of the nozzle on HTA7?",
     {"all": ["Insert heater cartridge", "Insert thermistor", "Mount heatsink"]}),
    ("before_after", "XGB3 - which steps must be done before the tension spring gets set?",
     {"all": ["Fit drive gear", "Install idler arm"], "none": ["Mount stepper motor", "Feed test"]}),
    ("before_after", "What do I need to have done before installing the idler arm on XGB3?",
     {"all": ["Mount gear housing"], "none": ["Press drive bearings", "Fit drive gear", "Set tension spring"]}),
    ("before_after", "everything that has to happen, directly or not, before the stepper motor gets bolted on the XGB3?",
     {"all": ["Mount gear housing", "Press drive bearings", "Fit drive gear", "Install idler arm",
              "Set tension spring"], "none": ["Feed test"]}),
    ("before_after", "On the BLN5 knob, what comes straight after pressing in the hex nut?",
     {"all": ["Glue knob cap"], "none": ["Check turning torque", "Place knob body"]}),
    # times
    ("times", "How long is step 6 on the HTA7 supposed to take?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "total build time for one HTA7 hotend?", {"pattern": r"\b425\b"}),
    ("times", "How much time do I budget for hot tightening the nozzle on HTA7?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "What's the total time on the XGB3 routing?", {"pattern": r"\b325\b"}),
    ("times", "XGB3 op 40, how many seconds?", {"pattern": r"\b30\b"}),
    ("times", "how long does the filament feed check take on the gear block XGB3?", {"pattern": r"\b90\b"}),
    ("times", "time for threading the nozzle in on the HTA7?", {"pattern": r"\b40\b"}),
    # counts
    ("counts", "How many steps in the HTA7 hotend routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many steps does a BLN5 knob take?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does XGB3 need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "number of distinct tools for the HTA7?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many different part numbers are on the HTA7 hotend?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "how many different part numbers does the extruder gear block XGB3 use?",
     {"pattern": r"\b10\b|\bten\b"}),
    # products_using
    ("products_using", "Which products use the 1.5 mm hex key?",
     {"all": ["HTA7", "XGB3", "BLN5"]}),
    ("products_using", "what builds need the torque wrench?", {"all": ["HTA7", "XGB3"], "none": ["BLN5"]}),
    ("products_using", "Which products is the spring hook used on?", {"all": ["XGB3", "BLN5"], "none": ["HTA7"]}),
    ("products_using", "Which products is the M3 grub screw p7463 used in?", {"all": ["HTA7", "XGB3"], "none": ["BLN5"]}),
    ("products_using", "what products take p7468?", {"all": ["HTA7", "XGB3"], "none": ["BLN5"]}),
    ("products_using", "Which product needs the bearing press?", {"all": ["XGB3"], "none": ["HTA7", "BLN5"]}),
    # loose_step
    ("loose_step", "on HTA7, the bit where you heat it to 285 and crank the nozzle down - what tool is that?",
     {"all": ["torque wrench"]}),
    ("loose_step", "XGB3: how long for the part where the bearings get pressed into the housing?", {"pattern": r"\b35\b"}),
    ("loose_step", "Which XGB3 step is the one where you drive the pivot pin in?", {"all": ["Install idler arm"]}),
    ("loose_step", "for the knob BLN5, the bit where the nut gets shoved into the pocket - what tool do I grab?",
     {"all": ["arbor press"]}),
    ("loose_step", "What's the BLN5 step called where the spring slides onto the screw?", {"all": ["Fit bed spring"]}),
    ("loose_step", "HTA7 - how long does the bit where the heater cartridge slides into the block take?",
     {"pattern": r"\b60\b|\b1\s*min"}),
    # part_ref
    ("part_ref", "what's p7466 for?", {"all": ["heat break"]}),
    ("part_ref", "How many of p7471 go into the gear block XGB3?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "how many p7468 screws on one XGB3?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "what is part p7483?", {"all": ["bed screw"]}),
    ("part_ref", "Which step uses p7477?", {"all": ["Set tension spring"]}),
    # refuse
    ("refuse", "How long does a whole BLN5 knob take to build?", {"refuse": True}),
    ("refuse", "what torque in Nm do I set for the heat break on the HTA7?", {"refuse": True}),
    ("refuse", "Who supplies the brass nozzles for the hotend?", {"refuse": True}),
    ("refuse", "how much does the stepper motor on the XGB3 cost?", {"refuse": True}),
    ("refuse", "How long does the glue on the knob cap need to cure?", {"refuse": True}),
    ("refuse", "what nozzle diameter does the HTA7 come with?", {"refuse": True}),
    ("refuse", "Which shift builds the extruder gear blocks?", {"refuse": True}),
    ("refuse", "how many BLN5 knobs go on one printer bed?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
