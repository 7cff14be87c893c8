"""Write questions.jsonl of the blind605 held-out set (run from this folder).

    python make_questions.py

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, in any order."""
    return "(?s)^" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


TIM8_TOOLS = ["motor fixture", "bearing press", "rotor guide", "brush tweezers", "torque driver",
              "ESD tweezers", "crimp pliers", "motor test stand"]
IDG4_TOOLS = ["gearbox fixture", "bearing press", "shaft guide", "grease gun", "gear arbor", "torque driver",
              "dial gauge"]
SKH6_TOOLS = ["key fixture", "ESD tweezers", "adhesive dispenser", "soldering iron", "spring hook",
              "torque driver", "continuity tester"]
MSK3_TOOLS = ["key nest", "magnet press", "threading needle", "crimp pliers", "clip pliers", "force gauge"]

TIM8_PARTS = ["p15422", "p15423", "p15424", "p15425", "p15426", "p15420", "p15427", "p15428"]
IDG4_PARTS = ["p15429", "p15424", "p15430", "p15431", "p15432", "p15420"]
SKH6_PARTS = ["p15433", "p15434", "p15421", "p15435", "p15436", "p15420"]
MSK3_PARTS = ["p15437", "p15421", "p15438", "p15439"]

Q = [
    # first_last
    ("first_last", "What's the first job when a TIM8 incline motor comes onto the line?",
     {"all": ["Mount motor housing"], "none": ["Run test"]}),
    ("first_last", "And the last thing done to a TIM8 before it's off the line?",
     {"all": ["Run test"], "none": ["Mount motor housing"]}),
    ("first_last", "What do we finish the incline drive gearbox with?",
     {"all": ["Backlash check"], "none": ["Clamp gear housing"]}),
    ("first_last", "SKH6 key holder - which step gets it started?",
     {"all": ["Mount holder base"], "none": ["Continuity test"]}),
    ("first_last", "Closing operation on the safety key holder?",
     {"all": ["Continuity test"], "none": ["Mount holder base"]}),
    ("first_last", "What's step one on the MSK3 key?",
     {"all": ["Load key body"], "none": ["Pull test"]}),
    # product_tools
    ("product_tools", "Which tools do I have to stage for the TIM8 motor line?", {"all": TIM8_TOOLS}),
    ("product_tools", "Tool list for the gearbox, IDG4, please.", {"all": IDG4_TOOLS}),
    ("product_tools", "What tools does the key holder build use, start to finish?", {"all": SKH6_TOOLS}),
    ("product_tools", "Everything in the way of tools I need for MSK3?", {"all": MSK3_TOOLS}),
    ("product_tools", "Do we need a torque driver anywhere on the magnetic safety key?", {"yes": False}),
    # product_parts
    ("product_parts", "Give me the full parts list for TIM8 with part numbers.", {"ids": TIM8_PARTS}),
    ("product_parts", "Which part numbers go into an IDG4?", {"ids": IDG4_PARTS}),
    ("product_parts", "What parts does one SKH6 holder eat up?", {"ids": SKH6_PARTS}),
    ("product_parts", "Parts for the magnetic safety key?", {"ids": MSK3_PARTS}),
    # before_after
    ("before_after", "On the incline motor, which ops feed straight into mounting the end cap?",
     {"all": ["Insert rotor", "Fit carbon brushes"],
      "none": ["Press worm gear", "Fit limit switch", "Crimp motor leads", "Run test"]}),
    ("before_after", "Once op 50 is done on TIM8, what can start right after it?",
     {"all": ["Press worm gear", "Fit limit switch"], "none": ["Crimp motor leads", "Run test"]}),
    ("before_after", "Before the TIM8 leads get crimped, what all has to be finished?",
     {"all": ["Mount motor housing", "Press rotor bearing", "Insert rotor", "Fit carbon brushes", "Mount end cap",
              "Press worm gear", "Fit limit switch"], "none": ["Run test"]}),
    ("before_after", "On IDG4, does greasing the cavity have to wait for the input bearing?", {"yes": False}),
    ("before_after", "What directly follows fitting the return spring on the SKH6?",
     {"all": ["Close key seat cover"], "none": ["Solder switch leads", "Insert reed switch"]}),
    ("before_after", "What has to be complete before we can close the key seat cover?",
     {"all": ["Solder switch leads", "Fit return spring"], "none": ["Continuity test"]}),
    ("before_after", "msk3: what comes right after the lanyard gets threaded?",
     {"all": ["Crimp cord ends"], "none": ["Pull test"]}),
    # times
    ("times", "How long is op 80 on TIM8?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "Total build time for one TIM8, all ops added up?",
     {"pattern": r"\b650\b|\b10 min(ute)?s? (and )?50\b|\b10\.8\d* min"}),
    ("times", "IDG4 step 7 - how many seconds is that?", {"pattern": r"\b90\b"}),
    ("times", "What's the total work content on the gearbox?", {"pattern": r"\b325\b|\b5 min(ute)?s? (and )?25\b"}),
    ("times", "How long does threading the cord take on the MSK3?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "Add up all the MSK3 step times for me.", {"pattern": r"\b285\b|\b4 min(ute)?s? (and )?45\b"}),
    ("times", "How long does the brush job on the incline motor take?", {"pattern": r"\b50(\.0)? ?(s\b|sec)"}),
    # counts
    ("counts", "How many ops are on the TIM8 routing?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "Step count on IDG4?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many steps does it take to build the magnetic key?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does the TIM8 need?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many distinct part numbers are in the SKH6?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Number of different part numbers on MSK3?", {"pattern": r"\b4\b|\bfour\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?",
     {"pattern": prods("tim8", "idg4", "skh6"), "none": ["msk3"]}),
    ("products_using", "Which builds need the bearing press?",
     {"pattern": prods("tim8", "idg4"), "none": ["skh6", "msk3"]}),
    ("products_using", "Crimp pliers - what products are they used on?",
     {"pattern": prods("tim8", "msk3"), "none": ["idg4", "skh6"]}),
    ("products_using", "Who's using ESD tweezers?",
     {"pattern": prods("tim8", "skh6"), "none": ["idg4", "msk3"]}),
    ("products_using", "Which products take the disc magnet?",
     {"pattern": prods("skh6", "msk3"), "none": ["tim8", "idg4"]}),
    ("products_using", "p15424 is fitted in which products?",
     {"pattern": prods("tim8", "idg4"), "none": ["skh6", "msk3"]}),
    # loose_step
    ("loose_step", "On TIM8, which op is the one where the rotor gets slid into the stator?",
     {"all": ["Insert rotor"]}),
    ("loose_step", "What tool do they use on the gearbox when the grease goes in?", {"all": ["grease gun"]}),
    ("loose_step", "SKH6: when the magnet gets glued in, what's the tool?", {"all": ["adhesive dispenser"]}),
    ("loose_step", "MSK3, the bit where the two cord ends get squeezed into a loop - how long?",
     {"pattern": r"\b45\b"}),
    ("loose_step", "Which IDG4 step is the one where the gear gets meshed with the worm?",
     {"all": ["Mount spur gear"]}),
    ("loose_step", "TIM8: the job where the switch gets clipped on - which part number goes in there?",
     {"ids": ["p15428"]}),
    # part_ref
    ("part_ref", "What's p15427?", {"all": ["worm gear"]}),
    ("part_ref", "How many p15420 go into one IDG4?", {"pattern": r"\b6\b|\bsix\b"}),
    ("part_ref", "Where does p15439 get fitted?", {"all": ["clothing clip"], "pattern": r"\bmsk3\b|magnetic safety key"}),
    ("part_ref", "p15433 is the base part of which product?",
     {"pattern": r"\bskh6\b|safety key holder", "none": ["tim8", "idg4", "msk3"]}),
    ("part_ref", "How many of p15425 per TIM8?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "How long does it take to build one SKH6?", {"refuse": True}),
    ("refuse", "How long is the solder job on the key holder?", {"refuse": True}),
    ("refuse", "What torque do the end cap screws on the TIM8 get?", {"refuse": True}),
    ("refuse", "Who supplies the reed switch for the key holder?", {"refuse": True}),
    ("refuse", "How many IDG4 gearboxes do we turn out per shift?", {"refuse": True}),
    ("refuse", "What pull force does the MSK3 key have to hold in the pull test?", {"refuse": True}),
    ("refuse", "What's the maximum backlash allowed on the IDG4?", {"refuse": True}),
    ("refuse", "What's the rated current of the TIM8 motor?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
