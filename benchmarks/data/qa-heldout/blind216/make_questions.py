"""Write questions.jsonl of the blind216 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` reads them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*alts: str) -> str:
    """A pattern that needs every alternative group somewhere in the answer (whole words)."""
    return "(?s)" + "".join(f"(?=.*\\b({a})\\b)" for a in alts)


CPL3 = "cpl3|charge plug latch"
CCB8 = "ccb8|charging cable boot"
SFH4 = "sfh4|socket flap hinge"

CPL3_TOOLS = ["latch fixture", "assembly tweezers", "pin press", "spring hook", "torque driver", "force tester"]
CCB8_TOOLS = ["boot fixture", "assembly tweezers", "cable guide", "torque driver", "grommet press",
              "dispensing gun", "snap fixture", "force tester"]
SFH4_TOOLS = ["flap fixture", "pin press", "assembly pliers", "spring hook", "seal roller", "torque driver",
              "flap gauge"]
CPL3_PARTS = [f"p{n}" for n in range(7870, 7878)]
CCB8_PARTS = [f"p{n}" for n in range(7877, 7885)]
SFH4_PARTS = [f"p{n}" for n in range(7885, 7892)] + ["p7877"]


def union(*lists):
    out = []
    for lst in lists:
        for x in lst:
            if x not in out:
                out.append(x)
    return out


Q = [
    # first_last
    ("first_last", "Picking up the CPL3 latch line from nights. What's the very first thing done on a unit?",
     {"all": ["Load latch housing"]}),
    ("first_last", "Cells for the charge plug latch got re-tooled over the weekend. Which operation closes out its routing?",
     {"all": ["Actuation test"]}),
    ("first_last", "Day shift is starting on the cable boots. Which op opens the CCB8 sheet?",
     {"all": ["Seat boot shell"]}),
    ("first_last", "Quality wants to know what happens to a charging cable boot last before it leaves the cell. What is it?",
     {"all": ["Pull test"]}),
    ("first_last", "We've got a new starter on the flap hinge bench. What do they do first on an SFH4?",
     {"all": ["Load flap frame"]}),
    ("first_last", "Socket flap hinge, just so I have it in the log: how does the instruction end, which operation?",
     {"pattern": r"open.{0,5}close check"}),
    # product_tools
    ("product_tools", "I'm setting up the CPL3 station for tonight. List me every tool it needs.",
     {"all": CPL3_TOOLS}),
    ("product_tools", "Tool crib is asking for the full tool list for the charging cable boot, can you give it?",
     {"all": CCB8_TOOLS}),
    ("product_tools", "Bench 4 is being cleared for SFH4. Which tools have to be on it to build one start to finish?",
     {"all": SFH4_TOOLS}),
    ("product_tools", "Tomorrow we run the plug latch and the flap hinge side by side. What tooling do the two need between them?",
     {"all": union(CPL3_TOOLS, SFH4_TOOLS)}),
    ("product_tools", "Someone left the pin press on the boot line. Does CCB8 actually use a pin press anywhere?",
     {"yes": False}),
    # product_parts
    ("product_parts", "Kitting for CPL3 is short-staffed. Which part numbers go into one latch?",
     {"ids": CPL3_PARTS}),
    ("product_parts", "Stores asked which parts the cable boot consumes. Give me the part numbers.",
     {"ids": CCB8_PARTS}),
    ("product_parts", "Parts list for the socket flap hinge please, I need to check the bins before the shift starts.",
     {"ids": SFH4_PARTS}),
    ("product_parts", "I'm kitting one CPL3 and one CCB8 together. Every part number for the two, please.",
     {"ids": union(CPL3_PARTS, CCB8_PARTS)}),
    # before_after
    ("before_after", "The CPL3 covers are piling up. What has to be finished before the latch cover gets screwed on?",
     {"all": ["Fit return spring", "Mount release button"], "none": ["Actuation test"]}),
    ("before_after", "Line lead wants to re-sequence the plug latch. Can the release button go in before the pivot pin is pressed?",
     {"yes": True}),
    ("before_after", "On the charge plug latch, once the pivot pin is pressed, what's the next operation?",
     {"all": ["Fit return spring"], "none": ["Mount release button", "Actuation test"]}),
    ("before_after", "Clamp screws on CCB8 keep getting done too early. Which ops need to be done before they're tightened?",
     {"all": ["Insert clamp halves", "Thread charging cable"],
      "none": ["Press grommet", "Dispense sealant", "Snap end cap", "Pull test"]}),
    ("before_after", "Cable boot question: right after the grommet is pressed in, which op comes next?",
     {"all": ["Dispense sealant"], "none": ["Pull test"]}),
    ("before_after", "On the flap hinge, what step comes just before the seal gets rolled in?",
     {"all": ["Insert detent magnet"], "none": ["Screw frame bracket"]}),
    ("before_after", "SFH4 stopped at the torsion spring on nights. Everything that still has to happen after that spring is wound?",
     {"all": ["Insert detent magnet", "Roll in flap seal", "Screw frame bracket"],
      "pattern": r"open.{0,5}close check",
      "none": ["Load flap frame", "Insert hinge bushings", "Fit charging flap", "Press hinge pin"]}),
    # times
    ("times", "Test rig is shared with another line. How long is the actuation test on CPL3?",
     {"pattern": r"\b90\b|\b1[.,]5 ?min|one and a half min"}),
    ("times", "Planning wants the total work content for one charge plug latch. What is it?",
     {"pattern": r"\b340\b|\b5 ?min(utes)?,? (and )?40"}),
    ("times", "For the cable boot, how much time is planned for step 6?",
     {"pattern": r"\b55\b"}),
    ("times", "CCB8: how long does the bit where the cable gets fed through the shell take?",
     {"pattern": r"\b45\b"}),
    ("times", "Add up the whole charging cable boot routing for me, how long per unit?",
     {"pattern": r"\b290\b|\b4 ?min(utes)?,? (and )?50"}),
    ("times", "On the plug latch, how much time is given for hooking the return spring on?",
     {"pattern": r"\b60\b|\b1 ?min(ute)?\b|\bone minute"}),
    ("times", "If one operator builds a CPL3 and then a CCB8, what's the combined work content of the two routings?",
     {"pattern": r"\b630\b|\b10 ?min(utes)?,? (and )?30|\b10[.,]5 ?min"}),
    # counts
    ("counts", "Writing up the SFH4 work instruction review. How many steps does it have?",
     {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "How many operations are on the CCB8 routing sheet?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Tool audit on the charge plug latch: how many different tools does it need?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Screw bin for the latch cover is low. How many M2.5 screws go into one CPL3?",
     {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "How many distinct part numbers does the socket flap hinge use?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Comparing routings: how many steps does CPL3 have, and how many does CCB8 have?",
     {"pattern": both("7|seven", "8|eight")}),
    # products_using
    ("products_using", "The torque drivers are due for calibration. Which products use one?",
     {"pattern": both(CPL3, CCB8, SFH4)}),
    ("products_using", "We only have the one force tester. Which builds need it?",
     {"pattern": both(CPL3, CCB8), "none": ["SFH4", "socket flap hinge"]}),
    ("products_using", "Pin press is going out for repair on Thursday. Which products will that hold up?",
     {"pattern": both(CPL3, SFH4), "none": ["CCB8", "charging cable boot"]}),
    ("products_using", "Supplier flagged a batch of p7877. Which of our products is it fitted to?",
     {"pattern": both(CPL3, CCB8, SFH4)}),
    ("products_using", "A spring hook snapped on earlies. Which products use a spring hook?",
     {"pattern": both(CPL3, SFH4), "none": ["CCB8", "charging cable boot"]}),
    ("products_using", "Ordering new assembly tweezers. Which products are they used on?",
     {"pattern": both(CPL3, CCB8), "none": ["SFH4", "socket flap hinge"]}),
    # loose_step
    ("loose_step", "On the CPL3 line, which step is the one where the little O-ring goes in along with the button?",
     {"all": ["Mount release button"]}),
    ("loose_step", "CCB8: for the bit where the rubber seal is pushed into the mouth of the shell, what tool do I need?",
     {"all": ["grommet press"]}),
    ("loose_step", "On the flap hinge, which step is it where the magnet goes in?",
     {"all": ["Insert detent magnet"]}),
    ("loose_step", "SFH4, the step where the seal gets rolled into the groove on the flap: which tool is that done with?",
     {"all": ["seal roller"]}),
    ("loose_step", "On the boot, which op is it where the silicone bead gets run round?",
     {"all": ["Dispense sealant"]}),
    ("loose_step", "Plug latch: where the cover gets closed and screwed down, what step number is that?",
     {"pattern": r"\b6\b|\bsix"}),
    # part_ref
    ("part_ref", "Found a bag of p7881 on the floor. What is that part for?",
     {"all": ["grommet"]}),
    ("part_ref", "How many of p7886 go into one flap hinge?",
     {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "On the CPL3, how many pieces of p7877 go into each latch?",
     {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "Label printer queue shows p7884. What is it and in which operation does it go on?",
     {"all": ["cable label", "Snap end cap"]}),
    ("part_ref", "Which step is part p7872 fitted in?",
     {"all": ["Press pivot pin"]}),
    # refuse
    ("refuse", "Tightening got flagged at audit. What torque are the latch cover screws on CPL3 set to?",
     {"refuse": True}),
    ("refuse", "Balancing the flap hinge cell: how long does the open-close check on SFH4 take?",
     {"refuse": True}),
    ("refuse", "Costing wants the total cycle time of one socket flap hinge. What is it?",
     {"refuse": True}),
    ("refuse", "Purchasing asked: which supplier delivers the charging cables for CCB8?",
     {"refuse": True}),
    ("refuse", "On the CPL3 actuation test, what release force is the pass limit?",
     {"refuse": True}),
    ("refuse", "How many cable boots are we supposed to build per shift?",
     {"refuse": True}),
    ("refuse", "After the sealant goes on the boot, how long does it have to cure before the end cap?",
     {"refuse": True}),
    ("refuse", "Nights mentioned a charge port actuator CPA2. What's its first assembly step?",
     {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
