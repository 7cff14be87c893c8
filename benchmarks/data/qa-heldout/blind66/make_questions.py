"""Write questions.jsonl of the blind66 held-out set (run from this folder). Expectations follow docs/ and
what `kb show <ID> --json` prints (times in seconds as stored)."""

import json
from pathlib import Path


def both(*ids):
    """Whole-word pattern: every product ID appears somewhere in the answer."""
    return "".join(rf"(?=[\s\S]*\b{i}\b)" for i in ids)


BKL4_TOOLS = ["holding fixture", "arbor press", "torque driver", "pin punch", "bleed kit", "pressure test stand"]
TPB6_TOOLS = ["assembly fixture", "spring compressor", "pin press", "torque driver", "grease dispenser",
              "release torque tester"]
CRB8_TOOLS = ["carabiner nest", "arbor press", "spring tweezers", "sleeve tool", "circlip pliers", "laser marker",
              "tensile tester"]
STK7_TOOLS = ["soft-jaw vice", "arbor press", "grease dispenser", "hanger jig", "torque driver", "washer pusher",
              "circlip pliers", "tilt test rig"]

Q = [
    # first_last
    ("first_last", "Can you confirm that mounting the lever body is the very first operation on BKL4?", {"yes": True}),
    ("first_last", "Which operation closes out the TPB6 toe piece?", {"all": ["Release check"]}),
    ("first_last", "Is it correct that the carabiner CRB8 starts with the laser marking?", {"yes": False}),
    ("first_last", "what's the final job on the skateboard truck before it leaves the line", {"all": ["Swing test"]}),
    ("first_last", "What does assembly of STK7 begin with?", {"all": ["Mount baseplate"]}),
    ("first_last", "Please confirm: the proof load test is the last thing done to CRB8.", {"yes": True}),
    # product_tools
    ("product_tools", "List every tool needed to build BKL4.", {"all": BKL4_TOOLS}),
    ("product_tools", "What equipment does the TPB6 instruction call for across all of its steps?", {"all": TPB6_TOOLS}),
    ("product_tools", "Which tools go into making the auto-locking carabiner?", {"all": CRB8_TOOLS}),
    ("product_tools", "Give me the complete tool list for STK7, please.", {"all": STK7_TOOLS}),
    ("product_tools", "For the audit I need all tooling used on the hydraulic brake lever.", {"all": BKL4_TOOLS}),
    # product_parts
    ("product_parts", "Which parts make up BKL4? Part numbers, please.",
     {"ids": [f"p65{n:02d}" for n in range(1, 11)]}),
    ("product_parts", "Give the full parts list of the ski binding toe piece.",
     {"ids": ["p6521", "p6522", "p6523", "p6524", "p6525", "p6526", "p6527", "p6505"]}),
    ("product_parts", "What components are consumed when building one CRB8?",
     {"ids": ["p6531", "p6532", "p6533", "p6534", "p6535", "p6536", "p6520"]}),
    ("product_parts", "Bill of materials for STK7?",
     {"ids": ["p6541", "p6542", "p6543", "p6544", "p6545", "p6546", "p6547", "p6548", "p6520"]}),
    # before_after
    ("before_after", "On BKL4, does the master piston have to be pressed before the pivot bushing goes in?", {"yes": True}),
    ("before_after", "What has to be finished immediately before the BKL4 system is bled?",
     {"all": ["Close reservoir", "Mount lever blade"], "none": ["Pressure test"]}),
    ("before_after", "Is it correct that on TPB6 the adjustment screw must be screwed in before the toe wings are set?",
     {"yes": False}),
    ("before_after", "On STK7, which operations come directly after the hanger is fitted?",
     {"all": ["Tighten kingpin nut", "Fit speed washers"], "none": ["Press kingpin", "Grease pivot cup", "Mount baseplate"]}),
    ("before_after", "Does the swing test on STK7 depend, even indirectly, on greasing the pivot cup?", {"yes": True}),
    ("before_after", "For the carabiner, what follows right after the gate spring is inserted?",
     {"all": ["Fit locking sleeve"], "none": ["Rivet gate", "Load frame"]}),
    ("before_after", "On TPB6, which operations must all be done before the housing cover can go on, indirect ones included?",
     {"all": ["Place base plate", "Insert release spring", "Set toe wings", "Screw adjustment screw", "Grease wing pivots"],
      "none": ["Clip anti-friction pad", "Release check"]}),
    # times
    ("times", "How long does step 6 of BKL4 take?", {"pattern": r"\b180\b|\b3 min"}),
    ("times", "What is the total assembly time of BKL4 with all steps added up?", {"pattern": r"\b465\b|7\.75 min"}),
    ("times", "How many seconds does the CRB8 proof load test need?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "Summed over all operations, how long is the carabiner routing?", {"pattern": r"\b192\b"}),
    ("times", "Time for the swing test on STK7?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "how long is allowed for putting the hanger on the skateboard truck", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "Can you give me STK7's total cycle time across every step?", {"pattern": r"\b315\b|5\.25 min"}),
    # counts
    ("counts", "How many steps does BKL4 have?", {"pattern": r"\b7\b|seven"}),
    ("counts", "Number of operations in the TPB6 instruction?", {"pattern": r"\b8\b|eight"}),
    ("counts", "How many different tools does the carabiner routing use?", {"pattern": r"\b7\b|seven"}),
    ("counts", "How many M4 screws go into one toe piece?", {"pattern": r"\b4\b|four"}),
    ("counts", "How many speed washers are fitted on STK7?", {"pattern": r"\b4\b|four"}),
    ("counts", "How many distinct part numbers does the STK7 process list?", {"pattern": r"\b9\b|nine"}),
    # products_using
    ("products_using", "Which products use the arbor press?", {"pattern": both("BKL4", "CRB8", "STK7"), "none": ["TPB6"]}),
    ("products_using", "Where in our products is the torque driver needed?",
     {"pattern": both("BKL4", "TPB6", "STK7"), "none": ["CRB8"]}),
    ("products_using", "Is the grease dispenser used on more than one product? Which ones?",
     {"pattern": both("TPB6", "STK7"), "none": ["BKL4", "CRB8"]}),
    ("products_using", "Which assemblies need circlip pliers?", {"pattern": both("CRB8", "STK7"), "none": ["BKL4", "TPB6"]}),
    ("products_using", "Which products consume part p6505?", {"pattern": both("BKL4", "TPB6"), "none": ["CRB8", "STK7"]}),
    ("products_using", "p6520 shows up in which products?", {"pattern": both("CRB8", "STK7"), "none": ["BKL4", "TPB6"]}),
    # loose_step
    ("loose_step", "On BKL4, what tool is used for the bit where the piston and its seal get pushed into the bore?",
     {"all": ["arbor press"]}),
    ("loose_step", "TPB6: the step where the spring is squeezed and pushed into the housing - which tool does that?",
     {"all": ["spring compressor"]}),
    ("loose_step", "How long does it take to put the strength ratings onto the carabiner spine?", {"pattern": r"\b40\b"}),
    ("loose_step", "On the skateboard truck, when the little rings get snapped into the axle grooves, how many rings go in?",
     {"pattern": r"\b2\b|two"}),
    ("loose_step", "Which step number on BKL4 is the one where the blade is pinned onto the body?", {"pattern": r"\b5\b"}),
    ("loose_step", "What tool runs the nut down over the washer on STK7?", {"all": ["torque driver"]}),
    # part_ref
    ("part_ref", "What is p6510 for?", {"all": ["bleed port screw"]}),
    ("part_ref", "How many of part p6547 does STK7 need?", {"pattern": r"\b4\b|four"}),
    ("part_ref", "In which TPB6 operation is p6524 installed?", {"all": ["Set toe wings"]}),
    ("part_ref", "Can you confirm p6531 is the base part of CRB8?", {"yes": True}),
    ("part_ref", "what's p6544", {"all": ["urethane bushing"]}),
    # refuse
    ("refuse", "What is the total assembly time of TPB6?", {"refuse": True}),
    ("refuse", "How long does the release check on the toe piece take?", {"refuse": True}),
    ("refuse", "What torque should the kingpin nut on STK7 be tightened to?", {"refuse": True}),
    ("refuse", "Which supplier delivers the carabiner frames for CRB8?", {"refuse": True}),
    ("refuse", "What grade of mineral oil is used to bleed the BKL4 lever?", {"refuse": True}),
    ("refuse", "To how many kilonewtons is the CRB8 proof-loaded?", {"refuse": True}),
    ("refuse", "How many BKL4 levers are built per shift?", {"refuse": True}),
    ("refuse", "What durometer are the bushings on the skateboard truck?", {"refuse": True}),
]

if __name__ == "__main__":
    out = Path(__file__).resolve().parent / "questions.jsonl"
    with out.open("w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q), "questions ->", out)
