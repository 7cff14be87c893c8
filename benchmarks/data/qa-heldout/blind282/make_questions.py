"""Write questions.jsonl for held-out set blind282 (docs: prv1.md, data_valve.txt, copied unchanged)."""
import json
from pathlib import Path


def prods(yes, no=()):
    """Whole-word pattern: every product in yes named, none in no."""
    return "(?s)^" + "".join(rf"(?=.*\b{p}\b)" for p in yes) + "".join(rf"(?!.*\b{p}\b)" for p in no)


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (valves: document order)
q("first_last", "What's the very first thing you do when building cn9?", all=["Install O-ring"])
q("first_last", "cn10 - which operation finishes it off?", all=["Install set screw"])
q("first_last", "Where do I start on the cn14 check valve?", all=["Install spring"], none=["steel ball"])
q("first_last", "last step for cn7 please", all=["Install valve sleeve"])
q("first_last", "Which operation opens the cn5 instruction?", all=["Install valve core"])
q("first_last", "What is the final operation on check valve cn18?", all=["Apply torque"])

# product_tools
q("product_tools", "Which tools do I need on the bench to build prv1?",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "what tooling does cn5 call for", all=["general tool", "pressing tool", "O-ring installation tool"],
  none=["thread tightening"])
q("product_tools", "List every tool used across the cn18 process.", all=["O-ring tool", "general tool", "thread tightening tool"],
  none=["pressing"])
q("product_tools", "For the relief valve cn10, what tools will the operator use?",
  all=["O-ring installation tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "tools needed for cn3?", all=["general tool", "thread tightening tool", "O-ring installation tool"],
  none=["pressing"])

# product_parts (exact part-ID sets)
q("product_parts", "Give me the full parts list for cn1.", ids=["p175", "p111", "p113", "p109", "p115", "p167"])
q("product_parts", "what parts go into cn7", ids=["p93", "p152", "p147", "p129", "p101"])
q("product_parts", "Which part numbers does the cn19 check valve consume?", ids=["p174", "p126", "p180", "p163", "p173", "p164"])
q("product_parts", "I need to kit prv1 - which parts does it take?", ids=[f"p{n}" for n in range(201, 213)])

# before_after (prv1 precedence; valves in document order)
q("before_after", "On prv1, what has to be finished right before the lock nut gets tightened?",
  all=["Install stem assembly"], none=["Insert valve stem", "Press-fit guide bushing"])
q("before_after", "What must be done before the diaphragm can go on in prv1?", all=["Tighten lock nut"],
  none=["Install spring seat", "Press-fit valve seat"])
q("before_after", "prv1 op 50, installing the spring assembly - which operations does it wait on directly?",
  all=["Install diaphragm", "Install spring seat"], none=["Press-fit valve seat", "Install seat O-ring"])
q("before_after", "Once the spring assembly is in on prv1, what can be done next?",
  all=["Pre-tighten bonnet", "Apply torque"], none=["Tighten lock nut"])
q("before_after", "Does the guide bushing have to be pressed in before the diaphragm is installed on prv1?", yes=True)
q("before_after", "Is pressing the valve seat in a prerequisite for installing the spring assembly on prv1?", yes=False)
q("before_after", "In cn7, which step comes just before the valve seat is installed?", all=["Install valve core"],
  none=["Install valve sleeve", "Install O-ring"])

# times (prv1 in seconds; valves have no times -> refuse)
q("times", "How long is op 90 on prv1?", pattern=r"\b138\b")
q("times", "prv1: how much time does pressing the guide bushing into the body take?", pattern=r"\b102\b")
q("times", "What's the total assembly time for the prv1 pressure reducing valve?",
  pattern=r"\b1,?135\b|\b18\.9\d*\s*min|18\s*min\w*,?\s*(and\s*)?55")
q("times", "time for fitting the O-ring into the valve seat groove on prv1?", pattern=r"\b124\b")
q("times", "How many seconds does tightening the lock nut take (prv1)?", pattern=r"\b58\b")
q("times", "On prv1, how long do the two bonnet tightening steps take together?", pattern=r"\b145\b")
q("times", "What's the total build time for cn9?", refuse=True)

# counts
q("counts", "How many steps are in the cn10 process?", pattern=r"\b12\b|\btwelve\b")
q("counts", "number of operations for cn9?", pattern=r"\b10\b|\bten\b")
q("counts", "How many set screws go into the cn10 relief valve?", pattern=r"\b2\b|\btwo\b")
q("counts", "How many different tools does prv1 need?", pattern=r"\b4\b|\bfour\b")
q("counts", "how many O-rings does cn18 get", pattern=r"\b3\b|\bthree\b")
q("counts", "How many distinct part numbers are on the prv1 work instruction?", pattern=r"\b12\b|\btwelve\b")

# products_using (whole-word product patterns)
q("products_using", "Which products need the pressing tool?",
  pattern=prods(["prv1", "cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"], ["cn1", "cn9", "cn18", "cn19"]))
q("products_using", "Where is O-ring p175 used?", pattern=prods(["cn1", "cn9", "cn11", "cn12", "cn13", "cn16"], ["cn2", "cn17"]))
q("products_using", "which valves take spring p161", pattern=prods(["cn14", "cn15"], ["cn1", "cn16"]))
q("products_using", "What products is O-ring p178 fitted to?", pattern=prods(["cn5", "cn8"], ["cn6", "cn7"]))
q("products_using", "p172 - which valves use it?", pattern=prods(["cn2", "cn16", "cn17"], ["cn1", "cn19"]))
q("products_using", "Which products call for part p173?", pattern=prods(["cn9", "cn19"], ["cn10", "cn18"]))

# loose_step
q("loose_step", "In cn5, which step is the one where the threaded plug gets pressed home?", pattern=r"Press-fit threaded plug")
q("loose_step", "prv1: which op number is the one where the bushing is pushed into the body?", pattern=r"\b100\b|Press-fit guide bushing")
q("loose_step", "what tool do I use for the bit where the stem gets its O-ring on prv1?", all=["O-ring tool"],
  none=["pressing", "thread tightening"])
q("loose_step", "On cn10, what's the step number where the small pin goes into the connecting rod side hole?", pattern=r"\b10\b|Install pin\b")
q("loose_step", "cn3 - which operation drops the ball into the seat's inner hole?", all=["Install steel ball"])
q("loose_step", "Which step of cn9 is where the retaining ring goes into the groove?", pattern=r"\b4\b|\bfour\b|\bfourth\b|Install retaining ring")

# part_ref
q("part_ref", "what is p164?", all=["conical valve sleeve"])
q("part_ref", "What's part p212 for?", all=["lock nut"])
q("part_ref", "how many p157 does cn10 use", pattern=r"\b2\b|\btwo\b")
q("part_ref", "Which cn10 step uses p144?", all=["connecting rod"])
q("part_ref", "What is p11 and where does it go?", all=["O-ring"], pattern=r"\bcn3\b")

# refuse (no part IDs)
q("refuse", "What torque value is the bonnet tightened to on prv1?", refuse=True)
q("refuse", "Who supplies the diaphragm for prv1?", refuse=True)
q("refuse", "What's the cycle time of cn4?", refuse=True)
q("refuse", "How long does it take to build a cn12?", refuse=True)
q("refuse", "Which lubricant goes on the O-rings in cn19?", refuse=True)
q("refuse", "What is the takt time on the prv1 line?", refuse=True)
q("refuse", "How much press force does the guide bushing need on prv1?", refuse=True)
q("refuse", "How many operators staff the cn10 station?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(x) + "\n" for x in Q))
print(len(Q), "questions ->", out)
