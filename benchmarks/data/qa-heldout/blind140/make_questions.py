"""Write questions.jsonl of the blind140 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` reads them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


VCM4_TOOLS = ["mount fixture", "arbor press", "micro tweezers", "torque wrench", "cup mounting tool",
              "vacuum leak tester"]
TCP8_TOOLS = ["plate nest", "arbor press", "ball loader", "torque wrench", "O-ring pick", "snap fixture",
              "laser marker", "coupling test rig"]
GJW2_TOOLS = ["mount fixture", "arbor press", "adhesive dispenser", "micro tweezers", "torque wrench",
              "dial indicator"]
VCM4_PARTS = ["p2050", "p2051", "p2052", "p2053", "p2054", "p2055", "p2056", "p2057"]
TCP8_PARTS = ["p2060", "p2061", "p2062", "p2063", "p2057", "p2064", "p2065"]
GJW2_PARTS = ["p2070", "p2071", "p2072", "p2073", "p2074", "p2057"]

Q = [
    # first_last
    ("first_last", "what's the very first thing you do when building a VCM4?", {"all": ["Clamp mount body"]}),
    ("first_last", "Last op on the tool changer plate TCP8?", {"all": ["Lock test"]}),
    ("first_last", "gjw2 - which step closes out the jaw build?", {"all": ["Check parallelism"]}),
    ("first_last", "where does the TCP8 routing start, which operation?", {"all": ["Load tool plate"]}),
    ("first_last", "the vacuum cup mount finishes with which operation?", {"all": ["Leak test"]}),
    ("first_last", "What do I start the parallel gripper jaw with?", {"all": ["Clamp jaw body"]}),
    # product_tools
    ("product_tools", "List every tool I need on the cell to build VCM4", {"all": VCM4_TOOLS}),
    ("product_tools", "full tooling list for TCP8 pls", {"all": TCP8_TOOLS}),
    ("product_tools", "which tools does the GJW2 jaw station need?", {"all": GJW2_TOOLS}),
    ("product_tools", "What equipment has to be at hand for the vacuum cup mount assembly?", {"all": VCM4_TOOLS}),
    ("product_tools", "tools used on the tool changer plate, all of them", {"all": TCP8_TOOLS}),
    # product_parts
    ("product_parts", "Give me the full BOM for VCM4", {"ids": VCM4_PARTS}),
    ("product_parts", "what parts go into a TCP8?", {"ids": TCP8_PARTS}),
    ("product_parts", "parts list for the gripper jaw GJW2 please", {"ids": GJW2_PARTS}),
    ("product_parts", "Which components get consumed building one tool changer plate?", {"ids": TCP8_PARTS}),
    # before_after
    ("before_after", "On VCM4, what has to be done directly before the suction cup goes on?",
     {"all": ["Fit check valve", "Install spring plunger"], "none": ["Leak test", "Fasten flange adapter"]}),
    ("before_after", "TCP8: which ops precede snapping the cover ring, all the way back to the start?",
     {"all": ["Load tool plate", "Press locating pins", "Insert locking balls", "Mount signal module",
              "Fit air seals"], "none": ["Laser-mark", "Lock test"]}),
    ("before_after", "Does the check valve have to go in before the spring plunger on VCM4?", {"yes": False}),
    ("before_after", "tcp8 - does fitting the air seals have to wait for the locating pins?", {"yes": False}),
    ("before_after", "GJW2: is the finger pad bonded before the sensor magnet goes in?", {"yes": True}),
    ("before_after", "What comes right after the locking balls are in, on the TCP8?",
     {"all": ["Snap cover ring"], "none": ["Lock test"]}),
    ("before_after", "Once the flange adapter is screwed on in VCM4, what's left to do?",
     {"all": ["Leak test"], "none": ["Insert suction cup", "Clamp mount body", "Fit check valve"]}),
    # times
    ("times", "cycle time for one VCM4 if you add up all the steps?", {"pattern": r"\b390\b|\b6\.5 ?min"}),
    ("times", "How long is step 6 on the vacuum cup mount?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "how much time does the VCM4 leak test take", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "Total work content of TCP8 in seconds?", {"pattern": r"\b285\b"}),
    ("times", "time for op 40 on the tool changer plate?", {"pattern": r"\b50 ?(s\b|sec)"}),
    ("times", "how many seconds does the laser marking take on TCP8?", {"pattern": r"\b25\b"}),
    ("times", "VCM4: how long for the bit where the spring plunger gets screwed in?", {"pattern": r"\b60\b|\b1 ?min"}),
    # counts
    ("counts", "how many steps in the TCP8 routing?", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "How many operations does GJW2 have?", {"pattern": r"\b(6|six)\b"}),
    ("counts", "number of different tools on the VCM4 line?", {"pattern": r"\b(6|six)\b"}),
    ("counts", "How many locking balls go into one TCP8?", {"pattern": r"\b(6|six)\b"}),
    ("counts", "How many distinct part numbers are in the GJW2 BOM?", {"pattern": r"\b(6|six)\b"}),
    ("counts", "how many M5 screws does a vacuum cup mount need?", {"pattern": r"\b(4|four)\b"}),
    # products_using
    ("products_using", "which products use the arbor press?", {"pattern": both("vcm4", "tcp8", "gjw2")}),
    ("products_using", "Where else are the M5 screws p2057 used, which products?",
     {"pattern": both("vcm4", "tcp8", "gjw2")}),
    ("products_using", "which builds need the micro tweezers?", {"pattern": both("vcm4", "gjw2"), "none": ["TCP8"]}),
    ("products_using", "mount fixture - what products is it used for?", {"pattern": both("vcm4", "gjw2"),
                                                                         "none": ["TCP8"]}),
    ("products_using", "Which product needs a dial indicator?", {"pattern": r"\bgjw2\b", "none": ["VCM4", "TCP8"]}),
    ("products_using", "which products use the snap fixture?", {"pattern": r"\btcp8\b", "none": ["VCM4", "GJW2"]}),
    # loose_step
    ("loose_step", "in VCM4, which step is the one where the bellows cup gets pushed on?",
     {"all": ["Insert suction cup"]}),
    ("loose_step", "TCP8: what's the op called where the o-rings get pressed into the air ports?",
     {"all": ["Fit air seals"]}),
    ("loose_step", "which tool for the bit where the finger pad gets glued on, GJW2?", {"all": ["adhesive dispenser"]}),
    ("loose_step", "what do we use when the serial number gets engraved on the tool changer plate?",
     {"all": ["laser marker"]}),
    ("loose_step", "VCM4: the vacuum leak check comes straight after which step?", {"all": ["Fasten flange adapter"]}),
    ("loose_step", "on gjw2, which part goes in at the magnet step?", {"ids": ["p2074"]}),
    # part_ref
    ("part_ref", "what is p2055?", {"all": ["suction cup"]}),
    ("part_ref", "how many of p2062 does one TCP8 take?", {"pattern": r"\b(6|six)\b"}),
    ("part_ref", "what's p2073 used for?", {"all": ["adhesive"], "pattern": r"\bgjw2\b|finger pad"}),
    ("part_ref", "how many p2057 go into the tool changer plate?", {"pattern": r"\b(4|four)\b"}),
    ("part_ref", "which step fits p2064?", {"all": ["Fit air seals"]}),
    # refuse
    ("refuse", "What torque do the M5 screws on VCM4 get tightened to?", {"refuse": True}),
    ("refuse", "What vacuum level is used for the VCM4 leak test?", {"refuse": True}),
    ("refuse", "How long does the finger pad adhesive need to cure on GJW2?", {"refuse": True}),
    ("refuse", "What's the cycle time of the gripper jaw GJW2?", {"refuse": True}),
    ("refuse", "who supplies the locking balls for the TCP8?", {"refuse": True}),
    ("refuse", "what laser power do we run for marking the TCP8 serial?", {"refuse": True}),
    ("refuse", "How long is the lock test on the quick changer QCX9?", {"refuse": True}),
    ("refuse", "What material is the TCP8 tool plate made of?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
