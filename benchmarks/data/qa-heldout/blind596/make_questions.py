"""Write questions.jsonl of the blind596 held-out set (run from this folder).

    python make_questions.py

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds as
stored; minute forms accepted where a minute answer is natural). Rules: HELDOUT_RULES in
assemplanner/bench/qa.py.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

TMJ6_PARTS = ["p15280", "p15286", "p15281", "p15282", "p15283", "p15284", "p15285"]
BAJ7_PARTS = ["p15287", "p15289", "p15288", "p15290", "p15281", "p15285"]
HGM8_PARTS = ["p15291", "p15292", "p15295", "p15293", "p15296", "p15294", "p15297"]
SGM2_PARTS = ["p15298", "p15293", "p15299", "p15295"]

Q = [
    # first_last (6)
    ("first_last", "I'm setting up the fixture station for the TMJ6 mirror arm joint. What is the very first operation on it?",
     {"all": ["Load joint housing"]}),
    ("first_last", "Once a TMJ6 joint has been put together, which operation closes out its routing?",
     {"all": ["Check swivel torque"]}),
    ("first_last", "What is the last thing that happens to a breakaway joint BAJ7 before it leaves the cell?",
     {"all": ["Breakaway test"]}),
    ("first_last", "Where does the heated glass mount HGM8 start? I need the opening operation.",
     {"all": ["Load carrier plate"]}),
    ("first_last", "Which step finishes off the HGM8 heated glass mount?",
     {"all": ["Heater resistance test"]}),
    ("first_last", "The spotter mount SGM2 goes down our line in document order. Which operation ends it?",
     {"all": ["Clean glass face"]}),

    # product_tools (5)
    ("product_tools", "I'm putting together a tool board for the TMJ6 cell. Which tools does its routing call for?",
     {"all": ["joint fixture", "arbor press", "washer loading pin", "ball loader", "torque driver", "torque gauge"]}),
    ("product_tools", "Could you list every tool the BAJ7 breakaway joint instruction mentions?",
     {"all": ["joint fixture", "arbor press", "spring hook", "alignment pin", "torque driver", "breakaway test rig"]}),
    ("product_tools", "Before we quote the HGM8 station I need the complete tooling list for the heated glass mount. What is it?",
     {"all": ["bonding nest", "laminating roller", "terminal crimper", "pad applicator", "micro tweezers",
              "glass press", "clip tool", "resistance tester"]}),
    ("product_tools", "What equipment does an operator need at hand to build one spotter glass mount SGM2?",
     {"all": ["housing nest", "pad applicator", "glass press", "terminal crimper", "resistance tester", "lint-free cloth"]}),
    ("product_tools", "We want to borrow the spring hook from the TMJ6 cell. Is a spring hook actually used anywhere in the TMJ6 routing?",
     {"yes": False}),

    # product_parts (4)
    ("product_parts", "For the kitting list, which part numbers go into a TMJ6 arm joint?",
     {"ids": TMJ6_PARTS}),
    ("product_parts", "Which parts, by number, does the BAJ7 breakaway joint consume?",
     {"ids": BAJ7_PARTS}),
    ("product_parts", "I'm checking the bill of materials for the heated glass mount HGM8. Which parts does its routing use?",
     {"ids": HGM8_PARTS}),
    ("product_parts", "What are all the parts that end up in an SGM2 spotter glass mount?",
     {"ids": SGM2_PARTS}),

    # before_after (7)
    ("before_after", "On TMJ6 the pivot shaft goes through the bushing in op 40. Which operations have to be finished before that can happen?",
     {"all": ["Press pivot bushing", "Stack friction washers"],
      "none": ["Load detent", "Tighten shoulder screw", "Check swivel torque"]}),
    ("before_after", "Once the detent is loaded on a TMJ6, what is still left to do after it?",
     {"all": ["Tighten shoulder screw", "Check swivel torque"],
      "none": ["Press pivot bushing", "Stack friction washers", "Insert pivot shaft", "Load joint housing"]}),
    ("before_after", "For BAJ7, what all has to be complete before anyone drives the shoulder screws?",
     {"all": ["Fix hinge bracket", "Press hinge bushings", "Hook breakaway springs", "Fit stop plate"],
      "none": ["Breakaway test"]}),
    ("before_after", "I'd like to hook the springs on early. On BAJ7, do the hinge bushings have to be pressed before the breakaway springs are hooked on?",
     {"yes": False}),
    ("before_after", "On the HGM8 mount, which operations come right after the heater foil is laminated?",
     {"all": ["Crimp terminals", "Apply adhesive pads"], "none": ["Fit thermistor", "Load carrier plate"]}),
    ("before_after", "Before the mirror glass gets bonded on HGM8, what needs to have been done already?",
     {"all": ["Apply adhesive pads", "Fit thermistor"],
      "none": ["Crimp terminals", "Snap retaining clips", "Heater resistance test"]}),
    ("before_after", "On the SGM2 spotter mount, which step is done just before the terminals get crimped?",
     {"all": ["Set convex glass"], "none": ["Resistance test", "Clean glass face"]}),

    # times (7)
    ("times", "How many seconds does op 30 on the TMJ6 routing take?",
     {"pattern": r"\b45\b"}),
    ("times", "What's the total work content of one TMJ6 arm joint, all operations added up?",
     {"pattern": r"\b265\b|4\s*min(ute)?s?\s*(and\s*)?25"}),
    ("times", "I'm balancing the HGM8 line. How long is step 2 there?",
     {"pattern": r"\b90\b|1\.5\s*min"}),
    ("times", "On HGM8, how long should I allow for snapping on the retaining clips?",
     {"pattern": r"\b50\b"}),
    ("times", "Adding every step together, how long does it take to build one HGM8 heated glass mount?",
     {"pattern": r"\b450\b|7\.5\s*min|7\s*min(ute)?s?\s*(and\s*)?30"}),
    ("times", "For SGM2, how long is allowed for setting the convex glass?",
     {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "What is the summed assembly time of the spotter glass mount SGM2?",
     {"pattern": r"\b190\b|3\s*min(ute)?s?\s*(and\s*)?10"}),

    # counts (6)
    ("counts", "How many operations are on the TMJ6 routing sheet?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does the TMJ6 arm joint need?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Counting distinct tools only, how many does the BAJ7 instruction use?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many steps does the heated glass mount HGM8 go through?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different part numbers appear in the HGM8 routing?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct parts does the SGM2 spotter mount have?",
     {"pattern": r"\b4\b|\bfour\b"}),

    # products_using (6)
    ("products_using", "We're short of torque drivers this week. Which products need one?",
     {"all": ["TMJ6", "BAJ7"], "none": ["HGM8", "SGM2"]}),
    ("products_using", "The glass press is going in for service. Which of our products will that hold up?",
     {"all": ["HGM8", "SGM2"], "none": ["TMJ6", "BAJ7"]}),
    ("products_using", "Which products is the M6 shoulder screw p15285 fitted to?",
     {"all": ["TMJ6", "BAJ7"], "none": ["HGM8", "SGM2"]}),
    ("products_using", "Our adhesive pad supplier changed. Which products use the adhesive pads p15293?",
     {"all": ["HGM8", "SGM2"], "none": ["TMJ6", "BAJ7"]}),
    ("products_using", "Which assemblies take the friction washers?",
     {"all": ["TMJ6", "BAJ7"], "none": ["HGM8", "SGM2"]}),
    ("products_using", "The ball loader has broken down. Which product can't be built without it?",
     {"all": ["TMJ6"], "none": ["BAJ7", "HGM8", "SGM2"]}),

    # loose_step (6)
    ("loose_step", "On HGM8 there's a bit where the little temperature sensor gets pushed into its pocket. What tool is used for that?",
     {"all": ["micro tweezers"]}),
    ("loose_step", "In the TMJ6 routing, which operation is the one where the spring and balls drop into the cross hole?",
     {"all": ["Load detent"]}),
    ("loose_step", "For BAJ7, the check where you shove the joint over until it folds and make sure it comes back: what equipment does that need?",
     {"all": ["breakaway test rig"]}),
    ("loose_step", "On HGM8, how long is the glass held down under the press?",
     {"pattern": r"\b120\b|\b2\s*min"}),
    ("loose_step", "What do operators use for the final wipe-down of the SGM2 glass?",
     {"all": ["lint-free cloth"]}),
    ("loose_step", "On TMJ6, what tool pushes the bushing into the housing bore?",
     {"all": ["arbor press"]}),

    # part_ref (5)
    ("part_ref", "I found a bin labelled p15284. What is that part and what is it used for?",
     {"all": ["detent ball"]}),
    ("part_ref", "How many of p15297 go onto one HGM8 mount?",
     {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "In which SGM2 operation is p15299 fitted?",
     {"all": ["Set convex glass"]}),
    ("part_ref", "How many friction washers p15281 does one BAJ7 take?",
     {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "What is part p15290?",
     {"all": ["stop plate"]}),

    # refuse (8)
    ("refuse", "What torque do the shoulder screws on BAJ7 get tightened to?", {"refuse": True}),
    ("refuse", "How long does the breakaway test on BAJ7 take?", {"refuse": True}),
    ("refuse", "What resistance should the HGM8 heater read at the end-of-line test?", {"refuse": True}),
    ("refuse", "Which grease do we put on the TMJ6 friction washers?", {"refuse": True}),
    ("refuse", "Who supplies the heater foil for the HGM8 mount?", {"refuse": True}),
    ("refuse", "How many TMJ6 joints does the cell turn out per shift?", {"refuse": True}),
    ("refuse", "What is the part number of the arm tube that the BAJ7 joint is mounted on?", {"refuse": True}),
    ("refuse", "What supply voltage does the heated convex glass of the SGM2 run on?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, expect in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": expect}) + "\n")


if __name__ == "__main__":
    main()
