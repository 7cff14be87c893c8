"""Write questions.jsonl of the blind103 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids):
    """A pattern that needs every product ID as a whole word (in any order)."""
    return "(?s)" + "".join(rf"(?=.*\b{i.lower()}\b)" for i in ids)


STH4 = ["Clamp head frame", "Insert driver blade", "Rivet anvil plate", "Hook drive spring",
        "Mount staple magazine", "Insert staple pusher", "Screw cover plate", "Test stapling"]
SCB9 = ["Place cutter housing", "Press in drive shaft", "Press in idler shaft", "Stack cutter discs",
        "Clip in stripper combs", "Press on gears", "Fasten side plate", "Grease gear teeth", "Shred test"]
PTR6 = ["Set tray base", "Snap in lift plate", "Fit lift springs", "Install paper guides", "Clip end stop",
        "Stick separation pad", "Screw front cover", "Apply size label", "Slide-in check"]
FSU3 = ["Load fuser frame", "Install heat roller", "Insert halogen lamp", "Install pressure roller",
        "Hook pressure springs", "Clip thermistor", "Press drive gear", "Screw fuser cover", "Resistance check"]


def steps(names, *numbers):
    return [names[n - 1] for n in numbers]


Q = [
    # first_last (6)
    ("first_last", "What's the opening operation when we build the STH4 stapler head?", {"all": ["Clamp head frame"]}),
    ("first_last", "scb9 - which step closes out the routing?", {"all": ["Shred test"]}),
    ("first_last", "Paper tray PTR6: what do we start with?", {"all": ["Set tray base"]}),
    ("first_last", "What is the very last op on the paper tray before it leaves the line?", {"all": ["Slide-in check"]}),
    ("first_last", "On the fuser unit, which job comes first?", {"all": ["Load fuser frame"]}),
    ("first_last", "How does the FSU3 build end, what's the final step?", {"all": ["Resistance check"]}),
    # product_tools (5)
    ("product_tools", "Which tools does the STH4 stapler head need across all its steps?",
     {"all": ["head fixture", "blade tweezers", "riveting press", "spring hook", "electric screwdriver", "clinch gauge"]}),
    ("product_tools", "I'm setting up the SCB9 bench, what tools have to be there?",
     {"all": ["assembly plate", "arbor press", "stacking jig", "comb inserter", "electric screwdriver", "grease brush", "caliper"]}),
    ("product_tools", "List every tool the printer paper tray routing calls for.",
     {"all": ["tray fixture", "spring hook", "guide setting gauge", "pad roller", "electric screwdriver", "label applicator", "test frame"]}),
    ("product_tools", "what equipment is used to put together the fuser unit FSU3",
     {"all": ["fuser fixture", "roller gripper", "lamp holder", "spring hook", "ESD tweezers", "arbor press", "electric screwdriver", "multimeter"]}),
    ("product_tools", "Tools for the shredder cutter block, the complete set please",
     {"all": ["assembly plate", "arbor press", "stacking jig", "comb inserter", "electric screwdriver", "grease brush", "caliper"]}),
    # product_parts (4)
    ("product_parts", "Give me the full parts list for STH4.",
     {"ids": [f"p89{n:02d}" for n in range(1, 11)]}),
    ("product_parts", "Which part numbers go into a shredder cutter block?",
     {"ids": [f"p89{n:02d}" for n in range(21, 31)] + ["p8910"]}),
    ("product_parts", "What parts do I have to kit for one PTR6 tray?",
     {"ids": [f"p89{n:02d}" for n in range(41, 50)] + ["p8910"]}),
    ("product_parts", "All the components in the fuser unit, by part number",
     {"ids": [f"p89{n:02d}" for n in range(61, 72)] + ["p8930"]}),
    # before_after (7)
    ("before_after", "Once the head frame is clamped on STH4, which steps can follow straight away?",
     {"all": steps(STH4, 2, 3), "none": steps(STH4, 4, 5, 6, 7, 8)}),
    ("before_after", "On the stapler head, what has to be done immediately before the cover plate is screwed down?",
     {"all": steps(STH4, 4, 6), "none": steps(STH4, 1, 2, 3, 5, 8)}),
    ("before_after", "Everything that must be finished before we can clip the stripper combs into SCB9?",
     {"all": steps(SCB9, 1, 2, 3, 4), "none": steps(SCB9, 6, 7, 8, 9)}),
    ("before_after", "After the gears are pressed on, what's next on the cutter block?",
     {"all": steps(SCB9, 7, 8), "none": steps(SCB9, 9)}),
    ("before_after", "fsu3: what all has to happen before the drive gear can go on, all the way back to the start?",
     {"all": steps(FSU3, 1, 2, 3, 4, 5), "none": steps(FSU3, 6, 8, 9)}),
    ("before_after", "Does the thermistor need to be clipped on before the drive gear is pressed onto the fuser unit?",
     {"yes": False}),
    ("before_after", "In the paper tray routing, which op comes right before the front cover gets screwed on?",
     {"all": ["Stick separation pad"], "none": steps(PTR6, 5, 8, 9)}),
    # times (7)
    ("times", "How long does one STH4 take to assemble in total?", {"pattern": r"\b345\b|5[.,]75 ?min"}),
    ("times", "Total work content for the shredder cutter block?", {"pattern": r"\b600\b|\b10 ?min"}),
    ("times", "what's the summed time over all ops of PTR6", {"pattern": r"\b390\b|6[.,]5 ?min"}),
    ("times", "How much time is allowed for the riveting on the stapler head?", {"pattern": r"\b60\b|\b1 ?min"}),
    ("times", "How long does it take to get the cutter discs and spacers onto the shaft on SCB9?",
     {"pattern": r"\b150\b|2[.,]5 ?min"}),
    ("times", "Time for op 70 on the paper tray?", {"pattern": r"\b75\b|1[.,]25 ?min"}),
    ("times", "SCB9 step 8, how many seconds?", {"pattern": r"\b20\b"}),
    # counts (6)
    ("counts", "How many steps are in the SCB9 routing?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "Number of operations to build the stapler head?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does the fuser unit use?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many distinct part numbers are on the PTR6 tray?", {"pattern": r"\b10\b|\bten\b"}),
    ("counts", "How many tools does the SCB9 routing call for?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "count of tools needed for STH4", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using (6)
    ("products_using", "Which products use the electric screwdriver?", {"pattern": prods("STH4", "SCB9", "PTR6", "FSU3")}),
    ("products_using", "What do we build that needs a spring hook?",
     {"pattern": prods("STH4", "PTR6", "FSU3"), "none": ["SCB9"]}),
    ("products_using", "Which assemblies go through the arbor press?",
     {"pattern": prods("SCB9", "FSU3"), "none": ["STH4", "PTR6"]}),
    ("products_using", "Which products use the M3 screws p8910?",
     {"pattern": prods("STH4", "SCB9", "PTR6"), "none": ["FSU3"]}),
    ("products_using", "Which products take the gear grease?",
     {"pattern": prods("SCB9", "FSU3"), "none": ["STH4", "PTR6"]}),
    ("products_using", "Which products is the head fixture used on?",
     {"pattern": prods("STH4"), "none": ["SCB9", "PTR6", "FSU3"]}),
    # loose_step (6)
    ("loose_step", "On STH4, which step is the one where the anvil gets riveted on?", {"all": ["Rivet anvil plate"]}),
    ("loose_step", "shredder block: what's the step called where we put the blades and spacers on the shaft?",
     {"all": ["Stack cutter discs"]}),
    ("loose_step", "What tool do we use on SCB9 to get the comb strips in between the blades?", {"all": ["comb inserter"]}),
    ("loose_step", "Which op on the paper tray is the one where the cork pad gets stuck on?", {"all": ["Stick separation pad"]}),
    ("loose_step", "On the fuser, which step is where the heater gets threaded through the roller?",
     {"all": ["Insert halogen lamp"]}),
    ("loose_step", "What do I use to hang the springs on the pressure roller arms of FSU3?", {"all": ["spring hook"]}),
    # part_ref (5)
    ("part_ref", "What is p8927?", {"all": ["stripper comb"]}),
    ("part_ref", "How many of p8925 go into one SCB9?", {"pattern": r"\b12\b|\btwelve\b"}),
    ("part_ref", "Which step uses part p8947?", {"all": ["Stick separation pad"]}),
    ("part_ref", "what's p8968 for", {"all": ["thermal fuse"]}),
    ("part_ref", "How many p8910 screws go on the PTR6 tray?", {"pattern": r"\b3\b|\bthree\b"}),
    # refuse (8)
    ("refuse", "How long does the FSU3 fuser unit take to assemble?", {"refuse": True}),
    ("refuse", "What torque do the cover plate screws on the stapler head get?", {"refuse": True}),
    ("refuse", "What does a set of cutter discs for SCB9 cost?", {"refuse": True}),
    ("refuse", "Who supplies the halogen lamp for the fuser unit?", {"refuse": True}),
    ("refuse", "How many sheets a minute can the SCB9 cutter block shred?", {"refuse": True}),
    ("refuse", "What's the last operation on the toner cartridge TCR2?", {"refuse": True}),
    ("refuse", "Who signed off revision B of the stapler head routing?", {"refuse": True}),
    ("refuse", "Which plastic is the PTR6 tray base moulded from?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
