"""Write questions.jsonl for the held-out set blind701 (prv1, the paper's pressure reducing valve).

Every expectation follows docs/prv1.md as `kb show prv1 --json` stores it (times in seconds).
"""
import json
from pathlib import Path

# Operation names as the document (and the KB) spell them, by op code.
OP = {
    10: "Install seat O-ring", 20: "Press-fit valve seat", 30: "Install diaphragm",
    40: "Install spring seat", 50: "Install spring assembly", 60: "Pre-tighten bonnet",
    70: "Apply torque", 80: "Install stem O-ring", 90: "Insert valve stem",
    100: "Press-fit guide bushing", 110: "Install stem assembly", 120: "Tighten lock nut",
}
TOOLS = ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]
ALL_PARTS = [f"p{n}" for n in range(201, 213)]


def ops(*codes):
    return [OP[c] for c in codes]


def others(*codes):
    return [OP[c] for c in OP if c not in codes]


def both(a, b):
    """A pattern matching when both sub-patterns occur anywhere in the answer."""
    return rf"(?s)(?=.*(?:{a}))(?=.*(?:{b}))"


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# ---- first_last (6)
q("first_last", "what's the first op on prv1?", all=["seat O-ring"])
q("first_last", "PRV1 - first thing we do and how long does it take", all=["seat O-ring"], pattern=r"\b124\b")
q("first_last", "last op listed on the prv1 sheet?", all=["lock nut"])
q("first_last", "Which op has the highest number on the pressure reducing valve, and what's done there?",
  pattern=r"\b120\b", all=["lock nut"])
q("first_last", "on prv1 which ops have nothing before them, so we can start any of them straight away",
  all=ops(10, 40, 80, 100))
q("first_last", "which prv1 steps are end points - nothing else has to wait for them?",
  all=ops(20, 60, 70))

# ---- product_tools (5)
q("product_tools", "what tools do I need at the station for prv1", all=TOOLS)
q("product_tools", "Full tool list for the pressure reducing valve please", all=TOOLS)
q("product_tools", "which tools come up in the prv1 routing and how many different ones is that",
  all=TOOLS, pattern=r"\b(4|four)\b")
q("product_tools", "prv1: any tool other than the general tool? list them", all=TOOLS[:2] + TOOLS[3:])
q("product_tools", "What do I have to lay out, tool-wise, before starting a PRV1 build?", all=TOOLS)

# ---- product_parts (4)
q("product_parts", "which parts go into prv1?", ids=ALL_PARTS)
q("product_parts", "give me every part number on the pressure reducing valve", ids=ALL_PARTS)
q("product_parts", "PRV1 parts list - all of them with numbers", ids=ALL_PARTS)
q("product_parts", "what parts do ops 80 through 110 on prv1 use", ids=["p208", "p209", "p210", "p211", "p203"])

# ---- before_after (7)
q("before_after", "prv1 op 50 - what has to be done right before it?", all=ops(30, 40), none=others(30, 40, 50))
q("before_after", "what can follow once the spring assembly is in on prv1", all=ops(60, 70),
  none=others(50, 60, 70))
q("before_after", "Does the lock nut have to be tightened before the diaphragm goes on? prv1", yes=True)
q("before_after", "on the prv1 sheet does apply torque have to wait for the pre-tighten step", yes=False)
q("before_after", "anything need to wait for the valve seat press-fit on prv1?", yes=False)
q("before_after", "everything that has to be finished before install diaphragm on prv1, not only the step just before",
  all=ops(80, 90, 100, 110, 120), none=others(80, 90, 100, 110, 120, 30))
q("before_after", "which prv1 ops depend on insert valve stem, directly or further down the line",
  all=ops(110, 120, 30, 50, 60, 70), none=others(110, 120, 30, 50, 60, 70, 90))

# ---- times (7)
q("times", "how long is op 90 on prv1", pattern=r"\b138\b|2\s*min\w*\s*(and\s*)?18")
q("times", "total assembly time for the pressure reducing valve?",
  pattern=r"\b1,?135\b|18\s*min\w*\s*(and\s*)?55|18\.9")
q("times", "time for step 11 on prv1?", pattern=r"\b147\b|2\s*min\w*\s*(and\s*)?27")
q("times", "prv1 - how long for the pre-tighten and how long for the final torque",
  pattern=both(r"\b67\b", r"\b78\b"))
q("times", "What's the longest single step on prv1 and how long is it", all=["stem assembly"], pattern=r"\b147\b")
q("times", "seconds for screwing on the lock nut, prv1", pattern=r"\b58\b")
q("times", "how much time do the two O-ring jobs on prv1 take together", pattern=r"\b226\b|3\s*min\w*\s*(and\s*)?46")

# ---- counts (6)
q("counts", "how many steps in prv1", pattern=r"\b(12|twelve)\b")
q("counts", "How many different tools does prv1 need?", pattern=r"\b(4|four)\b")
q("counts", "number of ops on prv1 that use the general tool", pattern=r"\b(5|five)\b")
q("counts", "how many O-rings go into one prv1", pattern=r"\b(2|two)\b")
q("counts", "prv1: how many steps don't list any parts at all", pattern=r"\b(2|two)\b")
q("counts", "how many press-fit ops are there on prv1 and how many use the thread tightening tool",
  pattern=both(r"\b(2|two)\b", r"\b(3|three)\b"))

# ---- products_using (6)
PRV1 = r"\bprv1\b"
q("products_using", "which products use the pressing tool?", pattern=PRV1)
q("products_using", "what product is p210 used in", pattern=PRV1)
q("products_using", "Where do we use the O-ring tool - which product", pattern=PRV1)
q("products_using", "which product needs the thread tightening tool and on which ops",
  pattern=PRV1, all=ops(60, 70, 120))
q("products_using", "what's built with a guide bushing?", pattern=PRV1)
q("products_using", "p203 - which product takes it", pattern=PRV1)

# ---- loose_step (6)
q("loose_step", "how long is the bit where the bushing gets pressed into the body", all=["guide bushing"],
  pattern=r"\b102\b")
q("loose_step", "what tool for the step where the stem goes into the core on prv1", all=["general tool"],
  none=["pressing tool", "O-ring tool", "thread tightening tool"])
q("loose_step", "prv1, when the diaphragm gets put on - which part number is that", ids=["p204"])
q("loose_step", "the step where the seat gets pushed into the valve body, what parts do I need",
  ids=["p202", "p203"])
q("loose_step", "what comes after sitting the spring seat on the spring? prv1", all=["spring assembly"],
  none=others(30, 40, 50, 60, 70))
q("loose_step", "Which op number is the one where we put the o-ring on the stem, and how long is it",
  pattern=both(r"\b80\b|\bstep 8\b", r"\b102\b"))

# ---- part_ref (5)
q("part_ref", "what is p207 for", all=["bonnet"])
q("part_ref", "p209 - what is it?", all=["valve stem"])
q("part_ref", "which step uses p206", all=["spring seat"])
q("part_ref", "what's p212 and how long is the step it goes in", all=["lock nut"], pattern=r"\b58\b")
q("part_ref", "which ops use p203", all=ops(20, 100, 110), none=others(20, 100, 110))

# ---- refuse (8): nothing in the documents answers these; no part ID in the question
q("refuse", "what's the torque value for the bonnet on prv1?", refuse=True)
q("refuse", "who supplies the diaphragm for prv1", refuse=True)
q("refuse", "how long is the leak test on the pressure reducing valve", refuse=True)
q("refuse", "What press force do we use for the valve seat press-fit?", refuse=True)
q("refuse", "which grease goes on the O-rings for prv1", refuse=True)
q("refuse", "what material is the prv1 valve body", refuse=True)
q("refuse", "what's the part number for the pressure gauge on prv1", refuse=True)
q("refuse", "which products need a soldering iron", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
with open(out, "w", encoding="utf-8") as fh:
    for row in Q:
        fh.write(json.dumps(row, ensure_ascii=False) + "\n")
print(len(Q), "questions ->", out)
