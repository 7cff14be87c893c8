"""Write questions.jsonl of the blind607 held-out set (run from this folder).

    /path/to/.venv/bin/python make_questions.py

Every question is written by hand, in an operator's plain (not always correct) English; the
expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
import re
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, in any order, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


GTL5_TOOLS = ["latch fixture", "bolt guide pin", "spring hook", "button press", "rivet press",
              "torque screwdriver", "test gate rig"]
WCM7_TOOLS = ["mounting nest", "anchor press", "ring fixture", "tray pusher", "torque screwdriver",
              "pad applicator", "load test rig", "packing table"]
MGL3_TOOLS = ["latch fixture", "glue dispenser", "rivet press", "spring hook", "cap press", "pull gauge"]
TCM2_TOOLS = ["mounting nest", "anchor press", "ring fixture", "torque screwdriver", "pad applicator",
              "spirit level"]

Q = [
    # first_last (6)
    ("first_last", "what is first thing to do on GTL5?",
     {"all": ["Clamp latch housing"], "none": ["Function test"]}),
    ("first_last", "GTL5 latch, which step come at the end of it",
     {"all": ["Function test"], "none": ["Clamp latch housing"]}),
    ("first_last", "wall cup mount WCM7 is starting with which operation?",
     {"all": ["Place wall plate"], "none": ["Pack mount"]}),
    ("first_last", "last job on WCM7 before it go out?",
     {"all": ["Pack mount"], "none": ["Place wall plate"]}),
    ("first_last", "MGL3 - we begin with what",
     {"all": ["Clamp latch body"], "none": ["Pull test"]}),
    ("first_last", "what we do as the final step for the twin cup mount TCM2",
     {"all": ["Level check"], "none": ["Place twin plate"]}),
    # product_tools (5)
    ("product_tools", "which tools i need for GTL5?", {"all": GTL5_TOOLS}),
    ("product_tools", "give me tool list of wall cup mount WCM7 please", {"all": WCM7_TOOLS}),
    ("product_tools", "what tooling is used to build MGL3", {"all": MGL3_TOOLS}),
    ("product_tools", "TCM2 need which tools, all of them", {"all": TCM2_TOOLS}),
    ("product_tools", "is the spirit level used for WCM7 or not?", {"yes": False}),
    # product_parts (4)
    ("product_parts", "what parts go into GTL5",
     {"ids": ["p15460", "p15461", "p15462", "p15463", "p15464", "p15465", "p15466"]}),
    ("product_parts", "WCM7 all part numbers pls",
     {"ids": ["p15470", "p15471", "p15472", "p15473", "p15474", "p15466", "p15475", "p15476"]}),
    ("product_parts", "list me the components of magnetic latch MGL3",
     {"ids": ["p15467", "p15468", "p15469", "p15464", "p15477", "p15478"]}),
    ("product_parts", "bill of material for TCM2?",
     {"ids": ["p15479", "p15471", "p15472", "p15466", "p15475"]}),
    # before_after (7)
    ("before_after", "on GTL5 which steps come right before rivet pivot pin?",
     {"all": ["Fit compression spring", "Press release button"], "none": ["Screw cover plate", "Function test"]}),
    ("before_after", "GTL5: can I press the release button before the slide bolt is in?", {"yes": True}),
    ("before_after", "what must wait until press release button is done, in GTL5? all the later ones",
     {"all": ["Rivet pivot pin", "Screw cover plate", "Function test"],
      "none": ["Insert slide bolt"]}),
    ("before_after", "WCM7 after insert drip tray, next step directly is?",
     {"all": ["Screw arm bracket"], "none": ["Place wall plate", "Apply rubber pads"]}),
    ("before_after", "everything that have to be finished before we screw the arm bracket on WCM7",
     {"all": ["Place wall plate", "Press wall anchors", "Fit cup ring", "Insert drip tray"],
      "none": ["Apply rubber pads", "Load test", "Pack mount"]}),
    ("before_after", "in MGL3 which step is after glue magnet?",
     {"all": ["Rivet lock lever"], "none": ["Pull test"]}),
    ("before_after", "TCM2, what is done just before stick pads?",
     {"all": ["Screw rings"], "none": ["Level check"]}),
    # times (7)
    ("times", "how long take step 6 on GTL5?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "time for riveting the pivot pin, GTL5", {"pattern": r"\b60\b|\b1 ?min"}),
    ("times", "if I add all step times of GTL5 together, how much it is?", {"pattern": r"\b390\b|\b6\.5 ?min"}),
    ("times", "WCM7 op 50 is how many seconds", {"pattern": r"\b45\b"}),
    ("times", "how much time for the load test in WCM7?", {"pattern": r"\b60\b|\b1 ?min"}),
    ("times", "complete time of MGL3 from begin until end?", {"pattern": r"\b270\b|\b4\.5 ?min"}),
    ("times", "gluing the magnet in MGL3, how long it takes", {"pattern": r"\b60\b|\b1 ?min"}),
    # counts (6)
    ("counts", "how many steps GTL5 has?", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "number of operations for WCM7", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "how many different parts are going in MGL3", {"pattern": r"\b(6|six)\b"}),
    ("counts", "TCM2 - how much tools are used?", {"pattern": r"\b(6|six)\b"}),
    ("counts", "how many screws we put in one WCM7?", {"pattern": r"\b(4|four)\b"}),
    ("counts", "how many rubber pad go on the back of the WCM7 plate", {"pattern": r"\b(3|three)\b"}),
    # products_using (6)
    ("products_using", "which products use the torque screwdriver?",
     {"pattern": prods("GTL5", "WCM7", "TCM2"), "none": ["MGL3"]}),
    ("products_using", "rivet press is needed for what product",
     {"pattern": prods("GTL5", "MGL3"), "none": ["WCM7", "TCM2"]}),
    ("products_using", "where do we use the anchor press?",
     {"pattern": prods("WCM7", "TCM2"), "none": ["GTL5", "MGL3"]}),
    ("products_using", "the M3 screws, in which products they go?",
     {"pattern": prods("GTL5", "WCM7", "TCM2"), "none": ["MGL3"]}),
    ("products_using", "pivot pin p15464 is in which products",
     {"pattern": prods("GTL5", "MGL3"), "none": ["WCM7", "TCM2"]}),
    ("products_using", "what products need rubber pads?",
     {"pattern": prods("WCM7", "TCM2"), "none": ["GTL5", "MGL3"]}),
    # loose_step (6)
    ("loose_step", "MGL3 the bit where magnet gets glued in, which tool for that?", {"all": ["glue dispenser"]}),
    ("loose_step", "WCM7, when we hang the weight on the ring for testing, what tool is it?",
     {"all": ["load test rig"]}),
    ("loose_step", "GTL5 the cover go on with four screws - what step is this?", {"all": ["Screw cover plate"]}),
    ("loose_step", "on TCM2 the sticking of pads on the back, what tool?", {"all": ["pad applicator"]}),
    ("loose_step", "WCM7 clicking the tray under the ring, how long is it?", {"pattern": r"\b20\b"}),
    ("loose_step", "in MGL3 where the spring is hooked between lever and body, which part number?",
     {"ids": ["p15477"]}),
    # part_ref (5)
    ("part_ref", "what is p15468?", {"all": ["magnet"]}),
    ("part_ref", "how many of part p15466 in GTL5", {"pattern": r"\b(4|four)\b"}),
    ("part_ref", "p15472 is used in which step of WCM7?", {"all": ["Fit cup ring"]}),
    ("part_ref", "what is part p15479 and for which product", {"all": ["twin wall plate", "TCM2"]}),
    ("part_ref", "how many p15471 i need for one TCM2?", {"pattern": r"\b(2|two)\b"}),
    # refuse (8)
    ("refuse", "what torque for the cover screws on GTL5?", {"refuse": True}),
    ("refuse", "who is supplier of the neodymium magnet", {"refuse": True}),
    ("refuse", "how long the whole TCM2 assembly takes?", {"refuse": True}),
    ("refuse", "what colour is the release button on GTL5", {"refuse": True}),
    ("refuse", "the test weight for WCM7 load test, how many kg?", {"refuse": True}),
    ("refuse", "how many WCM7 we make in one shift?", {"refuse": True}),
    ("refuse", "first step of the gate latch GTL9?", {"refuse": True}),
    ("refuse", "time for screw rings step in TCM2", {"refuse": True}),
]

PART_ID = re.compile(r"\bp\d+\b", re.IGNORECASE)

if __name__ == "__main__":
    for cat, q, e in Q:
        if cat == "refuse":
            assert not PART_ID.search(q), q
        if "pattern" in e:
            re.compile(e["pattern"])
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q), "questions")
