"""Write questions.jsonl for the held-out set blind598 (one product: prv1, docs/prv1.md = kb/prv1.md).

Facts (checked with `kb show prv1 --json`): 12 steps, op 10-120 = steps 1-12, total 1135 s.
Start ops (no predecessor): 10, 40, 80, 100. End ops (nothing waits on them): 20, 60, 70.
Edges: 10->20, 80->90, 90->110, 100->110, 110->120, 120->30, 30->50, 40->50, 50->60, 50->70.
"""
import json
from pathlib import Path

PRV = r"\bprv1\b|pressure[- ]reducing valve"
ALL_TOOLS = ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]
ALL_PARTS = [f"p{n}" for n in range(201, 213)]


def q(category, question, **expect):
    return {"category": category, "question": question, "expect": expect}


QUESTIONS = [
    # first_last: "first" = op 10 (first listed and a start op); "last" only as last listed, or as the end ops.
    q("first_last", "whats the very first step on the prv1?", all=["seat O-ring"]),
    q("first_last", "what's the first op listed for the pressure reducing valve?", all=["seat O-ring"]),
    q("first_last", "what op is on the bottom row of the prv1 list", all=["lock nut"]),
    q("first_last", "Which steps on prv1 can I start straight away, with nothing needed before them?",
      all=["seat O-ring", "spring seat", "stem O-ring", "guide bushing"],
      none=["Tighten lock nut", "Install diaphragm", "Apply torque"]),
    q("first_last", "on the reducing valve, which steps are the end ones that nothing else waits for?",
      all=["Press-fit valve seat", "Pre-tighten", "Apply torque"], none=["Tighten lock nut", "seat O-ring"]),
    q("first_last", "last operation written down in the prv1 instruction - what is it and what op number?",
      all=["lock nut"], pattern=r"\b120\b"),

    # product_tools
    q("product_tools", "what tools do i need for prv1", all=ALL_TOOLS),
    q("product_tools", "Give me the full tool list for the pressure reducing valve.", all=ALL_TOOLS),
    q("product_tools", "before i start on the prv1 what tools should i grab from the board?", all=ALL_TOOLS),
    q("product_tools", "which tools are used across all the prv1 steps", all=ALL_TOOLS),
    q("product_tools", "what tool is used to tighten the lock nut?", all=["thread tightening tool"],
      none=["pressing tool", "O-ring tool"]),

    # product_parts
    q("product_parts", "what parts go into a prv1?", ids=ALL_PARTS),
    q("product_parts", "parts list for the pressure reduceing valve pls, with part numbers", ids=ALL_PARTS),
    q("product_parts", "which parts do I need for pressing in the guide bushing?", ids=["p203", "p211"]),
    q("product_parts", "what parts are handled in op 90 on prv1", ids=["p209", "p210"]),

    # before_after (direct and transitive, from the After column)
    q("before_after", "what do i have to finish right before the diaphram goes on?", all=["lock nut"],
      none=["seat O-ring", "Press-fit valve seat", "Install spring seat", "Pre-tighten", "Apply torque"]),
    q("before_after", "On prv1, once the spring assembly is on (op 50), what comes next?",
      all=["Pre-tighten", "Apply torque"], none=["seat O-ring", "Press-fit valve seat"]),
    q("before_after", "Everything that has to be done before I can put the stem assembly into the body?",
      all=["stem O-ring", "Insert valve stem", "guide bushing"],
      none=["seat O-ring", "Install spring seat", "Install diaphragm", "Tighten lock nut", "Apply torque"]),
    q("before_after", "do i need to finish op 60 before op 70 can start on prv1?", yes=False),
    q("before_after", "what step follows op 10 on the prv1", all=["Press-fit valve seat"],
      none=["guide bushing", "Install diaphragm", "Install spring seat", "Insert valve stem"]),
    q("before_after", "if the lock nut isnt tightened yet, which later steps am I held up on?",
      all=["diaphragm", "spring assembly", "Pre-tighten", "Apply torque"],
      none=["seat O-ring", "Install spring seat", "Press-fit valve seat"]),
    q("before_after", "whats the step just before tightening the lock nut", all=["stem assembly"],
      none=["seat O-ring", "Install spring seat", "Press-fit valve seat", "Apply torque"]),
    q("before_after", "Does the spring seat step on prv1 need anything done before it?", yes=False,
      none=["Tighten lock nut", "Install diaphragm"]),

    # times (seconds as stored)
    q("times", "how long does op 90 take?", pattern=r"\b138\b|2\s*min\w*\s*(and\s*)?18"),
    q("times", "time for pressing the guide bushng into the body?", pattern=r"\b102\b|1\s*min\w*\s*(and\s*)?42"),
    q("times", "how many secs to put the lock nut on and tighten it", pattern=r"\b58\b"),
    q("times", "What's the total assembly time for one prv1?",
      pattern=r"\b1[,.]?135\b|18\s*min\w*\s*(and\s*)?55|18\.9"),
    q("times", "step 11 on prv1 how long", pattern=r"\b147\b|2\s*min\w*\s*(and\s*)?27"),
    q("times", "how much time is the torqe step on the bonnet?", pattern=r"\b78\b|1\s*min\w*\s*(and\s*)?18"),
    q("times", "How long is fitting the o ring into the valve seat?", pattern=r"\b124\b|2\s*min\w*\s*(and\s*)?4\s*s"),

    # counts
    q("counts", "how many steps are there in prv1", pattern=r"\b12\b|\btwelve\b"),
    q("counts", "How many different tools does the pressure reducing valve need?", pattern=r"\b4\b|\bfour\b"),
    q("counts", "how many of the prv1 steps use the general tool?", pattern=r"\b5\b|\bfive\b"),
    q("counts", "how many o-rings go in one prv1", pattern=r"\b2\b|\btwo\b"),
    q("counts", "How many prv1 steps have no parts at all?", pattern=r"\b2\b|\btwo\b"),
    q("counts", "how many different part numbers does prv1 have?", pattern=r"\b12\b|\btwelve\b"),

    # products_using (one product in the set)
    q("products_using", "which product uses the pressing tool?", pattern=PRV),
    q("products_using", "what do we build that has a lock nut in it", pattern=PRV),
    q("products_using", "Which products need a guide bushing?", pattern=PRV),
    q("products_using", "which assemblies have an O-ring tool step", pattern=PRV),
    q("products_using", "what product is the diaphragm for?", pattern=PRV),
    q("products_using", "which products use the thread tightening tool", pattern=PRV),

    # loose_step: a step found by loose words for its operation
    q("loose_step", "which step is the bit where the seat gets pushed into the valve body?",
      pattern=r"press[- ]?fit(ting)? (the )?valve seat", none=["guide bushing"]),
    q("loose_step", "what's the step where you put the o-ring on the stem called",
      all=["stem O-ring"], none=["Install seat O-ring"]),
    q("loose_step", "the one where the stem slides thru the bushing into the body, which op is that?",
      all=["Install stem assembly"]),
    q("loose_step", "which operation screws the nut down onto the stem", all=["Tighten lock nut"]),
    q("loose_step", "what is the step called where the bonnet gets torqued to spec", all=["Apply torque"],
      none=["Pre-tighten"]),
    q("loose_step", "the step where the diaphragm goes on bead side up - what tool for that?",
      all=["general tool"], none=["pressing tool", "O-ring tool", "thread tightening tool"]),

    # part_ref
    q("part_ref", "what is p211?", all=["guide bushing"]),
    q("part_ref", "whats p207 for", all=["bonnet"]),
    q("part_ref", "Which steps use p203?", all=["Press-fit valve seat", "Press-fit guide bushing", "Install stem assembly"],
      none=["Install diaphragm", "Tighten lock nut"]),
    q("part_ref", "how many p212 do I need per valve?", pattern=r"\b1\b|\bone\b"),
    q("part_ref", "p209 - which steps is it used in?", all=["stem O-ring", "Insert valve stem"],
      none=["seat O-ring", "guide bushing"]),

    # refuse: the document does not say (no part ID in the question)
    q("refuse", "what torque value do I set for the bonnet?", refuse=True),
    q("refuse", "what size are the o-rings on the valve?", refuse=True),
    q("refuse", "which grease goes on the valve stem before it goes in?", refuse=True),
    q("refuse", "who is the supplier for the pressure spring?", refuse=True),
    q("refuse", "how many prv1 are we meant to build per shift?", refuse=True),
    q("refuse", "how long does the leak test take on the pressure reducing valve?", refuse=True),
    q("refuse", "what's the spring rate of the pressure spring?", refuse=True),
    q("refuse", "what colour should the bonnet be?", refuse=True),
]


def main():
    out = Path(__file__).with_name("questions.jsonl")
    with open(out, "w", encoding="utf-8") as fh:
        for row in QUESTIONS:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    print(f"{len(QUESTIONS)} questions -> {out}")


if __name__ == "__main__":
    main()
