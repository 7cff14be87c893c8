"""Write questions.jsonl for held-out set blind586 (document: docs/prv1.md, product prv1).

Every expectation follows docs/prv1.md as `kb show prv1 --json` stores it (times in seconds).
Run: python make_questions.py
"""
import json
from pathlib import Path

# step names as stored
S10, S20, S30, S40 = "Install seat O-ring", "Press-fit valve seat", "Install diaphragm", "Install spring seat"
S50, S60, S70, S80 = "Install spring assembly", "Pre-tighten bonnet", "Apply torque", "Install stem O-ring"
S90, S100, S110, S120 = "Insert valve stem", "Press-fit guide bushing", "Install stem assembly", "Tighten lock nut"
ALL_PARTS = [f"p{n}" for n in range(201, 213)]
TOOLS = ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]
PRV1 = r"\bprv1\b"

Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# ---------------------------------------------------------------- first_last (6)
q("first_last", "Hi, I've got a new starter on the pressure reducing valve bench. Going by the work instruction "
  "for prv1, which operation is listed first?", all=[S10])
q("first_last", "Technician on prv1 is reading the instruction for the first time and wants to know what the opening "
  "operation on the sheet is.", all=[S10])
q("first_last", "Quick one from the valve line: on the prv1 routing, what is the very last row in the table, the "
  "one with the highest op number?", all=[S120])
q("first_last", "The cell lead is planning parallel work on prv1 and asked me which operations have nothing listed "
  "in their After column, so they could be started straight away.", all=[S10, S40, S80, S100],
  none=[S20, S30, S50, S110, S120])
q("first_last", "For prv1 the supervisor says some operations are dead ends: no other operation names them as a "
  "predecessor. Which ones are those?", all=[S20, S60, S70], none=[S120, S110, S30, S50])
q("first_last", "A caller asked whether fitting the O-ring into the valve seat groove is the first operation listed in "
  "the prv1 instruction. Is it?", yes=True)

# ---------------------------------------------------------------- product_tools (5)
q("product_tools", "We're kitting a new workstation for the pressure reducing valve prv1. What tools does it need "
  "for the whole assembly?", all=TOOLS)
q("product_tools", "Someone setting up for the pressure reducing valve asked me to list every tool the job calls "
  "for, start to finish.", all=TOOLS)
q("product_tools", "Tech asks: across all of prv1, which tool gets used in the most operations?",
  all=["general tool"])
q("product_tools", "One of the fitters wants to know if he'll need a soldering iron at any point while building "
  "the prv1.", yes=False)
q("product_tools", "Does the prv1 assembly need a pressing tool anywhere? The guy on the phone isn't sure if the "
  "press has to be booked.", yes=True)

# ---------------------------------------------------------------- product_parts (4)
q("product_parts", "Stores are picking a kit for one prv1 - could you give me every part number that goes into it?",
  ids=ALL_PARTS)
q("product_parts", "Planner asked for the full list of parts, with their numbers, for the pressure reducing valve.",
  ids=ALL_PARTS)
q("product_parts", "The stores clerk wants the part numbers of the O-rings used on prv1, both of them if there "
  "are two.", ids=["p201", "p208"])
q("product_parts", "Which parts of prv1 turn up in more than one operation? The technician wants to stage them "
  "where several steps can reach them.", ids=["p202", "p203", "p209"])

# ---------------------------------------------------------------- before_after (7)
q("before_after", "An operator on prv1 is about to do op 110, install the stem assembly. He asked what has to be "
  "finished immediately before it.", all=[S90, S100], none=[S80, S120, S30, S10])
q("before_after", "For prv1, the team wants to fit the diaphragm. What are all the operations that must be done "
  "before that, including the indirect ones further back?",
  all=[S120, S110, S90, S100, S80], none=[S10, S20, S40, S50, S60, S70])
q("before_after", "Once the spring assembly is in on prv1 (op 50), which operations can come straight after it?",
  all=[S60, S70], none=[S120, S30, S110])
q("before_after", "A tech asked me whether the lock nut has to be tightened before the diaphragm goes on, on the "
  "prv1. Does it?", yes=True)
q("before_after", "Question from the floor: on prv1, does installing the spring seat have to happen before the "
  "guide bushing is pressed in?", yes=False)
q("before_after", "The fitter has just put the O-ring on the valve stem for prv1. She'd like to know everything "
  "that depends on that, directly or further down the line.",
  all=[S90, S110, S120, S30, S50, S60, S70], none=[S10, S20, S40, S100])
q("before_after", "On prv1, what is the one operation the lock nut tightening waits for directly?",
  all=[S110], none=[S100, S90, S80])

# ---------------------------------------------------------------- times (7)
q("times", "Line balancing asked how long one prv1 takes if you add up every operation's time.",
  pattern=r"\b1[,.]?135\b|18\s*min\w*\W*(and\s*)?55\s*s")
q("times", "How many seconds is op 90 on the prv1? The tech is checking his stopwatch against it.",
  pattern=r"\b138\b|2\s*min\w*\W*(and\s*)?18\s*s")
q("times", "Someone asked what the standard time is for the seventh step of the prv1 instruction.",
  pattern=r"\b78\b")
q("times", "What time is allowed for pressing the guide bushing into the body on prv1?",
  pattern=r"\b102\b|1\s*min\w*\W*(and\s*)?42\s*s")
q("times", "The supervisor wants to know which single operation on prv1 takes longest, and how long it is.",
  all=[S110], pattern=r"\b147\b|2\s*min\w*\W*(and\s*)?27\s*s")
q("times", "If one person does both O-ring jobs on prv1, the seat one and the stem one, how much time is that "
  "together?", pattern=r"\b226\b|3\s*min\w*\W*(and\s*)?46\s*s")
q("times", "Caller wants the time for running the lock nut down and tightening it on the prv1.",
  pattern=r"\b58\b")

# ---------------------------------------------------------------- counts (6)
q("counts", "I'm filling in a capacity sheet for prv1: how many operations are there in its work instruction altogether?", pattern=r"\b12\b|\btwelve\b")
q("counts", "A planner asked how many different parts the pressure reducing valve prv1 is built from.",
  pattern=r"\b12\b|\btwelve\b")
q("counts", "A new bench is being fitted out; the tech asked how many distinct tools someone needs to build the prv1.", pattern=r"\b4\b|\bfour\b")
q("counts", "In how many prv1 operations is the general tool used? Trying to work out if one is enough.",
  pattern=r"\b5\b|\bfive\b")
q("counts", "The tech wants to know how many O-rings go into one prv1 in total.", pattern=r"\b2\b|\btwo\b")
q("counts", "We only have one thread tightening tool on that line. How many of the prv1 steps are done with it?", pattern=r"\b3\b|\bthree\b")

# ---------------------------------------------------------------- products_using (6)
q("products_using", "Which of our products use the O-ring tool? Maintenance is about to take it away for repair.",
  pattern=PRV1)
q("products_using", "Before we lend out the pressing tool, which products would be affected?", pattern=PRV1)
q("products_using", "The thread tightening tool on bench 3 has a cracked bit. Which product is it needed for?", pattern=PRV1)
q("products_using", "Purchasing is asking what product the guide bushing goes into.", pattern=PRV1)
q("products_using", "A supplier flagged a batch of diaphragms. Which of our products use a diaphragm?", pattern=PRV1)
q("products_using", "Which products need the pressure spring? Stores want to know where to send the stock.",
  pattern=PRV1)

# ---------------------------------------------------------------- loose_step (6)
q("loose_step", "On the prv1, for the bit where the lock nut gets screwed down onto the stem, which tool does the "
  "technician use?", all=["thread tightening tool"])
q("loose_step", "There's a step on prv1 where the spring seat gets sat on top of the spring. What part numbers "
  "are involved there?", ids=["p205", "p206"])
q("loose_step", "Our tech wants the time for the step where the bonnet is only snugged up, before it gets its "
  "final torque, on prv1.", pattern=r"\b67\b")
q("loose_step", "When they push the stem into the valve core on the prv1, which parts is that step working with? "
  "Numbers please.", ids=["p209", "p210"])
q("loose_step", "New operator on prv1 asked me what tool he uses where the valve seat gets pushed down into the body.",
  all=["pressing tool"])
q("loose_step", "For the prv1 job where the diaphragm is laid on with the bead facing up, what's the part number?",
  ids=["p204"])

# ---------------------------------------------------------------- part_ref (5)
q("part_ref", "The tech found a bag labelled p211 at the valve bench. What is that part?", all=["guide bushing"])
q("part_ref", "Stores are counting out kits and asked how many of part p204 go into one prv1.", pattern=r"\b1\b|\bone\b|\bsingle\b")
q("part_ref", "In which operations is p203 handled? The technician says it keeps coming up.",
  all=[S20, S100, S110])
q("part_ref", "Somebody asked what p208 is for on the pressure reducing valve.", all=["O-ring", "stem"])
q("part_ref", "The fitter wants to know which steps use p209.", all=[S80, S90])

# ---------------------------------------------------------------- refuse (8)
q("refuse", "For the torquing step on prv1, what torque value in newton metres should the bonnet be tightened to?",
  refuse=True)
q("refuse", "How much force does the press need to seat the valve seat in the body on prv1?", refuse=True)
q("refuse", "The customer asks what material the prv1 diaphragm is made of.", refuse=True)
q("refuse", "Purchasing is reordering. Who is the supplier of the O-rings for the pressure reducing valve?", refuse=True)
q("refuse", "Which grease should the O-rings be lubricated with before fitting on prv1?", refuse=True)
q("refuse", "What does one finished prv1 cost us to build, in euros?", refuse=True)
q("refuse", "Quality are scheduling tests: how long is the leak test on the prv1 supposed to take?", refuse=True)
q("refuse", "A technician asked how many steps the safety relief valve srv4 has.", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(r, ensure_ascii=False) + "\n" for r in Q), encoding="utf-8")
from collections import Counter
print(len(Q), dict(Counter(r["category"] for r in Q)))
