"""Write questions.jsonl for the held-out set blind538 (docs/data_valve.txt, the paper's valve document).

Expectations follow the document and what `kb show cnN --json` stores (document order as precedence, no times).
"""
import json
from pathlib import Path


def products(want, avoid=()):
    """A whole-word pattern: every product in `want` named, none in `avoid` (DOTALL, so any line)."""
    return "(?s)^" + "".join(rf"(?=.*\b{p}\b)" for p in want) + "".join(rf"(?!.*\b{p}\b)" for p in avoid)


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "whats the first thing u do on cn5", all=["Install valve core"], none=["Install O-ring"])
q("first_last", "last op for cn9?", all=["Install lock nut"])
q("first_last", "how does cn10 end, wich step is the final one", all=["Install set screw"])
q("first_last", "cn14 - what do we start with", all=["Install spring"], none=["Install pin"])
q("first_last", "closing operation on the cn18 valve", all=["Apply torque"])
q("first_last", "what's the very last thing done when building cn7", all=["Install valve sleeve"])

# product_tools (5)
q("product_tools", "which tools do i need for cn5", all=["general tool", "pressing tool", "O-ring installation tool"],
  none=["thread tightening tool"])
q("product_tools", "tool list for cn14 pls", all=["general tool", "pressing tool"], none=["O-ring", "thread"])
q("product_tools", "what tooling does the cn12 check valve call for?", all=["O-ring tool", "general tool", "thread tool"],
  none=["pressing tool", "installation tool"])
q("product_tools", "cn18 tools, all of them", all=["O-ring tool", "general tool", "thread tightening tool"],
  none=["pressing tool", "installation tool"])
q("product_tools", "what do we have to have at the bench in terms of tools to put together a cn10",
  all=["O-ring installation tool", "pressing tool", "general tool", "thread tightening tool"], none=["O-ring tool"])

# product_parts (4)
q("product_parts", "give me every part number that goes into cn5", ids=["p118", "p122", "p116", "p120", "p178"])
q("product_parts", "whats the full parts list of cn13", ids=["p175", "p111", "p134", "p131", "p149", "p133", "p168"])
q("product_parts", "cn14 bill of materials?", ids=["p161", "p158", "p159", "p160"], all=["GQ0200001"])
q("product_parts", "which parts r used on cn19", ids=["p174", "p126", "p180", "p163", "p173", "p164"])

# before_after (7) -- the document gives no predecessors; the KB stores document order
q("before_after", "on cn1 what comes right before apply torque", all=["Pre-tighten valve housing"],
  none=["Install spring", "Install valve core"])
q("before_after", "cn10: once the connecting rod is in, whats the next step", all=["Apply torque"],
  none=["Install pin", "Component assembly", "Install set screw"])
q("before_after", "everything that has to be finished before the o-ring goes on in cn5",
  all=["Install valve core", "Install valve seat", "Press-fit threaded plug"])
q("before_after", "cn14 after the steel ball is in, what steps are still left", all=["Install valve body", "Install pin"],
  none=["Install spring"])
q("before_after", "in cn9 which step is directly before fitting the lock nut", all=["Install adjusting screw seat"],
  none=["Component assembly", "Install spring"])
q("before_after", "what all must be done on cn18 before the plug gets screwed in",
  all=["Install O-ring", "Install conical valve core"], none=["Apply torque"])
q("before_after", "cn16 step following install spring?", all=["Install spring seat"], none=["Install plug", "Pre-tighten"])

# times (7) -- the valve document states no times: refusals, no part IDs
q("times", "how long does the apply torque step take on cn1", refuse=True)
q("times", "total assembly time cn10?", refuse=True)
q("times", "cycle time of step 3 on cn7 in secs", refuse=True)
q("times", "how many seconds to press fit the threaded plug for cn5", refuse=True)
q("times", "whats the sum of all the step times for cn18", refuse=True)
q("times", "time needed for the lock nut step in cn9", refuse=True)
q("times", "how long is the whole cn14 build, minutes is fine", refuse=True)

# counts (6)
q("counts", "how many steps in cn10", pattern=r"\b(12|twelve)\b")
q("counts", "number of operations for cn16?", pattern=r"\b(8|eight)\b")
q("counts", "how many different parts does cn5 use", pattern=r"\b(5|five)\b")
q("counts", "how many distinct tools r needed for cn10", pattern=r"\b(4|four)\b")
q("counts", "cn10 - how many set screws go in", pattern=r"\b(2|two)\b")
q("counts", "how many o-rings get fitted on cn18", pattern=r"\b(3|three)\b")

# products_using (6)
q("products_using", "which valves use p175", pattern=products(["cn1", "cn9", "cn11", "cn12", "cn13", "cn16"], ["cn2", "cn17", "cn19"]))
q("products_using", "where is o-ring p172 used", pattern=products(["cn2", "cn16", "cn17"], ["cn1", "cn13"]))
q("products_using", "what products need the conical spring p122", pattern=products(["cn5", "cn8"], ["cn6", "cn7"]))
q("products_using", "p158 shows up in wich valves?", pattern=products(["cn14", "cn15"], ["cn12", "cn13"]))
q("products_using", "which of the valves need the pressing tool",
  pattern=products(["cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"], ["cn1", "cn9", "cn12", "cn18", "cn19"]))
q("products_using", "list the products tht take o-ring p169", pattern=products(["cn11", "cn12"], ["cn13", "cn16"]))

# loose_step (6)
q("loose_step", "what tool for putting the lock nut on, cn9", all=["thread tightening tool"])
q("loose_step", "whats the torque spec when torquing the valve core on cn10", pattern=r"3\s*(-|–|to)\s*5\s*N")
q("loose_step", "cn7 the bit where the sleeve gets pressed into the main seat - which step number is that",
  all=["valve sleeve"], pattern=r"\b5\b")
q("loose_step", "on cn5 when the threaded plug is press fitted, wich tool do i use", all=["pressing tool"])
q("loose_step", "cn3, dropping the spring into the threaded plug hole: what parts do i grab", ids=["p91", "p107"])
q("loose_step", "on cn18 the part where u screw the plug into the valve seat, what part is that", ids=["p146"])

# part_ref (5)
q("part_ref", "what is p165 for", all=["retaining ring"], pattern=r"\bcn9\b")
q("part_ref", "how many p157 does cn10 need", pattern=r"\b(2|two)\b")
q("part_ref", "wat is p181", all=["steel ball"], pattern=r"\bcn10\b")
q("part_ref", "p100 - what part is that and where does it go", all=["conical valve core"], pattern=r"\bcn18\b")
q("part_ref", "where does p164 get installed", all=["conical valve sleeve"], pattern=r"\bcn19\b")

# refuse (8) -- the documents cannot answer; no part ID in the question
q("refuse", "what torque value do we set on the apply torque step of cn1", refuse=True)
q("refuse", "who supplies the springs for cn13", refuse=True)
q("refuse", "whats the unit cost of a cn5", refuse=True)
q("refuse", "what material is the cn2 valve housing made from", refuse=True)
q("refuse", "how many operators do we need to staff the cn9 line", refuse=True)
q("refuse", "cracking pressure of cn3?", refuse=True)
q("refuse", "give me the assembly steps for cn20", refuse=True)
q("refuse", "which grease goes on the o-rings for cn17", refuse=True)

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    out.write_text("".join(json.dumps(r, ensure_ascii=False) + "\n" for r in Q), encoding="utf-8")
    print(len(Q), "questions ->", out)
