"""Write questions.jsonl of the blind543 held-out set (run from this folder; expectations follow docs/ and `kb show`).

Products: TDR5 treadmill drive roller (Markdown), RDR3 rear deck roller (PDF, op codes 10-80),
MBT4 motor belt tensioner (Word, no times), MMT2 motor mount tensioner (prose text, document order).
Times are checked in seconds as the store keeps them (and the minute form where the document gives minutes).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def every(*ids: str) -> str:
    """A pattern that needs every product ID, each as a whole word, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last (6)
    ("first_last", "TDR5 op 1 — what is it?", {"all": ["Clamp roller tube"]}),
    ("first_last", "last thing the cell does on the rear deck roller", {"all": ["Concentricity check"]}),
    ("first_last", "What does MBT4 finish with?", {"all": ["Belt tension check"]}),
    ("first_last", "opening operation on MMT2?", {"all": ["Place motor plate"]}),
    ("first_last", "final step TDR5", {"all": ["Laser mark serial"]}),
    ("first_last", "RDR3: which op kicks the routing off?", {"all": ["Clamp rear tube"]}),
    # product_tools (5)
    ("product_tools", "full tool list for TDR5, all stations",
     {"all": ["roller fixture", "hydraulic press", "bearing press", "circlip pliers", "torque wrench",
              "rubber mallet", "runout gauge", "laser marker"]}),
    ("product_tools", "What tools do I have to stage at the cell for RDR3?",
     {"all": ["roller fixture", "axle guide", "bearing press", "circlip pliers", "cap press", "ratchet wrench",
              "dial indicator"]}),
    ("product_tools", "which tools does the motor belt tensioner need, every one of them",
     {"all": ["tensioner fixture", "arbor press", "spring hook", "winding lever", "torque wrench", "hex key",
              "pin puller", "belt tension meter"]}),
    ("product_tools", "MMT2 tooling?",
     {"all": ["plate locator", "hex key", "T-handle wrench", "spring hook", "torque wrench", "belt tension meter"]}),
    ("product_tools", "any hex key needed anywhere on TDR5?", {"yes": False}),
    # product_parts (4)
    ("product_parts", "bill of parts for TDR5",
     {"ids": ["p14400", "p14401", "p14402", "p14403", "p14404", "p14405", "p14406"]}),
    ("product_parts", "Which part numbers get fed into the rear deck roller?",
     {"ids": ["p14407", "p14409", "p14402", "p14403", "p14406", "p14408"]}),
    ("product_parts", "MBT4 parts, all of them",
     {"ids": ["p14410", "p14411", "p14412", "p14413", "p14414", "p14415", "p14416"]}),
    ("product_parts", "what do I need on the feeders to build an MMT2?",
     {"ids": ["p14417", "p14416", "p14419", "p14418", "p14405"]}),
    # before_after (7)
    ("before_after", "Before the end caps go on TDR5, which ops have to be complete?",
     {"all": ["Clamp roller tube", "Press drive shaft", "Press bearings", "Fit retaining rings", "Mount drive pulley"],
      "none": ["Runout check", "Laser mark serial"]}),
    ("before_after", "TDR5 step 6 waits directly on which steps?",
     {"all": ["Fit retaining rings", "Mount drive pulley"], "none": ["Press drive shaft", "Runout check"]}),
    ("before_after", "RDR3, what comes right after op 20?",
     {"all": ["Press left bearing", "Press right bearing"], "none": ["Fit retaining rings", "Press end caps"]}),
    ("before_after", "op 50 on RDR3 — everything that has to be done before it, all the way back",
     {"all": ["Clamp rear tube", "Insert axle", "Press left bearing", "Press right bearing"],
      "none": ["Press end caps", "Thread tensioning bolts"]}),
    ("before_after", "MBT4: what must be finished before the idler pulley gets bolted on?",
     {"all": ["Clamp base plate", "Press pivot bushing", "Fit torsion spring", "Fit tensioner arm"],
      "none": ["Fasten mounting screws", "Release tensioner arm"]}),
    ("before_after", "what does step 7 of MBT4 wait for",
     {"all": ["Mount idler pulley", "Fasten mounting screws"], "none": ["Fit tensioner arm", "Belt tension check"]}),
    ("before_after", "MMT2 - after the tension spring is hooked, what's the next op?",
     {"all": ["Lock rod collar"], "none": ["Set belt tension"]}),
    # times (7), seconds as stored
    ("times", "cycle time of step 2 on TDR5?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "How long is the runout check on the drive roller?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "TDR5 total assembly time", {"pattern": r"\b395\b"}),
    ("times", "time for op 70 on RDR3", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "RDR3 all ops summed, how many seconds?", {"pattern": r"\b420\b"}),
    ("times", "MMT2: how long does hooking the spring take", {"pattern": r"\b20\b"}),
    ("times", "whole MMT2 takes how long?", {"pattern": r"\b240\b|\b4\s*min"}),
    # counts (6)
    ("counts", "how many steps in TDR5", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Number of ops on MMT2?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does RDR3 use?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "count of distinct part numbers in MBT4", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many socket head screws go into MBT4", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "total ball bearings pressed into one rear deck roller?", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using (6)
    ("products_using", "which products use the torque wrench?",
     {"pattern": every("TDR5", "MBT4", "MMT2"), "none": ["RDR3"]}),
    ("products_using", "bearing press — what products is it used on",
     {"pattern": every("TDR5", "RDR3"), "none": ["MBT4", "MMT2"]}),
    ("products_using", "Where does p14416 get used?",
     {"pattern": every("MBT4", "MMT2"), "none": ["TDR5", "RDR3"]}),
    ("products_using", "which builds need the spring hook",
     {"pattern": every("MBT4", "MMT2"), "none": ["TDR5", "RDR3"]}),
    ("products_using", "p14405 shows up in which products?",
     {"pattern": every("TDR5", "MMT2"), "none": ["RDR3", "MBT4"]}),
    ("products_using", "What products have retaining rings in them?",
     {"pattern": every("TDR5", "RDR3"), "none": ["MBT4", "MMT2"]}),
    # loose_step (6)
    ("loose_step", "TDR5, the bit where the shaft gets pushed through the tube — which tool?",
     {"all": ["hydraulic press"]}),
    ("loose_step", "On RDR3, which op number screws the tensioning bolts into the axle?",
     {"pattern": r"\b70\b|\bstep 7\b"}),
    ("loose_step", "MBT4: pulling the transport pin out, what do I grip it with?", {"all": ["pin puller"]}),
    ("loose_step", "MMT2 which step is the one where the plate gets screwed loosely to the rails",
     {"all": ["Fasten slide screws"]}),
    ("loose_step", "part going in when the arm is wound against the spring on MBT4?", {"ids": ["p14412"]}),
    ("loose_step", "tool for pushing the caps into the tube ends on the rear roller", {"all": ["cap press"]}),
    # part_ref (5)
    ("part_ref", "what is p14404 for?", {"all": ["drive pulley"], "pattern": r"\bTDR5\b"}),
    ("part_ref", "how many p14406 does one RDR3 take", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p14419 — which step puts it in?", {"all": ["Insert tension rod"]}),
    ("part_ref", "qty of p14405 on TDR5", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "What's p14415?", {"all": ["shoulder bolt"]}),
    # refuse (8): nothing in the documents answers these
    ("refuse", "torque spec for the set screws on the drive pulley of TDR5?", {"refuse": True}),
    ("refuse", "how many seconds does the belt tension check on MBT4 take", {"refuse": True}),
    ("refuse", "what press force for the drive shaft on TDR5", {"refuse": True}),
    ("refuse", "Who supplies the ball bearings for the deck rollers?", {"refuse": True}),
    ("refuse", "which grease goes on the pivot bushing of MBT4?", {"refuse": True}),
    ("refuse", "target belt tension in newtons for MBT4?", {"refuse": True}),
    ("refuse", "robot program number for op 30 on RDR3", {"refuse": True}),
    ("refuse", "weight of the rear roller tube in RDR3?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, question, expect in Q:
            f.write(json.dumps({"category": cat, "question": question, "expect": expect}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
