"""Write questions.jsonl of the blind406 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i.lower()}\b)" for i in ids)


SAX31_TOOLS = ["spray arm fixture", "arbor press", "nozzle insertion tool", "O-ring cone",
               "ultrasonic welder", "torque driver", "leak tester"]
HDK47_TOOLS = ["hinge fixture", "arbor press", "torque driver", "spring hook", "crimping pliers",
               "grease gun", "hinge cycle tester"]
SAT52_TOOLS = ["spray arm fixture", "arbor press", "snap-fit tool", "grease gun", "O-ring cone",
               "rotor gripper", "torque driver", "air test bench"]
SAX31_PARTS = ["p12120", "p12121", "p12122", "p12123", "p12124", "p12125", "p12126", "p12127"]
HDK47_PARTS = ["p12127", "p12128", "p12129", "p12130", "p12131", "p12132", "p12133", "p12134", "p12135"]
SAT52_PARTS = ["p12123", "p12124", "p12136", "p12137", "p12138", "p12139"]

Q = [
    # first_last
    ("first_last", "Which operation opens the routing for the twin-jet spray arm SAX31?", {"all": ["Load arm hub"]}),
    ("first_last", "What is the final operation carried out on HDK47?", {"all": ["Cycle test"]}),
    ("first_last", "Please state the first step of the SAT52 assembly process.", {"all": ["Mount satellite hub"]}),
    ("first_last", "Which step concludes the assembly of SAX31?", {"all": ["Leak test"]}),
    ("first_last", "With which operation does the counterbalance door hinge assembly begin?", {"all": ["Load hinge bracket"]}),
    ("first_last", "what's the last thing done to the satellite spray arm", {"all": ["Spin test"]}),
    # product_tools
    ("product_tools", "List every tool required to assemble SAX31.", {"all": SAX31_TOOLS}),
    ("product_tools", "Which tools does the HDK47 hinge routing call for? Please give the complete list.", {"all": HDK47_TOOLS}),
    ("product_tools", "What tooling must be available to build a SAT52 from start to finish?", {"all": SAT52_TOOLS}),
    ("product_tools", "Is a grease gun used anywhere in the SAX31 routing?", {"yes": False}),
    ("product_tools", "Can you confirm that crimping pliers are needed for HDK47?", {"yes": True}),
    # product_parts
    ("product_parts", "Which part numbers go into SAX31? I need the full list.", {"ids": SAX31_PARTS}),
    ("product_parts", "Give me the complete bill of materials of the counterbalance door hinge HDK47, by part number.", {"ids": HDK47_PARTS}),
    ("product_parts", "Name all parts, with their numbers, that the SAT52 process consumes.", {"ids": SAT52_PARTS}),
    ("product_parts", "Which part is the base part of HDK47?", {"ids": ["p12128"]}),
    # before_after
    ("before_after", "Which step directly follows Press bearing bushing on SAX31?",
     {"all": ["Fit O-ring"], "none": ["Insert jet nozzles", "Weld arm body"]}),
    ("before_after", "List every operation that must be finished, directly or indirectly, before the arm body is welded on SAX31.",
     {"all": ["Load arm hub", "Press bearing bushing", "Insert jet nozzles", "Fit O-ring"],
      "none": ["Snap end caps", "Fix retaining clip", "Leak test"]}),
    ("before_after", "What are the immediate prerequisites of the leak test on SAX31?",
     {"all": ["Snap end caps", "Fix retaining clip"], "none": ["Press bearing bushing", "Insert jet nozzles"]}),
    ("before_after", "Is it permissible to route the cable on HDK47 before the cable pulley has been mounted?", {"yes": False}),
    ("before_after", "Which operations does op 50 on HDK47 wait for directly?",
     {"all": ["Mount cable pulley", "Hook counterbalance spring"], "none": ["Fit damper", "Grease pivots", "Cycle test"]}),
    ("before_after", "Which HDK47 steps depend, directly or indirectly, on the pivot pins having been pressed?",
     {"all": ["Hook counterbalance spring", "Route cable", "Fit damper", "Grease pivots", "Cycle test"],
      "none": ["Mount cable pulley", "Load hinge bracket"]}),
    ("before_after", "In SAT52, what has to happen immediately before the O-ring is inserted?",
     {"all": ["Grease spindle"], "none": ["Mount satellite rotor", "Tighten locking nut"]}),
    # times
    ("times", "How long does step 3 of SAX31 take, in seconds?", {"pattern": r"\b90\b"}),
    ("times", "What is the total work content of SAX31?", {"pattern": r"\b555\b|\b9\.25\b"}),
    ("times", "What standard time is allowed for welding the arm body on the twin-jet spray arm?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "Is the leak test on SAX31 specified at three minutes?", {"yes": True}),
    ("times", "How much time is booked for op 60 on HDK47?", {"pattern": r"\b45\b"}),
    ("times", "What is the sum of all operation times for the counterbalance door hinge?", {"pattern": r"\b355\b"}),
    ("times", "On HDK47, how long does hooking in the spring take?", {"pattern": r"\b30\b"}),
    # counts
    ("counts", "How many steps are there in the SAX31 routing?", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "How many distinct tools does HDK47 require?", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "How many M4 screws are used in total on one HDK47 hinge?", {"pattern": r"\b(4|four)\b"}),
    ("counts", "How many jet nozzles go into a single SAX31?", {"pattern": r"\b(4|four)\b"}),
    ("counts", "How many different part numbers appear in the SAT52 process?", {"pattern": r"\b(6|six)\b"}),
    ("counts", "In how many SAX31 steps is the spray arm fixture used?", {"pattern": r"\b(2|two)\b"}),
    # products_using
    ("products_using", "Which products use the arbor press?", {"pattern": products("SAX31", "HDK47", "SAT52")}),
    ("products_using", "Which products need the O-ring cone?", {"pattern": products("SAX31", "SAT52"), "none": ["HDK47"]}),
    ("products_using", "On which products is the grease gun used?", {"pattern": products("HDK47", "SAT52"), "none": ["SAX31"]}),
    ("products_using", "Which of our products contain part p12127?", {"pattern": products("SAX31", "HDK47"), "none": ["SAT52"]}),
    ("products_using", "Into which products is the bearing bushing p12123 built?", {"pattern": products("SAX31", "SAT52"), "none": ["HDK47"]}),
    ("products_using", "Which assemblies are built on the spray arm fixture?", {"pattern": products("SAX31", "SAT52"), "none": ["HDK47"]}),
    # loose_step
    ("loose_step", "On SAX31, which step is the one where the little jets get pushed in?", {"all": ["Insert jet nozzles"]}),
    ("loose_step", "In the hinge routing, what tool is used where the spring gets hooked on?", {"all": ["spring hook"]}),
    ("loose_step", "On SAT52, which step number is it where the rotor goes onto the spindle?", {"pattern": r"\b6\b"}),
    ("loose_step", "For SAX31, which tool does the job where the seam is welded?", {"all": ["ultrasonic welder"]}),
    ("loose_step", "On HDK47, the bit where the cable end gets crimped: which part is used there?", {"ids": ["p12135"]}),
    ("loose_step", "What part number is fitted on the satellite spray arm where the nut gets tightened?", {"ids": ["p12139"]}),
    # part_ref
    ("part_ref", "What is p12131?", {"all": ["counterbalance spring"]}),
    ("part_ref", "How many of part p12125 does one SAX31 need?", {"pattern": r"\b(2|two)\b"}),
    ("part_ref", "At which step of SAT52 is p12138 fitted?", {"all": ["Fit gear ring"]}),
    ("part_ref", "At which operation of HDK47 is p12133 installed?", {"all": ["Fit damper"]}),
    ("part_ref", "How many pieces of p12130 go into one hinge?", {"pattern": r"\b(2|two)\b"}),
    # refuse
    ("refuse", "What torque setting is specified for the torque driver on SAX31?", {"refuse": True}),
    ("refuse", "Who approved revision B of the SAX31 routing?", {"refuse": True}),
    ("refuse", "What material is the HDK47 hinge bracket made of?", {"refuse": True}),
    ("refuse", "How long does it take to mount the satellite rotor on SAT52?", {"refuse": True}),
    ("refuse", "What is the total assembly time of the satellite spray arm?", {"refuse": True}),
    ("refuse", "Which supplier delivers the damper for the door hinge?", {"refuse": True}),
    ("refuse", "What closing force must HDK47 reach in the cycle test?", {"refuse": True}),
    ("refuse", "How many spray arms are produced per shift?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
