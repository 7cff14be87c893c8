"""Write questions.jsonl of the blind552 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from collections import Counter
from pathlib import Path

HERE = Path(__file__).resolve().parent

TWH4_TOOLS = ["bracket fixture", "arbor press", "pin punch", "hex key", "riveting tool", "snap pliers", "test track"]
PDC6_TOOLS = ["cylinder nest", "grease dispenser", "seal cone", "snap pliers", "spring hook", "arbor press",
              "torque screwdriver", "stroke tester"]
BRB2_TOOLS = ["bogie jig", "arbor press", "pin punch", "rubber mallet", "torque screwdriver", "test track"]
DTB8_TOOLS = ["block fixture", "pin punch", "spring hook", "push gauge", "torque screwdriver", "label printer"]

TWH4_PARTS = ["p14540", "p14541", "p14542", "p14543", "p14544", "p14545"]
PDC6_PARTS = ["p14546", "p14547", "p14548", "p14549", "p14550", "p14551", "p14552", "p14557"]
BRB2_PARTS = ["p14553", "p14541", "p14554", "p14555", "p14556", "p14546"]
DTB8_PARTS = ["p14558", "p14559", "p14550", "p14546"]


def q(category, question, **expect):
    return {"category": category, "question": question, "expect": expect}


QUESTIONS = [
    # first_last
    q("first_last", "Which operation starts the TWH4 hanger build?", all=["Clamp hanger bracket"]),
    q("first_last", "Name the last job on the pneumatic door cushion PDC6.", all=["Stroke test"]),
    q("first_last", "what do operators do first on BRB2", all=["Seat bogie housing"]),
    q("first_last", "State the final step of the damper trigger block.", all=["Label and bag"]),
    q("first_last", "On PDC6, which op is done before anything else?", all=["Load cylinder"]),
    q("first_last", "The bottom roller bogie routing closes out with which operation?", all=["Roll check"]),
    # product_tools
    q("product_tools", "List every tool needed to build a TWH4.", all=TWH4_TOOLS),
    q("product_tools", "Which tools does the PDC6 routing sheet call for?", all=PDC6_TOOLS),
    q("product_tools", "Name all the tools an operator needs for the bottom roller bogie.", all=BRB2_TOOLS),
    q("product_tools", "What tooling is used across the whole DTB8 work instruction?", all=DTB8_TOOLS),
    q("product_tools", "Is a torque screwdriver needed anywhere on the twin-wheel hanger?", yes=False),
    # product_parts
    q("product_parts", "Give me all the part numbers that go into TWH4.", ids=TWH4_PARTS),
    q("product_parts", "Which parts does one PDC6 door cushion consume?", ids=PDC6_PARTS),
    q("product_parts", "List the parts of the bottom roller bogie with their numbers.", ids=BRB2_PARTS),
    q("product_parts", "what parts make up DTB8?", ids=DTB8_PARTS),
    # before_after
    q("before_after", "On TWH4, what has to be finished right before the anti-jump clip can be snapped on?",
      all=["Insert height adjuster", "Rivet axle ends"], none=["Roll test"]),
    q("before_after", "On the twin-wheel hanger, which step waits directly on Fit axle pins?",
      all=["Rivet axle ends"], none=["Roll test", "Insert height adjuster"]),
    q("before_after", "For PDC6, name every operation that must be done before the end cap is pressed on.",
      all=["Load cylinder", "Grease bore", "Insert piston", "Mount catch lever", "Hook return spring"],
      none=["Fix mounting plate", "Stroke test"]),
    q("before_after", "In PDC6, does the catch lever have to be mounted before the bore gets greased?", yes=False),
    q("before_after", "What comes straight after the levelling cam goes in on BRB2?",
      all=["Mount guide shoe"], none=["Screw cover plate", "Roll check"]),
    q("before_after", "Which steps must all be complete before the block screws are fastened on DTB8?",
      all=["Clamp trigger body", "Insert trigger pin", "Hook return spring", "Check pin travel"],
      none=["Label and bag"]),
    q("before_after", "On DTB8, which step depends directly on the trigger pin being inserted?",
      all=["Check pin travel"], none=["Label and bag"]),
    # times (seconds as stored; minutes where the document writes minutes)
    q("times", "How long does step 7 of TWH4 take?", pattern=r"\b120\b|\b2\s*min"),
    q("times", "What is the total assembly time of the twin-wheel hanger?", pattern=r"\b390\b|\b6\.5\s*min"),
    q("times", "How many seconds are allowed for the stroke test on PDC6?", pattern=r"\b50\b"),
    q("times", "State the total work content of the PDC6 cushion.", pattern=r"\b235\b"),
    q("times", "On BRB2, how long is the bit where the cover plate gets screwed down?",
      pattern=r"\b90\b|\b1\.5\s*min"),
    q("times", "Time for op 30 on PDC6?", pattern=r"\b35\b"),
    q("times", "How long does one BRB2 bogie take to put together from start to finish?", pattern=r"\b280\b"),
    # counts
    q("counts", "How many steps are there in the TWH4 routing?", pattern=r"\b7\b|\bseven\b"),
    q("counts", "How many operations does the PDC6 routing sheet list?", pattern=r"\b8\b|\beight\b"),
    q("counts", "Count the different tools used on BRB2.", pattern=r"\b6\b|\bsix\b"),
    q("counts", "How many distinct part numbers go into the damper trigger block?", pattern=r"\b4\b|\bfour\b"),
    q("counts", "How many nylon wheels does one TWH4 hanger need?", pattern=r"\b2\b|\btwo\b"),
    q("counts", "how many tools are used in the DTB8 work instruction", pattern=r"\b6\b|\bsix\b"),
    # products_using
    q("products_using", "Which products use the arbor press?", all=["TWH4", "PDC6", "BRB2"], none=["DTB8"]),
    q("products_using", "Where is the pin punch used? Name the products.", all=["TWH4", "BRB2", "DTB8"], none=["PDC6"]),
    q("products_using", "Which products need the snap pliers?", all=["TWH4", "PDC6"], none=["BRB2", "DTB8"]),
    q("products_using", "Which assemblies call for part p14546?", all=["PDC6", "BRB2", "DTB8"], none=["TWH4"]),
    q("products_using", "Name the products the nylon wheel p14541 goes into.", all=["TWH4", "BRB2"],
      none=["PDC6", "DTB8"]),
    q("products_using", "Which products is the return spring p14550 fitted to?", all=["PDC6", "DTB8"],
      none=["TWH4", "BRB2"]),
    # loose_step
    q("loose_step", "On TWH4, which step is the one where the pin ends get peened over?", all=["Rivet axle ends"]),
    q("loose_step", "What tool do you use on PDC6 when putting the grease into the cylinder?", all=["grease dispenser"]),
    q("loose_step", "On DTB8, which tool is used where they check that the pin springs back?", all=["push gauge"]),
    q("loose_step", "Which part goes in at the PDC6 step where the spring is hooked onto the lever?", ids=["p14550"]),
    q("loose_step", "How long does it take on TWH4 to press the bearings into the wheels?",
      pattern=r"\b90\b|\b1\.5\s*min"),
    q("loose_step", "On BRB2, which operation is it where you turn the levelling cam through its range?",
      all=["Roll check"]),
    # part_ref
    q("part_ref", "What is p14544?", all=["bearing"]),
    q("part_ref", "How many of p14546 go into one PDC6?", pattern=r"\b2\b|\btwo\b"),
    q("part_ref", "What is part p14557, and which product is it for?", all=["catch lever", "PDC6"]),
    q("part_ref", "Which step on TWH4 uses p14542?", all=["Fit axle pins"]),
    q("part_ref", "Is p14553 the base part of BRB2?", yes=True),
    # refuse (the documents do not say; no part ID in the question)
    q("refuse", "How long does it take to assemble a DTB8?", refuse=True),
    q("refuse", "What torque are the M4 screws on the bogie cover plate tightened to?", refuse=True),
    q("refuse", "What is the unit cost of the twin-wheel hanger?", refuse=True),
    q("refuse", "Which supplier makes the nylon wheels?", refuse=True),
    q("refuse", "What brand of damping grease goes into the PDC6 bore?", refuse=True),
    q("refuse", "How many PDC6 cushions does the line produce per shift?", refuse=True),
    q("refuse", "What door weight is the bottom roller bogie rated for?", refuse=True),
    q("refuse", "What closing force must the PDC6 reach in the stroke test?", refuse=True),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for item in QUESTIONS:
            f.write(json.dumps(item, ensure_ascii=False) + "\n")
    print(len(QUESTIONS), dict(Counter(i["category"] for i in QUESTIONS)))
