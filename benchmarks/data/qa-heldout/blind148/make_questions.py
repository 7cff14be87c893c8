"""Write questions.jsonl of the blind148 held-out set (run from this folder)."""

import json
from pathlib import Path

def w(*ps):  # every product named as a whole word, anywhere in the answer
    return "(?s)" + "".join(r"(?=.*\b" + p + r"\b)" for p in ps)

Q = []
def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})

# first_last 6
q("first_last", "What's the very first thing done when building a TRB2 bracket?", all=["Clamp wall plate"])
q("first_last", "On the soap pump SDP4, which operation closes the routing?", all=["Leak test"])
q("first_last", "how does mhg5 assembly start", all=["Mount hinge leaf"])
q("first_last", "What is the last job on the toilet roll holder before it's done?", all=["Final inspection"])
q("first_last", "Which operation does the SDP4 sheet open with?", all=["Load pump housing"])
q("first_last", "Final step for the mirror hinge?", all=["Swing test"])

# product_tools 5
q("product_tools", "Which tools do I need on the bench to build a TRB2?",
  all=["bracket fixture", "arbor press", "hex key", "torque driver", "polishing wheel", "bag sealer"])
q("product_tools", "List all the equipment used for the soap dispenser pump.",
  all=["pump nest", "spring tweezers", "piston press", "ball feeder", "arbor press", "nozzle wrench",
       "tube guide", "leak tester"])
q("product_tools", "Does the mirror hinge need a torque driver?", yes=True)
q("product_tools", "Is a spot welder used anywhere in the TRB2 routing?", yes=False)
q("product_tools", "what tooling goes into the TRH8 toilet roll holder",
  all=["holder fixture", "spot welder", "roller jig", "flap pliers", "torque driver", "inspection gauge"])

# product_parts 4
q("product_parts", "What goes into one TRB2 towel rail bracket? Give me the part numbers.",
  ids=["p5470", "p5471", "p5472", "p5473", "p5474", "p5475", "p5476", "p5477"])
q("product_parts", "Bill of materials for the soap dispenser pump SDP4?",
  ids=["p5480", "p5481", "p5482", "p5483", "p5484", "p5485", "p5486", "p5487"])
q("product_parts", "Which parts does the MHG5 hinge consist of?",
  ids=["p5490", "p5491", "p5492", "p5493", "p5494", "p5475"])
q("product_parts", "what parts do I have to order to make a toilet roll holder TRH8",
  ids=["p5495", "p5496", "p5497", "p5498", "p5499", "p5475"])

# before_after 7
q("before_after", "On TRB2, what has to be finished before the cover rosette can be screwed on?",
  all=["Fit grub screw", "Press spacer bushes"], none=["Polish chrome", "Bag fixing kit"])
q("before_after", "On the SDP4, what comes right after the valve cap is pressed in?",
  all=["Mount nozzle head", "Attach dip tube"], none=["Leak test", "Fit piston"])
q("before_after", "For SDP4, what needs to be done before the check balls go in?",
  all=["Load pump housing"], none=["Insert return spring", "Fit piston", "Press valve cap"])
q("before_after", "On the toilet roll holder, must the arm stub be welded before the cover flap is hung?",
  yes=False)
q("before_after", "In the mirror hinge, what happens directly after the friction washers are fitted?",
  all=["Rivet pin head"], none=["Attach mirror clip", "Swing test"])
q("before_after", "TRH8: which steps have to be done, directly or indirectly, before the end cap is screwed on?",
  all=["Clamp back plate", "Weld arm stub", "Fit spring roller", "Hang cover flap"], none=["Final inspection"])
q("before_after", "Does the grub screw on the TRB2 have to go in before the chrome gets polished?", yes=True)

# times 7
q("times", "How long does it take to build one TRB2 bracket, all steps added up?", pattern=r"\b295\b")
q("times", "Total build time of the soap dispenser pump?", pattern=r"\b150\b")
q("times", "How much time is planned for the final inspection on the TRH8?", pattern=r"\b120\b|\b2 min")
q("times", "What's the time for step 4 on the towel rail bracket?", pattern=r"\b60\b|\b1 min")
q("times", "how many seconds does the leak test of SDP4 take", pattern=r"\b40\b")
q("times", "What is the total time for the toilet roll holder TRH8?", pattern=r"\b285\b")
q("times", "How long is the chrome polishing on TRB2?", pattern=r"\b90\b|1\.5 min")

# counts 6
q("counts", "How many operations are in the SDP4 routing?", pattern=r"\b8\b|\beight\b")
q("counts", "How many steps does the mirror hinge take?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many different tools does the TRB2 use?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many friction washers go into one MHG5?", pattern=r"\b2\b|\btwo\b")
q("counts", "How many check valve balls per soap pump?", pattern=r"\b2\b|\btwo\b")
q("counts", "Number of steps for the TRB2 towel rail bracket?", pattern=r"\b7\b|\bseven\b")

# products_using 6
q("products_using", "Which of our products use a torque driver?",
  pattern=w("TRB2", "MHG5", "TRH8"), none=["SDP4"])
q("products_using", "Where is the arbor press needed — which products?",
  pattern=w("TRB2", "SDP4", "MHG5"), none=["TRH8"])
q("products_using", "Which products have the M4 stainless screws p5475 in them?",
  pattern=w("TRB2", "MHG5", "TRH8"), none=["SDP4"])
q("products_using", "Which product needs the leak tester?", pattern=w("SDP4"), none=["TRB2", "MHG5", "TRH8"])
q("products_using", "Is the spot welder used for any product other than the toilet roll holder?", yes=False)
q("products_using", "What products is the orbital riveter used on?", pattern=w("MHG5"), none=["TRB2", "SDP4", "TRH8"])

# loose_step 6
q("loose_step", "On the soap pump, which step is it where the piston and its seal are pushed in, and what tool does it use?",
  all=["piston press"])
q("loose_step", "In the TRB2, what tool is used for the bit where the little set screw goes into the boss?",
  all=["hex key"])
q("loose_step", "For the toilet roll holder, how long does the part where the roller is slid on take?",
  pattern=r"\b20\b")
q("loose_step", "What tool is used when the mirror hinge's pin gets riveted over?", all=["orbital riveter"])
q("loose_step", "On the SDP4, which step number is the one where the tube for sucking up soap is pushed on?",
  pattern=r"\b7\b|\b70\b")
q("loose_step", "TRB2: which parts are used in the packing step at the end?", ids=["p5476", "p5477"])

# part_ref 5
q("part_ref", "What is p5484 used for?", all=["check valve ball"])
q("part_ref", "How many of part p5473 go into one bracket?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "Which step installs p5497?", all=["Fit spring roller"])
q("part_ref", "what is part p5491", all=["moving hinge leaf"])
q("part_ref", "In which step of SDP4 is p5486 fitted, and with what tool?", all=["Mount nozzle head", "nozzle wrench"])

# refuse 8
q("refuse", "How long does it take to assemble the mirror hinge MHG5?", refuse=True)
q("refuse", "What torque should the end cap screws on the toilet roll holder be tightened to?", refuse=True)
q("refuse", "What does the soap dispenser pump cost to make?", refuse=True)
q("refuse", "Which supplier delivers the chrome wall plates for the TRB2?", refuse=True)
q("refuse", "What's the pressure used in the SDP4 leak test?", refuse=True)
q("refuse", "How many towel rail brackets do we produce per shift?", refuse=True)
q("refuse", "Which operator is qualified to run the spot welder?", refuse=True)
q("refuse", "What material is the mirror clip of the mirror hinge made from?", refuse=True)

if __name__ == "__main__":
    with open(Path(__file__).resolve().parent / "questions.jsonl", "w") as f:
        for o in Q:
            f.write(json.dumps(o) + "\n")
    from collections import Counter
    print(len(Q), Counter(o["category"] for o in Q))
