"""Write questions.jsonl for the held-out set blind461 (written blind on docs/data_valve.txt).

Run from this folder: python make_questions.py
Expectations follow the document and what `kb show <ID> --json` stores: 19 products cn1-cn19, steps in
document order (no predecessors stated, the KB keeps a chain), no times anywhere (times are refusals).
"""

import json
from pathlib import Path

ALL = [f"cn{i}" for i in range(1, 20)]


def products(*want: str) -> str:
    """A whole-word pattern: every product in `want` named, no other cnN of the document named."""
    need = "".join(rf"(?=[\s\S]*\b{p}\b)" for p in want)
    deny = "".join(rf"(?![\s\S]*\b{p}\b)" for p in ALL if p not in want)
    return "^" + need + deny


def num(n: int, word: str) -> str:
    return rf"\b{n}\b|\b{word}\b"


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "what's the very first thing you do on cn3?", all=["steel ball"])
q("first_last", "last job on cn10?", all=["set screw"])
q("first_last", "cn8 - which step do I start with?", all=["O-ring"], none=["conical spring", "threaded plug"])
q("first_last", "What do you finish the cn7 with?", all=["valve sleeve"], none=["Install valve seat", "Install valve core"])
q("first_last", "when I'm wrapping up cn9, what's the final thing I do", all=["lock nut"])
q("first_last", "how do I begin cn5", all=["valve core"], none=["O-ring"])

# product_tools (5)
q("product_tools", "what tools do I need to build cn5?",
  all=["general", "pressing", "O-ring installation"], none=["thread"])
q("product_tools", "Which tools should be at the bench for cn12?",
  all=["O-ring tool", "general", "thread tool"], none=["thread tightening", "pressing", "O-ring installation"])
q("product_tools", "tools for cn14, all of them please", all=["general", "pressing"], none=["thread", "O-ring"])
q("product_tools", "list every tool the cn9 relief valve uses",
  all=["O-ring tool", "O-ring installation", "general", "thread tightening"], none=["pressing"])
q("product_tools", "do I need the pressing tool anywhere on cn18?", yes=False)

# product_parts (4)
q("product_parts", "which parts go into cn4?", ids=["p104", "p102", "p90", "p106", "p177"])
q("product_parts", "give me the part numbers for cn8", ids=["p178", "p127", "p122", "p128", "p130"])
q("product_parts", "what do I have to pick from the shelves for a cn18", ids=["p94", "p148", "p92", "p95", "p100", "p146"])
q("product_parts", "Parts list for cn19?", ids=["p174", "p126", "p180", "p163", "p173", "p164"])

# before_after (7) - document order
q("before_after", "on cn1, what comes right after the spring goes in?", all=["plug"], none=["Pre-tighten", "torque"])
q("before_after", "cn10: what do I do just before fitting the adjusting pin?", all=["torque"],
  none=["Component assembly", "set screw"])
q("before_after", "what all has to be done on cn16 before I pre-tighten the valve housing?",
  all=["O-ring", "valve core", "spring seat", "plug"], none=["Apply torque"])
q("before_after", "what's still left on cn9 once the retaining ring is in?",
  all=["Component assembly", "lock nut", "adjusting screw seat"], none=["Install O-ring"])
q("before_after", "Does the valve core go in before the spring on cn7?", yes=False)
q("before_after", "cn3 - do you torque it before the O-ring goes on?", yes=True)
q("before_after", "after the steel ball on cn12, what's next", all=["plug"], none=["Pre-tighten", "torque"])

# times (7) - the document gives no times: refusals
q("times", "how long does the spring step take on cn4?", refuse=True)
q("times", "total build time for one cn11?", refuse=True)
q("times", "How many seconds is step 3 of cn5?", refuse=True)
q("times", "cn10, how long is the torque step", refuse=True)
q("times", "what's the time for tightening the valve housing on cn17", refuse=True)
q("times", "how many minutes does a whole cn6 take", refuse=True)
q("times", "time allowed for the first O-ring on cn19?", refuse=True)

# counts (6)
q("counts", "how many steps in cn9?", pattern=num(10, "ten"))
q("counts", "cn16 has how many operations?", pattern=num(8, "eight"))
q("counts", "How many different tools does the cn10 need?", pattern=num(4, "four"))
q("counts", "how many set screws go into a cn10", pattern=num(2, "two"))
q("counts", "number of O-rings on cn18?", pattern=num(3, "three"))
q("counts", "how many different parts make up cn3", pattern=num(5, "five"))

# products_using (6)
q("products_using", "which valves need the pressing tool?", pattern=products("cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"))
q("products_using", "where is p175 used?", pattern=products("cn1", "cn9", "cn11", "cn12", "cn13", "cn16"))
q("products_using", "what products take p122", pattern=products("cn5", "cn8"))
q("products_using", "p173 - which valves is that in?", pattern=products("cn9", "cn19"))
q("products_using", "Which products get a lock nut?", pattern=products("cn9"))
q("products_using", "is plug p111 used on cn2?", yes=False)

# loose_step (6)
q("loose_step", "on cn5, what step number is it where the threaded plug gets pressed home?", pattern=r"\b3\b",
  none=["Install valve seat"])
q("loose_step", "what tool do I use when screwing the connecting rod in on cn10?", all=["thread tightening"],
  none=["pressing", "general tool"])
q("loose_step", "cn9: the bit where the spring goes onto the spring seat, which step is that?", pattern=r"\b5\b")
q("loose_step", "which part goes in when I pre-press the main valve seat on cn7?", ids=["p101"])
q("loose_step", "on cn12, what do I tighten the main valve sleeve down with?", all=["thread tool"],
  none=["thread tightening"])
q("loose_step", "cn3, when the whole thing gets turned into the valve seat, what tool is that?", all=["general"],
  none=["thread tightening", "O-ring"])

# part_ref (5)
q("part_ref", "what is p143?", all=["conical spring"])
q("part_ref", "how many p157 do I need", pattern=num(2, "two"))
q("part_ref", "what's p164 and where does it go", all=["conical valve sleeve"])
q("part_ref", "which step uses p165?", all=["retaining ring"], pattern=r"\bcn9\b")
q("part_ref", "p181, what is it for?", all=["steel ball"])

# refuse (8) - nothing in the documents answers these; no part IDs in the questions
q("refuse", "who supplies the O-rings for cn1?", refuse=True)
q("refuse", "what torque do I set for the apply torque step on cn17?", refuse=True)
q("refuse", "what does a cn4 cost?", refuse=True)
q("refuse", "how many cn13 are we supposed to build per shift?", refuse=True)
q("refuse", "which grease goes on the O-rings of cn2?", refuse=True)
q("refuse", "what pressure does the cn9 relief valve open at?", refuse=True)
q("refuse", "what's the spring in cn14 made of?", refuse=True)
q("refuse", "what's the first step of cn20?", refuse=True)

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    out.write_text("".join(json.dumps(r) + "\n" for r in Q), encoding="utf-8")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
