"""Write questions.jsonl for the blind25 held-out set (the paper's connector document, cm1..cm19).

Run from this folder: python3 make_questions.py
Expectations follow docs/data_connector.txt as `kb show` stores it (document order, no times).
"""

import json
from pathlib import Path


def both(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word (cm1 must not match inside cm13)."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q: list[tuple[str, str, dict]] = []


def q(category: str, question: str, **expect) -> None:
    Q.append((category, question, expect))


# --- first_last (8) -------------------------------------------------------------------------
q("first_last", "cm16 - what's the very first thing the operator does?", all=["Break off"])
q("first_last", "What is the last operation on cm13 before it leaves the station?", all=["Withstand voltage test"])
q("first_last", "how does cm19 start", all=["Carrier tape break-off"])
q("first_last", "For a new starter on cm1: which job comes first?", all=["Install socket part"])
q("first_last", "final step cm14", all=["Withstand voltage test"])
q("first_last", "Where do we begin on cm2?", all=["Install contact"])
q("first_last", "What does cm7 finish with?", all=["High-pressure air blow"])
q("first_last", "opening operation for cm12?", all=["Laser marking"])

# --- product_tools (7) ------------------------------------------------------------------------
q("product_tools", "Which tools do I have to lay out at the bench for cm13?",
  all=["electric screwdriver", "withstand voltage fixture"])
q("product_tools", "cm16 tooling list please",
  all=["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"])
q("product_tools", "What equipment does the operator use on cm17?",
  all=["go/no-go gauge", "DP series automatic inspection equipment"])
q("product_tools", "tools needed for cm1", all=["electric screwdriver"])
q("product_tools", "What kit is used to build cm2?", all=["automation equipment"])
q("product_tools", "For cm18, what gauges and presses does the trainee need to know?",
  all=["0.5 mm feeler gauge", "1.6 mm feeler gauge", "pneumatic press", "hand press"])
q("product_tools", "Which tools come into play on cm19?",
  all=["hand press", "press head", "DP4SC0504", "test fixture"])

# --- product_parts (6) ------------------------------------------------------------------------
q("product_parts", "What parts go into cm13?", ids=["p12", "p56", "p2", "p84"])
q("product_parts", "Give me every part number on the cm12 sheet, the check tooling included.",
  ids=["p26", "p50", "p42", "p73"])
q("product_parts", "cm8: all part numbers, fixtures and plates too", ids=["p40", "p41", "p15", "p66", "p63"])
q("product_parts", "Which part numbers does cm10 call for, including the foolproof tooling and the claw checker?",
  ids=["p25", "p9", "p68", "p67", "p48", "p64"])
q("product_parts", "list of part nos for cm3 (inspection plate included)", ids=["p35", "p51", "p32", "p44", "p60"])
q("product_parts", "What has to be on the kitting cart for cm15, every numbered item?",
  ids=["p28", "p24", "p1", "p85", "p49"])

# --- before_after (11), document order: step n comes right after step n-1 ------------------
q("before_after", "On cm13, what happens right after the snap-fit?", all=["Install fastener"],
  none=["High-pressure air blow", "Withstand voltage test"])
q("before_after", "cm14: which step comes immediately before the guide pins are installed?",
  all=["Install fastener"], none=["Laser marking", "Immerse in electronic oil", "Install socket part"])
q("before_after", "Everything that has to be done on cm15 before the CCD inspection?",
  all=["Laser marking", "Install positioning claw"], none=["Install plug TPA insulator", "High-pressure air blow"])
q("before_after", "cm15 - what directly follows the CCD check?", all=["Install plug TPA insulator"],
  none=["High-pressure air blow"])
q("before_after", "What's the step just before step 5 on cm1?", all=["Install wire pressing frame"],
  none=["Install insulator", "Install button", "Install screws"])
q("before_after", "Once step 7 of cm1 is done, what is still left to do?",
  all=["Install screws", "High-pressure air blow"], none=["Install button", "Install locking plate"])
q("before_after", "cm4: after the continuity test, which steps remain?",
  all=["Withstand voltage test", "Template inspection", "High-pressure air blow"],
  none=["Install positioning plate", "Laser marking"])
q("before_after", "What does the operator do on cm4 immediately before the continuity test?",
  all=["Install positioning plate"], none=["Withstand voltage test", "Install pin part"])
q("before_after", "which steps precede the CCD inspection on cm17", 
  all=["Laser marking", "Thread inspection", "Terminal inspection", "Continuity withstand voltage test"],
  none=["High-pressure air blow"])
q("before_after", "cm16 step 17 - what's the step right before it?", all=["Install insulation plate"],
  none=["Soldering", "Install contact part"])
q("before_after", "On cm19, what's next after the wire is twisted?", all=["Install pin insulator"],
  none=["Continuity test", "Withstand voltage test"])

# --- counts (8) -------------------------------------------------------------------------------
q("counts", "How many steps does cm16 have?", pattern=r"\b28\b")
q("counts", "number of operations on cm18", pattern=r"\b22\b")
q("counts", "How long is the cm19 routing, in steps?", pattern=r"\b23\b")
q("counts", "cm1 - how many work steps in total?", pattern=r"\b(9|nine)\b")
q("counts", "How many different connectors do the process documents cover?", pattern=r"\b19\b")
q("counts", "How many tools does cm13 need?", pattern=r"\b(2|two)\b.*(tools?)|(tools?).*\b(2|two)\b")
q("counts", "How many distinct part numbers are there in cm13?",
  pattern=r"\b(4|four)\b.*(parts|part numbers|components|items)|(parts|part numbers).*\b(4|four)\b")
q("counts", "How many positioning springs go into a cm12?", pattern=r"\b14\b")

# --- products_using (9) -----------------------------------------------------------------------
q("products_using", "Which connectors need the electric screwdriver?", pattern=both("cm1", "cm13", "cm14"),
  none=["cm9", "cm18"])
q("products_using", "Who uses a hand press?", all=["cm9", "cm16", "cm18", "cm19"], none=["cm13", "cm14"])
q("products_using", "Which products is foolproof base p67 used on?", all=["cm7", "cm10", "cm11"],
  none=["cm12", "cm6"])
q("products_using", "The pan head screws p84 - which connectors take them?", all=["cm13", "cm14"],
  none=["cm12", "cm15"])
q("products_using", "where do we fit p25", all=["cm10", "cm11"], none=["cm7", "cm12"])
q("products_using", "Which connectors get tested with the withstand voltage fixture?", all=["cm13", "cm14"],
  none=["cm4", "cm19"])
q("products_using", "Inspection plate p60 is used for which products?", all=["cm2", "cm3"], none=["cm8", "cm9"])
q("products_using", "which builds check against p63", all=["cm8", "cm9"], none=["cm2", "cm3"])
q("products_using", "Which connectors run on the automation equipment?", all=["cm2", "cm3"],
  none=["cm8", "cm9"])

# --- loose_step (8): a step found by loose wording ------------------------------------------
q("loose_step", "When does the cm14 part get dunked in oil?", all=["Immerse in electronic oil"])
q("loose_step", "Where do the claws go in on cm15?", all=["Install positioning claw"])
q("loose_step", "which step fits the button on cm1", all=["Install button"])
q("loose_step", "On cm19, at what point is the barb turned round?", all=["Twist wire"])
q("loose_step", "Which step on cm16 uses the rubber hammer?", all=["Press-fit insulation plate"])
q("loose_step", "Where's the go/no-go gauge check on cm17?", all=["Thread inspection"])
q("loose_step", "cm13: which step puts the screws and hex nuts on?", all=["Install fastener"])
q("loose_step", "At which step of cm7 does the insulator get clipped onto the plate?", all=["Snap-fit"])

# --- part_ref (7): one part number ---------------------------------------------------------
q("part_ref", "What is p30 and which product uses it?", all=["locking plate"], pattern=r"\bcm1\b")
q("part_ref", "p83 - what is it, and on which product and step?", all=["electronic oil", "cm14"])
q("part_ref", "Which product and step is p49 fitted in?", all=["plug TPA insulator", "cm15"])
q("part_ref", "what's p85 used for", all=["CCD inspection device", "cm15"])
q("part_ref", "Tell me about part p72: name and product.", all=["guide pin", "cm14"])
q("part_ref", "p17: which screw is that and where does it go?", all=["M4 composite slot screw"],
  pattern=r"\bcm1\b")
q("part_ref", "What's p12, and in which connector does it go?", all=["threaded pin", "cm13"])

# --- refuse (10): not in the documents; no part ID in any of them -------------------------
q("refuse", "What torque do the M2x16 screws on cm13 get tightened to?", refuse=True)
q("refuse", "What colour is the insulator on cm12?", refuse=True)
q("refuse", "Who supplies the positioning springs for cm10?", refuse=True)
q("refuse", "What does one cm15 cost to build?", refuse=True)
q("refuse", "How long does the press-fit on cm8 take?", refuse=True)
q("refuse", "Total cycle time for cm1?", refuse=True)
q("refuse", "What is the first step of cm27?", refuse=True)
q("refuse", "What happens in step 12 of cm6?", refuse=True)
q("refuse", "What air pressure is the high-pressure air blow on cm7 set to?", refuse=True)
q("refuse", "How many operators are needed to staff the cm16 line?", refuse=True)


def main() -> None:
    out = Path(__file__).with_name("questions.jsonl")
    with out.open("w", encoding="utf-8") as f:
        for category, question, expect in Q:
            f.write(json.dumps({"category": category, "question": question, "expect": expect}) + "\n")
    counts: dict[str, int] = {}
    for category, _, _ in Q:
        counts[category] = counts.get(category, 0) + 1
    print(len(Q), counts)


if __name__ == "__main__":
    main()
