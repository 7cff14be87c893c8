"""Write questions.jsonl of the blind232 held-out set (run from this folder). Expectations follow
docs/ as `kb show <ID> --json` reads them (times in seconds as stored)."""

import json
from pathlib import Path


def both(*ids: str) -> str:
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "What's the very first thing done when building the EBP47 pack?", {"all": ["Load cell holder"]}),
    ("first_last", "Which operation closes out the EBP47 routing?", {"all": ["Capacity test"]}),
    ("first_last", "How does assembly of the EBC29 charger start?", {"all": ["Place base housing"]}),
    ("first_last", "what is the last step on the EBC29", {"all": ["Hi-pot test"]}),
    ("first_last", "On CPM6, which operation comes first?", {"all": ["Seat port housing"]}),
    ("first_last", "What do we end the charge port module CPM6 with?", {"all": ["Continuity test"]}),
    # product_tools
    ("product_tools", "Which tools do I need to build EBP47?",
     {"all": ["holder fixture", "cell insertion jig", "spot welder", "torque driver", "crimp pliers", "battery tester"]}),
    ("product_tools", "List every tool used on the EBC29 charger.",
     {"all": ["assembly fixture", "torque driver", "fan bracket jig", "soldering iron", "crimp pliers", "hi-pot tester"]}),
    ("product_tools", "What equipment does the CPM6 assembly call for?",
     {"all": ["port nest", "pin press", "O-ring cone", "soldering iron", "dispensing gun", "snap fixture", "continuity tester"]}),
    ("product_tools", "Does the EBC29 need a soldering iron?", {"yes": True}),
    ("product_tools", "Is a spot welder used anywhere on the EBC29 charger?", {"yes": False}),
    # product_parts
    ("product_parts", "What parts go into EBP47?", {"ids": ["p1520", "p1521", "p1522", "p1523", "p1524", "p1525", "p1530"]}),
    ("product_parts", "Give me the bill of materials for the EBC29 charger.",
     {"ids": ["p1526", "p1527", "p1528", "p1529", "p1530", "p1531"]}),
    ("product_parts", "Which components are fitted on CPM6?", {"ids": ["p1532", "p1533", "p1534", "p1535", "p1536", "p1537"]}),
    ("product_parts", "can you list the parts with quantities for the charge port module CPM6",
     {"ids": ["p1532", "p1533", "p1534", "p1535", "p1536", "p1537"], "pattern": r"\b5\b"}),
    # before_after
    ("before_after", "What has to be finished before Connect balance leads on EBP47?",
     {"all": ["Weld nickel strips", "Mount BMS board"], "none": ["Fit enclosure", "Capacity test"]}),
    ("before_after", "Which step comes right after Mount power board on EBC29?",
     {"all": ["Solder output cable"], "none": ["Close top cover", "Hi-pot test"]}),
    ("before_after", "Before EBC29's Connect fan lead can start, which operations have to be done, directly or indirectly?",
     {"all": ["Place base housing", "Mount power board", "Fit cooling fan", "Solder output cable"],
      "none": ["Close top cover", "Hi-pot test"]}),
    ("before_after", "On EBP47, does Mount BMS board have to wait for Insert cells?", {"yes": False}),
    ("before_after", "What comes immediately after pressing the contact pins on CPM6?",
     {"all": ["Fit O-ring seal"], "none": ["Seat port housing", "Solder cable leads"]}),
    ("before_after", "Which EBP47 steps can only happen once the nickel strips are welded?",
     {"all": ["Connect balance leads", "Fit enclosure", "Capacity test"], "none": ["Mount BMS board"]}),
    ("before_after", "Which operation directly precedes the hi-pot test on EBC29?",
     {"all": ["Close top cover"], "none": ["Connect fan lead"]}),
    # times
    ("times", "How long does the Insert cells step take on EBP47?", {"pattern": r"\b180\b|\b3 min"}),
    ("times", "What's the total assembly time for EBP47?", {"pattern": r"\b1045\b|\b1,045\b"}),
    ("times", "time for step 4 of EBC29?", {"pattern": r"\b80\b"}),
    ("times", "How many seconds does it take to weld the nickel strips on the EBP47 pack?", {"pattern": r"\b240\b"}),
    ("times", "How long does it take in total to assemble one EBC29 charger?", {"pattern": r"\b355\b"}),
    ("times", "On the EBC29, how long is spent clipping in the fan?", {"pattern": r"\b35\b"}),
    ("times", "How long does the EBP47 capacity test run?", {"pattern": r"\b300\b|\b5 min"}),
    # counts
    ("counts", "How many steps are there in the EBP47 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different part numbers does EBC29 use?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many tools does the CPM6 need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many cells go into one EBP47 pack?", {"pattern": r"\b40\b|\bforty\b"}),
    ("counts", "How many distinct tools are used to build the EBC29?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Count the operations in the charge port module process for me.", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?", {"pattern": both("EBP47", "EBC29"), "none": ["CPM6"]}),
    ("products_using", "Where is the soldering iron used?", {"pattern": both("EBC29", "CPM6"), "none": ["EBP47"]}),
    ("products_using", "Which of our products need crimp pliers?", {"pattern": both("EBP47", "EBC29"), "none": ["CPM6"]}),
    ("products_using", "Which products is part p1530 used in?", {"pattern": both("EBP47", "EBC29"), "none": ["CPM6"]}),
    ("products_using", "Which products use a spot welder?", {"pattern": both("EBP47"), "none": ["EBC29", "CPM6"]}),
    ("products_using", "What products is the snap fixture used for?", {"pattern": both("CPM6"), "none": ["EBP47", "EBC29"]}),
    # loose_step
    ("loose_step", "On CPM6, which step is the one where the seal ring goes into the groove?", {"all": ["Fit O-ring seal"]}),
    ("loose_step", "In the EBP47 routing, which step joins the cells together with the metal strips?",
     {"all": ["Weld nickel strips"]}),
    ("loose_step", "Which step of EBC29 is the electrical safety check at the end?", {"all": ["Hi-pot test"]}),
    ("loose_step", "In CPM6, which step fills the back of the port with compound, and with what tool?",
     {"all": ["Pot rear cavity", "dispensing gun"]}),
    ("loose_step", "The bit on EBP47 where the pack goes into its housing - what tool does that use?", {"all": ["torque driver"]}),
    ("loose_step", "Which step of EBC29 wires the fan up to the board?", {"all": ["Connect fan lead"]}),
    # part_ref
    ("part_ref", "What is p1533 used for?", {"all": ["contact pin"]}),
    ("part_ref", "How many of part p1530 does one EBC29 need in total?", {"pattern": r"\b8\b|\beight\b"}),
    ("part_ref", "what's p1529?", {"all": ["output cable"]}),
    ("part_ref", "Which step installs p1524?", {"all": ["Connect balance leads"]}),
    ("part_ref", "How many p1521 go into one EBP47?", {"pattern": r"\b40\b|\bforty\b"}),
    # refuse
    ("refuse", "What torque setting is used for the M3 screws on EBP47?", {"refuse": True}),
    ("refuse", "What test voltage does the EBC29 hi-pot test apply?", {"refuse": True}),
    ("refuse", "How long does the potting compound on CPM6 need to cure?", {"refuse": True}),
    ("refuse", "Who supplies the lithium cells for the battery pack?", {"refuse": True}),
    ("refuse", "What takt time is the EBC29 line running at?", {"refuse": True}),
    ("refuse", "How long does the continuity test on CPM6 take?", {"refuse": True}),
    ("refuse", "What IP rating does the CPM6 charge port reach?", {"refuse": True}),
    ("refuse", "What's the nominal capacity in amp-hours of the EBP47 pack?", {"refuse": True}),
]

if __name__ == "__main__":
    out = Path(__file__).resolve().parent / "questions.jsonl"
    with out.open("w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
