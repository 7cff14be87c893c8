"""Write questions.jsonl of the blind508 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

QPH7_TOOLS = ["holder fixture", "arbor press", "circlip pliers", "torque wrench", "basket pusher", "flow test rig"]
KSV3_TOOLS = ["valve vise", "assembly tweezers", "arbor press", "stem guide", "torque wrench", "hex key",
              "leak test rig"]
ZBP5_TOOLS = ["holder fixture", "circlip pliers", "torque wrench", "basket pusher", "inspection lamp"]
QPH7_PARTS = [f"p138{n}" for n in range(20, 28)]
KSV3_PARTS = ["p13824"] + [f"p138{n}" for n in range(30, 39)]
ZBP5_PARTS = ["p13822", "p13823", "p13824", "p13826", "p13828", "p13829", "p13839"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building a QPH7?", {"all": ["Clamp filter holder"]}),
    ("first_last", "Which op closes out the KSV3 routing?", {"all": ["Leak test"]}),
    ("first_last", "On the ZBP5 bottomless handle, what do we start with?",
     {"all": ["Clamp holder"], "none": ["Visual inspection"]}),
    ("first_last", "last operation for the spouted portafilter qph7?", {"all": ["Flow check"]}),
    ("first_last", "ksv3 - which operation comes first?", {"all": ["Fix valve body"]}),
    ("first_last", "Where does the ZBP5 sequence end, what's the last job on it?", {"all": ["Visual inspection"]}),
    # product_tools
    ("product_tools", "List every tool I need to equip a station for QPH7.", {"all": QPH7_TOOLS}),
    ("product_tools", "Which tools does the steam wand ball valve call for?", {"all": KSV3_TOOLS}),
    ("product_tools", "what tooling do we have to buy for ZBP5", {"all": ZBP5_TOOLS}),
    ("product_tools", "Do we need an arbor press anywhere on the ZBP5 line?", {"yes": False}),
    ("product_tools", "Is a torque wrench needed to build QPH7?", {"yes": True}),
    # product_parts
    ("product_parts", "Give me the full parts list for QPH7.", {"ids": QPH7_PARTS}),
    ("product_parts", "What part numbers go into one KSV3 valve?", {"ids": KSV3_PARTS}),
    ("product_parts", "Which parts get used up building a single ZBP5?", {"ids": ZBP5_PARTS}),
    ("product_parts", "Apart from the base filter holder, which parts does QPH7 take?", {"ids": QPH7_PARTS[1:]}),
    # before_after
    ("before_after", "What has to be finished before the filter basket can go into the QPH7 holder?",
     {"all": ["Press spout insert", "Fit basket spring"], "none": ["Screw handle stud", "Mount wooden grip"]}),
    ("before_after", "Once the handle stud is screwed in on QPH7, what comes next?",
     {"all": ["Mount wooden grip"], "none": ["Insert filter basket", "Fit basket spring", "Press spout insert"]}),
    ("before_after", "KSV3: which ops have to be done before the gland nut can be tightened?",
     {"all": ["Press seat rings", "Insert valve stem"], "none": ["Mount lever", "Attach steam wand", "Leak test"]}),
    ("before_after", "what follows tightening the gland nut on the ksv3?",
     {"all": ["Mount lever", "Attach steam wand"], "none": ["Insert valve ball", "Press seat rings"]}),
    ("before_after", "Can the KSV3 leak test be started before the steam wand is attached?", {"yes": False}),
    ("before_after", "On ZBP5, which step comes right after the basket spring is fitted?",
     {"all": ["Screw handle stud"], "none": ["Clamp holder"]}),
    ("before_after", "Trace back everything that has to happen before the lever gets mounted on KSV3.",
     {"all": ["Fix valve body", "Insert valve ball", "Press seat rings", "Insert valve stem", "Tighten gland nut"],
      "none": ["Attach steam wand", "Leak test"]}),
    # times
    ("times", "How long does step 4 of QPH7 take?", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "Total assembly time for one QPH7 handle?", {"pattern": r"\b320\b"}),
    ("times", "KSV3 cycle time if you add up all the ops?", {"pattern": r"\b300\b|\b5\s*min"}),
    ("times", "How many seconds is the leak test on KSV3?", {"pattern": r"\b90\b"}),
    ("times", "how long does it take to press the seat rings into the ksv3 body", {"pattern": r"\b40(\.0)?\s*(s\b|sec)"}),
    ("times", "What's the time allowed for the flow check on QPH7?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "On KSV3, what do the two torque wrench operations take together?", {"pattern": r"\b80\b"}),
    # counts
    ("counts", "How many operations are in the QPH7 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Number of steps for KSV3?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many distinct tools does ZBP5 need?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many different part numbers does the KSV3 use?", {"pattern": r"\b10\b|\bten\b"}),
    ("counts", "Counting quantities, how many individual pieces go into one KSV3, valve body included?",
     {"pattern": r"\b12\b|\btwelve\b"}),
    ("counts", "how many tools does the QPH7 station need in total", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "Which products use the torque wrench?", {"all": ["QPH7", "KSV3", "ZBP5"]}),
    ("products_using", "Besides QPH7, where else is the arbor press used?", {"all": ["KSV3"], "none": ["ZBP5"]}),
    ("products_using", "Which products need the thread locker p13824?", {"all": ["QPH7", "KSV3", "ZBP5"]}),
    ("products_using", "Which of our products take the basket spring p13822?",
     {"all": ["QPH7", "ZBP5"], "none": ["KSV3"]}),
    ("products_using", "What products is the holder fixture used for?", {"all": ["QPH7", "ZBP5"], "none": ["KSV3"]}),
    ("products_using", "which products use a hex key?", {"all": ["KSV3"], "none": ["QPH7", "ZBP5"]}),
    # loose_step
    ("loose_step", "In QPH7, which step is the one where the spout gets pressed in, and with what tool?",
     {"all": ["Press spout insert", "arbor press"]}),
    ("loose_step", "what tool do they use on KSV3 when the wand tube gets screwed on", {"all": ["torque wrench"]}),
    ("loose_step", "On ZBP5, the step where the handle grip goes on: which parts does it take?",
     {"ids": ["p13829", "p13826"]}),
    ("loose_step", "What part goes in during the KSV3 step where the ball is dropped into its seat?",
     {"ids": ["p13831"]}),
    ("loose_step", "For QPH7, when water is run through to check the spouts, what equipment is used?",
     {"all": ["flow test rig"]}),
    ("loose_step", "On the steam valve, the part where the stem goes in with its O-rings: how long is that?",
     {"pattern": r"\b30(\.0)?\s*(s\b|sec)"}),
    # part_ref
    ("part_ref", "What is p13835 used for?", {"all": ["gland nut"]}),
    ("part_ref", "How many of p13832 go into one valve?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which step installs p13827, and on which product?", {"all": ["Insert filter basket", "QPH7"]}),
    ("part_ref", "p13826 - what is it and which products use it?", {"all": ["end nut", "QPH7", "ZBP5"]}),
    ("part_ref", "what's p13839?", {"all": ["precision basket"]}),
    # refuse
    ("refuse", "How long does it take to build a ZBP5?", {"refuse": True}),
    ("refuse", "What torque setting is specified for the handle stud on QPH7?", {"refuse": True}),
    ("refuse", "What's the unit cost of the walnut grip?", {"refuse": True}),
    ("refuse", "Which supplier makes the PTFE seat rings for KSV3?", {"refuse": True}),
    ("refuse", "How many seconds does the visual inspection on ZBP5 take?", {"refuse": True}),
    ("refuse", "What leak rate is acceptable in the KSV3 leak test?", {"refuse": True}),
    ("refuse", "How many QPH7 handles do we build per shift?", {"refuse": True}),
    ("refuse", "What's the first step for the milk frother MFX2?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
