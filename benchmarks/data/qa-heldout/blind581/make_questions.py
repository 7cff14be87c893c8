"""Write questions.jsonl of the blind581 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Products are matched as whole words.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


MSH58_TOOLS = ["hub fixture", "hub press", "seal pick", "tweezers", "arm snap jig", "torque screwdriver",
               "spin test stand"]
BSH62_TOOLS = ["hub fixture", "hub press", "tweezers", "O-ring cone", "ultrasonic welder", "leak test rig",
               "laser marker"]
DHS37_TOOLS = ["bracket nest", "spring hook", "crimping pliers", "torque screwdriver", "pull tester"]
DDS24_TOOLS = ["hinge fixture", "pin press", "spring winder", "torque screwdriver", "hinge cycle tester"]

Q = [
    # first_last
    ("first_last", "What's the opening operation when we build the middle spray arm hub MSH58?",
     {"all": ["Load hub body"], "none": ["Spin test"]}),
    ("first_last", "Last thing done on BSH62 before it leaves the station?",
     {"all": ["Laser mark"], "none": ["Clamp hub housing"]}),
    ("first_last", "dhs37 - which op comes first?",
     {"all": ["Load spring bracket"], "none": ["Pull test"]}),
    ("first_last", "How does the DDS24 routing end, what's the final operation?",
     {"all": ["Cycle test"], "none": ["Clamp hinge arm"]}),
    ("first_last", "and the very last step on the MSH58 hub is?",
     {"all": ["Spin test"], "none": ["Load hub body"]}),
    ("first_last", "Where does assembly of the bottom spray arm hub start?",
     {"all": ["Clamp hub housing"], "none": ["Laser mark"]}),
    # product_tools
    ("product_tools", "Which tools do I need to have at the line to build MSH58?",
     {"all": MSH58_TOOLS, "none": ["pull tester", "O-ring cone"]}),
    ("product_tools", "List every tool used on BSH62.",
     {"all": BSH62_TOOLS, "none": ["seal pick", "spin test stand"]}),
    ("product_tools", "What tooling does the door hinge spring pack DHS37 call for?",
     {"all": DHS37_TOOLS, "none": ["spring winder", "pin press"]}),
    ("product_tools", "tools for the damped door hinge spring, all of them please",
     {"all": DDS24_TOOLS, "none": ["spring hook", "crimping pliers"]}),
    ("product_tools", "Is a spring winder needed anywhere in the DHS37 process?",
     {"yes": False}),
    # product_parts
    ("product_parts", "Give me the full parts list for MSH58 with part numbers.",
     {"ids": ["p15020", "p15021", "p15022", "p15023", "p15024", "p15025", "p15026"]}),
    ("product_parts", "What parts go into a BSH62?",
     {"ids": ["p15027", "p15021", "p15028", "p15029", "p15030"]}),
    ("product_parts", "I need the bill of materials for DHS37 - which part numbers?",
     {"ids": ["p15031", "p15032", "p15033", "p15034", "p15035"]}),
    ("product_parts", "Which components does one DDS24 hinge spring consume?",
     {"ids": ["p15036", "p15037", "p15038", "p15039", "p15035"]}),
    # before_after
    ("before_after", "On MSH58, list all the steps that have to be finished before the arm halves can be snapped on.",
     {"all": ["Load hub body", "Press bearing bush", "Fit lip seal", "Place thrust washer"],
      "none": ["Drive retaining screw", "Spin test"]}),
    ("before_after", "Which step directly follows fitting the lip seal on MSH58?",
     {"all": ["Snap arm halves"], "none": ["Drive retaining screw", "Spin test"]}),
    ("before_after", "BSH62: what has to be done before the O-ring goes on?",
     {"all": ["Insert check valve"], "none": ["Press bearing bush", "Weld spray arm"]}),
    ("before_after", "For BSH62, does the bearing bush have to be pressed in before the check valve is inserted?",
     {"yes": False}),
    ("before_after", "What comes right after hooking in the tension spring on DHS37?",
     {"all": ["Attach cable"], "none": ["Screw bracket", "Pull test"]}),
    ("before_after", "Before the bracket gets screwed to the frame on DHS37, which operations must all be complete?",
     {"all": ["Load spring bracket", "Hook tension spring", "Thread cable", "Attach cable to spring"],
      "none": ["Pull test"]}),
    ("before_after", "What's the next operation on DDS24 once the hinge pin is pressed?",
     {"all": ["Wind torsion spring"], "none": ["Insert damper", "Cycle test"]}),
    # times
    ("times", "How long does the spin test take on MSH58?",
     {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "total assembly time for one MSH58 hub?",
     {"pattern": r"\b285\b|\b4\.75\s*min|\b4\s*min\w*\s*(and\s*)?45"}),
    ("times", "What's the time allowed for step 3 of DHS37?",
     {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "Add up all the step times on the door hinge spring pack DHS37 for me.",
     {"pattern": r"\b252\b|\b4\.2\s*min|\b4\s*min\w*\s*(and\s*)?12"}),
    ("times", "How many minutes does DDS24 take overall?",
     {"pattern": r"\b510\b|\b8\.5\b"}),
    ("times", "How long is the screwing step on DDS24, the one with the four M4 screws?",
     {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "If I add the bearing bush pressing and the lip seal fitting on MSH58, how many seconds is that?",
     {"pattern": r"\b60\b|\b1\s*min|one minute"}),
    # counts
    ("counts", "How many steps are in the BSH62 instruction?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Number of operations to build a DDS24?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does DHS37 need?",
     {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "Counting quantities, how many pieces in total go into one MSH58?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many M4 screws does one DDS24 take",
     {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many separate tools are used across the MSH58 routing?",
     {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Which products use the torque screwdriver?",
     {"pattern": prods("MSH58", "DHS37", "DDS24"), "none": ["BSH62"]}),
    ("products_using", "Besides MSH58, where else is the hub press needed?",
     {"pattern": prods("BSH62"), "none": ["DHS37", "DDS24"]}),
    ("products_using", "Which products need part p15021?",
     {"pattern": prods("MSH58", "BSH62"), "none": ["DHS37", "DDS24"]}),
    ("products_using", "The M4 screws p15035 - which assemblies use them?",
     {"pattern": prods("DHS37", "DDS24"), "none": ["MSH58", "BSH62"]}),
    ("products_using", "Which of our products would share the hub fixture?",
     {"pattern": prods("MSH58", "BSH62"), "none": ["DHS37", "DDS24"]}),
    ("products_using", "What product is the spring hook used on?",
     {"pattern": prods("DHS37"), "none": ["MSH58", "BSH62", "DDS24"]}),
    # loose_step
    ("loose_step", "MSH58: which step is it where the little washer gets laid on the flange?",
     {"all": ["Place thrust washer"]}),
    ("loose_step", "On BSH62, what tool is used where the arm gets welded onto the hub?",
     {"all": ["ultrasonic welder"]}),
    ("loose_step", "DHS37, the bit where the cable end gets crimped - which step number is that?",
     {"all": ["Thread cable"], "pattern": r"\b3\b"}),
    ("loose_step", "DDS24: how long does it take to wind the spring onto the pin?",
     {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("loose_step", "BSH62 - what do they use to check the hub doesn't leak?",
     {"all": ["leak test rig"]}),
    ("loose_step", "MSH58: what parts go in at the step where the cap is screwed down?",
     {"ids": ["p15025", "p15026"]}),
    # part_ref
    ("part_ref", "What is p15033 for?",
     {"all": ["steel cable"]}),
    ("part_ref", "How many p15024 go into one MSH58?",
     {"pattern": r"\b2\b|\btwo\b", "ids": ["p15024"]}),
    ("part_ref", "what's part p15039",
     {"all": ["damper"]}),
    ("part_ref", "p15029 - at which step is it used?",
     {"all": ["Fit O-ring"]}),
    ("part_ref", "How many of p15035 does the DDS24 need?",
     {"pattern": r"\b4\b|\bfour\b"}),
    # refuse
    ("refuse", "What torque is the retaining screw on MSH58 tightened to?", {"refuse": True}),
    ("refuse", "How long does the leak test take on BSH62?", {"refuse": True}),
    ("refuse", "Who supplies the torsion spring for DDS24?", {"refuse": True}),
    ("refuse", "What does the hub cap on MSH58 cost?", {"refuse": True}),
    ("refuse", "What material is the BSH62 spray arm made of?", {"refuse": True}),
    ("refuse", "How many steps does the upper spray arm hub have?", {"refuse": True}),
    ("refuse", "What weld energy is set on the ultrasonic welder for BSH62?", {"refuse": True}),
    ("refuse", "What's the spring rate of the tension spring in DHS37?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    print(len(Q), "questions")
