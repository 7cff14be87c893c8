"""Write questions.jsonl of the blind356 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored; part lists as exact ID sets; products as whole words).
"""

import json
import re
from pathlib import Path

HERE = Path(__file__).resolve().parent

WRJ4_TOOLS = ["joint fixture", "bearing press", "grease gun", "torque wrench", "seal press", "rubber mallet",
              "dial indicator"]
TFL8_TOOLS = ["flange vise", "arbor press", "ring mandrel", "O-ring pick", "torque wrench", "dial indicator",
              "laser marker"]
QCF2_TOOLS = ["assembly fixture", "arbor press", "pin punch", "hex key", "open-end wrench", "master test plate"]
WRR6_TOOLS = ["joint fixture", "bearing press", "shaft guide sleeve", "grease gun", "seal press", "torque wrench",
              "torque gauge"]

WRJ4_PARTS = ["p11280", "p11281", "p11282", "p11283", "p11284", "p11285", "p11286", "p11287"]
TFL8_PARTS = ["p11288", "p11289", "p11290", "p11291", "p11292", "p11285"]
QCF2_PARTS = ["p11293", "p11294", "p11290", "p11295", "p11285", "p11296"]
WRR6_PARTS = ["p11297", "p11298", "p11299", "p11284", "p11287", "p11286"]

PRODUCTS = ["WRJ4", "TFL8", "QCF2", "WRR6"]


def products(*names: str) -> dict:
    """All of `names` as whole words (any order), none of the other products."""
    pattern = "".join(rf"(?=[\s\S]*\b{n}\b)" for n in names)
    return {"pattern": pattern, "none": [p for p in PRODUCTS if p not in names]}


def number(n: int, *words: str) -> dict:
    alts = [rf"\b{n}\b"] + [rf"\b{w}\b" for w in words]
    return {"pattern": "|".join(alts)}


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "What's the very first thing you do when building a WRJ4 wrist joint?", all=["Load wrist housing"])
q("first_last", "Which step closes out the TFL8 flange routing?", all=["Engrave serial number"])
q("first_last", "On the quick-change flange QCF2, where do I start?", all=["Mount tool plate"])
q("first_last", "what's the final job on the wrist roll joint WRR6", all=["Friction torque test"])
q("first_last", "How does the WRJ4 build finish up - what's the last operation?", all=["Backlash test"])
q("first_last", "First op on the TFL8 sheet?", all=["Clamp adapter plate"])

# product_tools (5)
q("product_tools", "List every tool a new operator needs at the WRJ4 station.", all=WRJ4_TOOLS)
q("product_tools", "What tools go into building a TFL8 tool flange?", all=TFL8_TOOLS)
q("product_tools", "Which tools does the QCF2 instruction call for?", all=QCF2_TOOLS)
q("product_tools", "I'm setting up for WRR6 tomorrow - what tooling should I lay out?", all=WRR6_TOOLS)
q("product_tools", "Which tools do the WRJ4 wrist joint and the WRR6 roll joint have in common?",
  all=["joint fixture", "bearing press", "grease gun", "seal press", "torque wrench"],
  none=["rubber mallet", "torque gauge", "shaft guide sleeve"])

# product_parts (4)
q("product_parts", "Which part numbers make up a WRJ4?", ids=WRJ4_PARTS)
q("product_parts", "Give me the full parts list for TFL8, with part numbers.", ids=TFL8_PARTS)
q("product_parts", "What parts does one QCF2 consume?", ids=QCF2_PARTS)
q("product_parts", "what goes into a WRR6, part-wise?", ids=WRR6_PARTS)

# before_after (8)
q("before_after", "On WRJ4, what has to be done immediately before the strain wave gear can be mounted?",
  all=["Press cross roller bearing", "Grease wave generator"],
  none=["Fit oil seal", "Attach servo motor", "Backlash test"])
q("before_after", "Once the gear is bolted in on WRJ4, which operations can go next?",
  all=["Fit oil seal", "Attach servo motor"], none=["Backlash test", "Grease wave generator"])
q("before_after", "For TFL8, what needs to be finished directly before the tool flange gets bolted on?",
  all=["Press dowel pins", "Lay in O-ring"], none=["Check face runout", "Engrave serial number"])
q("before_after", "On TFL8, list everything that must be complete before the O-ring can go in the groove.",
  all=["Insert centring ring", "Clamp adapter plate"], none=["Press dowel pins", "Bolt on tool flange"])
q("before_after", "On the WRR6, what comes right after the angular bearings are pressed in?",
  all=["Insert roll shaft", "Pack bearing grease"], none=["Mount end cover", "Friction torque test"])
q("before_after", "Once the shaft seal is in on a WRR6, which steps are still left to do?",
  all=["Mount end cover", "Friction torque test"],
  none=["Insert roll shaft", "Pack bearing grease", "Load roll housing"])
q("before_after", "QCF2: what gets done just before the air couplings are screwed in?",
  all=["Fit signal module"], none=["Lock check", "Press locking ring"])
q("before_after", "Does the servo motor have to be on the WRJ4 before the backlash test can be run?", yes=True)

# times (7)
q("times", "How long does pressing in the cross roller bearing take on WRJ4?", pattern=r"\b90\b|1\.5\s*min")
q("times", "What's the total assembly time for one WRJ4?", pattern=r"\b570\b|9\.5\s*min")
q("times", "How much time is allowed for op 50 on the TFL8 routing sheet?", pattern=r"\b75\b")
q("times", "If I add up all the TFL8 operations, how long is one flange?", pattern=r"\b265\b")
q("times", "How long should the friction torque check on the WRR6 take?", pattern=r"\b120\b|\b2\s*min")
q("times", "Total time for a WRR6 roll joint, start to finish?", pattern=r"\b370\b")
q("times", "On WRR6, what's the time for step 2?", pattern=r"\b70\b")

# counts (6)
q("counts", "How many steps are there in the WRJ4 routing?", **number(8, "eight"))
q("counts", "How many operations does the QCF2 instruction have?", **number(6, "six"))
q("counts", "How many different tools does TFL8 need?", **number(7, "seven"))
q("counts", "How many distinct part numbers go into a WRR6?", **number(6, "six"))
q("counts", "How many M5 socket head screws does one WRJ4 take?", **number(8, "eight"))
q("counts", "Counting every screw and pin, how many individual pieces go into one TFL8?",
  **number(12, "twelve"))

# products_using (6)
q("products_using", "Which products use the torque wrench?", **products("WRJ4", "TFL8", "WRR6"))
q("products_using", "Which of our builds need the arbor press?", **products("TFL8", "QCF2"))
q("products_using", "Where is part p11285 used?", **products("WRJ4", "TFL8", "QCF2"))
q("products_using", "Which products get checked with the dial indicator?", **products("WRJ4", "TFL8"))
q("products_using", "Which assemblies take a shaft oil seal?", **products("WRJ4", "WRR6"))
q("products_using", "what jobs is the grease gun needed for", **products("WRJ4", "WRR6"))

# loose_step (6)
q("loose_step", "What tool is used for the bit where the seal gets pushed into the WRJ4 housing?", all=["seal press"])
q("loose_step", "On TFL8, which step is where they check the flange doesn't wobble?", all=["Check face runout"])
q("loose_step", "In QCF2, what do you knock the pin in with?", all=["pin punch"])
q("loose_step", "On WRR6, which step is the one where grease goes in between the bearings?",
  all=["Pack bearing grease"])
q("loose_step", "On WRJ4, which parts go on when the motor gets hooked up?", ids=["p11283", "p11286"])
q("loose_step", "QCF2: what do I use to tighten the air fittings?", all=["open-end wrench"])

# part_ref (5)
q("part_ref", "What is p11282 on the WRJ4?", all=["strain wave gear"])
q("part_ref", "How many of p11285 go into a TFL8?", **number(6, "six"))
q("part_ref", "Which step uses p11299?", all=["Insert roll shaft"])
q("part_ref", "What's part p11296 and how many does a QCF2 need?", all=["air coupling"], **number(2, "two"))
q("part_ref", "p11298 - what is it, and in which step does it go in?",
  all=["angular contact bearing", "Press angular bearings"])

# refuse (8): the documents cannot answer these
q("refuse", "How long does it take to assemble one QCF2?", refuse=True)
q("refuse", "What torque do the servo motor screws on WRJ4 get tightened to?", refuse=True)
q("refuse", "Which brand of grease goes into the WRR6 bearings?", refuse=True)
q("refuse", "What's the maximum backlash a WRJ4 may show in the test before it is rejected?", refuse=True)
q("refuse", "Which robot model is the QCF2 flange designed for?", refuse=True)
q("refuse", "What laser power setting is used to engrave the TFL8 serial number?", refuse=True)
q("refuse", "How many TFL8 flanges does the line have to turn out per shift?", refuse=True)
q("refuse", "On WRR6, how long does the welding of the shaft flange take?", refuse=True)

if __name__ == "__main__":
    for row in Q:
        if "pattern" in row["expect"]:
            re.compile(row["expect"]["pattern"])
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
