"""Write questions.jsonl for held-out set blind491 (connectors cm1-cm19, the paper's data_connector.txt).

Written blind: expectations follow docs/data_connector.txt and what `kb show <ID> --json` stores
(document order, no times, no predecessors given).
"""
import json
import re
from pathlib import Path

HERE = Path(__file__).resolve().parent


def only(*products):
    """Whole-word pattern: every listed product is named, no other cmN is."""
    nums = "|".join(p[2:] for p in products)
    have = "".join(rf"(?=[\s\S]*\b{p}\b)" for p in products)
    return rf"^{have}(?![\s\S]*\bcm(?!(?:{nums})\b)\d+\b)"


def num(n, word):
    return rf"\b{n}\b|\b{word}\b"


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "What's the very first thing done on cm16?", all=["Break off"])
q("first_last", "cm1 - which operation does it start with?", all=["Install socket part"])
q("first_last", "How does a cm19 build kick off?", all=["carrier tape"])
q("first_last", "last op on cm13?", all=["Withstand voltage"])
q("first_last", "What's the final step for the cm5 connector?", all=["air blow"])
q("first_last", "What do we finish cm18 off with?", all=["air blow"])

# product_tools (5)
q("product_tools", "Which tools and gauges do I need at the cm17 station?",
  all=["go/no-go gauge", "test fixture", "DP series"])
q("product_tools", "give me all the tooling used across cm14",
  all=["electric screwdriver", "withstand voltage fixture", "wrench", "positioning plate"])
q("product_tools", "What equipment gets used on cm16, start to finish?",
  all=["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"])
q("product_tools", "cm8 needs which tools?", all=["pneumatic press", "inspection plate"])
q("product_tools", "What tools does the cm4 routing call for?",
  all=["press", "continuity tester", "inspection plate"])

# product_parts (4)
q("product_parts", "List every part that goes into cm13.", ids=["p12", "p56", "p2", "p84"])
q("product_parts", "What parts do I need to kit for a cm6?", ids=["p27", "p47", "p58"])
q("product_parts", "which part numbers make up cm2", ids=["p10", "p11", "p44", "p52"])
q("product_parts", "Bill of parts for cm10 please", ids=["p25", "p9", "p48"])

# before_after (7), document order
q("before_after", "On cm2, what comes straight after the press-fit?",
  all=["Laser marking"], none=["Template inspection", "air blow"])
q("before_after", "What's the step right before the snap-fit on cm6?",
  all=["Check"], none=["Install positioning spring", "Laser marking"])
q("before_after", "Everything that has to be finished before the press-fit on cm3?",
  all=["Install contact"], none=["Template inspection", "air blow"])
q("before_after", "Before the TPA insulator goes into cm15, which steps must already be done?",
  all=["Laser marking", "positioning claw", "CCD"], none=["air blow"])
q("before_after", "cm7: once the pre-snap claw check is done, what's next?",
  all=["Snap-fit"], none=["Post-snap", "air blow"])
q("before_after", "After the guide pins are in on cm14, what's still left to do?",
  all=["air blow", "Withstand voltage"], none=["fastener", "Snap-fit"])
q("before_after", "Which step comes immediately before the withstand voltage test on cm4?",
  all=["Continuity test"], none=["Template inspection", "air blow"])

# times (7): the connector document states no times -> refusals
q("times", "How long does the laser marking take on cm4?", refuse=True)
q("times", "What's the total assembly time for cm1?", refuse=True)
q("times", "how many seconds is the snap-fit on cm12", refuse=True)
q("times", "How long is step 3 on cm2, in minutes?", refuse=True)
q("times", "How much time should I allow for pressing the contacts flush on cm8?", refuse=True)
q("times", "How long does a whole cm10 take to build?", refuse=True)
q("times", "What's the time for the soldering on cm16?", refuse=True)

# counts (6)
q("counts", "How many steps are in the cm16 process?", pattern=num(28, "twenty-eight"))
q("counts", "cm19 has how many operations?", pattern=num(23, "twenty-three"))
q("counts", "Number of steps on cm4?", pattern=num(9, "nine"))
q("counts", "How many positioning springs go into one cm12?", pattern=num(14, "fourteen"))
q("counts", "Total positioning springs fitted on a cm6, both steps together?", pattern=num(4, "four"))
q("counts", "How many different tools does cm17 use?", pattern=num(3, "three"))

# products_using (6)
q("products_using", "Which connectors need the electric screwdriver?", pattern=only("cm1", "cm13", "cm14"))
q("products_using", "Where do we use claw check tooling p64?", pattern=only("cm10", "cm11"))
q("products_using", "Which products take the p84 pan head screws?", pattern=only("cm13", "cm14"))
q("products_using", "which connectors are pressed on a hand press", pattern=only("cm9", "cm16", "cm18", "cm19"))
q("products_using", "What products is part p52 used in?", pattern=only("cm2", "cm5"))
q("products_using", "Inspection plate p63 - which connectors is that for?", pattern=only("cm8", "cm9"))

# loose_step (6)
q("loose_step", "On cm14, what step number is it where the part gets dunked in oil?",
  all=["oil"], pattern=r"\b2\b")
q("loose_step", "When the springs go in on cm7, what fixtures do they use?",
  all=["foolproof positioning post", "foolproof base"])
q("loose_step", "cm16, the bit where the plate gets knocked flush with a hammer - which step is that?",
  pattern=r"\b17\b")
q("loose_step", "On cm19 where you twist the barb round 180 degrees, what step number?",
  all=["Twist"], pattern=r"\b15\b")
q("loose_step", "What do the guys run the screws in with on cm1?", all=["electric screwdriver"])
q("loose_step", "For cm15, what kit is used for the camera check on the claws?", all=["CCD"])

# part_ref (5)
q("part_ref", "what is p49 for?", all=["TPA"])
q("part_ref", "p83 - what is that stuff?", all=["electronic oil"])
q("part_ref", "How many p28 go in on cm15?", pattern=num(3, "three"))
q("part_ref", "p12 on cm13: what is it and how many?", all=["threaded pin"], pattern=num(12, "twelve"))
q("part_ref", "how many of part p72 does a cm14 need", pattern=num(2, "two"))

# refuse (8): not in the documents, no part ID
q("refuse", "What torque are the M4 screws on cm1 done up to?", refuse=True)
q("refuse", "What test voltage do we use for the withstand voltage test on cm13?", refuse=True)
q("refuse", "Who supplies the rectangular insulators for cm3?", refuse=True)
q("refuse", "How many operators does the cm16 line need?", refuse=True)
q("refuse", "What air pressure should the blow-off on cm7 be set to?", refuse=True)
q("refuse", "What's the first step on cm20?", refuse=True)
q("refuse", "What laser power setting is used for the marking on cm2?", refuse=True)
q("refuse", "What's the reject rate at the template inspection on cm8?", refuse=True)

assert not any(re.search(r"\bp\d+\b", x["question"], re.I) for x in Q if x["expect"].get("refuse"))
with open(HERE / "questions.jsonl", "w") as f:
    for x in Q:
        f.write(json.dumps(x) + "\n")
print(len(Q), "questions")
