"""Write questions.jsonl of the blind663 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
Products: KBM5 (ski pole basket mount), GBU2 (grip strap buckle), PBM6 (powder basket mount, no times),
QSB4 (quick-release strap buckle, document order).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
IDS = ("KBM5", "GBU2", "PBM6", "QSB4")


def products(*names):
    """Whole-word match of every product named, none of the others."""
    pattern = "(?s)" + "".join(rf"(?=.*\b{n}\b)" for n in names)
    return {"pattern": pattern, "none": [n for n in IDS if n not in names]}


def q(category, question, **expect):
    return {"category": category, "question": question, "expect": expect}


KBM5_TOOLS = ["tip clamp", "arbor press", "pin punch", "spoke jig", "hub mandrel", "circlip pliers", "pull tester"]
GBU2_TOOLS = ["frame nest", "lever jig", "pin punch", "spring pick", "ultrasonic welder", "cover press",
              "rivet press", "pull tester"]
PBM6_TOOLS = ["tip clamp", "arbor press", "glue dispenser", "hub pusher", "circlip pliers", "inspection lamp"]
QSB4_TOOLS = ["weld nest", "latch tweezers", "spring pick", "ultrasonic welder", "rivet press", "pull tester"]

QUESTIONS = [
    # first_last
    q("first_last", "what's the first thing done on KBM5?", all=["Clamp pole tip"]),
    q("first_last", "last op on the GBU2 buckle?", all=["Function check"]),
    q("first_last", "gbu2 starts with which operation", all=["Load buckle frame"]),
    q("first_last", "What's the final step on PBM6 and which tool does it use", all=["Final inspection", "inspection lamp"]),
    q("first_last", "first and last operation for the qsb4 buckle", all=["Load buckle housing", "Release test"]),
    q("first_last", "Which step closes out KBM5", all=["Pull-off test"]),
    # product_tools
    q("product_tools", "which tools do I need for KBM5", all=KBM5_TOOLS),
    q("product_tools", "Tools list for GBU2 please", all=GBU2_TOOLS),
    q("product_tools", "what tooling goes into the powder basket mount?", all=PBM6_TOOLS),
    q("product_tools", "all the tools the quick-release strap buckle takes", all=QSB4_TOOLS),
    q("product_tools", "which tools do GBU2 and QSB4 have in common",
      all=["spring pick", "ultrasonic welder", "rivet press", "pull tester"],
      none=["frame nest", "lever jig", "pin punch", "cover press", "weld nest", "latch tweezers"]),
    # product_parts
    q("product_parts", "What parts go into KBM5?",
      ids=["p16400", "p16401", "p16404", "p16405", "p16406", "p16402", "p16403"]),
    q("product_parts", "parts list for gbu2", ids=[f"p164{n:02d}" for n in range(7, 15)]),
    q("product_parts", "Which parts does the powder basket mount use",
      ids=["p16400", "p16401", "p16402", "p16415", "p16416", "p16403"]),
    q("product_parts", "QSB4 bill of materials?", ids=["p16417", "p16418", "p16410", "p16419", "p16413", "p16414"]),
    # before_after
    q("before_after", "KBM5: what has to be done before the basket hub goes on",
      all=["Drive cross pin", "Lace basket web"], none=["Set retaining ring", "Pull-off test"]),
    q("before_after", "on GBU2 what comes right after drive hinge pin", all=["Snap lever cover"], none=["Weld strap loop"]),
    q("before_after", "Everything that must be finished before Rivet grip strap on GBU2?",
      all=["Load buckle frame", "Insert cam lever", "Drive hinge pin", "Fit tension spring", "Weld strap loop",
           "Snap lever cover"], none=["Function check"]),
    q("before_after", "PBM6 - what needs doing before the hub gets seated on the ferrule",
      all=["Press ferrule", "Bond powder disc"], none=["Set retaining ring", "Final inspection"]),
    q("before_after", "does lacing the basket web on KBM5 have to wait for the ferrule press?", yes=False),
    q("before_after", "In QSB4 what follows the lid weld", all=["Rivet grip strap"],
      none=["Load buckle housing", "Insert trigger latch"]),
    q("before_after", "which ops on GBU2 can only start once the strap loop is welded", all=["Rivet grip strap"],
      none=["Drive hinge pin", "Insert cam lever", "Fit tension spring"]),
    # times
    q("times", "how long is step 4 on KBM5", pattern=r"\b90\b|1\.5 min"),
    q("times", "Total time for KBM5?", pattern=r"\b400\b|6\.67 min|6 min 40"),
    q("times", "time for the hinge pin op on gbu2", pattern=r"\b35\b"),
    q("times", "whats the cycle time of op 70 on GBU2", pattern=r"\b40\b"),
    q("times", "QSB4 total assembly time", pattern=r"\b255\b|4\.25 min|4 min 15"),
    q("times", "How long does the release test take on QSB4 and the rivet step?",
      pattern=r"(?s)(?=.*(\b90\b|1\.5 min))(?=.*\b45\b)"),
    q("times", "GBU2 all in, how many seconds", pattern=r"\b275\b"),
    # counts
    q("counts", "how many steps in KBM5", pattern=r"\b7\b|seven"),
    q("counts", "number of operations on GBU2?", pattern=r"\b8\b|eight"),
    q("counts", "How many tools does QSB4 use", pattern=r"\b6\b|six"),
    q("counts", "how many different parts on PBM6", pattern=r"\b6\b|six"),
    q("counts", "Count of tools on the GBU2 routing", pattern=r"\b8\b|eight"),
    q("counts", "steps in the powder basket mount job, how many?", pattern=r"\b6\b|six"),
    # products_using
    q("products_using", "which products use the pull tester", **products("KBM5", "GBU2", "QSB4")),
    q("products_using", "where is the arbor press used?", **products("KBM5", "PBM6")),
    q("products_using", "What uses part p16414", **products("GBU2", "QSB4")),
    q("products_using", "Which products need the retaining ring p16403", **products("KBM5", "PBM6")),
    q("products_using", "which jobs run on the ultrasonic welder", **products("GBU2", "QSB4")),
    q("products_using", "pin punch - which products?", **products("KBM5", "GBU2")),
    # loose_step
    q("loose_step", "on KBM5, the bit where the spokes get stretched into the ring, what tool is that?", all=["spoke jig"]),
    q("loose_step", "GBU2 which tool for putting the cover on the lever", all=["cover press"]),
    q("loose_step", "how long does it take to weld the lid shut on QSB4", pattern=r"\b60\b|\b1 min"),
    q("loose_step", "PBM6 which step glues the foam disc on", all=["Bond powder disc"]),
    q("loose_step", "what do they use to snap the ring into the groove on the powder basket mount", all=["circlip pliers"]),
    q("loose_step", "KBM5 where the pin gets knocked through the ferrule, how long is that", pattern=r"\b60\b|\b1 min"),
    # part_ref
    q("part_ref", "what is p16406", all=["spoke"]),
    q("part_ref", "how many of p16414 go on a GBU2", pattern=r"\b2\b|\btwo\b"),
    q("part_ref", "What's part p16416 for?", all=["contact adhesive"]),
    q("part_ref", "p16409, which step uses it", all=["Drive hinge pin"]),
    q("part_ref", "what is p16418 and which product is it in", all=["trigger latch", "QSB4"]),
    # refuse
    q("refuse", "how long does PBM6 take in total", refuse=True),
    q("refuse", "What torque is the cross pin on KBM5 driven to?", refuse=True),
    q("refuse", "who supplies the grip strap", refuse=True),
    q("refuse", "what's the takt time on line 2", refuse=True),
    q("refuse", "how long is the glue flash-off on PBM6", refuse=True),
    q("refuse", "what colour is the QSB4 housing", refuse=True),
    q("refuse", "How many operators work the KBM5 bench", refuse=True),
    q("refuse", "scrap rate on GBU2?", refuse=True),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for item in QUESTIONS:
            f.write(json.dumps(item, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(QUESTIONS), dict(Counter(i["category"] for i in QUESTIONS)))
