"""Write questions.jsonl of the blind380 held-out set (run from this folder).

    python make_questions.py

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def using(*products: str) -> str:
    """A pattern that needs every product ID as a whole word, in any order."""
    return "".join(rf"(?=[\s\S]*\b{p}\b)" for p in products)


Q = [
    # first_last
    ("first_last", "vjs3 - what's the very 1st op?", {"all": ["Clamp jaw body"]}),
    ("first_last", "what do we wrap up the swivel jaw set VJS3 with", {"all": ["Swivel check"]}),
    ("first_last", "msj6 soft jaws, where do we start?", {"all": ["Deburr jaw blanks"]}),
    ("first_last", "last op on ABN7 pls", {"all": ["Press wiper seals"]}),
    ("first_last", "ftn2 first thing on the bench?", {"all": ["Clamp nut housing"]}),
    ("first_last", "FTN2 - whats the final step b4 it ships", {"all": ["Gauge thread"]}),
    # product_tools
    ("product_tools", "need the full tool list for vjs3",
     {"all": ["jaw fixture", "arbor press", "circlip pliers", "hex key", "torque wrench", "grease gun", "angle gauge"]}),
    ("product_tools", "what tools do i lay out for the MSJ6 jaws?",
     {"all": ["deburring tool", "laser engraver", "dispensing gun", "curing rack", "hex key", "pull-off gauge"]}),
    ("product_tools", "abn7 tooling, all of it?",
     {"all": ["V-block fixture", "arbor press", "tapping machine", "assembly mandrel", "alignment pin",
              "torque wrench", "thread gauge"]}),
    ("product_tools", "which tools r used on ftn2",
     {"all": ["bench vise", "deburring tool", "toggle press", "open-end wrench", "torque wrench", "thread gauge"]}),
    ("product_tools", "does msj6 need the arbor press at all?", {"yes": False}),
    # product_parts
    ("product_parts", "parts list for VJS3? part nos pls",
     {"ids": ["p11680", "p11681", "p11682", "p11683", "p11684", "p11685", "p11686"]}),
    ("product_parts", "what parts go into a msj6 pair",
     {"ids": ["p11684", "p11687", "p11688", "p11689", "p11690"]}),
    ("product_parts", "abn7 - every part number we need to kit",
     {"ids": ["p11691", "p11692", "p11693", "p11694", "p11695", "p11696"]}),
    ("product_parts", "which components does the ftn2 nut take?",
     {"ids": ["p11695", "p11697", "p11698", "p11699"]}),
    # before_after
    ("before_after", "vjs3: once the swivel bushing is pressed, what's next?",
     {"all": ["Insert pivot pin"], "none": ["Fit jaw plates", "Torque plate screws"]}),
    ("before_after", "on vjs3 what all has to be finished before we grease the pivot",
     {"all": ["Clamp jaw body", "Press swivel bushing", "Insert pivot pin", "Fit jaw plates", "Torque plate screws"],
      "none": ["Swivel check"]}),
    ("before_after", "ABN7 op 60 lock split half - which ops feed straight into it?",
     {"all": ["Tap lock screw hole", "Fit split nut half"], "none": ["Thread check", "Press wiper seals"]}),
    ("before_after", "abn7 after the preload spring goes in, what op comes directly after",
     {"all": ["Fit split nut half"], "none": ["Press flange", "Tap lock screw hole"]}),
    ("before_after", "ftn2 - what has to be done b4 we secure the insert? everything pls",
     {"all": ["Clamp nut housing", "Deburr bore", "Press thread insert", "Fit grease nipple"],
      "none": ["Gauge thread"]}),
    ("before_after", "FTN2 grease nipple's in. what follows it directly?",
     {"all": ["Secure insert"], "none": ["Deburr bore", "Press thread insert"]}),
    ("before_after", "msj6 magnets bonded, what do we do next",
     {"all": ["Cure epoxy"], "none": ["Engrave width mark"]}),
    # times
    ("times", "how long is step 4 on vjs3?", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "VJS3 total time start to finish?", {"pattern": r"\b415\b"}),
    ("times", "how long do we spend greasing the swivel pin on vjs3", {"pattern": r"\b30\b|0\.5 ?min|half a min"}),
    ("times", "msj6 - how long's the epoxy cure?", {"pattern": r"\b300\b|\b5 ?min"}),
    ("times", "total work content for one MSJ6 pair?", {"pattern": r"\b615\b|10\.25 ?min"}),
    ("times", "abn7 op 30 time?", {"pattern": r"\b45\b"}),
    ("times", "whats the total cycle on abn7", {"pattern": r"\b300\b|\b5 ?min"}),
    # counts
    ("counts", "how many steps in vjs3", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "number of ops on the msj6 soft jaws?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "abn7 - how many different tools all up?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "ftn2 how many part numbers?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "how many screws go on one vjs3", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "ABN7 op count?", {"pattern": r"\b8\b|\beight\b"}),
    # products_using
    ("products_using", "which products need the torque wrench?",
     {"pattern": using("VJS3", "ABN7", "FTN2"), "none": ["MSJ6"]}),
    ("products_using", "arbor press - what do we use it on?",
     {"pattern": using("VJS3", "ABN7"), "none": ["MSJ6", "FTN2"]}),
    ("products_using", "who uses a hex key", {"pattern": using("VJS3", "MSJ6"), "none": ["ABN7", "FTN2"]}),
    ("products_using", "which builds take the M6 socket head cap screws",
     {"pattern": using("VJS3", "MSJ6"), "none": ["ABN7", "FTN2"]}),
    ("products_using", "the M4 grub screw - which products is it in?",
     {"pattern": using("ABN7", "FTN2"), "none": ["VJS3", "MSJ6"]}),
    ("products_using", "deburr tool gets used on which products",
     {"pattern": using("MSJ6", "FTN2"), "none": ["VJS3", "ABN7"]}),
    # loose_step
    ("loose_step", "vjs3 the bit where the bronze bush goes into the pivot hole - which step?",
     {"all": ["Press swivel bushing"]}),
    ("loose_step", "on vjs3 where do the serrated plates get screwed on", {"all": ["Fit jaw plates"]}),
    ("loose_step", "msj6 - the step where we glue the magnets in, what's it called", {"all": ["Bond magnets"]}),
    ("loose_step", "which msj6 step is the laser one", {"all": ["Engrave width mark"]}),
    ("loose_step", "abn7 - the op where the felt seals go in each end?", {"all": ["Press wiper seals"]}),
    ("loose_step", "ftn2 when the grease nipple gets screwed in, what tool's that", {"all": ["open-end wrench"]}),
    # part_ref
    ("part_ref", "what's p11688 for?", {"all": ["magnet"]}),
    ("part_ref", "how many p11696 per abn7", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p11683 - what is it", {"all": ["circlip"]}),
    ("part_ref", "qty of p11684 on a vjs3?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "which step does p11699 go in at", {"all": ["Fit grease nipple"]}),
    # refuse
    ("refuse", "how long does an ftn2 take all in?", {"refuse": True}),
    ("refuse", "what torque do we set on the abn7 grub screw", {"refuse": True}),
    ("refuse", "who supplies the neodymium magnets for msj6?", {"refuse": True}),
    ("refuse", "ftn2 - how long's the thread insert press?", {"refuse": True}),
    ("refuse", "how many vjs3 sets per shift r we supposed to build", {"refuse": True}),
    ("refuse", "what temp does the msj6 curing rack run at", {"refuse": True}),
    ("refuse", "which bench is abn7 built on?", {"refuse": True}),
    ("refuse", "what tool is step 9 on vjs3", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for category, question, expect in Q:
            fh.write(json.dumps({"category": category, "question": question, "expect": expect}, ensure_ascii=False) + "\n")
