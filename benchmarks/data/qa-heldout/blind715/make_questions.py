"""Write questions.jsonl of the blind715 held-out set (run from this folder). Facts from docs/ as kb show reads them."""

import json
from pathlib import Path

PSL7_TOOLS = ["lid fixture", "O-ring cone", "arbor press", "torque driver", "window press", "vacuum leak tester",
              "label printer"]
SWH8_TOOLS = ["hinge fixture", "arbor press", "spring hook", "snap fixture", "torque driver", "swing gauge"]
CLL4_TOOLS = ["lid fixture", "O-ring cone", "vent wrench", "knob press", "label printer", "inspection lamp"]
WDH5_TOOLS = ["hinge fixture", "arbor press", "pin pusher", "torque driver", "swing gauge"]
PSL7_PARTS = [f"p{n}" for n in range(17260, 17268)]
SWH8_PARTS = ["p17268", "p17269", "p17270", "p17271", "p17272", "p17265"]
CLL4_PARTS = ["p17273", "p17261", "p17274", "p17275", "p17267"]
WDH5_PARTS = ["p17276", "p17277", "p17278", "p17279", "p17265"]


def users(yes, no):
    return {"all": yes, "none": no}


Q = [
    # first_last
    ("first_last", "What's the opening operation on the bayonet strainer lid PSL7?", {"all": ["Load lid shell"]}),
    ("first_last", "which job closes out PSL7", {"all": ["Apply label"]}),
    ("first_last", "SWH8 - where does the assembly start?", {"all": ["Clamp weir flap"]}),
    ("first_last", "Last thing done on the skimmer weir hinge before it leaves the bench?", {"all": ["Swing test"]}),
    ("first_last", "On CLL4, what do the operators finish with?", {"all": ["Visual check"]}),
    ("first_last", "first step of WDH5 please", {"all": ["Mount hinge base"]}),
    # product_tools
    ("product_tools", "Which tools do I need to build a PSL7?", {"all": PSL7_TOOLS}),
    ("product_tools", "Tool list for the skimmer weir hinge SWH8", {"all": SWH8_TOOLS}),
    ("product_tools", "What equipment goes into making the vented strainer lid CLL4?", {"all": CLL4_TOOLS}),
    ("product_tools", "Give me every tool used on WDH5.", {"all": WDH5_TOOLS}),
    ("product_tools", "For costing the bayonet strainer lid, what tooling has to be at the station?",
     {"all": PSL7_TOOLS}),
    # product_parts
    ("product_parts", "List the part numbers on the PSL7 bill of materials.", {"ids": PSL7_PARTS}),
    ("product_parts", "Which parts go into the skimmer weir hinge?", {"ids": SWH8_PARTS}),
    ("product_parts", "what components does CLL4 consume", {"ids": CLL4_PARTS}),
    ("product_parts", "Parts needed for one weir door hinge WDH5?", {"ids": WDH5_PARTS}),
    # before_after
    ("before_after", "On PSL7, what has to be done directly before the viewing window gets seated?",
     {"all": ["Screw in air bleed valve", "Fasten handle"], "none": ["Leak test", "Apply label"]}),
    ("before_after", "What comes straight after Press bayonet ring on PSL7?",
     {"all": ["Fasten handle"], "none": ["Leak test", "Apply label"]}),
    ("before_after", "Before the PSL7 leak test can start, which operations must be complete, all the way back?",
     {"all": ["Load lid shell", "Fit O-ring", "Press bayonet ring", "Screw in air bleed valve", "Fasten handle",
              "Seat viewing window"], "none": ["Apply label"]}),
    ("before_after", "SWH8: what does Screw hinge bracket wait on directly?",
     {"all": ["Wind torsion spring", "Snap in float block"], "none": ["Swing test"]}),
    ("before_after", "Once the weir flap is clamped on SWH8, which steps come directly after it?",
     {"all": ["Press hinge pin", "Snap in float block"], "none": ["Swing test"]}),
    ("before_after", "After the door pin goes in on WDH5, what's the next step?",
     {"all": ["Fasten door plate"], "none": ["Function check"]}),
    ("before_after", "In the CLL4 sequence, which step sits right before Apply label?",
     {"all": ["Mount lock knobs"], "none": ["Visual check"]}),
    # times
    ("times", "How long does the leak test on PSL7 take?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "Total assembly time for one PSL7?", {"pattern": r"\b355\b"}),
    ("times", "What's the time for step 5 of SWH8?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "skimmer weir hinge, total work content in seconds?", {"pattern": r"\b385\b"}),
    ("times", "On WDH5, pressing the bushings plus inserting the door pin - how many seconds is that together?",
     {"pattern": r"\b90\b"}),
    ("times", "What does the full WDH5 cycle add up to?", {"pattern": r"\b250\b"}),
    ("times", "If I add the O-ring fitting and the bayonet ring press on PSL7, what time do I get?",
     {"pattern": r"\b75\b"}),
    # counts
    ("counts", "How many steps is the PSL7 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does SWH8 use?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "number of operations on the vented strainer lid", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many M4 screws go into one WDH5?", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "How many distinct part numbers are on PSL7?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many tools are needed for the weir door hinge in total?", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using
    ("products_using", "Which products use the arbor press?", users(["PSL7", "SWH8", "WDH5"], ["CLL4"])),
    ("products_using", "Where is the label printer needed?", users(["PSL7", "CLL4"], ["SWH8", "WDH5"])),
    ("products_using", "Which of our products take the M4 stainless screws p17265?",
     users(["PSL7", "SWH8", "WDH5"], ["CLL4"])),
    ("products_using", "what products need the swing gauge", users(["SWH8", "WDH5"], ["PSL7", "CLL4"])),
    ("products_using", "The lid O-ring p17261 - which products is it fitted to?",
     users(["PSL7", "CLL4"], ["SWH8", "WDH5"])),
    ("products_using", "Which products run through the hinge fixture?", users(["SWH8", "WDH5"], ["PSL7", "CLL4"])),
    # loose_step
    ("loose_step", "On PSL7, how long is the bit where the clear window gets pushed into the dome?",
     {"pattern": r"\b50\b"}),
    ("loose_step", "What tool do they use on SWH8 when the foam float gets clipped in?", {"all": ["snap fixture"]}),
    ("loose_step", "In CLL4, which step is the one where the knobs are pushed onto the studs?",
     {"pattern": r"Mount lock knobs|step 4|\b4\b"}),
    ("loose_step", "WDH5: screwing the plate on - how long does that take?", {"pattern": r"\b90\b|1\.5 min"}),
    ("loose_step", "On the skimmer hinge, which part goes in when the spring gets wound on?", {"ids": ["p17270"]}),
    ("loose_step", "For PSL7, what tool presses on the ring with the twist-lock lugs?", {"all": ["arbor press"]}),
    # part_ref
    ("part_ref", "What is p17266 used for?", {"all": ["viewing window"]}),
    ("part_ref", "How many of p17265 go into a PSL7?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "p17277 - which product and which step use it?", {"all": ["WDH5", "Press bushings"]}),
    ("part_ref", "how many p17275 per CLL4 lid", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "What's p17263?", {"all": ["air bleed valve"]}),
    # refuse
    ("refuse", "What torque is the driver set to for the PSL7 handle screws?", {"refuse": True}),
    ("refuse", "What's the unit cost of the vented strainer lid CLL4?", {"refuse": True}),
    ("refuse", "How long does the visual check on CLL4 take?", {"refuse": True}),
    ("refuse", "Who supplies the torsion spring for SWH8?", {"refuse": True}),
    ("refuse", "What vacuum level does the PSL7 leak test pull?", {"refuse": True}),
    ("refuse", "How many WDH5 hinges do we build per shift?", {"refuse": True}),
    ("refuse", "What text is printed on the PSL7 product label?", {"refuse": True}),
    ("refuse", "Which grease goes on the WDH5 bushings?", {"refuse": True}),
]

if __name__ == "__main__":
    here = Path(__file__).resolve().parent
    with open(here / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
