"""Write questions.jsonl of the blind93 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids):
    """A pattern that needs every product ID as a whole word, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


HRC7_TOOLS = ["rubber mallet", "bearing press", "drum stand", "socket wrench", "hose clamp pliers", "leak test rig"]
BSP2_TOOLS = ["socket wrench", "hex key", "pin pliers", "rubber mallet", "flat screwdriver", "combination pliers",
              "spread test mat"]
SGN4_TOOLS = ["nest fixture", "O-ring tool", "spring tweezers", "pin press", "strap wrench", "open-end wrench",
              "leak test rig"]
WBW6_TOOLS = ["wheel fixture", "bearing press", "tyre lever", "rubber mallet", "socket wrench", "tyre inflator",
              "run-out gauge"]

Q = [
    # first_last
    ("first_last", "hose reel cart -> first op?", {"all": ["Mount axle"]}),
    ("first_last", "what do we finish the hrc7 with", {"all": ["Leak test"]}),
    ("first_last", "What's the very last thing done on the spreader BSP2?", {"all": ["Spread check"]}),
    ("first_last", "sgn4 spray gun / what gets done first", {"all": ["Place gun body"]}),
    ("first_last", "wbw6: which ops can start straight away, nothing needed before them?",
     {"all": ["Place rim half", "Press hub bearings"]}),
    ("first_last", "last step wheelbarrow wheel?", {"all": ["Final check"]}),
    # product_tools
    ("product_tools", "hrc7 -> tools?", {"all": HRC7_TOOLS}),
    ("product_tools", "Which tools do I have to put out for the broadcast spreader?", {"all": BSP2_TOOLS}),
    ("product_tools", "spray gun sgn4, tool list pls", {"all": SGN4_TOOLS}),
    ("product_tools", "wbw6 / every tool from start to finish", {"all": WBW6_TOOLS}),
    ("product_tools", "what do they press the trigger pin in with on the spray gun?", {"all": ["pin press"]}),
    # product_parts
    ("product_parts", "hose reel cart - full parts list", {"ids": [f"p{n}" for n in range(8201, 8213)]}),
    ("product_parts", "bsp2 parts?", {"ids": [f"p{n}" for n in range(8240, 8251)] + ["p8204", "p8209"]}),
    ("product_parts", "Which part numbers go into one SGN4?", {"ids": [f"p{n}" for n in range(8260, 8268)] + ["p8211"]}),
    ("product_parts", "wheelbarrow wheel -> all the parts I need to kit", {"ids": [f"p{n}" for n in range(8220, 8228)] + ["p8209"]}),
    # before_after
    ("before_after", "hrc7: what comes straight before the leak test?",
     {"all": ["Fit crank handle", "Connect inlet hose", "Attach tow handle"], "none": ["Mount axle", "Insert drum bearings"]}),
    ("before_after", "Before the crank handle can go on the hose reel cart, what all has to be finished?",
     {"all": ["Mount axle", "Insert drum bearings", "Mount hose drum"],
      "none": ["Fit wheels", "Attach tow handle", "Connect inlet hose", "Leak test"]}),
    ("before_after", "hrc7 wheels are on -> next?", {"all": ["Attach tow handle"], "none": ["Insert drum bearings", "Mount hose drum"]}),
    ("before_after", "wbw6 close rim / which ops does it wait on directly",
     {"all": ["Fit tyre and tube", "Insert hub"], "none": ["Inflate tyre", "Fit spacer tubes", "Final check"]}),
    ("before_after", "On the wheelbarrow wheel, must the tyre be inflated before the spacer tubes go in?", {"yes": False}),
    ("before_after", "spreader: flow gate is on, what's next", {"all": ["Connect control cable"], "none": ["Mount hopper", "Fit gearbox"]}),
    ("before_after", "sgn4 - everything that has to be done before the nozzle head gets screwed on",
     {"all": ["Place gun body", "Insert valve stem", "Fit valve spring"],
      "none": ["Mount trigger", "Fit quick connector", "Spray test"]}),
    # times
    ("times", "hrc7 step 6 time?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "how long to get the drum bearings into the reel cart frame", {"pattern": r"\b45\b"}),
    ("times", "Total assembly time for the hose reel cart?", {"pattern": r"\b645\b|\b10(\.75| min 45)"}),
    ("times", "wbw6 op 50 how long", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "wheelbarrow wheel, whole thing start to end = ? sec", {"pattern": r"\b345\b"}),
    ("times", "spray gun: time for screwing the nozzle on", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "How long does one SGN4 take in total?", {"pattern": r"\b450\b|\b7\.5 min"}),
    # counts
    ("counts", "how many steps in hrc7", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "bsp2 # of steps", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "sgn4 - number of operations?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "wbw6: how many different tools", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct part numbers are on the hose reel cart?", {"pattern": r"\b12\b|\btwelve\b"}),
    ("counts", "tools count for the spray gun?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "which products use the rubber mallet", {"pattern": prods("hrc7", "wbw6", "bsp2"), "none": ["sgn4"]}),
    ("products_using", "bearing press -> which products?", {"pattern": prods("hrc7", "wbw6"), "none": ["bsp2", "sgn4"]}),
    ("products_using", "Where is the leak test rig needed?", {"pattern": prods("hrc7", "sgn4"), "none": ["wbw6", "bsp2"]}),
    ("products_using", "M8 lock nuts p8209 - what products take them", {"pattern": prods("hrc7", "wbw6", "bsp2"), "none": ["sgn4"]}),
    ("products_using", "quick connector p8211 goes in which products?", {"pattern": prods("hrc7", "sgn4"), "none": ["wbw6", "bsp2"]}),
    ("products_using", "push caps: which of our products use them?", {"pattern": prods("hrc7", "bsp2"), "none": ["wbw6", "sgn4"]}),
    # loose_step
    ("loose_step", "hrc7 - the bit where it gets pressurised with water and checked for drips?", {"all": ["Leak test"]}),
    ("loose_step", "on the reel cart, which step is the drum going in between the uprights", {"all": ["Mount hose drum"]}),
    ("loose_step", "wheelbarrow wheel: the step where the two rim halves get bolted together", {"all": ["Close rim"]}),
    ("loose_step", "spreader, where does the cotter pin go in?", {"all": ["Install spinner plate"]}),
    ("loose_step", "spray gun -> which step has the thread tape?", {"all": ["Fit quick connector"]}),
    ("loose_step", "bsp2: which step hooks the cable onto the gate lever", {"all": ["Connect control cable"]}),
    # part_ref
    ("part_ref", "what is p8207 for", {"all": ["drum shaft"]}),
    ("part_ref", "how many of p8222 go into the wheel?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p8262 ?", {"all": ["O-ring"]}),
    ("part_ref", "p8242 - how many per spreader, all steps together", {"pattern": r"\b6\b|\bsix\b"}),
    ("part_ref", "Which step uses p8265?", {"all": ["Mount trigger"]}),
    # refuse
    ("refuse", "how long is the spread check on the bsp2?", {"refuse": True}),
    ("refuse", "wbw6 tyre - who supplies it?", {"refuse": True}),
    ("refuse", "scrap rate for the spray gun last month?", {"refuse": True}),
    ("refuse", "hose reel cart / which workstation number does the leak test run on", {"refuse": True}),
    ("refuse", "garden shredder -> first op?", {"refuse": True}),
    ("refuse", "What does a finished SGN4 weigh?", {"refuse": True}),
    ("refuse", "Tightening torque for the rim bolts on the wheelbarrow wheel?", {"refuse": True}),
    ("refuse", "whats the unit cost of the hose reel cart", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
