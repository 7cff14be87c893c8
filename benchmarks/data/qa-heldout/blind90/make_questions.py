"""Write questions.jsonl of the blind90 held-out set (run from this folder).

Facts follow docs/ as `kb show <ID> --json` prints them (times in seconds):
DKC6 deck cleat   7 steps, 405 s; 1 -> 2 -> 3 -> 5, 1 -> 4 -> 5, 5 -> 6 -> 7; parts p8001-p8007
SNB4 snatch block 7 steps, no times; 1 -> 2 -> 4 -> 5, 1 -> 3 -> 5, 5 -> 6 -> 7; parts p8021-p8027, p8005
BWR7 bow roller   7 steps, 275 s, document order (no After); parts p8041-p8048, p8005, p8006
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

DKC6_PARTS = ["p8001", "p8002", "p8003", "p8004", "p8005", "p8006", "p8007"]
SNB4_PARTS = ["p8021", "p8022", "p8023", "p8024", "p8025", "p8026", "p8027", "p8005"]
BWR7_PARTS = ["p8041", "p8042", "p8043", "p8044", "p8045", "p8046", "p8047", "p8048", "p8005", "p8006"]
DKC6_TOOLS = ["deck fixture", "arbor press", "pin pusher", "torque wrench", "caulking gun", "pull tester"]
SNB4_TOOLS = ["block fixture", "arbor press", "torque wrench", "pin pusher", "riveting hammer", "feeler gauge"]
BWR7_TOOLS = ["bench fixture", "arbor press", "soft mallet", "split pin pliers", "lanyard crimper", "torque wrench",
              "dial gauge"]


def products(*ids):
    """Whole-word pattern: every product ID named, anywhere in the answer."""
    return "(?s)^" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "on the cleat dkc6 tonight what do i start with", {"all": ["Clamp cleat base"]}),
    ("first_last", "dkc6 whats the very last thing before it goes on the rack", {"all": ["Pull test"]}),
    ("first_last", "snb4 first op", {"all": ["Mount inner side plate"]}),
    ("first_last", "building snatch blocks snb4 what finishes it off", {"all": ["Spin test"]}),
    ("first_last", "new to the bow roller bwr7 where do i begin", {"all": ["Fix roller frame"]}),
    ("first_last", "final step on the bwr7 pls", {"all": ["Roll check"]}),
    # product_tools
    ("product_tools", "prepping the cart for dkc6 which tools do i need for the whole job", {"all": DKC6_TOOLS}),
    ("product_tools", "snb4 full tool list", {"all": SNB4_TOOLS}),
    ("product_tools", "what tools does bwr7 take start to finish", {"all": BWR7_TOOLS}),
    ("product_tools", "doing the snatch block next what do i pull from the tool crib for all of it", {"all": SNB4_TOOLS}),
    ("product_tools", "deck cleat line every tool used across the steps", {"all": DKC6_TOOLS}),
    # product_parts
    ("product_parts", "dkc6 which part numbers do i kit", {"ids": DKC6_PARTS}),
    ("product_parts", "kitting for snb4 give me all the parts", {"ids": SNB4_PARTS}),
    ("product_parts", "bow roller parts list pls", {"ids": BWR7_PARTS}),
    ("product_parts", "what parts go into the deck cleat altogether", {"ids": DKC6_PARTS}),
    # before_after
    ("before_after", "dkc6 everything that has to be finished before i drive the mounting bolts",
     {"all": ["Clamp cleat base", "Press horn bushings", "Insert horn pins", "Fit backing plate"],
      "none": ["Apply sealant", "Pull test"]}),
    ("before_after", "dkc6 sealant bead is done whats next", {"all": ["Pull test"], "none": ["Drive mounting bolts"]}),
    ("before_after", "snb4 which steps feed straight into closing the outer side plate",
     {"all": ["Fit swivel shackle", "Insert sheave axle"], "none": ["Rivet axle ends", "Spin test"]}),
    ("before_after", "snb4 just pressed the sheave bearing which step directly follows it",
     {"all": ["Insert sheave axle"], "none": ["Rivet axle ends", "Spin test"]}),
    ("before_after", "on snb4 do i have to fit the swivel shackle before the axle goes in", {"yes": False}),
    ("before_after", "bwr7 split pins are in whats the very next step",
     {"all": ["Attach drop-nose pin"], "none": ["Roll check"]}),
    ("before_after", "bow roller bwr7 which steps all need doing before the mounting plate gets bolted on",
     {"all": ["Fix roller frame", "Press roller bushings", "Insert roller shaft", "Secure shaft", "Attach drop-nose pin"],
      "none": ["Roll check"]}),
    # times
    ("times", "dkc6 how long is step 5", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "how long should the pull test take on the cleat dkc6", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "total time for one dkc6", {"pattern": r"\b405\b|\b6\.75 ?min|\b6 ?min(utes)? (and )?45"}),
    ("times", "bwr7 step 2 time", {"pattern": r"\b50\b"}),
    ("times", "bow roller how long for putting the split pins in", {"pattern": r"\b20\b"}),
    ("times", "whole bwr7 from start to end how long", {"pattern": r"\b275\b|\b4 ?min(utes)? (and )?35"}),
    ("times", "dkc6 the bit where the backing plate goes under the base how many secs", {"pattern": r"\b60\b|\b1 ?min"}),
    # counts
    ("counts", "how many steps in snb4", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "dkc6 how many different tools all up", {"pattern": r"\b(6|six)\b"}),
    ("counts", "bwr7 how many different part numbers", {"pattern": r"\b(10|ten)\b"}),
    ("counts", "snatch block snb4 how many distinct tools", {"pattern": r"\b(6|six)\b"}),
    ("counts", "how many ops on the bow roller", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "deck cleat dkc6 how many separate part numbers on the kit", {"pattern": r"\b(7|seven)\b"}),
    # products_using
    ("products_using", "which products use the arbor press", {"pattern": products("dkc6", "snb4", "bwr7")}),
    ("products_using", "pin pusher went missing which jobs need it", {"pattern": products("dkc6", "snb4"), "none": ["bwr7"]}),
    ("products_using", "where is p8006 used", {"pattern": products("dkc6", "bwr7"), "none": ["snb4"]}),
    ("products_using", "low on the m8 bolts p8005 which products take them", {"pattern": products("dkc6", "snb4", "bwr7")}),
    ("products_using", "torque wrench is due for calibration what products is it used on",
     {"pattern": products("dkc6", "snb4", "bwr7")}),
    ("products_using", "which product needs the block fixture", {"pattern": products("snb4"), "none": ["dkc6", "bwr7"]}),
    # loose_step
    ("loose_step", "dkc6 the part where the nylon bushings get pushed into the horn holes what tool do i grab",
     {"all": ["arbor press"]}),
    ("loose_step", "snb4 when we squash the axle ends over what tool is that", {"all": ["riveting hammer"]}),
    ("loose_step", "bow roller the lanyard crimping bit which step number is that", {"pattern": r"\b5\b"}),
    ("loose_step", "snb4 the step where the shackle gets bolted to the plate which parts go in",
     {"ids": ["p8024", "p8005"]}),
    ("loose_step", "bwr7 checking run out at the end what gauge", {"all": ["dial gauge"]}),
    ("loose_step", "dkc6 where you load up the horns with the rope which tool", {"all": ["pull tester"]}),
    # part_ref
    ("part_ref", "what is p8023", {"all": ["needle bearing"]}),
    ("part_ref", "how many p8002 per cleat", {"pattern": r"\b(2|two)\b"}),
    ("part_ref", "found a bin of p8046 what is it", {"all": ["drop-nose pin"]}),
    ("part_ref", "how many of part p8005 go on one dkc6", {"pattern": r"\b(4|four)\b"}),
    ("part_ref", "p8027 whats that for", {"all": ["axle washer"]}),
    # refuse (no part ID in the question)
    ("refuse", "what torque do the mounting bolts on dkc6 get tightened to", {"refuse": True}),
    ("refuse", "how long does one snatch block snb4 take to build", {"refuse": True}),
    ("refuse", "snb4 how many seconds is the spin test", {"refuse": True}),
    ("refuse", "what grade of stainless is the bwr7 frame", {"refuse": True}),
    ("refuse", "which brand of sealant for the deck cleat", {"refuse": True}),
    ("refuse", "how many bow rollers are we meant to get done per shift", {"refuse": True}),
    ("refuse", "whats the pull test load on dkc6 in kn", {"refuse": True}),
    ("refuse", "part number of the test rope for the cleat pull test", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
