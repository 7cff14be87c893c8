"""Write questions.jsonl for the held-out set blind550 (written blind, see README.md).

The document is the paper's own connector file (docs/data_connector.txt, copied unchanged): 19 connectors
cm1-cm19, steps in document order, no times, no stated predecessors. Times are asked only as refusals;
before/after only in document-order terms (the KB stores a chain in document order).
Run: python make_questions.py  (writes questions.jsonl next to this file)
"""
import json
from pathlib import Path


def products(want, avoid=()):
    """Whole-word pattern: every product in `want` named, none in `avoid`."""
    ahead = "".join(rf"(?=.*\b{p}\b)" for p in want)
    not_ahead = "".join(rf"(?!.*\b{p}\b)" for p in avoid)
    return rf"(?s)^{ahead}{not_ahead}"


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# --- first_last (6)
q("first_last", "What is the very first operation in the cm16 process?", all=["Break off"])
q("first_last", "Which step closes out the assembly of cm13?", all=["Withstand voltage test"])
q("first_last", "How does the cm5 routing start?", all=["Install socket part"])
q("first_last", "cm14 - what's the final step?", all=["Withstand voltage test"])
q("first_last", "Please confirm: is laser marking the first operation on connector cm2?", yes=False)
q("first_last", "What do operators do first when building cm19?", all=["Carrier tape break"])

# --- product_tools (5)
q("product_tools", "Which tools and test equipment are needed for cm17?",
  all=["go/no-go gauge", "test fixture", "DP series"])
q("product_tools", "What tools does the cm13 connector need?",
  all=["electric screwdriver", "withstand voltage fixture"])
q("product_tools", "List every tool used across the whole cm16 process.",
  all=["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"])
q("product_tools", "Audit check: does the cm14 process call for a wrench?", yes=True)
q("product_tools", "What tooling is required to build cm8?", all=["pneumatic press", "inspection plate"])

# --- product_parts (4)
q("product_parts", "List all the parts for cm13.", ids=["p12", "p56", "p2", "p84"])
q("product_parts", "Which part numbers make up connector cm4?", ids=["p37", "p34", "p4", "p16", "p45"])
q("product_parts", "What components are assembled into cm3, not counting the inspection tooling?",
  ids=["p35", "p32", "p44", "p51"])
q("product_parts", "Give me the bill of materials for cm12.", ids=["p26", "p50", "p42"])

# --- before_after (7): document order, the only order the file gives
q("before_after", "On cm1, what has to be finished before the screws are installed?",
  all=["socket part", "Install insulator", "wire pressing frame", "locking plate", "button", "insulation plate"],
  none=["air blow"])
q("before_after", "What is done directly after the guide pins go in on cm14?",
  all=["air blow"], none=["Snap-fit", "Install fastener"])
q("before_after", "For cm13, does the withstand voltage test come after the high-pressure air blow?", yes=True)
q("before_after", "Which operation immediately precedes the laser marking on cm2?",
  all=["Press-fit"], none=["Template inspection"])
q("before_after", "What must happen before the plug TPA insulator is fitted on cm15?",
  all=["Laser marking", "positioning claw", "CCD inspection"], none=["air blow"])
q("before_after", "In the cm5 sequence, is the template inspection carried out before the laser marking?", yes=True)
q("before_after", "Once the positioning plate has been pressed on cm4, which steps are still left?",
  all=["Continuity test", "Withstand voltage test", "Template inspection", "air blow"],
  none=["Install pin part", "Laser marking"])

# --- times (7): the document gives no times at all -> refusals
q("times", "How many seconds does the snap-fit take on cm12?", refuse=True)
q("times", "What's the total assembly time for cm1?", refuse=True)
q("times", "Cycle time of the laser marking on cm4?", refuse=True)
q("times", "How long is step 3 of cm8?", refuse=True)
q("times", "What is the total work content of cm14 in minutes?", refuse=True)
q("times", "How much time is allowed for the CCD inspection on cm15?", refuse=True)
q("times", "Is the press-fit on cm3 done in under 30 seconds?", refuse=True)

# --- counts (6)
q("counts", "How many steps does the cm16 process have?", pattern=r"\b28\b|twenty-eight")
q("counts", "Number of operations listed for cm18?", pattern=r"\b22\b|twenty-two")
q("counts", "How many positioning springs are fitted on cm12?", pattern=r"\b14\b|fourteen")
q("counts", "How many different tools does cm17 use?", pattern=r"\b3\b|three")
q("counts", "Counting both spring steps, how many positioning springs does one cm6 take in total?",
  pattern=r"\b4\b|four")
q("counts", "Is it correct that cm7 has seven operations?", yes=False)

# --- products_using (6)
q("products_using", "Which connectors use an electric screwdriver?",
  pattern=products(["cm1", "cm13", "cm14"], ["cm4", "cm16", "cm18"]))
q("products_using", "Which products need the withstand voltage fixture?",
  pattern=products(["cm13", "cm14"], ["cm4"]))
q("products_using", "Where is the foolproof base used?", pattern=products(["cm7", "cm10", "cm11"]))
q("products_using", "Which connectors are pressed on a hand press?",
  pattern=products(["cm9", "cm16", "cm18", "cm19"]))
q("products_using", "In which products is inspection plate p63 used?",
  pattern=products(["cm8", "cm9"], ["cm2", "cm3"]))
q("products_using", "Which connectors are checked with inspection plate p60?",
  pattern=products(["cm2", "cm3"], ["cm8", "cm9"]))

# --- loose_step (6): a step found by loose wording of its operation
q("loose_step", "On cm15, which step is the one where the claws get checked under the camera?", all=["CCD"])
q("loose_step", "Which step number on cm14 is the oil dip?", pattern=r"\b2\b|second")
q("loose_step", "For cm16, what gets knocked flush with the rubber hammer?", all=["insulation plate"])
q("loose_step", "cm19: what's the step called where the barb of the pin part gets turned half a turn?",
  all=["Twist wire"])
q("loose_step", "On cm18, what do they use to check the gap between the resistor cylinder and the small board?",
  all=["feeler gauge"])
q("loose_step", "At what temperature are the stripped wires tinned on cm16?", pattern=r"420")

# --- part_ref (5)
q("part_ref", "What is p17 for?", all=["screw"], pattern=r"\bcm1\b")
q("part_ref", "How many of part p29 go into one cm7?", pattern=r"\b6\b|six")
q("part_ref", "what is p72", all=["guide pin"])
q("part_ref", "How many p12 are installed on cm13?", pattern=r"\b12\b|twelve")
q("part_ref", "What part is p49 and which connector is it in?", all=["TPA"], pattern=r"\bcm15\b")

# --- refuse (8): the document does not say; no part ID in the question
q("refuse", "Who supplies the rectangular insulators used on cm2?", refuse=True)
q("refuse", "What torque are the M4 screws on cm1 tightened to?", refuse=True)
q("refuse", "What test voltage is applied in the withstand voltage test on cm13?", refuse=True)
q("refuse", "How many operators work on the cm18 line?", refuse=True)
q("refuse", "What batch size is cm9 produced in?", refuse=True)
q("refuse", "Which station does the snap-fit of cm10 run on?", refuse=True)
q("refuse", "What reject rate is accepted at the CCD inspection of cm15?", refuse=True)
q("refuse", "What are the assembly steps for connector cm20?", refuse=True)

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    out.write_text("".join(json.dumps(x) + "\n" for x in Q), encoding="utf-8")
    print(len(Q), "questions ->", out)
