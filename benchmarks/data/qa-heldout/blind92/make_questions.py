"""Write questions.jsonl for the held-out set blind92 (written blind; see README.md).

Documents: docs/prv1.md (the toolkit's prv1 work instruction, op codes 10-120, times and an After column)
and docs/data_valve.txt (the paper's 19 connectors/valves cn1-cn19, numbered steps, no times, no predecessors).
Expectations follow what `kb show <ID> --json` stores. Products are matched whole-word (cn1 is not cn13).
"""
import json
from pathlib import Path


def has(*products, absent=()):
    """A pattern: every product named whole-word, none of `absent`."""
    look = "".join(rf"(?=.*\b{p}\b)" for p in products)
    neg = "".join(rf"(?!.*\b{p}\b)" for p in absent)
    return "(?s)^" + look + neg


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# ---------------------------------------------------------------- first_last (6)
q("first_last", "what's the very first thing you do when building a cn9 relief valve?", all=["O-ring"],
  none=["retaining ring", "lock nut"])
q("first_last", "Which operation closes out the cn10 routing?", all=["set screw"])
q("first_last", "Last step on check valve cn7 - what is it?", all=["valve sleeve"], none=["valve core"])
q("first_last", "cn14: where does the assembly start?", all=["Install spring"], none=["steel ball", "pin"])
q("first_last", "On prv1, which operations have no predecessor at all, i.e. could be started first?",
  all=["Install seat O-ring", "Install spring seat", "Install stem O-ring", "Press-fit guide bushing"],
  none=["Tighten lock nut", "Install diaphragm"])
q("first_last", "What do they finish the cn19 check valve with?", all=["torque"], none=["conical valve sleeve"])

# ---------------------------------------------------------------- product_tools (5)
q("product_tools", "Which tools do I need at the bench to build one prv1 pressure reducing valve?",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "tool list for cn1 please",
  all=["O-ring tool", "general tool", "thread tightening tool", "O-ring installation tool"], none=["pressing tool"])
q("product_tools", "What tooling does the cn12 check valve call for?",
  all=["O-ring tool", "general tool", "thread tool"], none=["pressing", "thread tightening"])
q("product_tools", "For cn7, which tools are used across the whole process?",
  all=["O-ring installation tool", "general tool", "pressing tool"], none=["thread tightening"])
q("product_tools", "Any special tools for cn14, or just hand tools?", all=["general tool", "pressing tool"],
  none=["O-ring", "thread"])

# ---------------------------------------------------------------- product_parts (4)
q("product_parts", "Give me every part number on the prv1 bill of materials.",
  ids=[f"p{n}" for n in range(201, 213)])
q("product_parts", "What parts do I have to kit for one cn9 relief valve?",
  ids=["p173", "p99", "p175", "p135", "p171", "p165", "p137", "p136", "p96", "p97"])
q("product_parts", "Pick list for check valve cn19 - which part numbers?",
  ids=["p174", "p126", "p180", "p163", "p173", "p164"])
q("product_parts", "which components go into cn5?", ids=["p118", "p122", "p116", "p120", "p178"])

# ---------------------------------------------------------------- before_after (7)
q("before_after", "On prv1, what has to be finished immediately before op 110 can start?",
  all=["Insert valve stem", "Press-fit guide bushing"], none=["Install seat O-ring", "Install spring seat"])
q("before_after", "Before the diaphragm goes in on prv1, which operations must all be complete, counting indirect ones too?",
  all=["Tighten lock nut", "Install stem assembly", "Insert valve stem", "Install stem O-ring", "Press-fit guide bushing"],
  none=["Install seat O-ring", "Press-fit valve seat", "Install spring seat"])
q("before_after", "prv1 op 50 is done - what can the operator move on to next?",
  all=["Pre-tighten bonnet", "Apply torque"], none=["Install diaphragm", "Tighten lock nut"])
q("before_after", "Does op 20 (press-fit of the valve seat) on prv1 have to wait for op 120?", yes=False)
q("before_after", "If op 80 on prv1 slips, which later operations are held up, directly or down the line?",
  all=["Insert valve stem", "Install stem assembly", "Tighten lock nut", "Install diaphragm",
       "Install spring assembly", "Pre-tighten bonnet", "Apply torque"],
  none=["Press-fit valve seat", "Install seat O-ring"])
q("before_after", "cn5: after the threaded plug has been pressed in, what's the next step?", all=["O-ring"])
q("before_after", "In the cn18 sequence, which step comes just before the torque is applied?", all=["Install plug"],
  none=["conical valve core"])

# ---------------------------------------------------------------- times (7)
q("times", "How long is op 90 on the prv1?", pattern=r"\b138\b")
q("times", "standard time for prv1 op 110, install stem assembly?", pattern=r"\b147\b")
q("times", "How many seconds does the torque-up of the bonnet take on prv1?", pattern=r"\b78\b")
q("times", "Time allowed for pressing the guide bushing into the body (prv1)?", pattern=r"\b102\b")
q("times", "how long does it take to sit the spring seat on the pressure spring for prv1", pattern=r"\b94\b")
q("times", "What's the total work content of one prv1, all twelve ops added up?",
  pattern=r"\b1[, ]?135\b|\b18\.9\d* ?min|\b18 ?min(ute)?s?,? (and )?55")
q("times", "The two O-ring fitting jobs on prv1 - how much time do they come to together?",
  pattern=r"\b226\b|\b3 ?min(ute)?s?,? (and )?46")

# ---------------------------------------------------------------- counts (6)
q("counts", "How many steps are in the cn10 relief valve process?", pattern=r"\b(12|twelve)\b")
q("counts", "number of operations for cn16?", pattern=r"\b(8|eight)\b")
q("counts", "How many different tools does the prv1 line need?", pattern=r"\b(4|four)\b")
q("counts", "How many O-rings go into one cn18?", pattern=r"\b(3|three)\b")
q("counts", "How many distinct part numbers make up the prv1?", pattern=r"\b(12|twelve)\b")
q("counts", "cn5 - how many kinds of tool are used?", pattern=r"\b(3|three)\b")

# ---------------------------------------------------------------- products_using (6)
q("products_using", "Which products use O-ring p175?",
  pattern=has("cn1", "cn9", "cn11", "cn12", "cn13", "cn16", absent=("cn2", "cn17", "cn19")))
q("products_using", "If the pressing tool is down for repair, which products can't we build?",
  pattern=has("prv1", "cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15", absent=("cn1", "cn3", "cn9", "cn18")))
q("products_using", "Which of our valves have a steel ball in them?",
  pattern=has("cn3", "cn4", "cn10", "cn11", "cn12", "cn14", "cn15", "cn17", absent=("cn1", "cn5", "cn13", "prv1")))
q("products_using", "What assemblies take a lock nut?", pattern=has("prv1", "cn9", absent=("cn10",)))
q("products_using", "where is p172 used?", pattern=has("cn2", "cn16", "cn17", absent=("cn1", "cn11")))
q("products_using", "Which products is O-ring p178 fitted to?", pattern=has("cn5", "cn8", absent=("cn6", "cn7")))

# ---------------------------------------------------------------- loose_step (6)
q("loose_step", "What's the op number where the valve stem gets pushed into the core on prv1?", pattern=r"\b90\b")
q("loose_step", "What tool does the operator use to screw on and tighten the lock nut for prv1?",
  all=["thread tightening tool"])
q("loose_step", "cn9: the bit where the retaining ring is fitted into the seat's groove - which tool is that done with?",
  all=["O-ring installation tool"])
q("loose_step", "On cn10, which step number is the one where you turn the adjusting pin until the side hole shows and push the pin in?",
  pattern=r"\b10\b")
q("loose_step", "prv1: when they cover the spring assembly with the bonnet, what part number is the bonnet?", ids=["p207"])
q("loose_step", "cn18 - for the step where the plug is screwed into the valve seat, which plug do I pull from stock?",
  ids=["p146"])

# ---------------------------------------------------------------- part_ref (5)
q("part_ref", "what is p211?", all=["guide bushing"])
q("part_ref", "How many of p157 does one cn10 need?", pattern=r"\b(2|two)\b")
q("part_ref", "p181 - what part is that and which product is it for?", all=["steel ball"], pattern=r"\bcn10\b")
q("part_ref", "What's p209 used for?", all=["valve stem"])
q("part_ref", "Tell me about part p165.", all=["retaining ring"])

# ---------------------------------------------------------------- refuse (8): no part ID in the question
q("refuse", "How long does the apply torque step on cn1 take?", refuse=True)
q("refuse", "What's the total assembly time for a cn10 relief valve?", refuse=True)
q("refuse", "What torque value should the bonnet on prv1 be tightened to?", refuse=True)
q("refuse", "Who supplies the O-rings for the check valves?", refuse=True)
q("refuse", "How many seconds to put the steel ball into cn3?", refuse=True)
q("refuse", "What does the diaphragm for prv1 cost per piece?", refuse=True)
q("refuse", "What material is the valve sleeve in cn7 made from?", refuse=True)
q("refuse", "What's the first operation on check valve cn20?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
with open(out, "w", encoding="utf-8") as fh:
    for row in Q:
        fh.write(json.dumps(row, ensure_ascii=False) + "\n")
print(len(Q), "questions ->", out)
