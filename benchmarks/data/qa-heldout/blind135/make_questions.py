"""Write questions.jsonl of the blind135 held-out set (run from this folder).

Expectations follow docs/ and what `kb show <ID>` prints (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

DPH4_TOOLS = ["pump fixture", "seat press", "valve tweezers", "diaphragm jig", "torque wrench",
              "socket wrench", "pressure test bench"]
BNH6_TOOLS = ["holder nest", "seat press", "valve tweezers", "torque wrench", "socket wrench",
              "bayonet key", "patternator"]
PRG8_TOOLS = ["vise fixture", "seat press", "O-ring pick", "spring compressor", "strap wrench",
              "socket wrench", "torque wrench", "pressure test bench"]

Q = [
    # first_last
    ("first_last", "What's the very first thing you do when building a DPH4 pump head?", {"all": ["Clamp pump body"]}),
    ("first_last", "last operation on the BNH6 nozzle holder?", {"all": ["Spray pattern check"]}),
    ("first_last", "On the PRG8 regulator, which step closes out the job?", {"all": ["Set outlet pressure"]}),
    ("first_last", "Where do I start when I put together an SFH3 suction filter?", {"all": ["Place filter bowl"]}),
    ("first_last", "What's the final check a DPH4 head gets before it leaves the bench?", {"all": ["Leak test"]}),
    ("first_last", "Which operation opens the BNH6 routing sheet?", {"all": ["Load holder body"]}),
    # product_tools
    ("product_tools", "What tools do I need laid out to put a BNH6 together?", {"all": BNH6_TOOLS}),
    ("product_tools", "List every tool used in the DPH4 pump head assembly.", {"all": DPH4_TOOLS}),
    ("product_tools", "Do I need a torque wrench to assemble the SFH3 filter?", {"yes": False}),
    ("product_tools", "Is a strap wrench needed for the PRG8 regulator?", {"yes": True}),
    ("product_tools", "which tools go into building a PRG8", {"all": PRG8_TOOLS}),
    # product_parts
    ("product_parts", "Give me the full parts list for the SFH3 suction filter.",
     {"ids": [f"p{n}" for n in range(1040, 1048)]}),
    ("product_parts", "Which part numbers go into a DPH4 head?", {"ids": [f"p{n}" for n in range(1010, 1020)]}),
    ("product_parts", "What parts would I have to order to rebuild a PRG8 regulator from scratch?",
     {"ids": ["p1011"] + [f"p{n}" for n in range(1030, 1039)]}),
    ("product_parts", "parts list for the BNH6 nozzle holder please", {"ids": [f"p{n}" for n in range(1020, 1029)]}),
    # before_after
    ("before_after", "On the DPH4, what has to be done right before the head cover gets bolted on?",
     {"all": ["Insert check valves", "Fit diaphragm plate"], "none": ["Screw in drain plug", "Leak test"]}),
    ("before_after", "PRG8: what comes right after the bonnet is screwed on?",
     {"all": ["Fit adjusting knob"], "none": ["Screw in pressure gauge", "Set outlet pressure"]}),
    ("before_after", "Before I can set the outlet pressure on a PRG8, which steps must all be finished?",
     {"all": ["Clamp regulator housing", "Insert valve seat", "Fit valve cone", "Load regulating spring",
              "Screw on bonnet", "Fit adjusting knob", "Screw in pressure gauge"]}),
    ("before_after", "Does the diaphragm on a DPH4 have to be laid before the valve seats are pressed in?", {"yes": False}),
    ("before_after", "On the SFH3, what's the next step once the filter head is screwed on?",
     {"all": ["Fit hose barbs"], "none": ["Insert mesh screen", "Fit bowl O-ring", "Vacuum test"]}),
    ("before_after", "BNH6: which steps all come before the pipe clamp gets mounted?",
     {"all": ["Load holder body", "Press anti-drip diaphragm", "Set check valve spring", "Tighten valve cap"],
      "none": ["Fit nozzle and bayonet cap", "Spray pattern check"]}),
    ("before_after", "Which PRG8 operations can start as soon as the housing is clamped?",
     {"all": ["Insert valve seat", "Load regulating spring", "Screw in pressure gauge"],
      "none": ["Fit valve cone", "Screw on bonnet", "Fit adjusting knob", "Set outlet pressure"]}),
    # times
    ("times", "How long does the leak test on the DPH4 take?", {"pattern": r"\b180\b|\b3(\.0)? ?min"}),
    ("times", "Total build time for one BNH6 nozzle holder?", {"pattern": r"\b182\b"}),
    ("times", "Step 5 on the SFH3 - how many seconds is that?", {"pattern": r"\b90\b"}),
    ("times", "How much time is allowed for torquing down the cover bolts on a DPH4?",
     {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "SFH3: what's the time for the bit where the mesh screen slides in?", {"pattern": r"\b30\b"}),
    ("times", "Roughly how long does a whole SFH3 take to assemble?", {"pattern": r"\b390\b|\b6\.5 ?min|\b6 ?min 30"}),
    ("times", "how long is the valve cap tightening on a BNH6", {"pattern": r"\b18\b"}),
    # counts
    ("counts", "How many steps are in the DPH4 routing?", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "How many M8 bolts hold the cover on a DPH4 head?", {"pattern": r"\b(6|six)\b"}),
    ("counts", "How many different tools does the BNH6 job need?", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "How many operations does the PRG8 instruction have?", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "How many distinct part numbers are in an SFH3?", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "Count of tools for the SFH3 filter?", {"pattern": r"\b(6|six)\b"}),
    # products_using
    ("products_using", "Which of our products use the seat press?",
     {"all": ["DPH4", "BNH6", "PRG8"], "none": ["SFH3"]}),
    ("products_using", "Which assemblies need a strap wrench?", {"all": ["PRG8", "SFH3"], "none": ["DPH4", "BNH6"]}),
    ("products_using", "Where do we use the socket wrench?", {"all": ["DPH4", "BNH6", "PRG8", "SFH3"]}),
    ("products_using", "Which products go over the pressure test bench?",
     {"all": ["DPH4", "PRG8"], "none": ["BNH6", "SFH3"]}),
    ("products_using", "Anything other than the DPH4 that needs valve tweezers?",
     {"all": ["BNH6"], "none": ["PRG8", "SFH3"]}),
    ("products_using", "Which products is part p1011 used in?", {"all": ["DPH4", "PRG8"], "none": ["BNH6", "SFH3"]}),
    # loose_step
    ("loose_step", "On the DPH4, which step is the one where the little valves get dropped onto the seats?",
     {"all": ["Insert check valves"]}),
    ("loose_step", "BNH6 - what's the operation where the anti-drip membrane gets pushed in?",
     {"all": ["Press anti-drip diaphragm"]}),
    ("loose_step", "In the SFH3 job, what is the step where tape goes on the barbs called?", {"all": ["Fit hose barbs"]}),
    ("loose_step", "PRG8: which step has you squeezing the spring into the bonnet?", {"all": ["Load regulating spring"]}),
    ("loose_step", "What tool do you use on the DPH4 when the drain plug goes in?", {"all": ["socket wrench"]}),
    ("loose_step", "Customer's PRG8 gauge is leaking at the port - what tool is used when the gauge is put in?",
     {"all": ["torque wrench"]}),
    # part_ref
    ("part_ref", "What is p1045 for?", {"all": ["sealant tape"]}),
    ("part_ref", "How many of p1017 does one pump head take?", {"pattern": r"\b(6|six)\b"}),
    ("part_ref", "Customer lost p1028 off his boom, what is that part?", {"all": ["bayonet cap"]}),
    ("part_ref", "Which step uses p1033?", {"all": ["Load regulating spring"]}),
    ("part_ref", "how many p1044 go on an SFH3", {"pattern": r"\b(2|two)\b"}),
    # refuse
    ("refuse", "How long does it take to set the outlet pressure on a PRG8?", {"refuse": True}),
    ("refuse", "What's the total assembly time for the PRG8 regulator?", {"refuse": True}),
    ("refuse", "What torque value do the DPH4 cover bolts get?", {"refuse": True}),
    ("refuse", "What does a BNH6 nozzle holder sell for?", {"refuse": True}),
    ("refuse", "Which supplier makes the diaphragm for the DPH4?", {"refuse": True}),
    ("refuse", "What spray angle does the flat-fan nozzle on the BNH6 give?", {"refuse": True}),
    ("refuse", "What material is the SFH3 filter bowl made of?", {"refuse": True}),
    ("refuse", "What's the warranty period on a PRG8 regulator?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
