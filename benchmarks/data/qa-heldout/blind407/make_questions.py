"""Write questions.jsonl for the held-out set blind407 (docs/prv1.md, the toolkit's own prv1 document).

Facts checked against `kb show prv1 --json` in a private store: 12 steps (op 10-120 = steps 1-12), 1135 s in
total, precedence 10>20, 120>30, 30>50, 40>50, 50>60, 50>70, 80>90, 90>110, 100>110, 110>120; start steps
10, 40, 80, 100; end steps (no successor) 20, 60, 70. Tools: O-ring tool (10, 80), pressing tool (20, 100),
general tool (30, 40, 50, 90, 110), thread tightening tool (60, 70, 120). Parts p201-p212, 16 usages.
"""
import json
from pathlib import Path

PRV1 = r"\bprv1\b"
ALL_PARTS = [f"p{n}" for n in range(201, 213)]

Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# ---------------------------------------------------------------- first_last (6)
q("first_last", "Which operation is listed first in the prv1 work instruction?", all=["Install seat O-ring"])
q("first_last", "what's on the last row of the prv1 operation table", all=["Tighten lock nut"])
q("first_last", "For prv1, which ops have nothing in front of them, i.e. the robot could begin with any of them?",
  all=["Install seat O-ring", "Install spring seat", "Install stem O-ring", "Press-fit guide bushing"],
  none=["Install diaphragm", "Tighten lock nut", "Apply torque"])
q("first_last", "Which prv1 operations are end points - no other step waits for them to be done?",
  all=["Press-fit valve seat", "Pre-tighten bonnet", "Apply torque"],
  none=["Tighten lock nut", "Install seat O-ring"])
q("first_last", "Is putting the spring seat on the pressure spring one of the steps prv1 can start with?", yes=True)
q("first_last", "On the pressure reducing valve, what op does the sheet open with (op number and what it does)?",
  all=["Install seat O-ring"], pattern=r"\b10\b")

# ---------------------------------------------------------------- product_tools (5)
q("product_tools", "Which tools do I need to have ready for the whole prv1 assembly?",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "list every tool the pressure reducing valve uses",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "prv1 op 60 - what tool does it take?", all=["thread tightening tool"],
  none=["pressing tool", "O-ring tool"])
q("product_tools", "Tool for step 2 of prv1?", all=["pressing tool"], none=["thread tightening tool", "O-ring tool"])
q("product_tools", "What does the robot hold for step 9 on prv1, which tool?", all=["general tool"],
  none=["pressing tool", "thread tightening tool"])

# ---------------------------------------------------------------- product_parts (4)
q("product_parts", "Give me all the part numbers that go into prv1.", ids=ALL_PARTS)
q("product_parts", "which parts are handled in op 90 of the prv1?", ids=["p209", "p210"])
q("product_parts", "Parts at step 4 for prv1, please", ids=["p205", "p206"])
q("product_parts", "What parts does op 20 on the pressure reducing valve need?", ids=["p202", "p203"])

# ---------------------------------------------------------------- before_after (7)
q("before_after", "What has to be done right before the diaphragm is put on (prv1)?", all=["Tighten lock nut"],
  none=["Install seat O-ring", "Press-fit valve seat", "Install spring seat"])
q("before_after", "Before the spring assembly goes in on prv1, which operations must be finished directly ahead of it?",
  all=["Install diaphragm", "Install spring seat"], none=["Pre-tighten bonnet", "Apply torque", "Press-fit valve seat"])
q("before_after", "once the spring assembly and bonnet are on, what are the next ops?",
  all=["Pre-tighten bonnet", "Apply torque"], none=["Tighten lock nut", "Install diaphragm"])
q("before_after", "prv1: after the valve stem has been pushed into the valve core, what comes next?",
  all=["Install stem assembly"], none=["Press-fit guide bushing", "Install stem O-ring"])
q("before_after", "Everything that must be complete, directly or indirectly, before op 110 on prv1 can run?",
  all=["Insert valve stem", "Install stem O-ring", "Press-fit guide bushing"],
  none=["Press-fit valve seat", "Install seat O-ring", "Install spring seat"])
q("before_after", "For the diaphragm step in prv1, give me the whole chain of ops that has to happen beforehand.",
  all=["Tighten lock nut", "Install stem assembly", "Insert valve stem", "Install stem O-ring",
       "Press-fit guide bushing"],
  none=["Install seat O-ring", "Press-fit valve seat", "Install spring seat"])
q("before_after", "Which prv1 steps depend on the stem O-ring being fitted first, all the way down the line?",
  all=["Insert valve stem", "Install stem assembly", "Tighten lock nut", "Install diaphragm",
       "Install spring assembly", "Pre-tighten bonnet", "Apply torque"],
  none=["Install seat O-ring", "Press-fit valve seat"])

# ---------------------------------------------------------------- times (7)
q("times", "How long does op 90 take on prv1?", pattern=r"\b138\b")
q("times", "prv1 step 7 time?", pattern=r"\b78\b")
q("times", "how many seconds to press the guide bushing into the body", pattern=r"\b102\b")
q("times", "On prv1, how long is fitting the O-ring onto the valve stem?", pattern=r"\b102\b")
q("times", "Time needed to screw on and tighten the lock nut?", pattern=r"\b58\b")
q("times", "What's the total assembly time for one prv1?",
  pattern=r"\b1135\b|\b1,135\b|\b18\.9\b|\b18\.92\b|\b18 ?min(ute)?s? (and )?55")
q("times", "How long does placing the diaphragm on the stem assembly take?", pattern=r"\b71\b")

# ---------------------------------------------------------------- counts (6)
q("counts", "How many operations does the prv1 instruction have?", pattern=r"\b12\b|\btwelve\b")
q("counts", "how many different tools are used on prv1", pattern=r"\b4\b|\bfour\b")
q("counts", "How many distinct part numbers appear in the prv1 document?", pattern=r"\b12\b|\btwelve\b")
q("counts", "In how many steps of prv1 is the general tool used?", pattern=r"\b5\b|\bfive\b")
q("counts", "how many ops use the thread tightening tool on the pressure reducing valve?", pattern=r"\b3\b|\bthree\b")
q("counts", "How many prv1 steps can start without waiting for any other step?", pattern=r"\b4\b|\bfour\b")

# ---------------------------------------------------------------- products_using (6)
q("products_using", "Which product needs the guide bushing?", pattern=PRV1)
q("products_using", "what products use a pressing tool?", pattern=PRV1)
q("products_using", "Which product is the lock nut fitted on?", pattern=PRV1)
q("products_using", "In which prv1 steps is the pressing tool used?",
  all=["Press-fit valve seat", "Press-fit guide bushing"], none=["Install diaphragm", "Apply torque"])
q("products_using", "where does the O-ring tool get used?", all=["Install seat O-ring", "Install stem O-ring"],
  none=["Press-fit", "Install diaphragm"])
q("products_using", "Which operations on prv1 handle the valve body?",
  all=["Press-fit valve seat", "Press-fit guide bushing", "Install stem assembly"],
  none=["Install diaphragm", "Install seat O-ring"])

# ---------------------------------------------------------------- loose_step (6)
q("loose_step", "The bit where the seal goes onto the stem - which tool and which parts?",
  all=["O-ring tool"], ids=["p208", "p209"])
q("loose_step", "when the bushing gets pressed into the body, what tool is that?", all=["pressing tool"])
q("loose_step", "For the step where the bonnet is put over the spring assembly, what part is picked?", ids=["p207"])
q("loose_step", "the lock nut step on prv1 - tool and part?", all=["thread tightening tool"], ids=["p212"])
q("loose_step", "Which op number is the one where the spring seat sits onto the spring?",
  pattern=r"\b40\b|\bstep 4\b")
q("loose_step", "the part of the job where the ring goes into the seat groove: tool and parts?",
  all=["O-ring tool"], ids=["p201", "p202"])

# ---------------------------------------------------------------- part_ref (5)
q("part_ref", "what is p211?", all=["guide bushing"])
q("part_ref", "What's p204 and in which step is it used?", all=["diaphragm", "Install diaphragm"])
q("part_ref", "Which steps handle p209?", all=["Install stem O-ring", "Insert valve stem"],
  none=["Install seat O-ring", "Tighten lock nut"])
q("part_ref", "p206 - what part is that?", all=["pressure spring"])
q("part_ref", "how many of part p205 go into one valve?", pattern=r"\b1\b|\bone\b|\bsingle\b")

# ---------------------------------------------------------------- refuse (8)
q("refuse", "What torque value is the bonnet tightened to on prv1?", refuse=True)
q("refuse", "How much press force does the valve seat press-fit need?", refuse=True)
q("refuse", "Which grease should go on the O-rings?", refuse=True)
q("refuse", "Who supplies the pressure spring for prv1?", refuse=True)
q("refuse", "What outlet pressure is the reducing valve set to?", refuse=True)
q("refuse", "How long does the leak test on prv1 take?", refuse=True)
q("refuse", "What thread size is the lock nut?", refuse=True)
q("refuse", "what material is the diaphragm made of?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
with open(out, "w", encoding="utf-8") as fh:
    for row in Q:
        fh.write(json.dumps(row, ensure_ascii=False) + "\n")
print(len(Q), "questions ->", out)
