"""Write questions.jsonl of the blind108 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show UMM8|PAQ3|GDK5 --json` prints them
(times in seconds as stored). Rules: HELDOUT_RULES in assemplanner/bench/qa.py.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def allof(*ids):
    """Whole-word pattern that needs every product ID somewhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last
q("first_last", "What's the very first thing we do when building a UMM8 motor mount?", all=["Place mount plate"])
q("first_last", "What's the last job on the UAV motor mount before it leaves the station?", all=["Alignment check"])
q("first_last", "Which step starts off the propeller adapter?", all=["Clamp adapter hub"])
q("first_last", "what's the final operation for PAQ3", all=["Balance check"])
q("first_last", "Where do we begin on the gimbal damper kit?", all=["Mount damper plate"])
q("first_last", "What's the last thing that happens to a GDK5 before it's finished?", all=["Sway test"])

# product_tools
q("product_tools", "Which tools do I need at the bench to put together a UMM8?",
  all=["mount fixture", "arbor press", "grommet pliers", "torque driver", "threadlock dispenser", "hex key", "squareness gauge"])
q("product_tools", "List all the tooling the propeller adapter build uses.",
  all=["collet fixture", "arbor press", "pin punch", "washer guide", "torque driver", "prop balancer"])
q("product_tools", "What equipment does the gimbal damper kit assembly call for?",
  all=["gimbal fixture", "ball insertion tool", "pin punch", "torque driver", "ESD tweezers", "vibration table"])
q("product_tools", "What tool is used to tighten the arm clamp on the motor mount?", all=["hex key"])
q("product_tools", "On GDK5, what do the operators use to get the damper balls into the upper plate?", all=["ball insertion tool"])

# product_parts
q("product_parts", "What goes into a UMM8? I need every part number.",
  ids=["p9601", "p9602", "p9603", "p9604", "p9605", "p9606", "p9607", "p9608"])
q("product_parts", "Give me the bill of materials for the propeller adapter PAQ3.",
  ids=["p9611", "p9612", "p9613", "p9614", "p9615", "p9606"])
q("product_parts", "Which components make up the gimbal damper kit?",
  ids=["p9621", "p9622", "p9623", "p9624", "p9625", "p9626", "p9627", "p9605"])
q("product_parts", "Which parts get fitted at step 6 of the motor mount routing?", ids=["p9607", "p9608"])

# before_after
q("before_after", "On UMM8, what has to be done directly before the motor bracket can be attached?",
  all=["Press bearing insert", "Fit vibration grommets"], none=["Apply threadlock", "Mount arm clamp", "Alignment check"])
q("before_after", "Once the threadlock is on the UMM8 screws, what's the next step?",
  all=["Mount arm clamp"], none=["Alignment check"])
q("before_after", "For the gimbal damper kit, what follows straight after the lower plate is joined?",
  all=["Secure camera bracket", "Route flex cable"], none=["Sway test"])
q("before_after", "Going all the way back, which steps must be complete before the GDK5 sway test can start?",
  all=["Mount damper plate", "Insert damper balls", "Fit anti-drop pins", "Join lower plate",
       "Secure camera bracket", "Route flex cable"])
q("before_after", "Do the drive pins on the PAQ3 go in before the spinner washer is fitted?", yes=True)
q("before_after", "Is the alignment check on the motor mount done before the arm clamp goes on?", yes=False)
q("before_after", "What does the propeller adapter need done immediately before its balance check?",
  all=["Tighten prop nut"], none=["Fit spinner washer", "Insert drive pins"])

# times
q("times", "How long does it take to build one UMM8 motor mount?", pattern=r"\b390\b|\b6\.5\s*min|\b6\s*min\w*,?\s*(and\s*)?30\s*s")
q("times", "What's the total assembly time for a propeller adapter?", pattern=r"\b210\b|\b3\.5\s*min|\b3\s*min\w*,?\s*(and\s*)?30\s*s")
q("times", "How long is step 3 on the motor mount?", pattern=r"\b60\b|\b1\s*min")
q("times", "How much time should I budget for mounting the arm clamp on a UMM8?", pattern=r"\b120\b|\b2\s*min")
q("times", "How many seconds does pressing the shaft collet take on PAQ3?", pattern=r"\b35\b")
q("times", "how long does the prop adapter sit on the balancer", pattern=r"\b60\b|\b1\s*min")
q("times", "Time for dabbing the threadlocker on the motor mount?", pattern=r"\b15\b")

# counts
q("counts", "How many steps are there in the UMM8 routing?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many operations does building a PAQ3 take?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many different tools does the gimbal damper kit use?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many rubber grommets does one motor mount need?", pattern=r"\b4\b|\bfour\b")
q("counts", "How many distinct part numbers make up a propeller adapter?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many tools in total are involved in assembling the UMM8?", pattern=r"\b7\b|\bseven\b")

# products_using
q("products_using", "Which of our products need the torque driver?", pattern=allof("UMM8", "PAQ3", "GDK5"))
q("products_using", "Which products is the arbor press used on?", pattern=allof("UMM8", "PAQ3"), none=["GDK5"])
q("products_using", "The pin punch: which of our lines use it?",
  pattern=allof("PAQ3", "GDK5"), none=["UMM8"])
q("products_using", "Which products share the M3 screws?", pattern=allof("UMM8", "GDK5"), none=["PAQ3"])
q("products_using", "Which of our builds consume threadlocker doses?", pattern=allof("UMM8", "PAQ3"), none=["GDK5"])
q("products_using", "What product needs the vibration table?", pattern=allof("GDK5"), none=["UMM8", "PAQ3"])

# loose_step
q("loose_step", "On the motor mount, which step is the one where the rubber bits go into the corners?",
  pattern=r"Fit vibration grommets|\bstep 3\b")
q("loose_step", "Which PAQ3 step is where the prop nut gets torqued down?", pattern=r"Tighten prop nut|\bstep 5\b")
q("loose_step", "In the gimbal kit, at which step does the camera bracket get screwed on?",
  pattern=r"Secure camera bracket|\bstep 5\b")
q("loose_step", "Which GDK5 step deals with the ribbon cable?", pattern=r"Route flex cable|\bstep 6\b")
q("loose_step", "Which step of the UMM8 is the squareness check?", pattern=r"Alignment check|\bstep 7\b")
q("loose_step", "On the propeller adapter, where do the little pins get tapped into the hub?",
  pattern=r"Insert drive pins|\bstep 3\b")

# part_ref
q("part_ref", "What is p9603 for?", all=["grommet"])
q("part_ref", "How many of p9613 go into one propeller adapter?", pattern=r"\b3\b|\bthree\b")
q("part_ref", "what's part p9624", all=["lower damper plate"])
q("part_ref", "How many p9605 screws does a GDK5 take?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "In which step is p9615 used?", pattern=r"Tighten prop nut|\bstep 5\b")

# refuse
q("refuse", "How long does it take to assemble one gimbal damper kit?", refuse=True)
q("refuse", "How many seconds is the sway test on GDK5?", refuse=True)
q("refuse", "What torque do the M3 screws on the motor mount bracket get tightened to?", refuse=True)
q("refuse", "What does a finished UMM8 motor mount weigh?", refuse=True)
q("refuse", "Who supplies the silicone damper balls?", refuse=True)
q("refuse", "How many propeller adapters do we turn out per shift?", refuse=True)
q("refuse", "What's the unit cost of the carbon mount plate?", refuse=True)
q("refuse", "What is the first step of the ESC heatsink assembly?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for row in Q:
            f.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), Counter(r["category"] for r in Q))
