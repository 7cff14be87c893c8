"""Write questions.jsonl for held-out set blind294 (written blind; expectations from the docs and `kb show`)."""
import json
from pathlib import Path


def prods(*ids):
    """Whole-word pattern: every product named, in any order (cn1 does not match cn11)."""
    return "(?s)^" + "".join(rf"(?=.*\b{p}\b)" for p in ids)


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "cn5 - what do we start with?", all=["Install valve core"])
q("first_last", "last thing done on cn10 b4 it ships?", all=["Install set screw"])
q("first_last", "whats op 1 on the cn14 check valve", all=["Install spring"])
q("first_last", "cn19 final step pls", all=["Apply torque"])
q("first_last", "how does cn7 kick off", all=["Install O-ring"])
q("first_last", "relief valve cn9, which op closes it out?", all=["Install lock nut"])

# product_tools (5)
q("product_tools", "tools needed for prv1? full list", all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "what tooling do i need at the cn5 bench", all=["general tool", "pressing tool", "O-ring installation tool"])
q("product_tools", "cn14 - which tools?", all=["general tool", "pressing tool"], none=["thread tightening tool"])
q("product_tools", "gimme the tool list for cn18", all=["O-ring tool", "general tool", "thread tightening tool"], none=["pressing tool"])
q("product_tools", "what tools does the cn3 check valve take", all=["general tool", "thread tightening tool", "O-ring installation tool"], none=["pressing tool"])

# product_parts (4)
q("product_parts", "parts list for cn18?", ids=["p94", "p148", "p92", "p95", "p100", "p146"])
q("product_parts", "all the part numbers going into cn3", ids=["p105", "p103", "p91", "p107", "p11"])
q("product_parts", "what parts do we kit for prv1", ids=[f"p{n}" for n in range(201, 213)])
q("product_parts", "need the BOM for cn5, every part", ids=["p118", "p122", "p116", "p120", "p178"])

# before_after (7) - prv1 has real precedence; cn1 in document order
q("before_after", "prv1: what has to be finished right before op 50 can start?",
  all=["Install diaphragm", "Install spring seat"], none=["Pre-tighten bonnet", "Apply torque"])
q("before_after", "once the spring assembly's on (prv1), what's next?",
  all=["Pre-tighten bonnet", "Apply torque"], none=["Install diaphragm", "Install spring seat"])
q("before_after", "everything that must be done before the diaphragm goes in on prv1, all the way back",
  all=["Tighten lock nut", "Install stem assembly", "Insert valve stem", "Install stem O-ring", "Press-fit guide bushing"],
  none=["Install seat O-ring", "Press-fit valve seat", "Install spring seat"])
q("before_after", "prv1 op 110 - what needs doing directly before it",
  all=["Insert valve stem", "Press-fit guide bushing"], none=["Tighten lock nut", "Install diaphragm"])
q("before_after", "after the seat o-ring is fitted on prv1 which op follows",
  all=["Press-fit valve seat"], none=["Install diaphragm", "Install spring seat"])
q("before_after", "does op 40 on prv1 have to wait for the lock nut to be tightened?", yes=False)
q("before_after", "on cn1, once the spring is in what comes next",
  all=["Install plug"], none=["Apply torque", "Pre-tighten valve housing"])

# times (7) - prv1 only (the valve file states no times)
q("times", "how long is op 90 on prv1", pattern=r"\b138\b")
q("times", "time to press the guide bushing in? prv1", pattern=r"\b102\b")
q("times", "prv1 lock nut tightening, how many secs", pattern=r"\b58\b")
q("times", "diaphragm step on prv1 - cycle time?", pattern=r"\b71\b")
q("times", "total assembly time for one prv1?", pattern=r"\b1,?135\b|\b18[.,]9\d*\s*min|\b18\s*min\w*\W*55\b")
q("times", "prv1 first op, how long does it take", pattern=r"\b124\b")
q("times", "pre-tighten + torque on prv1 together, how long", pattern=r"\b145\b")

# counts (6)
q("counts", "how many steps in cn10", pattern=r"\b12\b|\btwelve\b")
q("counts", "# of ops on prv1?", pattern=r"\b12\b|\btwelve\b")
q("counts", "how many o-rings go into cn18", pattern=r"\b3\b|\bthree\b")
q("counts", "cn10 - how many set screws per valve", pattern=r"\b2\b|\btwo\b")
q("counts", "how many different tools for prv1", pattern=r"\b4\b|\bfour\b")
q("counts", "step count for the cn9 relief valve?", pattern=r"\b10\b|\bten\b")

# products_using (6)
q("products_using", "which valves use o-ring p175", pattern=prods("cn1", "cn9", "cn11", "cn12", "cn13", "cn16"))
q("products_using", "where's p178 used", pattern=prods("cn5", "cn8") + r"(?!.*\bcn6\b)")
q("products_using", "what products need the pressing tool?", pattern=prods("cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15", "prv1"))
q("products_using", "p161 spring - which products?", pattern=prods("cn14", "cn15"))
q("products_using", "who uses o-ring p173", pattern=prods("cn9", "cn19"))
q("products_using", "which check valves take plug p111", pattern=prods("cn1", "cn11", "cn12", "cn13", "cn16"))

# loose_step (6)
q("loose_step", "prv1 - the bit where the bushing gets pressed into the body, which op is that", all=["Press-fit guide bushing"])
q("loose_step", "on cn10 which step puts the two screws in the plug sides", all=["Install set screw"])
q("loose_step", "cn5, the step where the threaded plug is pressed home?", all=["Press-fit threaded plug"])
q("loose_step", "which op on prv1 is where the stem gets pushed into the core", all=["Insert valve stem"])
q("loose_step", "cn19 step where the cone sleeve goes into the outer seat", all=["Install conical valve sleeve"])
q("loose_step", "cn9: when does the lock nut go on the adjusting screw - what step", all=["Install lock nut"])

# part_ref (5)
q("part_ref", "what is p181", all=["steel ball"])
q("part_ref", "how many p157 per unit", pattern=r"\b2\b|\btwo\b")
q("part_ref", "p204 - what's that part", all=["diaphragm"])
q("part_ref", "what is part p146 for", all=["plug"])
q("part_ref", "which ops use p209", all=["Install stem O-ring", "Insert valve stem"])

# refuse (8) - nothing in the documents answers these; no part IDs
q("refuse", "how long does the torque step take on cn1", refuse=True)
q("refuse", "total build time for cn10?", refuse=True)
q("refuse", "what's the takt time on cn19", refuse=True)
q("refuse", "how much does one cn5 cost us", refuse=True)
q("refuse", "torque value for cn1 apply torque step? Nm", refuse=True)
q("refuse", "who's the supplier for the o-rings", refuse=True)
q("refuse", "how many operators do we need on the cn18 line", refuse=True)
q("refuse", "cn18 weight per finished valve?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(r) + "\n" for r in Q))
print(len(Q), "questions ->", out)
