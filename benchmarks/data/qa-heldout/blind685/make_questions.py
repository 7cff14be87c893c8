"""Write questions.jsonl of the blind685 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` reads them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids_and_kinds):
    """A pattern that needs every product, each by its ID or a word of its kind, as whole words."""
    return "(?s)" + "".join(f"(?=.*(?:{alt}))" for alt in ids_and_kinds)


RHD5 = r"\bRHD5\b|dry-dial"
ICM6 = r"\bICM6\b|multi-jet"
ICS3 = r"\bICS3\b|single-jet"
RHG7 = r"\bRHG7\b|glycerine-filled"

Q = [
    # ------------------------------------------------------------------ first_last (6)
    ("first_last", "Hi, I've got a new starter on the register bench who is about to build his first RHD5 housings. "
     "What is the very first thing he should do?", {"pattern": r"load(ing)? (the )?housing base"}),
    ("first_last", "Technician on the impeller line says the ICM6 cages are nearly done. What's the final operation "
     "on that routing before they go out?", {"pattern": r"spin check"}),
    ("first_last", "Caller is setting up a cell for the single-jet cage ICS3. Which job comes first on it?",
     {"pattern": r"load(ing)? (the )?cage shell"}),
    ("first_last", "Someone on nights wants to know what ICS3 finishes with - what's the last step?",
     {"pattern": r"free[- ]run check"}),
    ("first_last", "For the glycerine register housing RHG7, where does the operator start?",
     {"pattern": r"load(ing)? (the )?glycerine housing"}),
    ("first_last", "The RHG7 instruction - what is the closing operation on it?", {"pattern": r"leak test"}),
    # ------------------------------------------------------------------ product_tools (5)
    ("product_tools", "Tool crib is kitting a bench for RHD5. Can you give me the full list of tools the process "
     "calls for?", {"all": ["register nest", "arbor press", "gear tweezers", "dial jig", "pointer press",
                            "torque driver", "leak tester"]}),
    ("product_tools", "We're moving the ICM6 impeller cage to another line. Which tools does it need there, all of "
     "them please?", {"all": ["cage fixture", "arbor press", "impeller gripper", "vane inserter", "torque driver",
                              "adjusting key", "spin tester"]}),
    ("product_tools", "What equipment has to be at the station to build an ICS3 from start to finish?",
     {"all": ["cage fixture", "arbor press", "nozzle punch", "impeller gripper", "snap fixture", "spin tester"]}),
    ("product_tools", "Planner asks which tools the RHG7 glycerine housing uses across its whole instruction.",
     {"all": ["register nest", "cartridge pusher", "dosing syringe", "gasket roller", "torque driver",
              "leak tester"]}),
    ("product_tools", "The torque driver at cell 2 is away for calibration. Does anything on the ICS3 need a torque "
     "driver?", {"yes": False}),
    # ------------------------------------------------------------------ product_parts (4)
    ("product_parts", "Stores want to pick a full kit for one RHD5. Which part numbers go into it?",
     {"ids": ["p16760", "p16761", "p16762", "p16763", "p16764", "p16765", "p16766", "p16767"]}),
    ("product_parts", "Could you list every part number on the ICM6 impeller cage routing?",
     {"ids": ["p16770", "p16771", "p16772", "p16773", "p16774", "p16766", "p16775"]}),
    ("product_parts", "Technician needs the bill of parts for the single-jet cage ICS3 - all the part numbers, please.",
     {"ids": ["p16776", "p16771", "p16777", "p16778", "p16779"]}),
    ("product_parts", "Which parts are used to build an RHG7? Part numbers are enough.",
     {"ids": ["p16768", "p16769", "p16765", "p16767", "p16766"]}),
    # ------------------------------------------------------------------ before_after (7)
    ("before_after", "On the RHD5, the operator wants to fit the sweep pointer. Everything that has to be finished "
     "before that - what is it?", {"all": ["Load housing base", "Press driven magnet", "Install gear train",
                                             "Place dial plate"], "none": ["Close lid", "Leak test"]}),
    ("before_after", "RHD5 again: what's the one step that must be done right before the dial plate goes in?",
     {"all": ["Load housing base"], "none": ["Press driven magnet", "Install gear train"]}),
    ("before_after", "On ICM6, once the top plate is screwed down, which operation comes next?",
     {"all": ["Fit regulating screw"], "none": ["Insert impeller", "Clip flow vanes"]}),
    ("before_after", "An ICM6 builder asks: can he clip in the flow vanes before the impeller has been put in?",
     {"yes": True}),
    ("before_after", "Before the cap is snapped onto an ICS3, what all needs to have been done already?",
     {"all": ["Load cage shell", "Press jewel bearing", "Insert jet nozzle", "Set impeller"],
      "none": ["Free-run check"]}),
    ("before_after", "ICS3: the jewel bearing has just been pressed in. What step follows directly from that?",
     {"all": ["Set impeller"], "none": ["Insert jet nozzle", "Load cage shell"]}),
    ("before_after", "On the RHG7, after the glycerine has been filled in, what is the next job?",
     {"all": ["Fit lid gasket"], "none": ["Insert dial cartridge", "Load glycerine housing"]}),
    # ------------------------------------------------------------------ times (7)
    ("times", "How long is step 3 on the RHD5 routing supposed to take?", {"pattern": r"\b90\b|1[.,]5 ?min"}),
    ("times", "Line lead wants the total assembly time for one RHD5, all steps added up.",
     {"pattern": r"\b390\b|6[.,]5 ?min"}),
    ("times", "On ICM6, how much time is allowed for putting the straightener vanes in?", {"pattern": r"\b50\b"}),
    ("times", "What is the overall work content of an ICM6 impeller cage?", {"pattern": r"\b215\b"}),
    ("times", "How long does the leak test take on the RHG7?", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "Adding everything up, how long does it take to build one RHG7 housing?",
     {"pattern": r"\b345\b|5[.,]75 ?min"}),
    ("times", "Quick one: the time for op 60 on the ICM6 sheet?", {"pattern": r"\b25\b"}),
    # ------------------------------------------------------------------ counts (6)
    ("counts", "How many steps are there in the RHD5 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does the ICS3 build need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different part numbers appear on the ICM6 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "The RHG7 work instruction - how many operations does it have?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "When the lid is closed on an RHD5, how many screws go in?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "Tool count for the ICM6 line: how many distinct tools are on its routing?",
     {"pattern": r"\b7\b|\bseven\b"}),
    # ------------------------------------------------------------------ products_using (6)
    ("products_using", "The arbor press is going down for service tomorrow. Which products will that hit?",
     {"pattern": prods(RHD5, ICM6, ICS3), "none": ["RHG7"]}),
    ("products_using", "Which of our products use a torque driver somewhere in their process?",
     {"pattern": prods(RHD5, ICM6, RHG7), "none": ["ICS3"]}),
    ("products_using", "We're short on p16766 this week. Which products need it?",
     {"pattern": prods(RHD5, ICM6, RHG7), "none": ["ICS3"]}),
    ("products_using", "Supplier recall on jewel bearing p16771 - which products are affected?",
     {"pattern": prods(ICM6, ICS3), "none": ["RHD5", "RHG7"]}),
    ("products_using", "The leak tester is broken. Which products can't be finished until it's fixed?",
     {"pattern": prods(RHD5, RHG7), "none": ["ICM6", "ICS3"]}),
    ("products_using", "Which products is the lid gasket fitted on?",
     {"pattern": prods(RHD5, RHG7), "none": ["ICM6", "ICS3"]}),
    # ------------------------------------------------------------------ loose_step (6)
    ("loose_step", "RHD5: what do they use for the part where the magnet gets pushed into the base?",
     {"all": ["arbor press"]}),
    ("loose_step", "On the RHD5, which parts go in at the point where the lid gets shut?",
     {"ids": ["p16765", "p16767", "p16766"]}),
    ("loose_step", "On ICM6 there's a bit where the calibration screw is turned into the bypass. What tool is that done "
     "with?", {"all": ["adjusting key"]}),
    ("loose_step", "ICS3: when the nozzle gets pushed into the inlet, which tool does the operator need?",
     {"all": ["nozzle punch"]}),
    ("loose_step", "For the RHG7, what does the operator use when topping the housing up with glycerine?",
     {"all": ["dosing syringe"]}),
    ("loose_step", "How long is the step on RHG7 where the gasket gets rolled into the rim?", {"pattern": r"\b20\b"}),
    # ------------------------------------------------------------------ part_ref (5)
    ("part_ref", "A technician found a bag labelled p16773 at his bench. What is that part?",
     {"pattern": r"straightener vane"}),
    ("part_ref", "How many of p16766 go into one ICM6?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "What's p16769?", {"all": ["dial cartridge"]}),
    ("part_ref", "At which step of ICS3 does p16779 get fitted?", {"pattern": r"snap cage cap|step 5"}),
    ("part_ref", "Which product is p16762 used in, and what is it?", {"all": ["gear train"], "pattern": r"\bRHD5\b"}),
    # ------------------------------------------------------------------ refuse (8)
    ("refuse", "How many seconds does the free-run check on the ICS3 take?", {"refuse": True}),
    ("refuse", "What torque do the lid screws on the RHD5 get tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the jewel bearings used on the ICM6?", {"refuse": True}),
    ("refuse", "How many millilitres of glycerine go into one RHG7?", {"refuse": True}),
    ("refuse", "What's the takt time the ICM6 line is meant to run at?", {"refuse": True}),
    ("refuse", "Which meter sizes, DN15 or DN20, is the RHD5 housing made for?", {"refuse": True}),
    ("refuse", "What's the first operation on the RHG9 register?", {"refuse": True}),
    ("refuse", "On the RHG7 leak test, how much pressure decay is allowed before a housing is rejected?",
     {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
