"""Write questions.jsonl of the blind262 held-out set (run from this folder)."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids):
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


MGR = ["p5260", "p5261", "p5262", "p5263", "p5264", "p5265", "p5266"]
LCA = ["p5265", "p5270", "p5271", "p5272", "p5273", "p5274", "p5275"]
CSH = ["p5262", "p5267", "p5268", "p5276", "p5277", "p5278", "p5279"]

Q = [
    # first_last
    ("first_last", "What's the first thing done on MGR26?", {"all": ["Mount roller bracket"]}),
    ("first_last", "Which operation wraps up the lift chain anchor LCA62?", {"all": ["Lubricate chain"]}),
    ("first_last", "On CSH26, what do we start with?", {"all": ["Clamp sheave bracket"]}),
    ("first_last", "last step on the chain sheave head CSH26?", {"all": ["Rotation check"]}),
    ("first_last", "What is the final operation before an MGR26 roller set leaves the station?", {"all": ["Spin check"]}),
    ("first_last", "LCA62 - which op is first on the routing sheet?", {"all": ["Clamp anchor block"]}),
    # product_tools
    ("product_tools", "List every tool I need to build MGR26.",
     {"all": ["mast fixture", "roller press", "feeler gauge", "torque wrench", "grease gun", "dial indicator"]}),
    ("product_tools", "Which tools go into assembling LCA62?",
     {"all": ["anchor fixture", "chain anchor wrench", "pin press", "cotter pin pliers", "torque wrench",
              "chain tension gauge", "chain oiler"]}),
    ("product_tools", "What tooling does the CSH26 sheave head need at the station?",
     {"all": ["mast fixture", "roller press", "pin press", "snap ring pliers", "torque wrench", "grease gun",
              "dial indicator"]}),
    ("product_tools", "We're setting up a new cell for lift chain anchors. Which tools have to be on the rack?",
     {"all": ["anchor fixture", "chain anchor wrench", "pin press", "cotter pin pliers", "torque wrench",
              "chain tension gauge", "chain oiler"]}),
    ("product_tools", "what tools does the mast guide roller set call for",
     {"all": ["mast fixture", "roller press", "feeler gauge", "torque wrench", "grease gun", "dial indicator"]}),
    # product_parts
    ("product_parts", "Which parts go into MGR26?", {"ids": MGR}),
    ("product_parts", "Give me the parts list for the lift chain anchor LCA62.", {"ids": LCA}),
    ("product_parts", "What part numbers do I have to kit for one CSH26?", {"ids": CSH}),
    ("product_parts", "Stores wants the full list of parts with numbers for the mast guide roller set.", {"ids": MGR}),
    # before_after
    ("before_after", "On MGR26, which steps feed directly into mounting the roller on the stud?",
     {"all": ["Press roller bearing", "Fit shim pack"], "none": ["Tighten retaining bolts", "Grease roller", "Spin check"]}),
    ("before_after", "Everything that has to be done before the spin check on MGR26?",
     {"all": ["Mount roller bracket", "Press roller bearing", "Fit shim pack", "Mount roller on stud",
              "Tighten retaining bolts", "Grease roller"]}),
    ("before_after", "What comes right after the cotter pins are fitted on LCA62?",
     {"all": ["Bolt anchor to crosshead"], "none": ["Clamp anchor block", "Insert chain pin"]}),
    ("before_after", "LCA62: what needs to be done immediately before we can bolt the anchor to the crosshead?",
     {"all": ["Thread anchor bolt", "Fit cotter pins"], "none": ["Adjust chain tension", "Lubricate chain"]}),
    ("before_after", "Once the anchor block is clamped on LCA62, which operations can go next?",
     {"all": ["Thread anchor bolt", "Insert chain pin"], "none": ["Adjust chain tension", "Lubricate chain"]}),
    ("before_after", "CSH26: which step follows fitting the snap rings?",
     {"all": ["Mount chain guard"], "none": ["Clamp sheave bracket", "Press sheave bearing"]}),
    ("before_after", "The chain guard on a sheave head CSH26 came off crooked. Which operations must already be done before the guard goes on?",
     {"all": ["Clamp sheave bracket", "Press sheave bearing", "Insert sheave axle", "Fit snap rings"],
      "none": ["Grease sheave", "Rotation check"]}),
    # times
    ("times", "How long does step 2 of MGR26 take?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "What's the total assembly time for one MGR26?", {"pattern": r"\b350\b"}),
    ("times", "Time allowed for adjusting the chain tension on LCA62?", {"pattern": r"\b70\b"}),
    ("times", "How long does an LCA62 take end to end?", {"pattern": r"\b285\b"}),
    ("times", "How much time is planned for the spin check on the mast guide roller set?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "op 30 on the lift chain anchor, how many seconds?", {"pattern": r"\b60\b"}),
    ("times", "How long do we give the grease roller step on MGR26?", {"pattern": r"\b30\b"}),
    # counts
    ("counts", "How many steps are in the MGR26 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does LCA62 use?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different part numbers make up a CSH26?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Count the tools for MGR26 for me.", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many steps of MGR26 use the roller press?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "how many operations are there on the chain sheave head", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Which products use the torque wrench?", {"pattern": prods("mgr26", "lca62", "csh26")}),
    ("products_using", "Which products need part p5262?", {"pattern": prods("mgr26", "csh26"), "none": ["LCA62"]}),
    ("products_using", "Which assemblies call for the pin press?", {"pattern": prods("lca62", "csh26"), "none": ["MGR26"]}),
    ("products_using", "Where are the M10 hex bolts p5265 used?", {"pattern": prods("mgr26", "lca62"), "none": ["CSH26"]}),
    ("products_using", "Our grease gun broke this morning. Which products can't be finished until it's replaced?",
     {"pattern": prods("mgr26", "csh26"), "none": ["LCA62"]}),
    ("products_using", "What products is the dial indicator used on?", {"pattern": prods("mgr26", "csh26"), "none": ["LCA62"]}),
    # loose_step
    ("loose_step", "On MGR26, what tool is used where the bearing gets pressed into the roller?", {"all": ["roller press"]}),
    ("loose_step", "For LCA62, what tool do we use when the pin goes through the chain end?", {"all": ["pin press"]}),
    ("loose_step", "In the sheave head build, what part goes in when the snap rings are put on?", {"ids": ["p5279"]}),
    ("loose_step", "LCA62: the step where the chain gets oiled, which tool is that?", {"all": ["chain oiler"]}),
    ("loose_step", "Which MGR26 operation is the one where the shims are laid on the bracket?", {"all": ["Fit shim pack"]}),
    ("loose_step", "CSH26, the step where the guard goes over the sheave: which parts?", {"ids": ["p5267", "p5268"]}),
    # part_ref
    ("part_ref", "What is p5274 used for?", {"all": ["cotter pin"]}),
    ("part_ref", "How many of p5268 go into one CSH26?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "what is part p5263 and how many does an MGR26 take?", {"all": ["shim"], "pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "Which step installs p5278?", {"all": ["Insert sheave axle"]}),
    ("part_ref", "p5271 - what is it?", {"all": ["anchor bolt"]}),
    # refuse
    ("refuse", "What torque do the retaining bolts on MGR26 get tightened to?", {"refuse": True}),
    ("refuse", "Which grease grade goes into the MGR26 load roller?", {"refuse": True}),
    ("refuse", "What's the pitch of the leaf chain on LCA62?", {"refuse": True}),
    ("refuse", "Who supplies the chain sheave for CSH26?", {"refuse": True}),
    ("refuse", "How long does greasing the sheave take on CSH26?", {"refuse": True}),
    ("refuse", "What's the total assembly time of a chain sheave head CSH26?", {"refuse": True}),
    ("refuse", "What is the maximum axial play allowed in the MGR26 spin check?", {"refuse": True}),
    ("refuse", "How much does a finished lift chain anchor weigh?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
