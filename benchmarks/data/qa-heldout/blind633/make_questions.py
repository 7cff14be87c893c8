"""Write questions.jsonl of the blind633 held-out set (run from this folder: python3 make_questions.py).

Expectations follow the committed documents as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

SSQ5 = r"\b(SSQ5|standing seam)"
DMB9 = r"\b(DMB9|dual microinverter)"
MBQ4 = r"\b(MBQ4|microinverter rail bracket)"
BEQ6 = r"\b(BEQ6|bifacial)"


def products(*ps):
    return "(?s)" + "".join(f"(?=.*{p})" for p in ps)


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "What's the very first thing you do when building an SSQ5?", all=["Load seam block"])
q("first_last", "how does the dual microinverter bracket finish, what's the last job on it?", all=["Final inspection"])
q("first_last", "I'm starting on an MBQ4 - which step do I begin with?", all=["Clamp rail adapter"])
q("first_last", "What is done at the very end on the bifacial edge clamp BEQ6?", all=["Visual check"])
q("first_last", "last operation for ssq5?", all=["Pull test"])
q("first_last", "where do I start on DMB9", all=["Load bracket plate"])

# product_tools (5)
q("product_tools", "What tools do I need to build the SSQ5 clamp?",
  all=["clamp fixture", "hex key", "arbor press", "torque driver", "pull tester"])
q("product_tools", "list every tool that gets used on the dual microinverter bracket",
  all=["riveting fixture", "rivet gun", "arbor press", "torque driver", "label roller", "clip pliers", "go/no-go gauge"])
q("product_tools", "Which tools should be at the bench before I make an MBQ4?",
  all=["bench vise", "rivet gun", "arbor press", "torque driver", "engraving pen", "go/no-go gauge"])
q("product_tools", "what gear do I need for the BEQ6 edge clamp?",
  all=["clamp fixture", "arbor press", "hex key", "torque wrench", "magnifier lamp"], none=["torque driver"])
q("product_tools", "do we need the rivet gun at all for the MBQ4?", yes=True)

# product_parts (4)
q("product_parts", "Which parts go into one SSQ5?", ids=["p15900", "p15901", "p15902", "p15903", "p15905", "p15906"])
q("product_parts", "give me the full parts list for the dual microinverter bracket",
  ids=["p15905", "p15907", "p15908", "p15909", "p15910", "p15911", "p15912", "p15914", "p15915"])
q("product_parts", "what components do I have to pick for an MBQ4 bracket?",
  ids=["p15906", "p15909", "p15916", "p15917", "p15918", "p15919"])
q("product_parts", "BEQ6 - what parts are in it?", ids=["p15901", "p15904", "p15905", "p15906", "p15913"])

# before_after (7)
q("before_after", "On the SSQ5, what has to be done right before the top plate gets put on?",
  all=["Press bonding pin", "Drive stud"], none=["Torque flange nut", "Pull test"])
q("before_after", "Everything that must be finished before the stud can go into the seam block on SSQ5?",
  all=["Thread set screws", "Load seam block"], none=["Press bonding pin", "Seat top plate", "Torque flange nut"])
q("before_after", "Before the rating sticker goes on a DMB9, which ops have to be done directly before it?",
  all=["Bolt rail hook", "Screw grounding lug"], none=["Clip cable holder", "Final inspection"])
q("before_after", "once the cage nuts are pressed in on the DMB9, what comes next?",
  all=["Screw grounding lug"], none=["Bolt rail hook", "Rivet mounting ears"])
q("before_after", "Does riveting the ears on the DMB9 have to happen before the ground lug is screwed on?", yes=False)
q("before_after", "MBQ4: after I've pressed the grounding pin in, what's the next step?",
  all=["Fit T-bolt"], none=["Rivet inverter plate"])
q("before_after", "what is the step just before the visual check on BEQ6?",
  all=["Tighten flange nut"], none=["Insert rubber pads"])

# times (7)
q("times", "How long does step 6 on the SSQ5 take?", pattern=r"\b90\b|\b1[.,]5\s*min")
q("times", "total time to build one SSQ5?", pattern=r"\b415\b")
q("times", "how long is the riveting of the ears on DMB9?", pattern=r"\b95\b")
q("times", "What's the total assembly time for the dual microinverter bracket?", pattern=r"\b425\b")
q("times", "op 70 on the DMB9 - how many seconds is that?", pattern=r"\b15\b")
q("times", "How much time is allowed for pushing the earthing pin in on the BEQ6?", pattern=r"\b60\b|\b1\s*min")
q("times", "BEQ6 start to finish, how long?", pattern=r"\b295\b")

# counts (6)
q("counts", "How many steps are there for the SSQ5?", pattern=r"\b7\b|\bseven\b")
q("counts", "how many operations are in the DMB9 routing?", pattern=r"\b8\b|\beight\b")
q("counts", "How many different tools does the MBQ4 need?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many blind rivets go into one dual microinverter bracket?", pattern=r"\b4\b|\bfour\b")
q("counts", "how many different part numbers does the BEQ6 use?", pattern=r"\b5\b|\bfive\b")
q("counts", "How many distinct tools for the standing seam clamp in total?", pattern=r"\b5\b|\bfive\b")

# products_using (6)
q("products_using", "Which products use the arbor press?", pattern=products(SSQ5, DMB9, MBQ4, BEQ6))
q("products_using", "what do we build with the torque driver?", pattern=products(SSQ5, DMB9, MBQ4), none=["BEQ6"])
q("products_using", "Which of our brackets and clamps need the rivet gun?", pattern=products(DMB9, MBQ4),
  none=["SSQ5", "BEQ6"])
q("products_using", "Where is p15905 used?", pattern=products(SSQ5, DMB9, BEQ6), none=["MBQ4"])
q("products_using", "which products take the grounding pin p15906?", pattern=products(SSQ5, MBQ4, BEQ6), none=["DMB9"])
q("products_using", "is the hex key needed for more than one product? which ones?", pattern=products(SSQ5, BEQ6),
  none=["DMB9", "MBQ4"])

# loose_step (6)
q("loose_step", "On the SSQ5, which step is the one where the little screws get wound into the side of the block?",
  all=["Thread set screws"])
q("loose_step", "DMB9: which operation is where the sticker goes on?", all=["Apply rating label"])
q("loose_step", "in the MBQ4 which step puts the batch number on the plate?", all=["Engrave lot number"])
q("loose_step", "BEQ6 - which step is it where the rubber bits go into the jaws?", all=["Insert rubber pads"])
q("loose_step", "which step on the dual microinverter bracket is where the cable thing snaps onto the hook?", all=["Clip cable holder"])
q("loose_step", "on the standing seam clamp, which step is the earthing pin pushed into the lid plate?",
  all=["Press bonding pin"])

# part_ref (5)
q("part_ref", "what is p15910 for?", all=["cage nut"])
q("part_ref", "how many of p15909 go into an MBQ4?", pattern=r"\b3\b|\bthree\b")
q("part_ref", "What is part p15903?", all=["stud"])
q("part_ref", "In which step does p15919 get fitted?", all=["Fit T-bolt"])
q("part_ref", "p15904 - what is it and how many do I need per clamp?", all=["rubber pad"], pattern=r"\b2\b|\btwo\b")

# refuse (8)
q("refuse", "How long does it take to put an MBQ4 together?", refuse=True)
q("refuse", "What torque does the T-bolt nut on the microinverter rail bracket get?", refuse=True)
q("refuse", "Who supplies the blind rivets?", refuse=True)
q("refuse", "What does one DMB9 cost to make?", refuse=True)
q("refuse", "How many SSQ5 clamps does the line turn out per shift?", refuse=True)
q("refuse", "Which glue holds the rubber pads in the BEQ6?", refuse=True)
q("refuse", "How heavy is the dual microinverter bracket?", refuse=True)
q("refuse", "What holding force does the SSQ5 have to reach in the pull test to pass?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
