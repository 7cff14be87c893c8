"""Write questions.jsonl of the blind437 held-out set (run from this folder).

    python make_questions.py

The only document is the paper's docs/data_valve.txt (19 valves, cn1-cn19), copied unchanged. It states no
times and no predecessors: the knowledge base keeps the steps in document order (a chain 1 -> 2 -> ...),
so time questions are refusals and before/after questions are in document-order terms.
Expectations follow what `kb show <ID> --json` prints for the products asked about.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

ALL_PRODUCTS = [f"cn{i}" for i in range(1, 20)]


def products(required, forbid_others=True):
    """A regex: every required product named as a whole word; with forbid_others, no other cn product named."""
    parts = [rf"(?=[\s\S]*\b{p}\b)" for p in required]
    if forbid_others:
        parts += [rf"(?![\s\S]*\b{p}\b)" for p in ALL_PRODUCTS if p not in required]
    return "^" + "".join(parts)


def number(n, word):
    return rf"\b({n}|{word})\b"


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# ---------------------------------------------------------------- first_last (6)
q("first_last", "I'm putting a cn9 relief valve back together after a seal job. What's the very last operation?",
  all=["lock nut"], none=["Install O-ring"])
q("first_last", "Got the cn3 check valve stripped right down on the bench. Where does reassembly start?",
  all=["steel ball"], none=["Apply torque", "Install O-ring"])
q("first_last", "cn10 relief valve, nearly done on site - what's the finishing step?",
  all=["set screw"], none=["Install O-ring"])
q("first_last", "Rebuilding a cn7. Which job closes out the assembly?",
  all=["valve sleeve"], none=["Install O-ring"])
q("first_last", "For the small cn14 check valve, what do you do first?",
  all=["Install spring"], none=["Install pin", "steel ball"])
q("first_last", "Customer's cn18 came back for a reseal. Once everything's in, what is the final operation?",
  all=["Apply torque"], none=["O-ring"])

# ---------------------------------------------------------------- product_tools (5)
q("product_tools", "Packing my kit for a cn1 check valve rebuild - which tools does the whole job need?",
  all=["O-ring tool", "general tool", "thread tightening tool", "O-ring installation tool"],
  none=["pressing tool"])
q("product_tools", "What tooling do I bring to assemble cn12 from start to finish?",
  all=["O-ring tool", "general tool", "thread tool"],
  none=["thread tightening", "pressing tool", "O-ring installation tool"])
q("product_tools", "List every tool used across the cn7 process, please.",
  all=["O-ring installation tool", "general tool", "pressing tool"],
  none=["thread tightening tool", "O-ring tool", "thread tool"])
q("product_tools", "I have to build a cn10 relief valve in the field. Which tools will I need overall?",
  all=["O-ring installation tool", "pressing tool", "general tool", "thread tightening tool"],
  none=["O-ring tool"])
q("product_tools", "cn14: what tools are called for in its assembly?",
  all=["general tool", "pressing tool"],
  none=["thread tightening tool", "O-ring", "thread tool"])

# ---------------------------------------------------------------- product_parts (4)
q("product_parts", "Ordering a rebuild kit for cn3 - give me every part number that goes into it.",
  ids=["p105", "p103", "p91", "p107", "p11"])
q("product_parts", "Which parts make up the cn9 relief valve? I need the full list with numbers.",
  ids=["p173", "p99", "p175", "p135", "p171", "p165", "p137", "p136", "p96", "p97"],
  all=["HT-01-024-B"])
q("product_parts", "What parts do I need on hand to put a cn18 together?",
  ids=["p94", "p148", "p92", "p95", "p100", "p146"])
q("product_parts", "Bill of materials for the cn19 check valve, part numbers only is fine.",
  ids=["p174", "p126", "p180", "p163", "p173", "p164"])

# ---------------------------------------------------------------- before_after (7)
q("before_after", "On cn1, once the spring is sitting inside the housing, what do I do next?",
  all=["Install plug"], none=["Apply torque", "Pre-tighten"])
q("before_after", "cn10 again: I'm about to slide the adjusting pin over the connecting rod. What's the step just before that?",
  all=["Apply torque"], none=["Install pin", "Component assembly"])
q("before_after", "Before the pin can be pressed into the valve body on cn14, which steps have to be finished?",
  all=["Install spring", "Install steel ball", "Install valve body"])
q("before_after", "With the retaining ring fitted on cn9, which operations are still left to do after it?",
  all=["Install spring", "Install valve seat", "Component assembly", "Install adjusting screw",
       "Install adjusting screw seat", "Install lock nut"],
  none=["Install O-ring"])
q("before_after", "What all has to be done on cn18 before I apply the torque?",
  all=["Install O-ring", "Install conical valve core", "Install plug"])
q("before_after", "On a cn13, does the spring go in before the plug is installed?", yes=True)
q("before_after", "cn8: do I fit the threaded plug before the conical spring goes in?", yes=False)

# ---------------------------------------------------------------- times (7): no times in the document
q("times", "How long should the torque step take on a cn1?", refuse=True)
q("times", "What's the total build time for one cn10 relief valve?", refuse=True)
q("times", "Roughly how many seconds is step 3 on cn7?", refuse=True)
q("times", "On cn5, how long does pressing the threaded plug into place take?", refuse=True)
q("times", "End to end, how many minutes does a cn18 take to assemble?", refuse=True)
q("times", "cn13 - how much time is allowed for pushing the last O-ring into its groove?", refuse=True)
q("times", "For cn9, what's the standard time for fitting the retaining ring?", refuse=True)

# ---------------------------------------------------------------- counts (6)
q("counts", "How many steps are there in the cn10 relief valve procedure?", pattern=number(12, "twelve"))
q("counts", "Counting them all, how many operations does cn16 have?", pattern=number(8, "eight"))
q("counts", "When I reach the end of cn10, how many set screws go into the plug?", pattern=number(2, "two"))
q("counts", "How many O-rings does a cn18 take in total?", pattern=number(3, "three"))
q("counts", "How many different tools do I need for cn14?", pattern=number(2, "two"))
q("counts", "cn7 - how many distinct tools are used over the whole assembly?", pattern=number(3, "three"))

# ---------------------------------------------------------------- products_using (6)
q("products_using", "Our pressing tool is out for repair. Which valves can't be built without it?",
  pattern=products(["cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"]))
q("products_using", "Which product calls for the plain 'thread tool' rather than the thread tightening tool?",
  pattern=products(["cn12"]))
q("products_using", "We're short on O-ring p175. Which valves use it?",
  pattern=products(["cn1", "cn9", "cn11", "cn12", "cn13", "cn16"]))
q("products_using", "Which assemblies take the p172 O-ring?",
  pattern=products(["cn2", "cn16", "cn17"]))
q("products_using", "p173 shows up on a pick list - which valves is it for?",
  pattern=products(["cn9", "cn19"]))
q("products_using", "Where is the conical spring p122 used? Which products?",
  pattern=products(["cn5", "cn8"]))

# ---------------------------------------------------------------- loose_step (6)
q("loose_step", "On cn5, for the bit where the threaded plug gets pressed home, what tool do I use?",
  all=["pressing tool"], none=["general tool"])
q("loose_step", "cn10: what step number is it where the two set screws go into the sides of the plug?",
  pattern=r"\b12\b")
q("loose_step", "On cn1, when the final O-ring gets pushed into the housing groove, which tool is that done with?",
  all=["O-ring installation tool"], none=["O-ring tool"])
q("loose_step", "For cn3, the step where the whole sub-assembly is turned into the valve seat - which tool is used?",
  all=["general tool"], none=["thread tightening tool", "pressing tool"])
q("loose_step", "cn18, the part where the conical core goes into the seat: which parts are involved?",
  ids=["p100", "p148"])
q("loose_step", "On cn10 where the little steel ball gets pressed into the spring seat's side hole - which step is that, and with what tool?",
  pattern=r"\b3\b", all=["pressing tool"])

# ---------------------------------------------------------------- part_ref (5)
q("part_ref", "What is p165 and where does it go?", all=["retaining ring"], pattern=r"\bcn9\b")
q("part_ref", "How many of part p157 do I need per cn10?", pattern=number(2, "two"))
q("part_ref", "I found a loose p144 in the parts bin - what is it?", all=["connecting rod"], pattern=r"\bcn10\b")
q("part_ref", "What's p11 used for?", all=["O-ring"], none=["plug"], pattern=r"\bcn3\b")
q("part_ref", "Part p161 - what kind of part is it and which valves use it?",
  all=["spring"], pattern=products(["cn14", "cn15"]))

# ---------------------------------------------------------------- refuse (8): the document cannot answer these
q("refuse", "What torque value should the cn1 housing be tightened to?", refuse=True)
q("refuse", "Who supplies the valve housing used on cn13?", refuse=True)
q("refuse", "What cracking pressure is the cn9 relief valve set to?", refuse=True)
q("refuse", "After rebuilding a cn18, what pressure do I leak test it at?", refuse=True)
q("refuse", "How many operators does the cn17 line need?", refuse=True)
q("refuse", "Which grease should I put on the O-rings when assembling cn2?", refuse=True)
q("refuse", "What's the first step for check valve cn20?", refuse=True)
q("refuse", "What does a finished cn7 cost to build?", refuse=True)


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    print(f"{len(Q)} questions")
