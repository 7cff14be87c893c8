"""Write questions.jsonl of the blind672 held-out set (run from this folder).

Facts (from the documents, checked with `kb show <ID> --json`; times in seconds as stored):
  TCB6 belt drive trolley carriage (Markdown): 7 steps, 335 s; 1 -> 2 -> 3 and 1 -> 4 -> 5, join 6 (after 3; 5), 7.
  TCC3 chain drive trolley carriage (xlsx, op codes 10-80): 8 steps, 320 s; 10 -> 20 -> 30 and 10 -> 40 -> 50,
       join 60 (after 30, 50), 70, 80.
  LSK4 limit switch bracket (prose): 5 steps in document order, no times.
  LSC2 cam limit switch bracket (PDF, minutes): 7 steps, 540 s; 1 -> 2 -> 3 and 1 -> 4 -> 5, join 6 (after 3; 5), 7.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(yes, no=()):
    """Whole-word lookaheads for every product that must be named, `none` for those that must not."""
    pat = "(?s)" + "".join(rf"(?=.*\b{p.lower()}\b)" for p in yes)
    e = {"pattern": pat}
    if no:
        e["none"] = list(no)
    return e


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "What's the very first thing done on a TCB6 trolley?", all=["Clamp trolley body"])
q("first_last", "tcb6 - which operation do we finish on?", all=["Slide test"])
q("first_last", "Which op opens the TCC3 routing sheet?", all=["Load carriage body"])
q("first_last", "What is the last step before a TCC3 carriage is done?", all=["Pull test"])
q("first_last", "How does the LSK4 bracket build end, what's the final operation?", all=["Continuity check"])
q("first_last", "Where do we start on the LSC2 bracket?", all=["Clamp base plate"])

# product_tools (5)
q("product_tools", "Which tools do I need to put out at the station for TCC3?",
  all=["carriage fixture", "arbor press", "chain pliers", "pin punch", "hot knife", "torque driver",
       "label printer", "force gauge"])
q("product_tools", "What tools does the LSC2 work instruction call for?",
  all=["bracket fixture", "arbor press", "hex key", "torque driver", "soldering iron", "multimeter"])
q("product_tools", "list the tools used to build LSK4",
  all=["bracket fixture", "torque driver", "needle-nose pliers", "crimping tool", "multimeter"])
q("product_tools", "Which tools are common to TCB6 and TCC3?",
  all=["carriage fixture", "arbor press", "pin punch", "torque driver"],
  none=["grease gun", "spring hook", "test rail", "chain pliers", "hot knife", "label printer", "force gauge"])
q("product_tools", "Is a soldering iron needed anywhere on LSK4?", yes=False)

# product_parts (4)
q("product_parts", "Give me the full parts list for TCB6.",
  ids=["p16540", "p16541", "p16542", "p16543", "p16544", "p16545", "p16546"])
q("product_parts", "What parts go into a TCC3 carriage?",
  ids=["p16547", "p16541", "p16548", "p16542", "p16543", "p16549", "p16550", "p16546", "p16551"])
q("product_parts", "Which part numbers does LSK4 consume?",
  ids=["p16552", "p16553", "p16554", "p16555", "p16556"])
q("product_parts", "What components make up the LSC2 bracket?",
  ids=["p16557", "p16558", "p16559", "p16553", "p16554"])

# before_after (7)
q("before_after", "On TCB6, which steps feed straight into attaching the belt clamp?",
  all=["Grease roller axles", "Hook release spring"], none=["Slide test"])
q("before_after", "For TCC3, what all has to be complete before op 50 can start?",
  all=["Insert release lever", "Load carriage body"],
  none=["Press guide rollers", "Fit chain connector", "Screw cover plate"])
q("before_after", "What comes right after the cam shaft is pressed on LSC2?",
  all=["Fit adjusting cams"], none=["Mount micro switches", "Continuity check"])
q("before_after", "On LSK4, which step follows fitting the actuator arm?",
  all=["Crimp terminals"], none=["Mount micro switch", "Clamp bracket"])
q("before_after", "Does greasing the roller axles on TCB6 have to happen before the release spring is hooked in?",
  yes=False)
q("before_after", "In LSC2, what's needed before the cams can be set to position?",
  all=["Fit adjusting cams", "Solder switch leads"], none=["Continuity check"])
q("before_after", "Once the release cord is attached on TCC3, which operations depend on it, all the way to the end?",
  all=["Screw cover plate", "Apply serial label", "Pull test"],
  none=["Load carriage body", "Insert release lever"])

# times (7)
q("times", "How long does step 4 of TCB6 take?", pattern=r"\b60\b|\b1 min")
q("times", "total assembly time for TCC3?", pattern=r"\b320\b")
q("times", "What's the time allowed for soldering the switch leads on LSC2?", pattern=r"\b150\b|\b2\.5 min")
q("times", "If I build one TCB6 and one TCC3, how much work time is that combined?", pattern=r"\b655\b")
q("times", "How many seconds is the slide test on TCB6?", pattern=r"\b90\b")
q("times", "LSC2 start to finish, what's the total time?", pattern=r"\b540\b|\b9 min")
q("times", "How long is op 30 on the TCC3 sheet?", pattern=r"\b35\b")

# counts (6)
q("counts", "How many steps are in the TCC3 routing?", pattern=r"\b8\b|\beight\b")
q("counts", "Number of operations for LSK4?", pattern=r"\b5\b|\bfive\b")
q("counts", "How many different tools does LSC2 need?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many distinct part numbers are on TCB6?", pattern=r"\b7\b|\bseven\b")
q("counts", "Between TCB6 and LSC2, how many steps are there altogether?", pattern=r"\b14\b|\bfourteen\b")
q("counts", "how many tools does the LSK4 process use", pattern=r"\b5\b|\bfive\b")

# products_using (6)
q("products_using", "Which products use the torque driver?", **products(["TCB6", "TCC3", "LSK4", "LSC2"]))
q("products_using", "Which of our products go through the arbor press?",
  **products(["TCB6", "TCC3", "LSC2"], ["LSK4"]))
q("products_using", "Which products have part p16541 in them?", **products(["TCB6", "TCC3"], ["LSK4", "LSC2"]))
q("products_using", "What assemblies call for a multimeter?", **products(["LSK4", "LSC2"], ["TCB6", "TCC3"]))
q("products_using", "The M4 screws p16554 - which products are they used in?",
  **products(["LSK4", "LSC2"], ["TCB6", "TCC3"]))
q("products_using", "Where is the pin punch needed, which products?", **products(["TCB6", "TCC3"], ["LSK4", "LSC2"]))

# loose_step (6)
q("loose_step", "On TCB6, what tool is used for the bit where the rollers get pressed on?", all=["arbor press"])
q("loose_step", "TCC3: which step is the one where the red cord gets knotted onto the lever?",
  all=["Attach release cord"])
q("loose_step", "For LSC2, how long does it take to slide the cams onto the shaft?", pattern=r"\b90\b|\b1\.5 min")
q("loose_step", "On LSK4, what part goes on in the step where the arm snaps onto the plunger?", ids=["p16555"])
q("loose_step", "What do we use to crimp the spade connectors on the LSK4 wires?", all=["crimping tool"])
q("loose_step", "What parts are needed when the cover gets screwed down on TCC3?", ids=["p16550", "p16546"])

# part_ref (5)
q("part_ref", "What is p16548?", all=["chain connector"])
q("part_ref", "How many of p16541 does a TCC3 take?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "what's part p16559 used for", all=["adjusting cam"])
q("part_ref", "In which step is p16556 used?", all=["Crimp terminals"])
q("part_ref", "How many p16554 screws go into the LSC2 bracket?", pattern=r"\b4\b|\bfour\b")

# refuse (8): nothing in the documents answers these; no part ID in the question
q("refuse", "What torque are the belt clamp screws on TCB6 tightened to?", refuse=True)
q("refuse", "How long does the continuity check on LSK4 take?", refuse=True)
q("refuse", "What's the total assembly time of LSK4?", refuse=True)
q("refuse", "Which supplier do the guide rollers come from?", refuse=True)
q("refuse", "What is the first step of the screw drive trolley carriage TCS9?", refuse=True)
q("refuse", "What colour is the TCB6 trolley body?", refuse=True)
q("refuse", "How much does a finished LSC2 bracket weigh?", refuse=True)
q("refuse", "What release force must the TCC3 pull test reach to pass?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for item in Q:
            f.write(json.dumps(item) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(item["category"] for item in Q)))
