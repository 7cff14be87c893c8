"""Write questions.jsonl of the blind214 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids):
    """A pattern that needs every product ID as a whole word."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last (6)
    ("first_last", "Please state the first operation performed on the infusion pump door latch IPD4.",
     {"all": ["Mount latch housing"]}),
    ("first_last", "Identify the final operation in the IPD4 routing.", {"all": ["Latch force test"]}),
    ("first_last", "For the inhaler dose counter IDC9, which operation opens the sequence?",
     {"all": ["Place counter housing"]}),
    ("first_last", "Confirm the concluding step of the IDC9 dose counter assembly.", {"all": ["Count verification"]}),
    ("first_last", "What is the last thing done on the syringe plunger stop SPS4 before it leaves the station?",
     {"all": ["Stop position check"]}),
    ("first_last", "With which operation does assembly of the autoinjector needle shield ANS7 begin?",
     {"all": ["Mount shield body"]}),
    # product_tools (5)
    ("product_tools", "Please list every tool required to build IPD4.",
     {"all": ["housing fixture", "pawl tweezers", "spring loading fixture", "arbor press", "magnet inserter",
              "button press", "torque driver", "force gauge"]}),
    ("product_tools", "Identify all tooling and equipment called for in the IDC9 assembly process.",
     {"all": ["nest fixture", "micro tweezers", "spring loading fixture", "snap fixture", "ultrasonic welder",
              "actuation tester"]}),
    ("product_tools", "Which tools does the SPS4 plunger stop process use? A complete list, please.",
     {"all": ["rod fixture", "arbor press", "clip applicator", "ultrasonic welder", "deburring knife",
              "height gauge"]}),
    ("product_tools", "Enumerate the tools an operator needs at the station for the ANS7 needle shield.",
     {"all": ["assembly fixture", "spring loading fixture", "clip applicator", "torque driver", "label printer",
              "force gauge"]}),
    ("product_tools", "Confirm whether a torque driver is needed anywhere in the IDC9 dose counter build.",
     {"yes": False}),
    # product_parts (4)
    ("product_parts", "Please provide the full bill of materials (part numbers) for IPD4.",
     {"ids": ["p9780", "p9781", "p9782", "p9783", "p9784", "p9785", "p9786", "p9787"]}),
    ("product_parts", "Identify every component that goes into the inhaler dose counter IDC9.",
     {"ids": ["p9788", "p9789", "p9790", "p9791", "p9792", "p9793"]}),
    ("product_parts", "Which parts are consumed in building one SPS4?", {"ids": ["p9794", "p9795", "p9796"]}),
    ("product_parts", "List all part numbers used in the ANS7 needle shield assembly.",
     {"ids": ["p9798", "p9799", "p9796", "p9797", "p9785"]}),
    # before_after (7)
    ("before_after", "On IPD4, which operations must be directly completed before the release button can be fitted?",
     {"all": ["Fit torsion spring", "Install pivot pin"], "none": ["Insert sensor magnet", "Screw cover plate"]}),
    ("before_after", "Once the latch housing has been mounted on IPD4, which operations may start next?",
     {"all": ["Insert latch pawl", "Install pivot pin", "Insert sensor magnet"],
      "none": ["Fit torsion spring", "Fit release button"]}),
    ("before_after", "Please identify every IPD4 operation that has to be finished, directly or indirectly, "
     "before the cover plate is screwed on.",
     {"all": ["Mount latch housing", "Insert latch pawl", "Fit torsion spring", "Install pivot pin",
              "Insert sensor magnet", "Fit release button"], "none": ["Latch force test"]}),
    ("before_after", "For IDC9, what are the immediate predecessors of fitting the ratchet spring?",
     {"all": ["Insert units wheel", "Insert tens wheel"], "none": ["Snap drive pawl", "Weld counter lid"]}),
    ("before_after", "What operation follows directly once the tens wheel is in place on IDC9?",
     {"all": ["Fit ratchet spring"], "none": ["Snap drive pawl", "Weld counter lid"]}),
    ("before_after", "Confirm whether the shield spring must be inserted before the locking clips are fitted on ANS7.",
     {"yes": False}),
    ("before_after", "On the SPS4 line, what comes immediately after the collar seam is welded?",
     {"all": ["Deburr weld flash"], "none": ["Insert locking clips", "Press stop collar"]}),
    # times (7)
    ("times", "Please state the time allowed for op 70 of IPD4.", {"pattern": r"\b45\b"}),
    ("times", "What is the total work content of the IPD4 door latch, summed over all operations?",
     {"pattern": r"\b275\b|4\s*min\w*\s*(and\s*)?35"}),
    ("times", "How long does step 6 of the IDC9 process take?", {"pattern": r"\b90\b|1\.5\s*min"}),
    ("times", "Identify the overall assembly time for one inhaler dose counter IDC9.",
     {"pattern": r"\b390\b|6\.5\s*min|6\s*min\w*\s*(and\s*)?30"}),
    ("times", "Confirm the duration of the locking-clip step on SPS4.", {"pattern": r"\b45\b|0\.75\s*min"}),
    ("times", "What is the summed cycle time of all SPS4 steps?",
     {"pattern": r"\b315\b|5\.25\s*min|5\s*min\w*\s*(and\s*)?15"}),
    ("times", "How much time is allotted to the final count check on IDC9?", {"pattern": r"\b120\b|\b2\s*min"}),
    # counts (6)
    ("counts", "How many operations does the IPD4 routing contain?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Please state the number of steps in the ANS7 instruction.", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools are needed across the IDC9 process?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Identify how many distinct part numbers appear in the IPD4 bill of materials.",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "What is the count of distinct tools used on SPS4?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Counting every individual piece, how many parts go into one ANS7 needle shield?",
     {"pattern": r"\b9\b|\bnine\b"}),
    # products_using (6)
    ("products_using", "Which products call for the spring loading fixture?",
     {"pattern": both("IPD4", "IDC9", "ANS7"), "none": ["SPS4"]}),
    ("products_using", "Identify all products whose process uses the ultrasonic welder.",
     {"pattern": both("IDC9", "SPS4"), "none": ["IPD4", "ANS7"]}),
    ("products_using", "Please list the products that need a torque driver.",
     {"pattern": both("IPD4", "ANS7"), "none": ["IDC9", "SPS4"]}),
    ("products_using", "In which assemblies is part p9785 used?",
     {"pattern": both("IPD4", "ANS7"), "none": ["IDC9", "SPS4"]}),
    ("products_using", "Which products consume the locking clips p9796?",
     {"pattern": both("SPS4", "ANS7"), "none": ["IDC9", "IPD4"]}),
    ("products_using", "Confirm which of our products have a step on the arbor press.",
     {"pattern": both("IPD4", "SPS4"), "none": ["IDC9", "ANS7"]}),
    # loose_step (6)
    ("loose_step", "On IPD4, what tool is used for the bit where the door magnet is pushed into the housing?",
     {"all": ["magnet inserter"]}),
    ("loose_step", "How long is allowed on IPD4 for winding the spring onto the pawl?", {"pattern": r"\b40\b"}),
    ("loose_step", "For IDC9, please state the time for the step where the lid gets welded on.",
     {"pattern": r"\b90\b|1\.5\s*min"}),
    ("loose_step", "On SPS4, what does the operator use to trim off the flash left by welding?",
     {"all": ["deburring knife"]}),
    ("loose_step", "Which tool is needed on ANS7 for sticking the UDI label on?", {"all": ["label printer"]}),
    ("loose_step", "Identify the equipment used on IDC9 for clicking the counter through ten times to check the display.",
     {"all": ["actuation tester"]}),
    # part_ref (5)
    ("part_ref", "What is p9791 and where is it fitted?", {"all": ["ratchet spring"]}),
    ("part_ref", "How many of p9785 are required for one ANS7?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Please identify the operation that installs p9783.", {"all": ["Install pivot pin"]}),
    ("part_ref", "State the quantity of p9796 per SPS4.", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Confirm what component p9780 is.", {"all": ["latch housing"]}),
    # refuse (8)
    ("refuse", "What is the total assembly time for one ANS7 needle shield?", {"refuse": True}),
    ("refuse", "How many seconds are budgeted for applying the UDI label on the needle shield?", {"refuse": True}),
    ("refuse", "Please state the tightening torque for the cover plate screws on the door latch.", {"refuse": True}),
    ("refuse", "What weld amplitude and energy are specified for the dose counter lid?", {"refuse": True}),
    ("refuse", "Identify the supplier of the torsion spring used in the door latch.", {"refuse": True}),
    ("refuse", "What is the acceptance limit for the release force in the latch force test?", {"refuse": True}),
    ("refuse", "What is the unit cost of a syringe plunger stop?", {"refuse": True}),
    ("refuse", "How many operators are staffed on the dose counter line per shift?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
