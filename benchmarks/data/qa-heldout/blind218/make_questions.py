"""Write questions.jsonl for the blind218 held-out set (expectations checked against `kb show <ID> --json`)."""
import json
from pathlib import Path


def has(*ids, without=()):
    """Whole-word pattern: every product in ids named, none of `without` named (so cn1 never matches cn13)."""
    pos = "".join(rf"(?=.*\b{i}\b)" for i in ids)
    neg = "".join(rf"(?!.*\b{i}\b)" for i in without)
    return "(?s)^" + neg + pos


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "What's the opening operation when building the cn5 check valve?", all=["Install valve core"])
q("first_last", "Which step closes out the cn18 routing?", all=["Apply torque"])
q("first_last", "What's the final thing done on the cn10 relief valve?", all=["set screw"])
q("first_last", "cn14 - what operation do we end on?", all=["Install pin"])
q("first_last", "How does cn8 finish, which operation is last in its list?", all=["Install valve seat"],
  none=["Install threaded plug"])
q("first_last", "On prv1, which operations have no predecessor at all, i.e. can be started right away?",
  all=["Install seat O-ring", "Install spring seat", "Install stem O-ring", "Press-fit guide bushing"],
  none=["Install diaphragm", "Tighten lock nut"])

# product_tools (5)
q("product_tools", "Give me the complete tool list for prv1.",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "Which tools does the cn12 check valve call for?",
  all=["O-ring tool", "general tool", "thread tool"], none=["pressing tool", "thread tightening"])
q("product_tools", "What tooling do I need at the bench for cn14?",
  all=["general tool", "pressing tool"], none=["O-ring", "thread"])
q("product_tools", "Tools required to assemble cn18?",
  all=["O-ring tool", "general tool", "thread tightening tool"], none=["pressing tool"])
q("product_tools", "List every tool used across the cn7 steps.",
  all=["O-ring installation tool", "general tool", "pressing tool"], none=["thread"])

# product_parts (4)
q("product_parts", "What part numbers go into prv1, all of them?",
  ids=[f"p{n}" for n in range(201, 213)])
q("product_parts", "Can you list the numbered parts for the cn10 relief valve?",
  ids=["p176", "p138", "p166", "p145", "p181", "p140", "p142", "p139", "p141", "p143", "p144", "p162", "p157"])
q("product_parts", "Which parts, by number, are called out for cn13?",
  ids=["p175", "p111", "p134", "p131", "p149", "p133", "p168"])
q("product_parts", "Bill of materials for cn4 please - the part numbers.",
  ids=["p104", "p102", "p90", "p106", "p177"])

# before_after (7)
q("before_after", "On prv1, what has to be finished immediately before the diaphragm can be fitted?",
  all=["Tighten lock nut"], none=["Install spring seat", "Press-fit valve seat"])
q("before_after", "Tracing back from Install stem assembly on prv1, which operations all have to be done before it, "
  "directly or through others?",
  all=["Insert valve stem", "Install stem O-ring", "Press-fit guide bushing"],
  none=["Install seat O-ring", "Install diaphragm", "Tighten lock nut", "Press-fit valve seat"])
q("before_after", "Once the spring assembly is on in prv1, which operations does that release?",
  all=["Pre-tighten bonnet", "Apply torque"], none=["Tighten lock nut", "Install diaphragm"])
q("before_after", "Does pressing the valve seat into the body on prv1 have to wait for the lock nut to be tightened?",
  yes=False)
q("before_after", "Is fitting the stem O-ring a prerequisite, even indirectly, for installing the diaphragm on prv1?",
  yes=True)
q("before_after", "In the cn16 sequence, what comes right after the spring seat goes in?",
  all=["Install plug"], none=["Apply torque", "Install valve core"])
q("before_after", "For cn19, which operation is listed just before the torque is applied?",
  all=["Pre-tighten plug"], none=["Install conical valve sleeve"])

# times (7) - prv1 is the only product with times (seconds)
q("times", "How long does op 90 on prv1 take?", pattern=r"\b138\b")
q("times", "What's the time allowed for press-fitting the guide bushing on prv1?", pattern=r"\b102\b")
q("times", "How many seconds is the lock nut tightening on prv1?", pattern=r"\b58\b")
q("times", "If you add up all twelve operations, what's the total assembly time for prv1?",
  pattern=r"\b1,?135\b|\b18\.9\d*\s*min")
q("times", "Time for the fifth operation in the prv1 table?", pattern=r"\b72\b")
q("times", "prv1: how long is the torque-up of the bonnet?", pattern=r"\b78\b")
q("times", "Taken together, how much time do the two O-ring fitting operations on prv1 take?",
  pattern=r"\b226\b")

# counts (6)
q("counts", "How many steps are in the cn10 process?", pattern=r"\b(12|twelve)\b")
q("counts", "Number of operations for relief valve cn9?", pattern=r"\b(10|ten)\b")
q("counts", "How many operations does cn16 go through?", pattern=r"\b(8|eight)\b")
q("counts", "How many different tools are needed for prv1?", pattern=r"\b(4|four)\b")
q("counts", "How many distinct part numbers show up in the prv1 instruction?", pattern=r"\b(12|twelve)\b")
q("counts", "cn18 - how many of its steps are O-ring installs?", pattern=r"\b(3|three)\b")

# products_using (6)
q("products_using", "Which valves use the thread tool (the one simply called thread tool)?",
  pattern=has("cn12", without=["cn1", "cn2", "cn11", "cn13", "cn16", "cn17", "cn19", "prv1"]))
q("products_using", "Which products need the pressing tool somewhere in their assembly?",
  pattern=has("prv1", "cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15",
              without=["cn1", "cn2", "cn3", "cn4", "cn9", "cn11", "cn12", "cn13", "cn16", "cn17", "cn18", "cn19"]))
q("products_using", "Where is O-ring p175 used? Which products?",
  pattern=has("cn1", "cn9", "cn11", "cn12", "cn13", "cn16", without=["cn2", "cn17", "cn10", "cn19"]))
q("products_using", "Which valves is the conical spring p122 built into?",
  pattern=has("cn5", "cn8", without=["cn6", "cn7", "cn10"]))
q("products_using", "Which assemblies take the p172 O-ring?",
  pattern=has("cn2", "cn16", "cn17", without=["cn1", "cn11", "cn12", "cn13"]))
q("products_using", "Of the two relief valves, which one needs a press?",
  pattern=has("cn10", without=["cn9"]))

# loose_step (6)
q("loose_step", "On prv1, which operation is the one where the bushing gets pressed into the body?",
  all=["guide bushing"])
q("loose_step", "What tool is used on cn10 where the little pin gets pushed into the connecting rod?",
  all=["general tool"], none=["pressing tool"])
q("loose_step", "At which step of cn9 does the retaining ring go into the groove?", pattern=r"\b(4|four|fourth)\b")
q("loose_step", "On cn5, what do we use to press the threaded plug home?", all=["pressing tool"])
q("loose_step", "cn18: the step where the conical core gets pushed into the seat - which part numbers are involved?",
  ids=["p100", "p148"])
q("loose_step", "What torque goes on the valve core of cn10?", pattern=r"3\s*(-|–|to)\s*5\s*N")

# part_ref (5)
q("part_ref", "What is p207?", all=["bonnet"])
q("part_ref", "What's part p181, and which valve is it in?", all=["steel ball"], pattern=r"\bcn10\b")
q("part_ref", "How many of p157 does cn10 need?", pattern=r"\b(2|two)\b")
q("part_ref", "What part is p96?", all=["adjusting screw seat"])
q("part_ref", "In which prv1 operations does p209 appear?",
  all=["Install stem O-ring", "Insert valve stem"], none=["Install stem assembly", "Install seat O-ring"])

# refuse (8) - the documents have no answer (no part ID in the question)
q("refuse", "How long does it take to install the spring on cn3?", refuse=True)
q("refuse", "What's the total cycle time for the cn10 relief valve?", refuse=True)
q("refuse", "What torque value, in N-m, is specified for the bonnet on prv1?", refuse=True)
q("refuse", "Who supplies the diaphragm used in prv1?", refuse=True)
q("refuse", "How many operators are planned for the prv1 line?", refuse=True)
q("refuse", "What does the cn7 check valve cost to build?", refuse=True)
q("refuse", "Which workstation does the pre-tightening of cn19 run on?", refuse=True)
q("refuse", "What cracking pressure is the cn9 relief valve set to?", refuse=True)

assert len(Q) == 60, len(Q)
out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(r, ensure_ascii=False) + "\n" for r in Q), encoding="utf-8")
print(len(Q), "questions ->", out)
