"""Write questions.jsonl of the blind124 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids):
    return r"(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


MIN1 = r"\b60\b|\b1(\.0)? ?min"

Q = [
    # first_last
    ("first_last", "For the record, which operation opens the SCR4 step chain roller routing?", {"all": ["Press bushing"]}),
    ("first_last", "What is the final operation performed on the handrail bracket HRB2?", {"all": ["Final inspection"]}),
    ("first_last", "Please state the first thing an operator does when building door lock switch DLS8.", {"all": ["Mount switch housing"]}),
    ("first_last", "Which step closes out the DLS8 assembly?", {"all": ["Continuity test"]}),
    ("first_last", "What does the GSH3 guide shoe build start with?", {"all": ["Clamp shoe base"]}),
    ("first_last", "Name the last operation carried out on the step chain roller.", {"all": ["Check run-out"]}),
    # product_tools
    ("product_tools", "List every tool required to assemble SCR4.",
     {"all": ["arbor press", "circlip pliers", "tyre mounting cone", "seal driver", "dial gauge"]}),
    ("product_tools", "Which tools does the HRB2 handrail bracket routing call for, in full?",
     {"all": ["bracket fixture", "arbor press", "rubber mallet", "torque wrench", "pad press", "label printer", "go/no-go gauge"]}),
    ("product_tools", "What tooling must be on hand at the DLS8 station?",
     {"all": ["assembly fixture", "contact pliers", "spring hook", "torque screwdriver", "circlip pliers", "multimeter"]}),
    ("product_tools", "For the audit file, enumerate the tools used on the elevator guide shoe GSH3.",
     {"all": ["shoe fixture", "liner press", "spring hook", "arbor press", "torque wrench", "go/no-go gauge"]}),
    ("product_tools", "Apart from the arbor press, what tools does the step chain roller need?",
     {"all": ["circlip pliers", "tyre mounting cone", "seal driver", "dial gauge"]}),
    # product_parts
    ("product_parts", "Give me every part number that goes into SCR4.",
     {"ids": ["p1450", "p1451", "p1452", "p1453", "p1454", "p1455", "p1456"]}),
    ("product_parts", "Which parts, by ID, are consumed in building HRB2?",
     {"ids": ["p1460", "p1461", "p1462", "p1463", "p1464", "p1465", "p1466", "p1467"]}),
    ("product_parts", "List the component part numbers for door lock switch DLS8.",
     {"ids": ["p1470", "p1471", "p1472", "p1473", "p1474", "p1453", "p1475", "p1476"]}),
    ("product_parts", "what parts make up the gsh3 guide shoe",
     {"ids": ["p1480", "p1481", "p1482", "p1483", "p1484", "p1464"]}),
    # before_after
    ("before_after", "On SCR4, which operations must be finished immediately before the dust seals are fitted?",
     {"all": ["Mount tyre", "Insert axle"], "none": ["Check run-out"]}),
    ("before_after", "Is it required on SCR4 that the retaining ring is fitted before the axle goes in?", {"yes": True}),
    ("before_after", "Confirm: must the tyre be mounted before the ball bearings are pressed on the step chain roller?", {"yes": False}),
    ("before_after", "HRB2: what has to be completed, directly or indirectly, before the slide pad can be fitted?",
     {"all": ["Clamp bracket body", "Press guide rollers", "Fit roller covers", "Bolt mounting plate"],
      "none": ["Mount guide profile", "Apply ID label", "Final inspection"]}),
    ("before_after", "What comes directly after the guide profile is mounted on the handrail bracket?",
     {"all": ["Apply ID label"], "none": ["Final inspection"]}),
    ("before_after", "In the guide shoe GSH3, which steps can start as soon as the shoe base is clamped?",
     {"all": ["Insert guide liner", "Fit damping springs"], "none": ["Mount shoe housing"]}),
    ("before_after", "DLS8 - are the terminal screws installed before the return spring is fitted?", {"yes": False}),
    # times
    ("times", "What is the standard time of step 2 on SCR4?", {"pattern": MIN1}),
    ("times", "Total work content for the step chain roller SCR4, please.", {"pattern": r"\b370\b"}),
    ("times", "How long does op 40 on HRB2 take?", {"pattern": MIN1}),
    ("times", "What's the combined duration of all the handrail bracket operations?", {"pattern": r"\b295\b"}),
    ("times", "How much time is allowed on GSH3 for the part where the damping springs go in?", {"pattern": MIN1}),
    ("times", "Sum of all step times for GSH3?", {"pattern": r"\b450\b|\b7\.5 ?min"}),
    ("times", "How many seconds does the run-out check on the roller take?", {"pattern": r"\b120\b"}),
    # counts
    ("counts", "How many steps does the HRB2 routing have?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Number of operations in the door lock switch instruction?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Count the distinct tools used on GSH3.", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many terminal screws does one DLS8 need?", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "In total, how many M8 hex bolts go into one handrail bracket?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different part numbers appear in the SCR4 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Which products use the arbor press?", {"pattern": prods("scr4", "hrb2", "gsh3"), "none": ["DLS8"]}),
    ("products_using", "Which assemblies call for a torque wrench?", {"pattern": prods("hrb2", "gsh3"), "none": ["DLS8", "SCR4"]}),
    ("products_using", "Where is the retaining ring used?", {"pattern": prods("scr4", "dls8"), "none": ["GSH3", "HRB2"]}),
    ("products_using", "Which products need the M8 hex bolts?", {"pattern": prods("hrb2", "gsh3"), "none": ["DLS8", "SCR4"]}),
    ("products_using", "On which products is a spring hook used?", {"pattern": prods("dls8", "gsh3"), "none": ["SCR4", "HRB2"]}),
    ("products_using", "Which of our products are built with circlip pliers?", {"pattern": prods("scr4", "dls8"), "none": ["GSH3", "HRB2"]}),
    # loose_step
    ("loose_step", "On the step chain roller, what tool is used for the bit where the tyre gets stretched over the rim?", {"all": ["tyre mounting cone"]}),
    ("loose_step", "HRB2: when the covers get knocked onto the rollers, what tool does the operator use?", {"all": ["rubber mallet"]}),
    ("loose_step", "For the door lock switch, which operation is the one where the shaft gets locked in with a ring?", {"all": ["Secure actuator shaft"]}),
    ("loose_step", "In GSH3, the step where the nylon piece is pushed into the channel - what tool is used there?", {"all": ["liner press"]}),
    ("loose_step", "When the label gets stuck on the handrail bracket, which part number is used?", {"ids": ["p1467"]}),
    ("loose_step", "For DLS8, what instrument is used when checking that the contacts open and close?", {"all": ["multimeter"]}),
    # part_ref
    ("part_ref", "What is p1482 used for?", {"all": ["damping spring"]}),
    ("part_ref", "How many of part p1461 go into one handrail bracket?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "Which product and which step use p1455?", {"all": ["SCR4", "Insert axle"]}),
    ("part_ref", "What is part p1476?", {"all": ["cover screw"]}),
    ("part_ref", "How many p1456 does the step chain roller take?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "What tightening torque is specified for the M8 bolts on HRB2?", {"refuse": True}),
    ("refuse", "Who approved revision B of the SCR4 routing?", {"refuse": True}),
    ("refuse", "What time is allowed for the continuity test on DLS8?", {"refuse": True}),
    ("refuse", "Which supplier provides the polyurethane tyres for the step chain roller?", {"refuse": True}),
    ("refuse", "What is the maximum permissible radial run-out for SCR4?", {"refuse": True}),
    ("refuse", "What is the total cycle time for the door lock switch?", {"refuse": True}),
    ("refuse", "What material grade is the nylon guide liner in GSH3 made of?", {"refuse": True}),
    ("refuse", "How many handrail brackets are installed per escalator?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
