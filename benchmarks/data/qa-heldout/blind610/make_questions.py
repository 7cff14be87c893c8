"""Write questions.jsonl for the held-out set blind610 (written blind; facts from docs/prv1.md and `kb show prv1`).

prv1 (pressure reducing valve), 12 operations, op codes 10-120, times in seconds (total 1135 s).
Precedence (After column): 10->20, 120->30, 30+40->50, 50->60, 50->70, 80->90, 90+100->110, 110->120.
Operations without a predecessor: 10, 40, 80, 100. Operations nothing depends on: 20, 60, 70.
"""
import json
from pathlib import Path

ALL_PARTS = [f"p{n}" for n in range(201, 213)]
OPS = {
    10: "Install seat O-ring", 20: "Press-fit valve seat", 30: "Install diaphragm", 40: "Install spring seat",
    50: "Install spring assembly", 60: "Pre-tighten bonnet", 70: "Apply torque", 80: "Install stem O-ring",
    90: "Insert valve stem", 100: "Press-fit guide bushing", 110: "Install stem assembly", 120: "Tighten lock nut",
}
TIMES = {10: 124, 20: 82, 30: 71, 40: 94, 50: 72, 60: 67, 70: 78, 80: 102, 90: 138, 100: 102, 110: 147, 120: 58}
assert sum(TIMES.values()) == 1135
TOOLS = ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]
PRV1 = r"\bprv1\b"


def op(*codes):
    return [OPS[c] for c in codes]


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (document order for "listed first / last row"; precedence where the question says so)
q("first_last", "Which operation is listed first in the prv1 work instruction?", all=op(10))
q("first_last", "What is the final row of the operations table for the pressure reducing valve?", all=op(120))
q("first_last", "For prv1, which operations have nothing listed in the After column, i.e. can be started straight away?",
  all=op(10, 40, 80, 100), none=op(20, 30, 50))
q("first_last", "Which prv1 operations are not a prerequisite for any other operation?",
  all=op(20, 60, 70), none=op(120, 110))
q("first_last", "Audit check: does the documented prv1 sequence open with installing the seat O-ring?", yes=True)
q("first_last", "Is op 120 the last operation number in the prv1 instruction?", yes=True)

# product_tools
q("product_tools", "List every tool needed to assemble prv1.", all=TOOLS)
q("product_tools", "what tooling do I have to provide at the line for the pressure reducing valve", all=TOOLS)
q("product_tools", "Does the prv1 assembly require a pressing tool?", yes=True)
q("product_tools", "Is a torque wrench among the tools listed for prv1?", yes=False)
q("product_tools", "Is the O-ring tool the only tool used on prv1?", yes=False)

# product_parts
q("product_parts", "Which parts go into prv1? Give the part numbers.", ids=ALL_PARTS)
q("product_parts", "I need the full bill of materials of the pressure reducing valve, with part numbers.", ids=ALL_PARTS)
q("product_parts", "Which parts of prv1 appear in more than one operation?", ids=["p202", "p203", "p209"])
q("product_parts", "Which parts are handled in the two O-ring operations of prv1?", ids=["p201", "p202", "p208", "p209"])

# before_after (direct and transitive)
q("before_after", "What has to be finished before the valve seat can be press-fitted on prv1?",
  all=op(10), none=op(80, 100, 120))
q("before_after", "Which operations feed directly into op 50 on prv1?", all=op(30, 40), none=op(60, 70, 10))
q("before_after", "Once the spring assembly is in, what comes next on prv1?", all=op(60, 70), none=op(120, 20))
q("before_after", "Which operation must be completed immediately before the diaphragm is installed on prv1?",
  all=op(120), none=op(50, 10))
q("before_after", "List every operation that has to be done, directly or through other steps, before the stem assembly "
  "is installed (op 110) on prv1.", all=op(90, 100, 80), none=op(10, 20, 30, 120))
q("before_after", "If op 110 on prv1 is held up, which later operations have to wait for it, directly or indirectly?",
  all=op(120, 30, 50, 60, 70), none=op(20, 40))
q("before_after", "On prv1, must the stem O-ring be fitted before the diaphragm goes on?", yes=True)
q("before_after", "Does op 20 of prv1 depend on op 100?", yes=False)

# times (seconds as stored)
q("times", "How long does op 20 on prv1 take?", pattern=r"\b82\b")
q("times", "What's the assembly time for pressing in the guide bushing on prv1?", pattern=r"\b102\b")
q("times", "What is the total assembly time of one prv1?",
  pattern=r"\b1[,.]?135\b|\b18\.9\d*\s*min|\b18\s*min\w*\s*(and\s*)?55\s*s")
q("times", "Is the lock nut operation on prv1 done in under a minute?", yes=True)
q("times", "How much time is allowed for applying the final torque to the bonnet?", pattern=r"\b78\b")
q("times", "Verify: installing the diaphragm on prv1 takes 71 seconds, correct?", yes=True)
q("times", "Which operation of prv1 takes the longest, and how long is it?", all=op(110), pattern=r"\b147\b")

# counts
q("counts", "How many operations are in the prv1 process?", pattern=r"\b12\b|\btwelve\b")
q("counts", "How many distinct tools does the pressure reducing valve need?", pattern=r"\b4\b|\bfour\b")
q("counts", "How many different part numbers appear in the prv1 instruction?", pattern=r"\b12\b|\btwelve\b")
q("counts", "In how many prv1 operations is the general tool used?", pattern=r"\b5\b|\bfive\b")
q("counts", "how many steps on prv1 use the thread tightening tool", pattern=r"\b3\b|\bthree\b")
q("counts", "How many O-rings does one prv1 take in total?", pattern=r"\b2\b|\btwo\b")

# products_using (one product in the set)
q("products_using", "Which product needs the pressing tool?", pattern=PRV1)
q("products_using", "Which products use the O-ring tool?", pattern=PRV1)
q("products_using", "Which product is part p211 built into?", pattern=PRV1)
q("products_using", "Which of the documented products contain a diaphragm?", pattern=PRV1)
q("products_using", "Where is the thread tightening tool used - which product?", pattern=PRV1)
q("products_using", "Is the lock nut p212 used in any product other than prv1?", yes=False)

# loose_step (a step found by loose wording)
q("loose_step", "Which operation is the one where the O-ring goes onto the stem?",
  pattern=r"Install stem O-ring|\bop(eration)?\s*80\b")
q("loose_step", "What tool do I use when the bushing gets pressed into the body?", all=["pressing tool"])
q("loose_step", "How long does the bit where the stem is pushed into the core take?", pattern=r"\b138\b")
q("loose_step", "Which parts are handled when the spring seat is sat on the spring?", ids=["p205", "p206"])
q("loose_step", "When the bonnet is snugged down before the real torquing, what tool is that done with?",
  all=["thread tightening tool"])
q("loose_step", "What op number is the step where the lock nut gets screwed on?",
  pattern=r"\b120\b|\bstep\s*12\b|\b12th\b")

# part_ref (a part asked by number)
q("part_ref", "What is p204?", all=["diaphragm"])
q("part_ref", "what is p208 for", all=["O-ring", "stem"])
q("part_ref", "How many of part p212 go into a prv1?", pattern=r"\b1\b|\bone\b|\bsingle\b")
q("part_ref", "In which operations is p203 used?", all=op(20, 100, 110), none=op(10, 90))
q("part_ref", "What is part p211?", all=["guide bushing"])

# refuse (the documents cannot answer; no part ID in these)
q("refuse", "What torque value is specified for the bonnet on prv1?", refuse=True)
q("refuse", "Who supplies the diaphragm for the pressure reducing valve?", refuse=True)
q("refuse", "What does it cost to assemble one prv1?", refuse=True)
q("refuse", "How long does the leak test of prv1 take?", refuse=True)
q("refuse", "What press force is needed to press-fit the valve seat?", refuse=True)
q("refuse", "Which lubricant is used on the O-rings of prv1?", refuse=True)
q("refuse", "How many prv1 valves are built per shift?", refuse=True)
q("refuse", "Which tools does the check valve cv3 need?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(r) + "\n" for r in Q), encoding="utf-8")
if __name__ == "__main__":
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
