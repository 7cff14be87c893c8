"""Write questions.jsonl of the blind712 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*want, other=()):
    """A pattern naming every product in `want` as a whole word; `other` go to `none` by the caller."""
    return "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in want)


ALL = ["QRP61", "QRL45", "PHC83", "PHT27"]


def using(question, *want):
    return {"category": "products_using", "question": question,
            "expect": {"pattern": prods(*want), "none": [p for p in ALL if p not in want]}}


Q = []


def q(cat, question, **expect):
    Q.append({"category": cat, "question": question, "expect": expect})


# first_last (6)
q("first_last", "qrp61 what is first thing to do?", all=["Fix plate body"])
q("first_last", "which operation is the end of QRP61 assembly", all=["Slide fit check"])
q("first_last", "For the long lens rail plate, with what we begin?", all=["Clamp rail body"])
q("first_last", "last step on qrl45 pls", all=["Final inspection"])
q("first_last", "pan handle clamp PHC83 start with which op?", all=["Load clamp housing"])
q("first_last", "What we do at the very end for pht27?", all=["Extension test"])

# product_tools (5)
q("product_tools", "Which tools I need for QRP61?",
  all=["plate fixture", "pad roller", "arbor press", "circlip pliers", "label applicator", "test clamp gauge"])
q("product_tools", "give me all tool for qrl45 rail plate",
  all=["plate fixture", "pad roller", "hex key set", "torque driver", "test clamp gauge"])
q("product_tools", "what tools are used in the PHC83 routing",
  all=["housing nest", "arbor press", "grease dispenser", "torque wrench", "sleeve mandrel", "hex key set",
       "torque test rig"])
q("product_tools", "telescopic pan handle, which equipments must be on the bench?",
  all=["tube vise", "arbor press", "circlip pliers", "grip air gun", "rubber mallet", "pull gauge"])
q("product_tools", "tools list for the pan handle clamp please",
  all=["housing nest", "arbor press", "grease dispenser", "torque wrench", "sleeve mandrel", "hex key set",
       "torque test rig"])

# product_parts (4)
q("product_parts", "which parts go into QRP61?", ids=["p17220", "p17221", "p17222", "p17223", "p17224", "p17225"])
q("product_parts", "part numbers for the pan handle clamp phc83, all of them",
  ids=["p17226", "p17227", "p17228", "p17229", "p17230", "p17231"])
q("product_parts", "What parts I must pick for one PHT27?",
  ids=["p17235", "p17236", "p17237", "p17224", "p17238", "p17239"])
q("product_parts", "qrl45 bill of material?", ids=["p17232", "p17233", "p17234", "p17231"])

# before_after (7)
q("before_after", "On QRP61, what must be done just before the D-ring screw is fitted?",
  all=["Press cork pad"], none=["Insert safety pins", "Apply scale label", "Slide fit check"])
q("before_after", "qrp61: everything that has to be finish before the slide fit check?",
  all=["Fix plate body", "Press cork pad", "Insert safety pins", "Fit D-ring screw", "Apply scale label"])
q("before_after", "which step comes direct after insert safety pins in qrp61",
  all=["Apply scale label"], none=["Press cork pad", "Fit D-ring screw"])
q("before_after", "PHC83 fit handle sleeve, what ops need to be done before it directly?",
  all=["Press rosette gear", "Screw in clamp bolt"], none=["Mount end knob", "Clamping torque test"])
q("before_after", "for phc83, what all must be ready before we screw in the clamp bolt?",
  all=["Grease bolt thread", "Load clamp housing"], none=["Press rosette gear", "Fit handle sleeve", "Mount end knob"])
q("before_after", "pht27 lock lever pivot - which steps are before it?",
  all=["Insert inner tube", "Press lever clamp ring"], none=["Fit foam grip", "Attach end cap", "Extension test"])
q("before_after", "QRL45 after the rubber strips are in, what is next?",
  all=["Insert mounting screws"], none=["Clamp rail body", "Final inspection"])

# times (7)
q("times", "how long take step 4 of QRP61?", pattern=r"\b90\b|\b1[.,]5 ?min")
q("times", "total time for build one qrp61", pattern=r"\b330\b|\b5[.,]5 ?min")
q("times", "QRP61 step 5 is how many seconds?", pattern=r"\b25\b")
q("times", "time of apply rubber strips on qrl45?", pattern=r"\b60\b|\b1 ?min")
q("times", "How much time all steps of QRL45 together", pattern=r"\b295\b")
q("times", "phc83 mount end knob duration", pattern=r"\b45\b")
q("times", "whole PHC83 clamp, how long in sum?", pattern=r"\b245\b")

# counts (6)
q("counts", "how many steps QRP61 has?", pattern=r"\b6\b|\bsix\b")
q("counts", "Number of operations in qrl45", pattern=r"\b5\b|\bfive\b")
q("counts", "PHT27 have how many steps in total?", pattern=r"\b7\b|\bseven\b")
q("counts", "how many different tools for phc83", pattern=r"\b7\b|\bseven\b")
q("counts", "count of tools on the qrp61 plate?", pattern=r"\b6\b|\bsix\b")
q("counts", "how many different part numbers has QRL45?", pattern=r"\b4\b|\bfour\b")

# products_using (6)
Q.append(using("which products need the arbor press?", "QRP61", "PHC83", "PHT27"))
Q.append(using("hex key set is used for what products", "PHC83", "QRL45"))
Q.append(using("where is p17224 used, which product?", "QRP61", "PHT27"))
Q.append(using("p17231 goes in which products?", "PHC83", "QRL45"))
Q.append(using("what products we need the pad roller for", "QRP61", "QRL45"))
Q.append(using("circlip pliers - in which product assembly?", "QRP61", "PHT27"))

# loose_step (6)
q("loose_step", "qrp61, in the part where the cork go on top, which tool I use?", all=["pad roller"])
q("loose_step", "PHC83 the step where we put grease on the bolt, how long is it?", pattern=r"\b20\b")
q("loose_step", "on the telescopic handle, when the foam grip is blown on, what tool?", all=["grip air gun"])
q("loose_step", "qrl45: the one where the screws at both rail ends go in as stop, whats the operation name?",
  all=["Fit end stops"])
q("loose_step", "pht27 tapping the cap into the tube end, with which tool?", all=["rubber mallet"])
q("loose_step", "qrp61 the part when the pins get pressed in the dovetail ends, how long?", pattern=r"\b30\b")

# part_ref (5)
q("part_ref", "what is p17222?", all=["safety stop pin"])
q("part_ref", "how many p17231 go in one PHC83?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "p17237 is mounted in which step?", all=["Press lever clamp ring"])
q("part_ref", "part p17228 what it is?", all=["clamp bolt"])
q("part_ref", "For QRL45 how much of p17233 I need", pattern=r"\b2\b|\btwo\b")

# refuse (8): nothing in the documents answers these
q("refuse", "how long the extension test on PHT27 takes?", refuse=True)
q("refuse", "total assembly time of the telescopic pan handle?", refuse=True)
q("refuse", "how many QRL45 we must build in one shift?", refuse=True)
q("refuse", "which colour is the cork pad of QRP61?", refuse=True)
q("refuse", "who is the supplier for the rubber strips of qrl45", refuse=True)
q("refuse", "what kind of grease we use for the bolt thread in PHC83?", refuse=True)
q("refuse", "how heavy is one finished QRP61 plate?", refuse=True)
q("refuse", "how much does the end knob cost?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for row in Q:
            f.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
