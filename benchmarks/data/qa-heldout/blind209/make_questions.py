"""Write questions.jsonl of the blind209 held-out set (run from this folder).

Expectations follow the committed documents as `kb show <ID> --json` prints them (times in seconds).
"""

import json
import re
from pathlib import Path

HERE = Path(__file__).resolve().parent


def w(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "What's the very first thing the cell does on the rotary union RTU6?",
     {"pattern": r"load\w* (the )?union housing"}),
    ("first_last", "which operation closes out LVC3", {"all": ["Stroke test"]}),
    ("first_last", "Where does the AGR8 angle gripper sequence start - what's op one?", {"all": ["Load gripper body"]}),
    ("first_last", "Last job on the vacuum generator VGN2 before it leaves the cell?", {"all": ["Vacuum level check"]}),
    ("first_last", "What step finishes off the RTU6 routing?", {"all": ["Leak test"]}),
    ("first_last", "level compensator LVC3: what does the robot do first?", {"all": ["Insert plunger rod"]}),
    # product_tools
    ("product_tools", "I need to provision tooling for the RTU6 rotary union. Which tools does the whole routing call for?",
     {"all": ["housing fixture", "arbor press", "seal installation cone", "circlip pliers", "torque screwdriver",
              "open-end wrench", "leak tester"]}),
    ("product_tools", "Give me every tool the AGR8 gripper needs, fixtures and test gear included.",
     {"all": ["gripper fixture", "seal installation cone", "jaw alignment gauge", "pin punch", "torque screwdriver",
              "force gauge"]}),
    ("product_tools", "what tools go in the tool rack for building VGN2?",
     {"all": ["vise fixture", "arbor press", "torque screwdriver", "open-end wrench", "leak tester", "vacuum gauge"]}),
    ("product_tools", "Which tools does the level compensator take from start to finish?",
     {"all": ["alignment mandrel", "spring compressor", "open-end wrench", "cup wrench", "stroke gauge"]}),
    ("product_tools", "Do we need circlip pliers anywhere on the vacuum generator VGN2?", {"yes": False}),
    # product_parts
    ("product_parts", "List all the part numbers that have to be fed to the cell for one RTU6.",
     {"ids": ["p9482", "p9484", "p9485", "p9483", "p9486", "p9487", "p9480", "p9481"]}),
    ("product_parts", "Which parts make up the level compensator LVC3?",
     {"ids": ["p9488", "p9489", "p9490", "p9492", "p9491", "p9481"]}),
    ("product_parts", "bill of parts for the AGR8 angle gripper, please",
     {"ids": ["p9493", "p9495", "p9494", "p9496", "p9480"]}),
    ("product_parts", "What components does VGN2 consume?", {"ids": ["p9497", "p9498", "p9499", "p9481"]}),
    # before_after
    ("before_after", "What all has to be finished before the rotor shaft can go into the RTU6 housing?",
     {"all": ["Load union housing", "Press ball bearings", "Fit rotary seals"],
      "none": ["Snap retaining ring", "Screw end cap", "Mount push-in fittings", "Leak test"]}),
    ("before_after", "On RTU6, straight after the ball bearings are pressed in, what's the next operation?",
     {"all": ["Insert rotor shaft"], "none": ["Mount push-in fittings", "Load union housing"]}),
    ("before_after", "Which operations on the angle gripper have to wait until the jaws are mounted?",
     {"all": ["Link jaws to piston", "Screw on cover plate", "Grip force test"],
      "none": ["Load gripper body", "Insert piston"]}),
    ("before_after", "For VGN2, what needs to be done before the leak test can run?",
     {"all": ["Clamp ejector body", "Press nozzle insert", "Screw in silencer", "Mount push-in fitting"],
      "none": ["Vacuum level check"]}),
    ("before_after", "Can the robot put the push-in fitting into VGN2 before the nozzle insert has been pressed?",
     {"yes": False}),
    ("before_after", "LVC3 - which step comes immediately before the vacuum cup is screwed on?",
     {"all": ["Tighten hex nuts"], "none": ["Mount push-in fitting", "Stroke test"]}),
    ("before_after", "What are the direct predecessors of the leak test on the rotary union?",
     {"all": ["Screw end cap", "Mount push-in fittings"], "none": ["Snap retaining ring", "Press ball bearings"]}),
    # times
    ("times", "How long does fitting the rotary seals take on RTU6?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "What's the total work content of one rotary union if I add up every step?",
     {"pattern": r"\b440\b|\b7 ?min(utes?)?,? (and )?20 ?s"}),
    ("times", "Op 30 on the level compensator - how many seconds is that?", {"pattern": r"\b45\b"}),
    ("times", "total assembly time for LVC3?", {"pattern": r"\b160\b|\b2 ?min(utes?)?,? (and )?40 ?s"}),
    ("times", "How much cycle time does the grip force test on AGR8 eat up?", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "Sum of all the operation times for the angle gripper?",
     {"pattern": r"\b405\b|\b6 ?min(utes?)?,? (and )?45 ?s|\b6\.75 ?min"}),
    ("times", "RTU6 step 7, what's its time?", {"pattern": r"\b35\b"}),
    # counts
    ("counts", "How many operations are there in the RTU6 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does the angle gripper AGR8 need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "number of steps to build a VGN2?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many screws go into one rotary union?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many different part numbers does LVC3 use?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct tools does the level compensator routing call for?", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using
    ("products_using", "Which products need the torque screwdriver?", {"pattern": w("RTU6", "AGR8", "VGN2"), "none": ["LVC3"]}),
    ("products_using", "Where do we use the open-end wrench - which products?",
     {"pattern": w("RTU6", "LVC3", "VGN2"), "none": ["AGR8"]}),
    ("products_using", "What gets built with the arbor press?", {"pattern": w("RTU6", "VGN2"), "none": ["AGR8", "LVC3"]}),
    ("products_using", "Which assemblies take the push-in fitting p9481?",
     {"pattern": w("RTU6", "LVC3", "VGN2"), "none": ["AGR8"]}),
    ("products_using", "p9480 screws - which products consume them?", {"pattern": w("RTU6", "AGR8"), "none": ["LVC3", "VGN2"]}),
    ("products_using", "which of our products call for the seal installation cone?",
     {"pattern": w("RTU6", "AGR8"), "none": ["LVC3", "VGN2"]}),
    # loose_step
    ("loose_step", "On RTU6, which step is the one where the circlip goes in behind the bearing?",
     {"all": ["Snap retaining ring"]}),
    ("loose_step", "What tool is used on VGN2 for the bit where the Venturi nozzle gets pushed into the body?",
     {"all": ["arbor press"]}),
    ("loose_step", "On the level compensator, when the spring gets squeezed down over the rod, what tool do we need?",
     {"all": ["spring compressor"]}),
    ("loose_step", "AGR8: the step where the jaw levers get coupled to the piston - how long is it?",
     {"pattern": r"\b45\b|\b0\.75 ?min"}),
    ("loose_step", "Which part is fed when the suction cup goes onto the LVC3 rod tip?", {"ids": ["p9491"]}),
    ("loose_step", "On the vacuum generator, what's the operation where you read off the vacuum at the port called?",
     {"all": ["Vacuum level check"]}),
    # part_ref
    ("part_ref", "What is p9487 for?", {"all": ["end cap"]}),
    ("part_ref", "How many of p9485 go into one rotary union?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "In which step does p9499 get fitted?", {"all": ["silencer"]}),
    ("part_ref", "p9492 - what is it and how many per unit?", {"all": ["hex nut"], "pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "what's part p9494?", {"all": ["jaw"]}),
    # refuse
    ("refuse", "What tightening torque is specified for the RTU6 end cap screws?", {"refuse": True}),
    ("refuse", "Who supplies the bellows vacuum cup on the level compensator?", {"refuse": True}),
    ("refuse", "How long does the leak test take on the vacuum generator?", {"refuse": True}),
    ("refuse", "What's the maximum rotation speed the rotary union is rated for?", {"refuse": True}),
    ("refuse", "How much does a finished AGR8 angle gripper weigh?", {"refuse": True}),
    ("refuse", "What minimum grip force does the AGR8 have to reach in the force test to pass?", {"refuse": True}),
    ("refuse", "What's the total assembly time of VGN2?", {"refuse": True}),
    ("refuse", "What shore hardness are the rotary seals in RTU6?", {"refuse": True}),
]


if __name__ == "__main__":
    for _, q, e in Q:
        if "pattern" in e:
            re.compile(e["pattern"])
        if e.get("refuse"):
            assert not re.search(r"\bp\d+\b", q, re.I), q
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for c, q, e in Q:
            f.write(json.dumps({"category": c, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
