"""Write questions.jsonl for the held-out set blind413 (written blind; see README.md).

The one document is the paper's own data_connector.txt (connectors cm1-cm19), copied unchanged into docs/.
It states no times and no predecessors: the KB keeps the steps in document order as a chain, so times are
asked only as refusals and before/after only in document-order terms.
"""
import json
from pathlib import Path

ALL = [f"cm{i}" for i in range(1, 20)]


def products(*names):
    """A pattern: every named product as a whole word, and no other cmN (so cm1 does not match cm13)."""
    keep = "|".join(n[2:] for n in names)
    heads = "".join(rf"(?=.*\b{n}\b)" for n in names)
    return rf"(?s)^{heads}(?!.*\bcm(?!(?:{keep})\b)\d+\b)"


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "Customer's engineer is walking through the cm16 routing with me and wants to know what the very first operation is.",
  pattern=r"break.?off")
q("first_last", "Got a call about connector cm13 - they want to know which operation closes out the process, the last thing done before it leaves.",
  all=["withstand voltage"])
q("first_last", "The customer asks: on cm1, what do the operators start with?",
  all=["socket part"], none=["air blow"])
q("first_last", "Quick one from the customer on cm14: what's the final step in that sequence?",
  all=["withstand voltage"])
q("first_last", "The engineer on the other end is setting up the cm19 cell and asks what the opening operation is.",
  pattern=r"break.?off", all=["carrier tape"])
q("first_last", "Customer wants to confirm how cm3 ends - what's the last operation listed?",
  all=["air blow"])

# product_tools (5)
q("product_tools", "The customer is buying equipment for cm17 and asks which tools and test gear the whole process needs.",
  all=["go/no-go gauge", "test fixture", "DP series"])
q("product_tools", "For connector cm14 the customer's engineer wants the full list of tools, fixtures and tooling used across all its steps.",
  all=["electric screwdriver", "withstand voltage fixture", "wrench", "positioning plate"])
q("product_tools", "Customer asks what equipment a cm16 station would have to have on hand - every tool mentioned in that routing please.",
  all=["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"])
q("product_tools", "They're quoting tooling for cm7. Which fixtures and tooling does cm7 use from start to finish?",
  all=["foolproof positioning post", "foolproof base", "claw check tooling"])
q("product_tools", "The customer asks which tools are used to build and test connector cm4.",
  all=["press", "continuity tester", "inspection plate"])

# product_parts (4)
q("product_parts", "Customer is putting together a BOM for cm4 and needs every part number that shows up in its process.",
  ids=["p4", "p16", "p34", "p37", "p45"])
q("product_parts", "The engineer asks for all the part numbers used on cm13.",
  ids=["p12", "p56", "p2", "p84"])
q("product_parts", "For cm1 the customer wants every part number in the document, tooling included - list them all.",
  ids=["p44", "p76", "p23", "p54", "p55", "p2", "p30", "p53", "p46", "p65", "p17"])
q("product_parts", "Customer asks which part numbers appear in the cm12 process, counting the check tooling as well.",
  ids=["p26", "p50", "p42", "p73"])

# before_after (7) - document order only
q("before_after", "On cm14 the customer wants to know what comes directly before the snap-fit step.",
  all=["socket part"], none=["guide pin", "fastener"])
q("before_after", "Customer asks: once the CCD inspection is done on cm15, what's the next operation?",
  all=["TPA"], none=["laser marking", "air blow"])
q("before_after", "The customer's engineer wants everything that has to be finished before the plug TPA insulator goes into cm15.",
  all=["laser marking", "positioning claw", "CCD"], none=["air blow"])
q("before_after", "For cm17, after the thread check with the gauge, which operations are still left to do?",
  all=["terminal inspection", "continuity withstand voltage test", "CCD", "air blow"], none=["laser marking"])
q("before_after", "Customer asks what immediately precedes the snap-fit on cm7.",
  all=["pre-snap"], none=["post-snap"])
q("before_after", "On cm13, what gets done right after the fastener is installed?",
  all=["air blow"], none=["withstand voltage"])
q("before_after", "The customer wants to know all the steps that come before the continuity test on connector cm4.",
  all=["laser marking", "pin part", "positioning plate"], none=["template inspection", "air blow", "withstand voltage test"])

# times (7) - the document gives no times: refusals
q("times", "Customer asks how long the press-fit on cm3 takes.", refuse=True)
q("times", "What's the total cycle time for building one cm6? The customer needs it for capacity planning.", refuse=True)
q("times", "The customer wants the time in seconds for step 4 of cm12.", refuse=True)
q("times", "How many minutes does the laser marking take on cm10? Customer is asking.", refuse=True)
q("times", "Customer is asking how long the template inspection on cm8 lasts.", refuse=True)
q("times", "The customer's engineer wants the overall assembly time of connector cm1, all steps added up.", refuse=True)
q("times", "How much time do they budget for the CCD check on cm15? That's what the customer wants to know.", refuse=True)

# counts (6)
q("counts", "Customer asks how many steps there are in the cm16 process.",
  pattern=r"\b28\b|twenty-eight")
q("counts", "The engineer wants to know the number of operations in the cm18 routing.",
  pattern=r"\b22\b|twenty-two")
q("counts", "How many positioning springs go into a single cm12? Customer is ordering springs.",
  pattern=r"\b14\b|fourteen")
q("counts", "Customer asks for the total number of positioning springs fitted in cm6, across all the steps.",
  pattern=r"\b4\b|four")
q("counts", "The customer wants a step count for connector cm14.",
  pattern=r"\b8\b|eight")
q("counts", "How many different tools does the cm17 process call for? Customer is asking.",
  pattern=r"\b3\b|three")

# products_using (6)
q("products_using", "The customer wants to know which connectors use the pan head screws p84.",
  pattern=products("cm13", "cm14"))
q("products_using", "Customer asks which products have part number p44 anywhere in their process.",
  pattern=products("cm1", "cm2", "cm3"))
q("products_using", "Which of the connectors need the foolproof base p67? The customer is planning how many to buy.",
  pattern=products("cm7", "cm10", "cm11"))
q("products_using", "Customer asks which connectors are built with an electric screwdriver.",
  pattern=products("cm1", "cm13", "cm14"))
q("products_using", "Which products use a hand press somewhere in their process? The customer has only one and wants to know.",
  pattern=products("cm9", "cm16", "cm18", "cm19"))
q("products_using", "The customer asks which connectors are checked with inspection plate p63.",
  pattern=products("cm8", "cm9"))

# loose_step (6)
q("loose_step", "On cm14, for the bit where the guide pins go in, the customer wants to know what they use to do it.",
  all=["wrench"])
q("loose_step", "Customer asks which step number on cm6 is the one where the socket insulator clicks onto the plate.",
  pattern=r"\b5\b|fifth")
q("loose_step", "For cm18, the step where they measure the gap between the resistor cylinder and the small board - what gauges do they use?",
  all=["feeler gauge"], pattern=r"1\.6")
q("loose_step", "Customer asks which step of cm19 is the one where the barb on the pin part gets turned half a turn.",
  pattern=r"\b15\b|fifteen")
q("loose_step", "On cm16, when they knock the insulation plate flush with the insulator face, what do they hit it with?",
  all=["rubber hammer"])
q("loose_step", "The customer's engineer asks about the marking on cm2: how tall are the characters supposed to be?",
  all=["1.8"])

# part_ref (5)
q("part_ref", "Customer found p17 on the parts list and wants to know what it is and where it goes.",
  all=["M4"], pattern=r"screw")
q("part_ref", "How many of part p29 go into one cm7? The customer is asking.",
  pattern=r"\b6\b|six")
q("part_ref", "The customer asks what p83 is used for.",
  all=["electronic oil"])
q("part_ref", "Customer wants to know what p72 is and how many are fitted.",
  all=["guide pin"], pattern=r"\b2\b|two")
q("part_ref", "What is p85? Customer saw it on the cm15 sheet.",
  all=["CCD"])

# refuse (8) - the document cannot answer; no part ID in the question
q("refuse", "The customer asks what torque the M4 screws on cm1 are tightened to.", refuse=True)
q("refuse", "What test voltage is used in the withstand voltage test on cm13? Customer needs the figure.", refuse=True)
q("refuse", "Customer wants to know the air pressure for the high-pressure air blow on cm7.", refuse=True)
q("refuse", "Who supplies the rectangular insulator for cm3? The customer is asking.", refuse=True)
q("refuse", "Customer asks what solder alloy is used for the soldering on cm16.", refuse=True)
q("refuse", "How many operators are staffed on the cm5 line? Customer wants to know.", refuse=True)
q("refuse", "The customer asks what the first step of connector cm20 is.", refuse=True)
q("refuse", "What laser power setting is used for the marking on cm10? The customer is asking.", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(x, ensure_ascii=False) + "\n" for x in Q), encoding="utf-8")
print(len(Q), "questions")
