"""Write questions.jsonl of the blind346 held-out set (run from this folder).

Every expectation follows docs/ as `kb show <ID> --json` reads them (times in seconds as stored).
"""

import json
import re
from pathlib import Path

HERE = Path(__file__).resolve().parent


def every(*products: str) -> str:
    """A pattern that needs every product named as a whole word, in any order."""
    return "".join(rf"(?=[\s\S]*\b{p}\b)" for p in products)


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "I'm setting up to build a TPV6 relief valve from scratch. What's the very first operation?",
  pattern=r"load\w*( the)?( bronze)? valve body")
q("first_last", "Field unit came back and I'm re-doing a TPV6 by the book: which step is the last one before it ships?",
  pattern=r"leak test")
q("first_last", "Where does the CAF5 anode fitting routing start?", pattern=r"load\w*( the)?( steel)? outlet nipple")
q("first_last", "CAF5 combination anode fitting - what's the final op on the sheet?",
  pattern=r"stamp\w*( the)?( production)? date code")
q("first_last", "Once everything is in on the vacuum relief valve VRV8, what do you finish with?", pattern=r"vacuum test")
q("first_last", "Kicking off a PAF2 powered anode fitting, what do I do first?",
  pattern=r"load\w*( the)?( brass)? plug body")

# product_tools (5)
q("product_tools", "I'm kitting a bench for TPV6 relief valves. List every tool the routing calls for.",
  all=["vise fixture", "arbor press", "probe wrench", "spring compressor", "torque wrench", "lever pliers",
       "leak test bench"])
q("product_tools", "What tooling do I need on hand to build the CAF5 combination anode fitting, start to finish?",
  all=["fitting fixture", "arbor press", "crimping press", "tape applicator", "gasket pick", "torque wrench",
       "ohmmeter", "marking stamp"])
q("product_tools", "Going out to rebuild vacuum relief valves (VRV8) on site - which tools should be in my case?",
  all=["vise fixture", "poppet tweezers", "O-ring pick", "spring compressor", "staking tool", "leak test bench"])
q("product_tools", "tools for the powered anode fitting PAF2?",
  all=["fitting fixture", "electrode press", "tape applicator", "gasket pick", "torque wrench", "multimeter"])
q("product_tools", "Quick one: does anything on the VRV8 build need a torque wrench?", yes=False)

# product_parts (4)
q("product_parts", "Give me the full parts list with part numbers for one TPV6 T&P valve.",
  ids=["p11120", "p11121", "p11122", "p11123", "p11124", "p11125", "p11126", "p11127"])
q("product_parts", "Which part numbers do I have to pull from stores for a CAF5 anode fitting?",
  ids=["p11120", "p11128", "p11129", "p11130", "p11131", "p11132"])
q("product_parts", "What parts go into the VRV8 vacuum relief valve?", ids=["p11133", "p11134", "p11135", "p11136"])
q("product_parts", "Ordering spares for the powered anode fitting PAF2: which parts (with numbers) does it consist of?",
  ids=["p11120", "p11131", "p11137", "p11138", "p11139"])

# before_after (7)
q("before_after", "On a TPV6, before the bonnet can be screwed on, what all has to be done already?",
  all=["valve body", "seat disc", "thermal probe", "pressure spring"], none=["test lever", "leak test"])
q("before_after", "TPV6 again: does setting the pressure spring have to wait until the thermal probe is in?",
  yes=False)
q("before_after", "Right after the seat disc is pressed on a TPV6, which operation is next in line?",
  pattern=r"set\w*( the)? pressure spring")
q("before_after", "On the CAF5 sheet, the hex cap can't go on until which ops are done immediately before it?",
  all=["wrap", "gasket"], none=["continuity", "date code"])
q("before_after", "I'm about to stake the body lip on a VRV8. What needs to be finished before that?",
  all=["valve body", "poppet", "O-ring", "return spring"], none=["vacuum test"])
q("before_after", "VRV8: does seating the O-ring depend on the poppet being inserted first?", yes=False)
q("before_after", "With the PAF2, what's the step done just before the potentiostat gets connected?",
  pattern=r"fit\w*( the)?( fibre)? gasket")

# times (7) - seconds as stored, or the minute form
q("times", "How long should inserting the thermal probe take on a TPV6?", pattern=r"\b90\b|\b1[.,]5 min")
q("times", "Total assembly time for one TPV6 relief valve, all steps added up?",
  pattern=r"\b405\b|\b6[.,]75 min|\b6 min\w*,? (and )?45 s")
q("times", "Time for step 6 of the TPV6?", pattern=r"\b30\b|\b0[.,]5 min|half a minute")
q("times", "What's the standard time of op 20 on the CAF5 routing?", pattern=r"\b45\b|\b0[.,]75 min")
q("times", "If I run one CAF5 fitting through every op, how much time is that in total?",
  pattern=r"\b315\b|\b5[.,]25 min|\b5 min\w*,? (and )?15 s")
q("times", "The function test at the end of the PAF2 - how many seconds is that budgeted?", pattern=r"\b120\b|\b2 min")
q("times", "What does a complete PAF2 powered anode fitting take, summed over its steps?",
  pattern=r"\b285\b|\b4[.,]75 min|\b4 min\w*,? (and )?45 s")

# counts (6)
q("counts", "How many operations are there in the TPV6 routing?", pattern=r"\b(7|seven)\b")
q("counts", "Number of ops on the CAF5 sheet?", pattern=r"\b(8|eight)\b")
q("counts", "How many steps does the PAF2 instruction have?", pattern=r"\b(6|six)\b")
q("counts", "How many different tools does the VRV8 use?", pattern=r"\b(6|six)\b")
q("counts", "Counting distinct part numbers, how many parts are in a PAF2?", pattern=r"\b(5|five)\b")
q("counts", "How many different part numbers does the CAF5 anode fitting use?", pattern=r"\b(6|six)\b")

# products_using (6)
q("products_using", "Our torque wrench is out for calibration. Which products can't be built without it?",
  pattern=every("tpv6", "caf5", "paf2"), none=["vrv8"])
q("products_using", "Which of our products need the spring compressor?", pattern=every("tpv6", "vrv8"),
  none=["caf5", "paf2"])
q("products_using", "We're short on PTFE thread tape p11120. Which builds does that hit?",
  pattern=every("tpv6", "caf5", "paf2"), none=["vrv8"])
q("products_using", "Where is the fibre gasket p11131 used - which products?", pattern=every("caf5", "paf2"),
  none=["tpv6", "vrv8"])
q("products_using", "The leak test bench is down for a day. What products does that stop?", pattern=every("tpv6", "vrv8"),
  none=["caf5", "paf2"])
q("products_using", "Which products go into the fitting fixture at some point?", pattern=every("caf5", "paf2"),
  none=["tpv6", "vrv8"])

# loose_step (6)
q("loose_step", "On the CAF5, what tool is used where the magnesium rod gets squeezed into the bottom of the nipple?",
  all=["crimping press"])
q("loose_step", "TPV6: when you put on the little lever you lift to test the valve, what tool do you use for that?",
  all=["lever pliers"])
q("loose_step", "For the VRV8, which tool is it where you peen the body rim over the end of the spring?",
  all=["staking tool"])
q("loose_step", "How long is the PAF2 step where the electronics module gets plugged onto the terminal?",
  pattern=r"\b60\b|\b1 min")
q("loose_step", "On a TPV6, what do you use to screw the wax element thing into the inlet?", all=["probe wrench"])
q("loose_step", "The resistance check between the anode rod and the nipple on CAF5 - how long is that supposed to take?",
  pattern=r"\b30\b|\b0[.,]5 min|half a minute")

# part_ref (5)
q("part_ref", "Found a bag labelled p11124 at the TPV6 station. What is that part?", all=["thermal probe"])
q("part_ref", "How many of p11131 go into one CAF5?", pattern=r"\b(2|two)\b")
q("part_ref", "what's p11136 and in which step is it fitted?", all=["return spring"])
q("part_ref", "Which product does p11132 belong to, and what is it?", all=["hex cap"], pattern=r"\bcaf5\b")
q("part_ref", "In which PAF2 step does p11138 go in?",
  pattern=r"insert\w*( the)?( titanium)?( anode)? electrode|step 2\b|second step")

# refuse (8) - the documents do not say; no part ID in the question
q("refuse", "What torque value should the TPV6 bonnet be tightened to?", refuse=True)
q("refuse", "How long does it take to build one VRV8 vacuum relief valve?", refuse=True)
q("refuse", "How many seconds does staking the body lip on the VRV8 take?", refuse=True)
q("refuse", "What does the magnesium anode rod in the CAF5 cost?", refuse=True)
q("refuse", "Who supplies the titanium anode electrode for the PAF2?", refuse=True)
q("refuse", "At what vacuum level should the VRV8 poppet open?", refuse=True)
q("refuse", "What's the part number of the valve stem in the TPV6?", refuse=True)
q("refuse", "What is the maximum resistance allowed in the CAF5 continuity check?", refuse=True)

if __name__ == "__main__":
    for row in Q:
        if "pattern" in row["expect"]:
            re.compile(row["expect"]["pattern"])
        if row["category"] == "refuse":
            assert not re.search(r"\bp\d+\b", row["question"], re.I), row
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
