"""Write questions.jsonl of the blind506 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
import re
from pathlib import Path

HERE = Path(__file__).resolve().parent
PRODUCTS = ["KW27", "SC41", "PSC5", "SWH3"]


def products(*named):
    """Every product in `named` as a whole word, and none of the others."""
    pattern = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in named)
    return {"pattern": pattern, "none": [p for p in PRODUCTS if p not in named]}


def q(category, question, **expect):
    return {"category": category, "question": question, "expect": expect}


KW27_TOOLS = ["whistle fixture", "reed tweezers", "rivet press", "gasket pusher", "hinge pliers",
              "clip applicator", "tone test bench"]
SC41_TOOLS = ["cap nest", "gasket pusher", "arbor press", "hinge pliers", "rivet press", "flow gauge",
              "laser marker", "inspection lamp"]
PSC5_TOOLS = ["cap nest", "gasket pusher", "strainer tweezers", "arbor press", "clip applicator", "drip test rig"]
SWH3_TOOLS = ["whistle fixture", "arbor press", "nozzle wrench", "gasket pusher", "clip applicator",
              "tone test bench"]

QUESTIONS = [
    # first_last
    q("first_last", "Name the very first operation on the KW27 whistle.", all=["Clamp whistle body"]),
    q("first_last", "what's the last job done on spout cap SC41?", all=["Final inspection"]),
    q("first_last", "Which step does PSC5 assembly begin with?", all=["Seat cap body"]),
    q("first_last", "State the closing operation for the SWH3 steam whistle.", all=["Tone test"]),
    q("first_last", "How does the KW27 routing end - which operation is the final one?", all=["Tone test"]),
    q("first_last", "Which operation opens the SC41 routing sheet?", all=["Load cap shell"]),
    # product_tools
    q("product_tools", "List every tool needed to build KW27.", all=KW27_TOOLS),
    q("product_tools", "Which tools does an operator need at hand for the pour spout cap PSC5?", all=PSC5_TOOLS),
    q("product_tools", "Name all the tools used on the SC41 spout cap.", all=SC41_TOOLS),
    q("product_tools", "What tooling goes into assembling SWH3?", all=SWH3_TOOLS),
    q("product_tools", "Does the SWH3 steam whistle need the rivet press anywhere?", yes=False),
    # product_parts
    q("product_parts", "List all the part numbers that go into KW27.",
      ids=["p13780", "p13781", "p13782", "p13783", "p13784", "p13785"]),
    q("product_parts", "Which parts are consumed when building one SC41?",
      ids=["p13786", "p13783", "p13788", "p13789", "p13787", "p13782"]),
    q("product_parts", "Give me the parts list for the pour spout cap PSC5.",
      ids=["p13790", "p13783", "p13791", "p13792", "p13793", "p13784"]),
    q("product_parts", "what parts does the steam whistle SWH3 take?",
      ids=["p13794", "p13795", "p13799", "p13796", "p13783", "p13798", "p13784"]),
    # before_after
    q("before_after", "On KW27, which operations have to be finished directly before the spring clip goes on?",
      all=["Rivet reed plates", "Hinge flip lever"],
      none=["Tone test", "Fit reed plates", "Press in mouth gasket", "Clamp whistle body"]),
    q("before_after", "SC41: which step comes straight after the hinge pin is riveted?", all=["Check vent flow"],
      none=["Laser mark", "Final inspection"]),
    q("before_after", "Tell me everything that must be done before the lid flap can be attached on PSC5.",
      all=["Seat cap body", "Press in gasket", "Fit strainer disc", "Insert drip ring"], none=["Drip test"]),
    q("before_after", "On SWH3, what comes immediately after the steam nozzle is screwed in?",
      all=["Seat nozzle gasket"], none=["Clip on cool-touch grip", "Tone test"]),
    q("before_after", "For KW27, which steps need to be done before the reed plates are riveted, counting all earlier ones?",
      all=["Clamp whistle body", "Fit reed plates"], none=["Press in mouth gasket", "Hinge flip lever"]),
    q("before_after", "List all operations that have to be completed before the thumb tab is mounted on SC41.",
      all=["Load cap shell", "Insert vent insert"], none=["Fit rim gasket", "Rivet hinge pin"]),
    q("before_after", "On PSC5, may the drip ring go in before the strainer disc has been fitted?", yes=False),
    # times
    q("times", "How long does step 3 of KW27 take?", pattern=r"\b60\b|\b1(\.0)? ?min"),
    q("times", "What's the total assembly time for KW27?", pattern=r"\b320\b"),
    q("times", "How many seconds does the laser marking on SC41 take?", pattern=r"\b18\b"),
    q("times", "Total work content for the SC41 spout cap?", pattern=r"\b213\b"),
    q("times", "State the time allowed for the tone test on SWH3.", pattern=r"\b120\b|\b2(\.0)? ?min"),
    q("times", "how long should hanging the flip lever on the hinge take on KW27", pattern=r"\b50\b"),
    q("times", "Add up all the step times of the steam whistle SWH3 - what do you get?", pattern=r"\b295\b"),
    # counts
    q("counts", "How many steps are there in the KW27 routing?", pattern=r"\b7\b|\bseven\b"),
    q("counts", "How many operations make up SC41?", pattern=r"\b8\b|\beight\b"),
    q("counts", "Count the steps for PSC5.", pattern=r"\b6\b|\bsix\b"),
    q("counts", "How many different part numbers does SWH3 use?", pattern=r"\b7\b|\bseven\b"),
    q("counts", "How many distinct tools are needed for the SC41 cap?", pattern=r"\b8\b|\beight\b"),
    q("counts", "How many tools does the KW27 whistle call for in total?", pattern=r"\b7\b|\bseven\b"),
    # products_using
    q("products_using", "Which products use the gasket pusher?", **products("KW27", "SC41", "PSC5", "SWH3")),
    q("products_using", "Which products need the rivet press?", **products("KW27", "SC41")),
    q("products_using", "Where is part p13784 used - in which products?", **products("KW27", "PSC5", "SWH3")),
    q("products_using", "Name the products built with the arbor press.", **products("SC41", "PSC5", "SWH3")),
    q("products_using", "Which products go over the tone test bench?", **products("KW27", "SWH3")),
    q("products_using", "Which of our products get loaded in the cap nest?", **products("SC41", "PSC5")),
    # loose_step
    q("loose_step", "On KW27, which step is the one where the gasket gets pushed into the mouth?",
      pattern=r"Press in mouth gasket|step 4\b"),
    q("loose_step", "In SC41, which operation is the one where the lot number gets burned onto the tab?",
      pattern=r"Laser mark lot code|op 70\b"),
    q("loose_step", "Which PSC5 step puts the little sieve into the neck of the cap?",
      pattern=r"Fit strainer disc|step 3\b"),
    q("loose_step", "On the steam whistle, what tool is used when the grip is snapped round the barrel?",
      all=["clip applicator"]),
    q("loose_step", "For KW27, what part number goes in when the lever is hung on its hinge?", ids=["p13785"]),
    q("loose_step", "On SC41, which tool do you use when you check the air going through the vent?",
      all=["flow gauge"]),
    # part_ref
    q("part_ref", "What is part p13799 for?", all=["SWH3"], pattern=r"locating pin|Insert tone chamber"),
    q("part_ref", "How many of part p13781 go into one KW27?", pattern=r"\b2\b|\btwo\b"),
    q("part_ref", "Which step of SC41 uses p13787?", all=["Mount thumb tab"]),
    q("part_ref", "what is p13792?", all=["drip ring"]),
    q("part_ref", "Is p13790 the base part of the pour spout cap PSC5?", yes=True),
    # refuse
    q("refuse", "What torque is the steam nozzle tightened to on SWH3?", refuse=True),
    q("refuse", "How long does the drip test take on PSC5?", refuse=True),
    q("refuse", "Who supplies the silicone gasket?", refuse=True),
    q("refuse", "What colour is the flip lever on the KW27 whistle?", refuse=True),
    q("refuse", "How many KW27 whistles are made per shift?", refuse=True),
    q("refuse", "Which step of SC41 uses a soldering iron?", refuse=True),
    q("refuse", "What is the first operation for the kettle lid KL9?", refuse=True),
    q("refuse", "What material is the SC41 cap shell made of?", refuse=True),
]

if __name__ == "__main__":
    for row in QUESTIONS:
        for key in ("pattern",):
            if key in row["expect"]:
                re.compile(row["expect"][key])
        if row["expect"].get("refuse"):
            assert not re.search(r"\bp\d+\b", row["question"], re.I), row
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in QUESTIONS:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(QUESTIONS), dict(Counter(r["category"] for r in QUESTIONS)))
