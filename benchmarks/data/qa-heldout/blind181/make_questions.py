"""Write questions.jsonl for held-out set blind181 (written blind; facts from docs/data_valve.txt and `kb show`)."""
import json
from pathlib import Path


def uses(yes, no):
    """Pattern: every product in `yes` named as a whole word, none of `no`."""
    look = "".join(rf"(?=.*\b{p}\b)" for p in yes) + "".join(rf"(?!.*\b{p}\b)" for p in no)
    return "(?s)^" + look


ALL = [f"cn{i}" for i in range(1, 20)]


def others(yes):
    return [p for p in ALL if p not in yes]


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last 6
q("first_last", "what's the very first thing you do when building check valve cn3?", all=["steel ball"])
q("first_last", "On cn19, which operation closes out the job?", all=["Apply torque"])
q("first_last", "Last step on the cn10 relief valve?", all=["set screw"])
q("first_last", "Where do I start on cn14 - what's operation one?", all=["Install spring"])
q("first_last", "what do we finish cn7 with", all=["valve sleeve"])
q("first_last", "For cn5, which operation comes first?", all=["valve core"])

# product_tools 5
q("product_tools", "Which tools do I need at the bench for cn12?",
  all=["thread tool", "O-ring tool", "general tool"], none=["thread tightening", "installation tool", "pressing"])
q("product_tools", "list every tool used to put cn7 together",
  all=["O-ring installation tool", "general tool", "pressing tool"], none=["thread", "O-ring tool"])
q("product_tools", "What tooling does the cn5 check valve call for?",
  all=["general tool", "pressing tool", "O-ring installation tool"], none=["thread", "O-ring tool"])
q("product_tools", "Tools for the cn9 relief valve, all of them please",
  all=["O-ring tool", "O-ring installation tool", "general tool", "thread tightening tool"], none=["pressing"])
q("product_tools", "what tools will I be using on cn18?",
  all=["O-ring tool", "general tool", "thread tightening tool"], none=["pressing", "installation tool"])

# product_parts 4
q("product_parts", "Which parts go into cn5?", ids=["p118", "p122", "p116", "p120", "p178"])
q("product_parts", "give me the full parts list for check valve cn17", ids=["p179", "p110", "p156", "p125", "p151", "p172"])
q("product_parts", "What components does cn18 consist of?", ids=["p94", "p148", "p92", "p95", "p100", "p146"])
q("product_parts", "cn7 - what parts do I have to pick for it?", ids=["p93", "p152", "p147", "p129", "p101"])

# before_after 7 (document order; the KB stores each product as a chain)
q("before_after", "On cn9, once the spring is sitting on the spring seat, what's the next operation?",
  all=["Install valve seat"], none=["Component assembly", "lock nut"])
q("before_after", "What do I do on cn10 right before the set screws go into the plug?",
  all=["Component assembly"], none=["Install pin"])
q("before_after", "For cn18, everything that has to be done before the plug gets screwed into the valve seat?",
  all=["O-ring", "conical valve core"], none=["Apply torque"])
q("before_after", "cn5: after press-fitting the threaded plug, what's next?",
  all=["O-ring"], none=["Install valve core", "Install valve seat"])
q("before_after", "On cn16, which operations have to be finished before the spring seat goes in?",
  all=["O-ring", "valve core"], pattern=r"Install spring(?! seat)", none=["Install plug", "Apply torque", "Pre-tighten"])
q("before_after", "cn7, what's done immediately before the valve sleeve is pressed into the main valve seat?",
  all=["Install valve seat"], none=["Install valve core", "Install spring", "Install O-ring"])
q("before_after", "In cn13 does the spring go in before the valve core?", yes=False)

# times 7 - the valve document gives no times: refusals
q("times", "How long does the torque step on cn1 take?", refuse=True)
q("times", "what's the total cycle time for the cn10 relief valve?", refuse=True)
q("times", "How many seconds to press the pin into the valve body on cn14?", refuse=True)
q("times", "time for step 3 of cn9?", refuse=True)
q("times", "How long does it take to build a cn5 from start to finish?", refuse=True)
q("times", "how many minutes do the three O-ring steps on cn18 take altogether", refuse=True)
q("times", "What's the standard time for dropping the steel ball into the spring seat on cn12?", refuse=True)

# counts 6
q("counts", "How many operations are there in the cn10 routing?", pattern=r"\b12\b")
q("counts", "number of steps for cn16?", pattern=r"\b8\b")
q("counts", "How many set screws go into cn10?", pattern=r"\b2\b|\btwo\b")
q("counts", "How many different tools does cn9 need?", pattern=r"\b4\b|\bfour\b")
q("counts", "how many O-rings get fitted on cn19", pattern=r"\b3\b|\bthree\b")
q("counts", "How many parts does cn5 take in total?", pattern=r"\b5\b|\bfive\b")

# products_using 6
p = ["cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"]
q("products_using", "Which valves need the pressing tool?", pattern=uses(p, others(p)))
p = ["cn1", "cn11", "cn12", "cn13", "cn16"]
q("products_using", "what products is plug p111 used in", pattern=uses(p, others(p)))
p = ["cn2", "cn16", "cn17"]
q("products_using", "Where does O-ring p172 get used?", pattern=uses(p, others(p)))
p = ["cn5", "cn8"]
q("products_using", "which valves take the conical spring p122?", pattern=uses(p, others(p)))
p = ["cn3", "cn4", "cn10", "cn11", "cn12", "cn14", "cn15", "cn17"]
q("products_using", "Which of the valves have a steel ball in them?", pattern=uses(p, others(p)))
p = ["cn9", "cn19"]
q("products_using", "Is O-ring p173 shared between products? which ones use it", pattern=uses(p, others(p)))

# loose_step 6
q("loose_step", "which step on cn5 is the one where the threaded plug is pressed home on the tooling?",
  all=["threaded plug"], pattern=r"\b3\b")
q("loose_step", "On cn10, at which step does the little pin go through the connecting rod side hole?",
  pattern=r"\b10\b")
q("loose_step", "when does the lock nut go on the cn9 adjusting screw - which step?", pattern=r"\b10\b")
q("loose_step", "cn18: which step is where the conical core is pushed into the seat?",
  all=["conical valve core"], pattern=r"\b4\b")
q("loose_step", "On cn10, the step where the valve core gets torqued up - which number is it and what tool?",
  all=["thread tightening tool"], pattern=r"\b8\b")
q("loose_step", "In cn12, at which step does the ball go into the spring seat?",
  all=["steel ball"], pattern=r"\b3\b")

# part_ref 5
q("part_ref", "what is p165?", all=["retaining ring"], pattern=r"\bcn9\b")
q("part_ref", "How many p157 does cn10 need?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "where is p181 used?", all=["steel ball"], pattern=r"\bcn10\b")
q("part_ref", "What's part p100?", all=["conical valve core"], pattern=r"\bcn18\b")
q("part_ref", "p96 - what is it and which valve is it for?", all=["adjusting screw seat"], pattern=r"\bcn9\b")

# refuse 8 (nothing in the document answers these)
q("refuse", "What torque value should I set for the torque step on cn1?", refuse=True)
q("refuse", "Who supplies the springs for cn13?", refuse=True)
q("refuse", "What material is the cn2 valve housing made of?", refuse=True)
q("refuse", "What does a finished cn7 cost?", refuse=True)
q("refuse", "What cracking pressure is the cn9 relief valve set to?", refuse=True)
q("refuse", "How many operators are needed to run the cn16 line?", refuse=True)
q("refuse", "Which grease do we put on the O-rings for cn11?", refuse=True)
q("refuse", "What's the first step of check valve cn20?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(x) + "\n" for x in Q))
print(len(Q), "questions")
