"""Write questions.jsonl for held-out set blind151 (docs/data_valve.txt, the paper's valve document, unchanged).

Expectations follow `kb show cnN --json` (document order as precedence, no times stored)."""
import json
from pathlib import Path


def prods(yes, no=()):
    """Whole-word product pattern: every product in `yes` named, none of `no`."""
    return "(?s)^" + "".join(rf"(?=.*\b{p}\b)" for p in yes) + "".join(rf"(?!.*\b{p}\b)" for p in no)


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "What is the opening operation on check valve cn3?", all=["Install steel ball"])
q("first_last", "Which operation closes out the relief valve cn10 procedure?", all=["Install set screw"])
q("first_last", "cn18 - what's the final step?", all=["Apply torque"])
q("first_last", "For cn7, what gets done first?", all=["Install O-ring"])
q("first_last", "Please confirm the last operation listed for cn9.", all=["Install lock nut"])
q("first_last", "Which step starts the cn14 assembly off?", all=["Install spring"])

# product_tools (5)
q("product_tools", "Which tools does the cn5 check valve call for?",
  all=["general tool", "pressing tool", "O-ring installation tool"], none=["thread tightening"])
q("product_tools", "List every tool needed to build cn12.",
  all=["O-ring tool", "general tool", "thread tool"], none=["thread tightening", "pressing"])
q("product_tools", "What tooling is required across the whole of cn18?",
  all=["O-ring tool", "general tool", "thread tightening tool"], none=["pressing", "O-ring installation"])
q("product_tools", "Tools for cn14, all of them please.",
  all=["general tool", "pressing tool"], none=["thread tightening", "O-ring"])
q("product_tools", "Which tools are used on relief valve cn9?",
  all=["O-ring tool", "O-ring installation tool", "general tool", "thread tightening tool"], none=["pressing"])

# product_parts (4)
q("product_parts", "Give me the complete list of part numbers in cn14.", ids=["p158", "p159", "p160", "p161"])
q("product_parts", "What parts go into check valve cn5?", ids=["p116", "p118", "p120", "p122", "p178"])
q("product_parts", "Which components are consumed building cn19?", ids=["p126", "p163", "p164", "p173", "p174", "p180"])
q("product_parts", "Bill of materials for cn7?", ids=["p93", "p101", "p129", "p147", "p152"])

# before_after (7): document order (the KB stores a chain 1-2-...-n)
q("before_after", "In cn3, which operation directly follows Install spring?",
  all=["Rotate valve seat"], none=["Apply torque"])
q("before_after", "On cn8, what is done immediately before the threaded plug goes in?",
  all=["Install valve core"], none=["Install conical spring"])
q("before_after", "Everything that has to be finished before the Install pin step on cn14?",
  all=["Install spring", "Install steel ball", "Install valve body"])
q("before_after", "cn19: which step comes next once the conical valve sleeve is installed?",
  all=["Install plug"], none=["Apply torque", "Pre-tighten"])
q("before_after", "Which operations remain after Press-fit threaded plug on cn5?",
  all=["Install O-ring"], none=["Install valve core", "Install valve seat"])
q("before_after", "Does Install connecting rod come ahead of Apply torque in the cn10 sequence?", yes=True)
q("before_after", "For cn1, list every step that precedes Install plug.",
  all=["Install O-ring", "Install valve core", "Install spring"], none=["Apply torque", "Pre-tighten"])

# times (7): the document states no times - refusals only
q("times", "How many seconds does Apply torque take on cn1?", refuse=True)
q("times", "What is the total cycle time for relief valve cn9?", refuse=True)
q("times", "How long is step 3 of cn5?", refuse=True)
q("times", "Total assembly time for cn18, please.", refuse=True)
q("times", "How much time is allowed for the O-ring fitting at the start of cn13?", refuse=True)
q("times", "Is pressing the pin into the valve body on cn14 done in under 30 seconds?", refuse=True)
q("times", "In minutes, how long does the set screw step on cn10 take?", refuse=True)

# counts (6)
q("counts", "How many steps are in the cn10 procedure?", pattern=r"\b(12|twelve)\b")
q("counts", "Number of operations for cn9?", pattern=r"\b(10|ten)\b")
q("counts", "How many O-rings go into relief valve cn9 altogether?", pattern=r"\b(3|three)\b")
q("counts", "How many different tools are used on cn5?", pattern=r"\b(3|three)\b")
q("counts", "How many times is an O-ring fitted in the cn18 sequence?", pattern=r"\b(3|three)\b")
q("counts", "What's the step count for cn6?", pattern=r"\b(4|four)\b")

# products_using (6)
q("products_using", "Which valves use the thread tool?", pattern=prods(["cn12"], ["cn1", "cn13", "cn18"]))
q("products_using", "Which products call for the pressing tool?",
  pattern=prods(["cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"], ["cn1", "cn9", "cn18"]))
q("products_using", "Which valves have part p175 in them?",
  pattern=prods(["cn1", "cn9", "cn11", "cn12", "cn13", "cn16"], ["cn2", "cn17"]))
q("products_using", "Where is p122 used?", pattern=prods(["cn5", "cn8"], ["cn6"]))
q("products_using", "List the products that include p172.", pattern=prods(["cn2", "cn16", "cn17"], ["cn1"]))
q("products_using", "Which assemblies is p159 fitted to?", pattern=prods(["cn14", "cn15"], ["cn16"]))

# loose_step (6)
q("loose_step", "On cn5, for the bit where the threaded plug gets pressed into place, which tool do I need?",
  all=["pressing tool"])
q("loose_step", "cn10: when the little steel ball is pressed into the spring seat side hole, which parts are involved?",
  ids=["p140", "p181"])
q("loose_step", "What tool is used on cn9 where the lock nut goes onto the adjusting screw?",
  all=["thread tightening tool"])
q("loose_step", "For cn19, what tool is used when the conical valve sleeve is put into the outer valve seat?",
  all=["general tool"], none=["thread tightening"])
q("loose_step", "cn18: the step where the conical valve core is pushed onto the valve seat - which part numbers?",
  ids=["p100", "p148"])
q("loose_step", "In cn3, what is the step called where the whole previous assembly is fitted into the valve seat?",
  all=["Rotate valve seat"])

# part_ref (5)
q("part_ref", "What is p181?", all=["steel ball"])
q("part_ref", "How many of p157 are fitted on cn10?", pattern=r"\b(2|two)\b")
q("part_ref", "What is part p97, and which valve is it on?", all=["lock nut"], pattern=r"\bcn9\b")
q("part_ref", "p164 - what part is that?", all=["conical valve sleeve"])
q("part_ref", "What does p152 refer to in cn7?", all=["conical spring"])

# refuse (8): no part ID in the question, nothing in the document answers it
q("refuse", "What torque value is specified for the Apply torque step on cn1?", refuse=True)
q("refuse", "Who supplies the steel balls for cn14?", refuse=True)
q("refuse", "What material is the valve housing on cn2 made of?", refuse=True)
q("refuse", "Which workstation does cn7 run on?", refuse=True)
q("refuse", "What does the plug for cn19 cost?", refuse=True)
q("refuse", "Which grease is applied to the O-rings on cn13?", refuse=True)
q("refuse", "How many operators are needed for the cn9 line?", refuse=True)
q("refuse", "What is the first step of check valve cn20?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(x) + "\n" for x in Q))
print(len(Q), "questions")
