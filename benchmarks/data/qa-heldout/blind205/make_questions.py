"""Write questions.jsonl for the blind205 held-out set (data_valve.txt, check/relief valves cn1-cn19).

Expectations follow data_valve.txt and what `kb show cnN --json` stores: steps in document order (the KB
chains them 1->2->...), no times anywhere (so time questions are refusals), part IDs as `p<digits>`.
"""
import json
from pathlib import Path

ALL = range(1, 20)


def products(*pos):
    """Whole-word pattern: every product in pos named, no other cnN named."""
    p = "^" + "".join(rf"(?=[\s\S]*\bcn{n}\b)" for n in pos)
    return p + "".join(rf"(?![\s\S]*\bcn{n}\b)" for n in ALL if n not in pos)


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "cn5 what is first thing to do?", all=["Install valve core"])
q("first_last", "last step for valve 18?", all=["Apply torque"])
q("first_last", "how i start the cn14", all=["Install spring"])
q("first_last", "valve 10 we finish with which step", all=["set screw"])
q("first_last", "the cn7, final operation pls", all=["Install valve sleeve"])
q("first_last", "what we do first on cn3", all=["steel ball"])

# product_tools (5)
q("product_tools", "which tools i need for cn1",
  all=["O-ring tool", "O-ring installation tool", "general tool", "thread tightening tool"], none=["pressing tool"])
q("product_tools", "tools for valve 5?",
  all=["general tool", "pressing tool", "O-ring installation tool"], none=["thread tightening"])
q("product_tools", "cn12 what tool list", all=["O-ring tool", "general tool", "thread tool"], none=["pressing tool"])
q("product_tools", "what tooling is used to build the cn14", all=["general tool", "pressing tool"],
  none=["O-ring", "thread"])
q("product_tools", "valve 18 - all the tools", all=["O-ring tool", "general tool", "thread tightening tool"],
  none=["pressing tool", "installation tool"])

# product_parts (4)
q("product_parts", "give me all parts numbers for cn1", ids=["p175", "p111", "p113", "p109", "p115", "p167"])
q("product_parts", "what parts go in valve 8", ids=["p178", "p127", "p122", "p128", "p130"])
q("product_parts", "cn19 part list?", ids=["p174", "p126", "p180", "p163", "p173", "p164"])
q("product_parts", "which components i must pick for the cn13", ids=["p175", "p111", "p134", "p131", "p149", "p133", "p168"])

# before_after (7) - document order, the KB chains the steps
q("before_after", "cn5, after we press the threaded plug what is next?", all=["Install O-ring"],
  none=["Install valve core", "Install valve seat"])
q("before_after", "valve 7: what has to be done before i put in the valve core?", all=["Install O-ring", "Install spring"],
  none=["Install valve seat", "Install valve sleeve"])
q("before_after", "cn18 which step is right before apply torque", all=["Install plug"],
  none=["conical valve core"])
q("before_after", "on cn10 what comes directly after the connecting rod step", all=["Apply torque"],
  none=["Install adjusting pin", "Component assembly", "Install set screw"])
q("before_after", "cn9 retaining ring done, next step?", all=["Install spring"],
  none=["Component assembly", "Install lock nut"])
q("before_after", "in cn14 when steel ball is in, what steps still left", all=["Install valve body", "Install pin"],
  none=["Install spring"])
q("before_after", "cn1 - torque must be applied before the last o-ring go on?", yes=True)

# times (7) - the document states no times: refusals
q("times", "how long the apply torque step take on cn1", refuse=True)
q("times", "total assembly time valve 9?", refuse=True)
q("times", "cn5 press fit - how many seconds?", refuse=True)
q("times", "whats the cycle time for cn19", refuse=True)
q("times", "how many minutes for putting o-ring on the valve seat in cn8", refuse=True)
q("times", "time for whole cn10 assembly, all steps together", refuse=True)
q("times", "step 3 of cn12 duration", refuse=True)

# counts (6)
q("counts", "how many steps cn9 has", pattern=r"\b10\b|\bten\b")
q("counts", "number of operations for valve 16?", pattern=r"\b8\b|\beight\b")
q("counts", "how many different tools on cn5", pattern=r"\b3\b|\bthree\b")
q("counts", "cn10 how many set screw i put", pattern=r"\b2\b|\btwo\b")
q("counts", "how many o-rings in the cn18", pattern=r"\b3\b|\bthree\b")
q("counts", "valve 8 has how many part", pattern=r"\b5\b|\bfive\b")

# products_using (6)
q("products_using", "which valves need the pressing tool", pattern=products(5, 6, 7, 8, 10, 14, 15))
q("products_using", "where is p175 used", pattern=products(1, 9, 11, 12, 13, 16))
q("products_using", "p122 conical spring goes in which products?", pattern=products(5, 8))
q("products_using", "what valves use o-ring p172", pattern=products(2, 16, 17))
q("products_using", "p173 in which valve", pattern=products(9, 19))
q("products_using", "plug p110, which product uses it", pattern=products(2, 17))

# loose_step (6)
q("loose_step", "cn5 the bit where threaded plug get pressed in, what tool?", all=["pressing tool"])
q("loose_step", "in cn10 when we push the small pin in the side hole of rod, which step number is that?",
  pattern=r"\bstep\s*#?10\b|\b10\b")
q("loose_step", "valve 9, putting the lock nut on the adjusting screw - which tool", all=["thread tightening tool"])
q("loose_step", "cn18 where conical core goes into the seat, what part numbers?", ids=["p100", "p148"])
q("loose_step", "cn3 the step where whole thing from before goes in the valve seat, which step it is",
  pattern=r"rotate valve seat|\bstep\s*#?3\b")
q("loose_step", "cn7 pressing the sleeve into main seat is which step", pattern=r"install valve sleeve|\bstep\s*#?5\b")

# part_ref (5)
q("part_ref", "what is p181", all=["steel ball"])
q("part_ref", "how many of p157 needed", pattern=r"\b2\b|\btwo\b")
q("part_ref", "p164 what it is, where it go", all=["conical valve sleeve"], pattern=r"\bcn19\b")
q("part_ref", "p97 is for which valve", all=["lock nut"], pattern=r"\bcn9\b")
q("part_ref", "part p130 used in what step", all=["threaded plug"], pattern=r"\bcn8\b")

# refuse (8) - the document cannot answer; no part ID in the question
q("refuse", "what torque value for the apply torque on cn1, in Nm", refuse=True)
q("refuse", "who is supplier of the o-rings", refuse=True)
q("refuse", "how much cost one cn7 valve", refuse=True)
q("refuse", "which grease we use on the o-ring for cn2", refuse=True)
q("refuse", "cn13 is built at which station", refuse=True)
q("refuse", "cn20 first step?", refuse=True)
q("refuse", "at what pressure the relief valve cn9 opens", refuse=True)
q("refuse", "steel ball in cn3 is made of what material", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(x) + "\n" for x in Q))
print(len(Q), "questions ->", out)
