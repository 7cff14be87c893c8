"""Write questions.jsonl of the blind83 held-out set (run from this folder)."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*names, absent=()):
    pat = "(?s)" + "".join(rf"(?=.*\b{n}\b)" for n in names)
    e = {"pattern": pat}
    if absent:
        e["none"] = list(absent)
    return e


Q = [
    # first_last
    ("first_last", "what's the very first thing you do on the RC gearbox?", {"all": ["Mount gearbox housing"]}),
    ("first_last", "rcg4 - which operation do we end with", {"all": ["Spin test"]}),
    ("first_last", "Where do I start with the scooter brake SBK6?", {"all": ["Mount brake bracket"]}),
    ("first_last", "last job on the sbk6 brake?", {"all": ["Brake function test"]}),
    ("first_last", "First step for the kite reel please", {"all": ["Mount reel frame"]}),
    ("first_last", "How does KRL2 finish, what's the final operation?", {"all": ["Ratchet check"]}),
    # product_tools
    ("product_tools", "what tools do i need to build a whole RCG4 gearbox",
     {"all": ["housing fixture", "arbor press", "gear tweezers", "differential tool", "grease syringe",
              "hex driver", "test motor rig"]}),
    ("product_tools", "List every tool for the kick scooter brake.",
     {"all": ["brake fixture", "arbor press", "spring hook", "hex driver", "glue dispenser", "spring scale"]}),
    ("product_tools", "Kite reel KRL2: which tools should be at the bench?",
     {"all": ["reel fixture", "arbor press", "spool mandrel", "spring hook", "grip mallet", "line winder",
              "spring scale"]}),
    ("product_tools", "what tool is used in step 3 of sbk6", {"all": ["spring hook"]}),
    ("product_tools", "For the gearbox, step 5, what do I pick up?", {"all": ["grease syringe"]}),
    # product_parts
    ("product_parts", "which parts go into the rc car gearbox?",
     {"ids": ["p7601", "p7602", "p7603", "p7604", "p7605", "p7606", "p7607"]}),
    ("product_parts", "give me the parts list for SBK6",
     {"ids": ["p7621", "p7622", "p7623", "p7624", "p7607", "p7625", "p7626"]}),
    ("product_parts", "What parts do I need to pick for one kite reel?",
     {"ids": ["p7641", "p7642", "p7602", "p7643", "p7644", "p7645", "p7646", "p7647"]}),
    ("product_parts", "parts for step 4 on the scooter brake?", {"ids": ["p7624", "p7607"]}),
    # before_after
    ("before_after", "On RCG4, what has to be done immediately before the gears get greased?",
     {"all": ["Fit spur gear", "Insert differential"], "none": ["Close gearbox cover", "Spin test"]}),
    ("before_after", "gearbox: once the spur gear is on, what's next?",
     {"all": ["Grease gears"], "none": ["Close gearbox cover", "Spin test"]}),
    ("before_after", "Which steps all have to be finished before the cover can be closed on the RC gearbox?",
     {"all": ["Mount gearbox housing", "Press motor bearings", "Fit spur gear", "Insert differential",
              "Grease gears"], "none": ["Spin test"]}),
    ("before_after", "sbk6 - what needs doing directly before mounting the fender?",
     {"all": ["Press pivot bushing", "Fit return spring"], "none": ["Glue friction pad", "Brake function test"]}),
    ("before_after", "After the friction pad is glued on the scooter brake, what do I do?",
     {"all": ["Brake function test"], "none": ["Mount brake fender"]}),
    ("before_after", "kite reel: spool's on the axle, what comes right after that?",
     {"all": ["Fit ratchet pawl"], "none": ["Wind kite line", "Ratchet check"]}),
    ("before_after", "What's the step just before winding the line on the KRL2?",
     {"all": ["Mount handle grips"], "none": ["Ratchet check"]}),
    # times
    ("times", "how long is step 4 on the rc gearbox", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "Total time to assemble one RCG4?", {"pattern": r"\b365\b"}),
    ("times", "what's the overall assembly time for the scooter brake", {"pattern": r"\b325\b"}),
    ("times", "How long does the gluing of the friction pad take on SBK6?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "sbk6 step 4 time?", {"pattern": r"\b90\b|\b1[.,]5\s*min"}),
    ("times", "How much time is allowed for the spin test on the gearbox?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "pressing the motor bearings in on RCG4 - how many seconds?", {"pattern": r"\b45\b"}),
    # counts
    ("counts", "How many steps are there in the RC car gearbox routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "number of operations for the scooter brake?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many steps does the kite reel have", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many handle grips go on one kite reel?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "gearbox cover - how many M3 screws?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many different tools does SBK6 need?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "which products use the arbor press?", prods("RCG4", "SBK6", "KRL2")),
    ("products_using", "What do we build that has the ball bearings in it?", prods("RCG4", "KRL2", absent=["SBK6"])),
    ("products_using", "which products take M3 screws", prods("RCG4", "SBK6", absent=["KRL2"])),
    ("products_using", "Where is the hex driver needed?", prods("RCG4", "SBK6", absent=["KRL2"])),
    ("products_using", "what products need a spring hook", prods("SBK6", "KRL2", absent=["RCG4"])),
    ("products_using", "Which assemblies get checked with the spring scale?", prods("SBK6", "KRL2", absent=["RCG4"])),
    # loose_step
    ("loose_step", "what do I use when the lid goes on the gearbox and gets screwed down?", {"all": ["hex driver"]}),
    ("loose_step", "the gluing bit on the scooter brake, which step number is that?", {"pattern": r"\b5\b"}),
    ("loose_step", "kite reel, where the little pawl snaps in - which parts go in there?", {"ids": ["p7644", "p7645"]}),
    ("loose_step", "rcg4, the step where the diff drops into the housing, how long does that take?",
     {"pattern": r"\b60\b|\b1\s*min"}),
    ("loose_step", "what tool for pushing the handles on the kite reel?", {"all": ["grip mallet"]}),
    ("loose_step", "scooter brake: the bit where the spring gets hooked on, what has to happen before it?",
     {"all": ["Mount brake bracket"], "none": ["Press pivot bushing", "Mount brake fender"]}),
    # part_ref
    ("part_ref", "what is p7625 for?", {"all": ["friction pad"]}),
    ("part_ref", "How many of p7646 go on the kite reel?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "which step uses part p7604", {"all": ["Insert differential"]}),
    ("part_ref", "What's p7622?", {"all": ["pivot bushing"]}),
    ("part_ref", "how many p7607 do I need for one RCG4", {"pattern": r"\b4\b|\bfour\b"}),
    # refuse
    ("refuse", "How long does it take to build one kite reel?", {"refuse": True}),
    ("refuse", "kite reel - how long should winding the line take?", {"refuse": True}),
    ("refuse", "What torque do the gearbox cover screws get tightened to?", {"refuse": True}),
    ("refuse", "which brand of gear grease do we use on the RC gearbox?", {"refuse": True}),
    ("refuse", "How many metres of line go onto the KRL2 spool?", {"refuse": True}),
    ("refuse", "what does the brake fender cost?", {"refuse": True}),
    ("refuse", "Who supplies the ball bearings?", {"refuse": True}),
    ("refuse", "What temperature does the contact adhesive on the scooter brake cure at?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
