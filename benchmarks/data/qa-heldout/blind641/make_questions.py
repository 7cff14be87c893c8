"""Write questions.jsonl for the held-out set blind641 (the paper's valve document, data_valve.txt).

Expectations follow docs/data_valve.txt as `kb show cnN --json` stores it: no times anywhere (time
questions are refusals), precedence = document order only.
"""
import json
import re
from pathlib import Path

ALL = [f"cn{i}" for i in range(1, 20)]


def only(*products):
    """A pattern: every one of `products` named (whole word), no other cn product named."""
    others = [p for p in ALL if p not in products]
    pos = "".join(rf"(?=[\s\S]*\b{p}\b)" for p in products)
    neg = r"(?![\s\S]*\bcn(?:" + "|".join(re.escape(p[2:]) for p in others) + r")\b)"
    return "^" + pos + neg


def num(n):
    return rf"\b{n}\b"


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "what's the first thing we do on cn5?", all=["Install valve core"])
q("first_last", "Last op on cn9?", all=["Install lock nut"])
q("first_last", "cn10 - what do we finish off with", all=["Install set screw"])
q("first_last", "How does cn18 start and what's the final step", all=["Install O-ring", "Apply torque"])
q("first_last", "which operation opens the cn14 process?", all=["Install spring"], none=["Install pin", "Install valve body"])
q("first_last", "what's the very last thing done on a cn7", all=["Install valve sleeve"])

# product_tools (5)
q("product_tools", "what tools do I need for cn12", all=["O-ring tool", "general tool", "thread tool"],
  none=["thread tightening tool", "pressing tool", "O-ring installation tool"])
q("product_tools", "Tool list for the cn5 valve please", all=["general tool", "pressing tool", "O-ring installation tool"],
  none=["thread tightening tool", "O-ring tool"])
q("product_tools", "which tools get used building cn9?",
  all=["O-ring tool", "O-ring installation tool", "general tool", "thread tightening tool"], none=["pressing tool"])
q("product_tools", "cn10 tooling - everything we need at the bench",
  all=["O-ring installation tool", "pressing tool", "general tool", "thread tightening tool"],
  none=["O-ring tool"])
q("product_tools", "What tools does cn14 call for?", all=["general tool", "pressing tool"],
  none=["thread tightening tool", "O-ring"])

# product_parts (4)
q("product_parts", "all the parts for cn1?", ids=["p175", "p111", "p113", "p109", "p115", "p167"])
q("product_parts", "Give me the part numbers that go into cn7", ids=["p93", "p152", "p147", "p129", "p101"])
q("product_parts", "what parts are on the cn18 kit list", ids=["p94", "p148", "p92", "p95", "p100", "p146"])
q("product_parts", "parts needed for relief valve cn9, full list",
  ids=["p173", "p99", "p175", "p135", "p171", "p165", "p137", "p136", "p96", "p97"], all=["HT-01-024-B"])

# before_after (7)
q("before_after", "on cn1, once the spring is in, what comes next?", all=["Install plug"],
  none=["Pre-tighten", "Apply torque"])
q("before_after", "what has to be done already before we torque up cn3",
  all=["Install steel ball", "Install spring", "Rotate valve seat"], none=["Install O-ring"])
q("before_after", "cn5: threaded plug is pressed in, what's after that", all=["Install O-ring"],
  none=["Install valve core", "Install valve seat"])
q("before_after", "Which step comes just before the lock nut goes on cn9?", all=["adjusting screw seat"],
  none=["Component assembly", "Install retaining ring", "Install O-ring"])
q("before_after", "everything that's left to do on cn10 after the connecting rod is in",
  all=["Apply torque", "Install adjusting pin", "Install pin", "Component assembly", "Install set screw"],
  none=["Install conical spring", "Install spring seat", "Install steel ball"])
q("before_after", "cn18 - what gets done before the conical valve core goes in", all=["Install O-ring"],
  none=["Install plug", "Apply torque"])
q("before_after", "cn16, the plug goes in after the spring seat, right?", yes=True)

# times (7): the document gives no times -> refusals
q("times", "How long does the torque step take on cn1?", refuse=True)
q("times", "total assembly time for cn10?", refuse=True)
q("times", "what's the time for step 3 on cn5", refuse=True)
q("times", "how many seconds to press the pin into cn14", refuse=True)
q("times", "Cycle time of cn9 and of cn13?", refuse=True)
q("times", "how long do the o-ring steps on cn18 take altogether", refuse=True)
q("times", "minutes for dropping the steel ball in on cn3?", refuse=True)

# counts (6)
q("counts", "how many steps in cn10", pattern=num(12))
q("counts", "Number of operations for cn9?", pattern=num(10))
q("counts", "how many parts does cn5 use", pattern=num(5))
q("counts", "cn12 - how many different tools?", pattern=num(3))
q("counts", "How many O-rings go on a cn19", pattern=num(3))
q("counts", "how many set screws does cn10 need", pattern=num(2))

# products_using (6)
q("products_using", "which valves use the thread tool?", pattern=only("cn12"))
q("products_using", "What products take O-ring p175", pattern=only("cn1", "cn9", "cn11", "cn12", "cn13", "cn16"))
q("products_using", "where is plug p110 used", pattern=only("cn2", "cn17"))
q("products_using", "which of the valves need the pressing tool?",
  pattern=only("cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"))
q("products_using", "Which products use conical spring p122?", pattern=only("cn5", "cn8"))
q("products_using", "O-ring p172 - which products is that in", pattern=only("cn2", "cn16", "cn17"))

# loose_step (6)
q("loose_step", "on cn5 the bit where the threaded plug gets pressed home, which tool is that?", all=["pressing tool"])
q("loose_step", "cn10, where the little pin goes into the connecting rod side hole - what part number is the pin?",
  all=["p162"])
q("loose_step", "what step number is the retaining ring on cn9", pattern=num(4))
q("loose_step", "cn7 when the valve sleeve gets pressed into the main seat: which step is that and what tool",
  all=["pressing tool"], pattern=num(5))
q("loose_step", "On cn9 the spring going onto the spring seat, which spring is it?", all=["HT-01-024-B"])
q("loose_step", "cn8, the O-ring that goes on the seat's big outer end - which O-ring?", all=["p178"])

# part_ref (5)
q("part_ref", "what's p181?", all=["steel ball"], pattern=r"\bcn10\b")
q("part_ref", "how many p157 do we need", pattern=num(2))
q("part_ref", "p164 - what is it and which valve is it in", all=["conical valve sleeve"], pattern=r"\bcn19\b")
q("part_ref", "Which step uses p97?", all=["lock nut"], pattern=r"\bcn9\b")
q("part_ref", "what is part p11 for", all=["O-ring"], pattern=r"\bcn3\b")

# refuse (8): nothing in the documents answers these
q("refuse", "what torque value for the torque step on cn1?", refuse=True)
q("refuse", "steps for cn20?", refuse=True)
q("refuse", "what's the cracking pressure on cn4", refuse=True)
q("refuse", "which grease do we put on the O-rings for cn2", refuse=True)
q("refuse", "How much does a cn18 cost to build?", refuse=True)
q("refuse", "who supplies the conical springs for cn5", refuse=True)
q("refuse", "what material is the cn11 valve housing made of", refuse=True)
q("refuse", "how many operators do we put on the cn7 line and what station does it run on", refuse=True)

for row in Q:
    if row["expect"].get("refuse"):
        assert not re.search(r"\bp\d+\b", row["question"], re.I), row
out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(r) + "\n" for r in Q), encoding="utf-8")
print(len(Q), "questions ->", out)
