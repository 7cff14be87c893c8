"""Write questions.jsonl for held-out set blind163 (docs/data_valve.txt, the paper's valve document, unchanged).

Expectations follow `kb show cnN --json`: no times anywhere (times questions are refusals), precedence is the
document order (chain 1-2-...-n per product). Product patterns are whole words, so cn1 never matches cn11.
"""
import json
from pathlib import Path

ALL = [f"cn{i}" for i in range(1, 20)]


def products(*yes):
    """Pattern: every product in yes named, no other cn1-cn19 named (whole words)."""
    pos = "".join(rf"(?=.*\b{p}\b)" for p in yes)
    others = "|".join(p[2:] for p in ALL if p not in yes)
    return rf"(?s)^{pos}(?!.*\bcn(?:{others})\b)"


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "cn5 first thing to do is what operation?", all=["valve core"], none=["O-ring"])
q("first_last", "relief valve cn9 finish with which step", all=["lock nut"])
q("first_last", "for cn10 the last step is doing what", all=["set screw"])
q("first_last", "cn14 start from which operation", all=["spring"], none=["Install pin", "valve body"])
q("first_last", "what we do at the very end of cn18", all=["torque"])
q("first_last", "cn7 final operation pls", all=["valve sleeve"])

# product_tools (5)
q("product_tools", "cn12 which tool need to use, all of them",
  all=["O-ring tool", "general tool", "thread tool"], none=["thread tightening", "pressing", "installation tool"])
q("product_tools", "tools list for relief valve cn10?",
  all=["O-ring installation tool", "pressing tool", "general tool", "thread tightening tool"], none=["O-ring tool"])
q("product_tools", "to build cn6 what tool i must prepare",
  all=["general tool", "pressing tool", "O-ring installation tool"], none=["thread tightening", "O-ring tool"])
q("product_tools", "cn11 use what tools in whole process",
  all=["O-ring installation tool", "O-ring tool", "general tool", "thread tightening tool"], none=["pressing"])
q("product_tools", "which tooling the cn14 valve need",
  all=["general tool", "pressing tool"], none=["O-ring", "thread tightening"])

# product_parts (4)
q("product_parts", "the cn1 use which part", ids=["p175", "p111", "p113", "p109", "p115", "p167"])
q("product_parts", "give me all part number for cn7", ids=["p93", "p152", "p147", "p129", "p101"])
q("product_parts", "cn19 need what parts to assemble", ids=["p174", "p126", "p180", "p163", "p173", "p164"])
q("product_parts", "bill of material of check valve cn5?", ids=["p118", "p122", "p116", "p120", "p178"])

# before_after (7) - document order, which the KB stores as a chain
q("before_after", "before step 4 of cn1 must do what", all=["spring"], none=["torque", "pre-tighten"])
q("before_after", "in cn10 right after apply torque, which step come next?",
  all=["adjusting pin"], none=["Install connecting rod", "set screw"])
q("before_after", "cn19 before apply torque, all what steps have to be finish",
  all=["O-ring", "conical valve sleeve", "pre-tighten"])
q("before_after", "cn8 after put in the conical spring, next one is?", all=["valve core"], none=["O-ring"])
q("before_after", "after component assembly in cn9 what steps still left to do", all=["adjusting screw", "lock nut"],
  none=["retaining ring"])
q("before_after", "cn16 the step just before install spring seat is which",
  pattern=r"install spring(?! seat)", none=["torque", "pre-tighten"])
q("before_after", "is pre-tighten valve housing done before install plug in cn13?", yes=False)

# times (7) - the document states no times: all refusals
q("times", "cn1 total assembly time how long", refuse=True)
q("times", "step 3 of cn9 take how many second", refuse=True)
q("times", "the apply torque step in cn18 need how much time", refuse=True)
q("times", "cycle time for cn10 all steps together?", refuse=True)
q("times", "how long to press the pin in at cn14", refuse=True)
q("times", "cn5 o-ring step, time is how many minute", refuse=True)
q("times", "which step in cn16 take longest time", refuse=True)

# counts (6)
q("counts", "how many step cn10 have", pattern=r"\b12\b|\btwelve\b")
q("counts", "cn16 total got how many steps", pattern=r"\b8\b|\beight\b")
q("counts", "relief valve cn9 is how many operation", pattern=r"\b10\b|\bten\b")
q("counts", "cn19 use how many kind of tool", pattern=r"\b3\b|\bthree\b")
q("counts", "number of different part in cn5?", pattern=r"\b5\b|\bfive\b")
q("counts", "how many check valve the document have", pattern=r"\b17\b|\bseventeen\b")

# products_using (6)
q("products_using", "which valve need pressing tool", pattern=products("cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"))
q("products_using", "p175 o-ring is use in what products", pattern=products("cn1", "cn9", "cn11", "cn12", "cn13", "cn16"))
q("products_using", "who use part p172", pattern=products("cn2", "cn16", "cn17"))
q("products_using", "conical spring p122 go into which valve", pattern=products("cn5", "cn8"))
q("products_using", "which product have steel ball inside",
  pattern=products("cn3", "cn4", "cn10", "cn11", "cn12", "cn14", "cn15", "cn17"))
q("products_using", "p173 appear in which assembly", pattern=products("cn9", "cn19"))

# loose_step (6)
q("loose_step", "cn5 the bit where threaded plug get pressed in, it is step number what", pattern=r"\b3\b",
  all=["threaded plug"])
q("loose_step", "in cn10 when they stick the small pin through side hole of connecting rod, use what tool",
  all=["general tool"], none=["pressing", "thread tightening"])
q("loose_step", "cn9 retaining ring go in at which step, with what tool", pattern=r"\b4\b",
  all=["O-ring installation tool"])
q("loose_step", "cn18 the step where conical core put into the seat, which part need", ids=["p100", "p148"])
q("loose_step", "for cn7 when the main valve seat get pre-pressed, what part is it", ids=["p101"])
q("loose_step", "cn12 where main sleeve first get tightened a bit before torque, which step",
  pattern=r"\b5\b", all=["pre-tighten"])

# part_ref (5)
q("part_ref", "how many of part p157 i need", all=["set screw"], pattern=r"\b2\b|\btwo\b")
q("part_ref", "p181 is what part", all=["steel ball"], pattern=r"\bcn10\b")
q("part_ref", "what is p165 for", all=["retaining ring"], pattern=r"\bcn9\b")
q("part_ref", "p146 what thing is it and where it used", all=["plug"], pattern=r"\bcn18\b")
q("part_ref", "where p97 get installed", all=["lock nut"], pattern=r"\bcn9\b")

# refuse (8) - nothing in the document answers these; no part ID in the questions
q("refuse", "what torque value for apply torque in cn18, how many N-m", refuse=True)
q("refuse", "who is supplier of o-rings for cn19", refuse=True)
q("refuse", "valve body of cn14 made from what material", refuse=True)
q("refuse", "cn20 how many step it have", refuse=True)
q("refuse", "what is the cost of relief valve cn9", refuse=True)
q("refuse", "cracking pressure of cn3 is how much", refuse=True)
q("refuse", "which grease to put on the o-ring in cn11", refuse=True)
q("refuse", "cn16 line need how many operator", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(x, ensure_ascii=False) + "\n" for x in Q), encoding="utf-8")
print(len(Q), "questions ->", out)
