"""Write questions.jsonl of the blind130 held-out set (run from this folder). Facts from docs/ and `kb show`."""

import json
from pathlib import Path

ALL = ["BHX4", "NBK6", "TDW3", "YGB2"]


def uses(*ids):
    return {"all": list(ids), "none": [p for p in ALL if p not in ids]}


Q = [
    # first_last (6)
    ("first_last", "New guy's on the bobbin holders today. What's the very first thing he does on a BHX4?", {"all": ["Clamp holder base"]}),
    ("first_last", "On the needle bar clamp NBK6, which job closes out the sequence?", {"all": ["Gauge bore"]}),
    ("first_last", "When a TDW3 tension unit is nearly done, what's the last operation before it goes off the bench?", {"all": ["Measure thread tension"]}),
    ("first_last", "How do you start off a yarn guide bracket, YGB2?", {"all": ["Clamp bracket arm"]}),
    ("first_last", "what's the final step on bhx4", {"all": ["Spin test"]}),
    ("first_last", "I'm showing her the NBK6 - which operation do we begin with?", {"all": ["Place clamp body"]}),
    # product_tools (5)
    ("product_tools", "She'll need a tool cart for the BHX4 line. Which tools does the whole routing call for?",
     {"all": ["assembly fixture", "arbor press", "spring hook", "torque driver", "snap fixture", "drag gauge"]}),
    ("product_tools", "List every tool someone uses building a needle bar clamp NBK6.",
     {"all": ["clamp fixture", "hex key", "arbor press", "torque driver", "dispenser", "pin gauge"]}),
    ("product_tools", "What tooling has to be at the station for the TDW3 tension disc unit?",
     {"all": ["stud driver", "disc tweezers", "spring hook", "spring compressor", "torque driver", "tension meter"]}),
    ("product_tools", "For the YGB2 bracket, what tools are we going to be reaching for from start to finish?",
     {"all": ["bench vise", "arbor press", "hex key", "torque driver", "alignment gauge"]}),
    ("product_tools", "Tool-wise, what does someone need in hand to build a bobbin holder from start to finish?",
     {"all": ["assembly fixture", "arbor press", "spring hook", "torque driver", "snap fixture", "drag gauge"]}),
    # product_parts (4)
    ("product_parts", "Kitting the BHX4 - give me all the part numbers that go into it.",
     {"ids": ["p1150", "p1151", "p1152", "p1153", "p1154", "p1155", "p1156"]}),
    ("product_parts", "Which parts does one needle bar clamp NBK6 consume?",
     {"ids": ["p1160", "p1161", "p1162", "p1163", "p1164", "p1155"]}),
    ("product_parts", "What's the full parts list for the tension disc unit TDW3?",
     {"ids": ["p1170", "p1171", "p1172", "p1173", "p1174", "p1175", "p1176", "p1177", "p1178", "p1155"]}),
    ("product_parts", "So for the YGB2 bracket, which parts do I pull from stores?",
     {"ids": ["p1180", "p1181", "p1182", "p1183", "p1184", "p1185", "p1186", "p1164"]}),
    # before_after (7)
    ("before_after", "On the BHX4, once the brake shoe is mounted, what comes next?", {"all": ["Fit spindle cap"], "none": ["Spin test"]}),
    ("before_after", "Before you can put the brake shoe on a BHX4, which steps need to be finished?",
     {"all": ["Insert bobbin spindle", "Fit brake spring"], "none": ["Fit spindle cap", "Spin test"]}),
    ("before_after", "For the TDW3: what directly has to be done before the tension spring gets set?",
     {"all": ["Insert check spring", "Fit outer disc"], "none": ["Screw tension nut", "Fix cover plate"]}),
    ("before_after", "So after you fit the inner disc on the TDW3, what's next?", {"all": ["Fit outer disc"], "none": ["Insert check spring"]}),
    ("before_after", "On YGB2, does the pivot bushing have to go in before the guide rod is mounted?", {"yes": True}),
    ("before_after", "On the bobbin holder, does the brake spring have to be fitted before the spindle bearing is pressed?", {"yes": False}),
    ("before_after", "NBK6: the threadlocker goes on, and then what do we do?", {"all": ["Gauge bore"], "none": ["Fit guide pin"]}),
    # times (7)
    ("times", "How long is the spin test on a BHX4 supposed to take?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "What's the total work content for one bobbin holder BHX4, all steps added up?", {"pattern": r"\b340\b"}),
    ("times", "Step 4 on the YGB2 - how much time is allowed for it?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "On TDW3, how long does hooking the check spring in take?", {"pattern": r"\b35\b"}),
    ("times", "Add up all the TDW3 times for me - what's one unit?", {"pattern": r"\b295\b"}),
    ("times", "If I build a whole YGB2 bracket, how many seconds is that altogether?", {"pattern": r"\b290\b"}),
    ("times", "Roughly how long does she have for pressing the spindle bearing into the BHX4 base?", {"pattern": r"\b45\b"}),
    # counts (6)
    ("counts", "How many operations are there on the tension disc unit routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many steps does the needle bar clamp NBK6 have?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many separate part numbers go into a BHX4?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does the YGB2 job need?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "On one TDW3, how many shim washers go in?", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "How many steps is the bobbin holder routing, start to end?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using (6)
    ("products_using", "Which of our products need the arbor press?", uses("BHX4", "NBK6", "YGB2")),
    ("products_using", "Where else is the spring hook used, which products?", uses("BHX4", "TDW3")),
    ("products_using", "Which products use the M3 screws p1155?", uses("BHX4", "NBK6", "TDW3")),
    ("products_using", "If the hex key goes missing, which products are held up?", uses("NBK6", "YGB2")),
    ("products_using", "Which assemblies call for threadlocker?", uses("NBK6", "YGB2")),
    ("products_using", "Which products is the torque driver used on?", {"all": ["BHX4", "NBK6", "TDW3", "YGB2"]}),
    # loose_step (6)
    ("loose_step", "On the BHX4, which step is the bit where the cap gets snapped onto the spindle end?", {"all": ["Fit spindle cap"]}),
    ("loose_step", "On the TDW3, there's a bit where you run the nut down to the mark - which step is that?", {"all": ["Screw tension nut"]}),
    ("loose_step", "For the YGB2, what tool do you use when you screw on the anti-static brush?", {"all": ["torque driver"]}),
    ("loose_step", "On the needle bar clamp, which part goes in where you press the pin into the side hole?", {"ids": ["p1162"]}),
    ("loose_step", "On YGB2, what do we use to line the eyelet up with the thread path?", {"all": ["alignment gauge"]}),
    ("loose_step", "TDW3: what's the tool for pulling a test thread through and reading the tension?", {"all": ["tension meter"]}),
    # part_ref (5)
    ("part_ref", "What is p1153 for?", {"all": ["brake spring"]}),
    ("part_ref", "How many of p1176 go into one TDW3?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "Where does part p1181 go in?", {"all": ["YGB2"], "pattern": r"step 2\b|press ceramic eyelet|tip of the arm"}),
    ("part_ref", "What's p1163 on the NBK6?", {"all": ["take-up plate"]}),
    ("part_ref", "How many p1186 screws per YGB2 bracket?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse (8)
    ("refuse", "What torque do the brake shoe screws on the BHX4 get tightened to?", {"refuse": True}),
    ("refuse", "How long does the threadlocker on the NBK6 take to apply?", {"refuse": True}),
    ("refuse", "Who's the supplier for the ceramic eyelets on YGB2?", {"refuse": True}),
    ("refuse", "What tension reading counts as a pass on the TDW3?", {"refuse": True}),
    ("refuse", "How long does the whole needle bar clamp take to build?", {"refuse": True}),
    ("refuse", "What's the unit cost of the bobbin spindle?", {"refuse": True}),
    ("refuse", "Which operator is qualified to run the arbor press on second shift?", {"refuse": True}),
    ("refuse", "What scrap rate do we run at on the YGB2 brackets?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(Path(__file__).resolve().parent / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
