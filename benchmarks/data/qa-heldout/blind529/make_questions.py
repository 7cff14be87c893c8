"""Write questions.jsonl of the blind529 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

MDR3_PARTS = ["p14160", "p14161", "p14162", "p14163", "p14164", "p14165", "p14166"]
ERM4_PARTS = ["p14167", "p14168", "p14169", "p14170", "p14171", "p14164", "p14172"]
SCV6_PARTS = ["p14173", "p14174", "p14175", "p14176", "p14177"]
BCV8_PARTS = ["p14178", "p14179", "p14175", "p14176"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building an MDR3?", {"all": ["Load register housing"]}),
    ("first_last", "Which operation closes out the ERM4 encoder assembly?", {"all": ["Encoder read test"]}),
    ("first_last", "SCV6 - what do we start with?", {"all": ["Load insert body"]}),
    ("first_last", "last step on the BCV8 ball check insert?", {"all": ["Leak test"]}),
    ("first_last", "What is the final operation for the magnetic-drive register MDR3?", {"all": ["Register run test"]}),
    ("first_last", "Where does the SCV6 routing end, which op is the last one?", {"all": ["Laser mark"]}),
    # product_tools
    ("product_tools", "Which tools do I need to stage for building the MDR3 register?",
     {"all": ["assembly nest", "magnet press", "gear tweezers", "dial jig", "ultrasonic welder", "torque driver",
              "register test rig"]}),
    ("product_tools", "What tooling shows up in the ERM4 instruction, all of it?",
     {"all": ["assembly nest", "ESD tweezers", "soldering iron", "gland wrench", "potting dispenser",
              "torque driver", "ultrasonic welder", "M-Bus reader"]}),
    ("product_tools", "List every tool the SCV6 check valve insert needs.",
     {"all": ["insert nest", "poppet gripper", "spring loader", "O-ring cone", "seal press", "leak test bench",
              "laser marker"]}),
    ("product_tools", "What equipment is used over the whole BCV8 job?",
     {"all": ["insert nest", "ball feeder", "spring loader", "crimping press", "O-ring cone", "leak test bench"]}),
    ("product_tools", "erm4 tools?",
     {"all": ["assembly nest", "ESD tweezers", "soldering iron", "gland wrench", "potting dispenser",
              "torque driver", "ultrasonic welder", "M-Bus reader"]}),
    # product_parts
    ("product_parts", "Give me the full parts list for MDR3 with part numbers.", {"ids": MDR3_PARTS}),
    ("product_parts", "Which parts go into an ERM4 encoder register?", {"ids": ERM4_PARTS}),
    ("product_parts", "What components does the SCV6 insert consist of?", {"ids": SCV6_PARTS}),
    ("product_parts", "bill of materials for BCV8 please", {"ids": BCV8_PARTS}),
    # before_after
    ("before_after", "On MDR3, what has to be finished right before the counter can be zeroed?",
     {"all": ["Fit gear train", "Mount dial plate"], "none": ["Weld lens cover", "Register run test"]}),
    ("before_after", "In ERM4, what must be completed before the M-Bus cable can be soldered on?",
     {"all": ["Mount sensor board", "Fit cable gland"], "none": ["Pot electronics", "Screw on top cover"]}),
    ("before_after", "SCV6: what comes straight after the spring retainer is pressed in?",
     {"all": ["Leak test"], "none": ["Fit poppet", "Fit O-rings"]}),
    ("before_after", "Which MDR3 operations all have to be done, directly or indirectly, before the protective lid "
     "gets screwed on?",
     {"all": ["Load register housing", "Insert drive magnet", "Fit gear train", "Mount dial plate",
              "Set counter to zero", "Weld lens cover"], "none": ["Register run test"]}),
    ("before_after", "Does fitting the O-rings on SCV6 have to wait for the poppet to go in?", {"yes": False}),
    ("before_after", "What is op 40 on SCV6 waiting for?",
     {"all": ["Load insert body"], "none": ["Fit poppet", "Insert spring"]}),
    ("before_after", "On BCV8, what does the crimping of the sleeve end wait for?",
     {"all": ["Insert spring"], "none": ["Fit O-ring", "Leak test"]}),
    # times
    ("times", "How long does step 3 of MDR3 take?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "What's the total assembly time for one MDR3?", {"pattern": r"\b430\b|\b7 ?min(utes?)? (and )?10"}),
    ("times", "How much time is allowed for the leak test on the SCV6?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "Total work content of SCV6, all ops added up?", {"pattern": r"\b235\b"}),
    ("times", "On BCV8, how long is the bit where the sleeve rim gets rolled over?", {"pattern": r"\b40\b"}),
    ("times", "How long does a whole BCV8 take to put together?", {"pattern": r"\b200\b|\b3 ?min(utes?)? (and )?20"}),
    ("times", "time for welding the lens cover on MDR3?", {"pattern": r"\b50\b"}),
    # counts
    ("counts", "How many steps are in the MDR3 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many operations does the BCV8 instruction have?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different part numbers go into SCV6?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many distinct tools does the MDR3 need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Count the tools used on ERM4 for me.", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many parts are listed for the BCV8?", {"pattern": r"\b4\b|\bfour\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?",
     {"all": ["MDR3", "ERM4"], "none": ["SCV6", "BCV8"]}),
    ("products_using", "Where is the spring loader needed, which products?",
     {"all": ["SCV6", "BCV8"], "none": ["MDR3", "ERM4"]}),
    ("products_using", "Which assemblies call for the self-tapping screws p14164?",
     {"all": ["MDR3", "ERM4"], "none": ["SCV6", "BCV8"]}),
    ("products_using", "What products go over the leak test bench?",
     {"all": ["SCV6", "BCV8"], "none": ["MDR3", "ERM4"]}),
    ("products_using", "Which products are loaded in the assembly nest?",
     {"all": ["MDR3", "ERM4"], "none": ["SCV6", "BCV8"]}),
    ("products_using", "In which products is part p14176 fitted?",
     {"all": ["SCV6", "BCV8"], "none": ["MDR3", "ERM4"]}),
    # loose_step
    ("loose_step", "In MDR3, which step is the one where the magnet gets pushed into the hub?",
     {"all": ["Insert drive magnet"]}),
    ("loose_step", "ERM4: which step is it where the board compartment gets filled up with compound?",
     {"all": ["Pot electronics"]}),
    ("loose_step", "On SCV6, the op where the rings go into the outer grooves - what is it called and what tool?",
     {"all": ["Fit O-rings", "O-ring cone"]}),
    ("loose_step", "BCV8, the bit where the ball drops onto the seat: what part goes in there?", {"ids": ["p14179"]}),
    ("loose_step", "MDR3: what tool is used where the counter is turned back to 00000?", {"all": ["gear tweezers"]}),
    ("loose_step", "In ERM4, what does the step where the seal goes over the screw heads wait for?",
     {"all": ["Screw on top cover"], "none": ["Pot electronics", "Encoder read test"]}),
    # part_ref
    ("part_ref", "What is p14170 for?", {"all": ["cable gland"]}),
    ("part_ref", "How many of part p14164 go into one MDR3?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which step of SCV6 uses p14177?", {"all": ["Press spring retainer"]}),
    ("part_ref", "what is p14176 and how many does an SCV6 take?", {"all": ["O-ring"], "pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p14162 - which product and which step is it used in?", {"all": ["MDR3", "Fit gear train"]}),
    # refuse
    ("refuse", "What torque are the MDR3 lid screws tightened to?", {"refuse": True}),
    ("refuse", "How long does the encoder read test on ERM4 take?", {"refuse": True}),
    ("refuse", "What's the total assembly time of an ERM4?", {"refuse": True}),
    ("refuse", "Who supplies the drive magnet for MDR3?", {"refuse": True}),
    ("refuse", "What test pressure is used in the BCV8 leak test?", {"refuse": True}),
    ("refuse", "What is the part number of the roller counter in the MDR3?", {"refuse": True}),
    ("refuse", "How many MDR3 registers do we build per shift?", {"refuse": True}),
    ("refuse", "How long does the potting compound on ERM4 need to cure?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
