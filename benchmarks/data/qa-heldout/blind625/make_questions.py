"""Write questions.jsonl of the blind625 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


HPM7_PARTS = ["p15760", "p15761", "p15762", "p15763", "p15764", "p15765", "p15766"]
DES4_PARTS = ["p15767", "p15768", "p15769", "p15770", "p15771"]
HNM3_PARTS = ["p15772", "p15761", "p15773", "p15774", "p15775", "p15776"]
PCS5_PARTS = ["p15777", "p15778", "p15779", "p15770"]

HPM7_TOOLS = ["manifold fixture", "O-ring pick", "torque wrench", "valve press", "gauge spanner", "leak test rig"]
DES4_TOOLS = ["welding nest", "emitter press", "ultrasonic welder", "barb inserter", "tube guide", "flow test bench"]
HNM3_TOOLS = ["manifold fixture", "O-ring pick", "valve press", "torque wrench", "gauge spanner", "leak test rig"]
PCS5_TOOLS = ["welding nest", "diaphragm tweezers", "ultrasonic welder", "barb inserter", "flow test bench"]

Q = [
    # first_last
    ("first_last", "what's the very first thing that gets done when we build an HPM7?", {"all": ["Clamp manifold block"]}),
    ("first_last", "HPM7 manifold - which operation is at the end of the line?", {"all": ["Leak test"]}),
    ("first_last", "Which op closes out the DES4 routing?", {"all": ["Flow test"]}),
    ("first_last", "On the nutrient dosing manifold, what do the operators start with?", {"all": ["Clamp manifold body"]}),
    ("first_last", "last operation on HNM3 before it leaves the station?", {"all": ["Leak test"]}),
    ("first_last", "Where does the PCS5 emitter stake assembly begin?", {"all": ["Seat stake body"]}),
    # product_tools
    ("product_tools", "I need to cost the tooling for HPM7. Which tools does it use?", {"all": HPM7_TOOLS}),
    ("product_tools", "List every tool the DES4 stake goes through.", {"all": DES4_TOOLS}),
    ("product_tools", "what equipment is needed to assemble the nutrient dosing manifold?", {"all": HNM3_TOOLS}),
    ("product_tools", "Tools required for the pressure-compensating emitter stake, please", {"all": PCS5_TOOLS}),
    ("product_tools", "Which tools are used anywhere on the hydroponic pump manifold?", {"all": HPM7_TOOLS}),
    # product_parts
    ("product_parts", "Give me the full parts list for HPM7 with part numbers.", {"ids": HPM7_PARTS}),
    ("product_parts", "What parts go into a DES4?", {"ids": DES4_PARTS}),
    ("product_parts", "bill of materials for HNM3?", {"ids": HNM3_PARTS}),
    ("product_parts", "Which components does the PCS5 stake consume?", {"ids": PCS5_PARTS}),
    # before_after
    ("before_after", "On HPM7, which steps feed directly into fitting the outlet valves?",
     {"all": ["Screw inlet union", "Mount pressure gauge"], "none": ["Leak test"]}),
    ("before_after", "What comes right after the check valve is put in on HPM7?",
     {"all": ["Mount pressure gauge"], "none": ["Fit O-rings", "Leak test"]}),
    ("before_after", "Everything that has to be done on an HPM7 before it can go on the leak test, all the way back to the start?",
     {"all": ["Clamp manifold block", "Fit O-rings", "Screw inlet union", "Insert check valve",
              "Mount pressure gauge", "Fit outlet valves"]}),
    ("before_after", "HNM3: what has to be finished before the pump flange can be bolted on?",
     {"all": ["Fit O-rings", "Insert dosing nozzles"], "none": ["Mount float switch", "Leak test"]}),
    ("before_after", "Once the pump flange is bolted on the HNM3, what's next?",
     {"all": ["Mount float switch"], "none": ["Fit O-rings", "Insert dosing nozzles"]}),
    ("before_after", "Which operations immediately precede the flow test on PCS5?",
     {"all": ["Weld emitter cover", "Press in barb connector"]}),
    ("before_after", "On DES4, what's the operation straight after the emitter cap is welded?",
     {"all": ["Push in barb"], "none": ["Insert emitter"]}),
    # times
    ("times", "How long does it take to fit the O-rings on HPM7?", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "What's the total assembly time for one HPM7 manifold?", {"pattern": r"\b420\b|\b7(\.0)? ?min"}),
    ("times", "cycle time of op 30 on DES4?", {"pattern": r"\b9\b"}),
    ("times", "Add up all the step times for the DES4 stake - what do you get?", {"pattern": r"\b103\b"}),
    ("times", "How much labour time is in one PCS5, all steps together?", {"pattern": r"\b150\b|\b2\.5 ?min"}),
    ("times", "Step 6 on HPM7, how many seconds?", {"pattern": r"\b120\b"}),
    ("times", "If I add the check valve insertion and the pressure gauge mounting on HPM7, how long is that together?",
     {"pattern": r"\b85\b"}),
    # counts
    ("counts", "How many steps are there in the HPM7 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "number of operations for PCS5?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many different tools does DES4 need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct part numbers are on the HNM3 bill?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Counting every single piece, quantities included, how many parts go into one HPM7?",
     {"pattern": r"\b12\b|\btwelve\b"}),
    ("counts", "how many flange bolts does an HNM3 take?", {"pattern": r"\b4\b|\bfour\b"}),
    # products_using
    ("products_using", "Which products use the torque wrench?", {"pattern": both("HPM7", "HNM3"), "none": ["DES4", "PCS5"]}),
    ("products_using", "Which of our products go through the ultrasonic welder?",
     {"pattern": both("DES4", "PCS5"), "none": ["HPM7", "HNM3"]}),
    ("products_using", "What products is part p15761 built into?", {"pattern": both("HPM7", "HNM3"), "none": ["DES4", "PCS5"]}),
    ("products_using", "The barbed connector p15770 - which of our products use it?",
     {"pattern": both("DES4", "PCS5"), "none": ["HPM7", "HNM3"]}),
    ("products_using", "which assemblies need the valve press?", {"pattern": both("HPM7", "HNM3"), "none": ["DES4", "PCS5"]}),
    ("products_using", "Are the diaphragm tweezers used on more than one product? Which products need them?",
     {"pattern": r"\bPCS5\b", "none": ["HPM7", "HNM3", "DES4"]}),
    # loose_step
    ("loose_step", "On HPM7, which step is the one where the valve gets clicked into the pressure bore?",
     {"all": ["Insert check valve"]}),
    ("loose_step", "DES4 - what do you call the bit where the little tube is slid over the barb?",
     {"all": ["Attach microtube"]}),
    ("loose_step", "What tool do they use on HNM3 when the flange gets bolted down?", {"all": ["torque wrench"]}),
    ("loose_step", "On the PCS5, which operation lays the silicone membrane down?", {"all": ["Insert diaphragm"]}),
    ("loose_step", "when the gauge goes into the HPM7 with the thread tape, which tool is that done with?",
     {"all": ["gauge spanner"]}),
    ("loose_step", "which part is used in the DES4 step where the cap is fused onto the stake head?", {"ids": ["p15769"]}),
    # part_ref
    ("part_ref", "What is p15764?", {"all": ["pressure gauge"]}),
    ("part_ref", "how many of p15761 go into one HPM7?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "What's part p15775 used for?", {"all": ["flange bolt"]}),
    ("part_ref", "In which PCS5 step is p15779 fitted?", {"all": ["Weld emitter cover"]}),
    ("part_ref", "p15766 - quantity per HPM7 manifold?", {"pattern": r"\b3\b|\bthree\b"}),
    # refuse
    ("refuse", "How long does the leak test on HNM3 take?", {"refuse": True}),
    ("refuse", "What's the total build time of the nutrient dosing manifold?", {"refuse": True}),
    ("refuse", "What torque do the flange bolts on HNM3 get tightened to?", {"refuse": True}),
    ("refuse", "What flow rate in litres per hour does a DES4 emitter have to deliver?", {"refuse": True}),
    ("refuse", "Who supplies the outlet ball valves for HPM7?", {"refuse": True}),
    ("refuse", "What does the PTFE tape cost per roll?", {"refuse": True}),
    ("refuse", "What material is the HPM7 manifold block machined from?", {"refuse": True}),
    ("refuse", "Which weld amplitude is set on the ultrasonic welder for the PCS5 cover?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q), "questions")
