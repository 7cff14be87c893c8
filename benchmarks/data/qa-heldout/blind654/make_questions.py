"""Write questions.jsonl of the blind654 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

KIND = {
    "SDS9": "sonic toothbrush drive shaft",
    "ODS3": "oscillating toothbrush drive shaft",
    "ICH6": "inductive charger coil housing",
    "TCH2": "travel charger coil housing",
}


def products(*ids):
    """Every named product (by ID or kind, whole word), the others in `none`."""
    look = "".join(rf"(?=[\s\S]*(\b{i}\b|{KIND[i]}))" for i in ids)
    return {"pattern": look, "none": [p for p in KIND if p not in ids]}


def secs(n, minutes=None):
    pat = rf"\b{n}\b"
    if minutes is not None:
        pat += rf"|\b{minutes}\s*(min|minute)"
    return {"pattern": pat}


def count(n, word):
    return {"pattern": rf"\b({n}|{word})\b"}


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "What's the very first thing done when building the SDS9 shaft?", all=["Clamp shaft blank"])
q("first_last", "Which operation closes out the ODS3 routing?", all=["Runout check"])
q("first_last", "On the inductive charger coil housing, what do the operators start with?", all=["Load housing shell"])
q("first_last", "last job on TCH2 before it leaves the station?", all=["Function test"])
q("first_last", "ODS3 - what's step one?", all=["Fix shaft core"])
q("first_last", "How does the ICH6 build end, i.e. which operation is the final one?", all=["Hipot test"])

# product_tools (5)
q("product_tools", "List every tool I need to budget for the SDS9 drive shaft.",
  all=["shaft fixture", "bearing press", "O-ring tool", "adhesive dispenser", "clip pliers", "balancing stand"])
q("product_tools", "Which tools does ODS3 call for?",
  all=["shaft fixture", "bearing press", "O-ring tool", "torque driver", "pin press", "runout gauge"])
q("product_tools", "What equipment is used across the whole inductive charger coil housing build?",
  all=["housing fixture", "vacuum pen", "coil placer", "foot press", "soldering iron", "torque driver", "hipot tester"])
q("product_tools", "give me the tool list for TCH2",
  all=["housing fixture", "vacuum pen", "coil placer", "soldering iron", "torque driver", "label printer", "function tester"])
q("product_tools", "I'm costing the oscillating toothbrush drive shaft line. What tooling has to be on the bench for it?",
  all=["shaft fixture", "bearing press", "O-ring tool", "torque driver", "pin press", "runout gauge"])

# product_parts (4)
q("product_parts", "Which part numbers go into SDS9?",
  ids=["p16240", "p16241", "p16242", "p16243", "p16244", "p16245"])
q("product_parts", "Bill of materials for the oscillating drive shaft ODS3, part numbers please.",
  ids=["p16246", "p16241", "p16242", "p16247", "p16248", "p16249"])
q("product_parts", "What parts get used up building one ICH6?",
  ids=["p16250", "p16251", "p16252", "p16255", "p16253", "p16254"])
q("product_parts", "All the parts on the travel charger coil housing?",
  ids=["p16256", "p16257", "p16251", "p16252", "p16258", "p16254", "p16259"])

# before_after (7)
q("before_after", "What has to be finished before the magnet gets bonded on SDS9?",
  all=["Clamp shaft blank"], none=["Press bushing", "Fit seal ring"])
q("before_after", "On SDS9, what immediately follows Press bushing?",
  all=["Fit seal ring"], none=["Bond drive magnet"])
q("before_after", "Before the spring clips go on the SDS9 shaft, which operations must all be complete - everything upstream, not only the last one?",
  all=["Clamp shaft blank", "Press bushing", "Fit seal ring", "Bond drive magnet"], none=["Press end cap", "Balance check"])
q("before_after", "On ICH6, which steps can only start once the rubber feet are fitted?",
  all=["Screw coil cover", "Hipot test"], none=["Place ferrite disc", "Lay charging coil", "Solder coil leads"])
q("before_after", "What needs doing before the coil leads get soldered on TCH2?",
  all=["Insert USB-C board", "Place charging coil"], none=["Screw lid", "Apply rating label", "Function test"])
q("before_after", "In ODS3, what comes right after the crank arm is attached?",
  all=["Press oscillation pin"], none=["Runout check"])
q("before_after", "Does fitting the rubber feet on ICH6 have to wait until the charging coil has been laid?",
  yes=False)

# times (7)
q("times", "How long is the magnet bonding step on SDS9?", **secs(120, 2))
q("times", "If I add up every step, how much labour time is in one SDS9?", **secs(360, 6))
q("times", "ODS3 step 2 - how many seconds?", **secs(50))
q("times", "Sum of all the step times for the ODS3 job?", pattern=r"\b220\b|3\s*min\w*\s*(and\s*)?40")
q("times", "How long does soldering the coil leads take on TCH2?", **secs(120, 2))
q("times", "What's the combined time of pressing the bushing and bonding the magnet on SDS9?", **secs(155))
q("times", "Total work content of the travel charger coil housing TCH2, all steps added together?", **secs(540, 9))

# counts (6)
q("counts", "How many operations are in the SDS9 routing?", **count(7, "seven"))
q("counts", "how many different tools does TCH2 need?", **count(7, "seven"))
q("counts", "How many pieces in total go into an ICH6 if I count every screw and every foot?", **count(12, "twelve"))
q("counts", "How many distinct part numbers are on ODS3?", **count(6, "six"))
q("counts", "How many tools are on the SDS9 list, counting the bearing press only once?", **count(6, "six"))
q("counts", "How many steps does the inductive charger coil housing take?", **count(7, "seven"))

# products_using (6)
q("products_using", "Which products use the bearing press?", **products("SDS9", "ODS3"))
q("products_using", "Where is the torque driver needed - on which products?", **products("ODS3", "ICH6", "TCH2"))
q("products_using", "Which products contain part p16241?", **products("SDS9", "ODS3"))
q("products_using", "Which of our products take the M2 screws p16254?", **products("ICH6", "TCH2"))
q("products_using", "Is the shaft fixture shared between products? Which ones use it?", **products("SDS9", "ODS3"))
q("products_using", "which products need the label printer", **products("TCH2"))

# loose_step (6)
q("loose_step", "On SDS9, what tool is used for the bit where the magnet gets glued in?", all=["adhesive dispenser"])
q("loose_step", "In ODS3, which part goes in where the pin is pushed into the crank arm?", all=["oscillation pin", "p16249"])
q("loose_step", "For ICH6, what tool do they use when the little rubber feet get pressed on underneath?", all=["foot press"])
q("loose_step", "TCH2: how long does it take to stick the label on?", pattern=r"\b30\b|\b0\.5\s*min|half a minute")
q("loose_step", "SDS9: at the step where the clips are snapped onto the collar, which part goes on and how many of it?",
  all=["p16244"], pattern=r"\b(2|two)\b")
q("loose_step", "On ICH6, what tool is used when the cover gets screwed down?", all=["torque driver"])

# part_ref (5)
q("part_ref", "What is p16248 used for?", all=["set screw"])
q("part_ref", "How many of p16254 go into one ICH6?", **count(4, "four"))
q("part_ref", "Which step of SDS9 uses part p16245?", all=["Press end cap"])
q("part_ref", "what's part p16257?", all=["USB-C board"])
q("part_ref", "How many p16241 bushings does ODS3 need?", **count(2, "two"))

# refuse (8): the documents cannot answer; no part ID in the question
q("refuse", "How long does the hipot test on ICH6 take?", refuse=True)
q("refuse", "What torque are the lid screws on the travel charger coil housing tightened to?", refuse=True)
q("refuse", "Who supplies the drive magnet for SDS9?", refuse=True)
q("refuse", "What does one sintered bushing cost us?", refuse=True)
q("refuse", "What's the total time to build an ICH6?", refuse=True)
q("refuse", "Which adhesive brand goes into the magnet pocket on SDS9?", refuse=True)
q("refuse", "What balance grade does the SDS9 shaft have to meet at the balance check?", refuse=True)
q("refuse", "What test voltage is applied in the ICH6 hipot test?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
