"""Write questions.jsonl of the blind186 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID>` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

FMM4_TOOLS = ["mounting fixture", "isolator press", "rivet gun", "torque driver", "crimp tool", "vibration tester"]
EVB8_TOOLS = ["valve nest", "needle press", "spring tweezers", "brazing torch", "torque driver", "O-ring tool",
              "helium leak tester"]
LVA3_TOOLS = ["assembly nest", "torque driver", "gear tweezers", "shaft press", "snap fixture", "crimp tool",
              "actuator tester"]

Q = [
    # first_last
    ("first_last", "whats the first job on the fan motor mount FMM4", {"all": ["Load mount bracket"]}),
    ("first_last", "Last thing they do to an EVB8 before it leaves the cell?", {"all": ["Leak test"]}),
    ("first_last", "lva3 - what do they start off with?", {"all": ["Load gear housing"]}),
    ("first_last", "How does the louvre actuator finish up, what's the final op?", {"all": ["Sweep test"]}),
    ("first_last", "first op on the expansion valve block?", {"all": ["Load valve body"]}),
    ("first_last", "what's the very last step on FMM4", {"all": ["Vibration test"]}),
    # product_tools
    ("product_tools", "What tools do I need to have ready at the FMM4 station?", {"all": FMM4_TOOLS}),
    ("product_tools", "which tooling does the expansion valve block line use, all of it", {"all": EVB8_TOOLS}),
    ("product_tools", "list me every tool for the louvre actuator", {"all": LVA3_TOOLS}),
    ("product_tools", "Does the louvre actuator need the rivet gun at all?", {"yes": False}),
    ("product_tools", "is a brazing torch used anywhere on EVB8?", {"yes": True}),
    # product_parts
    ("product_parts", "which parts do I bring to the fan motor mount line?",
     {"ids": ["p6780", "p6781", "p6782", "p6783", "p6784", "p6785", "p6786", "p6787"]}),
    ("product_parts", "Full parts list for EVB8 please",
     {"ids": ["p6788", "p6789", "p6790", "p6791", "p6792", "p6786", "p6793"]}),
    ("product_parts", "what parts go into a louvre actuator",
     {"ids": ["p6794", "p6795", "p6786", "p6796", "p6797", "p6798", "p6799"]}),
    ("product_parts", "which parts get fitted at op 50 on the valve block?", {"ids": ["p6792", "p6786"]}),
    # before_after
    ("before_after", "What has to be done right before they can mount the fan motor on FMM4?",
     {"all": ["Fit motor cradle", "Rivet earth tab"], "none": ["Vibration test", "Connect motor lead"]}),
    ("before_after", "once the earth tab is riveted on the fan motor mount, what comes next",
     {"all": ["Mount fan motor"], "none": ["Fit motor cradle", "Press rubber isolators"]}),
    ("before_after", "Everything that has to be finished before the motor lead gets connected on FMM4?",
     {"all": ["Load mount bracket", "Press rubber isolators", "Fit motor cradle", "Rivet earth tab",
              "Mount fan motor"], "none": ["Vibration test"]}),
    ("before_after", "Does brazing the capillary tube on EVB8 have to wait for the valve needle to go in?",
     {"yes": False}),
    ("before_after", "what needs doing before the diaphragm head gets screwed on, valve block",
     {"all": ["Fit bias spring", "Braze capillary tube"], "none": ["Fit O-rings", "Leak test"]}),
    ("before_after", "EVB8: after the O-rings are on, then what?",
     {"all": ["Leak test"], "none": ["Screw diaphragm head"]}),
    ("before_after", "On the louvre actuator what do they do just after pressing the output shaft in?",
     {"all": ["Snap gear cover"], "none": ["Fit gear train"]}),
    # times
    ("times", "how long does mounting the fan motor take on FMM4", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "Total assembly time for one fan motor mount?", {"pattern": r"\b405\b|6\.75 ?min"}),
    ("times", "how many seconds is the brazing on the expansion valve block", {"pattern": r"\b60\b|\b1 ?min"}),
    ("times", "what's the whole EVB8 routing add up to, time wise", {"pattern": r"\b295\b"}),
    ("times", "time for op 70 on EVB8?", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "FMM4 step 2, how long?", {"pattern": r"\b45\b"}),
    ("times", "How long do they spend on the vibration check for the fan motor mount?",
     {"pattern": r"\b120\b|\b2 ?min"}),
    # counts
    ("counts", "how many steps is the FMM4 routing", {"pattern": r"\b7\b|seven"}),
    ("counts", "Number of operations on the louvre actuator?", {"pattern": r"\b7\b|seven"}),
    ("counts", "how many different tools does EVB8 need", {"pattern": r"\b7\b|seven"}),
    ("counts", "how many different part numbers go into the fan motor mount", {"pattern": r"\b8\b|eight"}),
    ("counts", "how many spur gears per LVA3?", {"pattern": r"\b3\b|three"}),
    ("counts", "Rubber isolators, how many on each fan motor mount?", {"pattern": r"\b4\b|four"}),
    # products_using
    ("products_using", "which products use the torque driver?", {"all": ["FMM4", "EVB8", "LVA3"]}),
    ("products_using", "what lines need the crimp tool", {"all": ["FMM4", "LVA3"], "none": ["EVB8"]}),
    ("products_using", "where do I drop off the M5 screws p6786, which products take them?",
     {"all": ["FMM4", "EVB8", "LVA3"]}),
    ("products_using", "Who uses the brazing torch?", {"all": ["EVB8"], "none": ["FMM4", "LVA3"]}),
    ("products_using", "which product is the mounting fixture for", {"all": ["FMM4"], "none": ["EVB8", "LVA3"]}),
    ("products_using", "the snap fixture - which line is that on?", {"all": ["LVA3"], "none": ["FMM4", "EVB8"]}),
    # loose_step
    ("loose_step", "on FMM4 which step is the one where the rubber bits get pushed into the bracket?",
     {"all": ["Press rubber isolators"]}),
    ("loose_step", "valve block, the part where they braze the tube on, what's that op called",
     {"all": ["Braze capillary tube"]}),
    ("loose_step", "the helium sniffing on EVB8, what tool do they use for that", {"all": ["helium leak tester"]}),
    ("loose_step", "louvre actuator, when the cover gets clipped on the gearbox, what tool is that?",
     {"all": ["snap fixture"]}),
    ("loose_step", "which parts does the riveting on the fan motor mount need", {"ids": ["p6783", "p6784"]}),
    ("loose_step", "LVA3, the step where they put the plug on the motor wires - what's it called?",
     {"all": ["Crimp connector"]}),
    # part_ref
    ("part_ref", "what is p6797 for?", {"all": ["output shaft"]}),
    ("part_ref", "how many of p6781 go on each mount", {"pattern": r"\b4\b|four"}),
    ("part_ref", "where does p6791 go", {"pattern": r"\bEVB8\b|expansion valve block"}),
    ("part_ref", "p6793, how many per valve block?", {"pattern": r"\b2\b|two"}),
    ("part_ref", "which step uses p6799", {"all": ["Crimp connector"]}),
    # refuse
    ("refuse", "how long is the sweep test on the louvre actuator?", {"refuse": True}),
    ("refuse", "What torque do the M5 screws on the fan motor mount get tightened to?", {"refuse": True}),
    ("refuse", "total cycle time for an LVA3?", {"refuse": True}),
    ("refuse", "which supplier sends us the capillary tubes", {"refuse": True}),
    ("refuse", "how many FMM4s are we supposed to build per shift", {"refuse": True}),
    ("refuse", "what brazing alloy goes on the expansion valve block", {"refuse": True}),
    ("refuse", "what's the takt time on the drain pan line?", {"refuse": True}),
    ("refuse", "what helium pressure do they use for the EVB8 leak test", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
