"""Write questions.jsonl of the blind536 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` reads them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "What's the very first job on the RRP5 return pulley?", all=["Press bearing into pulley"])
q("first_last", "Which operation closes out the DCK9 routing?", all=["Cable pull test"])
q("first_last", "tgd3 - where do we start?", all=["Set drum body"])
q("first_last", "What is the last thing done to an LEP6 before it leaves the cell?", all=["Rotation check"])
q("first_last", "Final step for the twin-groove drum TGD3?", all=["Run-out check"])
q("first_last", "How does the DCK9 cartridge assembly begin?", all=["Load drum housing"])

# product_tools (5)
q("product_tools", "List every tool I need at the station for RRP5.",
  all=["bearing press", "guard clip tool", "grease dispenser", "torque wrench", "spin tester"])
q("product_tools", "what tooling does the DCK9 cable drum cartridge call for?",
  all=["housing nest", "drum gripper", "spring hook", "cable winding machine", "grease dispenser",
       "torque driver", "pull tester"])
q("product_tools", "Give me all the tools used to build TGD3.",
  all=["assembly mandrel", "bearing press", "bushing press", "nipple pliers", "torque driver", "dial gauge"])
q("product_tools", "Which tools are needed for the lift-rail end pulley LEP6?",
  all=["rail fixture", "bearing press", "rivet gun", "torque wrench", "grease dispenser", "spin tester"])
q("product_tools", "Does the DCK9 cartridge need a torque driver anywhere?", yes=True)

# product_parts (4)
q("product_parts", "What parts make up an RRP5?",
  ids=["p14280", "p14281", "p14282", "p14284", "p14285", "p14286"])
q("product_parts", "Bill of materials for DCK9 please", ids=["p14287", "p14288", "p14289", "p14290", "p14291", "p14292"])
q("product_parts", "which components go into the TGD3 drum?",
  ids=["p14293", "p14281", "p14294", "p14295", "p14296", "p14297", "p14292"])
q("product_parts", "I need the full part list of LEP6.", ids=["p14298", "p14280", "p14281", "p14299", "p14284", "p14286"])

# before_after (7)
q("before_after", "Which steps feed straight into mounting the pulley on the bracket on RRP5?",
  all=["Grease groove", "Insert shoulder bolt"], none=["Spin test"])
q("before_after", "Once the drum body is set on the mandrel for TGD3, what can start next?",
  all=["Press in ball bearing", "Insert drive bushing", "Hook cable nipples"], none=["Run-out check", "Screw on end cover"])
q("before_after", "Everything that has to be done, directly or indirectly, before the end cover gets screwed on TGD3?",
  all=["Set drum body", "Press in ball bearing", "Insert drive bushing", "Hook cable nipples", "Fit damper ring"],
  none=["Run-out check"])
q("before_after", "On LEP6, does riveting the cable stop have to wait for the pulley wheel to be fitted?", yes=False)
q("before_after", "LEP6: what does bolting the pulley to the bracket wait on?",
  all=["Fit pulley wheel", "Rivet cable stop"], none=["Grease pulley", "Rotation check"])
q("before_after", "In DCK9, what comes right after the lift cables are wound on?",
  all=["Grease cable exits"], none=["Load drum housing", "Fit spiral spring"])
q("before_after", "Does the RRP5 spin test depend, even indirectly, on the cable guard being clipped on?", yes=True)

# times (7)
q("times", "How long is step 4 on DCK9?", pattern=r"\b75\b")
q("times", "Total cycle time of the RRP5 routing, all steps added up?", pattern=r"\b265\b")
q("times", "How much time does greasing the groove take on RRP5?", pattern=r"\b20\b")
q("times", "LEP6 rotation check - how many seconds is that?", pattern=r"\b120\b|\b2 ?min")
q("times", "sum of all the step times for DCK9?", pattern=r"\b245\b")
q("times", "What's the total work content of one LEP6 in seconds?", pattern=r"\b360\b|\b6 ?min")
q("times", "How long does step 6 on the RRP5 take?", pattern=r"\b90\b|1\.5 ?min")

# counts (6)
q("counts", "How many steps in the DCK9 routing?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many operations does LEP6 have?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many different part numbers does TGD3 use?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many distinct tools are used on RRP5?", pattern=r"\b5\b|\bfive\b")
q("counts", "How many M4 screws go into one DCK9?", pattern=r"\b4\b|\bfour\b")
q("counts", "number of steps for the twin-groove cable drum TGD3?", pattern=r"\b7\b|\bseven\b")

# products_using (6)
q("products_using", "Which products use the bearing press?", all=["RRP5", "TGD3", "LEP6"], none=["DCK9"])
q("products_using", "Where do we need the grease dispenser?", all=["RRP5", "DCK9", "LEP6"], none=["TGD3"])
q("products_using", "Which products is p14281 built into?", all=["RRP5", "TGD3", "LEP6"], none=["DCK9"])
q("products_using", "Which assemblies call for the torque driver?", all=["DCK9", "TGD3"], none=["RRP5", "LEP6"])
q("products_using", "What products take the M4 screws?", all=["DCK9", "TGD3"], none=["RRP5", "LEP6"])
q("products_using", "the spin tester - which products is it used on?", all=["RRP5", "LEP6"], none=["DCK9", "TGD3"])

# loose_step (6)
q("loose_step", "On RRP5, what tool is used for the bit where the guard gets clipped onto the rim?",
  all=["guard clip tool"])
q("loose_step", "In DCK9, which operation is the one where the spring gets pretensioned?", all=["Fit spiral spring"])
q("loose_step", "TGD3: when the rubber ring goes over the bushing, what tool do they use?", all=["assembly mandrel"])
q("loose_step", "LEP6, how long does riveting the stop onto the bracket take?", pattern=r"\b30\b|0\.5 ?min")
q("loose_step", "On DCK9, how long is the bit where the cover goes on and gets screwed down?", pattern=r"\b40\b")
q("loose_step", "TGD3 - what do we measure how true the grooves run with?", all=["dial gauge"])

# part_ref (5)
q("part_ref", "What is p14299 for?", all=["cable stop"])
q("part_ref", "How many of p14292 go into one TGD3?", pattern=r"\b4\b|\bfour\b")
q("part_ref", "p14295 - what is that part and where is it used?", all=["cable nipple", "TGD3"])
q("part_ref", "Which step puts p14290 into the DCK9?", all=["Fit spiral spring"])
q("part_ref", "What is part p14285?", all=["mounting bracket"])

# refuse (8): the documents cannot answer these
q("refuse", "How long does the TGD3 run-out check take?", refuse=True)
q("refuse", "What's the total cycle time of the TGD3 drum?", refuse=True)
q("refuse", "What torque is the lock nut on RRP5 tightened to?", refuse=True)
q("refuse", "Who supplies the cable drum used in DCK9?", refuse=True)
q("refuse", "How many LEP6 units per shift does cell 2 turn out?", refuse=True)
q("refuse", "Which grease grade goes on the DCK9 cable exits?", refuse=True)
q("refuse", "What does the spiral spring cost?", refuse=True)
q("refuse", "Which operators are qualified to run the cable winding machine?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for row in Q:
            f.write(json.dumps(row) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
