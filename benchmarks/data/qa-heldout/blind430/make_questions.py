"""Write questions.jsonl of the blind430 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_questions.py

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds
as stored). Products are matched by whole-word patterns; several products by lookaheads in any order.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids: str) -> str:
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "I've got a fitter starting a horn cleat kit, HCL4. What's the very first thing he does?",
  all=["Clamp cleat body"])
q("first_last", "Technician on HCL4 wants to know which operation finishes the cleat off before it's packed.",
  all=["Pull test"])
q("first_last", "Caller from bench 2 is about to build a roller fairlead RFL6 - which operation opens the routing?",
  all=["Mount base plate"])
q("first_last", "For the lever rope clutch LRC3, what does the last step on the sheet consist of?",
  all=["Function test"])
q("first_last", "New guy on the pop-up cleat PUC9 asks where he should begin.",
  all=["Load housing"])
q("first_last", "Pop-up cleat PUC9: what's the final operation once everything is fitted?",
  all=["Flush check"])

# product_tools (5)
q("product_tools", "The tool crib wants a list for the horn cleat HCL4: every tool the job needs, start to finish.",
  all=["cleat fixture", "tap wrench", "stud driver", "polishing wheel", "hand roller", "sealant gun",
       "torque wrench", "load tester"])
q("product_tools", "We're setting up a second bench for RFL6 fairleads. Which tools does it have to have?",
  all=["fairlead jig", "arbor press", "grease brush", "soft mallet", "torque wrench", "feeler gauge"])
q("product_tools", "Technician is kitting out for the lever clutch LRC3 and asks what tools to pull from the rack.",
  all=["bench vice", "grease brush", "arbor press", "hand roller", "circlip pliers", "spring hook", "load tester"])
q("product_tools", "What tooling does the pop-up cleat PUC9 call for across the whole build?",
  all=["flush-mount fixture", "arbor press", "spring hook", "sealant gun", "stud driver", "feeler gauge"])
q("product_tools", "Quick one from the LRC3 bench: is a torque wrench used anywhere on that rope clutch?",
  yes=False)

# product_parts (4)
q("product_parts", "Stores needs the full parts list for one HCL4 horn cleat, with part numbers please.",
  ids=["p12520", "p12521", "p12522", "p12523", "p12524", "p12525"])
q("product_parts", "Which parts go into a roller fairlead RFL6? The fitter wants every part number.",
  ids=["p12526", "p12527", "p12528", "p12529", "p12530", "p12531", "p12532"])
q("product_parts", "Can you tell me all the components used to build the lever rope clutch LRC3?",
  ids=["p12533", "p12530", "p12534", "p12529", "p12522", "p12535", "p12536", "p12537"])
q("product_parts", "Planner is picking a kit for PUC9. What parts should be in the box?",
  ids=["p12538", "p12539", "p12529", "p12537", "p12523", "p12521"])

# before_after (7)
q("before_after", "On the horn cleat HCL4, what has to be finished right before the deck gasket can go on?",
  all=["Set studs", "Polish horns"], none=["Apply sealant", "Pull test"])
q("before_after", "Technician on HCL4 asks: can he put the sealant on before the horns have been polished?",
  yes=False)
q("before_after", "Once the rollers are in on the RFL6 fairlead, what's the next operation?",
  all=["Screw cheeks down"], none=["Press roller bushings"])
q("before_after", "RFL6: which operations all need to be done, directly or further back, before the rollers can be inserted?",
  all=["Mount base plate", "Press roller bushings", "Grease roller pins", "Fit side cheeks"],
  none=["Screw cheeks down", "Spin check"])
q("before_after", "The lever has just been mounted on an LRC3. What does the fitter do directly after that?",
  all=["Hook return spring"], none=["Fit deck gasket", "Grease pivot bore"])
q("before_after", "On the rope clutch LRC3, does laying the deck gasket have to wait until the pivot bore has been greased?",
  yes=False)
q("before_after", "PUC9 again - the return springs are hooked in, what comes right after?",
  all=["Seal flange"], none=["Snap test"])

# times (7)
q("times", "How long is step 2 supposed to take on the horn cleat HCL4?",
  pattern=r"\b90\b|1[.,]5 ?min")
q("times", "What's the total work content for one HCL4, all steps added up?",
  pattern=r"\b455\b|7 ?min(utes?)?,? (and )?35")
q("times", "Fitter on HCL4 asks how much time is allowed for polishing the horns.",
  pattern=r"\b60\b|\b1 ?min(ute)?\b")
q("times", "Roller fairlead RFL6, operation 20 - what's the standard time on it?",
  pattern=r"\b70\b")
q("times", "If one person builds a complete RFL6, how long do all the operations take together?",
  pattern=r"\b315\b|5 ?min(utes?)?,? (and )?15|5[.,]25 ?min")
q("times", "Technician on the lever clutch wants to know the time for pressing the cam in, LRC3.",
  pattern=r"\b90\b|1[.,]5 ?min")
q("times", "Sum of all step times for the rope clutch LRC3?",
  pattern=r"\b420\b|\b7 ?min(utes)?\b")

# counts (6)
q("counts", "How many steps are there in the HCL4 horn cleat routing?",
  pattern=r"\b8\b|\beight\b")
q("counts", "For the roller fairlead RFL6, how many different part numbers are involved?",
  pattern=r"\b7\b|\bseven\b")
q("counts", "How many separate tools does the LRC3 rope clutch use altogether?",
  pattern=r"\b7\b|\bseven\b")
q("counts", "Caller asks how many operations the pop-up cleat PUC9 has.",
  pattern=r"\b7\b|\bseven\b")
q("counts", "Stores asks how many threaded studs one pop-up cleat PUC9 uses.",
  pattern=r"\b4\b|\bfour\b")
q("counts", "How many different tools are needed for the pop-up cleat PUC9?",
  pattern=r"\b6\b|\bsix\b")

# products_using (6)
q("products_using", "Maintenance wants to take the arbor press out for service. Which products would that hold up?",
  pattern=products("RFL6", "LRC3", "PUC9"), none=["HCL4"])
q("products_using", "Which of our products need the torque wrench?",
  pattern=products("HCL4", "RFL6"), none=["LRC3", "PUC9"])
q("products_using", "Somebody lost the spring hook. Which builds use one?",
  pattern=products("LRC3", "PUC9"), none=["HCL4", "RFL6"])
q("products_using", "The stainless pins are on back order - what products are affected?",
  pattern=products("RFL6", "LRC3", "PUC9"), none=["HCL4"])
q("products_using", "Which products is the deck gasket fitted to?",
  pattern=products("HCL4", "LRC3"), none=["RFL6", "PUC9"])
q("products_using", "We're nearly out of marine sealant. Where in the product range does it get used?",
  pattern=products("HCL4", "PUC9"), none=["RFL6", "LRC3"])

# loose_step (6)
q("loose_step", "On the HCL4 there's the bit where they cut the threads into the base. Which step is that?",
  all=["Tap stud holes"])
q("loose_step", "HCL4: for the part where a bead of goo goes round the studs, what tool do they use?",
  all=["sealant gun"])
q("loose_step", "On the RFL6, when they fasten the cheeks to the base with screws, what parts go in?",
  ids=["p12532"])
q("loose_step", "LRC3 technician: the step where the lever gets clipped onto the cam - which parts does it take?",
  ids=["p12535", "p12536"])
q("loose_step", "On the pop-up cleat, which step is the one where you flip the top up and let it spring back ten times?",
  all=["Snap test"])
q("loose_step", "RFL6, the check where they turn the rollers by hand and look for play - which tool is that done with?",
  all=["feeler gauge"])

# part_ref (5)
q("part_ref", "Picker found a bin labelled p12524. What is that part and where does it go?",
  all=["backing plate"])
q("part_ref", "How many of p12532 are needed per RFL6?",
  pattern=r"\b4\b|\bfour\b")
q("part_ref", "What is part p12534?",
  all=["toothed cam"])
q("part_ref", "How many p12537 does a single PUC9 take?",
  pattern=r"\b2\b|\btwo\b")
q("part_ref", "On the LRC3, in which step does p12536 get fitted?",
  all=["Mount lever"])

# refuse (8)
q("refuse", "What torque do the nyloc nuts on the horn cleat get tightened to?", refuse=True)
q("refuse", "How long does it take to build one pop-up cleat PUC9?", refuse=True)
q("refuse", "During the HCL4 pull test, what load are they supposed to pull to?", refuse=True)
q("refuse", "Purchasing asks who supplies the bronze bushings for the RFL6.", refuse=True)
q("refuse", "What rope diameter is the lever clutch LRC3 rated for?", refuse=True)
q("refuse", "Can you walk me through the assembly of the jam cleat JC5?", refuse=True)
q("refuse", "How much time is allowed for the snap test on the pop-up cleat PUC9?", refuse=True)
q("refuse", "On the RFL6 spin check, what's the maximum end play allowed?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for item in Q:
            f.write(json.dumps(item, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(i["category"] for i in Q)))
