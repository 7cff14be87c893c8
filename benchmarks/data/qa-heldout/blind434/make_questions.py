"""Write questions.jsonl of the blind434 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prod(*ids):
    """Whole-word pattern requiring every product ID, across lines."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


TPA7_TOOLS = ["soft-jaw vice", "seal pick", "arbor press", "magnetic pick-up", "torque wrench", "pin punch",
              "leak test rig"]
AHP9_TOOLS = ["assembly fixture", "torque wrench", "seal pick", "magnetic pick-up", "pin punch",
              "oil filling station", "air test bench"]
LVC2_TOOLS = ["valve fixture", "O-ring cone", "hex key", "spring tweezers", "staking punch", "leak test rig"]
NRV3_TOOLS = ["valve fixture", "magnetic pick-up", "O-ring cone", "torque wrench", "arbor press", "leak test rig"]

Q = [
    # first_last
    ("first_last", "Name the operation a TPA7 pump build starts with.", {"all": ["Clamp pump body"]}),
    ("first_last", "What is the very last thing done on the AHP9 air-hydraulic pump before it leaves the station?",
     {"all": ["Function test"]}),
    ("first_last", "Which step opens the lowering valve cartridge LVC2 instruction?", {"all": ["Clamp cartridge body"]}),
    ("first_last", "State the operation that finishes off an LVC2 cartridge.", {"all": ["Leak test"]}),
    ("first_last", "On the NRV3 release valve, what do you do first?", {"all": ["Clamp valve body"]}),
    ("first_last", "How does the NRV3 assembly end - which operation is last?", {"all": ["Function check"]}),
    # product_tools
    ("product_tools", "Which tools does someone need to build a TPA7? List all of them.", {"all": TPA7_TOOLS}),
    ("product_tools", "Name every tool that appears on the AHP9 routing sheet.", {"all": AHP9_TOOLS}),
    ("product_tools", "What tooling has to be laid out at the station for the LVC2 cartridge?", {"all": LVC2_TOOLS}),
    ("product_tools", "List the tools used to assemble the screw-type release valve NRV3.", {"all": NRV3_TOOLS}),
    ("product_tools", "Is a soft-jaw vice used anywhere in the AHP9 build?", {"yes": False}),
    # product_parts
    ("product_parts", "Which parts go into a TPA7 pump assembly? Give me the part numbers.",
     {"ids": ["p12580", "p12581", "p12582", "p12583", "p12584", "p12585", "p12586"]}),
    ("product_parts", "List every part number that the AHP9 routing calls for.",
     {"ids": ["p12587", "p12588", "p12589", "p12590", "p12591", "p12581", "p12583", "p12592"]}),
    ("product_parts", "What components make up the lowering valve cartridge LVC2?",
     {"ids": ["p12593", "p12584", "p12594", "p12595", "p12596"]}),
    ("product_parts", "Name the parts you have to pick to build one NRV3 release valve.",
     {"ids": ["p12597", "p12583", "p12598", "p12584", "p12599"]}),
    # before_after
    ("before_after", "What has to be finished before the lever socket can be mounted on the TPA7?",
     {"all": ["Insert pump piston", "Screw in check plugs"], "none": ["Pressure test"]}),
    ("before_after", "On TPA7, which step comes straight after dropping in the check balls?",
     {"all": ["Screw in check plugs"], "none": ["Fit piston seal", "Insert pump piston"]}),
    ("before_after", "For TPA7, list every operation that must be done, directly or indirectly, before the pressure test.",
     {"all": ["Clamp pump body", "Fit piston seal", "Insert pump piston", "Drop check balls", "Screw in check plugs",
              "Mount lever socket"]}),
    ("before_after", "Which operations must be complete before op 60, Connect linkage, can start on AHP9?",
     {"all": ["Install air valve", "Drop check ball"], "none": ["Fill reservoir", "Function test"]}),
    ("before_after", "Does Insert plunger on the AHP9 have to wait until the air motor is bolted on?", {"yes": False}),
    ("before_after", "On LVC2, what is done just before the retainer gets staked?",
     {"all": ["Set bleed spring"], "none": ["Leak test"]}),
    ("before_after", "What needs to be done before the release screw is driven in on NRV3?",
     {"all": ["Drop seat ball", "Fit screw O-ring"], "none": ["Fit handle adapter", "Function check"]}),
    # times
    ("times", "How long is step 5 of the TPA7 routing?", {"pattern": r"\b90\b|\b1[.,]5\s*min"}),
    ("times", "What is the total assembly time for one TPA7?", {"pattern": r"\b415\b|\b6\s*min\w*,?\s*(and\s*)?55"}),
    ("times", "What time is allowed for op 40 on the AHP9 sheet?", {"pattern": r"\b55\b"}),
    ("times", "Add up all the AHP9 operation times. What do you get?", {"pattern": r"\b465\b|\b7\s*min\w*,?\s*(and\s*)?45"}),
    ("times", "How much time does the AHP9 function test take?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "On LVC2, how long should putting in the bleed spring and its retainer take?",
     {"pattern": r"\b60\b|\b1\s*min|\bone min"}),
    ("times", "State the total work content of the LVC2 cartridge.", {"pattern": r"\b265\b|\b4\s*min\w*,?\s*(and\s*)?25"}),
    # counts
    ("counts", "How many steps are in the TPA7 work instruction?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations does the AHP9 routing have?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does the LVC2 cartridge need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Count the distinct part numbers used in NRV3.", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many different tools appear on the AHP9 sheet?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different part numbers does the LVC2 instruction list?", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using
    ("products_using", "Which products use the torque wrench?",
     {"pattern": prod("TPA7", "AHP9", "NRV3"), "none": ["LVC2"]}),
    ("products_using", "Where is the leak test rig needed? Name the products.",
     {"pattern": prod("TPA7", "LVC2", "NRV3"), "none": ["AHP9"]}),
    ("products_using", "Which assemblies need the O-ring cone?",
     {"pattern": prod("LVC2", "NRV3"), "none": ["TPA7", "AHP9"]}),
    ("products_using", "Which products contain part p12584?",
     {"pattern": prod("TPA7", "LVC2", "NRV3"), "none": ["AHP9"]}),
    ("products_using", "The U-cup seal p12581 goes into which products?",
     {"pattern": prod("TPA7", "AHP9"), "none": ["LVC2", "NRV3"]}),
    ("products_using", "Which of our products have steel balls in them?",
     {"pattern": prod("TPA7", "AHP9", "NRV3"), "none": ["LVC2"]}),
    # loose_step
    ("loose_step", "On TPA7, which step is the one where the seal is worked into the piston groove?",
     {"all": ["Fit piston seal"]}),
    ("loose_step", "In the AHP9 build, which step is where the pump gets its oil?", {"all": ["Fill reservoir"]}),
    ("loose_step", "LVC2: name the operation where the retainer rim gets locked down at three points.",
     {"all": ["Stake retainer"]}),
    ("loose_step", "Which NRV3 step puts the ball onto the seat?", {"all": ["Drop seat ball"]}),
    ("loose_step", "Which TPA7 operation screws the plugs in over the balls, and what tool is used for it?",
     {"all": ["Screw in check plugs", "torque wrench"]}),
    ("loose_step", "What tool do you use on the LVC2 when turning the needle into the body?", {"all": ["hex key"]}),
    # part_ref
    ("part_ref", "What is p12589, and how many of them are needed?", {"all": ["socket screw"], "pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "How many of part p12585 go into a TPA7?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "What is part p12594?", {"all": ["lowering needle"]}),
    ("part_ref", "In which step of NRV3 is p12599 fitted?", {"all": ["Fit handle adapter"]}),
    ("part_ref", "Tell me what p12597 is.", {"all": ["release valve body"]}),
    # refuse
    ("refuse", "How long does it take to assemble one NRV3 release valve?", {"refuse": True}),
    ("refuse", "What is the time for the Drive release screw step on NRV3?", {"refuse": True}),
    ("refuse", "What torque in N·m do the TPA7 check plugs get tightened to?", {"refuse": True}),
    ("refuse", "Which viscosity grade of oil goes into the AHP9 reservoir?", {"refuse": True}),
    ("refuse", "Who supplies the air motor for the AHP9?", {"refuse": True}),
    ("refuse", "What is the first operation on the trolley jack saddle TJS4?", {"refuse": True}),
    ("refuse", "What does one LVC2 cartridge cost in parts?", {"refuse": True}),
    ("refuse", "How many operators are staffed on the TPA7 bench?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
