"""Write questions.jsonl of the blind76 held-out set (run from this folder)."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids):
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


TMV4_TOOLS = ["bench vice", "check valve driver", "element tweezers", "O-ring pick", "torque wrench",
              "screwdriver", "flow test rig"]
SHD8_TOOLS = ["housing nest", "nozzle press", "snap fixture", "O-ring pick", "torque wrench", "washer pusher",
              "flow test rig"]
TFV2_TOOLS = ["assembly fixture", "O-ring pick", "strap wrench", "element tweezers", "cap key", "snap fixture",
              "nut runner", "flow test rig"]
FCC3_TOOLS = ["cartridge holder", "spindle press", "element tweezers", "O-ring pick", "snap fixture", "torque gauge"]

Q = [
    # first_last
    ("first_last", "what goes in first on the TMV4 mixing valve?", {"all": ["Clamp valve body"]}),
    ("first_last", "last job on the shower head shd8 before it gets boxed?", {"all": ["Spray test"]}),
    ("first_last", "whats the very first thing u do building the tfv2 fill valve", {"all": ["Set up shank"]}),
    ("first_last", "How does the toilet fill valve TFV2 finish up - what's the final step?", {"all": ["Leak test"]}),
    ("first_last", "FCC3 cartridge, which step do I start with", {"all": ["Place cartridge housing"]}),
    ("first_last", "final operation on the thermostatic mixer TMV4?", {"all": ["Set outlet temperature"]}),
    # product_tools
    ("product_tools", "what tools do i need on the bench for the TMV4 valve", {"all": TMV4_TOOLS}),
    ("product_tools", "Which tools does the shower head take?", {"all": SHD8_TOOLS}),
    ("product_tools", "tool list for the fill valve tfv2 pls", {"all": TFV2_TOOLS}),
    ("product_tools", "What do I need in the way of tooling to put an FCC3 together?", {"all": FCC3_TOOLS}),
    ("product_tools", "wich tools get used on the thermostatic mixing valv, all of them", {"all": TMV4_TOOLS}),
    # product_parts
    ("product_parts", "what parts go into the TMV4, full list please",
     {"ids": ["p7101", "p7102", "p7103", "p7104", "p7105", "p7106", "p7107"]}),
    ("product_parts", "which parts do i have to pick for the shower head SHD8?",
     {"ids": ["p7111", "p7112", "p7113", "p7114", "p7104", "p7115", "p7116"]}),
    ("product_parts", "parts list for tfv2?",
     {"ids": ["p7121", "p7122", "p7123", "p7124", "p7125", "p7104", "p7126", "p7127", "p7128"]}),
    ("product_parts", "What components make up the FCC3 ceramic cartridge?",
     {"ids": ["p7131", "p7132", "p7133", "p7134", "p7135", "p7136"]}),
    # before_after
    ("before_after", "On TMV4, what has to be done right before I screw the headwork in?",
     {"all": ["Insert thermostatic element", "Grease headwork O-rings"],
      "none": ["Fit temperature knob", "Set outlet temperature"]}),
    ("before_after", "TMV4: once the check valves are in, what comes straight after?",
     {"all": ["Insert thermostatic element"], "none": ["Fit temperature knob", "Set outlet temperature"]}),
    ("before_after", "which ops lead directly into screwing the ball joint on shd8",
     {"all": ["Fit face plate", "Insert flow restrictor"], "none": ["Fit filter washer", "Spray test"]}),
    ("before_after", "Does the nozzle mat have to be in before the filter washer goes in on the SHD8?", {"yes": True}),
    ("before_after", "shower head: what step follows putting in the flow restrictor?",
     {"all": ["Screw ball joint"], "none": ["Fit face plate", "Insert nozzle mat", "Spray test"]}),
    ("before_after", "tfv2 - what do I do straight after fitting the valve cap?",
     {"all": ["Attach float"], "none": ["Fit lock nut", "Leak test", "Insert diaphragm"]}),
    ("before_after", "before the cartridge base gets snapped shut on FCC3, which steps must be done? all of them, not just the last ones",
     {"all": ["Place cartridge housing", "Insert spindle", "Stack ceramic discs", "Fit base seal"],
      "none": ["Torque test"]}),
    # times (seconds as stored)
    ("times", "how long does step 4 on the TMV4 take", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "total time to build one TMV4?", {"pattern": r"\b340\b"}),
    ("times", "SHD8 spray test, how many seconds is that?", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "whats the total build time on the shower head shd8", {"pattern": r"\b195\b"}),
    ("times", "how long is the disc stacking job on the FCC3?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "FCC3 all steps added up, how long does one take?", {"pattern": r"\b360\b|\b6(\.0)? ?min"}),
    ("times", "How long does op 50 take on the shower head?", {"pattern": r"\b30\b"}),
    # counts
    ("counts", "how many steps are there in the TMV4 routing", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many operations does tfv2 have?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different part numbers are in the FCC3?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many tools does the shower head SHD8 need altogether", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many check valves go into the TMV4?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "number of tools for the FCC3 job?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "which products use the O-ring pick?", {"pattern": prods("TMV4", "SHD8", "TFV2", "FCC3")}),
    ("products_using", "what gets built with the torque wrench", {"pattern": prods("TMV4", "SHD8"),
                                                                 "none": ["TFV2", "FCC3"]}),
    ("products_using", "which jobs need the flow test rig?", {"pattern": prods("TMV4", "SHD8", "TFV2"),
                                                             "none": ["FCC3"]}),
    ("products_using", "where's the snap fixture used, which products", {"pattern": prods("SHD8", "TFV2", "FCC3"),
                                                                        "none": ["TMV4"]}),
    ("products_using", "Which products take the p7104 O-ring?", {"pattern": prods("TMV4", "SHD8", "TFV2"),
                                                                "none": ["FCC3"]}),
    ("products_using", "element tweezers - what products are they used on?", {"pattern": prods("TMV4", "TFV2", "FCC3"),
                                                                             "none": ["SHD8"]}),
    # loose_step
    ("loose_step", "on tmv4, which step is it where the wax element gets dropped in", {"all": ["Insert thermostatic element"]}),
    ("loose_step", "shd8 - the bit where the chrome plate clicks on, what tool do i use", {"all": ["snap fixture"]}),
    ("loose_step", "TFV2: when you clip the float on, which parts do I need?", {"ids": ["p7126", "p7127"]}),
    ("loose_step", "FCC3, the step where the rubber seal gets pressed into the bottom groove - what number is that?",
     {"pattern": r"\b4\b"}),
    ("loose_step", "mixing valve TMV4, where the knob goes on - what tool is that", {"all": ["screwdriver"]}),
    ("loose_step", "the tfv2 step where the tower gets screwed onto the shank, which tool?", {"all": ["strap wrench"]}),
    # part_ref
    ("part_ref", "what is p7114 for?", {"all": ["flow restrictor"]}),
    ("part_ref", "how many of p7102 go in a TMV4", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p7134 - what is it?", {"all": ["ceramic disc"]}),
    ("part_ref", "at which step is p7128 fitted on the fill valve?", {"all": ["Fit lock nut"]}),
    ("part_ref", "how many p7104 does the TFV2 take?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "how long does the leak test on TFV2 take?", {"refuse": True}),
    ("refuse", "what torque do I tighten the ball joint to on the shd8?", {"refuse": True}),
    ("refuse", "whats the total build time for the toilet fill valve", {"refuse": True}),
    ("refuse", "which supplier do the TMV4 check valves come from?", {"refuse": True}),
    ("refuse", "What tools are needed for the kitchen tap KT5?", {"refuse": True}),
    ("refuse", "what's step 9 on the FCC3?", {"refuse": True}),
    ("refuse", "what grease goes on the headwork O-rings?", {"refuse": True}),
    ("refuse", "what colour is the float cup on the tfv2?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
