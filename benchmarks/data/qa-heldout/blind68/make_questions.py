"""Write questions.jsonl for the held-out set blind68 (written blind; see README.md)."""
import json
from pathlib import Path


def prods(*ids):
    """A pattern that every product ID in ids appears as a whole word (any order, any line)."""
    return "(?s)^" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


def only(ids, others):
    """Every ID in ids as a whole word, and none of others."""
    neg = "|".join(others)
    return prods(*ids) + rf"(?!.*\b(?:{neg})\b)"


ALL_CN = [f"cn{i}" for i in range(1, 20)]

Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# ---- first_last (6)
q("first_last", "On cn3, what's the very first thing the operator does?", all=["Install steel ball"])
q("first_last", "Which operation closes out the cn7 check valve?", all=["Install valve sleeve"])
q("first_last", "last job on the cn10 relief valve before it's done?", all=["Install set screw"])
q("first_last", "For cn18, which operation do we start with?", all=["Install O-ring"], none=["Apply torque"])
q("first_last", "What finishes off cn14?", all=["Install pin"])
q("first_last", "prv1 has several places to begin - which operations have nothing that must come before them?",
  all=["Install seat O-ring", "Install spring seat", "Install stem O-ring", "Press-fit guide bushing"],
  none=["Tighten lock nut", "Install diaphragm"])

# ---- product_tools (5)
q("product_tools", "What tooling do I need at the bench to build a complete prv1?",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "List every tool that's used anywhere in the cn1 process.",
  all=["O-ring tool", "general tool", "thread tightening tool", "O-ring installation tool"], none=["pressing tool"])
q("product_tools", "Which tools does cn12 call for?",
  all=["O-ring tool", "general tool", "thread tool"], none=["thread tightening tool", "pressing tool"])
q("product_tools", "tools for cn7 assembly?",
  all=["O-ring installation tool", "general tool", "pressing tool"], none=["thread"])
q("product_tools", "If I'm setting up a station for cn14, which tools have to be there?",
  all=["general tool", "pressing tool"], none=["O-ring", "thread"])

# ---- product_parts (4)
q("product_parts", "Give me the full parts list for the pressure reducing valve prv1.",
  ids=[f"p{n}" for n in range(201, 213)])
q("product_parts", "Which part numbers go into cn1?", ids=["p175", "p111", "p113", "p109", "p115", "p167"])
q("product_parts", "What parts do I have to kit for a cn7?", ids=["p93", "p152", "p147", "p129", "p101"])
q("product_parts", "cn14 - every part number on it please", ids=["p161", "p158", "p159", "p160"])

# ---- before_after (7)
q("before_after", "On prv1, which operations feed directly into installing the spring assembly (op 50)?",
  all=["Install diaphragm", "Install spring seat"], none=["Install seat O-ring", "Press-fit valve seat", "Pre-tighten bonnet"])
q("before_after", "Everything, all the way back, that has to be complete before the spring assembly can go into prv1?",
  all=["Install diaphragm", "Install spring seat", "Tighten lock nut", "Install stem assembly", "Insert valve stem",
       "Press-fit guide bushing", "Install stem O-ring"],
  none=["Install seat O-ring", "Press-fit valve seat", "Pre-tighten bonnet"])
q("before_after", "Once the lock nut on prv1 is tightened, what can start right away?",
  all=["Install diaphragm"], none=["Install seat O-ring", "Press-fit valve seat", "Install stem O-ring"])
q("before_after", "If the valve stem insertion on prv1 is delayed, which operations downstream of it are held up, directly or indirectly?",
  all=["Install stem assembly", "Tighten lock nut", "Install diaphragm", "Install spring assembly", "Pre-tighten bonnet", "Apply torque"],
  none=["Install seat O-ring", "Press-fit valve seat", "Install spring seat", "Install stem O-ring", "Press-fit guide bushing"])
q("before_after", "Does the guide bushing on prv1 have to be pressed in before the stem assembly is installed?", yes=True)
q("before_after", "prv1: must the valve seat be press-fitted before the diaphragm is put on?", yes=False)
q("before_after", "In the cn16 sequence, what's the step right after the spring seat goes in?",
  all=["Install plug"], none=["Install valve core"])

# ---- times (7)
q("times", "How long does it take to insert the valve stem into the core on prv1?", pattern=r"\b138\b")
q("times", "prv1 op 110 - what's its time?", pattern=r"\b147\b")
q("times", "What's the time for fitting the O-ring on the stem for prv1?", pattern=r"\b102\b")
q("times", "How many seconds is the final torque-up of the bonnet on prv1?", pattern=r"\b78\b")
q("times", "prv1 step 1, how long?", pattern=r"\b124\b")
q("times", "How long does pre-tightening the bonnet take on the pressure reducing valve?", pattern=r"\b67\b")
q("times", "What's the total assembly work content of prv1, all operations added up?",
  pattern=r"\b1135\b|\b18\s*min\w*\s*(and\s*)?55\b")

# ---- counts (6)
q("counts", "How many operations are there in the prv1 work instruction?", pattern=r"\b12\b|\btwelve\b")
q("counts", "How many different tools does prv1 need?", pattern=r"\b4\b|\bfour\b")
q("counts", "how many steps does the cn16 check valve have", pattern=r"\b8\b|\beight\b")
q("counts", "On cn18, how many O-rings get fitted in total?", pattern=r"\b3\b|\bthree\b")
q("counts", "Count the distinct tools for cn5.", pattern=r"\b3\b|\bthree\b")
q("counts", "How many distinct part numbers does prv1 use?", pattern=r"\b12\b|\btwelve\b")

# ---- products_using (6)
q("products_using", "Which valves use the O-ring p175?", pattern=prods("cn1", "cn9", "cn11", "cn12", "cn13", "cn16"))
q("products_using", "Which product is built with the thread tool (not the thread tightening tool)?",
  pattern=only(["cn12"], [c for c in ALL_CN if c != "cn12"] + ["prv1"]))
q("products_using", "Which products need the pressing tool somewhere in their process?",
  pattern=prods("prv1", "cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"))
q("products_using", "Where is O-ring p178 used?", pattern=only(["cn5", "cn8"], [c for c in ALL_CN if c not in ("cn5", "cn8")] + ["prv1"]))
q("products_using", "Which products take the steel ball S-dia-2-GQ0200001?",
  pattern=only(["cn14", "cn15"], [c for c in ALL_CN if c not in ("cn14", "cn15")] + ["prv1"]))
q("products_using", "Which valves is the O-ring p172 fitted to?",
  pattern=only(["cn2", "cn16", "cn17"], [c for c in ALL_CN if c not in ("cn2", "cn16", "cn17")] + ["prv1"]))

# ---- loose_step (6)
q("loose_step", "On prv1, which op is the one where the bushing gets pressed into the body?", all=["Press-fit guide bushing"])
q("loose_step", "cn9 - which step is where the retaining ring goes on?", all=["Install retaining ring"], pattern=r"\b4\b")
q("loose_step", "In cn18, the step where the conical core is pushed into the seat - which one is that?",
  all=["Install conical valve core"])
q("loose_step", "Which step on cn5 is where the threaded plug gets pressed home?", all=["Press-fit threaded plug"])
q("loose_step", "For cn10, which step is the bit where the little pin goes into the side hole of the connecting rod?",
  all=["Install pin"], pattern=r"\b10\b")
q("loose_step", "cn3: what step is the one where the valve seat is turned?", all=["Rotate valve seat"])

# ---- part_ref (5)
q("part_ref", "what is p209?", all=["valve stem"])
q("part_ref", "How many p157 go into one cn10?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "p165 - what is it and which product is it in?", all=["retaining ring"], pattern=r"\bcn9\b")
q("part_ref", "Which prv1 operation uses part p211?", all=["Press-fit guide bushing"])
q("part_ref", "what's part p181?", all=["steel ball"], pattern=r"\bcn10\b")

# ---- refuse (8): nothing in the documents answers these; no part ID in the question
q("refuse", "How long does the cn7 check valve take to assemble?", refuse=True)
q("refuse", "What's the cycle time for installing the plug on cn13?", refuse=True)
q("refuse", "What torque value is the prv1 bonnet tightened to?", refuse=True)
q("refuse", "Who supplies the diaphragm for prv1?", refuse=True)
q("refuse", "What does the O-ring tool cost?", refuse=True)
q("refuse", "What material is the prv1 valve body made of?", refuse=True)
q("refuse", "How many seconds does pressing the pin into cn14 take?", refuse=True)
q("refuse", "How many operators are needed to build cn5?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
with open(out, "w", encoding="utf-8") as fh:
    for row in Q:
        fh.write(json.dumps(row) + "\n")
print(len(Q), "questions ->", out)
