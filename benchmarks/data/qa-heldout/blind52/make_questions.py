"""Write questions.jsonl of the blind52 held-out set (run from this folder).

    python make_questions.py

Expectations follow the committed documents in docs/ (times in seconds as the knowledge base stores them).
Questions are written as a supervisor's phone call, transcribed (no punctuation, fillers, repeats).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

WDM3_TOOLS = ["assembly stand", "bearing press", "shaft guide", "seal press", "torque wrench", "spring pliers",
              "load test rig"]
RWS2_TOOLS = ["bench vise", "basket guide", "seal press", "hex key", "bowl wrench", "cordless screwdriver",
              "pressure test bench"]
TTA6_TOOLS = ["holding fixture", "piston sleeve", "crimping tool", "seal press", "torque wrench",
              "oil filling pump", "stroke test rig"]
SPI8_TOOLS = ["inlet fixture", "pin press", "crimping tool", "seal roller", "torque wrench", "insulation tester"]
WDM3_PARTS = ["p5501", "p5502", "p5503", "p5504", "p5505", "p5507", "p5508", "p5509"]
RWS2_PARTS = ["p5511", "p5512", "p5513", "p5514", "p5515", "p5516", "p5505"]
TTA6_PARTS = ["p5521", "p5522", "p5523", "p5524", "p5525", "p5526", "p5527", "p5528", "p5529"]
SPI8_PARTS = ["p5531", "p5532", "p5533", "p5534", "p5535", "p5536"]


def products(yes: list[str], no: list[str]) -> dict:
    """Whole-word product IDs: every one in yes named, none of no."""
    look = "".join(rf"(?=.*\b{p}\b)" for p in yes)
    return {"pattern": "(?s)" + look, "none": no}


Q = [
    # first_last
    ("first_last", "um so what's the very first thing they do on the winch drum like when they start a WDM3",
     {"all": ["Mount drum shell"]}),
    ("first_last", "ok so basically the strainer the RWS2 one what's the what's the last op on that before it ships",
     {"all": ["Pressure test"]}),
    ("first_last", "and the trim tab actuator um how does that one kick off like what do they do first",
     {"all": ["Clamp actuator housing"]}),
    ("first_last", "so like on the shore power inlet what do they finish up with at the very end",
     {"all": ["Continuity test"]}),
    ("first_last", "um TTA6 what's the final final step there the one that closes it out",
     {"all": ["Stroke test"]}),
    ("first_last", "yeah so for the raw water strainer where do they start what's job number one",
     {"all": ["Clamp strainer body"]}),
    # product_tools
    ("product_tools", "um can you give me like every tool they need for the winch drum the whole list of them",
     {"all": WDM3_TOOLS}),
    ("product_tools", "so basically what tools does the guy need at the station for RWS2 all of them not just some",
     {"all": RWS2_TOOLS}),
    ("product_tools", "what um what tooling goes into building the trim tab actuator like everything start to finish",
     {"all": TTA6_TOOLS}),
    ("product_tools", "ok so the shore power inlet SPI8 what tools tools are used on it altogether",
     {"all": SPI8_TOOLS}),
    ("product_tools", "um is there like a seal press used anywhere on the shore power inlet or not",
     {"yes": False}),
    # product_parts
    ("product_parts", "what parts go into the winch drum like all the part numbers for WDM3",
     {"ids": WDM3_PARTS}),
    ("product_parts", "so um the raw water strainer give me the full parts list with the numbers",
     {"ids": RWS2_PARTS}),
    ("product_parts", "yeah I need every part that goes in the TTA6 every single one",
     {"ids": TTA6_PARTS}),
    ("product_parts", "and for the shore power inlet what parts do we have to stock like the whole bill",
     {"ids": SPI8_PARTS}),
    # before_after
    ("before_after", "what all has to be done before they can bolt the end cap on the winch drum like everything ahead of that",
     {"all": ["Mount drum shell", "Press main bearings", "Insert drive shaft", "Fit lip seal"],
      "none": ["Fit pawl spring", "Load test"]}),
    ("before_after", "so after the lip seal goes in on WDM3 what's the next thing they do right after",
     {"all": ["Bolt end cap"], "none": ["Insert drive shaft", "Press main bearings"]}),
    ("before_after", "um the screw the lid step on the strainer what needs to be finished right before it directly",
     {"all": ["Install drain plug", "Mount sight bowl"], "none": ["Pressure test"]}),
    ("before_after", "so once they've got the bowl gasket in on RWS2 what comes after that like everything that follows it",
     {"all": ["Mount sight bowl", "Screw lid", "Pressure test"],
      "none": ["Insert basket", "Install drain plug", "Clamp strainer body"]}),
    ("before_after", "before they crimp the coil leads on the trim tab actuator what has to be done already",
     {"all": ["Insert hydraulic piston", "Mount solenoid coil"], "none": ["Fit rod seal", "Stroke test"]}),
    ("before_after", "um what has to happen just before the oil gets filled on TTA6 the step right before",
     {"all": ["Bolt mounting bracket"], "none": ["Stroke test"]}),
    ("before_after", "on the shore power inlet what do they do after the cable lugs are crimped like the next step after",
     {"all": ["Fit weather seal"], "none": ["Insert contact pins", "Mount inlet housing"]}),
    # times
    ("times", "how long does step 5 take on the winch drum the the end cap one",
     {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "so basically what's the total time for the whole WDM3 all the steps added up",
     {"pattern": r"\b530\b|8\s*min\w*\s*(and\s*)?50"}),
    ("times", "the pressure test on the strainer um how many seconds is that one",
     {"pattern": r"\b90\b"}),
    ("times", "whats the total work content on RWS2 like if you add every op up",
     {"pattern": r"\b275\b"}),
    ("times", "how long do they spend putting the contact pins in on SPI8 roughly",
     {"pattern": r"\b90\b|1\.5\s*min"}),
    ("times", "and the shore power inlet all together how long is it the complete build time",
     {"pattern": r"\b385\b"}),
    ("times", "um the part where they slide the shaft through on the winch drum how long does that take",
     {"pattern": r"\b45\b"}),
    # counts
    ("counts", "how many steps is the winch drum routing like how many ops total",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "so um how many steps does the trim tab actuator have in it",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many different tools do they use on the strainer RWS2",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "the shore power inlet how many different parts like distinct parts go into it",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "um how many different tools does the TTA6 need like count them for me",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many of the M6 screws go into one winch drum",
     {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "which products use the torque wrench like which ones need it",
     products(["wdm3", "tta6", "spi8"], ["rws2"])),
    ("products_using", "um where do we use the seal press what products is that on",
     products(["wdm3", "rws2", "tta6"], ["spi8"])),
    ("products_using", "so the crimping tool which of our products use that one",
     products(["tta6", "spi8"], ["wdm3", "rws2"])),
    ("products_using", "what products is p5505 used in like which builds take it",
     products(["wdm3", "rws2"], ["tta6", "spi8"])),
    ("products_using", "which products need the M6 screws um all of them that use those",
     products(["wdm3", "rws2"], ["tta6", "spi8"])),
    ("products_using", "the holding fixture which products actually use it",
     products(["tta6"], ["wdm3", "rws2", "spi8"])),
    # loose_step
    ("loose_step", "the bit where the lip seal gets pressed in on the winch drum which step is that",
     {"all": ["Fit lip seal"]}),
    ("loose_step", "on the strainer the part where they screw the plug in at the bottom what tool do they use for that",
     {"all": ["hex key"]}),
    ("loose_step", "on the trim tab thing when they put the oil in um what do they use to do it",
     {"all": ["oil filling pump"]}),
    ("loose_step", "um on SPI8 when they roll the seal into the groove what tool is that",
     {"all": ["seal roller"]}),
    ("loose_step", "on the winch drum the step where the pawl and the little spring go in what parts is that",
     {"ids": ["p5508", "p5509"]}),
    ("loose_step", "um the RWS2 where they turn the see-through bowl on which step is that one",
     {"all": ["Mount sight bowl"]}),
    # part_ref
    ("part_ref", "what is p5524 like what's that part",
     {"all": ["solenoid coil"]}),
    ("part_ref", "how many of p5532 go in per unit",
     {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "um part p5514 what step uses that one",
     {"all": ["Install drain plug"]}),
    ("part_ref", "p5528 how many of those do we need for one",
     {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "whats p5502 and which product is it in",
     {"all": ["main roller bearing"], "pattern": r"\bwdm3\b"}),
    # refuse
    ("refuse", "how long does the stroke test take on the trim tab actuator", {"refuse": True}),
    ("refuse", "um whats the total cycle time for the TTA6 like the whole thing", {"refuse": True}),
    ("refuse", "what torque do they tighten the end cap screws to on the winch drum", {"refuse": True}),
    ("refuse", "who's the supplier for the contact pins on the shore power inlet", {"refuse": True}),
    ("refuse", "what grade of hydraulic oil goes in the trim tab actuator like the viscosity", {"refuse": True}),
    ("refuse", "whats the cycle time for the anchor windlass AWX9", {"refuse": True}),
    ("refuse", "so how much does the drive shaft on the winch drum cost us per piece", {"refuse": True}),
    ("refuse", "how many operators do they put on the shore power inlet line", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
