"""Write questions.jsonl of the blind416 held-out set (run from this folder).

    PYTHONPATH=/path/to/repo /path/to/.venv/bin/python make_questions.py

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
Each question carries a hand-written reference answer (what a careful reader of the documents would say,
not an engine answer) that is scored with score_expect before the file is written, so that a broken
pattern or a typo in an expectation is caught here; the reference answers are not written out.
"""

import json
import re
from pathlib import Path

HERE = Path(__file__).resolve().parent

ALL4 = ("RKC3", "TGH4", "HQC6", "PGH5")
KIND = {
    "RKC3": "ratcheting keyless chuck",
    "TGH4": "two-speed gearbox housing",
    "HQC6": "hex quick-change chuck",
    "PGH5": "planetary gear housing",
}


def products(*ids):
    """Every listed product by whole-word ID (or its kind), the others never named."""
    pat = "(?s)" + "".join(rf"(?=.*(?:\b{i}\b|{KIND[i]}))" for i in ids)
    return {"pattern": pat, "none": [p for p in ALL4 if p not in ids]}


Q = []


def q(category, question, expect, ref):
    Q.append((category, question, expect, ref))


# ---- first_last (6)
q("first_last", "What's the very first thing done when we build an RKC3 chuck?",
  {"all": ["Load chuck body"], "none": ["Grip test"]}, "Step 1, Load chuck body.")
q("first_last", "which operation finishes off the TGH4 gearbox housing?",
  {"all": ["Noise test"], "none": ["Clamp housing"]}, "The last step is op 80, Noise test.")
q("first_last", "hqc6 - what do we start with on the bench?",
  {"all": ["Clamp spindle"], "none": ["Bit retention check"]}, "Step 1 Clamp spindle.")
q("first_last", "Last job on the planetary gear housing PGH5?",
  {"all": ["Spin check"], "none": ["Load gear housing"]}, "Step 7, Spin check.")
q("first_last", "Before an RKC3 leaves the chuck cell, what is the final operation it gets?",
  {"all": ["Grip test"], "none": ["Load chuck body"]}, "Grip test (step 7).")
q("first_last", "On the two-speed gearbox housing, which op comes first?",
  {"all": ["Clamp housing"], "none": ["Noise test"]}, "Op 10 Clamp housing.")

# ---- product_tools (5)
q("product_tools", "Give me every tool the RKC3 routing calls for.",
  {"all": ["chuck fixture", "jaw setting gauge", "ring pliers", "arbor press", "grease dispenser", "torque tester"],
   "none": ["torque driver", "housing fixture"]},
  "chuck fixture, jaw setting gauge, ring pliers, arbor press, grease dispenser, torque tester")
q("product_tools", "What tooling has to be at the station to build TGH4 start to finish?",
  {"all": ["housing fixture", "arbor press", "gear gripper", "selector pliers", "grease dispenser", "torque driver",
           "ring pliers", "run-in test bench"], "none": ["torque tester", "pull gauge"]},
  "housing fixture, arbor press, gear gripper, selector pliers, grease dispenser, torque driver, ring pliers, "
  "run-in test bench")
q("product_tools", "tools list for the hex quick-change chuck please",
  {"all": ["spindle vise", "magnetic pick-up", "spring guide", "arbor press", "ring pliers", "pull gauge"],
   "none": ["grease dispenser", "torque tester"]},
  "spindle vise, magnetic pick-up, spring guide, arbor press, ring pliers, pull gauge")
q("product_tools", "Which tools will I need to put a PGH5 together?",
  {"all": ["housing fixture", "arbor press", "grease dispenser", "gear gripper", "torque driver", "torque tester"],
   "none": ["ring pliers", "selector pliers", "run-in test bench"]},
  "housing fixture, arbor press, grease dispenser, gear gripper, torque driver, torque tester")
q("product_tools", "Is a torque driver used anywhere on RKC3?",
  {"yes": False}, "No, RKC3 does not use a torque driver.")

# ---- product_parts (4)
q("product_parts", "What parts go into the ratcheting keyless chuck RKC3? I need the part numbers.",
  {"ids": ["p12280", "p12281", "p12282", "p12283", "p12284", "p12285", "p12286"]},
  "p12280, p12281 x3, p12282, p12283, p12284 x2, p12285, p12286")
q("product_parts", "Full parts list for TGH4, please.",
  {"ids": ["p12285", "p12287", "p12288", "p12289", "p12290", "p12291", "p12292", "p12293", "p12294"]},
  "p12287, p12288, p12289, p12290 x3, p12291, p12285, p12292, p12293 x4, p12294")
q("product_parts", "which part numbers do I have to kit for one HQC6?",
  {"ids": ["p12294", "p12295", "p12296", "p12297", "p12298"]},
  "p12295, p12296 x2, p12297, p12298, p12294")
q("product_parts", "List the components of the planetary gear housing.",
  {"ids": ["p12285", "p12288", "p12289", "p12290", "p12292", "p12293", "p12299"]},
  "p12299, p12288, p12285, p12289, p12290 x3, p12292, p12293 x4")

# ---- before_after (7)
q("before_after", "On RKC3, what has to be finished right before the outer sleeve gets pressed on?",
  {"all": ["Fit ratchet ring", "Grease jaw threads"], "none": ["Grip test"]},
  "Step 6 waits directly on step 3 Fit ratchet ring and step 5 Grease jaw threads.")
q("before_after", "Once the split nut is pressed in on the RKC3, what's the next operation?",
  {"all": ["Grease jaw threads"], "none": ["Grip test", "Fit ratchet ring", "Press outer sleeve"]},
  "Step 5, Grease jaw threads.")
q("before_after", "Everything that must be done before op 60 on TGH4 can start?",
  {"all": ["Clamp housing", "Press ring gear", "Insert planet carrier", "Fit speed selector", "Grease gears"],
   "none": ["Fit retaining ring", "Noise test"]},
  "Clamp housing, Press ring gear, Insert planet carrier, Fit speed selector, Grease gears.")
q("before_after", "TGH4: after the speed selector has been fitted, which step does it feed into?",
  {"all": ["Screw end cover"], "none": ["Noise test", "Fit retaining ring"]},
  "Op 60 Screw end cover.")
q("before_after", "For PGH5, which steps feed straight into installing the planet set?",
  {"all": ["Grease ring gear", "Build planet set"], "none": ["Screw end cover", "Spin check"]},
  "Step 3 Grease ring gear and step 4 Build planet set.")
q("before_after", "Does the RKC3 grip test depend on the jaws having been inserted?",
  {"yes": True}, "Yes: Insert jaws, then Press split nut, Grease jaw threads, Press outer sleeve, Grip test.")
q("before_after", "What comes straight after the locking balls go in on HQC6?",
  {"all": ["Fit sleeve spring"], "none": ["Press release sleeve", "Bit retention check"]},
  "Step 3 Fit sleeve spring.")

# ---- times (7)
q("times", "How long does pressing the outer sleeve take on RKC3?",
  {"pattern": r"\b90\b|1\.5 min"}, "90 s (1.5 min).")
q("times", "What's the total assembly time for one RKC3?",
  {"pattern": r"\b415\b"}, "415 s in all.")
q("times", "time for op 60 on the gearbox housing TGH4?",
  {"pattern": r"\b75\b"}, "Op 60 Screw end cover takes 75 s.")
q("times", "Add up all the step times on TGH4 for me.",
  {"pattern": r"\b370\b"}, "370 s.")
q("times", "How many seconds is the release sleeve press on the HQC6?",
  {"pattern": r"\b30\b"}, "30 s (0.5 min).")
q("times", "Overall, how long does it take to build one hex quick-change chuck?",
  {"pattern": r"\b165\b"}, "165 s.")
q("times", "How much time is allowed for step 3 of TGH4?",
  {"pattern": r"\b55\b"}, "Step 3 Insert planet carrier: 55 s.")

# ---- counts (6)
q("counts", "How many steps are there in the RKC3 routing?",
  {"pattern": r"\b7\b|\bseven\b"}, "7 steps.")
q("counts", "How many operations does a TGH4 go through?",
  {"pattern": r"\b8\b|\beight\b"}, "8 operations.")
q("counts", "How many different part numbers does the HQC6 use?",
  {"pattern": r"\b5\b|\bfive\b"}, "5 part numbers.")
q("counts", "how many distinct tools does PGH5 need?",
  {"pattern": r"\b6\b|\bsix\b"}, "6 tools.")
q("counts", "How many cover screws go into one TGH4?",
  {"pattern": r"\b4\b|\bfour\b"}, "4 cover screws.")
q("counts", "What's the step count for the hex quick-change chuck?",
  {"pattern": r"\b6\b|\bsix\b"}, "6 steps.")

# ---- products_using (6)
q("products_using", "Which of our products use the arbor press?",
  products("RKC3", "TGH4", "HQC6", "PGH5"), "RKC3, TGH4, HQC6 and PGH5.")
q("products_using", "Where else are the ring pliers needed — which products?",
  products("RKC3", "TGH4", "HQC6"), "RKC3 step 3, TGH4 op 70, HQC6 step 5.")
q("products_using", "which products is the torque tester used on?",
  products("RKC3", "PGH5"), "RKC3 (Grip test) and PGH5 (Spin check).")
q("products_using", "What products is the lithium grease p12285 used in?",
  products("RKC3", "TGH4", "PGH5"), "RKC3, TGH4 and PGH5.")
q("products_using", "p12294 - which products take it?",
  products("TGH4", "HQC6"), "TGH4 and HQC6.")
q("products_using", "If the gear gripper breaks, which products are affected?",
  products("TGH4", "PGH5"), "TGH4 and PGH5.")

# ---- loose_step (6)
q("loose_step", "On RKC3, which tool do we use where the three jaws go into the body?",
  {"all": ["jaw setting gauge"]}, "Step 2 Insert jaws uses the jaw setting gauge.")
q("loose_step", "TGH4, the bit where the speed slide clicks into the side slot: what part goes in there?",
  {"ids": ["p12291"]}, "Op 40 Fit speed selector: 1 speed selector p12291.")
q("loose_step", "In the HQC6 instruction, which step is the one where the balls get dropped into the cross holes?",
  {"all": ["Insert locking balls"]}, "Step 2, Insert locking balls.")
q("loose_step", "What tool is used when the planet gears are put on the carrier pins for PGH5?",
  {"all": ["gear gripper"]}, "Step 4 Build planet set: gear gripper.")
q("loose_step", "For TGH4, how long does running the box in both speeds and listening for noise take?",
  {"pattern": r"\b90\b|1\.5 min"}, "Op 80 Noise test: 90 s.")
q("loose_step", "RKC3 - the step where the ring and its little spring go onto the rear collar, which parts are used there?",
  {"ids": ["p12282", "p12283"]}, "Step 3 Fit ratchet ring: ratchet ring p12282, pawl spring p12283.")

# ---- part_ref (5)
q("part_ref", "What is p12296 for?",
  {"all": ["locking ball"]},
  "p12296 are the locking balls, 2 of them, HQC6 step 2 Insert locking balls.")
q("part_ref", "How many of p12290 go into one TGH4?",
  {"pattern": r"\b3\b|\bthree\b"}, "3 planet gears p12290 (op 30).")
q("part_ref", "Which step uses part p12284, and how many pieces?",
  {"all": ["Press split nut"], "pattern": r"\b2\b|\btwo\b"}, "RKC3 step 4 Press split nut, 2 split nut halves.")
q("part_ref", "what's p12299?",
  {"all": ["planetary gear housing"]}, "p12299 is the planetary gear housing, base part of PGH5 step 1.")
q("part_ref", "In which step of PGH5 does p12292 get fitted?",
  {"all": ["Screw end cover"]}, "Step 6 Screw end cover.")

# ---- refuse (8): nothing in the documents answers these
REF = "The documents do not say."
q("refuse", "How long does the spin check take on PGH5?", {"refuse": True}, REF)
q("refuse", "What torque are the TGH4 cover screws tightened to?", {"refuse": True}, REF)
q("refuse", "Who supplies the chuck jaws for the RKC3?", {"refuse": True}, REF)
q("refuse", "What's the total build time for a planetary gear housing PGH5?", {"refuse": True}, REF)
q("refuse", "What holding torque does an RKC3 have to reach in the grip test?", {"refuse": True}, REF)
q("refuse", "How much does the arbor press cost?", {"refuse": True}, REF)
q("refuse", "How many HQC6 chucks do we build per shift?", {"refuse": True}, REF)
q("refuse", "What is the last step of the keyed drill chuck KDC9?", {"refuse": True}, REF)


def main() -> None:
    from assemplanner.bench.qa import PART_ID, score_expect

    bad = []
    for cat, question, expect, ref in Q:
        re.compile(expect.get("pattern", ""))
        answerable = not expect.get("refuse")
        if expect.get("refuse") and PART_ID.search(question):
            bad.append(("part ID in a refusal question", question))
        if score_expect(expect, ref, answerable) != "correct":
            bad.append(("reference answer fails", question))
    assert not bad, bad
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, question, expect, _ in Q:
            fh.write(json.dumps({"category": cat, "question": question, "expect": expect}) + "\n")
    counts = {}
    for cat, *_ in Q:
        counts[cat] = counts.get(cat, 0) + 1
    print(len(Q), counts)


if __name__ == "__main__":
    main()
