"""Write questions.jsonl for the held-out set blind224 (docs: prv1.md, data_connector.txt, copied unchanged).

Expectations follow the documents and what `kb show <ID> --json` stores (times in seconds; the connectors
have no times and no After column, the KB chains their steps in document order).
"""
import json
from pathlib import Path

PRODUCTS = ["prv1"] + [f"cm{i}" for i in range(1, 20)]


def products(*want):
    """Pattern: every product in `want` named as a whole word, no other product of the set named."""
    have = "".join(rf"(?=.*\b{p}\b)" for p in want)
    others = "".join(rf"(?!.*\b{p}\b)" for p in PRODUCTS if p not in want)
    return {"pattern": "(?s)^" + others + have}


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "On cm16, what do you do first?", all=["break off"])
q("first_last", "Name the very last operation in the cm13 process.", all=["withstand voltage test"])
q("first_last", "cm19 - which step starts it off?", all=["carrier tape"])
q("first_last", "What's the opening operation for connector cm14?", all=["laser marking"])
q("first_last", "how does cm5 finish, what's the final step", all=["air blow"])
q("first_last", "Which prv1 operations have nothing that has to come before them, i.e. can be started straight away?",
  all=["Install seat O-ring", "Install spring seat", "Install stem O-ring", "Press-fit guide bushing"],
  none=["Tighten lock nut", "Install diaphragm", "Apply torque"])

# product_tools (5)
q("product_tools", "List every tool needed to build a prv1.",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "what tools do I need on the bench for cm16?",
  all=["hand press", "rubber hammer", "soldering iron", "continuity tester", "press-fit fixture"])
q("product_tools", "Which equipment and gauges are used across the whole cm17 routing?",
  all=["go/no-go gauge", "test fixture", "DP series"])
q("product_tools", "Tell me the tools for connector cm13.", all=["electric screwdriver", "withstand voltage fixture"])
q("product_tools", "For cm14, which tools come into play from start to finish?",
  all=["electric screwdriver", "withstand voltage fixture", "wrench"])

# product_parts (4)
q("product_parts", "Give me all the part numbers that go into the prv1 valve.",
  ids=[f"p{n}" for n in range(201, 213)])
q("product_parts", "Which parts make up cm13? Part numbers please.", ids=["p12", "p56", "p2", "p84"])
q("product_parts", "list the part IDs that appear in the cm4 process", ids=["p37", "p34", "p16", "p4", "p45"])
q("product_parts", "Every part number named in cm10's process, fixtures and check tooling included?",
  ids=["p25", "p9", "p68", "p67", "p48", "p64"])

# before_after (7)
q("before_after", "On prv1, which operations feed directly into Install spring assembly?",
  all=["Install diaphragm", "Install spring seat"],
  none=["Install seat O-ring", "Press-fit valve seat", "Pre-tighten bonnet", "Apply torque", "Tighten lock nut"])
q("before_after", "Before the lock nut can be tightened on prv1, what all has to be done beforehand, including indirectly?",
  all=["Install stem assembly", "Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"],
  none=["Install seat O-ring", "Install spring seat", "Install diaphragm", "Press-fit valve seat"])
q("before_after", "Which prv1 steps are waiting on op 50 to be done?",
  all=["Pre-tighten bonnet", "Apply torque"], none=["Tighten lock nut", "Install diaphragm", "Install seat O-ring"])
q("before_after", "prv1: does the seat O-ring have to go on before the valve seat is press-fitted?", yes=True)
q("before_after", "Is pressing the valve seat in a prerequisite for installing the diaphragm on prv1?", yes=False)
q("before_after", "In cm15, what operation follows the CCD inspection?", all=["TPA"])
q("before_after", "cm5: what step comes just before the laser marking?", all=["template inspection"])

# times (7) - prv1 only (the connectors state no times)
q("times", "What's the total assembly time for one prv1?", pattern=r"\b1,?135\b|\b18\.9\d*\s*min|\b18\s*min\w*\W+(and\s+)?55\s*s")
q("times", "How long does op 90 take on prv1?", pattern=r"\b138\b|\b2\.3\s*min")
q("times", "Which prv1 operation takes the longest, and how long is it?",
  all=["Install stem assembly"], pattern=r"\b147\b")
q("times", "How many seconds for the step where the bonnet is brought up to its final torque on prv1?", pattern=r"\b78\b")
q("times", "time for the 40 step on the pressure reducing valve?", pattern=r"\b94\b")
q("times", "prv1: how long does putting the O-ring into the valve seat groove take?", pattern=r"\b124\b")
q("times", "What's the time allowed for screwing the lock nut down on prv1?", pattern=r"\b58\b")

# counts (6)
q("counts", "How many operations does prv1 have?", pattern=r"\b12\b|\btwelve\b")
q("counts", "how many steps in the cm16 process", pattern=r"\b28\b")
q("counts", "How many positioning springs get fitted in a cm12?", pattern=r"\b14\b|\bfourteen\b")
q("counts", "Count the distinct tools used on prv1.", pattern=r"\b4\b|\bfour\b")
q("counts", "How many positioning claws does one cm15 take?", pattern=r"\b3\b|\bthree\b")
q("counts", "Number of operations listed for cm14?", pattern=r"\b8\b|\beight\b")

# products_using (6)
q("products_using", "Which connectors use the M2x16 pan head screws p84?", **products("cm13", "cm14"))
q("products_using", "Which products need an electric screwdriver?", **products("cm1", "cm13", "cm14"))
q("products_using", "Inspection plate p63 - which products is it used on?", **products("cm8", "cm9"))
q("products_using", "Name all the products where the foolproof base p67 is used.", **products("cm7", "cm10", "cm11"))
q("products_using", "On which products do we use a pneumatic press?", **products("cm8", "cm18"))
q("products_using", "Which products have a step done on a hand press?", **products("cm9", "cm16", "cm18", "cm19"))

# loose_step (6)
q("loose_step", "On prv1, the bit where the bushing gets pushed into the body - which op number is that and what tool?",
  all=["pressing tool"], pattern=r"\b100\b")
q("loose_step", "Which part numbers are handled when the O-ring goes onto the stem on prv1?", ids=["p208", "p209"])
q("loose_step", "cm16: at what temperature are the stripped wires tinned?", pattern=r"420")
q("loose_step", "When cm2 gets its laser mark, what character height is specified?", pattern=r"1\.8")
q("loose_step", "In cm16, what do you use to knock the insulation plate flush with the insulator end face?", all=["rubber hammer"])
q("loose_step", "For the final air blow on cm7, how is the product supposed to be held?", pattern=r"below|downward")

# part_ref (5)
q("part_ref", "What is p17 for?", all=["screw"], **products("cm1"))
q("part_ref", "what's p85", all=["CCD"])
q("part_ref", "How many of part p28 go into a cm15?", pattern=r"\b3\b|\bthree\b")
q("part_ref", "p211 - what is that part on the valve?", all=["guide bushing"])
q("part_ref", "Tell me about part p72: what it is and which product uses it.", all=["guide pin", "cm14"])

# refuse (8): the documents do not say; no part ID in the question
q("refuse", "How long does the laser marking take on cm4?", refuse=True)
q("refuse", "What's the total cycle time for building one cm16?", refuse=True)
q("refuse", "What torque value, in Nm, is the bonnet tightened to on prv1?", refuse=True)
q("refuse", "Who supplies the diaphragm used in prv1?", refuse=True)
q("refuse", "What air pressure in bar is used for the high-pressure blow on cm7?", refuse=True)
q("refuse", "What material is the prv1 valve body made of?", refuse=True)
q("refuse", "How many operators are staffed on the cm18 line?", refuse=True)
q("refuse", "How many seconds does the continuity test on cm19 take?", refuse=True)

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    out.write_text("".join(json.dumps(x, ensure_ascii=False) + "\n" for x in Q), encoding="utf-8")
    from collections import Counter
    print(len(Q), dict(Counter(x["category"] for x in Q)))
