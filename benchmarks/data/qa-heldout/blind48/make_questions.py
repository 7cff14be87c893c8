"""Write questions.jsonl of the blind48 held-out set (run from this folder).

    python make_questions.py

Facts (checked with `kb show <ID>` on the committed documents):
EPP4 electronic pipette, 7 steps, 400 s: 1 Mount handle chassis 20 | 2 Insert stepper motor 45 (1) |
  3 Connect motor flex 60 (2) | 4 Fit piston seal 30 (1) | 5 Attach tip cone 40 (3, 4) |
  6 Install battery pack 25 (5) | 7 Calibrate volume 180 (6); parts p5301-p5309.
CTR9 centrifuge rotor, 8 steps (op 10-80), 485 s: 10 Fix rotor body 30 | 20 Press hub insert 50 (10) |
  30 Fit drive pin 25 (20) | 40 Insert bucket pivots 90 (10) | 50 Hang buckets 75 (40) |
  60 Mount lid seal 35 (30, 50) | 70 Fasten lid 60 (60) | 80 Dynamic balance 120 (70);
  parts p5321-p5327 and p5307 (4 M2 screws).
IDR2 incubator door, 7 steps, no times, document order: Lay out door panel, Fit inner glass,
  Apply door gasket, Mount hinges, Apply heater foil, Clip magnetic latch, Door seal test; parts p5341-p5347.
OSP5 orbital shaker, 6 steps, 480 s: 1 Fix base frame 60 | 2 Mount drive motor 120 (1) |
  3 Press eccentric bearing 90 (1) | 4 Fit drive belt 60 (2, 3) | 5 Mount platform 120 (4) |
  6 Check platform clearance 30 (5); parts p5361-p5366, p5345 (3 M4 screws), p5307 (4 M2 screws).
Shared: torque driver (all four), seal press (EPP4, CTR9), feeler gauge (IDR2, OSP5), bearing press (OSP5 only),
  p5307 (EPP4, CTR9, OSP5), p5345 (IDR2, OSP5).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


EPP4_TOOLS = ["pipette fixture", "motor holder", "ESD tweezers", "seal press", "torque driver",
              "battery cover tool", "analytical balance"]
CTR9_TOOLS = ["rotor fixture", "seal press", "pin punch", "bucket gauge", "O-ring tool", "torque driver",
              "balancing machine"]
IDR2_TOOLS = ["padded work table", "suction lifter", "gasket roller", "torque driver", "laminating roller",
              "latch clip tool", "feeler gauge"]
OSP5_TOOLS = ["assembly fixture", "torque driver", "bearing press", "belt tension gauge", "feeler gauge"]

Q = [
    # first_last
    ("first_last", "For the electronic pipette EPP4, which operation opens the routing?",
     {"all": ["Mount handle chassis"]}),
    ("first_last", "Please confirm the final operation performed on centrifuge rotor CTR9.",
     {"all": ["Dynamic balance"]}),
    ("first_last", "What is the concluding operation of the IDR2 incubator door assembly?",
     {"all": ["Door seal test"]}),
    ("first_last", "With which operation does assembly of the orbital shaker OSP5 commence?",
     {"all": ["Fix base frame"]}),
    ("first_last", "Is it correct that volume calibration is the last thing done on the EPP4 pipette?",
     {"yes": True}),
    ("first_last", "Can you confirm that work on IDR2 starts by fitting the inner glass?",
     {"yes": False}),
    # product_tools
    ("product_tools", "Please list every tool required to build EPP4.", {"all": EPP4_TOOLS}),
    ("product_tools", "Which tools does the CTR9 routing sheet call for, across all of its operations?",
     {"all": CTR9_TOOLS}),
    ("product_tools", "For audit purposes, what equipment is needed to assemble the incubator door IDR2?",
     {"all": IDR2_TOOLS}),
    ("product_tools", "State the complete tool set named in the OSP5 work instruction.", {"all": OSP5_TOOLS}),
    ("product_tools", "Does any operation on the orbital shaker OSP5 require the seal press?", {"yes": False}),
    # product_parts
    ("product_parts", "Enumerate all part numbers consumed in assembling the electronic pipette.",
     {"ids": [f"p{n}" for n in range(5301, 5310)]}),
    ("product_parts", "Which parts go into CTR9? Give me the part numbers, please.",
     {"ids": [f"p{n}" for n in range(5321, 5328)] + ["p5307"]}),
    ("product_parts", "Provide the complete bill of materials for the IDR2 door, by part number.",
     {"ids": [f"p{n}" for n in range(5341, 5348)]}),
    ("product_parts", "What parts, identified by number, does the orbital shaker OSP5 require?",
     {"ids": [f"p{n}" for n in range(5361, 5367)] + ["p5345", "p5307"]}),
    # before_after
    ("before_after", "On EPP4, which operations must be complete immediately before Attach tip cone may begin?",
     {"all": ["Connect motor flex", "Fit piston seal"], "none": ["Install battery pack", "Calibrate volume"]}),
    ("before_after", "For CTR9, what operation directly follows op 70, fastening the lid?",
     {"all": ["Dynamic balance"], "none": ["Hang buckets", "Fit drive pin"]}),
    ("before_after", "Is it correct that Mount lid seal on the centrifuge rotor cannot start until both op 30 "
     "and op 50 are finished?", {"yes": True}),
    ("before_after", "Before the buckets are hung on CTR9, which operations have to be completed, directly or "
     "indirectly?", {"all": ["Insert bucket pivots", "Fix rotor body"], "none": ["Press hub insert", "Fit drive pin"]}),
    ("before_after", "On OSP5, what has to be done prior to step 4, fitting the drive belt?",
     {"all": ["Mount drive motor", "Press eccentric bearing"], "none": ["Mount platform", "Check platform clearance"]}),
    ("before_after", "In the IDR2 instruction, which operation comes right after the hinges are mounted?",
     {"all": ["Apply heater foil"], "none": ["Clip magnetic latch", "Door seal test"]}),
    ("before_after", "Does step 4 of EPP4, Fit piston seal, depend on the stepper motor having been inserted?",
     {"yes": False}),
    # times
    ("times", "What is the standard time for step 3 of the electronic pipette?", {"pattern": r"\b60\b|\b1 ?min"}),
    ("times", "How long does the dynamic balancing of CTR9 take?", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "I need the total assembly time for OSP5.", {"pattern": r"\b480\b|\b8 ?min"}),
    ("times", "What does the full EPP4 routing add up to in time?", {"pattern": r"\b400\b"}),
    ("times", "How much time is allotted to pressing in the hub insert on the centrifuge rotor?",
     {"pattern": r"\b50\b"}),
    ("times", "Can you confirm the duration of the eccentric bearing press operation on OSP5?",
     {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "What time is planned for the pipette operation in which the piston seal is fitted?",
     {"pattern": r"\b30\b"}),
    # counts
    ("counts", "How many operations make up the CTR9 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "What is the number of steps in the incubator door IDR2 instruction?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct tools are needed for OSP5?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many different part numbers appear on the EPP4 routing?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "Counting each tool once, how many tools does the centrifuge rotor CTR9 require?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many steps are in the orbital shaker work instruction?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "Which products require the torque driver?",
     {"pattern": products("EPP4", "CTR9", "IDR2", "OSP5")}),
    ("products_using", "In which products is the seal press used?",
     {"pattern": products("EPP4", "CTR9"), "none": ["IDR2", "OSP5"]}),
    ("products_using", "Which assemblies make use of the feeler gauge?",
     {"pattern": products("IDR2", "OSP5"), "none": ["EPP4", "CTR9"]}),
    ("products_using", "Which products consume part p5307?",
     {"pattern": products("EPP4", "CTR9", "OSP5"), "none": ["IDR2"]}),
    ("products_using", "The M4 screws: in which products are they fitted?",
     {"pattern": products("IDR2", "OSP5"), "none": ["EPP4", "CTR9"]}),
    ("products_using", "Which products call for the bearing press?",
     {"pattern": products("OSP5"), "none": ["EPP4", "CTR9", "IDR2"]}),
    # loose_step
    ("loose_step", "On the pipette, which operation is the one where the battery is slid into the handle?",
     {"all": ["Install battery pack"]}),
    ("loose_step", "What tool is used on CTR9 when the swing buckets get hung on their pins?",
     {"all": ["bucket gauge"]}),
    ("loose_step", "For IDR2, which tool is specified where the heating foil is stuck onto the panel?",
     {"all": ["laminating roller"]}),
    ("loose_step", "On the orbital shaker, which part is needed when the belt is looped over the pulleys?",
     {"ids": ["p5365"]}),
    ("loose_step", "EPP4: name the operation in which the flex cable gets plugged into the control board.",
     {"all": ["Connect motor flex"]}),
    ("loose_step", "On IDR2, the bit where the silicone seal is pressed into the frame channel: which tool is "
     "specified for it?", {"all": ["gasket roller"]}),
    # part_ref
    ("part_ref", "What is part p5324, and how many of them are required?",
     {"all": ["pivot pin"], "pattern": r"\b6\b|\bsix\b"}),
    ("part_ref", "What is p5306 used for?", {"all": ["piston seal"]}),
    ("part_ref", "How many of p5345 does the orbital shaker take?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "Please identify part number p5361.", {"all": ["base frame"]}),
    ("part_ref", "In which IDR2 operation is p5347 installed?", {"all": ["Clip magnetic latch"]}),
    # refuse
    ("refuse", "What cycle time is specified for applying the gasket on the IDR2 door?", {"refuse": True}),
    ("refuse", "What tightening torque applies to the tip cone screws on EPP4?", {"refuse": True}),
    ("refuse", "Who supplies the stepper motor used in the electronic pipette?", {"refuse": True}),
    ("refuse", "What is the maximum permitted speed of the CTR9 rotor?", {"refuse": True}),
    ("refuse", "What is the total assembly time of the incubator door IDR2?", {"refuse": True}),
    ("refuse", "How many operators are assigned to the motor mounting station of OSP5?", {"refuse": True}),
    ("refuse", "What imbalance limit must the CTR9 rotor meet at dynamic balancing?", {"refuse": True}),
    ("refuse", "Which operation comes first on the microplate reader MPR7?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
