"""Write questions.jsonl of the blind10 held-out set (run from this folder: python3 make_questions.py).

Expectations follow the committed documents in docs/ as the knowledge base holds them (checked with
`assemplanner kb show WWM6 / FIJ3 / ALT8 / OPM9`): times in seconds, counts as tolerant patterns,
part lists as exact `ids`, before/after with `none` for the steps that must not be named.
"""
from __future__ import annotations

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def secs(n: int) -> str:
    return rf"\b{n}\s*(s|sec|secs|seconds?)\b"


def count(n: int, word: str, what: str) -> str:
    return rf"\b({n}|{word})\b.*\b({what})"


STEPS = r"steps?|operations?|ops?\b|work steps?|tasks?"
PARTS = r"parts?|part numbers?|components?|distinct|different|unique"
TOOLS = r"tools?|tooling|distinct|different"

WWM6_TOOLS = ["wiper motor nest", "arbor press", "armature guide sleeve", "brush retracting tool",
              "electric screwdriver", "grease dispenser", "socket wrench", "motor test bench"]
FIJ3_TOOLS = ["collet fixture", "clean-room tweezers", "coil press", "nozzle nut socket", "O-ring cone",
              "arbor press", "injector flow bench"]
ALT8_TOOLS = ["alternator fixture", "bearing press", "rotor gripper", "stator nest", "electric screwdriver",
              "torque wrench", "alternator test bench"]
OPM9_TOOLS = ["pump fixture", "feeler gauge", "torque wrench", "hydraulic press", "hand crank"]

Q: list[tuple[str, str, dict]] = [
    # ------------------------------------------------------------------ first_last (7)
    ("first_last", "Hi there, could you tell me what the very first thing is that we do when we start building the wiper motor?",
     {"all": ["Load gear housing"]}),
    ("first_last", "I'd like to know which operation wraps up the wiper motor assembly, i.e. what's the last thing that happens before it leaves the cell?",
     {"all": ["Run-in test"]}),
    ("first_last", "Sorry to bother you, but which step kicks off the fuel injector build?",
     {"all": ["Load injector body"]}),
    ("first_last", "Could you let me know what the final operation on the injector is? I'm putting together the end-of-line checklist.",
     {"all": ["Flow test"]}),
    ("first_last", "When the alternator's nearly finished, what's the closing operation on it, if you don't mind me asking?",
     {"all": ["Output test"]}),
    ("first_last", "I'm new to the oil pump line, so I'd appreciate it if you could tell me what the opening step of the job is.",
     {"all": ["Place pump housing"]}),
    ("first_last", "What's the last thing the operator does on OPM9 before it's considered done?",
     {"all": ["Rotation check"]}),
    # ------------------------------------------------------------------ product_tools (6)
    ("product_tools", "Could you give me a rundown of all the tooling we'd need at the station to put together a complete wiper motor?",
     {"all": WWM6_TOOLS}),
    ("product_tools", "I'm setting up a second clean-room bench for the fuel injector, so I'd like to know which tools it has to have on it.",
     {"all": FIJ3_TOOLS}),
    ("product_tools", "Would you mind listing every tool that's used somewhere in the alternator routing?",
     {"all": ALT8_TOOLS}),
    ("product_tools", "What equipment does the operator need to build the oil pump from start to finish? Just the tools, please.",
     {"all": OPM9_TOOLS}),
    ("product_tools", "Quick one: on the injector, which tool do they use for fitting the solenoid coil?",
     {"all": ["coil press"]}),
    ("product_tools", "I'd like to double-check something - on the alternator, what tool's called for when the pulley goes on at op 80?",
     {"all": ["torque wrench"]}),
    # ------------------------------------------------------------------ product_parts (5)
    ("product_parts", "Could you pull together the full list of part numbers that go into the fuel injector? I need it for the kitting sheet.",
     {"ids": [f"p{n}" for n in range(2821, 2831)]}),
    ("product_parts", "I'd like to know every component, with its part number, that's needed for one oil pump.",
     {"ids": ["p2850"] + [f"p{n}" for n in range(2861, 2871)]}),
    ("product_parts", "Would you be able to tell me which parts the wiper motor's bill of materials covers, across all of its operations?",
     {"ids": [f"p{n}" for n in range(2801, 2813)]}),
    ("product_parts", "For the alternator, which parts get used at op 20? I'm trying to work out what goes in the bin at that station.",
     {"ids": ["p2842", "p2843"]}),
    ("product_parts", "Which part numbers are consumed when they close up the gear cover on the wiper motor?",
     {"ids": ["p2807", "p2811", "p2812"]}),
    # ------------------------------------------------------------------ before_after (9)
    ("before_after", "On the wiper motor, what has to be done immediately before they mount the pole housing? Only the steps right before it, please.",
     {"all": ["Insert armature", "Fit brush holder"], "none": ["Press armature bearing", "Load gear housing"]}),
    ("before_after", "Once the worm wheel's been installed on the wiper motor (op 60), what comes straight after it?",
     {"all": ["Attach crank arm", "Close gear cover"], "none": ["Run-in test"]}),
    ("before_after", "I'd like to know everything that has to be finished, directly or further upstream, before op 50 can start on the wiper motor.",
     {"all": ["Load gear housing", "Press armature bearing", "Insert armature", "Fit brush holder"],
      "none": ["Install worm wheel", "Attach crank arm", "Close gear cover", "Run-in test"]}),
    ("before_after", "Could you tell me which steps feed directly into step 4 of the fuel injector?",
     {"all": ["Insert nozzle needle", "Fit solenoid coil"], "none": ["Load injector body", "Press inlet filter"]}),
    ("before_after", "After the injector body's been loaded, which operations can be started straight away as the next ones?",
     {"all": ["Insert nozzle needle", "Fit solenoid coil", "Press inlet filter"],
      "none": ["Set return spring", "Flow test"]}),
    ("before_after", "Just so I've got the whole chain: which steps on the injector have to be complete, all the way back, before the nozzle nut gets tightened?",
     {"all": ["Load injector body", "Insert nozzle needle", "Fit solenoid coil", "Set return spring"],
      "none": ["Press inlet filter", "Fit O-rings", "Flow test"]}),
    ("before_after", "On the alternator, what's op 60 waiting on directly? I don't need the whole history, just its immediate predecessors.",
     {"all": ["Install rotor", "Mount rectifier"],
      "none": ["Press front bearing", "Fit stator", "Mount drive-end bracket"]}),
    ("before_after", "If op 40 on the alternator gets held up, which later operations would end up waiting on it, directly or indirectly?",
     {"all": ["Mount rectifier", "Join brackets", "Fit voltage regulator", "Install pulley", "Fit rear cover", "Output test"],
      "none": ["Install rotor", "Press front bearing", "Mount drive-end bracket"]}),
    ("before_after", "On the oil pump, what's the very next step once the relief valve's been put in?",
     {"all": ["Mount pump cover"], "none": ["Press drive gear", "Rotation check"]}),
    # ------------------------------------------------------------------ times (9)
    ("times", "Could you tell me how long op 30 on the wiper motor is supposed to take?",
     {"pattern": secs(35)}),
    ("times", "I'd like to know the total assembly time for one wiper motor, all operations added up.",
     {"pattern": secs(320)}),
    ("times", "How much time is allowed for closing the gear cover on the wiper motor, if you wouldn't mind checking?",
     {"pattern": secs(50)}),
    ("times", "What's the standard time for step 2 on the fuel injector? I'd like it in seconds if that's possible.",
     {"pattern": secs(45)}),
    ("times", "I'm trying to balance the injector line, so how long does the flow test take, roughly?",
     {"pattern": secs(120)}),
    ("times", "Could you add up the work content of the whole fuel injector routing for me?",
     {"pattern": secs(345)}),
    ("times", "I was wondering how long joining the brackets takes on the alternator.",
     {"pattern": secs(90)}),
    ("times", "What's the time for fitting the voltage regulator on the alternator?",
     {"pattern": secs(40)}),
    ("times", "Could you tell me what one alternator adds up to in total assembly time?",
     {"pattern": secs(515)}),
    # ------------------------------------------------------------------ counts (7)
    ("counts", "I'd like to know how many steps there are in the wiper motor routing altogether.",
     {"pattern": count(9, "nine", STEPS)}),
    ("counts", "How many different tools does the wiper motor need, counting each tool only once?",
     {"pattern": count(8, "eight", TOOLS)}),
    ("counts", "Could you tell me how many distinct part numbers go into the fuel injector?",
     {"pattern": count(10, "ten", PARTS)}),
    ("counts", "How many operations does the alternator routing have, start to finish?",
     {"pattern": count(10, "ten", STEPS)}),
    ("counts", "Just so I can size the tool board: how many different tools are used on the alternator?",
     {"pattern": count(7, "seven", TOOLS)}),
    ("counts", "How many work steps is the oil pump work instruction broken down into?",
     {"pattern": count(7, "seven", STEPS)}),
    ("counts", "I'd like to know how many different part numbers the oil pump is made up of, please.",
     {"pattern": count(11, "eleven", PARTS)}),
    # ------------------------------------------------------------------ products_using (8)
    ("products_using", "Which of our products need the arbor press at some point in their build?",
     {"all": ["WWM6", "FIJ3"], "none": ["ALT8", "OPM9"]}),
    ("products_using", "Could you tell me which assemblies the torque wrench gets used on? We're due for a calibration round.",
     {"all": ["ALT8", "OPM9"], "none": ["WWM6", "FIJ3"]}),
    ("products_using", "I'd like to know where the electric screwdriver is used - which products call for it?",
     {"all": ["WWM6", "ALT8"], "none": ["FIJ3", "OPM9"]}),
    ("products_using", "Sorry if this is a silly one, but which of our products is part p2850 actually built into?",
     {"all": ["ALT8", "OPM9"], "none": ["WWM6", "FIJ3"]}),
    ("products_using", "The M6 hex flange bolts are on back-order - could you tell me which of our products would be affected?",
     {"all": ["ALT8", "OPM9"], "none": ["WWM6", "FIJ3"]}),
    ("products_using", "Does anything use the clean-room tweezers? If so, which product or products?",
     {"all": ["FIJ3"], "none": ["WWM6", "ALT8", "OPM9"]}),
    ("products_using", "We've only got the one feeler gauge - which products actually need it?",
     {"all": ["OPM9"], "none": ["WWM6", "FIJ3", "ALT8"]}),
    ("products_using", "I've got a box of sintered bearings, p2802, left over - which product do they actually get used in?",
     {"all": ["WWM6"], "none": ["FIJ3", "ALT8", "OPM9"]}),
    # ------------------------------------------------------------------ loose_step (7)
    ("loose_step", "At what stage does the crank arm get put onto the wiper motor?",
     {"all": ["Attach crank arm"]}),
    ("loose_step", "Which step on the wiper motor deals with the carbon brushes?",
     {"all": ["Fit brush holder"]}),
    ("loose_step", "Could you tell me at which point the fuel filter gets pressed into the injector?",
     {"all": ["Press inlet filter"]}),
    ("loose_step", "Which step on the injector takes care of checking the spray pattern?",
     {"all": ["Flow test"]}),
    ("loose_step", "I'm not too familiar with the alternator yet - where in the build does the pulley go on?",
     {"all": ["Install pulley"]}),
    ("loose_step", "I'd like to know at which operation the rectifier bridge gets fastened on the alternator.",
     {"all": ["Mount rectifier"]}),
    ("loose_step", "Which step of the oil pump handles the pressure relief valve?",
     {"all": ["Install relief valve"]}),
    # ------------------------------------------------------------------ part_ref (6)
    ("part_ref", "Could you tell me what p2824 is and which product it goes into?",
     {"all": ["solenoid coil", "FIJ3"]}),
    ("part_ref", "I've found a bag of p2807 on the floor - which steps of which product use it?",
     {"all": ["WWM6"],
      "pattern": r"(Mount pole housing|\bop\s*50\b|\bstep\s*5\b)[\s\S]*(Close gear cover|\bop\s*80\b|\bstep\s*8\b)"}),
    ("part_ref", "What's p2870, and at which step does it get fitted?",
     {"all": ["drive gear", "OPM9"], "pattern": r"Press drive gear|\bstep\s*6\b"}),
    ("part_ref", "For the kitting trolley, could you tell me how many of p2829 one fuel injector takes?",
     {"pattern": r"\b(2|two)\b", "all": ["O-ring"]}),
    ("part_ref", "I'd like to know how many p2850 bolts go into a single alternator.",
     {"pattern": r"\b(4|four)\b"}),
    ("part_ref", "Could you confirm for me whether p2861 is the base part of the oil pump? I'd just like to be sure before I set up the nest.",
     {"yes": True}),
    # ------------------------------------------------------------------ refuse (9)
    ("refuse", "What torque should the through-bolts be tightened to when the alternator brackets are joined?",
     {"refuse": True}),
    ("refuse", "Could you tell me what colour the gear cover on the wiper motor is supposed to be?",
     {"refuse": True}),
    ("refuse", "Purchasing asked me, so I'd like to know who we buy the solenoid coil for the fuel injector from.",
     {"refuse": True}),
    ("refuse", "I'd like to know what one oil pump costs us to build, if you've got that to hand.",
     {"refuse": True}),
    ("refuse", "How long does it take to put together a complete oil pump, in total?",
     {"refuse": True}),
    ("refuse", "What's the first step on the starter motor SMR5?",
     {"refuse": True}),
    ("refuse", "Could you tell me what happens at step 12 of the fuel injector?",
     {"refuse": True}),
    ("refuse", "Which grade of grease goes on the worm wheel of the wiper motor?",
     {"refuse": True}),
    ("refuse", "I'm filling in a customer questionnaire - could you tell me what rated output current the alternator's designed for?",
     {"refuse": True}),
]


def main() -> None:
    lines = [json.dumps({"category": c, "question": q, "expect": e}, ensure_ascii=False) for c, q, e in Q]
    (HERE / "questions.jsonl").write_text("\n".join(lines) + "\n", encoding="utf-8")


if __name__ == "__main__":
    main()
