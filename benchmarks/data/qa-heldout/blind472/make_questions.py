"""Write questions.jsonl of the blind472 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def q(category, question, **expect):
    return {"category": category, "question": question, "expect": expect}


def t(seconds, *alts):
    """A time pattern: the seconds as stored, or a natural minute form."""
    return "|".join([rf"\b{seconds}\b", *alts])


def n(num, word):
    return rf"\b{num}\b|\b{word}\b"


DLC9_PARTS = ["p13224", "p13225", "p13226", "p13227", "p13228", "p13229", "p13220", "p13221"]
TLC2_PARTS = ["p13230", "p13231", "p13232", "p13221", "p13220", "p13233"]
DCB7_PARTS = ["p13234", "p13236", "p13235", "p13223", "p13237", "p13222"]
KCB3_PARTS = ["p13238", "p13239", "p13223", "p13222"]

QUESTIONS = [
    # first_last
    q("first_last", "what's the very first thing we do on a DLC9 column?", all=["Clamp outer tube"]),
    q("first_last", "TLC2 - which op opens the routing?", all=["Load inner tube"]),
    q("first_last", "Which job finishes off a TLC2 before it leaves the line?", all=["Load test"]),
    q("first_last", "last operation on the dcb7 box?", all=["Hipot test"]),
    q("first_last", "Where does the KCB3 build start?", all=["Seat housing shell"]),
    q("first_last", "What's the final step on the single-motor control box KCB3?", all=["Function test"]),
    # product_tools
    q("product_tools", "I need to stage tooling for DLC9, what tools does it use?",
      all=["column fixture", "rubber mallet", "grease gun", "spindle wrench", "torque driver", "arbor press",
           "column test rig"], none=["feeler gauge", "cable tie gun"]),
    q("product_tools", "Give me the full tool list for the inverted leg column.",
      all=["column fixture", "arbor press", "grease gun", "spindle wrench", "torque driver", "cable tie gun",
           "feeler gauge", "column test rig"], none=["rubber mallet"]),
    q("product_tools", "what tools have to be at the bench to build a DCB7",
      all=["box fixture", "board press", "crimping tool", "connector pliers", "torque driver", "label printer",
           "hipot tester"], none=["soldering iron", "electric screwdriver"]),
    q("product_tools", "Tools needed for KCB3, all of them please",
      all=["box fixture", "board press", "crimping tool", "soldering iron", "electric screwdriver",
           "label printer", "control box tester"], none=["torque driver", "connector pliers", "hipot tester"]),
    q("product_tools", "Which tool does the DLC9 need that the TLC2 doesn't use at all?",
      all=["rubber mallet"], none=["feeler gauge", "cable tie gun"]),
    # product_parts
    q("product_parts", "Pick list for one DLC9: which part numbers?", ids=DLC9_PARTS),
    q("product_parts", "What parts go into the TLC2 column?", ids=TLC2_PARTS),
    q("product_parts", "list every part on the dual-motor control box", ids=DCB7_PARTS),
    q("product_parts", "Which components do I need to kit for a KCB3?", ids=KCB3_PARTS),
    # before_after
    q("before_after", "On the DLC9, what has to be done before the spindle can go in?",
      all=["Insert middle tube", "Grease spindle"], none=["Fit top plate", "Press end cap", "Mount motor"]),
    q("before_after", "Once the spindle's in on DLC9, which jobs can start straight away?",
      all=["Fit top plate", "Press end cap"], none=["Mount motor", "Stroke test"]),
    q("before_after", "DLC9: does pressing in the end cap have to wait for the motor to be mounted?", yes=False),
    q("before_after", "Which ops feed directly into op 80 on TLC2?",
      all=["Route motor cable", "Check spindle play"], none=["Press guide bushings", "Grease lead screw"]),
    q("before_after", "Does the TLC2 load test depend, even indirectly, on the guide bushings being pressed?",
      yes=True),
    q("before_after", "what's the DCB7 harness plugging waiting on?",
      all=["Fit main board", "Crimp mains leads"], none=["Close cover", "Hipot test"]),
    q("before_after", "Once the cover is closed on a DCB7, what's the next job?",
      all=["Apply rating label"], none=["Plug supply harness"]),
    q("before_after", "KCB3 - what comes right before the lid gets screwed on?",
      all=["Solder motor socket"], none=["Apply type label"]),
    # times
    q("times", "How long does step 2 on the DLC9 take?", pattern=t(90, r"1\.5 min", r"one and a half min")),
    q("times", "total build time for a DLC9?", pattern=t(620, r"10 min\w*,? (and )?20 s", r"\b10:20\b")),
    q("times", "Add up the TLC2 routing for me, how many seconds all in?", pattern=t(385, r"6 min\w*,? (and )?25 s")),
    q("times", "What's the time on op 50 for TLC2?", pattern=t(65, r"1 min\w*,? (and )?5 s")),
    q("times", "how much time do we allow for soldering the motor socket on KCB3", pattern=t(90, r"1\.5 min")),
    q("times", "Whole KCB3 box, start to finish, how long?", pattern=t(390, r"6\.5 min", r"6 min\w*,? (and )?30 s")),
    q("times", "How long is the full-stroke test at the end of the DLC9 build?", pattern=t(180, r"\b3 min")),
    # counts
    q("counts", "How many steps does the KCB3 have?", pattern=n(7, "seven")),
    q("counts", "number of operations on DCB7?", pattern=n(8, "eight")),
    q("counts", "How many different tools does the TLC2 routing call for?", pattern=n(8, "eight")),
    q("counts", "DLC9 - how many distinct tools?", pattern=n(7, "seven")),
    q("counts", "How many different part numbers are on the DCB7?", pattern=n(6, "six")),
    q("counts", "How many guide bushings go into one TLC2?", pattern=n(2, "two")),
    # products_using
    q("products_using", "Which products need the torque driver?", all=["DLC9", "TLC2", "DCB7"], none=["KCB3"]),
    q("products_using", "Where does the 24 V motor p13221 get used - which products?",
      all=["DLC9", "TLC2"], none=["DCB7", "KCB3"]),
    q("products_using", "which of our builds use a crimping tool", all=["DCB7", "KCB3"], none=["DLC9", "TLC2"]),
    q("products_using", "What products take the ST3.5 screws p13222?", all=["DCB7", "KCB3"], none=["DLC9", "TLC2"]),
    q("products_using", "Which columns go through the column test rig?", all=["DLC9", "TLC2"], none=["DCB7", "KCB3"]),
    q("products_using", "who uses the soldering iron?",
      all=["KCB3"], none=["DLC9", "TLC2", "DCB7"]),
    # loose_step
    q("loose_step", "How long is the job on DLC9 where the middle tube gets tapped into the outer one?",
      pattern=t(90, r"1\.5 min")),
    q("loose_step", "On TLC2, what do they use to push the bushings in?", all=["arbor press"]),
    q("loose_step", "On the DCB7, which step number is the one where the harness gets plugged into the board?",
      pattern=r"\b5\b"),
    q("loose_step", "What parts are used when the KCB3 lid gets screwed down?", ids=["p13222"]),
    q("loose_step", "When the motor goes onto the top plate on DLC9, what tool is that?", all=["torque driver"]),
    q("loose_step", "For the TLC2, the check where they measure play at the end of the screw - what gauge is used?",
      all=["feeler gauge"]),
    # part_ref
    q("part_ref", "what is p13226?", all=["glide pad"]),
    q("part_ref", "How many of p13220 go on a TLC2?", pattern=n(2, "two")),
    q("part_ref", "p13233 - which step uses it?", all=["Route motor cable"]),
    q("part_ref", "What's part p13237 for?", all=["housing cover"]),
    q("part_ref", "Where does p13239 go in?", all=["Insert controller board"]),
    # refuse
    q("refuse", "How long does the hipot test on DCB7 take?", refuse=True),
    q("refuse", "What test voltage is used for the DCB7 hipot?", refuse=True),
    q("refuse", "What torque do the top plate screws on the DLC9 get?", refuse=True),
    q("refuse", "Who supplies the 24 V DC motor?", refuse=True),
    q("refuse", "What's the stroke length of the TLC2?", refuse=True),
    q("refuse", "Walk me through the assembly of the HD4 hand switch.", refuse=True),
    q("refuse", "Which grease type goes on the DLC9 spindle?", refuse=True),
    q("refuse", "How heavy is the load in the TLC2 load test?", refuse=True),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for row in QUESTIONS:
            f.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(QUESTIONS), dict(Counter(r["category"] for r in QUESTIONS)))
