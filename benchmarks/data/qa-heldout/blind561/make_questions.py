"""Write questions.jsonl of the blind561 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID> --json` reads them
(times in seconds as stored). Products: DCJ62, CCR8, RCJ9 (no times, document order), HCC3.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last
q("first_last", "What's the very first thing done when building a DCJ62 chuck?", all=["Clamp chuck body"])
q("first_last", "Which operation closes out the CCR8 routing?", all=["Clutch torque test"])
q("first_last", "rcj9 - what step kicks it off?", all=["Mount jaw carrier"])
q("first_last", "What's the final operation on the hammer clutch collar?", all=["Mode switch check"])
q("first_last", "Last thing we do on RCJ9?", all=["Grip test"])
q("first_last", "HCC3 starts with which operation?", all=["Clamp ratchet housing"])

# product_tools
q("product_tools", "List every tool I need at the bench for DCJ62.",
  all=["jaw fixture", "jaw tweezers", "grease brush", "bearing press", "nut pliers", "sleeve press", "dial indicator"],
  none=["torque driver", "spring hook", "clutch nest"])
q("product_tools", "What tooling does the CCR8 clutch collar call for, all of it?",
  all=["clutch nest", "ball feeder", "spring hook", "bearing press", "grease brush", "torque driver", "torque tester"],
  none=["dial indicator", "cam gripper", "jaw fixture"])
q("product_tools", "Which tools show up in the RCJ9 jaw set instruction?",
  all=["jaw fixture", "jaw tweezers", "spring hook", "circlip pliers", "grease brush", "dial indicator"],
  none=["bearing press", "torque driver", "nut pliers"])
q("product_tools", "tools for hcc3?",
  all=["clutch nest", "bearing press", "cam gripper", "spring hook", "torque driver", "torque tester"],
  none=["grease brush", "dial indicator", "ball feeder"])
q("product_tools", "Does the RCJ9 jaw set need the bearing press at any point?", yes=False)

# product_parts
q("product_parts", "Give me the full parts list for DCJ62 with part numbers.",
  ids=["p14700", "p14701", "p14702", "p14703", "p14704", "p14705"])
q("product_parts", "Which parts go into one CCR8?",
  ids=["p14706", "p14707", "p14708", "p14709", "p14702", "p14710", "p14711", "p14712"])
q("product_parts", "RCJ9 bill of materials please",
  ids=["p14713", "p14714", "p14715", "p14716", "p14717", "p14702"])
q("product_parts", "What parts does the hammer clutch collar consume?",
  ids=["p14718", "p14703", "p14719", "p14708", "p14712"])

# before_after
q("before_after", "On DCJ62, what has to be finished before the split nut can go on?",
  all=["Grease jaw threads", "Press thrust bearing"], none=["Press outer sleeve", "Runout check"])
q("before_after", "Which DCJ62 steps depend, directly or indirectly, on the thrust bearing being pressed?",
  all=["Fit split nut", "Press outer sleeve", "Runout check"],
  none=["Insert jaws", "Grease jaw threads", "Clamp chuck body"])
q("before_after", "Everything that must be complete, directly or indirectly, before the setting ring is mounted on CCR8?",
  all=["Load collar housing", "Insert detent balls", "Fit detent springs", "Press torque ring", "Grease torque ring"],
  none=["Screw cover plate", "Clutch torque test"])
q("before_after", "Does greasing the torque ring on CCR8 have to wait for the detent balls to go in?", yes=False)
q("before_after", "What must be done on HCC3 before the retainer gets screwed down?",
  all=["Press thrust bearing", "Fit detent springs"], none=["Mode switch check"])
q("before_after", "Once the hammer cam is in on HCC3, what's the next operation?",
  all=["Fit detent springs"], none=["Press thrust bearing"])
q("before_after", "On RCJ9, which step comes just before the jaws are lubricated?",
  all=["Snap retaining clip"], none=["Grip test"])

# times (seconds as stored; minutes accepted where natural)
q("times", "How long does pressing the outer sleeve take on DCJ62?", pattern=r"\b90\b|\b1\.5 ?min")
q("times", "Total assembly time for a DCJ62?", pattern=r"\b405\b|\b6\.75 ?min|\b6 ?min\w* (and )?45")
q("times", "How many seconds is op 30 on the CCR8 sheet?", pattern=r"\b50\b")
q("times", "Add up all the CCR8 operation times for me.", pattern=r"\b275\b|\b4 ?min\w* (and )?35")
q("times", "HCC3: how long is the hammer cam insertion?", pattern=r"\b90\b|\b1\.5 ?min")
q("times", "What's the total work content of HCC3?", pattern=r"\b390\b|\b6\.5 ?min")
q("times", "What do steps 4 and 6 of DCJ62 come to together, time-wise?", pattern=r"\b150\b|\b2\.5 ?min")

# counts
q("counts", "How many steps are in the DCJ62 routing?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many different tools does CCR8 need?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many detent balls go into one CCR8?", pattern=r"\b8\b|\beight\b")
q("counts", "Counting every piece, how many parts go into a single HCC3?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many operations does the RCJ9 instruction have?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many distinct part numbers are on the DCJ62 parts list?", pattern=r"\b6\b|\bsix\b")

# products_using
q("products_using", "Which products use the bearing press?", pattern=products("DCJ62", "CCR8", "HCC3"), none=["RCJ9"])
q("products_using", "Where else is the grease brush needed — which assemblies?",
  pattern=products("DCJ62", "CCR8", "RCJ9"), none=["HCC3"])
q("products_using", "Which products is the thrust bearing p14703 built into?",
  pattern=products("DCJ62", "HCC3"), none=["CCR8", "RCJ9"])
q("products_using", "what products need a spring hook", pattern=products("CCR8", "RCJ9", "HCC3"), none=["DCJ62"])
q("products_using", "The detent springs p14708 — which products take them?",
  pattern=products("CCR8", "HCC3"), none=["DCJ62", "RCJ9"])
q("products_using", "Which assemblies get checked with the dial indicator?",
  pattern=products("DCJ62", "RCJ9"), none=["CCR8", "HCC3"])

# loose_step
q("loose_step", "Which DCJ62 operation is the one where they check the jaws for wobble on a test pin?",
  all=["Runout check"])
q("loose_step", "On CCR8, what tool is used when the little balls get dropped into the pockets?", all=["ball feeder"])
q("loose_step", "For CCR8, the step where the lid goes on with screws - what's it called?", all=["Screw cover plate"])
q("loose_step", "RCJ9: which tool handles the clip that clicks into the groove?", all=["circlip pliers"])
q("loose_step", "On HCC3, the check where you flip between drilling and hammering, how long does it take?",
  pattern=r"\b120\b|\b2 ?min")
q("loose_step", "In the RCJ9 instruction, which step is where the pawl and its little spring go into the pocket?",
  all=["Fit ratchet pawl"])

# part_ref
q("part_ref", "What is p14704 used for?", all=["split nut"])
q("part_ref", "How many of p14707 does one CCR8 need?", pattern=r"\b8\b|\beight\b")
q("part_ref", "Where does p14719 go?", all=["hammer cam"])
q("part_ref", "How many p14712 screws per HCC3?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "what's part p14716", all=["leaf spring"])

# refuse (the documents cannot answer; no part ID in the question)
q("refuse", "What's the total assembly time of RCJ9?", refuse=True)
q("refuse", "How long does the grip test take on the ratchet chuck jaw set?", refuse=True)
q("refuse", "What torque are the M3 screws on the CCR8 cover plate tightened to?", refuse=True)
q("refuse", "What does one DCJ62 chuck body cost?", refuse=True)
q("refuse", "What steel grade are the hardened jaws of RCJ9 made from?", refuse=True)
q("refuse", "What happens in step 9 of HCC3?", refuse=True)
q("refuse", "What's the first operation on the SDS chuck KLC5?", refuse=True)
q("refuse", "What runout tolerance does the DCJ62 runout check allow?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for row in Q:
            f.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
