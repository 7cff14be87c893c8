"""Write questions.jsonl of the blind445 held-out set (run from this folder).

Expectations follow the committed documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored; products matched as whole words).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(yes, no=()):
    """Whole-word match of every product in `yes` (any order), and none of `no`."""
    look = "".join(rf"(?=.*\b{p}\b)" for p in yes)
    e = {"pattern": rf"(?s)^{look}"}
    if no:
        e["none"] = list(no)
    return e


PMR2_TOOLS = ["register nest", "gear tweezers", "arbor press", "ESD tweezers", "dial locator", "torque driver",
              "pulse counter"]
ENR9_TOOLS = ["register nest", "gear tweezers", "arbor press", "gland spanner", "torque driver", "M-Bus reader"]
DCV6_TOOLS = ["valve fixture", "cartridge pusher", "O-ring cone", "torque wrench", "leak tester", "label printer"]
WCV4_TOOLS = ["valve fixture", "arbor press", "O-ring cone", "disc gauge", "leak tester", "label printer"]

Q = [
    # first_last
    ("first_last", "What's the very first job on PMR2?", {"all": ["Load register housing"]}),
    ("first_last", "ENR9 - what do we wrap up with?", {"all": ["Read-out test"]}),
    ("first_last", "Which op kicks off the DCV6 routing?", {"all": ["Load valve body"]}),
    ("first_last", "Last thing done on the dual check valve before it leaves the cell?", {"all": ["Apply rating label"]}),
    ("first_last", "How does the WCV4 build start?", {"all": ["Clamp wafer body"]}),
    ("first_last", "what's the final operation on the pulse output register", {"all": ["Pulse output test"]}),
    # product_tools
    ("product_tools", "Give me every tool the PMR2 line needs.", {"all": PMR2_TOOLS}),
    ("product_tools", "What tooling do I have to stage for the encoder register?", {"all": ENR9_TOOLS}),
    ("product_tools", "Which tools are used building a dual check valve?", {"all": DCV6_TOOLS}),
    ("product_tools", "list the tools for WCV4 please", {"all": WCV4_TOOLS}),
    ("product_tools", "Pulse output register, start to finish: what equipment has to be at the bench?", {"all": PMR2_TOOLS}),
    # product_parts
    ("product_parts", "Which parts go into a PMR2?",
     {"ids": ["p12760", "p12761", "p12762", "p12763", "p12764", "p12765", "p12766", "p12767"]}),
    ("product_parts", "Parts list for the encoder register?",
     {"ids": ["p12768", "p12761", "p12769", "p12770", "p12765", "p12767", "p12766"]}),
    ("product_parts", "What components does DCV6 eat up?",
     {"ids": ["p12771", "p12772", "p12773", "p12774", "p12775", "p12776"]}),
    ("product_parts", "I need the full bill of parts for the wafer check valve.",
     {"ids": ["p12777", "p12779", "p12774", "p12778", "p12776"]}),
    # before_after
    ("before_after", "Before the dial plate goes on a PMR2, what has to be finished already?",
     {"all": ["Press drive magnet", "Mount reed switch board"]}),
    ("before_after", "On PMR2, what do I need done before we press the drive magnet?",
     {"all": ["Insert gear train"], "none": ["Mount reed switch board", "Fit dial plate"]}),
    ("before_after", "Everything that waits on the reed switch board in PMR2 - what is it?",
     {"all": ["Fit dial plate", "Close lens", "Pulse output test"], "none": ["Press drive magnet", "Insert gear train"]}),
    ("before_after", "DCV6: what has to be done before the body O-rings get fitted?",
     {"all": ["Insert upstream check", "Insert downstream check"], "none": ["Screw end connectors", "Backflow leak test"]}),
    ("before_after", "Once the hinge pin is in on WCV4, which step was waiting on it?",
     {"all": ["Hang check disc"], "none": ["Fit face O-rings", "Clamp wafer body"]}),
    ("before_after", "What all has to be complete before the WCV4 seat test can run, going all the way back?",
     {"all": ["Clamp wafer body", "Insert hinge pin", "Fit face O-rings", "Hang check disc"], "none": ["Mark body"]}),
    ("before_after", "For ENR9, which step has to be done right before the cable gland is fitted?",
     {"all": ["Fit encoder board"], "none": ["Close lens", "Read-out test"]}),
    # times
    ("times", "How long does clipping on the reed switch board take on PMR2?", {"pattern": r"\b60\b|\b1 ?min"}),
    ("times", "Total build time for one PMR2?", {"pattern": r"\b405\b|6\.75 ?min|6 min(utes)? 45"}),
    ("times", "Step 2 on ENR9, how long is that?", {"pattern": r"\b50\b"}),
    ("times", "what's the whole work content of the encoder register added up", {"pattern": r"\b430\b"}),
    ("times", "How many seconds does the backflow leak test on DCV6 take?", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "Time for op 50 on the dual check valve?", {"pattern": r"\b55\b"}),
    ("times", "DCV6 all ops together, how long per valve?", {"pattern": r"\b285\b|4\.75 ?min|4 min(utes)? 45"}),
    # counts
    ("counts", "How many steps in the PMR2 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations does the WCV4 instruction have?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does a DCV6 need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Number of distinct parts in the encoder register?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "ENR9 has how many steps?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many tools on the pulse output register", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Which products use the arbor press?", prods(["PMR2", "ENR9", "WCV4"], ["DCV6"])),
    ("products_using", "Who needs the leak tester?", prods(["DCV6", "WCV4"], ["PMR2", "ENR9"])),
    ("products_using", "Which products take part p12761?", prods(["PMR2", "ENR9"], ["DCV6", "WCV4"])),
    ("products_using", "The torque driver - which builds call for it?", prods(["PMR2", "ENR9"], ["DCV6", "WCV4"])),
    ("products_using", "Rating label p12776, which products is that on?", prods(["DCV6", "WCV4"], ["PMR2", "ENR9"])),
    ("products_using", "Where do we use the O-ring cone?", prods(["DCV6", "WCV4"], ["PMR2", "ENR9"])),
    # loose_step
    ("loose_step", "On PMR2, which step is the bit where the magnet goes onto the input shaft?",
     {"all": ["Press drive magnet"]}),
    ("loose_step", "ENR9: which step is it where the output cable gets threaded through?", {"all": ["Fit cable gland"]}),
    ("loose_step", "In DCV6, at which op does a cartridge get pushed into the outlet bore?",
     {"all": ["Insert downstream check"]}),
    ("loose_step", "WCV4 - the step where we make sure the disc swings freely?", {"all": ["Hang check disc"]}),
    ("loose_step", "which PMR2 operation engages the pointer arbors", {"all": ["Fit dial plate"]}),
    ("loose_step", "On the dual check valve, when do we check no water gets back to the inlet?",
     {"all": ["Backflow leak test"]}),
    # part_ref
    ("part_ref", "What's p12769 for?", {"all": ["encoder board"]}),
    ("part_ref", "How many of p12766 go into a PMR2?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "p12774 - how many per DCV6?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which step installs p12779?", {"all": ["Insert hinge pin"]}),
    ("part_ref", "what is part p12762", {"all": ["driven magnet"]}),
    # refuse (the documents do not say)
    ("refuse", "What's the total cycle time of a WCV4?", {"refuse": True}),
    ("refuse", "What torque do the lens screws on PMR2 get tightened to?", {"refuse": True}),
    ("refuse", "Which supplier makes the check disc for WCV4?", {"refuse": True}),
    ("refuse", "How long does the seat test on the wafer check valve take?", {"refuse": True}),
    ("refuse", "What pressure is the WCV4 seat test run at?", {"refuse": True}),
    ("refuse", "How many pulses per litre does the PMR2 put out?", {"refuse": True}),
    ("refuse", "Who signed off revision B of the PMR2 routing?", {"refuse": True}),
    ("refuse", "What's the scrap rate at the DCV6 leak test?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
