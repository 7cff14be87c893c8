"""Write questions.jsonl of the blind189 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def has(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)^" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


HCT4_TOOLS = ["hitch fixture", "arbor press", "rubber mallet", "pin punch", "spring hook", "torque wrench",
              "pull test rig"]
SCL3_TOOLS = ["clamp nest", "pad roller", "hinge pliers", "rivet press", "torque wrench", "label applicator",
              "force gauge"]
TBJ8_TOOLS = ["bar vise", "arbor press", "pin punch", "circlip pliers", "torque wrench", "grease gun", "angle gauge"]
QRA5_TOOLS = ["axle fixture", "arbor press", "assembly tweezers", "ball feeder", "circlip pliers", "force gauge"]

Q = [
    # first_last
    ("first_last", "Just got the hitch coupler HCT4 kit on the bench, what's the very first thing I do?",
     {"all": ["Clamp coupler body"]}),
    ("first_last", "what's the last step on the child seat clamp SCL3, the one that finishes it?",
     {"all": ["Clamp force check"]}),
    ("first_last", "How does the TBJ8 tow bar joint start, which operation comes first?",
     {"all": ["Clamp tow bar tube"]}),
    ("first_last", "I think the final thing on QRA5 is some kind of test? which operation wraps it up",
     {"all": ["Release force check"]}),
    ("first_last", "what do you end with on hct4", {"all": ["Pull test"]}),
    ("first_last", "On the seat clamp, where do I begin?", {"all": ["Place lower jaw"]}),
    # product_tools
    ("product_tools", "What tools do I need to put together the tow bar joint TBJ8?", {"all": TBJ8_TOOLS}),
    ("product_tools", "Which tools should I lay out before I start on HCT4?", {"all": HCT4_TOOLS}),
    ("product_tools", "list every tool for scl3 please, I don't want to get halfway and find I'm missing one",
     {"all": SCL3_TOOLS}),
    ("product_tools", "QRA5 - what tools does the whole job use, start to finish?", {"all": QRA5_TOOLS}),
    ("product_tools", "Do I need a torque wrench for the wheel axle QRA5 at all?", {"yes": False}),
    # product_parts
    ("product_parts", "What parts go into the hitch coupler HCT4?",
     {"ids": ["p6960", "p6961", "p6962", "p6963", "p6964", "p6965", "p6966"]}),
    ("product_parts", "which parts do I need for the seat clamp SCL3, all of them",
     {"ids": ["p6970", "p6971", "p6972", "p6973", "p6974", "p6966", "p6975"]}),
    ("product_parts", "Give me the full parts list for TBJ8.",
     {"ids": ["p6980", "p6981", "p6982", "p6983", "p6984", "p6985", "p6986", "p6987"]}),
    ("product_parts", "what are all the bits and pieces that end up in the QRA5 axle?",
     {"ids": ["p6990", "p6991", "p6992", "p6993", "p6994", "p6995", "p6984"]}),
    # before_after
    ("before_after", "On HCT4, what has to be done before I can mount the safety spring?",
     {"all": ["Insert ball socket", "Fit locking pin"], "none": ["Screw strap bracket", "Pull test"]}),
    ("before_after", "What comes right after fitting the locking pin on the coupler HCT4?",
     {"all": ["Mount safety spring"], "none": ["Insert ball socket", "Clamp coupler body"]}),
    ("before_after", "SCL3: I've just riveted the hinge, what's next?",
     {"all": ["Mount upper jaw"], "none": ["Insert grip pads", "Fit release lever", "Place lower jaw"]}),
    ("before_after", "on the seat clamp scl3, which operation is waiting on the grip pads going in?",
     {"all": ["Mount upper jaw"], "none": ["Place lower jaw", "Fit release lever"]}),
    ("before_after", "TBJ8: which steps have to be finished before I tighten the fork bolt?",
     {"all": ["Fit retaining circlips"], "none": ["Grease joint", "Articulation check"]}),
    ("before_after", "On QRA5, does pressing the wheel bearings have to wait until the locking balls are in?",
     {"yes": False}),
    ("before_after", "QRA5 op 50, the circlips - what needs doing before it?",
     {"all": ["Press wheel bearings", "Fit locking balls"], "none": ["Press dust cap", "Release force check"]}),
    # times
    ("times", "How long is the whole HCT4 job, all steps added up?",
     {"pattern": r"\b405\b|\b6\.75 ?min|\b6 ?min(ute)?s? (and )?45"}),
    ("times", "how long does the pull test on the hitch coupler take", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "On HCT4 step 6, screwing on the strap bracket, how many seconds is that?",
     {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "Total time for the seat clamp SCL3?", {"pattern": r"\b225\b|\b3\.75 ?min|\b3 ?min(ute)?s? (and )?45"}),
    ("times", "scl3 step 3, how long should that take me?", {"pattern": r"\b35\b"}),
    ("times", "How long do I spend pressing the wheel bearings on QRA5?", {"pattern": r"\b50\b"}),
    ("times", "What's the total assembly time for QRA5?", {"pattern": r"\b220\b|\b3 ?min(ute)?s? (and )?40"}),
    # counts
    ("counts", "How many steps is the HCT4 coupler?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many operations are there in scl3", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does TBJ8 need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct part numbers are in QRA5?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "If I count each tool once, how many tools does the QRA5 axle take?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many steps does the tow bar joint have?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Which products use the torque wrench?",
     {"pattern": has("hct4", "scl3", "tbj8"), "none": ["QRA5"]}),
    ("products_using", "I've only got one arbor press - which of the products need it?",
     {"pattern": has("hct4", "tbj8", "qra5"), "none": ["SCL3"]}),
    ("products_using", "where is the pin punch used, which products?",
     {"pattern": has("hct4", "tbj8"), "none": ["SCL3", "QRA5"]}),
    ("products_using", "Which assemblies need the force gauge?",
     {"pattern": has("scl3", "qra5"), "none": ["HCT4", "TBJ8"]}),
    ("products_using", "The M5 screws, which products take them?",
     {"pattern": has("hct4", "scl3"), "none": ["TBJ8", "QRA5"]}),
    ("products_using", "I have a box of the retaining circlips here, what products are they for?",
     {"pattern": has("tbj8", "qra5"), "none": ["HCT4", "SCL3"]}),
    # loose_step
    ("loose_step", "HCT4: which step is the one where you tap the socket insert into the cup?",
     {"pattern": r"insert ball socket|\bstep 3\b"}),
    ("loose_step", "What tool do I use on the seat clamp for the bit where the lever gets riveted on?",
     {"all": ["rivet press"]}),
    ("loose_step", "On the tow bar joint, the bit where you pump the grease in - what part goes in at that point?",
     {"ids": ["p6987"]}),
    ("loose_step", "QRA5: the step where the little balls drop into the holes, how long is it?",
     {"pattern": r"\b35\b"}),
    ("loose_step", "for scl3, when the sticker goes on, which step number is that?",
     {"pattern": r"\b7\b|\bseventh\b"}),
    ("loose_step", "On TBJ8, what do I use for swinging the joint around to check it for play?",
     {"all": ["angle gauge"]}),
    # part_ref
    ("part_ref", "what is p6963 for?", {"all": ["locking pin"]}),
    ("part_ref", "how many of part p6994 do I need?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "Where does p6971 go?", {"pattern": r"grip pad"}),
    ("part_ref", "How many p6984 circlips does the tow bar joint take?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p6985, what is it and which step uses it?", {"all": ["fork clamp bolt", "Tighten fork bolt"]}),
    # refuse
    ("refuse", "What torque do I set for the fork bolt on TBJ8?", {"refuse": True}),
    ("refuse", "How long does greasing the tow bar joint take?", {"refuse": True}),
    ("refuse", "roughly how long will the whole TBJ8 take me to build?", {"refuse": True}),
    ("refuse", "What kind of grease should I put in the tow bar joint?", {"refuse": True}),
    ("refuse", "Who supplies the wheel bearings for QRA5?", {"refuse": True}),
    ("refuse", "What does the child seat clamp cost?", {"refuse": True}),
    ("refuse", "What's the first step for the bike trailer brake cable kit?", {"refuse": True}),
    ("refuse", "What release force is the QRA5 button supposed to reach, in newtons?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
