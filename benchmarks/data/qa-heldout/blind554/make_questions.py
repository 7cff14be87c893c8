"""Write questions.jsonl of the blind554 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids):
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


DNB5_TOOLS = ["body fixture", "arbor press", "diaphragm tweezers", "O-ring pick", "torque driver", "clip press",
              "leak test bench"]
SBK3_TOOLS = ["clamp fixture", "bolt loading jig", "liner roller", "nut runner", "torque wrench", "torque driver",
              "marking stamp"]
BNC8_TOOLS = ["body fixture", "arbor press", "O-ring pick", "strainer setter", "tip alignment gauge", "cap wrench",
              "leak test bench"]
BHK4_TOOLS = ["clamp fixture", "liner roller", "bolt loading jig", "torque wrench", "go/no-go gauge"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done on DNB5?", {"all": ["Clamp nozzle body"]}),
    ("first_last", "Which operation closes out the DNB5 routing?", {"all": ["Leak test"]}),
    ("first_last", "On the square-tube boom clamp, where does the job start?", {"all": ["Place lower half"]}),
    ("first_last", "last op on SBK3?", {"all": ["Stamp batch number"]}),
    ("first_last", "bnc8 - what is the opening step of the instruction?", {"all": ["Clamp body"]}),
    ("first_last", "How does the boom hanger clamp finish up, what's the final operation?", {"all": ["Inspect clamp"]}),
    # product_tools
    ("product_tools", "I need to lay out tooling for the check nozzle body - which tools does it call for?",
     {"all": DNB5_TOOLS}),
    ("product_tools", "Which tools does the SBK3 routing sheet use?", {"all": SBK3_TOOLS}),
    ("product_tools", "tools needed to build the bayonet nozzle body", {"all": BNC8_TOOLS}),
    ("product_tools", "What equipment has to be at the stations for BHK4?", {"all": BHK4_TOOLS}),
    ("product_tools", "Is a torque wrench needed anywhere on DNB5?", {"yes": False}),
    # product_parts
    ("product_parts", "Which part numbers go into a DNB5?",
     {"ids": ["p14580", "p14581", "p14582", "p14583", "p14584", "p14585", "p14586"]}),
    ("product_parts", "Give me the parts list for SBK3.",
     {"ids": ["p14587", "p14588", "p14589", "p14590", "p14591", "p14592", "p14593"]}),
    ("product_parts", "What parts get used up building one bayonet nozzle body?",
     {"ids": ["p14594", "p14581", "p14583", "p14595", "p14596", "p14597"]}),
    ("product_parts", "parts for the hanger clamp BHK4 please",
     {"ids": ["p14598", "p14589", "p14588", "p14599", "p14591"]}),
    # before_after
    ("before_after", "What has to be done immediately before the boom clip is mounted on DNB5?",
     {"all": ["Fit O-rings", "Screw diaphragm cap"], "none": ["Leak test"]}),
    ("before_after", "Does fitting the O-rings on DNB5 have to wait until the diaphragm is in?", {"yes": False}),
    ("before_after", "Which operations come straight after op 40 on SBK3?",
     {"all": ["Run on lock nuts", "Attach nozzle bracket"],
      "none": ["Torque lock nuts", "Stamp batch number", "Place lower half"]}),
    ("before_after", "Everything that has to be finished before the nozzle bracket can be attached on SBK3?",
     {"all": ["Join clamp halves", "Insert carriage bolts", "Fit rubber liner", "Place lower half"],
      "none": ["Run on lock nuts", "Torque lock nuts", "Stamp batch number"]}),
    ("before_after", "On BNC8, which step follows directly once the strainer is in?",
     {"all": ["Insert nozzle tip"], "none": ["Lock bayonet cap", "Leak test"]}),
    ("before_after", "Going all the way back, which steps must be complete before the bayonet cap gets locked on BNC8?",
     {"all": ["Clamp body", "Press check valve seat", "Fit O-ring", "Insert strainer", "Insert nozzle tip"],
      "none": ["Leak test"]}),
    ("before_after", "What's the next operation on BHK4 after the rubber liner is fitted?",
     {"all": ["Insert carriage bolts"], "none": ["Position hanger bracket", "Inspect clamp"]}),
    # times
    ("times", "How many seconds is step 4 of DNB5?", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "What's the total assembly time for one DNB5?", {"pattern": r"\b340\b|\b5:40\b|5 ?min\w*,? (and )?40"}),
    ("times", "How long is the leak test on the check nozzle body?", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "SBK3 op 70, how long?", {"pattern": r"\b55\b"}),
    ("times", "If I add up the whole SBK3 routing, how much time is that?",
     {"pattern": r"\b280\b|\b4:40\b|4 ?min\w*,? (and )?40"}),
    ("times", "how long does tightening the nuts take on the hanger clamp BHK4", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "On BHK4, what do the liner fitting and the bolt insertion come to together?", {"pattern": r"\b70\b"}),
    # counts
    ("counts", "How many steps does DNB5 have?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Number of operations on the boom hanger clamp?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does SBK3 need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct part numbers are in BNC8?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "count of tools for BHK4", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many operations are on the SBK3 routing sheet?", {"pattern": r"\b8\b|\beight\b"}),
    # products_using
    ("products_using", "Which products use the arbor press?",
     {"pattern": both("DNB5", "BNC8"), "none": ["SBK3", "BHK4"]}),
    ("products_using", "Where is the torque wrench used - which products?",
     {"pattern": both("SBK3", "BHK4"), "none": ["DNB5", "BNC8"]}),
    ("products_using", "Which of our products need the torque driver?",
     {"pattern": both("DNB5", "SBK3"), "none": ["BNC8", "BHK4"]}),
    ("products_using", "Which products take the EPDM O-ring p14583?",
     {"pattern": both("DNB5", "BNC8"), "none": ["SBK3", "BHK4"]}),
    ("products_using", "What products is rubber liner p14589 built into?",
     {"pattern": both("SBK3", "BHK4"), "none": ["DNB5", "BNC8"]}),
    ("products_using", "which products need a nut runner?",
     {"pattern": both("SBK3"), "none": ["DNB5", "BNC8", "BHK4"]}),
    # loose_step
    ("loose_step", "In DNB5, which step is the one where the rubber rings get rolled into the grooves?",
     {"all": ["Fit O-rings"]}),
    ("loose_step", "What tool do we use on SBK3 for the bit where the batch gets marked?", {"all": ["marking stamp"]}),
    ("loose_step", "BNC8: what's the step called where the fan tip is lined up with the boom?",
     {"all": ["Insert nozzle tip"]}),
    ("loose_step", "On the hanger clamp, how long does putting the hose saddle on take?", {"pattern": r"\b25\b"}),
    ("loose_step", "For DNB5, which part goes in when the clip is snapped over the housing?", {"ids": ["p14586"]}),
    ("loose_step", "SBK3 - which tool is used when the two halves of the clamp are brought together?",
     {"all": ["clamp fixture"]}),
    # part_ref
    ("part_ref", "What is p14582 for?", {"all": ["diaphragm"]}),
    ("part_ref", "How many of p14588 go into one SBK3?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "how many p14591 does a BHK4 take", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p14597 - what is it?", {"all": ["bayonet cap"]}),
    ("part_ref", "Which step of SBK3 uses p14590?", {"all": ["Fit rubber liner"]}),
    # refuse (the documents do not say; no part ID in these)
    ("refuse", "How long does the leak test take on BNC8?", {"refuse": True}),
    ("refuse", "How many seconds does locking the bayonet cap take on BNC8?", {"refuse": True}),
    ("refuse", "What torque is the diaphragm cap on DNB5 tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the rubber liner?", {"refuse": True}),
    ("refuse", "What does one SBK3 cost to make?", {"refuse": True}),
    ("refuse", "What leak rate is acceptable in the DNB5 leak test?", {"refuse": True}),
    ("refuse", "Which workstation is op 60 of SBK3 assigned to?", {"refuse": True}),
    ("refuse", "What material is the DNB5 nozzle body housing made of?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
