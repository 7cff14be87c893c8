"""Write questions.jsonl for the held-out set blind431 (written blind; facts from kb/prv1.md as `kb show prv1` stores them).

prv1, pressure reducing valve, 12 steps (op 10-120, step n = op 10n), 1135 s in total.
Precedence (step numbers): 1->2, 12->3, 3->5, 4->5, 5->6, 5->7, 8->9, 9->11, 10->11, 11->12.
Start steps (no predecessor): 1, 4, 8, 10. End steps (nothing after them): 2, 6, 7.
"""

import json
from pathlib import Path

ALL_TOOLS = ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]
ALL_PARTS = [f"p{n}" for n in range(201, 213)]
PRV1 = r"\bprv1\b"

Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# ---------------------------------------------------------------- first_last (6)
q("first_last", "what's the first operation on prv1?", all=["Install seat O-ring"])
q("first_last", "Where do I start when building the pressure reducing valve?", all=["Install seat O-ring"])
q("first_last", "Which op is listed last on the prv1 sheet?", all=["Tighten lock nut"])
q("first_last", "prv1 - which jobs can I begin straight away without waiting on anything?",
  all=["Install seat O-ring", "Install spring seat", "Install stem O-ring", "Press-fit guide bushing"],
  none=["Install diaphragm", "Install spring assembly", "Insert valve stem"])
q("first_last", "On prv1, which operations does nothing else wait for?",
  all=["Press-fit valve seat", "Pre-tighten bonnet", "Apply torque"],
  none=["Tighten lock nut", "Install spring assembly"])
q("first_last", "What's step one for the prv1 valve?", all=["Install seat O-ring"])

# ---------------------------------------------------------------- product_tools (5)
q("product_tools", "What tools do I need for prv1?", all=ALL_TOOLS)
q("product_tools", "which tools get used building the pressure reducing valve", all=ALL_TOOLS)
q("product_tools", "Can you list every tool on the prv1 job?", all=ALL_TOOLS)
q("product_tools", "Do I need the pressing tool for prv1?", yes=True)
q("product_tools", "what tool is used for the torque step on prv1?", all=["thread tightening tool"])

# ---------------------------------------------------------------- product_parts (4)
q("product_parts", "What parts go into a prv1?", ids=ALL_PARTS)
q("product_parts", "give me all the part numbers for the pressure reducing valve", ids=ALL_PARTS)
q("product_parts", "Which parts do I have to pull from stock to build one prv1?", ids=ALL_PARTS)
q("product_parts", "full parts list for prv1 please", ids=ALL_PARTS)

# ---------------------------------------------------------------- before_after (7)
q("before_after", "What has to be done right before the lock nut gets tightened on prv1?",
  all=["Install stem assembly"], none=["Install diaphragm", "Apply torque", "Pre-tighten bonnet"])
q("before_after", "On prv1, what must be finished before I put the diaphragm on?",
  all=["Tighten lock nut"], none=["Press-fit valve seat", "Install seat O-ring", "Install spring assembly"])
q("before_after", "Everything that needs to be done before the spring assembly goes into the prv1?",
  all=["Install diaphragm", "Install spring seat", "Tighten lock nut", "Install stem assembly",
       "Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"],
  none=["Press-fit valve seat", "Install seat O-ring", "Pre-tighten bonnet", "Apply torque"])
q("before_after", "What comes after the O-ring goes on the stem? (prv1)",
  all=["Insert valve stem"], none=["Press-fit valve seat", "Install seat O-ring"])
q("before_after", "once the spring assembly is in on prv1, what can I do next?",
  all=["Pre-tighten bonnet", "Apply torque"], none=["Install diaphragm", "Install spring seat"])
q("before_after", "Does the guide bushing have to be pressed in before the stem assembly goes in on prv1?", yes=True)
q("before_after", "prv1: do I have to press in the valve seat before fitting the diaphragm?", yes=False)

# ---------------------------------------------------------------- times (7)
q("times", "How long is step 9 on prv1?", pattern=r"\b138\b")
q("times", "how much time for pressing the guide bushing in on prv1?", pattern=r"\b102\b")
q("times", "What's the total assembly time for one prv1?",
  pattern=r"\b1,?135\b|\b18[.,]9\b|\b18 ?min(ute)?s?,? (and )?55\b|\b18:55\b")
q("times", "How long does the torque step take on the pressure reducing valve?", pattern=r"\b78\b")
q("times", "time to put on and tighten the lock nut, prv1?", pattern=r"\b58\b")
q("times", "How many seconds is op 110 on prv1?", pattern=r"\b147\b")
q("times", "how long does fitting the diaphragm take on prv1", pattern=r"\b71\b")

# ---------------------------------------------------------------- counts (6)
q("counts", "How many steps are there in prv1?", pattern=r"\b(12|twelve)\b")
q("counts", "how many different parts does the prv1 have?", pattern=r"\b(12|twelve)\b")
q("counts", "How many tools do I need for prv1 in total?", pattern=r"\b(4|four)\b")
q("counts", "On prv1, how many steps use the general tool?", pattern=r"\b(5|five)\b")
q("counts", "how many O-rings go into one prv1?", pattern=r"\b(2|two)\b")
q("counts", "How many operations on prv1 need the thread tightening tool?", pattern=r"\b(3|three)\b")

# ---------------------------------------------------------------- products_using (6)
q("products_using", "Which product uses the pressing tool?", pattern=PRV1)
q("products_using", "what product is the lock nut for?", pattern=PRV1)
q("products_using", "Which products need part p204?", pattern=PRV1)
q("products_using", "Which steps on prv1 use the O-ring tool?",
  all=["Install seat O-ring", "Install stem O-ring"], none=["Press-fit valve seat", "Insert valve stem"])
q("products_using", "where on prv1 do I use the pressing tool?",
  all=["Press-fit valve seat", "Press-fit guide bushing"], none=["Install stem assembly", "Install seat O-ring"])
q("products_using", "Which prv1 operations need the thread tightening tool?",
  all=["Pre-tighten bonnet", "Apply torque", "Tighten lock nut"], none=["Install spring assembly"])

# ---------------------------------------------------------------- loose_step (6)
q("loose_step", "what tool do I use for the bit where the bushing gets pushed into the body? (prv1)",
  all=["pressing tool"])
q("loose_step", "prv1 - when the little ring goes on the stem, what tool is that?", all=["O-ring tool"])
q("loose_step", "How long is the step where you snug the bonnet down first, before the real torque? prv1",
  pattern=r"\b67\b")
q("loose_step", "On prv1, which parts do I need when the stem gets pushed into the core?", ids=["p209", "p210"])
q("loose_step", "What part do I grab when I cover the spring stuff with the cap on prv1?", ids=["p207"])
q("loose_step", "which step on prv1 is the one where the seat gets pressed into the body?",
  all=["Press-fit valve seat"], none=["Press-fit guide bushing"])

# ---------------------------------------------------------------- part_ref (5)
q("part_ref", "what is p211?", all=["guide bushing"])
q("part_ref", "What's p206 used for?", all=["pressure spring", "Install spring seat"])
q("part_ref", "how many p212 go in one valve?", pattern=r"\b(1|one)\b")
q("part_ref", "Which operations is p202 used in?", all=["Install seat O-ring", "Press-fit valve seat"])
q("part_ref", "what's p208 on prv1?", all=["O-ring"], none=["seat O-ring"])

# ---------------------------------------------------------------- refuse (8)
q("refuse", "What torque value do I tighten the prv1 bonnet to?", refuse=True)
q("refuse", "Who supplies the diaphragm for prv1?", refuse=True)
q("refuse", "what grease goes on the O-rings?", refuse=True)
q("refuse", "How long does the leak test on prv1 take?", refuse=True)
q("refuse", "How much does one prv1 cost to build?", refuse=True)
q("refuse", "what is the valve body made of?", refuse=True)
q("refuse", "What outlet pressure is the prv1 set to?", refuse=True)
q("refuse", "How many prv1 do we build per shift?", refuse=True)

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    with open(out, "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
