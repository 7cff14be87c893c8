"""Write questions.jsonl of the blind304 held-out set (run from this folder).

Facts follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def q(category, question, **expect):
    return {"category": category, "question": question, "expect": expect}


MPI4_PARTS = ["p10420", "p10421", "p10422", "p10423", "p10424", "p10425", "p10426"]
CFH9_PARTS = ["p10427", "p10428", "p10429", "p10421", "p10422", "p10430", "p10431", "p10432", "p10433"]
HFI6_PARTS = ["p10434", "p10421", "p10435", "p10436"]
PFH3_PARTS = ["p10437", "p10438", "p10432", "p10430", "p10439"]

QUESTIONS = [
    # first_last 6
    q("first_last", "I'm setting up the MPI4 impeller cell tomorrow, what's the very first thing done on it?",
      all=["Seat impeller rotor"]),
    q("first_last", "On the CFH9 filter head, which operation closes out the routing?", all=["Leak test"]),
    q("first_last", "Where does the HFI6 cartridge build start - what's op one?", all=["Place cartridge shell"]),
    q("first_last", "What's the final step before a PFH3 head leaves the bench?", all=["Pressure test"]),
    q("first_last", "Last operation on the magnetic impeller MPI4?", all=["Check runout"]),
    q("first_last", "When a fresh CFH9 housing comes in, what do we do with it first?", all=["Load head housing"]),
    # product_tools 5
    q("product_tools", "Getting the MPI4 station ready - list every tool I need there.",
      all=["rotor fixture", "arbor press", "bushing pusher", "glue dispenser", "snap fixture", "balancing stand",
           "dial gauge"]),
    q("product_tools", "Which tools are used across the whole CFH9 canister filter head build?",
      all=["head nest", "arbor press", "seal press", "shaft tweezers", "torque driver", "spring hook", "O-ring tool",
           "leak tester"]),
    q("product_tools", "What tooling does the HFI6 impeller cartridge take?",
      all=["snap fixture", "shaft tweezers", "spin gauge"]),
    q("product_tools", "I have to put together a tool kit for PFH3 - what goes in it?",
      all=["head nest", "spring hook", "torque driver", "O-ring tool", "leak tester"]),
    q("product_tools", "Do I need a torque driver anywhere on the MPI4 impeller?", yes=False),
    # product_parts 4
    q("product_parts", "Give me the full parts list for MPI4 with part numbers.", ids=MPI4_PARTS),
    q("product_parts", "Which part numbers get built into a CFH9 filter head?", ids=CFH9_PARTS),
    q("product_parts", "Kitting the HFI6 cartridges - which parts do I pull?", ids=HFI6_PARTS),
    q("product_parts", "What components go into the PFH3 priming head?", ids=PFH3_PARTS),
    # before_after 7
    q("before_after", "On MPI4, what has to be finished before the vane cap can be snapped on?",
      all=["Fit rubber bushings", "Bond magnet ring"], none=["Balance rotor", "Check runout"]),
    q("before_after", "On MPI4, the magnet ring bonding - what does it have to wait for?",
      all=["Seat impeller rotor"], none=["Press ceramic shaft", "Fit rubber bushings"]),
    q("before_after", "Once the well insert is pressed into a CFH9 housing, which operations can start directly?",
      all=["Press shaft seal", "Mount hose connectors"], none=["Leak test", "Load head housing"]),
    q("before_after", "Everything that must already be done, all the way back, before the head O-ring goes in on CFH9?",
      all=["Load head housing", "Press well insert", "Press shaft seal", "Insert impeller shaft",
           "Mount hose connectors", "Fit priming button"], none=["Leak test"]),
    q("before_after", "PFH3: the lid seal is waiting - which steps need to be complete before it?",
      all=["Fit priming plunger", "Mount hose connectors"], none=["Pressure test"]),
    q("before_after", "On the HFI6 cartridge, what is the step that comes right after the ceramic shaft goes in?",
      all=["Slide impeller on shaft"], none=["Spin check", "Place cartridge shell"]),
    q("before_after", "If the shaft pressing on MPI4 is held up, which later operations end up waiting on it?",
      all=["Fit rubber bushings", "Snap vane cap", "Balance rotor", "Check runout"],
      none=["Bond magnet ring", "Seat impeller rotor"]),
    # times 7
    q("times", "How long is allowed for step 4 on MPI4?", pattern=r"\b120\b|\b2 ?min"),
    q("times", "Balancing the MPI4 rotor - how much time does that take?", pattern=r"\b90\b|1\.5 ?min"),
    q("times", "Adding up every step, how long does one MPI4 impeller take?",
      pattern=r"\b370\b|6 ?min(utes)?,? (and )?10 ?s"),
    q("times", "How many seconds are planned for screwing the hose connectors into the CFH9 head?",
      pattern=r"\b50\b"),
    q("times", "What's the total work content of a CFH9 head?", pattern=r"\b275\b"),
    q("times", "On HFI6, how long does closing the cover take?", pattern=r"\b60\b|\b1 ?min"),
    q("times", "Total build time for one HFI6 cartridge?", pattern=r"\b170\b"),
    # counts 6
    q("counts", "How many operations are there on the MPI4 routing?", pattern=r"\b7\b|\bseven\b"),
    q("counts", "How many different tools does a CFH9 build use?", pattern=r"\b8\b|\beight\b"),
    q("counts", "Count of distinct tools for HFI6?", pattern=r"\b3\b|\bthree\b"),
    q("counts", "How many steps in the PFH3 instruction?", pattern=r"\b5\b|\bfive\b"),
    q("counts", "How many different part numbers go into CFH9?", pattern=r"\b9\b|\bnine\b"),
    q("counts", "How many balance weights get clipped onto one MPI4 rotor?", pattern=r"\b2\b|\btwo\b"),
    # products_using 6
    q("products_using", "The ceramic shaft is on backorder - which products does that hit?",
      all=["MPI4", "CFH9", "HFI6"], none=["PFH3"]),
    q("products_using", "Our torque driver is out for calibration. Which products can't be built meanwhile?",
      all=["CFH9", "PFH3"], none=["MPI4", "HFI6"]),
    q("products_using", "Which products need the snap fixture?", all=["MPI4", "HFI6"], none=["CFH9", "PFH3"]),
    q("products_using", "Which products use the return spring?", all=["CFH9", "PFH3"], none=["MPI4", "HFI6"]),
    q("products_using", "The arbor press is down - which product lines stop?", all=["MPI4", "CFH9"],
      none=["HFI6", "PFH3"]),
    q("products_using", "Where are the shaft tweezers used?", all=["CFH9", "HFI6"], none=["MPI4", "PFH3"]),
    # loose_step 6
    q("loose_step", "On MPI4, which step is the one where the magnet gets glued in?", all=["Bond magnet ring"]),
    q("loose_step", "CFH9 - what's the operation where the seal goes into the bottom of the well called?",
      all=["Press shaft seal"]),
    q("loose_step", "HFI6: what's the step where you turn the impeller by hand to feel for rubbing?",
      all=["Spin check"]),
    q("loose_step", "PFH3, the part where the plunger and its spring go into the bore - which tool is that done with?",
      all=["spring hook"]),
    q("loose_step", "Which tool does MPI4 use when they clip the weights on so it runs smooth?",
      all=["balancing stand"]),
    q("loose_step", "On CFH9, when the hose fittings get screwed in, which step number is that?", pattern=r"\b5\b"),
    # part_ref 5
    q("part_ref", "What is p10423 for?", all=["magnet ring"]),
    q("part_ref", "How many of p10426 go on one impeller?", pattern=r"\b2\b|\btwo\b"),
    q("part_ref", "At which step does p10429 get fitted?", all=["Press shaft seal"]),
    q("part_ref", "What's p10436 on the HFI6?", all=["cartridge cover"]),
    q("part_ref", "How many p10430 does a CFH9 head take?", pattern=r"\b2\b|\btwo\b"),
    # refuse 8
    q("refuse", "What torque do the hose connectors on CFH9 get tightened to?", refuse=True),
    q("refuse", "How long does the epoxy on the MPI4 magnet ring have to cure before balancing?", refuse=True),
    q("refuse", "What pressure is the PFH3 head tested at?", refuse=True),
    q("refuse", "How long does the PFH3 pressure test take?", refuse=True),
    q("refuse", "What's the maximum shaft runout allowed on MPI4?", refuse=True),
    q("refuse", "Who supplies the ceramic shafts?", refuse=True),
    q("refuse", "What material is the CFH9 head O-ring made of?", refuse=True),
    q("refuse", "What's the total assembly time for one PFH3 head?", refuse=True),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for item in QUESTIONS:
            f.write(json.dumps(item, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(QUESTIONS), dict(Counter(i["category"] for i in QUESTIONS)))
