"""Write questions.jsonl for the held-out set blind371 (documents: docs/data_valve.txt, unchanged).

Expectations follow the document and what `kb show <ID> --json` stores: 19 valves cn1-cn19, steps in
document order (precedence = the document-order chain), no times anywhere (time questions are refusals).
"""
import json
from pathlib import Path

PRODUCTS = [f"cn{i}" for i in range(1, 20)]


def products(*yes):
    """Whole-word pattern: every product in yes named, no other cn product named."""
    pos = "".join(rf"(?=.*\b{p}\b)" for p in yes)
    neg = "".join(rf"(?!.*\b{p}\b)" for p in PRODUCTS if p not in yes)
    return "(?s)^" + pos + neg


R = {"refuse": True}
Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "whats the first thing you do on cn3", all=["Install steel ball"])
q("first_last", "cn9 last op?", all=["Install lock nut"])
q("first_last", "final step for the cn7 check valve", all=["Install valve sleeve"])
q("first_last", "starting a cn14 now, what do i begin with", all=["Install spring"])
q("first_last", "what do we finish cn18 off with", all=["Apply torque"])
q("first_last", "last operaton on cn10 pls", all=["Install set screw"])

# product_tools (5)
q("product_tools", "what tools do i need at the bench for cn12",
  all=["O-ring tool", "general tool", "thread tool"],
  none=["thread tightening tool", "pressing tool", "O-ring installation tool"])
q("product_tools", "list every tool for cn10",
  all=["O-ring installation tool", "pressing tool", "general tool", "thread tightening tool"],
  none=["O-ring tool"])
q("product_tools", "which tools does a cn14 take", all=["general tool", "pressing tool"],
  none=["thread", "O-ring"])
q("product_tools", "tooling for cn1, all of it",
  all=["O-ring tool", "general tool", "thread tightening tool", "O-ring installation tool"],
  none=["pressing tool"])
q("product_tools", "what tools r used building cn7",
  all=["O-ring installation tool", "general tool", "pressing tool"],
  none=["thread tightening tool", "O-ring tool"])

# product_parts (4)
q("product_parts", "give me the full parts list for cn2",
  ids=["p179", "p110", "p112", "p108", "p114", "p172"])
q("product_parts", "what parts go into cn7", ids=["p93", "p152", "p147", "p129", "p101"])
q("product_parts", "cn19 bill of materials, every part number",
  ids=["p174", "p126", "p180", "p163", "p173", "p164"])
q("product_parts", "all the parts i need to kit for one cn14",
  ids=["p161", "p158", "p159", "p160"], all=["steel ball"])

# before_after (7) -- document order, as the KB stores it
q("before_after", "on cn1 once the spring is in whats the very next step",
  all=["Install plug"], none=["Pre-tighten", "Apply torque"])
q("before_after", "cn16 - everything that has to be done before the install plug step",
  all=["Install O-ring", "Install valve core", "Install spring", "Install spring seat"],
  none=["Pre-tighten", "Apply torque"])
q("before_after", "cn10 which step comes right before the apply torque one",
  all=["Install connecting rod"], none=["adjusting pin"])
q("before_after", "what all comes after fitting the valve core on cn7",
  all=["Install valve seat", "Install valve sleeve"], none=["Install spring", "Install O-ring"])
q("before_after", "cn18 done the third o-ring, whats next",
  all=["Install conical valve core"], none=["Apply torque"])
q("before_after", "cn9 does the retaining ring go on before the lock nut", yes=True)
q("before_after", "on cn5 is the o-ring fitted before the threaded plug gets pressed in", yes=False)

# times (7) -- the document states no times: refusals
q("times", "how long does step 3 on cn10 take", **R)
q("times", "total assembly time for a cn9?", **R)
q("times", "how many secs is the press fit on cn5", **R)
q("times", "cn1 cycle time in minutes", **R)
q("times", "how long to torque up a cn18", **R)
q("times", "time for fitting the conical valve sleeve on cn19", **R)
q("times", "whats the longest step on cn16 time wise", **R)

# counts (6)
q("counts", "how many stpes in cn10", pattern=r"\b12\b|twelve")
q("counts", "cn9 number of operations?", pattern=r"\b10\b|\bten\b")
q("counts", "how many o-ring steps on the cn18", pattern=r"\b3\b|three")
q("counts", "how many diff tools does cn10 need", pattern=r"\b4\b|four")
q("counts", "how many different part numbers does cn7 use", pattern=r"\b5\b|five")
q("counts", "on cn7 how many steps use the pressing tool", pattern=r"\b2\b|\btwo\b")

# products_using (6)
q("products_using", "which valvs need the pressing tool",
  pattern=products("cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"))
q("products_using", "which one uses the tool called just thread tool, not the thread tightening one",
  pattern=products("cn12"))
q("products_using", "where is o-ring p175 used", pattern=products("cn1", "cn9", "cn11", "cn12", "cn13", "cn16"))
q("products_using", "which products take p172", pattern=products("cn2", "cn16", "cn17"))
q("products_using", "conical spring p122 goes in which valves", pattern=products("cn5", "cn8"))
q("products_using", "valve body p159, what products is that in", pattern=products("cn14", "cn15"))

# loose_step (6)
q("loose_step", "cn10 the bit where the pin goes through the side hole of the connecting rod, which step",
  pattern=r"\b10\b")
q("loose_step", "cn5 which step is it where the threaded plug gets pushed in on the press tooling",
  pattern=r"\b3\b")
q("loose_step", "on cn12 when do i put the spring seat in the tooling base, step no?",
  pattern=r"\b2\b", all=["Install spring"])
q("loose_step", "cn18 fitting the conical core into the seat is which step", pattern=r"\b4\b")
q("loose_step", "cn10 where the 2mm ball gets pressed into the spring seat side hole - what step and what tool",
  pattern=r"\b3\b", all=["pressing tool"])
q("loose_step", "what tool do i use on cn9 for putting the retaining ring in the groove",
  all=["O-ring installation tool"])

# part_ref (5)
q("part_ref", "what is p165 for", all=["retaining ring"])
q("part_ref", "how many of p157 go in", pattern=r"\b2\b|\btwo\b")
q("part_ref", "p181 what is it and which valve", all=["steel ball"], pattern=r"\bcn10\b")
q("part_ref", "what part is p11", all=["O-ring"], none=["plug"])
q("part_ref", "p163 ?", all=["outer valve seat"])

# refuse (8) -- not in the document; no part ID in the question
q("refuse", "what torque do i set for the apply torque step on cn1", **R)
q("refuse", "first step of cn20?", **R)
q("refuse", "which tool for step 6 on cn14", **R)
q("refuse", "cracking pressure on the cn9 relief valve", **R)
q("refuse", "what material are the o-rings on cn2", **R)
q("refuse", "who supplies the springs for cn7", **R)
q("refuse", "what grease do we put on the o-rings for cn11", **R)
q("refuse", "how many cn5 should we build per shift", **R)

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    with open(out, "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row) + "\n")
    print(len(Q), "questions ->", out)
