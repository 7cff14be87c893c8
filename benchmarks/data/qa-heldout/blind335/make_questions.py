"""Write questions.jsonl for the held-out set blind335 (written blind; see README.md).

Documents: docs/data_connector.txt (connectors cm1-cm19, document order, no times) and docs/prv1.md
(pressure reducing valve prv1, 12 ops with seconds and an After column). Expectations follow what the
documents say, checked against `kb show <ID> --json`.
"""
import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(want, avoid=()):
    """A pattern: every product in want named as a whole word, none in avoid."""
    look = "".join(rf"(?=[\s\S]*\b{p}\b)" for p in want)
    look += "".join(rf"(?![\s\S]*\b{p}\b)" for p in avoid)
    return "^" + look


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# ------------------------------------------------------------------ first_last (6)
q("first_last", "what's the very last thing done on cm13?", all=["withstand voltage"])
q("first_last", "cm14 - which step closes it out?", all=["withstand voltage"])
q("first_last", "How does cm16 start off?", pattern=r"break.?off")
q("first_last", "first job on a cm19?", pattern=r"break.?off")
q("first_last", "When I get a cm2 on my bench what do I do first", all=["install contact"],
  none=["laser", "press-fit"])
q("first_last", "on prv1 which ops can I start right away, with nothing else done before them?",
  all=["seat O-ring", "spring seat", "stem O-ring", "guide bushing"])

# ------------------------------------------------------------------ product_tools (5)
q("product_tools", "what tools do I need to build the prv1 valve?",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "Which tools get used across the whole of cm16?",
  all=["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"])
q("product_tools", "gear needed for cm17?",
  pattern=r"^(?=[\s\S]*go.?no.?go)(?=[\s\S]*test fixture)(?=[\s\S]*DP series)")
q("product_tools", "Tell me all the tools for cm14 please",
  all=["electric screwdriver", "wrench", "withstand voltage fixture"])
q("product_tools", "what equipment is used on cm4, start to finish?",
  all=["press", "continuity tester", "inspection plate"])

# ------------------------------------------------------------------ product_parts (4)
q("product_parts", "Give me every part number that goes into prv1.",
  ids=[f"p{n}" for n in range(201, 213)])
q("product_parts", "which parts does a cm13 connector take? part numbers please",
  ids=["p12", "p56", "p2", "p84"])
q("product_parts", "parts list for cm4", ids=["p37", "p34", "p16", "p4", "p45"])
q("product_parts", "What components end up inside a cm3?", ids=["p35", "p32", "p51", "p44"])

# ------------------------------------------------------------------ before_after (7)
q("before_after", "Before I can put the stem assembly into the body on prv1, what has to be finished?",
  all=["insert valve stem", "guide bushing", "stem O-ring"],
  none=["seat O-ring", "spring seat", "lock nut", "diaphragm"])
q("before_after", "prv1: once the lock nut is tightened, what's the next op?", all=["diaphragm"],
  none=["pre-tighten", "apply torque"])
q("before_after", "What is still left to do on prv1 after the spring assembly goes in?",
  all=["pre-tighten bonnet", "apply torque"], none=["diaphragm", "lock nut", "guide bushing"])
q("before_after", "Does the valve seat press-fit on prv1 have to wait for another op?", yes=True,
  all=["seat O-ring"])
q("before_after", "on cm7, what comes right after the snap-fit?", all=["post-snap"], none=["pre-snap"])
q("before_after", "I just finished the CCD check on cm15. What next?", all=["TPA"])
q("before_after", "what's done just before the template inspection on cm2?", all=["laser marking"],
  none=["press-fit"])

# ------------------------------------------------------------------ times (7)
q("times", "how long does it take to push the stem into the valve core on prv1?",
  pattern=r"\b138\b|\b2\.3\s*min|\b2\s*min\w*\s*(and\s*)?18\b")
q("times", "How many seconds is op 50 on prv1?", pattern=r"\b72\b|\b1\s*min\w*\s*(and\s*)?12\b")
q("times", "total assembly time for one prv1?",
  pattern=r"\b1,?135\b|\b18\s*min\w*\s*(and\s*)?55\b")
q("times", "prv1 - time for tightening the lock nut", pattern=r"\b58\b")
q("times", "How long is pressing the guide bushing in on prv1?", pattern=r"\b102\b|\b1\s*min\w*\s*(and\s*)?42\b")
q("times", "time to fit the O-ring into the seat groove, prv1?", pattern=r"\b124\b|\b2\s*min\w*\s*(and\s*)?4\s*s")
q("times", "If I pre-tighten the prv1 bonnet and then torque it, how long is that altogether?",
  pattern=r"\b145\b|\b2\s*min\w*\s*(and\s*)?25\b")

# ------------------------------------------------------------------ counts (6)
q("counts", "how many ops are there on prv1?", pattern=r"\b12\b|twelve")
q("counts", "cm16 has how many steps", pattern=r"\b28\b")
q("counts", "Number of steps for cm18?", pattern=r"\b22\b")
q("counts", "How many positioning springs go into one cm12?", pattern=r"\b14\b|fourteen")
q("counts", "how many positioning springs does a cm6 use in total?",
  pattern=r"\b4\s+(positioning\s+)?springs|\bfour\b|\b(total|altogether|in all|overall)\b[^.\n]{0,30}\b4\b|^\W*4\b")
q("counts", "How many different tools does prv1 need?", pattern=r"\b4\b|four")

# ------------------------------------------------------------------ products_using (6)
q("products_using", "Which connectors use the M2x16 pan head screws?",
  pattern=products(["cm13", "cm14"], ["cm1", "cm12"]))
q("products_using", "what products need the foolproof positioning post?",
  pattern=products(["cm7", "cm10", "cm11"], ["cm6", "cm12", "cm13"]))
q("products_using", "Where do we use the electric screwdriver?",
  pattern=products(["cm1", "cm13", "cm14"], ["prv1"]))
q("products_using", "which products are made with a hand press?",
  pattern=products(["cm9", "cm16", "cm18", "cm19"], ["cm4", "cm8", "prv1"]))
q("products_using", "inspection plate p63 - which connectors is it used on?",
  pattern=products(["cm8", "cm9"], ["cm2", "cm3", "cm5"]))
q("products_using", "Is the thread tightening tool used on anything besides prv1?",
  yes=False, pattern=r"^(?![\s\S]*\bcm\d+\b)")

# ------------------------------------------------------------------ loose_step (6)
q("loose_step", "what tool for the bit where the bushing gets pressed into the body on prv1?",
  all=["pressing tool"])
q("loose_step", "which op number is the one where the O-ring goes on the valve stem (prv1)?",
  pattern=r"\b80\b|\bstep\s*8\b")
q("loose_step", "cm19, the wire twisting step - what exactly do I do?", pattern=r"\b180\b")
q("loose_step", "On cm18, when checking the gap with the 1.6 mm feeler gauge, what's the allowed range?",
  pattern=r"0\.5\s*(-|–|to)\s*1\.5")
q("loose_step", "what temperature is the heat shrink gear set to on cm19?", pattern=r"\b290\b")
q("loose_step", "how am I supposed to do the air blow on cm7?", pattern=r"\bdown")

# ------------------------------------------------------------------ part_ref (5)
q("part_ref", "what is p17 for?", all=["screw"], pattern=r"\bcm1\b")
q("part_ref", "how many of p28 go into a cm15?", pattern=r"\b3\b|three")
q("part_ref", "What's p83?", all=["oil"])
q("part_ref", "where does p211 go?", all=["bushing"])
q("part_ref", "cm14 - how many p72 do I fit?", all=["guide pin"], pattern=r"\b2\b|two")

# ------------------------------------------------------------------ refuse (8)
q("refuse", "How long does the laser marking take on cm17?", refuse=True)
q("refuse", "what's the total cycle time for a cm16?", refuse=True)
q("refuse", "How many seconds for the snap-fit on cm6?", refuse=True)
q("refuse", "What torque value do I tighten the prv1 bonnet to?", refuse=True)
q("refuse", "what voltage is the withstand voltage test on cm13 run at?", refuse=True)
q("refuse", "What is the prv1 diaphragm made of?", refuse=True)
q("refuse", "What air pressure should the gun be at for the cm7 air blow?", refuse=True)
q("refuse", "how much does a prv1 valve body cost?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
