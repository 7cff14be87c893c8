"""Write questions.jsonl of the blind427 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` reads them (times in seconds as
stored). Products are matched as whole words; part lists by their exact set of part IDs.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def has(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last
q("first_last", "What's the very first thing done on the DCA27 armrest?", all=["Clamp armrest arm"])
q("first_last", "Which operation closes out the HRJ19 routing?", all=["Articulation test"])
q("first_last", "how does assembly of the ARF63 fold-down armrest start", all=["Clamp armrest frame"])
q("first_last", "Last job on the HTJ52 hinge before it leaves the bench?", all=["Friction check"])
q("first_last", "What do we finish the swing-out armrest DCA27 with?", all=["Swing test"])
q("first_last", "Where does the knuckle joint HRJ19 begin, which op?", all=["Load knuckle housing"])

# product_tools
q("product_tools", "List every tool I need to have at the station to build DCA27.",
  all=["armrest fixture", "arbor press", "pin pusher", "rubber mallet", "torque driver", "adhesive dispenser",
       "force gauge"])
q("product_tools", "Which tools does the HRJ19 knuckle joint use?",
  all=["joint fixture", "arbor press", "grease dispenser", "circlip pliers", "torque driver", "hex key", "force gauge"])
q("product_tools", "what tooling do I need for ARF63",
  all=["armrest fixture", "arbor press", "spring hook", "oil pen", "rubber mallet", "force gauge"])
q("product_tools", "Tools for the HTJ52 friction hinge, all of them please.",
  all=["hinge fixture", "assembly tweezers", "grease dispenser", "torque driver", "torque gauge"])
q("product_tools", "Is the torque driver needed anywhere on the ARF63 armrest?", yes=False)

# product_parts
q("product_parts", "Give me the full parts list for DCA27.",
  ids=["p12460", "p12461", "p12462", "p12463", "p12464", "p12465", "p12466", "p12467"])
q("product_parts", "what parts go into the HRJ19 knuckle joint?",
  ids=["p12460", "p12468", "p12469", "p12470", "p12471", "p12472"])
q("product_parts", "Bill of materials for the fold-down armrest ARF63, please",
  ids=["p12467", "p12473", "p12474", "p12475"])
q("product_parts", "Which part numbers does one HTJ52 consume?",
  ids=["p12461", "p12476", "p12477", "p12478", "p12479"])

# before_after
q("before_after", "On DCA27, everything that has to be finished before the pad gets glued onto the arm? "
  "Not just the step right before, the whole chain.",
  all=["Mount swing stop", "Clamp armrest arm"], none=["Press pivot bushing", "Insert pivot pin", "Fit end caps"])
q("before_after", "Which steps feed directly into tightening the pivot clamp screws on DCA27?",
  all=["Fit end caps", "Bond armrest pad"], none=["Swing test", "Mount swing stop"])
q("before_after", "Once the armrest arm of DCA27 is clamped, which operations can start next?",
  all=["Press pivot bushing", "Mount swing stop"], none=["Insert pivot pin", "Bond armrest pad", "Swing test"])
q("before_after", "HRJ19: what comes right after the ball socket is greased?",
  all=["Mount clamp plate"], none=["Adjust clamp force", "Articulation test"])
q("before_after", "For the knuckle joint HRJ19, which ops have to be complete, directly or indirectly, before the "
  "clamp plate goes on?",
  all=["Load knuckle housing", "Press ball stud", "Grease ball socket", "Insert clamp lever"],
  none=["Adjust clamp force", "Articulation test"])
q("before_after", "On HTJ52, do the disc springs have to wait until the friction washers are fitted?", yes=False)
q("before_after", "ARF63 - what's done just before the end caps go on?", all=["Oil hinge"], none=["Fold test"])

# times
q("times", "How long is step 6 on the DCA27?", pattern=r"\b120\b|\b2 min")
q("times", "Total assembly time for one DCA27 armrest, all steps added up?",
  pattern=r"\b455\b|7\s*min(utes?)?\s*(and\s*)?35")
q("times", "If I add the pivot pin insertion and the pivot clamp screw tightening on DCA27, how much time is that?",
  pattern=r"\b150\b|2\.5 min")
q("times", "Standard time of op 40 on HRJ19 in seconds?", pattern=r"\b60\b")
q("times", "what's the total work content of HRJ19", pattern=r"\b420\b|\b7 min")
q("times", "How long does the fold test take on ARF63?", pattern=r"\b90\b|1\.5 min")
q("times", "Sum of all the step times for the ARF63 armrest?", pattern=r"\b225\b|3\s*min(utes?)?\s*(and\s*)?45")

# counts
q("counts", "How many steps are in the DCA27 routing?", pattern=r"\b(8|eight)\b")
q("counts", "How many different tools does HRJ19 need?", pattern=r"\b(7|seven)\b")
q("counts", "how many distinct part numbers are on the ARF63", pattern=r"\b(4|four)\b")
q("counts", "How many disc springs go into one HTJ52?", pattern=r"\b(4|four)\b")
q("counts", "How many M6 socket head screws does one DCA27 take in total?", pattern=r"\b(4|four)\b")
q("counts", "Number of operations in the HTJ52 work instruction?", pattern=r"\b(6|six)\b")

# products_using
q("products_using", "Which products use the torque driver?", pattern=has("DCA27", "HRJ19", "HTJ52"), none=["ARF63"])
q("products_using", "Which of our products take part p12461?", pattern=has("DCA27", "HTJ52"), none=["HRJ19", "ARF63"])
q("products_using", "Which assemblies call for the force gauge?", pattern=has("DCA27", "HRJ19", "ARF63"),
  none=["HTJ52"])
q("products_using", "What products are the M6 socket head screws used in?", pattern=has("DCA27", "HRJ19"),
  none=["ARF63", "HTJ52"])
q("products_using", "Is the end cap p12467 shared? Which products use it?", pattern=has("DCA27", "ARF63"),
  none=["HRJ19", "HTJ52"])
q("products_using", "which assemblies need the grease dispenser", pattern=has("HRJ19", "HTJ52"), none=["DCA27", "ARF63"])

# loose_step
q("loose_step", "On DCA27, which operation puts the bronze sleeve into the boss?", all=["Press pivot bushing"])
q("loose_step", "In the HRJ19 knuckle joint, which op is the one where the lever gets its circlip?",
  all=["Insert clamp lever"])
q("loose_step", "ARF63: what part goes in when the spring gets hooked on?", ids=["p12475"])
q("loose_step", "HTJ52 - which tool do you use when the tongue is slid in between the washers?", all=["hinge fixture"])
q("loose_step", "On the ARF63, the step with the drops of oil, how long is it?", pattern=r"\b15\b")
q("loose_step", "HRJ19: the step where you set how hard the lever clamps - what's it called and what tool is used?",
  all=["Adjust clamp force", "hex key"])

# part_ref
q("part_ref", "What is p12465 for?", all=["swing stop"])
q("part_ref", "how many of p12478 are needed per hinge", pattern=r"\b(4|four)\b")
q("part_ref", "Which step uses p12470?", all=["Insert clamp lever"])
q("part_ref", "How many p12467 does a DCA27 take?", pattern=r"\b(2|two)\b")
q("part_ref", "what's part p12473?", all=["armrest frame"])

# refuse
q("refuse", "What torque are the M6 screws on the DCA27 tightened to?", refuse=True)
q("refuse", "How long does the friction check on HTJ52 take?", refuse=True)
q("refuse", "What's the total build time of the HTJ52 hinge?", refuse=True)
q("refuse", "Who supplies the PU armrest pad?", refuse=True)
q("refuse", "What does the ball stud on HRJ19 cost?", refuse=True)
q("refuse", "What material is the hinge tongue of HTJ52 made of?", refuse=True)
q("refuse", "Which oil grade goes on the ARF63 hinge pin?", refuse=True)
q("refuse", "What detent force does the DCA27 swing test have to reach?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for item in Q:
            f.write(json.dumps(item, ensure_ascii=False) + "\n")
    counts = {}
    for item in Q:
        counts[item["category"]] = counts.get(item["category"], 0) + 1
    print(len(Q), counts)
