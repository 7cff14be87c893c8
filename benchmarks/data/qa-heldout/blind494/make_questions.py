"""Write questions.jsonl of the blind494 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` stores them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


AAP4_PARTS = [f"p{n}" for n in range(13580, 13588)]
TAP7_PARTS = ["p13588", "p13589", "p13583", "p13584", "p13590", "p13591", "p13592", "p13585"]
CVD8_PARTS = ["p13593", "p13594", "p13596", "p13595"]
CDD5_PARTS = ["p13597", "p13598", "p13594", "p13599"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building an AAP4?", {"all": ["Place lower housing"]}),
    ("first_last", "Which operation closes out the TAP7 routing?", {"all": ["Leak and flow test"]}),
    ("first_last", "cvd8 - what step comes last?", {"all": ["Bag and label"]}),
    ("first_last", "Where does assembly of the ceramic disc diffuser start?", {"all": ["Set disc housing"]}),
    ("first_last", "what do we end the CDD5 build with", {"all": ["Bubble test"]}),
    ("first_last", "Opening op on the twin-outlet pump TAP7?", {"all": ["Load twin housing"]}),
    # product_tools
    ("product_tools", "List every tool I need at the line for the AAP4.",
     {"all": ["pump nest", "coil press", "rocker tweezers", "diaphragm fixture", "soldering iron",
              "torque screwdriver", "arbor press", "flow meter"]}),
    ("product_tools", "Which tools does the TAP7 routing call for?",
     {"all": ["pump nest", "pivot press", "diaphragm fixture", "cord clamp pliers", "manifold press",
              "torque screwdriver", "leak tester"]}),
    ("product_tools", "What equipment do I have to budget for to put together the check valve diffuser CVD8?",
     {"all": ["bench vice", "valve insertion pin", "arbor press", "rubber grip pad", "leak tester", "label printer"]}),
    ("product_tools", "tools for cdd5?",
     {"all": ["assembly fixture", "suction lifter", "valve insertion pin", "arbor press", "leak tester"]}),
    ("product_tools", "Is a soldering iron needed anywhere in the TAP7 build?", {"yes": False}),
    # product_parts
    ("product_parts", "Give me the full parts list for AAP4 with part numbers.", {"ids": AAP4_PARTS}),
    ("product_parts", "Which part numbers go into a TAP7?", {"ids": TAP7_PARTS}),
    ("product_parts", "What components does one CVD8 consume?", {"ids": CVD8_PARTS}),
    ("product_parts", "Bill of materials for the ceramic disc diffuser, please.", {"ids": CDD5_PARTS}),
    # before_after
    ("before_after", "On AAP4, what has to be finished directly before the upper housing goes on?",
     {"all": ["Stretch diaphragm", "Solder coil leads"], "none": ["Press rubber feet", "Airflow test"]}),
    ("before_after", "In TAP7, which operations can start right after op 10?",
     {"all": ["Mount twin rocker", "Route mains cord"], "none": ["Stretch diaphragms", "Screw cover", "Leak and flow test"]}),
    ("before_after", "Everything that has to be done on a TAP7 before the cover can be screwed on?",
     {"all": ["Load twin housing", "Mount twin rocker", "Stretch diaphragms", "Route mains cord",
              "Fit air manifold", "Insert outlet nozzles"], "none": ["Leak and flow test"]}),
    ("before_after", "Can the rubber feet on the AAP4 be pressed in before the coil leads are soldered?", {"yes": False}),
    ("before_after", "What follows the duckbill valve insertion on CVD8?",
     {"all": ["Press hose barb"], "none": ["Clamp diffuser body"]}),
    ("before_after", "Which steps feed directly into the bubble test on CDD5?",
     {"all": ["Fit duckbill valve", "Press retaining ring"], "none": ["Set disc housing", "Lay ceramic disc"]}),
    ("before_after", "For the AAP4, does the coil have to be mounted before the diaphragm is stretched?", {"yes": False}),
    # times
    ("times", "How long does the airflow test on AAP4 take?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "Total assembly time for one TAP7?", {"pattern": r"\b480\b|\b8 min"}),
    ("times", "If I add up every step of the CVD8, what labour time do I get per unit?", {"pattern": r"\b150\b|\b2\.5 min"}),
    ("times", "time for step 5 of the aap4", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "How many seconds do mounting the coil and soldering its leads take together on the AAP4?",
     {"pattern": r"\b125\b"}),
    ("times", "TAP7: op 30 plus op 50, combined time?", {"pattern": r"\b110\b"}),
    ("times", "How long is the back-flow check on the check valve diffuser?", {"pattern": r"\b40\b"}),
    # counts
    ("counts", "How many steps are in the AAP4 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Number of different tools on the TAP7?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations does the ceramic disc diffuser have?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many distinct part numbers does CVD8 use?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many screws go into one TAP7?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Counting every single piece, screws and feet included, how many parts go into an AAP4?",
     {"pattern": r"\b14\b|\bfourteen\b"}),
    # products_using
    ("products_using", "Which products use the arbor press?",
     {"pattern": prods("AAP4", "CVD8", "CDD5"), "none": ["TAP7"]}),
    ("products_using", "The leak tester - which of our products go through it?",
     {"pattern": prods("TAP7", "CVD8", "CDD5"), "none": ["AAP4"]}),
    ("products_using", "Which products contain the duckbill valve?",
     {"pattern": prods("CVD8", "CDD5"), "none": ["AAP4", "TAP7"]}),
    ("products_using", "Is the torque screwdriver shared between products? Which ones use it?",
     {"pattern": prods("AAP4", "TAP7"), "none": ["CVD8", "CDD5"]}),
    ("products_using", "What products need the M3 self-tapping screws?",
     {"pattern": prods("AAP4", "TAP7"), "none": ["CVD8", "CDD5"]}),
    ("products_using", "where is the valve insertion pin used", {"pattern": prods("CVD8", "CDD5"), "none": ["AAP4", "TAP7"]}),
    # loose_step
    ("loose_step", "On the AAP4, which step is the one where the little rubber feet get pushed into the bottom?",
     {"all": ["Press rubber feet"]}),
    ("loose_step", "TAP7 - which op is it where the power cable goes through the strain relief?",
     {"all": ["Route mains cord"]}),
    ("loose_step", "In the CVD8 instruction, what's the step where the stone gets twisted onto the outlet?",
     {"all": ["Seat airstone"]}),
    ("loose_step", "Which tool is used when the rubber membrane gets pulled over the rocker cup on the AAP4?",
     {"all": ["diaphragm fixture"]}),
    ("loose_step", "How long does it take to hook the rocker onto its pivot on the AAP4?", {"pattern": r"\b60\b|\b1 min"}),
    ("loose_step", "CDD5: what do you use to snap the ring over the edge of the disc?", {"all": ["arbor press"]}),
    # part_ref
    ("part_ref", "What is p13590 for?", {"all": ["air manifold"]}),
    ("part_ref", "How many of p13587 does an AAP4 need?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Which step installs part p13599?", {"all": ["Press retaining ring"]}),
    ("part_ref", "what's p13583 and which products is it in?", {"all": ["diaphragm"], "pattern": prods("AAP4", "TAP7")}),
    ("part_ref", "p13585 - how many per TAP7?", {"pattern": r"\b6\b|\bsix\b"}),
    # refuse
    ("refuse", "How long does the bubble test take on the CDD5?", {"refuse": True}),
    ("refuse", "What torque do the TAP7 cover screws get tightened to?", {"refuse": True}),
    ("refuse", "What airflow in litres per hour does the AAP4 have to reach in its airflow test?", {"refuse": True}),
    ("refuse", "Who supplies the ceramic discs for the CDD5?", {"refuse": True}),
    ("refuse", "What does a duckbill valve cost us per piece?", {"refuse": True}),
    ("refuse", "What temperature is the soldering iron set to for the AAP4 coil leads?", {"refuse": True}),
    ("refuse", "What's the total build time of the ceramic disc diffuser?", {"refuse": True}),
    ("refuse", "What material is the CVD8 diffuser body moulded from?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
