"""Write questions.jsonl of the blind642 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)^" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


SRT9_TOOLS = ["truck fixture", "arbor press", "circlip pliers", "torque screwdriver", "grease gun", "test track"]
SCD3_TOOLS = ["housing nest", "rod guide", "oil dosing unit", "spring hook", "arbor press", "circlip pliers",
              "torque screwdriver", "damper test rig"]
HRT8_TOOLS = ["truck fixture", "arbor press", "hex key", "circlip pliers", "torque wrench", "grease gun", "test track"]
SSB5_TOOLS = ["cylinder cradle", "rod guide", "oil dosing unit", "arbor press", "clip press", "damper test rig"]

Q = [
    # first_last
    ("first_last", "What's the first thing you do when building an SRT9?", {"all": ["Clamp truck body"]}),
    ("first_last", "Which operation finishes off the SRT9 roller truck?", {"all": ["Rolling test"]}),
    ("first_last", "How does assembly of the SCD3 start?", {"all": ["Load damper housing"]}),
    ("first_last", "what's the final step on the soft-close door damper SCD3", {"all": ["Damping test"]}),
    ("first_last", "Which step comes first for the heavy-duty roller truck HRT8?", {"all": ["Clamp base frame"]}),
    ("first_last", "Last operation on SSB5?", {"all": ["Stroke test"]}),
    # product_tools
    ("product_tools", "Which tools do I need to assemble the SRT9?",
     {"all": SRT9_TOOLS, "none": ["hex key", "torque wrench"]}),
    ("product_tools", "List every tool used on the SCD3 damper.",
     {"all": SCD3_TOOLS, "none": ["hex key", "grease gun"]}),
    ("product_tools", "What tooling does the HRT8 call for?",
     {"all": HRT8_TOOLS, "none": ["torque screwdriver", "clip press"]}),
    ("product_tools", "What equipment has to be at the station to build a soft-stop buffer SSB5?",
     {"all": SSB5_TOOLS, "none": ["spring hook", "housing nest"]}),
    ("product_tools", "Does the SCD3 need a grease gun anywhere?", {"yes": False}),
    # product_parts
    ("product_parts", "What parts go into the SRT9?",
     {"ids": ["p16040", "p16041", "p16042", "p16043", "p16044", "p16045", "p16046", "p16047"]}),
    ("product_parts", "Give me the full parts list for SCD3.",
     {"ids": ["p16048", "p16049", "p16050", "p16051", "p16052", "p16044", "p16053", "p16047"]}),
    ("product_parts", "Which components does the heavy-duty roller truck use?",
     {"ids": ["p16054", "p16055", "p16045", "p16056", "p16043", "p16044", "p16057", "p16047"]}),
    ("product_parts", "what parts do I need to pick for one SSB5 buffer",
     {"ids": ["p16058", "p16050", "p16051", "p16059"]}),
    # before_after
    ("before_after", "On the SRT9, what has to be done directly before the mounting plate goes on?",
     {"all": ["Screw in adjustment bolt", "Grease axles"], "none": ["Rolling test"]}),
    ("before_after", "For SRT9, which step comes straight after pressing the wheel bearings?",
     {"all": ["Mount wheels on axles"], "none": ["Screw in adjustment bolt", "Grease axles"]}),
    ("before_after", "On the SCD3, what waits directly on hooking the return spring?",
     {"all": ["Mount catch lever"], "none": ["Press end seal", "Damping test"]}),
    ("before_after", "Which operations all have to be finished before the end seal can be pressed into the SCD3?",
     {"all": ["Load damper housing", "Insert piston rod", "Fill damping oil"],
      "none": ["Hook return spring", "Mount catch lever"]}),
    ("before_after", "What does step 5 of the HRT8 depend on directly?",
     {"all": ["Screw in height adjuster", "Mount steel rollers"], "none": ["Grease rollers", "Load test"]}),
    ("before_after", "Before the steel rollers can go onto the HRT8, what has to be done first, all of it?",
     {"all": ["Clamp base frame", "Press axle bushings"], "none": ["Screw in height adjuster", "Attach load plate"]}),
    ("before_after", "In the SSB5, what's the next step once the oil has been filled?",
     {"all": ["Seal cylinder end"], "none": ["Snap on mounting clips", "Stroke test"]}),
    # times
    ("times", "How long does pressing the wheel bearings take on the SRT9?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "What's the total assembly time for one SRT9?", {"pattern": r"\b455\b"}),
    ("times", "How long is step 7 of SRT9?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "time for step 3 of the SCD3?", {"pattern": r"\b40\b"}),
    ("times", "If you add up every operation of the SCD3, how much time is that?", {"pattern": r"\b240\b|\b4\s*min"}),
    ("times", "How long does the stroke test on the SSB5 run?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "What's the overall work content of the soft-stop buffer SSB5 in seconds?", {"pattern": r"\b295\b"}),
    # counts
    ("counts", "How many steps are there in the SRT9 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations does the SCD3 have?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does the HRT8 need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct parts are in the SSB5?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many nylon wheels go on one SRT9?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "how many tools are used to build the SSB5", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "Which products use the arbor press?", {"pattern": products("srt9", "scd3", "hrt8", "ssb5")}),
    ("products_using", "What products need circlip pliers?",
     {"pattern": products("srt9", "scd3", "hrt8"), "none": ["SSB5"]}),
    ("products_using", "Which of our products is the grease gun used on?",
     {"pattern": products("srt9", "hrt8"), "none": ["SCD3", "SSB5"]}),
    ("products_using", "The damper test rig, which products go on it?",
     {"pattern": products("scd3", "ssb5"), "none": ["SRT9", "HRT8"]}),
    ("products_using", "Which products use part p16044?",
     {"pattern": products("srt9", "scd3", "hrt8"), "none": ["SSB5"]}),
    ("products_using", "Which products have the return spring in them?",
     {"pattern": products("scd3", "ssb5"), "none": ["SRT9", "HRT8"]}),
    # loose_step
    ("loose_step", "On the SRT9, what tool is used when the height adjustment bolt gets screwed in?",
     {"all": ["torque screwdriver"], "none": ["hex key"]}),
    ("loose_step", "On the SCD3, which tool is used for putting in the damping oil?", {"all": ["oil dosing unit"]}),
    ("loose_step", "What part goes in during the HRT8 step where the frame gets its bushings?", {"ids": ["p16055"]}),
    ("loose_step", "On the SSB5, which step number is the one where the clips get snapped on?",
     {"pattern": r"\b5\b|\bfive\b"}),
    ("loose_step", "How long does the part of the SCD3 job where the catch lever is fitted take?",
     {"pattern": r"\b35\b"}),
    ("loose_step", "How long is the bit on the SSB5 where the seal gets pressed into the cylinder?",
     {"pattern": r"\b30\b"}),
    # part_ref
    ("part_ref", "What is p16055 used for?", {"all": ["bushing"]}),
    ("part_ref", "How many of part p16056 does one HRT8 take?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "What's p16058?", {"all": ["damper cylinder"]}),
    ("part_ref", "Which step of the SCD3 uses p16053?",
     {"pattern": r"Screw on mounting bracket|\bstep 7\b|\bop\.?\s*70\b"}),
    ("part_ref", "How many p16047 screws does the SRT9 need?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "How long does it take to grease the rollers on the HRT8?", {"refuse": True}),
    ("refuse", "What's the total assembly time for the heavy-duty roller truck?", {"refuse": True}),
    ("refuse", "What torque do the M4 screws on the SRT9 mounting plate get tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the nylon wheels for the SRT9?", {"refuse": True}),
    ("refuse", "What viscosity of silicone oil goes into the SCD3?", {"refuse": True}),
    ("refuse", "How much does a finished SSB5 weigh?", {"refuse": True}),
    ("refuse", "How many SCD3 dampers do we build per shift?", {"refuse": True}),
    ("refuse", "What closing time does the SCD3 have to reach to pass the damping test?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for category, question, expect in Q:
            f.write(json.dumps({"category": category, "question": question, "expect": expect}) + "\n")
    print(len(Q), "questions")
