"""Write questions.jsonl of the blind184 held-out set (run from this folder). Expectations follow docs/."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*yes, no=()):
    e = {"pattern": "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in yes)}
    if no:
        e["none"] = list(no)
    return e


CRH3_TOOLS = ["solvent dispenser", "arbor press", "cone gauge", "pin press", "circlip pliers", "torque driver",
              "balancing machine"]
CLK5_TOOLS = ["assembly fixture", "arbor press", "torque driver", "soldering iron", "link pliers", "multimeter"]
CIS9_TOOLS = ["switch nest", "pin press", "spring hook", "feeler gauge", "torque driver", "multimeter"]
CRH3_PARTS = ["p6560", "p6561", "p6562", "p6563", "p6564", "p6565", "p6566"]
CLK5_PARTS = ["p6570", "p6571", "p6572", "p6573", "p6574", "p6575", "p6576", "p6577", "p6578", "p6565"]
CIS9_PARTS = ["p6580", "p6581", "p6582", "p6583", "p6584", "p6585", "p6586", "p6578"]

Q = [
    # first_last
    ("first_last", "What's the opening op on the rotor hub CRH3?", {"all": ["Clean hub bore"]}),
    ("first_last", "Last thing we do on CRH3 before it leaves the cell?", {"all": ["Balance check"]}),
    ("first_last", "which operation starts the CLK5 lid lock build", {"all": ["Mount lock housing"]}),
    ("first_last", "How does the CLK5 routing end, what's the final op?", {"all": ["Function test"]}),
    ("first_last", "First step for the imbalance switch CIS9?", {"all": ["Place switch base"]}),
    ("first_last", "What closes out the CIS9 sequence?", {"all": ["Continuity test"]}),
    # product_tools
    ("product_tools", "List every tool needed to build CRH3.", {"all": CRH3_TOOLS}),
    ("product_tools", "Which tools does the CLK5 station need?", {"all": CLK5_TOOLS}),
    ("product_tools", "what tooling do I have to set up for CIS9", {"all": CIS9_TOOLS}),
    ("product_tools", "All the equipment that goes into the rotor hub, start to finish?", {"all": CRH3_TOOLS}),
    ("product_tools", "Tool list for the centrifuge lid lock please", {"all": CLK5_TOOLS}),
    # product_parts
    ("product_parts", "Give me the full bill of parts for CRH3.", {"ids": CRH3_PARTS}),
    ("product_parts", "What parts go into the lid lock CLK5?", {"ids": CLK5_PARTS}),
    ("product_parts", "Which components does CIS9 consume?", {"ids": CIS9_PARTS}),
    ("product_parts", "part numbers on the imbalance switch, all of them", {"ids": CIS9_PARTS}),
    # before_after
    ("before_after", "On CRH3, what has to be done directly before Fasten hub cap?",
     {"all": ["Fit taper cone", "Mount retaining ring"], "none": ["Balance check", "Clean hub bore"]}),
    ("before_after", "Does inserting the trunnion pins on CRH3 depend on the drive bushing being pressed first?",
     {"yes": False}),
    ("before_after", "Which CRH3 ops can run in parallel with inserting the trunnion pins?",
     {"all": ["Press drive bushing", "Fit taper cone"], "none": ["Balance check", "Fasten hub cap"]}),
    ("before_after", "What comes right after Solder solenoid leads on CLK5?",
     {"all": ["Couple plunger link"], "none": ["Attach lid sensor", "Function test"]}),
    ("before_after", "Everything that must be finished before the plunger link can be coupled on CLK5?",
     {"all": ["Mount lock housing", "Press bolt bushing", "Insert latch bolt", "Fasten solenoid",
              "Solder solenoid leads"], "none": ["Attach lid sensor", "Function test"]}),
    ("before_after", "On CIS9, which op is just before Adjust trip gap?",
     {"all": ["Set trip spring"], "none": ["Fit switch cover"]}),
    ("before_after", "once the cover is on the CIS9 switch, what's left to do?",
     {"all": ["Continuity test"], "none": ["Adjust trip gap", "Set trip spring"]}),
    # times
    ("times", "Cycle time for step 4 on CRH3?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "How long does the balance check take on the rotor hub?", {"pattern": r"\b180\b|\b3 min"}),
    ("times", "Total work content for CRH3?", {"pattern": r"\b545\b"}),
    ("times", "What's the bottleneck op on CRH3?", {"all": ["Balance check"]}),
    ("times", "total work content on the imbalance switch, in seconds", {"pattern": r"\b230\b"}),
    ("times", "How long is the bit on CIS9 where the gap gets set with the feeler gauge?", {"pattern": r"\b65\b"}),
    ("times", "Which CIS9 operation has the longest cycle time?", {"all": ["Adjust trip gap"]}),
    # counts
    ("counts", "How many steps in the CLK5 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "number of operations on CRH3?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools are used on CIS9?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct tools does the rotor hub need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many trunnion pins go into one CRH3?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many M4 socket screws does the lid lock take?", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?", prods("CRH3", "CLK5", "CIS9")),
    ("products_using", "which products need the arbor press?", prods("CRH3", "CLK5", no=["CIS9"])),
    ("products_using", "Which builds use a pin press?", prods("CRH3", "CIS9", no=["CLK5"])),
    ("products_using", "What products need a multimeter at some point?", prods("CLK5", "CIS9", no=["CRH3"])),
    ("products_using", "Which products take the M4 socket screws?", prods("CRH3", "CLK5", no=["CIS9"])),
    ("products_using", "Where are the M2.5 screws used, which assemblies?", prods("CLK5", "CIS9", no=["CRH3"])),
    # loose_step
    ("loose_step", "On CRH3, which op is the one where the bushing gets pressed in?", {"all": ["Press drive bushing"]}),
    ("loose_step", "Which CRH3 step is the one where the circlip gets snapped in?", {"all": ["Mount retaining ring"]}),
    ("loose_step", "In the lid lock, what tool is used where the leads get soldered?", {"all": ["soldering iron"]}),
    ("loose_step", "CLK5: what parts go in where the sensor is screwed onto the housing?", {"ids": ["p6577", "p6578"]}),
    ("loose_step", "On the imbalance switch, what tool do we use to hook the spring in?", {"all": ["spring hook"]}),
    ("loose_step", "For CIS9, how long is the step where the lever goes onto its pin?", {"pattern": r"\b40\b"}),
    # part_ref
    ("part_ref", "What is p6563 for?", {"all": ["trunnion pin"]}),
    ("part_ref", "How many of p6565 go into CRH3?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "Which step on CLK5 uses p6576?", {"all": ["Couple plunger link"]}),
    ("part_ref", "what's p6585 on the imbalance switch", {"all": ["adjusting screw"]}),
    ("part_ref", "How many p6578 does CIS9 need?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "What torque should the hub cap screws on CRH3 be tightened to?", {"refuse": True}),
    ("refuse", "What does a CLK5 lid lock cost?", {"refuse": True}),
    ("refuse", "What's the takt time for the rotor hub line?", {"refuse": True}),
    ("refuse", "How long does the CLK5 function test take?", {"refuse": True}),
    ("refuse", "Who supplies the micro switch on CIS9?", {"refuse": True}),
    ("refuse", "What's the maximum residual imbalance allowed on CRH3?", {"refuse": True}),
    ("refuse", "Total work content of the lid lock CLK5?", {"refuse": True}),
    ("refuse", "How many rotor hubs can we build per shift?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q))
