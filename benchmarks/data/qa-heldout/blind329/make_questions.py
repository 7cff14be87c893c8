"""Write questions.jsonl for the held-out set blind329 (written blind; expectations from the documents
in docs/ as `kb show <ID> --json` stores them: prv1 times in seconds, the check/relief valves in document
order with no times)."""
import json
from pathlib import Path

PRODUCTS = ["prv1"] + [f"cn{i}" for i in range(1, 20)]


def exactly(*ids):
    """A pattern: every product in ids named as a whole word, no other product of the set named."""
    pos = "".join(rf"(?=.*\b{p}\b)" for p in ids)
    neg = "".join(rf"(?!.*\b{p}\b)" for p in PRODUCTS if p not in ids)
    return "(?s)^" + pos + neg


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# ---- first_last (cn* valves: document order)
q("first_last", "What's the very first thing the operator does on a cn3?", all=["steel ball"])
q("first_last", "cn7 is piling up at the end of the line. What is its final operation?",
  all=["valve sleeve"], none=["Install O-ring"])
q("first_last", "which step starts off cn14", all=["Install spring"], none=["steel ball", "valve body"])
q("first_last", "Last op on cn10 before it's finished?", all=["set screw"])
q("first_last", "What do we close out cn18 with?", all=["torque"], none=["Install plug", "O-ring"])
q("first_last", "New guy on cn5 asks where to begin. What's step one?", all=["valve core"], none=["O-ring"])

# ---- product_tools
q("product_tools", "I'm setting up a bench for prv1 - which tools do I need to put out?",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "List every tool used on cn12.",
  all=["O-ring tool", "general tool", "thread tool"], none=["thread tightening", "installation tool", "pressing"])
q("product_tools", "What tooling does the cn9 relief valve call for?",
  all=["O-ring tool", "O-ring installation tool", "general tool", "thread tightening tool"], none=["pressing"])
q("product_tools", "tools for cn14?", all=["general tool", "pressing tool"], none=["thread", "O-ring"])
q("product_tools", "Which tools are needed to build a cn10 from start to finish?",
  all=["O-ring installation tool", "pressing tool", "general tool", "thread tightening tool"], none=["O-ring tool"])

# ---- product_parts
q("product_parts", "Give me the full parts list for cn13.",
  ids=["p175", "p111", "p134", "p131", "p149", "p133", "p168"])
q("product_parts", "Kitting prv1 for tomorrow's shift: which part numbers do I need?",
  ids=[f"p{n}" for n in range(201, 213)])
q("product_parts", "what parts go into the cn9 relief valve?",
  ids=["p173", "p99", "p175", "p135", "p171", "p165", "p137", "p136", "p96", "p97"])
q("product_parts", "Which components does cn6 use?", ids=["p119", "p123", "p117", "p121", "p170"])

# ---- before_after
q("before_after", "On prv1, which operations feed straight into op 110?",
  all=["Insert valve stem", "Press-fit guide bushing"], none=["Tighten lock nut", "Install diaphragm", "Install stem O-ring"])
q("before_after", "The diaphragm station on prv1 is starved. Everything that has to be done before the diaphragm can go on, all the way back?",
  all=["Tighten lock nut", "Install stem assembly", "Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"],
  none=["Install seat O-ring", "Press-fit valve seat", "Install spring seat", "Pre-tighten bonnet"])
q("before_after", "Once the spring assembly is in on prv1 (op 50), what can follow it?",
  all=["Pre-tighten bonnet", "Apply torque"], none=["Tighten lock nut", "Install diaphragm"])
q("before_after", "What does the valve seat press-fit on prv1 have to wait for?",
  all=["seat O-ring"], none=["stem O-ring", "guide bushing"])
q("before_after", "cn5: after the threaded plug is pressed in, what's the next step?",
  all=["O-ring"], none=["Install valve core"])
q("before_after", "Which step comes right before Apply torque on cn11?",
  all=["Pre-tighten"], none=["Install plug", "Install O-ring"])
q("before_after", "On cn17, what has to be done before the spring goes in?",
  all=["O-ring", "steel ball"], none=["Install plug", "Apply torque", "Pre-tighten"])

# ---- times (prv1 only: the valve document has no times)
q("times", "How long is op 90 on prv1?", pattern=r"\b138\b")
q("times", "What's the total assembly time for one prv1?", pattern=r"\b1,?135\b|\b18\.9|\b18\s*min\w*\s*(and\s*)?55")
q("times", "How many seconds does pressing the guide bushing in take on prv1?", pattern=r"\b102\b")
q("times", "Quick check: the seat O-ring op on prv1 is 124 seconds, yes?", yes=True)
q("times", "Someone wrote 85 s for tightening the lock nut on prv1. Is that right?", yes=False, pattern=r"\b58\b")
q("times", "Which is the longest single operation on prv1, and how long does it take?",
  all=["stem assembly"], pattern=r"\b147\b")
q("times", "time for fitting the diaphragm, prv1?", pattern=r"\b71\b")

# ---- counts
q("counts", "Am I right that cn16 is an 8-step process?", yes=True)
q("counts", "How many different part numbers does cn6 need?", pattern=r"\b5\b|\bfive\b")
q("counts", "How many distinct tools does cn9 use?", pattern=r"\b4\b|\bfour\b")
q("counts", "How many set screws go into a cn10?", pattern=r"\b2\b|\btwo\b")
q("counts", "cn18 - how many O-ring fitting steps are there?", pattern=r"\b3\b|\bthree\b")
q("counts", "How many prv1 operations use the thread tightening tool?", pattern=r"\b3\b|\bthree\b")

# ---- products_using
q("products_using", "The pressing tool is going out for calibration. Which products will that hit?",
  pattern=exactly("prv1", "cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"))
q("products_using", "We have one plain 'thread tool' on the shelf (not the thread tightening tool). Which product uses it?",
  pattern=exactly("cn12"))
q("products_using", "Which valves use O-ring p175?", pattern=exactly("cn1", "cn9", "cn11", "cn12", "cn13", "cn16"))
q("products_using", "p172 is short this week - which products are affected?", pattern=exactly("cn2", "cn16", "cn17"))
q("products_using", "Where is the conical spring p122 used?", pattern=exactly("cn5", "cn8"))
q("products_using", "Which products take a lock nut?", pattern=exactly("prv1", "cn9"))

# ---- loose_step
q("loose_step", "On prv1, the bit where the stem goes through the guide bushing into the body - how long is that?",
  pattern=r"\b147\b")
q("loose_step", "What tool is used on prv1 where the bonnet gets put over the spring assembly?",
  all=["general tool"], none=["thread tightening"])
q("loose_step", "cn10, the step where the small pin goes into the side hole of the connecting rod: what's the pin's part number?",
  ids=["p162"])
q("loose_step", "Which step number on cn5 is the one where the plug is pressed home on the tooling, and what tool does it take?",
  all=["pressing tool"], pattern=r"\b3\b|\bthird\b")
q("loose_step", "On cn9, where the retaining ring gets fitted into the seat's groove - which ring part is that?",
  ids=["p165"])
q("loose_step", "prv1: for the job where the O-ring goes onto the valve stem, which parts do I need?",
  ids=["p208", "p209"])

# ---- part_ref
q("part_ref", "what is p212?", all=["lock nut"])
q("part_ref", "How many of p157 go into cn10?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "Found a loose p147 at the bench. What is it and which product is it for?",
  all=["valve sleeve"], pattern=exactly("cn7"))
q("part_ref", "In which prv1 operations is p203 used?",
  all=["valve body", "Press-fit valve seat", "Press-fit guide bushing", "Install stem assembly"])
q("part_ref", "What's p11 for?", all=["O-ring"], pattern=exactly("cn3"))

# ---- refuse (the documents cannot answer; no part ID in the question)
q("refuse", "What torque value do we set for the Apply torque step on cn1?", refuse=True)
q("refuse", "How long does it take to assemble one cn3?", refuse=True)
q("refuse", "How many seconds is the spring step on cn14?", refuse=True)
q("refuse", "What's the first step for cn20?", refuse=True)
q("refuse", "What torque does op 70 on prv1 call for, in N-m?", refuse=True)
q("refuse", "Which grease should go on the O-rings for cn2?", refuse=True)
q("refuse", "What material is the prv1 valve body made of?", refuse=True)
q("refuse", "What's the scrap rate on the cn12 line?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(r) + "\n" for r in Q), encoding="utf-8")
print(len(Q), "questions ->", out)
