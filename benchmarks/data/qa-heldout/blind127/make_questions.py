"""Write questions.jsonl for the blind127 held-out set (hand-written questions, expectations
checked against `kb show <ID> --json` of docs/data_valve.txt and docs/prv1.md)."""
import json
import re
from pathlib import Path

PRODUCTS = [f"cn{i}" for i in range(1, 20)] + ["prv1"]


def products(*names: str) -> str:
    """A pattern: every named product appears as a whole word, no other product does."""
    others = [p for p in PRODUCTS if p not in names]
    need = "".join(rf"(?=.*\b{n}\b)" for n in names)
    return rf"(?s)^{need}(?!.*\b(?:{'|'.join(others)})\b)"


def secs(s: int) -> str:
    """Seconds as stored, or the same time in minutes and seconds."""
    m, r = divmod(s, 60)
    return rf"\b{s}\b|\b{m}\s*min\w*\s*(?:and\s*)?{r}\s*s"


Q = []


def q(cat: str, text: str, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (document order; the check valves give no predecessors)
q("first_last", "Hi Tom, we're re-kitting the bench for cn3 after the shift change. Which operation do the operators start cn3 with?",
  all=["Install steel ball"])
q("first_last", "Morning, quality flagged a leak on a cn7 that came off the line yesterday. What is the very last thing done on cn7 before it leaves the bench?",
  all=["Install valve sleeve"])
q("first_last", "Hello Priya, the end-of-line check on the relief valve cn9 keeps finding loose parts. What's the final step in the cn9 process?",
  all=["Install lock nut"])
q("first_last", "Hi all, we're moving the cn10 relief valve to the new cell. Which operation closes out cn10?",
  all=["Install set screw"])
q("first_last", "Quick one: the new hire on cn14 asked me where to begin and I didn't have the sheet with me. What's step one for cn14?",
  all=["Install spring"])
q("first_last", "Hey Marco, the torque station on cn18 is being recalibrated this week. Which operation is the last one on cn18?",
  all=["Apply torque"])

# product_tools
q("product_tools", "Hi Jana, I'm preparing the tool board for the pressure reducing valve prv1. Can you list every tool the prv1 assembly needs?",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "Good afternoon, cn12 is coming back onto the schedule next week and the tool crib wants a list. Which tools are used across the whole cn12 process?",
  all=["O-ring tool", "general tool", "thread tool"], none=["thread tightening", "pressing tool"])
q("product_tools", "Hi, we had a tool go missing at the cn7 bench this morning. What tools should be there for building cn7, all steps together?",
  all=["O-ring installation tool", "general tool", "pressing tool"], none=["thread tightening"])
q("product_tools", "Hello Ahmed, the cn14 check valve is a small job and I'd like to keep the station lean. Which tools does cn14 call for?",
  all=["general tool", "pressing tool"], none=["O-ring", "thread"])
q("product_tools", "Hi team, setting up a second line for the relief valve cn10 - what's the full set of tools I need to order for it?",
  all=["O-ring installation tool", "pressing tool", "general tool", "thread tightening tool"], none=["O-ring tool"])

# product_parts
q("product_parts", "Hi Sofia, purchasing wants the bill of materials for prv1 before the next build. Which part numbers go into the pressure reducing valve?",
  ids=["p201", "p202", "p203", "p204", "p205", "p206", "p207", "p208", "p209", "p210", "p211", "p212"])
q("product_parts", "Morning, stores ran short on the cn3 kit twice last week. Could you give me all the parts cn3 is built from, with their numbers?",
  ids=["p105", "p103", "p91", "p107", "p11"])
q("product_parts", "Hi, the relief valve cn9 has a lot of small bits and the kitting list looks incomplete to me. Which parts does cn9 use altogether?",
  ids=["p173", "p99", "p175", "p135", "p171", "p165", "p137", "p136", "p96", "p97"], all=["HT-01-024-B"])
q("product_parts", "Hello, we're auditing the cn18 line-side stock. What parts does the cn18 check valve take?",
  ids=["p94", "p148", "p92", "p95", "p100", "p146"])

# before_after
q("before_after", "Hi Lukas, the stem assembly operation on prv1 (op 110) was starved for parts all morning. Which operations feed directly into that step, i.e. have to be done right before it?",
  all=["Insert valve stem", "Press-fit guide bushing"], none=["Install seat O-ring", "Press-fit valve seat", "Install spring seat"])
q("before_after", "Hello, on prv1 the diaphragm keeps getting fitted too early. What has to be finished, directly or further up the chain, before the diaphragm step can start?",
  all=["Tighten lock nut", "Install stem assembly", "Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"],
  none=["Install seat O-ring", "Press-fit valve seat", "Install spring seat"])
q("before_after", "Hi, once the spring assembly is in and the bonnet is on for prv1, what operations come straight after that step?",
  all=["Pre-tighten bonnet", "Apply torque"], none=["Tighten lock nut"])
q("before_after", "Quick check for prv1: does press-fitting the valve seat have to wait until the lock nut has been tightened?",
  yes=False)
q("before_after", "Hi Eva, if the guide bushing press on prv1 goes down, which later operations end up blocked, counting everything downstream of it?",
  all=["Install stem assembly", "Tighten lock nut", "Install diaphragm", "Install spring assembly", "Pre-tighten bonnet", "Apply torque"],
  none=["Install seat O-ring", "Press-fit valve seat", "Install stem O-ring"])
q("before_after", "Hello, on the cn13 check valve, which step sits immediately before Apply torque in the sequence?",
  all=["Pre-tighten valve housing"])
q("before_after", "Hi, the cn5 operator finished press-fitting the threaded plug and asked what's next. What follows that step on cn5?",
  all=["Install O-ring"], none=["Install valve seat", "Install valve core"])

# times (prv1 is the only product with times)
q("times", "Hi Ben, step 9 on prv1 looks like our bottleneck. How long is that step supposed to take?",
  pattern=secs(138))
q("times", "Morning, planning needs the total work content for one prv1. What do all the prv1 operations add up to in time?",
  pattern=r"\b1,?135\b|\b18[.,]9|\b18\s*min\w*\s*(?:and\s*)?55")
q("times", "Hello, on prv1 the operators snug the bonnet down by hand before torquing. How much time is allowed for that pre-tightening?",
  pattern=secs(67))
q("times", "Hi Dana, the lock nut job on prv1 is being re-studied after the new nut runner came in. How long should screwing on and tightening the lock nut take?",
  pattern=secs(58))
q("times", "Hi Clara, op 110 on the pressure reducing valve keeps overrunning. What's the standard time for it?",
  pattern=secs(147))
q("times", "Hello, the new O-ring picker is slow on the valve seat O-ring for prv1. What time does the sheet give for fitting the O-ring onto the seat?",
  pattern=secs(124))
q("times", "Hi, the torque operation on prv1 - op 70 - got flagged in the time study. How many seconds is that step planned at?",
  pattern=secs(78))

# counts
q("counts", "Hi, we're running a line balancing workshop on Friday with prv1 as the example. How many operations does prv1 have in total?",
  pattern=r"\b12\b|\btwelve\b")
q("counts", "Hello Nina, the cn9 work instruction is being translated and the translator wants to know the size of it. How many steps are there in the relief valve cn9 routing?",
  pattern=r"\b10\b|\bten\b")
q("counts", "Hi, the set screw bin for cn10 empties faster than expected. How many set screws go into one cn10?",
  pattern=r"\b2\b|\btwo\b")
q("counts", "Morning, we're sizing the tool board for prv1. How many different tools does it use?",
  pattern=r"\b4\b|\bfour\b")
q("counts", "Hi, cn18 has a lot of sealing work. How many O-rings get fitted on one cn18?",
  pattern=r"\b3\b|\bthree\b")
q("counts", "Hello, I'm writing the routing card for cn16 from scratch. How many assembly steps does cn16 go through from start to finish?",
  pattern=r"\b8\b|\beight\b")

# products_using
q("products_using", "Hi, the plain 'thread tool' (not the thread tightening one) needs servicing. Which products use the thread tool?",
  pattern=products("cn12"))
q("products_using", "Hello Omar, the pressing tool is going out for calibration for two days. Which products can't be built without it?",
  pattern=products("cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15", "prv1"))
q("products_using", "Hi, supplier says O-ring p175 is on allocation. Which of our products use p175?",
  pattern=products("cn1", "cn9", "cn11", "cn12", "cn13", "cn16"))
q("products_using", "Hello, conical spring p122 failed incoming inspection. Which products are affected?",
  pattern=products("cn5", "cn8"))
q("products_using", "Hi Karin, we have a batch of O-ring p172 on hold. Which valves is that O-ring used in?",
  pattern=products("cn2", "cn16", "cn17"))
q("products_using", "Morning, stock of p173 is low. Which products would stop if it ran out?",
  pattern=products("cn9", "cn19"))

# loose_step
q("loose_step", "Hi, on prv1, for the bit where the guide bushing gets pressed into the body - which tool and which parts does that step need?",
  all=["pressing tool"], ids=["p203", "p211"])
q("loose_step", "Hello, one of the operators says the diaphragm keeps rolling over on prv1. How long is planned for putting the diaphragm on, bead side up?",
  pattern=secs(71))
q("loose_step", "Hi, on cn5 there's the bit where the threaded plug gets pressed home on the press-fit tooling - what tool is used for that?",
  all=["pressing tool"])
q("loose_step", "Hey, on cn10 there's the step where a small pin goes into the side hole of the connecting rod. Which step number is that, and what part does it use?",
  pattern=r"\b10\b|\btenth\b", all=["p162"])
q("loose_step", "Hi Paul, for cn9, when the retaining ring goes into the valve seat groove - what tool does the operator use for that?",
  all=["O-ring installation tool"])
q("loose_step", "Hello, on cn18, the step where the conical core is pushed into the valve seat: which parts are involved?",
  ids=["p100", "p148"])

# part_ref
q("part_ref", "Hi, I found a bag labelled p165 at the cn9 bench. What is p165 and where does it go?",
  all=["retaining ring"])
q("part_ref", "Hello, stores is asking: how many of part p157 go into one unit of the valve that uses it?",
  pattern=r"\b2\b|\btwo\b", all=["set screw"])
q("part_ref", "Hi, a crate marked p211 turned up at goods-in with no description on it. What is p211 and which product is it for?",
  all=["guide bushing"], pattern=r"\bprv1\b")
q("part_ref", "Morning, a drawing referred to p164 without a name. What is that part and in which product and step is it used?",
  all=["conical valve sleeve", "cn19"])
q("part_ref", "Hi, valve body p203 on prv1 - in which operations does it show up?",
  all=["Press-fit valve seat", "Press-fit guide bushing", "Install stem assembly"])

# refuse (no part ID in these)
q("refuse", "Hi, we're timing the cn1 check valve. How long does the torque step on cn1 take?",
  refuse=True)
q("refuse", "Hello, sales wants a delivery estimate on cn10 and asked me for numbers. What is the total assembly time for one relief valve cn10?",
  refuse=True)
q("refuse", "Hi, the torque wrench on cn13 needs setting. What torque value is specified for the Apply torque step on cn13?",
  refuse=True)
q("refuse", "Hello, prv1 says tighten the bonnet to the specified torque - what is that torque in N-m?",
  refuse=True)
q("refuse", "Hi, a customer asked what material the valve housing of cn11 is made of. Do we know?",
  refuse=True)
q("refuse", "Hello, we switched O-ring suppliers and the seat O-ring on prv1 seems to drag. Which grease or lubricant is specified for that O-ring?",
  refuse=True)
q("refuse", "Hi, a customer order came in for check valve cn25 and nobody here has built it. What's the first operation for cn25?",
  refuse=True)
q("refuse", "Morning, we're loading cn14 into the balancing tool. How many seconds does installing the spring take on cn14?",
  refuse=True)

for row in Q:
    for k in ("pattern",):
        if k in row["expect"]:
            re.compile(row["expect"][k])
out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(r, ensure_ascii=False) + "\n" for r in Q), encoding="utf-8")
print(len(Q), "questions")
