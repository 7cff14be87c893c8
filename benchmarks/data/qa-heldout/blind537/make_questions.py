"""Write questions.jsonl of the blind537 held-out set (run from this folder).

Every expectation follows the committed documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Products: TSH3 turret sprinkler head, HTC8 hose tap coupling,
ISH6 impact sprinkler head, HMC4 hose mender coupling (no times).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids):
    """A pattern that every one of the product IDs appears as a whole word."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last (6)
    ("first_last", "Name the very first operation when building the turret sprinkler head TSH3.",
     {"all": ["Seat riser housing"]}),
    ("first_last", "Which job closes out the TSH3 routing?", {"all": ["Flow test"]}),
    ("first_last", "What does the operator start with on the hose tap coupling?", {"all": ["Load coupling body"]}),
    ("first_last", "State the last operation for ISH6.", {"all": ["Spray test"]}),
    ("first_last", "impact sprinkler head - what's the first thing you do?", {"all": ["Mount base"]}),
    ("first_last", "What is the final step in making the hose mender coupling HMC4?", {"all": ["Stamp and bag"]}),
    # product_tools (5)
    ("product_tools", "List all the tools an operator needs for the whole TSH3 build.",
     {"all": ["nest fixture", "stem guide", "spring compressor", "arbor press", "torque driver",
              "arc adjustment key", "flow test rig"]}),
    ("product_tools", "Which tools have to be at the station to assemble a hose tap coupling from start to finish?",
     {"all": ["bench vice", "O-ring pick", "torque wrench", "magnetic tweezers", "spring compressor",
              "snap fixture", "leak test bench"]}),
    ("product_tools", "Name every tool used on ISH6.",
     {"all": ["arbor press", "torque wrench", "pin punch", "spring hook", "torque driver", "hex key",
              "flow test rig"]}),
    ("product_tools", "What tooling does the hose mender HMC4 call for?",
     {"all": ["bench vice", "O-ring pick", "arbor press", "strap wrench", "leak test bench", "batch stamp"]}),
    ("product_tools", "Is a torque wrench needed anywhere on the turret sprinkler head?", {"yes": False}),
    # product_parts (4)
    ("product_parts", "Give me the part numbers of everything that goes into TSH3.",
     {"ids": ["p14301", "p14302", "p14303", "p14304", "p14305", "p14306"]}),
    ("product_parts", "Which parts make up the hose tap coupling HTC8? Part numbers please.",
     {"ids": ["p14300", "p14307", "p14308", "p14309", "p14310", "p14311"]}),
    ("product_parts", "State all parts used to build the impact sprinkler head.",
     {"ids": ["p14301", "p14312", "p14313", "p14314", "p14315", "p14316"]}),
    ("product_parts", "what parts are in HMC4", {"ids": ["p14300", "p14317", "p14318", "p14319"]}),
    # before_after (7)
    ("before_after", "On TSH3, which operations have to be done immediately before the housing cap gets screwed on?",
     {"all": ["Fit retraction spring", "Mount nozzle turret"], "none": ["Set spray arc", "Flow test"]}),
    ("before_after", "Once the riser stem is in the TSH3 housing, which steps can follow straight away?",
     {"all": ["Fit retraction spring", "Mount nozzle turret"], "none": ["Seat riser housing", "Flow test"]}),
    ("before_after", "List every operation that has to be complete, directly or indirectly, before the locking "
     "sleeve goes on the HTC8.",
     {"all": ["Load coupling body", "Fit O-ring", "Screw in thread insert", "Insert lock balls",
              "Fit sleeve spring"], "none": ["Leak test"]}),
    ("before_after", "Does the O-ring on the hose tap coupling have to be fitted before the lock balls go in?",
     {"yes": False}),
    ("before_after", "ISH6: what comes right after the arm spring has been hooked on?",
     {"all": ["Fit deflector plate"], "none": ["Hang impact arm", "Adjust part-circle trip"]}),
    ("before_after", "On HMC4, which operation depends directly on the O-rings having been fitted?",
     {"all": ["Start union nuts"], "none": ["Stamp and bag"]}),
    ("before_after", "Do the union nuts go on before the pressure test on HMC4?", {"yes": True}),
    # times (7)
    ("times", "How long does step 5 of TSH3 take?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "What is the total assembly time for the turret sprinkler head?",
     {"pattern": r"\b395\b|6 min(utes)? 35"}),
    ("times", "State the time allowed for screwing the thread insert into the HTC8 body.", {"pattern": r"\b40\b"}),
    ("times", "Total work content of the hose tap coupling, in seconds?", {"pattern": r"\b250\b"}),
    ("times", "How long is the bit where the impact arm gets hung on the ISH6?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "If you add up every ISH6 step, what's the total time?", {"pattern": r"\b445\b|7 min(utes)? 25"}),
    ("times", "How much time is given for op 40 on HTC8?", {"pattern": r"\b45\b"}),
    # counts (6)
    ("counts", "How many steps does the hose mender coupling instruction have?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Count the operations in the TSH3 routing.", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools are needed to build ISH6?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct part numbers appear in the HMC4 work instruction?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many tools does the hose tap coupling use in total?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different part numbers go into the turret sprinkler head?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using (6)
    ("products_using", "Which products need the arbor press?",
     {"pattern": both("TSH3", "ISH6", "HMC4"), "none": ["HTC8"]}),
    ("products_using", "Where is part p14300 used - which products?",
     {"pattern": both("HTC8", "HMC4"), "none": ["TSH3", "ISH6"]}),
    ("products_using", "Name every product that takes the M4 stainless screws.",
     {"pattern": both("TSH3", "ISH6"), "none": ["HTC8", "HMC4"]}),
    ("products_using", "Which assemblies call for a spring compressor?",
     {"pattern": both("TSH3", "HTC8"), "none": ["ISH6", "HMC4"]}),
    ("products_using", "On which products is the torque wrench used?",
     {"pattern": both("HTC8", "ISH6"), "none": ["TSH3", "HMC4"]}),
    ("products_using", "Which products go over the leak test bench?",
     {"pattern": both("HTC8", "HMC4"), "none": ["TSH3", "ISH6"]}),
    # loose_step (6)
    ("loose_step", "For TSH3, which tool is used when the spring goes over the stem?",
     {"all": ["spring compressor"]}),
    ("loose_step", "On the HTC8, what's the operation called where the little steel balls go into the ports?",
     {"all": ["Insert lock balls"]}),
    ("loose_step", "ISH6 - what tool do I use to attach the spring that pulls the impact arm back?",
     {"all": ["spring hook"]}),
    ("loose_step", "On the hose mender, which step is the one where the grippers get pressed into the ends, "
     "and what tool does it use?", {"all": ["Press in grip collets", "arbor press"]}),
    ("loose_step", "How long does it take to screw the deflector onto the arm of the impact sprinkler?",
     {"pattern": r"\b40\b"}),
    ("loose_step", "Which part number is fitted at the step where the threaded tap insert is torqued into the "
     "HTC8?", {"ids": ["p14308"]}),
    # part_ref (5)
    ("part_ref", "What is p14305 for?", {"all": ["nozzle turret"]}),
    ("part_ref", "How many of part p14311 does one HTC8 need?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "What is part p14318 and which product uses it?", {"all": ["collet", "HMC4"]}),
    ("part_ref", "How many p14301 screws go into the turret sprinkler head?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "At which ISH6 step is p14314 fitted?", {"all": ["Hang impact arm"]}),
    # refuse (8)
    ("refuse", "How long does the pressure test on HMC4 take?", {"refuse": True}),
    ("refuse", "What torque should the TSH3 cap screws be tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the EPDM O-rings?", {"refuse": True}),
    ("refuse", "What is the total assembly time of the hose mender coupling?", {"refuse": True}),
    ("refuse", "What colour is the riser housing of the turret sprinkler head?", {"refuse": True}),
    ("refuse", "How many hose tap couplings are built per shift?", {"refuse": True}),
    ("refuse", "What is the throw radius of the impact sprinkler head ISH6 at 3 bar?", {"refuse": True}),
    ("refuse", "Which tools are needed to assemble the watering spike WSV9?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
