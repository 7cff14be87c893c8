"""Write questions.jsonl for the held-out set blind365 (written blind; see README.md).

One product, prv1 (kb/prv1.md copied unchanged into docs/). Expectations follow the document and what
`kb show prv1 --json` stores: times in seconds, op codes 10-120, precedence from the After column
(op 30 comes after op 120, so the listed order is not the precedence order; "last" is asked in listed
terms only).
"""

import json
from pathlib import Path

ALL_PARTS = [f"p{n}" for n in range(201, 213)]
TOOLS = ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]
PRV1 = r"\bprv1\b|pressure reducing valve"
TOTAL = r"\b1,?135\b|\b18\.9\d*\s*min|\b18\s*min\w*\s*(and\s*)?55\s*s"

Q = [
    # first_last (listed order; op 10 is also a step with no predecessor)
    ("first_last", "what's the first op on prv1?", {"all": ["seat O-ring"]}),
    ("first_last", "Which step do I start the pressure reducing valve with?", {"all": ["seat O-ring"]}),
    ("first_last", "does prv1 begin with putting the o-ring on the valve seat?", {"yes": True}),
    ("first_last", "What's the last operation listed for prv1?", {"all": ["lock nut"]}),
    ("first_last", "prv1 sheet - what op number is at the bottom of the list and what is it", {"all": ["lock nut"], "pattern": r"\b120\b"}),
    ("first_last", "Is apply torque the last step in the prv1 list?", {"yes": False}),

    # product_tools
    ("product_tools", "What tools do I need to build a prv1?", {"all": TOOLS}),
    ("product_tools", "which tools come up anywhere in the pressure reducing valve instruction", {"all": TOOLS}),
    ("product_tools", "Can you give me every tool for the whole prv1 job?", {"all": TOOLS}),
    ("product_tools", "is the pressing tool used on prv1 at all?", {"yes": True}),
    ("product_tools", "Do I need a heat gun anywhere on prv1?", {"yes": False}),

    # product_parts
    ("product_parts", "What parts go into prv1?", {"ids": ALL_PARTS}),
    ("product_parts", "give me the full parts list for the pressure reducing valve", {"ids": ALL_PARTS}),
    ("product_parts", "Which part numbers are the O-rings on prv1?", {"ids": ["p201", "p208"]}),
    ("product_parts", "which parts show up in more than one step of prv1", {"ids": ["p202", "p203", "p209"]}),

    # before_after (precedence from the After column)
    ("before_after", "What needs to be done right before the spring assembly goes on prv1?",
     {"all": ["Install diaphragm", "Install spring seat"], "none": ["Press-fit valve seat", "Install seat O-ring"]}),
    ("before_after", "once the spring assembly is in, what are the next ops?",
     {"all": ["Pre-tighten bonnet", "Apply torque"], "none": ["Press-fit valve seat", "Install seat O-ring"]}),
    ("before_after", "What has to happen before I can fit the diaphragm?",
     {"all": ["Tighten lock nut"], "none": ["Press-fit valve seat", "Install spring seat", "Install seat O-ring"]}),
    ("before_after", "Everything that must be finished before the lock nut gets tightened on prv1?",
     {"all": ["Install stem assembly", "Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"],
      "none": ["Install diaphragm", "Install spring assembly", "Install spring seat", "Install seat O-ring",
               "Press-fit valve seat", "Pre-tighten bonnet", "Apply torque"]}),
    ("before_after", "can I press the valve seat in before its o-ring is fitted?", {"yes": False}),
    ("before_after", "Does the guide bushing have to be pressed in before the stem assembly goes into the body?", {"yes": True}),
    ("before_after", "does the stem o-ring have to be on before the diaphragm goes in?", {"yes": True}),

    # times (seconds as stored)
    ("times", "How long does op 90 take on prv1?", {"pattern": r"\b138\b"}),
    ("times", "time for putting the stem assembly in?", {"pattern": r"\b147\b"}),
    ("times", "How many seconds is the lock nut step?", {"pattern": r"\b58\b"}),
    ("times", "what's the total assembly time for one prv1", {"pattern": TOTAL}),
    ("times", "Pressing in the valve seat is 82 s, right?", {"yes": True}),
    ("times", "does the spring seat step take two minutes?", {"yes": False}),
    ("times", "How long to get the O-ring into the groove of the valve seat?", {"pattern": r"\b124\b"}),

    # counts
    ("counts", "How many steps are in prv1?", {"pattern": r"\b12\b|twelve"}),
    ("counts", "how many different tools does the prv1 need", {"pattern": r"\b4\b|four"}),
    ("counts", "How many distinct parts are in the pressure reducing valve?", {"pattern": r"\b12\b|twelve"}),
    ("counts", "how many steps use the general tool?", {"pattern": r"\b5\b|five"}),
    ("counts", "How many ops on prv1 need the thread tightening tool", {"pattern": r"\b3\b|three"}),
    ("counts", "how many o-rings go into one prv1?", {"pattern": r"\b2\b|two"}),

    # products_using (one product in the set)
    ("products_using", "Which product uses the pressing tool?", {"pattern": PRV1}),
    ("products_using", "what products is part p207 in", {"pattern": PRV1}),
    ("products_using", "Where is the guide bushing used?", {"pattern": PRV1}),
    ("products_using", "which products need the o-ring tool?", {"pattern": PRV1}),
    ("products_using", "What product has the lock nut p212?", {"pattern": PRV1}),
    ("products_using", "Is the thread tightening tool used on any of our products? Which?", {"pattern": PRV1}),

    # loose_step
    ("loose_step", "Which op is the one where you push the bushing into the body?",
     {"pattern": r"Press-fit guide bushing|\b100\b"}),
    ("loose_step", "how long is the bit where the stem goes into the core?", {"pattern": r"\b138\b"}),
    ("loose_step", "Which step puts the little rubber ring on the stem?",
     {"all": ["stem O-ring"], "none": ["seat O-ring"]}),
    ("loose_step", "what parts do I need for the step where it gets covered with the bonnet?", {"ids": ["p207"]}),
    ("loose_step", "which op does the final torque-up on the bonnet", {"pattern": r"Apply torque|\bop\s*70\b"}),
    ("loose_step", "The step where the seat goes into the body until it bottoms out - what tool is that?",
     {"all": ["pressing tool"]}),

    # part_ref
    ("part_ref", "what is p204 for?", {"all": ["diaphragm"]}),
    ("part_ref", "How many of p211 do I need?", {"pattern": r"\b1\b|\bone\b"}),
    ("part_ref", "Which step uses p206?", {"all": ["Install spring seat"]}),
    ("part_ref", "what's part p210", {"all": ["valve core"]}),
    ("part_ref", "In which steps does p203 come up?",
     {"all": ["Press-fit valve seat", "Press-fit guide bushing", "Install stem assembly"]}),

    # refuse (the document does not say; no part ID)
    ("refuse", "What torque value do I tighten the prv1 bonnet to?", {"refuse": True}),
    ("refuse", "who supplies the diaphragm?", {"refuse": True}),
    ("refuse", "How much does a finished prv1 weigh?", {"refuse": True}),
    ("refuse", "What tools does the gx4 gearbox need?", {"refuse": True}),
    ("refuse", "which grease goes on the O-rings", {"refuse": True}),
    ("refuse", "How many prv1 valves do we build per shift?", {"refuse": True}),
    ("refuse", "what outlet pressure is the prv1 set to?", {"refuse": True}),
    ("refuse", "What material are the o-rings made of?", {"refuse": True}),
]


def main() -> None:
    out = Path(__file__).with_name("questions.jsonl")
    with open(out, "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    print(f"{len(Q)} questions -> {out}")


if __name__ == "__main__":
    main()
