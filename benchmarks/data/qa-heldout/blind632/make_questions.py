"""Write questions.jsonl of the blind632 held-out set (run from this folder).

Every expectation follows the committed documents as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids):
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)^" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


WIA4_TOOLS = ["arm fixture", "arbor press", "hex key", "rivet press", "spring hook", "balance stand", "marking stamp"]
BIA5_TOOLS = ["arm fixture", "arbor press", "rivet press", "spring hook", "deburring knife", "magnifier"]
GKR7_TOOLS = ["crank fixture", "arbor press", "grease gun", "torque driver", "socket wrench", "grip press", "spin test rig"]
FRC2_TOOLS = ["crank fixture", "pin punch", "spring pliers", "grip press", "torque driver", "fold test gauge"]

Q = [
    # first_last
    ("first_last", "When a fresh WIA4 casting lands on the bench, what's the very first thing we do with it?",
     {"all": ["Clamp arm casting"]}),
    ("first_last", "What's the last job on the weighted impact arm before it goes out?", {"all": ["Stamp batch code"]}),
    ("first_last", "Which operation opens the brass impact arm routine?", {"all": ["Clamp arm body"]}),
    ("first_last", "how does the BIA5 process finish up?", {"all": ["Visual check"]}),
    ("first_last", "First op on the geared reel crank GKR7?", {"all": ["Load gear housing"]}),
    ("first_last", "What's the final step when we build a folding reel crank?", {"all": ["Fold test"]}),
    # product_tools
    ("product_tools", "Which tools do I need laid out for the whole WIA4 job?", {"all": WIA4_TOOLS}),
    ("product_tools", "List every tool that gets used on the brass impact arm.", {"all": BIA5_TOOLS}),
    ("product_tools", "What tooling does GKR7 need from start to finish?", {"all": GKR7_TOOLS}),
    ("product_tools", "folding reel crank FRC2 - which tools are involved?", {"all": FRC2_TOOLS}),
    ("product_tools", "I'm setting up the station for BIA5 arms. Which tools should be on the rack?", {"all": BIA5_TOOLS}),
    # product_parts
    ("product_parts", "Which parts go into a WIA4?",
     {"ids": ["p15880", "p15881", "p15882", "p15883", "p15884", "p15885", "p15886"]}),
    ("product_parts", "Give me the full parts list for the brass impact arm.",
     {"ids": ["p15887", "p15881", "p15882", "p15885", "p15886"]}),
    ("product_parts", "What components does it take to build one geared reel crank?",
     {"ids": ["p15888", "p15889", "p15890", "p15891", "p15892", "p15893", "p15894", "p15895", "p15896"]}),
    ("product_parts", "Parts for FRC2, all of them please.",
     {"ids": ["p15897", "p15898", "p15899", "p15896", "p15895"]}),
    # before_after
    ("before_after", "Before we can do the balance check on the weighted arm WIA4, which steps have to be finished right before it?",
     {"all": ["Fit counterweight", "Rivet deflector spoon"], "none": ["Press pivot bushing", "Hook arm spring", "Stamp batch code"]}),
    ("before_after", "On WIA4, what's everything that has to be done before the batch code gets stamped?",
     {"all": ["Clamp arm casting", "Press pivot bushing", "Fit counterweight", "Rivet deflector spoon", "Hook arm spring",
              "Balance check"]}),
    ("before_after", "Which step is waiting on the pivot bushing being pressed in, on WIA4?",
     {"all": ["Hook arm spring"], "none": ["Fit counterweight", "Rivet deflector spoon", "Balance check"]}),
    ("before_after", "On the geared reel crank, what has to be done just before the gear cover gets closed?",
     {"all": ["Press drive pinion", "Grease ring gear"], "none": ["Fit crank arm", "Snap handle grip", "Spin test"]}),
    ("before_after", "Which operations on GKR7 depend, directly or further down the line, on the drive pinion being pressed?",
     {"all": ["Close gear cover", "Fit crank arm", "Snap handle grip", "Spin test"], "none": ["Grease ring gear", "Load gear housing"]}),
    ("before_after", "For FRC2, what needs doing immediately before the crank is mounted on the reel hub?",
     {"all": ["Fit detent spring", "Snap handle grip"], "none": ["Fold test"]}),
    ("before_after", "On the brass impact arm, which steps are still left once the arm spring is hooked in?",
     {"all": ["Deburr nose", "Visual check"], "none": ["Clamp arm body", "Press pivot bushing", "Rivet counterweight"]}),
    # times
    ("times", "How long does the balance check take on WIA4?", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "If you add up all the step times for the weighted impact arm, what do you get?",
     {"pattern": r"\b375\b|\b6\.25 ?min"}),
    ("times", "Step 3 of the brass impact arm: how many seconds is that?", {"pattern": r"\b60\b"}),
    ("times", "how long should checking the rivet heads under the magnifier take on BIA5?", {"pattern": r"\b45\b"}),
    ("times", "What's the time allowed for greasing the ring gear on the geared crank GKR7?", {"pattern": r"\b60\b|\b1 ?min"}),
    ("times", "Total assembly time for one GKR7?", {"pattern": r"\b325\b"}),
    ("times", "How long does op 70 on GKR7 take?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "What's the total work content of the BIA5 brass arm, all steps together?", {"pattern": r"\b220\b"}),
    # counts
    ("counts", "How many steps are there in the WIA4 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does the brass impact arm use?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different part numbers show up on the GKR7 routing sheet?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "How many cover screws go into one geared reel crank?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many operations does the folding reel crank have?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many rivets does a brass impact arm BIA5 take?", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "Which products use the arbor press?",
     {"pattern": products("WIA4", "BIA5", "GKR7"), "none": ["FRC2"]}),
    ("products_using", "What do we build with the crank fixture?",
     {"pattern": products("GKR7", "FRC2"), "none": ["WIA4", "BIA5"]}),
    ("products_using", "Where does part p15886 get used?", {"pattern": products("WIA4", "BIA5"), "none": ["GKR7", "FRC2"]}),
    ("products_using", "Which products need a lock nut?", {"pattern": products("GKR7", "FRC2"), "none": ["WIA4", "BIA5"]}),
    ("products_using", "Which of our products is the grip press used on?",
     {"pattern": products("GKR7", "FRC2"), "none": ["WIA4", "BIA5"]}),
    ("products_using", "Which products take a pivot bushing?", {"pattern": products("WIA4", "BIA5"), "none": ["GKR7", "FRC2"]}),
    # loose_step
    ("loose_step", "What do I use to fix the spoon onto the nose of the WIA4 arm?", {"all": ["rivet press"]}),
    ("loose_step", "On WIA4, which step is the one where we make sure the arm hangs level?", {"all": ["Balance check"]}),
    ("loose_step", "When the cover goes on the gearbox of GKR7, what parts do I need?", {"ids": ["p15892", "p15893"]}),
    ("loose_step", "On GKR7, what's the step where the crank gets turned ten times to see it doesn't bind?", {"all": ["Spin test"]}),
    ("loose_step", "For the folding crank FRC2, what tool is used when the detent spring goes into the knuckle?",
     {"all": ["spring pliers"]}),
    ("loose_step", "BIA5: what's the name of the step where the burrs come off the nose?", {"all": ["Deburr nose"]}),
    # part_ref
    ("part_ref", "What is p15884?", {"all": ["deflector spoon"]}),
    ("part_ref", "How many of p15893 go into a GKR7?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "what's p15898 for?", {"all": ["hinge pin"]}),
    ("part_ref", "Which step of the weighted impact arm uses part p15883?", {"all": ["Fit counterweight"]}),
    ("part_ref", "p15887 - what part is that?", {"all": ["brass arm body"]}),
    # refuse
    ("refuse", "How long does the fold test take on FRC2?", {"refuse": True}),
    ("refuse", "What torque are the cover screws on the geared reel crank driven to?", {"refuse": True}),
    ("refuse", "Who supplies the deflector spoon for the weighted impact arm?", {"refuse": True}),
    ("refuse", "How many seconds does snapping the handle grip take on the folding reel crank?", {"refuse": True}),
    ("refuse", "What material is the WIA4 counterweight made of?", {"refuse": True}),
    ("refuse", "What's the assembly sequence for the oscillating sprinkler OSP1?", {"refuse": True}),
    ("refuse", "Which grease goes on the ring gear teeth of GKR7?", {"refuse": True}),
    ("refuse", "Which workstation number does the WIA4 balance check run at?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
