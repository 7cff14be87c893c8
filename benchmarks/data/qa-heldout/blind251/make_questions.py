"""Write questions.jsonl of the blind251 held-out set (run from this folder)."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids):
    """Whole-word match of every product ID, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


CNF8_STEPS = ["Mount canister base", "Press impeller bearing", "Insert impeller", "Stack media baskets",
              "Lay sponge pads", "Seat lid O-ring", "Close pump head lid", "Leak test"]

Q = [
    # first_last
    ("first_last", "I've just been moved onto the canister filter line. On the CNF8, what's the very first "
     "thing I do at the bench, before any of the innards go in?", {"all": ["Mount canister base"]}),
    ("first_last", "Once a CNF8 canister is all put together, what's the final operation it goes through "
     "before it leaves my station?", {"all": ["Leak test"]}),
    ("first_last", "Quick one about the hang-on-back filter HOB5: how does the job start, what's operation "
     "number one?", {"all": ["Clamp filter box"]}),
    ("first_last", "For the HOB5 hang-on filters, which step wraps the whole thing up at the end?",
     {"all": ["Flow test"]}),
    ("first_last", "I keep tinkering with little pumps at home, but at work on the SBP3 submersible pump, "
     "which operation do you begin with?", {"all": ["Place pump housing"]}),
    ("first_last", "What is the last thing that happens to an SBP3 pump in its assembly sequence?",
     {"all": ["Leak test"]}),
    # product_tools
    ("product_tools", "I'm laying out my tool tray for a shift of CNF8 canister filters. Can you list every "
     "tool the whole routing calls for?", {"all": ["filter fixture", "bearing press", "impeller tweezers",
                                                   "basket fork", "media spatula", "O-ring pick",
                                                   "torque driver", "leak test tank"]}),
    ("product_tools", "Which tools do I need to have on hand to build a HOB5 hang-on-back filter from start "
     "to finish?", {"all": ["filter fixture", "motor seating tool", "impeller tweezers", "hose pliers",
                            "O-ring pick", "cartridge guide", "flow gauge"]}),
    ("product_tools", "Give me the full set of tools used across all the SBP3 submersible pump steps, "
     "please.", {"all": ["pump fixture", "stator press", "impeller tweezers", "O-ring pick", "torque driver",
                         "cup press", "leak test tank"]}),
    ("product_tools", "Does anyone ever pick up a torque driver while assembling the HOB5 filter, or is "
     "that one all snaps and pushes?", {"yes": False}),
    ("product_tools", "My bearing press is booked out tomorrow. Is it actually needed for the CNF8 "
     "canister filter?", {"yes": True}),
    # product_parts
    ("product_parts", "What parts, with their part numbers, go into one CNF8 canister filter altogether?",
     {"ids": ["p3180", "p3181", "p3182", "p3183", "p3184", "p3185", "p3186", "p3187", "p3188"]}),
    ("product_parts", "I'm kitting bins for the HOB5 hang-on-back filter. Which part numbers does it use?",
     {"ids": ["p3190", "p3191", "p3182", "p3183", "p3192", "p3193", "p3186", "p3194", "p3195"]}),
    ("product_parts", "Could you run me through the bill of parts for the SBP3 pump, every part ID?",
     {"ids": ["p3196", "p3197", "p3182", "p3183", "p3186", "p3198", "p3188", "p3199"]}),
    ("product_parts", "Which parts do the HOB5 filter and the SBP3 pump have in common? I'd like to share "
     "one bin between the two lines.", {"ids": ["p3182", "p3183", "p3186"]}),
    # before_after
    ("before_after", "On the CNF8, before I'm allowed to press the O-ring into the lid groove, which steps "
     "have to be done directly before it?", {"all": ["Insert impeller", "Lay sponge pads"],
                                            "none": ["Close pump head lid", "Leak test"]}),
    ("before_after", "Everything that has to be finished, all the way back, before the pump head lid gets "
     "screwed down on a CNF8 — what's that list?", {"all": CNF8_STEPS[:6], "none": ["Leak test"]}),
    ("before_after", "Once the canister base is sitting in the fixture on a CNF8, which operations can I "
     "move on to straight away?", {"all": ["Press impeller bearing", "Stack media baskets"],
                                   "none": ["Seat lid O-ring", "Close pump head lid", "Leak test"]}),
    ("before_after", "For the HOB5, what are the steps that immediately feed into snapping on the motor "
     "cover?", {"all": ["Fit impeller", "Mount intake tube"], "none": ["Flow test", "Insert filter cartridges"]}),
    ("before_after", "After I clamp the HOB5 filter box, what comes next? I've heard there's more than "
     "one thing you can do.", {"all": ["Insert motor unit", "Mount intake tube"],
                               "none": ["Flow test", "Insert filter cartridges", "Close motor cover"]}),
    ("before_after", "On the SBP3 line, once the front cover is screwed on, what's the next job?",
     {"all": ["Attach suction cups"], "none": ["Place pump housing", "Insert stator coil"]}),
    ("before_after", "On a HOB5, does the intake tube need to be fitted at some point before the filter "
     "cartridges are slid in?", {"yes": True}),
    # times
    ("times", "How long is allowed for step 4 on the CNF8 routing, where the baskets are stacked?",
     {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "Roughly how much work time does a whole CNF8 canister filter take if you add every step up?",
     {"pattern": r"\b435\b|7\.25\s*min"}),
    ("times", "The leak test on the canister filter seems to take forever. How long is it supposed to be "
     "on the CNF8?", {"pattern": r"\b180\b|\b3\s*min"}),
    ("times", "What's the time for seating the lid O-ring on the CNF8?", {"pattern": r"\b20\b"}),
    ("times", "On the SBP3 pump, how long should step 3 take me?", {"pattern": r"\b30\b"}),
    ("times", "What's the total assembly time for one SBP3 submersible pump?", {"pattern": r"\b340\b"}),
    ("times", "How long do I get for shoving the stator coil into the SBP3 housing?",
     {"pattern": r"\b60\b|\b1\s*min"}),
    # counts
    ("counts", "How many steps are in the CNF8 canister filter routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Just counting: how many operations does building a HOB5 take?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools will I be juggling on the SBP3 pump?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different part numbers make up the CNF8?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "How many distinct tools are called for in the HOB5 instruction?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "For the SBP3, how many different part numbers are on its parts list?",
     {"pattern": r"\b8\b|\beight\b"}),
    # products_using
    ("products_using", "Which of our products need the impeller tweezers somewhere in their assembly?",
     {"pattern": prods("CNF8", "HOB5", "SBP3")}),
    ("products_using", "Which products get a torque driver used on them?",
     {"pattern": prods("CNF8", "SBP3"), "none": ["HOB5"]}),
    ("products_using", "The leak test tank is leaking itself, ha. Which products will be held up if it's "
     "out of service?", {"pattern": prods("CNF8", "SBP3"), "none": ["HOB5"]}),
    ("products_using", "I want to swap suppliers for O-ring p3186. Which products is it built into?", {"pattern": prods("CNF8", "HOB5", "SBP3")}),
    ("products_using", "Which products use the M4 screws?", {"pattern": prods("CNF8", "SBP3"), "none": ["HOB5"]}),
    ("products_using", "If the filter fixture breaks, which products can't be started?",
     {"pattern": prods("CNF8", "HOB5"), "none": ["SBP3"]}),
    # loose_step
    ("loose_step", "On the canister filter, the bit where the rubber ring gets pushed into the lid groove — "
     "what tool do I use there?", {"all": ["O-ring pick"]}),
    ("loose_step", "For the CNF8, when the baskets get stacked into the canister, which tool is that done "
     "with?", {"all": ["basket fork"]}),
    ("loose_step", "On the HOB5, the part where the intake tube gets pushed on and the strainer snapped "
     "onto its end: what tool?", {"all": ["hose pliers"]}),
    ("loose_step", "When the suckers get pushed onto the housing feet of the SBP3, what do I use to get them on?",
     {"all": ["cup press"]}),
    ("loose_step", "The step on the HOB5 where the cartridges get slid into their slots — which step "
     "number is it?", {"pattern": r"\b6\b"}),
    ("loose_step", "On the SBP3, what tool is used when the potted coil gets pushed into the housing?",
     {"all": ["stator press"]}),
    # part_ref
    ("part_ref", "I found a bag labelled p3184 on the canister filter line. What is it?",
     {"all": ["media basket"]}),
    ("part_ref", "How many of p3188 go into one CNF8?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "What's p3199 on the SBP3, and how many of them does one pump need?",
     {"all": ["suction cup"], "pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "In which HOB5 step does p3195 get fitted?", {"all": ["Insert filter cartridges"]}),
    ("part_ref", "What is part p3181?", {"all": ["ceramic bearing"]}),
    # refuse
    ("refuse", "How long does the flow test on the HOB5 hang-on-back filter take?", {"refuse": True}),
    ("refuse", "What's the total build time of one HOB5 filter?", {"refuse": True}),
    ("refuse", "What torque should the lid screws on the CNF8 canister be tightened to?", {"refuse": True}),
    ("refuse", "What wattage is the stator coil motor in the SBP3 pump?", {"refuse": True}),
    ("refuse", "Who supplies the magnetic impellers we use on the filters?", {"refuse": True}),
    ("refuse", "What water temperature should the leak test tank be kept at for the CNF8 test?",
     {"refuse": True}),
    ("refuse", "Which adhesive goes on the HOB5 motor cover?", {"refuse": True}),
    ("refuse", "What does one media basket for the CNF8 cost?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
