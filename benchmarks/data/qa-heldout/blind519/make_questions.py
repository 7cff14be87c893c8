"""Write questions.jsonl of the blind519 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

SLD3_TOOLS = ["lid nest", "O-ring press", "lug inserter", "torque wrench", "snap fixture", "label applicator",
              "leak test rig"]
UNF7_TOOLS = ["union fixture", "O-ring press", "nut guide", "strap wrench", "pad printer", "leak test rig", "cap press"]
LKR5_TOOLS = ["lid nest", "O-ring press", "lock ring spanner", "torque wrench", "clip pliers", "pull gauge",
              "leak test rig"]
UTP4_TOOLS = ["soft-jaw vice", "tape dispenser", "O-ring pick", "strap wrench", "torque wrench", "leak test rig"]


def w(pid: str) -> str:
    return rf"\b{pid}\b"


Q = [
    # first_last (6)
    ("first_last", "What's the very first thing the operator does on an SLD3 lid?", {"all": ["Load lid blank"]}),
    ("first_last", "How does the UNF7 union routing end, what's the final op?", {"all": ["Fit dust caps"]}),
    ("first_last", "which operation starts LKR5 off", {"all": ["Load lid body"]}),
    ("first_last", "Last step on the UTP4 tailpiece?", {"all": ["Pressure test"]}),
    ("first_last", "For UNF7, what do we do first?", {"all": ["Load female tail"]}),
    ("first_last", "Where do SLD3 and LKR5 finish up? I need the closing operation of each.",
     {"all": ["Pressure test", "Leak test"]}),
    # product_tools (5)
    ("product_tools", "List every tool the SLD3 line needs.", {"all": SLD3_TOOLS}),
    ("product_tools", "What tooling do I have to stock at the station building UTP4?", {"all": UTP4_TOOLS}),
    ("product_tools", "Which tools does the solvent-weld union UNF7 call for?", {"all": UNF7_TOOLS}),
    ("product_tools", "give me the tool list for the lock-ring lid LKR5", {"all": LKR5_TOOLS}),
    ("product_tools", "Which tools do UNF7 and UTP4 have in common?", {"all": ["strap wrench", "leak test rig"]}),
    # product_parts (4)
    ("product_parts", "Which parts go into an SLD3?",
     {"ids": ["p14000", "p14001", "p14002", "p14003", "p14004", "p14005"]}),
    ("product_parts", "Bill of materials for UNF7 please, part numbers only is fine.",
     {"ids": ["p14006", "p14007", "p14008", "p14009", "p14011"]}),
    ("product_parts", "What part numbers does one LKR5 lid consume?",
     {"ids": ["p14012", "p14001", "p14013", "p14014", "p14015", "p14019"]}),
    ("product_parts", "parts list for the UTP4 union tailpiece?", {"ids": ["p14016", "p14017", "p14007", "p14018"]}),
    # before_after (7)
    ("before_after", "What has to be finished before the handle gets snapped on SLD3?",
     {"all": ["Press lid O-ring", "Insert lock lugs"], "none": ["Fit vent valve", "Apply warning label", "Pressure test"]}),
    ("before_after", "Once the vent valve is in on SLD3, which operation comes directly after it?",
     {"all": ["Apply warning label"], "none": ["Insert lock lugs", "Press lid O-ring", "Load lid blank"]}),
    ("before_after", "On UNF7, which ops does the leak test depend on, all the way back to the start?",
     {"all": ["Load female tail", "Seat union O-ring", "Slide nut on male tail", "Join tails", "Tighten union nut",
              "Print flow arrow"], "none": ["Fit dust caps"]}),
    ("before_after", "What does printing the flow arrow on UNF7 have to wait for?",
     {"all": ["Load female tail"],
      "none": ["Seat union O-ring", "Slide nut on male tail", "Join tails", "Tighten union nut", "Fit dust caps"]}),
    ("before_after", "LKR5: what's the next operation right after the lock ring is fitted?",
     {"all": ["Mount retaining clips"], "none": ["Load lid body", "Press lid O-ring", "Leak test"]}),
    ("before_after", "Before the retaining clips go on an LKR5, what's everything that has to be done already?",
     {"all": ["Load lid body", "Press lid O-ring", "Fit lock ring", "Insert gauge port plug"],
      "none": ["Check clip engagement", "Leak test"]}),
    ("before_after", "On UTP4, what comes next once the thread tape is wrapped?",
     {"all": ["Fit union O-ring"], "none": ["Load adapter body", "Pressure test"]}),
    # times (7)
    ("times", "How long is step 3 on SLD3?", {"pattern": r"\b60\b|\b1 ?min"}),
    ("times", "Total assembly time for one SLD3 lid?", {"pattern": r"\b335\b|\b5 ?min\w*,? (and )?35"}),
    ("times", "How much time does the leak test take on the UNF7?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "add up all the op times on UNF7 for me", {"pattern": r"\b230\b|\b3 ?min\w*,? (and )?50"}),
    ("times", "How long does it take to torque the nut down on a UTP4?", {"pattern": r"\b45\b"}),
    ("times", "Which takes longer to build, a UNF7 or a UTP4, and by how much?",
     {"all": ["260", "230"], "pattern": r"\b30\b"}),
    ("times", "Time for op 2 of UTP4?", {"pattern": r"\b30\b"}),
    # counts (6)
    ("counts", "How many operations are in the UNF7 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many steps do SLD3 and LKR5 each have?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many separate tools are used on UTP4?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many lock lugs go into one SLD3?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many different part numbers does LKR5 use?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Count of retaining clips needed per LKR5?", {"pattern": r"\b3\b|\bthree\b"}),
    # products_using (6)
    ("products_using", "Which products need the O-ring press?",
     {"pattern": rf"(?=[\s\S]*{w('SLD3')})(?=[\s\S]*{w('UNF7')})(?=[\s\S]*{w('LKR5')})", "none": ["UTP4"]}),
    ("products_using", "Where is the torque wrench used?",
     {"pattern": rf"(?=[\s\S]*{w('SLD3')})(?=[\s\S]*{w('LKR5')})(?=[\s\S]*{w('UTP4')})", "none": ["UNF7"]}),
    ("products_using", "Which of our products go through the leak test rig?",
     {"pattern": rf"(?=[\s\S]*{w('SLD3')})(?=[\s\S]*{w('UNF7')})(?=[\s\S]*{w('LKR5')})(?=[\s\S]*{w('UTP4')})"}),
    ("products_using", "What uses part p14001?",
     {"pattern": rf"(?=[\s\S]*{w('SLD3')})(?=[\s\S]*{w('LKR5')})", "none": ["UNF7", "UTP4"]}),
    ("products_using", "The union O-ring p14007, which products is it fitted in?",
     {"pattern": rf"(?=[\s\S]*{w('UNF7')})(?=[\s\S]*{w('UTP4')})", "none": ["SLD3", "LKR5"]}),
    ("products_using", "who needs a strap wrench?",
     {"pattern": rf"(?=[\s\S]*{w('UNF7')})(?=[\s\S]*{w('UTP4')})", "none": ["SLD3", "LKR5"]}),
    # loose_step (6)
    ("loose_step", "On SLD3, which step is the one where the little lugs get pushed into the rim?",
     {"all": ["Insert lock lugs"]}),
    ("loose_step", "In UNF7, what's the op where they mark which way the water flows?", {"all": ["Print flow arrow"]}),
    ("loose_step", "LKR5: which operation is it where somebody tugs on the clips to see they hold?",
     {"all": ["Check clip engagement"]}),
    ("loose_step", "On UTP4, the step with the PTFE tape, what's it called and what number is it?",
     {"all": ["Wrap thread tape"], "pattern": r"\b2\b"}),
    ("loose_step", "Which SLD3 step puts the sticker on top?", {"all": ["Apply warning label"]}),
    ("loose_step", "UNF7, which operation brings the two halves of the union face to face?", {"all": ["Join tails"]}),
    # part_ref (5)
    ("part_ref", "What is p14013 for?", {"all": ["lock ring"]}),
    ("part_ref", "How many of p14002 go into one lid?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "what's p14019", {"all": ["inspection tag"]}),
    ("part_ref", "How many p14011 per UNF7?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which step uses p14017, and on which product?", {"all": ["Wrap thread tape", "UTP4"]}),
    # refuse (8)
    ("refuse", "What torque is the vent valve on SLD3 tightened to?", {"refuse": True}),
    ("refuse", "How long does the LKR5 leak test take?", {"refuse": True}),
    ("refuse", "What test pressure does the UNF7 leak test run at?", {"refuse": True}),
    ("refuse", "Who supplies the clear polycarbonate lid for SLD3?", {"refuse": True}),
    ("refuse", "What's the unit cost of a UTP4 tailpiece?", {"refuse": True}),
    ("refuse", "How many LKR5 lids do we build per shift?", {"refuse": True}),
    ("refuse", "Which brand of silicone grease is specified for the LKR5 O-rings?", {"refuse": True}),
    ("refuse", "What's the first step for the SKW9 skimmer basket?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
