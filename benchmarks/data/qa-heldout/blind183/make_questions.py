"""Write questions.jsonl of the blind183 held-out set (run from this folder).

Expectations follow docs/ as `kb show ARH6|IWA2|BGV9 --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

ARH6_PARTS = ["p6480", "p6481", "p6482", "p6483", "p6484", "p6485", "p6486", "p6487"]
IWA2_PARTS = ["p6487", "p6488", "p6489", "p6490", "p6491", "p6492", "p6493", "p6494"]
BGV9_PARTS = ["p6490", "p6495", "p6496", "p6497", "p6498", "p6499"]

Q = [
    # first_last (6)
    ("first_last", "When an ARH6 ratchet head comes onto the bench, what's the very first thing done to it?",
     {"all": ["Clamp ratchet housing"]}),
    ("first_last", "What's the final operation before an ARH6 head is signed off?",
     {"all": ["Ratchet function test"]}),
    ("first_last", "Which op starts the IWA2 anvil routing?", {"all": ["Load anvil forging"]}),
    ("first_last", "impact wrench anvil IWA2 - what is the last op on the sheet?", {"all": ["Impact test"]}),
    ("first_last", "For the blow gun valve, what do you do first?", {"all": ["Clamp valve body"]}),
    ("first_last", "How does the BGV9 work instruction end, which step closes it out?", {"all": ["Leak test"]}),
    # product_tools (5)
    ("product_tools", "Which tools does the assembler need to build one ARH6?",
     {"all": ["housing fixture", "arbor press", "yoke pliers", "spring hook", "torque driver", "air test bench"]}),
    ("product_tools", "List every tool and fixture used on the IWA2 routing.",
     {"all": ["anvil nest", "hog ring pliers", "O-ring cone", "arbor press", "pin punch", "torque driver",
              "grease gun", "air test bench"]}),
    ("product_tools", "We're setting up a station for the BGV9 blow gun valve. What tooling has to be there?",
     {"all": ["housing fixture", "O-ring cone", "stem pusher", "spring hook", "torque driver", "arbor press",
              "leak tester"]}),
    ("product_tools", "Does the blow gun valve assembly call for a torque driver anywhere?", {"yes": True}),
    ("product_tools", "Is a grease gun used anywhere on the air ratchet head ARH6?", {"yes": False}),
    # product_parts (4)
    ("product_parts", "Give me the full parts list for ARH6 with part numbers.", {"ids": ARH6_PARTS}),
    ("product_parts", "Which part numbers should we expect in a kit for the impact wrench anvil IWA2?",
     {"ids": IWA2_PARTS}),
    ("product_parts", "What components go into a BGV9? Part numbers please.", {"ids": BGV9_PARTS}),
    ("product_parts", "BOM check on the ratchet head: which part numbers, and how many screws per head?",
     {"ids": ARH6_PARTS, "pattern": r"\b4\b"}),
    # before_after (7)
    ("before_after", "On ARH6, what has to be finished right before the drive anvil is installed?",
     {"all": ["Insert ratchet yoke", "Fit pawl and springs"], "none": ["Screw head cap"]}),
    ("before_after", "Before the ratchet yoke can go into the ARH6 housing, which operations must already be done?",
     {"all": ["Clamp ratchet housing", "Press anvil bushing"], "none": ["Fit pawl and springs", "Install drive anvil"]}),
    ("before_after", "Once the pawl and its springs are in on the ratchet head, what's the next operation?",
     {"all": ["Install drive anvil"], "none": ["Screw head cap", "Ratchet function test"]}),
    ("before_after", "IWA2: which ops feed directly into mounting the hammer cage?",
     {"all": ["Fit O-ring", "Insert hammer pins"], "none": ["Grease hammer mechanism", "Impact test"]}),
    ("before_after", "On the IWA2, after the anvil forging is loaded, which operations can follow straight away?",
     {"all": ["Fit hog ring", "Press thrust washer"], "none": ["Fit O-ring", "Insert hammer pins", "Mount hammer cage"]}),
    ("before_after", "Everything that must be complete on IWA2 before the hammer mechanism gets greased?",
     {"all": ["Load anvil forging", "Fit hog ring", "Fit O-ring", "Press thrust washer", "Insert hammer pins",
              "Mount hammer cage"], "none": ["Impact test"]}),
    ("before_after", "On the blow gun valve, what comes right after the valve stem is pushed in?",
     {"all": ["Fit return spring"], "none": ["Screw in nozzle", "Leak test"]}),
    # times (7)
    ("times", "How long is step 6 on ARH6 supposed to take?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "What's the total assembly time for one ARH6 ratchet head?", {"pattern": r"\b425\b"}),
    ("times", "How much time is allowed for setting the pawl and springs in the ratchet head?",
     {"pattern": r"\b45\b"}),
    ("times", "The function test on the ratchet head, how long is that?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "Standard time for op 50 on the IWA2 sheet?", {"pattern": r"\b40\b"}),
    ("times", "Add up the IWA2 routing for me - total work content in seconds?", {"pattern": r"\b310\b"}),
    ("times", "How many seconds does the impact test on the anvil take?", {"pattern": r"\b90\b"}),
    # counts (6)
    ("counts", "How many steps are in the ARH6 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Number of operations on the impact wrench anvil routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does the BGV9 instruction use?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct part numbers make up an IWA2?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different part numbers are on the blow gun valve?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Count the tools on the ARH6 for me.", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using (6)
    ("products_using", "Which of our assemblies are built with a torque driver?",
     {"all": ["ARH6", "IWA2", "BGV9"]}),
    ("products_using", "We received a lot of p6487 screws. Which assemblies use them?",
     {"all": ["ARH6", "IWA2"], "none": ["BGV9"]}),
    ("products_using", "Where does the O-ring p6490 get used?", {"all": ["IWA2", "BGV9"], "none": ["ARH6"]}),
    ("products_using", "The O-ring cone is going out for calibration - which products does that hold up?",
     {"all": ["IWA2", "BGV9"], "none": ["ARH6"]}),
    ("products_using", "Which products need the housing fixture?", {"all": ["ARH6", "BGV9"], "none": ["IWA2"]}),
    ("products_using", "If the air test bench is down, which products can't be finished?",
     {"all": ["ARH6", "IWA2"], "none": ["BGV9"]}),
    # loose_step (6)
    ("loose_step", "On the ratchet head, which step is the one where the bushing gets pushed into the housing?",
     {"all": ["Press anvil bushing"]}),
    ("loose_step", "What tool do they use on IWA2 when the grease goes in?", {"all": ["grease gun"]}),
    ("loose_step", "For the blow gun, at which step do the O-rings go onto the stem?", {"all": ["Fit stem O-rings"]}),
    ("loose_step", "What's used to tighten down the cap on the ARH6 head?", {"all": ["torque driver"]}),
    ("loose_step", "Which part number is fed in where the pins get knocked into the anvil lugs?", {"ids": ["p6492"]}),
    ("loose_step", "In the BGV9 instruction, which operation puts the spring on?", {"all": ["Fit return spring"]}),
    # part_ref (5)
    ("part_ref", "What is p6485 for?", {"all": ["drive anvil"]}),
    ("part_ref", "How many p6492 per impact wrench anvil?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Our drawing calls out p6497. What is it and which product does it go in?",
     {"all": ["return spring", "BGV9"]}),
    ("part_ref", "We received a box of p6491, what part is that?", {"all": ["thrust washer"]}),
    ("part_ref", "Quantity of p6490 per blow gun valve?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse (8)
    ("refuse", "What torque do the cap screws on the ratchet head get tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the O-rings for the blow gun valve?", {"refuse": True}),
    ("refuse", "What steel grade and hardness is the drive anvil of the ratchet head?", {"refuse": True}),
    ("refuse", "How long does it take to assemble one blow gun valve?", {"refuse": True}),
    ("refuse", "What supply pressure is used for the impact test on the wrench anvil?", {"refuse": True}),
    ("refuse", "What's the first operation on the air hammer chisel retainer?", {"refuse": True}),
    ("refuse", "What does a hammer cage cost us per piece?", {"refuse": True}),
    ("refuse", "What leak rate is acceptable in the blow gun valve leak test?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
