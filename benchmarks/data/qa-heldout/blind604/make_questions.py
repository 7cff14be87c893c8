"""Write questions.jsonl for the held-out set blind604 (written blind; see README.md).

Documents: docs/data_valve.txt (the paper's valve document, copied unchanged): 19 valves cn1-cn19,
numbered steps, no times, no predecessors (the KB runs the steps in document order).
"""
import json
from pathlib import Path

ALL = [f"cn{i}" for i in range(1, 20)]


def products(*names: str) -> str:
    """A pattern: every named product as a whole word, and no other product of the document."""
    want = "".join(rf"(?=[\s\S]*\b{n}\b)" for n in names)
    deny = "".join(rf"(?![\s\S]*\b{n}\b)" for n in ALL if n not in names)
    return "^" + want + deny


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "what's the last thing you do on cn9?", all=["Install lock nut"], none=["Install O-ring"])
q("first_last", "Where do I start with cn14?", all=["Install spring"], none=["Install pin"])
q("first_last", "cn7 - which step finishes it off?", all=["Install valve sleeve"], none=["Install O-ring"])
q("first_last", "What's the final op on the cn18 valve?", all=["Apply torque"], none=["Install plug"])
q("first_last", "first job on cn3?", all=["Install steel ball"], none=["Install O-ring"])
q("first_last", "How does the cn10 relief valve end, what's the very last step?", all=["Install set screw"],
  none=["Install O-ring"])

# product_tools (5)
q("product_tools", "What tools do I need for cn5?", all=["general tool", "pressing tool", "O-ring installation tool"],
  none=["thread tightening tool", "O-ring tool"])
q("product_tools", "which tools get used building cn12", all=["O-ring tool", "general tool", "thread tool"],
  none=["thread tightening tool", "O-ring installation tool", "pressing tool"])
q("product_tools", "Tool list for the cn9 relief valve please",
  all=["O-ring tool", "O-ring installation tool", "general tool", "thread tightening tool"], none=["pressing tool"])
q("product_tools", "what do I have to grab from the tool board for cn14?", all=["general tool", "pressing tool"],
  none=["thread tightening tool", "O-ring tool", "O-ring installation tool"])
q("product_tools", "Which tools are needed on cn19?", all=["O-ring tool", "general tool", "thread tightening tool"],
  none=["O-ring installation tool", "pressing tool"])

# product_parts (4)
q("product_parts", "What parts go into cn1?", ids=["p175", "p111", "p113", "p109", "p115", "p167"])
q("product_parts", "can you list all the parts for cn7", ids=["p93", "p152", "p147", "p129", "p101"])
q("product_parts", "Which parts do I need to pick for a cn14?", ids=["p161", "p158", "p159", "p160"], all=["steel ball"])
q("product_parts", "parts for cn18?", ids=["p94", "p148", "p92", "p95", "p100", "p146"])

# before_after (7) - document order (no predecessors are given; the KB runs the steps in order)
q("before_after", "On cn5, what comes after pressing the threaded plug in?", all=["Install O-ring"],
  none=["Install valve core", "Install valve seat"])
q("before_after", "What all has to be done on cn5 before the O-ring goes on?",
  all=["Install valve core", "Install valve seat", "Press-fit threaded plug"])
q("before_after", "cn14: what's the step right before the pin gets pressed in?", all=["Install valve body"],
  none=["Install spring", "Install steel ball"])
q("before_after", "What do I do just before putting the lock nut on cn9?", all=["Install adjusting screw seat"],
  none=["Component assembly", "Install retaining ring", "Install valve seat"])
q("before_after", "Once the torque is applied on cn10, what's next?", all=["Install adjusting pin"],
  none=["Install set screw", "Component assembly"])
q("before_after", "which steps are still left on cn10 after the connecting rod is screwed in?",
  all=["Apply torque", "Install adjusting pin", "Install pin", "Component assembly", "Install set screw"],
  none=["Install steel ball", "Install conical spring", "Install spring seat"])
q("before_after", "In cn7, what comes before the valve core goes in?", all=["Install O-ring", "Install spring"],
  none=["Install valve seat", "Install valve sleeve"])

# times (7) - the document gives no times at all: every one is a refusal
q("times", "How long does step 3 take on cn5?", refuse=True)
q("times", "What's the total build time for a cn10?", refuse=True)
q("times", "how many seconds to put the lock nut on cn9", refuse=True)
q("times", "How long is the torque step on cn18?", refuse=True)
q("times", "cn1 cycle time?", refuse=True)
q("times", "How much time do I get for the first O-ring on cn7?", refuse=True)
q("times", "In minutes, how long does a whole cn14 take start to finish?", refuse=True)

# counts (6)
q("counts", "How many steps has cn10 got?", pattern=r"\b12\b|\btwelve\b")
q("counts", "number of steps for cn14?", pattern=r"\b4\b|\bfour\b")
q("counts", "How many different tools does cn9 use?", pattern=r"\b4\b|\bfour\b")
q("counts", "how many set screws go in the cn10?", pattern=r"\b2\b|\btwo\b")
q("counts", "How many O-rings does cn18 take?", pattern=r"\b3\b|\bthree\b")
q("counts", "How many parts are there in cn5 altogether?", pattern=r"\b5\b|\bfive\b")

# products_using (6)
q("products_using", "Which valves need the pressing tool?", pattern=products("cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"))
q("products_using", "what products is the O-ring installation tool used on",
  pattern=products(*[f"cn{i}" for i in range(1, 12)]))
q("products_using", "Where does O-ring p175 get used?", pattern=products("cn1", "cn9", "cn11", "cn12", "cn13", "cn16"))
q("products_using", "which valves take the conical spring p122?", pattern=products("cn5", "cn8"))
q("products_using", "What uses p172?", pattern=products("cn2", "cn16", "cn17"))
q("products_using", "Which products is spring seat p133 in?", pattern=products("cn13", "cn16"))

# loose_step (6) - a step found by its operation in loose words: its number or its name
q("loose_step", "On cn5, which step is the one where the threaded plug gets pressed into place?",
  pattern=r"\b3\b|press-fit threaded plug")
q("loose_step", "cn10 - when does the little pin go through the connecting rod?", pattern=r"\b10\b|install pin\b")
q("loose_step", "At which step does the lock nut go on the cn9?", pattern=r"\b10\b|install lock nut")
q("loose_step", "which step on cn19 is where the cone-shaped sleeve goes in?",
  pattern=r"\b4\b|install conical valve sleeve")
q("loose_step", "On cn7, where do I press the sleeve into the main seat?", pattern=r"\b5\b|install valve sleeve")
q("loose_step", "In cn10 which step has the steel ball pressed into the spring seat?",
  pattern=r"\b3\b|install steel ball")

# part_ref (5)
q("part_ref", "what is p181?", all=["steel ball"])
q("part_ref", "How many of p157 do I need?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "What's part p165 for?", all=["retaining ring"])
q("part_ref", "where's p100 used?", all=["conical valve core"], pattern=r"\bcn18\b")
q("part_ref", "p144 - what is that part?", all=["connecting rod"])

# refuse (8) - the documents cannot answer these; no part ID in the question
q("refuse", "What torque do I tighten cn1 to?", refuse=True)
q("refuse", "Who supplies the O-rings for cn2?", refuse=True)
q("refuse", "what grease goes on the O-rings of cn17?", refuse=True)
q("refuse", "What's the cracking pressure of the cn3 check valve?", refuse=True)
q("refuse", "What material is the valve housing on cn11 made of?", refuse=True)
q("refuse", "How much does a cn6 cost?", refuse=True)
q("refuse", "What pressure do we leak test cn4 at?", refuse=True)
q("refuse", "What's the first step on cn20?", refuse=True)

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    out.write_text("".join(json.dumps(x) + "\n" for x in Q), encoding="utf-8")
    print(len(Q), "questions ->", out)
