"""Write questions.jsonl of the blind525 held-out set (run from this folder).

Expectations follow the committed documents and `kb show` (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids):
    """A pattern that every product ID appears as a whole word, in any order, across lines."""
    return "".join(rf"(?=[\s\S]*\b{i}\b)" for i in ids)


SWH21_TOOLS = ["hub fixture", "arbor press", "sleeve mandrel", "snap fixture", "torque driver", "spin test rig"]
SBP7_TOOLS = ["pedal nest", "arbor press", "spring hook", "assembly pliers", "torque driver", "cover press",
              "label applicator", "brake test rig"]
SSH9_TOOLS = ["hub fixture", "arbor press", "sleeve mandrel", "torque driver", "swivel gauge"]
FBP2_TOOLS = ["pedal nest", "arbor press", "spring hook", "circlip pliers", "glue dispenser", "label applicator",
              "brake test rig"]

Q = [
    # first_last
    ("first_last", "What's the very first thing that gets done on the SWH21 hub?", {"all": ["Clamp hub shell"]}),
    ("first_last", "how does the SBP7 routing finish, what's the last op", {"all": ["Function test"]}),
    ("first_last", "Which operation starts off the swivel hub SSH9?", {"all": ["Clamp swivel housing"]}),
    ("first_last", "Final step on FBP2?", {"all": ["Lock test"]}),
    ("first_last", "What do we wrap up the SWH21 wheel hub with?", {"all": ["Spin test"]}),
    ("first_last", "which op opens the FBP2 foot pedal sequence", {"all": ["Clamp pedal arm"]}),
    # product_tools
    ("product_tools", "Which tools do I need at the line to build SWH21?", {"all": SWH21_TOOLS}),
    ("product_tools", "List every tool the SBP7 brake pedal uses.", {"all": SBP7_TOOLS}),
    ("product_tools", "What tooling goes into the stroller swivel wheel hub?", {"all": SSH9_TOOLS}),
    ("product_tools", "Tools required for the foot brake pedal FBP2, all of them please", {"all": FBP2_TOOLS}),
    ("product_tools", "For costing the linked brake pedal station: what equipment does it need?", {"all": SBP7_TOOLS}),
    # product_parts
    ("product_parts", "Which part numbers go into one SWH21?",
     {"ids": ["p14100", "p14101", "p14102", "p14103", "p14104", "p14105", "p14106"]}),
    ("product_parts", "Parts list for the SBP7 pedal, please.",
     {"ids": ["p14107", "p14108", "p14109", "p14110", "p14111", "p14106", "p14112", "p14113"]}),
    ("product_parts", "What parts is the SSH9 swivel hub made of?",
     {"ids": ["p14114", "p14101", "p14115", "p14116", "p14106", "p14104"]}),
    ("product_parts", "bill of materials for FBP2",
     {"ids": ["p14117", "p14108", "p14109", "p14119", "p14118", "p14113"]}),
    # before_after
    ("before_after", "What has to be finished just before the hub cover gets screwed on in SWH21?",
     {"all": ["Fit brake ring", "Press dust caps"], "none": ["Spin test"]}),
    ("before_after", "On SWH21, once the axle sleeve is in, which steps still follow it, right to the end?",
     {"all": ["Press dust caps", "Screw hub cover", "Spin test"],
      "none": ["Fit brake ring", "Clamp hub shell", "Press bearings"]}),
    ("before_after", "SBP7: what needs to be done before we can attach the linkage rod?",
     {"all": ["Fit return spring", "Fit locking pawl"],
      "none": ["Clip pedal cover", "Apply warning label", "Function test"]}),
    ("before_after", "Does fitting the locking pawl on SBP7 have to wait for the pivot pin to go in?", {"yes": False}),
    ("before_after", "In SSH9, which steps have to wait, directly or further down the line, for the bearings to be pressed?",
     {"all": ["Insert swivel stem", "Mount caster fork", "Press dust cap", "Swivel check"],
      "none": ["Clamp swivel housing"]}),
    ("before_after", "What's the step immediately before the caster fork gets mounted on the SSH9?",
     {"all": ["Insert swivel stem"], "none": ["Press dust cap", "Swivel check"]}),
    ("before_after", "On FBP2, what comes right after the retaining clip is fitted?",
     {"all": ["Glue pedal pad"], "none": ["Apply warning label", "Lock test", "Wind torsion spring"]}),
    # times
    ("times", "How long does the spin test on SWH21 take?", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "Total assembly time for one SWH21 hub?", {"pattern": r"\b405\b|\b6\.75 ?min|\b6 min(utes)? (and )?45"}),
    ("times", "SBP7 op 50 - how many seconds is it?", {"pattern": r"\b50\b"}),
    ("times", "What's the total work content of the SBP7 pedal, in seconds?", {"pattern": r"\b245\b"}),
    ("times", "How long is step 4 on SSH9?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "Adding up all its steps, how much time does one SSH9 swivel hub take?",
     {"pattern": r"\b285\b|\b4\.75 ?min|\b4 min(utes)? (and )?45"}),
    ("times", "Bearing pressing on the SWH21 plus bearing pressing on the SSH9: how many seconds is that together?",
     {"pattern": r"\b95\b"}),
    # counts
    ("counts", "How many steps are in the SBP7 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does the FBP2 pedal need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many self-tapping screws go into one SWH21", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "Counting every single piece (both bearings, both screws and so on), how many parts go into one SSH9?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Number of distinct tools on the drum wheel hub SWH21?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "If we build one each of SWH21, SBP7 and SSH9, how many self-tapping screws is that in total?",
     {"pattern": r"\b8\b|\beight\b"}),
    # products_using
    ("products_using", "Which products use the arbor press?", {"pattern": products("SWH21", "SBP7", "SSH9", "FBP2")}),
    ("products_using", "Where do we need a torque driver - which products?",
     {"pattern": products("SWH21", "SBP7", "SSH9"), "none": ["FBP2"]}),
    ("products_using", "Which assemblies is the spring hook used on?",
     {"pattern": products("SBP7", "FBP2"), "none": ["SWH21", "SSH9"]}),
    ("products_using", "Which products take part p14106?",
     {"pattern": products("SWH21", "SBP7", "SSH9"), "none": ["FBP2"]}),
    ("products_using", "What products are the sealed ball bearings fitted in?",
     {"pattern": products("SWH21", "SSH9"), "none": ["SBP7", "FBP2"]}),
    ("products_using", "The warning label - which of our products carry it?",
     {"pattern": products("SBP7", "FBP2"), "none": ["SWH21", "SSH9"]}),
    # loose_step
    ("loose_step", "What tool do they use on SWH21 where the brake ring gets snapped onto the flange?",
     {"all": ["snap fixture"]}),
    ("loose_step", "In SBP7, the bit where the rubber cover is clipped on: which op is that and how long does it take?",
     {"all": ["Clip pedal cover"], "pattern": r"\b20\b"}),
    ("loose_step", "For the FBP2 pedal, what is used when the anti-slip pad gets glued on?", {"all": ["glue dispenser"]}),
    ("loose_step", "On the SSH9, how long does it take to push the stem through the bearings?", {"pattern": r"\b40\b"}),
    ("loose_step", "Which FBP2 step is the one where the clip snaps into the groove on the pin?",
     {"all": ["Fit retaining clip"]}),
    ("loose_step", "SBP7: which part goes in where the pawl is set into its slot?", {"ids": ["p14110"]}),
    # part_ref
    ("part_ref", "What is p14103?", {"all": ["brake ring"]}),
    ("part_ref", "How many of p14106 go into an SWH21?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "what's part p14119 and which product is it in", {"all": ["retaining clip", "FBP2"]}),
    ("part_ref", "How many p14101 does one SSH9 need?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p14115 - which step fits it?", {"all": ["Insert swivel stem"]}),
    # refuse
    ("refuse", "What torque are the hub cover screws on SWH21 tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the sealed ball bearings?", {"refuse": True}),
    ("refuse", "What does the SBP7 pedal body cost per piece?", {"refuse": True}),
    ("refuse", "How many minutes does it take to build one FBP2?", {"refuse": True}),
    ("refuse", "What colour is the rubber pedal cover on the SBP7?", {"refuse": True}),
    ("refuse", "Which grease goes into the SSH9 bearing bore?", {"refuse": True}),
    ("refuse", "How many SWH21 hubs do we make per shift?", {"refuse": True}),
    ("refuse", "What does the caster fork weigh?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
