"""Write questions.jsonl of the blind261 held-out set (run from this folder). Expectations follow the
documents in docs/ as `kb show` prints them (times in seconds as stored)."""

import json
from pathlib import Path

KPB3_TOOLS = ["base fixture", "connector press", "cable clamp tool", "crimping pliers", "torque driver",
              "feet applicator", "hipot tester"]
FKL6_TOOLS = ["lid nest", "arbor press", "spring hook", "seal roller", "torque driver", "lid cycle tester"]
TKB8_TOOLS = ["base fixture", "connector press", "soldering iron", "torque driver", "multimeter"]
KPB3_PARTS = ["p5140", "p5141", "p5142", "p5143", "p5144", "p5145", "p5146", "p5147"]
FKL6_PARTS = ["p5150", "p5151", "p5152", "p5153", "p5154", "p5155", "p5156", "p5157", "p5158", "p5146"]
TKB8_PARTS = ["p5148", "p5141", "p5149", "p5159", "p5146"]
ALL3 = ["KPB3", "FKL6", "TKB8"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building KPB3?", {"all": ["Load base housing"]}),
    ("first_last", "Which operation finishes off the kettle power base?", {"all": ["Hipot test"]}),
    ("first_last", "How does assembly of FKL6 start?", {"all": ["Load lid shell"]}),
    ("first_last", "What is the last step on the flip-top lid FKL6?", {"all": ["Opening test"]}),
    ("first_last", "first step for TKB8?", {"all": ["Load base plate"]}),
    ("first_last", "What do we end with on the travel kettle base TKB8?", {"all": ["Continuity test"]}),
    # product_tools
    ("product_tools", "Which tools do I need to build KPB3?", {"all": KPB3_TOOLS}),
    ("product_tools", "List every tool used on the FKL6 lid.", {"all": FKL6_TOOLS}),
    ("product_tools", "What equipment does the TKB8 bench need?", {"all": TKB8_TOOLS}),
    ("product_tools", "Does FKL6 need a soldering iron anywhere?", {"yes": False}),
    ("product_tools", "What tool is used in step 4 of KPB3?", {"all": ["crimping pliers"]}),
    # product_parts
    ("product_parts", "Which parts go into KPB3?", {"ids": KPB3_PARTS}),
    ("product_parts", "Give me the full parts list for the flip-top kettle lid.", {"ids": FKL6_PARTS}),
    ("product_parts", "What parts does TKB8 consist of?", {"ids": TKB8_PARTS}),
    ("product_parts", "What's the base part of FKL6?", {"ids": ["p5150"], "all": ["lid shell"]}),
    # before_after
    ("before_after", "What has to be finished before the cable leads are crimped on KPB3?",
     {"all": ["Fit power connector", "Route mains cable"], "none": ["Fit bottom cover", "Hipot test", "Stick rubber feet"]}),
    ("before_after", "On KPB3, which step comes right after fitting the bottom cover?",
     {"all": ["Stick rubber feet"], "none": ["Crimp cable leads", "Load base housing"]}),
    ("before_after", "On KPB3 can the mains cable be routed before the power connector is fitted?", {"yes": True}),
    ("before_after", "What does Close inner cover on FKL6 wait for directly?",
     {"all": ["Fit torsion spring", "Mount release button", "Fit steam filter"], "none": ["Opening test"]}),
    ("before_after", "Which operations on FKL6 must be done before the steam filter goes in?",
     {"all": ["Press in silicone seal"],
      "none": ["Insert hinge pin", "Fit torsion spring", "Mount release button", "Close inner cover", "Opening test"]}),
    ("before_after", "what comes straight after inserting the hinge pin on FKL6?",
     {"all": ["Fit torsion spring"], "none": ["Press in silicone seal", "Mount release button", "Fit steam filter"]}),
    ("before_after", "On TKB8, what has to happen before the thermal fuse gets soldered?",
     {"all": ["Fit power connector"], "none": ["Fit base cover", "Continuity test"]}),
    # times
    ("times", "How long does crimping the cable leads take on KPB3?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "What is the total assembly time of KPB3?", {"pattern": r"\b440\b"}),
    ("times", "How long is step 7 on KPB3?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "How much time goes into pressing the seal into the FKL6 lid?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "Total time for the flip-top kettle lid FKL6, all steps added up?", {"pattern": r"\b430\b"}),
    ("times", "Step 7 of FKL6 - how many seconds is that?", {"pattern": r"\b120\b"}),
    ("times", "How long does the opening test on FKL6 take?", {"pattern": r"\b60\b|\b1 min"}),
    # counts
    ("counts", "How many steps are in the KPB3 routing?", {"pattern": r"\b7\b"}),
    ("counts", "How many operations does FKL6 have?", {"pattern": r"\b8\b"}),
    ("counts", "number of steps for TKB8?", {"pattern": r"\b5\b"}),
    ("counts", "How many self-tapping screws go into the KPB3 bottom cover?", {"pattern": r"\b4\b"}),
    ("counts", "How many different tools does TKB8 use?", {"pattern": r"\b5\b"}),
    ("counts", "How many distinct part numbers are on FKL6?", {"pattern": r"\b10\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?", {"all": ALL3}),
    ("products_using", "Which products need the base fixture?", {"all": ["KPB3", "TKB8"], "none": ["FKL6"]}),
    ("products_using", "Where is the power connector p5141 used?", {"all": ["KPB3", "TKB8"], "none": ["FKL6"]}),
    ("products_using", "Which products take the self-tapping screws p5146?", {"all": ALL3}),
    ("products_using", "Which product is the spring hook used on?", {"all": ["FKL6"], "none": ["KPB3", "TKB8"]}),
    ("products_using", "What products is the connector press used for?", {"all": ["KPB3", "TKB8"], "none": ["FKL6"]}),
    # loose_step
    ("loose_step", "On FKL6, which step is the one where the rubber seal ring gets pushed into the groove?",
     {"all": ["Press in silicone seal"]}),
    ("loose_step", "In KPB3, what's the step where the wires get crimped onto the connector?", {"all": ["Crimp cable leads"]}),
    ("loose_step", "Which KPB3 step is the high-voltage insulation check?", {"all": ["Hipot test"]}),
    ("loose_step", "On the travel base TKB8, which step is the bit where the fuse goes on with the iron?",
     {"all": ["Solder thermal fuse"]}),
    ("loose_step", "FKL6: which step clips the button into the top of the lid?", {"all": ["Mount release button"]}),
    ("loose_step", "Which step on KPB3 is where the feet get stuck on?", {"all": ["Stick rubber feet"]}),
    # part_ref
    ("part_ref", "What is p5144 for?", {"all": ["crimp terminal"]}),
    ("part_ref", "How many of p5147 go into KPB3?", {"pattern": r"\b4\b"}),
    ("part_ref", "What's part p5157?", {"all": ["steam filter"]}),
    ("part_ref", "Which step uses part p5149?", {"all": ["Solder thermal fuse"]}),
    ("part_ref", "how many p5146 screws does FKL6 need", {"pattern": r"\b2\b"}),
    # refuse
    ("refuse", "What torque are the bottom cover screws on KPB3 tightened to?", {"refuse": True}),
    ("refuse", "What test voltage does the hipot test on KPB3 use?", {"refuse": True}),
    ("refuse", "Who supplies the silicone seal for FKL6?", {"refuse": True}),
    ("refuse", "How long does soldering the thermal fuse take on TKB8?", {"refuse": True}),
    ("refuse", "What is the total assembly time of TKB8?", {"refuse": True}),
    ("refuse", "What cycle time is the FKL6 line targeted at?", {"refuse": True}),
    ("refuse", "How many kettle lids do we produce per shift?", {"refuse": True}),
    ("refuse", "What colour is the release button on FKL6?", {"refuse": True}),
]

if __name__ == "__main__":
    out = Path(__file__).resolve().parent / "questions.jsonl"
    with out.open("w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
