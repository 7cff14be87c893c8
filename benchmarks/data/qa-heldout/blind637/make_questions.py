"""Write questions.jsonl of the blind637 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

HRK3_TOOLS = ["bracket fixture", "arbor press", "snap pliers", "clip applicator", "cordless screwdriver",
              "hand roller", "load tester"]
WTQ6_TOOLS = ["tilter nest", "gear tweezers", "arbor press", "grease dispenser", "cordless screwdriver",
              "wand gauge", "torque meter"]
SMB7_TOOLS = ["bracket fixture", "arbor press", "rubber mallet", "cordless screwdriver", "snap pliers",
              "inspection gauge"]
HEB5_TOOLS = ["bracket fixture", "arbor press", "snap pliers", "rivet gun", "spin gauge"]

HRK3_PARTS = ["p15960", "p15961", "p15962", "p15963", "p15964", "p15965"]
WTQ6_PARTS = ["p15964", "p15966", "p15967", "p15968", "p15969", "p15970", "p15971", "p15972"]
SMB7_PARTS = ["p15973", "p15961", "p15974", "p15964", "p15975"]
HEB5_PARTS = ["p15976", "p15977", "p15978", "p15979"]

Q = [
    # first_last
    ("first_last", "What's the first thing done on the HRK3 headrail bracket?", {"all": ["Fix bracket body"]}),
    ("first_last", "Which operation closes out the wand tilter WTQ6?", {"all": ["Torque check"]}),
    ("first_last", "how does the SMB7 assembly start", {"all": ["Clamp side plate"]}),
    ("first_last", "What are the final operations on SMB7 and on HEB5?", {"all": ["Visual check", "Spin test"]}),
    ("first_last", "what do they finish the HRK3 off with?", {"all": ["Load test"]}),
    ("first_last", "Where does the WTQ6 routing begin?", {"all": ["Seat gear housing"]}),
    # product_tools
    ("product_tools", "Which tools do I need to build the HEB5 end bracket?", {"all": HEB5_TOOLS}),
    ("product_tools", "List every tool used on the wand tilter WTQ6.", {"all": WTQ6_TOOLS}),
    ("product_tools", "What tooling does the side-mount bracket SMB7 call for?", {"all": SMB7_TOOLS}),
    ("product_tools", "Which tools do HRK3 and WTQ6 have in common?",
     {"all": ["arbor press", "cordless screwdriver"],
      "none": ["bracket fixture", "snap pliers", "gear tweezers", "load tester", "torque meter", "hand roller",
               "clip applicator", "tilter nest", "grease dispenser", "wand gauge"]}),
    ("product_tools", "what tools go into making an HRK3", {"all": HRK3_TOOLS}),
    # product_parts
    ("product_parts", "Which parts make up the HRK3?", {"ids": HRK3_PARTS}),
    ("product_parts", "Give me the part numbers for the wand tilter WTQ6.", {"ids": WTQ6_PARTS}),
    ("product_parts", "What parts does SMB7 use?", {"ids": SMB7_PARTS}),
    ("product_parts", "parts list for HEB5 please", {"ids": HEB5_PARTS}),
    ("product_parts", "Which parts are common to HRK3 and SMB7?", {"ids": ["p15961", "p15964"]}),
    # before_after
    ("before_after", "Which operations feed directly into fastening the cover screws on HRK3?",
     {"all": ["Fit locking cover", "Insert retaining clip"], "none": ["Stick spacer pad", "Load test"]}),
    ("before_after", "On the HRK3, is it OK to put the retaining clip in before the pivot bushing has been pressed?",
     {"yes": True}),
    ("before_after", "What comes right after Insert crown wheel on WTQ6?",
     {"all": ["Grease gears"], "none": ["Press wand hook", "Seat gear housing", "Insert worm gear"]}),
    ("before_after", "Everything that has to be done before the housing is closed on the WTQ6?",
     {"all": ["Seat gear housing", "Insert worm gear", "Insert crown wheel", "Press wand hook", "Grease gears"],
      "none": ["Hang tilt wand", "Torque check"]}),
    ("before_after", "Once the wand hook is pressed on (WTQ6), which operations still follow it?",
     {"all": ["Close housing", "Hang tilt wand", "Torque check"],
      "none": ["Seat gear housing", "Insert worm gear", "Insert crown wheel", "Grease gears"]}),
    ("before_after", "On SMB7, which steps come before the end cap gets clipped on?",
     {"all": ["Clamp side plate", "Press pivot bushing", "Fit extension arm", "Tighten arm screws"],
      "none": ["Visual check"]}),
    ("before_after", "what needs to be done on HEB5 before we can rivet the end plate",
     {"all": ["Place end plate", "Insert idler pulley", "Fit cord guide"], "none": ["Spin test"]}),
    # times
    ("times", "How long does op 30 take on HRK3?", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "Total assembly time of the wand tilter WTQ6?",
     {"pattern": r"\b245\b|\b4 ?min(utes?)?,? (and )?5 ?s"}),
    ("times", "How many seconds is the spin test on the HEB5?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "If I build one HRK3 and one HEB5, how much assembly time is that altogether?",
     {"pattern": r"\b580\b|\b9 ?min(utes?)?,? (and )?40"}),
    ("times", "what's the time for the bit where grease goes on the gears in WTQ6?", {"pattern": r"\b20\b"}),
    ("times", "HRK3 total work content?", {"pattern": r"\b345\b|\b5 ?min(utes?)?,? (and )?45"}),
    ("times", "How long is step 4 of the WTQ6 routing?", {"pattern": r"\b40\b"}),
    # counts
    ("counts", "How many steps are in the HRK3 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many steps does WTQ6 have, and how many does SMB7 have?",
     {"pattern": r"(\b8\b|\beight\b)[\s\S]*(\b6\b|\bsix\b)|(\b6\b|\bsix\b)[\s\S]*(\b8\b|\beight\b)"}),
    ("counts", "How many different tools does HEB5 need?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many pan-head screws go into one SMB7?", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "How many different part numbers does the WTQ6 use?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many separate tools does the SMB7 call for", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "Which products use the arbor press?", {"all": ["HRK3", "WTQ6", "SMB7", "HEB5"]}),
    ("products_using", "Where is the bracket fixture used?",
     {"all": ["HRK3", "SMB7", "HEB5"], "none": ["WTQ6"]}),
    ("products_using", "Which products need p15961?", {"all": ["HRK3", "SMB7"], "none": ["WTQ6", "HEB5"]}),
    ("products_using", "Which assemblies take the M3 pan-head screws?",
     {"all": ["HRK3", "WTQ6", "SMB7"], "none": ["HEB5"]}),
    ("products_using", "snap pliers - which products are they needed for?",
     {"all": ["HRK3", "SMB7", "HEB5"], "none": ["WTQ6"]}),
    ("products_using", "Which product needs the rivet gun?", {"all": ["HEB5"], "none": ["HRK3", "WTQ6", "SMB7"]}),
    # loose_step
    ("loose_step", "On HRK3, which op is the one where the rubber pad is rolled onto the back?",
     {"pattern": r"stick spacer pad|\bop\.? ?60\b"}),
    ("loose_step", "In the WTQ6 routing, at which step does the clear wand get hooked on?",
     {"pattern": r"hang tilt wand|\bstep 7\b"}),
    ("loose_step", "Which SMB7 step is the one where the arm gets slid into the slot of the plate?",
     {"pattern": r"fit extension arm|\bstep 3\b"}),
    ("loose_step", "On HEB5, which step puts the cord guide in, and what tool does it use?",
     {"all": ["Fit cord guide", "snap pliers"]}),
    ("loose_step", "The HRK3 step where the spring clip is pushed into the front lip - what is it and how long does it take?",
     {"all": ["Insert retaining clip"], "pattern": r"\b35\b"}),
    ("loose_step", "What tool do they use on the SMB7 when checking for burrs?", {"all": ["inspection gauge"]}),
    # part_ref
    ("part_ref", "What is p15977?", {"all": ["idler pulley"]}),
    ("part_ref", "How many of p15964 go into one WTQ6?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "what's part p15970 used for", {"all": ["grease"]}),
    ("part_ref", "Which step fits p15974 on SMB7, and with what tool?", {"all": ["Fit extension arm", "rubber mallet"]}),
    ("part_ref", "How many p15978 does a HEB5 need, and what are they?",
     {"all": ["rivet"], "pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "How long does it take to assemble one SMB7?", {"refuse": True}),
    ("refuse", "What torque are the HRK3 cover screws tightened to?", {"refuse": True}),
    ("refuse", "Which supplier makes the worm gear for the wand tilter?", {"refuse": True}),
    ("refuse", "What's the unit cost of a HEB5?", {"refuse": True}),
    ("refuse", "How long is the tilt wand on the WTQ6, in mm?", {"refuse": True}),
    ("refuse", "How heavy is the test weight used in the HRK3 load test?", {"refuse": True}),
    ("refuse", "What diameter are the rivets on HEB5?", {"refuse": True}),
    ("refuse", "What material is the HEB5 cord guide made of?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
