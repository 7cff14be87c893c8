"""Write questions.jsonl for the blind34 held-out set (run from this folder: python3 make_questions.py).

Expectations follow docs/prv1.md and docs/data_valve.txt as committed (see README.md)."""

import json
from pathlib import Path


def n(value, *nouns):
    """A tolerant count pattern: the number and one of the nouns, in either order."""
    alt = "|".join(nouns)
    return rf"(\b{value}\b.*({alt}))|(({alt}).*\b{value}\b)"


def t(seconds):
    return {"pattern": rf"\b{seconds}\b"}


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# ---- first_last (document order of the numbered process descriptions)
q("first_last", "On the cn3 check valve, what's the very first thing the operator does?", all=["Install steel ball"])
q("first_last", "Which operation wraps up the cn7 assembly?", all=["Install valve sleeve"])
q("first_last", "cn10 relief valve - last job on the line?", all=["Install set screw"])
q("first_last", "How do we start building cn5?", all=["Install valve core"])
q("first_last", "What's the final operation when putting together relief valve cn9?", all=["Install lock nut"])
q("first_last", "Tell me the step that finishes off check valve cn8.", all=["Install valve seat"])
q("first_last", "For cn18, which step comes last?", all=["Apply torque"])

# ---- product_tools
q("product_tools", "What tooling do I need at the station for cn14?",
  all=["general tool", "pressing tool"], none=["thread", "O-ring"])
q("product_tools", "List the tools used on check valve cn12.",
  all=["O-ring tool", "general tool", "thread tool"], none=["pressing", "thread tightening"])
q("product_tools", "Which tools does the cn5 process call for?",
  all=["O-ring installation tool", "general tool", "pressing tool"], none=["thread"])
q("product_tools", "What tools go into assembling the pressure reducing valve?",
  all=["O-ring tool", "general tool", "pressing tool", "thread tightening tool"])
q("product_tools", "cn3: what hand tools and fixtures are involved?",
  all=["O-ring installation tool", "general tool", "thread tightening tool"], none=["pressing"])
q("product_tools", "If I'm kitting a workstation for cn18, which tools should be there?",
  all=["O-ring tool", "general tool", "thread tightening tool"], none=["pressing", "O-ring installation tool"])

# ---- product_parts
q("product_parts", "Give me the bill of parts for check valve cn4.", ids=["p104", "p102", "p90", "p106", "p177"])
q("product_parts", "Which part numbers go into cn19?", ids=["p174", "p126", "p180", "p163", "p173", "p164"])
q("product_parts", "What components make up prv1? Part numbers please.",
  ids=[f"p{i}" for i in range(201, 213)])
q("product_parts", "Parts list for cn13?", ids=["p175", "p111", "p134", "p131", "p149", "p133"])
q("product_parts", "What do I have to pick from the bins to build one cn7?", ids=["p93", "p152", "p147", "p129", "p101"])

# ---- before_after (prv1: explicit precedence, op codes 10..120 = steps 1..12)
q("before_after", "On prv1, what has to be finished right before step 11 can start?",
  all=["Insert valve stem", "Press-fit guide bushing"], none=["Install stem O-ring"])
q("before_after", "What's the direct predecessor of op 90 on the pressure reducing valve?",
  all=["Install stem O-ring"], none=["Install seat O-ring"])
q("before_after", "Which operation immediately precedes installing the diaphragm on prv1?",
  all=["Tighten lock nut"], none=["Install stem assembly"])
q("before_after", "Once the spring assembly is in on prv1, which operations can go next?",
  all=["Pre-tighten bonnet", "Apply torque"], none=["Install diaphragm"])
q("before_after", "Everything that must be done, directly or indirectly, before op 50 on prv1?",
  all=["Install diaphragm", "Install spring seat", "Tighten lock nut", "Install stem assembly",
       "Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"],
  none=["Install seat O-ring", "Press-fit valve seat", "Pre-tighten bonnet"])
q("before_after", "On the pressure reducing valve, which steps all have to be complete before the lock nut gets tightened?",
  all=["Install stem assembly", "Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"],
  none=["Install diaphragm", "Install spring seat", "Install seat O-ring", "Press-fit valve seat"])
q("before_after", "prv1 step 4 is done - what's the next operation that depends on it directly?",
  all=["Install spring assembly"], none=["Pre-tighten bonnet"])
q("before_after", "Which prv1 operations come downstream of op 110, directly or further down the line?",
  all=["Tighten lock nut", "Install diaphragm", "Install spring assembly", "Pre-tighten bonnet", "Apply torque"],
  none=["Insert valve stem", "Press-fit guide bushing", "Install stem O-ring", "Install spring seat"])
q("before_after", "What follows op 10 on prv1?", all=["Press-fit valve seat"], none=["Install diaphragm"])

# ---- times (prv1 only; data_valve.txt gives no times)
q("times", "How long does step 9 of the pressure reducing valve take?", **t(138))
q("times", "Cycle time of op 110 on prv1?", **t(147))
q("times", "How many seconds are allowed for pressing in the guide bushing on prv1?", **t(102))
q("times", "prv1: time for the torque step?", **t(78))
q("times", "What's the standard time for tightening the lock nut on the pressure reducing valve?", **t(58))
q("times", "How long does it take to fit the seat O-ring on prv1?", **t(124))
q("times", "What's the total assembly time for one prv1?", pattern=r"\b1,?135\b")
q("times", "Time for step 5 on prv1, please.", **t(72))
q("times", "How much time does the diaphragm install take on prv1?", **t(71))

# ---- counts
q("counts", "How many operations are there in the prv1 routing?", pattern=n(12, "steps?", "operations?"))
q("counts", "Number of steps to build relief valve cn10?", pattern=n(12, "steps?", "operations?"))
q("counts", "cn14 - how many process steps?", pattern=n(4, "steps?", "operations?"))
q("counts", "How many steps does cn16 have?", pattern=n(8, "steps?", "operations?"))
q("counts", "How many different part numbers does the pressure reducing valve use?",
  pattern=n(12, "parts?", "part numbers?", "components?"))
q("counts", "How many distinct tools are needed for prv1?", pattern=n(4, "tools?"))
q("counts", "Count of unique parts in check valve cn18?", pattern=n(6, "parts?", "part numbers?", "components?"))

# ---- products_using
q("products_using", "Which products need the pressing tool?",
  all=["cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15", "prv1"], none=["cn3", "cn18", "cn2"])
q("products_using", "Where is plug p111 used?", all=["cn11", "cn12", "cn13", "cn16"], none=["cn2", "cn17"])
q("products_using", "Which valves get O-ring p175 fitted?",
  all=["cn9", "cn11", "cn12", "cn13", "cn16"], none=["cn2", "cn19"])
q("products_using", "What products consume conical spring p122?", all=["cn5", "cn8"], none=["cn6", "cn7"])
q("products_using", "Which assemblies take O-ring p179?", all=["cn2", "cn17"], none=["cn19"])
q("products_using", "Is p173 shared between products? Which ones use it?", all=["cn9", "cn19"], none=["cn18"])
q("products_using", "Which check valves is valve body p159 built into?", all=["cn14", "cn15"], none=["prv1"])
q("products_using", "Spring seat p133 - which products is it installed in?", all=["cn13", "cn16"], none=["cn12"])

# ---- loose_step
q("loose_step", "Where does the guide bushing get pressed in on prv1?", all=["Press-fit guide bushing"])
q("loose_step", "On the pressure reducing valve, which step puts the diaphragm on?", all=["Install diaphragm"])
q("loose_step", "At what point is the lock nut screwed down on prv1?", all=["Tighten lock nut"])
q("loose_step", "In cn10, where does the connecting rod go in?", all=["Install connecting rod"])
q("loose_step", "Which cn5 step presses the threaded plug home?", all=["Press-fit threaded plug"])
q("loose_step", "Which operation on cn9 handles the retaining ring?", all=["Install retaining ring"])
q("loose_step", "Where's the conical valve sleeve put in on cn19?", all=["Install conical valve sleeve"])

# ---- part_ref
q("part_ref", "What is p211 and where is it used?", all=["guide bushing", "prv1"])
q("part_ref", "p165 - what part is that, and in which product?", all=["retaining ring", "cn9"])
q("part_ref", "Which product and step use p144?", all=["connecting rod", "cn10"])
q("part_ref", "Tell me about part p164.", all=["conical valve sleeve", "cn19"])
q("part_ref", "What does p100 refer to?", all=["conical valve core", "cn18"])
q("part_ref", "How many of p157 go into a unit, and which product?", all=["set screw", "cn10"], pattern=r"\b2\b|two")

# ---- refuse (not stated in the documents; no part ID in the question)
q("refuse", "What torque value is the prv1 bonnet tightened to?", refuse=True)
q("refuse", "What colour is the diaphragm on the pressure reducing valve?", refuse=True)
q("refuse", "Who supplies the lock nut for prv1?", refuse=True)
q("refuse", "What does a cn5 check valve cost to build?", refuse=True)
q("refuse", "What tools are needed for check valve cn27?", refuse=True)
q("refuse", "What happens in step 15 of prv1?", refuse=True)
q("refuse", "How long does the plug installation take on cn11?", refuse=True)
q("refuse", "What material is the spring in cn4 made of?", refuse=True)
q("refuse", "Which grease do we use on the O-rings for cn13?", refuse=True)
q("refuse", "What's done in step 9 of cn14?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(r) + "\n" for r in Q), encoding="utf-8")
if __name__ == "__main__":
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
