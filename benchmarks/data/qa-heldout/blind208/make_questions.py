"""Write questions.jsonl of the blind208 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` reads them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


KIND = {"TSD3": "slew drive", "BSD5": "service disconnect", "BVV4": "vent valve", "RSK6": "splice kit"}


def products(*want: str, not_: tuple[str, ...] = ()) -> dict:
    """Every product in `want` (its ID as a whole word, or its kind), none of the IDs in `not_`."""
    pattern = "(?s)" + "".join(rf"(?=.*(?:\b{p.lower()}\b|{KIND[p]}))" for p in want)
    return {"pattern": pattern, "none": list(not_)}


TSD3_TOOLS = ["assembly fixture", "bearing press", "soft-face mallet", "backlash gauge", "grease gun",
              "torque wrench", "drive test bench"]
BSD5_TOOLS = ["housing nest", "contact press", "torque driver", "snap fixture", "soldering iron",
              "soft-face mallet", "hipot tester"]
BVV4_TOOLS = ["assembly fixture", "membrane tweezers", "O-ring tool", "ultrasonic welder", "snap fixture",
              "torque driver", "leak tester"]
RSK6_TOOLS = ["alignment jig", "soft-face mallet", "torque wrench", "straightedge", "continuity tester"]

Q = [
    # first_last (6)
    ("first_last", "What's the very first thing you do when building the TSD3?", {"all": ["Mount gear housing"]}),
    ("first_last", "On the battery service disconnect, which operation comes last?", {"all": ["Hipot test"]}),
    ("first_last", "how do you start off the vent valve for the battery pack", {"all": ["Clamp valve body"]}),
    ("first_last", "Last job on RSK6 before it's finished?", {"all": ["Check earth continuity"]}),
    ("first_last", "what's the final step when you build the tracker slew drive", {"all": ["Run-in test"]}),
    ("first_last", "Which op opens the BSD5 routing sheet?", {"all": ["Load base housing"]}),
    # product_tools (5)
    ("product_tools", "What tools do I need to put together the splice kit for the mounting rails?", {"all": RSK6_TOOLS}),
    ("product_tools", "List every tool used on TSD3.", {"all": TSD3_TOOLS}),
    ("product_tools", "Which tools does the battery pack vent valve call for?", {"all": BVV4_TOOLS}),
    ("product_tools", "what equipment has to be at the bench for BSD5", {"all": BSD5_TOOLS}),
    ("product_tools", "I'm setting up a station for the solar tracker drive. What tools will it need?", {"all": TSD3_TOOLS}),
    # product_parts (4)
    ("product_parts", "Which parts go into the TSD3? Part numbers please.",
     {"ids": ["p9280", "p9281", "p9282", "p9283", "p9284", "p9285", "p9286"]}),
    ("product_parts", "What parts does the battery service disconnect use?",
     {"ids": ["p9286", "p9287", "p9288", "p9289", "p9290", "p9291", "p9292"]}),
    ("product_parts", "parts list for the vent valve?", {"ids": ["p9293", "p9294", "p9295", "p9296", "p9297"]}),
    ("product_parts", "What do I need in the way of parts for RSK6?", {"ids": ["p9284", "p9298", "p9299"]}),
    # before_after (7)
    ("before_after", "What has to be finished before I can set the gear mesh on TSD3?",
     {"all": ["Press slewing bearing", "Insert worm shaft"],
      "none": ["Fill grease", "Mount drive motor", "Bolt seal cover", "Run-in test"]}),
    ("before_after", "Once the worm mesh is set on the slew drive, which steps can come straight after it?",
     {"all": ["Fill grease", "Mount drive motor"], "none": ["Press slewing bearing", "Insert worm shaft"]}),
    ("before_after", "Before the top cover gets snapped onto the BSD5, what all has to be done?",
     {"all": ["Load base housing", "Press contact blades", "Fit fuse link", "Mount interlock switch",
              "Solder interlock leads"], "none": ["Fit pull handle", "Hipot test"]}),
    ("before_after", "Can I mount the interlock switch on the service disconnect before the contact blades are pressed in?",
     {"yes": True}),
    ("before_after", "What comes directly after welding the membrane on the vent valve?",
     {"all": ["Snap protective cap"], "none": ["Leak test", "Clamp valve body"]}),
    ("before_after", "What step has to be done right before the lock nut goes on BVV4?",
     {"all": ["Snap protective cap"], "none": ["Leak test"]}),
    ("before_after", "On the rail splice kit, which step comes just before the alignment check?",
     {"all": ["Tighten splice bolts"], "none": ["Check earth continuity"]}),
    # times (7)
    ("times", "How long does pressing in the slewing bearing take on TSD3?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "Total assembly time for the slew drive?", {"pattern": r"\b745\b|12 min\w* 25"}),
    ("times", "How many seconds is step 4 of TSD3?", {"pattern": r"\b180\b"}),
    ("times", "how long is the hipot test on the service disconnect", {"pattern": r"\b70\b"}),
    ("times", "What's the total time to build one BSD5?", {"pattern": r"\b290\b"}),
    ("times", "How long does it take to weld the membrane in the vent valve?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "Add up all the step times for BVV4: what's the total?", {"pattern": r"\b340\b"}),
    # counts (6)
    ("counts", "How many steps are there in the TSD3 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many operations does the rail splice kit have", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many different tools does the slew drive need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct parts are in the vent valve?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many rail sections does the splice kit join?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "How many ops are on the BSD5 routing sheet?", {"pattern": r"\b8\b|\beight\b"}),
    # products_using (6)
    ("products_using", "Which products use the soft-face mallet?", products("TSD3", "BSD5", "RSK6", not_=("BVV4",))),
    ("products_using", "where is the torque wrench used?", products("TSD3", "RSK6", not_=("BSD5", "BVV4"))),
    ("products_using", "Which of our products need a torque driver?", products("BSD5", "BVV4", not_=("TSD3", "RSK6"))),
    ("products_using", "What gets built with the snap fixture?", products("BSD5", "BVV4", not_=("TSD3", "RSK6"))),
    ("products_using", "Which products take the M6 socket screws?", products("TSD3", "BSD5", not_=("BVV4", "RSK6"))),
    ("products_using", "The M8 hex bolts, which assemblies are they used in?", products("TSD3", "RSK6", not_=("BSD5", "BVV4"))),
    # loose_step (6)
    ("loose_step", "On the slew drive, which step is the one where the motor gets bolted on?", {"all": ["Mount drive motor"]}),
    ("loose_step", "Which step of BSD5 is where you solder the switch wires?", {"all": ["Solder interlock leads"]}),
    ("loose_step", "what tool do I use for the step where the cap clicks on over the membrane",
     {"all": ["snap fixture"]}),
    ("loose_step", "On the rail kit, which step is where you check the rails line up flush?", {"all": ["Check alignment"]}),
    ("loose_step", "When you take the play out between the worm and the ring on TSD3, what tool is that done with?",
     {"all": ["backlash gauge"]}),
    ("loose_step", "Which step puts the handle on the service disconnect, and with what tool?",
     {"all": ["Fit pull handle", "soft-face mallet"]}),
    # part_ref (5)
    ("part_ref", "What is p9289 for?", {"all": ["fuse link"], "pattern": r"\bbsd5\b|service disconnect"}),
    ("part_ref", "How many of part p9284 go into one TSD3?", {"pattern": r"\b6\b|\bsix\b"}),
    ("part_ref", "what's p9295", {"all": ["O-ring"]}),
    ("part_ref", "Which step uses p9299?", {"all": ["Insert splice bar"]}),
    ("part_ref", "How many p9288 are needed per service disconnect?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse (8)
    ("refuse", "What torque do the seal cover bolts on TSD3 get tightened to?", {"refuse": True}),
    ("refuse", "What test voltage does the BSD5 hipot test use?", {"refuse": True}),
    ("refuse", "How long does it take to tighten the splice bolts on RSK6?", {"refuse": True}),
    ("refuse", "Who supplies the DC gear motor for the slew drive?", {"refuse": True}),
    ("refuse", "What kind of grease goes into the slew drive gear cavity?", {"refuse": True}),
    ("refuse", "What's the maximum allowed leak rate in the vent valve leak test?", {"refuse": True}),
    ("refuse", "What temperature should the soldering iron be at for the interlock leads?", {"refuse": True}),
    ("refuse", "What's the first step on the inverter fan tray?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
