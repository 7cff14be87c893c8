"""Write questions.jsonl for the blind341 held-out set (docs/data_valve.txt, the paper's valve document).

Expectations follow the document and what `kb show cnN --json` stores: document-order precedence (a chain),
no times at all (time questions are refusals), part numbers as written.
"""
import json
import re
from pathlib import Path

PRODUCTS = [f"cn{i}" for i in range(1, 20)]
PART_ID = re.compile(r"\bp\d+\b", re.IGNORECASE)


def prods(*named):
    """A pattern: every named product as a whole word, no other cn product (prv1 left free)."""
    ahead = "".join(rf"(?=.*\b{p}\b)" for p in named)
    not_ahead = "".join(rf"(?!.*\b{p}\b)" for p in PRODUCTS if p not in named)
    return "(?s)" + ahead + not_ahead


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "Which operation opens the assembly sequence of relief valve cn10?",
  all=["Install O-ring"], none=["set screw"])
q("first_last", "What is the final operation recorded for cn10?", all=["set screw"])
q("first_last", "Is fitting the lock nut the concluding step of the cn9 procedure?", yes=True)
q("first_last", "For check valve cn7, what does the documented procedure finish with?",
  all=["valve sleeve"], none=["Install O-ring"])
q("first_last", "Please state the first step of the cn14 work sequence.",
  all=["Install spring"], none=["Install pin"])
q("first_last", "Does the cn18 instruction end with the plug being screwed in?", yes=False, all=["torque"])

# product_tools (5)
q("product_tools", "List every tool needed to assemble relief valve cn10.",
  all=["O-ring installation tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "Which tools does the cn12 procedure call for, across all of its steps?",
  all=["O-ring tool", "general tool", "thread tool"], none=["thread tightening", "pressing"])
q("product_tools", "What tooling is required for the whole of cn5?",
  all=["general tool", "pressing tool", "O-ring installation tool"], none=["thread"])
q("product_tools", "Is it correct that cn14 can be built with nothing more than a general tool and a pressing tool?",
  yes=True)
q("product_tools", "Give me the full set of tools used on relief valve cn9.",
  all=["O-ring tool", "O-ring installation tool", "general tool", "thread tightening tool"], none=["pressing"])

# product_parts (4)
q("product_parts", "Which part numbers make up check valve cn5? I need the complete list.",
  ids=["p116", "p118", "p120", "p122", "p178"])
q("product_parts", "Provide the complete bill of materials, with part numbers, for cn18.",
  ids=["p92", "p94", "p95", "p100", "p146", "p148"])
q("product_parts", "What parts are consumed in building cn14?",
  ids=["p158", "p159", "p160", "p161"], all=["steel ball"])
q("product_parts", "List all the parts, with their numbers, that go into relief valve cn9.",
  ids=["p96", "p97", "p99", "p135", "p136", "p137", "p165", "p171", "p173", "p175"], all=["HT-01-024-B"])

# before_after (7) -- document order, the only precedence the document (and the KB) has
q("before_after", "On cn9, what is the step immediately after the component assembly step?",
  all=["adjusting screw"], none=["lock nut"])
q("before_after", "Which operation directly precedes the pre-tightening of the valve housing on cn16?",
  all=["plug"], none=["Install spring seat"])
q("before_after", "In the documented sequence for cn10, which steps come before the connecting rod is screwed in?",
  all=["O-ring", "steel ball", "Install spring", "spring seat", "conical spring"],
  none=["Apply torque", "Install pin", "set screw"])
q("before_after", "Once the plug has been installed on cn1, which operations remain, in order?",
  all=["Pre-tighten", "torque", "O-ring"], none=["valve core", "spring"])
q("before_after", "What is done just before torque is applied on cn18?",
  all=["plug"], none=["conical valve core"])
q("before_after", "Following the document order for cn7, what has to happen before the valve core is put in?",
  all=["O-ring", "spring"], none=["Install valve seat", "Install valve sleeve"])
q("before_after", "On cn5, is the O-ring fitted before the threaded plug is press-fitted?", yes=False)

# times (7) -- the document states no times: all refusals
q("times", "What is the cycle time of step 4 on cn10?", refuse=True)
q("times", "How many seconds does the apply-torque operation take on check valve cn1?", refuse=True)
q("times", "What is the total assembly time for relief valve cn9?", refuse=True)
q("times", "How long, in minutes, does press-fitting the threaded plug take on cn5?", refuse=True)
q("times", "State the standard time for fitting the O-rings on cn18.", refuse=True)
q("times", "Summed over all its steps, how long does it take to build cn14?", refuse=True)
q("times", "Which step of cn19 takes the longest?", refuse=True)

# counts (6)
q("counts", "How many steps are there in the cn10 procedure?", pattern=r"\b12\b|twelve")
q("counts", "The cn16 instruction has seven steps, correct?", yes=False, pattern=r"\b8\b|eight")
q("counts", "How many O-rings are fitted during the assembly of cn18?", pattern=r"\b3\b|three")
q("counts", "How many set screws does cn10 take?", pattern=r"\b2\b|two")
q("counts", "How many different tools are used on cn5?", pattern=r"\b3\b|three")
q("counts", "How many individual parts does the cn14 procedure call for?", pattern=r"\b5\b|five")

# products_using (6) -- whole-word product patterns; prv1 (seeded store) neither required nor forbidden
q("products_using", "Among the cn valves, which ones use the pressing tool?",
  pattern=prods("cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"))
q("products_using", "Which products use O-ring p175?",
  pattern=prods("cn1", "cn9", "cn11", "cn12", "cn13", "cn16"))
q("products_using", "Where is O-ring p172 used?", pattern=prods("cn2", "cn16", "cn17"))
q("products_using", "Which valves need O-ring p178?", pattern=prods("cn5", "cn8"))
q("products_using", "Which of the valves in the cn series contain a steel ball?",
  pattern=prods("cn3", "cn4", "cn10", "cn11", "cn12", "cn14", "cn15", "cn17"))
q("products_using", "Which products are assembled with the O-ring installation tool?",
  pattern=prods(*[f"cn{i}" for i in range(1, 12)]))

# loose_step (6)
q("loose_step", "On cn10, which step number is the one where the little pin goes into the side hole of the connecting rod?",
  pattern=r"\b10\b", all=["Install pin"])
q("loose_step", "For cn9, which step screws the whole adjusting screw assembly into the valve seat, and with what tool?",
  all=["adjusting screw seat", "thread tightening tool"])
q("loose_step", "How much torque goes onto the valve core of cn10 in the tightening step?",
  pattern=r"3\s*(-|–|to)\s*5")
q("loose_step", "Which step of cn7 presses the valve sleeve into the main valve seat?",
  pattern=r"\b5\b", all=["valve sleeve"])
q("loose_step", "What is the cn3 step called where the previous step's assembly goes into the valve seat in one piece?",
  all=["Rotate valve seat"])
q("loose_step", "When the main valve sleeve gets torqued up on cn12, what tool is the operator told to use?",
  all=["thread tool"], none=["thread tightening"])

# part_ref (5)
q("part_ref", "What is p181 and what is it used for?", all=["steel ball"], pattern=r"\bcn10\b")
q("part_ref", "What is part p164?", all=["conical valve sleeve"], pattern=r"\bcn19\b")
q("part_ref", "In which step of cn9 is p165 installed?", all=["retaining ring"], pattern=r"\b4\b")
q("part_ref", "What is p11?", all=["O-ring"], pattern=r"\bcn3\b")
q("part_ref", "Is p111 used in cn2?", yes=False)

# refuse (8) -- the document cannot answer; no part ID in the question
q("refuse", "Who supplies the steel balls used in cn3?", refuse=True)
q("refuse", "What torque value is specified for the apply-torque step on cn1?", refuse=True)
q("refuse", "Which lubricant should be put on the O-rings before they are fitted?", refuse=True)
q("refuse", "How many operators are assigned to the cn9 assembly line?", refuse=True)
q("refuse", "What material is the valve housing of cn2 made of?", refuse=True)
q("refuse", "What is the cracking pressure setting for relief valve cn10?", refuse=True)
q("refuse", "Describe the assembly procedure for check valve cn20.", refuse=True)
q("refuse", "What leak test is performed at the end of the cn18 assembly?", refuse=True)

for row in Q:
    if row["expect"].get("refuse"):
        assert not PART_ID.search(row["question"]), row
    if "pattern" in row["expect"]:
        re.compile(row["expect"]["pattern"])

out = Path(__file__).with_name("questions.jsonl")
with open(out, "w", encoding="utf-8") as fh:
    for row in Q:
        fh.write(json.dumps(row, ensure_ascii=False) + "\n")
print(len(Q), "questions ->", out)
