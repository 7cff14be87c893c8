"""Write questions.jsonl of the blind299 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(yes, no=()):
    """Whole-word pattern requiring every product in `yes`; products in `no` go to `none`."""
    pat = "^" + "".join(rf"(?=[\s\S]*\b{p}\b)" for p in yes)
    e = {"pattern": pat}
    if no:
        e["none"] = list(no)
    return e


Q = [
    # first_last (6)
    ("first_last", "What's the opening operation on the SCX5 spindle cartridge?", {"all": ["Clean housing"]}),
    ("first_last", "Which step closes out the SCX5 routing?", {"all": ["Run-in test"]}),
    ("first_last", "On PTC3, what's the very first thing we do?", {"all": ["Mount clamp body"]}),
    ("first_last", "last op on the ptc3 drawbar clamp?", {"all": ["Clamp force test"]}),
    ("first_last", "HTC9 starts with which operation?", {"all": ["Mount chuck body"]}),
    ("first_last", "What do we finish the HTC9 hydraulic clamp with?", {"all": ["Runout check"]}),
    # product_tools (5)
    ("product_tools", "List every tool I need to build an SCX5.",
     {"all": ["parts washer", "bearing press", "shaft lifting fixture", "spacer gauge", "seal press",
              "torque wrench", "run-in stand"]}),
    ("product_tools", "Which tools does the PTC3 routing sheet call for?",
     {"all": ["assembly vice", "spring stacking mandrel", "arbor press", "collet fitting ring", "seal press",
              "torque wrench", "clamp force gauge"]}),
    ("product_tools", "What equipment has to be at the bench for assembling HTC9?",
     {"all": ["assembly fixture", "bearing press", "O-ring pick", "vacuum filling unit", "torque wrench",
              "balancing machine", "dial indicator"]}),
    ("product_tools", "Which tools are needed for the last two steps of SCX5?",
     {"all": ["torque wrench", "run-in stand"], "none": ["parts washer", "seal press", "spacer gauge"]}),
    ("product_tools", "For HTC9 steps 5 to 7, what tooling do I need?",
     {"all": ["torque wrench", "balancing machine", "dial indicator"],
      "none": ["O-ring pick", "vacuum filling unit"]}),
    # product_parts (4)
    ("product_parts", "Give me the complete parts list for SCX5 with part numbers.",
     {"ids": ["p10340", "p10341", "p10342", "p10343", "p10344", "p10345", "p10346", "p10347"]}),
    ("product_parts", "Which part numbers go into a PTC3 tool clamp?",
     {"ids": ["p10346", "p10348", "p10349", "p10350", "p10351", "p10352", "p10353", "p10354"]}),
    ("product_parts", "what parts get consumed when building htc9",
     {"ids": ["p10353", "p10355", "p10356", "p10357", "p10358", "p10359"]}),
    ("product_parts", "Which parts are picked for step 5 of the SCX5 cartridge?", {"ids": ["p10345", "p10347"]}),
    # before_after (7)
    ("before_after", "Before the front cover can be mounted on SCX5, what all has to be finished?",
     {"all": ["Clean housing", "Press rear bearings", "Insert spindle shaft", "Fit bearing spacer",
              "Press labyrinth seal", "Press front bearings"], "none": ["Run-in test"]}),
    ("before_after", "On SCX5, which step comes directly after fitting the bearing spacer?",
     {"all": ["Press front bearings"], "none": ["Mount front cover", "Run-in test"]}),
    ("before_after", "What does pressing the labyrinth seal on SCX5 depend on?",
     {"all": ["Clean housing"],
      "none": ["Press rear bearings", "Insert spindle shaft", "Fit bearing spacer", "Press front bearings"]}),
    ("before_after", "PTC3: which operations must be done before the piston goes in?",
     {"all": ["Mount clamp body", "Stack disc springs", "Insert drawbar", "Fit collet segments"],
      "none": ["Bolt end cap", "Clamp force test"]}),
    ("before_after", "Once op 10 on PTC3 is done, which ops can start straight away?",
     {"all": ["Stack disc springs", "Fit collet segments"], "none": ["Insert drawbar", "Insert piston"]}),
    ("before_after", "Everything downstream of fitting the collet segments on PTC3?",
     {"all": ["Insert piston", "Bolt end cap", "Clamp force test"],
      "none": ["Stack disc springs", "Insert drawbar", "Mount clamp body"]}),
    ("before_after", "On the HTC9, what step immediately precedes driving in the clamping screw?",
     {"all": ["Fill oil"], "none": ["Balance chuck", "Runout check"]}),
    # times (7)
    ("times", "How long does the run-in test on SCX5 take?", {"pattern": r"\b600\b|\b10\s*min"}),
    ("times", "Time allowed for SCX5 step 6?", {"pattern": r"\b150\b|\b2\.5\s*min"}),
    ("times", "What's the total assembly time of one SCX5 cartridge?", {"pattern": r"\b1,?150\b"}),
    ("times", "Standard time for stacking the springs onto the drawbar on PTC3?", {"pattern": r"\b150\b|\b2\.5\s*min"}),
    ("times", "Adding up the whole PTC3 routing, how many seconds is that?", {"pattern": r"\b455\b"}),
    ("times", "how long is op 60 on the PTC3", {"pattern": r"\b55\b"}),
    ("times", "Pressing in the rear bearings on SCX5 - how much time is planned?", {"pattern": r"\b120\b|\b2\s*min"}),
    # counts (6)
    ("counts", "How many steps are in the SCX5 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Number of operations to assemble HTC9?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many disc springs go into one PTC3?", {"pattern": r"\b24\b"}),
    ("counts", "How many different tools are used on PTC3?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct part numbers does the HTC9 clamp use?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "What's the total count of cap screws in an SCX5?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using (6)
    ("products_using", "Which products use the torque wrench?", prods(["scx5", "ptc3", "htc9"])),
    ("products_using", "Where do we need the bearing press?", prods(["scx5", "htc9"], ["PTC3"])),
    ("products_using", "Which assemblies call for the seal press?", prods(["scx5", "ptc3"], ["HTC9"])),
    ("products_using", "Which products take part p10346?", prods(["scx5", "ptc3"], ["HTC9"])),
    ("products_using", "What products consume the O-rings p10353?", prods(["ptc3", "htc9"], ["SCX5"])),
    ("products_using", "Which of our products need a dial indicator?", prods(["htc9"], ["SCX5", "PTC3"])),
    # loose_step (6)
    ("loose_step", "In SCX5, which step is the one where the shaft gets lowered through the back bearings?",
     {"all": ["Insert spindle shaft"]}),
    ("loose_step", "On SCX5, what's the step where the cartridge gets spun up to speed and the temperature logged?",
     {"all": ["Run-in test"]}),
    ("loose_step", "PTC3 - which op is it where the springs get stacked on the rod?", {"all": ["Stack disc springs"]}),
    ("loose_step", "Which PTC3 operation has us pulling the test stud and reading the force?",
     {"all": ["Clamp force test"]}),
    ("loose_step", "HTC9: the bit where oil goes into the pressure chamber, what's that step called?",
     {"all": ["Fill oil"]}),
    ("loose_step", "What tool do I use on the HTC9 when balancing it?", {"all": ["balancing machine"]}),
    # part_ref (5)
    ("part_ref", "What is p10349?", {"all": ["disc spring"]}),
    ("part_ref", "How many of p10341 does one SCX5 need?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "what's part p10358 for?", {"all": ["hydraulic oil"]}),
    ("part_ref", "Which step on PTC3 uses p10351?", {"all": ["Fit collet segments"]}),
    ("part_ref", "In HTC9, how many p10359 are fitted?", {"pattern": r"\b3\b|\bthree\b"}),
    # refuse (8)
    ("refuse", "What tightening torque do the cap screws on the SCX5 front cover get?", {"refuse": True}),
    ("refuse", "What bearing preload is specified for the SCX5 spindle?", {"refuse": True}),
    ("refuse", "How long does balancing the HTC9 take?", {"refuse": True}),
    ("refuse", "Which workstation number does op 40 of PTC3 run on?", {"refuse": True}),
    ("refuse", "What minimum clamping force must the PTC3 reach in the force test?", {"refuse": True}),
    ("refuse", "Who supplies the disc springs for PTC3?", {"refuse": True}),
    ("refuse", "What does one HTC9 chuck body cost?", {"refuse": True}),
    ("refuse", "Which oil viscosity grade is filled into the HTC9?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
