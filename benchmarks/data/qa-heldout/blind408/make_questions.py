"""Write questions.jsonl of the blind408 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*want, absent=()):
    """Whole-word pattern: every product in want named, in any order, across lines."""
    return {"pattern": "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in want), "none": list(absent)}


CHF3_TOOLS = ["hose saw", "skiving tool", "projectile launcher", "assembly mandrel", "insertion bench",
              "crimping machine", "hydrostatic test bench"]
SWJ7_TOOLS = ["vise fixture", "ball loader", "torque wrench", "seal press", "O-ring pick", "insertion bench",
              "snap ring pliers", "hydrostatic test bench"]
RSU2_TOOLS = ["vise fixture", "bearing press", "seal press", "insertion bench", "torque wrench", "torque gauge"]
FAF6_TOOLS = ["hose saw", "socket holder", "oil brush", "open-end wrench", "feeler gauge", "cap press",
              "hydrostatic test bench"]

Q = [
    # first / last
    ("first_last", "Name the first operation on the crimp hose fitting CHF3.", {"all": ["Cut hose"]}),
    ("first_last", "What is the final step when building SWJ7?", {"all": ["Leak test"]}),
    ("first_last", "Which operation opens the RSU2 assembly?", {"all": ["Mount housing"]}),
    ("first_last", "State the last thing done to an FAF6 fitting before it leaves the station.",
     {"all": ["Pressure test"]}),
    ("first_last", "The rotary swivel union - which step finishes it off?", {"all": ["Rotation check"]}),
    ("first_last", "which job comes first on the swivel joint routing sheet?", {"all": ["Clamp swivel body"]}),
    # tools of a whole product
    ("product_tools", "Which tools do I need to make up a CHF3 hose end?", {"all": CHF3_TOOLS}),
    ("product_tools", "List every tool used on the swivel joint SWJ7.", {"all": SWJ7_TOOLS}),
    ("product_tools", "What tooling does the RSU2 rotary union call for?", {"all": RSU2_TOOLS}),
    ("product_tools", "Name all the tools for assembling FAF6.", {"all": FAF6_TOOLS}),
    ("product_tools", "Does the FAF6 fitting need the crimping machine at any point?", {"yes": False}),
    # parts of a whole product
    ("product_parts", "Which parts go into a CHF3?",
     {"ids": ["p12140", "p12141", "p12142", "p12143", "p12144"]}),
    ("product_parts", "Give me the full parts list for SWJ7 with part numbers.",
     {"ids": ["p12144", "p12145", "p12146", "p12147", "p12148", "p12149", "p12150"]}),
    ("product_parts", "What components does the rotary swivel union RSU2 consist of?",
     {"ids": ["p12144", "p12151", "p12152", "p12153", "p12154", "p12155", "p12156"]}),
    ("product_parts", "State the part numbers needed to build one FAF6.",
     {"ids": ["p12140", "p12157", "p12158", "p12159"]}),
    # before / after
    ("before_after", "On CHF3, what has to be finished immediately before the hose stem goes in?",
     {"all": ["Clean hose bore", "Push on ferrule"], "none": ["Crimp ferrule", "Pressure test"]}),
    ("before_after", "Which step follows the crimping on CHF3?",
     {"all": ["Pressure test"], "none": ["Skive outer cover", "Cut hose"]}),
    ("before_after", "Before the swivel stem can be inserted in SWJ7, which ops must all be complete? "
     "Include the earlier ones too, not just the last.",
     {"all": ["Clamp swivel body", "Load bearing balls", "Screw in retaining plug", "Install shaft seal",
              "Fit O-rings"], "none": ["Fit snap ring", "Leak test"]}),
    ("before_after", "What comes directly after clamping the swivel body on SWJ7?",
     {"all": ["Load bearing balls", "Install shaft seal"], "none": ["Fit snap ring", "Leak test"]}),
    ("before_after", "On FAF6, what must be done before you screw in the nipple?",
     {"all": ["Screw on socket", "Lubricate nipple"], "none": ["Check gap", "Fit dust cap", "Pressure test"]}),
    ("before_after", "In RSU2, which step comes right after the lip seal is fitted?",
     {"all": ["Insert rotor"], "none": ["Tighten end cap", "Rotation check"]}),
    ("before_after", "Is it allowed to fit the dust cap on FAF6 before the gap has been checked?", {"yes": False}),
    # times (seconds as stored)
    ("times", "How long does the crimping step on CHF3 take?", {"pattern": r"\b90\b|\b1[.,]5\s*min"}),
    ("times", "State the total assembly time for the CHF3.", {"pattern": r"\b390\b|\b6[.,]5\s*min"}),
    ("times", "What's the time for op 20 on SWJ7?", {"pattern": r"\b50\b"}),
    ("times", "total work content of the swivel joint SWJ7 please", {"pattern": r"\b305\b"}),
    ("times", "How much time is allowed for step 2 of FAF6?", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "How long does it take to oil up the nipple on the FAF6?", {"pattern": r"\b15\b"}),
    ("times", "What does one FAF6 take to assemble, start to finish, in total?", {"pattern": r"\b310\b"}),
    # counts
    ("counts", "How many steps does CHF3 have?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations are on the SWJ7 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Count the steps in the RSU2 instruction.", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does FAF6 need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct part numbers are there in the swivel joint SWJ7?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many steel balls go into one SWJ7?", {"pattern": r"\b24\b"}),
    # which products use X
    ("products_using", "Which products use the hydrostatic test bench?", prods("CHF3", "SWJ7", "FAF6", absent=["RSU2"])),
    ("products_using", "Which products is the hose saw used on?", prods("CHF3", "FAF6", absent=["RSU2", "SWJ7"])),
    ("products_using", "Which products contain part p12144?", prods("CHF3", "SWJ7", "RSU2", absent=["FAF6"])),
    ("products_using", "Which assemblies need the insertion bench?", prods("CHF3", "SWJ7", "RSU2", absent=["FAF6"])),
    ("products_using", "Name the products that need the seal press.", prods("SWJ7", "RSU2", absent=["CHF3", "FAF6"])),
    ("products_using", "Where is the torque wrench used - which products?", prods("SWJ7", "RSU2", absent=["CHF3", "FAF6"])),
    # a step found by loose wording
    ("loose_step", "On CHF3, which step is the one where the rubber gets stripped back to the braid?",
     {"all": ["Skive outer cover"]}),
    ("loose_step", "Which SWJ7 operation closes off the loading hole?", {"all": ["Screw in retaining plug"]}),
    ("loose_step", "In RSU2, what is the step where the screws get tightened in a cross pattern called?",
     {"all": ["Tighten end cap"]}),
    ("loose_step", "On FAF6, which step has you measuring between the hex and the socket?", {"all": ["Check gap"]}),
    ("loose_step", "Which CHF3 step gets the cutting debris out of the hose?", {"all": ["Clean hose bore"]}),
    ("loose_step", "For SWJ7, which step is it where the stem is pushed in past the balls?",
     {"all": ["Insert swivel stem"]}),
    # a part asked about by number
    ("part_ref", "What is p12146?", {"all": ["steel ball"]}),
    ("part_ref", "How many of p12156 does one RSU2 need?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Which step of FAF6 uses part p12159?", {"all": ["Fit dust cap"]}),
    ("part_ref", "what part is p12142", {"all": ["crimp ferrule"]}),
    ("part_ref", "How many O-rings p12144 are fitted on one SWJ7?", {"pattern": r"\b2\b|\btwo\b"}),
    # the documents cannot answer these
    ("refuse", "What is the total assembly time of the RSU2 swivel union?", {"refuse": True}),
    ("refuse", "What crimp diameter is specified for the CHF3 ferrule?", {"refuse": True}),
    ("refuse", "What torque value do the RSU2 cap screws get tightened to?", {"refuse": True}),
    ("refuse", "What test pressure is used for the SWJ7 leak test?", {"refuse": True}),
    ("refuse", "How many FAF6 fittings are built per shift?", {"refuse": True}),
    ("refuse", "What is the assembly time of the quick coupler QDC9?", {"refuse": True}),
    ("refuse", "Who approved revision B of the CHF3 routing?", {"refuse": True}),
    ("refuse", "What gap is acceptable at the FAF6 gap check?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
