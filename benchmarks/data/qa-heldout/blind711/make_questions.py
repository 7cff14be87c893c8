"""Write questions.jsonl of the blind711 held-out set (run from this folder). Expectations follow docs/
as `kb show <ID>` prints them (times in seconds as stored)."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids: str) -> str:
    """A pattern matching an answer that names every product ID as a whole word."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


FAH4_PARTS = ["p17200", "p17201", "p17202", "p17203", "p17204", "p17205"]
HWQ9_PARTS = ["p17210", "p17211", "p17212", "p17213", "p17214", "p17215", "p17216"]
AHX7_PARTS = ["p17206", "p17207", "p17204", "p17208", "p17209", "p17215"]

Q = [
    # first_last
    ("first_last", "Which job starts the FAH4 routing?", {"all": ["Mount housing body"]}),
    ("first_last", "what's the very last thing done on FAH4", {"all": ["Leak test"]}),
    ("first_last", "On the HWQ9 hose weight, what do the operators do first?", {"all": ["Load weight shell"]}),
    ("first_last", "What closes out the HWQ9 sequence?", {"all": ["Hose fit check"]}),
    ("first_last", "First operation for AHX7?", {"all": ["Clamp housing"]}),
    ("first_last", "Which step is the final one on the anti-vandal housing AHX7?", {"all": ["Leak test"]}),
    # product_tools
    ("product_tools", "List every tool I need to build FAH4.",
     {"all": ["soft-jaw vice", "insertion pin", "screen tweezers", "arbor press", "O-ring cone", "aerator key",
              "leak test bench"]}),
    ("product_tools", "What tooling does the HWQ9 line use?",
     {"all": ["weight nest", "arbor press", "bumper tool", "clip pliers", "torque driver", "sleeve expander",
              "hose test rig"]}),
    ("product_tools", "which tools come into play on AHX7",
     {"all": ["soft-jaw vice", "insertion pin", "O-ring cone", "circlip pliers", "torque driver", "leak test bench"]}),
    ("product_tools", "Does HWQ9 need the arbor press anywhere?", {"yes": True}),
    ("product_tools", "Do we need a torque driver for the FAH4 build?", {"yes": False}),
    # product_parts
    ("product_parts", "Give me the full parts list for FAH4.", {"ids": FAH4_PARTS}),
    ("product_parts", "What parts go into a HWQ9?", {"ids": HWQ9_PARTS}),
    ("product_parts", "Which part numbers get used building the anti-vandal aerator housing?", {"ids": AHX7_PARTS}),
    ("product_parts", "what parts are used in op 50 on HWQ9", {"ids": ["p17214", "p17215"]}),
    # before_after
    ("before_after", "What has to be finished before step 6 of FAH4 can start?",
     {"all": ["Seat mesh screens", "Fit O-ring"], "none": ["Leak test"]}),
    ("before_after", "On FAH4, what's waiting on the sealing washer being pressed in?",
     {"all": ["Fit O-ring"], "none": ["Insert flow regulator"]}),
    ("before_after", "Before the mesh screens go in on FAH4, which steps need to be done, all the way back?",
     {"all": ["Mount housing body", "Insert flow regulator"], "none": ["Press sealing washer", "Fit O-ring"]}),
    ("before_after", "What comes right after op 10 on HWQ9?",
     {"all": ["Insert ballast slug", "Place hinge clip"], "none": ["Hose fit check"]}),
    ("before_after", "For HWQ9, what does closing the shell wait for?",
     {"all": ["Fit rubber bumpers", "Place hinge clip"], "none": ["Apply grip sleeve", "Hose fit check"]}),
    ("before_after", "Which HWQ9 operations can't start until the hinge clip has been placed?",
     {"all": ["Close shell", "Apply grip sleeve", "Hose fit check"], "none": ["Insert ballast slug"]}),
    ("before_after", "On AHX7, what's the step just before the circlip goes in?",
     {"all": ["Fit O-ring"], "none": ["Fasten key ring", "Leak test"]}),
    # times
    ("times", "How long does step 5 on FAH4 take?", {"pattern": r"\b60\b|\b1(\.0)?\s*min"}),
    ("times", "What's the total time for the whole FAH4 routing?", {"pattern": r"\b340\b|\b5\s*min\w*\s*(and\s*)?40\b"}),
    ("times", "how much time is booked for the leak test on FAH4", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "How long does it take to press the ballast slug into the HWQ9 shell?", {"pattern": r"\b35\b"}),
    ("times", "Total work content of HWQ9?", {"pattern": r"\b240\b|\b4\s*min"}),
    ("times", "How long is the hose fit check at the end of HWQ9?", {"pattern": r"\b45\b"}),
    ("times", "On FAH4, the step where the screens are stacked on the regulator - how many seconds is that?",
     {"pattern": r"\b40\b"}),
    # counts
    ("counts", "How many steps does FAH4 have?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many operations are on the HWQ9 sheet", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Number of steps in AHX7?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different part numbers does FAH4 use?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct tools does the AHX7 assembly need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Count the tools on HWQ9 for me.", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Which products use the arbor press?", {"pattern": both("FAH4", "HWQ9"), "none": ["AHX7"]}),
    ("products_using", "Where is the 18x1.5 O-ring used?", {"pattern": both("FAH4", "AHX7"), "none": ["HWQ9"]}),
    ("products_using", "which products need the torque driver", {"pattern": both("HWQ9", "AHX7"), "none": ["FAH4"]}),
    ("products_using", "On which products does the leak test bench get used?",
     {"pattern": both("FAH4", "AHX7"), "none": ["HWQ9"]}),
    ("products_using", "Which assemblies take the M3 screws p17215?", {"pattern": both("HWQ9", "AHX7"), "none": ["FAH4"]}),
    ("products_using", "What product is the sleeve expander for?", {"pattern": both("HWQ9"), "none": ["FAH4", "AHX7"]}),
    # loose_step
    ("loose_step", "On FAH4, which step is the one where the washer gets pushed into the inlet?",
     {"all": ["Press sealing washer"]}),
    ("loose_step", "What tool do I use for the bit where the screens get stacked on FAH4?", {"all": ["screen tweezers"]}),
    ("loose_step", "In HWQ9, the part where the silicone sleeve goes over the shell - which op number is that?",
     {"pattern": r"\b60\b|\bstep\s*6\b"}),
    ("loose_step", "On AHX7, what tool locks the insert in with the ring in the groove?", {"all": ["circlip pliers"]}),
    ("loose_step", "What does the HWQ9 check where the weight is clipped on a test hose wait for?",
     {"all": ["Apply grip sleeve"]}),
    ("loose_step", "For AHX7, which parts go in where the coded ring is screwed onto the face?",
     {"ids": ["p17209", "p17215"]}),
    # part_ref
    ("part_ref", "What is p17213 for?", {"all": ["hinge clip"]}),
    ("part_ref", "How many of p17202 go into one FAH4?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "which step installs p17208", {"all": ["Install circlip"]}),
    ("part_ref", "How many p17215 screws does HWQ9 take?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "What's p17204 and where does it go?", {"all": ["O-ring"], "pattern": both("FAH4", "AHX7")}),
    # refuse (the documents do not answer these)
    ("refuse", "How long does the circlip step on AHX7 take?", {"refuse": True}),
    ("refuse", "What's the total cycle time for AHX7?", {"refuse": True}),
    ("refuse", "What torque is the insert retainer tightened to on FAH4?", {"refuse": True}),
    ("refuse", "What test pressure is used in the AHX7 leak test?", {"refuse": True}),
    ("refuse", "Who supplies the zinc weight shells for HWQ9?", {"refuse": True}),
    ("refuse", "What's the first step of product FAH9?", {"refuse": True}),
    ("refuse", "How many HWQ9 units are built per shift?", {"refuse": True}),
    ("refuse", "What material is the FAH4 insert retainer made of?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
