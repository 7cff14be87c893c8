"""Write questions.jsonl of the blind460 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID>` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*names):
    """Whole-word pattern: every named product appears (any order, across lines)."""
    return "(?s)" + "".join(rf"(?=.*\b{n}\b)" for n in names)


FRT5_TOOLS = ["binding fixture", "spring compressor", "rubber mallet", "hex key", "pin press", "torque driver",
              "release tester"]
WBA3_TOOLS = ["brake nest", "arm bending jig", "spring compressor", "pin press", "snap fixture", "pad press",
              "torque driver", "brake cycle tester"]
DTP7_TOOLS = ["binding fixture", "spring compressor", "slider gauge", "hex key", "pin press", "snap fixture",
              "release tester"]
JBR2_TOOLS = ["brake nest", "arm bending jig", "spring compressor", "grease gun", "pad press", "brake cycle tester"]

Q = [
    # first_last (6)
    ("first_last", "Which operation kicks off the freeride toe piece FRT5?", {"all": ["Mount toe housing"]}),
    ("first_last", "What's the very last job on the WBA3 wide brake?", {"all": ["Cycle test"]}),
    ("first_last", "Name the opening step for the DTP7 demo toe.", {"all": ["Clamp toe chassis"]}),
    ("first_last", "How does the JBR2 junior brake build finish?", {"all": ["Function test"]}),
    ("first_last", "FRT5 - final operation before it leaves the bench?", {"all": ["Release value check"]}),
    ("first_last", "State what the operator does first when building a WBA3.", {"all": ["Load brake base"]}),
    # product_tools (5)
    ("product_tools", "List every tool needed to assemble the FRT5 toe piece.", {"all": FRT5_TOOLS}),
    ("product_tools", "Which tools does the WBA3 routing call for?", {"all": WBA3_TOOLS}),
    ("product_tools", "Name all the equipment an operator needs at the station for DTP7.", {"all": DTP7_TOOLS}),
    ("product_tools", "what tools do i need for the junior ski brake JBR2", {"all": JBR2_TOOLS}),
    ("product_tools", "Is a rubber mallet needed anywhere in the DTP7 build?", {"yes": False}),
    # product_parts (4)
    ("product_parts", "Give me all the part numbers that go into FRT5.",
     {"ids": ["p13020", "p13021", "p13022", "p13023", "p13024", "p13025", "p13029", "p13030"]}),
    ("product_parts", "Which parts make up the wide ski brake WBA3?",
     {"ids": ["p13026", "p13027", "p13028", "p13029", "p13030", "p13031", "p13032", "p13033"]}),
    ("product_parts", "State the bill of parts for the rental demo toe piece DTP7.",
     {"ids": ["p13021", "p13022", "p13029", "p13034", "p13035", "p13036", "p13037"]}),
    ("product_parts", "What components does JBR2 consume?", {"ids": ["p13028", "p13032", "p13038", "p13039"]}),
    # before_after (7)
    ("before_after", "On FRT5, which steps feed directly into Hang toe wings?",
     {"all": ["Fit AFD plate", "Set adjustment screw"], "none": ["Screw on cover plate", "Release value check"]}),
    ("before_after", "WBA3: what comes right after the pivot pins are pressed?",
     {"all": ["Mount step-in pedal"], "none": ["Fit rubber brake pads", "Cycle test"]}),
    ("before_after", "Name everything that has to be completed before the cycle test on WBA3 can start.",
     {"all": ["Load brake base", "Bend brake arms", "Insert torsion spring", "Press pivot pins",
              "Mount step-in pedal", "Fit rubber brake pads", "Screw mounting plate"]}),
    ("before_after", "Do the rubber brake pads on the WBA3 have to wait for the torsion spring to go in?",
     {"yes": False}),
    ("before_after", "For the DTP7, which step directly follows Thread release screw?",
     {"all": ["Hang toe wings"], "none": ["Snap scale window", "Release check"]}),
    ("before_after", "On the junior brake JBR2, what is done just before greasing the pivot?",
     {"all": ["Insert torsion spring"], "none": ["Fit rubber brake pads", "Function test"]}),
    ("before_after", "Can the AFD plate be fitted on an FRT5 before the main spring has gone in?", {"yes": True}),
    # times (7)
    ("times", "How long does step 2 of the FRT5 take?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "What is the total assembly time for one FRT5?", {"pattern": r"\b520\b|\b8\s*min\w*\s*(and\s*)?40\b"}),
    ("times", "How many seconds is allowed for the WBA3 cycle test?", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "Add up the WBA3 routing: how much time in total?", {"pattern": r"\b275\b"}),
    ("times", "How long should greasing the pivot take on the junior brake?", {"pattern": r"\b20\b"}),
    ("times", "State the overall build time of JBR2.", {"pattern": r"\b285\b"}),
    ("times", "what's the time for the release value check on frt5", {"pattern": r"\b180\b|\b3\s*min"}),
    # counts (6)
    ("counts", "How many steps are in the FRT5 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Count the operations on the WBA3 sheet.", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does the DTP7 instruction use?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct part numbers are in the JBR2 build?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "JBR2 has how many work steps?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many M5 screws does one FRT5 need?", {"pattern": r"\b4\b|\bfour\b"}),
    # products_using (6)
    ("products_using", "Which products need the pin press?",
     {"pattern": prods("FRT5", "WBA3", "DTP7"), "none": ["JBR2"]}),
    ("products_using", "Where is the torque driver used - which builds?",
     {"pattern": prods("FRT5", "WBA3"), "none": ["DTP7", "JBR2"]}),
    ("products_using", "Name the products that take pivot pins p13029.",
     {"pattern": prods("FRT5", "WBA3", "DTP7"), "none": ["JBR2"]}),
    ("products_using", "Which assemblies use the rubber brake pads p13032?",
     {"pattern": prods("WBA3", "JBR2"), "none": ["FRT5", "DTP7"]}),
    ("products_using", "The release tester - which products go over it?",
     {"pattern": prods("FRT5", "DTP7"), "none": ["WBA3", "JBR2"]}),
    ("products_using", "Which builds call for the arm bending jig?",
     {"pattern": prods("WBA3", "JBR2"), "none": ["FRT5", "DTP7"]}),
    # loose_step (6)
    ("loose_step", "On FRT5, which step is the one where the wings get pinned on?", {"all": ["Hang toe wings"]}),
    ("loose_step", "What tool is used on the WBA3 when the arms are bent out to width?", {"all": ["arm bending jig"]}),
    ("loose_step", "JBR2: the bit where the rubber pads are pushed onto the arm tips - how long is it?",
     {"pattern": r"\b60\b|\b1\s*min"}),
    ("loose_step", "Which DTP7 step puts the DIN window into the cover?", {"all": ["Snap scale window"]}),
    ("loose_step", "When the pedal gets clipped onto the WBA3 arms, which part number goes in?", {"ids": ["p13031"]}),
    ("loose_step", "What do you tap the anti-friction plate in with on the FRT5?", {"all": ["rubber mallet"]}),
    # part_ref (5)
    ("part_ref", "What is p13036 for?", {"all": ["release screw"], "pattern": r"Thread release screw|step\s*4|spring cap|DTP7"}),
    ("part_ref", "How many of part p13030 go into the FRT5?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "In which step is p13031 fitted?", {"all": ["Mount step-in pedal"]}),
    ("part_ref", "What is part p13020?", {"all": ["toe housing"]}),
    ("part_ref", "How many p13032 does a JBR2 take?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse (8)
    ("refuse", "How long does the DTP7 build take in total?", {"refuse": True}),
    ("refuse", "How much time is planned for fitting the length slider on the demo toe?", {"refuse": True}),
    ("refuse", "What torque setting is used for the FRT5 cover plate screws?", {"refuse": True}),
    ("refuse", "What does one WBA3 brake cost to make?", {"refuse": True}),
    ("refuse", "Which supplier delivers the rubber brake pads?", {"refuse": True}),
    ("refuse", "What size of hex key is needed for the FRT5 adjustment screw?", {"refuse": True}),
    ("refuse", "How many JBR2 brakes does the line build per shift?", {"refuse": True}),
    ("refuse", "Who signed off revision B of the FRT5 routing?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
