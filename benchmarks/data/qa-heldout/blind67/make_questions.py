"""Write questions.jsonl for the held-out set blind67 (written blind; facts from docs/ and `kb show`)."""
import json
from pathlib import Path

CM = [f"cm{i}" for i in range(1, 20)]
CN = [f"cn{i}" for i in range(1, 20)]


def exact_products(yes, family):
    """A pattern: every product in `yes` named as a whole word, no other product of `family`."""
    pos = "".join(rf"(?=.*\b{p}\b)" for p in yes)
    neg = "".join(rf"(?!.*\b{p}\b)" for p in family if p not in yes)
    return "(?s)^" + pos + neg


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "what's the very first thing done on connector cm16?", all=["Break off"])
q("first_last", "Which operation closes out the cm13 process?", all=["Withstand voltage test"])
q("first_last", "last step on the relief valve cn9 pls", all=["lock nut"])
q("first_last", "When I start building check valve cn5, which operation comes first?",
  all=["valve core"], none=["O-ring", "Press-fit threaded plug"])
q("first_last", "cm4 - what do we begin with?", all=["Laser marking"], none=["High-pressure air blow"])
q("first_last", "How does the cn18 assembly end, what's the final operation?", all=["Apply torque"])

# product_tools (5)
q("product_tools", "What tools do I need to have at the bench for check valve cn1?",
  all=["O-ring tool", "O-ring installation tool", "general tool", "thread tightening tool"], none=["pressing tool"])
q("product_tools", "list every tool used on cn5",
  all=["general tool", "pressing tool", "O-ring installation tool"], none=["thread tightening tool"])
q("product_tools", "which tools does the cm17 line use?",
  all=["go/no-go gauge", "test fixture", "DP series automatic inspection equipment"])
q("product_tools", "Tooling needed for connector cm13, all of it?",
  all=["electric screwdriver", "withstand voltage fixture"])
q("product_tools", "what equipment is needed for cn18 from start to finish",
  all=["O-ring tool", "general tool", "thread tightening tool"], none=["pressing tool", "O-ring installation tool"])

# product_parts (4)
q("product_parts", "Give me the full parts list for check valve cn1.",
  ids=["p175", "p111", "p113", "p109", "p115", "p167"])
q("product_parts", "which parts go into cm13?", ids=["p12", "p56", "p2", "p84"])
q("product_parts", "all the part numbers for cn18 please", ids=["p94", "p148", "p92", "p95", "p100", "p146"])
q("product_parts", "What components make up the relief valve cn10?",
  ids=["p176", "p138", "p166", "p145", "p181", "p140", "p142", "p139", "p141", "p143", "p144", "p162", "p157"])

# before_after (7) -- document order only (the KB stores each product as a chain in document order)
q("before_after", "on cn5, what comes right after pressing the threaded plug in?",
  all=["Install O-ring"], none=["Install valve seat", "Install valve core"])
q("before_after", "What's the step just before the snap-fit on cm7?",
  all=["Pre-snap claw check"], none=["Post-snap claw check", "High-pressure air blow"])
q("before_after", "For cn3, which operations have to be done before applying the torque?",
  all=["Install steel ball", "Install spring", "Rotate valve seat"], none=["Install O-ring"])
q("before_after", "cm15: after the ccd inspection, whats next?",
  all=["TPA"], none=["Laser marking", "Install positioning claw"])
q("before_after", "In cn14, once the steel ball is in, what's the next operation?",
  all=["Install valve body"], none=["Install pin"])
q("before_after", "which steps are still left on cm12 after the snap fit is done?",
  all=["Post-snap check", "High-pressure air blow"], none=["Laser marking", "Install positioning spring"])
q("before_after", "What has to happen on cm14 immediately before the socket parts are installed?",
  all=["electronic oil"], none=["guide pin", "Snap-fit"])

# times (7) -- the documents state no times
q("times", "How long does step 3 of cn1 take?", refuse=True)
q("times", "what's the total cycle time for connector cm7?", refuse=True)
q("times", "how many seconds for the press fit on cm2", refuse=True)
q("times", "Whats the takt time of the relief valve cn10", refuse=True)
q("times", "How long does it take to fit all the o-rings on cn18?", refuse=True)
q("times", "time needed for the laser marking on cm12?", refuse=True)
q("times", "In minutes, how long is the whole cn5 assembly?", refuse=True)

# counts (6)
q("counts", "how many steps does cm16 have?", pattern=r"\b28\b")
q("counts", "Number of operations in relief valve cn9?", pattern=r"\b10\b|\bten\b")
q("counts", "How many positioning springs go into cm12?", pattern=r"\b14\b|fourteen")
q("counts", "how many different tools does cn5 need", pattern=r"\b3\b|\bthree\b")
q("counts", "cm7 - how many positioning springs are fitted?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many O-rings does the cn18 valve get?", pattern=r"\b3\b|\bthree\b")

# products_using (6)
q("products_using", "Which connectors need the electric screwdriver?", pattern=exact_products(["cm1", "cm13", "cm14"], CM))
q("products_using", "which connectors use claw check tooling?",
  pattern=exact_products(["cm6", "cm7", "cm10", "cm11", "cm12"], CM))
q("products_using", "Which valves use O-ring p175?",
  pattern=exact_products(["cn1", "cn9", "cn11", "cn12", "cn13", "cn16"], CN))
q("products_using", "what valves need a pressing tool",
  pattern=exact_products(["cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"], CN))
q("products_using", "Where is conical spring p122 used?", pattern=exact_products(["cn5", "cn8"], CN))
q("products_using", "which connectors get worked on a hand press?",
  pattern=exact_products(["cm9", "cm16", "cm18", "cm19"], CM))

# loose_step (6)
q("loose_step", "cm14: which step is the one where the part gets dunked in oil?", all=["Immerse"])
q("loose_step", "On cn9, at which step number does the lock nut go on?", pattern=r"\b10\b")
q("loose_step", "cm19 the step where the pin part barb gets turned 180 degrees, what is it called?", all=["Twist wire"])
q("loose_step", "For cm15, which operation checks the claws under the camera?", all=["CCD inspection"])
q("loose_step", "cn10 - what step number is it where the small pin is pushed into the connecting rod side hole?",
  pattern=r"\b10\b")
q("loose_step", "In cm16, which step number is the one where the insulation plate gets knocked flush with a rubber mallet?",
  pattern=r"\b17\b")

# part_ref (5)
q("part_ref", "what is p17 for", all=["screw"], pattern=r"\bcm1\b")
q("part_ref", "how many p25 go into cm10?", pattern=r"\b6\b|\bsix\b")
q("part_ref", "What's part p165?", all=["retaining ring"], pattern=r"\bcn9\b")
q("part_ref", "p83 - where is that used and what is it?", all=["oil"], pattern=r"\bcm14\b")
q("part_ref", "which step of cn18 uses p100?", all=["conical valve core"])

# refuse (8)
q("refuse", "What torque value in N-m does cn1 need when the torque is applied?", refuse=True)
q("refuse", "who supplies the O-rings for check valve cn2?", refuse=True)
q("refuse", "What's the unit cost of connector cm5?", refuse=True)
q("refuse", "what material is the valve housing of cn17 made of", refuse=True)
q("refuse", "What's the first step for connector cm20?", refuse=True)
q("refuse", "what air pressure does the high pressure air blow on cm8 use?", refuse=True)
q("refuse", "Which operator shift builds cm11?", refuse=True)
q("refuse", "whats the scrap rate on cm16", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
with open(out, "w", encoding="utf-8") as fh:
    for row in Q:
        fh.write(json.dumps(row, ensure_ascii=False) + "\n")
print(len(Q), "questions ->", out)
