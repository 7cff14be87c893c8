"""Write questions.jsonl of the blind235 held-out set (run from this folder). Facts from docs/ and `kb show`."""

import json
from pathlib import Path

IRC4_TOOLS = ["PCB fixture", "ESD tweezers", "insertion press", "soldering iron", "torque driver", "zone test box"]
SVL6_TOOLS = ["valve nest", "insertion press", "spring tweezers", "O-ring cone", "torque driver", "coil wrench",
              "leak test rig"]
TTM2_TOOLS = ["body holder", "insertion press", "O-ring cone", "ESD tweezers", "torque driver", "nut wrench",
              "flow test bench"]
IRC4_PARTS = ["p1560", "p1561", "p1562", "p1563", "p1564", "p1565", "p1570"]
SVL6_PARTS = ["p1570", "p1571", "p1572", "p1573", "p1574", "p1575", "p1576"]
TTM2_PARTS = ["p1566", "p1567", "p1568", "p1570", "p1574", "p1577", "p1578", "p1579"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when we build an IRC4?", {"all": ["Mount main PCB"]}),
    ("first_last", "Which op closes out the IRC4 routing?", {"all": ["Function test"]}),
    ("first_last", "SVL6 - what operation does the line start with?", {"all": ["Load valve body"]}),
    ("first_last", "last operation on the sprinkler valve SVL6?", {"all": ["Leak test"]}),
    ("first_last", "On the tap timer TTM2, which step is done first?", {"all": ["Load timer body"]}),
    ("first_last", "What do we finish a TTM2 with before it leaves the station?", {"all": ["Flow test"]}),
    # product_tools
    ("product_tools", "Which tools does the IRC4 station need?", {"all": IRC4_TOOLS}),
    ("product_tools", "List every tool used to build SVL6.", {"all": SVL6_TOOLS}),
    ("product_tools", "What tooling do I have to set up for a TTM2 run?", {"all": TTM2_TOOLS}),
    ("product_tools", "give me the tool list for the irrigation controller IRC4", {"all": IRC4_TOOLS}),
    ("product_tools", "What equipment does the SVL6 sprinkler valve routing call for, all of it?", {"all": SVL6_TOOLS}),
    # product_parts
    ("product_parts", "What parts go into an IRC4?", {"ids": IRC4_PARTS}),
    ("product_parts", "Parts list for one SVL6 please", {"ids": SVL6_PARTS}),
    ("product_parts", "Which part numbers are consumed by a single TTM2?", {"ids": TTM2_PARTS}),
    ("product_parts", "What components does the hose tap timer TTM2 need?", {"ids": TTM2_PARTS}),
    # before_after
    ("before_after", "On IRC4, everything that has to be finished before the housing can be closed?",
     {"all": ["Mount main PCB", "Fit LCD display", "Insert terminal block", "Solder terminal pins",
              "Fit backup battery"], "none": ["Function test"]}),
    ("before_after", "What comes right after inserting the terminal block on IRC4?",
     {"all": ["Solder terminal pins"], "none": ["Fit backup battery", "Fit LCD display"]}),
    ("before_after", "Which IRC4 steps can start as soon as the main PCB is mounted?",
     {"all": ["Fit LCD display", "Insert terminal block"], "none": ["Solder terminal pins", "Fit backup battery"]}),
    ("before_after", "For SVL6, which operations must all be complete before the bonnet goes on?",
     {"all": ["Load valve body", "Insert diaphragm", "Fit return spring", "Seat O-rings"],
      "none": ["Screw in solenoid", "Leak test"]}),
    ("before_after", "What's done straight after the valve body is loaded on SVL6?",
     {"all": ["Insert diaphragm", "Seat O-rings"], "none": ["Fit return spring", "Mount bonnet"]}),
    ("before_after", "TTM2: which step comes immediately before the O-rings are fitted?",
     {"all": ["Insert ball valve"], "none": ["Mount motor unit"]}),
    ("before_after", "On TTM2, what's the next operation right after the battery cover is fitted?",
     {"all": ["Attach tap nut"], "none": ["Connect control board"]}),
    # times
    ("times", "How long is step 4 on IRC4?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "cycle time of the IRC4 function test?", {"pattern": r"\b180\b|\b3 min"}),
    ("times", "Total work content for one IRC4, in seconds?", {"pattern": r"\b505\b"}),
    ("times", "How many seconds does inserting the ball valve take on TTM2?", {"pattern": r"\b45\b"}),
    ("times", "If I sum up all TTM2 operations, what's the total time?", {"pattern": r"\b300\b|\b5 min"}),
    ("times", "TTM2 step 8, how long does it run?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "LCD display plus backup battery on IRC4 - how much time is that together?", {"pattern": r"\b55\b"}),
    # counts
    ("counts", "How many steps are there on IRC4?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Number of operations in the TTM2 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many operations does the SVL6 valve go through", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct tools does the SVL6 line use?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different part numbers make up a TTM2?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools do I need for IRC4?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?", {"all": ["IRC4", "SVL6", "TTM2"]}),
    ("products_using", "Which of our products need ESD tweezers?", {"all": ["IRC4", "TTM2"], "none": ["SVL6"]}),
    ("products_using", "Where does the O-ring cone get used?", {"all": ["SVL6", "TTM2"], "none": ["IRC4"]}),
    ("products_using", "What products is part p1570 used in?", {"all": ["IRC4", "SVL6", "TTM2"]}),
    ("products_using", "Which products take p1574?", {"all": ["SVL6", "TTM2"], "none": ["IRC4"]}),
    ("products_using", "Which products need the soldering iron?", {"all": ["IRC4"], "none": ["SVL6", "TTM2"]}),
    # loose_step
    ("loose_step", "On IRC4, what tool is used for the bit where the pins on the back of the board get soldered?",
     {"all": ["soldering iron"]}),
    ("loose_step", "How long does it take on IRC4 to pop the coin cell in?", {"pattern": r"\b20\b"}),
    ("loose_step", "SVL6: which tool is used when the spring goes onto the diaphragm?", {"all": ["spring tweezers"]}),
    ("loose_step", "What tool screws the coil into the bonnet on SVL6?", {"all": ["coil wrench"]}),
    ("loose_step", "TTM2 - how long is the step where the board gets plugged onto the motor leads?",
     {"pattern": r"\b35\b"}),
    ("loose_step", "What tool do we use on TTM2 to put the nut on the inlet?", {"all": ["nut wrench"]}),
    # part_ref
    ("part_ref", "What is p1563?", {"all": ["terminal block"]}),
    ("part_ref", "How many of p1570 go into one SVL6?", {"pattern": r"\b6\b|\bsix\b"}),
    ("part_ref", "what's p1579 for on the TTM2?", {"all": ["motor"]}),
    ("part_ref", "How many p1574 does a TTM2 need?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p1576 - which part is that?", {"all": ["solenoid coil"]}),
    # refuse
    ("refuse", "How long does the leak test on SVL6 take?", {"refuse": True}),
    ("refuse", "What's the total cycle time to build one SVL6?", {"refuse": True}),
    ("refuse", "What torque are the IRC4 housing screws tightened to?", {"refuse": True}),
    ("refuse", "What takt time are we running on the IRC4 line?", {"refuse": True}),
    ("refuse", "How many TTM2 timers does the line ship per shift?", {"refuse": True}),
    ("refuse", "Who supplies the LCD display for the IRC4?", {"refuse": True}),
    ("refuse", "What water pressure is the TTM2 flow test run at?", {"refuse": True}),
    ("refuse", "What does the controller housing of the IRC4 cost per unit?", {"refuse": True}),
]

if __name__ == "__main__":
    out = Path(__file__).resolve().parent / "questions.jsonl"
    with out.open("w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
