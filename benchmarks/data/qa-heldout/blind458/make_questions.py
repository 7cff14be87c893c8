"""Write questions.jsonl of the blind458 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` reads them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def all_of(*products):
    """A pattern that needs every product as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in products)


Q = [
    # first_last
    ("first_last", "What's the very first thing done when building the FRG7 finger?", {"all": ["Mount finger base"]}),
    ("first_last", "Which operation closes out the QMP4 routing?", {"all": ["Engrave serial number"]}),
    ("first_last", "For the VSF2 suction finger, which step does the robot start with?", {"all": ["Clamp finger tube"]}),
    ("first_last", "last op on the QTP9 tool plate?", {"all": ["Coupling check"]}),
    ("first_last", "What does FRG7 assembly end with?", {"all": ["Flex test"]}),
    ("first_last", "Where does the QTP9 build begin, which operation is step one?", {"all": ["Clamp plate body"]}),
    # product_tools
    ("product_tools", "List every tool I need to equip the cell with for the FRG7 finger.",
     {"all": ["finger fixture", "rib inserter", "adhesive dispenser", "arbor press", "pad roller", "torque driver", "force gauge"]}),
    ("product_tools", "What tooling does the QMP4 master plate call for?",
     {"all": ["plate nest", "piston mandrel", "ball feeder", "arbor press", "open-end wrench", "torque driver", "leak tester", "laser marker"]}),
    ("product_tools", "which tools show up in the VSF2 instruction",
     {"all": ["soft-jaw vice", "O-ring tool", "torque wrench", "hand press", "leak tester"]}),
    ("product_tools", "QTP9 tools, all of them please.",
     {"all": ["plate nest", "arbor press", "grease brush", "torque driver", "coupling gauge"]}),
    ("product_tools", "Is a leak tester needed anywhere on QMP4?", {"yes": True}),
    # product_parts
    ("product_parts", "Give me the complete parts list for FRG7.",
     {"ids": ["p12980", "p12981", "p12982", "p12983", "p12984", "p12985", "p12986"]}),
    ("product_parts", "Which part numbers does the robot have to pick for a QMP4 master plate?",
     {"ids": ["p12986", "p12987", "p12988", "p12989", "p12990", "p12991", "p12992", "p12993"]}),
    ("product_parts", "What parts go into the vacuum suction finger VSF2?",
     {"ids": ["p12989", "p12994", "p12995", "p12996"]}),
    ("product_parts", "Parts needed for QTP9?",
     {"ids": ["p12986", "p12991", "p12997", "p12998", "p12999"]}),
    # before_after
    ("before_after", "On FRG7, what has to be done right before the jaw adapter gets bolted on?",
     {"all": ["Press pivot bushings", "Apply grip pad"], "none": ["Flex test"]}),
    ("before_after", "QMP4: what comes directly after the leak test?", {"all": ["Engrave serial number"]}),
    ("before_after", "Which operations follow immediately once the plate body is loaded on QMP4?",
     {"all": ["Insert locking piston", "Press dowel pins", "Fit air fittings"], "none": ["Leak test", "Engrave serial number"]}),
    ("before_after", "Before the grip pad can go on the FRG7 finger, which operations must be complete, all the way back to the start?",
     {"all": ["Bond front flank", "Insert flex ribs", "Mount finger base"], "none": ["Press pivot bushings", "Bolt jaw adapter", "Flex test"]}),
    ("before_after", "What are the immediate predecessors of mounting the adapter flange on QTP9?",
     {"all": ["Set locating pins", "Grease ball track"], "none": ["Coupling check"]}),
    ("before_after", "In the VSF2 sequence, which step comes after the O-ring is fitted?",
     {"all": ["Screw in ejector"], "none": ["Clamp finger tube"]}),
    ("before_after", "Does loading the locking balls on QMP4 have to wait for the dowel pins to be pressed?", {"yes": False}),
    # times
    ("times", "How long does step 2 of FRG7 take?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "Time for the bit where the grip pad is rolled onto the flank on FRG7?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "What's the total assembly time for one QMP4?", {"pattern": r"\b355\b|5 ?min(utes)? (and )?55"}),
    ("times", "cycle time of the QMP4 leak test", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "If I add up all the VSF2 step times, what do I get?", {"pattern": r"\b210\b|\b3\.5 min"}),
    ("times", "How many seconds does screwing the ejector into the VSF2 tube take?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "Total work content of the FRG7 fin-ray finger?", {"pattern": r"\b460\b|7 ?min(utes)? (and )?40"}),
    # counts
    ("counts", "How many steps are in the FRG7 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations does QMP4 have in total?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different parts does the VSF2 finger use?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many distinct tools does QTP9 need?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many M4 socket screws does one QMP4 take?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many flex ribs go into each FRG7 finger?", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using
    ("products_using", "Which products need the arbor press?",
     {"pattern": all_of("FRG7", "QMP4", "QTP9"), "none": ["VSF2"]}),
    ("products_using", "Which products is the leak tester used on?",
     {"pattern": all_of("QMP4", "VSF2"), "none": ["FRG7", "QTP9"]}),
    ("products_using", "Which assemblies use part p12986?",
     {"pattern": all_of("FRG7", "QMP4", "QTP9"), "none": ["VSF2"]}),
    ("products_using", "What products take the dowel pins?",
     {"pattern": all_of("QMP4", "QTP9"), "none": ["FRG7", "VSF2"]}),
    ("products_using", "Where do we use the plate nest, on which products?",
     {"pattern": all_of("QMP4", "QTP9"), "none": ["FRG7", "VSF2"]}),
    ("products_using", "Which products have the O-ring p12989 in them?",
     {"pattern": all_of("QMP4", "VSF2"), "none": ["FRG7", "QTP9"]}),
    # loose_step
    ("loose_step", "On FRG7, which step is the one where glue goes on the rib ends?", {"all": ["Bond front flank"]}),
    ("loose_step", "QMP4: which step drops the balls into the cage, and with what tool?",
     {"all": ["Load locking balls", "ball feeder"]}),
    ("loose_step", "What tool does the robot need for pushing the suction cup on, VSF2?", {"all": ["hand press"]}),
    ("loose_step", "On the QTP9 plate, which step puts grease on the ring?", {"all": ["Grease ball track"]}),
    ("loose_step", "VSF2: which part goes in when the vacuum generator is threaded into the tube?", {"ids": ["p12995"]}),
    ("loose_step", "FRG7, the step where the bushings get pressed into the cross bores - what number is it?",
     {"pattern": r"\b4\b"}),
    # part_ref
    ("part_ref", "What is p12995 for?", {"all": ["ejector"]}),
    ("part_ref", "How many of p12990 does the QMP4 need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("part_ref", "In which step is p12998 fitted?", {"all": ["Press locking ring"]}),
    ("part_ref", "what's part p12984", {"all": ["grip pad"]}),
    ("part_ref", "How many p12986 screws hold the jaw adapter on the FRG7?", {"pattern": r"\b4\b|\bfour\b"}),
    # refuse
    ("refuse", "How long does the QTP9 coupling check take?", {"refuse": True}),
    ("refuse", "What torque are the M4 screws on the QMP4 cover ring tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the flex ribs for FRG7?", {"refuse": True}),
    ("refuse", "What vacuum level does the VSF2 leak test have to reach?", {"refuse": True}),
    ("refuse", "Which grease type is specified for the QTP9 ball track?", {"refuse": True}),
    ("refuse", "Which robot model runs the QMP4 station?", {"refuse": True}),
    ("refuse", "How much does a finished FRG7 finger weigh?", {"refuse": True}),
    ("refuse", "What is the assembly sequence of the RZ5 rotary gripper?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    print(len(Q))
