"""Write questions.jsonl of the blind645 held-out set (run from this folder).

    python make_questions.py

Every expectation follows the documents in docs/ as `kb show <ID> --json` reads them
(times in seconds as stored; product IDs matched as whole words).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
PRODUCTS = ("HBC3", "HBC8", "NRT5", "NRL2")


def products(*ids: str) -> dict:
    """A pattern that names every product of ids as a whole word and none of the others."""
    head = "".join(rf"(?=.*\b{p}\b)" for p in ids)
    tail = "".join(rf"(?!.*\b{p}\b)" for p in PRODUCTS if p not in ids)
    return {"pattern": rf"(?s)^{head}{tail}"}


HBC3_TOOLS = ["hub fixture", "arbor press", "sleeve pusher", "nipple spanner", "seal driver", "grease gun", "spin gauge"]
HBC8_TOOLS = ["hub fixture", "arbor press", "circlip pliers", "torque wrench", "seal driver", "grease gun", "dial gauge"]
NRT5_TOOLS = ["retainer nest", "arbor press", "clip applicator", "nut pliers", "rivet press", "torque wrench", "laser marker"]
NRL2_TOOLS = ["bench vice", "nut pliers", "arbor press", "clip applicator", "grease gun", "torque wrench"]

Q = [
    # first_last
    ("first_last", "Name the first operation on the front wheel hub bearing carrier HBC3.", {"all": ["Clamp carrier housing"]}),
    ("first_last", "What's the last thing we do when building an HBC3?", {"all": ["Spin check"]}),
    ("first_last", "State the operation that opens the HBC8 assembly instruction.", {"all": ["Load carrier casting"]}),
    ("first_last", "Which job finishes off the rear hub carrier HBC8?", {"all": ["Run-out check"]}),
    ("first_last", "On the NRT5 retainer, what do you start with?", {"all": ["Load retainer plate"]}),
    ("first_last", "Fill in the blank: the NRL2 quick-release retainer is completed with the ______ step.", {"all": ["Function test"]}),
    # product_tools
    ("product_tools", "List every tool an operator needs to build HBC3.", {"all": HBC3_TOOLS}),
    ("product_tools", "Which tools go into assembling the rear wheel hub bearing carrier HBC8?", {"all": HBC8_TOOLS}),
    ("product_tools", "Name all the tools used on the NRT5 axle nut retainer.", {"all": NRT5_TOOLS}),
    ("product_tools", "What tooling has to be at the bench for the quick-release axle nut retainer?", {"all": NRL2_TOOLS}),
    ("product_tools", "I'm setting up for the front hub carrier. Which tools do I put out?", {"all": HBC3_TOOLS}),
    # product_parts
    ("product_parts", "List all the parts, with part numbers, that go into HBC3.",
     {"ids": ["p16100", "p16101", "p16102", "p16103", "p16104", "p16105", "p16106"]}),
    ("product_parts", "Which parts does the rear hub carrier HBC8 use up?",
     {"ids": ["p16107", "p16101", "p16108", "p16109", "p16110", "p16105"]}),
    ("product_parts", "Give me the bill of materials for NRT5.",
     {"ids": ["p16111", "p16112", "p16113", "p16114", "p16115", "p16116"]}),
    ("product_parts", "What components get fitted on the NRL2 retainer?",
     {"ids": ["p16117", "p16114", "p16118", "p16119", "p16113"]}),
    # before_after
    ("before_after", "Which steps lead directly into pressing the lip seal on HBC3?",
     {"all": ["Press outer bearing", "Screw in grease nipple"], "none": ["Grease bearing cavity", "Spin check"]}),
    ("before_after", "Before the spacer sleeve can go in on HBC3, which operations must already be done? Count everything upstream, not just the last one.",
     {"all": ["Clamp carrier housing", "Press inner bearing"], "none": ["Screw in grease nipple", "Press outer bearing", "Press lip seal"]}),
    ("before_after", "What comes straight after the grease nipple is screwed in on HBC3?",
     {"all": ["Press lip seal"], "none": ["Insert spacer sleeve", "Press outer bearing", "Clamp carrier housing"]}),
    ("before_after", "Which operations does the circlip insertion on HBC8 depend on, all the way back to the start?",
     {"all": ["Press bearings", "Load carrier casting"], "none": ["Mount hub flange", "Press lip seal", "Grease bearings"]}),
    ("before_after", "Once the hub flange is mounted on HBC8, which step is next?",
     {"all": ["Press lip seal"], "none": ["Insert circlip", "Press bearings", "Load carrier casting"]}),
    ("before_after", "On NRT5, what must be finished right before the tab washer is riveted?",
     {"all": ["Fit spring clip", "Insert axle nut"], "none": ["Torque check", "Laser mark lot code"]}),
    ("before_after", "For NRL2, name the one step that comes immediately before the spring clips are put on.",
     {"all": ["Fit release lever"], "none": ["Lubricate lever cam", "Function test"]}),
    # times
    ("times", "How long does step 4 of HBC3 take?", {"pattern": r"\b40\b"}),
    ("times", "State the time allowed for greasing the bearing cavity on the front hub carrier.", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "What's the total assembly time for one HBC3?", {"pattern": r"\b330\b|\b5\.5 ?min"}),
    ("times", "How many seconds does op 50 on NRT5 take?", {"pattern": r"\b35\b"}),
    ("times", "Total work content of NRT5, please.", {"pattern": r"\b165\b|\b2\.75 ?min|\b2 ?min(utes)? 45"}),
    ("times", "On NRL2, how much time is given for greasing the lever cam?", {"pattern": r"\b30\b|\b0\.5 ?min"}),
    ("times", "Add up the step times for NRL2: what's the total?", {"pattern": r"\b245\b"}),
    # counts
    ("counts", "How many steps are in the HBC3 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many operations make up the rear hub carrier HBC8?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Count the different tools needed for NRT5.", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct part numbers go into NRL2?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many steps does the quick-release retainer NRL2 have?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many rivets are set on one NRT5?", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "Which products use the arbor press?", products("HBC3", "HBC8", "NRT5", "NRL2")),
    ("products_using", "Name the products that need the seal driver.", products("HBC3", "HBC8")),
    ("products_using", "On which products is the torque wrench used?", products("HBC8", "NRT5", "NRL2")),
    ("products_using", "Which products take part p16114?", products("NRT5", "NRL2")),
    ("products_using", "What products is the ball bearing p16101 fitted in?", products("HBC3", "HBC8")),
    ("products_using", "List the products where the grease gun comes out.", products("HBC3", "HBC8", "NRL2")),
    # loose_step
    ("loose_step", "On HBC3, what tool do you use when the grease gets pumped into the bearing cavity?", {"all": ["grease gun"]}),
    ("loose_step", "In the HBC8 instruction, which step number is the one where the circlip gets snapped into its groove?", {"pattern": r"\b3\b"}),
    ("loose_step", "Which parts go in at the step where the release lever gets pinned to the body on NRL2?", {"ids": ["p16118", "p16119"]}),
    ("loose_step", "For NRT5, what tool handles dropping the nut into the hex socket?", {"all": ["nut pliers"]}),
    ("loose_step", "HBC3: which tool is needed for the bit where the grease nipple gets screwed into the side port?", {"all": ["nipple spanner"]}),
    ("loose_step", "On NRT5, how long does lasering the lot code onto the plate take?", {"pattern": r"\b20\b"}),
    # part_ref
    ("part_ref", "What is p16110 used for?", {"all": ["flange bolt"]}),
    ("part_ref", "How many of part p16113 does one NRL2 need?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "What's p16106?", {"all": ["grease charge"]}),
    ("part_ref", "In which operation of HBC3 is p16103 fitted?", {"all": ["Press outer bearing"]}),
    ("part_ref", "What is part p16119 called?", {"all": ["pivot pin"]}),
    # refuse
    ("refuse", "What's the total assembly time for HBC8?", {"refuse": True}),
    ("refuse", "How long does pressing the bearings take on the rear hub carrier HBC8?", {"refuse": True}),
    ("refuse", "What torque are the HBC8 flange bolts tightened to?", {"refuse": True}),
    ("refuse", "Which supplier makes the lip seal?", {"refuse": True}),
    ("refuse", "What press force is used for the locating pin on NRT5?", {"refuse": True}),
    ("refuse", "How many operators work the NRT5 station?", {"refuse": True}),
    ("refuse", "What grade of grease goes into the HBC3 bearing cavity?", {"refuse": True}),
    ("refuse", "What is the first step for the golf trolley brake caliper?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q), "questions")
