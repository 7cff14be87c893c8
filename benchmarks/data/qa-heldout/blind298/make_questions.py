"""Write questions.jsonl of the blind298 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

LBK3_PARTS = ["p10320", "p10321", "p10322", "p10323", "p10324", "p10325", "p10326", "p10327"]
FDC6_PARTS = ["p10328", "p10329", "p10330", "p10327", "p10331", "p10332", "p10333"]
DFB5_PARTS = ["p10334", "p10335", "p10336", "p10337", "p10338", "p10339", "p10327", "p10333"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done on the LBK3 bobbin case?", {"all": ["Load case shell"]}),
    ("first_last", "lbk3 - which op closes out the routing?", {"all": ["Latch function check"]}),
    ("first_last", "New operator on the feed dog carrier line, where does FDC6 start?", {"all": ["Load carrier bar"]}),
    ("first_last", "Last operation before an FDC6 leaves the bench?", {"all": ["Feed motion test"]}),
    ("first_last", "How do we begin a DFB5 drop feed lever?", {"all": ["Load lever bracket"]}),
    ("first_last", "What is the final step on DFB5?", {"all": ["Detent click check"]}),
    # product_tools
    ("product_tools", "I'm setting up the LBK3 bench tomorrow, which tools have to be there?",
     {"all": ["case nest", "spring hook", "tension gauge", "rivet press", "torque driver", "test bobbin"]}),
    ("product_tools", "List every tool the FDC6 carrier needs.",
     {"all": ["carrier fixture", "bushing press", "torque driver", "pin pusher", "height gauge", "oiler", "cam test rig"]}),
    ("product_tools", "what tooling does the drop feed lever use, all of it",
     {"all": ["bracket nest", "pin pusher", "spring hook", "tweezers", "torque driver", "oiler", "lever gauge"]}),
    ("product_tools", "Which tool do I grab to hook the latch spring on the LBK3?", {"all": ["spring hook"]}),
    ("product_tools", "Do they use a spring hook anywhere on FDC6?", {"yes": False}),
    # product_parts
    ("product_parts", "Give me the full parts list for LBK3 with part numbers.", {"ids": LBK3_PARTS}),
    ("product_parts", "Kitting for FDC6: what part numbers go into it?", {"ids": FDC6_PARTS}),
    ("product_parts", "Which parts does a DFB5 consume?", {"ids": DFB5_PARTS}),
    ("product_parts", "Which parts are fitted when the finger plate goes on the LBK3?", {"ids": ["p10326", "p10327"]}),
    # before_after
    ("before_after", "On LBK3, what has to be finished right before the finger plate can be mounted?",
     {"all": ["Set thread tension", "Fit latch spring"], "none": ["Latch function check"]}),
    ("before_after", "Everything that must be done on LBK3 before the finger plate goes on, all the way back?",
     {"all": ["Load case shell", "Fit tension spring", "Set thread tension", "Rivet latch lever", "Fit latch spring"],
      "none": ["Latch function check"]}),
    ("before_after", "Once the latch lever is riveted on LBK3, what's the next operation that depends on it?",
     {"all": ["Fit latch spring"], "none": ["Fit tension spring", "Set thread tension"]}),
    ("before_after", "FDC6 set dog height is waiting - which steps feed into it directly?",
     {"all": ["Fit feed dog", "Insert cam follower"], "none": ["Oil pivot", "Feed motion test"]}),
    ("before_after", "Which FDC6 operations can only happen after the pivot bushing has been pressed in, directly or further down the line?",
     {"all": ["Insert cam follower", "Set dog height", "Oil pivot", "Feed motion test"], "none": ["Fit feed dog"]}),
    ("before_after", "What follows oiling the pivot on FDC6?", {"all": ["Feed motion test"]}),
    ("before_after", "DFB5: the return spring is hooked, what do I do next?",
     {"all": ["Fit detent ball"], "none": ["Lock pivot stud"]}),
    # times
    ("times", "How long is step 3 on LBK3?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "Total assembly time for one LBK3 bobbin case?", {"pattern": r"\b405\b|6\.75 min|6 min 45"}),
    ("times", "How much time is allowed for shimming the feed dog to height on FDC6?", {"pattern": r"\b70\b"}),
    ("times", "What does a complete FDC6 take, start to finish, in work content?", {"pattern": r"\b305\b"}),
    ("times", "The latch check on LBK3 keeps running over - what's the standard time for it?",
     {"pattern": r"\b120\b|\b2 min"}),
    ("times", "FDC6 step 2, how many seconds?", {"pattern": r"\b35\b"}),
    ("times", "How long should riveting the latch lever take?", {"pattern": r"\b40\b"}),
    # counts
    ("counts", "How many steps in the LBK3 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does FDC6 need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct part numbers are on the DFB5?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Number of different tools on the LBK3 bench?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many screws go into one feed dog carrier?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "How many operations does the drop feed lever have?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "The torque driver is going out for calibration. Which products does that hit?",
     {"all": ["LBK3", "FDC6", "DFB5"]}),
    ("products_using", "Which products use a spring hook?", {"all": ["LBK3", "DFB5"], "none": ["FDC6"]}),
    ("products_using", "We broke the pin pusher, what can't we build?", {"all": ["FDC6", "DFB5"], "none": ["LBK3"]}),
    ("products_using", "Which assemblies take the M2 screws p10327?", {"all": ["LBK3", "FDC6", "DFB5"]}),
    ("products_using", "Machine oil p10333 is low in stock, where is it used?", {"all": ["FDC6", "DFB5"], "none": ["LBK3"]}),
    ("products_using", "Which products need the tension gauge?", {"all": ["LBK3"], "none": ["FDC6", "DFB5"]}),
    # loose_step
    ("loose_step", "On the DFB5, which step is the one where the little ball drops into the bracket?", {"all": ["Fit detent ball"]}),
    ("loose_step", "LBK3 - the step where the lever gets riveted to the back, what's it called?", {"all": ["Rivet latch lever"]}),
    ("loose_step", "What tool is used when we shim the dog up to height on FDC6?", {"all": ["height gauge"]}),
    ("loose_step", "Which FDC6 operation puts the bronze bushing into the bar eye?", {"all": ["Press pivot bushing"]}),
    ("loose_step", "When we dial in the thread pull on the bobbin case, what tool is that?", {"all": ["tension gauge"]}),
    ("loose_step", "Which LBK3 step is where we snap the test bobbin in and out?", {"all": ["Latch function check"]}),
    # part_ref
    ("part_ref", "What is p10325?", {"all": ["latch spring"]}),
    ("part_ref", "How many of p10332 go into one FDC6?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Where does p10336 get fitted?", {"all": ["Insert drop lever"]}),
    ("part_ref", "how many p10327 per LBK3", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Found a bin of p10329 on the floor - what is it and what product is it for?",
     {"all": ["pivot bushing", "FDC6"]}),
    # refuse
    ("refuse", "How long does it take to assemble one DFB5?", {"refuse": True}),
    ("refuse", "What torque do the finger plate screws on LBK3 get tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the latch springs?", {"refuse": True}),
    ("refuse", "What does a feed dog cost us?", {"refuse": True}),
    ("refuse", "How many seconds is the detent click check on the drop feed lever?", {"refuse": True}),
    ("refuse", "How many FDC6 carriers are we supposed to build per shift?", {"refuse": True}),
    ("refuse", "What material is the LBK3 case shell made of?", {"refuse": True}),
    ("refuse", "Which viscosity grade of machine oil goes on the FDC6 pivot?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
