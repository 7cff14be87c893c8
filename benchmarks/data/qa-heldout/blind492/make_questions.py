"""Write questions.jsonl of the blind492 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_questions.py

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
Product IDs (WCO4, SLK7, AWO2, KSL5) are no prefix of one another, so `all`/`none` on them are whole-word safe.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

WCO4_TOOLS = ["operator fixture", "arbor press", "assembly pliers", "rivet press", "grease dispenser",
              "torque driver", "crank test stand"]
SLK7_TOOLS = ["lock nest", "cam press", "spring hook", "arbor press", "grease dispenser", "torque driver",
              "force gauge", "bagging machine"]
AWO2_TOOLS = ["operator fixture", "shaft press", "grease dispenser", "rivet press", "torque driver",
              "snap fixture", "crank test stand"]
KSL5_TOOLS = ["lock nest", "cylinder press", "spring hook", "arbor press", "torque driver", "test key"]

WCO4_PARTS = ["p13544", "p13545", "p13546", "p13547", "p13542", "p13540", "p13543", "p13548", "p13541"]
SLK7_PARTS = ["p13549", "p13550", "p13551", "p13552", "p13540", "p13553", "p13543", "p13554", "p13541"]
AWO2_PARTS = ["p13555", "p13556", "p13540", "p13557", "p13542", "p13543", "p13548"]
KSL5_PARTS = ["p13559", "p13558", "p13551", "p13552", "p13553", "p13543"]

ALL = ["WCO4", "SLK7", "AWO2", "KSL5"]


def using(*names):
    return {"all": list(names), "none": [p for p in ALL if p not in names]}


Q = [
    # first_last (6)
    ("first_last", "I'm laying out the fixture station for the casement crank operator WCO4. What is the very first "
     "operation on it?", {"all": ["Load gearbox housing"]}),
    ("first_last", "Before WCO4 leaves the operator bench, what is the last thing that gets done to it?",
     {"all": ["Crank torque test"]}),
    ("first_last", "Which operation opens the routing sheet for the SLK7 cam sash lock?", {"all": ["Load lock base"]}),
    ("first_last", "I need to know where the AWO2 awning operator finishes so I can plan the end of the line. "
     "Which operation closes out its process?", {"all": ["Cycle test"]}),
    ("first_last", "On the keyed sash lock KSL5, what does the operator start with?", {"all": ["Place lock housing"]}),
    ("first_last", "For packing planning: what is the final operation on SLK7?", {"all": ["Pack with keeper"]}),
    # product_tools (5)
    ("product_tools", "I'm writing the tool list for the WCO4 station. Which tools does the whole WCO4 routing call "
     "for?", {"all": WCO4_TOOLS}),
    ("product_tools", "Could you list every tool used anywhere in building the SLK7 sash lock?", {"all": SLK7_TOOLS}),
    ("product_tools", "We are moving AWO2 to a new cell, so I need all the tools its assembly uses. What are they?",
     {"all": AWO2_TOOLS}),
    ("product_tools", "What equipment does someone need at hand to put together a KSL5 keyed sash lock?",
     {"all": KSL5_TOOLS}),
    ("product_tools", "I want to know whether to put a grease dispenser at the KSL5 station. Is it used in any KSL5 "
     "step?", {"yes": False}),
    # product_parts (4)
    ("product_parts", "For the bill of materials check, which part numbers go into a WCO4 crank operator?",
     {"ids": WCO4_PARTS}),
    ("product_parts", "Please give me all the parts, with their numbers, that the SLK7 routing consumes.",
     {"ids": SLK7_PARTS}),
    ("product_parts", "I have to order kits for AWO2. Which parts does its assembly instruction list?",
     {"ids": AWO2_PARTS}),
    ("product_parts", "What parts are assembled into the KSL5 lock, by part number?", {"ids": KSL5_PARTS}),
    # before_after (7)
    ("before_after", "On WCO4, the arm gets mounted on the gear hub. Which operations have to be finished directly "
     "before that can happen?", {"all": ["Rivet operator arm", "Grease gear train"],
                                 "none": ["Fit operator cover", "Crank torque test"]}),
    ("before_after", "I'd like to start greasing the gear train on WCO4 as early as possible. Which operations must "
     "all be done before it, not only the one right before?",
     {"all": ["Load gearbox housing", "Insert worm shaft", "Fit worm gear"],
      "none": ["Rivet operator arm", "Mount arm on gear hub", "Fit operator cover"]}),
    ("before_after", "Once the pivot pin has been pressed in on SLK7, which operations can follow straight after it?",
     {"all": ["Lubricate cam track", "Attach lever handle"],
      "none": ["Insert locking cam", "Fit detent spring", "Pack with keeper"]}),
    ("before_after", "The function check on SLK7 can't start until its inputs are done. Which operations does it "
     "wait for directly?", {"all": ["Lubricate cam track", "Attach lever handle"], "none": ["Pack with keeper"]}),
    ("before_after", "I want to rivet the scissor arms on AWO2 early in the shift. Which operation has to be "
     "finished before they can be riveted?",
     {"all": ["Clamp base plate"], "none": ["Press drive shaft", "Grease drive gear", "Connect arms to drive"]}),
    ("before_after", "After the operator cover has been snapped on an AWO2, what is the next operation?",
     {"all": ["Cycle test"], "none": ["Connect arms to drive", "Rivet scissor arms"]}),
    ("before_after", "On the KSL5 line, which step comes right after the key cylinder has been inserted?",
     {"all": ["Fit detent spring"], "none": ["Press pivot pin", "Attach lever handle"]}),
    # times (7)
    ("times", "For the line balance I need the time of step 4 on WCO4. How long is it?",
     {"pattern": r"\b60\b|\b1(\.0)?\s*min"}),
    ("times", "What is the total assembly time for one WCO4, adding up all its steps?",
     {"pattern": r"\b345\b|5\.75\s*min|5\s*min(ute)?s?,? (and )?45"}),
    ("times", "How many seconds are planned for op 30 on the SLK7 routing sheet?", {"pattern": r"\b20\b"}),
    ("times", "Adding every operation together, how long does one SLK7 cam sash lock take to build?",
     {"pattern": r"\b200\b|3\s*min(ute)?s?,? (and )?20"}),
    ("times", "Pushing the key cylinder into the housing on KSL5 seems slow to me. How much time is allowed for "
     "that step?", {"pattern": r"\b60\b|\b1(\.0)?\s*min"}),
    ("times", "What does the whole KSL5 process add up to in time?",
     {"pattern": r"\b260\b|4\s*min(ute)?s?,? (and )?20"}),
    ("times", "The crank torque test at the end of WCO4 is a bottleneck candidate. How long does it take?",
     {"pattern": r"\b90\b|1\.5\s*min|one and a half min"}),
    # counts (6)
    ("counts", "How many steps does the WCO4 routing have in total?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Some tools are used twice on WCO4. How many different tools does it need altogether?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct part numbers appear in the SLK7 routing?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "To size the tool board for SLK7: how many different tools are used on it?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many operations are there in the AWO2 assembly instruction?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Counting them one by one, how many steps make up the KSL5 process?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using (6)
    ("products_using", "We only have one rivet press. Which products need it?", using("WCO4", "AWO2")),
    ("products_using", "If the torque driver breaks down, which products are affected?",
     using("WCO4", "SLK7", "AWO2", "KSL5")),
    ("products_using", "Which of our products use a spring hook somewhere in their assembly?", using("SLK7", "KSL5")),
    ("products_using", "The gear grease p13540 is on back order. Which products consume it?",
     using("WCO4", "SLK7", "AWO2")),
    ("products_using", "Which products is the pivot pin p13552 built into?", using("SLK7", "KSL5")),
    ("products_using", "I'm checking stock of the M4 countersunk screws p13541. In which products are they used?",
     using("WCO4", "SLK7")),
    # loose_step (6)
    ("loose_step", "On WCO4, which operation is the one where the worm and the gear teeth get their grease?",
     {"all": ["Grease gear train"]}),
    ("loose_step", "On SLK7, what is the operation where the finished lock goes into the bag for shipping?",
     {"all": ["Pack with keeper"]}),
    ("loose_step", "On AWO2 there is a step where the cover gets clicked over the gear housing. Which tool is used "
     "for that?", {"all": ["snap fixture"]}),
    ("loose_step", "In KSL5, which operation puts in the little spring that makes the lock click?",
     {"all": ["Fit detent spring"]}),
    ("loose_step", "When the arm is joined onto the gear on WCO4, what tool does the operator use?",
     {"all": ["torque driver"]}),
    ("loose_step", "On SLK7, what is the operation called where the lever is swung back and forth ten times to "
     "check the click?", {"all": ["Function check"]}),
    # part_ref (5)
    ("part_ref", "I found a bin labelled p13557 in the AWO2 area. What is that part?", {"all": ["scissor arm"]}),
    ("part_ref", "How many of part p13542 go into one AWO2?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "What is p13558 on the KSL5 lock?", {"all": ["key cylinder"]}),
    ("part_ref", "How many p13541 screws does one SLK7 need?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "In which step of WCO4 is part p13546 fitted?", {"all": ["Fit worm gear"]}),
    # refuse (8)
    ("refuse", "I need a cycle time for AWO2 as well. How long does its cycle test take?", {"refuse": True}),
    ("refuse", "What torque should the set screw on the WCO4 gear hub be tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the key cylinders for the KSL5 lock?", {"refuse": True}),
    ("refuse", "For the quote I'm preparing, what does one SLK7 cam sash lock cost to make?", {"refuse": True}),
    ("refuse", "Which manufacturer's grease should be loaded into the grease dispenser?", {"refuse": True}),
    ("refuse", "How many WCO4 crank operators are we supposed to build per shift?", {"refuse": True}),
    ("refuse", "What operating torque limit does a WCO4 have to stay under to pass the crank torque test?",
     {"refuse": True}),
    ("refuse", "What is the assembly sequence for the tilt-turn hinge TTH3?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            assert cat != "refuse" or "p1" not in q.lower()
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
