"""Write questions.jsonl of the blind272 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

VBH5_TOOLS = ["assembly nest", "motor press", "belt hook", "end cap pliers", "torque screwdriver", "wheel press",
              "test wand"]
TBR3_TOOLS = ["housing fixture", "alignment pin", "bearing press", "end cap pliers", "belt hook",
              "torque screwdriver", "suction test rig"]
UPN2_TOOLS = ["assembly nest", "strip roller", "pad press", "torque screwdriver", "suction test rig", "bag sealer"]
HFN7_TOOLS = ["assembly nest", "glue gun", "wheel press", "joint press", "test plate", "bag sealer"]

Q = [
    # first_last
    ("first_last", "VBH5 what is first thing to do?", {"all": ["Place nozzle housing"]}),
    ("first_last", "last step for the turbo brush TBR3?", {"all": ["Airflow test"]}),
    ("first_last", "upn2 we start with which operation", {"all": ["Place nozzle body"]}),
    ("first_last", "what we do at the very end on UPN2", {"all": ["Pack nozzle"]}),
    ("first_last", "HFN7 final operation pls", {"all": ["Pack nozzle"]}),
    ("first_last", "how do TBR3 begin", {"all": ["Load turbine housing"]}),
    # product_tools
    ("product_tools", "which tools i need for VBH5", {"all": VBH5_TOOLS}),
    ("product_tools", "tool list hard floor nozzle HFN7?", {"all": HFN7_TOOLS}),
    ("product_tools", "UPN2 all the tools please", {"all": UPN2_TOOLS}),
    ("product_tools", "what tools for build TBR3", {"all": TBR3_TOOLS}),
    ("product_tools", "on the vbh5 station what tool must be there, all of them", {"all": VBH5_TOOLS}),
    # product_parts
    ("product_parts", "VBH5 parts list, all", {"ids": ["p5960", "p5961", "p5962", "p5963", "p5964", "p5965",
                                                       "p5966", "p5967"]}),
    ("product_parts", "which part go into TBR3?", {"ids": ["p5968", "p5969", "p5970", "p5963", "p5972", "p5973",
                                                         "p5966"]}),
    ("product_parts", "give me every part for upholstery nozzle UPN2", {"ids": ["p5974", "p5975", "p5976", "p5977",
                                                                             "p5966", "p5978"]}),
    ("product_parts", "HFN7 what parts i have to pick", {"ids": ["p5971", "p5979", "p5967", "p5977", "p5978"]}),
    # before_after
    ("before_after", "before i screw the bottom plate on VBH5, what must be done right before?",
     {"all": ["Mount drive belt", "Insert brush roll"], "none": ["Clip rear wheels", "Run test"]}),
    ("before_after", "VBH5 after fit the drive motor what come next", {"all": ["Mount drive belt"],
                                                                      "none": ["Insert brush roll"]}),
    ("before_after", "what has to be finish before mount drive belt on TBR3",
     {"all": ["Press turbine bearings", "Fit brush roll"], "none": ["Screw turbine cover", "Airflow test"]}),
    ("before_after", "TBR3 fit brush roll, which step need done first?",
     {"all": ["Load turbine housing"], "none": ["Insert air turbine", "Press turbine bearings"]}),
    ("before_after", "HFN7 attach swivel neck - steps before it?",
     {"all": ["Glue felt strips", "Clip rear wheels"], "none": ["Glide check", "Pack nozzle"]}),
    ("before_after", "UPN2 all steps that happen before the leak test",
     {"all": ["Place nozzle body", "Insert bristle strip", "Fit lint pad", "Attach swivel neck"],
      "none": ["Pack nozzle"]}),
    ("before_after", "on VBH5 must drive motor be in before the rear wheels get clipped?", {"yes": True}),
    # times (seconds as stored)
    ("times", "how long screw bottom plate vbh5", {"pattern": r"\b90\b|\b1[.,]5 ?min"}),
    ("times", "VBH5 total time whole head?", {"pattern": r"\b410\b"}),
    ("times", "TBR3 op 30 how many second", {"pattern": r"\b45\b"}),
    ("times", "turbo brush head all together how long it take", {"pattern": r"\b250\b"}),
    ("times", "UPN2 step 4 time?", {"pattern": r"\b60\b|\b1 ?min"}),
    ("times", "sum of time for UPN2", {"pattern": r"\b195\b"}),
    ("times", "how much time the noise test with the wand on VBH5", {"pattern": r"\b120\b|\b2 ?min"}),
    # counts
    ("counts", "how many steps VBH5 have", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "number of operations UPN2?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "HFN7 how many step in total", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many different tool TBR3 use", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "screws for VBH5 how many", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "count the tools on HFN7", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "which product use the torque screwdriver?",
     {"pattern": r"\bVBH5\b", "all": ["TBR3", "UPN2"], "none": ["HFN7"]}),
    ("products_using", "bag sealer is for what products", {"all": ["UPN2", "HFN7"], "none": ["VBH5", "TBR3"]}),
    ("products_using", "where we use the belt hook", {"all": ["VBH5", "TBR3"], "none": ["UPN2", "HFN7"]}),
    ("products_using", "p5966 go in which products?", {"all": ["VBH5", "TBR3", "UPN2"], "none": ["HFN7"]}),
    ("products_using", "products with swivel neck p5977", {"all": ["UPN2", "HFN7"], "none": ["VBH5", "TBR3"]}),
    ("products_using", "brush roll p5963 is used in what heads", {"all": ["VBH5", "TBR3"], "none": ["UPN2", "HFN7"]}),
    # loose_step
    ("loose_step", "VBH5 the part where the belt go over the motor pulley, which step is it",
     {"all": ["Mount drive belt"]}),
    ("loose_step", "TBR3 when we push the bearings on turbine shaft, what tool?", {"all": ["bearing press"]}),
    ("loose_step", "UPN2 the step sticking the pad on the lip, how long?", {"pattern": r"\b20\b"}),
    ("loose_step", "HFN7 which step the felt get glued", {"all": ["Glue felt strips"]}),
    ("loose_step", "on VBH5 the bit where you snap the little wheels on, what tool", {"all": ["wheel press"]}),
    ("loose_step", "TBR3 the step we put the head on the suction rig, what it called?", {"all": ["Airflow test"]}),
    # part_ref
    ("part_ref", "what is p5970", {"all": ["ball bearing"]}),
    ("part_ref", "how many of p5964 on VBH5", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p5979 is for what product", {"all": ["HFN7"]}),
    ("part_ref", "p5976 go in which step", {"all": ["Fit lint pad"]}),
    ("part_ref", "how many p5966 in the TBR3", {"pattern": r"\b3\b|\bthree\b"}),
    # refuse (the documents cannot answer)
    ("refuse", "HFN7 how long take the glide check?", {"refuse": True}),
    ("refuse", "total time for hard floor nozzle HFN7", {"refuse": True}),
    ("refuse", "what torque value for the screws on VBH5 bottom plate?", {"refuse": True}),
    ("refuse", "what colour is the brush roll of VBH5", {"refuse": True}),
    ("refuse", "who is supplier of the toothed belt", {"refuse": True}),
    ("refuse", "how much cost the drive motor", {"refuse": True}),
    ("refuse", "bag sealer what temperature it set", {"refuse": True}),
    ("refuse", "how many UPN2 we make in one shift", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
