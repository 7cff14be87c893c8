"""Write questions.jsonl for the held-out set blind377 (written blind; see README.md).

Documents: docs/data_connector.txt (connectors cm1-cm19) and docs/data_valve.txt (valves cn1-cn19), copied
unchanged from benchmarks/data/assemplanner-paper/QA/. They state no times, and steps follow document order.
Run: python make_questions.py  (writes questions.jsonl next to this file)
"""
import json
from pathlib import Path


def every(*products: str) -> str:
    """A pattern that needs every product named as a whole word (so cm1 does not match cm13)."""
    return "".join(rf"(?=[\s\S]*\b{p}\b)" for p in products)


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "what's the very first thing done on connector cm16?", all=["break off"])
q("first_last", "Does cm14 finish with the high-pressure air blow like most of the connectors?", yes=False,
  all=["withstand voltage"])
q("first_last", "Last operation on the relief valve cn9, please.", all=["lock nut"])
q("first_last", "How does the cn5 check valve start - which op comes first?", all=["valve core"])
q("first_last", "For cn18, what's the final step before it's done?", all=["torque"])
q("first_last", "which operation opens the routing for connector cm1?", all=["socket part"])

# product_tools (5)
q("product_tools", "What tools do I need on the bench to build cn1?",
  all=["O-ring tool", "general tool", "thread tightening tool", "O-ring installation tool"])
q("product_tools", "list the tools used for check valve cn5",
  all=["general tool", "pressing tool", "O-ring installation tool"], none=["thread tightening"])
q("product_tools", "Which tools does the cm13 connector call for?",
  all=["electric screwdriver", "withstand voltage fixture"])
q("product_tools", "cm17 - what equipment and gauges are used across the whole process?",
  all=["go/no-go gauge", "test fixture", "DP series automatic inspection equipment"])
q("product_tools", "tools for cn12?", all=["O-ring tool", "general tool", "thread tool"],
  none=["thread tightening"])

# product_parts (4)
q("product_parts", "Give me the full parts list for connector cm13.", ids=["p12", "p56", "p2", "p84"])
q("product_parts", "which part numbers go into cn1?", ids=["p175", "p111", "p113", "p109", "p115", "p167"])
q("product_parts", "What components does the cn7 valve consist of?", ids=["p93", "p152", "p147", "p129", "p101"])
q("product_parts", "I need every part number for cn19, all steps.",
  ids=["p174", "p126", "p180", "p163", "p173", "p164"])

# before_after (7)
q("before_after", "On cn10, what comes right after the torque is applied?", all=["adjusting pin"])
q("before_after", "what step is done just before the lock nut goes on in cn9?", all=["adjusting screw seat"])
q("before_after", "Before you can press-fit the threaded plug on cn5, what has to be done already?",
  all=["valve core", "valve seat"], none=["O-ring"])
q("before_after", "cm15: what follows the CCD inspection?", all=["TPA"])
q("before_after", "What's the step immediately ahead of the snap-fit on cm10?", all=["pre-snap"])
q("before_after", "Everything that has to happen before the conical valve core goes into cn18?", all=["O-ring"],
  none=["Install plug", "Apply torque"])
q("before_after", "In cm4, is the laser marking done before the contacts are put in?", yes=True)

# times (7): the documents give no times -> refusals
q("times", "How long does the final O-ring step on cn1 take?", refuse=True)
q("times", "What's the total assembly time for connector cm13?", refuse=True)
q("times", "how many seconds is step 4 of cn10?", refuse=True)
q("times", "Cycle time for the press-fit on cm2?", refuse=True)
q("times", "Which is quicker to build, cn3 or cn4, going by the step times?", refuse=True)
q("times", "How many minutes does laser marking take on cm7?", refuse=True)
q("times", "What's the longest step in cn9 in terms of time?", refuse=True)

# counts (6)
q("counts", "How many steps are there in the cm16 process?", pattern=r"\b28\b|twenty[- ]eight")
q("counts", "Does cm18 have more steps than cm19?", yes=False)
q("counts", "how many positioning springs go into one cm12?", pattern=r"\b14\b|fourteen")
q("counts", "How many different tools are used on cn5?", pattern=r"\b3\b|three")
q("counts", "Number of O-rings fitted on cn18?", pattern=r"\b3\b|three")
q("counts", "Step count for cm2 and for cm3?", pattern=r"^(?=[\s\S]*(\b6\b|six))(?=[\s\S]*(\b5\b|five))")

# products_using (6)
q("products_using", "Which products use a rubber hammer?", pattern=every("cm16"))
q("products_using", "what connectors need the electric screwdriver?", pattern=every("cm1", "cm13", "cm14"))
q("products_using", "Where is O-ring p175 used?", pattern=every("cn1", "cn9", "cn11", "cn12", "cn13", "cn16"))
q("products_using", "which valves take the p172 O-ring?", pattern=every("cn2", "cn16", "cn17"))
q("products_using", "Which products use the foolproof base p67?", pattern=every("cm7", "cm10", "cm11"))
q("products_using", "What products is a hand press used on?", pattern=every("cm9", "cm16", "cm18", "cm19"))

# loose_step (6)
q("loose_step", "cn10 - which step number is the one where the little pin gets pushed through the connecting rod?",
  pattern=r"\b10\b")
q("loose_step", "At which step of cm14 do they dunk the part in oil?", pattern=r"\b2\b")
q("loose_step", "what tool do you use on cn5 when the seal is put on the valve seat end face?",
  all=["O-ring installation tool"])
q("loose_step", "In cn9, when the spring is set on the spring seat, which spring is that?", all=["HT-01-024-B"])
q("loose_step", "cm18: which fixture is used when pressing in the signal contacts?", ids=["p82"])
q("loose_step", "On cn10, which parts are involved where the steel ball gets pressed into the spring seat?",
  ids=["p181", "p140"])

# part_ref (5)
q("part_ref", "what is p17 for?", all=["screw"], pattern=every("cm1"))
q("part_ref", "How many of part p27 go into a cm6 altogether?", pattern=r"\b4\b|four")
q("part_ref", "What is p113?", all=["valve core"])
q("part_ref", "p161 - what is it and which products use it?", all=["spring"], pattern=every("cn14", "cn15"))
q("part_ref", "how many p157 does cn10 need?", pattern=r"\b2\b|two")

# refuse (8): the documents cannot answer these (no part ID in the question)
q("refuse", "What torque value is specified for the apply torque step on cn1?", refuse=True)
q("refuse", "Who supplies the O-rings for cn2?", refuse=True)
q("refuse", "What's the unit cost of a cm8 connector?", refuse=True)
q("refuse", "How many operators does the cm18 line need?", refuse=True)
q("refuse", "What material is the cn11 valve housing made of?", refuse=True)
q("refuse", "How is connector cm25 assembled?", refuse=True)
q("refuse", "What air pressure is used for the high-pressure air blow on cm3?", refuse=True)
q("refuse", "What is the part number of the hexagon nuts in cm13?", refuse=True)

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    out.write_text("".join(json.dumps(r) + "\n" for r in Q))
    print(f"{len(Q)} questions -> {out}")
