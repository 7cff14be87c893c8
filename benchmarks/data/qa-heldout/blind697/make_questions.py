"""Write questions.jsonl of the blind697 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, in any order."""
    return "".join(rf"(?=[\s\S]*\b{i}\b)" for i in ids)


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "What's the very first thing done when we build an HSJ3?", all=["Clamp swivel body"])
q("first_last", "Which operation closes out the HRS7 hub swivel?", all=["Leak test"])
q("first_last", "For the two trigger sprayers, SNT5 and TNZ2, what's the last step on each of them?",
  all=["Spray test", "Foam test"])
q("first_last", "TNZ2 - what does the line start with?", all=["Load housing"])
q("first_last", "first op on the reel hub swivel joint?", all=["Place hub housing"])
q("first_last", "Which operation opens the SNT5 routing sheet?", all=["Load trigger housing"])

# product_tools (5)
q("product_tools", "Can you list every tool needed to build HSJ3?",
  all=["swivel fixture", "grease brush", "O-ring applicator", "arbor press", "circlip pliers", "leak test bench"])
q("product_tools", "What tooling does the HRS7 station need?",
  all=["hub fixture", "O-ring applicator", "torque wrench", "tape dispenser", "leak test bench"])
q("product_tools", "Which tools do SNT5 and TNZ2 have in common?",
  all=["housing nest", "arbor press", "spring tweezers", "spray test stand"],
  none=["piston press", "nozzle driver", "tube pliers", "snap fixture"])
q("product_tools", "tools for the foam trigger TNZ2", all=["housing nest", "arbor press", "spring tweezers",
                                                            "snap fixture", "spray test stand"])
q("product_tools", "Are there tools that both swivel joints, HSJ3 and HRS7, use? Which ones?",
  all=["O-ring applicator", "leak test bench"],
  none=["arbor press", "torque wrench", "hub fixture", "swivel fixture", "circlip pliers", "grease brush",
        "tape dispenser"])

# product_parts (4)
q("product_parts", "Give me all the part numbers that go into an SNT5.",
  ids=["p16970", "p16971", "p16972", "p16973", "p16974", "p16975", "p16976", "p16977", "p16978"])
q("product_parts", "Which parts does the HRS7 hub swivel take?",
  ids=["p16963", "p16966", "p16967", "p16968", "p16969"])
q("product_parts", "What parts are shared between SNT5 and TNZ2?", ids=["p16970", "p16973", "p16974", "p16976"])
q("product_parts", "parts list for HSJ3 please", ids=["p16960", "p16961", "p16962", "p16963", "p16964", "p16965"])

# before_after (7)
q("before_after", "On HSJ3, which steps feed directly into inserting the spindle?",
  all=["Fit O-rings", "Press bushing"], none=["Fit retaining clip", "Leak test"])
q("before_after", "Everything that must already be done on SNT5 before the trigger lever goes on?",
  all=["Load trigger housing", "Insert piston", "Fit return spring", "Press check valve"],
  none=["Screw on nozzle", "Attach dip tube", "Spray test"])
q("before_after", "What comes right after the check valve is pressed in on SNT5?",
  all=["Mount trigger lever", "Attach dip tube"], none=["Screw on nozzle", "Spray test", "Insert piston"])
q("before_after", "What has to be done on HRS7 before anyone tightens the gland nut?",
  all=["Place hub housing", "Fit O-rings", "Insert inlet tube"], none=["Wrap hose thread", "Leak test"])
q("before_after", "On TNZ2, which steps can only start once the pivot pins are in?",
  all=["Clip foam screen", "Foam test"], none=["Load housing", "Press check valve", "Fit return spring"])
q("before_after", "Does the bushing on HSJ3 have to be pressed before the O-rings go on?", yes=False)
q("before_after", "In TNZ2, what's the step immediately before the foam screen gets clipped on?",
  all=["Insert pivot pins"], none=["Foam test"])

# times (7), seconds as stored
q("times", "How long does the leak test on HSJ3 take?", pattern=r"\b120\b|\b2(\.0)?\s*min")
q("times", "If you add up all the step times for SNT5, what do you get?", pattern=r"\b240\b|\b4(\.0)?\s*min")
q("times", "We're building one HSJ3 and one SNT5 - what's the combined work time of all their steps?",
  pattern=r"\b580\b")
q("times", "How long is step 5 on TNZ2?", pattern=r"\b60\b|\b1(\.0)?\s*min")
q("times", "On SNT5, how much time is allowed for pushing the dip tube on?", pattern=r"\b15\b")
q("times", "time for greasing the spindle, HSJ3", pattern=r"\b25\b")
q("times", "What's the sum of all step times on the TNZ2 instruction?", pattern=r"\b255\b")

# counts (6)
q("counts", "How many steps are in SNT5, and how many in TNZ2?",
  pattern=r"\b8\b[\s\S]*\b6\b|\b6\b[\s\S]*\b8\b|\beight\b[\s\S]*\bsix\b|\bsix\b[\s\S]*\beight\b")
q("counts", "How many different tools does HSJ3 need?", pattern=r"\b6\b|\bsix\b")
q("counts", "how many operations in the HRS7 process?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many distinct part numbers are on the SNT5 routing?", pattern=r"\b9\b|\bnine\b")
q("counts", "Counting HSJ3 and HRS7 together, how many steps is that?", pattern=r"\b13\b|\bthirteen\b")
q("counts", "How many tools does the TNZ2 work instruction call for?", pattern=r"\b5\b|\bfive\b")

# products_using (6)
q("products_using", "Which products use the arbor press?", pattern=prods("HSJ3", "SNT5", "TNZ2"), none=["HRS7"])
q("products_using", "Where do we use the O-ring applicator?", pattern=prods("HSJ3", "HRS7"), none=["SNT5", "TNZ2"])
q("products_using", "Which of our products have part p16963 in them?", pattern=prods("HSJ3", "HRS7"),
  none=["SNT5", "TNZ2"])
q("products_using", "What products take the check valve p16974?", pattern=prods("SNT5", "TNZ2"),
  none=["HSJ3", "HRS7"])
q("products_using", "Which assemblies go over the leak test bench?", pattern=prods("HSJ3", "HRS7"),
  none=["SNT5", "TNZ2"])
q("products_using", "Is the torque wrench used on any product? Which?", pattern=prods("HRS7"),
  none=["HSJ3", "SNT5", "TNZ2"])

# loose_step (6)
q("loose_step", "On HSJ3, which step is it where the nylon bushing gets pushed into the body?", all=["Press bushing"])
q("loose_step", "In SNT5, what tool do we use for the bit where the nozzle gets screwed onto the spout?",
  all=["nozzle driver"])
q("loose_step", "HRS7: what's the step called where the tape gets wound round the thread?", all=["Wrap hose thread"])
q("loose_step", "Which TNZ2 step is the one where the foam screen snaps onto the spout?", all=["Clip foam screen"])
q("loose_step", "What tool is used on HSJ3 when the clip gets snapped on behind the body?", all=["circlip pliers"])
q("loose_step", "On SNT5, which parts go in when the piston is pushed into the cylinder?", ids=["p16971", "p16972"])

# part_ref (5)
q("part_ref", "What is p16967 for?", all=["inlet tube"])
q("part_ref", "How many of p16976 does one TNZ2 need?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "what's p16962?", all=["silicone grease"])
q("part_ref", "At which step of HSJ3 does p16964 get fitted?", all=["Press bushing"])
q("part_ref", "How many p16963 O-rings do an HSJ3 and an HRS7 need between them?", pattern=r"\b4\b|\bfour\b")

# refuse (8): the documents cannot answer these
q("refuse", "How long does it take to tighten the gland nut on HRS7?", refuse=True)
q("refuse", "Who supplies the swivel spindle for HSJ3?", refuse=True)
q("refuse", "What does one TNZ2 trigger cost to build?", refuse=True)
q("refuse", "What's the total assembly time for HRS7?", refuse=True)
q("refuse", "How many SNT5 units do we turn out per shift?", refuse=True)
q("refuse", "Which brand of silicone grease is specified for the HSJ3 spindle?", refuse=True)
q("refuse", "Which operators are qualified to run the spray test stand?", refuse=True)
q("refuse", "What pressure is the TNZ2 foam test run at?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
