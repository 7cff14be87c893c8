"""Write questions.jsonl of the blind201 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

NZB4_TOOLS = ["assembly fixture", "press-in tool", "O-ring cone", "torque wrench", "filter pick", "leak test rig"]
BCL7_TOOLS = ["clamp fixture", "bushing press", "rubber mallet", "pad roller", "torque wrench", "hex key", "test mandrel"]
BSV3_TOOLS = ["valve fixture", "press-in tool", "O-ring cone", "torque wrench", "open-end spanner", "valve test bench"]
ILS5_TOOLS = ["bowl fixture", "screen pusher", "O-ring cone", "strap wrench", "hex key", "torque wrench", "leak test rig"]

NZB4_PARTS = [f"p{n}" for n in range(9140, 9148)]
BCL7_PARTS = [f"p{n}" for n in range(9150, 9159)]
BSV3_PARTS = ["p9160", "p9161", "p9162", "p9143", "p9163", "p9164", "p9165", "p9156", "p9166"]
ILS5_PARTS = ["p9170", "p9171", "p9143", "p9172", "p9173", "p9174"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building the nozzle body NZB4?", {"all": ["Mount nozzle body"]}),
    ("first_last", "Which operation closes out the boom clamp routing?", {"all": ["Function check"]}),
    ("first_last", "On BSV3, what do you start with?", {"all": ["Mount valve body"]}),
    ("first_last", "what's the final step when we assemble an inline strainer", {"all": ["Leak test"]}),
    ("first_last", "Last op on the section valve BSV3?", {"all": ["Switching test"]}),
    ("first_last", "Where does assembly of the boom clamp begin - which operation?", {"all": ["Place clamp bracket"]}),
    # product_tools
    ("product_tools", "Which tools do I need at the bench to put together a nozzle body NZB4?", {"all": NZB4_TOOLS}),
    ("product_tools", "List every tool used on BCL7.", {"all": BCL7_TOOLS}),
    ("product_tools", "What tooling has to be at the station for the boom section valve?", {"all": BSV3_TOOLS}),
    ("product_tools", "I'm setting up for ILS5 - which tools will the operator need, all of them please", {"all": ILS5_TOOLS}),
    ("product_tools", "Is there any step on the boom section valve that uses the leak test rig?", {"yes": False}),
    # product_parts
    ("product_parts", "Give me the full parts list for NZB4 with part numbers.", {"ids": NZB4_PARTS}),
    ("product_parts", "What parts go into the boom clamp?", {"ids": BCL7_PARTS}),
    ("product_parts", "Which components get fitted on the boom section valve BSV3? I need the part numbers for kitting.", {"ids": BSV3_PARTS}),
    ("product_parts", "part numbers needed to build one ILS5", {"ids": ILS5_PARTS}),
    # before_after
    ("before_after", "What has to be finished before the spray tip can be fitted on NZB4?",
     {"all": ["Screw valve cap", "Insert nozzle filter"], "none": ["Leak test"]}),
    ("before_after", "What comes directly after Press bushings on the boom clamp?",
     {"all": ["Insert pivot bolt"], "none": ["Mount wear pads"]}),
    ("before_after", "On BCL7, which operations does the lock nut tightening have to wait for?",
     {"all": ["Fit clamp jaw", "Mount wear pads"], "none": ["Fit clamp lever", "Function check"]}),
    ("before_after", "Can I insert the valve stem on BSV3 before the ball seats have been pressed in?", {"yes": False}),
    ("before_after", "Everything that must be done before the actuator goes on the boom section valve?",
     {"all": ["Mount valve body", "Insert control ball", "Press ball seats", "Fit stem seals", "Insert valve stem"],
      "none": ["Fit bypass fitting", "Switching test"]}),
    ("before_after", "After fitting the drain plug on the ILS5, what's next?",
     {"all": ["Mount hose tails"], "none": ["Insert filter screen", "Fit bowl O-ring"]}),
    ("before_after", "Does the leak test on the nozzle body depend on the O-rings having been fitted first?", {"yes": True}),
    # times
    ("times", "How long does the leak test on NZB4 take?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "What's the total assembly time for the boom clamp?", {"pattern": r"\b245\b|\b4 min\w* (and )?5 s"}),
    ("times", "time for op 50 on BCL7?", {"pattern": r"\b35\b"}),
    ("times", "How many seconds is step 6 of the boom section valve?", {"pattern": r"\b120\b"}),
    ("times", "How long is the bit where the stem gets pushed into the valve body on BSV3?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "Total work content of one BSV3, in seconds?", {"pattern": r"\b600\b"}),
    ("times", "How much time is allowed for screwing the valve cap down on the nozzle body?", {"pattern": r"\b60\b|\b1 min"}),
    # counts
    ("counts", "How many steps are in the NZB4 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many operations does the boom clamp have", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different part numbers go into the boom section valve?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "How many distinct tools are needed for NZB4?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Count of tools on the BCL7 clamp?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many steps does it take to build the inline strainer?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Which products use the torque wrench?", {"all": ["NZB4", "BCL7", "BSV3", "ILS5"]}),
    ("products_using", "Where is the O-ring cone used - which products?", {"all": ["NZB4", "BSV3", "ILS5"], "none": ["BCL7"]}),
    ("products_using", "Which of our assemblies need the press-in tool?", {"all": ["NZB4", "BSV3"], "none": ["BCL7", "ILS5"]}),
    ("products_using", "What products is part p9143 in?", {"all": ["NZB4", "BSV3", "ILS5"], "none": ["BCL7"]}),
    ("products_using", "Which products take the flat washers p9156?", {"all": ["BCL7", "BSV3"], "none": ["NZB4", "ILS5"]}),
    ("products_using", "If the leak test rig is down, which products are affected?", {"all": ["NZB4", "ILS5"], "none": ["BCL7", "BSV3"]}),
    # loose_step
    ("loose_step", "On NZB4, which step is the one where the little mesh filter gets dropped in?", {"all": ["Insert nozzle filter"]}),
    ("loose_step", "Which step on the boom clamp is where the rubber pads get stuck on, and what tool does it use?",
     {"all": ["Mount wear pads", "pad roller"]}),
    ("loose_step", "On BSV3, what's the step where the seals go onto the stem?", {"all": ["Fit stem seals"]}),
    ("loose_step", "The part of the strainer job where the mesh screen is pushed into the bowl - what step number is that?",
     {"pattern": r"\b2\b|\bsecond\b"}),
    ("loose_step", "Which tool is used when the bushings get pressed into the clamp bracket?", {"all": ["bushing press"]}),
    ("loose_step", "What parts go in at the step where the actuator is bolted onto the section valve?",
     {"ids": ["p9164", "p9165", "p9156"]}),
    # part_ref
    ("part_ref", "What is p9146 used for?", {"all": ["spray tip"]}),
    ("part_ref", "How many of part p9165 does one BSV3 need?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Which step fits part p9173?", {"all": ["Fit drain plug"]}),
    ("part_ref", "what is p9152", {"all": ["pivot bolt"]}),
    ("part_ref", "How many of the p9143 O-rings go into one nozzle body?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "How long does the leak test on the ILS5 strainer take?", {"refuse": True}),
    ("refuse", "What torque should the hose tails on the inline strainer be tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the flat-fan spray tips?", {"refuse": True}),
    ("refuse", "What material is the BSV3 valve body made of?", {"refuse": True}),
    ("refuse", "How many NZB4 nozzle bodies do we build per shift?", {"refuse": True}),
    ("refuse", "What's the assembly sequence for the pressure relief valve PRV9?", {"refuse": True}),
    ("refuse", "Which operator is qualified to run the switching test on the section valve?", {"refuse": True}),
    ("refuse", "What spray angle does the tip on the nozzle body give?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
