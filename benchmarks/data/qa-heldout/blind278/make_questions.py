"""Write questions.jsonl of the blind278 held-out set (run from this folder). Expectations follow docs/ and `kb show`."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def allp(*ids):
    """Whole-word pattern: every product ID must be named (any order, across lines)."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "I've got a box of MDC6 mid clamps up on the roof. What's the very first thing your line does to them?", {"all": ["Place clamp body"]}),
    ("first_last", "Quick one on the EDC2 end clamp: which operation is the last before it's packed?", {"all": ["Visual inspection"]}),
    ("first_last", "For the tile roof hook RHK9, which step starts the build?", {"all": ["Clamp hook base"]}),
    ("first_last", "We had a hook bend on us. What's the final operation on the RHK9 hooks at your end?", {"all": ["Load test"]}),
    ("first_last", "MDC6 clamps - what do you finish them off with?", {"all": ["Pull test"]}),
    ("first_last", "Where does assembly of an EDC2 begin?", {"all": ["Mount end clamp body"]}),
    # product_tools
    ("product_tools", "I want to rebuild a few MDC6 mid clamps in the van. Which tools does the full job need?", {"all": ["clamp fixture", "bolt feeder", "spring hook", "pin press", "torque driver", "pad roller", "pull tester"]}),
    ("product_tools", "List every tool you use to put an EDC2 end clamp together, please.", {"all": ["clamp fixture", "bolt feeder", "snap fixture", "spring hook", "torque driver", "label printer", "inspection lamp"]}),
    ("product_tools", "What tooling goes into building the RHK9 roof hook?", {"all": ["hook fixture", "soft-face mallet", "torque driver", "pin press", "load test rig"]}),
    ("product_tools", "Is a spring hook used anywhere on the EDC2?", {"yes": True}),
    ("product_tools", "Do you need a label printer for the MDC6 mid clamp?", {"yes": False}),
    # product_parts
    ("product_parts", "I'm reordering spares for the MDC6 mid clamp. Which part numbers make up one clamp?", {"ids": ["p9080", "p9081", "p9082", "p9083", "p9084", "p9085"]}),
    ("product_parts", "What parts go into an EDC2 end clamp?", {"ids": ["p9087", "p9081", "p9088", "p9082", "p9084", "p9089"]}),
    ("product_parts", "Give me the full parts list of the RHK9 roof hook with bracket.", {"ids": ["p9090", "p9091", "p9092", "p9081", "p9093", "p9084", "p9083"]}),
    ("product_parts", "Does the EDC2 end clamp get an EPDM pad like the mid clamp does?", {"yes": False}),
    # before_after
    ("before_after", "On the MDC6, what has to be done right before the T-nut is threaded on?", {"all": ["Fit retaining spring", "Press grounding pins"], "none": ["Apply EPDM pad", "Pull test"]}),
    ("before_after", "Once the grounding pins are pressed into an MDC6, which operation comes next?", {"all": ["Thread T-nut"], "none": ["Apply EPDM pad", "Pull test"]}),
    ("before_after", "MDC6 question: must the retaining spring be on before the EPDM pad gets stuck on?", {"yes": True}),
    ("before_after", "On the end clamp EDC2, what follows straight after the end stop is fitted?", {"all": ["Fit retaining spring"], "none": ["Thread T-nut", "Attach size label", "Visual inspection"]}),
    ("before_after", "Which steps all have to be finished before the size label can go on an EDC2?", {"all": ["Mount end clamp body", "Insert hex bolt", "Fit end stop", "Fit retaining spring", "Thread T-nut"], "none": ["Visual inspection"]}),
    ("before_after", "RHK9: what's done just before the rail bracket is mounted?", {"all": ["Bolt hook arm"], "none": ["Press grounding pin", "Load test"]}),
    ("before_after", "After the grounding pin is pressed into the RHK9 bracket, what's still left to do?", {"all": ["Load test"], "none": ["Fit height slider", "Mount rail bracket", "Bolt hook arm"]}),
    # times
    ("times", "How long does the pull test on an MDC6 take?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "What's the time for step 4 on the MDC6?", {"pattern": r"\b40\b"}),
    ("times", "Total assembly time for one MDC6 mid clamp?", {"pattern": r"\b310\b"}),
    ("times", "On the RHK9, how long does bolting the hook arm to the base plate take?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "How long does it take in all to build one RHK9 roof hook?", {"pattern": r"\b505\b"}),
    ("times", "The load test on the RHK9 - how many seconds is that?", {"pattern": r"\b180\b"}),
    ("times", "MDC6: how long is spent screwing the T-nut on?", {"pattern": r"\b60\b|\b1 min"}),
    # counts
    ("counts", "How many steps are there in the MDC6 mid clamp routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations does the RHK9 hook go through?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Number of steps to assemble an EDC2?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different parts are in one EDC2 end clamp?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does the RHK9 build use?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many M8 hex bolts go into a single RHK9 hook?", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "Our torque driver is out for calibration. Which products need it?", {"pattern": allp("mdc6", "edc2", "rhk9")}),
    ("products_using", "Which of your products use the pin press?", {"pattern": allp("mdc6", "rhk9"), "none": ["EDC2"]}),
    ("products_using", "What products is the spring hook used on?", {"pattern": allp("mdc6", "edc2"), "none": ["RHK9"]}),
    ("products_using", "Which products take the M8 hex bolt p9081?", {"pattern": allp("mdc6", "edc2", "rhk9")}),
    ("products_using", "We're short on retaining springs p9082 - which products does that hit?", {"pattern": allp("mdc6", "edc2"), "none": ["RHK9"]}),
    ("products_using", "Where are the grounding pins p9083 used?", {"pattern": allp("mdc6", "rhk9"), "none": ["EDC2"]}),
    # loose_step
    ("loose_step", "On the MDC6, which step is the one where the rubber pad gets stuck underneath?", {"all": ["Apply EPDM pad"]}),
    ("loose_step", "EDC2 - the bit where the plastic stop clips onto the foot, what's that step called?", {"all": ["Fit end stop"]}), 
    ("loose_step", "RHK9: which operation is where they hang a weight on the hook?", {"all": ["Load test"]}),
    ("loose_step", "When the height label gets stuck on the EDC2, what tool is used?", {"all": ["label printer"]}),
    ("loose_step", "MDC6: the step where the bolt is pushed up through the slot, which number is that?", {"pattern": r"\b2\b"}),
    ("loose_step", "On the RHK9, which part goes on when the slider is slid onto the hook arm?", {"ids": ["p9091"]}),
    # part_ref
    ("part_ref", "What is p9088 for?", {"all": ["end stop"]}),
    ("part_ref", "How many of p9083 go into one MDC6?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "I found a loose p9093 in the van. What is it and which product is it from?", {"all": ["rail bracket"], "pattern": r"\brhk9\b"}),
    ("part_ref", "In which step of the MDC6 is p9085 fitted?", {"all": ["Apply EPDM pad"]}),
    ("part_ref", "What's part p9090?", {"all": ["hook base plate"]}),
    # refuse
    ("refuse", "How long does it take to build one EDC2 end clamp?", {"refuse": True}),
    ("refuse", "What torque should the T-nut on the mid clamp be tightened to on the roof?", {"refuse": True}),
    ("refuse", "Who supplies the EPDM pads for the mid clamps?", {"refuse": True}),
    ("refuse", "How many seconds does fitting the end stop on the EDC2 take?", {"refuse": True}),
    ("refuse", "Which roof tile types is the RHK9 hook rated for?", {"refuse": True}),
    ("refuse", "What's the price of a box of MDC6 mid clamps?", {"refuse": True}),
    ("refuse", "What colour is the anodising on the EDC2 end clamp?", {"refuse": True}),
    ("refuse", "Who signs off the pull test results for the MDC6?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q))
