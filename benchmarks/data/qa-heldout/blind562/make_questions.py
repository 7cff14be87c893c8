"""Write questions.jsonl for the held-out set blind562 (written blind, on docs/prv1.md = kb/prv1.md).

Facts used (from the document and `kb show prv1 --json`):
  ops 10..120 (step index 1..12 = op code / 10), times in seconds, total 1135 s;
  precedence 10->20, 120->30, 30->50, 40->50, 50->60, 50->70, 80->90, 90->110, 100->110, 110->120;
  sources 10, 40, 80, 100; sinks 20, 60, 70;
  tools: O-ring tool (10, 80), pressing tool (20, 100), general tool (30, 40, 50, 90, 110),
  thread tightening tool (60, 70, 120); parts p201-p212 (p202 in 10, 20; p203 in 20, 100, 110; p209 in 80, 90).
Run: python make_questions.py  (writes questions.jsonl next to this file)
"""

import json
from pathlib import Path

PRV1 = r"\bprv1\b"
TOOLS = ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]
PARTS = [f"p{n}" for n in range(201, 213)]

Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# ---------------------------------------------------------------- first_last (6)
q("first_last", "I'm going through the prv1 work instruction with a new fitter. What's the very first operation on it?",
  all=["Install seat O-ring"])
q("first_last", "prv1 pressure reducing valve - where does the assembly instruction start, which op?",
  all=["Install seat O-ring"])
q("first_last", "Which operation is the last one listed on the prv1 sheet?",
  all=["Tighten lock nut"])
q("first_last", "The prv1 routing table ends with which operation?",
  all=["Tighten lock nut"])
q("first_last", "On prv1, which operations can a fitter start with straight away, the ones that don't wait on anything else?",
  all=["Install seat O-ring", "Install spring seat", "Install stem O-ring", "Press-fit guide bushing"],
  none=["Install diaphragm", "Tighten lock nut", "Insert valve stem", "Install stem assembly"])
q("first_last", "For prv1, which operations are end points, with nothing else waiting on them?",
  all=["Press-fit valve seat", "Pre-tighten bonnet", "Apply torque"],
  none=["Tighten lock nut", "Install diaphragm", "Install spring seat"])

# ---------------------------------------------------------------- product_tools (5)
q("product_tools", "I'm packing the tool case for a prv1 rebuild on site. Which tools does the full assembly call for?",
  all=TOOLS)
q("product_tools", "What tools are used across the whole prv1 valve assembly?",
  all=TOOLS)
q("product_tools", "Tool list for the pressure reducing valve prv1, please.",
  all=TOOLS)
q("product_tools", "Before I set up a bench for prv1: every tool I'll need from op 10 to op 120?",
  all=TOOLS)
q("product_tools", "Which tooling does prv1 need in total, counting every step?",
  all=TOOLS)

# ---------------------------------------------------------------- product_parts (4)
q("product_parts", "I need to order a complete kit to build one prv1. Which part numbers go into it?",
  ids=PARTS)
q("product_parts", "Give me the full parts list for prv1 with part numbers.",
  ids=PARTS)
q("product_parts", "What components does the pressure reducing valve prv1 consist of?",
  ids=PARTS)
q("product_parts", "On prv1, which parts show up in more than one operation?",
  ids=["p202", "p203", "p209"])

# ---------------------------------------------------------------- before_after (8)
q("before_after", "We're about to push the stem assembly through the guide bushing on prv1 (op 110). Which operations feed straight into that step?",
  all=["Insert valve stem", "Press-fit guide bushing"],
  none=["Install seat O-ring", "Press-fit valve seat", "Install spring seat", "Install diaphragm"])
q("before_after", "On prv1, everything that has to be finished, directly or further back, before the spring assembly can go on with the bonnet?",
  all=["Install diaphragm", "Install spring seat", "Tighten lock nut", "Install stem assembly", "Insert valve stem",
       "Press-fit guide bushing", "Install stem O-ring"],
  none=["Install seat O-ring", "Press-fit valve seat", "Pre-tighten bonnet", "Apply torque"])
q("before_after", "The spring assembly and bonnet are on the prv1 (op 50). What can be done next?",
  all=["Pre-tighten bonnet", "Apply torque"],
  none=["Install seat O-ring", "Press-fit valve seat"])
q("before_after", "The diaphragm on prv1 is ready to fit, but what is that step waiting on?",
  all=["Tighten lock nut"],
  none=["Install spring seat", "Install seat O-ring", "Press-fit valve seat"])
q("before_after", "Once the O-ring is in the valve seat groove on prv1, which operation does that open up?",
  all=["Press-fit valve seat"],
  none=["Install stem O-ring", "Install diaphragm", "Press-fit guide bushing", "Install spring seat", "Tighten lock nut"])
q("before_after", "If the lock nut on prv1 isn't tightened yet, which operations downstream are held up, all the way to the end?",
  all=["Install diaphragm", "Install spring assembly", "Pre-tighten bonnet", "Apply torque"],
  none=["Install seat O-ring", "Press-fit valve seat", "Install spring seat"])
q("before_after", "Does the guide bushing on prv1 have to be pressed in before the diaphragm goes on?",
  yes=True)
q("before_after", "On prv1, does the spring seat (op 40) have to wait for any other operation?",
  yes=False)

# ---------------------------------------------------------------- times (7)
q("times", "How long is allowed for putting the valve stem into the valve core on prv1?",
  pattern=r"\b138\b|2 ?min(ute)?s?,? (and )?18")
q("times", "What's the time for step 11 of prv1?",
  pattern=r"\b147\b|2 ?min(ute)?s?,? (and )?27")
q("times", "prv1: how many seconds for screwing on and tightening the lock nut?",
  pattern=r"\b58\b")
q("times", "How long does fitting the O-ring into the seat groove take on prv1?",
  pattern=r"\b124\b|2 ?min(ute)?s?,? (and )?4 ?s")
q("times", "What's the total assembly time for one prv1, all operations added up?",
  pattern=r"\b1,?135\b|18 ?min(ute)?s?,? (and )?55|18\.9")
q("times", "On prv1, how long do the two bonnet tightening steps (pre-tighten and final torque) take together?",
  pattern=r"\b145\b|2 ?min(ute)?s?,? (and )?25")
q("times", "Which single operation on prv1 takes the longest?",
  all=["Install stem assembly"])

# ---------------------------------------------------------------- counts (6)
q("counts", "How many operations are in the prv1 assembly?",
  pattern=r"\b12\b|twelve")
q("counts", "How many different tools does a prv1 build need?",
  pattern=r"\b4\b|four")
q("counts", "Counting distinct part numbers, how many parts make up prv1?",
  pattern=r"\b12\b|twelve")
q("counts", "In how many prv1 operations is the general tool used?",
  pattern=r"\b5\b|five")
q("counts", "How many steps on prv1 need the thread tightening tool?",
  pattern=r"\b3\b|three")
q("counts", "How many O-rings go into one prv1?",
  pattern=r"\b2\b|two")

# ---------------------------------------------------------------- products_using (6)
q("products_using", "Which products use the O-ring tool?", pattern=PRV1)
q("products_using", "We've got one pressing tool in the van. Which products is it used on?", pattern=PRV1)
q("products_using", "Which assemblies need the guide bushing p211?", pattern=PRV1)
q("products_using", "Is there any product that takes a diaphragm? Which one?", pattern=PRV1)
q("products_using", "What products is the lock nut p212 fitted to?", pattern=PRV1)
q("products_using", "Which products need the thread tightening tool?", pattern=PRV1)

# ---------------------------------------------------------------- loose_step (6)
q("loose_step", "On prv1, what tool do I use when the seat gets pushed down into the body until it bottoms out?",
  all=["pressing tool"])
q("loose_step", "prv1: in the bit where the diaphragm goes on bead side up, how long is that supposed to take?",
  pattern=r"\b71\b|1 ?min(ute)?,? (and )?11")
q("loose_step", "What's the name of the prv1 step where the bonnet is brought up to spec torque, and what's its time?",
  all=["Apply torque"], pattern=r"\b78\b")
q("loose_step", "When the spring pack is covered with the bonnet on prv1, which part number is fitted in that step?",
  ids=["p207"])
q("loose_step", "On prv1, which O-ring part number goes onto the stem?",
  pattern=r"\bp208\b", none=["p201"])
q("loose_step", "In the prv1 step where the spring seat is set on the spring, which part is the base part?",
  pattern=r"\bp206\b|pressure spring")

# ---------------------------------------------------------------- part_ref (5)
q("part_ref", "What is p211?", all=["guide bushing"])
q("part_ref", "Got a p204 on the bench, what is it and where does it go?", all=["diaphragm"])
q("part_ref", "In how many operations of prv1 does p203 come up?", pattern=r"\b3\b|three")
q("part_ref", "How many p212 does one prv1 take?", pattern=r"\b1\b|\bone\b|single")
q("part_ref", "What's p209, and which operations handle it?",
  all=["valve stem", "Install stem O-ring", "Insert valve stem"])

# ---------------------------------------------------------------- refuse (8)
q("refuse", "What torque in Nm is the bonnet tightened to on prv1?", refuse=True)
q("refuse", "Who supplies the diaphragm for prv1?", refuse=True)
q("refuse", "What press force is used for pressing the guide bushing into the prv1 body?", refuse=True)
q("refuse", "Which grease should go on the O-rings for prv1?", refuse=True)
q("refuse", "What material is the prv1 valve body made of?", refuse=True)
q("refuse", "How long does the leak test on prv1 take?", refuse=True)
q("refuse", "What's the spring rate of the pressure spring in prv1?", refuse=True)
q("refuse", "How long does it take to assemble the gx9 gearbox?", refuse=True)

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    with open(out, "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    print(f"{len(Q)} questions -> {out}")
