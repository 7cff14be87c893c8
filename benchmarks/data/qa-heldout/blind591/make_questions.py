"""Write questions.jsonl of the blind591 held-out set (run from this folder).

    python make_questions.py

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them: times in
seconds as stored (OLS3 total 355 s, GPN5 230 s, THP7 330 s, ORG2 none), GPN5 step N is op N0,
ORG2 has no predecessors (document order).
"""
from __future__ import annotations

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*want: str) -> str:
    """A pattern every product of `want` must match as a whole word (any order, any line)."""
    return "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in want)


Q: list[tuple[str, str, dict]] = [
    # ---- first_last (6)
    ("first_last", "What's the very first thing that gets done on the oarlock socket OLS3?",
     {"all": ["Clamp socket body"]}),
    ("first_last", "What do we finish OLS3 off with?", {"all": ["Gauge bore"]}),
    ("first_last", "Which operation closes out the GPN5 routing?", {"all": ["Gauge pin diameter"]}),
    ("first_last", "ORG2 - where does the job start?", {"all": ["Clamp gate arm"]}),
    ("first_last", "what's step one on the T-handle pin THP7", {"all": ["Load pin blank"]}),
    ("first_last", "Last operation before a THP7 is done?", {"all": ["Pull test"]}),

    # ---- product_tools (5)
    ("product_tools", "Give me every tool I need at the bench to build OLS3.",
     {"all": ["socket fixture", "arbor press", "insert pusher", "spacer gauge", "torque wrench", "go/no-go gauge"]}),
    ("product_tools", "Which tools does the GPN5 gate pin call for, start to finish?",
     {"all": ["collet fixture", "arbor press", "dispensing syringe", "ball tweezers", "staking punch",
              "nut driver", "crimping pliers", "go/no-go gauge"]}),
    ("product_tools", "What tooling has to go on the cart for the oarlock gate?",
     {"all": ["gate fixture", "arbor press", "spring hook", "dispensing syringe", "torque wrench", "spring balance"],
      "none": ["nut driver"]}),
    ("product_tools", "List the tools used across all of THP7's steps.",
     {"all": ["collet fixture", "ball tweezers", "staking punch", "handle press", "crimping pliers", "spring balance"],
      "none": ["arbor press"]}),
    ("product_tools", "I'm setting up a station for the oarlock socket - which tools will it need?",
     {"all": ["socket fixture", "arbor press", "insert pusher", "spacer gauge", "torque wrench", "go/no-go gauge"]}),

    # ---- product_parts (4)
    ("product_parts", "What parts make up an OLS3, with their part numbers?",
     {"ids": ["p15200", "p15201", "p15202", "p15203", "p15204", "p15205", "p15206"]}),
    ("product_parts", "Bill of materials for GPN5 please - every part number.",
     {"ids": ["p15207", "p15208", "p15209", "p15210", "p15211", "p15212", "p15213", "p15214"]}),
    ("product_parts", "Which part numbers do I have to pick for the ORG2 gate?",
     {"ids": ["p15215", "p15216", "p15217", "p15209", "p15218", "p15205"]}),
    ("product_parts", "what components go into the T-handle pin THP7",
     {"ids": ["p15207", "p15210", "p15211", "p15219", "p15213", "p15214"]}),

    # ---- before_after (7)
    ("before_after", "On OLS3, which steps have to be finished right before the clamp plate can be screwed down?",
     {"all": ["Insert pitch inserts", "Stack height spacers"], "none": ["Gauge bore", "Clamp socket body"]}),
    ("before_after", "Does stacking the height spacers on OLS3 have to wait for the top bushing to be pressed?",
     {"yes": False}),
    ("before_after", "Op 70 on GPN5 - what is it directly waiting on?",
     {"all": ["Stake detent bore", "Screw on tip nut"], "none": ["Gauge pin diameter", "Load pin blank"]}),
    ("before_after", "On GPN5, once the detent ball is in, what's the very next operation?",
     {"all": ["Stake detent bore"], "none": ["Screw on tip nut", "Gauge pin diameter", "Press knurled knob"]}),
    ("before_after", "Does the tip nut on GPN5 have to wait until the detent bore has been staked?",
     {"yes": False}),
    ("before_after", "Before the lanyard goes on a THP7, which steps all have to be done, counting everything back to the start?",
     {"all": ["Load pin blank", "Fit detent ball and spring", "Stake detent bore", "Press T-handle"],
      "none": ["Pull test"]}),
    ("before_after", "ORG2: after the torsion spring is hooked on, what comes next?",
     {"all": ["Apply thread locker"], "none": ["Press hinge bush", "Closing force check"]}),

    # ---- times (7)
    ("times", "How long is step 6 on OLS3 supposed to take?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "What's the total assembly time of one OLS3 socket?", {"pattern": r"\b355\b|\b5\s*min\w*\s*(and\s*)?55"}),
    ("times", "How many seconds are planned for staking the detent bore on GPN5?", {"pattern": r"\b35\b"}),
    ("times", "Duration of op 60 in the GPN5 routing?", {"pattern": r"\b40(\.0)?\s*(s\b|sec)"}),
    ("times", "Add up all the GPN5 step times for me - what's the total?", {"pattern": r"\b230\b"}),
    ("times", "On THP7, how long does crimping the lanyard take?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "Total work content for a THP7?", {"pattern": r"\b330\b|\b5\.5\s*min"}),

    # ---- counts (6)
    ("counts", "How many steps are there in the OLS3 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does GPN5 use?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "ORG2 has how many operations?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct parts are in a THP7?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Count of tools for the oarlock socket OLS3?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many part numbers does GPN5 have on its routing?", {"pattern": r"\b8\b|\beight\b"}),

    # ---- products_using (6)
    ("products_using", "Which of our products need the arbor press?",
     {"pattern": products("OLS3", "GPN5", "ORG2"), "none": ["THP7"]}),
    ("products_using", "Where is the torque wrench used - which products?",
     {"pattern": products("OLS3", "ORG2"), "none": ["GPN5", "THP7"]}),
    ("products_using", "What products is the spring balance needed for?",
     {"pattern": products("ORG2", "THP7"), "none": ["OLS3", "GPN5"]}),
    ("products_using", "Which products take part p15205?",
     {"pattern": products("OLS3", "ORG2"), "none": ["GPN5", "THP7"]}),
    ("products_using", "Which products get checked with the go/no-go gauge?",
     {"pattern": products("OLS3", "GPN5"), "none": ["ORG2", "THP7"]}),
    ("products_using", "Thread locker - which products use it?",
     {"pattern": products("GPN5", "ORG2"), "none": ["OLS3", "THP7"]}),

    # ---- loose_step (6)
    ("loose_step", "When the pitch inserts get pushed into OLS3, what tool is that done with?",
     {"all": ["insert pusher"]}),
    ("loose_step", "On GPN5, the bit where the ball gets dropped into the cross hole - which parts go in there?",
     {"ids": ["p15210", "p15211"]}),
    ("loose_step", "For the ORG2 gate, when the spring gets hooked on, what do I use for that?",
     {"all": ["spring hook"]}),
    ("loose_step", "THP7, the step where the handle gets pressed onto the pin: which tool and which part?",
     {"all": ["handle press"], "ids": ["p15219"]}),
    ("loose_step", "The knob pressing on GPN5 - what does it have to wait for?",
     {"all": ["Load pin blank"], "none": ["Gauge pin diameter", "Fit lanyard"]}),
    ("loose_step", "ORG2, where the stop gets screwed onto the arm - which parts do I need?",
     {"ids": ["p15218", "p15205"]}),

    # ---- part_ref (5)
    ("part_ref", "What is p15204 used for?", {"all": ["height spacer"]}),
    ("part_ref", "How many of p15204 go into one OLS3?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Which step on GPN5 consumes part p15212?", {"all": ["Screw on tip nut"]}),
    ("part_ref", "p15216 - what is it and where does it go?", {"all": ["hinge bush"]}),
    ("part_ref", "What's p15219?", {"all": ["T-handle"]}),

    # ---- refuse (8)
    ("refuse", "How long does it take in total to assemble an ORG2 gate?", {"refuse": True}),
    ("refuse", "How many seconds should the closing force check on ORG2 take?", {"refuse": True}),
    ("refuse", "What torque does the gate stop screw on ORG2 get tightened to?", {"refuse": True}),
    ("refuse", "What release force does the THP7 pull test have to reach to pass?", {"refuse": True}),
    ("refuse", "Who supplies the nylon bushings for OLS3?", {"refuse": True}),
    ("refuse", "What colour is the lanyard on the GPN5 gate pin?", {"refuse": True}),
    ("refuse", "What happens in step 9 of OLS3?", {"refuse": True}),
    ("refuse", "What's the first operation on the foot stretcher FST9?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
