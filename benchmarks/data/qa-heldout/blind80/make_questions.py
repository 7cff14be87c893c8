"""Write questions.jsonl for blind80 (the paper's valve document, data_valve.txt). Facts checked with kb show."""
import json
import re
from pathlib import Path

ALL = [f"cn{i}" for i in range(1, 20)]


def exactly(*products):
    """Pattern: every product named as a whole word, no other cnN."""
    keep = "|".join(p[2:] for p in products)
    req = "".join(rf"(?=.*\b{p}\b)" for p in products)
    return rf"(?s)^{req}(?!.*\bcn(?!(?:{keep})\b)\d+\b)"


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last 6
q("first_last", "What's the very first thing done when building cn3?", all=["Install steel ball"])
q("first_last", "cn10 - which operation starts the job?", all=["Install O-ring"])
q("first_last", "Where do we begin on the cn14 check valve?", all=["Install spring"], none=["steel ball"])
q("first_last", "What is the last operation on relief valve cn9?", all=["Install lock nut"])
q("first_last", "how does cn8 finish, what's the final step", all=["Install valve seat"])
q("first_last", "Which step wraps up the cn7 assembly?", all=["Install valve sleeve"])

# product_tools 5
q("product_tools", "What tools do I need to have at the station for cn3?",
  all=["general tool", "thread tightening tool", "O-ring installation tool"], none=["pressing", "O-ring tool"])
q("product_tools", "List every tool used on cn14.", all=["general tool", "pressing tool"], none=["thread", "O-ring"])
q("product_tools", "Which tooling does the cn12 valve call for?",
  all=["O-ring tool", "general tool", "thread tool"], none=["pressing", "thread tightening", "installation tool"])
q("product_tools", "For cn7, what tools come into play across the whole process?",
  all=["O-ring installation tool", "general tool", "pressing tool"], none=["thread", "O-ring tool"])
q("product_tools", "tools needed to assemble the cn10 relief valve?",
  all=["O-ring installation tool", "pressing tool", "general tool", "thread tightening tool"], none=["O-ring tool"])

# product_parts 4
q("product_parts", "Give me the full parts list for cn5.", ids=["p118", "p122", "p116", "p120", "p178"])
q("product_parts", "Which part numbers go into cn13?", ids=["p175", "p111", "p134", "p131", "p149", "p133", "p168"])
q("product_parts", "What components do I have to kit for one cn18?", ids=["p94", "p148", "p92", "p95", "p100", "p146"])
q("product_parts", "cn7 bill of materials please", ids=["p93", "p152", "p147", "p129", "p101"])

# before_after 7 (document order; the KB stores the steps as a chain)
q("before_after", "On cn1, once the spring is in, what's the next step?", all=["Install plug"], none=["Pre-tighten"])
q("before_after", "What has to be finished on cn5 before the threaded plug can be press-fitted?",
  all=["Install valve core", "Install valve seat"], none=["Install O-ring"])
q("before_after", "In cn10, which operation comes right before the torque is applied?",
  all=["Install connecting rod"], none=["adjusting pin", "set screw"])
q("before_after", "After the conical valve core goes into cn18, what steps remain?",
  all=["Install plug", "Apply torque"], none=["O-ring"])
q("before_after", "cn9: what follows the component assembly step?",
  pattern=r"Install adjusting screw(?! seat)", none=["lock nut"])
q("before_after", "What do you do on cn14 just before pressing in the pin?", all=["Install valve body"], none=["steel ball"])
q("before_after", "Which operations come after the spring seat is fitted on cn16?",
  all=["Install plug", "Pre-tighten valve housing", "Apply torque", "Install O-ring"], none=["valve core"])

# times 7 (the document states no times: refusals)
q("times", "How long does it take to assemble one cn1 in total?", refuse=True)
q("times", "What's the cycle time of step 3 on cn5?", refuse=True)
q("times", "How many seconds does the first O-ring take on cn18?", refuse=True)
q("times", "total build time for the cn10 relief valve in minutes?", refuse=True)
q("times", "How long is the torque step on cn3?", refuse=True)
q("times", "Time needed to press the pin into cn14?", refuse=True)
q("times", "How much time should I plan for putting the lock nut on cn9?", refuse=True)

# counts 6
q("counts", "How many steps does relief valve cn9 have?", pattern=r"\b10\b")
q("counts", "Number of operations in cn6?", pattern=r"\b4\b")
q("counts", "How many set screws go into cn10?", pattern=r"\b2\b|\btwo\b")
q("counts", "How many different tools does cn5 need?", pattern=r"\b3\b|\bthree\b")
q("counts", "how many O-rings are fitted on cn18", pattern=r"\b3\b|\bthree\b")
q("counts", "How many parts make up cn5?", pattern=r"\b5\b|\bfive\b")

# products_using 6
q("products_using", "Which valves need the pressing tool?", pattern=exactly("cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"))
q("products_using", "Where is conical spring p122 used?", pattern=exactly("cn5", "cn8"))
q("products_using", "Which products take O-ring p172?", pattern=exactly("cn2", "cn16", "cn17"))
q("products_using", "Is the plain 'thread tool' used on any valve? which ones", pattern=exactly("cn12"))
q("products_using", "which check valves use spring p161?", pattern=exactly("cn14", "cn15"))
q("products_using", "Every product that uses O-ring p175?", pattern=exactly("cn1", "cn9", "cn11", "cn12", "cn13", "cn16"))

# loose_step 6
q("loose_step", "On cn5, what tool is used for the bit where the threaded plug gets pressed home?", all=["pressing tool"])
q("loose_step", "cn9: which tool do I use when the lock nut goes onto the adjusting screw?", all=["thread tightening tool"])
q("loose_step", "In cn3, which step is the one where the assembly gets turned into the valve seat?", all=["Rotate valve seat"])
q("loose_step", "For cn10, what parts are needed where the little steel ball is pushed into the spring seat?", ids=["p181", "p140"])
q("loose_step", "Which O-ring goes into the housing groove at the end of cn1?", pattern=r"\bp167\b", none=["p175"])
q("loose_step", "What tool is used on cn18 for screwing the plug into the seat?", all=["thread tightening tool"])

# part_ref 5
q("part_ref", "What is p165 for?", all=["retaining ring"], pattern=r"\bcn9\b")
q("part_ref", "How many of p157 does cn10 need?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "what's p100", all=["conical valve core"])
q("part_ref", "Where does p144 go?", all=["connecting rod"], pattern=r"\bcn10\b")
q("part_ref", "p163 - what part is that and which valve is it in?", all=["outer valve seat"], pattern=r"\bcn19\b")

# refuse 8 (not in the documents; no part ID in the question)
q("refuse", "What torque should cn1 be tightened to?", refuse=True)
q("refuse", "Who supplies the O-rings for cn13?", refuse=True)
q("refuse", "What material is the steel ball in cn3 made of?", refuse=True)
q("refuse", "How many operators does the cn17 line need?", refuse=True)
q("refuse", "What does one cn6 cost?", refuse=True)
q("refuse", "What pressure is cn19 leak tested at?", refuse=True)
q("refuse", "Which grease goes on the O-rings of cn2?", refuse=True)
q("refuse", "What is the diameter of the steel ball in cn4?", refuse=True)

for row in Q:
    if "pattern" in row["expect"]:
        re.compile(row["expect"]["pattern"])
    if row["expect"].get("refuse"):
        assert not re.search(r"\bp\d+\b", row["question"], re.I), row
out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(r) + "\n" for r in Q), encoding="utf-8")
print(len(Q), "questions")
