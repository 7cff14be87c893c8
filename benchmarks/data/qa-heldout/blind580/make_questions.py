"""Write questions.jsonl for held-out set blind580 (docs/data_valve.txt, the paper's valve document).

Expectations follow the document and what `kb show <ID> --json` stores: 19 valves cn1-cn19, steps in
document order (no predecessors given), no times anywhere (so every time question is a refusal).
Run: python make_questions.py  (writes questions.jsonl next to this file).
"""
import json
from pathlib import Path

ALL = [f"cn{i}" for i in range(1, 20)]


def products(*ids):
    """A pattern: every product in ids named as a whole word, no other cnN named."""
    others = "|".join(p[2:] for p in ALL if p not in ids)
    need = "".join(rf"(?=[\s\S]*\b{p}\b)" for p in ids)
    return rf"^{need}(?![\s\S]*\bcn(?:{others})\b)"


def n(k, word):
    return rf"\b({k}|{word})\b"


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "What's the very first thing you do when building cn3?", all=["Install steel ball"])
q("first_last", "which op finishes off relief valve cn10", all=["Install set screw"])
q("first_last", "Last step on cn9?", all=["Install lock nut"])
q("first_last", "How does the assembly of valve cn5 start?", all=["Install valve core"])
q("first_last", "I'm on the cn7 line. What is the final operation before the valve is done?", all=["Install valve sleeve"])
q("first_last", "What do we end cn18 with?", all=["Apply torque"])

# product_tools (5)
q("product_tools", "What tools do I need to have at hand for cn1?",
  all=["O-ring tool", "general tool", "thread tightening tool", "O-ring installation tool"], none=["pressing tool"])
q("product_tools", "Which tools does cn14 need?", all=["general tool", "pressing tool"], none=["thread", "O-ring"])
q("product_tools", "list every tool used across the cn5 assembly",
  all=["general tool", "pressing tool", "O-ring installation tool"], none=["thread", "O-ring tool"])
q("product_tools", "tools for relief valve cn10, all of them please",
  all=["O-ring installation tool", "pressing tool", "general tool", "thread tightening tool"], none=["O-ring tool"])
q("product_tools", "cn12 - what tooling is involved?",
  all=["O-ring tool", "general tool", "thread tool"], none=["thread tightening", "pressing", "installation tool"])

# product_parts (4)
q("product_parts", "Which parts go into cn3?", ids=["p105", "p103", "p91", "p107", "p11"])
q("product_parts", "Give me the full parts list for valve cn5, with part numbers.", ids=["p118", "p122", "p116", "p120", "p178"])
q("product_parts", "what parts does check valve cn14 consist of", ids=["p161", "p158", "p159", "p160"], all=["S-dia-2-GQ0200001"])
q("product_parts", "Bill of materials for cn18?", ids=["p94", "p148", "p92", "p95", "p100", "p146"])

# before_after (7) - document order, as the KB stores it
q("before_after", "On cn1, what comes straight after the valve core is placed in the housing?",
  all=["Install spring"], none=["Install plug", "Pre-tighten", "Apply torque"])
q("before_after", "For cn7, which steps all have to be finished before the valve sleeve gets pressed into the main valve seat?",
  all=["Install O-ring", "Install spring", "Install valve core", "Install valve seat"])
q("before_after", "cn10: what's next once the connecting rod is screwed in?",
  all=["Apply torque"], none=["Install adjusting pin", "Install pin", "Component assembly", "Install set screw"])
q("before_after", "What step comes just before screwing the plug into the valve seat on cn18?",
  all=["Install conical valve core"], none=["Apply torque"])
q("before_after", "cn19 - once the conical valve sleeve is in, what do I do next?",
  all=["Install plug"], none=["Pre-tighten plug", "Apply torque"])
q("before_after", "Everything that has to happen before the pin is pressed into the valve body on cn14?",
  all=["Install spring", "Install steel ball", "Install valve body"])
q("before_after", "On cn8, what is still left to do after the valve core has been placed toward the spring?",
  all=["Install threaded plug", "Install valve seat"], none=["Install conical spring", "Install O-ring"])

# times (7) - the document states no times at all
q("times", "How long does the press-fit of the threaded plug on cn5 take?", refuse=True)
q("times", "What's the total assembly time for relief valve cn10?", refuse=True)
q("times", "how many seconds is the torque step on cn1", refuse=True)
q("times", "Cycle time for one cn9?", refuse=True)
q("times", "How long should fitting the O-ring onto the valve sleeve take on cn7?", refuse=True)
q("times", "Which step of cn18 is the slowest?", refuse=True)
q("times", "roughly how many minutes to build a cn14 start to finish", refuse=True)

# counts (6)
q("counts", "How many steps does cn10 have?", pattern=n(12, "twelve"))
q("counts", "number of operations in relief valve cn9", pattern=n(10, "ten"))
q("counts", "How many steps are there in the cn16 process?", pattern=n(8, "eight"))
q("counts", "How many different tools does cn5 need?", pattern=n(3, "three"))
q("counts", "How many O-rings go onto cn18?", pattern=n(3, "three"))
q("counts", "how many parts are in cn3", pattern=n(5, "five"))

# products_using (6)
q("products_using", "Which valves need the pressing tool?", pattern=products("cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"))
q("products_using", "Where is O-ring p175 used?", pattern=products("cn1", "cn9", "cn11", "cn12", "cn13", "cn16"))
q("products_using", "Which products use p172?", pattern=products("cn2", "cn16", "cn17"))
q("products_using", "what valves is the conical spring p122 fitted in", pattern=products("cn5", "cn8"))
q("products_using", "Which valves take the S-dia-2-GQ0200001 steel ball?", pattern=products("cn14", "cn15"))
q("products_using", "p173 - which valves is that in?", pattern=products("cn9", "cn19"))

# loose_step (6)
q("loose_step", "On cn5, which step is it where the valve core sits on the press-fit tooling and the threaded plug gets pressed in?",
  all=["Press-fit threaded plug"])
q("loose_step", "cn10: the bit where the little pin goes through the side hole of the connecting rod, what step number is that?",
  all=["Install pin"], pattern=r"\b10\b")
q("loose_step", "When does the retaining ring go on for cn9?", all=["Install retaining ring"], pattern=r"\b4\b")
q("loose_step", "Which step on cn10 is the one where you torque the valve core to 3-5 N-m?", all=["Apply torque"], pattern=r"\b8\b")
q("loose_step", "On cn3, which step puts the whole previous assembly into the valve seat?", all=["Rotate valve seat"], pattern=r"\b3\b")
q("loose_step", "What tool do I use on cn10 for screwing the spring seat counterclockwise into the valve core?",
  all=["thread tightening tool"], none=["pressing tool"])

# part_ref (5)
q("part_ref", "What is p165 for?", all=["retaining ring"], pattern=r"\bcn9\b")
q("part_ref", "How many p157 do we need per valve?", all=["set screw", "cn10"], pattern=n(2, "two"))
q("part_ref", "what's p181", all=["steel ball", "cn10"])
q("part_ref", "Where does p144 go?", all=["connecting rod", "cn10"])
q("part_ref", "p100, what part is that and which valve uses it?", all=["conical valve core", "cn18"])

# refuse (8) - nothing in the document answers these; no part ID in the question
q("refuse", "What torque value is specified for tightening cn1?", refuse=True)
q("refuse", "Who supplies the O-rings?", refuse=True)
q("refuse", "What grease should the O-rings be lubricated with before fitting?", refuse=True)
q("refuse", "How many operators does it take to run the relief valve line?", refuse=True)
q("refuse", "What's the first step for valve cn23?", refuse=True)
q("refuse", "At what pressure does relief valve cn9 open?", refuse=True)
q("refuse", "How much does a cn4 cost to make?", refuse=True)
q("refuse", "What's the stiffness of the spring in cn11?", refuse=True)

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    out.write_text("".join(json.dumps(x) + "\n" for x in Q))
    from collections import Counter
    print(len(Q), dict(Counter(x["category"] for x in Q)))
