"""Write questions.jsonl for held-out set blind206 (written blind; expectations from the documents and `kb show`)."""
import json
from pathlib import Path


def prods(yes, universe=None):
    """Whole-word product pattern: every product in `yes` named, no other cmN / prv1 named."""
    pos = "".join(rf"(?=.*\b{p}\b)" for p in yes)
    cms = [p[2:] for p in yes if p.startswith("cm")]
    neg_cm = r"(?!.*\bcm(?!(?:%s)\b)\d+\b)" % "|".join(cms) if cms else r"(?!.*\bcm\d+\b)"
    neg_prv = "" if "prv1" in yes else r"(?!.*\bprv1\b)"
    return r"(?s)^" + pos + neg_cm + neg_prv


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6) -- connectors in document order; prv1 has four starts and three ends, so not asked
q("first_last", "what's the very first thing done on connector cm16?", pattern=r"break(ing)?[- ]?off")
q("first_last", "cm13 - which operation closes out the process?", all=["withstand voltage"])
q("first_last", "On cm19, where does the routing start?", all=["carrier tape"])
q("first_last", "Final operation listed for the cm14 connector?", all=["withstand voltage"])
q("first_last", "What do operators begin with when building cm1?", all=["socket part"])
q("first_last", "For cm3, what's the last step before it leaves the bench?", all=["air blow"])

# product_tools (5)
q("product_tools", "Which tools do I have to put at the station to build the whole prv1 valve?",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "List the tools and equipment cm17 needs.",
  all=["go/no-go gauge", "test fixture", "DP series"])
q("product_tools", "what tooling/equipment shows up in the cm13 process?",
  all=["electric screwdriver", "withstand voltage fixture"])
q("product_tools", "Give me every tool used on cm16 - hammers, irons, testers, all of it.",
  all=["hand press", "rubber hammer", "soldering iron", "continuity tester"])
q("product_tools", "cm18: which gauges, presses and testers are involved?",
  all=["feeler gauge", "pneumatic press", "hand press", "continuity tester"])

# product_parts (4)
q("product_parts", "Which part numbers make up the prv1 pressure reducing valve?",
  ids=["p201", "p202", "p203", "p204", "p205", "p206", "p207", "p208", "p209", "p210", "p211", "p212"])
q("product_parts", "For cm3, which parts actually go into the connector? Leave the inspection plate out.",
  ids=["p35", "p32", "p44", "p51"])
q("product_parts", "All part numbers that appear in the cm6 process, tooling included?",
  ids=["p27", "p47", "p58", "p76"])
q("product_parts", "Every part number mentioned for cm12, including the check tooling, please.",
  ids=["p26", "p50", "p42", "p73"])

# before_after (7)
q("before_after", "On prv1, what has to be finished immediately before op 50 (install spring assembly) can start?",
  all=["diaphragm", "spring seat"], none=["Pre-tighten", "Apply torque", "Press-fit valve seat"])
q("before_after", "Once the spring assembly is in on prv1, which operations follow directly?",
  all=["Pre-tighten bonnet", "Apply torque"], none=["Press-fit valve seat", "Install seat O-ring"])
q("before_after", "Does the stem O-ring have to be fitted before the diaphragm goes in on prv1?", yes=True)
q("before_after", "Is press-fitting the valve seat a prerequisite for applying torque to the bonnet on prv1?", yes=False)
q("before_after", "What all has to be done, directly or further back, before the lock nut can be tightened on prv1?",
  all=["Install stem assembly", "Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"],
  none=["Install seat O-ring", "Install spring seat", "Pre-tighten"])
q("before_after", "In the cm15 instructions, which step comes right after the CCD check?", all=["TPA"])
q("before_after", "cm14: what's the step just ahead of the snap-fit?", all=["socket part"], none=["guide pin"])

# times (7) -- prv1 only (the connectors state no times)
q("times", "How many seconds does op 90 on prv1 take?", pattern=r"\b138\b")
q("times", "how long is the step where the bonnet gets torqued to spec on the valve?", pattern=r"\b78\b")
q("times", "What's the total assembly time for prv1, all operations added up?",
  pattern=r"\b1,?135\b|\b18\.9\d*\s*min|\b18 min(ute)?s? (and )?55")
q("times", "Time for pressing the guide bushing into the body?", pattern=r"\b102\b")
q("times", "If I add up both O-ring fitting steps on prv1, how much time is that?", pattern=r"\b226\b")
q("times", "Which prv1 operation takes the longest, and how long?", all=["stem assembly"], pattern=r"\b147\b")
q("times", "prv1 op 40 duration?", pattern=r"\b94\b")

# counts (6)
q("counts", "How many operations are in the prv1 work instruction?", pattern=r"\b12\b|\btwelve\b")
q("counts", "Number of steps in the cm16 process?", pattern=r"\b28\b")
q("counts", "how many steps does cm19 have in total", pattern=r"\b23\b")
q("counts", "How many distinct tools does the prv1 valve need?", pattern=r"\b4\b|\bfour\b")
q("counts", "How many positioning springs get installed on cm12?", pattern=r"\b14\b|\bfourteen\b")
q("counts", "cm15 - how many positioning claws go onto the pickup rod?", pattern=r"\b3\b|\bthree\b")

# products_using (6)
q("products_using", "Which connectors are built with an electric screwdriver?", pattern=prods(["cm1", "cm13", "cm14"]))
q("products_using", "Which products use part p44?", pattern=prods(["cm1", "cm2", "cm3"]))
q("products_using", "Where is the foolproof base p67 used?", pattern=prods(["cm7", "cm10", "cm11"]))
q("products_using", "Which products need inspection plate p63?", pattern=prods(["cm8", "cm9"]))
q("products_using", "Which connectors need a hand press at some point?", pattern=prods(["cm9", "cm16", "cm18", "cm19"]))
q("products_using", "Which product uses the pressing tool?", pattern=prods(["prv1"]))

# loose_step (6)
q("loose_step", "On the valve, what's the part number of the O-ring that goes on the stem?", all=["p208"])
q("loose_step", "cm14 - in the oil dip, which oil part number is used?", all=["p83"])
q("loose_step", "When they twist the wire on cm19, how far is the barb turned?", pattern=r"\b180\b")
q("loose_step", "What temperature do we tin the stripped wires at for cm16?", pattern=r"\b420\b")
q("loose_step", "The heat shrinking on cm19 - what temperature is the machine set to?", pattern=r"\b290\b")
q("loose_step", "For the final blow-off on cm7, which way should the air gun point?", all=["down"])

# part_ref (5)
q("part_ref", "what is p17 for", all=["screw"])
q("part_ref", "How many of part p26 are fitted?", pattern=r"\b14\b|\bfourteen\b")
q("part_ref", "What is p212?", all=["lock nut"])
q("part_ref", "p85 - what's that and where is it used?", all=["CCD", "cm15"])
q("part_ref", "how many p27 springs go into one cm6 in total?", pattern=r"\b4\b|\bfour\b")

# refuse (8) -- no answer in the documents; no part ID in the question
q("refuse", "How long does the laser marking on cm4 take?", refuse=True)
q("refuse", "What's the total cycle time for the cm16 connector?", refuse=True)
q("refuse", "What torque value is specified for the bonnet in the apply torque step on prv1?", refuse=True)
q("refuse", "What does the bonnet for prv1 cost per piece?", refuse=True)
q("refuse", "What is the first step for connector cm20?", refuse=True)
q("refuse", "What air pressure is used for the high-pressure air blow on cm3?", refuse=True)
q("refuse", "What tightening torque do the pan head screws on cm13 get?", refuse=True)
q("refuse", "How many seconds does the press-fit on cm8 take?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
with open(out, "w", encoding="utf-8") as fh:
    for row in Q:
        fh.write(json.dumps(row, ensure_ascii=False) + "\n")
print(len(Q), "questions ->", out)
