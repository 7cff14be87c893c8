"""Write questions.jsonl of the blind147 held-out set (run from this folder).

Expectations follow the committed documents and `kb show <ID> --json` (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

BST2_TOOLS = ["soft-jaw fixture", "O-ring pick", "plug press", "nozzle wrench", "washer pliers",
              "torque wrench", "leak tester"]
FLC4_TOOLS = ["holding nest", "glue dispenser", "hand driver", "torque wrench", "hex key", "test flask"]
TBA8_TOOLS = ["soft-jaw fixture", "O-ring pick", "barb wrench", "strap wrench", "clamp pliers", "leak tester"]
RGS3_TOOLS = ["holding nest", "lining roller", "torque wrench", "hex key", "test weight"]

Q = [
    # first_last
    ("first_last", "What's the very first thing you do when building the burette stopcock?", {"all": ["Clamp barrel"]}),
    ("first_last", "last op on FLC4?", {"all": ["Grip test"]}),
    ("first_last", "which step finishes off the tubing adapter TBA8", {"all": ["Leak test"]}),
    ("first_last", "Where does the RGS3 support ring assembly start?", {"all": ["Clamp ring"]}),
    ("first_last", "What do we end the BST2 job with?", {"all": ["Leak test"]}),
    ("first_last", "first operation on the flask clamp please", {"all": ["Load clamp arm"]}),
    # product_tools
    ("product_tools", "Which tools do I need to put together a BST2 stopcock?", {"all": BST2_TOOLS}),
    ("product_tools", "Hi, I'm setting up the bench for the flask clamp order tomorrow. Could you list every tool "
     "the FLC4 routing calls for? Thanks, Maria", {"all": FLC4_TOOLS}),
    ("product_tools", "what equipment goes on the tubing adapter station (TBA8)?", {"all": TBA8_TOOLS}),
    ("product_tools", "Tools for the support ring RGS3?", {"all": RGS3_TOOLS}),
    ("product_tools", "Do I need a torque wrench anywhere on the tubing adapter?", {"yes": False}),
    # product_parts
    ("product_parts", "Give me the full parts list for the burette stopcock BST2.",
     {"ids": ["p5370", "p5371", "p5372", "p5373", "p5374", "p5375"]}),
    ("product_parts", "which parts go into a flask clamp", {"ids": ["p5377", "p5378", "p5379", "p5380", "p5381", "p5382"]}),
    ("product_parts", "What components does TBA8 consist of?", {"ids": ["p5383", "p5372", "p5384", "p5385", "p5386"]}),
    ("product_parts", "Hello, purchasing here - what part numbers do we have to stock to build the RGS3 ring? Regards, Tom",
     {"ids": ["p5387", "p5376", "p5389", "p5381", "p5388"]}),
    # before_after
    ("before_after", "What comes straight after Insert plug on BST2?", {"all": ["Fit spring washer"], "none": ["Mount drip tip"]}),
    ("before_after", "On the stopcock, what are all the steps that have to be done before the retaining nut gets tightened?",
     {"all": ["Clamp barrel", "Fit O-rings", "Insert plug", "Mount drip tip", "Fit spring washer"], "none": ["Leak test"]}),
    ("before_after", "Does the drip tip have to go on before the plug is inserted on BST2?", {"yes": False}),
    ("before_after", "Once the adapter body is clamped on TBA8, what can I do next?",
     {"all": ["Fit O-ring", "Screw hose barb"], "none": ["Mount cap nut", "Slip on hose clamp"]}),
    ("before_after", "what has to be finished before the cap nut goes on the tubing adapter",
     {"all": ["Fit O-ring", "Screw hose barb"], "none": ["Slip on hose clamp", "Leak test"]}),
    ("before_after", "RGS3: which step follows attaching the boss clamp?", {"all": ["Fit locking screw"], "none": ["Fit rubber lining"]}),
    ("before_after", "After gluing the jaw pads on the flask clamp, what's the next op?",
     {"all": ["Insert wing screw"], "none": ["Load clamp arm", "Grip test"]}),
    # times
    ("times", "How long does step 6 of BST2 take?", {"pattern": r"\b90\b|1[.,]5\s*min"}),
    ("times", "What's the total assembly time for one burette stopcock?", {"pattern": r"\b405\b|6[.,]75\s*min"}),
    ("times", "how much time is planned for the grip test on FLC4", {"pattern": r"\b35\b"}),
    ("times", "Total time to build a flask clamp FLC4?", {"pattern": r"\b185\b"}),
    ("times", "How long should fitting the rubber lining on the support ring take?", {"pattern": r"\b55\b"}),
    ("times", "What does the whole RGS3 add up to, time-wise?", {"pattern": r"\b215\b"}),
    ("times", "how long is the leak test on the stopcock", {"pattern": r"\b120\b|\b2\s*min"}),
    # counts
    ("counts", "How many steps are in the BST2 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many operations does the tubing adapter have", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different part numbers go into the support ring RGS3?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many different tools are used on FLC4?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many silicone O-rings go into one burette stopcock?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "Number of steps for RGS3?", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using
    ("products_using", "Which products use the torque wrench?", {"all": ["BST2", "FLC4", "RGS3"], "none": ["TBA8"]}),
    ("products_using", "What assemblies need the O-ring pick?", {"all": ["BST2", "TBA8"], "none": ["FLC4", "RGS3"]}),
    ("products_using", "Which products is p5381 used in?", {"all": ["FLC4", "RGS3"], "none": ["BST2", "TBA8"]}),
    ("products_using", "where do we use the silicone O-ring p5372", {"all": ["BST2", "TBA8"], "none": ["FLC4", "RGS3"]}),
    ("products_using", "Which of our products need a hex key?", {"all": ["FLC4", "RGS3"], "none": ["BST2", "TBA8"]}),
    ("products_using", "Hi all, the leak tester goes for calibration next week. Which products will that hold up? Ben",
     {"all": ["BST2", "TBA8"], "none": ["FLC4", "RGS3"]}),
    # loose_step
    ("loose_step", "On BST2, which step is the bit where the greased plug goes into the bore?", {"all": ["Insert plug"]}),
    ("loose_step", "flask clamp - which op is the one where the pads get stuck into the jaws?", {"all": ["Glue jaw pads"]}),
    ("loose_step", "What tool do I use on TBA8 when pushing the clamp over the barb?", {"all": ["clamp pliers"]}),
    ("loose_step", "RGS3: in the step where you hang the weight on the ring, what tool is used?", {"all": ["test weight"]}),
    ("loose_step", "How long is the step on the stopcock where the drip tip gets screwed on?", {"pattern": r"\b40\b"}),
    ("loose_step", "On the support ring, which parts go in when the boss clamp is bolted on?", {"ids": ["p5389", "p5381"]}),
    # part_ref
    ("part_ref", "what is p5375 for?", {"all": ["drip tip"]}),
    ("part_ref", "How many of p5378 does a flask clamp need?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which step uses p5385?", {"all": ["Mount cap nut"]}),
    ("part_ref", "p5376 - what part is that and where does it go?", {"all": ["rubber lining"]}),
    ("part_ref", "what's part p5370", {"all": ["stopcock barrel"]}),
    # refuse
    ("refuse", "How long does the tubing adapter take to assemble?", {"refuse": True}),
    ("refuse", "What torque should the retaining nut on the stopcock be tightened to?", {"refuse": True}),
    ("refuse", "What's the part number of the grease used on the stopcock plug?", {"refuse": True}),
    ("refuse", "Which glue goes into the glue dispenser for the flask clamp?", {"refuse": True}),
    ("refuse", "Who supplies the hose barbs for TBA8?", {"refuse": True}),
    ("refuse", "What test pressure does the BST2 leak test use?", {"refuse": True}),
    ("refuse", "What material is the RGS3 support ring cast from?", {"refuse": True}),
    ("refuse", "Which shift builds the flask clamps?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
