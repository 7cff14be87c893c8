"""Write questions.jsonl of the blind521 held-out set (run from this folder).

Expectations follow the committed documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Products are matched by whole-word patterns.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
PRODUCTS = ["EDH52", "QCB71", "RDH38", "WCB19"]


def only(*ids):
    """Pattern + none rule: the answer names every product in ids and no other."""
    pat = "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)
    return {"pattern": pat, "none": [p for p in PRODUCTS if p not in ids]}


EDH52_TOOLS = ["nest fixture", "shaft press", "arbor press", "carrier jig", "spring pliers",
               "ultrasonic welder", "leak tester"]
QCB71_TOOLS = ["assembly fixture", "coil placer", "soldering iron", "cable crimper", "torque driver",
               "arbor press", "hipot tester"]
RDH38_TOOLS = ["neck holder", "shaft press", "gear tweezers", "arbor press", "carrier jig",
               "ultrasonic welder", "run-in bench"]
WCB19_TOOLS = ["assembly fixture", "ESD tweezers", "coil placer", "soldering iron", "torque driver",
               "hipot tester"]

Q = [
    # first_last
    ("first_last", "Setting up the EDH52 drive head cell tomorrow - what's the very first thing the operator does?",
     {"all": ["Load head housing"]}),
    ("first_last", "On the RDH38 oscillating head, which operation closes out the routing?",
     {"all": ["Run-in test"]}),
    ("first_last", "I'm standing at the QCB71 charger base line. What step does a unit finish on?",
     {"all": ["Hipot test"]}),
    ("first_last", "where does the wcb19 travel charger build start", {"all": ["Clamp charger housing"]}),
    ("first_last", "Last op on an EDH52 before it leaves the station?", {"all": ["Leak test"]}),
    ("first_last", "For the inductive charger base QCB71, what do we begin with?", {"all": ["Place base shell"]}),
    # product_tools
    ("product_tools", "I need to kit out a bench for the EDH52 sonic head. Which tools does the whole routing call for?",
     {"all": EDH52_TOOLS}),
    ("product_tools", "List every tool used on the WCB19 travel charger, please.", {"all": WCB19_TOOLS}),
    ("product_tools", "What tooling does the RDH38 line need from start to finish?", {"all": RDH38_TOOLS}),
    ("product_tools", "Going out to build QCB71 bases at a customer site - which tools should I pack?",
     {"all": QCB71_TOOLS}),
    ("product_tools", "Quick check: is a torque driver needed anywhere on the EDH52?", {"yes": False}),
    # product_parts
    ("product_parts", "What parts go into one EDH52 drive head?",
     {"ids": ["p14020", "p14021", "p14022", "p14023", "p14024", "p14025", "p14026"]}),
    ("product_parts", "Give me the parts list for the RDH38.",
     {"ids": ["p14027", "p14021", "p14028", "p14022", "p14029", "p14025"]}),
    ("product_parts", "Which part numbers do I need on hand to assemble a QCB71 charger base?",
     {"ids": ["p14030", "p14031", "p14032", "p14033", "p14034", "p14035", "p14036"]}),
    ("product_parts", "Bill of materials for the travel charger base WCB19?",
     {"ids": ["p14037", "p14038", "p14031", "p14039", "p14035"]}),
    # before_after
    ("before_after", "Before the end cap can be welded on an EDH52, what has to be finished - all the way back to the start?",
     {"all": ["Load head housing", "Insert drive shaft", "Press shaft seal", "Fit bristle carrier",
              "Snap carrier springs"], "none": ["Fit colour ring", "Leak test"]}),
    ("before_after", "On EDH52, what does fitting the colour ring wait for directly?",
     {"all": ["Weld end cap"], "none": ["Snap carrier springs", "Press shaft seal", "Leak test"]}),
    ("before_after", "QCB71: the mains cable - what has to be done before it can go in?",
     {"all": ["Place base shell"], "none": ["Solder coil leads", "Mount charging coil", "Screw circuit board"]}),
    ("before_after", "Once the circuit board is screwed down on the QCB71, what's the next operation?",
     {"all": ["Close bottom cover"], "none": ["Place base shell", "Fit mains cable", "Solder coil leads"]}),
    ("before_after", "On the WCB19, the soldering step is waiting on which steps?",
     {"all": ["Insert USB-C socket", "Fit charging coil"], "none": ["Screw top plate", "Hipot test"]}),
    ("before_after", "Once the housing is clamped in the WCB19 fixture, which operations can start straight away?",
     {"all": ["Insert USB-C socket", "Fit charging coil"], "none": ["Solder connections", "Screw top plate"]}),
    ("before_after", "For RDH38, which steps still remain after the shaft seal has been pressed in?",
     {"all": ["Mount brush plate", "Weld end cap", "Run-in test"],
      "none": ["Load neck tube", "Insert drive shaft", "Fit oscillation gear"]}),
    # times
    ("times", "How long does step 3 take on the QCB71?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "What's the sum of all step times for an EDH52 head?", {"pattern": r"\b235\b"}),
    ("times", "RDH38 - how much time is allowed for welding on the end cap?", {"pattern": r"\b25\b"}),
    ("times", "How long is the hipot test on a QCB71?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "Add up every step on the RDH38 - what's the total work content?", {"pattern": r"\b312\b"}),
    ("times", "On the sonic drive head, how much time does the leak test take?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "QCB71 overall: what do all the step times add up to, in seconds?", {"pattern": r"\b410\b"}),
    # counts
    ("counts", "How many steps are in the EDH52 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many operations does the WCB19 instruction have?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many carrier springs go into one EDH52 head?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "How many M2 screws does the QCB71 circuit board take?", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "How many different tools are used across the RDH38 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different part numbers does a WCB19 need?", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using
    ("products_using", "Which products use the arbor press?", only("EDH52", "QCB71", "RDH38")),
    ("products_using", "We only have one hipot tester - which of our builds need it?", only("QCB71", "WCB19")),
    ("products_using", "The drive shaft p14021 is on backorder. Which products does that hit?", only("EDH52", "RDH38")),
    ("products_using", "Which products call for part p14035?", only("QCB71", "WCB19")),
    ("products_using", "The ultrasonic welder is going in for service - which assemblies can't be built meanwhile?",
     only("EDH52", "RDH38")),
    ("products_using", "Which products need a torque driver?", only("QCB71", "WCB19")),
    # loose_step
    ("loose_step", "EDH52: the step where the little springs get snapped in between carrier and housing - what tool is used there?",
     {"all": ["spring pliers"]}),
    ("loose_step", "On the RDH38, the bit where the seal gets pushed into the neck - what's that step called and what tool does it use?",
     {"all": ["Press shaft seal", "arbor press"]}),
    ("loose_step", "QCB71, where the cable gets crimped - which parts are used in that step?",
     {"ids": ["p14032", "p14033"]}),
    ("loose_step", "WCB19: when the USB socket goes in, what tool do I use?", {"all": ["ESD tweezers"]}),
    ("loose_step", "On the sonic head, how long does the plastic welding of the cap take?", {"pattern": r"\b40\b"}),
    ("loose_step", "QCB71: the job where the coil wires get soldered on - what comes right before it?",
     {"all": ["Mount charging coil"], "none": ["Fit mains cable", "Screw circuit board"]}),
    # part_ref
    ("part_ref", "What is p14033 for?", {"all": ["strain relief"]}),
    ("part_ref", "How many of part p14024 go into an EDH52?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p14029 - what is it and in which step does it go on?",
     {"all": ["brush plate"], "pattern": r"Mount brush plate|step 5"}),
    ("part_ref", "Which step fits p14038 on the travel charger?", {"all": ["Insert USB-C socket"]}),
    ("part_ref", "How many p14035 screws does the WCB19 use?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "How long does the hipot test on the WCB19 take?", {"refuse": True}),
    ("refuse", "What torque should the screws on the QCB71 circuit board be tightened to?", {"refuse": True}),
    ("refuse", "What test pressure is used for the EDH52 leak test?", {"refuse": True}),
    ("refuse", "Who supplies the charging coil for the charger bases?", {"refuse": True}),
    ("refuse", "What's the total assembly time for one WCB19?", {"refuse": True}),
    ("refuse", "What weld energy is the ultrasonic welder set to on the RDH38?", {"refuse": True}),
    ("refuse", "What oscillation angle tolerance does the RDH38 run-in test accept?", {"refuse": True}),
    ("refuse", "What colour is the colour ring on the EDH52?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
