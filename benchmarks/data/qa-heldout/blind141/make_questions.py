"""Write questions.jsonl of the blind141 held-out set (run from this folder). Facts follow docs/ and `kb show`."""

import json
from pathlib import Path

DAL = ["p4910", "p4911", "p4912", "p4913", "p4914", "p4915", "p4916", "p4917", "p4918"]
DSM = ["p4920", "p4921", "p4922", "p4923", "p4924", "p4925", "p4926", "p4927", "p4918"]
TSB = ["p4930", "p4931", "p4932", "p4927", "p4934", "p4935", "p4933"]

Q = [
    # first_last (6)
    ("first_last", "Morning, new starter on the linkage cell here. On DAL41, what's the very first thing I do?",
     {"all": ["Clamp linkage bracket"]}),
    ("first_last", "what's the final op on the damper actuator linkage before it goes to packing", {"all": ["Apply ID label"]}),
    ("first_last", "For the duct sensor mount DSM41 - which operation opens the routing?", {"all": ["Load mounting plate"]}),
    ("first_last", "And DSM41, how does the sheet end? Which op is last?", {"all": ["Leak test"]}),
    ("first_last", "Thermostat base TSB41: where do I start?", {"all": ["Place back plate"]}),
    ("first_last", "Hi, quick one - what's the last step on TSB41 before the base leaves the bench?",
     {"all": ["Continuity test"]}),
    # product_tools (5)
    ("product_tools", "I'm kitting out a second station for DAL41. Which tools do I need for the whole linkage build?",
     {"all": ["assembly fixture", "arbor press", "hex key", "open-end wrench", "torque wrench", "stroke gauge", "label printer"]}),
    ("product_tools", "Can you list every tool the duct sensor mount routing calls for?",
     {"all": ["assembly fixture", "gasket roller", "arbor press", "torque wrench", "depth gauge", "electric screwdriver",
              "label printer", "duct leak tester"]}),
    ("product_tools", "tools for the thermostat base, all of them pls", {"all": ["assembly fixture", "snap fixture", "tweezers",
     "electric screwdriver", "bag sealer", "continuity tester"]}),
    ("product_tools", "On DSM41 op 40, the sleeve nut one, what do they tighten it with?", {"all": ["torque wrench"], "none": ["arbor press"]}),
    ("product_tools", "Which tool is used in step 3 of the thermostat base?", {"all": ["tweezers"], "none": ["snap fixture"]}),
    # product_parts (4)
    ("product_parts", "Stores want the full part list for DAL41 - every part number that goes into it, please.", {"ids": DAL}),
    ("product_parts", "Which parts go into a duct sensor mount?", {"ids": DSM}),
    ("product_parts", "Need the BOM for the thermostat base TSB41, part numbers only is fine.", {"ids": TSB}),
    ("product_parts", "On the linkage, the step where the push rod gets coupled to the crank arm - which parts are consumed there?",
     {"ids": ["p4916", "p4917"]}),
    # before_after (7)
    ("before_after", "DAL41: what has to be finished immediately before Connect push rod can start?",
     {"all": ["Fit crank arm", "Thread rod ends"], "none": ["Adjust stroke", "Apply ID label"]}),
    ("before_after", "Before we're allowed to adjust the stroke on the linkage, which operations must all be done? I mean the whole chain, not just the one before it.",
     {"all": ["Clamp linkage bracket", "Press pivot bushings", "Fit crank arm", "Thread rod ends", "Connect push rod"],
      "none": ["Apply ID label"]}),
    ("before_after", "Does Thread rod ends on DAL41 have to wait until the pivot bushings are pressed?", {"yes": False}),
    ("before_after", "Once the mounting plate is loaded on DSM41, which ops can follow straight away?",
     {"all": ["Fit duct gasket", "Press probe sleeve"], "none": ["Tighten sleeve nut", "Leak test"]}),
    ("before_after", "Which operations feed directly into Insert sensor probe on the duct sensor mount?",
     {"all": ["Fit duct gasket", "Tighten sleeve nut"], "none": ["Screw terminal cover", "Leak test"]}),
    ("before_after", "On DSM41 is the gasket step a prerequisite for tightening the sleeve nut?", {"yes": False}),
    ("before_after", "TSB41 - I've just fitted the bubble level. What comes next?",
     {"all": ["Screw down terminal block"], "none": ["Snap on wiring door", "Continuity test"]}),
    # times (7)
    ("times", "How long is step 4 on DAL41?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "The stroke adjustment on the linkage, what's the time allowed for it?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "What's the total assembly time for one damper actuator linkage if you add all steps up?", {"pattern": r"\b390\b|6\.5 min"}),
    ("times", "Planning a shift for DSM41. Total work content per mount?", {"pattern": r"\b265\b"}),
    ("times", "how long does op 60 take on the duct sensor mount", {"pattern": r"\b50\s*s"}),
    ("times", "And the leak test at the end of DSM41 - how many seconds is that?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "Pressing the pivot bushings in on DAL41, how long should that take?", {"pattern": r"\b45\b"}),
    # counts (6)
    ("counts", "How many steps does the DAL41 routing have?", {"pattern": r"\b7\b|seven"}),
    ("counts", "Number of operations on the duct sensor mount?", {"pattern": r"\b8\b|eight"}),
    ("counts", "How many steps in the thermostat base instruction?", {"pattern": r"\b7\b|seven"}),
    ("counts", "How many different tools does DSM41 use?", {"pattern": r"\b8\b|eight"}),
    ("counts", "TSB41 - how many distinct tools does that need at the bench?", {"pattern": r"\b6\b|six"}),
    ("counts", "How many different part numbers are on the DAL41 list?", {"pattern": r"\b9\b|nine"}),
    # products_using (6)
    ("products_using", "Which of our products need the assembly fixture?", {"all": ["DAL41", "DSM41", "TSB41"]}),
    ("products_using", "The arbor press is going for service next week. Which products does that hit?",
     {"all": ["DAL41", "DSM41"], "none": ["TSB41"]}),
    ("products_using", "which products is the electric screwdriver used on?", {"all": ["DSM41", "TSB41"], "none": ["DAL41"]}),
    ("products_using", "Where do we use part p4918? Which products?", {"all": ["DAL41", "DSM41"], "none": ["TSB41"]}),
    ("products_using", "Supplier says p4927 is on allocation. Which products use it?", {"all": ["DSM41", "TSB41"], "none": ["DAL41"]}),
    ("products_using", "If the torque wrench fails its calibration, which products can't we build?",
     {"all": ["DAL41", "DSM41"], "none": ["TSB41"]}),
    # loose_step (6)
    ("loose_step", "On the linkage, the bit where the bronze bushings get pushed into the bracket - what's that step called?",
     {"all": ["Press pivot bushings"]}),
    ("loose_step", "In DSM41 there's an op where the foam seal goes on the underside of the plate. Which one is it?",
     {"all": ["Fit duct gasket"]}),
    ("loose_step", "Which step on the duct sensor mount checks it for air leaks?", {"all": ["Leak test"]}),
    ("loose_step", "On the thermostat base, where do the anchors and screws get bagged up?", {"all": ["Insert wall anchors"]}),
    ("loose_step", "DAL41: the step where the rod length is set so the damper gets its full 90 degrees - name of it?",
     {"all": ["Adjust stroke"]}),
    ("loose_step", "Which DSM41 operation pushes the temperature probe in to the depth mark?", {"all": ["Insert sensor probe"]}),
    # part_ref (5)
    ("part_ref", "What is p4916 for?", {"all": ["ball joint"]}),
    ("part_ref", "How many of p4927 go into one duct sensor mount?", {"pattern": r"\b4\b|four"}),
    ("part_ref", "p4911 - how many per linkage?", {"pattern": r"\b2\b|two"}),
    ("part_ref", "what's part p4925?", {"all": ["O-ring"]}),
    ("part_ref", "In which step of the thermostat base is p4932 fitted?", {"all": ["Fit bubble level"]}),
    # refuse (8)
    ("refuse", "What's the total assembly time for the thermostat base?", {"refuse": True}),
    ("refuse", "How long does the continuity test on TSB41 take?", {"refuse": True}),
    ("refuse", "What torque do the M6 lock nuts on the linkage get?", {"refuse": True}),
    ("refuse", "Who supplies the rod ends for DAL41?", {"refuse": True}),
    ("refuse", "What does one duct sensor mount cost us in material?", {"refuse": True}),
    ("refuse", "Which firmware version gets loaded onto the thermostat base?", {"refuse": True}),
    ("refuse", "What's the takt time on line 3 for the linkage?", {"refuse": True}),
    ("refuse", "First step of the VAV box controller VBC7?", {"refuse": True}),
]

if __name__ == "__main__":
    out = Path(__file__).resolve().parent / "questions.jsonl"
    with out.open("w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
