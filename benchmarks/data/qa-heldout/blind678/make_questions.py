"""Write questions.jsonl of the blind678 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Products: PLH5 (pop-up lid hinge), TSB7 (thermostat switch
bracket), DKH3 (damped kettle hinge, no times), CSB9 (cut-out switch bracket).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids: str) -> str:
    """A pattern that every product ID appears as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i.lower()}\b)" for i in ids)


PLH5_TOOLS = ["hinge fixture", "grease dispenser", "spring winding mandrel", "pin press", "snap-in jig",
              "torque screwdriver", "opening force gauge"]
TSB7_TOOLS = ["bracket nest", "tweezers", "rivet press", "disc placement tool", "torque screwdriver",
              "soldering station", "feeler gauge", "continuity tester", "laser marker"]
DKH3_TOOLS = ["hinge fixture", "damper press", "grease dispenser", "pin press", "needle-nose pliers", "stopwatch"]
CSB9_TOOLS = ["bracket nest", "tweezers", "torque screwdriver", "crimping pliers", "sleeve expander", "clip press",
              "continuity tester"]

PLH5_PARTS = ["p16640", "p16641", "p16642", "p16643", "p16644", "p16645", "p16646"]
TSB7_PARTS = ["p16650", "p16651", "p16652", "p16653", "p16654", "p16646"]
DKH3_PARTS = ["p16647", "p16648", "p16644", "p16649", "p16643"]
CSB9_PARTS = ["p16655", "p16654", "p16656", "p16646", "p16657", "p16658", "p16659"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building the pop-up lid hinge?", {"all": ["Load hinge base"]}),
    ("first_last", "Which operation closes out the TSB7 routing?", {"all": ["Mark date code"]}),
    ("first_last", "dkh3 - where does the job start?", {"all": ["Fix hinge bracket"]}),
    ("first_last", "Last step on the damped kettle hinge?", {"all": ["Damping test"]}),
    ("first_last", "What do the operators begin with on CSB9?", {"all": ["Place bracket plate"]}),
    ("first_last", "and the final op for the PLH5 hinge is what?", {"all": ["Check opening"]}),
    # product_tools
    ("product_tools", "List every tool I need at the line for PLH5.", {"all": PLH5_TOOLS}),
    ("product_tools", "Which tools does the thermostat switch bracket call for, start to finish?", {"all": TSB7_TOOLS}),
    ("product_tools", "What tooling has to be at hand to assemble DKH3?", {"all": DKH3_TOOLS}),
    ("product_tools", "csb9 tools, all of them please", {"all": CSB9_TOOLS}),
    ("product_tools", "For the pop-up lid hinge, what equipment gets used across the whole process?", {"all": PLH5_TOOLS}),
    # product_parts
    ("product_parts", "Which part numbers go into one PLH5?", {"ids": PLH5_PARTS}),
    ("product_parts", "Give me the bill of materials for TSB7.", {"ids": TSB7_PARTS}),
    ("product_parts", "What components does the damped kettle hinge need?", {"ids": DKH3_PARTS}),
    ("product_parts", "parts list for the cut-out switch bracket?", {"ids": CSB9_PARTS}),
    # before_after
    ("before_after", "Which steps feed directly into screwing the cover plate on PLH5?",
     {"all": ["Press hinge pin", "Fit release button"], "none": ["Check opening", "Wind torsion spring"]}),
    ("before_after", "Everything that has to be done before the lid arm can be positioned on the PLH5 - what is it?",
     {"all": ["Load hinge base", "Grease pivot bores", "Wind torsion spring"],
      "none": ["Press hinge pin", "Fit release button", "Screw cover plate", "Check opening"]}),
    ("before_after", "On PLH5, does winding the torsion spring have to wait until the pivot bores are greased?",
     {"yes": False}),
    ("before_after", "What comes directly after op 50 on the thermostat switch bracket?",
     {"all": ["Solder tab leads", "Adjust switch gap"], "none": ["Continuity test", "Mark date code"]}),
    ("before_after", "Before the snap switch can be mounted on TSB7, which ops all need to be complete?",
     {"all": ["Load bracket", "Fit insulating washers", "Rivet terminal tabs", "Seat thermostat disc"],
      "none": ["Solder tab leads", "Adjust switch gap", "Continuity test", "Mark date code"]}),
    ("before_after", "What's done immediately before the steam tube clip goes on, for CSB9?",
     {"all": ["Slide silicone sleeve"], "none": ["Continuity check", "Crimp spade terminals"]}),
    ("before_after", "In DKH3, which step follows pressing the hinge pin?",
     {"all": ["Hook damper rod"], "none": ["Damping test", "Attach lid plate"]}),
    # times
    ("times", "How long is step 7 on PLH5?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "How much time does pressing in the hinge pin take on the pop-up lid hinge?",
     {"pattern": r"\b60\b|\b1 min"}),
    ("times", "What's the total assembly time for one PLH5?", {"pattern": r"\b400\b|6 min 40|6\.67 min"}),
    ("times", "Time for op 60 on TSB7?", {"pattern": r"\b55\b"}),
    ("times", "Adding up every operation, how long does one thermostat switch bracket take?",
     {"pattern": r"\b275\b|4 min 35|4\.58 min"}),
    ("times", "how many seconds for crimping the terminals on csb9", {"pattern": r"\b60\b"}),
    ("times", "Sum of all the step times for the cut-out switch bracket?", {"pattern": r"\b270\b|4\.5 min"}),
    # counts
    ("counts", "How many steps are in the PLH5 routing?", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "How many operations does the thermostat switch bracket have?", {"pattern": r"\b(9|nine)\b"}),
    ("counts", "Number of different tools used on DKH3?", {"pattern": r"\b(6|six)\b"}),
    ("counts", "How many different part numbers go into CSB9?", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "How many terminal tabs get riveted on TSB7?", {"pattern": r"\b(3|three)\b"}),
    ("counts", "How many tools does the pop-up lid hinge need in total?", {"pattern": r"\b(7|seven)\b"}),
    # products_using
    ("products_using", "Which products use the torque screwdriver?",
     {"pattern": prods("PLH5", "TSB7", "CSB9"), "none": ["DKH3"]}),
    ("products_using", "Which products contain part p16643?", {"pattern": prods("PLH5", "DKH3"), "none": ["TSB7", "CSB9"]}),
    ("products_using", "Which assemblies need the pin press?", {"pattern": prods("PLH5", "DKH3"), "none": ["TSB7", "CSB9"]}),
    ("products_using", "What products is the insulating washer used in?",
     {"pattern": prods("TSB7", "CSB9"), "none": ["PLH5", "DKH3"]}),
    ("products_using", "Which products need the continuity tester at their station?",
     {"pattern": prods("TSB7", "CSB9"), "none": ["PLH5", "DKH3"]}),
    ("products_using", "The M3 screws p16646 - which products call for them?",
     {"pattern": prods("PLH5", "TSB7", "CSB9"), "none": ["DKH3"]}),
    # loose_step
    ("loose_step", "PLH5: in the bit where the release button gets clicked into the arm, what tool is used?",
     {"all": ["snap-in jig"]}),
    ("loose_step", "On TSB7, which operation is the one where they set the switch gap?", {"all": ["Adjust switch gap"]}),
    ("loose_step", "DKH3 - what do they use when the damper rod gets its grease?", {"all": ["grease dispenser"]}),
    ("loose_step", "csb9: when the sleeve goes over the crimped ends, which tool does that?",
     {"all": ["sleeve expander"]}),
    ("loose_step", "For the thermostat bracket, what part goes in where the bimetal disc is set into the cup?",
     {"ids": ["p16651"]}),
    ("loose_step", "On the damped kettle hinge, which step is the bit where the damper gets connected up to the lid plate?",
     {"all": ["Hook damper rod"]}),
    # part_ref
    ("part_ref", "What is p16642 for?", {"all": ["torsion spring"]}),
    ("part_ref", "How many of part p16653 are fitted per bracket?", {"pattern": r"\b(3|three)\b"}),
    ("part_ref", "Which step uses p16656?", {"all": ["Mount cut-out switch"]}),
    ("part_ref", "How many p16646 screws does TSB7 take?", {"pattern": r"\b(2|two)\b"}),
    ("part_ref", "what's p16648 and where does it go in?", {"all": ["damper cylinder"]}),
    # refuse
    ("refuse", "How long does the damping test on DKH3 take?", {"refuse": True}),
    ("refuse", "How many seconds does the hinge pin pressing take on the damped kettle hinge?", {"refuse": True}),
    ("refuse", "What torque are the M3 screws on TSB7 tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the bimetal thermostat disc?", {"refuse": True}),
    ("refuse", "At what temperature does the CSB9 cut-out switch trip?", {"refuse": True}),
    ("refuse", "How many pop-up lid hinges are built per shift?", {"refuse": True}),
    ("refuse", "What is the spring rate of the torsion spring in PLH5?", {"refuse": True}),
    ("refuse", "What's the first step of the kettle base connector KBC2?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
