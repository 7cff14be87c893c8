"""Write questions.jsonl of the blind309 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

TPP6_TOOLS = ["pump fixture", "bearing press", "torque wrench", "plunger guide tool", "seal press", "pressure test bench"]
ULV3_TOOLS = ["valve vise", "piston insertion tool", "ball tweezers", "spring compressor", "adjusting key",
              "pressure test bench"]
AWP9_TOOLS = ["pump fixture", "bearing press", "piston insertion tool", "alignment pins", "torque wrench",
              "hand crank", "air leak tester"]
TRV2_TOOLS = ["valve vise", "torque wrench", "ball tweezers", "spring compressor", "O-ring pick", "test water bath"]


def products(yes, no):
    return {"all": yes, "none": no}


Q = [
    # first_last
    ("first_last", "What's the very first thing done when building the TPP6 pump?", {"all": ["Mount crankcase"]}),
    ("first_last", "Which operation finishes off the unloader valve ULV3?", {"all": ["Leak test"]}),
    ("first_last", "How does assembly of the AWP9 start?", {"all": ["Set pump housing"]}),
    ("first_last", "what's the last step on the thermal relief valve TRV2", {"all": ["Heat trip test"]}),
    ("first_last", "Which step closes out the TPP6 routing?", {"all": ["Pressure test"]}),
    ("first_last", "On ULV3, what operation comes first?", {"all": ["Clamp valve body"]}),
    # product_tools
    ("product_tools", "Which tools do I need to set up for the TPP6 line?", {"all": TPP6_TOOLS}),
    ("product_tools", "List every tool used on the unloader valve ULV3.", {"all": ULV3_TOOLS}),
    ("product_tools", "What tooling does the AWP9 wobble plate pump call for?", {"all": AWP9_TOOLS}),
    ("product_tools", "what tools are needed to put together a TRV2?", {"all": TRV2_TOOLS}),
    ("product_tools", "Is a torque wrench used anywhere on ULV3?", {"yes": False}),
    # product_parts
    ("product_parts", "Which parts go into the TPP6 pump?",
     {"ids": ["p10500", "p10501", "p10502", "p10503", "p10504", "p10505", "p10506", "p10507"]}),
    ("product_parts", "Give me the full parts list for ULV3.",
     {"ids": ["p10508", "p10509", "p10504", "p10510", "p10511", "p10512"]}),
    ("product_parts", "What components make up the AWP9?",
     {"ids": ["p10513", "p10514", "p10515", "p10516", "p10517", "p10505"]}),
    ("product_parts", "Which part numbers does the thermal relief valve TRV2 consume?",
     {"ids": ["p10518", "p10519", "p10510", "p10511", "p10504"]}),
    # before_after
    ("before_after", "What has to be finished right before Mount manifold on TPP6?",
     {"all": ["Insert plungers", "Install packing seals"], "none": ["Pressure test"]}),
    ("before_after", "On TPP6, which steps must be done before the packing seals can be installed?",
     {"all": ["Mount crankcase"],
      "none": ["Fit connecting rods", "Insert plungers", "Press crankshaft bearings", "Mount manifold"]}),
    ("before_after", "What comes directly after Fit check ball on ULV3?",
     {"all": ["Install control spring"], "none": ["Clamp valve body"]}),
    ("before_after", "Before the ULV3 leak test, which operations have to be complete?",
     {"all": ["Clamp valve body", "Insert piston", "Fit check ball", "Install control spring",
              "Adjust bypass pressure"]}),
    ("before_after", "What does the Install control spring step on TRV2 depend on?",
     {"all": ["Insert thermal element", "Fit check ball"], "none": ["Fit O-ring", "Heat trip test"]}),
    ("before_after", "Which steps on TRV2 have to wait until the thermal element is screwed in?",
     {"all": ["Install control spring", "Fit O-ring", "Heat trip test"], "none": ["Fit check ball"]}),
    ("before_after", "Which steps follow Fit connecting rods on TPP6, all the way to the end?",
     {"all": ["Insert plungers", "Mount manifold", "Pressure test"], "none": ["Install packing seals"]}),
    # times
    ("times", "How long does step 2 on TPP6 take?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "What's the total assembly time for one TPP6?", {"pattern": r"\b695\b"}),
    ("times", "How many seconds is the Adjust bypass pressure op on ULV3?", {"pattern": r"\b60\b"}),
    ("times", "total time to build a ULV3?", {"pattern": r"\b275\b"}),
    ("times", "How long does the heat test on the TRV2 last?", {"pattern": r"\b240\b|\b4 min"}),
    ("times", "If I add up all the step times on TRV2, what do I get?", {"pattern": r"\b350\b"}),
    ("times", "How long does it take to drop the check ball in on ULV3?", {"pattern": r"\b25\b"}),
    # counts
    ("counts", "How many steps are there in the TPP6 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations does ULV3 have?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does the AWP9 need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct parts go into TRV2?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "how many steps does the AWP9 instruction have", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different part numbers does TPP6 use?", {"pattern": r"\b8\b|\beight\b"}),
    # products_using
    ("products_using", "Which products use the torque wrench?", products(["TPP6", "AWP9", "TRV2"], ["ULV3"])),
    ("products_using", "Where is the pressure test bench used?", products(["TPP6", "ULV3"], ["AWP9", "TRV2"])),
    ("products_using", "Which products need the valve vise?", products(["ULV3", "TRV2"], ["TPP6", "AWP9"])),
    ("products_using", "Which assemblies contain part p10504?", products(["TPP6", "ULV3", "TRV2"], ["AWP9"])),
    ("products_using", "What products is the check ball p10510 fitted in?",
     products(["ULV3", "TRV2"], ["TPP6", "AWP9"])),
    ("products_using", "the piston insertion tool - which products is it needed for?",
     products(["ULV3", "AWP9"], ["TPP6", "TRV2"])),
    # loose_step
    ("loose_step", "On TPP6, which step is the one where the ceramic plungers get slid in?",
     {"all": ["Insert plungers"]}),
    ("loose_step", "In ULV3, which operation is the one where you set the pressure using the gauge?",
     {"all": ["Adjust bypass pressure"]}),
    ("loose_step", "Which AWP9 step is where you spin the shaft by hand to see if it turns freely?",
     {"all": ["Check shaft rotation"]}),
    ("loose_step", "What tool is used on TRV2 when the valve gets heated up to see if it opens?",
     {"all": ["test water bath"]}),
    ("loose_step", "On TPP6, which step is it where the seals get pressed into the manifold head?",
     {"all": ["Install packing seals"]}),
    ("loose_step", "For AWP9, what tool do I use at the bit where the reed valve plate goes over the bores?",
     {"all": ["alignment pins"]}),
    # part_ref
    ("part_ref", "What is part p10519?", {"all": ["thermal element"]}),
    ("part_ref", "How many of p10505 does the TPP6 need?", {"pattern": r"\b8\b|\beight\b"}),
    ("part_ref", "What is p10515 and how many go in?", {"all": ["piston"], "pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "In which ULV3 step does p10512 get fitted?", {"all": ["Install control spring"]}),
    ("part_ref", "what's p10501 in the TPP6 pump?", {"all": ["tapered roller bearing"]}),
    # refuse
    ("refuse", "What torque should the manifold screws on TPP6 be tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the ceramic plungers for TPP6?", {"refuse": True}),
    ("refuse", "How long does each step on the AWP9 take?", {"refuse": True}),
    ("refuse", "What does one ULV3 unloader valve cost to make?", {"refuse": True}),
    ("refuse", "What bypass pressure is the ULV3 set to, in bar?", {"refuse": True}),
    ("refuse", "How many ULV3 valves do we build per shift?", {"refuse": True}),
    ("refuse", "Which grease goes on the AWP9 wobble plate?", {"refuse": True}),
    ("refuse", "At which workstation is the TRV2 assembled?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
