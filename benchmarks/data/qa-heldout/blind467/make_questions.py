"""Write questions.jsonl for the held-out set blind467 (written blind: no engine answer seen).

Documents: docs/data_connector.txt (connectors cm1-cm19) and docs/data_valve.txt (valves cn1-cn19), the
paper's own QA documents copied unchanged. Neither states times or predecessors: times are asked only as
refusals, before/after only in document order (the KB stores each product as a chain in document order).
"""
import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(yes, no=()):
    """Whole-word pattern: every product in `yes` named, none in `no` (so cn1 never matches cn10)."""
    return "\\A" + "".join(f"(?=[\\s\\S]*\\b{p}\\b)" for p in yes) + "".join(f"(?![\\s\\S]*\\b{p}\\b)" for p in no)


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "What's the very first thing done when building connector cm16?", all=["Break off"])
q("first_last", "cm13 - which operation closes out the process?", all=["Withstand voltage test"])
q("first_last", "Is the opening step on cn14 putting the spring into the spring seat?", yes=True)
q("first_last", "Which operation finishes the relief valve cn9?", all=["lock nut"])
q("first_last", "On cn18, what is the final operation listed?", all=["Apply torque"])
q("first_last", "Where does the cm19 routing start?", all=["Carrier tape break-off"])

# product_tools (5)
q("product_tools", "List every tool called out for check valve cn1.",
  all=["O-ring tool", "general tool", "thread tightening tool", "O-ring installation tool"])
q("product_tools", "Which tools and gauges do I need for the whole of cm17?",
  all=["go/no-go gauge", "test fixture", "DP series"])
q("product_tools", "give me all the tools for relief valve cn10",
  all=["O-ring installation tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "Does cn3 need a pressing tool at any point?", yes=False)
q("product_tools", "What tooling is used over the full cm16 process?",
  all=["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"])

# product_parts (4)
q("product_parts", "Give me the complete parts list for cn1 with part numbers.",
  ids=["p175", "p111", "p113", "p109", "p115", "p167"])
q("product_parts", "What part numbers go into relief valve cn9?",
  ids=["p173", "p99", "p175", "p135", "p171", "p165", "p137", "p136", "p96", "p97"])
q("product_parts", "all parts in connector cm13 please", ids=["p12", "p56", "p2", "p84"])
q("product_parts", "Which parts make up check valve cn7?", ids=["p93", "p152", "p147", "p129", "p101"])

# before_after (7), document order
q("before_after", "In cn1, what comes right after the spring is put in?", all=["Install plug"], none=["Apply torque"])
q("before_after", "What has to be done on cn18 before the plug gets screwed into the valve seat?",
  all=["Install O-ring", "conical valve core"], none=["Apply torque"])
q("before_after", "On cm10, which step comes immediately before the post-snap claw check?",
  all=["Snap-fit"], none=["Laser marking", "High-pressure air blow"])
q("before_after", "cm15: once the CCD inspection is done, what's the next step?", all=["TPA"])
q("before_after", "Which steps follow installing the valve core on cn13?",
  all=["Install spring", "Install plug", "Pre-tighten valve housing", "Apply torque", "Install O-ring"])
q("before_after", "Before the template inspection on cm3, what operations have to be completed?",
  all=["Install contact", "Press-fit"], none=["High-pressure air blow"])
q("before_after", "On cn5 what is done just before the O-ring goes on?",
  all=["Press-fit threaded plug"], none=["Install valve core"])

# times (7): no document states a time
q("times", "How long does step 3 of cn1 take?", refuse=True)
q("times", "What is the total assembly time for connector cm12?", refuse=True)
q("times", "How many seconds is the laser marking on cm4?", refuse=True)
q("times", "cycle time of the snap-fit on cm6?", refuse=True)
q("times", "How long should fitting the first O-ring on cn19 take?", refuse=True)
q("times", "Add up the step times for relief valve cn10 - what's the total?", refuse=True)
q("times", "Does the press-fit on cm2 take more than 30 seconds?", refuse=True)

# counts (6)
q("counts", "How many steps does the cm16 process have?", pattern="\\b28\\b")
q("counts", "Number of operations in the cn10 routing?", pattern="\\b12\\b")
q("counts", "How many positioning springs go into one cm12?", pattern="\\b14\\b")
q("counts", "Does cn18 really take three O-rings?", yes=True)
q("counts", "How many different tools does check valve cn5 call for?", pattern="\\b(3|three)\\b")
q("counts", "count the steps for cm18", pattern="\\b22\\b")

# products_using (6)
q("products_using", "Which valves use the O-ring p175?",
  pattern=products(["cn1", "cn9", "cn11", "cn12", "cn13", "cn16"], ["cn2", "cn10", "cn17"]))
q("products_using", "Where is the pan head screw p84 used?", pattern=products(["cm13", "cm14"], ["cm1", "cm12"]))
q("products_using", "Which connectors are built with an electric screwdriver?",
  pattern=products(["cm1", "cm13", "cm14"], ["cm4", "cm18"]))
q("products_using", "Which products need the pressing tool?",
  pattern=products(["cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"], ["cn1", "cn3", "cn9"]))
q("products_using", "What products is conical spring p122 fitted to?", pattern=products(["cn5", "cn8"], ["cn6", "cn7"]))
q("products_using", "Which connector processes use a hand press?",
  pattern=products(["cm9", "cm16", "cm18", "cm19"], ["cm8", "cm4"]))

# loose_step (6)
q("loose_step", "In cm14, which step is the one where the part gets dunked in oil?",
  pattern="\\b2\\b", all=["electronic oil"])
q("loose_step", "cm15 - at what step do they look at the claws under the camera?", pattern="\\b3\\b", all=["CCD"])
q("loose_step", "On cn10, which step is it where the little pin is pushed through the connecting rod hole?",
  pattern="\\b10\\b", all=["Install pin"])
q("loose_step", "Which step of cm19 is the one where the barb gets turned half a turn?",
  pattern="\\b15\\b", all=["Twist wire"])
q("loose_step", "When are the stripped wires tinned on cm16 - which step?", pattern="\\b18\\b", all=["Soldering"])
q("loose_step", "cn5: the step where the threaded plug gets pressed home, which number is it?",
  pattern="\\b3\\b", all=["Press-fit threaded plug"])

# part_ref (5)
q("part_ref", "what is p17 for?", all=["screw"], pattern="\\bcm1\\b")
q("part_ref", "How many of part p27 go into one cm6 altogether?", pattern="\\b(4|four)\\b")
q("part_ref", "What's p83?", all=["electronic oil"])
q("part_ref", "What part number is the lock nut on cn9?", ids=["p97"])
q("part_ref", "how many p157 does a cn10 need", pattern="\\b(2|two)\\b")

# refuse (8): the documents do not say (no part ID in the question)
q("refuse", "What torque value is specified for the apply torque step on cn1?", refuse=True)
q("refuse", "Who supplies the O-rings for cn2?", refuse=True)
q("refuse", "What does one cm9 connector cost to build?", refuse=True)
q("refuse", "How many operators are needed to staff the cn11 line?", refuse=True)
q("refuse", "What material is the cn17 valve housing made of?", refuse=True)
q("refuse", "What is the first operation for check valve cn25?", refuse=True)
q("refuse", "What air pressure is used for the high-pressure air blow on cm3?", refuse=True)
q("refuse", "Which robot does the laser marking on cm12?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for row in Q:
            f.write(json.dumps(row) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
