"""Write questions.jsonl for the held-out set blind449 (written blind; expectations from the document
docs/data_connector.txt and what `kb show <ID> --json` stores: document-order precedence, no times)."""
import json
from pathlib import Path


def every(*products: str) -> str:
    """A pattern the answer meets when it names every product, each as a whole word (cm1 is not cm13)."""
    return "^" + "".join(rf"(?=[\s\S]*\b{p}\b)" for p in products)


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "For cm1, which operation is done first?", all=["Install socket part"])
q("first_last", "what's the opening step on connector cm16", pattern=r"break[- ]off")
q("first_last", "I'm mapping cm19 to skills - what does the robot do first?", pattern=r"break[- ]off")
q("first_last", "Which operation closes out the cm13 process?", all=["withstand voltage"])
q("first_last", "last thing done on cm14?", all=["withstand voltage"])
q("first_last", "What is the final step for connector cm7?", all=["air blow"])

# product_tools (5)
q("product_tools", "Which tools does cm1 need?", all=["electric screwdriver"])
q("product_tools", "tools for cm13, all of them please", all=["electric screwdriver", "withstand voltage fixture"])
q("product_tools", "What equipment do I have to provide for the cm17 line?",
  all=["go/no-go", "test fixture", "DP series"])
q("product_tools", "List the tools used across the whole cm16 process.",
  all=["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"])
q("product_tools", "cm4 - what tooling/equipment shows up in its steps?", all=["press", "continuity tester"])

# product_parts (4)
q("product_parts", "Give me every part number that goes into cm1.",
  ids=["p44", "p76", "p23", "p54", "p55", "p2", "p30", "p53", "p46", "p65", "p17"])
q("product_parts", "which parts does connector cm13 use?", ids=["p12", "p56", "p2", "p84"])
q("product_parts", "What part numbers appear anywhere in the cm4 process?", ids=["p37", "p34", "p4", "p16", "p45"])
q("product_parts", "All the part numbers mentioned in the cm3 steps, incl. the inspection plate?",
  ids=["p35", "p32", "p44", "p51", "p60"])

# before_after (7) - document order only (the KB stores a chain)
q("before_after", "On cm1, what comes right after the wire pressing frames are put in?",
  all=["locking plate"], none=["Install button", "insulation button"])
q("before_after", "Everything that has to be finished on cm1 before the screws get tightened?",
  all=["socket part", "Install insulator", "wire pressing frame", "locking plate", "button", "insulation plate"],
  none=["air blow"])
q("before_after", "cm6: which step sits directly before the snap-fit?", all=["check"],
  none=["laser marking", "air blow"])
q("before_after", "After the CCD inspection on cm15, what's the next operation?", all=["TPA"],
  none=["Install positioning claw", "Laser marking"])
q("before_after", "once the guide pins are in on cm14, what is still left to do?",
  all=["air blow", "withstand voltage"], none=["snap-fit", "Install fastener", "electronic oil"])
q("before_after", "In cm2, which operation immediately precedes the laser marking?", all=["press-fit"],
  none=["template inspection", "air blow"])
q("before_after", "For cm5, what all happens before the laser marking step?",
  all=["socket part", "press-fit", "template inspection"], none=["air blow"])

# times (7) - the document states no times: refusals
q("times", "How long does step 3 of cm2 take?", refuse=True)
q("times", "What's the total cycle time for connector cm1?", refuse=True)
q("times", "how many seconds is the snap-fit on cm6", refuse=True)
q("times", "Time for the screw tightening on cm1, in seconds?", refuse=True)
q("times", "Roughly how many minutes does the whole cm16 assembly take?", refuse=True)
q("times", "What's the cycle time of the press-fit on cm8?", refuse=True)
q("times", "How long does the laser marking take on cm9?", refuse=True)

# counts (6)
q("counts", "How many steps are in the cm16 process?", pattern=r"\b28\b")
q("counts", "number of operations for cm18?", pattern=r"\b22\b")
q("counts", "How many positioning springs go into one cm12?", pattern=r"\b14\b|\bfourteen\b")
q("counts", "cm14 - how many threaded open socket parts per connector?", pattern=r"\b12\b|\btwelve\b")
q("counts", "How many positioning claws does a cm15 take?", pattern=r"\b3\b|\bthree\b")
q("counts", "How many different tools does cm13 call for?", pattern=r"\b2\b|\btwo\b")

# products_using (6)
q("products_using", "Which connectors need the electric screwdriver?", pattern=every("cm1", "cm13", "cm14"))
q("products_using", "Where is part p44 used? Which products?", pattern=every("cm1", "cm2", "cm3"))
q("products_using", "which products are press-fit with the automation equipment", pattern=every("cm2", "cm3"))
q("products_using", "What products use the foolproof base?", pattern=every("cm7", "cm10", "cm11"))
q("products_using", "Which of the connectors involve a hand press somewhere?",
  pattern=every("cm9", "cm16", "cm18", "cm19"))
q("products_using", "inspection plate p63 - which connectors is it used on?", pattern=every("cm8", "cm9"))

# loose_step (6)
q("loose_step", "On cm14, what do they dip the part in at the beginning?", all=["electronic oil"])
q("loose_step", "cm15: when the claws get checked under the camera, what device is used?",
  pattern=r"\bp85\b|CCD inspection device")
q("loose_step", "What do they knock the insulation plate flush with on cm16?", all=["rubber hammer"])
q("loose_step", "For cm7, which tooling is used for the spring check after snapping?", pattern=r"\bp59\b")
q("loose_step", "Which step number on cm19 is the heat shrink where the equipment gets preheated?",
  pattern=r"\b18\b")
q("loose_step", "What part numbers are involved when the springs get fitted on cm10?",
  ids=["p25", "p9", "p68", "p67"])

# part_ref (5)
q("part_ref", "what is p17 for?", pattern=r"\bM4\b|screw")
q("part_ref", "How many of p29 go into a cm7?", pattern=r"\b6\b|\bsix\b")
q("part_ref", "What's p83?", all=["electronic oil"])
q("part_ref", "p49 - what is that part and which product is it in?", all=["TPA"], pattern=r"\bcm15\b")
q("part_ref", "how many p72 do I need per connector", pattern=r"\b2\b|\btwo\b")

# refuse (8) - nothing in the document answers these; no part ID in the question
q("refuse", "What torque are the M4 screws on cm1 tightened to?", refuse=True)
q("refuse", "Who supplies the rectangular insulators for cm2?", refuse=True)
q("refuse", "What laser power setting is used for the marking on cm9?", refuse=True)
q("refuse", "What air pressure should the high-pressure air blow on cm7 run at?", refuse=True)
q("refuse", "What test voltage is applied in the withstand voltage test on cm13?", refuse=True)
q("refuse", "What's the part number of the hexagon nuts on cm13?", refuse=True)
q("refuse", "How many operators does the cm16 line need?", refuse=True)
q("refuse", "What is the first step of connector cm20?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(x) + "\n" for x in Q), encoding="utf-8")
print(len(Q), "questions")
