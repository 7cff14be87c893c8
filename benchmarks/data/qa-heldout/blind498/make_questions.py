"""Write questions.jsonl of the blind498 held-out set (run from this folder).

Every question is written by hand in the voice of a shift lead talking to a voice assistant (transcribed
speech: no punctuation, fillers, some numbers in words). Expectations follow the documents in docs/ as
`kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
PRODUCTS = ("PRF4", "TEP7", "FEP2", "MRF3")


def products(*names: str) -> dict:
    """Every named product as a whole word, none of the others."""
    pattern = "".join(rf"(?=[\s\S]*\b{n}\b)" for n in names)
    return {"pattern": pattern, "none": [p for p in PRODUCTS if p not in names]}


PRF4_TOOLS = ["frame fixture", "arbor press", "cage jig", "push-nut driver", "spin test stand", "label printer"]
TEP7_TOOLS = ["tube vice", "rivet gun", "cam press", "arbor press", "rubber mallet", "pull tester", "label printer"]
FEP2_TOOLS = ["tube vice", "glue dispenser", "rivet gun", "air grip gun", "rubber mallet", "flex test rig",
              "label printer"]
MRF3_TOOLS = ["frame fixture", "arbor press", "needle-nose pliers", "crimping pliers", "push-nut driver", "angle gauge"]

PRF4_PARTS = ["p13640", "p13641", "p13642", "p13643", "p13644", "p13645", "p13646", "p13647"]
TEP7_PARTS = ["p13647", "p13648", "p13649", "p13650", "p13651", "p13652", "p13653", "p13654"]
FEP2_PARTS = ["p13647", "p13652", "p13653", "p13655", "p13656", "p13657", "p13658"]
MRF3_PARTS = ["p13641", "p13644", "p13645", "p13659"]

Q = [
    # first_last 6
    ("first_last", "okay so whats the very first thing we do on a PRF4", {"all": ["Load frame rod"]}),
    ("first_last", "um the paint roller frame PRF4 whats the last thing done on it", {"all": ["Apply barcode label"]}),
    ("first_last", "where does the TEP7 pole start like which operation goes first", {"all": ["Load outer tube"]}),
    ("first_last", "last op on the fibreglass pole FEP2 what is it", {"all": ["Apply barcode label"]}),
    ("first_last", "uh for MRF3 what do i kick off with", {"all": ["Load mini frame rod"]}),
    ("first_last", "and whats the finishing step on the mini roller frame MRF3", {"all": ["Check axle angle"]}),
    # product_tools 5
    ("product_tools", "okay so what tools do i need at the station for PRF4 all of them",
     {"all": PRF4_TOOLS, "none": ["tube vice", "rivet gun"]}),
    ("product_tools", "um give me the full tool list for the TEP7 extension pole",
     {"all": TEP7_TOOLS, "none": ["frame fixture", "cage jig"]}),
    ("product_tools", "which tools get used building FEP2",
     {"all": FEP2_TOOLS, "none": ["arbor press", "cam press"]}),
    ("product_tools", "what equipment does MRF3 need like every tool",
     {"all": MRF3_TOOLS, "none": ["cage jig", "label printer"]}),
    ("product_tools", "so for the mini roller frame what tools have i got to set out",
     {"all": MRF3_TOOLS, "none": ["cage jig", "label printer"]}),
    # product_parts 4
    ("product_parts", "okay list me all the parts that go into PRF4", {"ids": PRF4_PARTS}),
    ("product_parts", "what parts do we pick for one TEP7 um the whole bill", {"ids": TEP7_PARTS}),
    ("product_parts", "which part numbers are on the fibreglass extension pole", {"ids": FEP2_PARTS}),
    ("product_parts", "parts for MRF3 all of them please", {"ids": MRF3_PARTS}),
    # before_after 7
    ("before_after", "on PRF4 what has to be done right before fit push nut",
     {"all": ["Press threaded insert", "Slide cage onto axle"], "none": ["Spin test", "Apply barcode label"]}),
    ("before_after", "okay so before the spin test on PRF4 what all has to be finished even indirectly",
     {"all": ["Load frame rod", "Press on handle grip", "Press threaded insert", "Assemble cage",
              "Slide cage onto axle", "Fit push nut"], "none": ["Apply barcode label"]}),
    ("before_after", "TEP7 once the lock collar is riveted on what comes straight after",
     {"all": ["Insert inner tube"], "none": ["Fit twist-lock cam", "Press threaded tip", "Load outer tube"]}),
    ("before_after", "um what steps directly feed into insert inner tube on the TEP7",
     {"all": ["Rivet lock collar", "Press threaded tip"], "none": ["Fit end plug", "Lock pull test",
                                                                   "Apply barcode label"]}),
    ("before_after", "does slide on foam grip have to wait for glue tip adapter on FEP2", {"yes": False}),
    ("before_after", "FEP2 after tapping in the end plug whats the next step",
     {"all": ["Flex test"], "none": ["Glue tip adapter", "Rivet tip adapter", "Slide on foam grip"]}),
    ("before_after", "for MRF3 what are all the steps that come before crimp axle stop",
     {"all": ["Load mini frame rod", "Press on handle grip", "Fit inner washer"],
      "none": ["Fit push nut", "Check axle angle"]}),
    # times 7
    ("times", "how long does it take to snap the cage together on PRF4", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "whats the total time for one PRF4 start to finish", {"pattern": r"\b325\b"}),
    ("times", "um op thirty on TEP7 how many seconds is that", {"pattern": r"\b35\b"}),
    ("times", "okay so how long is a whole TEP7 all the steps added up", {"pattern": r"\b230\b"}),
    ("times", "how long is the flex test on the fibreglass pole", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "total build time for FEP2", {"pattern": r"\b480\b|\b8\s*min"}),
    ("times", "FEP2 step two how long does that one run", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    # counts 6
    ("counts", "how many steps are there on PRF4", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "um how many different tools does TEP7 use", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "how many different parts go in the MRF3", {"pattern": r"\b(4|four)\b"}),
    ("counts", "okay so the fibreglass pole how many operations is that", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "how many cage wires do we put in a PRF4", {"pattern": r"\b(5|five)\b"}),
    ("counts", "and how many different tools on the PRF4 line", {"pattern": r"\b(6|six)\b"}),
    # products_using 6
    ("products_using", "which products use the arbor press", products("PRF4", "TEP7", "MRF3")),
    ("products_using", "um what do we build that needs the label printer", products("PRF4", "TEP7", "FEP2")),
    ("products_using", "where does the rivet gun get used which products", products("TEP7", "FEP2")),
    ("products_using", "okay so which products take part p13645", products("PRF4", "MRF3")),
    ("products_using", "which of our products get an end plug", products("TEP7", "FEP2")),
    ("products_using", "what products is the frame fixture used for", products("PRF4", "MRF3")),
    # loose_step 6
    ("loose_step", "on PRF4 the bit where the wires get clipped into the end caps which step is that",
     {"all": ["Assemble cage"]}),
    ("loose_step", "TEP7 the part where we yank on the pole to check the lock holds whats that operation called",
     {"all": ["Lock pull test"]}),
    ("loose_step", "FEP2 when we blow the foam sleeve onto the pole what tool is that",
     {"all": ["air grip gun"]}),
    ("loose_step", "on MRF3 where you squash the little bead into the axle what tool do i grab",
     {"all": ["crimping pliers"]}),
    ("loose_step", "PRF4 the step where the washers go either side of the cage what step is it",
     {"all": ["Slide cage onto axle"]}),
    ("loose_step", "the glue job on the fibreglass pole what parts go into that one",
     {"ids": ["p13657", "p13658"]}),
    # part_ref 5
    ("part_ref", "what is p13646 for", {"all": ["threaded insert"]}),
    ("part_ref", "how many of part p13643 go in", {"pattern": r"\b(5|five)\b"}),
    ("part_ref", "um what is part p13658", {"all": ["epoxy adhesive"]}),
    ("part_ref", "which step on TEP7 uses p13650", {"all": ["Fit twist-lock cam"]}),
    ("part_ref", "on the mini roller MRF3 how many p13644 do we fit", {"pattern": r"\b(1|one)\b", "none": ["2 nylon washers"]}),
    # refuse 8
    ("refuse", "how long does a whole MRF3 take", {"refuse": True}),
    ("refuse", "um on the mini roller frame how many seconds is the crimp axle stop step", {"refuse": True}),
    ("refuse", "what torque do we set the push nut driver to", {"refuse": True}),
    ("refuse", "what colour is the handle grip on PRF4 supposed to be", {"refuse": True}),
    ("refuse", "who supplies the fibreglass pole sections", {"refuse": True}),
    ("refuse", "okay so how many TEP7 are we meant to build per shift", {"refuse": True}),
    ("refuse", "whats the rated load in newtons for the TEP7 pull test", {"refuse": True}),
    ("refuse", "whats the first step on the KRP8 sash brush", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, question, expect in Q:
            f.write(json.dumps({"category": cat, "question": question, "expect": expect}) + "\n")
    print(len(Q))
