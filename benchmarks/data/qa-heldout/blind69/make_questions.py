"""Write questions.jsonl of the blind69 held-out set (run from this folder). Expectations follow
docs/ as `kb show <ID> --json` prints them (times in seconds as stored)."""

import json
from pathlib import Path

CSC4_TOOLS = ["cover fixture", "arbor press", "gear tweezers", "grease gun", "torque driver", "chain brake tester"]
LMD8_TOOLS = ["deck fixture", "arbor press", "spindle driver", "rivet gun", "torque driver", "socket wrench",
              "balance tester"]
STH3_TOOLS = ["assembly fixture", "eyelet press", "spring hook", "line winder", "torque driver", "spin test rig"]
TTA2_TOOLS = ["assembly fixture", "rubber mallet", "spacer gauge", "arbor press", "electric screwdriver",
              "dial indicator"]

Q = [
    # first_last
    ("first_last", "What's the opening op on the chainsaw sprocket cover?", {"all": ["Clamp cover casting"]}),
    ("first_last", "LMD8 last step?", {"all": ["Balance check"]}),
    ("first_last", "Which operation finishes off the string trimmer head STH3?", {"all": ["Spin test"]}),
    ("first_last", "tiller tines TTA2 - where do we start", {"all": ["Mount tine shaft"]}),
    ("first_last", "I'm setting up the end-of-line station for CSC4. What is the very last operation in its routing?",
     {"all": ["Brake function test"]}),
    ("first_last", "what comes last on the tiller tine assembly?", {"all": ["Rotation check"]}),
    # product_tools
    ("product_tools", "Which tools do I need to build CSC4?", {"all": CSC4_TOOLS}),
    ("product_tools", "tool list lmd8", {"all": LMD8_TOOLS}),
    ("product_tools", "For the string trimmer head, what tooling has to be at the line?", {"all": STH3_TOOLS}),
    ("product_tools", "We're kitting the tiller tine cell next week. Which tools does TTA2 call for?",
     {"all": TTA2_TOOLS}),
    ("product_tools", "every tool used on the mower deck, please", {"all": LMD8_TOOLS}),
    # product_parts
    ("product_parts", "Which parts go into CSC4?",
     {"ids": ["p6601", "p6602", "p6603", "p6604", "p6605", "p6606", "p6607"]}),
    ("product_parts", "bill of materials for the lawn mower deck",
     {"ids": ["p6621", "p6622", "p6623", "p6624", "p6625", "p6626", "p6627", "p6628", "p6629", "p6605"]}),
    ("product_parts", "part numbers for sth3 pls",
     {"ids": ["p6641", "p6642", "p6643", "p6644", "p6645", "p6646", "p6647"]}),
    ("product_parts", "I need to order material for a batch of tiller tine assemblies. Which parts are in TTA2?",
     {"ids": ["p6661", "p6662", "p6663", "p6664", "p6665", "p6647"]}),
    # before_after
    ("before_after", "On CSC4, what has to be done directly before the brake band plate gets screwed on?",
     {"all": ["Press guide bushings", "Grease tensioner"], "none": ["Brake function test"]}),
    ("before_after", "csc4: what can start right after step 1?",
     {"all": ["Insert chain catcher", "Fit tensioner gear"], "none": ["Brake function test"]}),
    ("before_after", "Which operations must be finished before the balance check on the lawn mower deck can begin?",
     {"all": ["Mount blade", "Attach wheels"]}),
    ("before_after", "LMD8 op 40, riveting the chute - what does it wait for?",
     {"all": ["Load deck shell"], "none": ["Press spindle bearings", "Insert blade spindle"]}),
    ("before_after", "What comes after the line eyelets are put in on STH3?",
     {"all": ["Close bump knob"], "none": ["Wind trimmer line", "Fit compression spring"]}),
    ("before_after", "Before the trimmer line can be wound on STH3, what all has to be done beforehand, all the way back?",
     {"all": ["Fit compression spring", "Seat spool housing"], "none": ["Insert line eyelets"]}),
    ("before_after", "tta2 step before pressing the shaft seal?",
     {"all": ["Fit spacer sleeve"], "none": ["Attach outer tines", "Rotation check"]}),
    # times
    ("times", "How long is step 3 on CSC4?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "total time for the chainsaw sprocket cover", {"pattern": r"\b385\b"}),
    ("times", "LMD8 op 70 time?", {"pattern": r"\b80\b"}),
    ("times", "What's the standard time for pressing the spindle bearings on the mower deck?",
     {"pattern": r"\b75\b"}),
    ("times", "Our planner wants the full work content of the lawn mower deck. What do all its operations add up to?",
     {"pattern": r"\b435\b"}),
    ("times", "how long does winding the line take on the trimmer head", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "Sum of all step times for STH3?", {"pattern": r"\b390\b|\b6\.5 min"}),
    # counts
    ("counts", "How many steps does CSC4 have?", {"pattern": r"\b7\b"}),
    ("counts", "number of ops on the mower deck", {"pattern": r"\b8\b"}),
    ("counts", "How many different tools does the string trimmer head need?", {"pattern": r"\b6\b"}),
    ("counts", "How many distinct part numbers are there in the lawn mower deck routing?", {"pattern": r"\b10\b"}),
    ("counts", "rivets per chute on lmd8, how many?", {"pattern": r"\b6\b"}),
    ("counts", "TTA2 - how many steps in total?", {"pattern": r"\b6\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?",
     {"all": ["CSC4", "LMD8", "STH3"], "none": ["TTA2"]}),
    ("products_using", "where's the arbor press needed?", {"all": ["CSC4", "LMD8", "TTA2"], "none": ["STH3"]}),
    ("products_using", "Which of our products need the assembly fixture?",
     {"all": ["STH3", "TTA2"], "none": ["CSC4", "LMD8"]}),
    ("products_using", "What products is part p6605 used in?", {"all": ["CSC4", "LMD8"], "none": ["STH3", "TTA2"]}),
    ("products_using", "The retaining screw p6647 is on allocation. Which assemblies does it go into?",
     {"all": ["STH3", "TTA2"], "none": ["CSC4", "LMD8"]}),
    ("products_using", "grease gun - which products?", {"all": ["CSC4"], "none": ["LMD8", "STH3", "TTA2"]}),
    # loose_step
    ("loose_step", "On CSC4, which step is the one where the gear teeth get greased?", {"all": ["Grease tensioner"]}),
    ("loose_step", "mower deck, the bit where the wheels go on - what tool?", {"all": ["socket wrench"]}),
    ("loose_step", "On the trimmer head, which step puts the spring in?", {"all": ["Fit compression spring"]}),
    ("loose_step", "TTA2: when the outer tines get fixed on, which tool do they use?", {"all": ["electric screwdriver"]}),
    ("loose_step", "In the lawn mower deck routing, what parts go in where the blade is bolted onto the spindle?",
     {"ids": ["p6626", "p6627"]}),
    ("loose_step", "For CSC4, what tool is used when the chain catcher is pushed into its pocket?",
     {"all": ["cover fixture"]}),
    # part_ref
    ("part_ref", "what is p6603", {"all": ["guide bushing"]}),
    ("part_ref", "How many of p6629 go on one mower deck?", {"pattern": r"\b4\b"}),
    ("part_ref", "p6645 - what is it and how many per head?", {"all": ["trimmer line"], "pattern": r"\b2\b"}),
    ("part_ref", "Which step uses part p6664?", {"all": ["Press shaft seal"]}),
    ("part_ref", "What's p6622 for on LMD8?", {"all": ["spindle bearing"]}),
    # refuse
    ("refuse", "What torque should the blade bolt on the mower deck be tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the trimmer line for the string trimmer head?", {"refuse": True}),
    ("refuse", "How long does the tiller tine assembly take in total?", {"refuse": True}),
    ("refuse", "tta2 rotation check - how many seconds?", {"refuse": True}),
    ("refuse", "What's the cycle time of the hedge trimmer blade set?", {"refuse": True}),
    ("refuse", "What does a finished lawn mower deck weigh?", {"refuse": True}),
    ("refuse", "Which colour is the chainsaw sprocket cover painted?", {"refuse": True}),
    ("refuse", "Quality asked me: how many LMD8 decks does the line build per shift?", {"refuse": True}),
]

if __name__ == "__main__":
    out = Path(__file__).resolve().parent / "questions.jsonl"
    with out.open("w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
