"""Write questions.jsonl of the blind661 held-out set (run from this folder).

Every expectation follows the committed documents as `kb show <ID> --json` prints them
(times in seconds as stored). Products: YCT3, NHG2, YCP7 (no times, document order), NHG6.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*yes, no=()):
    """A whole-word pattern naming every product in yes (any order), and none of no."""
    ids = ["YCT3", "NHG2", "YCP7", "NHG6"]
    pat = "(?s)^" + "".join(rf"(?=.*\b{p}\b)" for p in yes)
    rest = [p for p in ids if p not in yes] if not no else list(no)
    return {"pattern": pat, "none": rest}


YCT3_TOOLS = ["caliper fixture", "seal press", "piston press", "torque wrench", "pad jig", "hydraulic test bench"]
NHG2_TOOLS = ["hinge fixture", "bushing press", "grease gun", "pin press", "circlip pliers", "torque wrench"]
YCP7_TOOLS = ["caliper fixture", "spring compressor", "seal press", "pad jig", "torque wrench", "friction test bench"]
NHG6_TOOLS = ["hinge fixture", "bushing press", "hex key", "pin press", "circlip pliers", "torque wrench"]

Q = [
    # first_last (6)
    ("first_last", "What's the very first operation on the YCT3 caliper?", {"all": ["Clamp caliper housing"]}),
    ("first_last", "Which step closes out the YCT3 routing?", {"all": ["Pressure test"]}),
    ("first_last", "NHG2 - what do we start with?", {"all": ["Load fixed leaf"]}),
    ("first_last", "What is the final operation of the nacelle hatch hinge NHG2?", {"all": ["Swing test"]}),
    ("first_last", "How does the YCP7 build end, which step is last?", {"all": ["Holding torque test"]}),
    ("first_last", "Last thing done on the roof hatch hinge NHG6?", {"all": ["hold-open latch"]}),
    # product_tools (5)
    ("product_tools", "List every tool I need to build YCT3.", {"all": YCT3_TOOLS, "none": ["hex key", "spring compressor"]}),
    ("product_tools", "What tooling does the NHG2 hinge line need, all of it?", {"all": NHG2_TOOLS, "none": ["hex key"]}),
    ("product_tools", "Which tools show up in the YCP7 assembly instruction?", {"all": YCP7_TOOLS, "none": ["piston press", "hydraulic test bench"]}),
    ("product_tools", "Give me the full tool list for the nacelle roof hatch hinge.", {"all": NHG6_TOOLS, "none": ["grease gun"]}),
    ("product_tools", "Is a hex key used anywhere on NHG2?", {"yes": False}),
    # product_parts (4)
    ("product_parts", "Which part numbers go into YCT3?", {"ids": ["p16360", "p16361", "p16362", "p16363", "p16364", "p16365", "p16366"]}),
    ("product_parts", "Full parts list for NHG2 please, with part numbers.", {"ids": ["p16370", "p16371", "p16372", "p16373", "p16374", "p16375", "p16376", "p16377"]}),
    ("product_parts", "What parts are consumed building the passive yaw brake caliper YCP7?", {"ids": ["p16367", "p16368", "p16361", "p16364", "p16365", "p16369", "p16366"]}),
    ("product_parts", "Bill of materials for NHG6?", {"ids": ["p16370", "p16371", "p16379", "p16374", "p16375", "p16378", "p16377"]}),
    # before_after (7)
    ("before_after", "On YCT3, everything that has to be finished before the caliper halves get bolted together?",
     {"all": ["Clamp caliper housing", "Press piston seals", "Insert pistons", "Fit bleed screw", "Mount brake pads"], "none": ["Pressure test"]}),
    ("before_after", "Which operations feed directly into YCT3 step 6?", {"all": ["Fit bleed screw", "Mount brake pads"], "none": ["Pressure test", "Insert pistons"]}),
    ("before_after", "Once the bleed screw is in on YCT3, what is still left to do downstream of it?",
     {"all": ["Bolt caliper halves", "Pressure test"], "none": ["Press piston seals", "Insert pistons", "Mount brake pads"]}),
    ("before_after", "For NHG2, what must be complete before the hinge pin can go in?",
     {"all": ["Load fixed leaf", "Press bushings", "Grease bushings", "Position moving leaf"], "none": ["Fit retaining ring", "Mount strut bracket", "Swing test"]}),
    ("before_after", "YCP7: which steps come before mounting the brake pads?",
     {"all": ["Mount caliper body", "Insert spring stack", "Press piston seal"], "none": ["Bolt end cover", "Holding torque test"]}),
    ("before_after", "On NHG6, what all follows the bushing pressing step, directly or later?",
     {"all": ["Insert hinge pin", "Fit retaining ring", "hold-open latch"], "none": ["Fit rotary damper", "Load fixed leaf"]}),
    ("before_after", "Does fitting the rotary damper on NHG6 have to wait for the bushings to be pressed?", {"yes": False}),
    # times (7)
    ("times", "How long is step 2 on YCT3?", {"pattern": r"\b(90|1\.5)\b"}),
    ("times", "Total assembly time for YCT3, all steps added up?", {"pattern": r"\b550\b"}),
    ("times", "How much time does the leak check at 200 bar take on YCT3?", {"pattern": r"\b180\b|\b3\s*min"}),
    ("times", "What's the time for op 70 on NHG2?", {"pattern": r"\b60\b|\b1(\.0)?\s*min"}),
    ("times", "Sum of the NHG2 op times?", {"pattern": r"\b270\b|\b4\.5\s*min"}),
    ("times", "How long does it take to put the damper on the roof hatch hinge?", {"pattern": r"\b(90|1\.5)\b"}),
    ("times", "What's the total work content of NHG6 in seconds?", {"pattern": r"\b390\b"}),
    # counts (6)
    ("counts", "How many steps does the YCT3 routing have?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Number of operations on the NHG2 routing sheet?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools are needed for YCP7?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many disc springs go into one YCP7?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many distinct part numbers are in NHG6?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Counting quantities, how many individual pieces make up a YCT3?", {"pattern": r"\b14\b|\bfourteen\b"}),
    # products_using (6)
    ("products_using", "Which products need a torque wrench?", products("YCT3", "NHG2", "YCP7", "NHG6")),
    ("products_using", "Where else besides YCT3 is the seal press used? Name all the products that use it.", products("YCT3", "YCP7")),
    ("products_using", "Which assemblies use the pin press?", products("NHG2", "NHG6")),
    ("products_using", "What products consume p16366?", products("YCT3", "YCP7")),
    ("products_using", "p16377 is used in which products?", products("NHG2", "NHG6")),
    ("products_using", "Which products are built on the hinge fixture?", products("NHG2", "NHG6")),
    # loose_step (6)
    ("loose_step", "On YCT3, the bit where the pads get slid onto the guide pins - what tool is that?", {"all": ["pad jig"]}),
    ("loose_step", "When the bushing bores get greased on NHG2, which part is used up?", {"pattern": r"\bp16372\b|grease cartridge"}),
    ("loose_step", "Which NHG6 operation is the one where the ring gets snapped into the pin groove?", {"all": ["Fit retaining ring"]}),
    ("loose_step", "Stacking the springs into the YCP7 bore - what do they use for that?", {"all": ["spring compressor"]}),
    ("loose_step", "What op code is the NHG2 step where the pin is driven through both leaves?", {"pattern": r"\b50\b"}),
    ("loose_step", "For the YCT3 leak check, which piece of equipment is used?", {"all": ["hydraulic test bench"]}),
    # part_ref (5)
    ("part_ref", "What is p16368?", {"all": ["disc spring"]}),
    ("part_ref", "How many of p16366 does YCT3 take?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "what's p16379 used for", {"all": ["rotary damper"]}),
    ("part_ref", "Which step fits p16363?", {"all": ["Fit bleed screw"]}),
    ("part_ref", "Quantity of p16377 on NHG2?", {"pattern": r"\b4\b|\bfour\b"}),
    # refuse (8)
    ("refuse", "How long does it take to assemble one YCP7?", {"refuse": True}),
    ("refuse", "What's the cycle time of the holding torque test on the passive caliper?", {"refuse": True}),
    ("refuse", "What tightening torque do the M20 caliper bolts on YCT3 get?", {"refuse": True}),
    ("refuse", "Which grease grade is specified for the NHG2 bushings?", {"refuse": True}),
    ("refuse", "Who supplies the bronze bushings for the hatch hinges?", {"refuse": True}),
    ("refuse", "What does the YCT3 caliper housing weigh?", {"refuse": True}),
    ("refuse", "What material is the NHG6 hinge pin made of?", {"refuse": True}),
    ("refuse", "How many operators are planned for the NHG6 station?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q), "questions")
