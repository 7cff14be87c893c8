"""Write questions.jsonl of the blind667 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, in any order."""
    return "".join(rf"(?=[\s\S]*\b{i}\b)" for i in ids)


PLK4_TOOLS = ["handle fixture", "slider guide", "spring compressor", "arbor press", "cam tweezers",
              "torque driver", "lock test gauge"]
SRV8_TOOLS = ["valve vice", "stem guide", "O-ring cone", "arbor press", "spring compressor", "torque driver",
              "pressure test rig", "laser marker"]
PIV2_TOOLS = ["assembly nest", "pin tweezers", "O-ring cone", "arbor press", "pressure test rig"]
WRV5_TOOLS = ["weight fixture", "arbor press", "ball tweezers", "torque driver", "pressure test rig"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done on the PLK4 lid lock?", {"all": ["Mount lid handle"]}),
    ("first_last", "How does the SRV8 routing end - what's the final op?", {"all": ["Mark date code"]}),
    ("first_last", "PIV2: which operation opens the process?", {"all": ["Seat indicator housing"]}),
    ("first_last", "last job on the WRV5 weight before it leaves the station?", {"all": ["Release pressure check"]}),
    ("first_last", "Which operation finishes off a PLK4?", {"all": ["Lock function test"]}),
    ("first_last", "What do SRV8 and WRV5 each start with?", {"all": ["Mount valve body", "Clamp weight body"]}),
    # product_tools
    ("product_tools", "Which tools do I need at the PLK4 station?", {"all": PLK4_TOOLS}),
    ("product_tools", "List the tooling for the whole SRV8 routing.", {"all": SRV8_TOOLS}),
    ("product_tools", "what tools does the pressure indicator valve take", {"all": PIV2_TOOLS}),
    ("product_tools", "Tool list for WRV5, please.", {"all": WRV5_TOOLS}),
    ("product_tools", "Which tools do SRV8 and PIV2 have in common?",
     {"all": ["O-ring cone", "arbor press", "pressure test rig"],
      "none": ["valve vice", "stem guide", "laser marker", "assembly nest", "pin tweezers", "spring compressor",
               "torque driver"]}),
    # product_parts
    ("product_parts", "Which part numbers go into the PLK4?",
     {"ids": ["p16460", "p16461", "p16462", "p16463", "p16464", "p16465", "p16467"]}),
    ("product_parts", "Give me the bill of materials for SRV8 by part number.",
     {"ids": ["p16470", "p16471", "p16466", "p16472", "p16473", "p16474", "p16463"]}),
    ("product_parts", "What parts make up PIV2?", {"ids": ["p16476", "p16477", "p16466", "p16478"]}),
    ("product_parts", "which components are in a WRV5 release weight",
     {"ids": ["p16479", "p16468", "p16469", "p16475", "p16463"]}),
    # before_after
    ("before_after", "What has to be done right before the handle cover gets screwed on, on PLK4?",
     {"all": ["Press locking pin", "Insert safety cam"], "none": ["Lock function test"]}),
    ("before_after", "On the PLK4, can the safety cam go in before the locking slider is fitted?", {"yes": True}),
    ("before_after", "Which ops must be finished before the SRV8 leak test can start?",
     {"all": ["Mount valve body", "Insert valve stem", "Fit sealing ring", "Press vent nozzle", "Fit valve spring",
              "Screw release knob"], "none": ["Mark date code"]}),
    ("before_after", "What comes next on SRV8 once the vent nozzle is pressed in?",
     {"all": ["Screw release knob"], "none": ["Insert valve stem", "Fit sealing ring", "Mount valve body"]}),
    ("before_after", "On WRV5, what needs doing before the counterweight ring can go on?",
     {"all": ["Clamp weight body"], "none": ["Press vent pin", "Insert steel ball", "Tighten ring screws"]}),
    ("before_after", "Everything downstream of pressing the vent pin on the WRV5, all the way to the end?",
     {"all": ["Insert steel ball", "Tighten ring screws", "Release pressure check"],
      "none": ["Fit counterweight ring", "Clamp weight body"]}),
    ("before_after", "In PIV2, which step comes straight after the sealing ring is fitted?",
     {"all": ["Press retaining washer"], "none": ["Insert float pin", "Pressure check"]}),
    # times
    ("times", "How long is step 6 on PLK4?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "total assembly time for the PLK4 lid lock?", {"pattern": r"\b410\b|\b6 min\w* (and )?50"}),
    ("times", "How many seconds does the SRV8 leak test take?", {"pattern": r"\b90\b"}),
    ("times", "Add up the cycle time of the whole SRV8 routing for me.", {"pattern": r"\b265\b|\b4 min\w* (and )?25"}),
    ("times", "how long does it take to press the vent pin into the release weight?",
     {"pattern": r"\b60\b|\b1 min"}),
    ("times", "Which takes longer to build overall, SRV8 or WRV5, and by how much?",
     {"all": ["WRV5"], "pattern": r"\b125\b"}),
    ("times", "Time for op 50 on the steam release valve?", {"pattern": r"\b20\b"}),
    # counts
    ("counts", "How many steps are there in PLK4, and how many in SRV8?",
     {"pattern": r"(?=[\s\S]*\b(7|seven)\b)(?=[\s\S]*\b(8|eight)\b)"}),
    ("counts", "How many operations does the PIV2 have?", {"pattern": r"\b(5|five)\b"}),
    ("counts", "How many different tools does WRV5 need?", {"pattern": r"\b(5|five)\b"}),
    ("counts", "How many distinct part numbers are on the WRV5?", {"pattern": r"\b(5|five)\b"}),
    ("counts", "How many screws do we need for one PLK4, one SRV8 and one WRV5 together?",
     {"pattern": r"\b(7|seven)\b"}),
    ("counts", "How many tools are used on the SRV8 line?", {"pattern": r"\b(8|eight)\b"}),
    # products_using
    ("products_using", "Which products use the arbor press?", {"pattern": prods("PLK4", "SRV8", "PIV2", "WRV5")}),
    ("products_using", "where is the torque driver used - which assemblies?",
     {"pattern": prods("PLK4", "SRV8", "WRV5"), "none": ["PIV2"]}),
    ("products_using", "Which of our products need the pressure test rig?",
     {"pattern": prods("SRV8", "PIV2", "WRV5"), "none": ["PLK4"]}),
    ("products_using", "Which products have part p16463 in them?",
     {"pattern": prods("PLK4", "SRV8", "WRV5"), "none": ["PIV2"]}),
    ("products_using", "The silicone sealing ring - which products is it fitted to?",
     {"pattern": prods("SRV8", "PIV2"), "none": ["PLK4", "WRV5"]}),
    ("products_using", "Which products is the spring compressor used on?",
     {"pattern": prods("PLK4", "SRV8"), "none": ["PIV2", "WRV5"]}),
    # loose_step
    ("loose_step", "On the lid lock, which step is the one where the spring gets hooked in?",
     {"all": ["Fit return spring"]}),
    ("loose_step", "which SRV8 operation puts the O-ring onto the stem?", {"all": ["Fit sealing ring"]}),
    ("loose_step", "What tool is used for the bit where the ball gets dropped in on WRV5?",
     {"all": ["ball tweezers"]}),
    ("loose_step", "In PIV2, what's the step where the washer is pressed on called, and what does it use?",
     {"all": ["Press retaining washer", "arbor press"]}),
    ("loose_step", "Which tool do they use to laser the date on the steam valve?", {"all": ["laser marker"]}),
    ("loose_step", "What part goes in at the PLK4 step done with the cam tweezers?", {"all": ["safety cam"]}),
    # part_ref
    ("part_ref", "What is p16475 used for?", {"all": ["counterweight ring"]}),
    ("part_ref", "How many of p16463 go into an SRV8?", {"pattern": r"\b(2|two)\b"}),
    ("part_ref", "Which step installs p16477, and on which product?", {"all": ["Insert float pin", "PIV2"]}),
    ("part_ref", "what's p16472", {"all": ["vent nozzle"]}),
    ("part_ref", "p16462 - what is it and which tool goes with it?", {"all": ["return spring", "spring compressor"]}),
    # refuse
    ("refuse", "How long does the PIV2 pressure check take?", {"refuse": True}),
    ("refuse", "Who supplies the locking slider for the PLK4?", {"refuse": True}),
    ("refuse", "What torque is the driver set to when the SRV8 release knob is screwed on?", {"refuse": True}),
    ("refuse", "What's the total assembly time of a PIV2?", {"refuse": True}),
    ("refuse", "What does the WRV5 weight body cost per piece?", {"refuse": True}),
    ("refuse", "What material is the SRV8 release knob made of?", {"refuse": True}),
    ("refuse", "How many PLK4 units do we build per shift?", {"refuse": True}),
    ("refuse", "At what pressure should the WRV5 weight lift off in the release pressure check?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
