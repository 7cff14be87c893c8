"""Write questions.jsonl of the blind612 held-out set (run from this folder: python3 make_questions.py).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(a: str, b: str) -> str:
    """Whole-word match of two product IDs anywhere in the answer, in any order."""
    return rf"(?s)(?=.*\b{a}\b)(?=.*\b{b}\b)"


Q = [
    # ---------------------------------------------------------------- first_last (6)
    ("first_last", "I've got a technician on the phone who is building the LMB7 lens mount bayonet for the first "
     "time. He'd like to know which operation he starts with.", {"all": ["Clamp bayonet flange"]}),
    ("first_last", "Caller from the bayonet bench: once an LMB7 is nearly done, what's the very last operation "
     "before it leaves the station?", {"all": ["Check flange distance"]}),
    ("first_last", "A tech on the camera body bayonet cell (CBB5) asked me what finishes off the routing. What is "
     "the final op there?", {"all": ["Test lens lock"]}),
    ("first_last", "New hire on the click-stop aperture ring, APR3. She wants to know what the first job is when "
     "she picks up a ring.", {"all": ["Mount aperture ring"]}),
    ("first_last", "Someone on the de-click ring line says the DAR8 instructions are on the other screen. Which "
     "operation opens the sequence?", {"all": ["Place ring blank"]}),
    ("first_last", "The DAR8 operator is asking what the closing step is on that ring, he thinks it's the run-in "
     "but isn't sure.", {"all": ["Measure turning torque"]}),
    # ---------------------------------------------------------------- product_tools (5)
    ("product_tools", "Our tool crib is kitting a new station for the LMB7 bayonet. They asked me to get the "
     "complete list of tools the routing calls for.",
     {"all": ["mount fixture", "ESD tweezers", "spring hook", "torque driver", "baffle press", "flange gauge"]}),
    ("product_tools", "Technician setting up for CBB5 body bayonets wants every tool that appears anywhere in the "
     "routing, so nothing's missing at start of shift.",
     {"all": ["ring nest", "spring hook", "button press", "ESD tweezers", "torque driver", "flange gauge",
              "reference lens"]}),
    ("product_tools", "For the click-stop aperture ring APR3 — what tooling does the operator need at the bench, "
     "all of it please.",
     {"all": ["soft-jaw fixture", "grease syringe", "ball tweezers", "hex key", "click force gauge",
              "lacquer pen"],
      "none": ["ring press", "torque meter", "run-in spindle"]}),
    ("product_tools", "Line lead on the de-click ring asked which tools the DAR8 process uses, start to finish.",
     {"all": ["soft-jaw fixture", "grease syringe", "ring press", "hex key", "run-in spindle", "torque meter"],
      "none": ["ball tweezers", "lacquer pen", "click force gauge"]}),
    ("product_tools", "The DAR8 tech borrowed the click force gauge from the next bench and wants to know whether "
     "his ring actually needs it at any point. Does it?", {"yes": False}),
    # ---------------------------------------------------------------- product_parts (4)
    ("product_parts", "Stores is picking a kit for one LMB7 lens mount bayonet. Which part numbers go into it?",
     {"ids": ["p15540", "p15541", "p15542", "p15543", "p15544", "p15545", "p15546"]}),
    ("product_parts", "A planner wants the bill of parts for the camera body bayonet CBB5 — every part number "
     "used across the routing.",
     {"ids": ["p15547", "p15548", "p15549", "p15550", "p15551", "p15543"]}),
    ("product_parts", "Could you tell the APR3 operator which part numbers she should have on the tray for a "
     "complete click-stop ring?",
     {"ids": ["p15552", "p15553", "p15554", "p15555", "p15556", "p15558"]}),
    ("product_parts", "Material handler asks: what parts are consumed building one DAR8 de-click aperture ring? "
     "He needs the numbers.", {"ids": ["p15557", "p15558", "p15559", "p15555"]}),
    # ---------------------------------------------------------------- before_after (7)
    ("before_after", "On the LMB7, the tech wants to screw the flange to the barrel now. He asked what all has to "
     "be finished before that, going right back to the start.",
     {"all": ["Clamp bayonet flange", "Insert locking pin", "Fit pin spring", "Mount contact block"],
      "none": ["Snap in rear baffle", "Check flange distance"]}),
    ("before_after", "She's just mounted the contact block on an LMB7. Which operations depend on that being done, "
     "either directly or further down the line?",
     {"all": ["Screw flange to barrel", "Snap in rear baffle", "Check flange distance"],
      "none": ["Clamp bayonet flange", "Insert locking pin", "Fit pin spring"]}),
    ("before_after", "CBB5 question: the op where the ring gets screwed to the front plate — which operations "
     "does it wait on directly?",
     {"all": ["Insert leaf springs", "Set button spring", "Place contact board"],
      "none": ["Gauge flange depth", "Test lens lock"]}),
    ("before_after", "Tech on CBB5 has just loaded the mount ring into the nest. What can he move on to right "
     "after that?",
     {"all": ["Insert leaf springs", "Fit release button", "Place contact board"], "none": ["Test lens lock"]}),
    ("before_after", "APR3 operator has the click ball in. What's the next operation that follows from it?",
     {"all": ["Fit click spring"], "none": ["Grease click track", "Mount aperture ring"]}),
    ("before_after", "On the click-stop ring APR3, does greasing the click track have to wait until the click "
     "ball has gone in? The operator would rather grease first.", {"yes": False}),
    ("before_after", "The DAR8 tech has just fastened the scale ring. What does he do next?",
     {"all": ["Run in damping"], "none": ["Press on scale ring", "Grease bearing face"]}),
    # ---------------------------------------------------------------- times (7)
    ("times", "Line balancing question on the LMB7: how long is allowed for screwing the flange onto the lens barrel?",
     {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "Supervisor asked what the total assembly time of one LMB7 bayonet adds up to.",
     {"pattern": r"\b385\b|6 ?min(ute)?s? (and )?25"}),
    ("times", "Tech says step 3 of the LMB7 feels slow. What time does the routing give for it?",
     {"pattern": r"\b40\b"}),
    ("times", "On the camera body bayonet, how much time is set for gauging the flange depth?",
     {"pattern": r"\b60\b|\b1 ?min"}),
    ("times", "Planner wants the overall work content of CBB5 — all ops added up.",
     {"pattern": r"\b280\b|4 ?min(ute)?s? (and )?40"}),
    ("times", "DAR8: the run-in where they turn the ring back and forth — how long is that supposed to take?",
     {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "What does a complete de-click aperture ring DAR8 take in total, from blank to torque check?",
     {"pattern": r"\b375\b|6 ?min(ute)?s? (and )?15"}),
    # ---------------------------------------------------------------- counts (6)
    ("counts", "Quick one from the LMB7 bench: how many steps are in that routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Tool crib wants to know how many different tools CBB5 uses in total.",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Planner setting up the DAR8 traveller wants to know how many operations the de-click ring goes through.", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "The APR3 operator asks how many distinct part numbers make up the click-stop ring.",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "On the camera body bayonet, how many leaf springs get slid under the lugs per unit?",
     {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "Counting every single piece, screws and shims included, how many parts go into one LMB7?",
     {"pattern": r"\b11\b|\beleven\b"}),
    # ---------------------------------------------------------------- products_using (6)
    ("products_using", "We're short one spring hook this week. Which products have a step that needs it?",
     {"pattern": both("LMB7", "CBB5"), "none": ["APR3", "DAR8"]}),
    ("products_using", "The grease syringe is being sent for cleaning — which of our products will be affected?",
     {"pattern": both("APR3", "DAR8"), "none": ["LMB7", "CBB5"]}),
    ("products_using", "Purchasing wants to know which products use the countersunk screw p15543.",
     {"pattern": both("LMB7", "CBB5"), "none": ["APR3", "DAR8"]}),
    ("products_using", "Grub screw p15555 is on backorder. Which builds does that hit?",
     {"pattern": both("APR3", "DAR8"), "none": ["LMB7", "CBB5"]}),
    ("products_using", "Metrology is recalibrating the flange gauge tomorrow. Which products is it used on?",
     {"pattern": both("LMB7", "CBB5"), "none": ["APR3", "DAR8"]}),
    ("products_using", "Quality put the damping grease lot on hold this morning. Which of our products is that grease used in?",
     {"pattern": both("APR3", "DAR8"), "none": ["LMB7", "CBB5"]}),
    # ---------------------------------------------------------------- loose_step (6)
    ("loose_step", "On the CBB5, the bit where the three little springs get tucked under the bayonet lugs — "
     "what tool is that done with?", {"all": ["spring hook"]}),
    ("loose_step", "For the LMB7, the black light shield that clicks into the back opening: which part number is "
     "that?", {"ids": ["p15545"]}),
    ("loose_step", "DAR8 tech asks about the step where the ring gets spun end to end to spread the grease — how "
     "long is allotted?", {"pattern": r"\b120\b|\b2 ?min"}),
    ("loose_step", "APR3 — when they dab the white paint into the engraved mark at the end, what do they use?",
     {"all": ["lacquer pen"]}),
    ("loose_step", "On the LMB7, the job where the flange is bolted down onto the barrel with the shims under "
     "it: which parts go in at that step?", {"ids": ["p15543", "p15546"]}),
    ("loose_step", "APR3 operator: the step where the steel ball gets pushed into its hole, which tool is "
     "called for?", {"all": ["ball tweezers"]}),
    # ---------------------------------------------------------------- part_ref (5)
    ("part_ref", "A tech found a bag labelled p15546 at the bayonet bench. What is that part?",
     {"all": ["adjustment shim"]}),
    ("part_ref", "Kitting for the de-click ring line, the handler asks how many of p15555 one DAR8 ring takes.", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "The CBB5 operator wants to know how many p15543 screws go into each body bayonet.",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("part_ref", "A CBB5 tech is holding a loose p15549 from the kit and isn't sure what it is. What is that part on the camera body bayonet?", {"all": ["button spring"]}),
    ("part_ref", "Someone on the APR3 line came across p15553 on the pick list and asked me what that part actually is.", {"all": ["click ball"]}),
    # ---------------------------------------------------------------- refuse (8)
    ("refuse", "The APR3 supervisor wants to know the total assembly time of a click-stop ring.", {"refuse": True}),
    ("refuse", "An industrial engineer is timing the APR3 bench and asked how long the click stop check is supposed to take.", {"refuse": True}),
    ("refuse", "LMB7 tech with the torque driver in hand: what torque setting should the countersunk screws be tightened to?", {"refuse": True}),
    ("refuse", "Purchasing is chasing a late delivery. Who is the supplier of the leaf springs for the camera body bayonet?", {"refuse": True}),
    ("refuse", "What is the nominal flange focal distance in millimetres that the LMB7 check is looking for?",
     {"refuse": True}),
    ("refuse", "HR is planning the rota and asked how many operators the DAR8 station is staffed with per shift.", {"refuse": True}),
    ("refuse", "The APR3 operator got a reading on the click force gauge; what's the maximum allowed click force, in newtons?", {"refuse": True}),
    ("refuse", "A caller asked how many steps the ARX2 aperture ring has — can you tell me?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
