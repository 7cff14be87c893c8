"""Write questions.jsonl of the blind203 held-out set (run from this folder).

Facts checked against `kb show <ID> --json` on the committed docs/ (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids, absent=()):
    """A whole-word lookahead pattern naming every product in ids, and `none` for the others."""
    pat = "(?s)" + "".join(rf"(?=.*\b{i.lower()}\b)" for i in ids)
    return {"pattern": pat, "none": list(absent)}


Q = [
    # first_last (6)
    ("first_last", "Please confirm which operation opens the assembly routing for the governor sheave GVS6.",
     {"all": ["Clamp sheave hub"]}),
    ("first_last", "Can you verify what the final operation on car guide shoe CGS3 is before it leaves the cell?",
     {"all": ["Slot gauge check"]}),
    ("first_last", "For the traceability record: what is the very first thing the operator does when building the DRH8 door roller hanger?",
     {"all": ["Clamp hanger plate"]}),
    ("first_last", "I need the closing step of the SGB7 safety gear block work instruction, please.",
     {"all": ["Mount safety switch"]}),
    ("first_last", "Which operation concludes the DRH8 assembly instruction?",
     {"all": ["Check roller run"]}),
    ("first_last", "Is it correct that the governor sheave GVS6 is finished off with the tripping speed test?",
     {"yes": True, "pattern": r"trip"}),
    # product_tools (5)
    ("product_tools", "Please list every tool called up in the GVS6 routing so I can check them against the calibration register.",
     {"all": ["hub fixture", "bearing press", "circlip pliers", "pin punch", "spring hook", "torque wrench", "governor test stand"]}),
    ("product_tools", "Can you give me the complete set of tools and fixtures the car guide shoe CGS3 requires?",
     {"all": ["shoe nest", "liner press", "torque driver", "rubber mallet", "pneumatic nutrunner", "open-end wrench", "label printer", "slot gauge"]}),
    ("product_tools", "Which tools does the door roller hanger DRH8 instruction specify, across all its steps?",
     {"all": ["assembly fixture", "bearing press", "torque wrench", "open-end wrench", "track gauge"]}),
    ("product_tools", "For the audit file, what equipment is needed to assemble safety gear block SGB7?",
     {"all": ["vice fixture", "wedge jig", "spring compressor", "spring hook", "torque wrench", "feeler gauge", "torque driver"]}),
    ("product_tools", "Is it correct that a torque wrench is used somewhere on the CGS3 car guide shoe?",
     {"yes": False}),
    # product_parts (4)
    ("product_parts", "Please confirm the full list of part numbers that go into the governor sheave GVS6.",
     {"ids": ["p9340", "p9341", "p9342", "p9343", "p9344", "p9345", "p9346", "p9347"]}),
    ("product_parts", "Can you verify the bill of materials for CGS3 — every part number, please.",
     {"ids": ["p9350", "p9351", "p9352", "p9353", "p9354", "p9355", "p9356", "p9357", "p9358"]}),
    ("product_parts", "Which components, by part number, are consumed when building one door roller hanger DRH8?",
     {"ids": ["p9360", "p9361", "p9341", "p9362", "p9363", "p9364", "p9365", "p9345"]}),
    ("product_parts", "List all parts with their numbers that the SGB7 safety gear block is built from.",
     {"ids": ["p9370", "p9371", "p9372", "p9373", "p9374", "p9375", "p9345", "p9376", "p9377"]}),
    # before_after (7)
    ("before_after", "On GVS6, which operations have to be completed immediately before the rope ring is bolted on?",
     {"all": ["Insert sheave shaft", "Hook flyweight springs"], "none": ["Tripping speed test", "Mount flyweights", "Press hub bearings"]}),
    ("before_after", "Please confirm every operation, direct or indirect, that must be finished on the governor sheave before the flyweight springs are hooked in.",
     {"all": ["Clamp sheave hub", "Mount flyweights"], "none": ["Press hub bearings", "Insert sheave shaft", "Bolt rope ring", "Tripping speed test"]}),
    ("before_after", "For CGS3, what operation follows directly once the damping pads have been inserted?",
     {"all": ["Mount base plate"], "none": ["Fit retaining plate", "Insert guide liner", "Fit oil cup"]}),
    ("before_after", "Is it correct that on the car guide shoe the damping pads cannot go in until the retaining plate has been fitted?",
     {"yes": False}),
    ("before_after", "Before the cover plate can be bolted down on SGB7, which steps must all have been done — the whole chain, not just the last ones?",
     {"all": ["Clamp gear body", "Insert clamping wedge", "Stack disc springs", "Hook return spring"], "none": ["Set release gap", "Mount safety switch"]}),
    ("before_after", "Can you verify what comes straight after setting the release gap on the safety gear block?",
     {"all": ["Mount safety switch"], "none": ["Bolt cover plate", "Hook return spring"]}),
    ("before_after", "In the DRH8 instruction, which operation is performed next after the upthrust roller has been fitted?",
     {"all": ["Attach door bracket"], "none": ["Check roller run", "Mount door rollers"]}),
    # times (7)
    ("times", "Please confirm the standard time given for step 2 of the governor sheave routing.",
     {"pattern": r"\b90\b|1[.,]5\s*min"}),
    ("times", "What is the total work content of GVS6 if all its operations are added up?",
     {"pattern": r"\b555\b|9[.,]25\s*min"}),
    ("times", "How much time is allowed for screwing in the lubricator cup on the car guide shoe?",
     {"pattern": r"\b20\b"}),
    ("times", "Can you verify the sum of all operation times on CGS3?",
     {"pattern": r"\b240\b|\b4\s*min"}),
    ("times", "How long does the operator have for adjusting the wedge-to-rail gap on SGB7?",
     {"pattern": r"\b90\b|1[.,]5\s*min"}),
    ("times", "Is the total assembly time of the safety gear block documented? If so, please state it.",
     {"pattern": r"\b480\b|\b8\s*min"}),
    ("times", "For GVS6, what duration is recorded for the final test on the stand?",
     {"pattern": r"\b180\b|\b3\s*min"}),
    # counts (6)
    ("counts", "How many operations does the governor sheave GVS6 routing contain in total?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Please confirm the number of operations on the CGS3 routing sheet.",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Can you verify how many steps the door roller hanger instruction has?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does DRH8 call for?",
     {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many distinct part numbers appear on the SGB7 work instruction?",
     {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "For GVS6, what is the count of distinct part numbers used?",
     {"pattern": r"\b8\b|\beight\b"}),
    # products_using (6)
    ("products_using", "Which of our products need a torque wrench at some step?",
     prods("GVS6", "DRH8", "SGB7", absent=["CGS3"])),
    ("products_using", "Please identify every product whose routing uses the bearing press.",
     prods("GVS6", "DRH8", absent=["CGS3", "SGB7"])),
    ("products_using", "Can you verify which products the torque driver is used on?",
     prods("CGS3", "SGB7", absent=["GVS6", "DRH8"])),
    ("products_using", "On which assemblies is an open-end wrench required?",
     prods("CGS3", "DRH8", absent=["GVS6", "SGB7"])),
    ("products_using", "For the part traceability matrix: which products consume part p9345?",
     prods("GVS6", "DRH8", "SGB7", absent=["CGS3"])),
    ("products_using", "Is part p9341 used in more than one product? Please name every product it goes into.",
     prods("GVS6", "DRH8", absent=["CGS3", "SGB7"])),
    # loose_step (6)
    ("loose_step", "On the governor sheave, what tool is used where the tension springs get attached between the weights and the hub?",
     {"all": ["spring hook"]}),
    ("loose_step", "For the car guide shoe, which tool is specified for the step where the lube cup is screwed into the top of the housing?",
     {"all": ["open-end wrench"]}),
    ("loose_step", "How long is the bit on CGS3 where the nylon liner is slid into the channel?",
     {"pattern": r"\b35\b"}),
    ("loose_step", "Please confirm which gauge is used on SGB7 when the clearance between the wedge and the rail is adjusted.",
     {"all": ["feeler gauge"]}),
    ("loose_step", "On the door roller hanger, which parts are used where the panel bracket gets fixed to the bottom of the plate?",
     {"ids": ["p9365", "p9345"]}),
    ("loose_step", "On the safety gear block, what tool is needed for the stage where the springs are stacked onto the bolt?",
     {"all": ["spring compressor"]}),
    # part_ref (5)
    ("part_ref", "Can you tell me what part p9363 is and where it is fitted?",
     {"all": ["upthrust roller"]}),
    ("part_ref", "Please confirm the quantity of p9372 required per SGB7.",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("part_ref", "How many of p9345 does one governor sheave take?",
     {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Which operation installs part p9356?",
     {"all": ["oil cup"]}),
    ("part_ref", "What is p9354, and how many of them are used?",
     {"all": ["damping pad"], "pattern": r"\b2\b|\btwo\b"}),
    # refuse (8)
    ("refuse", "What is the total assembly time of the door roller hanger DRH8?", {"refuse": True}),
    ("refuse", "Please confirm the tightening torque specified for the rope ring bolts on the governor sheave.", {"refuse": True}),
    ("refuse", "Who approved revision B of the GVS6 routing, and on what date?", {"refuse": True}),
    ("refuse", "At what rope speed must the GVS6 governor trip?", {"refuse": True}),
    ("refuse", "What is the unit cost of the base plate on the car guide shoe?", {"refuse": True}),
    ("refuse", "Which supplier delivers the disc springs for the safety gear block?", {"refuse": True}),
    ("refuse", "What rated load is the SGB7 safety gear block certified for?", {"refuse": True}),
    ("refuse", "How long is the roller run check allowed to take on DRH8?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
