"""Write questions.jsonl of the blind566 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last
q("first_last", "What's the very first job on the WAP58 pivot?", all=["Clamp pivot housing"])
q("first_last", "Which operation closes out the WBA71 adapter routing?", all=["Pull-off test"])
q("first_last", "rph24 - where does the assembly start?", all=["Clamp pivot head"])
q("first_last", "Last thing done to an FHA36 before it leaves the station?", all=["Release force check"])
q("first_last", "What are the final operations for WAP58 and for RPH24?",
  all=["Rotation torque test", "Fit cover cap"])
q("first_last", "First operations of WBA71 and FHA36, please", all=["Load adapter body", "Load hook shell"])

# product_tools
q("product_tools", "List all the tools needed to build a WAP58.",
  all=["pivot fixture", "bushing press", "grease gun", "seal driver", "shaft guide", "torque wrench",
       "torque tester"])
q("product_tools", "What tooling does the rear wiper pivot head RPH24 call for?",
  all=["pivot fixture", "bushing press", "O-ring cone", "grease gun", "torque wrench", "cap press"],
  none=["cap pusher"])
q("product_tools", "which tools are on the FHA36 work instruction",
  all=["shell fixture", "pin press", "cap pusher", "clip fixture", "laser marker", "force gauge"],
  none=["cap press"])
q("product_tools", "Tools I need at the station for WBA71?",
  all=["adapter nest", "pin press", "clip fixture", "pad pusher", "grease gun", "force gauge"])
q("product_tools", "Which tools do WAP58 and RPH24 have in common?",
  all=["pivot fixture", "bushing press", "grease gun", "torque wrench"],
  none=["seal driver", "shaft guide", "torque tester", "O-ring cone", "cap press"])

# product_parts
q("product_parts", "Give me every part number that goes into WAP58.",
  ids=["p14780", "p14781", "p14782", "p14783", "p14784", "p14785"])
q("product_parts", "What's on the bill of materials for RPH24?",
  ids=["p14794", "p14782", "p14796", "p14795", "p14785", "p14797"])
q("product_parts", "Which parts make up the FHA36 hook adapter?",
  ids=["p14798", "p14789", "p14799", "p14791"])
q("product_parts", "What parts do the WBA71 and the FHA36 share?", ids=["p14789", "p14791"])

# before_after
q("before_after", "On WAP58, what has to be finished before the pivot shaft goes in?",
  all=["Grease bushings", "Press shaft seal"], none=["Tighten pivot nut", "Rotation torque test"])
q("before_after", "On the WAP58, must the bushings be pressed before the pivot nut gets tightened?", yes=True)
q("before_after", "After the seal is pressed in on WAP58, which operations still follow, right through to the end?",
  all=["Insert pivot shaft", "Tighten pivot nut", "Rotation torque test"],
  none=["Grease bushings", "Press bushings", "Clamp pivot housing"])
q("before_after", "RPH24: what's done straight after the O-rings go on?",
  all=["Insert spindle"], none=["Tighten spindle nut", "Press bushing"])
q("before_after", "Before the hinge gets greased on WBA71, what all has to be done, back to the very start?",
  all=["Load adapter body", "Press spring pin", "Snap locking clip", "Fit damping pad"],
  none=["Fit adapter cover", "Pull-off test"])
q("before_after", "Does laser marking the size code on FHA36 depend on the spring pins being pressed first?",
  yes=False)
q("before_after", "Which operations does the FHA36 release force check wait on directly?",
  all=["Snap locking clip", "Laser mark size code"])

# times
q("times", "How long does the rotation torque test on WAP58 take?", pattern=r"\b90\b|1\.5 min")
q("times", "Total assembly time for one WAP58?", pattern=r"\b320\b|5 min 20|5\.33")
q("times", "How long is op 40 on the WBA71 sheet?", pattern=r"\b30\b")
q("times", "Add up the WBA71 times for me - what's the total?", pattern=r"\b160\b")
q("times", "RPH24: how much time goes into tightening the spindle nut?", pattern=r"\b60\b|\b1 min")
q("times", "If we build one WAP58 and one RPH24, how long is that combined?", pattern=r"\b510\b|8\.5 min|8 min 30")
q("times", "Is a WBA71 adapter quicker to build than an RPH24 pivot head?", yes=True)

# counts
q("counts", "How many steps are there in the WAP58 routing?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many operations do FHA36 and RPH24 have between them?", pattern=r"\b12\b|\btwelve\b")
q("counts", "How many different tools does the WBA71 line need?", pattern=r"\b6\b|\bsix\b")
q("counts", "how many distinct part numbers are on the RPH24 instruction", pattern=r"\b6\b|\bsix\b")
q("counts", "How many spring pins go into one FHA36?", pattern=r"\b2\b|\btwo\b")
q("counts", "Counting both bushings, how many pieces go into a single WAP58?", pattern=r"\b7\b|\bseven\b")

# products_using
q("products_using", "Which products need the grease gun?",
  pattern=both("WAP58", "WBA71", "RPH24"), none=["FHA36"])
q("products_using", "Where is the pin press used?", pattern=both("WBA71", "FHA36"), none=["WAP58", "RPH24"])
q("products_using", "Which of our products go through the torque wrench?",
  pattern=both("WAP58", "RPH24"), none=["WBA71", "FHA36"])
q("products_using", "Which assemblies take part p14785?", pattern=both("WAP58", "RPH24"), none=["WBA71", "FHA36"])
q("products_using", "Which products have the locking clip p14791 in them?",
  pattern=both("WBA71", "FHA36"), none=["WAP58", "RPH24"])
q("products_using", "What products is the force gauge needed for?",
  pattern=both("WBA71", "FHA36"), none=["WAP58", "RPH24"])

# loose_step
q("loose_step", "On WAP58, which step is the one where the seal gets knocked into the top of the housing?",
  all=["Press shaft seal"])
q("loose_step", "What's the operation on WBA71 where the cover gets clicked over the clip, and with what tool?",
  all=["Fit adapter cover", "clip fixture"])
q("loose_step", "On RPH24, the bit where the shaft is greased and pushed up through from underneath - what tool is that?",
  all=["grease gun"], none=["torque wrench"])
q("loose_step", "Which FHA36 step puts the size code on?", all=["Laser mark size code"])
q("loose_step", "How long is the WAP58 step where the nut gets run down on the shaft thread?", pattern=r"\b35\b")
q("loose_step", "Which part goes in at the WBA71 step where the rubber pad is pushed in under the hook?",
  ids=["p14792"])

# part_ref
q("part_ref", "What is p14783 for?", all=["shaft seal"])
q("part_ref", "How many of part p14799 does an FHA36 take?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "How many p14782 bushings does one WAP58 need?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "Which RPH24 step uses p14797?", all=["Fit cover cap"])
q("part_ref", "what's p14790", all=["adapter body"])

# refuse (no part ID in any)
q("refuse", "How long does the FHA36 release force check take?", refuse=True)
q("refuse", "What's the total build time of an FHA36?", refuse=True)
q("refuse", "What torque should the WAP58 pivot nut be tightened to?", refuse=True)
q("refuse", "Which grease grade goes on the WBA71 hinge?", refuse=True)
q("refuse", "What's the minimum release force the WBA71 pull-off test has to reach?", refuse=True)
q("refuse", "Who supplies the O-rings for RPH24?", refuse=True)
q("refuse", "What are the first and last steps of the WPV19 wiper pivot?", refuse=True)
q("refuse", "What laser power do we mark the FHA36 shells with?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
