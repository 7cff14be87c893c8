"""Write questions.jsonl of the blind560 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
Products: SOS4 (Markdown), ACM9 (xlsx), FLC3 (docx, no times, document order), BSW2 (numbered text).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*yes, no=()):
    """A whole-word pattern that needs every product in `yes`, and `none` for the others."""
    pat = "(?s)" + "".join(rf"(?=.*\b{p.lower()}\b)" for p in yes)
    e = {"pattern": pat}
    if no:
        e["none"] = list(no)
    return e


SOS4_TOOLS = ["housing nest", "ESD tweezers", "crimping pliers", "spring hook", "torque screwdriver",
              "continuity tester"]
ACM9_TOOLS = ["console fixture", "hand press", "ESD tweezers", "connector pliers", "ring nut wrench",
              "cable tie gun", "torque screwdriver", "overlay roller", "console tester"]
FLC3_TOOLS = ["console fixture", "hand press", "torque screwdriver", "connector pliers", "cable tie gun",
              "adhesive dispenser", "console tester"]
BSW2_TOOLS = ["buckle nest", "ESD tweezers", "spring hook", "crimping pliers", "snap press", "continuity tester"]

Q = [
    # first_last
    ("first_last", "um whats the very first thing you do on the sos4 seat switch", {"all": ["Load switch housing"]}),
    ("first_last", "okay so sos4 like what operation do we finish it off with", {"all": ["Switching test"]}),
    ("first_last", "acm9 where do i start on that one", {"all": ["Clamp console shell"]}),
    ("first_last", "last op on the acm9 console before it goes out the door", {"all": ["Function test"]}),
    ("first_last", "uh for flc3 what gets done first", {"all": ["Clamp console base"]}),
    ("first_last", "whats the final step on bsw2 the belt switch", {"all": ["Continuity test"]}),
    # product_tools
    ("product_tools", "what tools do i need to build the seat occupancy switch", {"all": SOS4_TOOLS}),
    ("product_tools", "um can you list every tool the acm9 uses", {"all": ACM9_TOOLS}),
    ("product_tools", "flc3 what tooling has to be at the station", {"all": FLC3_TOOLS}),
    ("product_tools", "like which tools for bsw2 all of them please", {"all": BSW2_TOOLS}),
    ("product_tools", "so the armrest control console what equipment am i gonna need on the line for it",
     {"all": ACM9_TOOLS}),
    # product_parts
    ("product_parts", "give me all the part numbers that go into sos4",
     {"ids": ["p14680", "p14681", "p14682", "p14683", "p14684", "p14685", "p14686", "p14687"]}),
    ("product_parts", "what parts are in the acm9 like the whole list",
     {"ids": ["p14687", "p14688", "p14689", "p14690", "p14691", "p14692", "p14693", "p14694", "p14695"]}),
    ("product_parts", "flc3 parts list please",
     {"ids": ["p14697", "p14698", "p14690", "p14687", "p14693", "p14699"]}),
    ("product_parts", "uh what components does bsw2 take",
     {"ids": ["p14696", "p14681", "p14682", "p14683", "p14685"]}),
    # before_after
    ("before_after", "on sos4 what comes right after the microswitch goes in",
     {"all": ["Connect leads"], "none": ["Fit plunger", "Screw cover", "Switching test"]}),
    ("before_after", "sos4 what do i need done before i can connect the leads",
     {"all": ["Insert microswitch", "Crimp cable terminals"], "none": ["Fit plunger", "Screw cover"]}),
    ("before_after", "acm9 um what has to be finished before the e stop button goes in",
     {"all": ["Clamp console shell"],
      "none": ["Snap in joystick", "Insert control PCB", "Plug joystick harness", "Bundle harness"]}),
    ("before_after", "which operations come immediately before op sixty on acm9",
     {"all": ["Plug joystick harness", "Fit emergency stop button"],
      "none": ["Close upper shell", "Apply keypad overlay", "Function test"]}),
    ("before_after", "bsw2 everything that has to happen before closing the housing all of it",
     {"all": ["Load buckle housing", "Insert microswitch", "Fit return spring", "Crimp terminals",
              "Connect terminals"], "none": ["Continuity test"]}),
    ("before_after", "flc3 what do we do right after plugging in the lever cables",
     {"all": ["Tie cables"], "none": ["Bond armrest pad", "Lever function check"]}),
    ("before_after", "once the upper shell is screwed down on acm9 whats next",
     {"all": ["Apply keypad overlay"], "none": ["Function test"]}),
    # times
    ("times", "how long does step three take on sos4", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "whats the total time for one sos4 like all the steps added up",
     {"pattern": r"\b410\b|\b6 min\w* (and )?50"}),
    ("times", "acm9 the function test how many seconds is that", {"pattern": r"\b150\b"}),
    ("times", "total assembly time for an acm9", {"pattern": r"\b500\b|\b8 min\w* (and )?20"}),
    ("times", "bsw2 how long is the continuity check", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "um add up all the times on bsw2 what do you get", {"pattern": r"\b335\b|\b5 min\w* (and )?35"}),
    ("times", "acm9 op fifty how long does that one take", {"pattern": r"\b55\b"}),
    # counts
    ("counts", "how many steps is sos4", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "acm9 how many operations are there in total", {"pattern": r"\b(9|nine)\b"}),
    ("counts", "how many different tools does flc3 use", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "bsw2 how many different part numbers are there", {"pattern": r"\b(5|five)\b"}),
    ("counts", "how many screws go into the acm9", {"pattern": r"\b(6|six)\b"}),
    ("counts", "um how many cable ties does an acm9 take", {"pattern": r"\b(3|three)\b"}),
    # products_using
    ("products_using", "which products use the esd tweezers", products("SOS4", "ACM9", "BSW2", no=["FLC3"])),
    ("products_using", "what products need a torque screwdriver", products("SOS4", "ACM9", "FLC3", no=["BSW2"])),
    ("products_using", "um where do we use the crimping pliers like on which products",
     products("SOS4", "BSW2", no=["ACM9", "FLC3"])),
    ("products_using", "which products is the microswitch p14681 in", products("SOS4", "BSW2", no=["ACM9", "FLC3"])),
    ("products_using", "what builds use cable ties", products("ACM9", "FLC3", no=["SOS4", "BSW2"])),
    ("products_using", "p14687 which products use it", products("SOS4", "ACM9", "FLC3", no=["BSW2"])),
    # loose_step
    ("loose_step", "sos4 what tool for the bit where you squeeze the terminals onto the wire",
     {"all": ["crimping pliers"]}),
    ("loose_step", "on acm9 the part where the sticker goes on top what do they use for that",
     {"all": ["overlay roller"]}),
    ("loose_step", "flc3 which step number is it where the pad gets glued on", {"pattern": r"\b(6|six)\b"}),
    ("loose_step", "bsw2 the spring bit what tool is that", {"all": ["spring hook"]}),
    ("loose_step", "acm9 how long for putting in the big red stop button", {"pattern": r"\b55\b"}),
    ("loose_step", "on the flc3 when the cables get bundled together what parts go in", {"ids": ["p14693"]}),
    # part_ref
    ("part_ref", "what is p14689 for", {"all": ["joystick"]}),
    ("part_ref", "how many of part p14698 do we need", {"pattern": r"\b(4|four)\b"}),
    ("part_ref", "um p14692 whats that", {"all": ["emergency stop"]}),
    ("part_ref", "which product is p14699 in", {"pattern": r"\bflc3\b"}),
    ("part_ref", "how many p14693 go on flc3", {"pattern": r"\b(2|two)\b"}),
    # refuse (no part ID in any of them)
    ("refuse", "how long does it take to build one flc3", {"refuse": True}),
    ("refuse", "whats the torque setting for the cover screws on sos4", {"refuse": True}),
    ("refuse", "who supplies the microswitch", {"refuse": True}),
    ("refuse", "how much does the joystick module cost", {"refuse": True}),
    ("refuse", "whats the first step on the sos5", {"refuse": True}),
    ("refuse", "what's the takt time for the armrest console line", {"refuse": True}),
    ("refuse", "how long does the glue on the flc3 armrest pad need to cure", {"refuse": True}),
    ("refuse", "what wire gauge is the lead cable on bsw2", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
