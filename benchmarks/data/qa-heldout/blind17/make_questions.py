"""Write questions.jsonl for the blind17 held-out set (connectors cm1..cm19, docs/data_connector.txt).

Run from this folder: python3 make_questions.py
Expectations follow `kb show cmN` after `kb ingest docs/` (no times, no predecessors: document order).
"""
import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def count(n, words, spelled=None):
    """A tolerant count pattern: the number near one of the words, either order."""
    num = rf"\b{n}\b" if spelled is None else rf"(\b{n}\b|\b{spelled}\b)"
    w = "(" + "|".join(words) + ")"
    return rf"({num}.{{0,40}}{w})|({w}.{{0,40}}{num})"


def products(*ids, absent=()):
    """Every product ID as a whole word (cm1 is not matched by cm13), none of the absent ones."""
    look = "".join(rf"(?=.*\b{i}\b)" for i in ids)
    look += "".join(rf"(?!.*\b{i}\b)" for i in absent)
    return "(?s)^" + look


def step(n, name):
    return rf"(step\s*#?\s*{n}\b|{name})"


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


STEPS = ["step", "operation", "task", "job"]
PARTS = ["part", "component", "number"]

# first_last (8)
q("first_last", "I'm new on the cm4 line - what's the very first thing they do to it?", all=["Laser marking"])
q("first_last", "cm1: where does the build start, what's job one?", all=["Install socket part"])
q("first_last", "What kicks things off for cm16?", all=["Break off"])
q("first_last", "First thing that happens to a cm19 at the bench?", all=["Carrier tape break-off"])
q("first_last", "What's the last thing done to cm13 before it leaves?", all=["Withstand voltage test"])
q("first_last", "How does cm14 finish up, what's the final job?", all=["Withstand voltage test"])
q("first_last", "What's the wrap-up operation on cm5?", all=["High-pressure air blow"])
q("first_last", "Which job opens the cm3 build?", all=["Install contact"])

# product_tools (7)
q("product_tools", "What tools do I need at the cm1 station?", all=["electric screwdriver"])
q("product_tools", "Which equipment gets used when building cm2?", all=["automation equipment"])
q("product_tools", "What tooling does the cm9 build call for?", all=["hand press"])
q("product_tools", "Tools for cm13, please.", all=["electric screwdriver", "withstand voltage fixture"])
q("product_tools", "Give me the full tool kit for cm16.", all=["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"])
q("product_tools", "What gauges and gear does cm17 need?", all=["go/no-go gauge", "DP series automatic inspection equipment"])
q("product_tools", "Which tools will I be handling on cm18?", all=["feeler gauge", "pneumatic press", "hand press", "assembly tooling", "continuity tester"])

# product_parts (6)
q("product_parts", "What parts go into cm1?", ids=["p44", "p76", "p23", "p54", "p55", "p2", "p30", "p53", "p46", "p65", "p17"])
q("product_parts", "Bill of materials for cm13?", ids=["p12", "p56", "p2", "p84"])
q("product_parts", "List every part number that shows up anywhere in the cm12 process.", ids=["p26", "p50", "p42", "p73"])
q("product_parts", "All the part numbers mentioned for cm15, fixtures included?", ids=["p28", "p24", "p1", "p85", "p49"])
q("product_parts", "Which part numbers does cm6 touch, tooling and all?", ids=["p27", "p47", "p58", "p76"])
q("product_parts", "Every part number on cm14, including the tooling ones?", ids=["p83", "p7", "p57", "p3", "p84", "p72", "p71", "p70"])

# before_after (11): document order, so step n follows step n-1
q("before_after", "On cm1, once the locking plate is in, what's the very next job?", all=["Install button"], none=["Install screws", "air blow"])
q("before_after", "cm1: what has to happen right before step 8?", all=["Install insulation plate"], none=["Install button", "Install locking plate"])
q("before_after", "What do they do immediately ahead of the snap-fit on cm7?", all=["Pre-snap claw check"], none=["Post-snap", "Laser marking"])
q("before_after", "Straight after the snap-fit on cm7, what comes?", all=["Post-snap claw check"], none=["Pre-snap", "air blow"])
q("before_after", "Everything that has to be finished on cm15 before the TPA insulator can go in?", all=["Laser marking", "Install positioning claw", "CCD inspection"], none=["air blow"])
q("before_after", "Once the snap-fit is done on cm13, what's still left to do?", all=["Install fastener", "High-pressure air blow", "Withstand voltage test"], none=["Laser marking", "Install positioning spring"])
q("before_after", "What follows step 3 on cm3?", all=["Template inspection"], none=["air blow", "Install contact"])
q("before_after", "On cm10, which jobs are all done ahead of step 4?", all=["Laser marking", "Install positioning spring", "Pre-snap claw check"], none=["Post-snap", "air blow"])
q("before_after", "After the parts come out of the oil bath on cm14, what's next?", all=["Install socket part"], none=["Snap-fit", "Laser marking"])
q("before_after", "cm8: which job comes just before they press the contacts down?", all=["Install socket part"], none=["Laser marking", "Template inspection"])
q("before_after", "On cm2, what all comes after the press-fit?", all=["Laser marking", "Template inspection", "High-pressure air blow"], none=["Install contact"])

# counts (9)
q("counts", "How long is the cm16 routing - how many steps?", pattern=count(28, STEPS))
q("counts", "How many operations does a cm19 go through?", pattern=count(23, STEPS))
q("counts", "Number of steps on cm18?", pattern=count(22, STEPS))
q("counts", "How many jobs make up the cm3 process?", pattern=count(5, STEPS, "five"))
q("counts", "How many different part numbers are on cm1's list?", pattern=count(11, PARTS, "eleven"))
q("counts", "How many distinct part numbers does cm13 call for?", pattern=count(4, PARTS, "four"))
q("counts", "How many different tools are used on cm13?", pattern=count(2, ["tool"], "two"))
q("counts", "How many connector products are covered by these documents?", pattern=count(19, ["product", "connector"], "nineteen"))
q("counts", "How many positioning springs go into one cm12?", pattern=r"(\b14\b|\bfourteen\b)")

# products_using (9)
q("products_using", "Which connectors need the electric screwdriver?", pattern=products("cm1", "cm13", "cm14"))
q("products_using", "Where on the line is the hand press used - which products?", pattern=products("cm9", "cm16", "cm18", "cm19"))
q("products_using", "What gets tested with the withstand voltage fixture?", pattern=products("cm13", "cm14"))
q("products_using", "Which products run through the automation equipment?", pattern=products("cm2", "cm3"))
q("products_using", "Which connectors take p84?", pattern=products("cm13", "cm14"))
q("products_using", "Who uses inspection plate p63?", pattern=products("cm8", "cm9"))
q("products_using", "p68 - which builds is it needed on?", pattern=products("cm7", "cm10", "cm11"))
q("products_using", "Which connectors get the p25 springs fitted?", pattern=products("cm10", "cm11"))
q("products_using", "Which products are checked against p60?", pattern=products("cm2", "cm3"))

# loose_step (8): the step by number or by its operation name
q("loose_step", "On cm1, which step takes care of the screws?", pattern=step(8, "Install screws"))
q("loose_step", "Where does the oil dip happen on cm14?", pattern=step(2, "Immerse in electronic oil"))
q("loose_step", "When do the guide pins get put in on cm14?", pattern=step(6, "Install guide pin"))
q("loose_step", "At which point do the claws go into the plug insulator on cm15?", pattern=step(2, "Install positioning claw"))
q("loose_step", "On cm19, at what step is the pin barb turned around?", pattern=step(15, "Twist wire"))
q("loose_step", "Which cm16 step knocks the insulation plate down flush?", pattern=step(17, "Press-fit insulation plate"))
q("loose_step", "When does a cm2 get engraved?", pattern=step(4, "Laser marking"))
q("loose_step", "Where do the threaded pins get pushed into the insulation plate on cm13?", pattern=step(2, "Install positioning spring"))

# part_ref (7)
q("part_ref", "What is p17 and where is it used?", all=["composite slot screw", "cm1"])
q("part_ref", "What's p85 for?", all=["CCD inspection device", "cm15"])
q("part_ref", "p72 - what is it and which step fits it?", all=["guide pin", "cm14"])
q("part_ref", "What is p83?", all=["electronic oil", "cm14"])
q("part_ref", "Tell me about p26.", all=["positioning spring", "cm12"])
q("part_ref", "Where does p49 go in?", all=["TPA insulator", "cm15"])
q("part_ref", "What role does p65 play?", all=["screw bottoming tooling", "cm1"])

# refuse (10): not stated in the documents; no part ID in any of them
q("refuse", "What torque should the screwdriver be set to for the cm1 screws?", refuse=True)
q("refuse", "How long does the laser marking take on cm4?", refuse=True)
q("refuse", "What's the total build time for one cm18?", refuse=True)
q("refuse", "What colour is the insulation plate on cm14?", refuse=True)
q("refuse", "Who supplies the positioning springs for cm12?", refuse=True)
q("refuse", "How much does a cm15 cost to make?", refuse=True)
q("refuse", "What's the first step on cm20?", refuse=True)
q("refuse", "What happens at step 12 on cm3?", refuse=True)
q("refuse", "How many operators does the cm18 line need?", refuse=True)
q("refuse", "What plastic is the plug insulator on cm15 moulded from?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for row in Q:
            f.write(json.dumps(row, ensure_ascii=False) + "\n")
    cats = {}
    for row in Q:
        cats[row["category"]] = cats.get(row["category"], 0) + 1
    print(len(Q), cats)
