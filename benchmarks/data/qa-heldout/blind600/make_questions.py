"""Write questions.jsonl of the blind600 held-out set (run from this folder).

Every expectation was checked against the documents in docs/ and `kb show <ID> --json` in a private
store: times in seconds as stored (the minute form allowed where it is natural), counts by tolerant
patterns, part lists as exact ID sets, products by whole-word patterns.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


LTG61_TOOLS = ["housing fixture", "cartridge press", "torque wrench", "pin press", "catch pliers",
               "torque driver", "high-pressure test rig"]
NSK27_TOOLS = ["socket fixture", "ball loader", "spring mandrel", "O-ring pick", "arbor press",
               "circlip pliers", "pull tester", "high-pressure test rig"]
RNS53_TOOLS = ["socket fixture", "arbor press", "rotor tweezers", "O-ring pick", "torque wrench",
               "high-pressure test rig"]
PGT4_TOOLS = ["housing fixture", "pin press", "spring hook", "catch pliers", "torque driver",
              "trigger cycle tester"]

LTG61_PARTS = [f"p{n}" for n in range(15340, 15349)]
NSK27_PARTS = ["p15350", "p15351", "p15352", "p15353", "p15354", "p15342"]
RNS53_PARTS = ["p15355", "p15356", "p15357", "p15358", "p15342"]
PGT4_PARTS = ["p15349", "p15344", "p15345", "p15359", "p15346", "p15348"]

Q = [
    # first_last (6)
    ("first_last", "whats the first op on ltg61", {"all": ["Clamp gun housing"]}),
    ("first_last", "nsk27 last step?", {"all": ["Leak test"]}),
    ("first_last", "what do we kick off rns53 with", {"all": ["Clamp nozzle housing"]}),
    ("first_last", "pgt4 - final operation b4 it ships?", {"all": ["Function test"]}),
    ("first_last", "rns53 finishes on what", {"all": ["Spin test"]}),
    ("first_last", "1st thing u do on the pistol grip trigger?", {"all": ["Clamp grip body"]}),
    # product_tools (5)
    ("product_tools", "tools needed for ltg61?", {"all": LTG61_TOOLS}),
    ("product_tools", "what kit do i need at the station to build the quick connect nozzle socket",
     {"all": NSK27_TOOLS}),
    ("product_tools", "list every tool on rns53 pls", {"all": RNS53_TOOLS}),
    ("product_tools", "pgt4 tool list", {"all": PGT4_TOOLS}),
    ("product_tools", "lance trigger gun - which tools do we need, all of em", {"all": LTG61_TOOLS}),
    # product_parts (4)
    ("product_parts", "parts list for ltg61", {"ids": LTG61_PARTS}),
    ("product_parts", "what parts go into nsk27?", {"ids": NSK27_PARTS}),
    ("product_parts", "rns53 bom", {"ids": RNS53_PARTS}),
    ("product_parts", "gimme all the part numbers on the pistol grip trigger", {"ids": PGT4_PARTS}),
    # before_after (7)
    ("before_after", "ltg61 what has to be done before close housing",
     {"all": ["Fit inlet swivel", "Fit safety catch"], "none": ["Leak test"]}),
    ("before_after", "nsk27 whats right after the bore o-ring goes in",
     {"all": ["Press on locking sleeve"], "none": ["Snap retaining ring", "Pull test"]}),
    ("before_after", "on ltg61 does the inlet swivel need the trigger lever mounted first?", {"yes": False}),
    ("before_after", "pgt4 everything that has to be finished b4 we close the grip",
     {"all": ["Clamp grip body", "Mount trigger lever", "Hook return spring", "Fit safety catch"],
      "none": ["Function test"]}),
    ("before_after", "rns53 very next step after pressing the ceramic seat?",
     {"all": ["Drop in rotor"], "none": ["Clamp nozzle housing", "Spin test"]}),
    ("before_after", "nsk27 - all the ops that gotta be done before the pull test",
     {"all": ["Clamp socket body", "Insert locking balls", "Fit sleeve spring", "Fit bore O-ring",
              "Press on locking sleeve", "Snap retaining ring"], "none": ["Leak test"]}),
    ("before_after", "ltg61 what follows once the safety catch is fitted",
     {"all": ["Close housing"], "none": ["Mount trigger lever", "Insert valve cartridge", "Clamp gun housing"]}),
    # times (7)
    ("times", "how long is step 2 on ltg61", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "ltg61 total time?", {"pattern": r"\b555\b|\b9\.25 ?min|\b9 ?min(ute)?s? (and )?15"}),
    ("times", "nsk27 pull test how many secs", {"pattern": r"\b45\b"}),
    ("times", "whats the full build time on the quick connect socket nsk27", {"pattern": r"\b275\b"}),
    ("times", "rns53 - how long to screw the qc plug in", {"pattern": r"\b60\b|\b1 ?min"}),
    ("times", "how long's the spin test", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "rns53 start to finish, how long all up", {"pattern": r"\b305\b|\b5 ?min(ute)?s? (and )?5\b"}),
    # counts (6)
    ("counts", "how many steps in ltg61", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "nsk27 number of ops?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many parts does rns53 use", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "how many diff tools on pgt4", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "ltg61 how many different part numbers", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "how many housing screws go in the lance trigger gun", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using (6)
    ("products_using", "which products use the torque wrench",
     {"pattern": both("ltg61", "rns53"), "none": ["nsk27", "pgt4"]}),
    ("products_using", "who uses the high pressure test rig?",
     {"pattern": both("ltg61", "nsk27", "rns53"), "none": ["pgt4"]}),
    ("products_using", "what builds is p15342 in",
     {"pattern": both("ltg61", "nsk27", "rns53"), "none": ["pgt4"]}),
    ("products_using", "pivot pin p15345 - which products have it",
     {"pattern": both("ltg61", "pgt4"), "none": ["nsk27", "rns53"]}),
    ("products_using", "where do we use the socket fixture",
     {"pattern": both("nsk27", "rns53"), "none": ["ltg61", "pgt4"]}),
    ("products_using", "catch pliers get used on which products",
     {"pattern": both("ltg61", "pgt4"), "none": ["nsk27", "rns53"]}),
    # loose_step (6)
    ("loose_step", "on ltg61 which step is it where the cartridge gets pushed into the housing",
     {"all": ["Insert valve cartridge"]}),
    ("loose_step", "nsk27 the bit where the balls get dropped in the holes - what tool", {"all": ["ball loader"]}),
    ("loose_step", "whats the op called where the rotor sits into the ceramic seat on rns53",
     {"all": ["Drop in rotor"]}),
    ("loose_step", "pgt4 what do we use to put the return spring on", {"all": ["spring hook"]}),
    ("loose_step", "ltg61 the bit where the right half goes on and gets screwed down, how long",
     {"pattern": r"\b120\b|\b2 ?min"}),
    ("loose_step", "nsk27 when the sleeve gets pressed over the balls, which tool", {"all": ["arbor press"]}),
    # part_ref (5)
    ("part_ref", "what is p15356", {"all": ["ceramic seat"]}),
    ("part_ref", "how many p15351 per nsk27", {"pattern": r"\b6\b|\bsix\b"}),
    ("part_ref", "p15348 on pgt4, qty?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "p15359 whats that for", {"all": ["return spring"]}),
    ("part_ref", "which step uses p15353", {"pattern": r"press on locking sleeve|\bstep 5\b|\bop 50\b"}),
    # refuse (8)
    ("refuse", "torque setting for the inlet swivel on ltg61?", {"refuse": True}),
    ("refuse", "how long does pgt4 take to build", {"refuse": True}),
    ("refuse", "whats the test pressure on the nsk27 leak test", {"refuse": True}),
    ("refuse", "who supplies the ceramic seats", {"refuse": True}),
    ("refuse", "which grease goes on the o-rings", {"refuse": True}),
    ("refuse", "how many nsk27 r we meant to do per shift", {"refuse": True}),
    ("refuse", "what colour is the trigger lever", {"refuse": True}),
    ("refuse", "whats step 9 on ltg61", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, question, expect in Q:
            f.write(json.dumps({"category": cat, "question": question, "expect": expect}) + "\n")
    print(len(Q), "questions")
