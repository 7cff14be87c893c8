"""Writes questions.jsonl for held-out set blind170 (written blind; facts from docs/ and `kb show`)."""
import json
from pathlib import Path


def has(*products, without=()):
    """Whole-word product pattern: every product in `products` named, none of `without`."""
    neg = "".join(rf"(?!.*\b{p}\b)" for p in without)
    pos = "".join(rf"(?=.*\b{p}\b)" for p in products)
    return {"pattern": rf"(?s)^{neg}{pos}"}


Q = [
    # first_last (6)
    ("first_last", "What's the very first thing you do when building check valve cn5?",
     {"all": ["Install valve core"], "none": ["Install O-ring"]}),
    ("first_last", "Per the sheet, which operation finishes off cn14?", {"all": ["Install pin"]}),
    ("first_last", "cn19 - what is the last step listed?", {"all": ["Apply torque"]}),
    ("first_last", "On the cn7 check valve, which step closes out the assembly?", {"all": ["Install valve sleeve"]}),
    ("first_last", "which operation starts cn3 off", {"all": ["Install steel ball"]}),
    ("first_last", "What do we end the relief valve cn10 with?", {"all": ["set screw"]}),
    # product_tools (5)
    ("product_tools", "List every tool needed to build cn1.",
     {"all": ["O-ring tool", "general tool", "thread tightening tool", "O-ring installation tool"]}),
    ("product_tools", "Which tools does the cn12 sheet call for?",
     {"all": ["O-ring tool", "general tool", "thread tool"], "none": ["thread tightening", "pressing tool"]}),
    ("product_tools", "What tooling do I have to put at the station for cn5?",
     {"all": ["general tool", "pressing tool", "O-ring installation tool"], "none": ["thread tightening"]}),
    ("product_tools", "Tools used on the pressure reducing valve prv1, all of them please.",
     {"all": ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]}),
    ("product_tools", "what tools go into cn14?",
     {"all": ["general tool", "pressing tool"], "none": ["O-ring", "thread"]}),
    # product_parts (4)
    ("product_parts", "Give me the full parts list for check valve cn2.",
     {"ids": ["p179", "p110", "p112", "p108", "p114", "p172"]}),
    ("product_parts", "Which part numbers are used in cn5?", {"ids": ["p118", "p122", "p116", "p120", "p178"]}),
    ("product_parts", "What parts make up prv1?",
     {"ids": ["p201", "p202", "p203", "p204", "p205", "p206", "p207", "p208", "p209", "p210", "p211", "p212"]}),
    ("product_parts", "Bill of materials for cn18 - which parts?", {"ids": ["p94", "p148", "p92", "p95", "p100", "p146"]}),
    # before_after (7)
    ("before_after", "On prv1, which operations feed directly into \"Install spring assembly\"?",
     {"all": ["Install diaphragm", "Install spring seat"], "none": ["Pre-tighten bonnet", "Apply torque"]}),
    ("before_after", "Everything that has to be finished before the lock nut gets tightened on prv1, all the way back?",
     {"all": ["Install stem assembly", "Insert valve stem", "Install stem O-ring", "Press-fit guide bushing"],
      "none": ["Install seat O-ring", "Press-fit valve seat", "Install diaphragm", "Install spring seat"]}),
    ("before_after", "What comes right after op 50 on the prv1 sheet?",
     {"all": ["Pre-tighten bonnet", "Apply torque"], "none": ["Install diaphragm", "Tighten lock nut"]}),
    ("before_after", "Does \"Install diaphragm\" on prv1 have to wait until the lock nut is tightened?", {"yes": True}),
    ("before_after", "prv1: per the After column, does pre-tightening the bonnet depend on the valve seat being press-fitted first?", {"yes": False}),
    ("before_after", "On cn1, what's the next step after the step \"install spring\"?",
     {"all": ["Install plug"], "none": ["Pre-tighten", "Apply torque"]}),
    ("before_after", "In cn9, which step is listed just before \"install lock nut\"?",
     {"all": ["adjusting screw seat"], "none": ["Component assembly"]}),
    # times (7)
    ("times", "How long does op 90 take on prv1?", {"pattern": r"\b138\b"}),
    ("times", "What's the total assembly time for prv1 per the sheet?", {"pattern": r"\b1,?135\b"}),
    ("times", "prv1 - time for pressing the guide bushing into the body?", {"pattern": r"\b102\b"}),
    ("times", "How many seconds is the step where the bonnet gets pre-tightened on prv1?", {"pattern": r"\b67\b"}),
    ("times", "Time allowed for tightening the lock nut on prv1?", {"pattern": r"\b58\b"}),
    ("times", "How long is op 20 on the pressure reducing valve?", {"pattern": r"\b82\b|1 min\w* (and )?22"}),
    ("times", "On prv1, how long does it take to seat the spring seat on the pressure spring?",
     {"pattern": r"\b94\b|1 min\w* (and )?34"}),
    # counts (6)
    ("counts", "How many steps does relief valve cn10 have?", {"pattern": r"\b12\b|twelve"}),
    ("counts", "Number of operations on cn16?", {"pattern": r"\b8\b|eight"}),
    ("counts", "How many different parts go into cn5?", {"pattern": r"\b5\b|five"}),
    ("counts", "how many distinct tools does prv1 need", {"pattern": r"\b4\b|four"}),
    ("counts", "How many tools are used on cn14?", {"pattern": r"\b2\b|two"}),
    ("counts", "How many O-rings get fitted on cn18?", {"pattern": r"\b3\b|three"}),
    # products_using (6)
    ("products_using", "Which products use O-ring p175?", has("cn1", "cn9", "cn11", "cn12", "cn13", "cn16")),
    ("products_using", "Which products need the pressing tool?",
     has("cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15", "prv1", without=("cn1", "cn2", "cn9", "cn18", "cn19"))),
    ("products_using", "Where is conical spring p122 used?", has("cn5", "cn8", without=("cn6", "cn7"))),
    ("products_using", "Which valves take the O-ring p172?", has("cn2", "cn16", "cn17", without=("cn1", "cn13"))),
    ("products_using", "Which product's sheet says \"thread tool\" (not thread tightening tool)?",
     has("cn12", without=("cn11", "cn13", "cn1"))),
    ("products_using", "What products is p173 fitted in?", has("cn9", "cn19", without=("cn10", "cn18"))),
    # loose_step (6)
    ("loose_step", "On cn10, what tool is used where the steel ball gets pressed into the spring seat side hole?",
     {"all": ["pressing tool"]}),
    ("loose_step", "prv1: which part goes on at the step where the bonnet covers the spring assembly?", {"ids": ["p207"]}),
    ("loose_step", "Which step number on cn10 is the one where 3-5 N-m goes on the valve core?", {"pattern": r"\b8\b"}),
    ("loose_step", "What part number drops in where the conical valve sleeve goes into the outer valve seat on cn19?",
     {"ids": ["p164"]}),
    ("loose_step", "cn9: which tool for the bit where the retaining ring goes into the O-ring groove?",
     {"all": ["O-ring installation tool"]}),
    ("loose_step", "On cn7, what part is used where it says pre-press the main valve seat?", {"ids": ["p101"]}),
    # part_ref (5)
    ("part_ref", "What is p164?", {"all": ["conical valve sleeve"]}),
    ("part_ref", "How many of part p157 go into cn10?", {"pattern": r"\b2\b|two"}),
    ("part_ref", "what's p209 on prv1", {"all": ["valve stem"]}),
    ("part_ref", "In which step of cn9 is p97 used?", {"all": ["lock nut"]}),
    ("part_ref", "What is part p181 for?", {"all": ["steel ball"]}),
    # refuse (8)
    ("refuse", "How long does \"apply torque\" take on cn1?", {"refuse": True}),
    ("refuse", "What is the total assembly time of relief valve cn10?", {"refuse": True}),
    ("refuse", "What torque value is the bonnet tightened to on prv1?", {"refuse": True}),
    ("refuse", "Who supplies the lock nut for prv1?", {"refuse": True}),
    ("refuse", "How many seconds is the steel ball step on cn14?", {"refuse": True}),
    ("refuse", "What material are the O-rings on cn2 made of?", {"refuse": True}),
    ("refuse", "At what pressure does relief valve cn9 open?", {"refuse": True}),
    ("refuse", "What torque in N-m goes on cn17 at the apply torque step?", {"refuse": True}),
]

out = Path(__file__).with_name("questions.jsonl")
with out.open("w") as f:
    for c, q, e in Q:
        f.write(json.dumps({"category": c, "question": q, "expect": e}) + "\n")
print(len(Q), "questions ->", out)
