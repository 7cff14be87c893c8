"""Write questions.jsonl of the blind433 held-out set (run from this folder).

    python make_questions.py

Expectations follow the documents in docs/ as `kb show <ID> --json` reads them (times in seconds
as stored): PCS4 (8 steps, 455 s), BFT7 (op 10-80, 280 s), PRM3 (6 steps, no times),
RRC2 (6 steps, document order, 290 s). Rules: HELDOUT_RULES in assemplanner/bench/qa.py.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*words):
    """A pattern that needs every word (whole words, any order)."""
    return "(?s)^" + "".join(rf"(?=.*\b{w}\b)" for w in words)


PCS4_TOOLS = ["tray fixture", "pivot pliers", "spring hook", "grease dispenser", "snap-fit press",
              "torque driver", "test printer base"]
BFT7_TOOLS = ["tray nest", "snap-fit press", "guide setting gauge", "torque driver", "ESD tweezers",
              "hex key", "feed test rig"]
PRM3_TOOLS = ["roller press", "roller mandrel", "gear pusher", "e-ring applicator", "torque gauge"]

PCS4_PARTS = ["p12560", "p12561", "p12562", "p12563", "p12564", "p12565", "p12566"]
BFT7_PARTS = ["p12567", "p12568", "p12569", "p12566", "p12570", "p12565", "p12571"]
PRM3_PARTS = ["p12572", "p12573", "p12574", "p12575", "p12576"]
RRC2_PARTS = ["p12577", "p12578", "p12576", "p12579", "p12565"]

Q = [
    # first_last
    ("first_last", "What's the very first job when we build a PCS4 cassette?",
     {"all": ["Load cassette frame"]}),
    ("first_last", "Which operation closes out the BFT7 routing?",
     {"all": ["Feed test"]}),
    ("first_last", "PRM3 and RRC2: what is the last thing done on each before they leave the bench?",
     {"all": ["Spin check", "Measure retard torque"]}),
    ("first_last", "how does the RRC2 build start",
     {"all": ["Load cartridge holder"]}),
    ("first_last", "Name the opening operation for the bypass tray and for the paper cassette.",
     {"all": ["Place tray base", "Load cassette frame"]}),
    ("first_last", "Where does the pickup roller module PRM3 begin?",
     {"all": ["Set pickup shaft"]}),

    # product_tools
    ("product_tools", "Give me every tool the PCS4 line needs.",
     {"all": PCS4_TOOLS, "none": ["roller press", "hex key"]}),
    ("product_tools", "What tooling do I have to put at the station for PRM3?",
     {"all": PRM3_TOOLS, "none": ["torque driver", "spring hook"]}),
    ("product_tools", "Which tools do PCS4 and BFT7 both use?",
     {"all": ["snap-fit press", "torque driver"], "none": ["tray fixture", "tray nest", "hex key", "spring hook"]}),
    ("product_tools", "List the tools for the bypass feed tray.",
     {"all": BFT7_TOOLS, "none": ["tray fixture", "roller press"]}),
    ("product_tools", "Which tools are shared between the pickup roller module and the retard roller cartridge?",
     {"all": ["roller mandrel", "e-ring applicator", "torque gauge"],
      "none": ["roller press", "gear pusher", "cartridge fixture", "spring hook", "torque driver"]}),

    # product_parts
    ("product_parts", "Which part numbers go into RRC2?",
     {"ids": RRC2_PARTS}),
    ("product_parts", "Complete parts list for PCS4, please.",
     {"ids": PCS4_PARTS}),
    ("product_parts", "What part numbers do I need to stock to build both BFT7 and PRM3?",
     {"ids": sorted(set(BFT7_PARTS) | set(PRM3_PARTS))}),
    ("product_parts", "Which parts are common to the paper cassette and the bypass tray?",
     {"ids": sorted(set(PCS4_PARTS) & set(BFT7_PARTS))}),

    # before_after
    ("before_after", "On PRM3, what has to be finished right before the e-rings go on?",
     {"all": ["Fit pickup roller", "Mount drive gear"], "none": ["Spin check"]}),
    ("before_after", "Before op 50 can start on BFT7, which operations must be complete? All of them, not just the last one.",
     {"all": ["Place tray base", "Fit extension flap", "Mount paper guides", "Press friction pad"],
      "none": ["Fit paper sensor", "Adjust guide stops", "Feed test"]}),
    ("before_after", "Once the hinge arms are installed on the bypass tray, which ops can go next?",
     {"all": ["Fit paper sensor", "Adjust guide stops"],
      "none": ["Press friction pad", "Fit extension flap", "Mount paper guides"]}),
    ("before_after", "PCS4: does greasing the guide rack have to wait until the lift springs are in?",
     {"yes": False}),
    ("before_after", "Everything on PCS4 that has to happen before the separation pad goes in?",
     {"all": ["Load cassette frame", "Fit lift plate", "Install lift springs", "Mount width guides", "Grease guide rack"],
      "none": ["Screw front cover", "Slide test"]}),
    ("before_after", "What comes right after the e-ring is fitted on RRC2?",
     {"all": ["Hook pressure spring"], "none": ["Mount retard roller", "Measure retard torque", "Load cartridge holder"]}),
    ("before_after", "Which steps on PRM3 depend on the drive gear being mounted, directly or further down the line?",
     {"all": ["Fit e-rings", "Spin check"], "none": ["Press one-way clutch", "Fit pickup roller", "Set pickup shaft"]}),

    # times
    ("times", "How long is op 50 on the bypass tray routing?",
     {"pattern": r"\b55\b"}),
    ("times", "What's the time allowed for screwing the front cover onto PCS4?",
     {"pattern": r"\b90\b|\b1[.,]5\s*min"}),
    ("times", "Total build time for one PCS4 cassette?",
     {"pattern": r"\b455\b|\b7[.,]58?\s*min|\b7\s*min\s*35\b"}),
    ("times", "If we build one RRC2 and one BFT7, how much assembly time is that altogether?",
     {"pattern": r"\b570\b|\b9[.,]5\s*min"}),
    ("times", "how many seconds does hooking the spring take on the retard roller cartridge",
     {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "On BFT7, how long does it take to get the paper sensor in?",
     {"pattern": r"\b35\b"}),
    ("times", "Friction pads go into both PCS4 and BFT7. What do those two operations add up to in time?",
     {"pattern": r"\b60\b|\b1\s*min"}),

    # counts
    ("counts", "How many steps does PCS4 have?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Number of different tools on the PRM3 station?",
     {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many distinct part numbers does the bypass feed tray call for?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Steps in PCS4 and PRM3 together, how many is that?",
     {"pattern": r"\b14\b|\bfourteen\b"}),
    ("counts", "How many operations are there on BFT7, and how many on RRC2?",
     {"pattern": both(r"(?:8|eight)", r"(?:6|six)")}),
    ("counts", "How many different tools does the retard roller cartridge need?",
     {"pattern": r"\b6\b|\bsix\b"}),

    # products_using
    ("products_using", "Which products use the torque driver?",
     {"pattern": both("pcs4", "bft7", "rrc2"), "none": ["PRM3"]}),
    ("products_using", "Where else besides PCS4 is the snap-fit press used?",
     {"pattern": r"\bbft7\b", "none": ["PRM3", "RRC2"]}),
    ("products_using", "Which of our builds need a roller mandrel?",
     {"pattern": both("prm3", "rrc2"), "none": ["PCS4", "BFT7"]}),
    ("products_using", "What products is part p12565 in?",
     {"pattern": both("pcs4", "bft7", "rrc2"), "none": ["PRM3"]}),
    ("products_using", "Which assemblies take the e-ring p12576?",
     {"pattern": both("prm3", "rrc2"), "none": ["PCS4", "BFT7"]}),
    ("products_using", "Is the spring hook used on more than one product? Which ones?",
     {"pattern": both("pcs4", "rrc2"), "none": ["BFT7", "PRM3"]}),

    # loose_step
    ("loose_step", "On PCS4, what tool is used for the bit where the rack gets greased?",
     {"all": ["grease dispenser"]}),
    ("loose_step", "Which op on BFT7 is the one where the end stops get set to A4?",
     {"all": ["Adjust guide stops"]}),
    ("loose_step", "In the pickup roller module, which step is where the clutch gets pressed onto the shaft, and what number is it?",
     {"all": ["Press one-way clutch"], "pattern": r"\b2\b"}),
    ("loose_step", "RRC2, when they read off the slip torque, which step is that?",
     {"all": ["Measure retard torque"]}),
    ("loose_step", "How long does the part where the lift springs get hooked in take on PCS4?",
     {"pattern": r"\b60\b|\b1\s*min"}),
    ("loose_step", "What part goes in when the flap gets clipped onto the bypass tray?",
     {"all": ["extension flap"], "ids": ["p12568"]}),

    # part_ref
    ("part_ref", "What is p12570 used for?",
     {"all": ["hinge arm"]}),
    ("part_ref", "How many p12562 do we need per PCS4?",
     {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p12579, which step is it fitted in?",
     {"all": ["Hook pressure spring"]}),
    ("part_ref", "What's p12573?",
     {"all": ["one-way clutch"]}),
    ("part_ref", "How many p12565 screws go into one PCS4 plus one BFT7?",
     {"pattern": r"\b6\b|\bsix\b"}),

    # refuse (the documents cannot answer these)
    ("refuse", "How long does it take to assemble a PRM3 pickup roller module?", {"refuse": True}),
    ("refuse", "What torque should the torque driver be set to for the PCS4 front cover?", {"refuse": True}),
    ("refuse", "Who supplies the friction pads?", {"refuse": True}),
    ("refuse", "What's the takt time target for the bypass tray line?", {"refuse": True}),
    ("refuse", "What type of grease goes on the PCS4 guide rack?", {"refuse": True}),
    ("refuse", "How much does an RRC2 cartridge cost to build?", {"refuse": True}),
    ("refuse", "How long is the spin check on PRM3?", {"refuse": True}),
    ("refuse", "What slip torque should the retard roller on RRC2 read?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for category, question, expect in Q:
            fh.write(json.dumps({"category": category, "question": question, "expect": expect}) + "\n")
    print(len(Q), "questions")
