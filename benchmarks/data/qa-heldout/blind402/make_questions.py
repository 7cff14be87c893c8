"""Write questions.jsonl for held-out set blind402 (docs/data_valve.txt, the paper's valve document)."""
import json
from pathlib import Path

ALL = [f"cn{i}" for i in range(1, 20)]


def products(*want):
    """Whole-word pattern: every wanted product named, no other product of the document named."""
    pos = "".join(rf"(?=[\s\S]*\b{p}\b)" for p in want)
    neg = "".join(rf"(?![\s\S]*\b{p}\b)" for p in ALL if p not in want)
    return {"pattern": "^" + pos + neg}


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "What's the first thing done when assembling cn3?", all=["Install steel ball"])
q("first_last", "cn10 - which operation closes out the assembly?", all=["Install set screw"])
q("first_last", "Can you tell me the final step listed for the relief valve cn9?", all=["Install lock nut"])
q("first_last", "Is pressing the pin in the last operation on cn14?", yes=True)
q("first_last", "Which operation opens the cn5 procedure?", all=["Install valve core"])
q("first_last", "How does cn19 finish, what's the very last operation?", all=["Apply torque"])

# product_tools (5)
q("product_tools", "List every tool the cn1 procedure calls for.",
  all=["O-ring tool", "general tool", "thread tightening tool", "O-ring installation tool"], none=["pressing tool"])
q("product_tools", "Which tools do I need at the bench to build cn5?",
  all=["general tool", "pressing tool", "O-ring installation tool"], none=["thread tightening tool", "O-ring tool"])
q("product_tools", "What tooling is named anywhere in the cn12 instructions?",
  all=["O-ring tool", "general tool", "thread tool"], none=["pressing tool", "thread tightening tool"])
q("product_tools", "tools for cn14?", all=["general tool", "pressing tool"], none=["thread", "O-ring"])
q("product_tools", "For cn18, give me the complete set of tools used across all steps.",
  all=["O-ring tool", "general tool", "thread tightening tool"], none=["pressing tool", "O-ring installation tool"])

# product_parts (4)
q("product_parts", "Give me the full parts list for cn1 by part number.",
  ids=["p175", "p111", "p113", "p109", "p115", "p167"])
q("product_parts", "Which part numbers go into check valve cn5?", ids=["p118", "p122", "p116", "p120", "p178"])
q("product_parts", "I need every component of cn7, all of them please.", ids=["p93", "p152", "p147", "p129", "p101"])
q("product_parts", "what parts does cn18 consume", ids=["p94", "p148", "p92", "p95", "p100", "p146"])

# before_after (7) - the document states no predecessors; the KB stores document order
q("before_after", "On cn3, what's the next step listed after Rotate valve seat?",
  all=["Apply torque"], none=["Install O-ring", "Install spring"])
q("before_after", "In cn8, which step comes immediately before the threaded plug gets installed?",
  all=["Install valve core"], none=["Install conical spring", "Install valve seat"])
q("before_after", "cn10: once the pin is in, what's the following operation?",
  all=["Component assembly"], none=["Install set screw", "Install adjusting pin"])
q("before_after", "What is done on cn10 right before the torque is applied?",
  all=["Install connecting rod"], none=["Install adjusting pin", "Install conical spring"])
q("before_after", "Everything that has to be finished on cn5 before the O-ring goes on - list it all.",
  all=["Install valve core", "Install valve seat", "Press-fit threaded plug"])
q("before_after", "Which operations precede Install valve body on cn14, all the way back to the start?",
  all=["Install spring", "Install steel ball"], none=["Install pin"])
q("before_after", "For cn18, is the conical valve core put in before the plug is screwed in?", yes=True)

# times (7) - the document gives no times at all
q("times", "How long does step 3 on cn10 take?", refuse=True)
q("times", "What is the total cycle time to assemble cn1?", refuse=True)
q("times", "How many seconds are allowed for the torque step on cn18?", refuse=True)
q("times", "What's the duration of the O-ring installation at the end of cn5?", refuse=True)
q("times", "Time for pre-tightening the valve housing on cn13, in minutes?", refuse=True)
q("times", "Add up the step times for relief valve cn9 - what's the total?", refuse=True)
q("times", "How long does it take to press the threaded plug into place on cn6?", refuse=True)

# counts (6)
q("counts", "How many steps make up the cn10 procedure?", pattern=r"\b(12|twelve)\b")
q("counts", "Number of operations for cn9?", pattern=r"\b(10|ten)\b")
q("counts", "Does cn16 have eight steps?", yes=True)
q("counts", "How many set screws get fitted on cn10?", pattern=r"\b(2|two)\b")
q("counts", "How many different tools does the cn10 procedure name?", pattern=r"\b(4|four)\b")
q("counts", "Count the distinct part numbers in cn5 for me.", pattern=r"\b(5|five)\b")

# products_using (6)
q("products_using", "Which valves need the pressing tool?", **products("cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"))
q("products_using", "Where is O-ring p175 used? Give me all the products.",
  **products("cn1", "cn9", "cn11", "cn12", "cn13", "cn16"))
q("products_using", "Which products take O-ring p172?", **products("cn2", "cn16", "cn17"))
q("products_using", "the conical spring p122 - what products is it in?", **products("cn5", "cn8"))
q("products_using", "Which assemblies call for p173?", **products("cn9", "cn19"))
q("products_using", "List the products that use plug p110.", **products("cn2", "cn17"))

# loose_step (6)
q("loose_step", "On cn10, which step is the one where the little pin goes through the side hole of the connecting rod?",
  all=["Install pin"], pattern=r"\b10\b")
q("loose_step", "cn5: at which step is the threaded plug pressed home on the press-fit tooling?",
  all=["Press-fit threaded plug"], pattern=r"\b3\b")
q("loose_step", "For cn9, which step is where the retaining ring gets put into the O-ring groove?",
  all=["Install retaining ring"], pattern=r"\b4\b")
q("loose_step", "cn18 - the bit where the conical core is slid into the seat, what step number is that?",
  all=["Install conical valve core"], pattern=r"\b4\b")
q("loose_step", "When does the steel ball get dropped into the spring seat on cn12?",
  all=["Install steel ball"], pattern=r"\b3\b")
q("loose_step", "Which cn10 step is the one where you torque the valve core to 3-5 N-m?",
  all=["Apply torque"], pattern=r"\b8\b")

# part_ref (5)
q("part_ref", "what is p165?", all=["retaining ring"])
q("part_ref", "How many of part p157 go into cn10?", pattern=r"\b(2|two)\b")
q("part_ref", "What's p181 used for?", all=["steel ball"])
q("part_ref", "In which step of cn18 is p146 fitted?", all=["Install plug"], pattern=r"\b5\b")
q("part_ref", "Tell me what part p144 is.", all=["connecting rod"])

# refuse (8) - nothing in the documents answers these; no part ID in the question
q("refuse", "What torque value is specified for the Apply torque step on cn18?", refuse=True)
q("refuse", "Who supplies the O-rings for cn2?", refuse=True)
q("refuse", "What's the hourly output of the cn7 line?", refuse=True)
q("refuse", "What wire diameter is the spring in cn3?", refuse=True)
q("refuse", "How many operators are needed to staff cn13 assembly?", refuse=True)
q("refuse", "What does a finished cn4 cost?", refuse=True)
q("refuse", "At what pressure does relief valve cn9 open?", refuse=True)
q("refuse", "Which workstation is cn6 assembled on?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(x) + "\n" for x in Q))
print(len(Q), "questions")
