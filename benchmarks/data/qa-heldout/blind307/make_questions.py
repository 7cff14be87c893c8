"""Write questions.jsonl of the blind307 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID>` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

CLC5_TOOLS = ["tube clamp fixture", "rod guide", "seal press", "torque wrench", "oil dosing unit", "stroke test rig"]
LCY8_TOOLS = ["tube clamp fixture", "rod guide", "nut runner", "torque wrench", "coupling jig", "seal press",
              "stroke test rig"]
HJK4_TOOLS = ["joint fixture", "stud pliers", "shell press", "torque wrench", "grease gun", "torque gauge"]
HJT9_TOOLS = ["joint fixture", "pin press", "shell press", "grease gun", "torque driver", "torque gauge",
              "cycle tester"]

Q = [
    # first_last
    ("first_last", "Which operation opens the assembly routing of CLC5?", {"all": ["Clamp cylinder tube"]}),
    ("first_last", "Please state the final operation performed on the CLC5 lift cylinder.", {"all": ["Stroke test"]}),
    ("first_last", "For the LCY8 backrest cylinder, what is the concluding step of assembly?", {"all": ["Load test"]}),
    ("first_last", "Is 'Insert ball stud' the first operation of HJK4?", {"yes": False}),
    ("first_last", "What is the last thing done when assembling the HJT9 headrest joint?", {"all": ["Cycle test"]}),
    ("first_last", "Confirm whether the HJK4 instruction ends with the swivel torque check.", {"yes": True}),
    # product_tools
    ("product_tools", "List every tool required to assemble CLC5.", {"all": CLC5_TOOLS}),
    ("product_tools", "Which tools does the HJT9 work instruction call for, across all of its steps?", {"all": HJT9_TOOLS}),
    ("product_tools", "Enumerate the tooling needed for the LCY8 cylinder.", {"all": LCY8_TOOLS}),
    ("product_tools", "What equipment does an operator need at the station to build an HJK4?", {"all": HJK4_TOOLS}),
    ("product_tools", "Is a pin press needed anywhere in the HJK4 assembly?", {"yes": False}),
    # product_parts
    ("product_parts", "Provide the complete parts list for CLC5 by part number.",
     {"ids": ["p10460", "p10461", "p10462", "p10463", "p10464", "p10465", "p10470", "p10471"]}),
    ("product_parts", "Which part numbers go into the HJT9 joint?", {"ids": ["p10479", "p10475", "p10476", "p10478"]}),
    ("product_parts", "Itemise all components consumed in the LCY8 assembly.",
     {"ids": ["p10466", "p10467", "p10468", "p10469", "p10470", "p10471", "p10472"]}),
    ("product_parts", "What parts make up the HJK4 headrest ball joint?",
     {"ids": ["p10473", "p10474", "p10476", "p10477", "p10478"]}),
    # before_after
    ("before_after", "Which operation immediately follows 'Insert piston rod' on CLC5?",
     {"all": ["Press rod seal"], "none": ["Mount base flange"]}),
    ("before_after", "On CLC5, what has to be finished before the hydraulic oil may be filled in?",
     {"all": ["Press wiper ring", "Mount base flange"], "none": ["Screw end cap", "Stroke test"]}),
    ("before_after", "Is it required to complete 'Thread spindle nut' before 'Mount drive motor' on LCY8?", {"yes": False}),
    ("before_after", "Before the gearbox is coupled on LCY8, which operations must already be done?",
     {"all": ["Thread spindle nut", "Mount drive motor"], "none": ["Seal housing end", "Load test"]}),
    ("before_after", "Does HJT9 require the pivot bores to be greased before the friction torque is set?", {"yes": True}),
    ("before_after", "In HJK4, what comes right after the clamp ring is screwed on?",
     {"all": ["Grease joint"], "none": ["Insert ball stud"]}),
    ("before_after", "For HJT9, which operations can only start once the friction shells have been fitted?",
     {"all": ["Set friction torque"], "none": ["Press pivot pins", "Grease pivot bores", "Screw lug covers"]}),
    # times
    ("times", "What is the time allowed for step 5 of CLC5?", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "State the total assembly time of the CLC5 cylinder.", {"pattern": r"\b615\b|10\.25 ?min"}),
    ("times", "How long does the load test on LCY8 take?", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "What is the combined time of all LCY8 operations?", {"pattern": r"\b375\b|6\.25 ?min"}),
    ("times", "How much time is budgeted for pressing the pivot pins into the HJT9 bracket?",
     {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "Is the total work content of HJT9 570 seconds?", {"yes": True}),
    ("times", "Does the HJT9 instruction give step 6 a duration of one minute?", {"yes": False}),
    # counts
    ("counts", "How many operations are in the CLC5 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Count the steps of HJK4.", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct tools does HJT9 use?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different part numbers appear in the LCY8 bill of materials?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many O-rings does one CLC5 take?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "Does HJK4 consist of five steps?", {"yes": False}),
    # products_using
    ("products_using", "Which products use the torque wrench?", {"all": ["CLC5", "LCY8", "HJK4"], "none": ["HJT9"]}),
    ("products_using", "In which assemblies does the shell press appear?",
     {"all": ["HJK4", "HJT9"], "none": ["CLC5", "LCY8"]}),
    ("products_using", "Which products consume part p10471?", {"all": ["CLC5", "LCY8"], "none": ["HJK4", "HJT9"]}),
    ("products_using", "Name the products that require the M4 screws p10478.",
     {"all": ["HJK4", "HJT9"], "none": ["CLC5", "LCY8"]}),
    ("products_using", "Is the stroke test rig used on any product other than CLC5?", {"yes": True, "all": ["LCY8"]}),
    ("products_using", "Which of the products need a grease gun?", {"all": ["HJK4", "HJT9"], "none": ["CLC5", "LCY8"]}),
    # loose_step
    ("loose_step", "In CLC5, which step is the one where the seal gets pushed into the gland groove?",
     {"all": ["Press rod seal"]}),
    ("loose_step", "How long should filling the CLC5 cylinder with oil take?", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("loose_step", "On LCY8, what tool is used when the motor gets bolted on?", {"all": ["torque wrench"]}),
    ("loose_step", "In HJT9, which step closes up the lug slots, and with which tool?",
     {"all": ["Screw lug covers", "torque driver"]}),
    ("loose_step", "Which part is used in the HJK4 step where the ball goes into the housing socket?",
     {"ids": ["p10474"]}),
    ("loose_step", "For LCY8, what operation comes after the nut is run down the spindle?", {"all": ["Couple gearbox"]}),
    # part_ref
    ("part_ref", "What is part p10465 used for?", {"all": ["end cap"]}),
    ("part_ref", "How many of p10470 does mounting the LCY8 drive motor need?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "In which step is p10475 installed on HJT9?", {"all": ["Press pivot pins"]}),
    ("part_ref", "What is p10468?", {"all": ["spindle nut"]}),
    ("part_ref", "How many friction shells p10476 go into one HJK4?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "What tightening torque is specified for the CLC5 end cap?", {"refuse": True}),
    ("refuse", "What grade of hydraulic oil goes into the CLC5?", {"refuse": True}),
    ("refuse", "Who supplies the DC motor fitted to LCY8?", {"refuse": True}),
    ("refuse", "How long does it take to assemble an HJK4?", {"refuse": True}),
    ("refuse", "What is the rated load capacity of the HJK4 ball joint?", {"refuse": True}),
    ("refuse", "What swivel torque range is acceptable for HJK4?", {"refuse": True}),
    ("refuse", "What is the unit cost of the HJT9 articulation bracket?", {"refuse": True}),
    ("refuse", "What is the stroke length of the CLC5 cylinder?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
