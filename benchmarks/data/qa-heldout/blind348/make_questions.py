"""Write questions.jsonl of the blind348 held-out set (run from this folder).

Facts are those of docs/ as `kb show <ID>` prints them (times in seconds as stored):
TRB31 7 steps 335 s (branch after 1: 2 / 4, join at 5); TIB12 8 steps 435 s (a chain, op codes 10-80);
BTA64 7 steps 340 s (branch after 1: 2 / 3, join at 4; branch after 4: 5 / 6, join at 7);
HBT7 6 steps, no times, document order.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
PRODUCTS = ("TRB31", "TIB12", "BTA64", "HBT7")


def products(*want):
    """Whole-word pattern: every product in want named (any order); the others go to none."""
    pat = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in want)
    return {"pattern": pat, "none": [p for p in PRODUCTS if p not in want]}


def q(category, question, **expect):
    return {"category": category, "question": question, "expect": expect}


TRB31_TOOLS = ["V-block fixture", "bearing press", "assembly mandrel", "grease gun", "circlip pliers",
               "spin test stand"]
TIB12_TOOLS = ["idler fixture", "bearing press", "axle guide", "circlip pliers", "rubber mallet",
               "torque wrench", "dial gauge"]
BTA64_TOOLS = ["tensioner fixture", "bearing press", "spring hook", "torque wrench", "force gauge"]
HBT7_TOOLS = ["bench vise", "piston guide", "seal press", "bearing press", "torque wrench", "stroke test rig"]

QUESTIONS = [
    # first_last
    q("first_last", "what's the very first thing the operator does when building a TRB31?",
      all=["Load roller shaft"]),
    q("first_last", "Which operation closes out the TIB12 routing?", all=["Runout check"]),
    q("first_last", "How does BTA64 assembly kick off?", all=["Mount base bracket"]),
    q("first_last", "last job on the hydraulic tensioner HBT7 before it leaves the bench?", all=["Stroke test"]),
    q("first_last", "For TRB31 and TIB12, what is the final operation on each one?",
      all=["Spin test", "Runout check"]),
    q("first_last", "What do HBT7 and BTA64 each start with?",
      all=["Clamp cylinder housing", "Mount base bracket"]),
    # product_tools
    q("product_tools", "List every tool an operator needs to put together a TRB31.", all=TRB31_TOOLS),
    q("product_tools", "What tooling does the idler bearing TIB12 call for?", all=TIB12_TOOLS),
    q("product_tools", "which tools go into building BTA64", all=BTA64_TOOLS),
    q("product_tools", "I'm setting up a cell for HBT7 - what tools do I have to put at the station?",
      all=HBT7_TOOLS),
    q("product_tools", "Which tools do the two tensioners, BTA64 and HBT7, have in common?",
      all=["bearing press", "torque wrench"],
      none=["force gauge", "spring hook", "tensioner fixture", "bench vise", "piston guide", "seal press",
            "stroke test rig"]),
    # product_parts
    q("product_parts", "Give me the complete parts list for TRB31, part numbers please.",
      ids=["p11142", "p11140", "p11143", "p11145", "p11144", "p11141"]),
    q("product_parts", "What part numbers have to be in stock to build a TIB12?",
      ids=["p11146", "p11147", "p11140", "p11148", "p11141", "p11149", "p11150"]),
    q("product_parts", "Which parts does one BTA64 consume?",
      ids=["p11151", "p11152", "p11153", "p11154", "p11155", "p11156", "p11150"]),
    q("product_parts", "Which parts show up in both TIB12 and HBT7?", ids=["p11140", "p11150"]),
    # before_after
    q("before_after", "On TRB31, which operations lead directly into pressing the outer bearing?",
      all=["Fit spacer sleeve", "Grease housing bore"], none=["Fit retaining ring", "Spin test"]),
    q("before_after", "Does greasing the housing bore on TRB31 have to wait until the inner bearing is pressed?",
      yes=False),
    q("before_after", "Everything that has to be done on a TRB31 before the retaining ring can go on?",
      all=["Load roller shaft", "Press inner bearing", "Fit spacer sleeve", "Grease housing bore",
           "Press outer bearing"], none=["Spin test"]),
    q("before_after", "TIB12: once the idler axle is in, what's the next operation?",
      all=["Fit retaining rings"], none=["Runout check"]),
    q("before_after", "What does the BTA64 preload check wait on directly?",
      all=["Mount idler pulley", "Torque pivot bolt"], none=["Hook torsion spring", "Insert pivot bushing"]),
    q("before_after", "In BTA64, which steps can start as soon as the tensioner arm has been fitted?",
      all=["Mount idler pulley", "Torque pivot bolt"],
      none=["Hook torsion spring", "Insert pivot bushing", "Mount base bracket"]),
    q("before_after", "On the HBT7, what gets done right after the rod seal is pressed in?",
      all=["Press pulley bearing"], none=["Stroke test", "Clamp cylinder housing"]),
    # times
    q("times", "How long does step 4 on TRB31 take?", pattern=r"\b60\s*s|\b60 sec|\b1(\.0)?\s*min"),
    q("times", "What's the total build time for one TIB12?", pattern=r"\b435\b|\b7\.25\s*min"),
    q("times", "how long is the bit on BTA64 where the torsion spring gets hooked on",
      pattern=r"\b60\s*s|\b60 sec|\b1(\.0)?\s*min"),
    q("times", "If we build one TRB31 and one BTA64, how much assembly time is that altogether?",
      pattern=r"\b675\b|\b11\.25\s*min"),
    q("times", "How much time is allowed for tightening the axle bolts on TIB12?",
      pattern=r"\b45\b|\b0\.75\s*min"),
    q("times", "What's the time for the BTA64 preload check?", pattern=r"\b90\b|\b1\.5\s*min"),
    q("times", "Op 30 on the TIB12 sheet - how many seconds?", pattern=r"\b75\b"),
    # counts
    q("counts", "How many steps are in the TIB12 routing?", pattern=r"\b8\b|\beight\b"),
    q("counts", "How many operations do TRB31 and BTA64 have between them?", pattern=r"\b14\b|\bfourteen\b"),
    q("counts", "How many different tools does HBT7 need?", pattern=r"\b6\b|\bsix\b"),
    q("counts", "How many distinct part numbers are on the BTA64 bill?", pattern=r"\b7\b|\bseven\b"),
    q("counts", "Counting quantities, how many pieces go into one TIB12 altogether?",
      pattern=r"\b12\b|\btwelve\b"),
    q("counts", "how many separate tools does the TIB12 line have to be equipped with?",
      pattern=r"\b7\b|\bseven\b"),
    # products_using
    q("products_using", "Which of our products use the bearing press?", **products(*PRODUCTS)),
    q("products_using", "Where does part p11140 get used?", **products("TRB31", "TIB12", "HBT7")),
    q("products_using", "Which products need circlip pliers at the station?", **products("TRB31", "TIB12")),
    q("products_using", "What builds is the torque wrench used on?", **products("TIB12", "BTA64", "HBT7")),
    q("products_using", "Which products are the M8 hex bolts fitted to?", **products("TIB12", "BTA64", "HBT7")),
    q("products_using", "Which products take the idler pulley p11156?", **products("BTA64", "HBT7")),
    # loose_step
    q("loose_step", "On TRB31, which step is the one where the housing gets lubed?",
      all=["Grease housing bore"]),
    q("loose_step", "TIB12 - what's the operation where the axle is shoved through both bearings called?",
      all=["Insert idler axle"]),
    q("loose_step", "In BTA64, which step is it where the spring goes onto the bracket hub?",
      all=["Hook torsion spring"]),
    q("loose_step", "HBT7: which step puts the seal into the cylinder mouth?", all=["Press rod seal"]),
    q("loose_step", "On TIB12 there's a step where the caps get tapped onto the tube - which one, and with what?",
      all=["Mount end caps", "rubber mallet"]),
    q("loose_step", "Which TRB31 operation is the one where the circlip goes on?", all=["Fit retaining ring"]),
    # part_ref
    q("part_ref", "What is p11153 for?", all=["torsion spring"], pattern=r"\bBTA64\b"),
    q("part_ref", "How many of p11149 does a TIB12 need?", all=["end cap"], pattern=r"\b2\b|\btwo\b"),
    q("part_ref", "p11144 - what is it and which product is it in?", all=["bearing grease"], pattern=r"\bTRB31\b"),
    q("part_ref", "How many p11140 bearings do one TRB31 and one TIB12 use together?", pattern=r"\b4\b|\bfour\b"),
    q("part_ref", "In which HBT7 step does p11158 go in?", all=["Insert piston rod"]),
    # refuse
    q("refuse", "What torque is the BTA64 pivot bolt tightened to?", refuse=True),
    q("refuse", "What's the total assembly time of an HBT7?", refuse=True),
    q("refuse", "Who supplies the deep-groove ball bearings?", refuse=True),
    q("refuse", "How many grams of grease go into the TRB31 housing?", refuse=True),
    q("refuse", "What spring preload in newtons must a BTA64 reach at the check?", refuse=True),
    q("refuse", "What's the maximum runout allowed on a TIB12?", refuse=True),
    q("refuse", "What is the first operation of the treadmill walking belt WBT5?", refuse=True),
    q("refuse", "Which grade of hydraulic oil is the HBT7 filled with?", refuse=True),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in QUESTIONS:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(QUESTIONS), dict(Counter(r["category"] for r in QUESTIONS)))
