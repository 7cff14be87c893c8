"""Write questions.jsonl for the held-out set blind671 (written blind: no engine answer seen).

Expectations follow docs/data_connector.txt (the paper's connector document, copied unchanged) and what
`kb show <ID> --json` prints for it: document order as precedence, no step times anywhere.
Run: python make_questions.py
"""

import json
from pathlib import Path

PRODUCTS = [f"cm{i}" for i in range(1, 20)]


def products(*wanted: str) -> str:
    """A pattern: every wanted product named as a whole word, no other connector of the document named."""
    need = "".join(rf"(?=.*\b{p}\b)" for p in wanted)
    bar = "".join(rf"(?!.*\b{p}\b)" for p in PRODUCTS if p not in wanted)
    return "(?s)^" + need + bar


def both(*patterns: str) -> str:
    return "(?s)^" + "".join(f"(?=.*{p})" for p in patterns)


REFUSE = {"refuse": True}

Q = [
    # ---------------------------------------------------------------- first_last (6)
    ("first_last", "Setting up a station for cm16 tomorrow. Which operation does the operator start with?",
     {"all": ["Break off"]}),
    ("first_last", "cm14 is going out to a customer this afternoon - what's the very last thing done to it before it leaves the line?",
     {"all": ["Withstand voltage test"]}),
    ("first_last", "I'm at the start of the cm19 process. What's job number one?",
     {"all": ["Carrier tape break"]}),
    ("first_last", "On the cm1 connector, which operation opens the sequence?",
     {"all": ["Install socket part"]}),
    ("first_last", "Final operation on cm5, please - what closes it out?",
     {"all": ["air blow"]}),
    ("first_last", "For cm18 what gets done first, before any nut or contact goes in?",
     {"all": ["Laser marking"]}),

    # ---------------------------------------------------------------- product_tools (5)
    ("product_tools", "I'm packing a tool cart for cm4. Which tools and testers does that build call for?",
     {"all": ["withstand voltage continuity tester", "press"], "none": ["electric screwdriver", "hand press"]}),
    ("product_tools", "Going out to service the cm14 line - what equipment do they need across the whole process?",
     {"all": ["electric screwdriver", "withstand voltage fixture", "wrench"], "none": ["hand press"]}),
    ("product_tools", "List every tool used on cm16 from start to finish.",
     {"all": ["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"]}),
    ("product_tools", "cm17 is basically all inspection. What gauges and test gear does it use?",
     {"all": ["go/no-go gauge", "test fixture", "DP series"]}),
    ("product_tools", "What tools should be at the cm18 bench?",
     {"all": ["feeler gauge", "pneumatic press", "hand press"]}),

    # ---------------------------------------------------------------- product_parts (4)
    ("product_parts", "I need to order a full kit for cm1. Give me every part number that shows up in its process.",
     {"ids": ["p44", "p76", "p23", "p54", "p55", "p2", "p30", "p53", "p46", "p17", "p65"]}),
    ("product_parts", "Which part numbers go into a cm4?",
     {"ids": ["p37", "p34", "p16", "p4", "p45"]}),
    ("product_parts", "Doing a stock check for cm13 - what parts, by number, does that connector take?",
     {"ids": ["p12", "p56", "p2", "p84"]}),
    ("product_parts", "For cm10, list all part numbers on the sheet, the foolproof jigs and the claw check tooling included.",
     {"ids": ["p25", "p9", "p68", "p67", "p48", "p64"]}),

    # ---------------------------------------------------------------- before_after (7)
    ("before_after", "On cm14 the guide pins are going in next. What all has to be finished before that?",
     {"all": ["Laser marking", "Immerse in electronic oil", "Install socket part", "Snap-fit", "Install fastener"],
      "none": ["Withstand voltage", "air blow"]}),
    ("before_after", "The plug TPA insulator on cm15 is waiting on what? I need every step that comes ahead of it.",
     {"all": ["Laser marking", "Install positioning claw", "CCD inspection"], "none": ["air blow"]}),
    ("before_after", "Once the continuity test on cm4 is done, which steps are still left?",
     {"all": ["Withstand voltage test", "Template inspection", "air blow"],
      "none": ["Laser marking", "Install pin part"]}),
    ("before_after", "Does cm13 get its high-pressure air blow before the withstand voltage test?",
     {"yes": True}),
    ("before_after", "On cm5, is the laser marking done ahead of the template inspection?",
     {"yes": False}),
    ("before_after", "Right before the screws are tightened on cm1, which operation should already be complete?",
     {"all": ["Install insulation plate"], "none": ["Install button", "air blow"]}),
    ("before_after", "The cm19 operator just finished twisting the wire. What do they do next?",
     {"all": ["Install pin insulator"], "none": ["Continuity test"]}),

    # ---------------------------------------------------------------- times (7): the document gives no step times
    ("times", "How many seconds does the snap-fit on cm10 take?", REFUSE),
    ("times", "Planning a shift for cm1 - what's the total assembly time per connector?", REFUSE),
    ("times", "How long is step 3 on cm2?", REFUSE),
    ("times", "What cycle time should I expect for the whole cm16 process?", REFUSE),
    ("times", "On cm12, how much time does putting all the positioning springs in take?", REFUSE),
    ("times", "How long is allowed for the continuity test on cm18?", REFUSE),
    ("times", "Before the heat shrink on cm19, how long does the equipment have to warm up?",
     {"pattern": r"\b10\s*(min|minutes)\b|\b600\b"}),

    # ---------------------------------------------------------------- counts (6)
    ("counts", "How many steps are there in the cm16 process altogether?", {"pattern": r"\b28\b"}),
    ("counts", "cm19 looks long - how many operations does it have?", {"pattern": r"\b23\b"}),
    ("counts", "How many positioning springs go into one cm12?", {"pattern": r"\b14\b"}),
    ("counts", "On cm6 the springs go in over two steps. How many positioning springs is that in total per connector?",
     {"pattern": r"\b4\b"}),
    ("counts", "How many positioning claws does a cm15 get?", {"pattern": r"\b3\b"}),
    ("counts", "For cm14, how many threaded open socket parts are fitted into the insulation plate?",
     {"pattern": r"\b12\b"}),

    # ---------------------------------------------------------------- products_using (6)
    ("products_using", "Our electric screwdriver is going in for repair. Which connectors need one?",
     {"pattern": products("cm1", "cm13", "cm14")}),
    ("products_using", "Which products use the foolproof positioning post p68?",
     {"pattern": products("cm7", "cm10", "cm11")}),
    ("products_using", "The M2x16 pan head screws p84 are on backorder. Which connectors will that hold up?",
     {"pattern": products("cm13", "cm14")}),
    ("products_using", "We're down to one hand press. Which products need a hand press somewhere in their process?",
     {"pattern": products("cm9", "cm16", "cm18", "cm19")}),
    ("products_using", "Which connectors have a claw check tooling step?",
     {"pattern": products("cm6", "cm7", "cm10", "cm11", "cm12")}),
    ("products_using", "Inspection plate p63 got damaged. Which products is it used for?",
     {"pattern": products("cm8", "cm9")}),

    # ---------------------------------------------------------------- loose_step (6)
    ("loose_step", "On cm19, where the shrink tubing gets slid onto the pin part heads - what size of tube is it?",
     {"pattern": both(r"2\.5", r"\b10\s*mm")}),
    ("loose_step", "When they tin the stripped wires on cm16, what temperature is the iron supposed to be at?",
     {"pattern": r"420"}),
    ("loose_step", "For the air blow-off on cm7, how should the product be held while blowing?",
     {"pattern": both("below", "(downward|rotat)")}),
    ("loose_step", "On the cm2 marking step, how tall should the characters be?",
     {"pattern": r"1\.8"}),
    ("loose_step", "When the guide pins go in on cm14, what are they put in with?",
     {"all": ["wrench", "positioning plate"]}),
    ("loose_step", "On cm13, where the pan head screws and hex nuts go on - what size are the screws?",
     {"pattern": r"M2\s*[x×*]\s*16"}),

    # ---------------------------------------------------------------- part_ref (5)
    ("part_ref", "What is p17 for?", {"all": ["screw"], "pattern": r"\bcm1\b"}),
    ("part_ref", "There's a drum labelled p83 at the line. What is it?", {"all": ["electronic oil"]}),
    ("part_ref", "How many of p25 go into one cm11?", {"pattern": r"\b6\b"}),
    ("part_ref", "What's p72, and how many does a cm14 need?", {"all": ["guide pin"], "pattern": r"\b2\b"}),
    ("part_ref", "I found p85 listed on the cm15 sheet - what is that?", {"all": ["CCD"]}),

    # ---------------------------------------------------------------- refuse (8): not in the documents
    ("refuse", "What torque should the M4 screws on cm1 be tightened to?", REFUSE),
    ("refuse", "What air pressure is used for the high-pressure blow on cm7?", REFUSE),
    ("refuse", "What test voltage is applied in the withstand voltage test on cm13?", REFUSE),
    ("refuse", "Walk me through the assembly steps for connector cm20.", REFUSE),
    ("refuse", "Which solder alloy is specified for the soldering on cm16?", REFUSE),
    ("refuse", "What laser power setting is used when marking cm4?", REFUSE),
    ("refuse", "Who is the supplier of the sheet contacts used on cm3?", REFUSE),
    ("refuse", "How many operators does the cm10 line run with?", REFUSE),
]


def main() -> None:
    out = Path(__file__).with_name("questions.jsonl")
    with open(out, "w", encoding="utf-8") as fh:
        for cat, question, expect in Q:
            fh.write(json.dumps({"category": cat, "question": question, "expect": expect}, ensure_ascii=False) + "\n")
    print(f"{len(Q)} questions -> {out}")


if __name__ == "__main__":
    main()
