"""Writes questions.jsonl for held-out set blind194 (written blind; expectations from the documents and `kb show`)."""
import json
import re
from pathlib import Path

PRODUCTS = ["prv1"] + [f"cn{i}" for i in range(1, 20)]


def products(*want):
    """Whole-word pattern: every wanted product named, no other product of the set named."""
    pos = "".join(rf"(?=[\s\S]*\b{p}\b)" for p in want)
    neg = "".join(rf"(?![\s\S]*\b{p}\b)" for p in PRODUCTS if p not in want)
    return "^" + pos + neg


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6) -- the cn valves: document order is the stored order (1->2->...)
q("first_last", "How does the cn5 check valve start off?", all=["Install valve core"])
q("first_last", "final step on cn10?", all=["Install set screw"])
q("first_last", "What's the last thing we do when building the cn9 relief valve?", all=["Install lock nut"])
q("first_last", "Which operation opens the cn14 process?", all=["Install spring"], none=["Install pin"])
q("first_last", "cn18 - what do we finish up with?", all=["Apply torque"], none=["Install plug"])
q("first_last", "Which op is listed at the top of the prv1 work instruction table?", all=["Install seat O-ring"])

# product_tools (5)
q("product_tools", "What tools do I need to put together prv1?",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "list every tool used on check valve cn1",
  all=["O-ring tool", "O-ring installation tool", "general tool", "thread tightening tool"], none=["pressing tool"])
q("product_tools", "Which tooling does the cn7 build call for?",
  all=["O-ring installation tool", "general tool", "pressing tool"], none=["thread tightening tool"])
q("product_tools", "tools for cn12, all of them please",
  all=["O-ring tool", "general tool", "thread tool"], none=["pressing tool", "thread tightening"])
q("product_tools", "What equipment is needed across the whole cn5 assembly?",
  all=["general tool", "pressing tool", "O-ring installation tool"], none=["thread tightening tool"])

# product_parts (4)
q("product_parts", "Give me the full parts list for prv1.",
  ids=[f"p{i}" for i in range(201, 213)])
q("product_parts", "which part numbers go into cn8?", ids=["p178", "p127", "p122", "p128", "p130"])
q("product_parts", "What parts does the cn13 check valve consume?",
  ids=["p175", "p111", "p134", "p131", "p149", "p133", "p168"])
q("product_parts", "bill of materials for cn14 by part number",
  ids=["p161", "p158", "p159", "p160"])

# before_after (7) -- prv1 has a real After column; cn valves only document order
q("before_after", "On prv1, what has to be finished immediately before op 50 can go?",
  all=["Install diaphragm", "Install spring seat"], none=["Tighten lock nut", "Insert valve stem"])
q("before_after", "Everything that must be done, all the way back, before the stem assembly gets installed on prv1?",
  all=["Insert valve stem", "Install stem O-ring", "Press-fit guide bushing"],
  none=["Install seat O-ring", "Press-fit valve seat", "Install diaphragm"])
q("before_after", "prv1: which ops can start right after op 50 is done?",
  all=["Pre-tighten bonnet", "Apply torque"], none=["Tighten lock nut", "Install diaphragm"])
q("before_after", "Which prv1 operations depend on the lock nut being tightened, directly or further down the line?",
  all=["Install diaphragm", "Install spring assembly", "Pre-tighten bonnet", "Apply torque"],
  none=["Install spring seat", "Insert valve stem", "Press-fit guide bushing"])
q("before_after", "What comes straight after fitting the seat O-ring on prv1?",
  all=["Press-fit valve seat"], none=["Install diaphragm", "Install stem O-ring"])
q("before_after", "In cn7, which step sits directly before the valve core goes in?",
  all=["Install spring"], none=["Install valve seat", "Install valve sleeve"])
q("before_after", "cn13: what's the next step once the plug is installed?",
  all=["Pre-tighten valve housing"], none=["Install spring", "Install valve core"])

# times (7) -- prv1 only (seconds as stored)
q("times", "How long does op 90 take on prv1?", pattern=r"\b138\b")
q("times", "time for pre-tightening the bonnet on prv1?", pattern=r"\b67\b")
q("times", "What's the total assembly time for prv1 if you add every operation up?",
  pattern=r"\b1,?135\b|\b18\.9\d*\s*min")
q("times", "How many seconds does it take to press the guide bushing into the body (prv1)?", pattern=r"\b102\b")
q("times", "prv1 op 110 duration", pattern=r"\b147\b")
q("times", "How long to seat the spring seat on the pressure spring for prv1?", pattern=r"\b94\b")
q("times", "What do ops 60 and 70 on prv1 take together?", pattern=r"\b145\b")

# counts (6)
q("counts", "How many operations are in the prv1 routing?", pattern=r"\b12\b")
q("counts", "How many steps does relief valve cn9 have?", pattern=r"\b10\b")
q("counts", "how many set screws go into cn10?", pattern=r"\b2\b|\btwo\b")
q("counts", "How many different tools does prv1 use?", pattern=r"\b4\b|\bfour\b")
q("counts", "How many O-rings get fitted on cn18?", pattern=r"\b3\b|\bthree\b")
q("counts", "Number of distinct parts in the cn8 check valve?", pattern=r"\b5\b|\bfive\b")

# products_using (6)
q("products_using", "Which valves use O-ring p175?", pattern=products("cn1", "cn9", "cn11", "cn12", "cn13", "cn16"))
q("products_using", "Where is p178 used?", pattern=products("cn5", "cn8"))
q("products_using", "which products need the valve body p159", pattern=products("cn14", "cn15"))
q("products_using", "What products is O-ring p173 fitted to?", pattern=products("cn9", "cn19"))
q("products_using", "Which assemblies call for p172?", pattern=products("cn2", "cn16", "cn17"))
q("products_using", "Which products take the valve body p203?", pattern=products("prv1"))

# loose_step (6)
q("loose_step", "On prv1, which op is the one where the bushing gets pressed into the body?",
  pattern=r"Press-fit guide bushing|\bop\s*100\b")
q("loose_step", "What tool do I grab for the bit where the stem goes into the core on prv1?",
  all=["general tool"], none=["pressing tool"])
q("loose_step", "prv1 - how long is the step where the seat is pushed into the body until it bottoms out?",
  pattern=r"\b82\b")
q("loose_step", "For cn10, what tool is used when the little pin goes through the side hole of the connecting rod?",
  all=["general tool"], none=["thread tightening tool", "pressing tool"])
q("loose_step", "cn9: which part is fitted when the retaining ring goes into the groove?", ids=["p165"])
q("loose_step", "Which tool presses the threaded plug home on cn5?", all=["pressing tool"], none=["general tool"])

# part_ref (5)
q("part_ref", "What is p204?", all=["diaphragm"])
q("part_ref", "what's p130 for", all=["threaded plug"])
q("part_ref", "How many of p157 go into cn10?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "Which prv1 step uses p211?", all=["guide bushing"])
q("part_ref", "p165 - what part is that?", all=["retaining ring"])

# refuse (8) -- nothing in the documents answers these
q("refuse", "How long does the apply torque step take on cn1?", refuse=True)
q("refuse", "What's the total assembly time of the cn9 relief valve?", refuse=True)
q("refuse", "What torque value is specified for op 70 on prv1?", refuse=True)
q("refuse", "Who supplies the diaphragm for prv1?", refuse=True)
q("refuse", "What is the cycle time of cn14?", refuse=True)
q("refuse", "How many operators staff the prv1 line?", refuse=True)
q("refuse", "How much does the bonnet cost?", refuse=True)
q("refuse", "What steps does product cn20 have?", refuse=True)

for row in Q:
    if "pattern" in row["expect"]:
        re.compile(row["expect"]["pattern"])
    if row["category"] == "refuse":
        assert not re.search(r"\bp\d+\b", row["question"], re.I), row
out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(r) + "\n" for r in Q))
print(len(Q), "questions")
