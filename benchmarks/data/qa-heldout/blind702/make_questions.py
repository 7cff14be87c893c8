"""Write questions.jsonl of the blind702 held-out set (run from this folder).

Expectations follow the committed documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Rules: HELDOUT_RULES in assemplanner/bench/qa.py.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids):
    """A whole-word pattern that every product ID in ids appears."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


KBZ6_TOOLS = ["bezel nest", "light guide press", "gasket roller", "torque driver", "ESD tweezers",
              "snap fixture", "keypad tester"]
KBZ2_TOOLS = ["bezel nest", "sensor press", "gasket roller", "torque driver", "soldering iron",
              "snap fixture", "keypad tester"]
BTL3_TOOLS = ["latch fixture", "spring hook", "arbor press", "torque driver", "snap fixture", "latch cycle tester"]
BTL5_TOOLS = ["latch fixture", "arbor press", "spring hook", "snap fixture", "pad applicator", "latch cycle tester"]

Q = [
    # first_last (6)
    ("first_last", "whats the first thing we do on kbz6", {"all": ["Load bezel frame"]}),
    ("first_last", "last op for btl3?", {"all": ["Cycle test"]}),
    ("first_last", "kbz2 how does it end, which step is last", {"all": ["Fingerprint test"]}),
    ("first_last", "btl5 starting step pls", {"all": ["Seat tray housing"]}),
    ("first_last", "what do we finish the kbz6 bezel with", {"all": ["Backlight test"]}),
    ("first_last", "where do i start on the btl3 latch", {"all": ["Load tray housing"]}),
    # product_tools (5)
    ("product_tools", "which tools do i need for kbz6", {"all": KBZ6_TOOLS, "none": ["soldering iron", "sensor press"]}),
    ("product_tools", "tool list for btl5", {"all": BTL5_TOOLS, "none": ["torque driver", "keypad tester"]}),
    ("product_tools", "what tooling goes into teh kbz2 bezel", {"all": KBZ2_TOOLS, "none": ["ESD tweezers", "light guide press"]}),
    ("product_tools", "wat tools r used on btl3", {"all": BTL3_TOOLS, "none": ["pad applicator", "keypad tester"]}),
    ("product_tools", "need to kit out a station for kbz6, every tool from start to end", {"all": KBZ6_TOOLS, "none": ["soldering iron"]}),
    # product_parts (4)
    ("product_parts", "parts list kbz6", {"ids": ["p17040", "p17041", "p17042", "p17043", "p17044", "p17045", "p17046", "p17047", "p17048"]}),
    ("product_parts", "what parts go in btl3", {"ids": ["p17050", "p17051", "p17052", "p17053", "p17054", "p17055", "p17045", "p17056"]}),
    ("product_parts", "all the components for kbz2 please", {"ids": ["p17040", "p17057", "p17043", "p17044", "p17045", "p17047"]}),
    ("product_parts", "btl5 bill of materials", {"ids": ["p17058", "p17049", "p17051", "p17052", "p17056", "p17059"]}),
    # before_after (7)
    ("before_after", "kbz6 what has to be done right before the back cover snaps on",
     {"all": ["Apply gasket", "Connect flex cable"], "none": ["Backlight test"]}),
    ("before_after", "btl3 what comes after press pivot pin", {"all": ["Fit latch cover"], "none": ["Hook return spring", "Insert latch slider"]}),
    ("before_after", "on kbz2 which steps must be finished before i can solder the sensor leads",
     {"all": ["Load bezel frame", "Fit fingerprint sensor", "Mount keypad PCB"], "none": ["Apply gasket", "Snap back cover"]}),
    ("before_after", "btl5 done hooking the return springs, whats next", {"all": ["Snap release button"], "none": ["Press end stop"]}),
    ("before_after", "kbz6 can i put the gasket in before the light guide is pressed", {"yes": True}),
    ("before_after", "btl3 does op 50 have to wait for the pivot pin", {"yes": True}),
    ("before_after", "kbz6 everything that needs doing before mounting the keypad pcb",
     {"all": ["Load bezel frame", "Press in light guide", "Fit keypad membrane"], "none": ["Apply gasket", "Connect flex cable"]}),
    # times (7)
    ("times", "how long does step 5 of kbz6 take", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "total time kbz6", {"pattern": r"\b455\b"}),
    ("times", "btl3 op 30 time?", {"pattern": r"\b35\b"}),
    ("times", "how long is the cycle test on btl5", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "btl3 whole routing, how many seconds all together", {"pattern": r"\b255\b"}),
    ("times", "btl5 all steps added up how long", {"pattern": r"\b285\b"}),
    ("times", "lenght of laying the membrane on kbz6", {"pattern": r"\b60\b|\b1 ?min"}),
    # counts (6)
    ("counts", "how many steps in kbz6", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "number of operations btl3", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many diffrent tools for kbz2", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "kbz6 how many different part numbers", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "count of tools on btl5", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "btl3 how many distinct parts", {"pattern": r"\b8\b|\beight\b"}),
    # products_using (6)
    ("products_using", "which products use the torque driver", {"pattern": prods("KBZ6", "KBZ2", "BTL3"), "none": ["BTL5"]}),
    ("products_using", "what products need the snap fixture", {"pattern": prods("KBZ6", "KBZ2", "BTL3", "BTL5")}),
    ("products_using", "p17045 goes into which products", {"pattern": prods("KBZ6", "KBZ2", "BTL3"), "none": ["BTL5"]}),
    ("products_using", "which assemblies run on the latch cycle tester", {"pattern": prods("BTL3", "BTL5"), "none": ["KBZ6", "KBZ2"]}),
    ("products_using", "who uses the release button p17056", {"pattern": prods("BTL3", "BTL5"), "none": ["KBZ6", "KBZ2"]}),
    ("products_using", "perimeter gasket is in what products", {"pattern": prods("KBZ6", "KBZ2"), "none": ["BTL3", "BTL5"]}),
    # loose_step (6)
    ("loose_step", "kbz6 the bit where the light thing goes into the window, which step is that",
     {"pattern": r"Press in light guide|\bstep 2\b"}),
    ("loose_step", "on btl3 what tool for pushing the pin thru the lever", {"all": ["arbor press"]}),
    ("loose_step", "kbz2 the soldering part, what step number is it", {"pattern": r"\b5\b"}),
    ("loose_step", "btl5 sticking the pad on the slider how long", {"pattern": r"\b30\b"}),
    ("loose_step", "kbz6 plugging in the ribbon cable, what do i use", {"all": ["ESD tweezers"]}),
    ("loose_step", "kbz2 when the finger reader gets pressed in, what part is that", {"ids": ["p17057"]}),
    # part_ref (5)
    ("part_ref", "what is p17057", {"all": ["fingerprint sensor"]}),
    ("part_ref", "how many of p17045 in kbz6", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "p17052 on btl5 how many", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "whats p17048 for", {"all": ["diffuser film"]}),
    ("part_ref", "which step on btl3 uses p17054", {"pattern": r"Press pivot pin|\bop ?40\b"}),
    # refuse (8)
    ("refuse", "how long does the fingerprint test take on kbz2", {"refuse": True}),
    ("refuse", "what torque do the m2 screws get on kbz6", {"refuse": True}),
    ("refuse", "kbz2 total assembly time", {"refuse": True}),
    ("refuse", "what glue is used for the friction pad on btl5", {"refuse": True}),
    ("refuse", "how many btl3 latches does the line make per shift", {"refuse": True}),
    ("refuse", "soldering iron temperature for kbz2", {"refuse": True}),
    ("refuse", "who supplies the keypad pcb", {"refuse": True}),
    ("refuse", "steps for the kbz9 bezel", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
