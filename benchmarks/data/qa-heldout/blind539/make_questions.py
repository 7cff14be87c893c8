"""Write questions.jsonl of the blind539 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` reads them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids: str) -> str:
    """A pattern that every product ID appears as a whole word (any order, across lines)."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


SLL7_TOOLS = ["lock fixture", "coil press", "plunger guide", "latch gauge", "ESD tweezers", "soldering iron",
              "torque driver", "multimeter"]
HLL3_TOOLS = ["latch fixture", "arbor press", "spring hook", "lever gauge", "ESD tweezers", "torque driver",
              "multimeter"]
SBA4_TOOLS = ["adapter nest", "arbor press", "deburring tool", "adhesive dispenser", "curing oven", "torque driver",
              "go/no-go gauge", "precision balance"]
MTA6_TOOLS = ["plate fixture", "hand reamer", "air gun", "adhesive dispenser", "torque driver", "go/no-go gauge",
              "precision balance"]

Q = [
    # first_last (6)
    ("first_last", "Which operation opens the assembly sequence of the solenoid lid lock SLL7?",
     {"all": ["Clamp lock housing"]}),
    ("first_last", "What is the final operation performed on HLL3?", {"all": ["Latch check"]}),
    ("first_last", "Please state the first step of the SBA4 routing.", {"all": ["Load adapter body"]}),
    ("first_last", "With which operation is the microtube adapter MTA6 completed?", {"all": ["Weigh adapter"]}),
    ("first_last", "What does the SLL7 work instruction end with?", {"all": ["Function test"]}),
    ("first_last", "With what operation does assembly of the dual-hook lid latch begin?", {"all": ["Clamp latch frame"]}),
    # product_tools (5)
    ("product_tools", "List every tool required to build SLL7.", {"all": SLL7_TOOLS}),
    ("product_tools", "Which tools does the HLL3 latch assembly call for?", {"all": HLL3_TOOLS}),
    ("product_tools", "What equipment is needed across the whole SBA4 routing?", {"all": SBA4_TOOLS}),
    ("product_tools", "Identify the tools used in assembling the microtube adapter.", {"all": MTA6_TOOLS}),
    ("product_tools", "Is a soldering iron among the tools for HLL3?", {"yes": False}),
    # product_parts (4)
    ("product_parts", "Which part numbers make up the solenoid lid lock SLL7?",
     {"ids": ["p14320", "p14321", "p14322", "p14323", "p14324", "p14325", "p14326", "p14327"]}),
    ("product_parts", "Give me the complete parts list for HLL3.",
     {"ids": ["p14320", "p14326", "p14328", "p14329", "p14330", "p14331", "p14332", "p14333"]}),
    ("product_parts", "What parts are consumed in the SBA4 routing?",
     {"ids": ["p14334", "p14335", "p14336", "p14337", "p14338"]}),
    ("product_parts", "Which components go into MTA6?", {"ids": ["p14336", "p14337", "p14338", "p14339"]}),
    # before_after (7)
    ("before_after", "In SLL7, which operations have to be finished immediately before the coil leads are soldered?",
     {"all": ["Fit plunger", "Install microswitch"], "none": ["Screw lock cover", "Function test"]}),
    ("before_after", "What comes directly after Press pivot pin on HLL3?",
     {"all": ["Mount latch hooks", "Fit release lever"], "none": ["Clamp latch frame", "Latch check"]}),
    ("before_after", "Everything that must be completed, directly or indirectly, before the lifting bail is screwed on in SBA4?",
     {"all": ["Load adapter body", "Press tube sleeves", "Deburr sleeve rims", "Bond cushion pad", "Cure adhesive"],
      "none": ["Tube fit check", "Balance weighing"]}),
    ("before_after", "Does the SBA4 routing require the cushion bond to be cured before the tube fit check?",
     {"yes": True}),
    ("before_after", "In MTA6, which step follows bonding the cushion pads?",
     {"all": ["Screw lifting bail"], "none": ["Bore gauge check", "Blow out chips"]}),
    ("before_after", "Is mounting the latch bolt a prerequisite for fitting the plunger in SLL7?", {"yes": False}),
    ("before_after", "Which operations, including indirect prerequisites, have to be done before the cover plate is fastened on HLL3?",
     {"all": ["Clamp latch frame", "Press pivot pin", "Mount latch hooks", "Hook torsion springs", "Fit release lever",
              "Install microswitch"], "none": ["Latch check"]}),
    # times (7)
    ("times", "How long does step 6 of SLL7 take?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "What is the standard time for the curing operation on SBA4?", {"pattern": r"\b300\b|\b5 min"}),
    ("times", "What is the total assembly time for MTA6?", {"pattern": r"\b505\b"}),
    ("times", "State the time allowed for reaming the tube bores on the microtube adapter.",
     {"pattern": r"\b180\b|\b3 min"}),
    ("times", "Summed over all operations, how long does one SLL7 take to assemble?", {"pattern": r"\b435\b"}),
    ("times", "Is the function test on SLL7 specified at 90 seconds?", {"yes": True}),
    ("times", "How much time is allotted to op 20 of SBA4?", {"pattern": r"\b60\b|\b1 min"}),
    # counts (6)
    ("counts", "How many operations does the SLL7 work instruction contain?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Number of steps in the microtube adapter process?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct tools are used on HLL3?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different part numbers are listed for SBA4?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "Count the different tools that the SBA4 routing needs.", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Does the HLL3 instruction consist of eight operations?", {"yes": True}),
    # products_using (6)
    ("products_using", "Which products use the torque driver?",
     {"pattern": products("SLL7", "HLL3", "SBA4", "MTA6")}),
    ("products_using", "On which products is the arbor press employed?",
     {"pattern": products("HLL3", "SBA4"), "none": ["SLL7", "MTA6"]}),
    ("products_using", "Which assemblies contain part p14326?",
     {"pattern": products("SLL7", "HLL3"), "none": ["SBA4", "MTA6"]}),
    ("products_using", "Where is the go/no-go gauge needed?",
     {"pattern": products("SBA4", "MTA6"), "none": ["SLL7", "HLL3"]}),
    ("products_using", "Which products call for the M4 screws p14338?",
     {"pattern": products("SBA4", "MTA6"), "none": ["SLL7", "HLL3"]}),
    ("products_using", "Which products are assembled using a multimeter?",
     {"pattern": products("SLL7", "HLL3"), "none": ["SBA4", "MTA6"]}),
    # loose_step (6)
    ("loose_step", "What tool is used on SLL7 when the wires get soldered onto the terminal strip?",
     {"all": ["soldering iron"]}),
    ("loose_step", "For HLL3, which operation covers putting the springs behind the hooks?",
     {"all": ["Hook torsion springs"]}),
    ("loose_step", "How long does the bit where the cushion gets glued on take on SBA4?", {"pattern": r"\b75\b"}),
    ("loose_step", "On the microtube adapter, which step gets the swarf out of the holes?", {"all": ["Blow out chips"]}),
    ("loose_step", "In HLL3, what part is fitted at the step where the lever goes in?", {"ids": ["p14332"]}),
    ("loose_step", "What is used on SBA4 to check that the tubes fit?", {"all": ["go/no-go gauge"]}),
    # part_ref (5)
    ("part_ref", "What is part p14335 used for?", {"all": ["tube sleeve"]}),
    ("part_ref", "How many of p14320 does SLL7 need?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "What quantity of p14331 goes into HLL3?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which step of MTA6 consumes p14336?", {"all": ["Bond cushion pads"]}),
    ("part_ref", "What is p14339?", {"all": ["adapter plate"]}),
    # refuse (8)
    ("refuse", "What is the total assembly time of HLL3?", {"refuse": True}),
    ("refuse", "To what torque are the M3 screws on SLL7 tightened?", {"refuse": True}),
    ("refuse", "What coil resistance does the SLL7 solenoid have?", {"refuse": True}),
    ("refuse", "Which supplier provides the lifting bail?", {"refuse": True}),
    ("refuse", "How many operators staff the SBA4 line?", {"refuse": True}),
    ("refuse", "What is the last step of product LLK2?", {"refuse": True}),
    ("refuse", "At what temperature does the SBA4 curing oven run?", {"refuse": True}),
    ("refuse", "What maximum rotor speed is the microtube adapter rated for?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
