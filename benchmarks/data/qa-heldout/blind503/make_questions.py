"""Write questions.jsonl for the held-out set blind503 (one product: prv1, docs/prv1.md = kb/prv1.md).

Facts as `kb show prv1 --json` stores them (index: op code, operation, seconds, predecessors):
 1 op 10  Install seat O-ring      124  -        O-ring tool             p201, p202(base)
 2 op 20  Press-fit valve seat      82  10       pressing tool           p203(base), p202
 3 op 30  Install diaphragm         71  120      general tool            p204
 4 op 40  Install spring seat       94  -        general tool            p206(base), p205
 5 op 50  Install spring assembly   72  30, 40   general tool            p207
 6 op 60  Pre-tighten bonnet        67  50       thread tightening tool  -
 7 op 70  Apply torque              78  50       thread tightening tool  -
 8 op 80  Install stem O-ring      102  -        O-ring tool             p208, p209(base)
 9 op 90  Insert valve stem        138  80       general tool            p210(base), p209
10 op 100 Press-fit guide bushing  102  -        pressing tool           p203(base), p211
11 op 110 Install stem assembly    147  90, 100  general tool            p203(base)
12 op 120 Tighten lock nut          58  110      thread tightening tool  p212
Total 1135 s. The listed order is not a precedence order (op 30 waits for op 120), so "first" is asked as the first
listed step / the steps without predecessors, "last" only as the last listed step or the steps nothing waits for.
"""
import json
from pathlib import Path

OPS = {
    10: "Install seat O-ring", 20: "Press-fit valve seat", 30: "Install diaphragm", 40: "Install spring seat",
    50: "Install spring assembly", 60: "Pre-tighten bonnet", 70: "Apply torque", 80: "Install stem O-ring",
    90: "Insert valve stem", 100: "Press-fit guide bushing", 110: "Install stem assembly", 120: "Tighten lock nut",
}
TOOLS = ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]
ALL_PARTS = [f"p{n}" for n in range(201, 213)]


def ops(*codes):
    return [OPS[c] for c in codes]


def others(*codes):
    return [OPS[c] for c in OPS if c not in codes]


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "Which operation is the first one listed on the prv1 work instruction?", all=ops(10))
q("first_last", "prv1 routing - what's the opening op in the table?", all=ops(10))
q("first_last", "On the pressure reducing valve sheet, what's the last operation in the list?", all=ops(120))
q("first_last", "For prv1, which operations have no predecessor at all, so an operator could start on them straight away?",
  all=ops(10, 40, 80, 100), none=ops(20, 30, 50, 60, 70, 90, 110, 120))
q("first_last", "Which prv1 steps are end points - nothing else in the process waits for them?",
  all=ops(20, 60, 70), none=ops(10, 30, 40, 80, 90, 100, 110, 120))
q("first_last", "Is installing the seat O-ring the first operation listed for prv1?", yes=True)

# product_tools (5)
q("product_tools", "What tools do I have to put at the line to build prv1?", all=TOOLS)
q("product_tools", "Give me the full tool list for the pressure reducing valve.", all=TOOLS)
q("product_tools", "prv1 op 70 - which tool?", all=["thread tightening tool"],
  none=["pressing tool", "O-ring tool", "general tool"])
q("product_tools", "What does the operator use to put the diaphragm in on prv1?", all=["general tool"],
  none=["pressing tool", "O-ring tool", "thread tightening tool"])
q("product_tools", "Is the pressing tool needed for op 100 of prv1?", yes=True)

# product_parts (4)
q("product_parts", "Which part numbers go into one prv1?", ids=ALL_PARTS)
q("product_parts", "I'm kitting for the pressure reducing valve - list every part it needs.", ids=ALL_PARTS)
q("product_parts", "What parts are handled in the two O-ring operations of prv1?", ids=["p201", "p202", "p208", "p209"])
q("product_parts", "Which parts do the press-fit operations on prv1 use?", ids=["p202", "p203", "p211"])

# before_after (7)
q("before_after", "Which operations does op 50 on prv1 wait for directly?", all=ops(30, 40),
  none=ops(10, 20, 60, 70))
q("before_after", "Before the diaphragm can go in on prv1, what all has to be finished, going all the way back?",
  all=ops(80, 90, 100, 110, 120), none=ops(10, 20, 40, 50, 60, 70))
q("before_after", "What comes right after Install stem assembly on prv1?", all=ops(120), none=ops(10, 20, 40, 80, 100))
q("before_after", "Once the stem O-ring is fitted (op 80), which operations further down depend on it, directly or not?",
  all=ops(90, 110, 120, 30, 50, 60, 70), none=ops(10, 20, 40, 100))
q("before_after", "prv1: can the valve seat be press-fitted before its O-ring is installed?", yes=False)
q("before_after", "Does the lock nut have to be tightened before the diaphragm is installed on prv1?", yes=True)
q("before_after", "Everything that must be complete before op 120 can start on prv1?",
  all=ops(80, 90, 100, 110), none=ops(10, 20, 30, 40, 50, 60, 70))

# times (7)
q("times", "How long does op 90 take on prv1?", pattern=r"\b138\b")
q("times", "Cycle time for pressing the guide bushing into the body?", pattern=r"\b102\b")
q("times", "What's the total assembly time for one prv1?", pattern=r"\b1,?135\b")
q("times", "For prv1, add up the three thread-tightening ops (60, 70 and 120) - how many seconds is that?",
  pattern=r"\b203\b")
q("times", "Stem O-ring plus inserting the valve stem, together - how long on prv1?", pattern=r"\b240\b|\b4 ?min")
q("times", "Which prv1 operation takes the longest, and how long is it?", all=ops(110), pattern=r"\b147\b")
q("times", "prv1 op 40 time in seconds?", pattern=r"\b94\b")

# counts (6)
q("counts", "How many operations are there in the prv1 process?", pattern=r"\b12\b|\btwelve\b")
q("counts", "How many different tools does prv1 need?", pattern=r"\b4\b|\bfour\b")
q("counts", "Count of distinct part numbers in the pressure reducing valve?", pattern=r"\b12\b|\btwelve\b")
q("counts", "In how many prv1 steps is the general tool used?", pattern=r"\b5\b|\bfive\b")
q("counts", "How many ops on prv1 use the thread tightening tool?", pattern=r"\b3\b|\bthree\b")
q("counts", "How many O-rings go into one prv1?", pattern=r"\b2\b|\btwo\b")

# products_using (6)
q("products_using", "Which products need the pressing tool?", pattern=r"\bprv1\b")
q("products_using", "What product uses a diaphragm?", pattern=r"\bprv1\b")
q("products_using", "Which products is the O-ring tool used on?", pattern=r"\bprv1\b")
q("products_using", "Which products call for the thread tightening tool?", pattern=r"\bprv1\b")
q("products_using", "Is there a product that uses a guide bushing? Which one?", pattern=r"\bprv1\b")
q("products_using", "What do we build that has a lock nut in it?", pattern=r"\bprv1\b")

# loose_step (6)
q("loose_step", "prv1: which operation is the one where the O-ring goes into the groove of the seat?", all=ops(10),
  none=ops(80))
q("loose_step", "What tool for the step on prv1 where the bonnet gets snugged down before the final torque?",
  all=["thread tightening tool"], none=["pressing tool", "O-ring tool", "general tool"])
q("loose_step", "How long does it take to push the stem assembly through the guide bushing into the body on prv1?",
  pattern=r"\b147\b")
q("loose_step", "On prv1, what parts are involved when the valve stem goes into the core?", ids=["p209", "p210"])
q("loose_step", "The bit on prv1 where the spring seat sits on the pressure spring - what's its time?", pattern=r"\b94\b")
q("loose_step", "Which prv1 operation torques the bonnet to spec?", all=ops(70))

# part_ref (5)
q("part_ref", "What is p211?", all=["guide bushing"])
q("part_ref", "What's part p206 and where is it used?", all=["pressure spring", OPS[40]])
q("part_ref", "How many of part p212 does one valve take?", pattern=r"\b(1|one)\b")
q("part_ref", "Which operations use p203?", all=ops(20, 100, 110), none=ops(10, 30, 40, 80, 90, 120))
q("part_ref", "In which steps does p209 show up?", all=ops(80, 90), none=ops(10, 20, 100, 110, 120))

# refuse (8) - the document does not say; no part ID in the question
q("refuse", "What torque in Nm is the bonnet tightened to on prv1?", refuse=True)
q("refuse", "Who supplies the diaphragm for the pressure reducing valve?", refuse=True)
q("refuse", "How heavy is the valve body?", refuse=True)
q("refuse", "How long does the leak test take on prv1?", refuse=True)
q("refuse", "What's the first operation on the check valve cv7?", refuse=True)
q("refuse", "Which grease goes on the prv1 O-rings?", refuse=True)
q("refuse", "What outlet pressure is prv1 set to?", refuse=True)
q("refuse", "How many prv1 units does the line turn out per shift?", refuse=True)

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    with open(out, "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    print(f"{len(Q)} questions -> {out}")
