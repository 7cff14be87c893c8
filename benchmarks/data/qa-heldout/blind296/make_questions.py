"""Write questions.jsonl of the blind296 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids: str) -> str:
    """Pattern: every product ID named, as whole words, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "What's the very first thing done when building the XBT4 bucky tray?", {"all": ["Load tray frame"]}),
    ("first_last", "Which operation closes out the XBT4 routing?", {"all": ["Travel test"]}),
    ("first_last", "BLK7 lock: where does assembly start?", {"all": ["Load lock housing"]}),
    ("first_last", "What is the final step on the bucky lock BLK7 before it leaves the station?", {"all": ["Lock function test"]}),
    ("first_last", "For the CSH3 cassette holder, which operation do I begin with?", {"all": ["Clamp holder plate"]}),
    ("first_last", "and the last operation on CSH3?", {"all": ["Cassette fit check"]}),
    # product_tools
    ("product_tools", "List every tool I need at the bench to build an XBT4.",
     {"all": ["tray fixture", "torque driver", "suction lifter", "spring hook", "jaw fitting gauge", "tray test rig"]}),
    ("product_tools", "What tooling does the BLK7 bucky lock call for, across all its steps?",
     {"all": ["lock nest", "arbor press", "spring hook", "torque driver", "crimping pliers", "cover press", "lock tester"]}),
    ("product_tools", "Which tools are used on the cassette holder CSH3?",
     {"all": ["tray fixture", "arbor press", "spring hook", "torque driver", "cable clip pliers", "label applicator", "test cassette"]}),
    ("product_tools", "What do I use to check the XBT4 at the end, the tray travel check?", {"all": ["tray test rig"]}),
    ("product_tools", "Which tool fastens the size sensor on CSH3?", {"all": ["torque driver"]}),
    # product_parts
    ("product_parts", "Give me the full parts list for XBT4 with part numbers.",
     {"ids": ["p10280", "p10281", "p10282", "p10283", "p10284", "p10285", "p10286"]}),
    ("product_parts", "Which part numbers go into a BLK7 bucky lock?",
     {"ids": ["p10287", "p10288", "p10289", "p10290", "p10291", "p10292", "p10285"]}),
    ("product_parts", "What components does CSH3 consume? I need the part numbers.",
     {"ids": ["p10293", "p10294", "p10283", "p10295", "p10285", "p10296", "p10297"]}),
    ("product_parts", "On the XBT4, which parts get fitted in the step where the pull handle goes on?",
     {"ids": ["p10286", "p10285"]}),
    # before_after
    ("before_after", "What has to be finished immediately before the tray handle can be screwed onto XBT4?",
     {"all": ["Insert anti-scatter grid", "Mount clamp jaws"], "none": ["Travel test"]}),
    ("before_after", "Once the XBT4 tray frame is loaded in the fixture, which operations can start right away?",
     {"all": ["Mount grid holder", "Fit clamp springs"], "none": ["Attach tray handle", "Travel test"]}),
    ("before_after", "On BLK7, everything that must be done (directly or indirectly) before the cover gets closed?",
     {"all": ["Load lock housing", "Insert lock bolt", "Fit return spring", "Mount solenoid", "Crimp coil leads"],
      "none": ["Lock function test"]}),
    ("before_after", "BLK7: what's the next operation after the solenoid coil is fastened?",
     {"all": ["Crimp coil leads"], "none": ["Fit return spring", "Lock function test"]}),
    ("before_after", "After pressing in the guide rollers on the CSH3, what comes next?",
     {"all": ["Hook clamp springs"], "none": ["Mount size sensor", "Cassette fit check"]}),
    ("before_after", "Which XBT4 steps are prerequisites for sliding the anti-scatter grid in, all the way back to the start?",
     {"all": ["Mount grid holder", "Load tray frame"], "none": ["Fit clamp springs", "Mount clamp jaws"]}),
    ("before_after", "Does the return spring on BLK7 have to be fitted before the solenoid is mounted?", {"yes": False}),
    # times
    ("times", "What's the total assembly time for one XBT4 bucky tray?", {"pattern": r"\b370\b"}),
    ("times", "How long does a BLK7 lock take to assemble in total?", {"pattern": r"\b275\b"}),
    ("times", "XBT4 step 2, how much time is allotted?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "How many seconds for crimping the coil leads on the bucky lock?", {"pattern": r"\b40\b"}),
    ("times", "How long is the travel test on XBT4?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "Time for step 4 of BLK7?", {"pattern": r"\b55\b"}),
    ("times", "XBT4: clamp springs and clamp jaws together, how much time is that?", {"pattern": r"\b90\b|\b1\.5 min"}),
    # counts
    ("counts", "How many operations are in the XBT4 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Number of steps to build the CSH3?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does XBT4 need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct part numbers are in the BLK7 bill of materials?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Total count of M4 screws going into one XBT4?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many guide rollers does the cassette holder take?", {"pattern": r"\b4\b|\bfour\b"}),
    # products_using
    ("products_using", "Which products are built using the tray fixture?",
     {"pattern": both("XBT4", "CSH3"), "none": ["BLK7"]}),
    ("products_using", "Where is the arbor press used, which products?",
     {"pattern": both("BLK7", "CSH3"), "none": ["XBT4"]}),
    ("products_using", "Which assemblies need a torque driver?", {"pattern": both("XBT4", "BLK7", "CSH3")}),
    ("products_using", "Which products use the M4 screws p10285?", {"pattern": both("XBT4", "BLK7", "CSH3")}),
    ("products_using", "The clamp springs, which products have them?",
     {"pattern": both("XBT4", "CSH3"), "none": ["BLK7"]}),
    ("products_using", "Is the spring hook shared between products? Which ones use it?",
     {"pattern": both("XBT4", "BLK7", "CSH3")}),
    # loose_step
    ("loose_step", "On BLK7, what do I use for the bit where terminals go onto the coil wires?", {"all": ["crimping pliers"]}),
    ("loose_step", "XBT4: which step number is the one where the grid with the lead strips slides in?",
     {"pattern": r"\b3\b"}),
    ("loose_step", "CSH3, the step where the cable is clipped along the plate edge: which part goes in there?",
     {"ids": ["p10296"]}),
    ("loose_step", "Bucky lock, when the lid is snapped over the bolt and coil, what tool is that done with?",
     {"all": ["cover press"]}),
    ("loose_step", "How long does the part where the pull handle gets screwed onto the tray take on XBT4?",
     {"pattern": r"\b35\b"}),
    ("loose_step", "For the CSH3 sticker on the underside of the plate, what tool do I grab?", {"all": ["label applicator"]}),
    # part_ref
    ("part_ref", "What is p10282?", {"all": ["anti-scatter grid"]}),
    ("part_ref", "How many of p10294 does one CSH3 take?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "In which operation is p10290 installed?", {"all": ["Mount solenoid"]}),
    ("part_ref", "Quantity of p10291 per bucky lock?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "what's part p10287 used for", {"all": ["lock housing"]}),
    # refuse
    ("refuse", "What torque should the grid holder screws on XBT4 be tightened to?", {"refuse": True}),
    ("refuse", "How long does it take to assemble one CSH3 cassette holder?", {"refuse": True}),
    ("refuse", "What current does the BLK7 solenoid coil draw?", {"refuse": True}),
    ("refuse", "Who supplies the anti-scatter grid for the XBT4?", {"refuse": True}),
    ("refuse", "What grid ratio does the XBT4 anti-scatter grid have?", {"refuse": True}),
    ("refuse", "How many seconds is the cassette fit check on CSH3?", {"refuse": True}),
    ("refuse", "What material is the BLK7 lock bolt made of?", {"refuse": True}),
    ("refuse", "How many operators staff the XBT4 tray bench per shift?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
