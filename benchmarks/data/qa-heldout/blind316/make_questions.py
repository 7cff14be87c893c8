"""Write questions.jsonl of the blind316 held-out set (run from this folder).

Expectations follow docs/ as `kb show LDC4|PSH8|DVC7` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

LDC4_TOOLS = ["cartridge fixture", "vacuum pick-up pen", "seal press", "stem driver", "torque wrench",
              "air leak tester"]
PSH8_TOOLS = ["body nest", "seal press", "spray face jig", "spring hook", "torque wrench", "flow test bench"]
DVC7_TOOLS = ["cartridge fixture", "shuttle pusher", "spring hook", "O-ring cone", "snap fixture", "air leak tester"]
LDC4_PARTS = ["p10620", "p10621", "p10622", "p10623", "p10624", "p10625", "p10626", "p10627"]
PSH8_PARTS = ["p10628", "p10629", "p10630", "p10631", "p10632", "p10625", "p10633", "p10634", "p10627"]
DVC7_PARTS = ["p10635", "p10636", "p10637", "p10638", "p10639"]

Q = [
    # first_last
    ("first_last", "what's the very first thing you do when building an LDC4?", {"all": ["Seat cartridge housing"]}),
    ("first_last", "How does the LDC4 cartridge get finished off, what's the last job on it?", {"all": ["Leak test"]}),
    ("first_last", "where do I start on the pull-out spray head PSH8?", {"all": ["Load spray body"]}),
    ("first_last", "last thing that happens to a psh8 before it leaves the station?", {"all": ["Spray pattern test"]}),
    ("first_last", "dvc7 - which op comes first?", {"all": ["Place diverter body"]}),
    ("first_last", "And the diverter cartridge DVC7, what do we end with?", {"all": ["Function check"]}),
    # product_tools
    ("product_tools", "What tools do I need to build LDC4?", {"all": LDC4_TOOLS}),
    ("product_tools", "list every tool used on PSH8 please", {"all": PSH8_TOOLS}),
    ("product_tools", "which tools come up anywhere in the DVC7 instruction?", {"all": DVC7_TOOLS}),
    ("product_tools", "I'm setting up the bench for the mixer tap cartridge LDC4, what equipment has to be there?",
     {"all": LDC4_TOOLS}),
    ("product_tools", "what tooling does the spray head PSH8 need from start to finish?", {"all": PSH8_TOOLS}),
    # product_parts
    ("product_parts", "Which parts go into an LDC4?", {"ids": LDC4_PARTS}),
    ("product_parts", "give me all the components for the PSH8 spray head", {"ids": PSH8_PARTS}),
    ("product_parts", "what do I have to pick from the shelves to build one DVC7?", {"ids": DVC7_PARTS}),
    ("product_parts", "full parts list of the mixer tap cartridge LDC4?", {"ids": LDC4_PARTS}),
    # before_after
    ("before_after", "On LDC4, what has to be done right before the cap gets screwed on?",
     {"all": ["Press inlet seals", "Install lever stem"], "none": ["Leak test"]}),
    ("before_after", "LDC4: can I put the inlet seals in before either ceramic disc is in?", {"yes": True}),
    ("before_after", "What comes straight after the bottom disc goes into the LDC4 housing?",
     {"all": ["Place upper ceramic disc"], "none": ["Press inlet seals", "Leak test"]}),
    ("before_after", "Everything that must be finished before the back shell can be closed up on PSH8?",
     {"all": ["Load spray body", "Insert diverter valve", "Fit spray face", "Press hose connector",
              "Mount toggle button"], "none": ["Spray pattern test"]}),
    ("before_after", "psh8: once the diverter valve is pressed in, which ops can follow directly?",
     {"all": ["Fit spray face", "Mount toggle button"], "none": ["Press hose connector", "Spray pattern test"]}),
    ("before_after", "Does the hose connector on the PSH8 have to wait until the diverter valve is in?", {"yes": False}),
    ("before_after", "In the diverter cartridge DVC7, what do you do just before the end cap goes on?",
     {"all": ["Mount O-rings"], "none": ["Function check"]}),
    # times
    ("times", "How long does a whole LDC4 take to assemble?", {"pattern": r"\b340\b|\b5 min(ute)?s? (and )?40\b"}),
    ("times", "how long is step 5 on the LDC4?", {"pattern": r"\b60\b|\b1 min|\bone min"}),
    ("times", "how much time is allowed for the air leak check on the mixer tap cartridge LDC4?",
     {"pattern": r"\b120\b|\b2 min|\btwo min"}),
    ("times", "total time for one PSH8 spray head?", {"pattern": r"\b285\b|\b4 min(ute)?s? (and )?45\b"}),
    ("times", "what's the time for op 30 on the psh8?", {"pattern": r"\b40\b"}),
    ("times", "PSH8 - how many seconds does the water test at the end take?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "How long should pushing the two inlet seals into the LDC4 take me?", {"pattern": r"\b40\b"}),
    # counts
    ("counts", "How many steps are there in the LDC4 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many operations does the DVC7 have?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools are used on the PSH8?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many O-rings do I fit on one DVC7?", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "How many different part numbers does a PSH8 have?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "how many screws hold the cap on an LDC4?", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "Which products use the torque wrench?", {"all": ["LDC4", "PSH8"], "none": ["DVC7"]}),
    ("products_using", "where is the spring hook needed?", {"all": ["PSH8", "DVC7"], "none": ["LDC4"]}),
    ("products_using", "what do we build with the cartridge fixture?", {"all": ["LDC4", "DVC7"], "none": ["PSH8"]}),
    ("products_using", "which products have the stem O-ring in them?", {"all": ["LDC4", "PSH8"], "none": ["DVC7"]}),
    ("products_using", "the air leak tester, which assemblies is it used for?",
     {"all": ["LDC4", "DVC7"], "none": ["PSH8"]}),
    ("products_using", "Which products go through the flow test bench?", {"all": ["PSH8"], "none": ["LDC4", "DVC7"]}),
    # loose_step
    ("loose_step", "on the LDC4, which step is the bit where the little seals get pushed into the hot and cold holes?",
     {"all": ["Press inlet seals"]}),
    ("loose_step", "what tool do I use on LDC4 when the handle stick goes in?", {"all": ["stem driver"]}),
    ("loose_step", "PSH8: which op is it where the button gets clicked into its window, and what's its op number?",
     {"all": ["Mount toggle button"], "pattern": r"\b50\b"}),
    ("loose_step", "when you shove the hose fitting into the back end of the PSH8, what parts do I need?",
     {"ids": ["p10632", "p10625"]}),
    ("loose_step", "in the DVC7, which tool is used when the rubber rings go on?", {"all": ["O-ring cone"]}),
    ("loose_step", "DVC7: what part goes in when you push the sliding piece into the bore?", {"ids": ["p10636"]}),
    # part_ref
    ("part_ref", "what is p10629 for?", {"all": ["diverter valve"]}),
    ("part_ref", "How many of p10623 go into one cartridge?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "on the spray head, which step uses p10627?", {"all": ["Close housing shells"]}),
    ("part_ref", "what's p10638?", {"all": ["O-ring"]}),
    ("part_ref", "p10634 - what is it?", {"all": ["button spring"]}),
    # refuse
    ("refuse", "How long does it take to fit the return spring on a DVC7?", {"refuse": True}),
    ("refuse", "What's the total assembly time for the diverter cartridge DVC7?", {"refuse": True}),
    ("refuse", "what torque do the cap screws on the LDC4 get tightened to?", {"refuse": True}),
    ("refuse", "What's the pass/fail leak rate limit for the LDC4 leak test?", {"refuse": True}),
    ("refuse", "who supplies the ceramic discs for the LDC4?", {"refuse": True}),
    ("refuse", "what colour is the spray face on the PSH8?", {"refuse": True}),
    ("refuse", "How much did the flow test bench cost?", {"refuse": True}),
    ("refuse", "how many PSH8 spray heads do we build per shift?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
