"""Writes questions.jsonl for blind264 (data_valve.txt, products cn1-cn19; written blind)."""
import json
from pathlib import Path


def allp(*prods):
    """Pattern: every product named, as whole words (cn1 must not match cn13)."""
    return "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in prods)


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last 6
q("first_last", "What's the very first thing you do when building cn5?", all=["Install valve core"])
q("first_last", "Which operation closes out the relief valve cn9?", all=["Install lock nut"])
q("first_last", "How does the cn18 build finish - what's the final op?", all=["Apply torque"], none=["Install O-ring"])
q("first_last", "where do i start on cn14", all=["Install spring"])
q("first_last", "Last step for check valve cn7?", all=["Install valve sleeve"])
q("first_last", "On cn6, which operation comes first in the sequence?", all=["Install valve core"], none=["Install O-ring"])

# product_tools 5
q("product_tools", "Which tools do I need to have at the bench to build cn5?",
  all=["general tool", "pressing tool", "O-ring installation tool"], none=["thread tightening tool"])
q("product_tools", "List every tool used on cn18.",
  all=["O-ring tool", "general tool", "thread tightening tool"], none=["pressing tool"])
q("product_tools", "What tooling does the relief valve cn9 call for across all its steps?",
  all=["O-ring tool", "O-ring installation tool", "general tool", "thread tightening tool"], none=["pressing tool"])
q("product_tools", "cn12 - what tools are involved?", all=["O-ring tool", "general tool", "thread tool"],
  none=["pressing tool"])
q("product_tools", "Tools for the cn14 check valve, please.", all=["general tool", "pressing tool"],
  none=["thread tightening tool", "O-ring tool"])

# product_parts 4
q("product_parts", "What parts go into cn1? I need the full list of part numbers.",
  ids=["p175", "p111", "p113", "p109", "p115", "p167"])
q("product_parts", "Give me the bill of parts for check valve cn5.", ids=["p118", "p122", "p116", "p120", "p178"])
q("product_parts", "Which part numbers does cn19 consume?", ids=["p174", "p126", "p180", "p163", "p173", "p164"])
q("product_parts", "what components are in cn8", ids=["p178", "p127", "p122", "p128", "p130"])

# before_after 7 (the KB stores document order: each step after the one above it)
q("before_after", "On cn1, what comes right after the spring goes in?", all=["Install plug"],
  none=["Apply torque", "Install valve core"])
q("before_after", "cn7: what's done immediately before the valve seat is pressed in?", all=["Install valve core"],
  none=["Install valve sleeve"])
q("before_after", "In cn18, which step follows fitting the conical valve core?", all=["Install plug"],
  none=["Apply torque"])
q("before_after", "For cn5, what all has to be finished before the O-ring can go on?",
  all=["Install valve core", "Install valve seat", "Press-fit threaded plug"])
q("before_after", "Once the steel ball is in on cn14, which operations are still left to do?",
  all=["Install valve body", "Install pin"], none=["Install spring"])
q("before_after", "cn19 - what's the step just ahead of applying torque?", all=["Pre-tighten plug"],
  none=["Install conical valve sleeve"])
q("before_after", "What do you do on cn3 straight after rotating the valve seat?", all=["Apply torque"],
  none=["Install spring"])

# times 7 (the document states no times anywhere: refusals)
q("times", "How long does the torque step on cn1 take?", refuse=True)
q("times", "What's the total cycle time for relief valve cn10?", refuse=True)
q("times", "How many seconds is step 3 of cn5?", refuse=True)
q("times", "How much time should the O-ring fitting on cn18 take?", refuse=True)
q("times", "Total build time of cn14 in minutes?", refuse=True)
q("times", "How long is allowed for pressing the pin into the valve body on cn15?", refuse=True)
q("times", "Time for installing the lock nut on cn9?", refuse=True)

# counts 6
q("counts", "How many steps does relief valve cn10 have?", pattern=r"\b12\b|twelve")
q("counts", "Number of operations in cn16?", pattern=r"\b8\b|eight")
q("counts", "How many O-rings get fitted on cn18?", pattern=r"\b3\b|three")
q("counts", "How many set screws go into cn10?", pattern=r"\b2\b|two")
q("counts", "How many different tools does cn9 use?", pattern=r"\b4\b|four")
q("counts", "How many distinct part numbers are in cn5?", pattern=r"\b5\b|five")

# products_using 6
q("products_using", "Which valves need the pressing tool?", pattern=allp("cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"))
q("products_using", "Is there any valve that lists a plain 'thread tool' rather than the thread tightening tool? Which one?",
  pattern=r"\bcn12\b")
q("products_using", "Which products use plug p111?", pattern=allp("cn1", "cn11", "cn12", "cn13", "cn16"))
q("products_using", "Where is conical spring p122 used?", pattern=allp("cn5", "cn8"))
q("products_using", "Which valves take O-ring p172?", pattern=allp("cn2", "cn16", "cn17"))
q("products_using", "Which of the valves have a steel ball in them?",
  pattern=allp("cn3", "cn4", "cn10", "cn11", "cn12", "cn14", "cn15", "cn17"))

# loose_step 6
q("loose_step", "On cn5, which step is the one where the threaded plug gets pressed home?",
  pattern=r"step\s*3\b|press-fit threaded plug")
q("loose_step", "cn10: which step is it where the little pin goes through the side hole of the connecting rod?",
  pattern=r"step\s*10\b|install pin")
q("loose_step", "What tool do I use on cn9 when the retaining ring goes into the groove?", all=["O-ring installation tool"])
q("loose_step", "On cn10, which step is the one that torques the valve core to 3-5 N-m?", pattern=r"step\s*8\b|\b8\b")
q("loose_step", "For cn12, what tool is used when the main valve sleeve gets snugged up before the torque?",
  all=["thread tool"])
q("loose_step", "On cn19, what part goes in when the conical sleeve is dropped into the outer seat?", ids=["p164"])

# part_ref 5
q("part_ref", "what is p181?", all=["steel ball"])
q("part_ref", "What's p165 used for?", all=["retaining ring"])
q("part_ref", "How many p157 go into cn10?", pattern=r"\b2\b|two")
q("part_ref", "p144 - what kind of part is that?", all=["connecting rod"])
q("part_ref", "Which valve is p97 in, and what is it?", all=["lock nut"], pattern=r"\bcn9\b")

# refuse 8 (no part ID in the question)
q("refuse", "What torque value should be set for the torque step on cn1?", refuse=True)
q("refuse", "Who supplies the O-rings for cn18?", refuse=True)
q("refuse", "What material is the steel ball in cn3 made of?", refuse=True)
q("refuse", "How many operators staff the cn9 build?", refuse=True)
q("refuse", "What is the unit cost of cn14?", refuse=True)
q("refuse", "What preload force does the spring in cn13 have?", refuse=True)
q("refuse", "Which lubricant goes on the O-rings for cn16?", refuse=True)
q("refuse", "What leak test pressure is the relief valve cn10 checked at?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(x) + "\n" for x in Q))
print(len(Q), "questions")
