"""Write questions.jsonl of the blind263 held-out set (run from this folder). Facts from docs/ and `kb show`."""

import json
from pathlib import Path

SLK4_TOOLS = ["housing fixture", "paste dispenser", "torque driver", "lens press", "connector pliers",
              "gasket roller", "photometer"]
LRH6_TOOLS = ["assembly nest", "torque driver", "reflector gauge", "clip pliers", "connector pliers",
              "gasket roller", "photometer"]
RSL7_TOOLS = ["housing fixture", "socket wrench", "torque driver", "ESD gloves", "gland spanner",
              "gasket roller", "photometer"]
SLK4_PARTS = [f"p{n}" for n in range(5280, 5289)]
LRH6_PARTS = ["p5283", "p5285", "p5287"] + [f"p{n}" for n in range(5289, 5295)]
RSL7_PARTS = ["p5283", "p5287"] + [f"p{n}" for n in range(5295, 5300)]

Q = [
    # first_last
    ("first_last", "What's the opening op on the SLK4 routing?", {"all": ["Mount housing"]}),
    ("first_last", "Which operation closes out SLK4?", {"all": ["Light test"]}),
    ("first_last", "Where does the LRH6 routing start - what's done first?", {"all": ["Load base ring"]}),
    ("first_last", "final operation in the LRH6 sheet?", {"all": ["Light test"]}),
    ("first_last", "For RSL7, which step is performed first?", {"all": ["Clamp housing"]}),
    ("first_last", "What does the RSL7 build end with?", {"all": ["Function test"]}),
    # product_tools
    ("product_tools", "List every tool the SLK4 routing calls for.", {"all": SLK4_TOOLS}),
    ("product_tools", "Which tooling do I need to set up at the stations for LRH6?", {"all": LRH6_TOOLS}),
    ("product_tools", "what tools go into building an RSL7", {"all": RSL7_TOOLS}),
    ("product_tools", "Is a torque driver used anywhere on RSL7?", {"yes": True}),
    ("product_tools", "Does SLK4 need a socket wrench at any step?", {"yes": False}),
    # product_parts
    ("product_parts", "Give me the full bill of parts for SLK4 with part numbers.", {"ids": SLK4_PARTS}),
    ("product_parts", "Which part numbers are consumed on the LRH6 routing?", {"ids": LRH6_PARTS}),
    ("product_parts", "parts list for RSL7 please", {"ids": RSL7_PARTS}),
    ("product_parts", "What does the post-top lantern head consist of? All part IDs, please.", {"ids": LRH6_PARTS}),
    # before_after
    ("before_after", "On SLK4, what has to be finished immediately before Connect wiring can start?",
     {"all": ["Fit lens array", "Mount driver"], "none": ["Close cover"]}),
    ("before_after", "Which ops follow directly after step 1 on SLK4?",
     {"all": ["Apply thermal paste", "Mount driver"], "none": ["Screw LED board"]}),
    ("before_after", "Does the thermal paste have to be applied before Connect wiring on SLK4, even indirectly?",
     {"yes": True}),
    ("before_after", "On SLK4, is Mount driver a prerequisite for Fit lens array?", {"yes": False}),
    ("before_after", "LRH6: which operations must be complete before op 50 can begin?",
     {"all": ["Seat reflector", "Mount driver"], "none": ["Fit globe"]}),
    ("before_after", "What's the next op after op 60 on LRH6?",
     {"all": ["Tighten clamp ring"], "none": ["Connect wiring"]}),
    ("before_after", "For RSL7, what do we do right after the controller is installed?",
     {"all": ["Tighten cable gland"], "none": ["Mount NEMA socket"]}),
    # times
    ("times", "How long is step 3 on SLK4?", {"pattern": r"\b90\b|1\.5\s*min"}),
    ("times", "What's the total work content of SLK4?", {"pattern": r"\b615\b|10\.25\s*min"}),
    ("times", "cycle time of op 70 on LRH6?", {"pattern": r"\b25\b"}),
    ("times", "How much time is allowed for fitting the globe on LRH6?", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "Sum of all operation times on LRH6?", {"pattern": r"\b360\b|\b6\s*min"}),
    ("times", "How long does the light test take on SLK4?", {"pattern": r"\b180\b|\b3\s*min"}),
    ("times", "How many seconds does pressing the lens array take on SLK4?", {"pattern": r"\b50\b"}),
    # counts
    ("counts", "How many operations are on the SLK4 routing?", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "Number of steps for RSL7?", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "How many distinct part numbers does LRH6 use?", {"pattern": r"\b(9|nine)\b"}),
    ("counts", "How many different tools does RSL7 need?", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "In total, how many M4 screws p5283 go into one SLK4?", {"pattern": r"\b(6|six)\b"}),
    ("counts", "how many ops are there on the LRH6 sheet", {"pattern": r"\b(8|eight)\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?", {"all": ["SLK4", "LRH6", "RSL7"]}),
    ("products_using", "Where is part p5283 used?", {"all": ["SLK4", "LRH6", "RSL7"]}),
    ("products_using", "Which products need the housing fixture?", {"all": ["SLK4", "RSL7"], "none": ["LRH6"]}),
    ("products_using", "Which routings consume the LED driver p5285?", {"all": ["SLK4", "LRH6"], "none": ["RSL7"]}),
    ("products_using", "Connector pliers - which products is that tool needed for?",
     {"all": ["SLK4", "LRH6"], "none": ["RSL7"]}),
    ("products_using", "where-used for the silicone gasket p5287?", {"all": ["SLK4", "LRH6", "RSL7"]}),
    # loose_step
    ("loose_step", "On SLK4, which step is the one where the heat-conducting goo gets spread on the pad?",
     {"all": ["thermal paste"]}),
    ("loose_step", "LRH6: what tool is used where the ring round the globe foot gets clamped down?",
     {"all": ["torque driver"]}),
    ("loose_step", "RSL7: when the mains cable is pushed through at the back, what tool does the operator use?",
     {"all": ["gland spanner"]}),
    ("loose_step", "SLK4: which part goes on when the optics get clicked over the board?", {"ids": ["p5284"]}),
    ("loose_step", "LRH6: lining up the reflector cone - how long is that op?", {"pattern": r"\b35\b"}),
    ("loose_step", "RSL7: which step number is the one where the dimming controller is plugged in?",
     {"pattern": r"\b4\b"}),
    # part_ref
    ("part_ref", "What is p5286?", {"all": ["wire harness"]}),
    ("part_ref", "what's p5291 used for", {"all": ["reflector"]}),
    ("part_ref", "How many of p5283 go in at step 3 of RSL7?", {"pattern": r"\b(4|four)\b"}),
    ("part_ref", "Which step installs p5298?", {"all": ["Install controller"]}),
    ("part_ref", "What is part p5289 on the LRH6 routing?", {"all": ["base ring"]}),
    # refuse (no part ID)
    ("refuse", "What's the cycle time for Close cover on RSL7?", {"refuse": True}),
    ("refuse", "Total assembly time for one RSL7?", {"refuse": True}),
    ("refuse", "Which torque setting is used for the M4 screws on SLK4?", {"refuse": True}),
    ("refuse", "Who supplies the LED driver?", {"refuse": True}),
    ("refuse", "How many lumens must SLK4 reach in the light test?", {"refuse": True}),
    ("refuse", "What's the unit cost of the polycarbonate globe?", {"refuse": True}),
    ("refuse", "What IP rating does RSL7 have?", {"refuse": True}),
    ("refuse", "What colour temperature are the LEDs on LRH6?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(Path(__file__).resolve().parent / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
