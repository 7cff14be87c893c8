"""Write questions.jsonl of the blind266 held-out set (run from this folder): python make_questions.py"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids):
    """Whole-word pattern that needs every product ID in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "what's the very first thing you do when building the HEX3 extruder?", {"all": ["Mount extruder housing"]}),
    ("first_last", "Once everything on the NZH4 hotend is put together, what's the final operation we do?", {"pattern": r"heat.?up test"}),
    ("first_last", "For the bowden extruder BWX2, which step kicks things off?", {"all": ["Mount lever body"]}),
    ("first_last", "last thing that happens on a BWX2 before it counts as done?", {"all": ["Grip check"]}),
    ("first_last", "how do I start on the NZH4, what's step one?", {"all": ["Clamp heater block"]}),
    ("first_last", "HEX3 - which operation closes out the routing?", {"all": ["Feed test"]}),
    # product_tools
    ("product_tools", "I'm setting up a bench for the HEX3 direct-drive extruder. Which tools will I need to have lying around for the whole job?",
     {"all": ["holding fixture", "arbor press", "hex key 1.5 mm", "hex key 2 mm", "spring pliers", "filament feed tester"]}),
    ("product_tools", "list every tool used anywhere on the NZH4 build please",
     {"all": ["bench vise", "torque wrench", "hex key 1.5 mm", "arbor press", "tube cutter", "PID test controller"]}),
    ("product_tools", "what tools does someone need to put together a BWX2 bowden extruder from start to finish?",
     {"all": ["holding fixture", "hex key 1.5 mm", "pin punch", "hex key 2 mm", "torque wrench", "tube cutter", "filament feed tester"]}),
    ("product_tools", "Do I need a torque wrench at any point when assembling the HEX3?", {"yes": False}),
    ("product_tools", "is a pin punch used anywhere in the BWX2 instructions?", {"yes": True}),
    # product_parts
    ("product_parts", "Which parts (part numbers please) make up the HEX3 extruder?",
     {"ids": ["p5740", "p5741", "p5742", "p5743", "p5744", "p5745", "p5746", "p5747"]}),
    ("product_parts", "I need to pull a kit for one NZH4 hotend - what are all the part numbers that go into it?",
     {"ids": ["p5748", "p5749", "p5750", "p5751", "p5752", "p5743", "p5753", "p5754", "p5756", "p5755"]}),
    ("product_parts", "what parts does the BWX2 consist of?",
     {"ids": ["p5757", "p5742", "p5758", "p5745", "p5759", "p5756"]}),
    ("product_parts", "On the HEX3, which parts get used in the step where the stepper motor is bolted to the housing?",
     {"ids": ["p5747", "p5745"]}),
    # before_after
    ("before_after", "What has to be finished immediately before the stepper motor gets bolted onto the HEX3?",
     {"all": ["Fit drive gear", "Insert tension spring"], "none": ["Feed test"]}),
    ("before_after", "on the HEX3, once the idler arm is on its pin, what's the next thing that follows directly from that?",
     {"all": ["Insert tension spring"], "none": ["Press needle bearing", "Feed test"]}),
    ("before_after", "Before I can do the feed test on a HEX3, does the needle bearing have to be pressed in already?", {"yes": True}),
    ("before_after", "NZH4: which steps have to be done right before the silicone sock can go on?",
     {"all": ["Insert heater cartridge", "Fit thermistor", "Tighten nozzle"], "none": ["Press heatsink", "Heat-up test"]}),
    ("before_after", "In the hotend routing, what comes directly after screwing the heat break in?",
     {"all": ["Tighten nozzle", "Press heatsink"], "none": ["Insert heater cartridge", "Fit thermistor"]}),
    ("before_after", "does the PTFE liner on the NZH4 have to wait until the thermistor has been fitted?", {"yes": False}),
    ("before_after", "On the BWX2, after the idler bearing has been pushed onto the lever pin, what's the very next step?",
     {"all": ["Bolt lever to motor"], "none": ["Grip check"]}),
    # times
    ("times", "How long does it take in total to assemble one HEX3?", {"pattern": r"\b395\b"}),
    ("times", "total assembly time for the NZH4 hotend?", {"pattern": r"\b365\b"}),
    ("times", "How much time is planned for bolting the stepper motor onto the HEX3 housing?", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "how long is the HEX3 feed test supposed to take", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "How many seconds is step 5 on the NZH4?", {"pattern": r"\b50\b"}),
    ("times", "the heat-up test at the end of the hotend build, how long does that run?", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "NZH4 - time for pressing the heatsink on?", {"pattern": r"\b45\b"}),
    # counts
    ("counts", "How many steps are there in the HEX3 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many operations does the NZH4 hotend have altogether", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "Number of steps in the BWX2 instruction?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does the HEX3 need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many distinct tools show up in the BWX2 instructions?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different parts go into an NZH4?", {"pattern": r"\b10\b|\bten\b"}),
    # products_using
    ("products_using", "Which of our products need the 1.5 mm hex key?", {"pattern": both("hex3", "nzh4", "bwx2")}),
    ("products_using", "what gets built with the arbor press?", {"pattern": both("hex3", "nzh4"), "none": ["BWX2"]}),
    ("products_using", "Which products is the torque wrench used on?", {"pattern": both("nzh4", "bwx2"), "none": ["HEX3"]}),
    ("products_using", "which products use part p5745?", {"pattern": both("hex3", "bwx2"), "none": ["NZH4"]}),
    ("products_using", "Where does the PTFE liner p5756 get used - which products?", {"pattern": both("nzh4", "bwx2"), "none": ["HEX3"]}),
    ("products_using", "the filament feed tester, which builds need it?", {"pattern": both("hex3", "bwx2"), "none": ["NZH4"]}),
    # loose_step
    ("loose_step", "on the HEX3, which step is the one where the spring goes in between the arm and the housing?", {"all": ["Insert tension spring"]}),
    ("loose_step", "NZH4: which step is the bit where you slide the temperature sensor into its hole?", {"pattern": r"fit thermistor|step 4\b"}),
    ("loose_step", "For the hotend, which operation is pulling the cover over the heater block?", {"all": ["Fit silicone sock"]}),
    ("loose_step", "BWX2 - what's the step called where the fitting for the tube gets threaded into the outlet?", {"all": ["Screw in push-fit coupling"]}),
    ("loose_step", "what tool do I use for the bit where the bearing gets pressed into the HEX3 housing?", {"all": ["arbor press"]}),
    ("loose_step", "In the BWX2 instructions, which step is where you tug on the filament to see whether it's held properly?", {"all": ["Grip check"]}),
    # part_ref
    ("part_ref", "what is p5751 for?", {"all": ["clamp screw"]}),
    ("part_ref", "how many of p5745 go on one HEX3?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "How many p5745 screws does the BWX2 take?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "what's part p5743 and which products is it in?", {"all": ["set screw"], "pattern": both("hex3", "nzh4")}),
    ("part_ref", "p5759 - what is that part?", {"all": ["push-fit coupling"]}),
    # refuse
    ("refuse", "What torque should the nozzle be tightened to on the NZH4?", {"refuse": True}),
    ("refuse", "who supplies the stepper motor that goes on the HEX3?", {"refuse": True}),
    ("refuse", "How long does a BWX2 take to build in total?", {"refuse": True}),
    ("refuse", "how long should fitting the idler bearing on the BWX2 take?", {"refuse": True}),
    ("refuse", "What does the heater cartridge for the NZH4 cost?", {"refuse": True}),
    ("refuse", "What filament diameter is the BWX2 bowden extruder made for?", {"refuse": True}),
    ("refuse", "What wattage is the heater cartridge in the hotend?", {"refuse": True}),
    ("refuse", "what gear ratio does the HEX3 drive end up with?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
