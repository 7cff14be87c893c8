"""Write questions.jsonl of the blind644 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# ------------------------------------------------------------------ first_last (6)
q("first_last", "I'm setting up the DSQ7 double spout line tomorrow. What's the very first job on it?",
  all=["Clamp spout body"], none=["Flow test"])
q("first_last", "Double spout DSQ7 — what operation closes it out before it leaves the station?",
  all=["Flow test"], none=["Clamp spout body"])
q("first_last", "On the single spout PSN2, what's the final thing done to it?",
  all=["Flow test"])
q("first_last", "Where does the WTX8 four-hole tip routing start?",
  all=["Clamp tip blank"], none=["Steam test"])
q("first_last", "last operation for WTX8?",
  all=["Steam test"], none=["Clamp tip blank"])
q("first_last", "Customer's adjustable tip SWK5 — which step do you begin with?",
  all=["Clamp tip body"], none=["Steam test"])

# ------------------------------------------------------------------ product_tools (5)
q("product_tools", "I'm packing the tool cart for a DSQ7 build. Which tools do I need for the whole job?",
  all=["spout fixture", "spout press", "O-ring pick", "splitter tool", "deburring reamer", "torque wrench",
       "flow test rig"])
q("product_tools", "List every tool the PSN2 single spout instruction calls for, please.",
  all=["spout fixture", "O-ring pick", "spout press", "laser marker", "torque wrench", "flow test rig"])
q("product_tools", "Going to a site that makes WTX8 steam tips — what equipment does that routing use?",
  all=["collet fixture", "micro drill unit", "tapping tool", "deburring brush", "passivation bath",
       "O-ring pick", "laser marker", "steam test rig"])
q("product_tools", "What tooling is needed to put an SWK5 together from start to finish?",
  all=["collet fixture", "insert press", "O-ring pick", "torque wrench", "ball pick", "steam test rig"])
q("product_tools", "Do I need to bring a torque wrench for the WTX8 tip job?",
  yes=False)

# ------------------------------------------------------------------ product_parts (4)
q("product_parts", "Which part numbers go into a DSQ7 double spout?",
  ids=["p16080", "p16081", "p16082", "p16083", "p16084"])
q("product_parts", "I need to order a kit for the PSN2 — give me all its parts.",
  ids=["p16085", "p16083", "p16081", "p16084"])
q("product_parts", "What parts does the WTX8 tip consume, start to finish?",
  ids=["p16087", "p16090", "p16088"])
q("product_parts", "Bill of materials for the SWK5 adjustable steam tip?",
  ids=["p16091", "p16092", "p16090", "p16093", "p16094", "p16095", "p16096"])

# ------------------------------------------------------------------ before_after (7)
q("before_after", "On DSQ7 the retaining nut can't go on until which steps are done immediately ahead of it?",
  all=["Fit spout O-ring", "Deburr outlets"], none=["Flow test"])
q("before_after", "The deburring on DSQ7 — what has to have happened before it, all the way back to the start?",
  all=["Clamp spout body", "Press outlet nozzles", "Insert flow splitter"], none=["Fit spout O-ring"])
q("before_after", "Does the O-ring on the DSQ7 neck have to wait until the flow splitter is in?",
  yes=False)
q("before_after", "WTX8: which operations feed directly into the passivation?",
  all=["Cut shank thread", "Deburr steam holes"], none=["Fit tip O-ring", "Laser-mark hole count"])
q("before_after", "Once the WTX8 tip has been passivated, what can be done next?",
  all=["Fit tip O-ring", "Laser-mark hole count"], none=["Drill steam holes", "Cut shank thread"])
q("before_after", "Before the detent balls go into the SWK5 ring, what must already be finished?",
  all=["Clamp tip body", "Insert swirl insert", "Screw adjusting ring"], none=["Fit tip O-ring"])
q("before_after", "PSN2 — the batch code has just been lasered on. What's the next step?",
  all=["Screw retaining nut"], none=["Press outlet nozzle"])

# ------------------------------------------------------------------ times (7)
q("times", "Roughly how long does one DSQ7 take if you add up all the steps?",
  pattern=r"\b350\b")
q("times", "What's the time allowed for step 4 on the DSQ7?",
  pattern=r"\b60\b|\b1 ?min")
q("times", "Total work content for a WTX8 tip, in seconds?",
  pattern=r"\b385\b")
q("times", "How long does the WTX8 sit in the passivation bath step?",
  pattern=r"\b120\b|\b2 ?min")
q("times", "WTX8 — how much time is budgeted for drilling the steam holes?",
  pattern=r"\b90\b|1\.5 ?min")
q("times", "If I build one SWK5 start to finish, what's the summed step time?",
  pattern=r"\b510\b|8\.5 ?min")
q("times", "SWK5 step 4, how long should that take?",
  pattern=r"\b90\b|1\.5 ?min")

# ------------------------------------------------------------------ counts (6)
q("counts", "How many operations are there in the DSQ7 routing?",
  pattern=r"\b(7|seven)\b")
q("counts", "Number of steps on the WTX8 sheet?",
  pattern=r"\b(8|eight)\b")
q("counts", "How many steps does the PSN2 instruction have?",
  pattern=r"\b(6|six)\b")
q("counts", "How many different parts go into a PSN2 spout?",
  pattern=r"\b(4|four)\b")
q("counts", "How many distinct tools does SWK5 assembly need?",
  pattern=r"\b(6|six)\b")
q("counts", "Count of different part numbers on the SWK5?",
  pattern=r"\b(7|seven)\b")

# ------------------------------------------------------------------ products_using (6)
q("products_using", "We're short of O-ring picks. Which products would that hold up?",
  pattern=both("DSQ7", "PSN2", "WTX8", "SWK5"))
q("products_using", "Which products need the torque wrench somewhere in their process?",
  pattern=both("DSQ7", "PSN2", "SWK5"), none=["WTX8"])
q("products_using", "The laser marker is going in for service next week — which products use it?",
  pattern=both("PSN2", "WTX8"), none=["DSQ7", "SWK5"])
q("products_using", "Which products are clamped in the collet fixture?",
  pattern=both("WTX8", "SWK5"), none=["DSQ7", "PSN2"])
q("products_using", "Where is the tip O-ring used — which products?",
  pattern=both("WTX8", "SWK5"), none=["DSQ7", "PSN2"])
q("products_using", "A batch of retaining nuts failed incoming inspection. Which products are affected?",
  pattern=both("DSQ7", "PSN2"), none=["WTX8", "SWK5"])

# ------------------------------------------------------------------ loose_step (6)
q("loose_step", "On DSQ7, which tool is used when the divider piece gets pushed in between the arms?",
  all=["splitter tool"])
q("loose_step", "WTX8, the bit where the thread gets tapped into the shank — what tool does that?",
  all=["tapping tool"])
q("loose_step", "SWK5: what is the operation called where the little balls and the spring go into the ring?",
  all=["Fit detent balls"])
q("loose_step", "PSN2 — when the batch number gets burned onto the body, what do they use?",
  all=["laser marker"])
q("loose_step", "On the WTX8, which step is it where the flat gasket gets laid on the shank face?",
  all=["Fit tip O-ring"])
q("loose_step", "SWK5, pushing the swirl piece into the bore: which tool?",
  all=["insert press"])

# ------------------------------------------------------------------ part_ref (5)
q("part_ref", "What is p16092?",
  all=["swirl insert"])
q("part_ref", "How many p16081 go into one DSQ7?",
  pattern=r"\b(2|two)\b")
q("part_ref", "p16094 — how many of those per SWK5?",
  pattern=r"\b(2|two)\b")
q("part_ref", "Which WTX8 step uses p16088?",
  all=["Fit tip O-ring"])
q("part_ref", "what's part p16085?",
  all=["single spout body"])

# ------------------------------------------------------------------ refuse (8)
q("refuse", "How long does the flow test on the PSN2 take?", refuse=True)
q("refuse", "What torque do I set for the DSQ7 retaining nut?", refuse=True)
q("refuse", "What steam pressure does the WTX8 steam test run at?", refuse=True)
q("refuse", "Who supplies the adjusting ring for the SWK5?", refuse=True)
q("refuse", "What material is the PSN2 spout O-ring made of?", refuse=True)
q("refuse", "What's the first operation on the KTW1 steam tip?", refuse=True)
q("refuse", "How hot does the water have to be for the DSQ7 flow test?", refuse=True)
q("refuse", "Which passivation chemical and concentration does the WTX8 bath use?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
