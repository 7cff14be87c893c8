"""Writes questions.jsonl for blind143 (valve routings of data_valve.txt; expectations from kb show)."""
import json
from pathlib import Path


def need(*products):
    """Whole-word regex: every listed product named, no other cn1-cn19 named (any order)."""
    others = [f"cn{i}" for i in range(1, 20) if f"cn{i}" not in products]
    return ("(?s)^" + "".join(rf"(?=.*\b{p}\b)" for p in products)
            + "".join(rf"(?!.*\b{p}\b)" for p in others))


R = {"refuse": True}
Q = [
    # first_last
    ("first_last", "What's the opening operation on check valve cn5?", {"all": ["valve core"]}),
    ("first_last", "Which step closes out the cn10 relief valve?", {"all": ["set screw"]}),
    ("first_last", "first thing done when building cn18?", {"all": ["O-ring"]}),
    ("first_last", "What's the very last thing we do on cn7?", {"all": ["valve sleeve"]}),
    ("first_last", "cn14 - what do we start with?", {"all": ["spring"], "none": ["pin"]}),
    ("first_last", "Final op on relief valve cn9, please", {"all": ["lock nut"]}),
    # product_tools
    ("product_tools", "List every tool needed for cn12.", {"all": ["O-ring tool", "general tool", "thread tool"], "none": ["pressing tool", "installation tool", "tightening"]}),
    ("product_tools", "what tooling does the cn8 check valve call for?", {"all": ["O-ring installation tool", "general tool", "pressing tool"], "none": ["thread tightening"]}),
    ("product_tools", "Which tools will I need at the bench to build cn14?", {"all": ["general tool", "pressing tool"], "none": ["O-ring", "thread"]}),
    ("product_tools", "Tools used across the whole cn19 routing?", {"all": ["O-ring tool", "general tool", "thread tightening tool"], "none": ["pressing", "installation tool"]}),
    ("product_tools", "For relief valve cn9, give me all the tools involved.", {"all": ["O-ring tool", "O-ring installation tool", "general tool", "thread tightening tool"], "none": ["pressing"]}),
    # product_parts
    ("product_parts", "What parts go into check valve cn3?", {"ids": ["p105", "p103", "p91", "p107", "p11"]}),
    ("product_parts", "Give me the full parts list for cn7.", {"ids": ["p93", "p152", "p147", "p129", "p101"]}),
    ("product_parts", "which part numbers does the cn18 build consume?", {"ids": ["p94", "p148", "p92", "p95", "p100", "p146"]}),
    ("product_parts", "Bill of materials for cn5?", {"ids": ["p118", "p122", "p116", "p120", "p178"]}),
    # before_after
    ("before_after", "What comes right after the valve core goes in on cn1?", {"all": ["spring"], "none": ["Install plug", "torque"]}),
    ("before_after", "On cn10, what's done immediately before the torque is applied?", {"all": ["connecting rod"], "none": ["adjusting pin"]}),
    ("before_after", "cn19: which step follows fitting the conical valve sleeve?", {"all": ["plug"], "none": ["apply torque", "pre-tighten"]}),
    ("before_after", "Does the retaining ring on cn9 go on before the spring is placed on the spring seat?", {"yes": True}),
    ("before_after", "On cn18, is the plug screwed in before the conical valve core is inserted?", {"yes": False}),
    ("before_after", "cn5 - what sits between installing the valve seat and putting the O-ring on?", {"all": ["press"], "none": ["Install valve core"]}),
    ("before_after", "Which operations on cn6 still come after the valve seat is installed?", {"all": ["threaded plug", "O-ring"], "none": ["Install valve core"]}),
    # times (no times in the document: refusals)
    ("times", "How long does the torque step on cn1 take?", R),
    ("times", "What's the total cycle time for relief valve cn10?", R),
    ("times", "How many seconds is step 3 of cn5?", R),
    ("times", "time to press the pin into the body on cn14?", R),
    ("times", "Total assembly time for cn18 in minutes?", R),
    ("times", "How long is the O-ring fitting at the start of cn19?", R),
    ("times", "Which step of cn9 takes the longest?", R),
    # counts
    ("counts", "How many steps are in the cn10 routing?", {"pattern": r"\b(12|twelve)\b"}),
    ("counts", "number of operations for cn16?", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "How many parts are called for at step 4 of cn10?", {"pattern": r"\b(3|three)\b"}),
    ("counts", "On cn7, how many of the operations are done with the pressing tool?", {"pattern": r"\b(2|two)\b"}),
    ("counts", "How many separate O-ring install steps are there on cn18?", {"pattern": r"\b(3|three)\b"}),
    ("counts", "cn6 has how many steps?", {"pattern": r"\b(4|four)\b"}),
    # products_using
    ("products_using", "Which valves use the pressing tool?", {"pattern": need("cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15")}),
    ("products_using", "Which products need part p178?", {"pattern": need("cn5", "cn8")}),
    ("products_using", "Where is the thread tool used?", {"pattern": need("cn12")}),
    ("products_using", "which valves take O-ring p172?", {"pattern": need("cn2", "cn16", "cn17")}),
    ("products_using", "What assemblies is p173 fitted to?", {"pattern": need("cn9", "cn19")}),
    ("products_using", "Spring p149 - which check valves use it?", {"pattern": need("cn13", "cn16")}),
    # loose_step
    ("loose_step", "What tool do I grab on cn8 for the bit where the valve seat gets pressed into the threaded plug?", {"all": ["pressing tool"]}),
    ("loose_step", "cn10: what parts go in where the little steel ball is pressed into the side hole of the spring seat?", {"ids": ["p181", "p140"]}),
    ("loose_step", "On cn3, which tool is used when everything gets torqued up?", {"all": ["thread tightening tool"]}),
    ("loose_step", "For cn12, which step number is the one where the spring seat is set into the tooling base?", {"pattern": r"\b(2|two)\b|second"}),
    ("loose_step", "In cn9, what part is used where the adjusting screw is screwed into its seat?", {"ids": ["p96"]}),
    ("loose_step", "cn17, the part where the housing gets snugged up before torque - what tool?", {"all": ["thread tightening tool"]}),
    # part_ref
    ("part_ref", "What is p165?", {"all": ["retaining ring"]}),
    ("part_ref", "what's part p144 for?", {"all": ["connecting rod"]}),
    ("part_ref", "How many of p157 go into cn10?", {"pattern": r"\b(2|two)\b"}),
    ("part_ref", "Which step of cn19 uses p164?", {"all": ["conical valve sleeve"]}),
    ("part_ref", "p160 - what is it and which valve is it in?", {"all": ["pin"], "pattern": r"\bcn14\b"}),
    # refuse
    ("refuse", "What torque value is specified for the apply-torque step on cn1?", R),
    ("refuse", "Who supplies the O-rings for cn2?", R),
    ("refuse", "What's the hourly output of the cn18 line?", R),
    ("refuse", "Which operator station does cn7 run at?", R),
    ("refuse", "What grease goes on the O-rings in cn19?", R),
    ("refuse", "How much does the cn13 valve cost?", R),
    ("refuse", "What's the cracking pressure of relief valve cn9?", R),
    ("refuse", "Which check valve gets built on the night shift?", R),
]

with (Path(__file__).parent / "questions.jsonl").open("w") as f:
    for c, q, e in Q:
        f.write(json.dumps({"category": c, "question": q, "expect": e}) + "\n")
print(len(Q))
