"""Write questions.jsonl of the blind440 held-out set (run from this folder).

    python3 make_questions.py

Every expectation follows the documents in docs/ as `kb show <ID> --json` reads them
(times in seconds as stored). Product answers are checked with whole-word lookaheads.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids: str) -> str:
    return "(?s)" + "".join(rf"(?=.*\b{i.lower()}\b)" for i in ids)


Q = [
    # first_last (6)
    ("first_last", "What's the very first thing done on the FLP3 pedal?", {"all": ["Clamp pedal body"]}),
    ("first_last", "FLP3 - which operation closes out the routing?", {"all": ["Spin check"]}),
    ("first_last", "On the WSC2 cleat line, what op do we start with?", {"all": ["Load cleat body"]}),
    ("first_last", "what does the operator do first when building a CRM9 retention mechanism", {"all": ["Clamp binding plate"]}),
    ("first_last", "Which step finishes the CRM9?", {"all": ["Release cycle test"]}),
    ("first_last", "Last operation on the pedal axle assembly PSX4?", {"all": ["Measure end play"]}),
    # product_tools (5)
    ("product_tools", "List every tool I need at the stations for FLP3.",
     {"all": ["pedal fixture", "grease gun", "arbor press", "spindle guide", "pin driver", "torque wrench", "spin tester"]}),
    ("product_tools", "What tooling does the shoe cleat WSC2 call for?",
     {"all": ["cleat nest", "pad press", "plate locator", "rivet press", "assembly tweezers", "hex driver", "cleat gauge"]}),
    ("product_tools", "Which tools are used across the whole CRM9 build?",
     {"all": ["pedal fixture", "arbor press", "spring hook", "hex driver", "grease gun", "cleat gauge"]}),
    ("product_tools", "tools for PSX4, all of them please",
     {"all": ["spindle vise", "arbor press", "seal driver", "torque wrench", "laser marker", "dial indicator"]}),
    ("product_tools", "Is a torque wrench used anywhere on WSC2?", {"yes": False}),
    # product_parts (4)
    ("product_parts", "Give me the full parts list for the platform pedal FLP3.",
     {"ids": ["p12680", "p12681", "p12682", "p12683", "p12684", "p12685"]}),
    ("product_parts", "Which part numbers go into one WSC2 cleat?",
     {"ids": ["p12686", "p12687", "p12688", "p12689", "p12690", "p12691"]}),
    ("product_parts", "what components does CRM9 consume", {"ids": ["p12692", "p12693", "p12694", "p12695", "p12698"]}),
    ("product_parts", "Parts to kit for a PSX4 axle?", {"ids": ["p12681", "p12682", "p12684", "p12696", "p12697"]}),
    # before_after (7)
    ("before_after", "On FLP3, what has to be finished before the spindle can go in?",
     {"all": ["Press cartridge bearings"], "none": ["Fit traction pins", "Spin check"]}),
    ("before_after", "Which steps does the lock nut tightening on FLP3 wait for directly?",
     {"all": ["Insert spindle", "Fit traction pins"], "none": ["Press end cap", "Spin check"]}),
    ("before_after", "Before I can drop the washers into a WSC2, which ops need to be done?",
     {"all": ["Insert rubber pads", "Rivet wear plate"], "none": ["Pre-fit cleat bolts", "Final inspection"]}),
    ("before_after", "Does op 30 on WSC2 have to wait for op 20?", {"yes": False}),
    ("before_after", "What comes next after op 30 on the WSC2 sheet?",
     {"all": ["Rivet wear plate"], "none": ["Insert rubber pads", "Final inspection"]}),
    ("before_after", "For PSX4, what must be complete before the retaining nut gets torqued?",
     {"all": ["Fit dust seal", "Press outboard bearing"], "none": ["Laser-mark spindle", "Measure end play"]}),
    ("before_after", "CRM9: once the pivot pin is in, what's the next job?",
     {"all": ["Fit tension springs"], "none": ["Release cycle test"]}),
    # times (7)
    ("times", "How long does step 5 on FLP3 take?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "Standard time for op 60 on WSC2, please.", {"pattern": r"\b75\b|1\.25\s*min"}),
    ("times", "how many seconds is allowed for hooking the springs on in CRM9", {"pattern": r"\b50\b"}),
    ("times", "What's the time for riveting the wear plate on the shoe cleat?", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "Total work content of one FLP3 pedal?", {"pattern": r"\b430\b|7\s*min\w*\s*(and\s*)?10\s*s"}),
    ("times", "Add up all the CRM9 step times for me.", {"pattern": r"\b250\b|4\s*min\w*\s*(and\s*)?10\s*s"}),
    ("times", "If one station does FLP3 steps 2 to 4, how much time is that together?",
     {"pattern": r"\b160\b|2\s*min\w*\s*(and\s*)?40\s*s"}),
    # counts (6)
    ("counts", "How many operations are in the FLP3 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Number of steps for CRM9?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does WSC2 need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct part numbers are in the PSX4 instruction?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "how many traction pins per FLP3 pedal", {"pattern": r"\b10\b|\bten\b"}),
    ("counts", "How many M5 bolts does a WSC2 cleat get?", {"pattern": r"\b3\b|\bthree\b"}),
    # products_using (6)
    ("products_using", "Which products go through the arbor press?",
     {"pattern": products("FLP3", "CRM9", "PSX4"), "none": ["wsc2"]}),
    ("products_using", "We only have one grease gun - which products need it?",
     {"pattern": products("FLP3", "CRM9"), "none": ["wsc2", "psx4"]}),
    ("products_using", "which of our products need a hex driver", {"pattern": products("WSC2", "CRM9"), "none": ["flp3", "psx4"]}),
    ("products_using", "Is the pedal fixture shared? Which products use it?",
     {"pattern": products("FLP3", "CRM9"), "none": ["wsc2", "psx4"]}),
    ("products_using", "Which products is part p12681 built into?",
     {"pattern": products("FLP3", "PSX4"), "none": ["wsc2", "crm9"]}),
    ("products_using", "Who consumes p12684 - which assemblies?",
     {"pattern": products("FLP3", "PSX4"), "none": ["wsc2", "crm9"]}),
    # loose_step (6)
    ("loose_step", "On FLP3, which step is it where the grip pins get screwed into the platform?",
     {"all": ["Fit traction pins"]}),
    ("loose_step", "WSC2: the step where the bolts are just started a couple of turns - what's it called?",
     {"all": ["Pre-fit cleat bolts"]}),
    ("loose_step", "Which CRM9 operation is the one where the springs get hooked on?", {"all": ["Fit tension springs"]}),
    ("loose_step", "In PSX4, which step puts the left/right code on the spindle?", {"all": ["Laser-mark spindle"]}),
    ("loose_step", "What tool do I use on PSX4 when pushing the lip seal over the needle bearing?", {"all": ["seal driver"]}),
    ("loose_step", "which tool closes the rivets on the shoe cleat", {"all": ["rivet press"]}),
    # part_ref (5)
    ("part_ref", "What is p12683 for?", {"all": ["traction pin"]}),
    ("part_ref", "How many of p12690 does one WSC2 take?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "In which step is p12698 fitted?", {"all": ["Install adjuster screw"]}),
    ("part_ref", "what's p12696", {"all": ["needle bearing"]}),
    ("part_ref", "How many p12682 go into an FLP3?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse (8)
    ("refuse", "How long does fitting the dust seal take on PSX4?", {"refuse": True}),
    ("refuse", "What's the total standard time for a PSX4 axle?", {"refuse": True}),
    ("refuse", "What torque value is the PSX4 retaining nut tightened to?", {"refuse": True}),
    ("refuse", "How many grams of grease go into the FLP3 bearing bores?", {"refuse": True}),
    ("refuse", "What release tension must the CRM9 pass in the cycle test, in newtons?", {"refuse": True}),
    ("refuse", "How many operators are staffed on the WSC2 line?", {"refuse": True}),
    ("refuse", "Who supplies the M5 cleat bolts?", {"refuse": True}),
    ("refuse", "What is the takt time set for the FLP3 line?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
