"""Write questions.jsonl of the blind23 held-out set (run from anywhere: python make_questions.py).

Expectations follow the committed documents in docs/ as `kb show` lists them (times in seconds,
1.5 min = 90 s). Rules: HELDOUT_RULES in assemplanner/bench/qa.py.
"""
from __future__ import annotations

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

PRODUCTS = ["BSD7", "DPR5", "HGN3", "BJN6"]


def others(*keep: str) -> list[str]:
    return [p for p in PRODUCTS if p not in keep]


def secs(n: int) -> str:
    return rf"\b{n}\s*(s|sec|secs|seconds?)\b"


Q: list[tuple[str, str, dict]] = []


def q(cat: str, text: str, **expect) -> None:
    Q.append((cat, text, expect))


# ---- first_last (7)
q("first_last", "What's the last operation on the belt sander BSD7?", all=["Run test"])
q("first_last", "drill press - which op closes out the routing", all=["Final check"])
q("first_last", "Once everything else is done on HGN3, what's the final step?", all=["Temperature test"])
q("first_last", "What do we start the biscuit joiner with?", all=["Prepare motor housing"])
q("first_last", "last job on BJN6?", all=["Slot test"])
q("first_last", "On the heat gun, which operations have no predecessor, i.e. can be started straight away?",
  all=["Wind heating element", "Mount fan motor"])
q("first_last", "BSD7: which ops can the line kick off with, nothing needed before them?",
  all=["Press armature bearings", "Assemble platen"])

# ---- product_tools (6)
q("product_tools", "Which tools do I need at the stations for the heat gun HGN3?",
  all=["coil winding mandrel", "insertion sleeve", "hand press", "soldering iron", "crimping pliers",
       "electric screwdriver", "thermocouple probe"])
q("product_tools", "tooling list for DPR5",
  all=["torque wrench", "rack alignment gauge", "hex key", "arbor press", "spring winder", "rubber mallet",
       "open-end wrench", "dial indicator"])
q("product_tools", "I'm setting up a cell for the biscuit joiner - what tools does it call for?",
  all=["assembly fixture", "brush holder clip tool", "gear press", "pin spanner", "Torx screwdriver", "tweezers",
       "depth gauge"])
q("product_tools", "What equipment is used across the whole belt sander routing?",
  all=["arbor press", "motor assembly fixture", "brush insertion tool", "circlip pliers", "Torx screwdriver",
       "roller mounting jig", "belt tension gauge", "test stand"])
q("product_tools", "Which tool is used at op 40 on BSD7?", all=["circlip pliers"])
q("product_tools", "What do the operators need to put the feed handles on the drill press?", all=["rubber mallet"])

# ---- product_parts (5)
q("product_parts", "Give me the complete parts list for the belt sander.",
  ids=[f"p{n}" for n in range(3701, 3715)])
q("product_parts", "which part numbers go into HGN3", ids=[f"p{n}" for n in range(3741, 3753)])
q("product_parts", "Bill of materials for biscuit joiner BJN6, please - part numbers only is fine.",
  ids=[f"p{n}" for n in range(3761, 3773)] + ["p3709"])
q("product_parts", "What components are consumed when the drill press is built?",
  ids=[f"p{n}" for n in range(3721, 3739)] + ["p3702"])
q("product_parts", "parts at op 80 of the sander", ids=["p3713", "p3709"])

# ---- before_after (9)
q("before_after", "On BSD7, what follows immediately after op 20?",
  all=["Fit carbon brushes", "Mount drive pulley"], none=["Install drive belt", "Close housing", "Run test"])
q("before_after", "Everything that has to be finished on the belt sander before the drive belt can go on?",
  all=["Press armature bearings", "Install motor", "Mount drive pulley", "Assemble platen", "Fit front roller"],
  none=["Fit carbon brushes", "Close housing", "Run test"])
q("before_after", "drill press step 9 - which steps feed directly into it",
  all=["Insert quill", "Install motor"], none=["Mount head", "Assemble quill", "Mount column", "Final check"])
q("before_after", "Which operations on the drill press DPR5 come after Mount head, directly or further down the line?",
  all=["Insert quill", "Install motor", "Fit V-belt and guard", "Fit feed handles", "Final check"],
  none=["Fit rack", "Install table", "Assemble quill", "Mount column"])
q("before_after", "What are the direct predecessors of Close shell on the heat gun?",
  all=["Wire thermal cut-out", "Connect power cord"],
  none=["Insert element tube", "Fit rocker switch", "Temperature test"])
q("before_after", "HGN3: after step 3 is done, which step comes next?", all=["Fit rocker switch"],
  none=["Wire thermal cut-out", "Connect power cord", "Close shell"])
q("before_after", "On the biscuit joiner, what's the next operation once the cutting blade is fitted?",
  all=["Attach fence"], none=["Install depth stop", "Fit handle cover", "Slot test"])
q("before_after", "Which BJN6 step comes right before Fit handle cover?", all=["Install depth stop"],
  none=["Attach fence", "Slot test"])
q("before_after", "What has to be done directly before we can close the housing on the belt sander?",
  all=["Fit carbon brushes", "Install drive belt"], none=["Mount drive pulley", "Run test", "Fit front roller"])

# ---- times (9)
q("times", "How long is op 50 on the belt sander?", pattern=secs(90))
q("times", "Total assembly time for BSD7?", pattern=r"\b530\b")
q("times", "How much time does the run test on the sander take?", pattern=secs(120))
q("times", "drill press DPR5, Install motor - time?", pattern=secs(240))
q("times", "What's the total work content of the drill press, all steps added up?", pattern=r"\b1,?260\b")
q("times", "What is the standard time of step 5 on DPR5?", pattern=secs(150))
q("times", "How long does wiring the thermal cut-out take on the heat gun?", pattern=secs(90))
q("times", "If I add up every step of heat gun HGN3, how long does one unit take?", pattern=r"\b430\b")
q("times", "HGN3 step 8 duration", pattern=secs(80))

# ---- counts (7)
q("counts", "How many operations does the belt sander routing have?",
  pattern=r"\b(9|nine)\b.*(steps?|operations?|ops?)\b")
q("counts", "how many different parts in the drill press",
  pattern=r"\b19\b.*(parts?|part numbers?|components?|items?)\b")
q("counts", "Number of distinct tools needed for HGN3?", pattern=r"\b(7|seven)\b.*(tools?|tooling)\b")
q("counts", "How many steps are there in the biscuit joiner process?",
  pattern=r"\b(8|eight)\b.*(steps?|operations?)\b")
q("counts", "BJN6 - count of part numbers?", pattern=r"\b13\b.*(parts?|part numbers?|components?|items?)\b")
q("counts", "How many different tools does the drill press line need?", pattern=r"\b(8|eight)\b.*(tools?|tooling)\b")
q("counts", "How many Torx screws go into the housing cover at op 80 on BSD7?", pattern=r"\b(6|six)\b")

# ---- products_using (8)
q("products_using", "Which products use the arbor press?", all=["BSD7", "DPR5"], none=others("BSD7", "DPR5"))
q("products_using", "Apart from the belt sander, which product also needs the Torx screwdriver?",
  all=["BJN6"], none=["DPR5", "HGN3"])
q("products_using", "Which products is part p3702 built into?", all=["BSD7", "DPR5"], none=others("BSD7", "DPR5"))
q("products_using", "p3709 - what products are those screws fitted in?", all=["BSD7", "BJN6"],
  none=others("BSD7", "BJN6"))
q("products_using", "Who uses crimping pliers?", all=["HGN3"], none=others("HGN3"))
q("products_using", "Which of our products is the hex key needed for?", all=["DPR5"], none=others("DPR5"))
q("products_using", "where do we solder with the soldering iron - which product?", all=["HGN3"], none=others("HGN3"))
q("products_using", "Which products get screwed together with an electric screwdriver?", all=["HGN3"],
  none=others("HGN3"))

# ---- loose_step (7)
q("loose_step", "Where does the pulley go on, on the belt sander?", all=["Mount drive pulley"])
q("loose_step", "At which step on HGN3 is the thermal cut-out soldered in?", all=["Wire thermal cut-out"])
q("loose_step", "On the heat gun, when is the power lead hooked up?", all=["Connect power cord"])
q("loose_step", "Which operation puts the chuck on the drill press?", all=["Final check"])
q("loose_step", "When do the carbon brushes go in on the biscuit joiner?", all=["Install motor"])
q("loose_step", "Where is the belt tracking knob installed on BSD7?", all=["Fit front roller"])
q("loose_step", "which BJN6 step handles the blade", all=["Fit cutting blade"])

# ---- part_ref (6)
q("part_ref", "What is p3705 and which product is it in?", all=["carbon brush", "BSD7"])
q("part_ref", "p3747 - which operation?", all=["Wire thermal cut-out"])
q("part_ref", "In which step does p3732 get fitted?", all=["Insert quill"])
q("part_ref", "What's part p3770, and where is it used?", all=["depth stop turret", "BJN6", "Install depth stop"])
q("part_ref", "How many of p3733 does one drill press take?", pattern=r"\b(3|three)\b", all=["feed handle"])
q("part_ref", "Tell me about p3736.", all=["V-belt", "DPR5"])

# ---- refuse (10): not stated in the documents; no part ID in any of them
q("refuse", "What torque do the hex bolts on the drill press column get?", refuse=True)
q("refuse", "What colour is the heat gun's shell?", refuse=True)
q("refuse", "Who supplies the sanding belt for BSD7?", refuse=True)
q("refuse", "What does the cutting blade of the biscuit joiner cost?", refuse=True)
q("refuse", "Which steps does the cordless drill CDR8 go through?", refuse=True)
q("refuse", "What's done in step 14 of the heat gun?", refuse=True)
q("refuse", "How long does the slot test on BJN6 take?", refuse=True)
q("refuse", "What grit is the sanding belt fitted at the sander's run test?", refuse=True)
q("refuse", "What outlet temperature must the heat gun reach in its temperature test?", refuse=True)
q("refuse", "What happens at op 110 on the belt sander?", refuse=True)


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, text, expect in Q:
            fh.write(json.dumps({"category": cat, "question": text, "expect": expect}) + "\n")
    counts: dict[str, int] = {}
    for cat, _, _ in Q:
        counts[cat] = counts.get(cat, 0) + 1
    print(len(Q), counts)
