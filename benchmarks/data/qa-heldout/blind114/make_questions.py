"""Write questions.jsonl of the blind114 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` reads them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

FHH4_PARTS = ["p1850", "p1851", "p1852", "p1853", "p1854", "p1855", "p1856", "p1857", "p1858"]
DPV2_PARTS = ["p1860", "p1861", "p1862", "p1863", "p1853", "p1864", "p1865", "p1866", "p1867", "p1875"]
UVH3_PARTS = ["p1870", "p1871", "p1872", "p1853", "p1873", "p1874", "p1875"]

Q = [
    # first_last (6)
    ("first_last", "whats the first job on the filter housing head fhh4?", {"all": ["Clamp head casting"]}),
    ("first_last", "FHH4 - what's the last thing done before it leaves the bench?", {"all": ["Pressure test"]}),
    ("first_last", "Where do I start with dpv2", {"all": ["Load valve body"]}),
    ("first_last", "what is the final task on the dosing pump valve?", {"all": ["Leak test"]}),
    ("first_last", "First operaton for UVH3?", {"all": ["Clamp holder body"]}),
    ("first_last", "How does the uv lamp holder job finish up, which step is the last one?", {"all": ["Insulation test"]}),
    # product_tools (5)
    ("product_tools", "what tools do i need at the station to build fhh4",
     {"all": ["head fixture", "arbor press", "torque wrench", "O-ring pick", "leak test bench"]}),
    ("product_tools", "Which tooling shows up in the dosing pump valve routing? need the full list",
     {"all": ["valve nest", "arbor press", "ball tweezers", "cage pusher", "O-ring pick", "torque wrench",
              "screwdriver", "leak test bench"]}),
    ("product_tools", "list every tool for the uvh3 lamp holder pls",
     {"all": ["head fixture", "arbor press", "crimping pliers", "O-ring pick", "torque wrench", "screwdriver",
              "insulation tester"]}),
    ("product_tools", "on fhh4, what do I use to put the pressure gauge in?", {"all": ["torque wrench"]}),
    ("product_tools", "Which tool is used for task 3 of UVH3?", {"all": ["crimping pliers"]}),
    # product_parts (4)
    ("product_parts", "Give me all the parts that go into the FHH4 head", {"ids": FHH4_PARTS}),
    ("product_parts", "what parts do I have to kit for one dpv2 valve?", {"ids": DPV2_PARTS}),
    ("product_parts", "bill of parts for the UV lamp holder uvh3?", {"ids": UVH3_PARTS}),
    ("product_parts", "which parts are fitted in step 7 on fhh4", {"ids": ["p1857", "p1858"]}),
    # before_after (7)
    ("before_after", "on fhh4 what has to be finished right before the mounting bracket can go on?",
     {"all": ["Insert O-rings", "Mount pressure gauge"], "none": ["Pressure test"]}),
    ("before_after", "fhh4: after I've pressed the outlet insert in, what's the next job?",
     {"all": ["Mount pressure gauge"], "none": ["Fit bypass valve", "Insert O-rings", "Press inlet insert"]}),
    ("before_after", "Does the bypass valve on the filter head have to be in before the pressure test is done?",
     {"yes": True}),
    ("before_after", "What needs doing before I can screw the suction connector into the DPV2 body?",
     {"all": ["Fit ball cage", "Screw discharge connector"], "none": ["Attach injection fitting", "Leak test"]}),
    ("before_after", "dpv2 - do the check balls have to be dropped in before the discharge connector gets screwed in?",
     {"yes": False}),
    ("before_after", "uv lamp holder: once the ballast lead is connected, what is the next step?",
     {"all": ["Fit sleeve O-ring"], "none": ["Insert lamp socket", "Clamp holder body", "Insulation test"]}),
    ("before_after", "which task comes just before the insulation test on uvh3?",
     {"all": ["Attach lamp cap"], "none": ["Tighten sleeve nut", "Fit sleeve O-ring"]}),
    # times (7)
    ("times", "How long should fitting the bypass valve on FHH4 take?", {"pattern": r"\b90\b|\b1[.,]5 min"}),
    ("times", "what's the total assembly time for one fhh4", {"pattern": r"\b610\b"}),
    ("times", "fhh4 pressure test, how many minutes is that?", {"pattern": r"\b180\b|\b3 min"}),
    ("times", "time for step 2 on dpv2?", {"pattern": r"\b35\b"}),
    ("times", "Add up all the dpv2 steps for me - total time?", {"pattern": r"\b315\b"}),
    ("times", "how long does the leak test on the dosing valve run", {"pattern": r"\b90\b|\b1[.,]5 min"}),
    ("times", "the gauge job on the filter housing head - how much time is planned for it?",
     {"pattern": r"\b120\b|\b2 min"}),
    # counts (6)
    ("counts", "How many steps in the fhh4 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many operations does the dosing pump valve have", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "number of steps for uvh3?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does DPV2 need?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many different part numbers are on the UV lamp holder?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many o-rings go into one fhh4 head in total", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using (6)
    ("products_using", "which products need a screwdriver?",
     {"pattern": r"\bDPV2\b", "all": ["UVH3"], "none": ["FHH4"]}),
    ("products_using", "What do we build that uses the leak test bench?",
     {"pattern": r"\bFHH4\b", "all": ["DPV2"], "none": ["UVH3"]}),
    ("products_using", "the head fixture - which products is it used on?",
     {"pattern": r"\bFHH4\b", "all": ["UVH3"], "none": ["DPV2"]}),
    ("products_using", "which assemblies have the crimping pliers in them", {"pattern": r"\bUVH3\b", "none": ["FHH4", "DPV2"]}),
    ("products_using", "Which products use the O-ring p1853?", {"all": ["FHH4", "DPV2", "UVH3"]}),
    ("products_using", "where else is p1875 used, which products?",
     {"pattern": r"\bDPV2\b", "all": ["UVH3"], "none": ["FHH4"]}),
    # loose_step (6)
    ("loose_step", "on fhh4 which step number is the one where the gauge gets screwed in?", {"pattern": r"\b6\b"}),
    ("loose_step", "fhh4, the bit where the wall bracket gets bolted on - what parts for that?",
     {"ids": ["p1857", "p1858"]}),
    ("loose_step", "dpv2: the job where the balls get dropped onto the seat, how long is it?", {"pattern": r"\b15\b"}),
    ("loose_step", "what tool for pushing the cage over the balls on the dosing valve?", {"all": ["cage pusher"]}),
    ("loose_step", "uvh3 - the task where you do up the nut on the quartz sleeve, which tool?", {"all": ["torque wrench"]}),
    ("loose_step", "On the lamp holder, the wiring step where the lead goes onto the socket pins - what part is that?",
     {"ids": ["p1872"]}),
    # part_ref (5)
    ("part_ref", "what is p1852 for?", {"all": ["bypass valve"]}),
    ("part_ref", "how many of p1858 do I need for an fhh4", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "p1862 - how many go into one dosing pump valve?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which step uses part p1873?", {"all": ["Tighten sleeve nut"]}),
    ("part_ref", "what's p1856", {"all": ["PTFE tape"]}),
    # refuse (8)
    ("refuse", "how long does the insulation test take on uvh3?", {"refuse": True}),
    ("refuse", "What's the total build time of the UV lamp holder?", {"refuse": True}),
    ("refuse", "what torque do I set for the bypass valve on fhh4?", {"refuse": True}),
    ("refuse", "what pressure is the fhh4 pressure test run at, in bar?", {"refuse": True}),
    ("refuse", "What's the cycle time for the chlorine dosing skid CDS9?", {"refuse": True}),
    ("refuse", "how many operators are on the dpv2 line?", {"refuse": True}),
    ("refuse", "whats the shelf life of the o-rings we use on the dosing valve", {"refuse": True}),
    ("refuse", "what voltage does the insulation tester use on the lamp holder?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
