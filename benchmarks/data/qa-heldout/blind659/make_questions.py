"""Write questions.jsonl of the blind659 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids: str) -> str:
    """A pattern: every product ID named as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "What is the opening operation on the driver blade assembly DRB6?", {"all": ["Clamp drive piston"]}),
    ("first_last", "Which operation closes out the DRB6 routing?", {"all": ["Stroke check"]}),
    ("first_last", "On MLA9, what is carried out first?", {"all": ["Load latch housing"]}),
    ("first_last", "What is the final operation of the magazine latch MLA9?", {"all": ["Latch function test"]}),
    ("first_last", "How does the assembly of CML3 begin?", {"all": ["Place latch base"]}),
    ("first_last", "Which step completes the coil magazine latch CML3?", {"all": ["Check latch action"]}),
    # product_tools
    ("product_tools", "List every tool needed to build DRB6.",
     {"all": ["piston vise", "O-ring cone", "grease brush", "blade gauge", "arbor press", "bumper sleeve", "stroke gauge"]}),
    ("product_tools", "Which tools does the MLA9 routing call for?",
     {"all": ["latch fixture", "pawl tweezers", "spring hook", "arbor press", "torque driver", "grease brush", "latch tester"]}),
    ("product_tools", "What tooling has to be at the station to assemble the coil magazine latch CML3?",
     {"all": ["latch fixture", "pawl tweezers", "spring hook", "arbor press", "torque driver", "latch tester"]}),
    ("product_tools", "Is a torque driver used anywhere in the DRB6 assembly?", {"yes": False}),
    ("product_tools", "Does the CML3 instruction require an arbor press?", {"yes": True}),
    # product_parts
    ("product_parts", "Give me the complete parts list for DRB6 with part numbers.",
     {"ids": ["p16340", "p16341", "p16342", "p16343", "p16344", "p16345"]}),
    ("product_parts", "Which parts go into the magazine latch MLA9?",
     {"ids": ["p16346", "p16347", "p16348", "p16349", "p16350", "p16351", "p16352", "p16342"]}),
    ("product_parts", "What components are consumed in building CML3?",
     {"ids": ["p16353", "p16354", "p16355", "p16356", "p16357", "p16352"]}),
    ("product_parts", "Which part is the base part of MLA9?", {"all": ["latch housing"]}),
    # before_after
    ("before_after", "What must be finished immediately before the cross pin is pressed on DRB6?",
     {"all": ["Grease O-ring", "Insert driver blade"], "none": ["Stroke check", "Fit piston bumper"]}),
    ("before_after", "On DRB6, which operations follow directly after Clamp drive piston?",
     {"all": ["Fit piston O-ring", "Insert driver blade"], "none": ["Stroke check"]}),
    ("before_after", "Does Insert driver blade on DRB6 have to wait for Fit piston O-ring?", {"yes": False}),
    ("before_after", "For MLA9, which operations all have to be completed before Fasten cover plate can start?",
     {"all": ["Load latch housing", "Insert latch pawl", "Fit latch springs", "Press pivot pin", "Mount release lever"],
      "none": ["Lubricate pawl tip", "Latch function test"]}),
    ("before_after", "What is the immediate successor of Mount release lever in MLA9?",
     {"all": ["Fasten cover plate"], "none": ["Latch function test"]}),
    ("before_after", "Which steps of MLA9 depend on Press pivot pin, directly or indirectly?",
     {"all": ["Fasten cover plate", "Lubricate pawl tip", "Latch function test"],
      "none": ["Mount release lever", "Insert latch pawl"]}),
    ("before_after", "In CML3, what is done right after the return spring is hooked in?",
     {"all": ["Press stop pin"], "none": ["Screw on door hinge"]}),
    # times
    ("times", "How long does step 5 of DRB6 take?", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "What is the total assembly time of DRB6?", {"pattern": r"\b310\b"}),
    ("times", "How much time is allowed for the stroke check on DRB6?", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "What is the standard time for op 60 of MLA9?", {"pattern": r"\b40\b"}),
    ("times", "How long does greasing the pawl tip take on the magazine latch MLA9?", {"pattern": r"\b10\b"}),
    ("times", "Please confirm: is the total work content of MLA9 202 seconds?", {"yes": True}),
    ("times", "What duration is given for fitting the O-ring on DRB6?", {"pattern": r"\b25\b"}),
    # counts
    ("counts", "How many steps does the DRB6 routing have?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations are listed for MLA9?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many steps make up the CML3 process?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct tools are used on MLA9?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different part numbers does the CML3 assembly use?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many latch springs are fitted in MLA9?", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "Which products use the arbor press?", {"pattern": products("DRB6", "MLA9", "CML3")}),
    ("products_using", "Where is the grease brush needed, on which products?",
     {"pattern": products("DRB6", "MLA9"), "none": ["CML3"]}),
    ("products_using", "Which products contain part p16342?", {"pattern": products("DRB6", "MLA9"), "none": ["CML3"]}),
    ("products_using", "Which assemblies take the M3 screws p16352?", {"pattern": products("MLA9", "CML3"), "none": ["DRB6"]}),
    ("products_using", "On which products is the latch tester used?", {"pattern": products("MLA9", "CML3"), "none": ["DRB6"]}),
    ("products_using", "Which products need a spring hook?", {"pattern": products("MLA9", "CML3"), "none": ["DRB6"]}),
    # loose_step
    ("loose_step", "On DRB6, which step is the one where the pin gets pushed through the piston and the blade?",
     {"all": ["Press cross pin"]}),
    ("loose_step", "Which tool is used when the rubber bumper goes onto the blade in DRB6?", {"all": ["bumper sleeve"]}),
    ("loose_step", "In MLA9, what tool do you use to put the springs in behind the pawl?", {"all": ["spring hook"]}),
    ("loose_step", "How long is the step in MLA9 where the lever is placed on the housing?", {"pattern": r"\b25\b"}),
    ("loose_step", "For CML3, which part goes in at the stage where the bolt is slid into the channel?",
     {"all": ["catch bolt"]}),
    ("loose_step", "In CML3, what tool is needed for the step where the door hinge is screwed on?",
     {"all": ["torque driver"]}),
    # part_ref
    ("part_ref", "What is p16343?", {"all": ["driver blade"]}),
    ("part_ref", "How many of p16352 go into CML3?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "In which step of MLA9 is p16349 used?", {"all": ["Press pivot pin"]}),
    ("part_ref", "What is part p16355 and where is it fitted?", {"all": ["return spring"]}),
    ("part_ref", "What tool installs p16345?", {"all": ["bumper sleeve"]}),
    # refuse
    ("refuse", "What torque setting is specified for the cover plate screws on MLA9?", {"refuse": True}),
    ("refuse", "Which supplier makes the driver blade for DRB6?", {"refuse": True}),
    ("refuse", "How long does the door hinge step take on CML3?", {"refuse": True}),
    ("refuse", "What hardness must the DRB6 driver blade have?", {"refuse": True}),
    ("refuse", "At what air pressure is the DRB6 stroke check run?", {"refuse": True}),
    ("refuse", "Which operator is qualified to run the latch tester?", {"refuse": True}),
    ("refuse", "What spring rate do the MLA9 latch springs need?", {"refuse": True}),
    ("refuse", "What does one dose of the lithium grease cost?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
