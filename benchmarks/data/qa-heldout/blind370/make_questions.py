"""Write questions.jsonl of the blind370 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids: str) -> str:
    """A pattern that holds when every product ID appears as a whole word."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


SWX4_TOOLS = ["wheel fixture", "bearing press", "spacer pin", "grease brush", "torque wrench", "dial indicator"]
HBP8_TOOLS = ["holder nest", "insert press", "glue dispenser", "pad press", "torque wrench", "height gauge",
              "label applicator"]
ABT5_TOOLS = ["arm fixture", "rod guide", "spring hook", "torque wrench", "pin pliers", "feeler gauge", "test ramp"]
QAX3_TOOLS = ["shaft vise", "grease brush", "lever jig", "pin punch", "nut runner", "force gauge"]

Q = [
    # first_last
    ("first_last", "When a new SWX4 wheel comes to the bench, what's the very first thing you do to it?",
     {"all": ["Clamp wheel"]}),
    ("first_last", "what's the last job on the heel brake pad before it leaves the station", {"all": ["Apply wear label"]}),
    ("first_last", "ABT5 - which operation do we start with?", {"all": ["Clamp brake arm"]}),
    ("first_last", "How does the QAX3 job finish up? What's the final step?", {"all": ["Check clamping force"]}),
    ("first_last", "On the cuff-activated brake, what gets done last of all?", {"all": ["Function test"]}),
    ("first_last", "Which op opens the HBP8 routing?", {"all": ["Load brake holder"]}),
    # product_tools
    ("product_tools", "Give me every tool I need to lay out before building SWX4.", {"all": SWX4_TOOLS}),
    ("product_tools", "What tools does the HBP8 routing call for?", {"all": HBP8_TOOLS}),
    ("product_tools", "list the tooling for ABT5 please", {"all": ABT5_TOOLS}),
    ("product_tools", "Which tools will the new guy be handling over the whole QAX3 axle build?", {"all": QAX3_TOOLS}),
    ("product_tools", "Is there any step on QAX3 where the torque wrench comes out?", {"yes": False}),
    # product_parts
    ("product_parts", "What parts go into SWX4?", {"ids": ["p11520", "p11521", "p11522", "p11523", "p11524", "p11525"]}),
    ("product_parts", "Pull up the full parts list for the heel brake pad HBP8.",
     {"ids": ["p11526", "p11527", "p11528", "p11529", "p11530", "p11531"]}),
    ("product_parts", "Which part numbers make up an ABT5?",
     {"ids": ["p11532", "p11533", "p11534", "p11528", "p11530", "p11535", "p11536"]}),
    ("product_parts", "what components do I need on hand to build QAX3",
     {"ids": ["p11537", "p11524", "p11538", "p11539", "p11525"]}),
    # before_after
    ("before_after", "On SWX4, what has to be finished before the second bearing gets pressed into the wheel?",
     {"all": ["Press first bearing", "Insert bearing spacer"],
      "none": ["Grease axle bolt", "Tighten axle nut", "Check side play"]}),
    ("before_after", "Once the glue is on the pad seat of HBP8, what comes next?",
     {"all": ["Seat brake pad"], "none": ["Load brake holder", "Press insert nut"]}),
    ("before_after", "On QAX3, does the cam lever have to be in before the axle nut is run on?", {"yes": True}),
    ("before_after", "What is the nut step on QAX3 waiting on?",
     {"all": ["Grease shaft thread", "Drive lever pin"], "none": ["Check clamping force"]}),
    ("before_after", "ABT5: after the return spring is hooked on, what's the very next thing?",
     {"all": ["Bolt on brake pad"], "none": ["Insert push rod", "Clamp brake arm"]}),
    ("before_after", "What's still left to do on SWX4 once the axle bolt has been greased?",
     {"all": ["Tighten axle nut", "Check side play"], "none": ["Insert bearing spacer", "Clamp wheel"]}),
    ("before_after", "On the heel brake pad, which ops all have to be done, going all the way back, before the pad height gets checked?",
     {"all": ["Load brake holder", "Press insert nut", "Glue pad seat", "Seat brake pad", "Fit brake bolt"],
      "none": ["Apply wear label"]}),
    # times
    ("times", "How long should pressing the second bearing take on SWX4?", {"pattern": r"\b25\b"}),
    ("times", "Step 6 on SWX4, how many seconds is that?", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "What's the total build time for one SWX4?", {"pattern": r"\b275\b|\b4:35\b|\b4 ?min\w* (and )?35"}),
    ("times", "how long does gluing the pad seat take on HBP8", {"pattern": r"\b30\b"}),
    ("times", "Add up all the HBP8 op times for me, what's the total?", {"pattern": r"\b170\b|\b2:50\b|\b2 ?min\w* (and )?50"}),
    ("times", "How much time is allowed for bolting the pad onto the ABT5 arm?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "ABT5 start to finish, how long is it altogether?", {"pattern": r"\b390\b|\b6\.5 ?min|\b6:30\b|\b6 ?min\w* (and )?30"}),
    # counts
    ("counts", "How many steps are in the SWX4 routing?", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "How many different tools does HBP8 need?", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "How many operations does QAX3 have?", {"pattern": r"\b(6|six)\b"}),
    ("counts", "Count the distinct part numbers on ABT5 for me.", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "number of tools used on QAX3?", {"pattern": r"\b(6|six)\b"}),
    ("counts", "How many different parts does the QAX3 quick-release axle use?", {"pattern": r"\b(5|five)\b"}),
    # products_using
    ("products_using", "Which products use the torque wrench?", {"pattern": both("swx4", "hbp8", "abt5"), "none": ["QAX3"]}),
    ("products_using", "Where else does the grease brush get used, which products?",
     {"pattern": both("swx4", "qax3"), "none": ["HBP8", "ABT5"]}),
    ("products_using", "Which products is the rubber brake pad p11528 fitted to?",
     {"pattern": both("hbp8", "abt5"), "none": ["SWX4", "QAX3"]}),
    ("products_using", "Which of our products take the M8 brake bolt?", {"pattern": both("hbp8", "abt5"), "none": ["SWX4", "QAX3"]}),
    ("products_using", "The axle nut p11525, what products does it go on?",
     {"pattern": both("swx4", "qax3"), "none": ["HBP8", "ABT5"]}),
    ("products_using", "Which product needs the bearing press?", {"pattern": both("swx4"), "none": ["HBP8", "ABT5", "QAX3"]}),
    # loose_step
    ("loose_step", "On SWX4, which step is the one where the little tube drops into the hub between the bearings?",
     {"all": ["Insert bearing spacer"]}),
    ("loose_step", "What tool do you use on HBP8 when you push the rubber into the glued holder?",
     {"all": ["pad press"], "none": ["glue dispenser"]}),
    ("loose_step", "On ABT5, when you set the clearance between the pad and the floor, what do you measure it with?",
     {"all": ["feeler gauge"]}),
    ("loose_step", "QAX3: when the pin gets knocked through the shaft head, which tool is that done with?",
     {"all": ["pin punch"]}),
    ("loose_step", "On ABT5, the bit where the cuff link gets hooked up to the rod - what parts does that use?",
     {"ids": ["p11535", "p11536"]}),
    ("loose_step", "How long is the part on SWX4 where you spin the wheel and check it for wobble?",
     {"pattern": r"\b120\b|\b2 ?min"}),
    # part_ref
    ("part_ref", "What is p11527 for?", {"all": ["insert nut"]}),
    ("part_ref", "How many of p11521 does one SWX4 wheel need?", {"pattern": r"\b(2|two)\b"}),
    ("part_ref", "how many p11536 go into an ABT5", {"pattern": r"\b(2|two)\b"}),
    ("part_ref", "Where is p11539 used?", {"all": ["lever pin"], "pattern": r"\bqax3\b"}),
    ("part_ref", "What's part p11529?", {"all": ["contact adhesive"]}),
    # refuse
    ("refuse", "What torque setting do we use for the axle nut on SWX4?", {"refuse": True}),
    ("refuse", "Who supplies the rubber brake pads?", {"refuse": True}),
    ("refuse", "What does a QAX3 cam lever cost?", {"refuse": True}),
    ("refuse", "How long does driving the lever pin take on QAX3?", {"refuse": True}),
    ("refuse", "What durometer is the urethane wheel on SWX4?", {"refuse": True}),
    ("refuse", "How many SWX4 wheels are we supposed to build per shift?", {"refuse": True}),
    ("refuse", "What should the brake gap be set to on ABT5, in millimetres?", {"refuse": True}),
    ("refuse", "Which operators are certified to run the pad press?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
