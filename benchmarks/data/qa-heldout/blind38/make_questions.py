"""Write questions.jsonl for the blind38 held-out set (valves cn1-cn19, connectors cm1-cm19).

Written blind: from the two documents in docs/ and `kb show` of their products only; the engine was never run.
Run: python3 make_questions.py  (writes questions.jsonl next to this file)
"""
import json
from pathlib import Path

Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (7)
q("first_last", "On cn3, what's the operator's very first job?", all=["steel ball"], none=["Apply torque"])
q("first_last", "What is the closing operation on the cn7 check valve?", all=["valve sleeve"], none=["Install O-ring"])
q("first_last", "Which step finishes off the cn9 relief valve?", all=["lock nut"])
q("first_last", "For valve cn18, what do we do last?", all=["torque"], none=["Install plug"])
q("first_last", "Last thing that happens to connector cm2 before it leaves the station?", all=["air blow"])
q("first_last", "How does the cm4 connector build start - what's step one?", all=["laser marking"])
q("first_last", "What's the final operation for cm13?", all=["withstand voltage"], none=["air blow"])

# product_tools (6)
q("product_tools", "Which tools does the cn1 line need?",
  all=["O-ring tool", "general tool", "thread tightening tool", "O-ring installation tool"])
q("product_tools", "What tooling should I lay out for building cn5?",
  all=["general tool", "pressing tool", "O-ring installation tool"], none=["thread tightening"])
q("product_tools", "cn14 - what tools are used on it?", all=["general tool", "pressing tool"], none=["O-ring", "thread"])
q("product_tools", "List the tools the cn12 valve is assembled with.",
  all=["O-ring tool", "general tool", "thread tool"], none=["thread tightening"])
q("product_tools", "Tools required for the cn18 assembly?",
  all=["O-ring tool", "general tool", "thread tightening tool"], none=["pressing"])
q("product_tools", "What equipment do the operators use when they build connector cm13?",
  all=["electric screwdriver", "withstand voltage fixture"])

# product_parts (5)
q("product_parts", "Give me the bill of materials for cn1.", ids=["p175", "p111", "p113", "p109", "p115", "p167"])
q("product_parts", "Which part numbers go into a cn5 check valve?", ids=["p118", "p122", "p116", "p120", "p178"])
q("product_parts", "What components make up cn14?", ids=["p161", "p158", "p159", "p160"])
q("product_parts", "I need the part list for valve cn18, please.", ids=["p94", "p148", "p92", "p95", "p100", "p146"])
q("product_parts", "What parts does the cn8 build consume?", ids=["p178", "p127", "p122", "p128", "p130"])

# before_after (9)
q("before_after", "On cn1, once the valve core is in (step 2), what's the next job?",
  all=["spring"], none=["Install plug", "Install O-ring"])
q("before_after", "What has to be done on cn9 right before the lock nut goes on?",
  all=["adjusting screw seat"], none=["Component assembly"])
q("before_after", "For cn7, which operations come ahead of installing the valve seat?",
  all=["O-ring", "spring", "valve core"], none=["Install valve sleeve"])
q("before_after", "cn3: everything that follows step 2?",
  all=["Rotate valve seat", "torque", "O-ring"], none=["steel ball"])
q("before_after", "After the threaded plug is press-fitted on cn5, what comes next?",
  all=["O-ring"], none=["valve core"])
q("before_after", "Which step is immediately before Apply torque in the cn10 process?",
  all=["connecting rod"], none=["adjusting pin"])
q("before_after", "On connector cm6, what follows directly after the snap-fit?",
  all=["claw check tooling"], none=["air blow"])
q("before_after", "Is the spring put in before the valve core on cn13?", yes=False)
q("before_after", "What all happens on cn19 before step 4?",
  all=["O-ring"], none=["Pre-tighten", "Apply torque"])

# counts (7)
q("counts", "How many steps are there in the cn10 routing?", pattern=r"\b12\b|twelve")
q("counts", "cn14 has how many operations?", pattern=r"\b4\b|four")
q("counts", "How many different part numbers does cn1 use?", pattern=r"\b6\b|six")
q("counts", "How many distinct tools does building cn5 take?", pattern=r"\b3\b|three")
q("counts", "How many of the valves are relief valves?", pattern=r"\b2\b|two")
q("counts", "How many positioning springs go into one cm12?", pattern=r"\b14\b|fourteen")
q("counts", "Count the O-rings fitted on cn18.", pattern=r"\b3\b|three")

# products_using (8)
q("products_using", "Which products need the pressing tool?",
  all=["cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"], none=["cn18", "cn13"])
q("products_using", "Which valve is put together with the thread tool?", all=["cn12"], none=["cn13", "cn11"])
q("products_using", "Where is part p175 used?",
  all=["cn1", "cn9", "cn11", "cn12", "cn13", "cn16"], none=["cn2", "cn17"])
q("products_using", "Which connectors get screwed together with an electric screwdriver?",
  all=["cm1", "cm13", "cm14"], none=["cm15"])
q("products_using", "On which connectors do we run the claw check tooling?",
  all=["cm6", "cm7", "cm10", "cm11", "cm12"])
q("products_using", "Which valves have a steel ball fitted?",
  all=["cn3", "cn4", "cn10", "cn11", "cn12", "cn14", "cn15", "cn17"], none=["cn13", "cn16"])
q("products_using", "What products is the hand press used on?", all=["cm9", "cm16", "cm18", "cm19"], none=["cm8"])
q("products_using", "Which products take conical spring p122?", all=["cn5", "cn8"], none=["cn6", "cn7"])

# loose_step (7)
q("loose_step", "On cn9, which step handles the retaining ring?", ids=["p165"])
q("loose_step", "Where does the connecting rod get screwed in on cn10?", all=["connecting rod"], ids=["p144"])
q("loose_step", "At what point is the valve sleeve pressed home on cn7?", ids=["p147"], none=["Install spring"])
q("loose_step", "Where does the pin get pressed into the body on cn14?", ids=["p160"])
q("loose_step", "Which step on cn10 puts the ball in?", ids=["p181", "p140"])
q("loose_step", "When does the conical valve core go in on cn18?", ids=["p100", "p148"])
q("loose_step", "On cm15, where are the claws checked under the camera?", all=["CCD"], ids=["p85"])

# part_ref (6)
q("part_ref", "What is p165?", all=["retaining ring"])
q("part_ref", "What kind of part is p143?", all=["conical spring"])
q("part_ref", "Tell me about p97 - what is it and where is it fitted?", all=["lock nut", "cn9"])
q("part_ref", "What does part number p84 refer to?", all=["pan head screw"])
q("part_ref", "p152 - which part is that and which product uses it?", all=["conical spring", "cn7"])
q("part_ref", "How many of p157 go into one cn10?", all=["set screw"], pattern=r"\b2\b|two")

# refuse (10): not stated in the documents; no part ID in any of these
q("refuse", "What torque value should be applied at the torque step on cn1?", refuse=True)
q("refuse", "What colour are the O-rings used on cn2?", refuse=True)
q("refuse", "Who supplies the springs for cn13?", refuse=True)
q("refuse", "How much does one cn4 valve cost to build?", refuse=True)
q("refuse", "What's the first step for product cn25?", refuse=True)
q("refuse", "Which tools are used on connector cm30?", refuse=True)
q("refuse", "What happens in step 9 of cn5?", refuse=True)
q("refuse", "How many seconds does step 3 of cn8 take?", refuse=True)
q("refuse", "What's the total assembly time for connector cm3?", refuse=True)
q("refuse", "What material is the valve housing of cn1 made of?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(x) + "\n" for x in Q), encoding="utf-8")
if __name__ == "__main__":
    from collections import Counter

    print(len(Q), dict(Counter(x["category"] for x in Q)))
