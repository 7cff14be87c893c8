"""Write questions.jsonl for the blind55 held-out set (written blind; see README.md)."""
import json
from pathlib import Path


def both(*names):
    """A pattern that needs every product name as a whole word, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{n}\b)" for n in names)


Q = [
    # first_last (connectors: document order, stored as a chain)
    ("first_last", "what do you do first when building cn3?", {"all": ["steel ball"]}),
    ("first_last", "On the cn10 relief valve, which operation finishes the job?", {"all": ["set screw"]}),
    ("first_last", "cn6 - where does the assembly start?", {"all": ["valve core"]}),
    ("first_last", "What's the very last thing done on check valve 18?", {"all": ["Apply torque"]}),
    ("first_last", "which step closes out cn14", {"all": ["Install pin"], "none": ["steel ball"]}),
    ("first_last", "For the cn5 check valve, what's the final operation?", {"all": ["O-ring"]}),
    # product_tools
    ("product_tools", "What tools do I need on the bench for prv1?",
     {"all": ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]}),
    ("product_tools", "list the tooling for check valve cn12",
     {"all": ["O-ring tool", "general tool", "thread tool"], "none": ["pressing tool", "thread tightening"]}),
    ("product_tools", "Which tools does the cn10 relief valve call for?",
     {"all": ["O-ring installation tool", "pressing tool", "general tool", "thread tightening tool"]}),
    ("product_tools", "what equipment is used to put cn14 together",
     {"all": ["general tool", "pressing tool"], "none": ["thread", "O-ring"]}),
    ("product_tools", "Tools for cn5?",
     {"all": ["general tool", "pressing tool", "O-ring installation tool"], "none": ["thread"]}),
    # product_parts
    ("product_parts", "Give me the full parts list for cn3.", {"ids": ["p105", "p103", "p91", "p107", "p11"]}),
    ("product_parts", "what parts go into the pressure reducing valve prv1?",
     {"ids": ["p201", "p202", "p203", "p204", "p205", "p206", "p207", "p208", "p209", "p210", "p211", "p212"]}),
    ("product_parts", "Which components make up check valve 18?", {"ids": ["p94", "p148", "p92", "p95", "p100", "p146"]}),
    ("product_parts", "cn5 bill of materials please", {"ids": ["p118", "p122", "p116", "p120", "p178"]}),
    # before_after (prv1: the table's After column; connectors: document order as stored)
    ("before_after", "On prv1, what has to be finished right before the diaphragm goes on?",
     {"all": ["lock nut"], "none": ["Install spring seat", "Press-fit valve seat"]}),
    ("before_after", "What must happen immediately before the bonnet is pre-tightened on prv1?",
     {"all": ["spring assembly"], "none": ["Apply torque", "Install diaphragm"]}),
    ("before_after", "Everything that has to be done, directly or indirectly, before the lock nut gets tightened on prv1?",
     {"all": ["Install stem O-ring", "Insert valve stem", "Press-fit guide bushing", "Install stem assembly"],
      "none": ["Install seat O-ring", "Install spring seat", "Install diaphragm"]}),
    ("before_after", "prv1: once the spring assembly is on, what can be done next?",
     {"all": ["Pre-tighten bonnet", "Apply torque"], "none": ["Install diaphragm", "Tighten lock nut"]}),
    ("before_after", "what's the prerequisite for pressing the valve seat into the body on prv1",
     {"all": ["seat O-ring"], "none": ["stem O-ring", "guide bushing"]}),
    ("before_after", "In cn4, which step comes straight after the spring is put in?",
     {"all": ["valve seat"], "none": ["Apply torque", "Install O-ring"]}),
    ("before_after", "cn18: what's done just before the conical valve core goes in?",
     {"all": ["O-ring"], "none": ["Install plug", "Apply torque"]}),
    # times (prv1 only; seconds as stored)
    ("times", "How long does inserting the valve stem take on prv1?", {"pattern": r"\b138\b"}),
    ("times", "what's the time for op 110 on the pressure reducing valve?", {"pattern": r"\b147\b"}),
    ("times", "Total assembly time for prv1?", {"pattern": r"\b1135\b|\b18\.9\b"}),
    ("times", "how many seconds to tighten the lock nut on prv1", {"pattern": r"\b58\b"}),
    ("times", "prv1 - time to fit the O-ring on the valve seat?", {"pattern": r"\b124\b"}),
    ("times", "How long is the bonnet pre-tightening on prv1?", {"pattern": r"\b67\b"}),
    ("times", "time needed for the diaphragm step on prv1", {"pattern": r"\b71\b"}),
    # counts
    ("counts", "How many operations does prv1 have?", {"pattern": r"\b12\b|twelve"}),
    ("counts", "number of steps for cn10?", {"pattern": r"\b12\b|twelve"}),
    ("counts", "How many O-rings get fitted on the relief valve cn9?", {"pattern": r"\b3\b|three"}),
    ("counts", "how many set screws go into cn10", {"pattern": r"\b2\b|two"}),
    ("counts", "How many different tools does prv1 use?", {"pattern": r"\b4\b|four"}),
    ("counts", "cn14 is how many steps?", {"pattern": r"\b4\b|four"}),
    # products_using (whole-word product names)
    ("products_using", "Which valves use a conical spring?", {"pattern": both("cn5", "cn6", "cn7", "cn8", "cn10")}),
    ("products_using", "which products need the thread tool?", {"pattern": r"\bcn12\b"}),
    ("products_using", "What valves have a retaining ring in them?", {"pattern": r"\bcn9\b"}),
    ("products_using", "Where is plug p110 used?", {"pattern": both("cn2", "cn17")}),
    ("products_using", "Which product takes a diaphragm?", {"pattern": r"\bprv1\b"}),
    ("products_using", "which valves use O-ring p172?", {"pattern": both("cn2", "cn16", "cn17")}),
    # loose_step
    ("loose_step", "On prv1, which op is the one where the guide bushing gets pressed into the body?",
     {"pattern": r"\b100\b|\bstep 10\b", "all": ["guide bushing"]}),
    ("loose_step", "cn10: at what step do the two set screws go into the sides of the plug?", {"pattern": r"\b12\b"}),
    ("loose_step", "when does the lock nut get put on the cn9 relief valve, which step?", {"pattern": r"\b10\b"}),
    ("loose_step", "Which step on cn10 is where the pin goes through the side hole of the connecting rod?",
     {"pattern": r"\b10\b"}),
    ("loose_step", "cn5 - which step is the one where the threaded plug is pressed in on the tooling?",
     {"pattern": r"\b3\b"}),
    ("loose_step", "In cn3, what step is it where the ball drops into the seat's inner hole?", {"pattern": r"\b1\b"}),
    # part_ref
    ("part_ref", "what is p211 for?", {"all": ["guide bushing"]}),
    ("part_ref", "What's part p165?", {"all": ["retaining ring"]}),
    ("part_ref", "how many of part p157 does cn10 need", {"pattern": r"\b2\b|two"}),
    ("part_ref", "p144 - what is it?", {"all": ["connecting rod"]}),
    ("part_ref", "what kind of part is p122", {"all": ["conical spring"]}),
    # refuse (the documents do not say; no part ID in the question)
    ("refuse", "How long does it take to build check valve cn3?", {"refuse": True}),
    ("refuse", "What's the time for the apply torque step on cn1?", {"refuse": True}),
    ("refuse", "What torque is the bonnet tightened to on prv1, in N-m?", {"refuse": True}),
    ("refuse", "Who supplies the diaphragm for prv1?", {"refuse": True}),
    ("refuse", "what's the cycle time of relief valve cn9", {"refuse": True}),
    ("refuse", "What spring rate does the spring in cn4 have?", {"refuse": True}),
    ("refuse", "How many operators does the cn10 line need?", {"refuse": True}),
    ("refuse", "which grease goes on the O-rings for cn12?", {"refuse": True}),
]

out = Path(__file__).with_name("questions.jsonl")
with out.open("w") as f:
    for cat, q, e in Q:
        f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
print(len(Q), "questions ->", out)
