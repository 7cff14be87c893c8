"""Write questions.jsonl of the blind390 held-out set (run from this folder).

    python make_questions.py

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

CSL37_TOOLS = ["lock fixture", "cylinder gauge", "circlip pliers", "spring hook", "torque driver",
               "seal roller", "lock test rig"]
SSH74_TOOLS = ["hinge jig", "hand reamer", "grease gun", "arbor press", "torque driver", "hinge test rig"]
FSH62_TOOLS = ["hinge jig", "arbor press", "rubber mallet", "spring hook", "orbital riveter", "hinge test rig"]

Q = [
    # first_last (6)
    ("first_last", "What's the very first thing done on the CSL37 sliding door lock?",
     {"all": ["Mount lock housing"]}),
    ("first_last", "How does the rear door lock CRL18 end - what's the last job on it?",
     {"all": ["Key test"]}),
    ("first_last", "For FSH62 and SSH74, which operation closes out each of them?",
     {"all": ["Fold test", "Swing test"]}),
    ("first_last", "SSH74: which operation opens the routing?",
     {"all": ["Clamp mounting plate"]}),
    ("first_last", "where does the CRL18 job start",
     {"all": ["Mount base plate"]}),
    ("first_last", "Which step finishes off the sliding door lock?",
     {"all": ["Function test"]}),
    # product_tools (5)
    ("product_tools", "Which tools do I need at the station for CSL37?",
     {"all": CSL37_TOOLS}),
    ("product_tools", "List every tool the swing-out step hinge SSH74 needs.",
     {"all": SSH74_TOOLS, "none": ["rubber mallet", "orbital riveter"]}),
    ("product_tools", "If I set up one cell for both door locks, CSL37 and CRL18, what tools does it need in total?",
     {"all": CSL37_TOOLS + ["grease gun"]}),
    ("product_tools", "what tooling does FSH62 call for?",
     {"all": FSH62_TOOLS, "none": ["hand reamer", "grease gun"]}),
    ("product_tools", "Which tools do the two step hinges FSH62 and SSH74 have in common?",
     {"all": ["hinge jig", "arbor press", "hinge test rig"], "none": ["rubber mallet", "hand reamer"]}),
    # product_parts (4)
    ("product_parts", "What parts go into a CSL37?",
     {"ids": ["p11840", "p11841", "p11842", "p11843", "p11844", "p11845", "p11846", "p11847"]}),
    ("product_parts", "Give me the full parts list for the camper rear door lock.",
     {"ids": ["p11848", "p11841", "p11849", "p11850", "p11851", "p11846"]}),
    ("product_parts", "Which parts does SSH74 consume?",
     {"ids": ["p11858", "p11859", "p11853", "p11854", "p11846"]}),
    ("product_parts", "Are there parts that FSH62 and SSH74 both use? Which ones?",
     {"ids": ["p11853", "p11854"]}),
    # before_after (7)
    ("before_after", "On CSL37, which steps feed directly into screwing on the cover plate?",
     {"all": ["Fit cam lever", "Install catch pawl"], "none": ["Press in seal", "Function test"]}),
    ("before_after", "Does mounting the rubber stops on FSH62 have to wait until the bushings are pressed?",
     {"yes": False}),
    ("before_after", "What comes right after the torsion spring is fitted on FSH62?",
     {"all": ["Peen pin end"], "none": ["Insert hinge pin"]}),
    ("before_after", "Before the fold test on FSH62 can start, which operations all have to be done?",
     {"all": ["Clamp hinge bracket", "Press bushings", "Mount rubber stops", "Insert hinge pin",
              "Fit torsion spring", "Peen pin end"]}),
    ("before_after", "SSH74 - everything that must be complete before the hinge pin goes in?",
     {"all": ["Clamp mounting plate", "Ream lug bores", "Grease swing arm", "Press bushings"],
      "none": ["Fasten pin retainer", "Swing test"]}),
    ("before_after", "On the rear door lock, what's done immediately after greasing the latch guide?",
     {"all": ["Fit rear cover"], "none": ["Key test"]}),
    ("before_after", "For CSL37, which steps depend on the catch pawl being in, directly or further down the line?",
     {"all": ["Screw cover plate", "Press in seal", "Function test"],
      "none": ["Insert lock cylinder", "Fit cam lever"]}),
    # times (7)
    ("times", "How long does the function test on CSL37 take?",
     {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "Total assembly time for one CSL37?",
     {"pattern": r"\b425\b|\b7\s*min\w*\W{0,6}(and\s*)?5\s*s"}),
    ("times", "What's the time on step 5 of FSH62?",
     {"pattern": r"\b50\b"}),
    ("times", "How long does reaming the lug bores take on SSH74?",
     {"pattern": r"\b60\b|\b1(\.0)?\s*min"}),
    ("times", "Add up the work content of FSH62 and SSH74 together - what do I get?",
     {"pattern": r"\b735\b|\b12\.25\s*min|\b12\s*min\w*\W{0,6}(and\s*)?15\s*s"}),
    ("times", "how much time to put the cover plate screws in on the sliding door lock",
     {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "Which takes longer overall, FSH62 or SSH74, and by how much?",
     {"all": ["SSH74"], "pattern": r"\b15\b"}),
    # counts (6)
    ("counts", "How many steps does CRL18 have?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many operations are there in FSH62 and SSH74 combined?",
     {"pattern": r"\b14\b|\bfourteen\b"}),
    ("counts", "How many different tools are used on SSH74?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many Torx screws do we need to build one CSL37 plus one CRL18?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct part numbers are in the CSL37 build?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Count the pieces going into one FSH62 - the total quantity of all its parts.",
     {"pattern": r"\b8\b|\beight\b"}),
    # products_using (6)
    ("products_using", "Which products use the torque driver?",
     {"all": ["CSL37", "CRL18", "SSH74"], "none": ["FSH62"]}),
    ("products_using", "Where is the lock cylinder p11841 used?",
     {"all": ["CSL37", "CRL18"], "none": ["FSH62", "SSH74"]}),
    ("products_using", "Which of our products need the arbor press?",
     {"all": ["FSH62", "SSH74"], "none": ["CSL37", "CRL18"]}),
    ("products_using", "what products is the spring hook needed for",
     {"all": ["CSL37", "CRL18", "FSH62"], "none": ["SSH74"]}),
    ("products_using", "Which builds take the nylon bushings?",
     {"all": ["FSH62", "SSH74"], "none": ["CSL37", "CRL18"]}),
    ("products_using", "Is the grease gun used on more than one product? Which ones?",
     {"all": ["CRL18", "SSH74"], "none": ["CSL37", "FSH62"]}),
    # loose_step (6)
    ("loose_step", "On CSL37, at which step does the rubber seal go round the housing?",
     {"all": ["Press in seal"]}),
    ("loose_step", "On the folding step, what tool is used where the end of the pin gets flattened over?",
     {"all": ["orbital riveter"]}),
    ("loose_step", "How long is the bit on SSH74 where grease goes on the arm?",
     {"pattern": r"\b30\b|\b0\.5\s*min|half a minute"}),
    ("loose_step", "In the rear door lock, which step puts the return spring on the bolt?",
     {"all": ["Fit latch bolt"]}),
    ("loose_step", "What parts go in at the step on CSL37 where the pawl is put onto its stud?",
     {"ids": ["p11843", "p11844"]}),
    ("loose_step", "The step on FSH62 where the rubber buffers get knocked in - what has to come before it?",
     {"all": ["Clamp hinge bracket"]}),
    # part_ref (5)
    ("part_ref", "What is p11856 for?",
     {"all": ["torsion spring"]}),
    ("part_ref", "How many p11846 screws does a CSL37 take?",
     {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Which step of FSH62 uses p11857, and how many of them?",
     {"all": ["Mount rubber stops"], "pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "what's p11848",
     {"all": ["base plate"]}),
    ("part_ref", "Is p11854 used in both step hinges?",
     {"yes": True}),
    # refuse (8)
    ("refuse", "What torque should the cover plate screws on CSL37 be tightened to?", {"refuse": True}),
    ("refuse", "Who supplies our lock cylinders?", {"refuse": True}),
    ("refuse", "What does one FSH62 hinge cost to build?", {"refuse": True}),
    ("refuse", "How long does the key test on CRL18 take?", {"refuse": True}),
    ("refuse", "What's the assembly sequence for the tailgate lock TGL5?", {"refuse": True}),
    ("refuse", "Which brand of grease goes on the latch guide of the rear door lock?", {"refuse": True}),
    ("refuse", "What's the overall assembly time for CRL18?", {"refuse": True}),
    ("refuse", "What material is the step arm of FSH62 made of?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
