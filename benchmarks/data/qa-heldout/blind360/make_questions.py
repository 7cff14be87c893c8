"""Write questions.jsonl of the blind360 held-out set (run from this folder).

Every expectation follows the committed documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored; a minute form is accepted where a person would say minutes).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids):
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


VFM21_TOOLS = ["stator fixture", "bobbin press", "ring press", "soldering iron", "rotor guide sleeve",
               "torque driver", "oil dispenser", "hipot tester"]
BDD64_TOOLS = ["spigot fixture", "gasket roller", "shaft pusher", "flap jig", "spring hook", "rivet gun",
               "opening gauge", "label printer"]
ECM58_TOOLS = ["flange fixture", "arbor press", "soldering iron", "rotor guide sleeve", "torque driver",
               "hipot tester"]
GBS12_TOOLS = ["frame fixture", "gasket roller", "louvre jig", "rivet gun", "tab bending pliers", "air nozzle",
               "label printer"]

Q = [
    # first_last
    ("first_last", "What's the very first operation on the VFM21 fan motor?", {"all": ["Load stator stack"]}),
    ("first_last", "Which op closes out the BDD64 routing?", {"all": ["Apply type label"]}),
    ("first_last", "How does assembly of the GBS12 shutter start?", {"all": ["Clamp shutter frame"]}),
    ("first_last", "what is the last thing done to an ECM58 before it leaves the station", {"all": ["Hipot test"]}),
    ("first_last", "Final step on the bathroom fan motor VFM21?", {"all": ["Hipot and run test"]}),
    ("first_last", "On BDD64, which operation comes first?", {"all": ["Clamp damper body"]}),
    # product_tools
    ("product_tools", "List every tool I need at the line to build VFM21.", {"all": VFM21_TOOLS}),
    ("product_tools", "What tooling does the BDD64 damper routing call for, all of it?", {"all": BDD64_TOOLS}),
    ("product_tools", "Which tools are used across the whole EC fan motor build?", {"all": ECM58_TOOLS}),
    ("product_tools", "Give me the complete tool list for GBS12.", {"all": GBS12_TOOLS}),
    ("product_tools", "Does any GBS12 step need a soldering iron?", {"yes": False}),
    # product_parts
    ("product_parts", "Which part numbers make up a VFM21?",
     {"ids": ["p11340", "p11341", "p11342", "p11343", "p11344", "p11345", "p11346"]}),
    ("product_parts", "Bill of materials for BDD64 please - every part number.",
     {"ids": ["p11347", "p11348", "p11349", "p11350", "p11351", "p11352", "p11353"]}),
    ("product_parts", "What parts go into the ECM58 motor?",
     {"ids": ["p11354", "p11355", "p11356", "p11357", "p11345", "p11346"]}),
    ("product_parts", "List all the components consumed by the gravity backdraft shutter GBS12.",
     {"ids": ["p11358", "p11348", "p11359", "p11352", "p11353"]}),
    # before_after
    ("before_after", "On VFM21, what all has to be finished before the bearing brackets can be screwed on?",
     {"all": ["Load stator stack", "Fit coil bobbin", "Press shading rings", "Solder thermal fuse", "Insert rotor"],
      "none": ["Oil bearings", "Hipot and run test"]}),
    ("before_after", "Which VFM21 operation immediately precedes inserting the rotor?",
     {"all": ["Press shading rings"], "none": ["Fit coil bobbin", "Solder thermal fuse", "Screw bearing brackets"]}),
    ("before_after", "BDD64: what is the next op straight after the shaft ends are riveted?",
     {"all": ["Flap swing check"], "none": ["Apply type label", "Fit return springs"]}),
    ("before_after", "For BDD64, list every operation that must be complete before the return springs are fitted.",
     {"all": ["Clamp damper body", "Insert hinge shaft", "Mount flaps"],
      "none": ["Apply foam gasket", "Rivet shaft ends", "Flap swing check"]}),
    ("before_after", "Which BDD64 operations can only happen once the foam gasket has been applied, directly or further down the line?",
     {"all": ["Rivet shaft ends", "Flap swing check", "Apply type label"],
      "none": ["Insert hinge shaft", "Mount flaps", "Fit return springs", "Clamp damper body"]}),
    ("before_after", "GBS12 - what needs doing before anyone adjusts the blade stops?",
     {"all": ["Clamp shutter frame", "Fit foam gasket", "Hang louvre blades", "Rivet blade pivots"],
      "none": ["Swing test", "Apply type label"]}),
    ("before_after", "On ECM58, what is left to do once the driver board has been soldered?",
     {"all": ["Insert rotor bell", "Screw bearing bracket", "Hipot test"],
      "none": ["Clamp motor flange", "Press stator"]}),
    # times
    ("times", "How long does soldering the thermal fuse take on VFM21?", {"pattern": r"\b90\b|\b1[.,]5\s*min"}),
    ("times", "Time allowed for step 6 of VFM21?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "What's the total work content of one VFM21, all steps added up?", {"pattern": r"\b420\b|\b7\s*min"}),
    ("times", "How many seconds is op 40 on the BDD64 sheet?", {"pattern": r"\b50\b"}),
    ("times", "Add up the BDD64 operation times for me - what's the total?", {"pattern": r"\b255\b|\b4[.,]25\s*min"}),
    ("times", "how long is the hipot check on the EC motor ECM58", {"pattern": r"\b50\b"}),
    ("times", "Total assembly time for ECM58?", {"pattern": r"\b325\b"}),
    # counts
    ("counts", "How many steps does the VFM21 routing have?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Number of operations in the GBS12 instruction?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does BDD64 need?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many distinct part numbers are on the ECM58?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Counting every single piece, how many parts go into one BDD64?", {"pattern": r"\b10\b|\bten\b"}),
    ("counts", "How many M4 screws get driven in on a VFM21?", {"pattern": r"\b4\b|\bfour\b"}),
    # products_using
    ("products_using", "Which products need the torque driver?",
     {"pattern": both("VFM21", "ECM58"), "none": ["BDD64", "GBS12"]}),
    ("products_using", "Where is the rivet gun used - which products?",
     {"pattern": both("BDD64", "GBS12"), "none": ["VFM21", "ECM58"]}),
    ("products_using", "Which products is part p11346 built into?",
     {"pattern": both("VFM21", "ECM58"), "none": ["BDD64", "GBS12"]}),
    ("products_using", "What products use the foam gasket p11348?",
     {"pattern": both("BDD64", "GBS12"), "none": ["VFM21", "ECM58"]}),
    ("products_using", "If the hipot tester goes down, which products can't be finished?",
     {"pattern": both("VFM21", "ECM58"), "none": ["BDD64", "GBS12"]}),
    ("products_using", "Which products call for a spring hook?",
     {"pattern": both("BDD64"), "none": ["VFM21", "ECM58", "GBS12"]}),
    # loose_step
    ("loose_step", "On VFM21, which operation is the one where the copper rings get pushed into the pole tips?",
     {"all": ["Press shading rings"]}),
    ("loose_step", "VFM21 - which step is it where the sleeve bearings get their oil, and with what tool?",
     {"all": ["Oil bearings", "oil dispenser"]}),
    ("loose_step", "What op number is the one on BDD64 where the flaps are hung on the shaft?",
     {"all": ["Mount flaps"], "pattern": r"\b40\b"}),
    ("loose_step", "BDD64: what tool do they use when the springs go on the flaps?", {"all": ["spring hook"]}),
    ("loose_step", "On the ECM58, which step puts the electronics on?", {"all": ["Solder driver board"]}),
    ("loose_step", "GBS12: which step is the one where the tabs get bent so the blades sit shut?",
     {"all": ["Adjust blade stops"]}),
    # part_ref
    ("part_ref", "What is p11342 and how many go into a VFM21?", {"all": ["shading ring"], "pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "what's p11359 used for?", {"all": ["louvre blade"]}),
    ("part_ref", "How many of p11352 does one GBS12 take?", {"pattern": r"\b6\b|\bsix\b"}),
    ("part_ref", "In which ECM58 step does p11356 go in?", {"all": ["Solder driver board"]}),
    ("part_ref", "p11351 - what is it and at which operation is it fitted?", {"all": ["torsion spring", "Fit return springs"]}),
    # refuse
    ("refuse", "What torque should the driver be set to for the VFM21 bracket screws?", {"refuse": True}),
    ("refuse", "What test voltage does the ECM58 hipot test use?", {"refuse": True}),
    ("refuse", "Who supplies the foam gasket strip for BDD64?", {"refuse": True}),
    ("refuse", "How long does the swing test on GBS12 take?", {"refuse": True}),
    ("refuse", "What speed must VFM21 reach in the run test to pass?", {"refuse": True}),
    ("refuse", "Which grade of oil goes into the VFM21 sleeve bearings?", {"refuse": True}),
    ("refuse", "What is the first operation on backdraft damper BDD65?", {"refuse": True}),
    ("refuse", "How many screws fix the GBS12 shutter to the wall?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
