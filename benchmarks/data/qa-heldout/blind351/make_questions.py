"""Write questions.jsonl of the blind351 held-out set (run from this folder).

Every expectation follows the committed documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Rules: HELDOUT_RULES in assemplanner/bench/qa.py.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
PRODUCTS = ("SIS4", "WTV9", "ADV2", "RFV3")


def products(*names):
    """Every named product as a whole word, no other product of the set."""
    look = "".join(rf"(?=.*\b{n}\b)" for n in names)
    return {"pattern": "(?s)" + look, "none": [p for p in PRODUCTS if p not in names]}


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "What's the very first thing done when assembling the SIS4 soleplate?",
  all=["Load soleplate casting"])
q("first_last", "Which operation closes out the SIS4 routing?", all=["Insulation test"])
q("first_last", "Where does the water tank valve WTV9 start - which op comes first?", all=["Load valve housing"])
q("first_last", "what is the last thing we do on the anti-drip valve ADV2", all=["Function check"])
q("first_last", "For the refill valve RFV3, what's step one?", all=["Seat valve body"])
q("first_last", "RFV3: which operation is done at the very end?", all=["Leak test"])

# product_tools (5)
q("product_tools", "Which tools do I need to build the SIS4 soleplate?",
  all=["soleplate nest", "hydraulic press", "gasket applicator", "torque screwdriver", "crimping pliers",
       "spot welder", "hi-pot tester"])
q("product_tools", "What equipment does the WTV9 routing call for?",
  all=["valve fixture", "O-ring cone", "spring hook", "hydraulic press", "torque screwdriver", "snap fixture",
       "leak tester"])
q("product_tools", "List the tools used on ADV2.",
  all=["valve fixture", "O-ring cone", "tweezers", "torque screwdriver", "hot plate"])
q("product_tools", "I'm setting up the RFV3 bench. What tools should be there?",
  all=["valve fixture", "O-ring cone", "spring hook", "float gauge", "torque screwdriver", "leak tester"])
q("product_tools", "Apart from the torque screwdriver, which tools are used on the steam iron soleplate?",
  all=["soleplate nest", "hydraulic press", "gasket applicator", "crimping pliers", "spot welder", "hi-pot tester"])

# product_parts (4)
q("product_parts", "Give me the full parts list for SIS4 with part numbers.",
  ids=["p11200", "p11201", "p11202", "p11203", "p11204", "p11205", "p11206"])
q("product_parts", "Which parts go into the water tank valve WTV9?",
  ids=["p11204", "p11207", "p11208", "p11209", "p11210", "p11211", "p11212", "p11213"])
q("product_parts", "What components does the anti-drip valve consist of?",
  ids=["p11209", "p11214", "p11215", "p11216", "p11217"])
q("product_parts", "What parts do I have to kit for one RFV3?",
  ids=["p11204", "p11209", "p11210", "p11218", "p11219"])

# before_after (7)
q("before_after", "On SIS4, what has to be finished before the steam chamber cover can go on?",
  all=["Lay steam chamber gasket", "Press heating element", "Load soleplate casting"],
  none=["Clip thermal fuse", "Mount thermostat"])
q("before_after", "Which operations feed directly into welding the element terminals on SIS4?",
  all=["Mount steam chamber cover", "Mount thermostat"], none=["Insulation test"])
q("before_after", "In WTV9, what are the immediate predecessors of mounting the valve cap?",
  all=["Fit stem O-rings", "Press valve seat"], none=["Snap on tank filter", "Leak test"])
q("before_after", "Once the return spring is in on WTV9, which later operations depend on it, directly or not?",
  all=["Press valve seat", "Mount valve cap", "Snap on tank filter", "Leak test"],
  none=["Insert valve stem", "Fit stem O-rings"])
q("before_after", "Does the valve seat have to be pressed in before the WTV9 leak test?", yes=True)
q("before_after", "What do I do next after inserting the bimetal disc on ADV2?",
  all=["Insert plunger"], none=["Function check"])
q("before_after", "Which steps come before attaching the float on RFV3?",
  all=["Seat valve body", "Fit inlet O-ring", "Install return spring"], none=["Fasten float arm", "Leak test"])

# times (7)
q("times", "How long does it take to press the heater element into the SIS4 casting?",
  pattern=r"\b90\b|1[.,]5 ?min")
q("times", "What's the time for step 6 of SIS4?", pattern=r"\b50\b")
q("times", "What is the total assembly time of the SIS4 soleplate?",
  pattern=r"\b460\b|7 ?min(ute)?s? ?(and )?40|7:40")
q("times", "Cycle time of op 60 on the water tank valve?", pattern=r"\b45\b")
q("times", "How long does one WTV9 take end to end, all operations added up?",
  pattern=r"\b270\b|4[.,]5 ?min|4 ?min(ute)?s? ?(and )?30")
q("times", "How much time is allowed for the water fill check on RFV3?", pattern=r"\b90\b|1[.,]5 ?min")
q("times", "RFV3 total work content?", pattern=r"\b250\b|4 ?min(ute)?s? ?(and )?10|4:10")

# counts (6)
q("counts", "How many steps are there in the SIS4 routing?", pattern=r"\b8\b|\beight\b")
q("counts", "How many operations does the ADV2 instruction have?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many different part numbers are used on WTV9?", pattern=r"\b8\b|\beight\b")
q("counts", "How many distinct tools does RFV3 need?", pattern=r"\b6\b|\bsix\b")
q("counts", "Count the different tools on the SIS4 soleplate line for me.", pattern=r"\b7\b|\bseven\b")
q("counts", "How many O-rings go into one WTV9?", pattern=r"\b2\b|\btwo\b")

# products_using (6)
q("products_using", "Which products use the hydraulic press?", **products("SIS4", "WTV9"))
q("products_using", "Where is the leak tester needed - on which products?", **products("WTV9", "RFV3"))
q("products_using", "Which products contain part p11209?", **products("WTV9", "ADV2", "RFV3"))
q("products_using", "What products need a torque screwdriver?", **products("SIS4", "WTV9", "ADV2", "RFV3"))
q("products_using", "p11204 - which assemblies is it used in?", **products("SIS4", "WTV9", "RFV3"))
q("products_using", "Which of our products have a return spring in them?", **products("WTV9", "RFV3"))

# loose_step (6)
q("loose_step", "On SIS4, which step is the one where the seal gets laid around the steam chamber?",
  pattern=r"lay steam chamber gasket|\bstep 3\b")
q("loose_step", "In WTV9, which op is it where the mesh strainer gets clipped onto the inlet?",
  pattern=r"snap on tank filter|\bop(eration)?\.? ?70\b|\bstep 7\b")
q("loose_step", "Which ADV2 step is where the little heat-sensitive disc is dropped in?",
  pattern=r"insert bimetal disc|\bstep 3\b")
q("loose_step", "On RFV3, in which operation is the float height adjusted, and with what tool?",
  all=["Attach float", "float gauge"])
q("loose_step", "Which SIS4 operation joins the heater wires to the thermostat and fuse leads?",
  pattern=r"weld element terminals|\bstep 7\b")
q("loose_step", "On the anti-drip valve, which step is where the cap gets screwed down, and what tool does it use?",
  all=["retaining cap", "torque screwdriver"])

# part_ref (5)
q("part_ref", "What is p11215 for?", all=["bimetal disc"])
q("part_ref", "How many of part p11204 are needed for one WTV9?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "what's p11219", all=["float"], pattern=r"\bRFV3\b")
q("part_ref", "In which SIS4 step is p11205 fitted?", all=["thermal fuse"], pattern=r"clip thermal fuse|\bstep 5\b")
q("part_ref", "What is part p11212 and where does it go?", all=["valve cap"], pattern=r"\bWTV9\b")

# refuse (8): the documents do not say
q("refuse", "How long does it take to assemble one ADV2?", refuse=True)
q("refuse", "What torque are the steam chamber cover screws on SIS4 tightened to?", refuse=True)
q("refuse", "What test voltage is used in the SIS4 insulation test?", refuse=True)
q("refuse", "Who supplies the heating element for the soleplate?", refuse=True)
q("refuse", "What material is the WTV9 valve stem made of?", refuse=True)
q("refuse", "What temperature should the hot plate be at for the ADV2 function check?", refuse=True)
q("refuse", "What leak rate is acceptable in the RFV3 leak test?", refuse=True)
q("refuse", "What is the first step in assembling the steam generator SGN7?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
