"""Write questions.jsonl of the blind441 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

J = "jeweller"  # "jeweller's screwdriver": matched without the apostrophe

Q = [
    # first_last
    ("first_last", "whats the first thing you do on the drop in bobbin case DRB3?", {"all": ["Seat case shell"]}),
    ("first_last", "last step on drb3?", {"all": ["Final inspection"]}),
    ("first_last", "How does the ruffler foot RFL5 get started", {"all": ["Mount base frame"]}),
    ("first_last", "what do i finish the rfl5 with", {"all": ["Test on fabric strip"]}),
    ("first_last", "Which operation comes first for the rolled hem foot HMF6", {"all": ["Clamp sole"]}),
    ("first_last", "final opration on hmf6?", {"all": ["Apply size label"]}),
    # product_tools
    ("product_tools", "what tools do I need for DRB3?",
     {"all": ["holding nest", "spring tweezers", J, "staking press", "tension gauge", "magnifier lamp"]}),
    ("product_tools", "list evry tool for the ruffler foot rfl5",
     {"all": ["ruffler jig", "blade pliers", J, "feeler gauge", "test sewing machine"]}),
    ("product_tools", "which tools go into making the hem foot hmf6",
     {"all": ["sole fixture", "staking press", J, "polishing spindle", "spring tweezers", "feeler gauge",
              "label applicator"]}),
    ("product_tools", "Does RFL5 need the staking press at all?", {"yes": False}),
    ("product_tools", "do I use spring tweezers on the drop-in bobbin case?", {"yes": True}),
    # product_parts
    ("product_parts", "what parts go into drb3",
     {"ids": ["p12700", "p12701", "p12702", "p12703", "p12704", "p12705"]}),
    ("product_parts", "give me the parts list for the ruffler foot RFL5",
     {"ids": ["p12706", "p12707", "p12708", "p12709", "p12710", "p12711", "p12712", "p12713"]}),
    ("product_parts", "parts for hmf6 pls",
     {"ids": ["p12714", "p12715", "p12705", "p12716", "p12713", "p12717", "p12718"]}),
    ("product_parts", "what's the base piece on the hem foot HMF6", {"all": ["foot sole"], "ids": ["p12714"]}),
    # before_after
    ("before_after", "what has to be done before i adjust the thread tension on drb3?",
     {"all": ["Drive tension screw", "Rivet thread guide"], "none": ["Clip anti-backlash spring", "Final inspection"]}),
    ("before_after", "drb3: which step has to wait for the thread guide riveting?",
     {"all": ["Adjust thread tension"],
      "none": ["Clip anti-backlash spring", "Drive tension screw", "Fit tension spring", "Seat case shell"]}),
    ("before_after", "On drb3, what must be finished before clipping in the anti-backlash spring",
     {"all": ["Seat case shell"],
      "none": ["Fit tension spring", "Drive tension screw", "Rivet thread guide", "Adjust thread tension",
               "Final inspection"]}),
    ("before_after", "RFL5 - what needs doing before the side plates get fastend?",
     {"all": ["Fit separator plate", "Set adjusting screw"], "none": ["Check ruffle depth", "Test on fabric strip"]}),
    ("before_after", "everything that comes before op 50 on rfl5, all the way back to the start",
     {"all": ["Mount base frame", "Hook fork arm"],
      "none": ["Insert ruffling blade", "Fit separator plate", "Fasten side plates"]}),
    ("before_after", "once the blade is in on the ruffler foot, what follows straight after?",
     {"all": ["Fit separator plate"], "none": ["Hook fork arm", "Set adjusting screw", "Mount base frame"]}),
    ("before_after", "HMF6 whats the step right after polishing the scroll",
     {"all": ["Fit spring clip"], "none": ["Attach shank", "Clamp sole", "Rivet hem scroll"]}),
    # times
    ("times", "how long does step 6 take on drb3", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "total time for the whole drb3 bobbin case?", {"pattern": r"\b405\b|\b6\.75 ?min"}),
    ("times", "drb3 - how many seconds to rivet the thread guide?", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "time for the final check on drb3", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "how long is op 60 on rfl5", {"pattern": r"\b70\b"}),
    ("times", "rfl5 total assembly time?", {"pattern": r"\b415\b"}),
    ("times", "how long does the test sewing on the ruffler take", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    # counts
    ("counts", "how many steps in drb3", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many operations does the ruffler foot rfl5 have", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "no. of diffrent tools for hmf6?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many tools does the drop-in case drb3 need", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many of the M2 cheese-head screws does rfl5 take", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "how many rivets go in the drop in bobbin case", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "which products use the jewellers screwdriver?", {"all": ["DRB3", "RFL5", "HMF6"]}),
    ("products_using", "what uses spring tweezers", {"all": ["DRB3", "HMF6"], "none": ["RFL5"]}),
    ("products_using", "which foot or case needs the staking press", {"all": ["DRB3", "HMF6"], "none": ["RFL5"]}),
    ("products_using", "where is the feeler gauge used", {"all": ["RFL5", "HMF6"], "none": ["DRB3"]}),
    ("products_using", "which products take part p12713", {"all": ["RFL5", "HMF6"], "none": ["DRB3"]}),
    ("products_using", "what products have the guide rivets in them?", {"all": ["DRB3", "HMF6"], "none": ["RFL5"]}),
    # loose_step
    ("loose_step", "on drb3 which step is it where the little spring goes over the thread slot?",
     {"all": ["Fit tension spring"]}),
    ("loose_step", "the bit where the blade gets slid in on the ruffler, what tool is that?",
     {"all": ["blade pliers"]}),
    ("loose_step", "hmf6, the polishing bit with the felt - which step number is it?", {"pattern": r"\b4\b"}),
    ("loose_step", "drb3 when you clip the backlash spring in, what part number is that", {"ids": ["p12704"]}),
    ("loose_step", "on the hem foot, the step where the shank gets screwed on - what parts?",
     {"ids": ["p12716", "p12713"]}),
    ("loose_step", "drb3 the tension setting step, wich tool do i use", {"all": ["tension gauge"]}),
    # part_ref
    ("part_ref", "what is p12703 for", {"all": ["thread guide"]}),
    ("part_ref", "how many of p12712 go on the ruffler foot", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "what step uses p12711?", {"all": ["Set adjusting screw"]}),
    ("part_ref", "whats part p12717", {"all": ["spring clip"]}),
    ("part_ref", "how many p12713 screws does hmf6 take", {"pattern": r"\b1\b|\bone\b"}),
    # refuse
    ("refuse", "how long does it take to build one HMF6?", {"refuse": True}),
    ("refuse", "how long is the polishing step on the hem foot", {"refuse": True}),
    ("refuse", "what torque do i tighten the tension screw to on drb3?", {"refuse": True}),
    ("refuse", "what's the price of the ruffler foot", {"refuse": True}),
    ("refuse", "who supplies the tension springs?", {"refuse": True}),
    ("refuse", "first step for the walking foot WKF8?", {"refuse": True}),
    ("refuse", "what metal is the hem scroll made from", {"refuse": True}),
    ("refuse", "which station number does rfl5 run on", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
