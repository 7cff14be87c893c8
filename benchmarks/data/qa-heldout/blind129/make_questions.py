"""Write questions.jsonl of the blind129 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids):
    """Whole-word match of every product ID, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "What's the very first thing done when building the CFA9 caster fork?", all=["Clamp fork"])
q("first_last", "Last operation on the rollator handle RHG2?", all=["Apply serial label"])
q("first_last", "I'm setting up the FRH6 footrest hinge station. Which operation do we open with?",
  all=["Mount hinge bracket"])
q("first_last", "How does the footrest hinge assembly end, which step closes it out?", all=["Swing test"])
q("first_last", "blv3 starts with which step?", all=["Place lever body"])
q("first_last", "Which operation finishes off the caster fork?", all=["Spin test"])

# product_tools (5)
q("product_tools", "List every tool needed to assemble CFA9.",
  all=["fork fixture", "arbor press", "alignment pin", "torque wrench", "grease gun", "dial indicator"])
q("product_tools", "what tooling do I need at the bench for the rollator handle",
  all=["handle nest", "arbor press", "air nozzle", "pin punch", "cable threader", "rubber mallet",
       "cable tension gauge", "label printer"])
q("product_tools", "For the footrest hinge FRH6, which tools and fixtures are called up across all its steps?",
  all=["assembly fixture", "arbor press", "spring hook", "grease gun", "alignment pin", "torque wrench",
       "cordless screwdriver", "latch gauge"])
q("product_tools", "Tools for the parking brake lever, please.",
  all=["holding fixture", "rubber mallet", "spring hook", "torque wrench", "force gauge"])
q("product_tools", "Is a torque wrench used anywhere on the RHG2 rollator handle?", yes=False)

# product_parts (4)
q("product_parts", "Give me the full parts list for the caster fork CFA9, part numbers included.",
  ids=["p1110", "p1112", "p1113", "p1114", "p1115", "p1116", "p1117", "p1118", "p1119"])
q("product_parts", "Which parts go into RHG2?",
  ids=["p1120", "p1121", "p1122", "p1123", "p1124", "p1125", "p1126", "p1127", "p1128"])
q("product_parts", "We're kitting the footrest hinge. What part numbers do I have to pull?",
  ids=["p1110", "p1111", "p1130", "p1131", "p1132", "p1133", "p1134", "p1135", "p1136", "p1137"])
q("product_parts", "BLV3 bill of materials?",
  ids=["p1111", "p1140", "p1141", "p1142", "p1143", "p1144", "p1145"])

# before_after (7)
q("before_after", "On CFA9, everything that has to be done before the axle nut gets tightened — which steps are those?",
  all=["Clamp fork", "Press wheel bearings", "Insert axle"],
  none=["Press stem bearing", "Grease stem", "Fit stem bolt", "Spin test"])
q("before_after", "Once the stem bearing is pressed into the caster fork, which operations still follow it, right to the end?",
  all=["Grease stem", "Fit stem bolt", "Spin test"],
  none=["Clamp fork", "Press wheel bearings", "Insert axle", "Tighten axle nut"])
q("before_after", "Rollator handle: does the lever bushing have to be pressed in before the brake handle is fitted?",
  yes=True)
q("before_after", "What must all be complete on RHG2 before the end cap can be knocked in?",
  all=["Load handle tube", "Press lever bushing", "Slide on grip", "Fit brake handle", "Route cable"],
  none=["Set cable tension", "Apply serial label"])
q("before_after", "Which steps does Join footrest arm directly wait on in FRH6?",
  all=["Fit swing-away latch", "Grease pivot"],
  none=["Insert pivot bushings", "Tighten hinge nut", "Attach footplate", "Swing test"])
q("before_after", "For FRH6, does the hinge nut tightening depend on the footplate being attached first?", yes=False)
q("before_after", "parking brake lever - what comes straight after fitting the toggle spring?",
  all=["Mount pivot bolt"], none=["Push on handle cap", "Insert clamp shoe", "Adjust clamp force"])

# times (7)
q("times", "How long is step 2 on the caster fork?", pattern=r"\b90\b|1\.5 min")
q("times", "Total assembly time for CFA9?", pattern=r"\b330\b|5\.5 min")
q("times", "How much time does routing the brake cable take on the rollator handle?", pattern=r"\b70\b")
q("times", "What's the summed work content of RHG2, all eight ops?", pattern=r"\b305\b")
q("times", "Parking brake lever: how long do we allow for setting the clamp force?", pattern=r"\b120\b|\b2 min")
q("times", "If one person builds a BLV3 start to finish, how much time do the steps add up to?",
  pattern=r"\b315\b|5\.25 min")
q("times", "On the caster fork, how many seconds for the greasing of the stem?", pattern=r"\b15\b")

# counts (6)
q("counts", "How many steps in the CFA9 routing?", pattern=r"\b8\b|\beight\b")
q("counts", "Number of operations for the parking brake lever?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many different tools does the rollator handle call for?", pattern=r"\b8\b|\beight\b")
q("counts", "How many distinct part numbers are there in the footrest hinge?", pattern=r"\b10\b|\bten\b")
q("counts", "BLV3 — count of distinct tools?", pattern=r"\b5\b|\bfive\b")
q("counts", "How many separate tools show up on the caster fork sheet?", pattern=r"\b6\b|\bsix\b")

# products_using (6)
q("products_using", "Which products need the torque wrench?",
  pattern=both("cfa9", "frh6", "blv3"), none=["RHG2"])
q("products_using", "Where is the arbor press used, which assemblies?",
  pattern=both("cfa9", "rhg2", "frh6"), none=["BLV3"])
q("products_using", "rubber mallet — which products?", pattern=both("rhg2", "blv3"), none=["CFA9", "FRH6"])
q("products_using", "Part p1110 is on backorder. Which of our products are affected?",
  pattern=both("cfa9", "frh6"), none=["RHG2", "BLV3"])
q("products_using", "In which products is p1111 fitted?", pattern=both("frh6", "blv3"), none=["CFA9", "RHG2"])
q("products_using", "Which assemblies have a step with the grease gun?", pattern=both("cfa9", "frh6"),
  none=["RHG2", "BLV3"])

# loose_step (6)
q("loose_step", "On the caster fork, what's the step where the wheel is spun by hand?", all=["Spin test"])
q("loose_step", "RHG2: which operation is the one where the cable gets fed through the handle into the tube?",
  all=["Route cable"])
q("loose_step", "In the footrest hinge job, which step is it where the footplate gets screwed onto the arm?",
  all=["Attach footplate"])
q("loose_step", "the bit on the rollator handle where the foam grip is blown on with air — what's that operation called?",
  all=["Slide on grip"])
q("loose_step", "BLV3, the step where the rubber cap is driven onto the end of the lever: which one is it?",
  all=["Push on handle cap"])
q("loose_step", "Which step number on CFA9 is the one that greases the stem bearing race?", pattern=r"\b6\b")

# part_ref (5)
q("part_ref", "What is p1135 for?", all=["hinge pin"])
q("part_ref", "How many of p1137 go into one FRH6?", pattern=r"\b4\b|\bfour\b")
q("part_ref", "p1114 — how many per caster fork?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "Which step fits part p1125?", all=["Route cable"])
q("part_ref", "What is part number p1143?", all=["pivot bolt"])

# refuse (8): nothing in the documents answers these
q("refuse", "What torque is the axle nut on CFA9 tightened to?", refuse=True)
q("refuse", "How long does the swing test on the footrest hinge take?", refuse=True)
q("refuse", "What's the total assembly time of FRH6?", refuse=True)
q("refuse", "Who supplies the foam grip for the rollator handle?", refuse=True)
q("refuse", "Which grease grade goes on the caster fork stem bearing?", refuse=True)
q("refuse", "What clamp force in newtons should the BLV3 brake shoe hold?", refuse=True)
q("refuse", "How many operators staff the rollator handle line per shift?", refuse=True)
q("refuse", "What does the dust cap on the caster fork cost?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for row in Q:
            f.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
