"""Write questions.jsonl of the blind414 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

CEB4_TOOLS = ["arbor press", "assembly pliers", "grease brush", "rivet gun", "spring hook", "torque driver",
              "pull tester"]
LCT7_TOOLS = ["tensioner fixture", "arbor press", "assembly pliers", "spring hook", "grease brush",
              "torque driver", "snap fixture", "force gauge"]
DBB2_TOOLS = ["bracket fixture", "arbor press", "rivet gun", "assembly pliers", "torque driver", "feeler gauge"]
PCT9_TOOLS = ["tensioner fixture", "assembly pliers", "arbor press", "spring compressor", "torque driver",
              "force gauge"]

CEB4_PARTS = ["p12240", "p12241", "p12242", "p12243", "p12244", "p12245", "p12246", "p12247"]
LCT7_PARTS = ["p12248", "p12249", "p12250", "p12251", "p12252", "p12247", "p12253"]
DBB2_PARTS = ["p12254", "p12241", "p12255", "p12244", "p12242", "p12256", "p12247"]
PCT9_PARTS = ["p12257", "p12258", "p12249", "p12259", "p12253", "p12247"]

Q = [
    # first_last (6)
    ("first_last", "whats the very first thing u do on ceb4?", {"all": ["Press bearing bush"]}),
    ("first_last", "LCT7 - which op is the last one on the sheet", {"all": ["Tension check"]}),
    ("first_last", "how does dbb2 start", {"all": ["Clamp base plate"]}),
    ("first_last", "what do we finish the pct9 tensioner with?", {"all": ["Pull test"]}),
    ("first_last", "first job on the lever tensioner lct7?", {"all": ["Load tensioner housing"]}),
    ("first_last", "and the final step of dbb2 is..?", {"all": ["Check pin play"]}),
    # product_tools (5)
    ("product_tools", "what tools do i need for ceb4", {"all": CEB4_TOOLS}),
    ("product_tools", "can u list every tool on the LCT7 routing", {"all": LCT7_TOOLS}),
    ("product_tools", "tools for dbb2?", {"all": DBB2_TOOLS}),
    ("product_tools", "which tools does the pulley tensioner pct9 take", {"all": PCT9_TOOLS}),
    ("product_tools", "what do i have to grab from the tool wall to build the ceiling blind bracket",
     {"all": CEB4_TOOLS}),
    # product_parts (4)
    ("product_parts", "what parts go into ceb4", {"ids": CEB4_PARTS}),
    ("product_parts", "parts list for lct7 pls", {"ids": LCT7_PARTS}),
    ("product_parts", "which components does the double blind bracket DBB2 need", {"ids": DBB2_PARTS}),
    ("product_parts", "what bits do i need to pick for one pct9", {"ids": PCT9_PARTS}),
    # before_after (7)
    ("before_after", "on ceb4 what has to be done right before the cover cap gets screwed on?",
     {"all": ["Grease idler pin", "Fit spring latch"], "none": ["Load test"]}),
    ("before_after", "whats next after riveting the clip on ceb4",
     {"all": ["Fit spring latch"], "none": ["Press bearing bush", "Insert idler pin", "Grease idler pin"]}),
    ("before_after", "befor mounting the guide wheel on lct7, what all has to be finished?",
     {"all": ["Load tensioner housing", "Press pivot pin", "Fit tension lever", "Hook torsion spring",
              "Grease spring seat"], "none": ["Snap safety cover", "Tension check"]}),
    ("before_after", "lct7: can i hook the torsion spring in before the pivot pin is pressed?", {"yes": True}),
    ("before_after", "what must be done before the idler pins go in on dbb2",
     {"all": ["Press bearing bushes", "Rivet spacer arm"], "none": ["Screw wall plate", "Check pin play"]}),
    ("before_after", "dbb2 what happens once the wall plate is screwed on",
     {"all": ["Check pin play"], "none": ["Clamp base plate", "Rivet spacer arm", "Fit idler pins"]}),
    ("before_after", "on pct9 which step comes just before the spring goes in",
     {"all": ["Press axle pin"], "none": ["Pull test", "Screw safety cover"]}),
    # times (7)
    ("times", "how long does the load test take on ceb4", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "ceb4 total time?", {"pattern": r"\b360\b|\b6(\.0)? ?min"}),
    ("times", "how long is step 4 on ceb4", {"pattern": r"\b90\b|\b1[.,]5 ?min"}),
    ("times", "time for op 40 on the lct7 sheet", {"pattern": r"\b35\b"}),
    ("times", "how much time for a whole lct7 tensioner", {"pattern": r"\b240\b|\b4(\.0)? ?min"}),
    ("times", "pct9 how long to put the compresion spring in", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "total assembly time of pct9?", {"pattern": r"\b285\b|\b4[.,]75 ?min"}),
    # counts (6)
    ("counts", "how many steps in ceb4", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many operations r on the lct7 routing", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many different part numbers does dbb2 use", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many tools does pct9 need altogether", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many M4 screws go into one dbb2?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "number of blind rivets on ceb4?", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using (6)
    ("products_using", "which products use the rivet gun", {"all": ["CEB4", "DBB2"], "none": ["LCT7", "PCT9"]}),
    ("products_using", "what do we use the grease brush on", {"all": ["CEB4", "LCT7"], "none": ["DBB2", "PCT9"]}),
    ("products_using", "which products is part p12249 in", {"all": ["LCT7", "PCT9"], "none": ["CEB4", "DBB2"]}),
    ("products_using", "wich products need the force gauge?", {"all": ["LCT7", "PCT9"], "none": ["CEB4", "DBB2"]}),
    ("products_using", "what products take the nylon bearing bush",
     {"all": ["CEB4", "DBB2"], "none": ["LCT7", "PCT9"]}),
    ("products_using", "are the M4 screws used in more than one product? which ones",
     {"all": ["CEB4", "LCT7", "DBB2", "PCT9"]}),
    # loose_step (6)
    ("loose_step", "ceb4: which step is the bit where you put grease on the pin", {"all": ["Grease idler pin"]}),
    ("loose_step", "on lct7 where does the cover get clicked on", {"all": ["Snap safety cover"]}),
    ("loose_step", "dbb2, the step where the extra arm in the middle gets riveted?", {"all": ["Rivet spacer arm"]}),
    ("loose_step", "pct9 which step is it where the wheel goes between the fork", {"all": ["Insert pulley wheel"]}),
    ("loose_step", "what tool is used for the bit where the ceiling clip gets riveted on ceb4",
     {"all": ["rivet gun"]}),
    ("loose_step", "on ceb4 which step do we hang the weight on it", {"all": ["Load test"]}),
    # part_ref (5)
    ("part_ref", "what is p12250", {"all": ["tension lever"]}),
    ("part_ref", "how many of p12244 go in dbb2", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "p12259 what's that for?", {"all": ["compression spring"]}),
    ("part_ref", "which step uses p12252", {"all": ["Mount guide wheel"]}),
    ("part_ref", "whats part p12257", {"all": ["wall base clip"]}),
    # refuse (8)
    ("refuse", "how long does it take to build one dbb2?", {"refuse": True}),
    ("refuse", "what torque do the screws on the ceb4 cover cap get", {"refuse": True}),
    ("refuse", "who supplies the pulley wheels for pct9", {"refuse": True}),
    ("refuse", "what colour is the safety cover on lct7", {"refuse": True}),
    ("refuse", "what release force should lct7 reach in the tension check", {"refuse": True}),
    ("refuse", "how many secs is the riveting step on dbb2", {"refuse": True}),
    ("refuse", "whats the part number of the test weight for ceb4", {"refuse": True}),
    ("refuse", "how heavy a blind can the pct9 tensioner hold", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")


if __name__ == "__main__":
    main()
