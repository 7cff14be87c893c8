"""Write questions.jsonl of the blind411 held-out set (run from this folder).

    python make_questions.py

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
Rules: HELDOUT_RULES in assemplanner/bench/qa.py.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(yes, no=()):
    """A pattern that names every product in `yes` and none in `no`, as whole words, anywhere in the answer."""
    pos = "".join(rf"(?=[\s\S]*\b{p}\b)" for p in yes)
    neg = "".join(rf"(?![\s\S]*\b{p}\b)" for p in no)
    return "^" + pos + neg


CFK8_TOOLS = ["filter nest", "basket gauge", "O-ring tool", "impeller tweezers", "torque driver", "latch press",
              "leak tester"]
HAD2_TOOLS = ["adapter nest", "O-ring tool", "arbor press", "tap seating tool", "torque driver", "union nut spanner",
              "leak tester"]
PHM3_TOOLS = ["assembly fixture", "bushing press", "shaft gauge", "torque driver", "test power supply"]
QDV6_TOOLS = ["adapter nest", "O-ring tool", "tap seating tool", "collar press", "rubber mallet", "leak tester"]

CFK8_PARTS = ["p12200", "p12201", "p12202", "p12203", "p12204", "p12205", "p12206"]
HAD2_PARTS = ["p12207", "p12208", "p12209", "p12210", "p12211", "p12213", "p12206"]
PHM3_PARTS = ["p12214", "p12215", "p12216", "p12217", "p12218", "p12206"]
QDV6_PARTS = ["p12219", "p12209", "p12211", "p12212", "p12213"]

Q = [
    # first_last
    ("first_last", "What's the very first job when you start building a CFK8?",
     {"all": ["Load canister housing"], "none": ["Leak test"]}),
    ("first_last", "Which step wraps up the HAD2 build?",
     {"all": ["Pressure test"], "none": ["Load adapter body"]}),
    ("first_last", "on the PHM3 pump head what gets done last",
     {"all": ["Spin test"], "none": ["Clamp pump housing"]}),
    ("first_last", "What does the QDV6 valve assembly begin with?",
     {"all": ["Clamp valve block"], "none": ["Pressure test"]}),
    ("first_last", "last op on cfk8?",
     {"all": ["Leak test"], "none": ["Load canister housing"]}),
    ("first_last", "For the hose adapter HAD2, which operation is done first of all?",
     {"all": ["Load adapter body"], "none": ["Pressure test"]}),
    # product_tools
    ("product_tools", "I'm setting up the bench for CFK8 filters - which tools do I have to put out?",
     {"all": CFK8_TOOLS}),
    ("product_tools", "List every tool the HAD2 hose adapter calls for.", {"all": HAD2_TOOLS}),
    ("product_tools", "What tools and fixtures are used on the PHM3?", {"all": PHM3_TOOLS}),
    ("product_tools", "tools needed for qdv6", {"all": QDV6_TOOLS}),
    ("product_tools", "Do I need to bring a torque driver for the QDV6 valve?", {"yes": False}),
    # product_parts
    ("product_parts", "I'm picking a kit for one CFK8 canister filter. Which part numbers go in it and how many of each?",
     {"ids": CFK8_PARTS}),
    ("product_parts", "What parts make up a HAD2 adapter?", {"ids": HAD2_PARTS}),
    ("product_parts", "Give me the full parts list for the PHM3 pump head, with quantities please.",
     {"ids": PHM3_PARTS}),
    ("product_parts", "Which components do I pull from stores to build one QDV6?", {"ids": QDV6_PARTS}),
    # before_after
    ("before_after", "Which steps lead straight into closing the lid on the CFK8?",
     {"all": ["Fit lid O-ring", "Screw motor head"], "none": ["Leak test", "Mount impeller"]}),
    ("before_after", "Before the motor head gets screwed down on a CFK8, what has to be done already - the whole chain, "
     "not just the step right before it?",
     {"all": ["Mount impeller", "Load canister housing"],
      "none": ["Stack media baskets", "Fit lid O-ring", "Close lid", "Leak test"]}),
    ("before_after", "Once the shut-off tap is in the HAD2 body, what's the next step?",
     {"all": ["Screw tap lever"], "none": ["Press hose barbs", "Thread union nut", "Pressure test"]}),
    ("before_after", "On HAD2, everything that has to be finished before the union nut goes on?",
     {"all": ["Load adapter body", "Fit barb O-rings", "Press hose barbs", "Insert shut-off tap", "Screw tap lever"],
      "none": ["Pressure test"]}),
    ("before_after", "QDV6: what comes right after the port O-rings are fitted?",
     {"all": ["Snap release collars"], "none": ["Fit tap levers", "Pressure test"]}),
    ("before_after", "What needs to be done before the QDV6 can go on the pressure test?",
     {"all": ["Snap release collars", "Fit tap levers"]}),
    ("before_after", "Which PHM3 step comes just before the volute cover is screwed on?",
     {"all": ["Fit rotor magnet"], "none": ["Spin test", "Clamp pump housing"]}),
    # times
    ("times", "How long does the leak test on the CFK8 take?", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "time for step 4 of the CFK8?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "What's the total build time for one HAD2 hose adapter?",
     {"pattern": r"\b225\b|\b3\.75 ?min|\b3 min(utes)? 45"}),
    ("times", "How many seconds does pressing the hose barbs take on the HAD2?", {"pattern": r"\b40\b"}),
    ("times", "How long do they allow for getting the taps into the QDV6 block?",
     {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "Add up all the QDV6 steps for me - how long is the whole assembly?",
     {"pattern": r"\b390\b|\b6\.5 ?min"}),
    ("times", "On the canister filter CFK8, how long does putting the O-ring into the lid take?",
     {"pattern": r"\b30\b"}),
    # counts
    ("counts", "How many steps are there in the CFK8 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does the PHM3 need?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many different part numbers are on a HAD2 kit?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many M4 screws do I count out for one CFK8?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "number of operations on the QDV6?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "If I add up the quantities, how many pieces go into one QDV6 altogether?",
     {"pattern": r"\b9\b|\bnine\b"}),
    # products_using
    ("products_using", "Which products get checked on the leak tester?",
     {"pattern": products(["CFK8", "HAD2", "QDV6"], ["PHM3"])}),
    ("products_using", "Which builds need the torque driver?",
     {"pattern": products(["CFK8", "HAD2", "PHM3"], ["QDV6"])}),
    ("products_using", "Where is part p12206 used - on which products?",
     {"pattern": products(["CFK8", "HAD2", "PHM3"], ["QDV6"])}),
    ("products_using", "Which assemblies take the barb O-rings p12209?",
     {"pattern": products(["HAD2", "QDV6"], ["CFK8", "PHM3"])}),
    ("products_using", "Apart from HAD2, does any other product use the tap seating tool? Which one?",
     {"pattern": products(["QDV6"], ["CFK8", "PHM3"])}),
    ("products_using", "What products is tap lever p12213 picked for?",
     {"pattern": products(["HAD2", "QDV6"], ["CFK8", "PHM3"])}),
    # loose_step
    ("loose_step", "CFK8 - the bit where the baskets get stacked in: which part and how many?",
     {"ids": ["p12201"], "pattern": r"\b3\b|\bthree\b"}),
    ("loose_step", "For the HAD2, what do I pick for the step where the lever gets screwed onto the tap?",
     {"ids": ["p12213", "p12206"]}),
    ("loose_step", "On the pump head, when the magnet is slid onto the shaft, what tool is used?",
     {"all": ["assembly fixture"]}),
    ("loose_step", "QDV6: which step is it where you knock the levers on with the mallet?",
     {"all": ["Fit tap levers"]}),
    ("loose_step", "HAD2, the step where the nut is tightened by hand - how long is it?", {"pattern": r"\b20\b"}),
    ("loose_step", "On the CFK8, when the impeller goes onto the motor shaft, what parts should I have ready?",
     {"ids": ["p12202", "p12203"]}),
    # part_ref
    ("part_ref", "what is p12217?", {"all": ["shaft bushing"]}),
    ("part_ref", "How many of p12205 go into a CFK8?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "What's p12219 for?", {"all": ["valve block"]}),
    ("part_ref", "How many p12206 screws does one PHM3 take?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "In which step is p12212 fitted?", {"all": ["Snap release collars"]}),
    # refuse
    ("refuse", "What torque do the CFK8 motor head screws get tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the media baskets?", {"refuse": True}),
    ("refuse", "What air pressure is the HAD2 tested at?", {"refuse": True}),
    ("refuse", "How long does the PHM3 spin test take?", {"refuse": True}),
    ("refuse", "What does it cost to build one CFK8?", {"refuse": True}),
    ("refuse", "What's the part number of the glue used on the QDV6?", {"refuse": True}),
    ("refuse", "How many PHM3 pump heads are built per shift?", {"refuse": True}),
    ("refuse", "At which station on the line is the QDV6 put together?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, expect in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": expect}) + "\n")


if __name__ == "__main__":
    main()
