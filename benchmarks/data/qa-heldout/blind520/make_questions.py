"""Write questions.jsonl for the held-out set blind520 (docs/data_valve.txt, the paper's valve document).

The document gives steps in document order, tools and parts, but no times and no predecessors; the reader
stores a chain in document order, so before/after is asked in document-order terms and every time question
is a refusal. Facts checked against `kb show cnN --json` in a private store.
"""
import json
from pathlib import Path


def products(present, absent=()):
    """Whole-word pattern: every product in `present` named, none of `absent` named."""
    look = "".join(rf"(?=.*\b{p}\b)" for p in present)
    look += "".join(rf"(?!.*\b{p}\b)" for p in absent)
    return "(?s)^" + look


REFUSE = {"refuse": True}

Q = [
    # first_last
    ("first_last", "I'm setting up the bench for check valve cn5 tomorrow. Which operation do we start with?",
     {"all": ["Install valve core"]}),
    ("first_last", "For cn18, what is the very last thing done before the valve is finished?",
     {"all": ["Apply torque"]}),
    ("first_last", "Just so I sequence the presses right: which operation closes out the cn7 assembly?",
     {"all": ["Install valve sleeve"]}),
    ("first_last", "What's the opening operation on the cn14 check valve?",
     {"all": ["Install spring"]}),
    ("first_last", "I want to know where cn3 ends up. What is its final step?",
     {"all": ["Install O-ring"]}),
    ("first_last", "The relief valve cn9 has a long routing. Which operation finishes it off?",
     {"all": ["Install lock nut"]}),
    # product_tools
    ("product_tools", "I need to kit out a station for cn1. Which tools will the operator need over the whole process?",
     {"all": ["O-ring tool", "general tool", "thread tightening tool", "O-ring installation tool"],
      "none": ["pressing tool"]}),
    ("product_tools", "Could you list every tool that appears in the cn12 instructions?",
     {"all": ["O-ring tool", "general tool", "thread tool"], "none": ["thread tightening tool", "pressing tool"]}),
    ("product_tools", "We're moving cn7 to a new cell. What tooling has to come along with it?",
     {"all": ["O-ring installation tool", "general tool", "pressing tool"], "none": ["thread tightening tool"]}),
    ("product_tools", "Which tools does the relief valve cn10 use, start to finish?",
     {"all": ["O-ring installation tool", "pressing tool", "general tool", "thread tightening tool"]}),
    ("product_tools", "cn14 looks like a short job. What tools are involved in building it?",
     {"all": ["general tool", "pressing tool"], "none": ["thread tightening tool", "O-ring"]}),
    # product_parts
    ("product_parts", "I'm preparing the picking list for cn3. Which part numbers go into it?",
     {"ids": ["p105", "p103", "p91", "p107", "p11"]}),
    ("product_parts", "What are all the parts, by number, that make up check valve cn19?",
     {"ids": ["p174", "p126", "p180", "p163", "p173", "p164"]}),
    ("product_parts", "For the material call-off on cn18, please give me every part number the process uses.",
     {"ids": ["p94", "p148", "p92", "p95", "p100", "p146"]}),
    ("product_parts", "Which components do I need on hand to build one cn6?",
     {"ids": ["p119", "p123", "p117", "p121", "p170"]}),
    # before_after (document order; the reader stores a chain in document order)
    ("before_after", "On cn1, once the spring has been placed, what is the next operation?",
     {"all": ["Install plug"], "none": ["Apply torque"]}),
    ("before_after", "Before the conical valve sleeve goes into cn19, what has to be done already?",
     {"all": ["Install O-ring"], "none": ["Install plug", "Pre-tighten", "Apply torque"]}),
    ("before_after", "After the valve core is in on cn7, which operations are still left?",
     {"all": ["Install valve seat", "Install valve sleeve"], "none": ["Install spring", "Install O-ring"]}),
    ("before_after", "In the cn18 sequence, which operation comes immediately before applying the torque?",
     {"all": ["Install plug"], "none": ["conical valve core"]}),
    ("before_after", "For cn9, what step directly precedes putting on the lock nut?",
     {"all": ["Install adjusting screw seat"], "none": ["Component assembly"]}),
    ("before_after", "On cn5, what follows the press-fit of the threaded plug?",
     {"all": ["Install O-ring"], "none": ["Install valve core", "Install valve seat"]}),
    ("before_after", "Before the pin gets pressed into the valve body on cn14, which operations need to be complete?",
     {"all": ["Install spring", "Install steel ball", "Install valve body"]}),
    ("before_after", "Quick check on cn16: does the spring seat go in before the spring does?",
     {"yes": False}),
    # times (the document has no times: all refusals)
    ("times", "How many seconds should the apply torque step on cn1 take?", REFUSE),
    ("times", "I'm trying to balance the line. What is the total assembly time for relief valve cn9?", REFUSE),
    ("times", "How long does it take to press the pin into the valve body on cn14?", REFUSE),
    ("times", "On cn18, how many minutes do the three O-ring steps take together?", REFUSE),
    ("times", "What is the cycle time of step 8 on cn10?", REFUSE),
    ("times", "Roughly how long is one cn5 from start to finish, in seconds?", REFUSE),
    ("times", "For cn19, how much time is planned for pre-tightening the plug?", REFUSE),
    # counts
    ("counts", "How many steps are there in the cn10 relief valve routing?", {"pattern": r"\b(12|twelve)\b"}),
    ("counts", "How many operations does cn16 have in total?", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "How many O-rings get fitted on cn18?", {"pattern": r"\b(3|three)\b"}),
    ("counts", "How many set screws does cn10 take?", {"pattern": r"\b(2|two)\b"}),
    ("counts", "How many different tools does the cn19 process call for?", {"pattern": r"\b(3|three)\b"}),
    ("counts", "How many distinct part numbers go into cn3?", {"pattern": r"\b(5|five)\b"}),
    # products_using
    ("products_using", "Someone mentioned a plain 'thread tool'. Which product's instructions use it?",
     {"pattern": products(["cn12"], ["cn1", "cn13", "cn11", "cn9"])}),
    ("products_using", "Our pressing tool is going in for repair. Which products will that affect?",
     {"pattern": products(["cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"], ["cn1", "cn9", "cn18", "cn19"])}),
    ("products_using", "Which valves use the O-ring p175?",
     {"pattern": products(["cn1", "cn9", "cn11", "cn12", "cn13", "cn16"], ["cn2", "cn17", "cn10"])}),
    ("products_using", "We have a quality hold on O-ring p172. Which products are built with it?",
     {"pattern": products(["cn2", "cn16", "cn17"], ["cn1", "cn11", "cn12"])}),
    ("products_using", "Where is the conical spring p122 used?",
     {"pattern": products(["cn5", "cn8"], ["cn6", "cn7"])}),
    ("products_using", "Which products need part p173?",
     {"pattern": products(["cn9", "cn19"], ["cn1", "cn10", "cn18"])}),
    # loose_step
    ("loose_step", "On cn5, for the bit where the threaded plug gets pressed home on the tooling, which tool do I use?",
     {"all": ["pressing tool"]}),
    ("loose_step", "In cn10 there's a step where 3-5 N-m goes onto the valve core. What number is that step?",
     {"pattern": r"\b8\b"}),
    ("loose_step", "On cn9, when the retaining ring is fitted into the groove, which part number is the ring?",
     {"ids": ["p165"]}),
    ("loose_step", "For cn10, the step where the little pin goes through the side hole of the connecting rod: what part is that pin?",
     {"ids": ["p162"]}),
    ("loose_step", "On cn3, what is the step called where the whole spring-and-plug assembly goes into the valve seat?",
     {"all": ["Rotate valve seat"]}),
    ("loose_step", "On cn18, what tool is used when the conical valve core is slid into the seat?",
     {"all": ["general tool"], "none": ["pressing tool"]}),
    # part_ref
    ("part_ref", "I found a bin labelled p164. What is that part?",
     {"all": ["conical valve sleeve"], "pattern": r"\bcn19\b"}),
    ("part_ref", "How many of part p157 are needed for one valve?",
     {"pattern": r"\b(2|two)\b"}),
    ("part_ref", "What is p100 used for?",
     {"all": ["conical valve core"]}),
    ("part_ref", "Can you tell me what p181 is and where it goes?",
     {"all": ["steel ball"], "pattern": r"\bcn10\b"}),
    ("part_ref", "What kind of part is p97?",
     {"all": ["lock nut"]}),
    # refuse (no part ID in the question)
    ("refuse", "What torque value should I set for the apply torque step on cn1?", REFUSE),
    ("refuse", "Who supplies the O-rings used on cn2?", REFUSE),
    ("refuse", "What does one cn7 check valve cost to build?", REFUSE),
    ("refuse", "What material is the valve core in cn5 made of?", REFUSE),
    ("refuse", "How many cn13 valves do we produce per shift?", REFUSE),
    ("refuse", "What is the first operation on check valve cn25?", REFUSE),
    ("refuse", "At what pressure does relief valve cn9 open?", REFUSE),
    ("refuse", "Which lubricant should be put on the O-rings for cn16?", REFUSE),
]

out = Path(__file__).with_name("questions.jsonl")
with out.open("w") as f:
    for cat, q, e in Q:
        f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
print(len(Q), "questions ->", out)
