"""Writes questions.jsonl for the blind18 held-out set (see README.md).

The expectations follow the two committed documents in docs/ (copies of kb/prv1.md and
benchmarks/data/assemplanner-paper/QA/data_valve.txt). Run: python3 make_questions.py
"""
import json
import re
from pathlib import Path

HERE = Path(__file__).resolve().parent
Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


def products(yes=(), no=()):
    """A pattern: every product in `yes` named as a whole word, none of `no` (multi-line answers)."""
    pos = "".join(rf"(?=.*\b{p}\b)" for p in yes)
    neg = "".join(rf"(?!.*\b{p}\b)" for p in no)
    return "(?s)^" + pos + neg


def count(n, words, alt=None):
    """A tolerant count pattern: the number (or its word) near one of the nouns, either order."""
    num = rf"(\b{n}\b" + (rf"|\b{alt}\b" if alt else "") + ")"
    w = r"\b(" + "|".join(words) + r")\b"
    return rf"{num}.{{0,40}}{w}|{w}.{{0,40}}{num}"


# ---- first_last (document order; the check/relief valves give no predecessors) ----------
q("first_last", "cn5 - opening step?", all=["Install valve core"])
q("first_last", "On check valve cn3, which operation do we start with?", all=["Install steel ball"])
q("first_last", "first thing done on cn14", all=["Install spring"], none=["Install steel ball", "Install pin"])
q("first_last", "What's the final operation on cn7 before it leaves the bench?", all=["Install valve sleeve"])
q("first_last", "last op for the relief valve cn9", all=["Install lock nut"])
q("first_last", "I'm balancing the cn10 line - could you tell me which step closes out the assembly?",
  all=["Install set screw"])
q("first_last", "cn19 finishes with what", all=["Apply torque"], none=["Pre-tighten plug"])

# ---- product_tools -----------------------------------------------------------------------
q("product_tools", "tooling for cn14?", all=["general tool", "pressing tool"],
  none=["thread tightening", "O-ring"])
q("product_tools", "Which tools do I need to have at the station to build check valve cn12?",
  all=["O-ring tool", "general tool", "thread tool"], none=["pressing tool", "installation tool"])
q("product_tools", "What tools does the reducing valve call for?",
  all=["O-ring tool", "general tool", "pressing tool", "thread tightening tool"],
  none=["installation tool"])
q("product_tools", "cn5 tool list", all=["O-ring installation tool", "general tool", "pressing tool"],
  none=["thread tightening", "O-ring tool"])
q("product_tools", "Could you list every tool used across the cn18 process?",
  all=["O-ring tool", "general tool", "thread tightening tool"], none=["pressing tool", "installation tool"])
q("product_tools", "what do the operators need tool-wise for relief valve cn10",
  all=["O-ring installation tool", "general tool", "pressing tool", "thread tightening tool"],
  none=["O-ring tool"])

# ---- product_parts (ids = the exact set of p-numbers) ------------------------------------
q("product_parts", "Give me the complete parts list for prv1, with part numbers please.",
  ids=[f"p{n}" for n in range(201, 213)])
q("product_parts", "cn3 components?", ids=["p11", "p91", "p103", "p105", "p107"])
q("product_parts", "what parts go into check valve cn14",
  ids=["p158", "p159", "p160", "p161"], all=["S-dia-2-GQ0200001"])
q("product_parts", "For the kitting cart: which part numbers does cn19 consume?",
  ids=["p126", "p163", "p164", "p173", "p174", "p180"])
q("product_parts", "bill of materials cn18", ids=["p92", "p94", "p95", "p100", "p146", "p148"])

# ---- before_after (prv1 has a precedence graph: op codes 10..120 = steps 1..12) -----------
q("before_after", "On prv1, what has to be done immediately before op 30?",
  all=["Tighten lock nut"], none=["Install stem assembly", "Insert valve stem"])
q("before_after", "prv1 step 5 done - what can start right after it?",
  all=["Pre-tighten bonnet", "Apply torque"], none=["Install seat O-ring", "Press-fit valve seat"])
q("before_after", "Before the spring assembly can be installed on the reducing valve, which operations all have to be "
  "finished, directly or further upstream?",
  all=["Install diaphragm", "Install spring seat", "Tighten lock nut", "Install stem assembly",
       "Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"],
  none=["Install seat O-ring", "Press-fit valve seat"])
q("before_after", "direct predecessors of install stem assembly, prv1",
  all=["Insert valve stem", "Press-fit guide bushing"], none=["Install stem O-ring"])
q("before_after", "Once op 90 is complete on prv1, which operations downstream of it still remain (everything that "
  "depends on it, not just the next one)?",
  all=["Install stem assembly", "Tighten lock nut", "Install diaphragm", "Install spring assembly",
       "Pre-tighten bonnet", "Apply torque"],
  none=["Install seat O-ring", "Press-fit valve seat", "Install spring seat", "Press-fit guide bushing",
        "Install stem O-ring"])
q("before_after", "what's next after op 120 on the pressure reducing valve", all=["Install diaphragm"],
  none=["Install spring assembly"])
q("before_after", "Which operation waits on step 1 of prv1?", all=["Press-fit valve seat"],
  none=["Install diaphragm", "Install stem O-ring"])
q("before_after", "prv1: what must be finished before op 50 can begin? only the immediate ones",
  all=["Install diaphragm", "Install spring seat"], none=["Tighten lock nut", "Install stem assembly"])
q("before_after", "cn16 - after the spring seat goes in, what's the next step?", all=["Install plug"],
  none=["Pre-tighten valve housing"])
q("before_after", "In the cn8 check valve, which steps come ahead of installing the threaded plug?",
  all=["Install O-ring", "Install conical spring", "Install valve core"], none=["Install valve seat"])

# ---- times (only prv1 states times; seconds as stored) -----------------------------------
q("times", "prv1 step 5 time", pattern=r"\b72\b")
q("times", "How long is op 90 on the reducing valve?", pattern=r"\b138\b")
q("times", "How many seconds does the valve seat press-fit take on prv1?", pattern=r"\b82\b")
q("times", "time for tightening the lock nut, prv1", pattern=r"\b58\b")
q("times", "What's the total assembly time for one prv1, all operations added up?", pattern=r"\b1[,.]?135\b")
q("times", "prv1, step 10: cycle time?", pattern=r"\b102\b", none=["stem O-ring"])
q("times", "On the pressure reducing valve, how much time is allotted to applying the torque?", pattern=r"\b78\b")
q("times", "bonnet pre-tighten duration on prv1", pattern=r"\b67\b")
q("times", "Which operation on prv1 takes the longest?", all=["Install stem assembly"], pattern=r"\b147\b")

# ---- counts -------------------------------------------------------------------------------
q("counts", "How many steps are in the prv1 process?", pattern=count(12, ["steps?", "operations?", "ops?"], "twelve"))
q("counts", "number of operations, relief valve cn9", pattern=count(10, ["steps?", "operations?", "ops?"], "ten"))
q("counts", "How many different part numbers does the pressure reducing valve use?",
  pattern=count(12, ["parts?", "part numbers?", "components?"], "twelve"))
q("counts", "cn19 - how many distinct components?",
  pattern=count(6, ["parts?", "part numbers?", "components?"], "six"))
q("counts", "How many different tools does check valve cn13 need?", pattern=count(3, ["tools?"], "three"))
q("counts", "how many O-ring operations are there on cn18",
  pattern=count(3, ["steps?", "operations?", "ops?"], "three"))
q("counts", "On prv1, how many of the operations are done with the thread tightening tool?",
  pattern=count(3, ["steps?", "operations?", "ops?"], "three"))

# ---- products_using -----------------------------------------------------------------------
q("products_using", "which valves use p111", pattern=products(["cn1", "cn11", "cn12", "cn13", "cn16"], ["cn2", "cn17"]))
q("products_using", "Which products is the O-ring p175 fitted to?",
  pattern=products(["cn1", "cn9", "cn11", "cn12", "cn13", "cn16"], ["cn2", "cn17", "cn19"]))
q("products_using", "Which products need the pressing tool?",
  pattern=products(["cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15", "prv1"],
                   ["cn1", "cn2", "cn3", "cn9", "cn13", "cn19"]))
q("products_using", "conical spring p122 - which valves is it built into?", pattern=products(["cn5", "cn8"], ["cn6", "cn7"]))
q("products_using", "The steel ball S-dia-2-GQ0200001 - which valves consume it?",
  pattern=products(["cn14", "cn15"], ["cn3", "cn11", "cn17"]))
q("products_using", "p173 is going on allocation. Which products would that hit?",
  pattern=products(["cn9", "cn19"], ["cn18", "cn10"]))
q("products_using", "Does cn6 need the pressing tool?", yes=True)
q("products_using", "is the pressing tool used on cn13", yes=False)

# ---- loose_step (a step found by loose wording) -------------------------------------------
q("loose_step", "Where does the diaphragm get put on in the reducing valve?", all=["Install diaphragm"])
q("loose_step", "prv1 - which op presses the bushing in?", all=["Press-fit guide bushing"])
q("loose_step", "At which step is the bonnet brought up to its final torque on prv1?", all=["Apply torque"])
q("loose_step", "cn10: where does the connecting rod go in", all=["Install connecting rod"])
q("loose_step", "Which step on cn9 takes care of the retaining ring?", all=["Install retaining ring"])
q("loose_step", "cn18, step that puts the conical core in", all=["Install conical valve core"])
q("loose_step", "On cn3, where is the ball dropped in?", all=["Install steel ball"])

# ---- part_ref (one part number) ------------------------------------------------------------
q("part_ref", "what is p204", all=["diaphragm"], pattern=r"\bprv1\b|Install diaphragm|op 30|step 3\b")
q("part_ref", "p211 - what is it and which operation uses it?", all=["guide bushing", "Press-fit guide bushing"])
q("part_ref", "What role does p203 play in the pressure reducing valve?", all=["valve body", "base"])
q("part_ref", "Can you tell me what p165 is and where it is fitted?", all=["retaining ring", "cn9"])
q("part_ref", "how many p157 per cn10", all=["set screw"], pattern=r"\b(2|two)\b")
q("part_ref", "In which prv1 operations does p209 appear?", all=["Install stem O-ring", "Insert valve stem"])

# ---- refuse (not stated; no part ID in any of these) ---------------------------------------
q("refuse", "What torque value is the bonnet tightened to on prv1?", refuse=True)
q("refuse", "colour of the diaphragm on the reducing valve", refuse=True)
q("refuse", "Who supplies the O-rings for cn13?", refuse=True)
q("refuse", "What does one cn7 cost to build?", refuse=True)
q("refuse", "How long does check valve cn5 take to assemble in total?", refuse=True)
q("refuse", "first step of cn27", refuse=True)
q("refuse", "What is done in step 9 of cn3?", refuse=True)
q("refuse", "prv1 op 130 - what happens there?", refuse=True)
q("refuse", "Which lubricant goes on the O-rings of check valve cn1?", refuse=True)

PART = re.compile(r"\bp\d+\b", re.IGNORECASE)
for row in Q:
    if row["expect"].get("refuse"):
        assert not PART.search(row["question"]), row["question"]
    if "pattern" in row["expect"]:
        re.compile(row["expect"]["pattern"])

with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
    for row in Q:
        fh.write(json.dumps(row, ensure_ascii=False) + "\n")

if __name__ == "__main__":
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
