"""Write questions.jsonl for the held-out set blind666 (written blind, against docs/prv1.md).

Expectations follow the document and `kb show prv1 --json` (times in seconds as stored).
Operation names are used in all/none; op codes only inside patterns (a plain "op 10" would match "op 100").
"""
import json
from pathlib import Path

OPS = {
    10: "Install seat O-ring", 20: "Press-fit valve seat", 30: "Install diaphragm", 40: "Install spring seat",
    50: "Install spring assembly", 60: "Pre-tighten bonnet", 70: "Apply torque", 80: "Install stem O-ring",
    90: "Insert valve stem", 100: "Press-fit guide bushing", 110: "Install stem assembly", 120: "Tighten lock nut",
}
PRV1 = r"\bprv1\b"


def q(category, question, **expect):
    return {"category": category, "question": question, "expect": expect}


def ops(*codes):
    return [OPS[c] for c in codes]


Q = [
    # first_last: each says whether it means the table order or the After column
    q("first_last", "For the audit file: which operation is at the top of the prv1 operation table?",
      all=ops(10)),
    q("first_last", "Name the operation in the last row of the prv1 work instruction.",
      all=ops(120)),
    q("first_last", "Does the prv1 instruction open with fitting the O-ring into the valve seat groove?",
      yes=True),
    q("first_last", "Which prv1 operations have nothing in their After column, i.e. can be started first?",
      all=ops(10, 40, 80, 100), none=ops(20, 90, 110)),
    q("first_last", "Which operations of prv1 are not a prerequisite for any other operation, so they can end the process?",
      all=ops(20, 60, 70), none=ops(10, 80, 100)),
    q("first_last", "Is Tighten lock nut the end of the prv1 process, with no operation depending on it?",
      yes=False),

    # product_tools
    q("product_tools", "List all tools an operator needs to build one prv1.",
      all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]),
    q("product_tools", "Is a torque wrench listed as a tool anywhere in the prv1 instruction?",
      yes=False),
    q("product_tools", "Which tool is specified for Apply torque on prv1?",
      all=["thread tightening tool"], none=["pressing tool", "O-ring tool"]),
    q("product_tools", "Check: does assembling prv1 require a pressing tool?",
      yes=True),
    q("product_tools", "what tool goes with op 80 of prv1",
      all=["O-ring tool"], none=["pressing tool", "thread tightening tool"]),

    # product_parts
    q("product_parts", "Give me every part number that appears in the prv1 bill of operations.",
      ids=[f"p{n}" for n in range(201, 213)]),
    q("product_parts", "Which parts are called for in op 90 of prv1?",
      ids=["p209", "p210"]),
    q("product_parts", "Parts list for Install spring seat on the pressure reducing valve, please.",
      ids=["p205", "p206"]),
    q("product_parts", "What parts does Press-fit valve seat use?",
      ids=["p202", "p203"]),

    # before_after (direct and transitive, by the After column)
    q("before_after", "Which operations must be finished immediately before Install stem assembly on prv1?",
      all=ops(90, 100), none=ops(10, 20, 40)),
    q("before_after", "Once the spring assembly is installed, which operations come directly after it?",
      all=ops(60, 70), none=ops(10, 20, 80)),
    q("before_after", "Before the diaphragm can be installed on prv1, what has to be done, including indirect prerequisites?",
      all=ops(120, 110, 90, 80, 100), none=ops(10, 20, 40)),
    q("before_after", "Does Press-fit valve seat have to wait until Install seat O-ring is done?",
      yes=True),
    q("before_after", "According to the After column, must the valve seat be press-fitted before the diaphragm is installed?",
      yes=False),
    q("before_after", "On prv1, which operation directly follows op 120?",
      all=ops(30), none=ops(10, 20, 80)),
    q("before_after", "Which operations depend, directly or through other operations, on Press-fit guide bushing?",
      all=ops(110, 120, 30, 50, 60, 70), none=ops(10, 20, 40, 80, 90)),

    # times (seconds as stored)
    q("times", "How many seconds are allowed for op 90 on prv1?",
      pattern=r"\b138\b"),
    q("times", "What's the time for pre-tightening the bonnet onto the body?",
      pattern=r"\b67\b"),
    q("times", "Total assembly time of prv1 over all twelve operations?",
      pattern=r"\b1,?135\b|\b18\.9\d? ?min"),
    q("times", "Please confirm the lock nut tightening is rated at 58 seconds.",
      yes=True),
    q("times", "Is inserting the stem assembly through the guide bushing done in under two minutes?",
      yes=False),
    q("times", "op 10 time on prv1?",
      pattern=r"\b124\b"),
    q("times", "Which single prv1 operation has the longest time?",
      pattern=r"Install stem assembly|\bop\.? ?110\b"),

    # counts
    q("counts", "How many operations does the prv1 routing contain?",
      pattern=r"\b12\b|\btwelve\b"),
    q("counts", "How many distinct tools are used across prv1?",
      pattern=r"\b4\b|\bfour\b"),
    q("counts", "In how many prv1 operations is the general tool used?",
      pattern=r"\b5\b|\bfive\b"),
    q("counts", "Count of prv1 operations that use the thread tightening tool?",
      pattern=r"\b3\b|\bthree\b"),
    q("counts", "How many operations on prv1 list no parts at all?",
      pattern=r"\b2\b|\btwo\b"),
    q("counts", "Does prv1 use 12 different part numbers?",
      yes=True),

    # products_using (one product documented)
    q("products_using", "Which products need the O-ring tool?", pattern=PRV1),
    q("products_using", "What product is the bonnet p207 fitted to?", pattern=PRV1),
    q("products_using", "Which of the documented products use a pressing tool?", pattern=PRV1),
    q("products_using", "Tell me which products have a guide bushing in them.", pattern=PRV1),
    q("products_using", "In which products is p210 used?", pattern=PRV1),
    q("products_using", "Which products call for the thread tightening tool?", pattern=PRV1),

    # loose_step: a step found by loose wording
    q("loose_step", "Which operation is the one where the bushing gets pressed into the body?",
      pattern=r"Press-fit guide bushing|\bop\.? ?100\b"),
    q("loose_step", "Which step puts the seal ring onto the stem?",
      all=ops(80), none=ops(10)),
    q("loose_step", "Where in the prv1 sequence is the nut screwed down onto the stem? Name the operation.",
      all=ops(120)),
    q("loose_step", "What tool is used when the bonnet gets torqued to spec?",
      all=["thread tightening tool"], none=["pressing tool", "O-ring tool"]),
    q("loose_step", "How long does laying the diaphragm in, bead side up, take?",
      pattern=r"\b71\b"),
    q("loose_step", "The step that sits the spring seat on the spring: what op number is it?",
      pattern=r"\b40\b"),

    # part_ref
    q("part_ref", "What is p211?", all=["guide bushing"]),
    q("part_ref", "Which operation is p212 used in?", all=ops(120)),
    q("part_ref", "What quantity of p204 does the prv1 instruction call for?", pattern=r"\b1\b|\bone\b|\bsingle\b"),
    q("part_ref", "List the operations where p203 appears.", all=ops(20, 100, 110), none=ops(10, 80)),
    q("part_ref", "p206 - what part is that?", all=["pressure spring"]),

    # refuse: the document cannot answer (no part ID in the question)
    q("refuse", "What torque value in Nm is specified for Apply torque?", refuse=True),
    q("refuse", "Who supplies the diaphragm for prv1?", refuse=True),
    q("refuse", "How long does the cv3 check valve take to assemble?", refuse=True),
    q("refuse", "What does the bonnet cost per piece?", refuse=True),
    q("refuse", "What material is the lock nut made from?", refuse=True),
    q("refuse", "How many operators work on the prv1 line per shift?", refuse=True),
    q("refuse", "At what pressure is prv1 leak-tested after assembly?", refuse=True),
    q("refuse", "What thread size does the bonnet have?", refuse=True),
]

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    with open(out, "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
