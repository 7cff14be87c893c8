"""Write questions.jsonl of the blind241 held-out set (run from this folder). Expectations follow
the documents in docs/ and what `kb show` prints (times in seconds as stored)."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*names):
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{n}\b)" for n in names)


Q = [
    # first_last
    ("first_last", "what is first thing to do on GMB6 gimbal?", {"all": ["Mount battery pack"]}),
    ("first_last", "bhd9 ball head, which operation come last?", {"all": ["Load hold test"]}),
    ("first_last", "FVH4 start with what step", {"all": ["Set base bowl"]}),
    ("first_last", "final operation for the geared head PTH5 please", {"all": ["Backlash check"]}),
    ("first_last", "How we end the gimbal GMB6 assembly?", {"all": ["Calibrate axes"]}),
    ("first_last", "pth5 the very first operation is?", {"all": ["Clamp base plate"]}),
    # product_tools
    ("product_tools", "which tools I need for GMB6?",
     {"all": ["assembly fixture", "torque driver", "motor alignment jig", "soldering iron", "cable hook", "calibration rig"]}),
    ("product_tools", "tool list for ball head BHD9",
     {"all": ["housing nest", "grease syringe", "soft-jaw pliers", "ring press", "torque driver", "hex key", "load test stand"]}),
    ("product_tools", "FVH4 what tools are used, all of them",
     {"all": ["assembly fixture", "cartridge press", "grease syringe", "spring hook", "electric screwdriver", "hex key", "torque gauge"]}),
    ("product_tools", "tools needed for build the PTH5 head?",
     {"all": ["head fixture", "gear press", "grease syringe", "hex key", "torque driver", "dial gauge"]}),
    ("product_tools", "the operator on gimbal gmb6 line, what equipment he must have at the bench",
     {"all": ["assembly fixture", "torque driver", "motor alignment jig", "soldering iron", "cable hook", "calibration rig"]}),
    # product_parts
    ("product_parts", "what parts go in GMB6", {"ids": ["p1960", "p1961", "p1962", "p1963", "p1964", "p1965", "p1966"]}),
    ("product_parts", "bhd9 part numbers all please", {"ids": ["p1967", "p1968", "p1969", "p1970", "p1971", "p1972"]}),
    ("product_parts", "which components the FVH4 need?", {"ids": ["p1965", "p1971", "p1973", "p1974", "p1975", "p1976"]}),
    ("product_parts", "give me parts list of PTH5", {"ids": ["p1970", "p1972", "p1977", "p1978", "p1979"]}),
    # before_after
    ("before_after", "GMB6: what has to be done directly before we connect the motor cables?",
     {"all": ["Solder control board", "Attach tilt motor"], "none": ["Calibrate axes", "Install pan motor"]}),
    ("before_after", "BHD9 after insert ball stud, what is next?",
     {"all": ["Tighten retaining screws"], "none": ["Load hold test", "Clamp housing"]}),
    ("before_after", "In PTH5 which steps must be finish before fit clamp knob, all of them",
     {"all": ["Clamp base plate", "Insert worm gears", "Grease gear train", "Fit crank handles", "Bolt gearbox covers"],
      "none": ["Backlash check"]}),
    ("before_after", "gmb6 what comes after solder the control board?",
     {"all": ["Connect motor cables"], "none": ["Install pan motor", "Attach roll motor"]}),
    ("before_after", "For BHD9 is it allowed to fit the friction rings before greasing the socket?", {"yes": True}),
    ("before_after", "GMB6 tilt motor, does it need to wait until control board is soldered?", {"yes": False}),
    ("before_after", "fvh4 what step is just before the drag test",
     {"all": ["Mount quick-release clamp"], "none": ["Attach pan bar"]}),
    # times
    ("times", "how long is step 4 in GMB6", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "BHD9 total time?", {"pattern": r"\b245\b"}),
    ("times", "PTH5 how much time the whole assembly take", {"pattern": r"\b660\b|\b11 min"}),
    ("times", "time for greasing gear train on pth5?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "GMB6 all steps together, how many seconds", {"pattern": r"\b530\b"}),
    ("times", "how many second the load test take in BHD9", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "duration of step 5 of PTH5", {"pattern": r"\b150\b|\b2\.5 min"}),
    # counts
    ("counts", "how many steps in GMB6", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "number of operations for BHD9?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different part numbers FVH4 has?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "pth5 how many different tools in total", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "fvh4 video head has how many steps", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many kind of tools BHD9 is using", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "which products use the torque driver?", {"pattern": prods("gmb6", "bhd9", "pth5"), "none": ["fvh4"]}),
    ("products_using", "grease syringe is needed on what products", {"pattern": prods("bhd9", "fvh4", "pth5"), "none": ["gmb6"]}),
    ("products_using", "where we use the hex key, in which products", {"pattern": prods("bhd9", "fvh4", "pth5"), "none": ["gmb6"]}),
    ("products_using", "assembly fixture — for which products?", {"pattern": prods("gmb6", "fvh4"), "none": ["bhd9", "pth5"]}),
    ("products_using", "p1972 screws go into which products", {"pattern": prods("bhd9", "pth5"), "none": ["gmb6", "fvh4"]}),
    ("products_using", "what products contain p1965", {"pattern": prods("gmb6", "fvh4"), "none": ["bhd9", "pth5"]}),
    # loose_step
    ("loose_step", "gimbal GMB6, the step where motor wires get plugged to the board — which tool for that?",
     {"all": ["cable hook"]}),
    ("loose_step", "BHD9 when we put the ball into the socket, what tool?", {"all": ["soft-jaw pliers"]}),
    ("loose_step", "fvh4: in which step the spring is hooked in?", {"all": ["Fit counterbalance spring"]}),
    ("loose_step", "on PTH5 when the gearbox covers get screwed, which screws and how many?",
     {"ids": ["p1972"], "pattern": r"\b6\b|\bsix\b"}),
    ("loose_step", "GMB6 the soldering job, what part is soldered there?", {"ids": ["p1966"]}),
    ("loose_step", "bhd9, the op where knob is threaded in side of housing, what op number is it?",
     {"pattern": r"\b60\b"}),
    # part_ref
    ("part_ref", "what is p1969?", {"all": ["friction ring"]}),
    ("part_ref", "how many p1974 go in FVH4?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p1978 is used in which step?", {"all": ["Insert worm gears"]}),
    ("part_ref", "what for is part p1961", {"all": ["battery pack"]}),
    ("part_ref", "how many of p1972 in the PTH5", {"pattern": r"\b6\b|\bsix\b"}),
    # refuse (no part ID in these)
    ("refuse", "how long does the drag test take on FVH4?", {"refuse": True}),
    ("refuse", "what torque in Nm for the retaining screws on BHD9?", {"refuse": True}),
    ("refuse", "what is the price of the battery pack for GMB6?", {"refuse": True}),
    ("refuse", "who is supplier of the worm gears of PTH5?", {"refuse": True}),
    ("refuse", "FVH4 total assembly time how much?", {"refuse": True}),
    ("refuse", "which type of grease we use in BHD9 socket?", {"refuse": True}),
    ("refuse", "how many GMB6 gimbals are made per shift?", {"refuse": True}),
    ("refuse", "max camera weight the PTH5 head can carry?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
