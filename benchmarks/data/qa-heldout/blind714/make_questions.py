"""Write questions.jsonl of the blind714 held-out set (run from this folder): python make_questions.py

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids):
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "".join(rf"(?=[\s\S]*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "I've got a fresh casting on the DAB8 bench. What's the very first thing that happens to it?",
     {"all": ["Clamp bracket body"]}),
    ("first_last", "When an FSP3 floor spring pivot is nearly done, which operation is the last one it goes through?",
     {"all": ["Leak test"]}),
    ("first_last", "GRS5 slider - which op closes out the build?", {"all": ["Roll check"]}),
    ("first_last", "Starting an FSA7 strap pivot from nothing, where do I begin?", {"all": ["Set base plate"]}),
    ("first_last", "What's the final job on the door closer arm bracket before it leaves the cell?",
     {"all": ["Swing test"]}),
    ("first_last", "Which operation opens the FSP3 routing sheet?", {"all": ["Place pivot housing"]}),
    # product_tools
    ("product_tools", "I'm packing the tool trolley to rebuild DAB8 brackets on site. Which tools does the whole routing call for?",
     {"all": ["bracket fixture", "bushing press", "spindle guide", "rubber mallet", "torque screwdriver",
              "grease gun", "swing test rig"]}),
    ("product_tools", "List every tool the FSP3 floor spring pivot needs, start to finish.",
     {"all": ["housing nest", "bushing press", "spindle guide", "seal press", "torque screwdriver",
              "oil dispenser", "leak tester"]}),
    ("product_tools", "For the guide rail slider GRS5, what equipment has to be at the station?",
     {"all": ["bracket fixture", "bushing press", "circlip pliers", "rubber mallet", "torque screwdriver",
              "test rail"]}),
    ("product_tools", "Which tools do I need to put an FSA7 together?",
     {"all": ["housing nest", "bushing press", "circlip pliers", "torque screwdriver", "grease gun",
              "rotation gauge"]}),
    ("product_tools", "Does anyone use a grease gun while building a GRS5?", {"yes": False}),
    # product_parts
    ("product_parts", "Customer wants a full spares kit for one DAB8 arm bracket. Which part numbers go into it?",
     {"ids": ["p17240", "p17241", "p17242", "p17243", "p17244", "p17245"]}),
    ("product_parts", "What parts are consumed building one FSP3?",
     {"ids": ["p17245", "p17246", "p17247", "p17248", "p17249", "p17250", "p17251"]}),
    ("product_parts", "Give me the bill of material for the GRS5 slider, part numbers please.",
     {"ids": ["p17244", "p17245", "p17252", "p17253", "p17254", "p17255", "p17256"]}),
    ("product_parts", "Which parts end up in a finished FSA7 strap pivot?",
     {"ids": ["p17247", "p17255", "p17257", "p17258", "p17259"]}),
    # before_after
    ("before_after", "Before I can screw the cover plate down on a DAB8, which operations have to be finished directly ahead of it?",
     {"all": ["Insert arm spindle", "Mount slide block"], "none": ["Lubricate arm pivot", "Swing test"]}),
    ("before_after", "On FSP3 the top cap is waiting for what, exactly?",
     {"all": ["Insert pivot spindle", "Press shaft seal"], "none": ["Fill hydraulic oil", "Leak test"]}),
    ("before_after", "GRS5: what has to be done before the rubber stop buffers can be pushed in?",
     {"all": ["Clamp slider body"], "none": ["Press roller axle", "Fit guide roller", "Screw cover plate", "Roll check"]}),
    ("before_after", "Once the pivot bushing is pressed into the DAB8 bracket eye, what's the next operation on that branch?",
     {"all": ["Insert arm spindle"], "none": ["Mount slide block"]}),
    ("before_after", "On the FSA7, what comes straight after the door strap is bolted on?",
     {"all": ["Grease pin"], "none": ["Fit pivot pin"]}),
    ("before_after", "Everything that must be complete before the FSP3 leak test can start?",
     {"all": ["Place pivot housing", "Press thrust bearing", "Insert pivot spindle", "Press shaft seal",
              "Screw top cap", "Fill hydraulic oil"]}),
    ("before_after", "After the shaft seal goes into the FSP3 housing, which step follows it?",
     {"all": ["Screw top cap"], "none": ["Insert pivot spindle"]}),
    # times
    ("times", "How long is step 3 on the DAB8 routing?", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "If I add up the whole FSP3 routing, what's the total work content?", {"pattern": r"\b385\b"}),
    ("times", "On FSA7, how long is allowed for pushing the pin through the bearing and clipping it?",
     {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "Total assembly time for one door closer arm bracket DAB8?", {"pattern": r"\b370\b"}),
    ("times", "How much time is booked for filling the oil on FSP3?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "What does a complete FSA7 take, all steps together?", {"pattern": r"\b405\b|\b6\.75 ?min"}),
    ("times", "How many seconds does greasing the arm pivot take on DAB8?", {"pattern": r"\b20\b"}),
    # counts
    ("counts", "How many steps are in the DAB8 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Count of operations for the FSA7 strap pivot?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does the FSP3 line use?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Number of distinct tools needed for a GRS5?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different part numbers go into the FSA7?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many distinct parts does the DAB8 bracket have?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "We only have one bracket fixture left. Which products need it?",
     {"pattern": both("DAB8", "GRS5"), "none": ["FSP3", "FSA7"]}),
    ("products_using", "Which products are built in the housing nest?",
     {"pattern": both("FSP3", "FSA7"), "none": ["DAB8", "GRS5"]}),
    ("products_using", "The M5 countersunk screws are on back-order - which products does that hit?",
     {"pattern": both("DAB8", "FSP3", "GRS5"), "none": ["FSA7"]}),
    ("products_using", "Which assemblies use the circlip?",
     {"pattern": both("GRS5", "FSA7"), "none": ["DAB8", "FSP3"]}),
    ("products_using", "If the grease gun breaks, which products can't be finished?",
     {"pattern": both("DAB8", "FSA7"), "none": ["FSP3", "GRS5"]}),
    ("products_using", "Where is the spindle guide used?",
     {"pattern": both("DAB8", "FSP3"), "none": ["GRS5", "FSA7"]}),
    # loose_step
    ("loose_step", "On FSP3, the bit where the seal gets pressed into its groove - what tool does that?",
     {"all": ["seal press"]}),
    ("loose_step", "DAB8, the job where the nylon block gets knocked into the channel: which tool?",
     {"all": ["rubber mallet"]}),
    ("loose_step", "GRS5 - when the roller goes onto its axle and gets clipped, which parts are used?",
     {"ids": ["p17254", "p17255"]}),
    ("loose_step", "FSA7, fastening the strap to the top of the pin: what tool do I grab?",
     {"all": ["torque screwdriver"]}),
    ("loose_step", "On FSP3, the oil filling and bleeding step - which part does it use up?", {"ids": ["p17251"]}),
    ("loose_step", "DAB8: right before they push grease in through the nipple, which operation has to be done?",
     {"all": ["Screw cover plate"], "none": ["Swing test"]}),
    # part_ref
    ("part_ref", "What is p17249 for?", {"all": ["shaft seal"]}),
    ("part_ref", "How many of p17245 go into one FSP3?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "How many p17256 does a GRS5 take?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "In which step of the FSA7 is p17258 fitted?", {"all": ["Fit pivot pin"]}),
    ("part_ref", "What's p17241 called?", {"all": ["pivot bushing"]}),
    # refuse
    ("refuse", "How long does the roll check on the GRS5 take?", {"refuse": True}),
    ("refuse", "What's the total cycle time for building one GRS5 slider?", {"refuse": True}),
    ("refuse", "What torque do the cover plate screws on the DAB8 get tightened to?", {"refuse": True}),
    ("refuse", "Which grease type goes into the FSA7 pivot pin?", {"refuse": True}),
    ("refuse", "Who supplies the thrust bearing for the FSP3?", {"refuse": True}),
    ("refuse", "How many DAB8 brackets does the cell turn out per shift?", {"refuse": True}),
    ("refuse", "What pressure is the FSP3 leak test run at?", {"refuse": True}),
    ("refuse", "What material is the door strap of the FSA7 made of?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
