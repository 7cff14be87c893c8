"""Write questions.jsonl for the held-out set blind479 (docs/data_valve.txt, products cn1-cn19).

Expectations follow docs/data_valve.txt and what `kb show cnN --json` stores: steps in document order
(no predecessors given, a chain), no times anywhere (time questions are refusals).
Run: python make_questions.py   (writes questions.jsonl next to this file)
"""
import json
import re
from pathlib import Path

PRODUCTS = [f"cn{i}" for i in range(1, 20)]


def products(*using):
    """A pattern: every product in `using` named as a whole word, no other product of the document named."""
    pos = "".join(rf"(?=.*\b{p}\b)" for p in using)
    neg = "".join(rf"(?!.*\b{p}\b)" for p in PRODUCTS if p not in using)
    return "(?s)^" + pos + neg


def num(n, word):
    return rf"\b({n}|{word})\b"


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# ---- first_last (6)
q("first_last", "What's the very first thing done when building cn3?", all=["Install steel ball"])
q("first_last", "Which operation finishes off the relief valve cn9?", all=["Install lock nut"])
q("first_last", "last step on cn10?", all=["Install set screw"])
q("first_last", "For the check valve cn5, what operation do you start with?", all=["Install valve core"])
q("first_last", "When cn8 is almost done, what's the final operation?", all=["Install valve seat"])
q("first_last", "Where does the cn14 assembly begin - what is step one?", all=["Install spring"], none=["Install pin"])

# ---- product_tools (5)
q("product_tools", "Which tools do I need at hand to assemble cn1?",
  all=["O-ring tool", "O-ring installation tool", "general tool", "thread tightening tool"], none=["pressing tool"])
q("product_tools", "List the tooling used for check valve cn12.",
  all=["O-ring tool", "general tool", "thread tool"],
  none=["thread tightening tool", "O-ring installation tool", "pressing tool"])
q("product_tools", "what tools go into building cn5",
  all=["general tool", "pressing tool", "O-ring installation tool"], none=["thread tightening tool", "O-ring tool"])
q("product_tools", "Give me every tool the relief valve cn10 calls for.",
  all=["O-ring installation tool", "pressing tool", "general tool", "thread tightening tool"], none=["O-ring tool"])
q("product_tools", "Is there a list of the tools for cn14? I need all of them.",
  all=["general tool", "pressing tool"],
  none=["thread tightening tool", "O-ring installation tool", "O-ring tool"])

# ---- product_parts (4)
q("product_parts", "Which part numbers make up cn5?", ids=["p118", "p122", "p116", "p120", "p178"])
q("product_parts", "What parts do I have to pick for one cn7?", ids=["p93", "p152", "p147", "p129", "p101"])
q("product_parts", "Give me the full parts list for check valve cn19.",
  ids=["p174", "p126", "p180", "p163", "p173", "p164"])
q("product_parts", "All the components that go into relief valve cn9, please.",
  ids=["p173", "p99", "p175", "p135", "p171", "p165", "p137", "p136", "p96", "p97"], all=["HT-01-024-B"])

# ---- before_after (7), document order (the KB stores a chain)
q("before_after", "On cn6, what comes right after Install threaded plug?",
  all=["Install O-ring"], none=["Install valve core", "Install valve seat"])
q("before_after", "Before the torque is applied on cn3, which steps have to be done already?",
  all=["Install steel ball", "Install spring", "Rotate valve seat"], none=["Install O-ring"])
q("before_after", "Once the valve core is in on cn7, what is still left to do?",
  all=["Install valve seat", "Install valve sleeve"], none=["Install O-ring", "Install spring"])
q("before_after", "On cn10, what's done directly before step 12?",
  all=["Component assembly"], none=["Install adjusting pin", "Install pin"])
q("before_after", "Which step follows the retaining ring on cn9?",
  all=["Install spring"], none=["Install valve seat", "Component assembly"])
q("before_after", "What all has to happen on cn18 before the plug gets screwed in?",
  all=["Install O-ring", "Install conical valve core"], none=["Apply torque"])
q("before_after", "cn19: what do we do just before applying the torque?",
  all=["Pre-tighten plug"], none=["Install conical valve sleeve"])

# ---- times (7): the document gives no times at all -> refusals
q("times", "How long does the Apply torque step take on cn1?", refuse=True)
q("times", "What is the total assembly time for relief valve cn10?", refuse=True)
q("times", "how many seconds is step 3 on cn5", refuse=True)
q("times", "How long should pressing the pin into the valve body take on cn14?", refuse=True)
q("times", "What's the cycle time of cn18 in minutes?", refuse=True)
q("times", "Roughly how much time goes into fitting the three O-rings at the start of cn19?", refuse=True)
q("times", "From the first O-ring to the lock nut, how long does cn9 take altogether?", refuse=True)

# ---- counts (6)
q("counts", "How many steps are there in the cn9 process?", pattern=num(10, "ten"))
q("counts", "Number of operations for relief valve cn10?", pattern=num(12, "twelve"))
q("counts", "cn16 - how many steps does it have?", pattern=num(8, "eight"))
q("counts", "How many O-rings get fitted on cn18?", pattern=num(3, "three"))
q("counts", "How many different tools does cn1 use?", pattern=num(4, "four"))
q("counts", "How many parts go into a cn5?", pattern=num(5, "five"))

# ---- products_using (6)
q("products_using", "Which products use O-ring p175?",
  pattern=products("cn1", "cn9", "cn11", "cn12", "cn13", "cn16"))
q("products_using", "Where is the pressing tool needed - which valves?",
  pattern=products("cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"))
q("products_using", "What valves is p172 fitted to?", pattern=products("cn2", "cn16", "cn17"))
q("products_using", "Which products need valve body p159?", pattern=products("cn14", "cn15"))
q("products_using", "Is the conical spring p122 used in more than one product? Which ones?",
  pattern=products("cn5", "cn8"))
q("products_using", "which assemblies take p173", pattern=products("cn9", "cn19"))

# ---- loose_step (6)
q("loose_step", "On cn10, which step is the one where the little pin goes through the side hole of the connecting rod?",
  all=["Install pin"])
q("loose_step", "At what point on cn5 does the threaded plug get pressed home?", all=["Press-fit threaded plug"])
q("loose_step", "On cn9, which step puts the nut on the adjusting screw?", all=["Install lock nut"])
q("loose_step", "cn12: the bit where the main valve sleeve is snugged up before it gets torqued - which step is that?",
  all=["Pre-tighten main valve sleeve"])
q("loose_step", "In cn3, which step pushes the whole ball-and-spring assembly into the valve seat?",
  all=["Rotate valve seat"])
q("loose_step", "On cn18, where does the conical core go into the seat?", all=["Install conical valve core"])

# ---- part_ref (5)
q("part_ref", "What is p181 for?", all=["steel ball"], pattern=r"\bcn10\b")
q("part_ref", "How many of part p157 are needed?", pattern=num(2, "two"))
q("part_ref", "what's p100", all=["conical valve core"])
q("part_ref", "Where does part p165 get fitted?", all=["retaining ring"], pattern=r"\bcn9\b")
q("part_ref", "In which step is p144 put in?", all=["connecting rod"], pattern=r"\b7\b")

# ---- refuse (8): nothing in the document answers these
q("refuse", "What torque value should I set for the Apply torque step on cn1?", refuse=True)
q("refuse", "Who supplies the O-rings for cn2?", refuse=True)
q("refuse", "What does it cost to build one cn4?", refuse=True)
q("refuse", "How many operators staff the cn9 line?", refuse=True)
q("refuse", "What opening pressure is the relief valve cn10 set to?", refuse=True)
q("refuse", "Which workstation is cn6 built at?", refuse=True)
q("refuse", "Show me the assembly steps for cn20.", refuse=True)
q("refuse", "What material is the valve body of cn14 made from?", refuse=True)

PART = re.compile(r"\bp\d+\b", re.IGNORECASE)
for row in Q:
    if row["expect"].get("refuse"):
        assert not PART.search(row["question"]), row
out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(r) + "\n" for r in Q), encoding="utf-8")
print(len(Q), "questions ->", out)
