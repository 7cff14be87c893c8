"""Write questions.jsonl of the blind62 held-out set (run from this folder).

    python make_questions.py

The document is the paper's own valve file (docs/data_valve.txt, copied unchanged): 19 valves cn1-cn19,
numbered steps, no times, no After columns (the numbered reader stores document order as precedence).
Times are asked only as refusals. Expectations follow the document and `kb show <ID> --json`.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def only(*want: str, never: tuple[str, ...] = ()) -> str:
    """A pattern: every product in `want` named as a whole word, none of `never`."""
    pos = "".join(rf"(?=.*\b{w}\b)" for w in want)
    neg = "".join(rf"(?!.*\b{n}\b)" for n in never)
    return "(?s)" + pos + neg


ALL = [f"cn{i}" for i in range(1, 20)]


def only_set(*want: str) -> str:
    return only(*want, never=tuple(p for p in ALL if p not in want))


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "what do we start with on cn5?", all=["valve core"], none=["Press-fit", "O-ring"])
q("first_last", "Last operation for relief valve cn9?", all=["lock nut"], none=["retaining ring"])
q("first_last", "valve 14 - which step comes first", all=["Install spring"], none=["Install pin", "valve body"])
q("first_last", "whats the final thing done on cn10", all=["set screw"], none=["connecting rod", "adjusting pin"])
q("first_last", "How does check valve cn7 finish up?", all=["valve sleeve"], none=["Install O-ring"])
q("first_last", "first opration on cn3 pls", all=["steel ball"], none=["Install O-ring", "Apply torque"])

# product_tools (5)
q("product_tools", "which tools do I need for cn5", all=["general tool", "pressing tool", "O-ring installation tool"],
  none=["thread tightening"])
q("product_tools", "Tools list for check valve cn12?", all=["O-ring tool", "general tool", "thread tool"],
  none=["pressing", "installation tool", "thread tightening"])
q("product_tools", "what tooling does the cn9 relief valve use", all=["O-ring tool", "O-ring installation tool",
  "general tool", "thread tightening tool"], none=["pressing"])
q("product_tools", "valve 14, what tools?", all=["general tool", "pressing tool"], none=["thread", "O-ring"])
q("product_tools", "Every tool used building cn10", all=["O-ring installation tool", "pressing tool", "general tool",
  "thread tightening tool"], none=["O-ring tool"])

# product_parts (4)
q("product_parts", "what parts go into cn5?", ids=["p118", "p122", "p116", "p120", "p178"])
q("product_parts", "give me the full parts list for check valve cn13", ids=["p175", "p111", "p134", "p131", "p149",
  "p133", "p168"])
q("product_parts", "cn19 components?", ids=["p174", "p126", "p180", "p163", "p173", "p164"])
q("product_parts", "Which parts does valve 7 need", ids=["p93", "p152", "p147", "p129", "p101"])

# before_after (7) - document order, the only precedence the KB stores
q("before_after", "what comes right before apply torque on cn1", all=["Pre-tighten valve housing"],
  none=["Install spring", "Install valve core"])
q("before_after", "on cn14, everything that has to be done before the pin goes in?",
  all=["Install spring", "steel ball", "valve body"])
q("before_after", "once the conical valve core is installed on cn18 what's still left to do",
  all=["Install plug", "Apply torque"], none=["Install O-ring"])
q("before_after", "cn10: which step is directly before the component assembly", all=["Install pin"],
  none=["set screw", "Install connecting rod", "Install adjusting pin"])
q("before_after", "does install spring seat happen before pre-tightening the valve housing on cn16?", yes=True)
q("before_after", "Is the torque applied before the plug is screwed in on cn19?", yes=False)
q("before_after", "what's the next step after rotate valve seat for cn3", all=["Apply torque"],
  none=["steel ball", "Install spring"])

# times (7) - the document states no times: refusals
q("times", "how long does the press-fit take on cn5?", refuse=True)
q("times", "total assembly time for relief valve cn10", refuse=True)
q("times", "cycle time of valve 9?", refuse=True)
q("times", "how many seconds is the o-ring step on cn8", refuse=True)
q("times", "time for step 3 of cn14", refuse=True)
q("times", "How long does applying torque take on check valve cn1?", refuse=True)
q("times", "whats the overall build time for cn19 in minutes", refuse=True)

# counts (6)
q("counts", "how many steps in cn10?", pattern=r"\b(12|twelve)\b")
q("counts", "number of operations for check valve cn16", pattern=r"\b(8|eight)\b")
q("counts", "How many diffrent parts does cn5 use", pattern=r"\b(5|five)\b")
q("counts", "how many tools for cn14", pattern=r"\b(2|two)\b")
q("counts", "how many O-rings go on cn18?", pattern=r"\b(3|three)\b")
q("counts", "steps count relief valve cn9", pattern=r"\b(10|ten)\b")

# products_using (6)
q("products_using", "which valves need the pressing tool?", pattern=only_set("cn5", "cn6", "cn7", "cn8", "cn10",
  "cn14", "cn15"))
q("products_using", "what products use p122", pattern=only_set("cn5", "cn8"))
q("products_using", "Where is O-ring p172 used?", pattern=only_set("cn2", "cn16", "cn17"))
q("products_using", "which valves take o-ring p175", pattern=only_set("cn1", "cn9", "cn11", "cn12", "cn13", "cn16"))
q("products_using", "which products have a lock nut", pattern=only_set("cn9"))
q("products_using", "valve body p159 goes in which valves?", pattern=only_set("cn14", "cn15"))

# loose_step (6)
q("loose_step", "on cn5 which step is the one where the threaded plug gets pressed in", all=["Press-fit"],
  pattern=r"\b3\b")
q("loose_step", "cn9 - the bit where the retaining ring goes into the groove, which step?", all=["retaining ring"],
  pattern=r"\b4\b")
q("loose_step", "when do we put the conical valve sleeve into the outer seat on cn19", all=["conical valve sleeve"],
  pattern=r"\b4\b")
q("loose_step", "for cn16 which step pushes the spring seat into the spring", all=["spring seat"], pattern=r"\b4\b")
q("loose_step", "valve 7, the step that presses the sleeve into the main valve seat?", all=["valve sleeve"],
  pattern=r"\b5\b")
q("loose_step", "cn10 which step torques the valve core to 3-5 Nm", all=["Apply torque"], pattern=r"\b8\b")

# part_ref (5)
q("part_ref", "what is p157 for", all=["set screw"], pattern=r"\bcn10\b")
q("part_ref", "how many of part p157 go in cn10?", pattern=r"\b(2|two)\b")
q("part_ref", "p164?", all=["conical valve sleeve"], pattern=r"\bcn19\b")
q("part_ref", "whats part p97", all=["lock nut"], pattern=r"\bcn9\b")
q("part_ref", "what is p181 and where does it go", all=["steel ball"], pattern=r"\bcn10\b")

# refuse (8) - the document cannot answer these (no part ID in the question)
q("refuse", "what torque value do we use for the apply torque step on cn1?", refuse=True)
q("refuse", "who supplies the o-rings for cn2", refuse=True)
q("refuse", "what material is the valve housing of cn13 made of", refuse=True)
q("refuse", "at what pressure does relief valve cn9 open?", refuse=True)
q("refuse", "which station does cn6 run on", refuse=True)
q("refuse", "what grease goes on the o-rings for cn16", refuse=True)
q("refuse", "first step of check valve cn20?", refuse=True)
q("refuse", "how many cn11 can we build per shift", refuse=True)

with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
    for row in Q:
        fh.write(json.dumps(row, ensure_ascii=False) + "\n")
print(len(Q), "questions")
