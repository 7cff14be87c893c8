"""Write questions.jsonl of the blind500 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*products: str) -> str:
    """A whole-word pattern that needs every product named, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{p.lower()}\b)" for p in products)


TSC7_TOOLS = ["arbor press", "grease gun", "assembly fixture", "bearing press", "orbital riveter",
              "torque wrench", "caster test rig"]
TBC5_TOOLS = ["riveting nest", "orbital riveter", "assembly fixture", "bearing press", "torque wrench",
              "spring hook", "caster test rig"]
CSH6_TOOLS = ["hinge fixture", "grease gun", "arbor press", "spring hook", "needle-nose pliers",
              "orbital riveter", "hinge cycle tester"]
CSR4_TOOLS = ["disc fixture", "pawl tweezers", "spring hook", "arbor press", "orbital riveter",
              "hinge cycle tester"]

Q = [
    # first_last
    ("first_last", "What's the very first thing we do when building a TSC7 caster?", {"all": ["Press king pin"]}),
    ("first_last", "Which op closes out the TBC5 brake caster routing?", {"all": ["Brake test"]}),
    ("first_last", "Which step finishes off the CSH6 fold hinge?", {"all": ["Fold test"]}),
    ("first_last", "what do operators start with on the recline hinge CSR4", {"all": ["Clamp recline disc"]}),
    ("first_last", "For TSC7 and TBC5, what's the final operation on each?", {"all": ["Swivel test", "Brake test"]}),
    ("first_last", "First job on TBC5, and first job on CSH6?", {"all": ["Load fixed fork", "Clamp hinge plate"]}),
    # product_tools
    ("product_tools", "What tooling do I need at the station to build a TSC7 end to end?", {"all": TSC7_TOOLS}),
    ("product_tools", "List every tool the CSR4 recline hinge calls for.", {"all": CSR4_TOOLS}),
    ("product_tools", "which tools are used on the CSH6 hinge?", {"all": CSH6_TOOLS}),
    ("product_tools", "Which tools do the TSC7 and the TBC5 have in common?",
     {"all": ["bearing press", "torque wrench", "caster test rig", "assembly fixture", "orbital riveter"],
      "none": ["riveting nest", "arbor press", "grease gun", "spring hook"]}),
    ("product_tools", "Tools for the TBC5 brake caster, all of them please.", {"all": TBC5_TOOLS}),
    # product_parts
    ("product_parts", "Which part numbers go into a TSC7?",
     {"ids": ["p13680", "p13681", "p13682", "p13683", "p13684", "p13685", "p13686", "p13687"]}),
    ("product_parts", "Give me the full parts list for TBC5.",
     {"ids": ["p13688", "p13680", "p13689", "p13690", "p13684", "p13685", "p13686", "p13687", "p13691"]}),
    ("product_parts", "What parts does the CSR4 consume?", {"ids": ["p13698", "p13699", "p13695", "p13694", "p13689"]}),
    ("product_parts", "Which parts do CSH6 and CSR4 share?", {"ids": ["p13694", "p13695"]}),
    # before_after
    ("before_after", "On TSC7, what has to be finished before Mount wheel can start?",
     {"all": ["Press wheel bearings", "Rivet king pin"]}),
    ("before_after", "What needs doing before the wheel bearings are pressed on the TSC7?",
     {"all": ["Press king pin"], "none": ["Fill ball race", "Fit swivel fork", "Rivet king pin"]}),
    ("before_after", "TBC5: which ops come straight after Load fixed fork?",
     {"all": ["Rivet top plate", "Press wheel bearings"], "none": ["Fit brake lever", "Mount wheel"]}),
    ("before_after", "On the TBC5, what comes after Hook brake spring?",
     {"all": ["Brake test"], "none": ["Mount wheel"]}),
    ("before_after", "CSH6: everything that has to happen before the torsion spring goes on, not just the step right before it?",
     {"all": ["Clamp hinge plate", "Grease pivot bore", "Fit fold arm", "Insert pivot pin"],
      "none": ["Insert lock bolt", "Rivet pin head", "Fold test"]}),
    ("before_after", "On CSR4, what must be done before the pivot pin is pressed in?",
     {"all": ["Insert locking pawls", "Fit torsion spring"], "none": ["Rivet disc housing", "Recline test"]}),
    ("before_after", "On CSR4, which steps depend, directly or indirectly, on Insert locking pawls?",
     {"all": ["Press pivot pin", "Rivet disc housing", "Recline test"],
      "none": ["Fit torsion spring", "Clamp recline disc"]}),
    # times
    ("times", "How long does the swivel test on TSC7 take?", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "What's the total assembly time for one TSC7?", {"pattern": r"\b420\b|\b7 ?min"}),
    ("times", "Step 3 on the CSR4, how many seconds is that?", {"pattern": r"\b90\b"}),
    ("times", "On TBC5 how long does it take to get the bearings pressed into the wheel?", {"pattern": r"\b50\b"}),
    ("times", "If we build one TBC5 and one CSR4, how much assembly time is that altogether?",
     {"pattern": r"\b740\b"}),
    ("times", "How long is op 20 on the TBC5 sheet?", {"pattern": r"\b45\b"}),
    ("times", "total time to put a CSR4 recline hinge together?", {"pattern": r"\b480\b|\b8 ?min"}),
    # counts
    ("counts", "How many steps are in the CSH6 instruction?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does the TSC7 need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Count the part numbers on the TBC5 routing for me.", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "How many operations do TSC7 and CSR4 have between them?", {"pattern": r"\b13\b|\bthirteen\b"}),
    ("counts", "How many locking pawls go into one CSR4?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "how many tools does CSR4 use", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "Which of our products use the orbital riveter?", {"pattern": both("TSC7", "TBC5", "CSH6", "CSR4")}),
    ("products_using", "Where is the spring hook needed - which products?",
     {"pattern": both("TBC5", "CSH6", "CSR4"), "none": ["TSC7"]}),
    ("products_using", "Which products have p13689 in them?", {"pattern": both("TBC5", "CSR4"), "none": ["TSC7", "CSH6"]}),
    ("products_using", "Is the bearing press used on anything besides the TSC7?",
     {"pattern": both("TBC5"), "none": ["CSH6", "CSR4"]}),
    ("products_using", "Which products need the hinge cycle tester?",
     {"pattern": both("CSH6", "CSR4"), "none": ["TSC7", "TBC5"]}),
    ("products_using", "Which products is the top plate p13680 fitted to?",
     {"pattern": both("TSC7", "TBC5"), "none": ["CSH6", "CSR4"]}),
    # loose_step
    ("loose_step", "On TSC7, which step is the one where the balls get greased and dropped into the race?",
     {"all": ["Fill ball race"]}),
    ("loose_step", "TBC5: the step where the spring goes in between the lever and the fork, what's it called?",
     {"all": ["Hook brake spring"]}),
    ("loose_step", "In CSH6, at which step does the latch bolt with its little spring go into the arm slot?",
     {"all": ["Insert lock bolt"]}),
    ("loose_step", "On CSR4, which step closes the housing up with rivets, and what tool does it use?",
     {"all": ["Rivet disc housing", "orbital riveter"]}),
    ("loose_step", "What tool is used on TSC7 when the axle bolt goes through the wheel?", {"all": ["torque wrench"]}),
    ("loose_step", "On CSH6, which step is the one where the end of the pin gets peened over?",
     {"pattern": r"Rivet pin head|step 7\b"}),
    # part_ref
    ("part_ref", "What is p13682 used for?", {"pattern": r"steel ball|Fill ball race"}),
    ("part_ref", "How many of p13689 go into a TBC5?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "What is p13697, and in which step does it go in?", {"all": ["compression spring", "Insert lock bolt"]}),
    ("part_ref", "Which step on CSR4 uses p13694?", {"all": ["Press pivot pin"]}),
    ("part_ref", "How many p13685 do I need for one TSC7 plus one TBC5?", {"pattern": r"\b4\b|\bfour\b"}),
    # refuse
    ("refuse", "How long does it take to assemble a CSH6 fold hinge?", {"refuse": True}),
    ("refuse", "What torque does the lock nut on the TSC7 wheel get tightened to?", {"refuse": True}),
    ("refuse", "Who supplies our polyurethane wheels?", {"refuse": True}),
    ("refuse", "What's the target cycle time for caster cell 2?", {"refuse": True}),
    ("refuse", "How many TBC5 casters did we build last week?", {"refuse": True}),
    ("refuse", "What does one torsion spring cost us?", {"refuse": True}),
    ("refuse", "Which grease grade goes into the TSC7 ball race?", {"refuse": True}),
    ("refuse", "Which operators are qualified to run the hinge cycle tester?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
