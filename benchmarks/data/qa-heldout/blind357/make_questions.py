"""Write questions.jsonl of the blind357 held-out set (run from this folder).

    python make_questions.py

Expectations follow the documents in docs/ as `kb show <ID> --json` stores them (times in seconds).
Products: SGL4 (lawn tractor steering gear), RSG2 (rack steering gear, no times),
SSU6 (seat suspension spring), SPK9 (seat spring pack, document order).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids):
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "What's the very first thing you do when building the SGL4 steering gear?",
     {"pattern": r"clamp\w* (the )?(cast )?gear housing"}),
    ("first_last", "Which operation finishes off an RSG2?",
     {"pattern": r"check\w* (the )?rack travel"}),
    ("first_last", "How does assembly of the seat suspension spring SSU6 begin?",
     {"pattern": r"load\w* (the )?spring base"}),
    ("first_last", "last step on spk9?",
     {"pattern": r"test\w* (the )?spring rate"}),
    ("first_last", "What is the final operation done on the lawn tractor steering gear?",
     {"pattern": r"check\w* (the )?steering backlash"}),
    ("first_last", "Where do I start when I put together the rack steering gear?",
     {"pattern": r"mount\w* (the )?rack housing"}),

    # product_tools
    ("product_tools", "What tools do I need at the station to build SGL4?",
     {"all": ["housing fixture", "arbor press", "soft-face mallet", "alignment gauge", "grease gun",
              "torque wrench", "dial indicator"]}),
    ("product_tools", "Give me the full tool list for the rack steering gear.",
     {"all": ["housing fixture", "soft-face mallet", "seal driver", "alignment gauge", "grease gun",
              "torque wrench", "travel gauge"]}),
    ("product_tools", "Which tools are used across the whole SSU6 assembly?",
     {"all": ["spring fixture", "spring compressor", "arbor press", "torque wrench", "load tester"]}),
    ("product_tools", "what equipment does the SPK9 spring pack job call for",
     {"all": ["spring fixture", "spring compressor", "circlip pliers", "oil can", "load tester"]}),
    ("product_tools", "I'm setting up for the seat suspension spring - which tools should be at hand?",
     {"all": ["spring fixture", "spring compressor", "arbor press", "torque wrench", "load tester"]}),

    # product_parts
    ("product_parts", "List every part that goes into the SGL4 gear.",
     {"ids": ["p11300", "p11301", "p11302", "p11303", "p11304", "p11305", "p11306", "p11307"]}),
    ("product_parts", "What parts do I have to pick for one RSG2?",
     {"ids": ["p11308", "p11309", "p11310", "p11311", "p11306", "p11312", "p11313", "p11305"]}),
    ("product_parts", "Which components make up the seat suspension spring SSU6?",
     {"ids": ["p11314", "p11315", "p11316", "p11317", "p11318", "p11305"]}),
    ("product_parts", "Bill of materials for the seat spring pack, please.",
     {"ids": ["p11319", "p11315", "p11318"]}),

    # before_after
    ("before_after", "On SGL4, which steps feed directly into fitting the sector gear?",
     {"all": ["Insert pinion shaft", "Press sector bushings"],
      "none": ["Grease gear mesh", "Bolt on cover plate", "Check steering backlash"]}),
    ("before_after", "Before I can grease the gear mesh on the SGL4, what all has to be done already?",
     {"all": ["Clamp gear housing", "Press pinion bushing", "Insert pinion shaft", "Press sector bushings",
              "Fit sector gear"],
      "none": ["Bolt on cover plate", "Check steering backlash"]}),
    ("before_after", "What comes right after greasing the rack on RSG2?",
     {"all": ["Fit tie rod ends", "Bolt mounting bracket"],
      "none": ["Drive in pinion seal", "Insert steering rack"]}),
    ("before_after", "Does driving in the pinion seal on RSG2 have to wait until the steering rack is inserted?",
     {"yes": False}),
    ("before_after", "For SSU6, what needs to be finished before the spring cap can be fitted?",
     {"all": ["Set coil spring", "Press bump stop"], "none": ["Bolt seat bracket", "Load test"]}),
    ("before_after", "Once the bump stop is pressed on the SSU6, which operations remain after it, through to the end?",
     {"all": ["Fit spring cap", "Bolt seat bracket", "Load test"],
      "none": ["Set coil spring", "Load spring base"]}),
    ("before_after", "On the spring pack SPK9, what do you do just before oiling the pivot points?",
     {"all": ["Clip springs"], "none": ["Test spring rate"]}),

    # times
    ("times", "How long does step 7 on SGL4 take?",
     {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "What's the total assembly time for an SGL4?",
     {"pattern": r"\b450\b|\b7\.5 ?min"}),
    ("times", "How much time is planned for fitting the sector gear on the lawn tractor steering gear?",
     {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "Time for step 4 of SSU6?",
     {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "Adding up all the steps, how long does one seat suspension spring take to build?",
     {"pattern": r"\b390\b|\b6\.5 ?min"}),
    ("times", "how many seconds is the spring rate test on spk9",
     {"pattern": r"\b90\b"}),
    ("times", "What does the SPK9 take in total, start to finish?",
     {"pattern": r"\b220\b"}),

    # counts
    ("counts", "How many different tools does the SGL4 routing use?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations are there in the SSU6 work instruction?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct part numbers does RSG2 need?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Number of steps for the seat spring pack?",
     {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many distinct kinds of tool are used on the seat suspension spring?",
     {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "On the rack steering gear, how many steps use the torque wrench?",
     {"pattern": r"\b2\b|\btwo\b"}),

    # products_using
    ("products_using", "Which products use a torque wrench?",
     {"pattern": prods("SGL4", "RSG2", "SSU6"), "none": ["SPK9"]}),
    ("products_using", "Where is the arbor press needed?",
     {"pattern": prods("SGL4", "SSU6"), "none": ["RSG2", "SPK9"]}),
    ("products_using", "Which assemblies take the M8 flange bolts?",
     {"pattern": prods("SGL4", "RSG2", "SSU6"), "none": ["SPK9"]}),
    ("products_using", "What products is the coil spring used in?",
     {"pattern": prods("SSU6", "SPK9"), "none": ["SGL4", "RSG2"]}),
    ("products_using", "Which products get lithium grease?",
     {"pattern": prods("SGL4", "RSG2"), "none": ["SSU6", "SPK9"]}),
    ("products_using", "Which products need the spring compressor?",
     {"pattern": prods("SSU6", "SPK9"), "none": ["SGL4", "RSG2"]}),

    # loose_step
    ("loose_step", "On the rack gear RSG2, what tool is used when the seal gets knocked into the neck of the housing?",
     {"all": ["seal driver"]}),
    ("loose_step", "On SGL4, what do I use to measure the play when the pinion is turned lock to lock?",
     {"all": ["dial indicator"]}),
    ("loose_step", "In SSU6, how long does it take to push the rubber stop onto the spigot?",
     {"pattern": r"\b30\b|\b0\.5 ?min"}),
    ("loose_step", "What tool puts the clips on the springs in SPK9?",
     {"all": ["circlip pliers"]}),
    ("loose_step", "Which part number are the ends that get screwed onto the rack of the RSG2?",
     {"all": ["p11312"]}),
    ("loose_step", "What step number is it where the cover gets bolted down on SGL4?",
     {"pattern": r"\b7\b|\bseventh\b"}),

    # part_ref
    ("part_ref", "What is p11310?",
     {"all": ["pinion seal"]}),
    ("part_ref", "How many of p11303 go into an SGL4?",
     {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "what's part p11316 for",
     {"all": ["bump stop"]}),
    ("part_ref", "How many p11318 clips does the seat spring pack need?",
     {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "In which SSU6 step does p11317 get fitted?",
     {"pattern": r"fit\w* (the )?spring cap|step\s*4\b"}),

    # refuse
    ("refuse", "How long does it take to assemble one RSG2?", {"refuse": True}),
    ("refuse", "What's the cycle time for fitting the tie rod ends on the rack steering gear?", {"refuse": True}),
    ("refuse", "What torque are the cover bolts on the SGL4 tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the coil springs for the seat spring pack?", {"refuse": True}),
    ("refuse", "What grade of oil goes on the SPK9 pivot points?", {"refuse": True}),
    ("refuse", "What is the maximum backlash allowed when checking the SGL4 steering gear?", {"refuse": True}),
    ("refuse", "How much deflection is acceptable in the SSU6 load test?", {"refuse": True}),
    ("refuse", "How many seat suspension springs does the line build per shift?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
