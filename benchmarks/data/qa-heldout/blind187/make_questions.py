"""Write questions.jsonl for held-out set blind187 (docs/data_valve.txt, the paper's valve document, unchanged).

Expectations follow the document and what `kb show cnN --json` stores: 19 products cn1-cn19 (cn9, cn10 relief
valves, the rest check valves), steps in document order (a chain), no times anywhere.
"""
import json
from pathlib import Path

PRODUCTS = [f"cn{i}" for i in range(1, 20)]


def products(*inc):
    """Whole-word product pattern: every product in inc named, no other product named."""
    exc = [p for p in PRODUCTS if p not in inc]
    return ("^" + "".join(rf"(?=[\s\S]*\b{p}\b)" for p in inc)
            + "".join(rf"(?![\s\S]*\b{p}\b)" for p in exc))


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


REFUSE = {"refuse": True}

# first_last (6)
q("first_last", "What's the very last thing done when building relief valve no. 9?", all=["Install lock nut"])
q("first_last", "Where does assembly of Cn5 start - which operation comes first?", all=["Install valve core"])
q("first_last", "how does cn18 finish up", all=["Apply torque"])
q("first_last", "Final operation for check-valve 14?", all=["Install pin"])
q("first_last", "What do we do first on the number 3 check valve?", all=["Install steel ball"])
q("first_last", "Which step closes out the CN8 build?", all=["Install valve seat"])

# product_tools (5)
q("product_tools", "Which tools do I need at the bench for valve cn-12?",
  all=["O-ring tool", "general tool", "thread tool"],
  none=["thread tightening tool", "pressing tool", "O-ring installation tool"])
q("product_tools", "List all the tooling used to put together CN14.",
  all=["general tool", "pressing tool"],
  none=["thread tightening tool", "O-ring tool", "O-ring installation tool"])
q("product_tools", "what tools does relief valve cn10 call for",
  all=["O-ring installation tool", "pressing tool", "general tool", "thread tightening tool"],
  none=["O-ring tool", "thread tool"])
q("product_tools", "Give me every tool used across the whole cn1 process.",
  all=["O-ring tool", "general tool", "thread tightening tool", "O-ring installation tool"],
  none=["pressing tool", "thread tool"])
q("product_tools", "Tools needed for check-valve 5?",
  all=["general tool", "pressing tool", "O-ring installation tool"],
  none=["thread tightening tool", "O-ring tool", "thread tool"])

# product_parts (4)
q("product_parts", "Which parts go into CN7? I need the full list of part numbers.",
  ids=["p93", "p152", "p147", "p129", "p101"])
q("product_parts", "bill of materials for cn18 please", ids=["p94", "p148", "p92", "p95", "p100", "p146"])
q("product_parts", "What part numbers does the number 13 check valve use?",
  ids=["p175", "p111", "p134", "p131", "p149", "p133", "p168"])
q("product_parts", "Every component that ends up in Cn5?", ids=["p118", "p122", "p116", "p120", "p178"])

# before_after (7), document order (the KB stores each product's steps as a chain)
q("before_after", "On CN7, what has to be finished before the valve seat gets installed and pre-pressed?",
  all=["Install O-ring", "Install spring", "Install valve core"], none=["Install valve sleeve"])
q("before_after", "Relief valve no. 9: which step comes immediately before the lock nut goes on?",
  all=["Install adjusting screw seat"], none=["Component assembly"])
q("before_after", "What's the next operation on cn18 once the conical valve core is in?",
  all=["Install plug"], none=["Install O-ring"])
q("before_after", "After the conical valve sleeve goes into cn19, what steps are still left?",
  all=["Install plug", "Pre-tighten plug", "Apply torque"], none=["Install O-ring"])
q("before_after", "What needs doing on check-valve 14 before the pin is pressed in?",
  all=["Install spring", "Install steel ball", "Install valve body"])
q("before_after", "For cn10, which operation is done right before torque is applied?",
  all=["Install connecting rod"], none=["Install adjusting pin"])
q("before_after", "On Cn16 does the spring seat go in before the spring?", yes=False)

# times (7): the document states no times, so all are refusals
q("times", "How long does step 3 of CN7 take?", **REFUSE)
q("times", "What's the total assembly time for relief valve no. 9?", **REFUSE)
q("times", "how many seconds is the torque step on cn1", **REFUSE)
q("times", "How much time should I budget for pressing the pin into the valve body on check-valve 14?", **REFUSE)
q("times", "What is the cycle time of valve cn-18?", **REFUSE)
q("times", "How long does it take to fit all three O-rings on cn19?", **REFUSE)
q("times", "Duration of the set screw step on Cn10, in minutes?", **REFUSE)

# counts (6)
q("counts", "How many steps are in the cn10 process?", pattern=r"\b12\b")
q("counts", "relief valve no. 9 - number of operations?", pattern=r"\b10\b")
q("counts", "How many different parts does CN5 need?", pattern=r"\b5\b")
q("counts", "How many set screws go into cn10?", pattern=r"\b(2|two)\b")
q("counts", "Count of O-rings fitted on check-valve 18?", pattern=r"\b(3|three)\b")
q("counts", "How many distinct tools are used on valve cn-12?", pattern=r"\b(3|three)\b")

# products_using (6)
q("products_using", "Which valves use the thread tool?", pattern=products("cn12"))
q("products_using", "Which products need the pressing tool?",
  pattern=products("cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"))
q("products_using", "Where is O-ring p175 used?", pattern=products("cn1", "cn9", "cn11", "cn12", "cn13", "cn16"))
q("products_using", "Which valves take conical spring p122?", pattern=products("cn5", "cn8"))
q("products_using", "what products is O-ring p172 fitted to", pattern=products("cn2", "cn16", "cn17"))
q("products_using", "Which assemblies use spring seat p133?", pattern=products("cn13", "cn16"))

# loose_step (6)
q("loose_step", "On cn10, which step is the one where the little pin goes through the side hole of the connecting rod?",
  all=["Install pin"], pattern=r"\b10\b")
q("loose_step", "Which step on Cn5 is where the threaded plug gets pressed home?",
  all=["Press-fit threaded plug"], pattern=r"\b3\b")
q("loose_step", "valve cn-12: at which step is the main valve sleeve snugged up before the torque goes on?",
  all=["Pre-tighten main valve sleeve"], pattern=r"\b5\b")
q("loose_step", "What tool is used when the retaining ring goes into the groove on relief valve no. 9?",
  all=["O-ring installation tool"])
q("loose_step", "On the number 3 check valve, which step is the one where the ball-and-spring assembly is turned into the valve seat?",
  all=["Rotate valve seat"], pattern=r"\b3\b")
q("loose_step", "cn10: what tool do you use for the bit where the steel ball is pressed into the spring seat?",
  all=["pressing tool"])

# part_ref (5)
q("part_ref", "what is p181", all=["steel ball"])
q("part_ref", "What's p97 for?", all=["lock nut"])
q("part_ref", "How many of part p157 does cn10 need?", pattern=r"\b(2|two)\b")
q("part_ref", "What kind of part is p164?", all=["conical valve sleeve"])
q("part_ref", "In relief valve no. 9, at which step is p165 put in?", all=["retaining ring"], pattern=r"\b4\b")

# refuse (8): nothing in the document answers these
q("refuse", "What torque value should the valve housing on cn1 be tightened to?", **REFUSE)
q("refuse", "Who is the supplier of the O-rings for CN2?", **REFUSE)
q("refuse", "What does one check-valve 4 cost?", **REFUSE)
q("refuse", "How do I assemble check valve cn20?", **REFUSE)
q("refuse", "What material is the steel ball in the number 3 check valve made of?", **REFUSE)
q("refuse", "What opening pressure is relief valve no. 9 set to?", **REFUSE)
q("refuse", "How many operators are needed to build cn13?", **REFUSE)
q("refuse", "Which grease should be used on the O-rings of Cn16?", **REFUSE)

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    out.write_text("".join(json.dumps(x) + "\n" for x in Q))
    print(len(Q), "questions ->", out)
