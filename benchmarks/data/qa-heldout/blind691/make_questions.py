"""Write questions.jsonl of the blind691 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(yes, no=()):
    """Whole-word product pattern: every product in yes named, none in no."""
    look = "".join(rf"(?=.*\b{p}\b)" for p in yes) + "".join(rf"(?!.*\b{p}\b)" for p in no)
    return {"pattern": "(?s)^" + look}


SVH4_PARTS = ["p16860", "p16861", "p16862", "p16863", "p16864", "p16865", "p16866", "p16867"]
FCH8_PARTS = ["p16870", "p16871", "p16872", "p16873", "p16864", "p16874", "p16867", "p16875"]
SLH2_PARTS = ["p16876", "p16877", "p16861", "p16863", "p16864", "p16879", "p16867"]
SVH4_TOOLS = ["housing fixture", "bobbin gripper", "arbor press", "soldering iron", "O-ring pick",
              "potting dispenser", "torque driver", "multimeter"]
FCH8_TOOLS = ["handle nest", "arbor press", "spring tweezers", "O-ring pick", "torque driver",
              "label applicator", "torque gauge"]
SLH2_TOOLS = ["housing fixture", "non-magnetic tweezers", "bobbin gripper", "soldering iron", "O-ring pick",
              "torque driver", "pulse tester"]

Q = [
    # first_last
    ("first_last", "What's the very first thing you do when building an SVH4?", {"all": ["Load housing body"]}),
    ("first_last", "svh4 - which operation closes it out?", {"all": ["Coil resistance test"]}),
    ("first_last", "Where do I start on the FCH8 handle?", {"all": ["Clamp handle grip"]}),
    ("first_last", "Last job on a flow control handle before it leaves the station?", {"all": ["Turn check"]}),
    ("first_last", "On the latching housing SLH2, what step comes first?", {"all": ["Load housing body"]}),
    ("first_last", "And what's the final operation for SLH2?", {"all": ["Pulse test"]}),
    # product_tools
    ("product_tools", "Can you list every tool I need for the SVH4 solenoid housing?", {"all": SVH4_TOOLS}),
    ("product_tools", "What tools get used across the whole FCH8 routing?", {"all": FCH8_TOOLS}),
    ("product_tools", "Which tools should be on the bench before I build an SLH2?", {"all": SLH2_TOOLS}),
    ("product_tools", "I'm setting up for the flow control handle - what tooling do I need?", {"all": FCH8_TOOLS}),
    ("product_tools", "tools for the latching solenoid housing, all of them please", {"all": SLH2_TOOLS}),
    # product_parts
    ("product_parts", "Give me the part numbers that go into an SVH4.", {"ids": SVH4_PARTS}),
    ("product_parts", "What parts make up the flow control handle?", {"ids": FCH8_PARTS}),
    ("product_parts", "Which components do I need to kit for one SLH2?", {"ids": SLH2_PARTS}),
    ("product_parts", "bill of materials for fch8?", {"ids": FCH8_PARTS}),
    # before_after
    ("before_after", "Before I can start potting the coil on an SVH4, what has to be done right before it?",
     {"all": ["Solder lead wires", "Seat O-ring"], "none": ["Screw end cap", "Coil resistance test"]}),
    ("before_after", "Once the bobbin is in the SVH4 housing, which steps can follow straight away?",
     {"all": ["Press guide tube", "Solder lead wires"],
      "none": ["Pot coil", "Screw end cap", "Coil resistance test"]}),
    ("before_after", "Everything that needs to be finished before the end cap gets screwed on an SVH4?",
     {"all": ["Load housing body", "Insert coil bobbin", "Press guide tube", "Solder lead wires",
              "Seat O-ring", "Pot coil"], "none": ["Coil resistance test"]}),
    ("before_after", "On FCH8, what does putting the cover plate on wait for?",
     {"all": ["Drop detent ball", "Fit stem O-ring"], "none": ["Apply flow scale label", "Turn check"]}),
    ("before_after", "After the detent spring goes into the FCH8 grip, which operations depend on it, all the way to the end?",
     {"all": ["Drop detent ball", "Screw cover plate", "Apply flow scale label", "Turn check"],
      "none": ["Press stem adapter", "Fit stem O-ring", "Clamp handle grip"]}),
    ("before_after", "Does the stem O-ring on the FCH8 have to wait until the detent ball is in?", {"yes": False}),
    ("before_after", "For SLH2, which step comes just before seating the O-ring?",
     {"all": ["Solder lead wires"], "none": ["Screw end cap", "Pulse test"]}),
    # times
    ("times", "How long does step 3 on the SVH4 take?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "How much time is allowed for potting the coil on SVH4?", {"pattern": r"\b180\b|\b3 min"}),
    ("times", "What's the total work content for one SVH4?", {"pattern": r"\b495\b|\b8\.25 min|\b8 min\w* (and )?15"}),
    ("times", "how long do I get to solder the leads on the svh4", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "Time for op 60 on the handle routing?", {"pattern": r"\b30\b"}),
    ("times", "Adding it all up, how long does an FCH8 take to assemble?", {"pattern": r"\b158\b|\b2 min\w* (and )?38"}),
    ("times", "How many seconds is op 50 on FCH8?", {"pattern": r"\b15\b"}),
    # counts
    ("counts", "How many steps are there in the SVH4 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Number of operations for the SLH2?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does the FCH8 need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Count of distinct tools on the SVH4 job?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different part numbers go into one SLH2?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "In how many FCH8 steps do the spring tweezers come out?", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "Which products need the torque driver?", prods(["SVH4", "FCH8", "SLH2"])),
    ("products_using", "What do we build that uses the arbor press?", prods(["SVH4", "FCH8"], ["SLH2"])),
    ("products_using", "Which assemblies involve soldering iron work?", prods(["SVH4", "SLH2"], ["FCH8"])),
    ("products_using", "Which products get loaded into the housing fixture?", prods(["SVH4", "SLH2"], ["FCH8"])),
    ("products_using", "Where is the O-ring p16864 used - which products?", prods(["SVH4", "FCH8", "SLH2"])),
    ("products_using", "Which products take the coil bobbin?", prods(["SVH4", "SLH2"], ["FCH8"])),
    # loose_step
    ("loose_step", "On SVH4, which step is the one where the goo gets poured in around the coil?", {"all": ["Pot coil"]}),
    ("loose_step", "What's the step on SVH4 where we check the coil's ohms?", {"all": ["Coil resistance test"]}),
    ("loose_step", "FCH8 - which operation is the bit where the little ball sits on the spring?", {"all": ["Drop detent ball"]}),
    ("loose_step", "What do I use to put the scale sticker on the FCH8 handle?", {"all": ["label applicator"]}),
    ("loose_step", "Which SLH2 step is where the magnet goes into the bore?", {"all": ["Insert permanent magnet"]}),
    ("loose_step", "What tool for pushing the tube through the middle of the bobbin on SVH4?", {"all": ["arbor press"]}),
    # part_ref
    ("part_ref", "What is p16874 for?", {"all": ["cover plate"]}),
    ("part_ref", "How many of part p16863 go into an SLH2?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "How many p16867 does one SVH4 take?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which step uses p16877?", {"all": ["Insert permanent magnet"]}),
    ("part_ref", "what's p16865?", {"all": ["potting compound"]}),
    # refuse
    ("refuse", "What torque do the end cap screws on the SVH4 get tightened to?", {"refuse": True}),
    ("refuse", "How long does it take to build one SLH2?", {"refuse": True}),
    ("refuse", "What coil resistance should an SVH4 read to pass?", {"refuse": True}),
    ("refuse", "Who supplies the potting compound?", {"refuse": True}),
    ("refuse", "How many seconds does seating the O-ring take on the SLH2?", {"refuse": True}),
    ("refuse", "What colour is the flow scale label on FCH8?", {"refuse": True}),
    ("refuse", "What's the first step for the SVH9 solenoid housing?", {"refuse": True}),
    ("refuse", "What's the shelf life of the potting compound once the tin is opened?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q))
