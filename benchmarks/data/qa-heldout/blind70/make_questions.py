"""Write questions.jsonl of the blind70 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(yes, no=()):
    """Whole-word pattern: every product in yes named, none in no."""
    p = "(?s)^" + "".join(rf"(?=.*\b{x}\b)" for x in yes) + "".join(rf"(?!.*\b{x}\b)" for x in no)
    return {"pattern": p}


Q = [
    # first_last
    ("first_last", "What's the very first thing done when building a DIS6 door switch?", {"all": ["Load switch housing"]}),
    ("first_last", "Which operation finishes off the two-hand control unit?", {"all": ["Synchronous test"]}),
    ("first_last", "where do i start on the LCB2 bracket", {"all": ["Clamp bracket profile"]}),
    ("first_last", "Last job on the rope pull switch before it leaves the bench?", {"all": ["Tension test"]}),
    ("first_last", "What's the final step for the light curtain bracket?", {"all": ["Check alignment"]}),
    ("first_last", "thc3 - which op comes first?", {"all": ["Place base plate"]}),
    # product_tools
    ("product_tools", "What tools do I need to have at hand for the DIS6?",
     {"all": ["assembly fixture", "arbor press", "spring hook", "torque driver", "seal press", "cover fixture", "safety function tester"]}),
    ("product_tools", "List every tool used on the THC3 two-hand unit.",
     {"all": ["assembly fixture", "nut driver", "ring pliers", "torque driver", "crimping tool", "electric screwdriver", "safety function tester"]}),
    ("product_tools", "Which tooling does the light curtain bracket LCB2 call for, start to finish?",
     {"all": ["bench vise", "pillar drill", "deburring tool", "hex key", "torque driver", "pressure roller", "laser alignment tool"]}),
    ("product_tools", "I'm setting up a bench for RPS9, what tools should be on it?",
     {"all": ["assembly fixture", "arbor press", "circlip pliers", "button press", "torque wrench", "electric screwdriver", "force gauge"]}),
    ("product_tools", "Is a torque wrench needed anywhere on the DIS6?", {"yes": False}),
    # product_parts
    ("product_parts", "Give me the full parts list for DIS6.",
     {"ids": ["p6701", "p6702", "p6703", "p6704", "p6705", "p6706", "p6707", "p6708"]}),
    ("product_parts", "What parts go into a THC3?",
     {"ids": ["p6721", "p6722", "p6723", "p6724", "p6705", "p6725", "p6726", "p6727"]}),
    ("product_parts", "which components do I need to pick for one light curtain bracket",
     {"ids": ["p6741", "p6742", "p6743", "p6705", "p6744"]}),
    ("product_parts", "Bill of materials for the rope pull switch, please.",
     {"ids": ["p6761", "p6702", "p6762", "p6763", "p6764", "p6765", "p6766", "p6727"]}),
    # before_after
    ("before_after", "On DIS6, what has to be finished immediately before the cover seal gets pressed in?",
     {"all": ["Fit return spring", "Mount actuator head"], "none": ["Close cover", "Switching test"]}),
    ("before_after", "Once the actuator head is on the DIS6, what's the next operation?",
     {"all": ["Press cover seal"], "none": ["Insert contact block", "Switching test"]}),
    ("before_after", "Before I can wire the buttons on the THC3, which operations all have to be done (not just the one right before)?",
     {"all": ["Place base plate", "Mount palm buttons", "Fit guard rings", "Install relay module"], "none": ["Fit enclosure lid", "Synchronous test"]}),
    ("before_after", "Does the relay module on THC3 have to be installed before the guard rings are fitted?", {"yes": False}),
    ("before_after", "RPS9: which steps come directly before closing the lid?",
     {"all": ["Insert contact block", "Fit reset button", "Set eye bolt"], "none": ["Mount tension lever", "Tension test"]}),
    ("before_after", "What do I do on the rope pull switch right after the tension lever is mounted?",
     {"all": ["Set eye bolt"], "none": ["Insert contact block", "Fit reset button"]}),
    ("before_after", "On the light curtain bracket, what follows deburring the holes?",
     {"all": ["Insert slot nuts"], "none": ["Drill mounting holes", "Fit swivel mount"]}),
    # times
    ("times", "How long does closing the cover take on DIS6?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "What's the total assembly time for one DIS6?", {"pattern": r"\b405\b"}),
    ("times", "How much time is allowed for op 50 on the THC3?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "Total time to put a two-hand control unit together?", {"pattern": r"\b440\b"}),
    ("times", "How many seconds for fitting the lever with its circlip on RPS9?", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "what's the overall build time of the rope pull switch", {"pattern": r"\b400\b"}),
    ("times", "How long should pressing the contact block into the door interlock switch take?", {"pattern": r"\b45\b"}),
    # counts
    ("counts", "How many steps are there in the DIS6 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many palm buttons go on one THC3?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "How many slot nuts does an LCB2 take?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many different parts are in the light curtain bracket?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many lid screws do I need for the rope pull switch?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many different part numbers does the THC3 use?", {"pattern": r"\b8\b|\beight\b"}),
    # products_using
    ("products_using", "Which products need the torque driver?", products(["DIS6", "THC3", "LCB2"], ["RPS9"])),
    ("products_using", "Where is the electric screwdriver used?", products(["THC3", "RPS9"], ["DIS6", "LCB2"])),
    ("products_using", "Which assemblies get checked on the safety function tester?", products(["DIS6", "THC3"], ["LCB2", "RPS9"])),
    ("products_using", "Which of our products go into the assembly fixture at some point?", products(["DIS6", "THC3", "RPS9"], ["LCB2"])),
    ("products_using", "Which products take the M4 screws?", products(["DIS6", "THC3", "LCB2"], ["RPS9"])),
    ("products_using", "The contact block - which products is it fitted in?", products(["DIS6", "RPS9"], ["THC3", "LCB2"])),
    # loose_step
    ("loose_step", "What tool do we use for the bit where the seal gets squeezed into the cover groove on DIS6?", {"all": ["seal press"]}),
    ("loose_step", "What's the step called on thc3 where the leads from the buttons get hooked up to the relay terminals?", {"all": ["Wire buttons"]}),
    ("loose_step", "When the rubber pads are stuck onto the back of the LCB2 mount, what tool is that done with?", {"all": ["pressure roller"]}),
    ("loose_step", "How long does screwing in the rope eye bolt take on the RPS9?", {"pattern": r"\b45\b"}),
    ("loose_step", "On RPS9, where the blue button is pushed into the lid, which part number goes in?", {"ids": ["p6764"]}),
    ("loose_step", "How long is the check on DIS6 where you put the tongue in and see the contacts open?", {"pattern": r"\b120\b|\b2\s*min"}),
    # part_ref
    ("part_ref", "What is p6763 for?", {"all": ["circlip"]}),
    ("part_ref", "How many of p6742 go into the LCB2?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Which step fits part p6724?", {"all": ["Install relay module"]}),
    ("part_ref", "p6708 - what is it?", {"all": ["actuator tongue"]}),
    ("part_ref", "how many p6727 for one THC3", {"pattern": r"\b4\b|\bfour\b"}),
    # refuse
    ("refuse", "What torque are the M4 screws on the DIS6 actuator head tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the palm buttons for the THC3?", {"refuse": True}),
    ("refuse", "How long does drilling the mounting holes take on the LCB2?", {"refuse": True}),
    ("refuse", "What drill bit diameter is used for the LCB2 mounting holes?", {"refuse": True}),
    ("refuse", "What pull force is set for the RPS9 tension test?", {"refuse": True}),
    ("refuse", "How many operators are needed to run the THC3 line?", {"refuse": True}),
    ("refuse", "What's the assembly sequence for the safety mat SMT4?", {"refuse": True}),
    ("refuse", "What colour is the DIS6 actuator head?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q))
