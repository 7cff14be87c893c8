"""Write questions.jsonl of the blind679 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_questions.py

Every expectation follows the committed documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Questions are written in an operator's plain, not-quite-native English.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids: str) -> str:
    """A pattern that holds when every product ID appears as a whole word."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "what is first thing to do on TKB4?", {"all": ["Clamp baseplate"]}),
    ("first_last", "TKB4 final operation please", {"all": ["Stamp batch code"]}),
    ("first_last", "first job in the bonded washer BWB6?", {"all": ["Load washer blank"]}),
    ("first_last", "with what operation BWB6 is finish?", {"all": ["Apply batch label"]}),
    ("first_last", "KBS3 stack, which step is the last one", {"all": ["Check lean"]}),
    ("first_last", "where i start when i make the KRK5 kit?", {"all": ["Place kit tray"]}),
    # product_tools
    ("product_tools", "which tools i need for TKB4?",
     {"all": ["press nest", "arbor press", "hand reamer", "angle gauge", "washer placer", "marking stamp"],
      "none": ["torque wrench"]}),
    ("product_tools", "tell me all tool for the kingpin bushing stack",
     {"all": ["stack fixture", "washer placer", "bushing pusher", "grease brush", "torque wrench", "lean tester"]}),
    ("product_tools", "BWB6 what tools are used in it",
     {"all": ["bonding fixture", "solvent dispenser", "primer brush", "arbor press", "curing oven", "durometer",
              "label printer"]}),
    ("product_tools", "list the tooling of KRK5 pls",
     {"all": ["packing table", "thread ring gauge", "counting scale", "durometer", "nut starter", "bag sealer",
              "label printer"]}),
    ("product_tools", "to make the bonded bushing washer, what equipments we must have at the bench?",
     {"all": ["bonding fixture", "solvent dispenser", "primer brush", "arbor press", "curing oven", "durometer",
              "label printer"], "none": ["torque wrench"]}),
    # product_parts
    ("product_parts", "which parts go in TKB4?", {"ids": ["p16660", "p16661", "p16662", "p16663"]}),
    ("product_parts", "parts list of KBS3 please",
     {"ids": ["p16670", "p16663", "p16664", "p16671", "p16672", "p16673", "p16665"]}),
    ("product_parts", "BWB6 need what parts?", {"ids": ["p16666", "p16667", "p16668", "p16669"]}),
    ("product_parts", "give all part numbers that is in the retrofit kit KRK5",
     {"ids": ["p16674", "p16661", "p16663", "p16664", "p16665", "p16675", "p16676"]}),
    # before_after
    ("before_after", "on TKB4 which steps come directly before Drop bottom washer?",
     {"all": ["Insert pivot cup", "Check kingpin angle"], "none": ["Stamp batch code"]}),
    ("before_after", "KBS3: everything that must be done before Set hanger, all of them",
     {"all": ["Mount baseplate unit", "Seat bottom washer", "Fit bottom bushing", "Grease hanger pivot"],
      "none": ["Fit top bushing", "Seat top washer", "Tighten kingpin nut", "Check lean"]}),
    ("before_after", "KBS3 after the hanger is set, what i do next?",
     {"all": ["Fit top bushing"], "none": ["Grease hanger pivot", "Check lean"]}),
    ("before_after", "in KRK5 which operations have to be ready before Seal kit bag can start?",
     {"all": ["Count washers", "Check bushings", "Start kingpin nuts"], "none": ["Label kit"]}),
    ("before_after", "KRK5 - can we start the kingpin nuts before the threads are gauged?", {"yes": False}),
    ("before_after", "BWB6, what come after Cure bond?",
     {"all": ["Check hardness"], "none": ["Degrease washer", "Apply primer"]}),
    ("before_after", "on TKB4 does Check kingpin angle need the ream pivot seat done first?", {"yes": False}),
    # times
    ("times", "how long take step 3 on TKB4?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "TKB4 total time?", {"pattern": r"\b285\b"}),
    ("times", "how much time for curing the bond in BWB6", {"pattern": r"\b300\b|\b5 min"}),
    ("times", "BWB6 all together how many seconds", {"pattern": r"\b440\b"}),
    ("times", "time of op 40 on KRK5?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "whole KRK5 kit, it takes how long?", {"pattern": r"\b300\b|\b5 min"}),
    ("times", "pressing the kingpin in TKB4 is how many second", {"pattern": r"\b45\b"}),
    # counts
    ("counts", "how many steps KBS3 have?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "how many different tools on TKB4", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many different part numbers are in KRK5", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "BWB6 has how many operation", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "count of tools BWB6 use?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many parts has TKB4", {"pattern": r"\b4\b|\bfour\b"}),
    # products_using
    ("products_using", "which products use the arbor press?",
     {"pattern": both("TKB4", "BWB6"), "none": ["KBS3", "KRK5"]}),
    ("products_using", "durometer is used where? which product",
     {"pattern": both("BWB6", "KRK5"), "none": ["TKB4", "KBS3"]}),
    ("products_using", "what products have part p16663 in them",
     {"pattern": both("TKB4", "KBS3", "KRK5"), "none": ["BWB6"]}),
    ("products_using", "label printer, on which products we need it?",
     {"pattern": both("BWB6", "KRK5"), "none": ["TKB4", "KBS3"]}),
    ("products_using", "the kingpin nut p16665 goes in what product",
     {"pattern": both("KBS3", "KRK5"), "none": ["TKB4", "BWB6"]}),
    ("products_using", "which product need the washer placer",
     {"pattern": both("TKB4", "KBS3"), "none": ["BWB6", "KRK5"]}),
    # loose_step
    ("loose_step", "in TKB4 the bit where chips get blown out of the seat, what step is that?",
     {"all": ["Ream pivot seat"]}),
    ("loose_step", "BWB6 - when the washer goes in the oven, what tool is used?", {"all": ["curing oven"]}),
    ("loose_step", "KBS3 when we put grease on the pin, what tool?", {"all": ["grease brush"]}),
    ("loose_step", "on KRK5 the step where the bag get closed with heat, what is it called?",
     {"all": ["Seal kit bag"]}),
    ("loose_step", "TKB4 the one where angle of the pin to the plate is measured, with what?",
     {"all": ["angle gauge"]}),
    ("loose_step", "BWB6 how long is the wiping of blank with solvent?", {"pattern": r"\b20\b"}),
    # part_ref
    ("part_ref", "what is p16668 for?", {"all": ["urethane ring"]}),
    ("part_ref", "how many of p16664 in KRK5?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "p16673 what part is this", {"all": ["cone bushing"]}),
    ("part_ref", "how many p16663 go in one KBS3 in total?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "in which step p16671 is used?", {"all": ["Grease hanger pivot"]}),
    # refuse
    ("refuse", "what torque for the kingpin nut on KBS3?", {"refuse": True}),
    ("refuse", "how long the Set hanger step take in KBS3?", {"refuse": True}),
    ("refuse", "what temperature must the curing oven have for BWB6?", {"refuse": True}),
    ("refuse", "who is supplier of the primer?", {"refuse": True}),
    ("refuse", "what thread size has the kingpin bolt?", {"refuse": True}),
    ("refuse", "how much cost one KRK5 kit?", {"refuse": True}),
    ("refuse", "what shore hardness the urethane ring must reach?", {"refuse": True}),
    ("refuse", "first step of the longboard deck LBD9?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for category, question, expect in Q:
            f.write(json.dumps({"category": category, "question": question, "expect": expect}) + "\n")
    print(len(Q), "questions")
