"""Write questions.jsonl for the held-out set blind419 (written blind; see README.md).

Documents: docs/data_valve.txt (the paper's valve document, cn1-cn19: document order, no times) and
docs/prv1.md (the toolkit's pressure reducing valve prv1: times in seconds and an After column).
"""

import json
from pathlib import Path


def products(want, avoid=()):
    """Whole-word pattern: every product in `want` named, none in `avoid`."""
    look = "".join(rf"(?=.*\b{p}\b)" for p in want)
    neg = "".join(rf"(?!.*\b{p}\b)" for p in avoid)
    return "(?s)^" + neg + look


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# ---- first_last (6)
q("first_last", "On cn5, what's the very first thing the robot has to do?",
  all=["Install valve core"], none=["O-ring"])
q("first_last", "What operation closes out the cn18 build?", all=["Apply torque"], none=["Install plug"])
q("first_last", "which step finishes cn9 off", all=["lock nut"], none=["adjusting screw seat"])
q("first_last", "cn3 - where does the sequence start?", all=["steel ball"], none=["O-ring"])
q("first_last", "Last job on the cn14 check valve?", pattern=r"\bpin\b", none=["steel ball"])
q("first_last", "For prv1, which operations have nothing that has to come before them, so they could be started right at the beginning?",
  all=["Install seat O-ring", "Install spring seat", "Install stem O-ring", "Press-fit guide bushing"],
  none=["Tighten lock nut", "Install diaphragm"])

# ---- product_tools (5)
q("product_tools", "Give me the full tool list for building prv1.",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "cn12: what tools does the cell need for the whole valve?",
  all=["O-ring tool", "general tool", "thread tool"], none=["thread tightening", "pressing", "O-ring installation"])
q("product_tools", "What tooling do I need on hand to assemble cn14?",
  all=["general tool", "pressing tool"], none=["O-ring", "thread"])
q("product_tools", "Which tools get used across all the cn7 steps?",
  all=["O-ring installation tool", "general tool", "pressing tool"], none=["thread"])
q("product_tools", "tool list for cn11 please, every step included",
  all=["O-ring installation tool", "O-ring tool", "general tool", "thread tightening tool"], none=["pressing"])

# ---- product_parts (4)
q("product_parts", "List every part number that goes into prv1.", ids=[f"p{n}" for n in range(201, 213)])
q("product_parts", "What parts do I have to stage at the station for cn5?", ids=["p118", "p122", "p116", "p120", "p178"])
q("product_parts", "Parts list for cn19 over all its steps?", ids=["p174", "p126", "p180", "p163", "p173", "p164"])
q("product_parts", "Which components, with part numbers, does a cn13 consume?",
  ids=["p175", "p111", "p134", "p131", "p149", "p133", "p168"])

# ---- before_after (7)
q("before_after", "prv1: which operations have to be finished right before the spring assembly goes in?",
  all=["Install diaphragm", "Install spring seat"], none=["Tighten lock nut"])
q("before_after", "Before the diaphragm can go on in prv1, what all has to be done, indirect prerequisites included?",
  all=["Tighten lock nut", "Install stem assembly", "Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"],
  none=["Install seat O-ring", "Press-fit valve seat", "Install spring seat"])
q("before_after", "Once the guide bushing has been pressed in on prv1, which operation is directly waiting on it?",
  all=["Install stem assembly"], none=["Tighten lock nut", "diaphragm"])
q("before_after", "Which prv1 operations can start as soon as op 50 is done?", all=["Pre-tighten bonnet", "Apply torque"])
q("before_after", "In prv1, what depends on the seat O-ring being fitted, directly or further downstream?",
  all=["Press-fit valve seat"], none=["diaphragm", "bonnet", "lock nut"])
q("before_after", "cn16: after the spring seat is in, what comes next?", all=["Install plug"], none=["Pre-tighten"])
q("before_after", "On cn8, what's done immediately before the threaded plug goes in and gets pre-pressed by hand?",
  all=["valve core"], none=["Install conical spring"])

# ---- times (7)
q("times", "How long is the valve stem insertion on prv1?", pattern=r"\b138\b|2\.3\s*min")
q("times", "prv1: how much time does torquing the bonnet to spec take?", pattern=r"\b78\b|1\.3\s*min")
q("times", "If you add up every operation of prv1, what's the total assembly time?",
  pattern=r"\b1135\b|18\s*min\w*,?\s*(and\s*)?55|18\.9\d*\s*min")
q("times", "Which prv1 step takes longest, and how long is it?", all=["Install stem assembly"], pattern=r"\b147\b")
q("times", "op 40 on prv1, how many seconds?", pattern=r"\b94\b")
q("times", "How long does pressing the guide bushing take on prv1?", pattern=r"\b102\b|1\.7\s*min")
q("times", "How many seconds does the set screw step on cn10 take?", refuse=True)

# ---- counts (6)
q("counts", "How many operations make up prv1?", pattern=r"\b12\b|\btwelve\b")
q("counts", "cn9 has how many steps in total?", pattern=r"\b10\b|\bten\b")
q("counts", "How many distinct tools does prv1 need?", pattern=r"\b4\b|\bfour\b")
q("counts", "How many different part numbers show up in cn19?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many O-rings get fitted on a cn18?", pattern=r"\b3\b|\bthree\b")
q("counts", "What's the step count for cn14?", pattern=r"\b4\b|\bfour\b")

# ---- products_using (6)
q("products_using", "Which products need the pressing tool?",
  pattern=products(["cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15", "prv1"], ["cn1", "cn9", "cn18"]))
q("products_using", "What valves is the O-ring p175 used in?",
  pattern=products(["cn1", "cn9", "cn11", "cn12", "cn13", "cn16"], ["cn2", "cn17", "cn19"]))
q("products_using", "where does p178 get used", pattern=products(["cn5", "cn8"], ["cn6"]))
q("products_using", "Which assemblies take p172?", pattern=products(["cn2", "cn16", "cn17"], ["cn1"]))
q("products_using", "Which product's instruction calls for a plain 'thread tool' rather than a thread tightening tool?",
  pattern=products(["cn12"], ["cn11", "cn13"]))
q("products_using", "Which products share the valve core p134?", pattern=products(["cn13", "cn16"], ["cn2"]))

# ---- loose_step (6)
q("loose_step", "On prv1, which tool for the bit where the bushing gets pushed into the body?", all=["pressing tool"])
q("loose_step", "prv1: when the diaphragm goes on bead side up, what part number is that?", ids=["p204"])
q("loose_step", "cn10, the step where the little pin goes through the side hole of the connecting rod: which part number do I pick?",
  ids=["p162"])
q("loose_step", "cn9: screwing the whole adjusting screw assembly into the valve seat, what tool does that need?",
  all=["thread tightening tool"])
q("loose_step", "cn18, sliding the conical core into the valve seat - which parts are involved?", ids=["p100", "p148"])
q("loose_step", "For cn5, what step number is the one where the threaded plug gets pressed home on the tooling?",
  pattern=r"\b3\b|\bthird\b")

# ---- part_ref (5)
q("part_ref", "What is p212?", all=["lock nut"])
q("part_ref", "what's p164 for", all=["conical valve sleeve"])
q("part_ref", "How many of part p157 are needed?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "What is p209 and which operations use it?", all=["valve stem", "Install stem O-ring", "Insert valve stem"])
q("part_ref", "p203 - which operations handle it?",
  all=["Press-fit valve seat", "Press-fit guide bushing", "Install stem assembly"])

# ---- refuse (8)
q("refuse", "How many seconds does the torque step on cn3 take?", refuse=True)
q("refuse", "What torque value in N·m is specified for tightening the prv1 bonnet?", refuse=True)
q("refuse", "What's the total assembly time of cn13?", refuse=True)
q("refuse", "What material is the cn7 valve sleeve made of?", refuse=True)
q("refuse", "Show me the assembly steps for cn20.", refuse=True)
q("refuse", "Which lubricant goes on the O-rings for cn1?", refuse=True)
q("refuse", "What press force is needed to press the pin into the cn14 valve body?", refuse=True)
q("refuse", "Who supplies the valve housing used in cn11?", refuse=True)

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    with open(out, "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    print(len(Q), "questions ->", out)
