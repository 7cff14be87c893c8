"""Writes questions.jsonl for held-out set blind230 (written blind; see README.md)."""
import json
from pathlib import Path

Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


def both(*names):
    return "(?s)" + "".join(rf"(?=.*\b{n}\b)" for n in names)


# first_last (check valves: document order, which the KB stores as a chain)
q("first_last", "what's the first thing you do when building cn5?", all=["Install valve core"])
q("first_last", "Which operation finishes off relief valve cn9?", all=["Install lock nut"])
q("first_last", "cn14 - where does the assembly start?", all=["Install spring"], none=["Install steel ball"])
q("first_last", "What is the final step on cn18?", all=["Apply torque"])
q("first_last", "Opening operation for the cn10 relief valve?", all=["Install O-ring"])
q("first_last", "and the last op on cn8 is...?", all=["Install valve seat"])

# product_tools
q("product_tools", "Which tools do I need at the bench for cn12?", all=["O-ring tool", "general tool", "thread tool"], none=["pressing tool", "thread tightening"])
q("product_tools", "List every tool used to assemble the pressure reducing valve prv1.", all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "what tooling does cn5 call for?", all=["general tool", "pressing tool", "O-ring installation tool"], none=["thread"])
q("product_tools", "Tools for cn14, please.", all=["general tool", "pressing tool"], none=["O-ring", "thread"])
q("product_tools", "Which tools show up anywhere in the cn9 process?", all=["O-ring tool", "O-ring installation tool", "general tool", "thread tightening tool"], none=["pressing tool"])

# product_parts
q("product_parts", "Give me the full parts list for cn5.", ids=["p118", "p122", "p116", "p120", "p178"])
q("product_parts", "Which part numbers go into prv1?", ids=[f"p{n}" for n in range(201, 213)])
q("product_parts", "what parts are used on cn18", ids=["p94", "p148", "p92", "p95", "p100", "p146"])
q("product_parts", "Bill of materials for check valve cn3?", ids=["p105", "p103", "p91", "p107", "p11"])

# before_after (prv1 has real precedence; check valves document order)
q("before_after", "On prv1, what has to be finished right before op 110 can start?", all=["Insert valve stem", "Press-fit guide bushing"], none=["Tighten lock nut", "Install seat O-ring"])
q("before_after", "Which operations directly feed Install spring assembly in prv1?", all=["Install diaphragm", "Install spring seat"], none=["Install seat O-ring", "Press-fit valve seat"])
q("before_after", "Once the spring assembly is installed on prv1, what can be done next?", all=["Pre-tighten bonnet", "Apply torque"], none=["Install diaphragm"])
q("before_after", "Everything that must be done, directly or indirectly, before the diaphragm goes in on prv1?", all=["Tighten lock nut", "Install stem assembly", "Insert valve stem", "Install stem O-ring", "Press-fit guide bushing"], none=["Install seat O-ring", "Press-fit valve seat", "Install spring seat"])
q("before_after", "Does the press-fit of the valve seat on prv1 have to wait for the seat O-ring?", yes=True)
q("before_after", "prv1: is Install spring seat required to come before Install diaphragm?", yes=False)
q("before_after", "In cn18, what step follows installing the conical valve core?", all=["Install plug"], none=["Install O-ring"])

# times (prv1 only; the valve file has no times)
q("times", "How long does op 90 take on prv1?", pattern=r"\b138\b")
q("times", "prv1 - time for pressing the guide bushing into the body?", pattern=r"\b102\b")
q("times", "What's the total assembly time of prv1 if you add up every operation?", pattern=r"\b1,?135\b")
q("times", "how many seconds is the first op (op 10) on prv1", pattern=r"\b124\b")
q("times", "How long does it take to tighten the lock nut on prv1?", pattern=r"\b58\b")
q("times", "What time is given for bringing the prv1 bonnet up to torque?", pattern=r"\b78\b")
q("times", "Time to put the diaphragm in on the pressure reducing valve?", pattern=r"\b71\b")

# counts
q("counts", "How many operations does prv1 have?", pattern=r"\b12\b|\btwelve\b")
q("counts", "number of steps in cn10?", pattern=r"\b12\b|\btwelve\b")
q("counts", "How many steps is the cn9 relief valve process?", pattern=r"\b10\b|\bten\b")
q("counts", "How many set screws does cn10 take?", pattern=r"\b2\b|\btwo\b")
q("counts", "How many different tools are used on prv1?", pattern=r"\b4\b|\bfour\b")
q("counts", "how many steps to build cn16", pattern=r"\b8\b|\beight\b")

# products_using
q("products_using", "Which valves use O-ring p178?", pattern=both("cn5", "cn8"))
q("products_using", "Where is spring p161 used?", pattern=both("cn14", "cn15"))
q("products_using", "Which product is assembled with the 'thread tool'?", pattern=r"\bcn12\b")
q("products_using", "what products need O-ring p173", pattern=both("cn9", "cn19"))
q("products_using", "Which product uses valve body p203?", pattern=r"\bprv1\b")
q("products_using", "Valve core p134 - which valves is it in?", pattern=both("cn13", "cn16"))

# loose_step
q("loose_step", "on prv1, which step is the bit where the seat gets pressed into the body?", all=["Press-fit valve seat"])
q("loose_step", "prv1: the step where the O-ring goes onto the stem?", all=["Install stem O-ring"])
q("loose_step", "In cn10, which step is it where the pin gets pushed into the connecting rod?", all=["Install pin"])
q("loose_step", "cn5 - the operation where the threaded plug is pressed home, what is it called?", all=["Press-fit threaded plug"])
q("loose_step", "Which cn9 step puts the retaining ring into the groove?", all=["Install retaining ring"])
q("loose_step", "the prv1 step where the bonnet gets brought up to the specified torque?", all=["Apply torque"])

# part_ref
q("part_ref", "what is p211?", all=["guide bushing"])
q("part_ref", "How many of p157 go into cn10?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "What's part p212?", all=["lock nut"])
q("part_ref", "p181 - what is that part?", all=["steel ball"])
q("part_ref", "What is p164 used for?", all=["conical valve sleeve"])

# refuse (no part ID in these)
q("refuse", "How long does pressing the valve sleeve take on cn7?", refuse=True)
q("refuse", "What is the total assembly time for the cn10 relief valve?", refuse=True)
q("refuse", "how many seconds is step 3 on cn1", refuse=True)
q("refuse", "What torque value in N-m is specified for the Apply torque op on prv1?", refuse=True)
q("refuse", "Who supplies the diaphragm for prv1?", refuse=True)
q("refuse", "What material is the steel ball in cn3 made of?", refuse=True)
q("refuse", "How much does the pressing tool cost?", refuse=True)
q("refuse", "What cracking pressure is relief valve cn9 set to?", refuse=True)

Path(__file__).with_name("questions.jsonl").write_text("".join(json.dumps(r) + "\n" for r in Q))
print(len(Q))
