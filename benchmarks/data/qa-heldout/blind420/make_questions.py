"""Write questions.jsonl of the blind420 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from collections import Counter
from pathlib import Path

HERE = Path(__file__).resolve().parent

FBD7_PARTS = ["p12340", "p12341", "p12342", "p12343", "p12344", "p12345", "p12346"]
CSM4_PARTS = ["p12348", "p12349", "p12350", "p12351", "p12352", "p12353", "p12341"]
BLC5_PARTS = ["p12354", "p12355", "p12356", "p12357", "p12358", "p12359"]
SBB2_PARTS = ["p12347", "p12342", "p12357", "p12359"]

Q = [
    # first_last
    ("first_last", "Which operation opens the routing for the frame battery dock FBD7?", {"all": ["Place dock plate"]}),
    ("first_last", "On CSM4, what is the very last thing done before the module leaves the station?", {"all": ["Charge test"]}),
    ("first_last", "What's the opening step on the battery latch cylinder BLC5?", {"all": ["Clamp lock body"]}),
    ("first_last", "Tell me the final operation of the SBB2 strap buckle process.", {"all": ["Pull test"]}),
    ("first_last", "For the audit: is the continuity test the closing operation on FBD7?", {"yes": True}),
    ("first_last", "Does SBB2 start with bonding the damper pads?", {"yes": False}),
    # product_tools
    ("product_tools", "List every tool the FBD7 dock routing calls for.",
     {"all": ["downtube fixture", "pressure roller", "torque driver", "pin press", "height gauge", "multimeter"]}),
    ("product_tools", "What tooling do I need at the bench to build a complete CSM4 charge socket module?",
     {"all": ["socket nest", "pin press", "soldering iron", "gasket roller", "torque driver", "snap fixture",
              "charge tester"]}),
    ("product_tools", "Give me the full tool list for battery latch cylinder BLC5.",
     {"all": ["lock fixture", "arbor press", "spring pliers", "grease brush", "torque driver", "test key"]}),
    ("product_tools", "Which tools are used across the whole SBB2 buckle assembly?",
     {"all": ["buckle fixture", "pressure roller", "spring pliers", "torque driver", "spring scale"]}),
    ("product_tools", "Is a soldering iron needed anywhere in the BLC5 latch cylinder assembly?", {"yes": False}),
    # product_parts
    ("product_parts", "Which part numbers make up the FBD7 battery dock?", {"ids": FBD7_PARTS}),
    ("product_parts", "Give the complete parts list, with part numbers, for CSM4.", {"ids": CSM4_PARTS}),
    ("product_parts", "What parts go into a BLC5?", {"ids": BLC5_PARTS}),
    ("product_parts", "I need every part ID consumed by the battery strap buckle SBB2.", {"ids": SBB2_PARTS}),
    # before_after
    ("before_after", "Which operations feed directly into fitting the lock catch on FBD7?",
     {"all": ["Mount guide rail", "Gauge pin height"], "none": ["Continuity test"]}),
    ("before_after", "What comes right after op 50 on the CSM4 routing sheet?",
     {"all": ["Clip dust cap"], "none": ["Seat socket housing"]}),
    ("before_after", "Before the socket flange goes on a CSM4, which operations have to be complete, counting everything upstream?",
     {"all": ["Seat socket housing", "Press charge contacts", "Solder wire harness", "Fit sealing gasket"],
      "none": ["Clip dust cap", "Charge test"]}),
    ("before_after", "Does pressing the contact pins on FBD7 have to wait until the damper pads are bonded?", {"yes": False}),
    ("before_after", "On BLC5, which step depends directly on greasing the latch bolt?",
     {"all": ["Screw cover plate"], "none": ["Key function check"]}),
    ("before_after", "List everything that must already be done on BLC5 before the key function check can start.",
     {"all": ["Clamp lock body", "Insert key cylinder", "Fit latch bolt", "Grease latch bolt", "Screw cover plate"]}),
    ("before_after", "On SBB2, what is done immediately after the buckle spring goes in?",
     {"all": ["Fasten buckle tongue"], "none": ["Pull test", "Bond damper pads"]}),
    # times
    ("times", "How long is step 4 on FBD7?", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "What's the total time for FBD7 with all steps added up?",
     {"pattern": r"\b430\b|\b7 ?min(ute)?s?,? (and )?10 ?s"}),
    ("times", "State the standard time for op 30 on CSM4.", {"pattern": r"\b70\b"}),
    ("times", "What does the whole CSM4 routing add up to, in seconds?", {"pattern": r"\b270\b"}),
    ("times", "How much time is allowed on SBB2 for rolling the damper pads onto the bracket?", {"pattern": r"\b40\b"}),
    ("times", "Confirm: is the SBB2 pull test planned at two minutes?", {"yes": True}),
    ("times", "Total assembly time of the strap buckle SBB2?",
     {"pattern": r"\b295\b|\b4 ?min(ute)?s?,? (and )?55 ?s"}),
    # counts
    ("counts", "How many operations are in the FBD7 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does CSM4 need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Count the steps in the BLC5 instruction for me.", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct part numbers are listed for SBB2?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many spring contact pins are pressed into the FBD7 contact block?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "Is it correct that a CSM4 takes three charge contacts?", {"yes": True}),
    # products_using
    ("products_using", "Which products use the torque driver?", {"all": ["FBD7", "CSM4", "BLC5", "SBB2"]}),
    ("products_using", "The pressure roller: which products is it used on?",
     {"all": ["FBD7", "SBB2"], "none": ["CSM4", "BLC5"]}),
    ("products_using", "Which assemblies need the pin press?", {"all": ["FBD7", "CSM4"], "none": ["BLC5", "SBB2"]}),
    ("products_using", "Which products are the M5 screws p12341 fitted to?",
     {"all": ["FBD7", "CSM4"], "none": ["BLC5", "SBB2"]}),
    ("products_using", "Name every product that the return spring p12357 goes into.",
     {"all": ["BLC5", "SBB2"], "none": ["FBD7", "CSM4"]}),
    ("products_using", "Apart from BLC5, does any other product call for spring pliers?",
     {"yes": True, "all": ["SBB2"], "none": ["FBD7", "CSM4"]}),
    # loose_step
    ("loose_step", "On FBD7, what tool is used for the bit where the pins get checked for height?", {"all": ["height gauge"]}),
    ("loose_step", "CSM4: at which op do the harness leads get soldered on?", {"pattern": r"\b30\b|\bstep 3\b"}),
    ("loose_step", "What part goes in when the little lid is clipped onto the CSM4 socket?", {"ids": ["p12353"]}),
    ("loose_step", "For BLC5, what do you use when putting the grease on the bolt?", {"all": ["grease brush"]}),
    ("loose_step", "In SBB2, the step where the tongue gets screwed down: how long does it take?", {"pattern": r"\b50\b"}),
    ("loose_step", "Which step number on FBD7 is the one where the rail gets screwed onto the plate?", {"pattern": r"\b3\b|\bthree\b"}),
    # part_ref
    ("part_ref", "What is p12344 for?", {"all": ["contact pin"]}),
    ("part_ref", "How many of part p12349 does CSM4 need?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "In which step is p12358 fitted?", {"all": ["Screw cover plate"]}),
    ("part_ref", "p12342: what is it and where is it used?", {"all": ["damper pad", "FBD7", "SBB2"]}),
    ("part_ref", "Is p12340 the base part of FBD7?", {"yes": True}),
    # refuse
    ("refuse", "How long does the key function check take on BLC5?", {"refuse": True}),
    ("refuse", "What torque are the M5 screws on the CSM4 flange tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the charge contacts for the charge socket module?", {"refuse": True}),
    ("refuse", "What is the total assembly time of the BLC5 latch cylinder?", {"refuse": True}),
    ("refuse", "Which IP rating must the CSM4 socket reach?", {"refuse": True}),
    ("refuse", "What is the maximum resistance allowed in the FBD7 continuity test?", {"refuse": True}),
    ("refuse", "What pull force must the SBB2 buckle hold during the pull test?", {"refuse": True}),
    ("refuse", "How many FBD7 docks are built per shift?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
