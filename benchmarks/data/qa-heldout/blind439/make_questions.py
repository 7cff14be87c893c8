"""Write questions.jsonl of the blind439 held-out set (run from this folder).

    python3 make_questions.py

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
PRODUCTS = ("TLL3", "LHJ5", "PLH6", "TSB2")


def prods(*ids):
    """Whole-word pattern for every product in ids, and none of the others."""
    pattern = "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)
    exp = {"pattern": pattern}
    others = [p for p in PRODUCTS if p not in ids]
    if others:
        exp["none"] = others
    return exp


def num(n, *words):
    alts = [rf"\b{n}\b"] + [rf"\b{w}\b" for w in words]
    return {"pattern": "|".join(alts)}


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "tll3 - 1st op?", all=["Clamp lock housing"])
q("first_last", "what op closes out TLL3", all=["Lock function test"])
q("first_last", "LHJ5 routing starts w/ which op", all=["Load hinge plate"])
q("first_last", "spreader hinge plh6, last op before it's done?", all=["Fold test"])
q("first_last", "first thing the operator does on the stile button lock tsb2", all=["Load inner stile tube"])
q("first_last", "TSB2 final op", all=["Extension test"])

# product_tools (5)
q("product_tools", "full tool list for tll3 pls",
  all=["lock fixture", "pin press", "spring pliers", "rubber mallet", "riveting tool", "snap fixture",
       "ladder lock test rig"],
  none=["torque wrench", "hinge fixture", "spreader jig"])
q("product_tools", "lhj5 tooling needed at the stn?",
  all=["hinge fixture", "pin press", "rubber mallet", "spring pliers", "torque wrench", "riveting tool",
       "hinge test rig"],
  none=["lock fixture", "snap fixture", "spreader jig"])
q("product_tools", "What tools does the step ladder spreader hinge call for",
  all=["hinge fixture", "pin press", "spreader jig", "riveting tool", "snap fixture", "hinge test rig"],
  none=["torque wrench", "rubber mallet", "spring pliers"])
q("product_tools", "TSB2 - tools to kit out the bench",
  all=["lock fixture", "spring pliers", "pin press", "riveting tool", "ladder lock test rig"],
  none=["rubber mallet", "hinge fixture", "torque wrench"])
q("product_tools", "does tsb2 use the rubber mallet at all", yes=False)

# product_parts (4)
q("product_parts", "TLL3 parts list w/ pn", ids=["p12660", "p12661", "p12662", "p12663", "p12664", "p12665"])
q("product_parts", "all pns that go into the multi-position hinge joint",
  ids=["p12664", "p12666", "p12667", "p12668", "p12669", "p12670", "p12671", "p12672"])
q("product_parts", "plh6 bom?", ids=["p12673", "p12667", "p12674", "p12664", "p12675"])
q("product_parts", "parts for tsb2 incl qty", ids=["p12676", "p12662", "p12677", "p12678", "p12679"],
  all=["blind rivet"])

# before_after (7)
q("before_after", "which ops feed directly into snap cover cap on TLL3",
  all=["Fit compression spring", "Set pivot rivet"], none=["Lock function test"])
q("before_after", "tll3: everything that has to be finished before set pivot rivet can start",
  all=["Mount release lever", "Clamp lock housing"],
  none=["Insert locking pin", "Fit compression spring", "Snap cover cap", "Lock function test"])
q("before_after", "lhj5 op 50 waits on which ops", all=["Insert hinge bolt", "Fit detent springs"],
  none=["Tighten lock nut", "Angle lock test"])
q("before_after", "LHJ5 - ok to fit the detent springs before the hinge bolt is in?", yes=True)
q("before_after", "plh6 set pivot rivets, prereqs?", all=["Press hinge bushings", "Fit spreader arm"],
  none=["Fit anti-pinch guard", "Fold test"])
q("before_after", "tsb2 what's the op right after press guide collar", all=["Rivet guide collar"],
  none=["Insert spring button", "Extension test"])
q("before_after", "On TSB2 what all needs doing ahead of the extension test",
  all=["Load inner stile tube", "Fit compression spring", "Insert spring button", "Press guide collar",
       "Rivet guide collar"])

# times (7)
q("times", "tll3 step 4 time?", pattern=r"\b60\b|\b1(\.0)? ?min")
q("times", "how long is the lock function test on TLL3", pattern=r"\b90\b|\b1\.5 ?min")
q("times", "TLL3 total cycle time, all ops", pattern=r"\b325\b")
q("times", "lhj5 op 70 std time", pattern=r"\b50\b")
q("times", "Total work content LHJ5 in sec?", pattern=r"\b305\b")
q("times", "time allowed for riveting the collar on the button lock TSB2", pattern=r"\b40\b")
q("times", "tsb2 extension test duration", pattern=r"\b120\b|\b2 ?min")

# counts (6)
q("counts", "how many ops on TLL3", **num(7, "seven"))
q("counts", "lhj5 step count", **num(8, "eight"))
q("counts", "no. of different tools used on plh6", **num(6, "six"))
q("counts", "how many different part numbers in LHJ5", **num(8, "eight"))
q("counts", "TSB2 - how many distinct tools", **num(5, "five"))
q("counts", "qty hinge bushings on plh6?", **num(2, "two"))

# products_using (6)
q("products_using", "which products use the riveting tool", **prods("TLL3", "LHJ5", "PLH6", "TSB2"))
q("products_using", "what assemblies need spring pliers", **prods("TLL3", "LHJ5", "TSB2"))
q("products_using", "hinge test rig - which products is it used on", **prods("LHJ5", "PLH6"))
q("products_using", "pivot rivets, what products are they fitted to", **prods("TLL3", "LHJ5", "PLH6"))
q("products_using", "Which products take the compression spring", **prods("TLL3", "TSB2"))
q("products_using", "snap fixture used on what prods?", **prods("TLL3", "PLH6"))

# loose_step (6)
q("loose_step", "tll3, the bit where the pin gets pushed into the housing - what tool?", all=["pin press"])
q("loose_step", "which op on lhj5 is where the nut gets torqued down", all=["Tighten lock nut"])
q("loose_step", "plh6 the step where the guard clips over the hinge, pn?", ids=["p12675"])
q("loose_step", "tsb2 when the button goes in - part no.", ids=["p12677"])
q("loose_step", "TLL3 how long for riveting the lever on", pattern=r"\b45\b")
q("loose_step", "LHJ5 hooking the springs into the plate - which tool and how many springs",
  all=["spring pliers"], pattern=r"\b(2|two)\b")

# part_ref (5)
q("part_ref", "what is p12668 for", all=["hinge bolt"])
q("part_ref", "how many of p12667 go into plh6", **num(2, "two"))
q("part_ref", "pn p12678 - used at which step?", all=["Press guide collar"])
q("part_ref", "p12673 what is it", all=["leg bracket"])
q("part_ref", "TLL3 which op fits p12665", all=["Snap cover cap"])

# refuse (8): the documents cannot answer these
q("refuse", "plh6 total cycle time?", refuse=True)
q("refuse", "how long does the fold test take on the spreader hinge", refuse=True)
q("refuse", "tll3 step 9 tool?", refuse=True)
q("refuse", "tll9 ladder lock - first op", refuse=True)
q("refuse", "TSB2 outer tube pn?", refuse=True)
q("refuse", "material spec of the hinge bolt on lhj5", refuse=True)
q("refuse", "unit cost of the lock housing on TLL3", refuse=True)
q("refuse", "who supplies the compression springs", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
