"""Write questions.jsonl of the blind422 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds
as stored). Facts used:
  FHJ42 scooter folding hinge (Markdown): 8 steps, 435 s; 1 -> 2 -> 3 and 1 -> 4, join 5 (3; 4), then 6, 7, 8.
  FLV26 scooter fold lever (CSV, ops 10-80): 8 steps, 267 s; 10 -> 20 -> 30 and 10 -> 40, join 50,
        50 -> 60 and 50 -> 70, join 80.
  HCL38 scooter handlebar clamp (docx): 7 steps, no times; 1 -> 2 -> 3 and 1 -> 4, join 5, then 6, 7.
  STQ61 two-bolt steerer clamp (prose): 7 steps in document order, 280 s.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

FHJ42_PARTS = ["p12380", "p12381", "p12382", "p12383", "p12384", "p12385", "p12386", "p12387", "p12388"]
FLV26_PARTS = ["p12384", "p12389", "p12390", "p12391", "p12392", "p12393", "p12394"]
HCL38_PARTS = ["p12384", "p12395", "p12396", "p12397"]
STQ61_PARTS = ["p12384", "p12387", "p12398", "p12399"]

FHJ42_TOOLS = ["hinge fixture", "arbor press", "grease gun", "spring pliers", "torque wrench", "hex key set",
               "fold cycle tester"]
FLV26_TOOLS = ["lever nest", "arbor press", "alignment mandrel", "spring pliers", "pin punch", "torque wrench",
               "grease gun", "lever force gauge"]
HCL38_TOOLS = ["bench vise", "hand reamer", "rubber mallet", "alignment pins", "hex key set", "torque wrench",
               "slip test rig"]
STQ61_TOOLS = ["collar fixture", "rubber mallet", "grease gun", "hex key set", "torque wrench", "paint marker"]

Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "What's the very first thing done when building the FHJ42 hinge?", all=["Clamp hinge block"])
q("first_last", "Which operation closes out the FLV26 routing?", all=["Function check"])
q("first_last", "On the HCL38 handlebar clamp, what do you start with?", all=["Mount clamp body"])
q("first_last", "last step on the steerer clamp stq61?", all=["Apply torque mark"])
q("first_last", "Where does assembly of the fold lever FLV26 begin?", all=["Load lever housing"])
q("first_last", "FHJ42: what is the final operation before the hinge leaves the cell?", all=["Fold cycle test"])

# product_tools (5)
q("product_tools", "Which tools do I need to stage at the station to build FHJ42?", all=FHJ42_TOOLS,
  none=["lever nest", "pin punch", "paint marker"])
q("product_tools", "List every tool the FLV26 fold lever calls for.", all=FLV26_TOOLS,
  none=["hex key set", "rubber mallet"])
q("product_tools", "what tooling does hcl38 use, start to finish", all=HCL38_TOOLS,
  none=["grease gun", "arbor press"])
q("product_tools", "For a time study on STQ61 I need the tool list. Which tools are involved?", all=STQ61_TOOLS,
  none=["arbor press", "spring pliers"])
q("product_tools", "Is a torque wrench needed anywhere on the HCL38 clamp?", yes=True)

# product_parts (4)
q("product_parts", "Give me the complete parts list for FHJ42, with part numbers.", ids=FHJ42_PARTS)
q("product_parts", "Which parts go into one FLV26?", ids=FLV26_PARTS)
q("product_parts", "What part numbers does the HCL38 handlebar clamp consume?", ids=HCL38_PARTS)
q("product_parts", "bill of materials for the STQ61 steerer clamp please", ids=STQ61_PARTS)

# before_after (7)
q("before_after", "What has to be finished before the hinge halves can be joined on FHJ42?",
  all=["Grease pivot bore", "Fit latch hook"], none=["Tighten pivot bolt", "Adjust latch play", "Fold cycle test"])
q("before_after", "On FHJ42, which step can't start until the pivot bore has been greased?",
  all=["Join hinge halves"], none=["Fit latch hook", "Press pivot bushings", "Clamp hinge block"])
q("before_after", "What is op 50 on FLV26 waiting for?",
  all=["Insert cam lever", "Fit safety catch"], none=["Fit clamp bolts", "Grease cam face", "Function check"])
q("before_after", "Before the FLV26 function check can run, which operations have to be complete?",
  all=["Fit clamp bolts", "Grease cam face"])
q("before_after", "Which HCL38 step can only go ahead once the shim sleeve is in?",
  all=["Insert clamp bolts"], none=["Position face plate", "Ream bar bore", "Mount clamp body"])
q("before_after", "On STQ61, what gets done immediately before the lock nuts go on?",
  all=["Thread clamp bolts"], none=["Tighten clamp bolts", "Apply torque mark"])
q("before_after", "Does the fold cycle test on FHJ42 depend, even indirectly, on the latch hook being fitted?",
  yes=True)

# times (7)
q("times", "How long does step 4 take on FHJ42?", pattern=r"\b60\b|\b1(\.0)? ?min")
q("times", "What's the total work content of the FLV26 fold lever?", pattern=r"\b267\b")
q("times", "STQ61 - what's the standard time for tightening the clamp bolts to torque?",
  pattern=r"\b90\b|\b1\.5 ?min")
q("times", "Total assembly time for one FHJ42 hinge, all steps added up?", pattern=r"\b435\b|\b7\.25 ?min")
q("times", "Add up ops 60 and 70 on FLV26 for me, in seconds.", pattern=r"\b65\b")
q("times", "threading the bolts plus fitting the lock nuts on STQ61, how many seconds is that together?",
  pattern=r"\b100\b")
q("times", "How long is the greasing job on FHJ42?", pattern=r"\b15\b")

# counts (6)
q("counts", "How many steps are in the FHJ42 routing?", pattern=r"\b(8|eight)\b")
q("counts", "How many operations does the HCL38 work instruction have?", pattern=r"\b(7|seven)\b")
q("counts", "How many different tools does FLV26 need?", pattern=r"\b(8|eight)\b")
q("counts", "How many distinct part numbers go into STQ61?", pattern=r"\b(4|four)\b")
q("counts", "Count of different tools on the STQ61 steerer clamp?", pattern=r"\b(6|six)\b")
q("counts", "How many separate part numbers appear on the FHJ42 routing?", pattern=r"\b(9|nine)\b")

# products_using (6)
q("products_using", "Which products use the torque wrench?", all=["FHJ42", "FLV26", "HCL38", "STQ61"])
q("products_using", "Apart from FHJ42, is the arbor press used on any other product? Which one?",
  all=["FLV26"], none=["HCL38", "STQ61"])
q("products_using", "Which assemblies need a grease gun?", all=["FHJ42", "FLV26", "STQ61"], none=["HCL38"])
q("products_using", "What products take the nylon lock nut?", all=["FHJ42", "STQ61"], none=["FLV26", "HCL38"])
q("products_using", "Which of our products are built with the M6 hex bolt?", all=["FHJ42", "FLV26", "HCL38", "STQ61"])
q("products_using", "where do we use a rubber mallet?", all=["HCL38", "STQ61"], none=["FHJ42", "FLV26"])

# loose_step (6)
q("loose_step", "On FHJ42, which step number is the one where the latch play gets set?",
  pattern=r"\b7\b|adjust latch play")
q("loose_step", "What tool do they use for knocking the wedge into the STQ61 collar?", all=["rubber mallet"])
q("loose_step", "On FLV26, which op is it where the pin gets driven through the lever?",
  pattern=r"drive lever pin|\b50\b")
q("loose_step", "HCL38: what do we size the bar bore with?", all=["hand reamer"])
q("loose_step", "For FHJ42, what parts go in at the step where the two halves get pinned together?",
  ids=["p12385", "p12386"])
q("loose_step", "On the STQ61 steerer clamp, how long does painting the witness line take?", pattern=r"\b25\b")

# part_ref (5)
q("part_ref", "What is p12393 for?", all=["catch spring"])
q("part_ref", "How many of part p12381 does one FHJ42 need?", pattern=r"\b(2|two)\b")
q("part_ref", "how many p12384 go into one HCL38?", pattern=r"\b(4|four)\b")
q("part_ref", "Which step of STQ61 uses p12399?", pattern=r"insert slotted wedge|\bstep 2\b")
q("part_ref", "What's part p12397?", all=["face plate"])

# refuse (8): the documents do not say
q("refuse", "How long does the slip test on HCL38 take?", refuse=True)
q("refuse", "To what torque is the pivot bolt on FHJ42 tightened?", refuse=True)
q("refuse", "Who supplies the cam lever for FLV26?", refuse=True)
q("refuse", "What's the total assembly time for the HCL38 handlebar clamp?", refuse=True)
q("refuse", "What does one lever housing for FLV26 cost?", refuse=True)
q("refuse", "Which workstation does the STQ61 grease step run on?", refuse=True)
q("refuse", "Which grease type is specified for the cam face on FLV26?", refuse=True)
q("refuse", "What happens in step 9 of FHJ42?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
