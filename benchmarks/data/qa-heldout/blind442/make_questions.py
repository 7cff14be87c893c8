"""Write questions.jsonl of the blind442 held-out set (run from this folder).

Every expectation follows the committed documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Products: CXV3, LFG5, DPV7, EIG2; part IDs p12720-p12739.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids):
    """A pattern that holds when every product ID appears as a whole word, in any order."""
    return "".join(rf"(?=[\s\S]*\b{i}\b)" for i in ids)


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "For the CO2 extinguisher valve CXV3, which operation is carried out first?", all=["Clamp valve body"])
q("first_last", "Which operation concludes the CXV3 routing?", all=["Leak test"])
q("first_last", "Please confirm: is the LFG5 gauge started by brazing the Bourdon tube?", yes=True)
q("first_last", "What is the very last thing done to an LFG5 gauge before it leaves the bench?", all=["Calibrate"])
q("first_last", "Record for me the opening operation of the DPV7 powder valve.", all=["Clamp valve head"])
q("first_last", "Does the EIG2 instruction finish with crimping the lens?", yes=False)

# product_tools (5)
q("product_tools", "For the tool register, list every tool needed to assemble CXV3.",
  all=["vice fixture", "stem inserter", "O-ring cone", "torque wrench", "pin punch", "seal crimper", "leak test bench"])
q("product_tools", "Which tools are used on the liquid-filled gauge LFG5? I need the full list.",
  all=["brazing torch", "torque screwdriver", "torque wrench", "dial locator", "pointer press", "ring wrench",
       "filling station", "calibration rig"])
q("product_tools", "Name all the equipment the DPV7 valve assembly calls for.",
  all=["holding fixture", "O-ring cone", "torque wrench", "pin punch", "pin pliers", "leak test bench"])
q("product_tools", "what tools does the EIG2 indicator gauge need, all of them",
  all=["nest fixture", "torque screwdriver", "pointer press", "crimping die", "calibration rig"])
q("product_tools", "Is a seal crimper required anywhere in the DPV7 assembly?", yes=False)

# product_parts (4)
q("product_parts", "Give the complete parts list, with part numbers, for one CXV3 valve.",
  ids=["p12720", "p12721", "p12722", "p12723", "p12724", "p12725", "p12726", "p12727", "p12728"])
q("product_parts", "Which components make up the LFG5 pressure gauge?",
  ids=["p12729", "p12730", "p12731", "p12732", "p12733", "p12734", "p12735", "p12736"])
q("product_parts", "List all part numbers consumed when building DPV7.",
  ids=["p12737", "p12722", "p12726", "p12724", "p12727"])
q("product_parts", "What parts are fitted to the extinguisher indicator gauge EIG2?",
  ids=["p12738", "p12739", "p12732", "p12735"])

# before_after (7)
q("before_after", "On CXV3, what must be finished immediately before op 50 can begin?",
  all=["Fit stem O-rings", "Screw in burst disc"], none=["Attach siphon tube", "Leak test"])
q("before_after", "Once the burst disc has been screwed in on CXV3, which operation comes next?",
  all=["Mount actuating lever"], none=["Insert valve stem", "Fit stem O-rings"])
q("before_after", "Before the dial may be attached on LFG5, which operations have to be complete, directly or indirectly?",
  all=["Braze Bourdon tube", "Mount movement", "Fit case"], none=["Press pointer", "Fit window"])
q("before_after", "Is fitting the case on LFG5 conditional on the movement having been mounted first?", yes=False)
q("before_after", "List every operation that must already be done, directly or through other steps, before the DPV7 leak test.",
  all=["Clamp valve head", "Insert stem seal", "Screw in siphon tube", "Fit lever", "Insert safety pin"])
q("before_after", "What is the next operation on DPV7 after the lever has been fitted?",
  all=["Insert safety pin"], none=["Screw in siphon tube", "Insert stem seal"])
q("before_after", "Confirm that on EIG2 the lens is crimped only after the pointer has been pressed on.", yes=True)

# times (7)
q("times", "State the standard time for op 40 on CXV3.", pattern=r"\b45\b")
q("times", "What is the total assembly time for one CXV3 valve?", pattern=r"\b335\b|5 min(utes)? 35")
q("times", "How long is allowed on LFG5 for filling the glycerine?", pattern=r"\b90\b|1\.5 min")
q("times", "Is step 2 of the LFG5 routing given as 75 seconds?", yes=True)
q("times", "Total work content of the LFG5 gauge, please.", pattern=r"\b605\b|10 min(utes)? 5 s")
q("times", "How much time is scheduled for the leak test of DPV7?", pattern=r"\b120\b|\b2 min")
q("times", "What do the DPV7 step times add up to?", pattern=r"\b280\b|4 min(utes)? 40")

# counts (6)
q("counts", "How many operations make up the CXV3 routing?", pattern=r"\b8\b|\beight\b")
q("counts", "Number of steps in the EIG2 assembly instruction?", pattern=r"\b5\b|\bfive\b")
q("counts", "How many distinct part numbers go into LFG5?", pattern=r"\b8\b|\beight\b")
q("counts", "How many different tools does the DPV7 valve require?", pattern=r"\b6\b|\bsix\b")
q("counts", "Counting quantities, how many individual pieces are assembled into one CXV3 valve?", pattern=r"\b10\b|\bten\b")
q("counts", "Can you confirm that the LFG5 routing comprises exactly eight operations?", yes=True)

# products_using (6)
q("products_using", "Which products require a torque wrench?",
  pattern=products("CXV3", "LFG5", "DPV7"), none=["EIG2"])
q("products_using", "Which assemblies make use of the calibration rig?",
  pattern=products("LFG5", "EIG2"), none=["CXV3", "DPV7"])
q("products_using", "In which products is the pointer p12735 installed?",
  pattern=products("LFG5", "EIG2"), none=["CXV3", "DPV7"])
q("products_using", "Which of our products contain a siphon tube?",
  pattern=products("CXV3", "DPV7"), none=["LFG5", "EIG2"])
q("products_using", "What products go over the leak test bench?",
  pattern=products("CXV3", "DPV7"), none=["LFG5", "EIG2"])
q("products_using", "Where is the 9x1.5 O-ring p12722 used - which products?",
  pattern=products("CXV3", "DPV7"), none=["LFG5", "EIG2"])

# loose_step (6)
q("loose_step", "On CXV3, what tool is used where the rubber rings get rolled onto the stem?", all=["O-ring cone"])
q("loose_step", "For LFG5, which tool is used when the glass goes on and the bayonet ring is turned home?", all=["ring wrench"])
q("loose_step", "On the DPV7, which step is it where the dip tube is threaded into the outlet?", all=["Screw in siphon tube"])
q("loose_step", "On CXV3, which parts go in at the point where the tamper seal is crimped?", ids=["p12727", "p12728"])
q("loose_step", "For the EIG2 gauge, what tool is needed when the clear cover is crimped onto the rim?", all=["crimping die"])
q("loose_step", "Which LFG5 step is the one where the needle gets pushed onto the pinion?", all=["Press pointer"])

# part_ref (5)
q("part_ref", "What is part p12723, and where does it go?", all=["burst disc"])
q("part_ref", "How many of p12722 does a single CXV3 valve take?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "What is p12736 on the LFG5 gauge?", all=["window"])
q("part_ref", "State the quantity of p12732 fitted to one EIG2.", pattern=r"\b2\b|\btwo\b")
q("part_ref", "In which DPV7 step is p12727 fitted?", all=["Insert safety pin"])

# refuse (8): nothing in the documents answers these
q("refuse", "What time is allowed for calibrating an EIG2 gauge?", refuse=True)
q("refuse", "What tightening torque is specified for the case nut on LFG5?", refuse=True)
q("refuse", "What CO2 fill weight is specified for the CXV3 valve?", refuse=True)
q("refuse", "Which personal protective equipment must be worn during the DPV7 leak test?", refuse=True)
q("refuse", "Who approved the CXV3 routing, and on what date?", refuse=True)
q("refuse", "What is the rated burst pressure of the burst disc used on CXV3?", refuse=True)
q("refuse", "How many EIG2 gauges can one operator assemble per shift?", refuse=True)
q("refuse", "What material is the DPV7 siphon tube made from?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for item in Q:
            f.write(json.dumps(item, ensure_ascii=False) + "\n")
    cats = {}
    for item in Q:
        cats[item["category"]] = cats.get(item["category"], 0) + 1
    print(len(Q), cats)
