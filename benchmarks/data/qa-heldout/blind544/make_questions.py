"""Write questions.jsonl of the blind544 held-out set (run from this folder).

    python make_questions.py

One document, docs/prv1.md (a copy of kb/prv1.md, unchanged): the pressure reducing valve prv1,
12 operations (op 10-120), times in seconds, an After column. Expectations follow that document and
what `kb show prv1 --json` stores (times in seconds, total 1135 s).

Precedence as stored: 10->20; 80->90->110; 100->110; 110->120->30->50; 40->50; 50->60; 50->70.
Start steps (nothing before): op 10, 40, 80, 100. End steps (nothing after): op 20, 60, 70.
So "first/last" is asked in document-order terms (first/last row) or as the sets of start/end steps.
"""

import json
from pathlib import Path

ALL_TOOLS = ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]
ALL_PARTS = [f"p{n}" for n in range(201, 213)]
PRV = r"\bprv1\b"

Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# ---------------------------------------------------------------- first_last (6)
q("first_last", "What's the first operation listed for prv1?", all=["Install seat O-ring"])
q("first_last", "Last line of the prv1 table, which op is that?", all=["Tighten lock nut"])
q("first_last", "On the pressure reducing valve, which jobs can I start straight away with nothing before them?",
  all=["Install seat O-ring", "Install spring seat", "Install stem O-ring", "Press-fit guide bushing"],
  none=["Install diaphragm", "Insert valve stem", "Install spring assembly", "Apply torque"])
q("first_last", "which steps on prv1 have nothing coming after them?",
  all=["Press-fit valve seat", "Pre-tighten bonnet", "Apply torque"],
  none=["Tighten lock nut", "Install diaphragm", "Install stem assembly"])
q("first_last", "The lock nut is at the bottom of the prv1 list. Is it really the last job done?", yes=False)
q("first_last", "Can I start the valve with the seat O-ring, with nothing needed before it?", yes=True)

# ---------------------------------------------------------------- product_tools (5)
q("product_tools", "What tools do I need for prv1?", all=ALL_TOOLS)
q("product_tools", "tool list for the pressure reducer please", all=ALL_TOOLS)
q("product_tools", "what tool do I grab to put the diaphragm on?", all=["general tool"],
  none=["pressing tool", "thread tightening tool"])
q("product_tools", "Which tool pushes the valve seat into the body?", all=["pressing tool"],
  none=["thread tightening tool"])
q("product_tools", "what do I use for tightening the lock nut", all=["thread tightening tool"],
  none=["pressing tool"])

# ---------------------------------------------------------------- product_parts (4)
q("product_parts", "Which parts go into prv1?", ids=ALL_PARTS)
q("product_parts", "Give me the whole parts list of the pressure reducing valve", ids=ALL_PARTS)
q("product_parts", "what parts are listed for op 110 on prv1?", ids=["p203"])
q("product_parts", "Which parts does the stem O-ring step need?", ids=["p208", "p209"])

# ---------------------------------------------------------------- before_after (7)
q("before_after", "What has to be done right before the spring assembly goes on?",
  all=["Install diaphragm", "Install spring seat"], none=["Tighten lock nut", "Install stem O-ring"])
q("before_after", "Once the spring assembly is in, what comes next?",
  all=["Pre-tighten bonnet", "Apply torque"], none=["Install diaphragm", "Tighten lock nut"])
q("before_after", "Everything that must be finished before I can put the diaphragm on prv1?",
  all=["Tighten lock nut", "Install stem assembly", "Insert valve stem", "Install stem O-ring",
       "Press-fit guide bushing"],
  none=["Install spring seat", "Press-fit valve seat", "Install seat O-ring"])
q("before_after", "what's the step straight after the valve stem goes into the core?", all=["Install stem assembly"])
q("before_after", "What do I have to do just before the lock nut gets tightened?", all=["Install stem assembly"],
  none=["Install diaphragm", "Apply torque"])
q("before_after", "Does the stem O-ring have to be on before the bonnet gets its torque?", yes=True)
q("before_after", "Is there any step that needs the valve seat pressed in first?", yes=False)

# ---------------------------------------------------------------- times (7)
q("times", "How long does op 90 take?", pattern=r"\b138\b|2[.,]3 ?min|2 min\w* (and )?18")
q("times", "how much time for pressing the guide bushing in?", pattern=r"\b102\b")
q("times", "Time for the final torque on the bonnet?", pattern=r"\b78\b")
q("times", "What's the total time to build one prv1?",
  pattern=r"\b1,?135\b|\b18[.,]9\d*\s*min|18 ?min\w*,? (and )?55")
q("times", "how many seconds is step 3 on the pressure reducing valve", pattern=r"\b71\b")
q("times", "How long does the lock nut job take?", pattern=r"\b58\b")
q("times", "Which step on prv1 takes the longest?", pattern=r"install stem assembly|\bop 110\b")

# ---------------------------------------------------------------- counts (6)
q("counts", "how many steps has prv1 got?", pattern=r"\b(12|twelve)\b")
q("counts", "How many different parts are in the pressure reducing valve?", pattern=r"\b(12|twelve)\b")
q("counts", "How many tools in total for prv1?", pattern=r"\b(4|four)\b")
q("counts", "How many O-rings does one valve take?", pattern=r"\b(2|two)\b")
q("counts", "On how many steps do I use the general tool?", pattern=r"\b(5|five)\b")
q("counts", "how many ops need the thread tightening tool", pattern=r"\b(3|three)\b")

# ---------------------------------------------------------------- products_using (6)
q("products_using", "Which products need the pressing tool?", pattern=PRV)
q("products_using", "where is the O-ring tool used, which product?", pattern=PRV)
q("products_using", "What product is the thread tightening tool for?", pattern=PRV)
q("products_using", "Which product uses a guide bushing?", pattern=PRV)
q("products_using", "which product has a diaphragm in it", pattern=PRV)
q("products_using", "Which products take a lock nut?", pattern=PRV)

# ---------------------------------------------------------------- loose_step (6)
q("loose_step", "Which step is the one where you snug the bonnet down before the proper torque?",
  pattern=r"pre-?tighten(ing)? (the )?bonnet|\bop 60\b")
q("loose_step", "the bit where the spring stuff goes on top of the diaphragm and the bonnet covers it, what op is that?",
  pattern=r"install spring assembly|\bop 50\b")
q("loose_step", "Which step pushes the stem through the bushing into the body?",
  pattern=r"install stem assembly|\bop 110\b")
q("loose_step", "where does the seat get pushed into the valve body?", pattern=r"press-?fit valve seat|\bop 20\b")
q("loose_step", "which op puts the little ring on the stem?", pattern=r"install stem o-?ring|\bop 80\b")
q("loose_step", "the step where the nut gets screwed onto the stem, which one is it?",
  pattern=r"tighten lock nut|\bop 120\b")

# ---------------------------------------------------------------- part_ref (5)
q("part_ref", "what is p209?", all=["valve stem"])
q("part_ref", "What's p211 for?", all=["guide bushing"])
q("part_ref", "how many p212 go in one valve?", pattern=r"\b(1|one|a single|single)\b")
q("part_ref", "Which steps use p203?",
  all=["Press-fit valve seat", "Press-fit guide bushing", "Install stem assembly"], none=["Pre-tighten bonnet"])
q("part_ref", "which op fits p204?", pattern=r"install diaphragm|\bop 30\b")

# ---------------------------------------------------------------- refuse (8)
q("refuse", "What torque does the bonnet get tightened to?", refuse=True)
q("refuse", "What outlet pressure is prv1 set to?", refuse=True)
q("refuse", "which grease goes on the O-rings?", refuse=True)
q("refuse", "What's the diaphragm made of?", refuse=True)
q("refuse", "What thread size is the lock nut?", refuse=True)
q("refuse", "How long does the leak test on the pressure reducing valve take?", refuse=True)
q("refuse", "What's the first step for the ball valve bv4?", refuse=True)
q("refuse", "How many prv1 valves do we build per shift?", refuse=True)

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    with open(out, "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    print(f"{len(Q)} questions -> {out}")
