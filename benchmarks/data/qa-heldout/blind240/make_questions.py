"""Writes questions.jsonl for held-out set blind240 (written blind; expectations from the documents
and what `kb show <ID> --json` stores). Run: python make_questions.py"""
import json
from pathlib import Path


def has(*ids, absent=()):
    """Whole-word pattern: every product in ids named, none of absent named."""
    look = "".join(rf"(?=.*\b{i}\b)" for i in ids) + "".join(rf"(?!.*\b{i}\b)" for i in absent)
    return {"pattern": "(?s)^" + look}


R = {"refuse": True}
Q = [
    # first_last
    ("first_last", "What's the very first thing done when assembling the third check valve?", {"all": ["steel ball"]}),
    ("first_last", "How does relief valve cn9 finish up - what's the last operation on it?", {"all": ["lock nut"]}),
    ("first_last", "Which operation comes first on connector cm14?", {"all": ["laser marking"]}),
    ("first_last", "last op for cm13?", {"all": ["withstand voltage"]}),
    ("first_last", "The relief valve that ends with the two set screws - what do you start it with?", {"all": ["o-ring"]}),
    ("first_last", "What do they wrap up check valve cn18 with?", {"all": ["torque"], "none": ["o-ring"]}),
    # product_tools
    ("product_tools", "Which tools do I need to build check valve cn5?",
     {"all": ["general tool", "pressing tool", "o-ring installation tool"], "none": ["thread tightening"]}),
    ("product_tools", "List the tooling used across the whole cn18 process.",
     {"all": ["o-ring tool", "general tool", "thread tightening tool"], "none": ["pressing tool", "installation tool"]}),
    ("product_tools", "What equipment does connector cm17 call for?",
     {"all": ["go/no-go gauge", "test fixture", "dp series"]}),
    ("product_tools", "For check valve cn12, what tools are on the sheet?",
     {"all": ["o-ring tool", "general tool", "thread tool"], "none": ["thread tightening", "pressing tool"]}),
    ("product_tools", "what tools go into making cm13", {"all": ["electric screwdriver", "withstand voltage fixture"]}),
    # product_parts
    ("product_parts", "Give me every part number that goes into check valve cn7.",
     {"ids": ["p93", "p152", "p147", "p129", "p101"]}),
    ("product_parts", "Which parts make up cn5?", {"ids": ["p118", "p122", "p116", "p120", "p178"]}),
    ("product_parts", "Full parts list for the relief valve cn9, please.",
     {"ids": ["p173", "p99", "p175", "p135", "p171", "p165", "p137", "p136", "p96", "p97"]}),
    ("product_parts", "What parts are used on check valve cn17?",
     {"ids": ["p179", "p110", "p156", "p125", "p151", "p172"]}),
    # before_after
    ("before_after", "On cn1, what is done right before the torque gets applied?",
     {"all": ["pre-tighten"], "none": ["install plug", "install spring"]}),
    ("before_after", "Third check valve: what's the next step straight after the spring goes in?",
     {"all": ["rotate valve seat"], "none": ["torque", "o-ring"]}),
    ("before_after", "Which steps have to be finished before the lock nut goes on relief valve cn9?",
     {"all": ["o-ring", "retaining ring", "spring", "valve seat", "component assembly", "adjusting screw"]}),
    ("before_after", "What's the very next operation after the CCD check on cm15?",
     {"all": ["tpa insulator"], "none": ["laser marking", "positioning claw"]}),
    ("before_after", "Once the plug is screwed into the valve seat on cn18, what's still left to do?",
     {"all": ["torque"], "none": ["o-ring", "conical valve core"]}),
    ("before_after", "On check valve cn8, what has to happen before the threaded plug is installed?",
     {"all": ["o-ring", "conical spring", "valve core"], "none": ["install valve seat"]}),
    ("before_after", "For cm13, which operations come after the snap-fit?",
     {"all": ["fastener", "air blow", "withstand voltage"], "none": ["laser marking", "positioning spring"]}),
    # times (the documents state no times)
    ("times", "How long does the pre-tighten step take on cn2?", R),
    ("times", "What's the total assembly time for the relief valve with the connecting rod?", R),
    ("times", "How many seconds is step 4 of cm1?", R),
    ("times", "How long does it take to press the pin into the valve body on cn14?", R),
    ("times", "How many minutes does the whole cm16 process take end to end?", R),
    ("times", "Time allowed for laser marking on cm4?", R),
    ("times", "How long is the high-pressure air blow on cm7 supposed to last?", R),
    # counts
    ("counts", "How many operations are there for the relief valve with the connecting rod?", {"pattern": r"\b12\b"}),
    ("counts", "How many steps in the cm16 routing?", {"pattern": r"\b28\b"}),
    ("counts", "How many positioning springs go into cm12?", {"pattern": r"\b(14|fourteen)\b"}),
    ("counts", "How many different tools are used on cn5?", {"pattern": r"\b(3|three)\b"}),
    ("counts", "How many O-rings does check valve cn18 take?", {"pattern": r"\b(3|three)\b"}),
    ("counts", "count of steps for the connector that gets dipped in electronic oil?", {"pattern": r"\b(8|eight)\b"}),
    # products_using
    ("products_using", "Which products need the electric screwdriver?", has("cm1", "cm13", "cm14")),
    ("products_using", "Where is the pressing tool used?",
     has("cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15", absent=("cn1", "cn2", "cn3", "cn9"))),
    ("products_using", "Which valves use the O-ring p175?",
     has("cn1", "cn9", "cn11", "cn12", "cn13", "cn16", absent=("cn2", "cn17"))),
    ("products_using", "Which connectors go through the withstand voltage fixture?", has("cm13", "cm14")),
    ("products_using", "what products are done on a hand press", has("cm9", "cm16", "cm18", "cm19")),
    ("products_using", "Which connectors are checked with inspection plate p63?", has("cm8", "cm9", absent=("cm2", "cm3"))),
    # loose_step
    ("loose_step", "On cn5, which step number is the one where the threaded plug gets pressed in?", {"pattern": r"\b3\b"}),
    ("loose_step", "cm14: at which step does the part get dunked in oil?", {"pattern": r"\b2\b"}),
    ("loose_step", "In the relief valve with the lock nut, which step number puts the retaining ring in?", {"pattern": r"\b4\b"}),
    ("loose_step", "On cm19, which step number is the actual heat shrinking, where the equipment is preheated?", {"pattern": r"\b18\b"}),
    ("loose_step", "cn10 - which step is it where they torque the valve core down?", {"pattern": r"\b8\b"}),
    ("loose_step", "cm16: what step number is the one where the stripped wires get tinned?", {"pattern": r"\b18\b"}),
    # part_ref
    ("part_ref", "What is p165 for?", {"all": ["retaining ring"], "pattern": r"\bcn9\b"}),
    ("part_ref", "How many of p157 go into relief valve cn10?", {"pattern": r"\b(2|two)\b"}),
    ("part_ref", "What kind of part is p181?", {"all": ["steel ball"]}),
    ("part_ref", "how many p12 go into cm13?", {"pattern": r"\b(12|twelve)\b"}),
    ("part_ref", "p83 - what is that and where is it used?", {"all": ["electronic oil"], "pattern": r"\bcm14\b"}),
    # refuse
    ("refuse", "What torque value is specified when tightening check valve cn1?", R),
    ("refuse", "Who supplies the O-rings for cn2?", R),
    ("refuse", "What does connector cm6 cost to build?", R),
    ("refuse", "What test voltage is used in the withstand voltage test on cm13?", R),
    ("refuse", "Which shift assembles the cm8 connectors?", R),
    ("refuse", "What material is the valve housing of cn11 made of?", R),
    ("refuse", "How many cn17 check valves does the line build per day?", R),
    ("refuse", "What's the reject rate at the continuity test on cm18?", R),
]

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps({"category": c, "question": q, "expect": e}) + "\n" for c, q, e in Q))
print(len(Q), "questions")
