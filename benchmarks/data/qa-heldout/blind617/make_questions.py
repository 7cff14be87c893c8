"""Write questions.jsonl of the blind617 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def q(category, question, **expect):
    return {"category": category, "question": question, "expect": expect}


SFL3_TOOLS = ["fold fixture", "pin press", "grease gun", "torque driver", "fold cycle tester"]
KSA5_TOOLS = ["bracket nest", "pin press", "leg jig", "spring hook", "torque driver", "rubber mallet", "force gauge"]
SQC4_TOOLS = ["collar fixture", "lever pliers", "pin press", "torque driver", "force gauge"]
KDS7_TOOLS = ["housing fixture", "ball tweezers", "spring hook", "torque driver", "force gauge"]

QUESTIONS = [
    # first_last
    q("first_last", "What's the very first job when building the stem fold latch SFL3?", all=["Clamp stem base"]),
    q("first_last", "kickstand spring pack KSA5 - which op does the operator start on?", all=["Load bracket"]),
    q("first_last", "Which operation closes out the SQC4 instruction?", all=["Clamp force check"]),
    q("first_last", "Last thing done to a KDS7 before it leaves the station?", all=["Detent force check"]),
    q("first_last", "How does the SFL3 routing finish, what is the final step?", all=["Fold cycle test"]),
    q("first_last", "On the stem clamp collar, what do we begin with?", all=["Mount stem tube"]),
    # product_tools
    q("product_tools", "Which tools do I have to put at the SFL3 station?", all=SFL3_TOOLS),
    q("product_tools", "List every tool the KSA5 routing sheet calls for.", all=KSA5_TOOLS),
    q("product_tools", "what tooling does the stem clamp collar SQC4 need", all=SQC4_TOOLS),
    q("product_tools", "For KDS7, give me all the tools and fixtures used across the steps.", all=KDS7_TOOLS),
    q("product_tools", "Do we need a pin press anywhere on KDS7?", yes=False),
    # product_parts
    q("product_parts", "Which part numbers go into SFL3? I need the full list for kitting.",
      ids=["p15640", "p15641", "p15643", "p15644", "p15645", "p15646"]),
    q("product_parts", "bill of materials for the kickstand spring pack?",
      ids=["p15650", "p15641", "p15651", "p15652", "p15653", "p15654", "p15655"]),
    q("product_parts", "What parts are consumed building one SQC4?",
      ids=["p15647", "p15648", "p15649", "p15656", "p15657"]),
    q("product_parts", "Give me all the parts for the kickstand detent spring KDS7.",
      ids=["p15658", "p15659", "p15652", "p15642", "p15646"]),
    # before_after
    q("before_after", "Which steps feed directly into step 5 of SFL3?",
      all=["Grease hinge eyes", "Fit latch lever"], none=["Screw safety hook", "Fold cycle test"]),
    q("before_after", "On SFL3, does greasing the hinge eyes have to wait until the latch lever is fitted?", yes=False),
    q("before_after", "What is op 50 on KSA5 waiting for?",
      all=["Fit kickstand leg", "Hook return spring"], none=["Fit rubber foot", "Spring force check"]),
    q("before_after", "Everything that has to be done, all the way back, before the rubber foot goes on a KSA5?",
      all=["Load bracket", "Press pivot bushings", "Fit kickstand leg", "Hook return spring", "Screw pivot bolt"],
      none=["Spring force check"]),
    q("before_after", "Once the leg housing is clamped on KDS7, which operations can start straight away?",
      all=["Insert detent ball", "Hook return spring"], none=["Screw cover plate", "Detent force check"]),
    q("before_after", "SQC4: what comes right after the cam pin has been pressed in?",
      all=["Screw clamp nut"], none=["Fit cam lever", "Slide clamp collar"]),
    q("before_after", "What is downstream of pressing the pivot bushings on SFL3, directly or indirectly?",
      all=["Grease hinge eyes", "Insert hinge pin", "Screw safety hook", "Fold cycle test"], none=["Fit latch lever"]),
    # times
    q("times", "How long is step 4 on SFL3?", pattern=r"\b60\b|\b1(\.0)? ?min"),
    q("times", "If I add up every step of SFL3, what's the total work content?", pattern=r"\b365\b"),
    q("times", "time for op 30 on the kickstand spring pack?", pattern=r"\b25\b"),
    q("times", "KSA5 total time summed over all ops, in seconds please", pattern=r"\b200\b"),
    q("times", "How long does screwing down the cover plate take on KDS7?", pattern=r"\b90\b|\b1\.5 ?min"),
    q("times", "What's the total time of the whole KDS7 work instruction?", pattern=r"\b330\b|\b5\.5 ?min"),
    q("times", "On KSA5, how long do pressing the bushings and fitting the leg take together?", pattern=r"\b60\b|\b1(\.0)? ?min"),
    # counts
    q("counts", "How many steps are there in the SFL3 routing?", pattern=r"\b7\b|\bseven\b"),
    q("counts", "Number of operations on KDS7?", pattern=r"\b5\b|\bfive\b"),
    q("counts", "How many different tools does SQC4 use?", pattern=r"\b5\b|\bfive\b"),
    q("counts", "how many distinct tools are on the KSA5 sheet", pattern=r"\b7\b|\bseven\b"),
    q("counts", "How many different part numbers go into a KDS7?", pattern=r"\b5\b|\bfive\b"),
    q("counts", "How many steps does the stem clamp collar instruction have?", pattern=r"\b6\b|\bsix\b"),
    # products_using
    q("products_using", "Which products use the torque driver?", all=["SFL3", "KSA5", "SQC4", "KDS7"]),
    q("products_using", "Where is the pin press needed, on which products?",
      all=["SFL3", "KSA5", "SQC4"], none=["KDS7"]),
    q("products_using", "which assemblies get checked with the force gauge",
      all=["KSA5", "SQC4", "KDS7"], none=["SFL3"]),
    q("products_using", "Which products need a spring hook?", all=["KSA5", "KDS7"], none=["SFL3", "SQC4"]),
    q("products_using", "In which products is p15641 used?", all=["SFL3", "KSA5"], none=["SQC4", "KDS7"]),
    q("products_using", "Which products take the return spring?", all=["KSA5", "KDS7"], none=["SFL3", "SQC4"]),
    # loose_step
    q("loose_step", "On SFL3, how long is the bit where the stem gets folded back and forth?", pattern=r"\b120\b|\b2 ?min"),
    q("loose_step", "What tool is used on KSA5 when the bolt goes through the leg and the nut gets tightened?",
      all=["torque driver"]),
    q("loose_step", "In SQC4, which step puts the lever between the collar ears, and with what tool?",
      all=["Fit cam lever", "lever pliers"]),
    q("loose_step", "KDS7: how long does dropping the ball into the bore take?", pattern=r"\b30\b|\b0\.5 ?min|half a minute"),
    q("loose_step", "How long is the step where the rubber foot gets pushed onto the leg end on KSA5?", pattern=r"\b10(\.0)? ?(s\b|sec)"),
    q("loose_step", "On SFL3, what do they use to put the lube into the hinge?", all=["grease gun"]),
    # part_ref
    q("part_ref", "What is p15652?", all=["return spring"]),
    q("part_ref", "How many p15646 go into one SFL3?", pattern=r"\b2\b|\btwo\b"),
    q("part_ref", "Which step on KDS7 uses p15659?", all=["Insert detent ball"]),
    q("part_ref", "p15648 - what part is that?", all=["clamp collar"]),
    q("part_ref", "How many of part p15641 does a KSA5 need?", pattern=r"\b2\b|\btwo\b"),
    # refuse
    q("refuse", "What torque do the safety hook screws on SFL3 get tightened to?", refuse=True),
    q("refuse", "How long does pressing the cam pin take on SQC4?", refuse=True),
    q("refuse", "What return force must the KSA5 spring reach in the force check?", refuse=True),
    q("refuse", "Who supplies the return spring?", refuse=True),
    q("refuse", "What colour is the rubber foot on the kickstand spring pack?", refuse=True),
    q("refuse", "How many operators staff the SFL3 fold cell?", refuse=True),
    q("refuse", "Which grease grade goes into the SFL3 hinge eyes?", refuse=True),
    q("refuse", "What does the KDS7 cover plate cost?", refuse=True),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for row in QUESTIONS:
            f.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(QUESTIONS), dict(Counter(r["category"] for r in QUESTIONS)))
