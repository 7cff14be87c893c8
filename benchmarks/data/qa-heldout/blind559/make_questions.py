"""Write questions.jsonl of the blind559 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Products: LTH58, VPA37, ETH46 (no times), APA29.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(yes, no):
    """Whole-word pattern requiring every product in `yes`; `none` for the products that must not be named."""
    pattern = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in yes)
    return {"pattern": pattern, "none": list(no)}


LTH58_TOOLS = ["head fixture", "bellows gripper", "pin tweezers", "snap-on tool", "torque driver", "clip pliers",
               "stroke gauge"]
VPA37_TOOLS = ["adapter nest", "adapter press", "pin tweezers", "O-ring cone", "union wrench", "clip pliers",
               "stroke gauge"]
ETH46_TOOLS = ["head fixture", "motor gripper", "torque driver", "battery inserter", "snap-on tool", "clip pliers",
               "thermostat tester"]
APA29_TOOLS = ["adapter nest", "adapter press", "lever jig", "pin tweezers", "union wrench", "stroke gauge"]

Q = [
    # first_last (6)
    ("first_last", "I'm setting up the head cell for tomorrow's shift. What is the very first operation on the "
     "LTH58 thermostat head?", {"all": ["Load sensor housing"]}),
    ("first_last", "Before I print the checklist for the valve pin adapter VPA37: which operation closes out its "
     "routing?", {"all": ["Stroke check"]}),
    ("first_last", "On the electronic thermostat head ETH46, what do the operators do last, before the unit "
     "leaves the station?", {"all": ["Function test"]}),
    ("first_last", "Where does the angle pin adapter APA29 start? I mean which operation comes first.",
     {"all": ["Load angle body"]}),
    ("first_last", "Which operation finishes the LTH58 head, at the very end of the routing?",
     {"all": ["Stroke test"]}),
    ("first_last", "I want to watch ETH46 from the beginning. Which step opens its assembly process?",
     {"all": ["Load head base"]}),
    # product_tools (5)
    ("product_tools", "I have to kit out the bench for the angle pin adapter APA29. Which tools does the whole "
     "assembly call for?", {"all": APA29_TOOLS}),
    ("product_tools", "For a tool audit, could you list every tool used across all the steps of LTH58?",
     {"all": LTH58_TOOLS}),
    ("product_tools", "Our tool crib is asking for the complete tool list of the electronic thermostat head "
     "ETH46. What should I give them?", {"all": ETH46_TOOLS}),
    ("product_tools", "Which tools will I need to build the valve pin adapter VPA37 from start to finish?",
     {"all": VPA37_TOOLS}),
    ("product_tools", "The torque drivers are all at the head cell. Does any step of VPA37 actually use a torque "
     "driver?", {"yes": False}),
    # product_parts (4)
    ("product_parts", "Which part numbers go into one LTH58 thermostat head?",
     {"ids": ["p14660", "p14661", "p14662", "p14663", "p14664", "p14665", "p14666"]}),
    ("product_parts", "I'm setting up the kanban bins for ETH46. Can you give me all the part numbers it uses?",
     {"ids": ["p14665", "p14666", "p14672", "p14673", "p14674", "p14675", "p14676", "p14677"]}),
    ("product_parts", "What parts does the valve pin adapter VPA37 consume?",
     {"ids": ["p14666", "p14667", "p14668", "p14669", "p14670", "p14671"]}),
    ("product_parts", "For the angle pin adapter APA29, which parts do I have to keep in stock at the line?",
     {"ids": ["p14668", "p14669", "p14671", "p14678", "p14679"]}),
    # before_after (7)
    ("before_after", "Once the handwheel has been screwed on in LTH58, what is the next operation?",
     {"all": ["Fit locking clip"], "none": ["Stroke test"]}),
    ("before_after", "In LTH58, which operations does the handwheel screwing step wait on directly?",
     {"all": ["Insert pressure pin", "Mount setting scale"], "none": ["Fit locking clip", "Stroke test"]}),
    ("before_after", "So I know what has to be in place: on ETH46, which steps must all be done, directly or "
     "indirectly, before the display cover gets snapped on?",
     {"all": ["Load head base", "Insert gear motor", "Fit spindle", "Mount control board", "Insert batteries"],
      "none": ["Fit locking clip", "Function test"]}),
    ("before_after", "On APA29, what can be done immediately after the angle body has been loaded?",
     {"all": ["Press guide bushing", "Set deflection lever"], "none": ["Tighten union nut", "Stroke check"]}),
    ("before_after", "In the VPA37 routing, which operation follows the insertion of the transfer pin?",
     {"all": ["Fit pin O-rings"], "none": ["Stroke check", "Fit locking clip"]}),
    ("before_after", "On ETH46, once the gear motor is in, which later operations depend on it, all the way to "
     "the end of the process?",
     {"all": ["Fit spindle", "Snap display cover", "Fit locking clip", "Function test"],
      "none": ["Mount control board", "Insert batteries"]}),
    ("before_after", "Two operators share the LTH58 fixture. Does the setting scale have to be mounted before the "
     "pressure pin goes in?", {"yes": False}),
    # times (7)
    ("times", "How long does the stroke test on the LTH58 head take?", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "If I add up all the operations, what is the total assembly time for one VPA37 adapter?",
     {"pattern": r"\b210\b|\b3\.5 ?min"}),
    ("times", "How much time is planned for step 5 of the LTH58 routing?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "On APA29, how long is the bit where the deflection lever is set on its pivot?",
     {"pattern": r"\b60\b|\b1 ?min"}),
    ("times", "I'm balancing the VPA37 line. How many seconds does op 50 take?", {"pattern": r"\b35\b"}),
    ("times", "What's the whole time for the angle pin adapter APA29, from its first step to its last?",
     {"pattern": r"\b270\b|\b4\.5 ?min"}),
    ("times", "Adding up every operation of the liquid-sensor head LTH58, what total time do we get?",
     {"pattern": r"\b365\b"}),
    # counts (6)
    ("counts", "How many steps are there in the ETH46 assembly process?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many operations does the routing of the valve pin adapter VPA37 have?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does the APA29 bench need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "For the bin labels: how many distinct part numbers are used in LTH58?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "The torque driver shows up twice on ETH46, so I'm not sure: how many separate tools does that "
     "head use in total?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many steps does it take to assemble the angle pin adapter?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using (6)
    ("products_using", "We only have two stroke gauges. Which products need a stroke gauge?",
     prods(["LTH58", "VPA37", "APA29"], ["ETH46"])),
    ("products_using", "Which of our products call for clip pliers?", prods(["LTH58", "VPA37", "ETH46"], ["APA29"])),
    ("products_using", "The M3 screws are being changed to a new supplier. Which products use p14665?",
     prods(["LTH58", "ETH46"], ["VPA37", "APA29"])),
    ("products_using", "On which products is a locking clip fitted?", prods(["LTH58", "VPA37", "ETH46"], ["APA29"])),
    ("products_using", "The union wrench is going out for calibration. Which products will that hold up?",
     prods(["VPA37", "APA29"], ["LTH58", "ETH46"])),
    ("products_using", "Which products are built with a torque driver?", prods(["LTH58", "ETH46"], ["VPA37", "APA29"])),
    # loose_step (6)
    ("loose_step", "On LTH58, which step is the one where the bellows gets seated in the housing?",
     {"all": ["Fit sensor bellows"]}),
    ("loose_step", "In the ETH46 instruction, what tool do they use for putting the batteries in?",
     {"all": ["battery inserter"], "none": ["torque driver", "snap-on tool"]}),
    ("loose_step", "For VPA37, which part goes on during the bit where the O-rings are rolled onto the pin?",
     {"ids": ["p14670"]}),
    ("loose_step", "On APA29, which tool is used when the bushing is pressed into the vertical bore?",
     {"all": ["adapter press"], "none": ["pin tweezers", "lever jig"]}),
    ("loose_step", "In ETH46, what parts are needed when the control board goes onto the pillars?",
     {"ids": ["p14675", "p14665"]}),
    ("loose_step", "On LTH58, which tool do I use for clicking the scale ring onto the housing?",
     {"all": ["snap-on tool"], "none": ["torque driver", "clip pliers"]}),
    # part_ref (5)
    ("part_ref", "A bin labelled p14679 turned up at the adapter line. What is that part?",
     {"all": ["deflection lever"]}),
    ("part_ref", "How many of part p14665 does one ETH46 need?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "How many p14670 go into each VPA37?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "What is p14662 in the LTH58 head?", {"all": ["pressure pin"]}),
    ("part_ref", "Which step of ETH46 installs p14676?", {"all": ["Insert batteries"]}),
    # refuse (8)
    ("refuse", "I need a takt estimate. What is the total assembly time of the ETH46 head?", {"refuse": True}),
    ("refuse", "To what torque should the union nut on VPA37 be tightened?", {"refuse": True}),
    ("refuse", "Purchasing asked me: who supplies the liquid-filled bellows for LTH58?", {"refuse": True}),
    ("refuse", "What temperature range does the setting scale of the LTH58 head cover?", {"refuse": True}),
    ("refuse", "How long does the function test on ETH46 take?", {"refuse": True}),
    ("refuse", "What does the angle body of APA29 cost per piece?", {"refuse": True}),
    ("refuse", "What is the first step of the thermostat head RTH90?", {"refuse": True}),
    ("refuse", "Which firmware version gets flashed onto the ETH46 control board?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for category, question, expect in Q:
            fh.write(json.dumps({"category": category, "question": question, "expect": expect},
                                ensure_ascii=False) + "\n")


if __name__ == "__main__":
    main()
