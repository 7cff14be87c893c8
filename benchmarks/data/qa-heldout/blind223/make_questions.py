"""Write questions.jsonl for the held-out set blind223 (documents: docs/data_valve.txt, unchanged).

Expectations follow the document and what `kb show cn<N> --json` stores: 19 valves cn1-cn19, steps in
document order (no predecessors), no times anywhere, so time questions are refusals.
"""
import json
from pathlib import Path

PRODUCTS = [f"cn{i}" for i in range(1, 20)]


def products(*used):
    """A whole-word pattern: every product in `used` named, no other product named."""
    ahead = "".join(rf"(?=.*\b{p}\b)" for p in used)
    not_ahead = "".join(rf"(?!.*\b{p}\b)" for p in PRODUCTS if p not in used)
    return "(?s)^" + ahead + not_ahead


def num(n, word):
    return rf"\b({n}|{word})\b"


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "What's the very first thing done when assembling check valve cn3?", all=["Install steel ball"])
q("first_last", "cn10 - which operation closes out the assembly?", all=["Install set screw"])
q("first_last", "last op on cn7?", all=["Install valve sleeve"])
q("first_last", "For cn14, where does the build start, what is step one?", all=["Install spring"])
q("first_last", "What is the final operation in the process for check valve cn19?", all=["Apply torque"])
q("first_last", "Which operation do we begin cn6 with?", all=["Install valve core"])

# product_tools (5)
q("product_tools", "List every tool needed to build cn5.",
  all=["general tool", "pressing tool", "O-ring installation tool"], none=["thread tightening"])
q("product_tools", "Which tools show up anywhere in the cn12 instructions?",
  all=["O-ring tool", "general tool", "thread tool"], none=["thread tightening", "pressing", "O-ring installation"])
q("product_tools", "I'm kitting the bench for cn18, what tools do I have to put out?",
  all=["O-ring tool", "general tool", "thread tightening tool"], none=["pressing", "O-ring installation"])
q("product_tools", "tools for cn14?", all=["general tool", "pressing tool"], none=["thread tightening", "O-ring"])
q("product_tools", "What tooling does relief valve cn10 call for, taking all of its steps together?",
  all=["O-ring installation tool", "pressing tool", "general tool", "thread tightening tool"], none=["O-ring tool"])

# product_parts (4)
q("product_parts", "Give me the complete parts list with part numbers for relief valve cn9.",
  ids=["p173", "p99", "p175", "p135", "p171", "p165", "p137", "p136", "p96", "p97"], all=["HT-01-024-B"])
q("product_parts", "Which parts go into cn14?", ids=["p161", "p158", "p159", "p160"], all=["GQ0200001"])
q("product_parts", "What part numbers do I need on hand to assemble one cn19?",
  ids=["p174", "p126", "p180", "p163", "p173", "p164"])
q("product_parts", "all components of check valve cn3 please", ids=["p105", "p103", "p91", "p107", "p11"])

# before_after (7), document order only
q("before_after", "On cn5, is the threaded plug press-fitted before the O-ring goes on?", yes=True)
q("before_after", "What's done right after the conical spring is installed on cn8?",
  all=["Install valve core"], none=["Install threaded plug", "Install valve seat"])
q("before_after", "In the cn1 sequence, which step comes immediately before applying torque?",
  all=["Pre-tighten valve housing"], none=["Install plug"])
q("before_after", "Does the pin get fitted before the connecting rod on relief valve cn10?", yes=False)
q("before_after", "Everything that has to be finished on cn14 before the pin is pressed into the valve body?",
  all=["Install spring", "Install steel ball", "Install valve body"])
q("before_after", "cn9: once the retaining ring is in, what is the next operation?",
  all=["Install spring"], none=["Install lock nut", "Component assembly"])
q("before_after", "On cn19, which operations remain after the conical valve sleeve is installed?",
  all=["Install plug", "Pre-tighten plug", "Apply torque"], none=["Install O-ring"])

# times (7): the document states no times, so all are refusals
q("times", "How long does the apply torque step take on cn1?", refuse=True)
q("times", "What's the total assembly time for relief valve cn10?", refuse=True)
q("times", "Cycle time of step 3 on cn5, in seconds?", refuse=True)
q("times", "How many minutes does it take to fit the O-ring on cn7?", refuse=True)
q("times", "If I add up all the operation times for cn19, what do I get?", refuse=True)
q("times", "how long is pressing the pin into the valve body on cn14", refuse=True)
q("times", "What's the standard time for putting the lock nut on cn9?", refuse=True)

# counts (6)
q("counts", "How many steps are there in the cn16 process?", pattern=num(8, "eight"))
q("counts", "Number of operations for relief valve cn9?", pattern=num(10, "ten"))
q("counts", "How many O-rings go into one cn18?", pattern=num(3, "three"))
q("counts", "How many different tools does cn5 need?", pattern=num(3, "three"))
q("counts", "On cn10, in how many steps is the thread tightening tool used?", pattern=num(4, "four"))
q("counts", "How many check valves (not relief valves) does the document describe?", pattern=num(17, "seventeen"))

# products_using (6)
q("products_using", "Which valves need the pressing tool?", pattern=products("cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"))
q("products_using", "Is the plain 'thread tool' used on any product? Which one?", pattern=products("cn12"))
q("products_using", "Which products use O-ring p175?", pattern=products("cn1", "cn9", "cn11", "cn12", "cn13", "cn16"))
q("products_using", "where is the conical spring p122 used", pattern=products("cn5", "cn8"))
q("products_using", "Which valves take O-ring p172?", pattern=products("cn2", "cn16", "cn17"))
q("products_using", "Which of the valves have a steel ball in them?",
  pattern=products("cn3", "cn4", "cn10", "cn11", "cn12", "cn14", "cn15", "cn17"))

# loose_step (6)
q("loose_step", "On cn10, the step where the little steel ball gets pressed into the side hole of the spring seat: which part numbers go in there?",
  ids=["p181", "p140"])
q("loose_step", "cn9, when the lock nut is run onto the adjusting screw, what tool do I use?", all=["thread tightening tool"])
q("loose_step", "When the conical spring is dropped into the inner hole step of the valve sleeve on cn7, what part numbers are involved?",
  ids=["p152", "p147"])
q("loose_step", "What is the step called on cn3 where the whole previous assembly goes into the valve seat, and what number is it?",
  all=["Rotate valve seat"], pattern=r"\b(3|three|third)\b")
q("loose_step", "How much torque goes onto the valve core when tightening cn10?", pattern=r"3\s*(-|–|to)\s*5")
q("loose_step", "cn12: the bit where the spring seat's small end is set into the tooling base - which parts?",
  ids=["p153", "p98"])

# part_ref (5)
q("part_ref", "What is p181?", all=["steel ball"], pattern=r"\bcn10\b")
q("part_ref", "How many p157 go into one cn10?", pattern=num(2, "two"))
q("part_ref", "p164, what is it and where does it get used?", all=["conical valve sleeve"], pattern=r"\bcn19\b")
q("part_ref", "In which step is part p97 fitted?", all=["lock nut"], pattern=r"\bcn9\b")
q("part_ref", "what's part p11 used for?", all=["O-ring"], pattern=r"\bcn3\b")

# refuse (8): nothing in the document answers these; no part IDs
q("refuse", "Who supplies the O-rings for cn1?", refuse=True)
q("refuse", "What torque in N-m is specified for the apply torque step of cn2?", refuse=True)
q("refuse", "What material is the valve housing of cn13 made of?", refuse=True)
q("refuse", "At what pressure does relief valve cn9 open?", refuse=True)
q("refuse", "How many operators are needed to build cn17?", refuse=True)
q("refuse", "What does the spring in cn11 cost?", refuse=True)
q("refuse", "Which grease or lubricant is put on the O-rings of cn16?", refuse=True)
q("refuse", "What is the revision date of the cn19 work instruction?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
with open(out, "w", encoding="utf-8") as fh:
    for row in Q:
        fh.write(json.dumps(row, ensure_ascii=False) + "\n")
print(len(Q), "questions ->", out)
