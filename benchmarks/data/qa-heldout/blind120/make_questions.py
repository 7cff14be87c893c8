"""Write questions.jsonl of the blind120 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(yes, no=()):
    """Whole-word product pattern: every product in `yes` named (any order), none of `no`."""
    pat = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in yes)
    rule = {"pattern": pat}
    if no:
        rule["none"] = list(no)
    return rule


Q = [
    # first_last
    ("first_last", "whats the very first thing u do on the TLA4 adapter", {"all": ["Mount adapter base"]}),
    ("first_last", "last job on the downlight clip dsc8 before it goes in the box?", {"all": ["Spring force check"]}),
    ("first_last", "LDH2 - what do I start with?", {"all": ["Mount housing shell"]}),
    ("first_last", "what's the final op on the pendant canopy", {"all": ["Earth continuity test"]}),
    ("first_last", "how does the driver housing ldh2 wrap up, whats the last step", {"all": ["Insulation test"]}),
    ("first_last", "opening step on the dsc8 spring clip?", {"all": ["Place clip bracket"]}),
    # product_tools
    ("product_tools", "what tools do i need to build a TLA4",
     {"all": ["nest fixture", "contact press", "snap pliers", "crimping tool", "cordless screwdriver", "hi-pot tester"]}),
    ("product_tools", "what do I grab off the tool wall for the dsc8 clip",
     {"all": ["bending jig", "spring hook", "rivet press", "pad applicator", "cordless screwdriver", "force gauge"]}),
    ("product_tools", "tools for the ldh2 driver housing, all of em",
     {"all": ["assembly fixture", "board gripper", "snap pliers", "soldering iron", "potting dispenser",
              "cordless screwdriver", "hi-pot tester"]}),
    ("product_tools", "list every tool on the pendant canopy job",
     {"all": ["assembly fixture", "cable grip key", "cordless screwdriver", "crimping tool", "hand press",
              "continuity tester"]}),
    ("product_tools", "on the LDH2 what do you use to slide the board into the rails", {"all": ["board gripper"]}),
    # product_parts
    ("product_parts", "what parts go into a TLA4", {"ids": ["p1630", "p1631", "p1632", "p1633", "p1634", "p1635"]}),
    ("product_parts", "parts list for the dsc8 downlight clip pls",
     {"ids": ["p1636", "p1637", "p1638", "p1639", "p1640", "p1635"]}),
    ("product_parts", "what bits n pieces make up the LED driver housing",
     {"ids": ["p1641", "p1642", "p1643", "p1644", "p1645", "p1635"]}),
    ("product_parts", "which parts does the pendant canopy pcn5 need",
     {"ids": ["p1646", "p1647", "p1648", "p1649", "p1633", "p1635"]}),
    # before_after
    ("before_after", "on the tla4, what all has to be finished before i can close the cover? not just the step right before, everything",
     {"all": ["Mount adapter base", "Insert contact blades", "Fit rotary lock", "Crimp lead wires"], "none": ["Hi-pot test"]}),
    ("before_after", "what comes right after crimping the lead wires on tla4",
     {"all": ["Close cover"], "none": ["Mount adapter base", "Insert contact blades"]}),
    ("before_after", "TLA4: can I fit the rotary lock before the contact blades are in?", {"yes": True}),
    ("before_after", "dsc8 - what do i do straight after the hinge rivet gets pressed",
     {"all": ["Fit rubber pad"], "none": ["Place clip bracket", "Insert torsion spring"]}),
    ("before_after", "before soldering the output leads on LDH2 which steps have to be done",
     {"all": ["Mount housing shell", "Insert driver board", "Fit strain reliefs"],
      "none": ["Fill potting compound", "Close end caps", "Insulation test"]}),
    ("before_after", "on the ldh2 does the potting compound go in before the end caps get closed?", {"yes": True}),
    ("before_after", "pendant canopy: once the terminal block is screwed on, what steps are left after it, all the way to the end",
     {"all": ["Crimp supply leads", "Snap canopy cover", "Earth continuity test"],
      "none": ["Mount canopy plate", "Thread cable grip"]}),
    # times
    ("times", "how long does the hi-pot test take on the TLA4", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "tla4 step 2, time?", {"pattern": r"\b45\b"}),
    ("times", "add up every step time on the track light adapter TLA4, whats the total",
     {"pattern": r"\b315\b|\b5\.25 min|\b5 min(utes)? (and )?15"}),
    ("times", "how many seconds is the bit on the dsc8 where you hook the spring in", {"pattern": r"\b25\b"}),
    ("times", "whats the total for dsc8 if you add all the steps together", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "how long to crimp the supply leads on the pendant canopy", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "pcn5 sum of all the step times?", {"pattern": r"\b255\b|\b4\.25 min|\b4 min(utes)? (and )?15"}),
    # counts
    ("counts", "how many steps in the ldh2 instruction", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many operations has the tla4 got", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "number of different tools on the pendant canopy?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many M3 screws go in one LDH2", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "how many wire ferrules do i need for one pcn5", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "how many different parts are on the dsc8 clip", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "which products use the cordless screwdriver", prods(["TLA4", "DSC8", "LDH2", "PCN5"])),
    ("products_using", "what do we build that needs the hi-pot tester", prods(["TLA4", "LDH2"], ["DSC8", "PCN5"])),
    ("products_using", "which products is the crimping tool used on", prods(["TLA4", "PCN5"], ["DSC8", "LDH2"])),
    ("products_using", "the M3 screws, which products take them", prods(["TLA4", "DSC8", "LDH2", "PCN5"])),
    ("products_using", "what products use wire ferrules", prods(["TLA4", "PCN5"], ["DSC8", "LDH2"])),
    ("products_using", "which jobs need snap pliers", prods(["TLA4", "LDH2"], ["DSC8", "PCN5"])),
    # loose_step
    ("loose_step", "what tool for the bit where you push the copper blades in on the track adapter", {"all": ["contact press"]}),
    ("loose_step", "dsc8, the part where the rubber thing goes on the tip of the clip - which step is that",
     {"all": ["Fit rubber pad"]}),
    ("loose_step", "ldh2 the bit where the goop gets poured in, what tool is that", {"all": ["potting dispenser"]}),
    ("loose_step", "pendant canopy, the step where you feed the cable thru the grip, what part does it use",
     {"ids": ["p1647"]}),
    ("loose_step", "on the tla4 when you zap it with 1500 volts, whats that step called", {"all": ["Hi-pot test"]}),
    ("loose_step", "dsc8 - the bit where the clip gets screwed onto the ring, how long is it", {"pattern": r"\b35\b"}),
    # part_ref
    ("part_ref", "what is p1632 for", {"all": ["rotary lock"]}),
    ("part_ref", "how many p1643 go into the LDH2?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "whats p1644", {"all": ["potting compound"]}),
    ("part_ref", "which step uses p1638", {"all": ["Press hinge rivet"]}),
    ("part_ref", "p1649 - what is it and what product is it on", {"all": ["canopy cover"], "pattern": r"\bPCN5\b"}),
    # refuse
    ("refuse", "what torque do the cover screws on the tla4 get done up to", {"refuse": True}),
    ("refuse", "what colour is the rubber pad on the dsc8", {"refuse": True}),
    ("refuse", "who supplies the driver board for the LDH2", {"refuse": True}),
    ("refuse", "how long does the solder step on the ldh2 take", {"refuse": True}),
    ("refuse", "whats the suspension cable length on the pendant canopy", {"refuse": True}),
    ("refuse", "how many TLA4 adapters do we build per shift", {"refuse": True}),
    ("refuse", "what IP rating has the LED driver housing got", {"refuse": True}),
    ("refuse", "what wire gauge are the supply leads on the pcn5", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q), "questions")
