"""Write questions.jsonl of the blind275 held-out set (run from this folder).

Expectations follow the documents in docs/ and what `kb show <ID> --json` prints (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
ALL = ["LKT3", "TOB2", "VTR6", "BTK5"]


def prods(*yes):
    """Whole-word pattern for every product in yes; the other products must not be named."""
    pat = "(?s)^" + "".join(rf"(?=.*\b{p}\b)" for p in yes)
    return {"pattern": pat, "none": [p for p in ALL if p not in yes]}


Q = [
    # first_last
    ("first_last", "Morning! When a fresh LKT3 locking tuner starts down the line, what's the very first thing we do to it?",
     {"all": ["Mount tuner housing"]}),
    ("first_last", "Once the locking tuner LKT3 is all put together, what's the last operation on its routing card before it goes in the box?",
     {"all": ["Turning torque test"]}),
    ("first_last", "I'm setting up the bench for the tune-o-matic bridge TOB2 - which operation opens the job?",
     {"all": ["Mount bridge base"]}),
    ("first_last", "What do we wrap up the TOB2 bridge with, the final step on it?",
     {"all": ["Final inspection"]}),
    ("first_last", "On the VTR6 tremolo, which operation closes out the routing sheet?",
     {"all": ["Function check"]}),
    ("first_last", "For the BTK5 bass key, where does the build begin - what's step one?",
     {"all": ["Mount key plate"]}),
    # product_tools
    ("product_tools", "Could you list every tool I need laid out on the bench to build an LKT3 from start to finish?",
     {"all": ["tuner fixture", "arbor press", "pin tweezers", "torque driver", "torque gauge"]}),
    ("product_tools", "What tools does the tune-o-matic bridge call for, all of them please?",
     {"all": ["bridge fixture", "saddle tweezers", "torque driver", "wire pliers", "stud wrench", "inspection loupe"]}),
    ("product_tools", "I'm kitting a station for the VTR6 tremolo bridge. Which tools go on it?",
     {"all": ["bridge fixture", "arbor press", "torque driver", "saddle tweezers", "spring hook", "tremolo test rig"]}),
    ("product_tools", "Which tools get used across the whole BTK5 build?",
     {"all": ["tuner fixture", "arbor press", "pin tweezers", "torque driver", "string winder"]}),
    ("product_tools", "For the bass tuning key, what's the full set of tools an operator would reach for?",
     {"all": ["tuner fixture", "arbor press", "pin tweezers", "torque driver", "string winder"]}),
    # product_parts
    ("product_parts", "What parts go into one LKT3 locking tuner? Part numbers would be grand.",
     {"ids": ["p9040", "p9041", "p9042", "p9043", "p9044", "p9045", "p9050"]}),
    ("product_parts", "Give me the bill of parts for the TOB2 bridge, with the part numbers.",
     {"ids": ["p9051", "p9052", "p9053", "p9054", "p9055"]}),
    ("product_parts", "Which part numbers do I have to pull from stores to build a VTR6 tremolo?",
     {"ids": ["p9047", "p9048", "p9050", "p9052", "p9057", "p9058"]}),
    ("product_parts", "List all the components of the bass tuning key BTK5 by part number, please.",
     {"ids": ["p9059", "p9041", "p9046", "p9049", "p9056", "p9050", "p9045"]}),
    # before_after
    ("before_after", "On the LKT3, before the locking thumbwheel can go on, which steps have to be finished right before it?",
     {"all": ["Insert string post", "Fit worm shaft"], "none": ["Press tuner button", "Turning torque test"]}),
    ("before_after", "Everything that has to be done on the locking tuner before we press the tuner button on - what's on that list?",
     {"all": ["Mount tuner housing", "Press gear bushing", "Insert string post", "Fit worm shaft",
              "Install locking thumbwheel"], "none": ["Turning torque test"]}),
    ("before_after", "Once the worm shaft is fitted in the LKT3, what's the next operation that waits on it?",
     {"all": ["Install locking thumbwheel"], "none": ["Press gear bushing", "Insert string post", "Turning torque test"]}),
    ("before_after", "For the VTR6, the arm bushing press - which operations feed directly into it?",
     {"all": ["Fit block screws", "Mount saddles"], "none": ["Hook springs", "Function check", "Mount baseplate"]}),
    ("before_after", "On the tremolo bridge, right after the sustain block gets pressed on, what comes next?",
     {"all": ["Fit block screws"], "none": ["Mount saddles", "Hook springs", "Function check"]}),
    ("before_after", "Bass key BTK5: what do we need done immediately before screwing the gear cover down?",
     {"all": ["Insert bass string post", "Fit worm gear"], "none": ["Press key button", "Stringing check"]}),
    ("before_after", "On the TOB2, what step follows straight after the saddles are dropped in?",
     {"all": ["Fit intonation screws"], "none": ["Fit retaining wire", "Final inspection", "Thread height thumbwheels"]}),
    # times
    ("times", "How long does it take to fit the worm shaft on an LKT3?",
     {"pattern": r"\b60\b|\b1 min"}),
    ("times", "Add it all up for me: what's the total assembly time of one locking tuner LKT3?",
     {"pattern": r"\b350\b"}),
    ("times", "How much time is booked for step 7 on the LKT3?",
     {"pattern": r"\b120\b|\b2 min"}),
    ("times", "Driving the intonation screws on the tune-o-matic - how long is that allowed to take?",
     {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "What's the total build time of a TOB2 bridge, all steps together?",
     {"pattern": r"\b250\b"}),
    ("times", "On the VTR6 routing, how long is op 40 supposed to take?",
     {"pattern": r"\b60\b|\b1 min"}),
    ("times", "If I build one VTR6 tremolo bridge start to finish, how many seconds of work is that in total?",
     {"pattern": r"\b275\b"}),
    # counts
    ("counts", "How many steps are there on the locking tuner's routing?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations does it take to build a TOB2?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Count the steps for me on the bass tuning key BTK5, would you?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does the VTR6 tremolo bridge need?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct tools does an LKT3 use over its whole build?",
     {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many different part numbers make up one BTK5?",
     {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Which of our products need the torque driver somewhere in the build?",
     prods("LKT3", "TOB2", "VTR6", "BTK5")),
    ("products_using", "If the arbor press goes down for maintenance, which products are stuck?",
     prods("LKT3", "VTR6", "BTK5")),
    ("products_using", "Which products get clamped in the bridge fixture?",
     prods("TOB2", "VTR6")),
    ("products_using", "We're short on saddles p9052 this week - which products use them?",
     prods("TOB2", "VTR6")),
    ("products_using", "Which builds use the M3 screws?",
     prods("LKT3", "VTR6", "BTK5")),
    ("products_using", "The pin tweezers keep walking off - which products actually need them?",
     prods("LKT3", "BTK5")),
    # loose_step
    ("loose_step", "On the LKT3, which step is it where the little button gets pushed onto the end of the worm?",
     {"pattern": r"press tuner button|step 6"}),
    ("loose_step", "On the tune-o-matic, which step is the one where the wire gets snapped over the top of the saddles?",
     {"pattern": r"fit retaining wire|step 4"}),
    ("loose_step", "On the tremolo bridge, what tool do we use for the bit where the springs get hooked into the back of the block?",
     {"all": ["spring hook"]}),
    ("loose_step", "On the bass key, which step is the one where somebody winds a test string on and feels if it turns smoothly?",
     {"pattern": r"stringing check|step 7"}),
    ("loose_step", "VTR6: which operation is the one where the bushing for the whammy arm goes into the block?",
     {"pattern": r"insert arm bushing|op 50"}),
    ("loose_step", "On the locking tuner, what tool is used when we check how stiffly the button turns at the end?",
     {"all": ["torque gauge"]}),
    # part_ref
    ("part_ref", "What's part p9053 on the TOB2 - what is it?",
     {"all": ["intonation screw"]}),
    ("part_ref", "How many of p9052 go into a single VTR6?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("part_ref", "How many p9050 screws does one LKT3 take?",
     {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "What is p9049 on the bass key?",
     {"all": ["worm gear"]}),
    ("part_ref", "At which step of the VTR6 does p9057 get fitted?",
     {"pattern": r"insert arm bushing|op 50"}),
    # refuse
    ("refuse", "How long does it take in total to assemble one BTK5 bass tuning key?", {"refuse": True}),
    ("refuse", "Who supplies the saddles for the tune-o-matic bridge?", {"refuse": True}),
    ("refuse", "What torque should the torque driver be set to for the locking thumbwheel screws on the LKT3?", {"refuse": True}),
    ("refuse", "What finish or plating does the VTR6 tremolo baseplate get - chrome, nickel, gold?", {"refuse": True}),
    ("refuse", "What does one VTR6 tremolo bridge cost us to make?", {"refuse": True}),
    ("refuse", "What string gauge should the test string be for the stringing check on the BTK5?", {"refuse": True}),
    ("refuse", "How many locking tuners can one operator turn out in a shift?", {"refuse": True}),
    ("refuse", "What spring tension are the tremolo springs on the VTR6 rated for?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q))
