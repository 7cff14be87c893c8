"""Write questions.jsonl of the blind620 held-out set (run from this folder).

Facts are those of docs/ as `kb show <ID> --json` prints them (times in seconds as stored):
WPF6 walking presser foot (Markdown): 1 Clamp foot body 20 s, 2 Press pivot pin 35 s (after 1), 3 Fit feed dogs
60 s (after 1), 4 Attach drive arm 45 s (after 2), 5 Hook return spring 30 s (after 3, 4), 6 Clip shank adapter
25 s (after 5), 7 Function check 120 s (after 6); total 335 s; parts p15680-p15686 (2 x p15682, 2 x p15684).
ZPF2 zipper presser foot (docx, no times): 1 Mount sole plate, 2 Rivet slide bar (after 1), 3 Insert guide pin
(after 1), 4 Fit slide carrier (after 2, 3), 5 Drive lock screw, 6 Clip shank adapter, 7 Slide check;
parts p15686-p15691.
BWK9 belt-driven bobbin winder (numbered text, document order): 1 Mount base plate 25, 2 Press spindle bushing 40,
3 Insert winder spindle 50, 4 Fit drive pulley 30, 5 Mount stop latch 45, 6 Fit drive belt 35, 7 Spin test 90;
total 315 s; parts p15692-p15698 and 2 x p15684.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

WPF6_TOOLS = ["foot fixture", "arbor press", "micro tweezers", "screwdriver", "spring hook", "test plate"]
ZPF2_TOOLS = ["foot fixture", "rivet press", "arbor press", "micro tweezers", "screwdriver", "test plate"]
BWK9_TOOLS = ["winder fixture", "arbor press", "circlip pliers", "rubber mallet", "screwdriver", "belt hook",
              "tachometer"]
WPF6_PARTS = ["p15680", "p15681", "p15682", "p15683", "p15684", "p15685", "p15686"]
ZPF2_PARTS = ["p15687", "p15688", "p15689", "p15690", "p15691", "p15686"]
BWK9_PARTS = ["p15692", "p15693", "p15694", "p15695", "p15696", "p15697", "p15698", "p15684"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building the WPF6 walking foot?", {"all": ["Clamp foot body"]}),
    ("first_last", "Which step closes out the ZPF2 build?", {"all": ["Slide check"]}),
    ("first_last", "bwk9 - what do the operators start with?", {"all": ["Mount base plate"]}),
    ("first_last", "last op on the walking presser foot?", {"all": ["Function check"]}),
    ("first_last", "What do WPF6 and ZPF2 each begin with?", {"all": ["Clamp foot body", "Mount sole plate"]}),
    ("first_last", "How does the BWK9 bobbin winder finish - which operation is the final one?", {"all": ["Spin test"]}),
    # product_tools
    ("product_tools", "List every tool I need at the line to build WPF6.", {"all": WPF6_TOOLS}),
    ("product_tools", "What tooling does the bobbin winder BWK9 call for?", {"all": BWK9_TOOLS}),
    ("product_tools", "Which tools are used on the zipper foot?", {"all": ZPF2_TOOLS}),
    ("product_tools", "Which tools do WPF6 and BWK9 have in common?",
     {"all": ["arbor press", "screwdriver"], "none": ["spring hook", "tachometer"]}),
    ("product_tools", "What tools are shared between the walking foot and the zipper foot?",
     {"all": ["foot fixture", "arbor press", "micro tweezers", "screwdriver", "test plate"],
      "none": ["spring hook", "rivet press"]}),
    # product_parts
    ("product_parts", "Which part numbers go into a WPF6?", {"ids": WPF6_PARTS}),
    ("product_parts", "Give me the full parts list for the BWK9 winder.", {"ids": BWK9_PARTS}),
    ("product_parts", "what parts does zpf2 consume", {"ids": ZPF2_PARTS}),
    ("product_parts", "Are there any parts the walking foot and the zipper foot both use? Which?", {"ids": ["p15686"]}),
    # before_after
    ("before_after", "On WPF6, what has to be finished before the return spring can be hooked in?",
     {"all": ["Fit feed dogs", "Attach drive arm"], "none": ["Clip shank adapter", "Function check"]}),
    ("before_after", "Does fitting the feed dogs on WPF6 have to wait for the pivot pin to be pressed?", {"yes": False}),
    ("before_after", "Can the shank adapter on the walking foot be clipped on before the drive arm is attached?",
     {"yes": False}),
    ("before_after", "ZPF2: which operations need to be done before the slide carrier goes on?",
     {"all": ["Rivet slide bar", "Insert guide pin"], "none": ["Drive lock screw", "Clip shank adapter", "Slide check"]}),
    ("before_after", "On the zipper foot, everything that depends on the guide pin going in, directly or down the line?",
     {"all": ["Fit slide carrier", "Drive lock screw", "Clip shank adapter", "Slide check"], "none": ["Rivet slide bar"]}),
    ("before_after", "BWK9: which operation comes right before the drive belt is fitted?",
     {"all": ["Mount stop latch"], "none": ["Spin test"]}),
    ("before_after", "What comes straight after clipping the shank adapter, on WPF6 and on ZPF2?",
     {"all": ["Function check", "Slide check"]}),
    # times
    ("times", "How long is step 3 of WPF6?", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "Total assembly time for one walking presser foot?", {"pattern": r"\b335\b|5 ?min(utes?)?,? (and )?35"}),
    ("times", "On the bobbin winder, how much time is allowed for stretching the belt over the pulley?",
     {"pattern": r"\b35\b"}),
    ("times", "What's the BWK9 cycle time start to finish?", {"pattern": r"\b315\b|5 ?min(utes?)?,? (and )?15"}),
    ("times", "If we build one WPF6 and one BWK9, how many seconds of work is that altogether?",
     {"pattern": r"\b650\b"}),
    ("times", "How long does the function check on the walking foot take?", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "seconds needed for step 3 of the bobbin winder?", {"pattern": r"\b50\b"}),
    # counts
    ("counts", "How many steps do ZPF2 and BWK9 have between them?", {"pattern": r"\b14\b"}),
    ("counts", "How many different tools does the BWK9 need?", {"pattern": r"\b7\b"}),
    ("counts", "How many distinct part numbers are on the ZPF2 list?", {"pattern": r"\b6\b"}),
    ("counts", "Counting quantities, how many pieces go into one WPF6?", {"pattern": r"\b9\b"}),
    ("counts", "Number of distinct tools on the walking foot line?", {"pattern": r"\b6\b"}),
    ("counts", "How many operations are there on the bobbin winder?", {"pattern": r"\b7\b"}),
    # products_using
    ("products_using", "Which products use the arbor press?", {"pattern": r"(?s)(?=.*\bWPF6\b)(?=.*\bZPF2\b)(?=.*\bBWK9\b)"}),
    ("products_using", "Where is the foot fixture used?", {"pattern": r"(?s)(?=.*\bWPF6\b)(?=.*\bZPF2\b)",
                                                           "none": ["BWK9"]}),
    ("products_using", "Which of our products need part p15684?",
     {"pattern": r"(?s)(?=.*\bWPF6\b)(?=.*\bBWK9\b)", "none": ["ZPF2"]}),
    ("products_using", "Which builds take the snap-on shank adapter?",
     {"pattern": r"(?s)(?=.*\bWPF6\b)(?=.*\bZPF2\b)", "none": ["BWK9"]}),
    ("products_using", "Which product needs the tachometer?", {"pattern": r"\bBWK9\b",
                                                                            "none": ["WPF6", "ZPF2"]}),
    ("products_using", "Which products call for micro tweezers?",
     {"pattern": r"(?s)(?=.*\bWPF6\b)(?=.*\bZPF2\b)", "none": ["BWK9"]}),
    # loose_step
    ("loose_step", "Which WPF6 step is the one where the spring goes in?", {"all": ["Hook return spring"]}),
    ("loose_step", "In ZPF2, what tool do they use when the bar gets riveted on?", {"all": ["rivet press"]}),
    ("loose_step", "BWK9 - which parts go in when the spindle is pushed through the bushing?",
     {"ids": ["p15694", "p15695"]}),
    ("loose_step", "What do we knock the pulley onto the spindle with on the bobbin winder?", {"all": ["rubber mallet"]}),
    ("loose_step", "On the zipper foot, which operation is the one that tightens the knurled screw?",
     {"all": ["Drive lock screw"]}),
    ("loose_step", "For WPF6, what part number is used where the feed dogs get set into the slots?",
     {"ids": ["p15682"]}),
    # part_ref
    ("part_ref", "What is p15697 for?", {"all": ["stop latch"]}),
    ("part_ref", "How many of p15682 go into one walking foot?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which step uses p15689?", {"all": ["Insert guide pin"]}),
    ("part_ref", "what's p15686", {"all": ["shank adapter"]}),
    ("part_ref", "How many p15684 screws do one WPF6 and one BWK9 take together?", {"pattern": r"\b4\b|\bfour\b"}),
    # refuse
    ("refuse", "How long does it take to assemble a ZPF2 zipper foot?", {"refuse": True}),
    ("refuse", "What torque are the M2 screws on the walking foot tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the drive belt for the bobbin winder?", {"refuse": True}),
    ("refuse", "What does one WPF6 cost us to make?", {"refuse": True}),
    ("refuse", "How many ZPF2 feet does the line build per shift?", {"refuse": True}),
    ("refuse", "How much time is the slide check on the zipper foot?", {"refuse": True}),
    ("refuse", "What material is the zipper foot sole plate made of?", {"refuse": True}),
    ("refuse", "What spindle speed must the BWK9 reach to pass the spin test?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
