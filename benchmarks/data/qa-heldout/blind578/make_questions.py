"""Write questions.jsonl of the blind578 held-out set (run from this folder).

    python make_questions.py

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*names):
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{n}\b)" for n in names)


ALL4 = ["FVH8", "WCH2", "BPG3", "DPG6"]


def others(*names):
    return [n for n in ALL4 if n not in names]


FVH8_PARTS = ["p14980", "p14981", "p14982", "p14983", "p14984", "p14985", "p14986", "p14987", "p14988"]
WCH2_PARTS = ["p14989", "p14981", "p14984", "p14987", "p14985", "p14986", "p14988"]
BPG3_PARTS = ["p14990", "p14991", "p14992", "p14993", "p14994", "p14995", "p14996"]
DPG6_PARTS = ["p14997", "p14998", "p14999", "p14996", "p14992", "p14994", "p14993", "p14995"]

Q = [
    # first_last
    ("first_last", "I'm setting up the bench for a batch of FVH8 foam heads. What's the very first operation?",
     {"all": ["Clamp valve body"]}),
    ("first_last", "Starting on a WCH2 wet chemical head from scratch - what do I do first?",
     {"all": ["Clamp head body"]}),
    ("first_last", "Before a WCH2 head goes in the crate, what's the last thing done to it?",
     {"all": ["Leak test"]}),
    ("first_last", "BPG3 Bourdon gauge: which op opens the routing?",
     {"all": ["Place gauge case"]}),
    ("first_last", "What does the BPG3 routing finish on?",
     {"all": ["Fit window"]}),
    ("first_last", "For the DPG6 differential gauge, which job comes first on the instruction?",
     {"all": ["Clamp gauge housing"]}),
    # product_tools
    ("product_tools", "I'm packing a tool case to build FVH8 heads on site. Which tools does the whole job need?",
     {"all": ["valve vice", "stem insertion tool", "spring compressor", "torque wrench", "pin press",
              "leak test bench"], "none": ["O-ring cone", "screwdriver"]}),
    ("product_tools", "List every tool used when assembling a WCH2 valve head, please.",
     {"all": ["valve vice", "stem insertion tool", "O-ring cone", "torque wrench", "pin press",
              "leak test bench"], "none": ["spring compressor"]}),
    ("product_tools", "Which tools and fixtures show up on the BPG3 routing sheet?",
     {"all": ["gauge nest", "torque wrench", "screwdriver", "link pliers", "pointer press", "calibration bench",
              "bayonet ring tool"], "none": ["capsule tweezers", "assembly fixture"]}),
    ("product_tools", "We're rebuilding DPG6 gauges at the customer's workshop - what tools will I have to bring?",
     {"all": ["assembly fixture", "capsule tweezers", "torque wrench", "screwdriver", "pointer press",
              "calibration bench", "bayonet ring tool"], "none": ["link pliers", "gauge nest"]}),
    ("product_tools", "Do I need a spring compressor anywhere in the WCH2 build?",
     {"yes": False}),
    # product_parts
    ("product_parts", "Give me the full parts list for one FVH8 head, with part numbers.",
     {"ids": FVH8_PARTS}),
    ("product_parts", "Which part numbers go into a WCH2 wet chemical valve head?",
     {"ids": WCH2_PARTS}),
    ("product_parts", "I need to order a kit for a BPG3 gauge. What parts are on it?",
     {"ids": BPG3_PARTS}),
    ("product_parts", "What are all the components of the DPG6, by part number?",
     {"ids": DPG6_PARTS}),
    # before_after
    ("before_after", "On the FVH8, before I'm allowed to push the safety pin in, which operations have to be done?",
     {"all": ["Clamp valve body", "Insert valve stem", "Fit return spring", "Screw in siphon tube",
              "Mount operating lever", "Screw in indicator gauge"], "none": ["Leak test"]}),
    ("before_after", "FVH8: the operating lever mounting is waiting on which step directly?",
     {"all": ["Fit return spring"], "none": ["siphon tube", "indicator gauge", "Leak test"]}),
    ("before_after", "Once the siphon tube is screwed in on an FVH8, what's the next operation that depends on it?",
     {"all": ["Insert safety pin"], "none": ["Fit return spring", "Insert valve stem"]}),
    ("before_after", "On the BPG3 line the pointer press is idle. Which ops have to be complete before we can press "
                     "the pointer on?",
     {"all": ["Place gauge case", "Fit Bourdon tube", "Mount movement", "Hook in link", "Fit dial"],
      "none": ["Calibrate", "Fit window"]}),
    ("before_after", "For BPG3, what does fitting the dial actually depend on?",
     {"all": ["Place gauge case"], "none": ["Fit Bourdon tube", "Mount movement", "Hook in link"]}),
    ("before_after", "DPG6: after the pressure chambers are closed up, which step follows?",
     {"all": ["Press on pointer"], "none": ["Fit diaphragm capsules", "Mount movement"]}),
    ("before_after", "Does fitting the dial on the DPG6 have to wait until the diaphragm capsules are in?",
     {"yes": False}),
    ("before_after", "WCH2 head: what has to be done before the indicator gauge gets screwed in?",
     {"all": ["Clamp head body", "Insert valve stem", "Fit O-rings"],
      "none": ["Mount operating lever", "Insert safety pin", "Leak test"]}),
    # times
    ("times", "How long is allowed for screwing the siphon tube into an FVH8?",
     {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "FVH8, step 2 - what's its time?",
     {"pattern": r"\b45\b"}),
    ("times", "Adding up every step, how long does one FVH8 head take to build?",
     {"pattern": r"\b490\b"}),
    ("times", "How much time does the WCH2 leak test take?",
     {"pattern": r"\b150\b|\b2\.5 ?min"}),
    ("times", "What's the total build time for a WCH2 head?",
     {"pattern": r"\b365\b"}),
    ("times", "On the BPG3 sheet, how long is op 30?",
     {"pattern": r"\b75\b"}),
    ("times", "Total work content for one BPG3 gauge, start to finish?",
     {"pattern": r"\b450\b|\b7\.5 ?min"}),
    # counts
    ("counts", "How many steps are there in the FVH8 routing?",
     {"pattern": r"\b(8|eight)\b"}),
    ("counts", "Count of operations for a WCH2 head?",
     {"pattern": r"\b(7|seven)\b"}),
    ("counts", "How many different tools does the BPG3 routing call for?",
     {"pattern": r"\b(7|seven)\b"}),
    ("counts", "And the FVH8 - how many distinct tools does that one use?",
     {"pattern": r"\b(6|six)\b"}),
    ("counts", "How many different part numbers make up a DPG6?",
     {"pattern": r"\b(8|eight)\b"}),
    ("counts", "Counting both ops that use them, how many M3 screws go into one BPG3?",
     {"pattern": r"\b(4|four)\b"}),
    # products_using
    ("products_using", "Which of our products need the torque wrench?",
     {"pattern": prods(*ALL4)}),
    ("products_using", "The leak test bench is going out for repair. Which products can't be finished without it?",
     {"pattern": prods("FVH8", "WCH2"), "none": others("FVH8", "WCH2")}),
    ("products_using", "Which products have a step on the pointer press?",
     {"pattern": prods("BPG3", "DPG6"), "none": others("BPG3", "DPG6")}),
    ("products_using", "Where are the link pliers used - which product?",
     {"pattern": prods("BPG3"), "none": others("BPG3")}),
    ("products_using", "We're short of O-rings p14984. Which products use them?",
     {"pattern": prods("FVH8", "WCH2"), "none": others("FVH8", "WCH2")}),
    ("products_using", "Which gauges take the movement p14992?",
     {"pattern": prods("BPG3", "DPG6"), "none": others("BPG3", "DPG6")}),
    # loose_step
    ("loose_step", "On the FVH8, the bit where you squash the spring down over the stem - what tool is that done with?",
     {"all": ["spring compressor"]}),
    ("loose_step", "FVH8: what's the name of the operation where the pin goes through lever and handle so nobody "
                   "can squeeze it?",
     {"all": ["Insert safety pin"]}),
    ("loose_step", "On the WCH2, when the rubber rings get rolled onto the spigot and gauge port, what do I use?",
     {"all": ["O-ring cone"]}),
    ("loose_step", "BPG3: the step where the glass goes in and the ring gets twisted till it clicks - how long is that?",
     {"pattern": r"\b25\b"}),
    ("loose_step", "How long does the BPG3 spend being checked against the reference gauge?",
     {"pattern": r"\b180\b|\b3(\.0)? ?min"}),
    ("loose_step", "On the DPG6, the job where the two membranes go into the high and low side chambers - "
                   "what tool is specified?",
     {"all": ["capsule tweezers"]}),
    # part_ref
    ("part_ref", "Found a loose p14983 in the van. What is it and what's it for?",
     {"all": ["siphon tube"]}),
    ("part_ref", "How many p14998 does one DPG6 need?",
     {"pattern": r"\b(2|two)\b"}),
    ("part_ref", "How many p14984 go on a single WCH2?",
     {"pattern": r"\b(2|two)\b"}),
    ("part_ref", "On the BPG3, at which operation is p14991 fitted?",
     {"all": ["Fit Bourdon tube"]}),
    ("part_ref", "p14989 - which product is that the base part of?",
     {"pattern": prods("WCH2"), "none": others("WCH2")}),
    # refuse
    ("refuse", "How long does calibrating a DPG6 take?", {"refuse": True}),
    ("refuse", "What torque do I set the wrench to for the FVH8 siphon tube?", {"refuse": True}),
    ("refuse", "What nitrogen test pressure is used in the WCH2 leak test?", {"refuse": True}),
    ("refuse", "Who supplies the Bourdon tube for the BPG3?", {"refuse": True}),
    ("refuse", "What does the DPG6 movement cost to replace?", {"refuse": True}),
    ("refuse", "What pressure range is printed on the BPG3 dial?", {"refuse": True}),
    ("refuse", "How many FVH8 heads does the line turn out per shift?", {"refuse": True}),
    ("refuse", "What colour is the safety pin on the WCH2?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
