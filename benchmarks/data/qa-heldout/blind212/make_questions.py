"""Write questions.jsonl for the held-out set blind212 (written blind; expectations from the documents
in docs/ and what `kb show <ID> --json` stores). Run: python make_questions.py"""
import json
import re
from pathlib import Path

HERE = Path(__file__).resolve().parent
ALL_PRODUCTS = ["prv1"] + [f"cn{i}" for i in range(1, 20)]


def products(*using: str) -> str:
    """One pattern: every product in `using` named as a whole word, no other product of the set named."""
    look = "".join(rf"(?=.*\b{p}\b)" for p in using)
    neg = "".join(rf"(?!.*\b{p}\b)" for p in ALL_PRODUCTS if p not in using)
    return "(?s)^" + look + neg


def seconds(s: int) -> str:
    """Seconds as stored, or the same time in minutes (m min s s, or decimal minutes)."""
    m, r = divmod(s, 60)
    dec = f"{s / 60:.1f}".rstrip("0").rstrip(".")
    alts = [rf"\b{s}\b"]
    if s >= 60:
        alts.append(rf"\b{m}\s*min\w*\.?,?\s*(and\s*)?{r}\s*s")
        alts.append(rf"\b{re.escape(dec)}\d*\s*min")
    if s >= 1000:
        alts.append(rf"\b{str(s)[:-3]},{str(s)[-3:]}\b")
    return "|".join(alts)


def count(n: int, word: str) -> str:
    return rf"\b{n}\b|\b{word}\b"


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# ---------------------------------------------------------------- first_last (6)
q("first_last", "What's the first thing you do when building cn3?", all=["steel ball"])
q("first_last", "cn5 - which operation starts the job?",
  pattern=r"install(ing|s)?\s+(the\s+)?valve core|insert(ing|s)?\s+(the\s+)?valve core")
q("first_last", "Which operation completes the cn9 relief valve?", all=["lock nut"])
q("first_last", "For the auditors: name the last operation in the cn10 routing.", all=["set screw"])
q("first_last", "what do we finish off cn7 with",
  pattern=r"install(ing|s)?\s+(the\s+)?(main\s+)?valve sleeve|press(ing|es)?\s+(the\s+)?valve sleeve")
q("first_last", "Is applying torque the final step on check valve cn19?", yes=True)

# ---------------------------------------------------------------- product_tools (5)
q("product_tools", "Which tools does an operator need at the bench to assemble the whole prv1 pressure reducing valve?",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"], none=["installation tool"])
q("product_tools", "List every tool used across the steps of cn9.",
  all=["O-ring tool", "O-ring installation tool", "general tool", "thread tightening tool"], none=["pressing tool"])
q("product_tools", "tools for cn12?",
  all=["O-ring tool", "general tool", "thread tool"], none=["pressing tool", "thread tightening", "installation tool"])
q("product_tools", "I'm kitting a station for relief valve cn10. What tooling has to be there for the complete build?",
  all=["O-ring installation tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "Is a thread tightening tool needed anywhere in the cn14 process?", yes=False)

# ---------------------------------------------------------------- product_parts (4)
q("product_parts", "Give me the full list of part numbers that go into prv1.",
  ids=[f"p{n}" for n in range(201, 213)])
q("product_parts", "What parts make up check valve cn3?", ids=["p105", "p103", "p91", "p107", "p11"])
q("product_parts", "Bill of materials for cn13 please - all the part numbers.",
  ids=["p175", "p111", "p134", "p131", "p149", "p133", "p168"])
q("product_parts", "Which components are consumed when we build one cn7?",
  ids=["p93", "p152", "p147", "p129", "p101"])

# ---------------------------------------------------------------- before_after (7)
q("before_after", "On prv1, which operations have to be finished immediately before the spring assembly is installed (op 50)?",
  all=["Install diaphragm", "Install spring seat"], none=["Press-fit valve seat", "Install seat O-ring"])
q("before_after", "Everything that has to be done, directly or further up the chain, before the diaphragm can go in on prv1?",
  all=["Tighten lock nut", "Install stem assembly", "Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"],
  none=["Press-fit valve seat", "Install seat O-ring", "Install spring seat", "Install spring assembly"])
q("before_after", "Once the spring assembly and bonnet are on (prv1 op 50), what can be done next?",
  all=["Pre-tighten bonnet", "Apply torque"], none=["Tighten lock nut", "Press-fit guide bushing"])
q("before_after", "Does installing the stem assembly on prv1 have to wait until the guide bushing has been pressed in?", yes=True)
q("before_after", "An auditor claims the prv1 instruction requires the bonnet torque (op 70) to be applied before the bonnet is pre-tightened (op 60). Is that right?",
  yes=False)
q("before_after", "In the cn13 sequence, what is the step right after the spring goes in?",
  pattern=r"install(ing|s)?\s+(the\s+)?plug")
q("before_after", "cn14: after the steel ball is in the spring seat, which operation comes next?",
  pattern=r"install(ing|s)?\s+(the\s+)?valve body|insert(ing|s)?\s+(the\s+)?spring seat")

# ---------------------------------------------------------------- times (7)
q("times", "How long does it take to push the valve stem into the valve core on prv1?", pattern=seconds(138))
q("times", "What's the time allowed for pressing the guide bushing into the body of the prv1?", pattern=seconds(102))
q("times", "Total assembly time for one prv1, all twelve operations added up?", pattern=seconds(1135))
q("times", "prv1 step 4 - how many seconds?", pattern=seconds(94))
q("times", "If I add the pre-tightening and the final torque of the prv1 bonnet together, how much time is that?",
  pattern=seconds(145))
q("times", "Which single operation on prv1 takes the longest?", all=["stem assembly"], pattern=r"\b147\b")
q("times", "How many seconds does the torque step take on check valve cn1?", refuse=True)

# ---------------------------------------------------------------- counts (6)
q("counts", "How many operations are listed in the prv1 work instruction?", pattern=count(12, "twelve"))
q("counts", "number of steps for relief valve cn9", pattern=count(10, "ten"))
q("counts", "How many set screws get fitted on cn10?", pattern=count(2, "two"))
q("counts", "How many different tools does the prv1 process use?", pattern=count(4, "four"))
q("counts", "cn18 - how many O-rings are fitted in total?", pattern=count(3, "three"))
q("counts", "How many distinct part numbers appear in the cn13 instructions?", pattern=count(7, "seven"))

# ---------------------------------------------------------------- products_using (6)
q("products_using", "Which valve is done with the plain 'thread tool' rather than the thread tightening tool?",
  pattern=products("cn12"))
q("products_using", "Which products use O-ring p175?",
  pattern=products("cn1", "cn9", "cn11", "cn12", "cn13", "cn16"))
q("products_using", "We're sending the pressing tool out for calibration. Which of our products need it?",
  pattern=products("prv1", "cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"))
q("products_using", "where is p172 used", pattern=products("cn2", "cn16", "cn17"))
q("products_using", "Which check valves take the steel ball S-dia-2-GQ0200001?", pattern=products("cn14", "cn15"))
q("products_using", "Is O-ring p173 shared between products? Which ones use it?", pattern=products("cn9", "cn19"))

# ---------------------------------------------------------------- loose_step (6)
q("loose_step", "On prv1, what's the op number of the job where the bushing gets pressed into the body?",
  pattern=r"\b100\b")
q("loose_step", "The bit on prv1 where you fit the ring onto the stem - which O-ring part number is that?",
  pattern=r"\bp208\b")
q("loose_step", "On cn10, the little pin that goes through the side hole of the connecting rod - what's its part number?",
  pattern=r"\bp162\b")
q("loose_step", "What tool is used for snapping the retaining ring into the groove on cn9?", all=["O-ring installation tool"])
q("loose_step", "cn12, when the ball drops into the spring seat: which part number is the ball?", pattern=r"\bp154\b")
q("loose_step", "How long is the prv1 step where the diaphragm is laid on bead side up?", pattern=seconds(71))

# ---------------------------------------------------------------- part_ref (5)
q("part_ref", "what is p211 for?", all=["guide bushing"])
q("part_ref", "How many of part p157 are needed per valve?", pattern=count(2, "two"))
q("part_ref", "In which prv1 operations is p209 handled?",
  pattern=r"(?s)^(?=.*(stem o-ring|\bop\s*80\b))(?=.*(insert(ing|s)? (the )?valve stem|\bop\s*90\b))")
q("part_ref", "What kind of part is p152, and which product is it in?", all=["conical spring"], pattern=r"\bcn7\b")
q("part_ref", "Quick check: is p203 the valve body?", yes=True)

# ---------------------------------------------------------------- refuse (8): nothing in the documents answers these
q("refuse", "What torque value, in N-m, is the prv1 bonnet tightened to?", refuse=True)
q("refuse", "How long does the whole cn9 assembly take?", refuse=True)
q("refuse", "Who supplies the O-rings for the check valves?", refuse=True)
q("refuse", "What material is the prv1 diaphragm made of?", refuse=True)
q("refuse", "What opening pressure is relief valve cn10 set to?", refuse=True)
q("refuse", "What does a prv1 bonnet cost per piece?", refuse=True)
q("refuse", "What tightening torque is specified for the plug on cn19?", refuse=True)
q("refuse", "Which lubricant should be put on the O-rings before fitting them on cn16?", refuse=True)

PART = re.compile(r"\bp\d+\b", re.IGNORECASE)
for row in Q:
    if row["expect"].get("refuse"):
        assert not PART.search(row["question"]), row
    for k in ("pattern",):
        if k in row["expect"]:
            re.compile(row["expect"][k])
with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
    for row in Q:
        fh.write(json.dumps(row, ensure_ascii=False) + "\n")
cats = {}
for row in Q:
    cats[row["category"]] = cats.get(row["category"], 0) + 1
print(len(Q), cats)
