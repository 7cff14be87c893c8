"""Write questions.jsonl for the held-out set blind473 (written blind, from docs/prv1.md and `kb show prv1`).

prv1 (pressure reducing valve), 12 ops, op codes 10-120, 1135 s in total. Precedence as stored:
10 -> 20; 80 -> 90; (90, 100) -> 110 -> 120 -> 30; (30, 40) -> 50 -> 60 and 70.
Starts (no predecessor): 10, 40, 80, 100. Ends (nothing after): 20, 60, 70.
"""
import json
from pathlib import Path

OP = {
    10: "Install seat O-ring", 20: "Press-fit valve seat", 30: "Install diaphragm", 40: "Install spring seat",
    50: "Install spring assembly", 60: "Pre-tighten bonnet", 70: "Apply torque", 80: "Install stem O-ring",
    90: "Insert valve stem", 100: "Press-fit guide bushing", 110: "Install stem assembly", 120: "Tighten lock nut",
}
ALL_PARTS = [f"p{n}" for n in range(201, 213)]
TOOLS = ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]
PRV1 = r"\bprv1\b"


def ops(*codes):
    return [OP[c] for c in codes]


def others(*codes):
    return [OP[c] for c in OP if c not in codes]


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "You're starting on the pressure reducing valve today. Looking at the prv1 sheet, "
  "which operation is the very first one listed?", all=ops(10))
q("first_last", "Before you pick anything up on prv1, tell me: what op sits at the top of the routing?", all=ops(10))
q("first_last", "The prv1 table has twelve rows. What's the operation on the bottom row?", all=ops(120))
q("first_last", "If you just read the prv1 instruction top to bottom, what is the last operation you'd come to?",
  all=ops(120))
q("first_last", "On prv1 a few ops don't wait on anything. Which operations could an operator start on "
  "straight away, with nothing that has to be done first?", all=ops(10, 40, 80, 100),
  none=ops(20, 30, 50, 60, 70, 90, 110, 120))
q("first_last", "Which prv1 operations are dead ends in the precedence, i.e. no other operation is listed "
  "as coming after them?", all=ops(20, 60, 70), none=ops(10, 40, 80, 100, 110, 120))

# product_tools (5)
q("product_tools", "I'm setting up a bench for prv1 and want every tool on it before we start. "
  "Which tools does the job use?", all=TOOLS)
q("product_tools", "What tooling do we need, all of it, to build the pressure reducing valve?", all=TOOLS)
q("product_tools", "Quick check before I book the press: does prv1 use a pressing tool anywhere?", yes=True)
q("product_tools", "Someone left a soldering iron on the prv1 bench. Is a soldering iron one of the tools "
  "that prv1 calls for?", yes=False)
q("product_tools", "The O-ring tool on prv1 - is it needed for more than one operation?", yes=True)

# product_parts (4)
q("product_parts", "Stores wants the complete parts list for prv1. Give me every part number that goes into it.",
  ids=ALL_PARTS)
q("product_parts", "What do I need to kit up to assemble one pressure reducing valve? All the parts, please.",
  ids=ALL_PARTS)
q("product_parts", "There are two O-rings on prv1 and people mix them up. Which part numbers are the O-rings?",
  ids=["p201", "p208"])
q("product_parts", "Thinking just of ops 30 through 70 on prv1, which parts are used in that stretch?",
  ids=["p204", "p205", "p206", "p207"])

# before_after (7)
q("before_after", "On prv1 the diaphragm doesn't go on until something else is done. Which operation "
  "has to come immediately before Install diaphragm?", all=ops(120), none=ops(20, 10, 40))
q("before_after", "Once the valve stem has been pushed into the valve core on prv1, what's the very next "
  "operation that waits on it?", all=ops(110), none=ops(120, 30, 50))
q("before_after", "Before the spring assembly can go in on prv1, what all has to be finished - "
  "direct predecessors and everything further back?", all=ops(30, 40, 120, 110, 90, 100, 80),
  none=ops(10, 20, 60, 70))
q("before_after", "After the guide bushing is pressed into the body on prv1, which operations depend on it, "
  "directly or down the line?", all=ops(110, 120, 30, 50, 60, 70), none=ops(10, 20, 40, 80, 90))
q("before_after", "On prv1, does the O-ring on the valve stem have to be fitted before the diaphragm is installed?",
  yes=True)
q("before_after", "Does the prv1 sheet require the valve seat to be press-fitted before the bonnet gets "
  "pre-tightened?", yes=False)
q("before_after", "What's the operation that must be done right before the lock nut gets tightened on prv1?",
  all=ops(110), none=ops(100, 90, 80))

# times (7)
q("times", "Add up all twelve ops on prv1: how much assembly time is in one valve?",
  pattern=r"\b1135\b|\b18\s*min\w*\s*(and\s*)?55\b|\b18[.,]9\d*\s*min")
q("times", "How long does it take on prv1 to put the valve stem into the valve core?",
  pattern=r"\b138\b|\b2\s*min\w*\s*(and\s*)?18\b")
q("times", "What time is allowed for op 110 on prv1?", pattern=r"\b147\b|\b2\s*min\w*\s*(and\s*)?27\b")
q("times", "How many seconds does the fourth operation on prv1 take?", pattern=r"\b94\b")
q("times", "Which single operation on prv1 takes the longest, and how long is it?", all=ops(110),
  pattern=r"\b147\b|\b2\s*min\w*\s*(and\s*)?27\b")
q("times", "What's the quickest op on the prv1 sheet, and its time?", all=ops(120), pattern=r"\b58\b")
q("times", "Op 10 and op 20 on prv1 are done by the same person. How long do the two take together?",
  pattern=r"\b206\b|\b3\s*min\w*\s*(and\s*)?26\b")

# counts (6)
q("counts", "How many operations are there on the prv1 sheet in total?", pattern=r"\b12\b|\btwelve\b")
q("counts", "Counting each part number once, how many different parts does prv1 have?",
  pattern=r"\b12\b|\btwelve\b")
q("counts", "How many distinct tools are needed for the pressure reducing valve?", pattern=r"\b4\b|\bfour\b")
q("counts", "On prv1, in how many operations do we pick up the general tool?", pattern=r"\b5\b|\bfive\b")
q("counts", "How many prv1 operations use the thread tightening tool?", pattern=r"\b3\b|\bthree\b")
q("counts", "How many press-fit operations does prv1 have?", pattern=r"\b2\b|\btwo\b")

# products_using (6)
q("products_using", "Which of our products need the O-ring tool?", pattern=PRV1)
q("products_using", "The thread tightening tool is going out for calibration. Which product will that hold up?",
  pattern=PRV1)
q("products_using", "Which product is part p211 built into?", pattern=PRV1)
q("products_using", "We're short on p204. What product uses it?", pattern=PRV1)
q("products_using", "Which products have a lock nut in them?", pattern=PRV1)
q("products_using", "Is there any product that needs the pressing tool? Which one?", pattern=PRV1)

# loose_step (6)
q("loose_step", "On prv1 there's the bit where the little O-ring goes onto the stem. Which operation is that?",
  pattern=r"Install stem O-ring|\bop\s*80\b")
q("loose_step", "When we drop the diaphragm on, bead side up, how long does prv1 allow for it?", pattern=r"\b71\b")
q("loose_step", "On the pressure reducing valve, for the step where the seat gets pushed down into the body until it bottoms out, "
  "which tool do I use?", all=["pressing tool"])
q("loose_step", "The part of prv1 where the stem gets pushed into the core - which parts are involved there?",
  ids=["p209", "p210"])
q("loose_step", "The final torque-up of the bonnet on prv1: which operation is listed as having to be done "
  "just before it?", all=ops(50), none=ops(60, 30, 40))
q("loose_step", "Where the spring seat gets sat on top of the spring on prv1 - what part numbers does that use?",
  ids=["p205", "p206"])

# part_ref (5)
q("part_ref", "What is p211 for?", all=["guide bushing"])
q("part_ref", "How many of p212 go on each prv1?", pattern=r"\b(1|one)\b")
q("part_ref", "Which operation uses p204?", all=ops(30))
q("part_ref", "p203 turns up on the sheet more than once. In which operations is it used?", all=ops(20, 100, 110))
q("part_ref", "Part p209 shows up in which prv1 steps?", all=ops(80, 90), none=ops(110, 120))

# refuse (8) - no part ID in these
q("refuse", "What torque value does the bonnet have to be tightened to on the pressure reducing valve?", refuse=True)
q("refuse", "Who supplies the diaphragm for the pressure reducing valve?", refuse=True)
q("refuse", "Which grease do we put on the O-rings before fitting them?", refuse=True)
q("refuse", "What outlet pressure is the pressure reducing valve set to at the end of the line?", refuse=True)
q("refuse", "How long does the leak test on the pressure reducing valve take?", refuse=True)
q("refuse", "What tools does the check valve cv3 need?", refuse=True)
q("refuse", "What does the valve body cost per piece?", refuse=True)
q("refuse", "What material is the guide bushing made of?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(x) + "\n" for x in Q))
print(len(Q), "questions ->", out)
