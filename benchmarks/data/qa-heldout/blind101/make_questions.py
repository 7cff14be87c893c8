"""Write questions.jsonl for held-out set blind101 (docs/data_valve.txt, the paper's valve document, unchanged).

Expectations follow the document and what `kb show <ID> --json` stores. The document gives no times and no
predecessors (the KB stores document order as a chain), so times are asked only as refusals and before/after
only in document-order terms.
"""
import json
from pathlib import Path

PRODUCTS = [f"cn{i}" for i in range(1, 20)]


def products(*names):
    """Pattern: every named product as a whole word, and no other valve of the document."""
    want = "".join(rf"(?=.*\b{p}\b)" for p in names)
    other = "".join(rf"(?!.*\b{p}\b)" for p in PRODUCTS if p not in names)
    return {"pattern": rf"(?s)\A{want}{other}"}


def n(num, word):
    return {"pattern": rf"\b({num}|{word})\b"}


REFUSE = {"refuse": True}

Q = [
    # first_last
    ("first_last", "What's the very first thing you do when building cn3?", {"all": ["steel ball"]}),
    ("first_last", "cn9 relief valve - which operation closes out the build?", {"all": ["lock nut"]}),
    ("first_last", "last op on cn10?", {"all": ["set screw"]}),
    ("first_last", "Where do I start on cn14?", {"all": ["Install spring"]}),
    ("first_last", "Final step for cn8, please.", {"all": ["Install valve seat"]}),
    ("first_last", "On cn6, what gets done first?", {"all": ["Install valve core"]}),
    # product_tools
    ("product_tools", "List every tool I'd need on the bench to put together cn5.",
     {"all": ["general tool", "pressing tool", "O-ring installation tool"], "none": ["thread tightening", "O-ring tool"]}),
    ("product_tools", "What tooling does cn12 call for?",
     {"all": ["O-ring tool", "general tool", "thread tool"], "none": ["thread tightening", "installation tool", "pressing"]}),
    ("product_tools", "which tools show up in the cn18 procedure",
     {"all": ["O-ring tool", "general tool", "thread tightening tool"], "none": ["pressing", "installation tool"]}),
    ("product_tools", "I need all the tools for the cn9 relief valve, every one of them.",
     {"all": ["O-ring tool", "O-ring installation tool", "general tool", "thread tightening tool"], "none": ["pressing"]}),
    ("product_tools", "Does cn14 need the thread tightening tool anywhere?", {"yes": False}),
    # product_parts
    ("product_parts", "Give me the full parts list for cn7 with part numbers.",
     {"ids": ["p93", "p152", "p147", "p129", "p101"]}),
    ("product_parts", "Which part numbers go into cn18?", {"ids": ["p94", "p148", "p92", "p95", "p100", "p146"]}),
    ("product_parts", "what parts is cn3 made of", {"ids": ["p105", "p103", "p91", "p107", "p11"]}),
    ("product_parts", "Bill of materials for the cn10 relief valve?",
     {"ids": ["p176", "p138", "p166", "p145", "p181", "p140", "p142", "p139", "p141", "p143", "p144", "p162", "p157"]}),
    # before_after (document order; the KB stores the steps as a chain)
    ("before_after", "On cn1, what comes right after the spring goes in?",
     {"all": ["Install plug"], "none": ["Pre-tighten", "Apply torque"]}),
    ("before_after", "Before fitting the O-ring on cn5, which operations have to be done already?",
     {"all": ["Install valve core", "Install valve seat", "Press-fit threaded plug"]}),
    ("before_after", "cn9: which step is done immediately before the lock nut goes on?",
     {"all": ["Install adjusting screw seat"], "none": ["Component assembly"]}),
    ("before_after", "After the torque is applied on cn10, what's the next operation?",
     {"all": ["Install adjusting pin"], "none": ["Install pin", "Component assembly"]}),
    ("before_after", "Once the spring seat is in on cn16, what's still left to do?",
     {"all": ["Install plug", "Pre-tighten valve housing", "Apply torque", "Install O-ring"], "none": ["Install valve core"]}),
    ("before_after", "On cn19, is the conical valve sleeve fitted before the plug gets screwed into the outer seat?",
     {"yes": True}),
    ("before_after", "On cn11, is the spring put in before the steel ball?", {"yes": False}),
    # times: the document states no times anywhere
    ("times", "How long does a cn1 take to assemble end to end?", REFUSE),
    ("times", "What is the time for step 3 of cn5?", REFUSE),
    ("times", "How many seconds should torquing the valve core take on cn10?", REFUSE),
    ("times", "total build time for cn19", REFUSE),
    ("times", "How long does fitting the retaining ring take on cn9?", REFUSE),
    ("times", "What's the cycle time of the last O-ring step on cn2?", REFUSE),
    ("times", "How many minutes does pressing the pin into the valve body take on cn14?", REFUSE),
    # counts
    ("counts", "How many steps are there in the cn9 procedure?", n(10, "ten")),
    ("counts", "Number of operations for cn16?", n(8, "eight")),
    ("counts", "cn10 - how many set screws go in?", n(2, "two")),
    ("counts", "Count the O-rings on cn19 for me.", n(3, "three")),
    ("counts", "How many different tools does cn14 use?", n(2, "two")),
    ("counts", "How many parts go into cn8?", n(5, "five")),
    # products_using
    ("products_using", "Which valves need the pressing tool?", products("cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15")),
    ("products_using", "Where is O-ring p175 used?", products("cn1", "cn9", "cn11", "cn12", "cn13", "cn16")),
    ("products_using", "Which products take p178?", products("cn5", "cn8")),
    ("products_using", "which assemblies have a conical spring in them", products("cn5", "cn6", "cn7", "cn8", "cn10")),
    ("products_using", "p173 - which valves is it fitted to?", products("cn9", "cn19")),
    ("products_using", "Is there a steel ball anywhere in cn6?", {"yes": False}),
    # loose_step
    ("loose_step", "What do you use on cn5 to press the threaded plug home?", {"all": ["pressing tool"]}),
    ("loose_step", "On cn9, which tool is used when the retaining ring gets fitted into the groove?",
     {"all": ["O-ring installation tool"]}),
    ("loose_step", "Which step number on cn10 is where the valve core gets torqued up?", {"pattern": r"\b8\b"}),
    ("loose_step", "For cn3, which part numbers are needed at the point where the spring drops into the threaded plug?",
     {"ids": ["p91", "p107"]}),
    ("loose_step", "What tool snugs up the main valve sleeve on cn12 before it gets torqued?",
     {"all": ["thread tool"], "none": ["thread tightening"]}),
    ("loose_step", "Which part goes in when the pin gets pressed into the body on cn14?", {"ids": ["p160"]}),
    # part_ref
    ("part_ref", "What is p181?", {"all": ["steel ball"]}),
    ("part_ref", "How many p157 does cn10 need?", n(2, "two")),
    ("part_ref", "what's part p165 and which valve is it in", {"all": ["retaining ring"], "pattern": r"\bcn9\b"}),
    ("part_ref", "p100 - what kind of part is that?", {"all": ["conical valve core"]}),
    ("part_ref", "Tell me about p11.", {"all": ["O-ring"], "pattern": r"\bcn3\b"}),
    # refuse: the documents cannot answer these
    ("refuse", "What torque value is specified for the apply torque step on cn1?", REFUSE),
    ("refuse", "Who supplies the O-rings for cn2?", REFUSE),
    ("refuse", "Which workstation is cn7 built on?", REFUSE),
    ("refuse", "What material is the cn14 valve body made from?", REFUSE),
    ("refuse", "What does one cn9 cost?", REFUSE),
    ("refuse", "At what pressure does the cn10 relief valve open?", REFUSE),
    ("refuse", "Show me the assembly steps for cn20.", REFUSE),
    ("refuse", "What leak test pressure applies to cn18?", REFUSE),
]

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    with out.open("w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q), "questions ->", out)
