"""Write questions.jsonl of the blind703 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` reads them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*want: str, not_: tuple[str, ...] = ()) -> dict:
    """Every product in `want` named as a whole word; those in `not_` not named."""
    look = "".join(rf"(?=[\s\S]*\b{p}\b)" for p in want)
    e: dict = {"pattern": look}
    if not_:
        e["none"] = list(not_)
    return e


HDL4_TOOLS = ["latch fixture", "pawl pliers", "spring hook", "arbor press", "grease gun", "rivet gun",
              "torque wrench", "latch test rig"]
RSA8_TOOLS = ["welding jig", "arbor press", "rod guide", "spring hook", "torque wrench", "pin pliers", "pull tester"]
TSL5_TOOLS = ["latch fixture", "pawl pliers", "spring hook", "grease gun", "rivet gun", "latch test rig"]
RAB2_TOOLS = ["welding jig", "MIG welder", "arbor press", "torque wrench", "zinc spray gun"]

Q = [
    # first_last
    ("first_last", "Which operation opens the HDL4 routing?", {"all": ["Clamp latch housing"]}),
    ("first_last", "What is the final operation carried out on the ramp spring anchor RSA8?", {"all": ["Pull test"]}),
    ("first_last", "On TSL5, what gets done first?", {"all": ["Mount latch body"]}),
    ("first_last", "Which step concludes the RAB2 routing?", {"all": ["Zinc spray weld seam"]}),
    ("first_last", "What's the last thing done when building the horse trailer door latch HDL4?", {"all": ["Function test"]}),
    ("first_last", "Please state the first operation for anchor block RAB2.", {"all": ["Load anchor block"]}),
    # product_tools
    ("product_tools", "List every tool required to assemble HDL4.", {"all": HDL4_TOOLS}),
    ("product_tools", "Which tools does the RSA8 process call for?", {"all": RSA8_TOOLS}),
    ("product_tools", "What tooling must be at the station to build the slam latch TSL5?", {"all": TSL5_TOOLS}),
    ("product_tools", "Give me the complete tool list for RAB2.", {"all": RAB2_TOOLS}),
    ("product_tools", "Does the RAB2 routing require a rivet gun?", {"yes": False}),
    # product_parts
    ("product_parts", "Which part numbers go into HDL4?",
     {"ids": ["p17060", "p17061", "p17062", "p17063", "p17064", "p17065", "p17066", "p17067", "p17068"]}),
    ("product_parts", "Provide the full bill of materials for the ramp spring anchor RSA8.",
     {"ids": ["p17070", "p17071", "p17072", "p17073", "p17074", "p17075", "p17068"]}),
    ("product_parts", "What parts are consumed in assembling TSL5?",
     {"ids": ["p17076", "p17077", "p17062", "p17064", "p17065", "p17066"]}),
    ("product_parts", "List all parts for RAB2 with their part numbers.",
     {"ids": ["p17078", "p17079", "p17071", "p17068", "p17069"]}),
    # before_after
    ("before_after", "In HDL4, which step directly follows fitting the pawl spring?",
     {"all": ["Press pivot pin"], "none": ["Grease cam track"]}),
    ("before_after", "Which steps immediately precede Rivet cover plate in HDL4?",
     {"all": ["Press pivot pin", "Grease cam track"], "none": ["Fit handle", "Function test"]}),
    ("before_after", "For RSA8, which operations have to be finished directly before the rod clamp is bolted?",
     {"all": ["Press bushings", "Hook ramp spring"], "none": ["Fit split pin", "Pull test"]}),
    ("before_after", "Is greasing the cam track on HDL4 required to come before inserting the pawl?", {"yes": False}),
    ("before_after", "On RSA8, must the tension rod be inserted before the split pin is fitted?", {"yes": True}),
    ("before_after", "What comes right after Weld spring seat in RAB2?",
     {"all": ["Press bushings"], "none": ["Load anchor block", "Zinc spray"]}),
    ("before_after", "In TSL5, what step comes immediately before the housing is closed?",
     {"all": ["Grease catch"], "none": ["Cycle test"]}),
    # times
    ("times", "How long does the Press pivot pin step take on HDL4?", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "What is the total assembly time for HDL4?", {"pattern": r"\b455\b"}),
    ("times", "How much time is allowed for step 5 of RSA8?", {"pattern": r"\b70\b"}),
    ("times", "What's the sum of all step times for RSA8?", {"pattern": r"\b330\b|\b5\.5\s*min"}),
    ("times", "For RAB2, how long does welding the spring seat take?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "What is the overall work content of RAB2 in seconds?", {"pattern": r"\b345\b"}),
    ("times", "Is the RSA8 pull test allotted 90 seconds?", {"yes": True}),
    # counts
    ("counts", "How many steps does the HDL4 routing have?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many separate operations make up TSL5?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many stainless rivets are set on HDL4?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "Count the distinct tools used on RSA8.", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Does RAB2 call for six M8 bolts?", {"yes": False}),
    ("counts", "How many different parts are in the RAB2 bill of materials?", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using
    ("products_using", "Which products use the spring hook?", products("HDL4", "RSA8", "TSL5", not_=("RAB2",))),
    ("products_using", "Which products is part p17068 used in?", products("HDL4", "RSA8", "RAB2", not_=("TSL5",))),
    ("products_using", "Which assemblies are built with a welding jig?", products("RSA8", "RAB2", not_=("HDL4", "TSL5"))),
    ("products_using", "Name the products that need the latch test rig.", products("HDL4", "TSL5", not_=("RSA8", "RAB2"))),
    ("products_using", "Which products consume the nylon bushings p17071?", products("RSA8", "RAB2", not_=("HDL4", "TSL5"))),
    ("products_using", "On which products is the arbor press used?", products("HDL4", "RSA8", "RAB2", not_=("TSL5",))),
    # loose_step
    ("loose_step", "In HDL4, which operation is the one where the pin gets pressed through the pawl?",
     {"all": ["Press pivot pin"]}),
    ("loose_step", "On RSA8, what is the step called where the legs of the pin get bent over?", {"all": ["Fit split pin"]}),
    ("loose_step", "Which TSL5 operation is it where the latch is slammed onto a striker twenty times?",
     {"all": ["Cycle test"]}),
    ("loose_step", "In RAB2, what is the operation where the block gets fixed to the ramp frame, and which tool does it use?",
     {"all": ["Bolt to ramp frame", "torque wrench"]}),
    ("loose_step", "For HDL4, at which step is the handle put on, and how long does it take?",
     {"all": ["Fit handle"], "pattern": r"\b50\b"}),
    ("loose_step", "In RSA8, what number is the step where the spring is hooked over the rod?",
     {"all": ["Hook ramp spring"], "pattern": r"\b4\b"}),
    # part_ref
    ("part_ref", "What is p17073 used for?", {"all": ["ramp spring"]}),
    ("part_ref", "How many of part p17066 go into one HDL4?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Which step of TSL5 uses p17077?", {"all": ["Insert rotary catch"]}),
    ("part_ref", "What is part number p17069?", {"all": ["lock washer"]}),
    ("part_ref", "Quantity of p17071 needed per RSA8?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "What torque are the M8 bolts on the HDL4 handle tightened to?", {"refuse": True}),
    ("refuse", "How many seconds does the TSL5 cycle test take?", {"refuse": True}),
    ("refuse", "Who supplies the ramp springs for RSA8?", {"refuse": True}),
    ("refuse", "What test force is applied in the RSA8 pull test?", {"refuse": True}),
    ("refuse", "What is the total assembly time for TSL5?", {"refuse": True}),
    ("refuse", "Which welding wire is specified for the MIG welding on RAB2?", {"refuse": True}),
    ("refuse", "How many HDL4 latches are produced per shift?", {"refuse": True}),
    ("refuse", "What drying time does the cold zinc on RAB2 need before handling?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
