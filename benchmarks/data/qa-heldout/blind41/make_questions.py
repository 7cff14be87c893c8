"""Write questions.jsonl for the blind41 held-out set (run: python make_questions.py).

Documents: docs/data_connector.txt (connectors cm1..cm19, prose) and docs/prv1.md (pressure
reducing valve prv1, markdown table with op codes, times and precedence). Written blind: the
engine was never run on these questions.
"""
import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(yes, no=()):
    """A pattern: every product in `yes` named as a whole word, none in `no`."""
    look = "".join(rf"(?=.*\b{p}\b)" for p in yes) + "".join(rf"(?!.*\b{p}\b)" for p in no)
    return {"pattern": "(?s)^" + look}


def sec(n):
    return {"pattern": rf"\b{n}\b"}


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "What's the opening operation on cm1?", all=["Install socket part"])
q("first_last", "cm13 - which step closes out the process?", all=["Withstand voltage test"])
q("first_last", "For the cm16 connector, what do the operators do first?", all=["Break off"])
q("first_last", "How does the cm19 build start?", all=["Carrier tape break-off"])
q("first_last", "Could you tell me the final operation in the cm14 routing?", all=["Withstand voltage test"])
q("first_last", "first op on cm4", all=["Laser marking"])

# product_tools (5)
q("product_tools", "Which tools does the operator need for the pressure reducing valve?",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "I'm kitting the cm16 station - what tooling and equipment do I have to put out?",
  all=["hand press", "rubber hammer", "soldering iron", "continuity tester"])
q("product_tools", "Equipment needed for cm17?",
  all=["go/no-go gauge", "test fixture", "automatic inspection equipment"])
q("product_tools", "What tools are called for when building connector cm13?",
  all=["electric screwdriver", "withstand voltage fixture"])
q("product_tools", "Please list the tools used across the cm18 process.",
  all=["feeler gauge", "pneumatic press", "hand press", "continuity tester"])

# product_parts (4): every part number the product's instructions mention
q("product_parts", "Give me the bill of materials for prv1 by part number.",
  ids=[f"p{i}" for i in range(201, 213)])
q("product_parts", "Which part numbers show up in the cm13 instructions?", ids=["p2", "p12", "p56", "p84"])
q("product_parts", "List every part number referenced in the assembly of cm1, please.",
  ids=["p2", "p17", "p23", "p30", "p44", "p46", "p53", "p54", "p55", "p65", "p76"])
q("product_parts", "What part numbers go into connector cm14?",
  ids=["p3", "p7", "p57", "p70", "p71", "p72", "p83", "p84"])

# before_after (8)
q("before_after", "On prv1, which operations feed directly into op 50?",
  all=["Install diaphragm", "Install spring seat"], none=["Tighten lock nut", "Install stem assembly"])
q("before_after", "Everything that has to be finished, directly or indirectly, before the diaphragm can be installed on the valve?",
  all=["Tighten lock nut", "Install stem assembly", "Insert valve stem", "Install stem O-ring", "Press-fit guide bushing"],
  none=["Install seat O-ring", "Install spring seat", "Pre-tighten bonnet"])
q("before_after", "prv1: what comes immediately after op 110?", all=["Tighten lock nut"],
  none=["Install spring assembly", "Pre-tighten bonnet"])
q("before_after", "Once the spring assembly is in on prv1, which operations can follow right away?",
  all=["Pre-tighten bonnet", "Apply torque"], none=["Install stem O-ring", "Install seat O-ring"])
q("before_after", "Which operations on the pressure reducing valve depend, all the way down the line, on inserting the valve stem?",
  all=["Install stem assembly", "Tighten lock nut", "Install diaphragm", "Install spring assembly",
       "Pre-tighten bonnet", "Apply torque"],
  none=["Install seat O-ring", "Press-fit valve seat", "Install spring seat", "Press-fit guide bushing"])
q("before_after", "What must be done before the valve seat is pressed in?", all=["Install seat O-ring"],
  none=["Install stem O-ring", "Install diaphragm"])
q("before_after", "In cm1, what's the next step after the insulator goes on?", all=["Install wire pressing frame"],
  none=["Install locking plate", "Install button"])
q("before_after", "On cm4, which step comes right before step 6?", all=["Install positioning plate"],
  none=["Install pin part", "Withstand voltage test"])

# times (6) - seconds, as the document states them
q("times", "How long does op 90 take on prv1?", **sec(138))
q("times", "Cycle time for installing the stem assembly?", **sec(147))
q("times", "What's the standard time of the first op on the valve, op 10?", **sec(124))
q("times", "How many seconds are allowed for applying the torque on prv1?", **sec(78))
q("times", "What's the total assembly time of prv1 if you add up all operations?", pattern=r"\b1,?135\b")
q("times", "Time for tightening the lock nut?", **sec(58))

# counts (6)
q("counts", "How many steps does the cm16 routing have?", pattern=r"\b28\b")
q("counts", "Number of operations on the pressure reducing valve?", pattern=r"\b12\b")
q("counts", "How many different part numbers does prv1 use?", pattern=r"\b12\b")
q("counts", "How many distinct tools are needed for prv1?", pattern=r"\b(4|four)\b")
q("counts", "cm19 - how many process steps in total?", pattern=r"\b23\b")
q("counts", "How many connector variants do these documents cover?", pattern=r"\b(19|nineteen)\b")

# products_using (6)
q("products_using", "Which products use the electric screwdriver?", **prods(["cm1", "cm13", "cm14"], ["cm2", "cm9"]))
q("products_using", "Where on the line do we need a hand press - which connectors?",
  **prods(["cm9", "cm16", "cm18", "cm19"], ["cm1", "cm13"]))
q("products_using", "Which connectors are built with screw p84?", **prods(["cm13", "cm14"], ["cm1", "cm2"]))
q("products_using", "p44 - which products consume it?", **prods(["cm1", "cm2", "cm3"], ["cm4", "cm5"]))
q("products_using", "What gets press-fitted with the automation equipment? Which products?",
  **prods(["cm2", "cm3"], ["cm4", "cm9"]))
q("products_using", "Which products is inspection plate p63 used on?", **prods(["cm8", "cm9"], ["cm2", "cm3"]))

# loose_step (6)
q("loose_step", "Where does the diaphragm get fitted on prv1?", all=["Install diaphragm"])
q("loose_step", "On the valve, which step handles the guide bushing?", all=["Press-fit guide bushing"])
q("loose_step", "cm14: at what point is the part dipped in oil?", all=["Immerse in electronic oil"])
q("loose_step", "In cm19, which step is where the wires get twisted?", all=["Twist wire"])
q("loose_step", "Where is the M6 thread checked on cm17?", all=["Thread inspection"])
q("loose_step", "When is the bonnet brought up to its specified torque on prv1?", all=["Apply torque"])

# part_ref (5)
q("part_ref", "What is p209?", all=["valve stem"])
q("part_ref", "What's part p211 and where does it go?", all=["guide bushing"])
q("part_ref", "Which step uses p49?", all=["TPA"])
q("part_ref", "What is p83 used for?", all=["electronic oil"])
q("part_ref", "p212 - what part is that?", all=["lock nut"])

# refuse (8): the documents do not state these; no part ID in the questions
q("refuse", "What torque value in Nm is the bonnet tightened to on prv1?", refuse=True)
q("refuse", "What colour is the diaphragm on the pressure reducing valve?", refuse=True)
q("refuse", "Who supplies the O-rings for prv1?", refuse=True)
q("refuse", "What does one cm7 connector cost to build?", refuse=True)
q("refuse", "What is the first step of connector cm25?", refuse=True)
q("refuse", "What's the assembly time of op 130 on prv1?", refuse=True)
q("refuse", "How many seconds does the laser marking take on cm2?", refuse=True)
q("refuse", "What air pressure is used for the high-pressure air blow on cm5?", refuse=True)

with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
    for row in Q:
        fh.write(json.dumps(row, ensure_ascii=False) + "\n")
print(len(Q))
