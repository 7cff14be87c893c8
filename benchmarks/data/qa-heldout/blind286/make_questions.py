"""Write questions.jsonl of the blind286 held-out set (run from this folder).

Expectations follow the committed documents (checked with `kb show <ID> --json`; times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def w(p):
    return rf"\b{p}\b"


SPC4_TOOLS = ["caster fixture", "grease gun", "torque wrench", "bearing press", "staking punch", "swivel tester"]
TLB6_TOOLS = ["brake nest", "spring compressor", "pin press", "assembly pliers", "torque wrench", "grease gun",
              "brake tester"]
KPC2_TOOLS = ["caster fixture", "bearing press", "torque wrench", "grease gun", "swivel tester"]
WSB3_TOOLS = ["arm fixture", "pad press", "spring hook", "torque wrench", "feeler gauge", "brake tester"]

Q = [
    # first_last
    ("first_last", "SPC4 - first op?", {"all": ["Load top plate"]}),
    ("first_last", "What's the very last thing done on the swivel plate caster SPC4 before it leaves the station?",
     {"all": ["Swivel test"]}),
    ("first_last", "tlb6 routing starts with which operation", {"all": ["Load brake housing"]}),
    ("first_last", "Which operation closes out the KPC2 assembly?", {"all": ["Roll check"]}),
    ("first_last", "wsb3: what do we start with", {"all": ["Clamp brake arm"]}),
    ("first_last", "Final step on the wheel stop brake?", {"all": ["Brake test"]}),
    # product_tools
    ("product_tools", "Tool list for SPC4 pls", {"all": SPC4_TOOLS}),
    ("product_tools", "Which tools do I need to stage at the station building the total-lock brake TLB6?",
     {"all": TLB6_TOOLS}),
    ("product_tools", "kpc2 - all tooling", {"all": KPC2_TOOLS}),
    ("product_tools", "What equipment is used across the whole WSB3 work instruction?", {"all": WSB3_TOOLS}),
    ("product_tools", "SPC4 step 6, which tool?", {"all": ["staking punch"]}),
    # product_parts
    ("product_parts", "Give me every part number that goes into SPC4.",
     {"ids": [f"p{n}" for n in range(10120, 10128)]}),
    ("product_parts", "BOM for TLB6?", {"ids": [f"p{n}" for n in range(10128, 10135)]}),
    ("product_parts", "which parts are fitted on the kingpinless caster",
     {"ids": ["p10135", "p10136", "p10123", "p10129", "p10137", "p10126", "p10127"]}),
    ("product_parts", "WSB3 parts list", {"ids": ["p10138", "p10139", "p10130", "p10129", "p10127"]}),
    # before_after
    ("before_after", "On SPC4, what has to be finished right before Mount wheel can start?",
     {"all": ["Fit king bolt", "Press wheel bearings"], "none": ["Stake lock nut", "Swivel test"]}),
    ("before_after", "spc4: does pressing the wheel bearings have to wait for the ball race to be filled?",
     {"yes": False}),
    ("before_after", "TLB6 - what comes straight after greasing the pivot?",
     {"all": ["Function test"], "none": ["Mount brake shoe", "Load brake housing"]}),
    ("before_after", "Which ops are direct predecessors of op 50 on TLB6?",
     {"all": ["Fit brake pedal", "Fit swivel lock cam"], "none": ["Grease pivot", "Function test"]}),
    ("before_after", "What does the swivel lock cam fitting on TLB6 depend on?",
     {"all": ["Load brake housing"], "none": ["Insert return spring", "Fit brake pedal", "Mount brake shoe"]}),
    ("before_after", "WSB3: list everything that must be done, directly or indirectly, before Set pad gap.",
     {"all": ["Clamp brake arm", "Bond brake pad", "Hook return spring", "Mount arm on bracket"],
      "none": ["Brake test"]}),
    ("before_after", "kpc2 next op after press slew bearing?",
     {"all": ["Fit fork"], "none": ["Load swivel housing", "Roll check"]}),
    # times (seconds as stored)
    ("times", "How long is step 2 on SPC4?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "total assembly time SPC4", {"pattern": w(400)}),
    ("times", "TLB6 op 50 std time?", {"pattern": w(45)}),
    ("times", "What's the summed work content of the total-lock caster brake?", {"pattern": w(245)}),
    ("times", "How much time is allowed for bonding the brake pad on WSB3?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "wsb3 total time", {"pattern": r"\b480\b|\b8 min"}),
    ("times", "On the wheel stop brake, how long does hooking the spring take?", {"pattern": r"\b60\b|\b1 min"}),
    # counts
    ("counts", "How many steps in the SPC4 routing?", {"pattern": w(7)}),
    ("counts", "no. of ops kpc2", {"pattern": w(6)}),
    ("counts", "How many different tools does TLB6 call for?", {"pattern": w(7)}),
    ("counts", "WSB3 - how many tools in total?", {"pattern": w(6)}),
    ("counts", "How many distinct part numbers are on the TLB6 routing sheet?", {"pattern": w(7)}),
    ("counts", "tool count for the kingpinless caster", {"pattern": w(5)}),
    # products_using
    ("products_using", "Which products use the torque wrench?",
     {"pattern": r"(?s)(?=.*\bSPC4\b)(?=.*\bTLB6\b)(?=.*\bKPC2\b)(?=.*\bWSB3\b)"}),
    ("products_using", "grease gun - which products?",
     {"pattern": r"(?s)(?=.*\bSPC4\b)(?=.*\bTLB6\b)(?=.*\bKPC2\b)", "none": ["WSB3"]}),
    ("products_using", "Where is the bearing press needed?",
     {"pattern": r"(?s)(?=.*\bSPC4\b)(?=.*\bKPC2\b)", "none": ["TLB6", "WSB3"]}),
    ("products_using", "If the brake tester goes down, which products are affected?",
     {"pattern": r"(?s)(?=.*\bTLB6\b)(?=.*\bWSB3\b)", "none": ["SPC4", "KPC2"]}),
    ("products_using", "which products consume p10129?",
     {"pattern": r"(?s)(?=.*\bTLB6\b)(?=.*\bKPC2\b)(?=.*\bWSB3\b)", "none": ["SPC4"]}),
    ("products_using", "Part p10130 is short this week - which products does that hit?",
     {"pattern": r"(?s)(?=.*\bTLB6\b)(?=.*\bWSB3\b)", "none": ["SPC4", "KPC2"]}),
    # loose_step
    ("loose_step", "SPC4: which operation is the one where the nut collar gets punched into the bolt slot?",
     {"all": ["Stake lock nut"]}),
    ("loose_step", "tlb6 - tool for squeezing the spring and dropping it in the housing?",
     {"all": ["spring compressor"]}),
    ("loose_step", "On KPC2, what is the step where grease goes in through the nipple called?",
     {"all": ["Grease bearing"]}),
    ("loose_step", "How long does the pad gluing take on WSB3?", {"pattern": r"\b120\b|\b2 min"}),
    ("loose_step", "spc4, the bit where the bearings get pushed into the hub - which part numbers go in there?",
     {"ids": ["p10124", "p10125"]}),
    ("loose_step", "WSB3 - the 1 mm clearance adjustment, what part is used in it?", {"ids": ["p10127"]}),
    # part_ref
    ("part_ref", "what is p10121", {"pattern": r"swivel ball"}),
    ("part_ref", "How many of p10121 go into one SPC4?", {"pattern": w(24)}),
    ("part_ref", "qty of p10129 on KPC2?", {"pattern": w(4)}),
    ("part_ref", "What's p10139 for?", {"pattern": r"brake pad"}),
    ("part_ref", "In which KPC2 operation does p10136 get fitted?", {"all": ["Press slew bearing"]}),
    # refuse
    ("refuse", "What torque is the king bolt on SPC4 tightened to?", {"refuse": True}),
    ("refuse", "kpc2 mount wheel - how many seconds?", {"refuse": True}),
    ("refuse", "Who supplies the polyurethane wheel for SPC4?", {"refuse": True}),
    ("refuse", "What is the rated load capacity of the SPC4 caster?", {"refuse": True}),
    ("refuse", "Which document revision is the WSB3 work instruction at?", {"refuse": True}),
    ("refuse", "How many operators staff the TLB6 line?", {"refuse": True}),
    ("refuse", "wsb3 pad adhesive - cure time before the arm can be moved?", {"refuse": True}),
    ("refuse", "Torque spec for the fork screws on the kingpinless caster?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
