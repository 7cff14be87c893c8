"""Write questions.jsonl of the blind297 held-out set (run from this folder). Expectations follow docs/ and
`kb show <ID> --json` (times in seconds as stored)."""

import json
from pathlib import Path

RCF2_TOOLS = ["caliper fixture", "seal pick", "piston press", "torque wrench", "pad spreader", "bleed kit", "pressure tester"]
QPC6_TOOLS = ["caliper fixture", "seal pick", "piston press", "O-ring pick", "torque wrench", "pad spreader", "bleed kit",
              "pressure tester"]
HLM5_TOOLS = ["lever fixture", "piston press", "spring hook", "circlip pliers", "pin press", "torx driver", "bleed kit",
              "lever test rig"]
RCF2_PARTS = ["p10300", "p10301", "p10302", "p10303", "p10304", "p10305", "p10306"]
QPC6_PARTS = ["p10307", "p10302", "p10308", "p10309", "p10310", "p10311", "p10303", "p10304", "p10312", "p10306"]
HLM5_PARTS = ["p10313", "p10314", "p10315", "p10316", "p10317", "p10318", "p10319", "p10306"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building the RCF2 caliper?", {"all": ["Clamp caliper body"]}),
    ("first_last", "Which operation finishes off RCF2?", {"all": ["Pressure test"]}),
    ("first_last", "On the four-piston caliper QPC6, where does assembly start?", {"all": ["Load outboard half"]}),
    ("first_last", "last op on qpc6?", {"all": ["Leak test"]}),
    ("first_last", "How does the HLM5 lever assembly begin?", {"all": ["Mount lever body"]}),
    ("first_last", "What is the final step before an HLM5 lever is done?", {"all": ["Lever feel check"]}),
    # product_tools
    ("product_tools", "Which tools do I need at the station to build RCF2?", {"all": RCF2_TOOLS}),
    ("product_tools", "List every tool used across the QPC6 routing.", {"all": QPC6_TOOLS}),
    ("product_tools", "What equipment does the HLM5 brake lever assembly call for?", {"all": HLM5_TOOLS}),
    ("product_tools", "What tool is used at op 40 of QPC6?", {"all": ["O-ring pick"]}),
    ("product_tools", "For step 6 on the HLM5 lever, which tool do I pick up?", {"all": ["torx driver"]}),
    # product_parts
    ("product_parts", "Give me the full parts list for RCF2.", {"ids": RCF2_PARTS}),
    ("product_parts", "Which parts go into the QPC6 caliper?", {"ids": QPC6_PARTS}),
    ("product_parts", "What components make up an HLM5 lever?", {"ids": HLM5_PARTS}),
    ("product_parts", "Which parts are fitted when the QPC6 caliper halves are joined?", {"ids": ["p10310", "p10311"]}),
    # before_after
    ("before_after", "On RCF2, what has to be finished right before the fill and bleed can start?",
     {"all": ["Install bleed screw", "Insert brake pads"], "none": ["Pressure test"]}),
    ("before_after", "What comes straight after fitting the piston seals on RCF2?",
     {"all": ["Press pistons"], "none": ["Install bleed screw", "Pressure test"]}),
    ("before_after", "Before the pads can go into RCF2, which steps must all be done?",
     {"all": ["Clamp caliper body", "Fit piston seals", "Press pistons"], "none": ["Install bleed screw", "Pressure test"]}),
    ("before_after", "Which operations feed directly into joining the caliper halves on QPC6?",
     {"all": ["Insert pistons", "Fit crossover O-ring"], "none": ["Install bleed screw", "Leak test"]}),
    ("before_after", "Once the crossover O-ring is on in QPC6, what's the next operation?",
     {"all": ["Join caliper halves"], "none": ["Leak test", "Install bleed screw"]}),
    ("before_after", "On the HLM5 lever, what is the very next step after the circlip is installed?",
     {"all": ["Attach lever blade"], "none": ["Lever feel check"]}),
    ("before_after", "HLM5: which step has to happen just before the return spring is fitted?",
     {"all": ["Insert master piston"], "none": ["Install circlip", "Lever feel check"]}),
    # times
    ("times", "How long does the fill and bleed take on RCF2?", {"pattern": r"\b150\b|2\.5 min"}),
    ("times", "What's the time for op 50 on QPC6?", {"pattern": r"\b95\b"}),
    ("times", "How much time is allowed for pressing the pistons into RCF2?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "Total assembly time for one QPC6 caliper?", {"pattern": r"\b665\b"}),
    ("times", "Add up all the RCF2 step times - what do you get?", {"pattern": r"\b435\b"}),
    ("times", "How long is the leak test at the end of the QPC6 line?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "Step 2 of RCF2 takes how long?", {"pattern": r"\b45\b"}),
    # counts
    ("counts", "How many operations are in the QPC6 routing?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "How many steps does it take to assemble an HLM5?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does RCF2 use?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many bridge bolts go into one QPC6?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "Count the distinct parts on the HLM5 lever for me.", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many brake pads does an RCF2 caliper get?", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "Which products need the piston press?", {"all": ["RCF2", "QPC6", "HLM5"]}),
    ("products_using", "Where is the bleed kit used?", {"all": ["RCF2", "QPC6", "HLM5"]}),
    ("products_using", "Which of our products use a torque wrench?", {"all": ["RCF2", "QPC6"], "none": ["HLM5"]}),
    ("products_using", "Is the seal pick used on more than one product? Which ones?", {"all": ["RCF2", "QPC6"], "none": ["HLM5"]}),
    ("products_using", "What products is the mineral oil fill p10306 used in?", {"all": ["RCF2", "QPC6", "HLM5"]}),
    ("products_using", "Which products take the brake pads p10304?", {"all": ["RCF2", "QPC6"], "none": ["HLM5"]}),
    # loose_step
    ("loose_step", "On RCF2, which step is the one where the rubber seals get rolled into the bores?",
     {"all": ["Fit piston seals"]}),
    ("loose_step", "QPC6 - the bit where the two halves get bolted together, what's it called and what tool?",
     {"all": ["Join caliper halves", "torque wrench"]}),
    ("loose_step", "In the HLM5 instruction, which step is it where the pivot pin gets pressed through?",
     {"all": ["Attach lever blade"]}),
    ("loose_step", "Which HLM5 operation puts in the little retaining ring that holds the piston?",
     {"all": ["Install circlip"]}),
    ("loose_step", "On QPC6, when does the pad retaining pin go in - which step?", {"all": ["Insert brake pads"]}),
    ("loose_step", "What tool is used for the leak check at the end of RCF2?", {"all": ["pressure tester"]}),
    # part_ref
    ("part_ref", "What is p10311?", {"all": ["bridge bolt"]}),
    ("part_ref", "How many of part p10302 does one QPC6 need?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "what's p10316 for", {"all": ["circlip"]}),
    ("part_ref", "Which product and step use p10305?", {"all": ["RCF2", "Insert brake pads"]}),
    ("part_ref", "What is part p10309 called?", {"all": ["crossover O-ring"]}),
    # refuse
    ("refuse", "What torque should the QPC6 bridge bolts be tightened to?", {"refuse": True}),
    ("refuse", "How long does the lever feel check on HLM5 take?", {"refuse": True}),
    ("refuse", "Which brand of mineral oil do we fill the calipers with?", {"refuse": True}),
    ("refuse", "What test pressure is used for the RCF2 pressure test, in bar?", {"refuse": True}),
    ("refuse", "Who supplies the ceramic pistons for RCF2?", {"refuse": True}),
    ("refuse", "How many operators staff the QPC6 line?", {"refuse": True}),
    ("refuse", "What does an HLM5 lever cost to build?", {"refuse": True}),
    ("refuse", "What's the total assembly time of the HLM5 lever?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(Path(__file__).resolve().parent / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
