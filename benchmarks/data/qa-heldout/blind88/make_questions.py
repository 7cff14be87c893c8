"""Write questions.jsonl of the blind88 held-out set (run from this folder). Facts follow docs/ and `kb show`."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

IPK4_OPS = ["Load cassette base", "Insert pumping membrane", "Press check valves", "Fit tubing connectors"]
Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "What's the first op on the IPK4 cassette?", all=["Load cassette base"])
q("first_last", "Which operation closes out the INA7 routing?", all=["Spray pattern test"])
q("first_last", "bpv5 - what do we start with?", all=["Fix valve housing"])
q("first_last", "Last step on the lancing device LNC2?", all=["Cocking test"])
q("first_last", "What does the operator finish the blood pressure cuff valve with?", all=["Leak test"])
q("first_last", "Where does assembly of the inhaler actuator begin, which operation comes first?",
  all=["Load actuator body"])

# product_tools (5)
q("product_tools", "List every tool needed for IPK4.",
  all=["nest fixture", "membrane tweezers", "arbor press", "luer tool", "ultrasonic welder", "torque driver",
       "leak tester"])
q("product_tools", "what tooling does the BPV5 bench need?",
  all=["bench vice", "arbor press", "spring tweezers", "O-ring cone", "torque driver", "barb pliers", "leak tester"])
q("product_tools", "Which tools show up in the LNC2 instruction?",
  all=["assembly fixture", "spring tweezers", "plunger gauge", "button press", "torque driver", "depth gauge"])
q("product_tools", "tools for the inhaler actuator line, all of them pls",
  all=["holding fixture", "arbor press", "counter jig", "spring tweezers", "snap fixture", "spray pattern analyser"])
q("product_tools", "Infusion pump cassette: which tools do I have to put at the line?",
  all=["nest fixture", "membrane tweezers", "arbor press", "luer tool", "ultrasonic welder", "torque driver",
       "leak tester"])

# product_parts (4)
q("product_parts", "Which parts go into IPK4?", ids=["p7901", "p7902", "p7903", "p7904", "p7905", "p7906"])
q("product_parts", "Full parts list for the inhaler actuator INA7 please",
  ids=["p7921", "p7922", "p7923", "p7924", "p7925", "p7926", "p7927", "p7945"])
q("product_parts", "BPV5 BOM - part numbers?", ids=["p7941", "p7942", "p7943", "p7944", "p7945", "p7946", "p7947"])
q("product_parts", "what parts does the LNC2 lancing device consume?",
  ids=["p7961", "p7962", "p7963", "p7964", "p7965", "p7966", "p7967", "p7905"])

# before_after (7)
q("before_after", "On IPK4, what all has to be complete before the cover can be welded on?",
  all=IPK4_OPS, none=["Drive cover screws", "Leak test"])
q("before_after", "IPK4 step 5 - what are its immediate predecessors?",
  all=["Press check valves", "Fit tubing connectors"], none=["Insert pumping membrane", "Drive cover screws", "Leak test"])
q("before_after", "ipk4: which op comes directly after the tubing connectors are fitted?",
  all=["Weld cover"], none=["Drive cover screws", "Leak test", "Press check valves"])
q("before_after", "INA7 op 50 (mouthpiece) - which ops feed straight into it?",
  all=["Press spray nozzle", "Insert counter spring"],
  none=["Fit dose counter", "Fit dust cap", "Press hinge pin", "Spray pattern test"])
q("before_after", "Which INA7 operations can only happen once the dose counter is in, directly or further down?",
  all=["Insert counter spring", "Mount mouthpiece", "Fit dust cap", "Press hinge pin", "Spray pattern test"],
  none=["Press spray nozzle", "Load actuator body"])
q("before_after", "BPV5: what's done right after the O-rings go on?",
  all=["Screw release knob"], none=["Attach hose barb", "Fit poppet", "Leak test"])
q("before_after", "On LNC2, does the drive spring have to be in before the plunger is fitted?", yes=True)

# times (7)
q("times", "How long is step 3 on IPK4, in seconds?", pattern=r"\b60\b|\b1 ?min")
q("times", "Total assembly time for IPK4 in minutes?",
  pattern=r"\b425\b|\b7\.08?\b|\b7 ?min(ute)?s?,? (and )?5 ?s")
q("times", "how many secs does the ultrasonic welding take on the infusion cassette?", pattern=r"\b90\b|\b1\.5 ?min")
q("times", "INA7 op 30 time?", pattern=r"\b35\b")
q("times", "What's the total work content of the inhaler actuator, in seconds?",
  pattern=r"\b200\b|\b3 ?min(ute)?s?,? (and )?20 ?s|\b3\.33?\b")
q("times", "How long does the leak test on BPV5 take, in minutes?", pattern=r"\b2 ?min|\b120\b")
q("times", "bpv5 - sum of all the step times?",
  pattern=r"\b355\b|\b5 ?min(ute)?s?,? (and )?55 ?s|\b5\.9[12]?\b")

# counts (6)
q("counts", "How many steps are there in IPK4?", pattern=r"\b7\b|\bseven\b")
q("counts", "No. of ops on the INA7 routing?", pattern=r"\b8\b|\beight\b")
q("counts", "How many different tools does LNC2 need?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many distinct part numbers are on the BPV5?", pattern=r"\b7\b|\bseven\b")
q("counts", "Counting every piece (qty), how many parts go into one IPK4?", pattern=r"\b11\b|\beleven\b")
q("counts", "how many distinct tools on the inhaler actuator line", pattern=r"\b6\b|\bsix\b")

# products_using (6)
q("products_using", "Which products use the leak tester?", pattern=r"(?=.*\bIPK4\b)(?=.*\bBPV5\b)", none=["INA7", "LNC2"])
q("products_using", "Where is the arbor press used - which products?",
  pattern=r"(?=.*\bIPK4\b)(?=.*\bINA7\b)(?=.*\bBPV5\b)", none=["LNC2"])
q("products_using", "which products need spring tweezers", pattern=r"(?=.*\bINA7\b)(?=.*\bBPV5\b)(?=.*\bLNC2\b)",
  none=["IPK4"])
q("products_using", "torque driver - what products is it on?", pattern=r"(?=.*\bIPK4\b)(?=.*\bBPV5\b)(?=.*\bLNC2\b)",
  none=["INA7"])
q("products_using", "Which products use part p7905?", pattern=r"(?=.*\bIPK4\b)(?=.*\bLNC2\b)", none=["INA7", "BPV5"])
q("products_using", "the O-ring p7945 is in which products?", pattern=r"(?=.*\bBPV5\b)(?=.*\bINA7\b)",
  none=["IPK4", "LNC2"])

# loose_step (6)
q("loose_step", "On the IPK4, what tool do we use for the bit where the membrane gets laid over the pump chamber?",
  all=["membrane tweezers"])
q("loose_step", "INA7: which part is fitted where the pin gets pressed through the cap lugs?", ids=["p7927"])
q("loose_step", "bpv5 - what tool for screwing the knob in?", all=["torque driver"])
q("loose_step", "On the cuff valve, what goes in at the step where the spring and poppet are dropped into the seat?",
  ids=["p7943", "p7944"])
q("loose_step", "LNC2: which tool is used when the trigger button gets pressed into the upper housing?",
  all=["button press"])
q("loose_step", "LNC2, the stn where the device is cocked and fired ten times - what tool?", all=["depth gauge"])

# part_ref (5)
q("part_ref", "What is p7903 for?", all=["check valve"])
q("part_ref", "How many of p7905 go into one IPK4?", pattern=r"\b4\b|\bfour\b")
q("part_ref", "qty of p7945 on BPV5?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "What is part p7966?", all=["return spring"])
q("part_ref", "Which step on INA7 fits p7925?", all=["Mount mouthpiece"])

# refuse (8), no part IDs
q("refuse", "What torque should the IPK4 cover screws be tightened to?", refuse=True)
q("refuse", "How long does closing the housing take on LNC2?", refuse=True)
q("refuse", "What's the total assembly time of the lancing device in minutes?", refuse=True)
q("refuse", "Who supplies the luer connectors for the infusion cassette?", refuse=True)
q("refuse", "What weld energy is set on the ultrasonic welder for the cassette cover?", refuse=True)
q("refuse", "Which products use the soldering iron?", refuse=True)
q("refuse", "What's the first step of the pulse oximeter PXO3?", refuse=True)
q("refuse", "What is the allowed pressure decay limit in the BPV5 leak test?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for row in Q:
            f.write(json.dumps(row) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
