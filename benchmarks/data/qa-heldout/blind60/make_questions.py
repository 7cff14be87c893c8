"""Write questions.jsonl of the blind60 held-out set (run from this folder).

Expectations follow the committed documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Written blind: no engine answer was seen.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*want):
    """Whole-word pattern: every product in want named; the other products go to `none`-style lookaheads."""
    others = [p for p in ("DRN4", "SCH8", "HAG2", "LFS5") if p not in want]
    pat = "(?s)^" + "".join(rf"(?=.*\b{p}\b)" for p in want) + "".join(rf"(?!.*\b{p}\b)" for p in others)
    return {"pattern": pat}


Q = [
    # first_last (6)
    ("first_last", "what do you start with on the drawer runner?", {"all": ["Load outer rail"]}),
    ("first_last", "and the very last thing on DRN4 before it goes out?", {"all": ["Cycle test"]}),
    ("first_last", "hinge SCH8 - whats the final op?", {"all": ["Closing test"]}),
    ("first_last", "Which step kicks off the glide build?", {"all": ["Press threaded insert"]}),
    ("first_last", "what do we wrap up the height adjuster with", {"all": ["Load test"]}),
    ("first_last", "first thing I do on the flap stay?", {"all": ["Clamp stay housing"]}),
    # product_tools (5)
    ("product_tools", "what tools do i need to build the drawer runner?",
     {"all": ["runner fixture", "cage inserter", "clip press", "spring hook", "rivet gun", "grease dispenser",
              "cycle tester"]}),
    ("product_tools", "Can you list all the tooling for the soft-close hinge?",
     {"all": ["cup nest", "clip press", "arm fixture", "pin press", "spring hook", "screwdriver", "hinge test rig"]}),
    ("product_tools", "what equipment is used on HAG2",
     {"all": ["insert press", "grease dispenser", "nut runner", "clip press", "screwdriver", "load tester"]}),
    ("product_tools", "which tools come up in the lift-up flap stay instruction?",
     {"all": ["housing fixture", "spring press", "spring hook", "rivet gun", "pad tweezers", "pin press",
              "clip press", "force gauge"]}),
    ("product_tools", "on the drawer runner, is there a tool I end up using in two different steps?",
     {"all": ["runner fixture"]}),
    # product_parts (4)
    ("product_parts", "what parts go into the drawer runner, all of them?",
     {"ids": ["p6101", "p6102", "p6103", "p6104", "p6105", "p6106", "p6107", "p6108"]}),
    ("product_parts", "give me the full parts list for SCH8",
     {"ids": ["p6121", "p6122", "p6123", "p6124", "p6125", "p6126", "p6110", "p6128"]}),
    ("product_parts", "which components does the glide need?",
     {"ids": ["p6141", "p6142", "p6143", "p6108", "p6146", "p6144", "p6145", "p6110"]}),
    ("product_parts", "what do I have to pick from stock for one flap stay",
     {"ids": ["p6161", "p6162", "p6163", "p6164", "p6107", "p6165", "p6166", "p6167"]}),
    # before_after (7)
    ("before_after", "on the runner, what has to be finished right before the end stops get riveted?",
     {"all": ["middle rail", "tension spring"], "none": ["Grease", "Cycle test"]}),
    ("before_after", "DRN4: everything that must be done before I can grease the tracks?",
     {"all": ["outer rail", "ball cage", "middle rail", "damper", "tension spring", "end stops"],
      "none": ["Cycle test"]}),
    ("before_after", "does the ball cage have to be in before I clip the damper on the runner?", {"yes": False}),
    ("before_after", "hinge: once the cup is loaded, what can come straight after?",
     {"all": ["damper cylinder", "hinge arm"], "none": ["pivot pins", "closing spring", "mounting plate"]}),
    ("before_after", "what all needs doing before the closing spring goes on the hinge",
     {"all": ["hinge cup", "damper cylinder", "hinge arm", "pivot pins"],
      "none": ["mounting plate", "overlay", "Closing test"]}),
    ("before_after", "on the glide, what's next after the lock nut?",
     {"all": ["felt pad"], "none": ["Join foot", "Drive mounting screws", "Load test"]}),
    ("before_after", "flap stay - what do I have to have done just before pinning the arm to the bracket?",
     {"all": ["Hook lever arm", "brake pad"], "none": ["Snap cover cap", "Holding force check"]}),
    # times (7)
    ("times", "how long should clipping the damper on the drawer runner take?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "total time for one DRN4?", {"pattern": r"\b400\b"}),
    ("times", "how many seconds is op 50 on the hinge, the spring one", {"pattern": r"\b35\b"}),
    ("times", "what's the whole build time for the soft close hinge", {"pattern": r"\b230\b"}),
    ("times", "how long for pushing the gas spring in on LFS5?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "roughly how long is a complete flap stay?", {"pattern": r"\b540\b|\b9 min"}),
    ("times", "on the hinge, the step where the plate gets clicked on - how long is that?", {"pattern": r"\b40\b"}),
    # counts (6)
    ("counts", "how many steps are there for the glide?", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "how many different tools does the drawer runner use", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "number of distinct tools on the flap stay?", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "how many pivot pins go in a hinge?", {"pattern": r"\b(2|two)\b"}),
    ("counts", "how many chipboard screws do I set on the height adjuster glide", {"pattern": r"\b(4|four)\b"}),
    ("counts", "the runner gets end stops riveted on - how many of them?", {"pattern": r"\b(2|two)\b"}),
    # products_using (6)
    ("products_using", "which products use the clip press?", prods("DRN4", "SCH8", "HAG2", "LFS5")),
    ("products_using", "where else do we use the spring hook, which products?", prods("DRN4", "SCH8", "LFS5")),
    ("products_using", "what do we build with the rivet gun", prods("DRN4", "LFS5")),
    ("products_using", "which products need slide grease?", prods("DRN4", "HAG2")),
    ("products_using", "p6110 - which products is that in?", prods("SCH8", "HAG2")),
    ("products_using", "is the pin press used on more than one product? which ones", prods("SCH8", "LFS5")),
    # loose_step (6)
    ("loose_step", "drawer runner, the greasing bit - what do I do it with?", {"all": ["grease dispenser"]}),
    ("loose_step", "on the hinge when you push the little pins through, what tool is that?", {"all": ["pin press"]}),
    ("loose_step", "glide: where you click the foot onto the spindle, which tool?",
     {"all": ["clip press"], "none": ["nut runner"]}),
    ("loose_step", "the felt bit on the glide, what part numbers go in there?", {"ids": ["p6144", "p6145"]}),
    ("loose_step", "what tool for putting the brake thing into the flap stay bracket?", {"all": ["pad tweezers"]}),
    ("loose_step", "flap stay, when the gas strut gets pushed into the housing, what do I use?",
     {"all": ["spring press"], "none": ["spring hook"]}),
    # part_ref (5)
    ("part_ref", "what is p6104 for?", {"all": ["damper"]}),
    ("part_ref", "how many p6124 does one hinge take", {"pattern": r"\b(2|two)\b"}),
    ("part_ref", "what's p6165", {"all": ["brake pad"]}),
    ("part_ref", "which step is p6146 used in?", {"all": ["lock nut"]}),
    ("part_ref", "how many of p6107 go into the flap stay?", {"pattern": r"\b(2|two)\b"}),
    # refuse (8)
    ("refuse", "what torque do the chipboard screws on the glide get?", {"refuse": True}),
    ("refuse", "who supplies the gas springs for the flap stay?", {"refuse": True}),
    ("refuse", "how long does a height adjuster glide take to assemble in total?", {"refuse": True}),
    ("refuse", "what colour is the cover cap on the flap stay?", {"refuse": True}),
    ("refuse", "how much does one drawer runner cost us?", {"refuse": True}),
    ("refuse", "what load in kg is the flap stay rated for?", {"refuse": True}),
    ("refuse", "how many operators work the hinge line?", {"refuse": True}),
    ("refuse", "what brand of slide grease do we buy?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
