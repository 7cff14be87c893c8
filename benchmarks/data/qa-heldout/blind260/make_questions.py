"""Write questions.jsonl of the blind260 held-out set (run from this folder)."""

import json
from pathlib import Path

TJH8_TOOLS = ["vise fixture", "assembly press", "O-ring pick", "torque wrench", "bayonet key", "leak test bench"]
BFS5_TOOLS = ["hinge fixture", "assembly press", "spring hook", "soft-face mallet", "torque wrench",
              "open-end spanner", "grease gun", "spring scale"]
PGM6_TOOLS = ["vise fixture", "open-end spanner", "torque wrench", "hex key", "leak test bench", "label roller"]
TJH8_PARTS = ["p4980", "p4981", "p4982", "p4983", "p4984", "p4985", "p4986"]
BFS5_PARTS = ["p4987", "p4988", "p4989", "p4990", "p4991", "p4992", "p4993"]
PGM6_PARTS = ["p4994", "p4995", "p4996", "p4997", "p4990", "p4998", "p4984", "p4999"]

Q = [
    # first_last
    ("first_last", "When I start on a triple nozzle holder TJH8, what's the very first job?", {"all": ["Mount holder body"]}),
    ("first_last", "Last thing done on the TJH8 before it leaves the bench?", {"all": ["Leak test"]}),
    ("first_last", "What do we open with on the boom fold hinge BFS5?", {"all": ["Clamp hinge bracket"]}),
    ("first_last", "On BFS5, which step wraps the whole job up?", {"all": ["Fold check"]}),
    ("first_last", "first operation for the pressure gauge manifold PGM6", {"all": ["Clamp manifold block"]}),
    ("first_last", "I've got a PGM6 manifold almost done. What is the final step of its process?", {"all": ["Apply rating label"]}),
    # product_tools
    ("product_tools", "What tools do I need at the bench to build a TJH8 from start to finish?", {"all": TJH8_TOOLS}),
    ("product_tools", "List every tool that gets used on the boom fold hinge.", {"all": BFS5_TOOLS}),
    ("product_tools", "Which tools does PGM6 call for?", {"all": PGM6_TOOLS}),
    ("product_tools", "I'm setting up a station for the triple nozzle holders tomorrow, so what tools and fixtures should be laid out?", {"all": TJH8_TOOLS}),
    ("product_tools", "tool list for the boom pressure gauge manifold please", {"all": PGM6_TOOLS}),
    # product_parts
    ("product_parts", "Which parts go into a TJH8? Part numbers please.", {"ids": TJH8_PARTS}),
    ("product_parts", "What parts do I have to pick from stores to build one boom fold hinge BFS5?", {"ids": BFS5_PARTS}),
    ("product_parts", "Give me the full parts list for PGM6.", {"ids": PGM6_PARTS}),
    ("product_parts", "what parts make up the triple nozzle holder", {"ids": TJH8_PARTS}),
    # before_after
    ("before_after", "On the TJH8, what needs to be done right before the pipe clamp goes on?",
     {"all": ["Screw check cap", "Fit bayonet caps"], "none": ["Leak test"]}),
    ("before_after", "Once the O-rings are in on the TJH8, which step comes straight after?",
     {"all": ["Fit bayonet caps"], "none": ["Screw check cap", "Fit diaphragm check"]}),
    ("before_after", "Before I can do the leak test on a TJH8, what all has to be finished?",
     {"all": ["Mount holder body", "Fit diaphragm check", "Insert O-rings", "Screw check cap", "Fit bayonet caps", "Mount pipe clamp"]}),
    ("before_after", "On BFS5, can I bolt the outer boom arm on before the breakaway spring is hooked in?", {"yes": False}),
    ("before_after", "What has to be done before the hinge pin gets driven in on the fold hinge?",
     {"all": ["Press in bushings"], "none": ["Hook breakaway spring", "Bolt outer boom arm"]}),
    ("before_after", "After the grease nipple is screwed in on BFS5, which steps are still left to do?",
     {"all": ["Grease hinge", "Fold check"], "none": ["Drive hinge pin", "Press in bushings"]}),
    ("before_after", "PGM6: once the inlet fitting is screwed into the rear port, what's the next step?",
     {"all": ["Bolt on boom bracket"], "none": ["Screw in pressure gauge"]}),
    # times
    ("times", "How long does mounting the pipe clamp take on TJH8?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "What's the total build time for one TJH8 if you add up all its steps?", {"pattern": r"\b405\b|6\.75\s*min|6\s*min\w*\s*45"}),
    ("times", "TJH8 step 3, how many seconds is that?", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "How long is the pressure test on the gauge manifold supposed to take?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "Adding everything up, how long does it take to assemble a PGM6?", {"pattern": r"\b325\b"}),
    ("times", "How much time is given for bolting the manifold onto the boom bracket?", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "The label job at the end of PGM6, how many seconds does it get?", {"pattern": r"\b15\b"}),
    # counts
    ("counts", "How many steps are there in the TJH8 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations does the boom fold hinge take from start to finish?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does BFS5 need?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different parts (part numbers) go into a PGM6?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Count of distinct tools for the triple nozzle holder?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many steps is the PGM6 process?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Which of our products use the torque wrench?", {"all": ["TJH8", "BFS5", "PGM6"]}),
    ("products_using", "We only have one leak test bench. Which products need it?", {"all": ["TJH8", "PGM6"], "none": ["BFS5"]}),
    ("products_using", "Which products are built with the vise fixture?", {"all": ["TJH8", "PGM6"], "none": ["BFS5"]}),
    ("products_using", "Which builds use part p4990?", {"all": ["BFS5", "PGM6"], "none": ["TJH8"]}),
    ("products_using", "The EPDM O-ring p4984 is running low, which products take it?", {"all": ["TJH8", "PGM6"], "none": ["BFS5"]}),
    ("products_using", "open-end spanner, which products is that used on?", {"all": ["BFS5", "PGM6"], "none": ["TJH8"]}),
    # loose_step
    ("loose_step", "On the TJH8, which step is the one where the caps get twisted a quarter turn to lock?", {"all": ["Fit bayonet caps"]}),
    ("loose_step", "Which BFS5 step is it where you pump grease in till it comes out at the bushings?", {"all": ["Grease hinge"]}),
    ("loose_step", "In PGM6, which step is the one with the PTFE tape on the thread?", {"all": ["Screw in pressure gauge"]}),
    ("loose_step", "Which step of the fold hinge is the one where you swing the arm in and out a few times?", {"all": ["Fold check"]}),
    ("loose_step", "On the nozzle holder, the step where the anti-drip diaphragm goes into the top bore: which step is that and what tool does it use?",
     {"all": ["Fit diaphragm check", "assembly press"]}),
    ("loose_step", "For the manifold, which step puts the O-ring on the plug at the bottom?", {"all": ["Fit drain plug"]}),
    # part_ref
    ("part_ref", "What is p4989 for?", {"all": ["breakaway spring"]}),
    ("part_ref", "How many of part p4983 go on one TJH8?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "How many p4990 bolts does a BFS5 take?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "p4995, what is it and which step fits it?", {"all": ["pressure gauge"], "pattern": r"step 2|Screw in pressure gauge"}),
    ("part_ref", "Which product and which step use p4986?", {"all": ["TJH8", "Mount pipe clamp"]}),
    # refuse
    ("refuse", "How long does greasing the BFS5 hinge take?", {"refuse": True}),
    ("refuse", "What torque do the M8 bolts on the fold hinge get tightened to?", {"refuse": True}),
    ("refuse", "What does the pressure gauge on the PGM6 cost us per piece?", {"refuse": True}),
    ("refuse", "What's the total assembly time for one boom fold hinge?", {"refuse": True}),
    ("refuse", "Who supplies the bayonet caps for the nozzle holder?", {"refuse": True}),
    ("refuse", "What test pressure is used on the boom fold hinge?", {"refuse": True}),
    ("refuse", "How many TJH8 holders are we supposed to build per shift?", {"refuse": True}),
    ("refuse", "What colour is the rating label on the PGM6?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(Path(__file__).resolve().parent / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
