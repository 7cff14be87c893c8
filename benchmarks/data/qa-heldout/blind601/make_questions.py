"""Write questions.jsonl of the blind601 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
Products: TTL7 tray table latch (Markdown), ARH5 armrest hinge (xlsx, op codes 10-80),
TAH3 tray arm hinge (docx, no times), ARL4 armrest release latch (prose, document order).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

KIND = {
    "TTL7": "tray table latch",
    "ARH5": "armrest hinge",
    "TAH3": "tray arm hinge",
    "ARL4": "armrest release latch",
}


def products(*ids: str) -> dict:
    """Every product named (by ID or kind, whole word); the others must not be named."""
    heads = "".join(rf"(?=.*(?:\b{i.lower()}\b|{KIND[i]}))" for i in ids)
    others = [x for o in KIND if o not in ids for x in (o, KIND[o])]
    return {"pattern": "(?s)^" + heads, "none": others}


def all_(*names: str, none: tuple = ()) -> dict:
    e = {"all": list(names)}
    if none:
        e["none"] = list(none)
    return e


Q = []


def q(category: str, question: str, expect: dict) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# --- first_last (6)
q("first_last", "I've got a technician on the line who is about to start a TTL7 tray table latch. "
  "What's the very first thing he does?", all_("Clamp latch housing"))
q("first_last", "Caller is finishing off a batch of TTL7 latches and wants to know which operation closes out the routing.",
  all_("Function test"))
q("first_last", "Hi, the armrest hinge line (ARH5) has a new starter. She's asking what op the job begins with.",
  all_("Clamp hinge bracket"))
q("first_last", "On ARH5, what's the last operation before the hinge counts as done?", all_("Swing test"))
q("first_last", "Technician building the tray arm hinge TAH3 asks: what is the final step on that one?",
  all_("Cycle test"))
q("first_last", "He's at the ARL4 release latch station and wants to know how the build starts, step one.",
  all_("Mount latch base"))

# --- product_tools (5)
q("product_tools", "A tech is setting up a bench for the TTL7 tray table latch and needs the full list of tools "
  "for the whole job. Can you tell me?",
  all_("latch fixture", "needle-nose pliers", "spring hook", "arbor press", "rubber mallet", "torque driver",
       "force gauge", none=("torque wrench", "hinge fixture")))
q("product_tools", "Customer says their ARH5 armrest hinge cell is being moved. Which tools have to go with it, "
  "all of them please.",
  all_("hinge fixture", "arbor press", "assembly tweezers", "hex key", "torque wrench", "rubber mallet",
       "force gauge", none=("torque driver", "spring hook")))
q("product_tools", "Someone is setting up a second TAH3 tray arm hinge station. What tooling does it call for across its steps?",
  all_("hinge fixture", "arbor press", "spring hook", "torque wrench", "torque driver", "cycle test rig",
       none=("force gauge", "latch fixture")))
q("product_tools", "The technician wants every tool he'll touch while assembling the armrest release latch ARL4.",
  all_("latch fixture", "needle-nose pliers", "spring hook", "arbor press", "torque driver", "grease brush",
       "force gauge", none=("torque wrench", "hinge fixture")))
q("product_tools", "Quick one from the floor: does the ARL4 release latch need a torque wrench anywhere, "
  "or not?", {"yes": False})

# --- product_parts (4)
q("product_parts", "Stores is kitting TTL7 tray table latches. Which part numbers go into one latch?",
  {"ids": ["p15360", "p15361", "p15362", "p15363", "p15364", "p15365", "p15366"]})
q("product_parts", "Could you list the part numbers on the ARH5 armrest hinge? Planner wants the whole bill.",
  {"ids": ["p15367", "p15368", "p15369", "p15370", "p15371", "p15372", "p15373", "p15374"]})
q("product_parts", "For the tray arm hinge TAH3 she's asking which parts, by number, are consumed in the build.",
  {"ids": ["p15375", "p15368", "p15376", "p15370", "p15373", "p15377", "p15366"]})
q("product_parts", "Purchasing is reviewing the ARL4 armrest release latch. What parts does it use? Part numbers please.",
  {"ids": ["p15378", "p15379", "p15362", "p15363", "p15366"]})

# --- before_after (7)
q("before_after", "On the TTL7 latch he's ready to put the cover plate on. Which steps feed directly into that one?",
  all_("Fit compression spring", "Mount turn knob", none=("Function test",)))
q("before_after", "TTL7 again: before the turn knob can be mounted, what all has to have been done already?",
  all_("Press pivot pin", "Clamp latch housing",
       none=("Insert latch bolt", "Fit compression spring", "Fit cover plate", "Function test")))
q("before_after", "Once the hinge pin is in on the ARH5 (op 40), which operations can go next?",
  all_("Set detent plunger", "Fasten lock nut",
       none=("Clamp hinge bracket", "Swing test")))
q("before_after", "ARH5 question: the technician wants to know if the friction washers have to wait until "
  "the bronze bushings are pressed.", {"yes": False})
q("before_after", "On TAH3 he's asking what must be finished, all the way back, before the hinge pin goes in.",
  all_("Mount arm casting", "Press bronze bushings", "Fit torsion spring",
       none=("Fasten lock nut", "Attach tray stop", "Cycle test")))
q("before_after", "Tray arm hinge TAH3: is it OK to attach the tray stop before the lock nut has been fastened?",
  {"yes": True})
q("before_after", "Caller on the ARL4 latch has just pressed the pivot pin. What does he do next?",
  all_("Secure latch base", none=("Insert release lever", "Fit compression spring")))

# --- times (7)
q("times", "Planning wants the total assembly time of one TTL7 tray table latch.",
  {"pattern": r"\b390\b|6\.5 min|6 min\w* (and )?30"})
q("times", "How long does a complete ARH5 armrest hinge take to put together, all steps added up?",
  {"pattern": r"\b240\b|\b4 min|four minutes"})
q("times", "She'd like the overall build time for the ARL4 release latch.",
  {"pattern": r"\b280\b|4 min\w* (and )?40"})
q("times", "Doing a time study on the TTL7 latch, he needs the standard time for step 6.", {"pattern": r"\b90\b|1\.5 min|one and a half min"})
q("times", "On ARH5, op 40, how many seconds is that operation?", {"pattern": r"\b35\b"})
q("times", "Technician on ARL4 wants to know how long the screwing down of the base plate into the bracket should take.",
  {"pattern": r"\b60\b|\b1 min|one minute"})
q("times", "How much time is budgeted for the final check on the TTL7 latch, where the knob is turned ten times?",
  {"pattern": r"\b120\b|\b2 min|two minutes"})

# --- counts (6)
q("counts", "Training a new operator on the TTL7 tray table latch: she wants to know how many steps the routing has.", {"pattern": r"\b7\b|\bseven\b"})
q("counts", "He's asking how many operations the ARH5 routing sheet has in total.", {"pattern": r"\b8\b|\beight\b"})
q("counts", "The toolroom is asking about the tray arm hinge TAH3: how many different tools does it use?", {"pattern": r"\b6\b|\bsix\b"})
q("counts", "For the ARH5 armrest hinge, how many distinct tools does the job need?", {"pattern": r"\b7\b|\bseven\b"})
q("counts", "Stores wants to know how many different part numbers the ARL4 latch has.", {"pattern": r"\b5\b|\bfive\b"})
q("counts", "Supervisor is putting up a board for the tray arm hinge TAH3 and asks how many steps it should show.", {"pattern": r"\b7\b|\bseven\b"})

# --- products_using (6)
q("products_using", "We're short of spring hooks. Which products need one?", products("TTL7", "TAH3", "ARL4"))
q("products_using", "The hinge fixture is going out for calibration. Which products can't be built while it's away?",
  products("ARH5", "TAH3"))
q("products_using", "We got a quality alert on part p15366 from goods-in. Which of our products use that part?", products("TTL7", "TAH3", "ARL4"))
q("products_using", "A supplier flagged a bad lot of bronze bushings. Which of our products take them?",
  products("ARH5", "TAH3"))
q("products_using", "Which assemblies are checked with the force gauge?", products("TTL7", "ARH5", "ARL4"))
q("products_using", "He wants to know where pivot pin p15363 gets used, which products.", products("TTL7", "ARL4"))

# --- loose_step (6)
q("loose_step", "On the TTL7, the bit where the knob is tapped on until it clicks into place: what tool is used there?",
  all_("rubber mallet"))
q("loose_step", "ARH5: for the step where a washer goes either side of the arm, what does the operator pick them up with?",
  all_("assembly tweezers"))
q("loose_step", "On TAH3, which step is it where the rubber stopper gets screwed onto the arm?",
  all_("Attach tray stop"))
q("loose_step", "On ARL4, how long is the bit where grease gets brushed onto the ends of the pin?", {"pattern": r"\b15\b"})
q("loose_step", "For the armrest hinge ARH5, the check where the arm is swung down and up to see it holds: "
  "what do they measure it with?", all_("force gauge"))
q("loose_step", "TTL7 tech asks: the spring that drops in behind the bolt, what's its part number?", {"ids": ["p15362"]})

# --- part_ref (5)
q("part_ref", "A technician picked a part marked p15376 up off the floor. What is it and where does it go?", all_("torsion spring"))
q("part_ref", "Kitting question: how many of p15366 does one TTL7 latch take?", {"pattern": r"\b4\b|\bfour\b"})
q("part_ref", "Someone found a bin labelled p15372. What is it and at which step is it fitted?",
  all_("detent plunger"))
q("part_ref", "How many pieces of p15369 go into a single ARH5 hinge?", {"pattern": r"\b2\b|\btwo\b"})
q("part_ref", "He's holding a part marked p15379. What is it, and what product is it for?",
  {"all": ["release lever"], "pattern": r"\barl4\b|armrest release latch"})

# --- refuse (8): the documents do not answer these; no part ID in them
q("refuse", "Technician on the TTL7 latch is at the cover plate. What torque should those screws be tightened to?", {"refuse": True})
q("refuse", "Scheduling wants to know how long the cycle test on the tray arm hinge TAH3 takes.", {"refuse": True})
q("refuse", "The ARL4 station ran out of grease. Which grease, brand or spec, goes onto the pivot?", {"refuse": True})
q("refuse", "Buyer here. Who is our supplier for the bronze bushings on the armrest hinge?", {"refuse": True})
q("refuse", "He is doing the release test on ARL4 and wants to know what pull force the lever has to reach to pass.", {"refuse": True})
q("refuse", "Customer asks what a finished ARH5 armrest hinge weighs.", {"refuse": True})
q("refuse", "How many TTL7 tray table latches is the line expected to build per shift?", {"refuse": True})
q("refuse", "Customer query on the tray arm hinge: what material is its hinge pin made of?", {"refuse": True})

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for row in Q:
            f.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
