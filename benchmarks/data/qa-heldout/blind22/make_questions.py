"""Write questions.jsonl for the blind22 held-out set (run: python make_questions.py).

The documents in docs/ are copies of the toolkit's own process documents (kb/prv1.md and the
paper's data_valve.txt). Every expectation follows them as committed; see README.md.
"""

import json
from pathlib import Path

Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


def secs(n):
    """A time in seconds: '138 s', '138.0 s', '138 seconds', '138 sec'."""
    return rf"\b{n}(\.0)?\s*(s\b|sec|second)"


def count(n, words, spelled=None):
    """A count next to its noun, in either order ('12 steps', '12 distinct part numbers',
    'steps: 12', 'twelve operations'); at most three other words between the number and the
    noun, none of them another counted noun (so '6 steps; parts ...' does not pass for parts)."""
    num = rf"(\b{n}\b|\b{spelled}\b)" if spelled else rf"\b{n}\b"
    gap = r"\W+(?:(?!(?:step|operation|op|task|tool|part|component|item|product)s?\b)[\w-]+\W+){0,3}?"
    return rf"({num}{gap}({words})|({words})s?\W{{0,4}}{num})"


STEPS = "step|operation|ops?\\b|task"
PARTS = "part|part number|component|item"
TOOLS = "tool"

# ------------------------------------------------------------------ first_last (7)
q("first_last", "cn14 - what's the very first thing the operator does?",
  all=["Install spring"], none=["Install steel ball", "Install pin"])
q("first_last", "On the relief valve cn9, which op closes out the build?",
  all=["Install lock nut"], none=["Install adjusting screw seat"])
q("first_last", "last operation on cn10 before it leaves the station?",
  all=["Install set screw"], none=["Component assembly"])
q("first_last", "For cn7, what is the final step in the routing?",
  all=["Install valve sleeve"], none=["Install valve seat"])
q("first_last", "What do we start cn3 with?",
  all=["Install steel ball"], none=["Rotate valve seat", "Apply torque"])
q("first_last", "Check valve cn18 - what's done last?",
  all=["Apply torque"], none=["Install plug"])
q("first_last", "I'm laying out the PRV line: on prv1, which operations have nothing ahead of them and can start straight away?",
  all=["Install seat O-ring", "Install spring seat", "Install stem O-ring", "Press-fit guide bushing"],
  none=["Install diaphragm", "Tighten lock nut", "Apply torque"])

# ------------------------------------------------------------------ product_tools (6)
q("product_tools", "What tooling do I need at the bench for cn7?",
  all=["O-ring installation tool", "general tool", "pressing tool"],
  none=["thread tightening tool", "O-ring tool"])
q("product_tools", "cn12 tool list please",
  all=["O-ring tool", "general tool", "thread tool"],
  none=["thread tightening tool", "pressing tool", "O-ring installation tool"])
q("product_tools", "Which tools does the pressure reducing valve call for across its whole routing?",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"],
  none=["O-ring installation tool"])
q("product_tools", "Before I kit the station for cn1: what tools come up in its process?",
  all=["O-ring tool", "general tool", "thread tightening tool", "O-ring installation tool"],
  none=["pressing tool"])
q("product_tools", "cn14 - tools used?",
  all=["general tool", "pressing tool"], none=["thread tightening tool", "O-ring"])
q("product_tools", "Which tool is used in step 3 of cn10?",
  all=["pressing tool"], none=["general tool", "thread tightening tool"])

# ------------------------------------------------------------------ product_parts (5)
q("product_parts", "Give me the parts list for check valve cn14.",
  ids=["p161", "p158", "p159", "p160"], all=["GQ0200001"])
q("product_parts", "What components go into cn18?",
  ids=["p94", "p148", "p92", "p95", "p100", "p146"])
q("product_parts", "Which part numbers does prv1 consume?",
  ids=[f"p{n}" for n in range(201, 213)])
q("product_parts", "cn3 bill of parts?",
  ids=["p105", "p103", "p91", "p107", "p11"])
q("product_parts", "On cn10, what parts are picked for step 4?",
  ids=["p142", "p139", "p141"])

# ------------------------------------------------------------------ before_after (10)
q("before_after", "prv1: what feeds directly into op 50?",
  all=["Install diaphragm", "Install spring seat"],
  none=["Tighten lock nut", "Install stem assembly", "Insert valve stem"])
q("before_after", "On the PRV, once the valve stem has been inserted, what's the next operation?",
  all=["Install stem assembly"], none=["Tighten lock nut", "Install diaphragm", "Install spring assembly"])
q("before_after", "Which ops on prv1 come immediately after op 50?",
  all=["Pre-tighten bonnet", "Apply torque"], none=["Tighten lock nut", "Install stem assembly"])
q("before_after", "For the balance I need the full chain: everything on prv1 that has to be finished before the diaphragm can go on.",
  all=["Tighten lock nut", "Install stem assembly", "Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"],
  none=["Install spring seat", "Install seat O-ring", "Press-fit valve seat", "Pre-tighten bonnet"])
q("before_after", "prv1 - which operations depend on op 80, directly or further down the line?",
  all=["Insert valve stem", "Install stem assembly", "Tighten lock nut", "Install diaphragm",
       "Install spring assembly", "Pre-tighten bonnet", "Apply torque"],
  none=["Press-fit valve seat", "Install spring seat", "Press-fit guide bushing", "Install seat O-ring"])
q("before_after", "What has to be done before step 2 on prv1?",
  all=["Install seat O-ring"], none=["Install stem O-ring", "Press-fit guide bushing", "Install spring seat"])
q("before_after", "cn9: which step comes right before the lock nut goes on?",
  all=["Install adjusting screw seat"], none=["Component assembly", "Install spring"])
q("before_after", "On cn10, what follows step 8?",
  all=["Install adjusting pin"], none=["Install set screw", "Component assembly", "Install connecting rod"])
q("before_after", "cn18 - after the conical valve core is in, what comes next?",
  all=["Install plug"], none=["Apply torque", "Install O-ring"])
q("before_after", "What all has to happen on cn5 before its O-ring goes on?",
  all=["Install valve core", "Install valve seat", "Press-fit threaded plug"])

# ------------------------------------------------------------------ times (9), prv1 only
q("times", "How long is step 9 on prv1?", pattern=secs(138))
q("times", "prv1 op 110 - what's the time on it?", pattern=secs(147))
q("times", "How much time does pre-tightening the bonnet take on the PRV?", pattern=secs(67))
q("times", "For prv1, how long is the diaphragm operation?", pattern=secs(71))
q("times", "What's the total work content for prv1 if one operator does everything?",
  pattern=r"\b1,?135(\.0)?\s*(s\b|sec|second)")
q("times", "Which op on prv1 takes the longest?",
  all=["Install stem assembly"], none=["Insert valve stem", "Install seat O-ring"])
q("times", "Quickest operation on the pressure reducing valve?",
  all=["Tighten lock nut"], none=["Pre-tighten bonnet", "Install diaphragm"])
q("times", "Cycle time of op 20 on prv1?", pattern=secs(82))
q("times", "On prv1, how long does the torque step take?", pattern=secs(78))

# ------------------------------------------------------------------ counts (7)
q("counts", "How many operations are on the prv1 routing?", pattern=count(12, STEPS, "twelve"))
q("counts", "Number of steps for relief valve cn9?", pattern=count(10, STEPS, "ten"))
q("counts", "How many different part numbers does prv1 need?", pattern=count(12, PARTS, "twelve"))
q("counts", "cn19 - how many distinct parts are there to stock at the station?", pattern=count(6, PARTS, "six"))
q("counts", "How many different tools show up in the cn1 process?", pattern=count(4, TOOLS, "four"))
q("counts", "On cn10, in how many steps is the thread tightening tool picked up?",
  pattern=count(4, STEPS + "|times", "four"))
q("counts", "How many relief valves do the documents cover?",
  pattern=rf"(\b2\b|\btwo\b).{{0,30}}relief valve", all=["cn9", "cn10"])

# ------------------------------------------------------------------ products_using (8)
q("products_using", "Which products need the pressing tool somewhere in their routing?",
  all=["prv1", "cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"],
  none=["cn9", "cn2", "cn3", "cn4", "cn12", "cn13", "cn18", "cn19"])
q("products_using", "Who uses the thread tool?",
  all=["cn12"], none=["prv1", "cn11", "cn13", "cn16", "cn18"])
q("products_using", "Which valves take the plug p111?",
  all=["cn1", "cn11", "cn12", "cn13", "cn16"], none=["cn17", "cn2", "cn10", "cn18"])
q("products_using", "O-ring p175 - which products is it fitted in?",
  all=["cn1", "cn9", "cn11", "cn12", "cn13", "cn16"], none=["cn17", "cn2", "cn19", "prv1"])
q("products_using", "Where do we use spring seat p133?",
  all=["cn13", "cn16"], none=["cn11", "cn12", "cn14"])
q("products_using", "Which products call for the O-ring installation tool?",
  all=["cn1", "cn2", "cn3", "cn4", "cn5", "cn6", "cn7", "cn8", "cn9", "cn10", "cn11"],
  none=["prv1", "cn12", "cn13", "cn14", "cn15", "cn16", "cn17", "cn18", "cn19"])
q("products_using", "valve body p159 goes into which valves?",
  all=["cn14", "cn15"], none=["prv1", "cn13", "cn16"])
q("products_using", "Is the valve body p203 built into anything besides the pressure reducer? Which products use it?",
  all=["prv1"], none=["cn14", "cn15"])

# ------------------------------------------------------------------ loose_step (7)
q("loose_step", "Where does the guide bushing get pressed in on prv1?",
  all=["Press-fit guide bushing"], none=["Install stem assembly"])
q("loose_step", "Which step handles the lock nut on cn9?",
  all=["Install lock nut"], none=["Install adjusting screw seat"])
q("loose_step", "On cn10, at which step does the steel ball get pressed into the spring seat?",
  all=["Install steel ball"], none=["Install spring seat", "Install spring"])
q("loose_step", "prv1 - which op takes the bonnet up to spec torque?",
  all=["Apply torque"], none=["Pre-tighten bonnet"])
q("loose_step", "cn19: where does the plug get screwed into the outer seat?",
  all=["Install plug"], none=["Pre-tighten plug", "Apply torque"])
q("loose_step", "cn10 - in which step is the connecting rod threaded into the core?",
  all=["Install connecting rod"], none=["Install adjusting pin", "Apply torque"])
q("loose_step", "On the pressure reducing valve, which step sits the valve seat into the body?",
  all=["Press-fit valve seat"], none=["Install seat O-ring", "Press-fit guide bushing"])

# ------------------------------------------------------------------ part_ref (6)
q("part_ref", "What's p209?", all=["valve stem", "prv1"])
q("part_ref", "p165 - what is it and where does it go?", all=["retaining ring", "cn9"])
q("part_ref", "Which product is p157 for, and what is it?", all=["set screw", "cn10"])
q("part_ref", "p178?", all=["O-ring", "cn5", "cn8"])
q("part_ref", "What part is p11 and which valve uses it?", all=["O-ring", "cn3"], ids=["p11"])
q("part_ref", "p162 - where is that used?", all=["pin", "cn10"])

# ------------------------------------------------------------------ refuse (10)
q("refuse", "What torque value is the bonnet tightened to on prv1?", refuse=True)
q("refuse", "What colour are the O-rings on cn3?", refuse=True)
q("refuse", "Who supplies the diaphragm for the pressure reducing valve?", refuse=True)
q("refuse", "What does a cn9 relief valve cost to build?", refuse=True)
q("refuse", "List the steps for check valve cn20.", refuse=True)
q("refuse", "What happens at op 130 on prv1?", refuse=True)
q("refuse", "What is step 13 on cn10?", refuse=True)
q("refuse", "How long does cn5 take to assemble?", refuse=True)
q("refuse", "What material is the valve housing on cn1 made of?", refuse=True)
q("refuse", "Which grease goes on the stem O-ring of prv1?", refuse=True)

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    with open(out, "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    cats = {}
    for row in Q:
        cats[row["category"]] = cats.get(row["category"], 0) + 1
    print(len(Q), cats)
