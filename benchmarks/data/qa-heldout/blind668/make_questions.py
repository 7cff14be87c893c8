"""Write questions.jsonl of the blind668 held-out set (run from this folder).

Questions are typed as a shift lead would dictate them to a voice assistant: no punctuation,
fillers, numbers sometimes in words. Expectations follow the documents in docs/ as
`kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*want):
    """A pattern that needs every product in `want` as a whole word, in any order."""
    return "".join(rf"(?=[\s\S]*\b{p}\b)" for p in want)


ALL = ("RPS38", "ESP72", "CRS46", "RSC83")


def only(*want):
    return {"pattern": products(*want), "none": [p for p in ALL if p not in want]}


Q = [
    # first_last
    ("first_last", "um whats the very first thing you do on rps38", {"all": ["Clamp spindle"]}),
    ("first_last", "ok so on the enduro spindle esp72 what op do we wrap up with", {"all": ["Spin check"]}),
    ("first_last", "crs46 like where do i even start", {"all": ["Load spring carrier"]}),
    ("first_last", "and the last job before crs46 is done is what", {"all": ["Release force check"], "none": ["Rivet cover plate"]}),
    ("first_last", "first operation for the dual release spring rsc83", {"all": ["Clamp spring housing"]}),
    ("first_last", "uh what finishes off rsc83", {"all": ["Release force check"]}),
    # product_tools
    ("product_tools", "what tools do i need on the bench for rps38 all of them",
     {"all": ["soft-jaw vise", "bearing press", "seal driver", "grease gun", "assembly sleeve", "torque wrench", "spin test rig"],
      "none": ["bushing driver", "hex driver"]}),
    ("product_tools", "um can you list every tool for the enduro pedal spindle",
     {"all": ["soft-jaw vise", "bearing press", "bushing driver", "seal driver", "assembly sleeve", "torque wrench", "spin test rig"],
      "none": ["grease gun", "arbor press"]}),
    ("product_tools", "which tools does the cleat retention spring take",
     {"all": ["spring fixture", "arbor press", "spring hook", "hex driver", "rivet press", "force gauge"],
      "none": ["laser marker", "torque wrench"]}),
    ("product_tools", "like what tooling has to be at the station to build rsc83",
     {"all": ["spring fixture", "spring hook", "arbor press", "torque wrench", "laser marker", "force gauge"],
      "none": ["hex driver", "rivet press"]}),
    ("product_tools", "tools for esp72 give me the whole lot",
     {"all": ["soft-jaw vise", "bearing press", "bushing driver", "seal driver", "assembly sleeve", "torque wrench", "spin test rig"],
      "none": ["grease gun"]}),
    # product_parts
    ("product_parts", "what parts go into rps38 every one of them", {"ids": ["p16480", "p16481", "p16482", "p16483", "p16484", "p16485"]}),
    ("product_parts", "uh parts list for esp72 please", {"ids": ["p16486", "p16481", "p16487", "p16488", "p16483", "p16489", "p16490"]}),
    ("product_parts", "so what do i have to pick from stores to build a crs46", {"ids": ["p16491", "p16492", "p16493", "p16494", "p16495", "p16496", "p16497"]}),
    ("product_parts", "which components does the rsc83 spring use", {"ids": ["p16498", "p16493", "p16492", "p16494"]}),
    # before_after
    ("before_after", "on rps38 what has to be finished right before we grease the bearings",
     {"all": ["Press needle bearing", "Fit dust seal"], "none": ["Insert spindle", "Tighten lock nut", "Spin test"]}),
    ("before_after", "rps38 step six um everything that has to be done before it all the way back",
     {"all": ["Clamp spindle", "Press cartridge bearing", "Press needle bearing", "Fit dust seal", "Grease bearings"],
      "none": ["Tighten lock nut", "Spin test"]}),
    ("before_after", "esp72 once op ten is done what can start next",
     {"all": ["Press cartridge bearings", "Drive bushing"], "none": ["Tighten end bolt", "Spin check"]}),
    ("before_after", "what do we need done before inserting the spindle on esp72",
     {"all": ["Drive bushing", "Fit dust seals"], "none": ["Tighten end bolt", "Spin check"]}),
    ("before_after", "crs46 after the spring preload is set whats next",
     {"all": ["Rivet cover plate"], "none": ["Hook spring coils", "Fit tension screw", "Insert pivot axle"]}),
    ("before_after", "on crs46 does the tension screw have to wait until the spring coils are hooked on", {"yes": False}),
    ("before_after", "rsc83 whats the step just before the pivot axle gets pressed",
     {"all": ["Set spring coils"], "none": ["Fit tension screw", "Mark tension scale", "Release force check"]}),
    # times
    ("times", "how long is step seven on rps38", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "um total time for one rps38 start to finish", {"pattern": r"\b455\b"}),
    ("times", "esp72 the bushing one how many seconds is that", {"pattern": r"\b45\b"}),
    ("times", "whats the whole cycle for esp72 added up", {"pattern": r"\b390\b|\b6\.5\s*min"}),
    ("times", "esp72 op sixty how long does it take", {"pattern": r"\b75\b|\b1\.25\s*min"}),
    ("times", "on rsc83 how long do they get for the release force check", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "rsc83 all steps together how much time is that", {"pattern": r"\b270\b|\b4\.5\s*min"}),
    # counts
    ("counts", "how many steps in rps38", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "how many different tools does esp72 need", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "crs46 how many rivets go in", {"pattern": r"\b(2|two)\b"}),
    ("counts", "um rsc83 how many operations is that", {"pattern": r"\b(6|six)\b"}),
    ("counts", "number of distinct tools for crs46", {"pattern": r"\b(6|six)\b"}),
    ("counts", "how many part numbers are on rps38", {"pattern": r"\b(6|six)\b"}),
    # products_using
    ("products_using", "which products use the torque wrench", only("RPS38", "ESP72", "RSC83")),
    ("products_using", "what products is p16481 in", only("RPS38", "ESP72")),
    ("products_using", "uh where do we use the arbor press like which products", only("CRS46", "RSC83")),
    ("products_using", "which builds need part p16493", only("CRS46", "RSC83")),
    ("products_using", "the spin test rig which products go on it", only("RPS38", "ESP72")),
    ("products_using", "what products need a force gauge", only("CRS46", "RSC83")),
    # loose_step
    ("loose_step", "on rps38 the bit where you put grease on the bearings what step number is that",
     {"pattern": r"\b5\b", "all": ["Grease bearings"]}),
    ("loose_step", "esp72 when the end cap goes on what tool do i grab", {"all": ["torque wrench"]}),
    ("loose_step", "crs46 the part where the cover gets riveted on which tool is that", {"all": ["rivet press"]}),
    ("loose_step", "how long is the laser marking on rsc83", {"pattern": r"\b25\b"}),
    ("loose_step", "on crs46 when they hook the coils over the axle which part number is that", {"ids": ["p16493"]}),
    ("loose_step", "rps38 sliding the spindle into the pedal body what tool is used for that", {"all": ["assembly sleeve"]}),
    # part_ref
    ("part_ref", "what is p16482 for", {"all": ["needle bearing"]}),
    ("part_ref", "how many of p16497 do we need", {"pattern": r"\b(2|two)\b"}),
    ("part_ref", "whats p16488", {"all": ["pedal body"]}),
    ("part_ref", "um which step uses p16495", {"all": ["Fit tension screw"]}),
    ("part_ref", "how many p16483 go into one esp72", {"pattern": r"\b(2|two)\b"}),
    # refuse (no part ID in any)
    ("refuse", "how long does a crs46 take altogether", {"refuse": True}),
    ("refuse", "on crs46 how many seconds for riveting the cover plate", {"refuse": True}),
    ("refuse", "what torque do we tighten the lock nut to on rps38", {"refuse": True}),
    ("refuse", "what kind of grease goes on the rps38 bearings", {"refuse": True}),
    ("refuse", "whats the target release force for rsc83 in newtons", {"refuse": True}),
    ("refuse", "who supplies the titanium spindle for esp72", {"refuse": True}),
    ("refuse", "first step on the flat pedal fpx9", {"refuse": True}),
    ("refuse", "um which workstation does the laser marking on rsc83", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
