"""Write questions.jsonl of the blind75 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Products: GL8, MAJ4, DCG6 (no times, document order), ST5.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*words):
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{w}\b)" for w in words)


Q = [
    # first_last (6)
    ("first_last", "We're setting up a new bench for the GL8 gas lifts. What's the very first operation on it?",
     {"all": ["Clamp outer tube"]}),
    ("first_last", "MAJ4 — which op starts the routing?", {"all": ["Mount joint housing"]}),
    ("first_last", "what's the final thing done on the monitor arm joint before it leaves the cell",
     {"all": ["Check swivel torque"]}),
    ("first_last", "Hi, quick one: on DCG6, what do the operators begin with?", {"all": ["Set gearbox housing"]}),
    ("first_last", "Which operation closes out the desk crank gearbox?", {"all": ["Run test"]}),
    ("first_last", "Our auditor wants to know how the ST5 tilt mechanism is finished off. Last step?",
     {"all": ["Tilt test"]}),
    # product_tools (5)
    ("product_tools", "I'm ordering a second set of equipment for the gas lift line. Which tools does GL8 need, all of them?",
     {"all": ["tube vise", "rod guide", "seal press", "torque driver", "crimping press", "gas charging rig",
              "clip pliers", "stroke tester"]}),
    ("product_tools", "tool list for the monitor arm joint please",
     {"all": ["assembly fixture", "seal press", "arbor press", "spring stacking jig", "torque driver", "torque gauge"]}),
    ("product_tools", "What equipment has to be at the station to build a DCG6 from start to finish?",
     {"all": ["assembly fixture", "shaft installer", "bearing press", "gear mesh gauge", "grease gun",
              "torque driver", "clip pliers", "crank test stand"]}),
    ("product_tools", "Which tools are used across the whole ST5 process?",
     {"all": ["tilt fixture", "spring compressor", "knob wrench", "rivet tool", "grease gun", "torque driver",
              "tilt test rig"]}),
    ("product_tools", "On MAJ4, which tools get used at more than one operation?",
     {"all": ["torque driver", "assembly fixture"], "none": ["arbor press", "torque gauge", "spring stacking jig"]}),
    # product_parts (4)
    ("product_parts", "Purchasing needs the full bill of parts for GL8, with part numbers.",
     {"ids": ["p7001", "p7002", "p7003", "p7004", "p7005", "p7006", "p7007", "p7008"]}),
    ("product_parts", "which parts go into a monitor arm joint MAJ4?",
     {"ids": ["p7020", "p7021", "p7022", "p7023", "p7024", "p7025", "p7026", "p7027"]}),
    ("product_parts", "Can you list every part number the desk crank gearbox consumes?",
     {"ids": ["p7040", "p7041", "p7042", "p7043", "p7044", "p7045", "p7046", "p7047", "p7048", "p7026", "p7008"]}),
    ("product_parts", "ST5 parts list?",
     {"ids": ["p7060", "p7061", "p7062", "p7063", "p7064", "p7065", "p7066", "p7067", "p7068", "p7046", "p7026"]}),
    # before_after (7)
    ("before_after", "On the gas lift, what has to be finished directly before the cylinder head is joined?",
     {"all": ["Press in rod seal", "Fit release valve"], "none": ["Charge nitrogen", "Fit dust cover", "Stroke test"]}),
    ("before_after", "We keep getting GL8 units to the nitrogen station too early. Everything that must be done "
     "before the nitrogen charge, please, not only the step right before it.",
     {"all": ["Clamp outer tube", "Insert piston rod", "Press in rod seal", "Fit release valve", "Join cylinder head"],
      "none": ["Fit dust cover", "Stroke test"]}),
    ("before_after", "MAJ4: once the tension nut is on, what's the next op?",
     {"all": ["Attach arm link"], "none": ["Snap on cover cap", "Check swivel torque", "Stack disc springs"]}),
    ("before_after", "Does stacking the disc springs on the monitor arm joint depend on the pivot shaft being inserted first?",
     {"yes": False}),
    ("before_after", "For the crank gearbox, which step comes immediately before the bevel gear is fitted?",
     {"all": ["Press output bearings"], "none": ["Grease gears", "Close housing", "Insert input shaft"]}),
    ("before_after", "After the base plate of ST5 is clamped, which operations can start straight away?",
     {"all": ["Insert torsion spring", "Fit lock lever", "Grease pivot"],
      "none": ["Attach seat plate", "Tilt test", "Mount tension knob"]}),
    ("before_after", "Does the lock lever on the ST5 have to be fitted before the seat plate goes on?", {"yes": True}),
    # times (7)
    ("times", "how long is step 4 on GL8?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "Planning is asking for the total work content of one chair gas lift. What do the documents add up to?",
     {"pattern": r"\b430\b"}),
    ("times", "On the monitor arm joint, how much time does it take to put the tension nut on and set the preload?",
     {"pattern": r"\b60\b|\b1 min"}),
    ("times", "Total assembly time for MAJ4?", {"pattern": r"\b285\b"}),
    ("times", "How long does bolting the seat plate onto the ST5 take?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "Summed up over all its steps, how long is one ST5 tilt mechanism?", {"pattern": r"\b435\b"}),
    ("times", "The nitrogen filling on the gas lift feels slow. What time is allowed for it?",
     {"pattern": r"\b120\b|\b2 min"}),
    # counts (6)
    ("counts", "How many operations does the GL8 routing have?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "number of steps for ST5", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does a DCG6 need?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "I count the tools on the monitor arm joint sheet, how many distinct ones are there?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different part numbers does the ST5 use?", {"pattern": r"\b11\b|\beleven\b"}),
    ("counts", "When the gearbox housing of the DCG6 is closed, how many screws go in?", {"pattern": r"\b4\b|\bfour\b"}),
    # products_using (6)
    ("products_using", "Which products need the seal press?",
     {"pattern": both("GL8", "MAJ4"), "none": ["ST5", "DCG6"]}),
    ("products_using", "The clip pliers are broken. Which of our products does that hold up?",
     {"pattern": both("GL8", "DCG6"), "none": ["ST5", "MAJ4"]}),
    ("products_using", "what uses the grease gun", {"pattern": both("DCG6", "ST5"), "none": ["GL8", "MAJ4"]}),
    ("products_using", "We're short on p7026. Which products are affected?",
     {"pattern": both("MAJ4", "DCG6", "ST5"), "none": ["GL8"]}),
    ("products_using", "In which products does part p7008 appear?", {"pattern": both("GL8", "DCG6"), "none": ["ST5", "MAJ4"]}),
    ("products_using", "Which products are built on the assembly fixture?",
     {"pattern": both("MAJ4", "DCG6"), "none": ["ST5", "GL8"]}),
    # loose_step (6)
    ("loose_step", "On the GL8, the bit where the seal gets pressed in: which step number is that?",
     {"pattern": r"\b3\b", "all": ["rod seal"]}),
    ("loose_step", "When the gas gets filled into the gas lift, what do they use for it?", {"all": ["gas charging rig"]}),
    ("loose_step", "for the monitor arm joint, where the springs are piled up, which tool do I need?",
     {"all": ["spring stacking jig"]}),
    ("loose_step", "Which parts are put in when the crank gearbox gets closed up?", {"ids": ["p7047", "p7026"]}),
    ("loose_step", "On ST5, the step where the knob gets screwed on: what tool is that?", {"all": ["knob wrench"]}),
    ("loose_step", "How long is the check on MAJ4 where they see how stiff the arm swivels?", {"pattern": r"\b30\b"}),
    # part_ref (5)
    ("part_ref", "what is p7021 for?", {"all": ["friction bushing"]}),
    ("part_ref", "How many of part p7023 go into one MAJ4?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Someone left a bin labelled p7006 at my bench. What is it and at which step is it used?",
     {"all": ["release valve pin", "Fit release valve"]}),
    ("part_ref", "What's p7061?", {"all": ["torsion spring"]}),
    ("part_ref", "Which step of the DCG6 uses p7043, and how many?", {"all": ["Press output bearings"], "pattern": r"\b2\b|\btwo\b"}),
    # refuse (8)
    ("refuse", "How long does the run test on the desk crank gearbox take?", {"refuse": True}),
    ("refuse", "What is the total assembly time of one DCG6?", {"refuse": True}),
    ("refuse", "What torque is the tension nut on the MAJ4 tightened to?", {"refuse": True}),
    ("refuse", "To what pressure is the GL8 charged with nitrogen, in bar?", {"refuse": True}),
    ("refuse", "Who supplies the outer tubes for the gas lift?", {"refuse": True}),
    ("refuse", "What does a torque driver cost us?", {"refuse": True}),
    ("refuse", "Which workstation runs step 3 of ST5?", {"refuse": True}),
    ("refuse", "What is the first operation on the armrest AR7?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")


if __name__ == "__main__":
    main()
