"""Write questions.jsonl of the blind655 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored; HBF6 has no times; ALR2 has no predecessors: document order).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*want, avoid=()):
    """A pattern that needs every product ID in `want` as a whole word, in any order."""
    look = "".join(rf"(?=.*\b{p}\b)" for p in want)
    return {"pattern": rf"(?s)^{look}", "none": list(avoid)}


HBK4_TOOLS = ["highback nest", "bushing press", "adhesive dispenser", "curing rack", "hex driver",
              "press roller", "flex tester"]
HBF6_TOOLS = ["highback nest", "bushing press", "hex driver", "pin punch", "cable crimper", "press roller",
              "flex tester"]
RLX9_TOOLS = ["strip cutter", "hole punch", "rivet press", "deburring brush", "hex driver", "pull tester"]
ALR2_TOOLS = ["ladder jig", "rivet press", "arbor press", "hex driver", "label applicator", "pull tester"]

Q = [
    # first_last (6)
    ("first_last", "What's the very first thing that gets done on the HBK4 highback?",
     {"all": ["Load highback shell"], "none": ["Flex test"]}),
    ("first_last", "how does the HBK4 build finish, which operation is last",
     {"all": ["Flex test"], "none": ["Load highback shell"]}),
    ("first_last", "For the carbon splitboard highback, where do I start?",
     {"all": ["Clamp carbon shell"], "none": ["Flex test"]}),
    ("first_last", "Which operation opens the RLX9 toe ladder routing?",
     {"all": ["Cut ladder strip"], "none": ["Pull test"]}),
    ("first_last", "RLX9: which step closes out the routing?",
     {"all": ["Pull test"], "none": ["Cut ladder strip"]}),
    ("first_last", "On the ankle ratchet ladder ALR2, what do you do first?",
     {"all": ["Load ladder strip"], "none": ["Pull test"]}),
    # product_tools (5)
    ("product_tools", "Which tools do I need to build a complete HBK4?", {"all": HBK4_TOOLS}),
    ("product_tools", "list all the equipment the HBF6 instruction calls for", {"all": HBF6_TOOLS}),
    ("product_tools", "What tools are used across the whole RLX9 ladder assembly?", {"all": RLX9_TOOLS}),
    ("product_tools", "I'm setting up the ALR2 cell. Which tools have to be at the station?", {"all": ALR2_TOOLS}),
    ("product_tools", "Is a pin punch needed anywhere in the HBK4 build?", {"yes": False}),
    # product_parts (4)
    ("product_parts", "Give me every part that goes into the freestyle binding highback.",
     {"ids": ["p16261", "p16262", "p16263", "p16264", "p16265", "p16260", "p16266"]}),
    ("product_parts", "what's the full parts list for HBF6?",
     {"ids": ["p16270", "p16262", "p16271", "p16260", "p16272", "p16273", "p16274", "p16266"]}),
    ("product_parts", "Which components does one toe ratchet ladder consist of?",
     {"ids": ["p16275", "p16276", "p16267", "p16277", "p16260"]}),
    ("product_parts", "Parts needed for ALR2, please.",
     {"ids": ["p16278", "p16276", "p16267", "p16279", "p16277", "p16260", "p16268"]}),
    # before_after (7)
    ("before_after", "On HBK4, which steps lead directly into applying the calf pad?",
     {"all": ["Cure adhesive", "Mount lean adjuster"], "none": ["Flex test"]}),
    ("before_after", "Everything that has to be finished before the lean adjuster can be mounted on HBK4?",
     {"all": ["Load highback shell", "Press heel bushings"],
      "none": ["Bond spine stiffener", "Cure adhesive", "Apply calf pad", "Flex test"]}),
    ("before_after", "Before I can thread the heel cable on an HBF6, what all has to be done?",
     {"all": ["Clamp carbon shell", "Press heel bushings", "Mount rotation disc", "Fit lean lock lever"],
      "none": ["Apply calf pad", "Flex test"]}),
    ("before_after", "HBF6: once the rotation disc is on, what's the next operation?",
     {"all": ["Fit lean lock lever"], "none": ["Press heel bushings", "Apply calf pad"]}),
    ("before_after", "Does deburring the teeth on RLX9 have to wait until the mounting hole is punched?",
     {"yes": False}),
    ("before_after", "which operations must be complete before the strap connector is fastened on the RLX9?",
     {"all": ["Cut ladder strip", "Punch mounting hole", "Rivet ladder cap", "Deburr teeth"],
      "none": ["Pull test"]}),
    ("before_after", "In the ALR2 routing, what comes after the grip tab is pressed on?",
     {"all": ["Fasten strap connector"], "none": ["Load ladder strip", "Rivet ladder cap"]}),
    # times (7)
    ("times", "How long does the adhesive cure take on HBK4?", {"pattern": r"\b240\b|\b4(\.0)? ?min"}),
    ("times", "time for step 3 of HBK4?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "What's the total assembly time of one HBK4 highback?", {"pattern": r"\b600\b|\b10(\.0)? ?min"}),
    ("times", "How many seconds is the pull test on the RLX9?", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "Overall, how long does it take to put an RLX9 together?", {"pattern": r"\b205\b"}),
    ("times", "Duration of op 40 on ALR2?", {"pattern": r"\b45\b"}),
    ("times", "If I add up all the ALR2 steps, what total time do I get?", {"pattern": r"\b220\b"}),
    # counts (6)
    ("counts", "How many steps are in the HBF6 instruction?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many operations does the ankle ladder ALR2 have", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does HBK4 need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different part numbers are used on RLX9?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "Number of tools in the ALR2 routing?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many rivets go into one ALR2?", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using (6)
    ("products_using", "Which products use the hex driver?", products("HBK4", "HBF6", "RLX9", "ALR2")),
    ("products_using", "where is the bushing press used?", products("HBK4", "HBF6", avoid=("RLX9", "ALR2"))),
    ("products_using", "What products need the rivet press?", products("RLX9", "ALR2", avoid=("HBK4", "HBF6"))),
    ("products_using", "Which of our products take part p16260?", products("HBK4", "HBF6", "RLX9", "ALR2")),
    ("products_using", "The calf pad p16266 - which products is it fitted on?",
     products("HBK4", "HBF6", avoid=("RLX9", "ALR2"))),
    ("products_using", "Which products is the strap connector p16277 used in?",
     products("RLX9", "ALR2", avoid=("HBK4", "HBF6"))),
    # loose_step (6)
    ("loose_step", "On HBK4, what tool is used while the glue is left to harden?",
     {"all": ["curing rack"], "none": ["adhesive dispenser"]}),
    ("loose_step", "RLX9: which tool takes the sharp bits off the teeth?",
     {"all": ["deburring brush"], "none": ["strip cutter", "hole punch"]}),
    ("loose_step", "For HBF6, what parts go in when the lever gets pinned on?", {"ids": ["p16272", "p16273"]}),
    ("loose_step", "how long does sticking the label on take for ALR2", {"pattern": r"\b25\b"}),
    ("loose_step", "HBK4 - which parts are used where the forward-lean thing gets screwed onto the back?",
     {"ids": ["p16265", "p16260"]}),
    ("loose_step", "On HBK4, which tool is used where the highback gets bent backwards 20 times?",
     {"all": ["flex tester"], "none": ["press roller", "curing rack"]}),
    # part_ref (5)
    ("part_ref", "What is p16273 for?", {"all": ["spring pin", "lean lock lever"]}),
    ("part_ref", "How many of p16267 does one RLX9 need?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "In which HBK4 step is p16264 used?", {"all": ["Bond spine stiffener"]}),
    ("part_ref", "what's part p16279", {"all": ["grip tab"]}),
    ("part_ref", "how many p16262 go into an HBF6?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse (8)
    ("refuse", "How long does the flex test on HBF6 take?", {"refuse": True}),
    ("refuse", "What torque are the M6 screws on the HBK4 lean adjuster tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the carbon highback shells for HBF6?", {"refuse": True}),
    ("refuse", "What test load is the RLX9 pulled to in the pull test?", {"refuse": True}),
    ("refuse", "At what temperature does the HBK4 curing rack run?", {"refuse": True}),
    ("refuse", "What does one ALR2 ankle ladder cost to make?", {"refuse": True}),
    ("refuse", "What are the steps for the SWB1 step-in binding?", {"refuse": True}),
    ("refuse", "How many HBK4 highbacks can the line turn out per shift?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
