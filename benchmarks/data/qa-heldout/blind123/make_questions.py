"""Write questions.jsonl of the blind123 held-out set (run from this folder). Rules: HELDOUT_RULES."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def has(*ids):
    """Whole-word look-ahead for every product ID, across lines."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


RSH4_TOOLS = ["assembly nest", "seal press", "gear tweezers", "nozzle inserter", "spring hook",
              "torque driver", "arc key", "flow test rig"]
PDE8_TOOLS = ["emitter fixture", "diaphragm tweezers", "seal press", "ultrasonic welder", "barb press",
              "flow test rig", "bag sealer"]
HCX7_TOOLS = ["soft-jaw vise", "O-ring pick", "magnetic pen", "sleeve press", "seal press", "torque driver",
              "leak tester"]
RSH4_PARTS = ["p1410", "p1411", "p1412", "p1413", "p1414", "p1415", "p1416"]
PDE8_PARTS = ["p1420", "p1421", "p1422", "p1423", "p1424", "p1425"]
HCX7_PARTS = ["p1430", "p1431", "p1432", "p1433", "p1434", "p1422", "p1435", "p1416"]

Q = [
    # first_last
    ("first_last", "first step on RSH4?", {"all": ["Seat riser body"]}),
    ("first_last", "what do we end the drip emitter PDE8 with", {"all": ["Bag emitter"]}),
    ("first_last", "hcx7 - whats the very last thing to do", {"all": ["Leak test"]}),
    ("first_last", "how does the rsh4 sprinkler finish off?", {"all": ["Flow test"]}),
    ("first_last", "Whats the startng operation for PDE8", {"all": ["Load emitter base"]}),
    ("first_last", "where do i begin on the hose coupler HCX7?", {"all": ["Clamp coupler body"]}),
    # product_tools
    ("product_tools", "tools for RSH4?", {"all": RSH4_TOOLS}),
    ("product_tools", "which tools do I need to build the PDE8 emitter", {"all": PDE8_TOOLS}),
    ("product_tools", "what tools does HCX7 take?", {"all": HCX7_TOOLS}),
    ("product_tools", "what tooling should be at the station for rsh4", {"all": RSH4_TOOLS}),
    ("product_tools", "tols for pde8", {"all": PDE8_TOOLS}),
    # product_parts
    ("product_parts", "parts for RSH4?", {"ids": RSH4_PARTS}),
    ("product_parts", "what parts go into a PDE8", {"ids": PDE8_PARTS}),
    ("product_parts", "list all the components of HCX7", {"ids": HCX7_PARTS}),
    ("product_parts", "which part numbers do i need to pick for the hose coupler hcx7", {"ids": HCX7_PARTS}),
    # before_after
    ("before_after", "what comes right after Fit gear drive on RSH4?",
     {"all": ["Install nozzle"], "none": ["Insert wiper seal"]}),
    ("before_after", "rsh4: everything that has to be finished before I can mount the retract spring?",
     {"all": ["Seat riser body", "Insert wiper seal", "Fit gear drive", "Install nozzle"],
      "none": ["Screw body cap", "Set arc", "Flow test"]}),
    ("before_after", "after insert o-ring on hcx7 whats next",
     {"all": ["Insert filter screen"], "none": ["Fit locking balls", "Slide release sleeve"]}),
    ("before_after", "PDE8 next step after weld cover?", {"all": ["Mount barb"], "none": ["Fit filter screen"]}),
    ("before_after", "is the leak test on HCX7 done before fasten hose tail?", {"yes": False}),
    ("before_after", "does the wiper seal have to go in before the nozzle is installed on RSH4?", {"yes": False}),
    ("before_after", "on hcx7 which steps come directly before fastening the hose tail",
     {"all": ["Slide release sleeve", "Insert filter screen"], "none": ["Clamp coupler body", "Leak test"]}),
    # times (seconds, as stored)
    ("times", "how long does step 3 of RSH4 take", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "total time for RSH4?", {"pattern": r"\b355\b"}),
    ("times", "how long is the flow test on the sprinkler head rsh4", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "pde8 total assembly time", {"pattern": r"\b105\b"}),
    ("times", "time for the welding on PDE8?", {"pattern": r"\b20\b"}),
    ("times", "how many seconds is step 6 of pde8", {"pattern": r"\b30\b"}),
    ("times", "RSH4 how long does putting the cap on and screwing it take", {"pattern": r"\b45\b"}),
    # counts
    ("counts", "how many steps in RSH4", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "number of operations for the HCX7 coupler?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many different parts does HCX7 have", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many tools does pde8 use", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many locking balls go in an HCX7?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "count of tools on the rsh4 line?", {"pattern": r"\b8\b|\beight\b"}),
    # products_using
    ("products_using", "which products use the seal press", {"pattern": has("RSH4", "PDE8", "HCX7")}),
    ("products_using", "torque driver - what products is it for?",
     {"pattern": has("RSH4", "HCX7"), "none": ["PDE8"]}),
    ("products_using", "where is the flow test rig used", {"pattern": has("RSH4", "PDE8"), "none": ["HCX7"]}),
    ("products_using", "which products need the stainless screws p1416",
     {"pattern": has("RSH4", "HCX7"), "none": ["PDE8"]}),
    ("products_using", "what products have a filter screen in them?",
     {"pattern": has("PDE8", "HCX7"), "none": ["RSH4"]}),
    ("products_using", "which product is the leak tester used on", {"pattern": has("HCX7"), "none": ["RSH4", "PDE8"]}),
    # loose_step
    ("loose_step", "the bit on rsh4 where the seal gets pressed in?", {"all": ["Insert wiper seal"]}),
    ("loose_step", "which step is the ultrasonic welding on pde8", {"all": ["Weld cover"]}),
    ("loose_step", "hcx7 step where the little balls go in", {"all": ["Fit locking balls"]}),
    ("loose_step", "when do we turn the arc ring on the sprinkler head RSH4", {"all": ["Set arc"]}),
    ("loose_step", "pde8 - where does the emitter get packed in the bag", {"all": ["Bag emitter"]}),
    ("loose_step", "which step screws the hose tail on the HCX7", {"all": ["Fasten hose tail"]}),
    # part_ref
    ("part_ref", "what is p1413 for", {"all": ["Install nozzle"]}),
    ("part_ref", "how many of part p1432", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "p1422?", {"all": ["filter screen"], "pattern": has("PDE8", "HCX7")}),
    ("part_ref", "what step uses p1434", {"all": ["Slide release sleeve"]}),
    ("part_ref", "how many p1416 go in one RSH4", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse (no answer in the documents; no part ID)
    ("refuse", "how long does HCX7 take to assemble?", {"refuse": True}),
    ("refuse", "what torque for the cap screws on RSH4?", {"refuse": True}),
    ("refuse", "what does a PDE8 cost", {"refuse": True}),
    ("refuse", "whats the flow rate of the PDE8 in litres per hour", {"refuse": True}),
    ("refuse", "who supplies the o-ring for the HCX7", {"refuse": True}),
    ("refuse", "how long is the leak test on hcx7", {"refuse": True}),
    ("refuse", "what colour is the rsh4 nozzle?", {"refuse": True}),
    ("refuse", "how many RSH4 do we build per shift", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
