"""Write questions.jsonl of the blind285 held-out set (run from this folder)."""

import json
from pathlib import Path

EMC4 = [f"p{n}" for n in range(10100, 10108)]
DCU3 = ["p10107", "p10108", "p10109", "p10110", "p10111", "p10112", "p10113"]
HMD2 = ["p10107", "p10114", "p10115", "p10116", "p10117", "p10118"]

Q = [
    # first_last 6
    ("first_last", "What's the very first thing done when building the EMC4 controller?", {"all": ["Mount heatsink"]}),
    ("first_last", "Which operation ends the EMC4 routing?", {"all": ["Run test"]}),
    ("first_last", "On the DCU3 display, what do you start with?", {"all": ["Load front bezel"]}),
    ("first_last", "last op for dcu3?", {"all": ["Display test"]}),
    ("first_last", "How does the HMD2 handlebar remote assembly begin?", {"all": ["Clamp remote housing"]}),
    ("first_last", "What is the final step on the HMD2?", {"all": ["Key test"]}),
    # product_tools 5
    ("product_tools", "Which tools do I need to build an EMC4?",
     {"all": ["controller fixture", "ESD tweezers", "torque driver", "soldering iron", "motor test bench"]}),
    ("product_tools", "List all the tooling used on the DCU3 colour display line.",
     {"all": ["display nest", "glass press", "ESD tweezers", "button press", "torque driver", "programming station", "display tester"]}),
    ("product_tools", "What equipment does the handlebar remote HMD2 call for?",
     {"all": ["assembly fixture", "button press", "ESD tweezers", "crimping pliers", "torque driver", "display tester"]}),
    ("product_tools", "Does the EMC4 controller need a soldering iron anywhere?", {"yes": True}),
    ("product_tools", "Is a crimping tool used when assembling the DCU3?", {"yes": False}),
    # product_parts 4
    ("product_parts", "What parts go into the EMC4 motor controller?", {"ids": EMC4}),
    ("product_parts", "Give me the bill of materials for DCU3.", {"ids": DCU3}),
    ("product_parts", "Which components make up the HMD2 remote?", {"ids": HMD2}),
    ("product_parts", "What is the base part of the DCU3 display?", {"ids": ["p10108"], "all": ["bezel"]}),
    # before_after 7
    ("before_after", "On EMC4, what has to be finished before the phase wires can be soldered?",
     {"all": ["Screw power board", "Fit logic board"], "none": ["Run test", "Close housing"]}),
    ("before_after", "What comes straight after closing the housing on the EMC4?",
     {"all": ["Run test"], "none": ["Solder phase wires"]}),
    ("before_after", "Which EMC4 steps can start as soon as the heatsink is mounted?",
     {"all": ["Fit power board", "Fit logic board"], "none": ["Run test", "Close housing"]}),
    ("before_after", "For DCU3, which ops must be done before the display board can go in?",
     {"all": ["Fit LCD panel", "Insert button caps"], "none": ["Flash firmware", "Display test", "Close rear cover"]}),
    ("before_after", "Once the rear cover is closed on the DCU3, what's next?",
     {"all": ["Flash firmware"], "none": ["Mount display board"]}),
    ("before_after", "On the HMD2, what do we do right after fitting the remote board?",
     {"all": ["Crimp handlebar cable"], "none": ["Insert keypad membrane"]}),
    ("before_after", "Can the EMC4 run test be started before the logic board is fitted?", {"yes": False}),
    # times 7
    ("times", "How long does step 5 of EMC4 take?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "What's the total assembly time for the EMC4 controller?", {"pattern": r"\b525\b|8\.75 min"}),
    ("times", "How much time is planned for screwing down the power board on EMC4?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "Time for op 70 on the DCU3?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "How long does it take to build one DCU3 display from start to finish?", {"pattern": r"\b300\b|\b5 min"}),
    ("times", "How many seconds does bonding the cover glass take on the DCU3?", {"pattern": r"\b35\b"}),
    ("times", "How long does the run test on the EMC4 last?", {"pattern": r"\b180\b|\b3 min"}),
    # counts 6
    ("counts", "How many steps are there in the EMC4 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations does the DCU3 have?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools are used on the HMD2?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct part numbers does the EMC4 use?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does the DCU3 line need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Number of steps in the handlebar remote instruction?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using 6
    ("products_using", "Which products use the torque driver?",
     {"pattern": r"(?=[\s\S]*\bEMC4\b)(?=[\s\S]*\bDCU3\b)(?=[\s\S]*\bHMD2\b)"}),
    ("products_using", "Where is the button press needed?",
     {"pattern": r"(?=[\s\S]*\bDCU3\b)(?=[\s\S]*\bHMD2\b)", "none": ["EMC4"]}),
    ("products_using", "What products is the display tester used for?",
     {"pattern": r"(?=[\s\S]*\bDCU3\b)(?=[\s\S]*\bHMD2\b)", "none": ["EMC4"]}),
    ("products_using", "Which assemblies contain the M2 screws p10107?",
     {"pattern": r"(?=[\s\S]*\bEMC4\b)(?=[\s\S]*\bDCU3\b)(?=[\s\S]*\bHMD2\b)"}),
    ("products_using", "Which of our products need ESD tweezers?",
     {"pattern": r"(?=[\s\S]*\bEMC4\b)(?=[\s\S]*\bDCU3\b)(?=[\s\S]*\bHMD2\b)"}),
    ("products_using", "Which product uses the soldering iron?", {"pattern": r"\bEMC4\b", "none": ["DCU3", "HMD2"]}),
    # loose_step 6
    ("loose_step", "On the EMC4, what tool is used where the motor wires get soldered on?", {"all": ["soldering iron"]}),
    ("loose_step", "Which part goes in when the glass gets glued into the DCU3 bezel?", {"ids": ["p10109"]}),
    ("loose_step", "In the DCU3, what tool is used for loading the software onto the display?", {"all": ["programming station"]}),
    ("loose_step", "On the HMD2, which tool is used for the bit where the cable connector is crimped?", {"all": ["crimping pliers"]}),
    ("loose_step", "How long is the part of the DCU3 routing where the buttons are pressed in?", {"pattern": r"\b20\b"}),
    ("loose_step", "What gets fitted when the EMC4 cover is closed up?", {"ids": ["p10106", "p10107"]}),
    # part_ref 5
    ("part_ref", "What is p10105 used for?", {"all": ["phase wire"]}),
    ("part_ref", "How many of p10111 go into one DCU3?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "How many p10103 screws does the EMC4 take?", {"pattern": r"\b6\b|\bsix\b"}),
    ("part_ref", "In which step is p10117 installed?", {"all": ["Crimp handlebar cable"]}),
    ("part_ref", "What is part p10110?", {"all": ["LCD panel"]}),
    # refuse 8
    ("refuse", "What torque should the EMC4 housing screws be tightened to?", {"refuse": True}),
    ("refuse", "Which solder alloy is used on the phase wires?", {"refuse": True}),
    ("refuse", "What firmware version gets flashed onto the DCU3?", {"refuse": True}),
    ("refuse", "How long does the HMD2 key test take?", {"refuse": True}),
    ("refuse", "Who is the supplier of the LCD panel?", {"refuse": True}),
    ("refuse", "What is the hourly output of the DCU3 line?", {"refuse": True}),
    ("refuse", "What does the EMC4 controller cost to build?", {"refuse": True}),
    ("refuse", "What temperature is the soldering iron set to?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(Path(__file__).resolve().parent / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
