"""Write questions.jsonl of the blind486 held-out set (run from this folder).

Every question is written by hand below; expectations follow the documents in docs/ as `kb show <ID> --json`
reads them (times in seconds as stored). Products: RPA4, SYK3, LSB7, VPI2 (see README.md).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # ---------------------------------------------------------------- first_last (6)
    ("first_last", "I've got a new starter on the RPA4 rack-and-pinion line. Which operation does he kick off with?",
     {"all": ["Clamp housing"]}),
    ("first_last", "Technician on the scotch yoke actuator SYK3 says everything else is done. What is the final operation on that unit?",
     {"all": ["Stroke test"]}),
    ("first_last", "Caller is setting up the bench for the limit switch box LSB7 and wants to know what the very first job is.",
     {"all": ["Place enclosure base"]}),
    ("first_last", "For the VPI2 position indicator, which step wraps the whole process up?",
     {"all": ["Visual check"]}),
    ("first_last", "Someone on the floor is asking what the last thing done to an RPA4 actuator is before it leaves the station.",
     {"all": ["Leak test"]}),
    ("first_last", "Starting a VPI2 indicator from nothing: what gets done first?",
     {"all": ["Clamp indicator base"]}),
    # ---------------------------------------------------------------- product_tools (5)
    ("product_tools", "A tech is kitting out a cart for the RPA4 actuator and needs the complete list of tools the routing calls for.",
     {"all": ["actuator fixture", "arbor press", "soft-face mallet", "grease brush", "piston guide sleeve",
              "spring compressor", "torque driver", "leak tester"]}),
    ("product_tools", "Which tools and equipment does the SYK3 scotch yoke build use, start to finish?",
     {"all": ["assembly stand", "arbor press", "yoke mounting jig", "torque driver", "circlip pliers", "angle gauge",
              "actuator test bench"]}),
    ("product_tools", "The LSB7 switch box station is being moved to another hall. What tooling has to go with it?",
     {"all": ["holding nest", "insertion sleeve", "torque driver", "cam setting key", "terminal screwdriver",
              "soft-face mallet", "hex key", "multimeter"]}),
    ("product_tools", "Could you list every tool a fitter needs to put together one VPI2 indicator?",
     {"all": ["holding nest", "insertion sleeve", "angle gauge", "Phillips screwdriver", "hex key", "test spindle"]}),
    ("product_tools", "Quick one from the LSB7 bench: do they need a spring compressor anywhere in that job?",
     {"yes": False}),
    # ---------------------------------------------------------------- product_parts (4)
    ("product_parts", "Stores wants the full bill of parts, with part numbers, for one RPA4 actuator.",
     {"ids": ["p13440", "p13441", "p13442", "p13443", "p13444", "p13445", "p13446"]}),
    ("product_parts", "What parts get fitted on the SYK3? Part numbers please, the technician is picking them now.",
     {"ids": ["p13447", "p13441", "p13448", "p13449", "p13446", "p13450"]}),
    ("product_parts", "For a limit switch box LSB7, which part numbers have to be on the shelf?",
     {"ids": ["p13451", "p13452", "p13453", "p13454", "p13455", "p13456", "p13457"]}),
    ("product_parts", "Customer wants to know all the components that make up the VPI2 visual indicator, by part number.",
     {"ids": ["p13459", "p13452", "p13458", "p13456", "p13457", "p13455"]}),
    # ---------------------------------------------------------------- before_after (7)
    ("before_after", "On the RPA4, the fitter is about to push the piston racks in. What must already be finished right before that?",
     {"all": ["Insert pinion", "Grease cylinder bore"],
      "none": ["Load spring cartridges", "Mount end caps", "Leak test"]}),
    ("before_after", "SYK3 question: once the cylinder has been bolted on, which operation comes immediately after?",
     {"all": ["Couple piston rod"], "none": ["Set travel stops", "Stroke test", "Insert yoke"]}),
    ("before_after", "The LSB7 switch test can't start until what's been done? He wants every earlier operation, not just the last one.",
     {"all": ["Place enclosure base", "Insert switch shaft", "Mount microswitches", "Set trip cams", "Wire terminals",
              "Fit indicator dome", "Attach NAMUR adapter"]}),
    ("before_after", "Before the trip cams can be set on a LSB7, which jobs have to be completed directly ahead of it?",
     {"all": ["Insert switch shaft", "Mount microswitches"],
      "none": ["Wire terminals", "Fit indicator dome", "Switch test"]}),
    ("before_after", "On the VPI2, the indicator drum has just gone on. What's the next step after that?",
     {"all": ["Attach dome"], "none": ["Mount NAMUR adapter", "Visual check"]}),
    ("before_after", "RPA4: which operations are still waiting once the spring cartridges are loaded? Everything that follows, please.",
     {"all": ["Mount end caps", "Leak test"], "none": ["Insert piston racks", "Insert pinion", "Grease cylinder bore"]}),
    ("before_after", "For the scotch yoke unit SYK3, what all has to be complete before anyone sets the travel stops?",
     {"all": ["Mount centre body", "Press shaft bearings", "Insert yoke", "Mount cylinder", "Couple piston rod"],
      "none": ["Stroke test"]}),
    # ---------------------------------------------------------------- times (7)
    ("times", "How long is step 5 supposed to take on the RPA4 routing?",
     {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "What time is allowed on the SYK3 for adjusting the end-of-travel stop bolts?",
     {"pattern": r"\b240\b|\b4(\.0)? ?min"}),
    ("times", "Planner asks for the total assembly time of one LSB7 limit switch box, all operations added up.",
     {"pattern": r"\b385\b|\b6 ?min(ute)?s?,? (and )?25 ?s"}),
    ("times", "If one person builds an RPA4 alone, how much work time is that in total?",
     {"pattern": r"\b735\b|\b12\.25 ?min|\b12 ?min(ute)?s?,? (and )?15 ?s"}),
    ("times", "What's the summed-up assembly time for the scotch yoke actuator SYK3?",
     {"pattern": r"\b870\b|\b14\.5 ?min"}),
    ("times", "On the LSB7 instruction, how much time is booked for operation 50?",
     {"pattern": r"\b75\b"}),
    ("times", "RPA4: how long does the station spend pressing the bearings into the housing?",
     {"pattern": r"\b90\b|\b1\.5 ?min"}),
    # ---------------------------------------------------------------- counts (6)
    ("counts", "How many steps are there in the RPA4 routing altogether?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Technician wants to know how many operations the SYK3 build has.",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "The VPI2 indicator instruction: how many steps is it?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does the LSB7 switch box job use in total?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many spring cartridges go into one RPA4?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Counting distinct part numbers only, how many different parts are in a SYK3?",
     {"pattern": r"\b6\b|\bsix\b"}),
    # ---------------------------------------------------------------- products_using (6)
    ("products_using", "The torque driver is going out for calibration. Which products are going to be affected?",
     {"pattern": prods("RPA4", "SYK3", "LSB7"), "none": ["VPI2"]}),
    ("products_using", "Purchasing asks which of our products use part p13441.",
     {"pattern": prods("RPA4", "SYK3"), "none": ["LSB7", "VPI2"]}),
    ("products_using", "We're short on p13455. Which assemblies need it?",
     {"pattern": prods("LSB7", "VPI2"), "none": ["RPA4", "SYK3"]}),
    ("products_using", "Somebody dropped the angle gauge. Which products is it used on?",
     {"pattern": prods("SYK3", "VPI2"), "none": ["RPA4", "LSB7"]}),
    ("products_using", "Which products call for a soft-face mallet somewhere in their build?",
     {"pattern": prods("RPA4", "LSB7"), "none": ["SYK3", "VPI2"]}),
    ("products_using", "Which of the products get an indicator dome fitted?",
     {"pattern": prods("LSB7", "VPI2"), "none": ["RPA4", "SYK3"]}),
    # ---------------------------------------------------------------- loose_step (6)
    ("loose_step", "On the RPA4, the bit where the springs get stuffed in behind the pistons: what's that step called and what tool is used?",
     {"all": ["Load spring cartridges", "spring compressor"]}),
    ("loose_step", "SYK3: when they hook the piston rod up to the yoke, what tool do they grab?",
     {"all": ["circlip pliers"]}),
    ("loose_step", "For the LSB7, the job where the switch wires get hooked up to the terminals. Which tool is that done with?",
     {"all": ["terminal screwdriver"]}),
    ("loose_step", "On the VPI2 there's a step where the coloured drum gets lined up with the window. What's it called, and what do they align it with?",
     {"all": ["Fit indicator drum", "angle gauge"]}),
    ("loose_step", "Which step number on the RPA4 is the one where grease gets brushed into the cylinder?",
     {"pattern": r"\b4\b|\bfourth\b"}),
    ("loose_step", "LSB7: when the little switches are screwed onto the bracket, which parts are used there?",
     {"ids": ["p13453", "p13457"]}),
    # ---------------------------------------------------------------- part_ref (5)
    ("part_ref", "What is p13444, and how many of them go into a unit?",
     {"all": ["spring cartridge"], "pattern": r"\b6\b|\bsix\b"}),
    ("part_ref", "How many of part p13446 does one SYK3 take?",
     {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Technician found a loose p13458 on the bench. What is it, and which product is it for?",
     {"all": ["indicator drum", "VPI2"]}),
    ("part_ref", "On the LSB7, in which step does part p13454 go in?",
     {"all": ["Set trip cams"]}),
    ("part_ref", "Where does p13449 get fitted? He needs the step.",
     {"all": ["Mount cylinder"]}),
    # ---------------------------------------------------------------- refuse (8)
    ("refuse", "How long does it take to assemble one VPI2 position indicator in total?", {"refuse": True}),
    ("refuse", "What torque should the end-cap screws on the RPA4 be tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the microswitches that go into the LSB7?", {"refuse": True}),
    ("refuse", "How much compressed air does a SYK3 use per stroke?", {"refuse": True}),
    ("refuse", "Can you give me the assembly steps for the electric quarter-turn actuator QTA9?", {"refuse": True}),
    ("refuse", "Which brand of grease goes on the RPA4 cylinder bore?", {"refuse": True}),
    ("refuse", "What IP rating does the finished LSB7 limit switch box have?", {"refuse": True}),
    ("refuse", "How many SYK3 actuators does the line build per shift?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for category, question, expect in Q:
            fh.write(json.dumps({"category": category, "question": question, "expect": expect}, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
