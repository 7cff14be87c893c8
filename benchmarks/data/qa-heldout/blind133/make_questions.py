"""Write questions.jsonl for held-out set blind133 (written blind; expectations from the documents and `kb show`)."""
import json
from pathlib import Path

Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


def products(want, not_want=()):
    """A pattern that needs every product in `want` as a whole word and none in `not_want`."""
    neg = "".join(rf"(?![\s\S]*\b{p}\b)" for p in not_want)
    pos = "".join(rf"(?=[\s\S]*\b{p}\b)" for p in want)
    return "^" + neg + pos


# first_last (6) - connectors/valves: document order
q("first_last", "What is the very first thing done when building check valve cn3?", all=["Install steel ball"])
q("first_last", "On the relief valve cn9, which operation closes out the sequence?", all=["Install lock nut"])
q("first_last", "Please confirm the final step for cn10.", all=["Install set screw"])
q("first_last", "cn7 - what's the last operation before it's done?", all=["Install valve sleeve"])
q("first_last", "Where does assembly of cn14 begin?", all=["Install spring"])
q("first_last", "Which step wraps up check valve cn8?", all=["Install valve seat"])

# product_tools (5)
q("product_tools", "List all the tools needed to build the pressure reducing valve prv1.",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "Which tooling do I have to have at the station for cn7?",
  all=["O-ring installation tool", "general tool", "pressing tool"], none=["thread"])
q("product_tools", "Please confirm the complete tool set for check valve cn12.",
  all=["O-ring tool", "general tool", "thread tool"], none=["thread tightening", "pressing"])
q("product_tools", "what tools does cn5 use across its steps?",
  all=["general tool", "pressing tool", "O-ring installation tool"], none=["thread"])
q("product_tools", "Tools required for cn18, all of them please.",
  all=["O-ring tool", "general tool", "thread tightening tool"], none=["pressing", "installation tool"])

# product_parts (4)
q("product_parts", "Give me every part number that goes into prv1.",
  ids=[f"p{n}" for n in range(201, 213)])
q("product_parts", "Which parts make up check valve cn1? Part numbers please.",
  ids=["p175", "p111", "p113", "p109", "p115", "p167"])
q("product_parts", "Bill of materials for cn5 - what parts are consumed?",
  ids=["p118", "p122", "p116", "p120", "p178"])
q("product_parts", "I need the full parts list for cn8.",
  ids=["p178", "p127", "p122", "p128", "p130"])

# before_after (7)
q("before_after", "In prv1, what has to be finished immediately before op 110, the stem assembly install?",
  all=["Insert valve stem", "Press-fit guide bushing"], none=["Install stem O-ring", "Tighten lock nut"])
q("before_after", "Which operations can start directly once the spring assembly (op 50) is in on prv1?",
  all=["Pre-tighten bonnet", "Apply torque"], none=["Tighten lock nut", "Install stem assembly"])
q("before_after", "For prv1, list everything that must be done - all the way back - before the diaphragm goes in.",
  all=["Tighten lock nut", "Install stem assembly", "Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"],
  none=["Install seat O-ring", "Press-fit valve seat", "Install spring seat"])
q("before_after", "prv1: which operations depend, directly or indirectly, on the seat O-ring being installed first?",
  all=["Press-fit valve seat"], none=["Install diaphragm", "Tighten lock nut", "Install spring assembly", "Pre-tighten bonnet"])
q("before_after", "Is it right that on prv1 the diaphragm can only be installed after the lock nut is tightened?", yes=True)
q("before_after", "On cn10, what comes right after the torque is applied?",
  all=["Install adjusting pin"], none=["Component assembly", "Install set screw"])
q("before_after", "cn16 - once the spring seat is in, what's the next operation?",
  all=["Install plug"], none=["Pre-tighten", "Apply torque"])

# times (7) - prv1 only (the valves have no times)
q("times", "How long is op 90 on prv1, the valve stem insertion?", pattern=r"\b138\b")
q("times", "What's the time allowed for press-fitting the guide bushing in prv1?", pattern=r"\b102\b")
q("times", "Total assembly time for the pressure reducing valve, all twelve operations added up?",
  pattern=r"\b1,?135\b|18\.9")
q("times", "prv1 operation 120 - how many seconds?", pattern=r"\b58\b")
q("times", "How much time does pressing the valve seat into the body take on prv1?", pattern=r"\b82\b")
q("times", "Which prv1 operation takes the longest, and how long is it?", all=["Install stem assembly"], pattern=r"\b147\b")
q("times", "Please confirm the time for putting the diaphragm on in prv1.", pattern=r"\b71\b")

# counts (6)
q("counts", "How many operations does the prv1 work instruction have?", pattern=r"\b12\b|\btwelve\b")
q("counts", "Number of steps for relief valve cn9?", pattern=r"\b10\b|\bten\b")
q("counts", "how many steps in cn5", pattern=r"\b4\b|\bfour\b")
q("counts", "How many different tools are used on prv1?", pattern=r"\b4\b|\bfour\b")
q("counts", "How many O-rings get fitted on cn18 in total?", pattern=r"\b3\b|\bthree\b")
q("counts", "Count the distinct tools for cn12, please.", pattern=r"\b3\b|\bthree\b")

# products_using (6)
q("products_using", "Which product is the 'thread tool' used on?",
  pattern=products(["cn12"], ["cn1", "cn11", "cn13", "prv1"]))
q("products_using", "Which products need the pressing tool somewhere in their process?",
  pattern=products(["prv1", "cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"], ["cn1", "cn2", "cn3", "cn4", "cn9", "cn11", "cn12"]))
q("products_using", "Where is O-ring p175 used? Which products?",
  pattern=products(["cn1", "cn9", "cn11", "cn12", "cn13", "cn16"], ["cn2", "cn10", "cn17", "prv1"]))
q("products_using", "Which valves take conical spring p122?",
  pattern=products(["cn5", "cn8"], ["cn6", "cn7", "cn10"]))
q("products_using", "Please confirm which products have O-ring p172 in them.",
  pattern=products(["cn2", "cn16", "cn17"], ["cn1", "cn13", "cn11"]))
q("products_using", "Valve body p159 - which products is it in?",
  pattern=products(["cn14", "cn15"], ["cn16", "prv1"]))

# loose_step (6)
q("loose_step", "On prv1, what tool is used for the bit where the guide bushing gets pushed into the body?",
  all=["pressing tool"], none=["general tool", "thread"])
q("loose_step", "prv1 - which part number goes on when the diaphragm is laid onto the stem assembly?", ids=["p204"])
q("loose_step", "What's the op number for tightening the bonnet to its final torque on prv1?", pattern=r"\b70\b")
q("loose_step", "cn10: for pressing the little steel ball into the side hole of the spring seat, which tool do I grab?",
  all=["pressing tool"], none=["general tool", "thread"])
q("loose_step", "On cn9, what's the part number of the ring that gets snapped into the seat's O-ring groove?", ids=["p165"])
q("loose_step", "cn19 - the step where the plug is screwed into the outer valve seat, what tool is that?",
  all=["thread tightening tool"], none=["O-ring tool", "general tool"])

# part_ref (5)
q("part_ref", "what is p211", all=["guide bushing"])
q("part_ref", "How many of p157 go into cn10?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "What is part p209 and what is it for?", all=["valve stem"])
q("part_ref", "p160 - what part is that?", pattern=r"\bpin\b")
q("part_ref", "Tell me about p97.", all=["lock nut"])

# refuse (8) - not in the documents; no part ID in the question
q("refuse", "How long does the torque step take on check valve cn1?", refuse=True)
q("refuse", "What's the total cycle time for relief valve cn10?", refuse=True)
q("refuse", "What torque value in N-m is specified for the bonnet on prv1?", refuse=True)
q("refuse", "What does one prv1 unit cost to assemble?", refuse=True)
q("refuse", "What press force is set on the pressing tool when the threaded plug is press-fit on cn5?", refuse=True)
q("refuse", "What material is the prv1 diaphragm made of?", refuse=True)
q("refuse", "How many seconds is the last O-ring step on cn13?", refuse=True)
q("refuse", "Who is the supplier for the O-rings used on the check valves?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(x) + "\n" for x in Q))
print(len(Q), "questions")
