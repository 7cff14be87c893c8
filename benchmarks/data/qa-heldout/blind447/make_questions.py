"""Write questions.jsonl of the blind447 held-out set (run from this folder): python make_questions.py

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids: str) -> str:
    """A whole-word pattern that needs every product ID, in any order."""
    return "(?s)^" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "We're setting up a bench for the PMU24 pump units. What's the very first thing the operator does?",
     {"all": ["Clamp pump body"]}),
    ("first_last", "PMU24 is nearly done on the line - which operation closes it out?", {"all": ["Pressure test"]}),
    ("first_last", "On the low-profile pump, PMU31, where does the routing start?", {"all": ["Load pump body"]}),
    ("first_last", "Last job before an STW7 wheel goes in the tote?", {"all": ["Spin check"]}),
    ("first_last", "I've got a new starter on the cast-iron wheels. What does STW12 begin with?",
     {"all": ["Mount wheel centre"]}),
    ("first_last", "what's the final op on stw12", {"all": ["Runout check"]}),
    # product_tools
    ("product_tools", "I'm kitting a station for PMU24. List every tool the routing calls for, please.",
     {"all": ["pump fixture", "seal press", "piston guide", "torque wrench", "valve setting rig", "oil dispenser",
              "test bench"]}),
    ("product_tools", "What tooling has to be on hand to build a PMU31 from start to finish?",
     {"all": ["pump fixture", "seal press", "piston guide", "torque wrench", "spring hook", "bleed adapter",
              "test bench"]}),
    ("product_tools", "Moving STW7 to another cell - which tools have to come with it?",
     {"all": ["hub fixture", "bearing press", "spacer mandrel", "axle press", "circlip pliers", "spin test stand"]}),
    ("product_tools", "For the cast-iron steering wheel STW12, what tools are used across all its steps?",
     {"all": ["hub fixture", "bearing press", "torque wrench", "axle press", "circlip pliers", "grease gun",
              "spin test stand"]}),
    ("product_tools", "Only ops 10 to 30 of PMU31 run at the first station. What tools does that station need?",
     {"all": ["pump fixture", "seal press", "piston guide"], "none": ["torque wrench", "spring hook", "test bench"]}),
    # product_parts
    ("product_parts", "Give me the full parts list for PMU24, part numbers please.",
     {"ids": ["p12800", "p12801", "p12802", "p12803", "p12804", "p12805", "p12806", "p12807"]}),
    ("product_parts", "Stores wants to know which part numbers to stock for the PMU31 pump.",
     {"ids": ["p12801", "p12803", "p12807", "p12809", "p12810", "p12811", "p12812"]}),
    ("product_parts", "Which components go into one STW7 wheel?",
     {"ids": ["p12813", "p12814", "p12815", "p12816", "p12817"]}),
    ("product_parts", "What parts do I pull from stock to assemble an STW12?",
     {"ids": ["p12814", "p12816", "p12817", "p12818", "p12819"]}),
    # before_after
    ("before_after", "On PMU24, before the reservoir gets mounted, what's everything that has to be finished first?",
     {"all": ["Clamp pump body", "Press piston seal", "Insert pump piston", "Fit release valve", "Set overload valve"],
      "none": ["Fill hydraulic oil", "Pressure test"]}),
    ("before_after", "Does setting the overload valve on PMU24 have to wait for the piston seal to be pressed in?",
     {"yes": False}),
    ("before_after", "PMU24: the release valve is in. Which operation follows directly from that?",
     {"all": ["Set overload valve"], "none": ["Insert pump piston", "Press piston seal"]}),
    ("before_after", "Bolting the lever bracket on PMU31 - which ops does it wait on directly?",
     {"all": ["Fit pump piston", "Screw in release valve"], "none": ["Hook return spring", "Bleed pump", "Leak test"]}),
    ("before_after", "Could my guy screw in the release valve on a PMU31 while the U-cup seal still isn't fitted?",
     {"yes": True}),
    ("before_after", "Greasing the hub on STW12 - what steps is it directly held up by?",
     {"all": ["Fit grease nipple", "Snap circlips"], "none": ["Runout check"]}),
    ("before_after", "Once the circlips are snapped in on an STW12, what's still left to do after that?",
     {"all": ["Grease hub", "Runout check"], "none": ["Push in axle", "Press bearings", "Mount wheel centre"]}),
    ("before_after", "STW7: bearings are pressed. What's next?",
     {"all": ["Fit spacer tube"], "none": ["Fit circlips", "Spin check"]}),
    # times
    ("times", "How long is step 5 on the PMU24 routing?", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "Planning the shift - what's the total assembly time for one PMU24?",
     {"pattern": r"\b630\b|\b10\.5 ?min"}),
    ("times", "What's the standard time on op 30 for the PMU31?", {"pattern": r"\b35\b"}),
    ("times", "On PMU24, how much time is allowed for putting the reservoir on?", {"pattern": r"\b75\b|\b1\.25 ?min"}),
    ("times", "Add up all the ops on a PMU31 for me - how long is one unit?", {"pattern": r"\b470\b"}),
    ("times", "For STW7, how long should pushing the axle through take?", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "How long does a complete STW7 take to build?", {"pattern": r"\b265\b"}),
    # counts
    ("counts", "How many steps are there in the PMU24 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Number of operations on STW12?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does a PMU31 station use?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different part numbers make up an STW7?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "Each PMU24 takes how many M6 screws?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "Counting them up, how many tools does the STW7 routing need in all?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "The torque wrench is going out for calibration. Which products will that hold up?",
     {"pattern": both("PMU24", "PMU31", "STW12"), "none": ["STW7"]}),
    ("products_using", "Which of our products go through the bearing press?",
     {"pattern": both("STW7", "STW12"), "none": ["PMU24", "PMU31"]}),
    ("products_using", "We're low on p12814. Which products does that affect?",
     {"pattern": both("STW7", "STW12"), "none": ["PMU24", "PMU31"]}),
    ("products_using", "What builds use p12807?", {"pattern": both("PMU24", "PMU31"), "none": ["STW7", "STW12"]}),
    ("products_using", "If the spin test stand is down, which wheels can't be finished?",
     {"pattern": both("STW7", "STW12"), "none": ["PMU24", "PMU31"]}),
    ("products_using", "Which products need the U-cup seal?",
     {"pattern": both("PMU24", "PMU31"), "none": ["STW7", "STW12"]}),
    # loose_step
    ("loose_step", "On PMU24, what tool is used for the bit where the seal gets pressed into the bore?",
     {"all": ["seal press"]}),
    ("loose_step", "PMU24 - the step where we top the reservoir up with oil, what's it called?",
     {"all": ["Fill hydraulic oil"]}),
    ("loose_step", "On the PMU31, the job where the spring gets hooked on - which part goes in there?",
     {"ids": ["p12812"]}),
    ("loose_step", "What do we use on PMU31 to get the air out of the pump?", {"all": ["bleed adapter"]}),
    ("loose_step", "STW7: when the tube goes in between the two bearings, what tool is that done with?",
     {"all": ["spacer mandrel"]}),
    ("loose_step", "On STW12, the step where the nipple gets screwed into the hub - which tool?",
     {"all": ["torque wrench"]}),
    # part_ref
    ("part_ref", "What is p12804 for?", {"all": ["overload valve"]}),
    ("part_ref", "How many of part p12807 go into a PMU24?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Where does p12815 get fitted?", {"all": ["spacer tube"]}),
    ("part_ref", "how many p12817 per STW12", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which PMU31 operation is p12811 used in?", {"all": ["Bolt lever bracket"]}),
    # refuse (the documents cannot answer; no part ID in the question)
    ("refuse", "What torque do the reservoir screws on PMU24 get tightened to?", {"refuse": True}),
    ("refuse", "Which grade of hydraulic oil goes into the PMU24?", {"refuse": True}),
    ("refuse", "How long does it take to build an STW12 from start to finish?", {"refuse": True}),
    ("refuse", "What's the shore hardness of the polyurethane tread on STW7?", {"refuse": True}),
    ("refuse", "Who supplies the ball bearings for the steering wheels?", {"refuse": True}),
    ("refuse", "What pressure is the PMU31 leak test run at?", {"refuse": True}),
    ("refuse", "How often should the U-cup seal be replaced in service?", {"refuse": True}),
    ("refuse", "How many minutes should greasing the hub on STW12 take?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
