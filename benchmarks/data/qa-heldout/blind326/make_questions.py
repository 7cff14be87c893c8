"""Write questions.jsonl of the blind326 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)^" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "wots the 1st op on pgj4", {"all": ["Clamp jaw body"]}),
    ("first_last", "fbk8 - last step b4 it ships?", {"all": ["Final inspection"]}),
    ("first_last", "tgj6 what do we kick off with", {"all": ["Mount housing"]}),
    ("first_last", "sfb3 finishes on which op", {"all": ["Grip force test"]}),
    ("first_last", "pgj4 what's the very last thing done", {"all": ["Leak test"]}),
    ("first_last", "where do i start on the sfb3 soft finger block", {"all": ["Place carrier"]}),
    # product_tools
    ("product_tools", "tools needed for pgj4? full list pls",
     {"all": ["jaw fixture", "arbor press", "piston sleeve", "seal installer", "torque driver", "leak test station"]}),
    ("product_tools", "what kit do i lay out at the fbk8 station",
     {"all": ["block nest", "arbor press", "pad applicator", "torque driver", "magnet setting tool",
              "laser marker", "height gauge"]}),
    ("product_tools", "tgj6 which tools r used",
     {"all": ["jaw fixture", "arbor press", "seal installer", "torque driver", "angle gauge"]}),
    ("product_tools", "all the tooling for sfb3?",
     {"all": ["block nest", "pad applicator", "insert press", "torque driver", "curing oven", "force gauge"]}),
    ("product_tools", "going to build some pgj4 jaws, what tools do i grab",
     {"all": ["jaw fixture", "arbor press", "piston sleeve", "seal installer", "torque driver", "leak test station"]}),
    # product_parts
    ("product_parts", "parts list for pgj4?",
     {"ids": ["p10780", "p10781", "p10782", "p10783", "p10784", "p10785", "p10786"]}),
    ("product_parts", "which part numbers go into fbk8",
     {"ids": ["p10785", "p10786", "p10787", "p10788", "p10789", "p10790", "p10791"]}),
    ("product_parts", "tgj6 bom - what do i pick",
     {"ids": ["p10785", "p10792", "p10793", "p10794", "p10795", "p10796"]}),
    ("product_parts", "need every part for one sfb3", {"ids": ["p10785", "p10788", "p10797", "p10798", "p10799"]}),
    # before_after
    ("before_after", "pgj4: what has to be done directly b4 mounting the jaw slides",
     {"all": ["Press guide bushings", "Fit piston seal"], "none": ["Leak test", "Press dowel pins"]}),
    ("before_after", "on pgj4 does the piston seal need the guide bushings pressed first?", {"yes": False}),
    ("before_after", "pgj4 - piston has to go in before the dowel pins get pressed, right?", {"yes": True}),
    ("before_after", "fbk8 what comes right after op 20",
     {"all": ["Press dowel pins"], "none": ["Fit gripper pad", "Screw clamp plate"]}),
    ("before_after", "fbk8 what needs finishing before we can put the sensor magnet in",
     {"all": ["Screw clamp plate", "Press dowel pins"], "none": ["Laser mark ID", "Final inspection"]}),
    ("before_after", "sfb3 whats gotta be done b4 the adhesive cure",
     {"all": ["Bond soft pad"], "none": ["Press threaded inserts", "Mount adapter plate", "Grip force test"]}),
    ("before_after", "sfb3 - next op once the threaded inserts are in?",
     {"all": ["Mount adapter plate"], "none": ["Cure adhesive", "Bond soft pad"]}),
    ("before_after", "tgj6 what's the step straight after the cam pin is pressed",
     {"all": ["Fit toggle jaws"], "none": ["Mount housing"]}),
    # times
    ("times", "how long is step 5 on pgj4", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "total build time pgj4?", {"pattern": r"\b395\b|6 ?min\w* (and )?35"}),
    ("times", "fbk8 fitting the gripper pad, how many secs", {"pattern": r"\b40\b"}),
    ("times", "whole fbk8 takes how long", {"pattern": r"\b260\b|4 ?min\w* (and )?20"}),
    ("times", "sfb3 cure - how long in the oven", {"pattern": r"\b300\b|\b5 ?min"}),
    ("times", "sfb3 total time start to finish?", {"pattern": r"\b565\b|9 ?min\w* (and )?25"}),
    ("times", "time for op 2 on sfb3", {"pattern": r"\b120\b|\b2 ?min"}),
    # counts
    ("counts", "how many steps in pgj4", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "fbk8 - no. of ops?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "tgj6 how many steps total", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many diff tools does sfb3 need", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many screws go in one pgj4", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "tgj6 how many different part numbers", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "which jobs use the arbor press",
     {"pattern": both("pgj4", "fbk8", "tgj6"), "none": ["sfb3"]}),
    ("products_using", "what products take p10786",
     {"pattern": both("pgj4", "fbk8"), "none": ["tgj6", "sfb3"]}),
    ("products_using", "block nest - which products is it for",
     {"pattern": both("fbk8", "sfb3"), "none": ["pgj4", "tgj6"]}),
    ("products_using", "where else are the p10788 inserts used",
     {"pattern": both("fbk8", "sfb3"), "none": ["pgj4", "tgj6"]}),
    ("products_using", "seal installer, what builds need it",
     {"pattern": both("pgj4", "tgj6"), "none": ["fbk8", "sfb3"]}),
    ("products_using", "which products use the m4 socket screws",
     {"pattern": both("pgj4", "fbk8", "tgj6", "sfb3")}),
    # loose_step
    ("loose_step", "pgj4 the bit where the seal gets rolled onto the piston - how long", {"pattern": r"\b35\b"}),
    ("loose_step", "fbk8 what tool for gluing the magnet in", {"all": ["magnet setting tool"]}),
    ("loose_step", "on fbk8 when they etch the id on the side, how long does that take", {"pattern": r"\b50\b"}),
    ("loose_step", "tgj6 the step where the jaws get hung on the pin, which part no.", {"ids": ["p10794"]}),
    ("loose_step", "pgj4 pressure decay check at 6 bar - what equipment", {"all": ["leak test station"]}),
    ("loose_step", "sfb3 squeezing the finger on the rig, what tool", {"all": ["force gauge"]}),
    # part_ref
    ("part_ref", "whats p10791 for", {"all": ["sensor magnet"]}),
    ("part_ref", "how many p10784 per pgj4", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p10799 - which step uses it", {"all": ["Mount adapter plate"]}),
    ("part_ref", "qty of p10785 on tgj6?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "p10795 what is it", {"all": ["wiper seal"]}),
    # refuse
    ("refuse", "how long does a tgj6 take to build", {"refuse": True}),
    ("refuse", "torque spec for the jaw slide screws on pgj4?", {"refuse": True}),
    ("refuse", "whats the max allowed pressure drop on the pgj4 leak test", {"refuse": True}),
    ("refuse", "who supplies the silicone pad for sfb3", {"refuse": True}),
    ("refuse", "oven temp for the sfb3 cure?", {"refuse": True}),
    ("refuse", "which adhesive do we use on the sfb3 pad, brand/type", {"refuse": True}),
    ("refuse", "laser power setting for marking fbk8", {"refuse": True}),
    ("refuse", "how many fbk8 do we make per shift", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
