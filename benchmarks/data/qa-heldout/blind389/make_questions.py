"""Write questions.jsonl for held-out set blind389 (written blind; see README.md).

Documents: docs/data_valve.txt (the paper's 19 connector/valve processes cn1-cn19, numbered steps,
document order only, no times) and docs/prv1.md (the toolkit's pressure reducing valve, 12 ops with
times in seconds and an After column). Expectations follow `kb show <ID> --json`.
"""
import json
from pathlib import Path

PRODUCTS = ["prv1"] + [f"cn{i}" for i in range(1, 20)]


def products(*want):
    """Pattern: every product in `want` named as a whole word, no other product of the set named."""
    pos = "".join(rf"(?=.*\b{p}\b)" for p in want)
    neg = "".join(rf"(?!.*\b{p}\b)" for p in PRODUCTS if p not in want)
    return "(?s)^" + pos + neg


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# --- first_last (6) ---------------------------------------------------------------------------
# prv1 has four start ops (10, 40, 80, 100: no After) and three end ops (20, 60, 70: nothing after them).
q("first_last", "On the prv1 reducing valve, which jobs can I start straight away, with nothing that has to be done first?",
  all=["seat O-ring", "spring seat", "stem O-ring", "guide bushing"])
q("first_last", "prv1: which operations are dead ends, i.e. nothing else in the routing waits on them?",
  all=["press-fit valve seat", "pre-tighten bonnet", "apply torque"], none=["lock nut", "diaphragm"])
q("first_last", "what's the very last thing you do when building the cn9 relief valve?", all=["lock nut"])
q("first_last", "Where do I begin on cn14?", all=["spring"], none=["pin", "valve body", "steel ball"])
q("first_last", "How does cn10 get finished off - what's the final job?", all=["set screw"])
q("first_last", "cn5, what do you do first?", all=["valve core"], none=["O-ring"])

# --- product_tools (5) ------------------------------------------------------------------------
q("product_tools", "Which tools do I need at the bench to build a whole prv1?",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"], none=["installation tool"])
q("product_tools", "List every tool that the cn12 check valve calls for.",
  all=["O-ring tool", "general tool", "thread tool"], none=["thread tightening", "pressing", "installation tool"])
q("product_tools", "what kit do I have to lay out for cn7?",
  all=["O-ring installation tool", "general tool", "pressing tool"], none=["thread"])
q("product_tools", "For cn18, which tools get used from start to finish?",
  all=["O-ring tool", "general tool", "thread tightening tool"], none=["pressing", "installation tool"])
q("product_tools", "Tools needed for the cn9 relief valve, all of them please",
  all=["O-ring tool", "O-ring installation tool", "general tool", "thread tightening tool"], none=["pressing"])

# --- product_parts (4) ------------------------------------------------------------------------
q("product_parts", "Give me the complete parts list for prv1.",
  ids=[f"p{n}" for n in range(201, 213)])
q("product_parts", "What parts go into cn6?", ids=["p117", "p119", "p121", "p123", "p170"])
q("product_parts", "which part numbers do I need to pick for a cn14?", ids=["p158", "p159", "p160", "p161"])
q("product_parts", "Everything that gets fitted into the cn9 relief valve - part numbers?",
  ids=["p96", "p97", "p99", "p135", "p136", "p137", "p165", "p171", "p173", "p175"])

# --- before_after (7) -------------------------------------------------------------------------
# prv1: 30 after 120; 50 after 30,40; 60 and 70 after 50; 90 after 80; 110 after 90,100; 120 after 110; 20 after 10.
q("before_after", "On prv1, what's the job that has to happen immediately before the diaphragm goes on?",
  all=["lock nut"], none=["seat O-ring", "spring seat", "bonnet", "torque"])
q("before_after", "prv1: everything that must be finished before the bonnet gets its final torque, all the way back?",
  all=["spring assembly", "diaphragm", "spring seat", "lock nut", "stem assembly", "valve stem", "stem O-ring", "guide bushing"],
  none=["seat O-ring", "press-fit valve seat", "pre-tighten"])
q("before_after", "Once the ring is in the groove of the valve seat on prv1, what comes after that?",
  all=["press-fit valve seat"], none=["diaphragm", "spring assembly", "pre-tighten", "lock nut"])
q("before_after", "After the lock nut is done up on prv1, which jobs are still left to do downstream of it?",
  all=["diaphragm", "spring assembly", "pre-tighten bonnet", "apply torque"],
  none=["seat O-ring", "press-fit valve seat", "guide bushing", "stem O-ring"])
q("before_after", "which jobs feed straight into pushing the stem assembly through into the body on prv1?",
  all=["valve stem", "guide bushing"], none=["seat O-ring", "diaphragm", "spring seat", "bonnet", "lock nut"])
# cn products: document order (the KB chains the numbered steps).
q("before_after", "On cn9, once the retaining ring is fitted, what's the next step?",
  all=["install spring"], none=["lock nut", "adjusting screw seat"])
q("before_after", "cn18 - what do I do just before screwing the plug in?",
  all=["conical valve core"], none=["torque"])

# --- times (7, prv1 only: the connectors state no times) --------------------------------------
q("times", "How many seconds is op 90 on prv1?", pattern=r"\b138\b")
q("times", "How long does the 6th step of prv1 take?", pattern=r"\b67\b")
q("times", "What's the total assembly time for one prv1, all operations added up?", pattern=r"\b1,?135\b")
q("times", "how long should pressing the bushing into the body take on prv1?", pattern=r"\b102\b")
q("times", "Time allowed for putting the diaphragm on, prv1?", pattern=r"\b71\b")
q("times", "On prv1, how long is the job where the spring seat sits onto the pressure spring?", pattern=r"\b94\b")
q("times", "Which single operation on prv1 takes the longest?", all=["stem assembly"])

# --- counts (6) -------------------------------------------------------------------------------
q("counts", "How many operations are there in the prv1 routing?", pattern=r"\b12\b|twelve")
q("counts", "cn16 has how many steps?", pattern=r"\b8\b|eight")
q("counts", "How many set screws go into cn10?", pattern=r"\b2\b|two")
q("counts", "How many different tools does prv1 use?", pattern=r"\b4\b|four")
q("counts", "how many O-rings get fitted on a cn18?", pattern=r"\b3\b|three")
q("counts", "Number of distinct tools for cn7?", pattern=r"\b3\b|three")

# --- products_using (6) -----------------------------------------------------------------------
q("products_using", "Which products need the pressing tool at some point?",
  pattern=products("prv1", "cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"))
q("products_using", "Which valves use the O-ring p175?", pattern=products("cn1", "cn9", "cn11", "cn12", "cn13", "cn16"))
q("products_using", "the conical spring p122 - which products is it in?", pattern=products("cn5", "cn8"))
q("products_using", "Which products is the valve body p159 used in?", pattern=products("cn14", "cn15"))
q("products_using", "Which products take O-ring p172?", pattern=products("cn2", "cn16", "cn17"))
q("products_using", "Is there any product whose sheet lists the tool as just 'thread tool' (not thread tightening tool)? Which one?",
  pattern=products("cn12"))

# --- loose_step (6) ---------------------------------------------------------------------------
q("loose_step", "On prv1, what tool do I grab for the bit where the stem gets pushed into the core?",
  all=["general tool"], none=["pressing", "thread", "O-ring tool"])
q("loose_step", "prv1: which op number is the one where the bonnet gets cranked up to spec?", pattern=r"\b70\b|\bstep 7\b")
q("loose_step", "On cn10, the bit where the little ball gets pressed into the side hole of the spring seat - which step is that and what tool?",
  all=["pressing tool"], pattern=r"\b3\b")
q("loose_step", "cn9: the part where the spring sits on the flat face of the spring seat - what's the spring's part number?",
  all=["HT-01-024-B"])
q("loose_step", "On cn18, when the cone-shaped core goes into the seat, which parts are involved?", ids=["p100", "p148"])
q("loose_step", "prv1, the job where the spring lot goes onto the diaphragm and the bonnet covers it: what part do I need?",
  ids=["p207"])

# --- part_ref (5) -----------------------------------------------------------------------------
q("part_ref", "what is p204?", all=["diaphragm"])
q("part_ref", "How many of p157 do I need per valve?", pattern=r"\b2\b|two")
q("part_ref", "where does p165 go?", all=["retaining ring"], pattern=r"\bcn9\b")
q("part_ref", "What's p11 and which product is it for?", all=["O-ring"], pattern=r"\bcn3\b")
q("part_ref", "p212 - what is it and which product uses it?", all=["lock nut"], pattern=r"\bprv1\b")

# --- refuse (8): the documents hold no answer; no part ID in the question ---------------------
q("refuse", "How long does it take to put the spring in on cn1?", refuse=True)
q("refuse", "What's the total build time for a cn9 relief valve?", refuse=True)
q("refuse", "How many seconds should fitting the O-rings on cn18 take?", refuse=True)
q("refuse", "What torque value, in N-m, do I set when tightening the prv1 bonnet?", refuse=True)
q("refuse", "Who supplies the diaphragm for prv1?", refuse=True)
q("refuse", "What grease should I put on the O-rings for cn13?", refuse=True)
q("refuse", "What's the first step for cn20?", refuse=True)
q("refuse", "How many prv1 valves are we supposed to build per shift?", refuse=True)

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    out.write_text("".join(json.dumps(x) + "\n" for x in Q))
    cats = {}
    for x in Q:
        cats[x["category"]] = cats.get(x["category"], 0) + 1
    print(len(Q), cats)
