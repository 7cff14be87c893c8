"""Write questions.jsonl of the blind349 held-out set (run from this folder).

Expectations follow the committed documents as `kb show <ID> --json` prints them (times in seconds).
Products with several answers are checked by whole-word look-aheads, so no product ID can match
inside another; `none` names what a correct answer must not name.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids: str) -> str:
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "Name the first operation when building the FBK38 focus block.", {"all": ["Clamp focus housing"]}),
    ("first_last", "Which step closes out the FBK38 routing?", {"all": ["Travel test"]}),
    ("first_last", "What does the operator start with on the SCP62 stage clip?", {"all": ["Seat clip post"]}),
    ("first_last", "SCP62: what's the final operation on the sheet?", {"all": ["Pack clip"]}),
    ("first_last", "State the opening step of the FBC15 assembly instruction.", {"all": ["Mount focus bracket"]}),
    ("first_last", "What is the last thing done to an SCX9 clip before it leaves the bench?", {"all": ["Apply lot label"]}),
    # product_tools
    ("product_tools", "Name every tool needed to assemble FBK38.",
     {"all": ["block fixture", "arbor press", "grease dispenser", "alignment pin", "torque driver",
              "gear tweezers", "tension wrench", "dial indicator"]}),
    ("product_tools", "Which tools does the SCP62 routing sheet call for?",
     {"all": ["riveting nest", "rivet press", "bending gauge", "torque driver", "assembly tweezers",
              "force gauge", "label printer"]}),
    ("product_tools", "List the tooling an operator has to have at hand for FBC15.",
     {"all": ["bracket fixture", "arbor press", "grease dispenser", "alignment pin", "hex key", "label printer"]}),
    ("product_tools", "what tools go into building the SCX9 stage clip",
     {"all": ["bench vise", "torque driver", "assembly tweezers", "force gauge", "label printer"]}),
    ("product_tools", "Do you need a torque driver anywhere on FBC15?", {"yes": False}),
    # product_parts
    ("product_parts", "Name all the parts that go into FBK38, with their numbers.",
     {"ids": ["p11160", "p11161", "p11162", "p11163", "p11164", "p11165", "p11166", "p11167", "p11168"]}),
    ("product_parts", "Which parts are used on the SCP62 clip?",
     {"ids": ["p11169", "p11170", "p11171", "p11172", "p11173", "p11174"]}),
    ("product_parts", "State every part number in the FBC15 bill of materials.",
     {"ids": ["p11175", "p11176", "p11163", "p11177", "p11178", "p11166", "p11168"] + ["p11174"]}),
    ("product_parts", "What components does one SCX9 consume?",
     {"ids": ["p11179", "p11166", "p11172", "p11173", "p11174"]}),
    # before_after
    ("before_after", "What has to be finished immediately before the tension collar on FBK38 can be adjusted?",
     {"all": ["Mount rack slide", "Fit fine focus worm"], "none": ["Fit focus knobs", "Travel test"]}),
    ("before_after", "Going all the way back to the start, which steps must be complete before the fine focus worm goes into FBK38?",
     {"all": ["Clamp focus housing", "Press shaft bushings", "Grease bushings", "Insert coarse shaft"],
      "none": ["Mount rack slide", "Adjust tension collar"]}),
    ("before_after", "Can the FBK38 rack slide be mounted before the coarse shaft has gone in?", {"yes": True}),
    ("before_after", "On SCP62, does threading the thumb screw have to wait until the leaf tip is bent?", {"yes": False}),
    ("before_after", "Name everything that comes after fitting the pivot screws on SCX9, directly or later on.",
     {"all": ["Fit rubber tips", "Measure holding force", "Apply lot label"], "none": ["Fit thumb screw", "Clamp clip arm"]}),
    ("before_after", "In the FBC15 instruction, which operation comes just before the focus knob is pressed on?",
     {"all": ["Screw stop plate"], "none": ["Apply lot label"]}),
    ("before_after", "Which steps must already be done on SCX9 before anyone measures the holding force?",
     {"all": ["Fit thumb screw", "Fit rubber tips"], "none": ["Apply lot label"]}),
    # times
    ("times", "How long does step 5 of FBK38 take?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "State the total assembly time for one FBK38.", {"pattern": r"\b640\b"}),
    ("times", "How many seconds are allowed for the clamp force check on SCP62?", {"pattern": r"\b35\b"}),
    ("times", "Total time to build one SCP62 clip?", {"pattern": r"\b150\b|\b2\.5 min"}),
    ("times", "What time is given for measuring the holding force of the SCX9?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "Add up the SCX9 step times: how long is the whole job?", {"pattern": r"\b180\b|\b3 min"}),
    ("times", "How long does op 20 on the SCP62 sheet take?", {"pattern": r"\b28\b"}),
    # counts
    ("counts", "How many steps are in the FBK38 routing?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "Count the operations on the SCP62 routing sheet.", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does SCX9 need?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many M2 screws go into a single FBK38?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many distinct parts does the FBC15 focus block use?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many rubber tips get fitted on an SCX9?", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?",
     {"pattern": prods("FBK38", "SCP62", "SCX9"), "none": ["FBC15"]}),
    ("products_using", "Name the products that need the arbor press.",
     {"pattern": prods("FBK38", "FBC15"), "none": ["SCP62", "SCX9"]}),
    ("products_using", "Where does the label printer get used? Give the products.",
     {"pattern": prods("SCP62", "FBC15", "SCX9"), "none": ["FBK38"]}),
    ("products_using", "Which products is part p11166 built into?",
     {"pattern": prods("FBK38", "FBC15", "SCX9"), "none": ["SCP62"]}),
    ("products_using", "Which of our products take the rubber tip p11173?",
     {"pattern": prods("SCP62", "SCX9"), "none": ["FBK38", "FBC15"]}),
    ("products_using", "Which products call for focus grease?",
     {"pattern": prods("FBK38", "FBC15"), "none": ["SCP62", "SCX9"]}),
    # loose_step
    ("loose_step", "On FBK38, which step is the one where the drag of the coarse motion gets set?",
     {"all": ["tension collar"]}),
    ("loose_step", "Which tool do I use on SCP62 for the bit where the spring leaf is riveted onto the post?",
     {"all": ["rivet press"]}),
    ("loose_step", "On SCX9, what tool is used when the little rubber caps go on the ends of the arm?",
     {"all": ["assembly tweezers"]}),
    ("loose_step", "For FBC15, which part goes in at the step where grease is brushed on the rack?",
     {"ids": ["p11163"]}),
    ("loose_step", "On FBK38, how long is the step where the knobs get pressed onto the shaft ends?",
     {"pattern": r"\b35\b"}),
    ("loose_step", "What is the operation called on SCP62 where the clip goes into its bag?",
     {"all": ["Pack clip"]}),
    # part_ref
    ("part_ref", "What is p11167 used for?", {"all": ["tension collar", "FBK38"]}),
    ("part_ref", "How many of part p11161 does one FBK38 need?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "What is part p11178?", {"all": ["stop plate"]}),
    ("part_ref", "Which step uses p11171, and on which product?", {"all": ["Rivet spring leaf", "SCP62"]}),
    ("part_ref", "p11179: what is it, and which product is it on?", {"all": ["clip arm", "SCX9"]}),
    # refuse
    ("refuse", "How long does it take to assemble an FBC15?", {"refuse": True}),
    ("refuse", "What torque should the driver be set to for the FBK38 rack slide screws?", {"refuse": True}),
    ("refuse", "Who supplies the rubber tips for the stage clips?", {"refuse": True}),
    ("refuse", "What clamping force does an SCP62 clip have to reach to pass?", {"refuse": True}),
    ("refuse", "What is the maximum backlash allowed in the FBK38 travel test?", {"refuse": True}),
    ("refuse", "How many SCX9 clips are built per shift?", {"refuse": True}),
    ("refuse", "What does one FBK38 focus block cost?", {"refuse": True}),
    ("refuse", "At what angle, in degrees, is the SCP62 leaf tip bent?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    print(len(Q))
