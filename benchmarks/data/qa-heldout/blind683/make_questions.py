"""Write questions.jsonl for the held-out set blind683 (docs/data_valve.txt, the paper's valve document).

Expectations follow the document and what `kb show cnN --json` stores: steps in document order
(precedence a chain 1->2->...), no times, tools and part IDs as listed.
"""
import json
from pathlib import Path

ALL = [f"cn{i}" for i in range(1, 20)]


def products(*users):
    """A whole-word pattern: every product in users named, no other cnN named."""
    need = "".join(rf"(?=[\s\S]*\b{p}\b)" for p in users)
    not_ = "".join(rf"(?![\s\S]*\b{p}\b)" for p in ALL if p not in users)
    return "^" + need + not_


def n(num, word):
    return rf"\b({num}|{word})\b"


REFUSE = {"refuse": True}

Q = [
    # first_last
    ("first_last", "I'm setting up the bench for cn3 this morning. Which operation do I kick off with?",
     {"all": ["Install steel ball"], "none": ["Install O-ring"]}),
    ("first_last", "Building a cn7 - what's the very last thing I do before it's finished?",
     {"all": ["Install valve sleeve"], "none": ["Install O-ring"]}),
    ("first_last", "cn10 relief valve, last operation on the list?",
     {"all": ["Install set screw"], "none": ["Install O-ring"]}),
    ("first_last", "New guy is starting on cn5 - what's step one for him?",
     {"all": ["Install valve core"], "none": ["Install O-ring"]}),
    ("first_last", "How does the cn18 routine end, which operation closes it out?",
     {"all": ["Apply torque"], "none": ["Install O-ring"]}),
    ("first_last", "Picking up a cn14 from scratch: what gets done first?",
     {"all": ["Install spring"], "none": ["Install pin"]}),
    # product_tools
    ("product_tools", "I need to kit out the station for cn12. Which tools does the whole job need?",
     {"all": ["O-ring tool", "general tool", "thread tool"],
      "none": ["thread tightening tool", "pressing tool", "O-ring installation tool"]}),
    ("product_tools", "What tooling should be on hand to build a cn14 start to finish?",
     {"all": ["general tool", "pressing tool"],
      "none": ["O-ring tool", "O-ring installation tool", "thread tightening tool"]}),
    ("product_tools", "Tool list for the cn10 relief valve please, all of it.",
     {"all": ["O-ring installation tool", "pressing tool", "general tool", "thread tightening tool"],
      "none": ["O-ring tool"]}),
    ("product_tools", "Before I start a batch of cn7, what tools do I have to pull from the crib?",
     {"all": ["O-ring installation tool", "general tool", "pressing tool"],
      "none": ["thread tightening tool", "O-ring tool"]}),
    ("product_tools", "cn9 - which tools get used across all its steps?",
     {"all": ["O-ring tool", "O-ring installation tool", "general tool", "thread tightening tool"],
      "none": ["pressing tool"]}),
    # product_parts
    ("product_parts", "I'm picking parts for one cn8. Give me every part number that goes into it.",
     {"ids": ["p178", "p127", "p122", "p128", "p130"]}),
    ("product_parts", "What parts does the cn18 check valve consist of?",
     {"ids": ["p94", "p148", "p92", "p95", "p100", "p146"]}),
    ("product_parts", "Full parts list for the cn10 relief valve - every part number, please.",
     {"ids": ["p176", "p138", "p166", "p145", "p181", "p140", "p142", "p139", "p141", "p143", "p144", "p162",
              "p157"]}),
    ("product_parts", "Stores wants the bill of materials for cn14. Which parts are used?",
     {"ids": ["p161", "p158", "p159", "p160"], "all": ["GQ0200001"]}),
    # before_after (document order: the KB stores the steps as a chain)
    ("before_after", "On cn1, once the plug is installed, what comes next in the sequence?",
     {"all": ["Pre-tighten valve housing"], "none": ["Install valve core"]}),
    ("before_after", "For cn5, which steps have to be done before the threaded plug is press-fitted?",
     {"all": ["Install valve core", "Install valve seat"], "none": ["Install O-ring"]}),
    ("before_after", "cn10: what's the step right before we apply the torque?",
     {"all": ["Install connecting rod"], "none": ["Install adjusting pin", "Install set screw"]}),
    ("before_after", "I've just dropped the steel ball into the housing on a cn17. What do I do after that?",
     {"all": ["Install spring"], "none": ["Install O-ring"]}),
    ("before_after", "On cn18, everything that has to be finished before the plug gets screwed in?",
     {"all": ["Install O-ring", "Install conical valve core"], "none": ["Apply torque"]}),
    ("before_after", "The valve core is in on my cn7. Which operation follows?",
     {"all": ["Install valve seat"], "none": ["Install O-ring", "Install spring"]}),
    ("before_after", "cn16 - after the spring seat goes in, which operations are still left to do?",
     {"all": ["Install plug", "Pre-tighten valve housing", "Apply torque", "Install O-ring"],
      "none": ["Install valve core"]}),
    # times: the document gives no times at all
    ("times", "How long does the O-ring fitting take on cn5?", REFUSE),
    ("times", "What's the total cycle time to build one cn9?", REFUSE),
    ("times", "Planning my shift: how many seconds is step 3 of cn10?", REFUSE),
    ("times", "On cn18, how long should applying the torque take?", REFUSE),
    ("times", "How many minutes does the whole cn1 routine take, start to end?", REFUSE),
    ("times", "cn14 - how much time do I budget for pressing the pin in?", REFUSE),
    ("times", "What's the standard time for pre-tightening the plug on cn19?", REFUSE),
    # counts
    ("counts", "How many steps are there in the cn10 procedure?", {"pattern": n(12, "twelve")}),
    ("counts", "On cn9, how many separate O-ring fitting operations are there?", {"pattern": n(3, "three")}),
    ("counts", "How many different tools does cn10 need altogether?", {"pattern": n(4, "four")}),
    ("counts", "How many different parts go into one cn8?", {"pattern": n(5, "five")}),
    ("counts", "cn14 - how many distinct tools are involved?", {"pattern": n(2, "two")}),
    ("counts", "Number of operations for cn16?", {"pattern": n(8, "eight")}),
    # products_using
    ("products_using", "The pressing tool is going out for repair. Which valves can't we build without it?",
     {"pattern": products("cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15")}),
    ("products_using", "Which product calls for the plain 'thread tool' rather than the thread tightening tool?",
     {"pattern": products("cn12")}),
    ("products_using", "We're short on O-ring p175. Which valves use it?",
     {"pattern": products("cn1", "cn9", "cn11", "cn12", "cn13", "cn16")}),
    ("products_using", "Which products have p172 in them?",
     {"pattern": products("cn2", "cn16", "cn17")}),
    ("products_using", "Where is conical spring p122 used?",
     {"pattern": products("cn5", "cn8")}),
    ("products_using", "Which valves need valve body p159?",
     {"pattern": products("cn14", "cn15")}),
    # loose_step
    ("loose_step", "On cn10, the bit where the little pin goes into the side hole of the connecting rod - which step number is that, and what do I use for it?",
     {"all": ["general tool"], "pattern": r"\b10\b"}),
    ("loose_step", "When the threaded plug gets pressed home on cn5, what tool is that done with?",
     {"all": ["pressing tool"]}),
    ("loose_step", "cn18, where the cone-shaped core gets pushed into the seat: which step is that?",
     {"pattern": r"\b4\b"}),
    ("loose_step", "On cn12, the step where the main valve sleeve gets snugged up before torquing - which tool?",
     {"all": ["thread tool"], "none": ["thread tightening tool"]}),
    ("loose_step", "For cn14, which part goes in when the pin is pressed into the body?",
     {"all": ["p160"]}),
    ("loose_step", "On cn9, the job where the retaining ring goes into the groove - what tool does that call for?",
     {"all": ["O-ring installation tool"]}),
    # part_ref
    ("part_ref", "Found a bag labelled p181 on the bench. What is it?", {"all": ["steel ball"]}),
    ("part_ref", "How many of p157 does one cn10 take?", {"pattern": n(2, "two")}),
    ("part_ref", "What's p165, and which valve is it for?", {"all": ["retaining ring"], "pattern": r"\bcn9\b"}),
    ("part_ref", "What is part p11 and which product uses it?", {"all": ["O-ring"], "pattern": r"\bcn3\b"}),
    ("part_ref", "On cn7, what is p152 and at which step does it go in?",
     {"all": ["conical spring"], "pattern": r"\b2\b"}),
    # refuse: the document cannot answer these
    ("refuse", "What torque value do we set when applying torque on cn1?", REFUSE),
    ("refuse", "Who supplies the O-rings for cn2?", REFUSE),
    ("refuse", "Which grease goes on the O-rings for cn13?", REFUSE),
    ("refuse", "What's the set pressure of the cn9 relief valve?", REFUSE),
    ("refuse", "How many cn7 are we supposed to build per shift?", REFUSE),
    ("refuse", "Give me the assembly steps for cn20.", REFUSE),
    ("refuse", "What test pressure do we use for the leak test on cn19?", REFUSE),
    ("refuse", "What colour are the O-rings on cn4?", REFUSE),
]

out = Path(__file__).with_name("questions.jsonl")
with open(out, "w", encoding="utf-8") as fh:
    for cat, q, e in Q:
        fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
print(len(Q), "questions ->", out)
