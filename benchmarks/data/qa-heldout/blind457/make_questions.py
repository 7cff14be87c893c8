"""Write questions.jsonl of the blind457 held-out set (run from this folder).

    python3 make_questions.py

Expectations follow the documents in docs/ as `kb show <ID> --json` reads them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*names: str) -> str:
    """A pattern that needs every product, by ID or by kind, as whole words."""
    return "".join(rf"(?=[\s\S]*\b(?:{n})\b)" for n in names)


CRG7 = r"CRG7|roller glider"
CES4 = r"CES4|clamp end stop"
WGL2 = r"WGL2|wave glider"
MES9 = r"MES9|magnetic end stop"

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building a CRG7 roller glider?", {"all": ["Mount glider body"]}),
    ("first_last", "Which operation closes out the roller glider CRG7?", {"all": ["Roll test"]}),
    ("first_last", "On the clamp end stop CES4, what do we start with?", {"all": ["Load stop housing"]}),
    ("first_last", "what's the final op on CES4", {"all": ["Clamp force test"]}),
    ("first_last", "How does the wave glider WGL2 finish - what's the last step?", {"all": ["Pull test"]}),
    ("first_last", "Magnetic end stop MES9: which step comes first?", {"all": ["Clamp stop body"]}),
    # product_tools
    ("product_tools", "Give me the full list of tools needed to assemble the CRG7.",
     {"all": ["assembly fixture", "arbor press", "fitting pliers", "snap pliers", "crimping tool", "test rail"],
      "none": ["torque screwdriver", "force gauge", "clip press"]}),
    ("product_tools", "Which tools does the clamp end stop CES4 line need, all of them?",
     {"all": ["assembly fixture", "plate gripper", "torque screwdriver", "arbor press", "snap pliers",
              "label applicator", "force gauge"],
      "none": ["crimping tool", "clamping vice", "fitting pliers"]}),
    ("product_tools", "What tooling do I have to put at the stations for the wave glider WGL2?",
     {"all": ["assembly fixture", "shoe press", "snap pliers", "clip press", "threading needle", "pull tester"],
      "none": ["arbor press", "torque screwdriver"]}),
    ("product_tools", "Every tool the MES9 magnetic end stop uses, please.",
     {"all": ["clamping vice", "glue dispenser", "curing lamp", "arbor press", "torque screwdriver", "force gauge"],
      "none": ["assembly fixture", "snap pliers"]}),
    ("product_tools", "Which tools are needed for both the roller glider CRG7 and the clamp end stop CES4?",
     {"all": ["assembly fixture", "arbor press", "snap pliers"],
      "none": ["fitting pliers", "crimping tool", "plate gripper", "torque screwdriver", "label applicator", "force gauge"]}),
    # product_parts
    ("product_parts", "What parts make up a CRG7 roller glider?", {"ids": ["p12960", "p12961", "p12962", "p12963", "p12964"]}),
    ("product_parts", "List all the part numbers that go into the clamp end stop CES4.",
     {"ids": ["p12966", "p12967", "p12968", "p12969", "p12970", "p12971"]}),
    ("product_parts", "Which components do we need in stock to build WGL2 wave gliders?",
     {"ids": ["p12972", "p12973", "p12974", "p12964", "p12975"]}),
    ("product_parts", "bill of materials for the magnetic end stop MES9?",
     {"ids": ["p12976", "p12977", "p12978", "p12969", "p12966"]}),
    # before_after
    ("before_after", "On the CRG7, what has to be finished immediately before the roll test can start?",
     {"all": ["Crimp axle ends", "Attach glider clip"], "none": ["Press axle", "Fit rollers", "Mount glider body", "Snap hook ring"]}),
    ("before_after", "Before the axle ends get crimped on the roller glider, which operations must all be done?",
     {"all": ["Mount glider body", "Press axle", "Fit rollers"], "none": ["Snap hook ring", "Attach glider clip", "Roll test"]}),
    ("before_after", "Which CRG7 operations can only happen once the hook ring has been snapped in?",
     {"all": ["Attach glider clip", "Roll test"], "none": ["Press axle", "Fit rollers", "Crimp axle ends"]}),
    ("before_after", "For the clamp end stop CES4, which ops directly feed into fitting the cover cap?",
     {"all": ["Drive set screws", "Press rubber buffer"],
      "none": ["Insert clamp plate", "Load stop housing", "Apply label", "Clamp force test"]}),
    ("before_after", "On CES4, does pressing in the rubber buffer have to wait for the clamp plate to be inserted?",
     {"yes": False}),
    ("before_after", "What all has to be done on the MES9 before the set screw gets driven in?",
     {"all": ["Clamp stop body", "Press rubber buffer"], "none": ["Glue magnet", "Cure adhesive", "Holding force test"]}),
    ("before_after", "Wave glider WGL2: what comes right after the tape clip is fitted?",
     {"all": ["Attach glider clip"], "none": ["Insert slide shoe", "Pull test", "Place carrier"]}),
    # times
    ("times", "How long does one CRG7 roller glider take to assemble in total?", {"pattern": r"\b360\b|\b6(\.0)? ?min"}),
    ("times", "What's the time for step 4 on the CES4?", {"pattern": r"\b45\b"}),
    ("times", "On the magnetic end stop, how long do we let the adhesive cure?", {"pattern": r"\b180\b|\b3(\.0)? ?min"}),
    ("times", "How much time does crimping the axle ends on the roller glider take?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "What's the total work content of the MES9?", {"pattern": r"\b435\b|\b7\.25 ?min|\b7 ?min(utes)? 15"}),
    ("times", "Add up all the step times for clamp end stop CES4 - what do you get?", {"pattern": r"\b205\b"}),
    ("times", "Which takes longer to build, the clamp end stop CES4 or the magnetic end stop MES9, and by how much?",
     {"all": ["205", "435"]}),
    # counts
    ("counts", "How many operations are in the wave glider WGL2 process?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does CES4 call for?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct part numbers are in the roller glider CRG7?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "Does the magnetic end stop MES9 have more steps than the clamp end stop CES4?", {"yes": False}),
    ("counts", "tool count for MES9?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Counting every single piece, both set screws included, how many parts go into one CES4?",
     {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Which of our products need the arbor press?",
     {"pattern": prods(CRG7, CES4, MES9), "none": ["WGL2", "wave glider"]}),
    ("products_using", "Which products are the snap pliers used on?",
     {"pattern": prods(CRG7, CES4, WGL2), "none": ["MES9", "magnetic"]}),
    ("products_using", "Where do we use the torque screwdriver - which products?",
     {"pattern": prods(CES4, MES9), "none": ["CRG7", "WGL2", "roller glider", "wave glider"]}),
    ("products_using", "Which products is part p12964 built into?",
     {"pattern": prods(CRG7, WGL2), "none": ["CES4", "MES9", "end stop"]}),
    ("products_using", "Which products have a rubber buffer in them?",
     {"pattern": prods(CES4, MES9), "none": ["CRG7", "WGL2", "roller glider", "wave glider"]}),
    ("products_using", "If the assembly fixture goes down, which products can't we build?",
     {"pattern": prods(CRG7, CES4, WGL2), "none": ["MES9", "magnetic"]}),
    # loose_step
    ("loose_step", "On the roller glider, which step is the one where the wheels go onto the axle?",
     {"all": ["Fit rollers"]}),
    ("loose_step", "CRG7 - the bit where the axle ends get squashed so nothing slides off: what tool is used there?",
     {"all": ["crimping tool"]}),
    ("loose_step", "On the MES9, which parts are needed where the magnet gets glued in?",
     {"ids": ["p12977", "p12978"]}),
    ("loose_step", "For the CES4, what tool is used when the sticker goes on?", {"all": ["label applicator"]}),
    ("loose_step", "In the wave glider WGL2, what number is the step where the cord gets threaded through?",
     {"all": ["Thread spacer cord"], "pattern": r"\b5\b|\bfifth\b"}),
    ("loose_step", "On MES9, which part goes in when the body is put in the vice at the start?", {"ids": ["p12976"]}),
    # part_ref
    ("part_ref", "What is p12962?", {"all": ["nylon roller"]}),
    ("part_ref", "How many of p12966 does one CES4 need?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "what's p12978 and which product is it used in", {"all": ["adhesive"], "pattern": MES9}),
    ("part_ref", "Which step of the wave glider uses p12973?", {"all": ["Insert slide shoe"]}),
    ("part_ref", "Tell me what part p12975 is.", {"all": ["spacer cord"]}),
    # refuse
    ("refuse", "What torque do the set screws on the CES4 get tightened to?", {"refuse": True}),
    ("refuse", "How long does it take to assemble one wave glider WGL2?", {"refuse": True}),
    ("refuse", "Who supplies the neodymium magnets for the MES9?", {"refuse": True}),
    ("refuse", "What colour are the nylon rollers on the CRG7 roller glider?", {"refuse": True}),
    ("refuse", "What's the minimum holding force the magnetic end stop has to reach in its test?", {"refuse": True}),
    ("refuse", "What does the pull test weight on the WGL2 weigh?", {"refuse": True}),
    ("refuse", "What is the last operation on the ceiling glider CGL5?", {"refuse": True}),
    ("refuse", "What's the unit cost of a clamp end stop CES4?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
