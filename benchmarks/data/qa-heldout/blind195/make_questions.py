"""Write questions.jsonl of the blind195 held-out set (run from this folder). Expectations follow docs/ as
`kb show <ID> --json` reads them (times in seconds as stored)."""

import json
from pathlib import Path

Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last
q("first_last", "On the SHF4 sprinkler head, what's the very first operation?", all=["Load frame"])
q("first_last", "Last op on the extinguisher valve EXV8 before it leaves the cell?", all=["Leak test"])
q("first_last", "I'm starting a hose reel swivel HRS2 from scratch - where do I begin?", all=["Clamp swivel body"])
q("first_last", "what's the final step of the HRS2 instruction", all=["Rotation test"])
q("first_last", "Which operation opens the ACV6 alarm check valve routing?", all=["Clamp valve body"])
q("first_last", "We finish the alarm check valve with which step?", all=["Hydrostatic test"])

# product_tools
q("product_tools", "I'm kitting the sprinkler head bench for SHF4. Which tools do I need to have out for the whole job?",
  all=["frame fixture", "arbor press", "bulb tweezers", "torque driver", "sealant dispenser", "hydrostatic test rig"])
q("product_tools", "List every tool used on the hose reel swivel.",
  all=["bench vice", "grease gun", "seal installer", "arbor press", "circlip pliers", "pipe wrench", "torque gauge"])
q("product_tools", "tools for ACV6?",
  all=["body fixture", "arbor press", "pin driver", "pipe wrench", "torque driver", "hydrostatic test rig"])
q("product_tools", "Does the HRS2 swivel job need a torque driver anywhere?", yes=False)
q("product_tools", "Our new starter is setting up for EXV8 extinguisher valves - what tooling goes on the cart?",
  all=["valve body nest", "O-ring cone", "stem press", "spring compressor", "torque driver", "arbor press",
       "seal crimper", "pipe wrench", "hydrostatic test rig"])

# product_parts
q("product_parts", "Which part numbers go into one SHF4 sprinkler head frame?",
  ids=["p7340", "p7341", "p7342", "p7343", "p7344", "p7345", "p7346"])
q("product_parts", "Give me the full parts list for the extinguisher valve EXV8.",
  ids=[f"p{n}" for n in range(7350, 7361)] + ["p7344"])
q("product_parts", "What parts do I pick for a hose reel swivel?",
  ids=["p7365", "p7366", "p7367", "p7368", "p7369", "p7370", "p7344"])
q("product_parts", "ACV6 bill of materials please", ids=[f"p{n}" for n in range(7372, 7380)])

# before_after
q("before_after", "On SHF4, which steps come directly before the thread sealant is applied?",
  all=["Set compression screw", "Fit deflector"])
q("before_after", "Does fitting the deflector on the sprinkler head have to wait until the glass bulb is in?", yes=False)
q("before_after", "EXV8: once the return spring is fitted, what's the very next operation?",
  all=["Fit operating lever"], none=["Insert safety pin"])
q("before_after", "Do I need the valve stem in the EXV8 body before I can mount the pressure gauge?", yes=False)
q("before_after", "Everything that has to be done, directly or further back, before the operating lever goes on the "
  "extinguisher valve?",
  all=["Load valve body", "Fit stem O-rings", "Insert valve stem", "Fit return spring", "Mount pressure gauge"],
  none=["Insert safety pin", "Screw in siphon tube", "Leak test"])
q("before_after", "hose reel swivel - what comes right after the shaft seals are fitted", all=["Insert hollow shaft"],
  none=["Fit circlip"])
q("before_after", "Which operations immediately precede closing the cover plate on the ACV6?",
  all=["Hang clapper", "Screw trim plugs"])

# times
q("times", "How long is step 4 on SHF4?", pattern=r"\b60\b|\b1 min")
q("times", "What's the total assembly time for one sprinkler head frame SHF4?", pattern=r"\b335\b")
q("times", "On the extinguisher valve, how much time is allowed for fitting the operating lever and handle?",
  pattern=r"\b35\b")
q("times", "total time EXV8", pattern=r"\b305\b")
q("times", "How long does it take to put the cover plate on and torque the bolts on the alarm check valve?",
  pattern=r"\b150\b|\b2\.5 min")
q("times", "If I build one ACV6 start to finish, how long is that in total?", pattern=r"\b660\b|\b11 min")
q("times", "How long does the pressure test at the end of the SHF4 take?", pattern=r"\b120\b|\b2 min")

# counts
q("counts", "How many steps does the SHF4 routing have?", pattern=r"\b7\b|\bseven\b")
q("counts", "number of operations on EXV8?", pattern=r"\b9\b|\bnine\b")
q("counts", "How many shaft seals go into one hose reel swivel?", pattern=r"\b2\b|\btwo\b")
q("counts", "How many cover bolts does an ACV6 need?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many different tools are used on the alarm check valve ACV6?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many different part numbers are on the EXV8 extinguisher valve?", pattern=r"\b12\b|\btwelve\b")

# products_using
q("products_using", "Which products use the arbor press?", all=["SHF4", "EXV8", "HRS2", "ACV6"])
q("products_using", "The torque driver is going out for calibration - which products does that hold up?",
  all=["SHF4", "EXV8", "ACV6"], none=["HRS2"])
q("products_using", "Which of our products get tested on the hydrostatic test rig?",
  all=["SHF4", "EXV8", "ACV6"], none=["HRS2"])
q("products_using", "what products need a pipe wrench", all=["EXV8", "HRS2", "ACV6"], none=["SHF4"])
q("products_using", "We're short on the PTFE seal p7344. Which products use it?",
  all=["SHF4", "EXV8", "HRS2"], none=["ACV6"])
q("products_using", "Which products is the grease gun used on?",
  all=["HRS2"], none=["SHF4", "EXV8", "ACV6"])

# loose_step
q("loose_step", "On the sprinkler head, what do I hold the glass bulb with when it goes in?", all=["bulb tweezers"])
q("loose_step", "SHF4 - what tool for pushing the seal cap into the orifice?", all=["arbor press"])
q("loose_step", "On the EXV8, at which op number does the tamper seal get crimped?", pattern=r"\b70\b")
q("loose_step", "What do I use to screw the dip tube into the bottom of the extinguisher valve?", all=["pipe wrench"])
q("loose_step", "hose reel swivel, the step where the snap ring goes onto the shaft end - what tool?",
  all=["circlip pliers"])
q("loose_step", "On the alarm check valve, how long is the bit where the clapper goes onto its hinge pin?",
  pattern=r"\b120\b|\b2 min")

# part_ref
q("part_ref", "what is p7342", all=["glass bulb"])
q("part_ref", "How many of p7379 go on one alarm check valve?", pattern=r"\b6\b|\bsix\b")
q("part_ref", "Where does part p7367 get used on the HRS2 and what is it?", all=["shaft seal"])
q("part_ref", "p7357 - what is it?", all=["lever pin"])
q("part_ref", "How many p7352 per extinguisher valve?", pattern=r"\b2\b|\btwo\b")

# refuse
q("refuse", "How long does a hose reel swivel HRS2 take to assemble in total?", refuse=True)
q("refuse", "What torque should the cover bolts on the ACV6 be tightened to?", refuse=True)
q("refuse", "What test pressure is used for the EXV8 leak test?", refuse=True)
q("refuse", "Who supplies the pressure gauge for the extinguisher valve?", refuse=True)
q("refuse", "What's the allowed breakaway torque limit on the HRS2 rotation test?", refuse=True)
q("refuse", "Which grease grade goes into the hose reel swivel bore?", refuse=True)
q("refuse", "Which steps on the fire hydrant outlet cap FHC3 need a pipe wrench?", refuse=True)
q("refuse", "How many seconds does greasing the bore on the HRS2 take?", refuse=True)

Path(__file__).resolve().parent.joinpath("questions.jsonl").write_text(
    "".join(json.dumps(x, ensure_ascii=False) + "\n" for x in Q), encoding="utf-8")
print(len(Q))
