"""Write questions.jsonl for held-out set blind113 (docs/data_valve.txt, the paper's valve document)."""
import json
from pathlib import Path

ALL = [f"cn{i}" for i in range(1, 20)]


def products(yes):
    """A pattern: every product in `yes` named as a whole word, no other cnN named."""
    pos = "".join(rf"(?=.*\b{p}\b)" for p in yes)
    neg = "".join(rf"(?!.*\b{p}\b)" for p in ALL if p not in yes)
    return "(?s)^" + pos + neg


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "What's the very first thing you do when building cn3?", all=["Install steel ball"])
q("first_last", "cn19 - which operation finishes the job?", all=["Apply torque"])
q("first_last", "Last step on the cn14 check valve?", all=["Install pin"])
q("first_last", "How does the cn9 relief valve end, what's the final operation?", all=["Install lock nut"])
q("first_last", "Where do we start on cn5?", all=["Install valve core"])
q("first_last", "what closes out the cn10 routing", all=["Install set screw"])

# product_tools (5)
q("product_tools", "Which tools do I need at the bench for cn1?",
  all=["O-ring tool", "general tool", "thread tightening tool", "O-ring installation tool"], none=["pressing tool"])
q("product_tools", "List the tooling for check valve cn5.",
  all=["general tool", "pressing tool", "O-ring installation tool"], none=["thread tightening tool"])
q("product_tools", "What tools does the cn12 build call for?",
  all=["O-ring tool", "general tool", "thread tool"], none=["pressing tool", "O-ring installation tool"])
q("product_tools", "Tools needed to put a cn7 together?",
  all=["O-ring installation tool", "general tool", "pressing tool"], none=["thread tightening tool"])
q("product_tools", "I'm setting up for cn18 - what tools go on the station?",
  all=["O-ring tool", "general tool", "thread tightening tool"], none=["pressing tool", "O-ring installation tool"])

# product_parts (4)
q("product_parts", "Give me the full parts list for cn1.", ids=["p175", "p111", "p113", "p109", "p115", "p167"])
q("product_parts", "Which part numbers do I pick from stores for cn5?", ids=["p118", "p122", "p116", "p120", "p178"])
q("product_parts", "What parts go into the cn18 check valve?", ids=["p94", "p148", "p92", "p95", "p100", "p146"])
q("product_parts", "Parts I need to kit for one cn7?", ids=["p93", "p152", "p147", "p129", "p101"])

# before_after (7), document order
q("before_after", "On cn1, once the spring is in, what's the next step?",
  all=["Install plug"], none=["Pre-tighten valve housing", "Install valve core"])
q("before_after", "What happens just before the torque is applied on cn19?",
  all=["Pre-tighten plug"], none=["Install conical valve sleeve"])
q("before_after", "Which steps have to be done before the threaded plug is press-fitted on cn5?",
  all=["Install valve core", "Install valve seat"], none=["Install O-ring"])
q("before_after", "After the torque step on cn10, what's still left to do?",
  all=["Install adjusting pin", "Install pin", "Component assembly", "Install set screw"],
  none=["Install connecting rod", "Install conical spring", "Install spring seat"])
q("before_after", "cn7: is the O-ring fitted before the valve core goes in?", yes=True)
q("before_after", "For cn14, does the pin get pressed in before the valve body is fitted?", yes=False)
q("before_after", "In cn9, which step comes straight after the retaining ring?",
  all=["Install spring"], none=["Install valve seat", "Component assembly"])

# times (7): the document gives no times -> refusals
q("times", "How long does the pre-tighten take on cn1?", refuse=True)
q("times", "What's the total cycle time for one cn10?", refuse=True)
q("times", "How many seconds is step 3 on cn5?", refuse=True)
q("times", "How long should fitting the O-ring on cn7 take?", refuse=True)
q("times", "Which step of cn9 takes the longest?", refuse=True)
q("times", "How many minutes to build a cn18 from start to finish?", refuse=True)
q("times", "What's the time allowed for applying torque on cn13?", refuse=True)

# counts (6)
q("counts", "How many steps are there in the cn10 process?", pattern=r"\b12\b")
q("counts", "Number of operations for relief valve cn9?", pattern=r"\b10\b")
q("counts", "cn16 has how many assembly steps?", pattern=r"\b8\b")
q("counts", "How many set screws does cn10 take?", pattern=r"\b(2|two)\b")
q("counts", "How many different tools are used on cn5?", pattern=r"\b(3|three)\b")
q("counts", "How many of the cn18 steps are O-ring fitting?", pattern=r"\b(3|three)\b")

# products_using (6)
q("products_using", "Which valves need the pressing tool?", pattern=products(["cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"]))
q("products_using", "Who uses the plain 'thread tool'?", pattern=products(["cn12"]))
q("products_using", "Which products use O-ring p175?", pattern=products(["cn1", "cn9", "cn11", "cn12", "cn13", "cn16"]))
q("products_using", "Where is O-ring p172 used?", pattern=products(["cn2", "cn16", "cn17"]))
q("products_using", "Which valves take the conical spring p122?", pattern=products(["cn5", "cn8"]))
q("products_using", "Plug p110 - which products is it in?", pattern=products(["cn2", "cn17"]))

# loose_step (6)
q("loose_step", "On cn5, which step is the one where the threaded plug gets pressed home?", all=["Press-fit threaded plug"])
q("loose_step", "cn10: the bit where the little pin goes into the connecting rod's side hole - which step number?",
  pattern=r"\b10\b", all=["Install pin"])
q("loose_step", "What tool do I use when pressing the pin into the valve body on cn14?", all=["pressing tool"])
q("loose_step", "For cn9, which step screws the lock nut onto the adjusting screw?", all=["Install lock nut"], pattern=r"\b10\b")
q("loose_step", "cn19, the step where the plug is snugged up before the final torque - what's it called?", all=["Pre-tighten plug"])
q("loose_step", "On cn18, when the conical core gets pushed into the seat, which part number is the core?", all=["p100"])

# part_ref (5)
q("part_ref", "What is p157?", pattern=r"set screw")
q("part_ref", "How many of p157 go on a cn10?", pattern=r"\b(2|two)\b")
q("part_ref", "what's p181 for", pattern=r"steel ball")
q("part_ref", "p152 - what part is that and which valve uses it?", all=["conical spring"], pattern=r"\bcn7\b")
q("part_ref", "In which step is p97 fitted?", all=["Install lock nut"], pattern=r"\bcn9\b")

# refuse (8): nothing in the document answers these
q("refuse", "What torque value do we set for the torque step on cn1?", refuse=True)
q("refuse", "Who supplies the O-rings for cn2?", refuse=True)
q("refuse", "What does a finished cn13 cost?", refuse=True)
q("refuse", "How many operators are on the cn16 line?", refuse=True)
q("refuse", "What material is the cn14 valve body made of?", refuse=True)
q("refuse", "What's the cracking pressure setting of relief valve cn9?", refuse=True)
q("refuse", "Which grease goes on the O-rings for cn11?", refuse=True)
q("refuse", "What does a finished cn17 weigh?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(r) + "\n" for r in Q), encoding="utf-8")
print(len(Q), "questions ->", out)
