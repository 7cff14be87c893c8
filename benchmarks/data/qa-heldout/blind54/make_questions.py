"""Write questions.jsonl of the blind54 held-out set (run from this folder). Expectations follow docs/ and `kb show`."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(yes, no=()):
    pat = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in yes)
    e = {"pattern": pat}
    if no:
        e["none"] = list(no)
    return e


STF4_TOOLS = ["fitting fixture", "arbor press", "spring hook", "adhesive dispenser", "torque wrench", "pull tester"]
OBL8_TOOLS = ["latch nest", "pawl tweezers", "arbor press", "spring hook", "snap fixture", "torque driver",
              "label printer", "cycle test rig"]
TTA2_TOOLS = ["arm fixture", "arbor press", "alignment mandrel", "washer pliers", "torque driver", "snap fixture",
              "force gauge"]
PSU9_TOOLS = ["panel fixture", "torque driver", "nozzle press", "harness clip tool", "snap fixture", "PSU test box"]

Q = [
    # first_last
    ("first_last", "On the seat track fitting STF4 routing, which operation opens the sequence, i.e. what is done at the very first station?", {"all": ["Mount fitting body"]}),
    ("first_last", "What is the final operation on the overhead bin latch obl8 before it leaves the cell?", {"all": ["Cycle test"]}),
    ("first_last", "For the tray table arm TTA2, which step of the work instruction comes first?", {"all": ["Clamp arm casting"]}),
    ("first_last", "Which operation closes out the TTA2 tray table arm assembly?", {"all": ["Swing test"]}),
    ("first_last", "On PSU9, the passenger service unit, what is the last thing done according to the work instruction?", {"all": ["Function test"]}),
    ("first_last", "Which operation does the overhead bin latch routing sheet begin with?", {"all": ["Load latch housing"]}),
    # product_tools
    ("product_tools", "List every tool and fixture I need to stage at the line for the STF4 seat track fitting.", {"all": STF4_TOOLS}),
    ("product_tools", "What tooling does the overhead bin latch routing call for, across all of its operations?", {"all": OBL8_TOOLS}),
    ("product_tools", "Give me the full tool list for the tray table arm TTA2, fixtures and gauges included.", {"all": TTA2_TOOLS}),
    ("product_tools", "Which tools appear anywhere on the PSU9 work instruction?", {"all": PSU9_TOOLS}),
    ("product_tools", "Going from op 10 through op 80 on the obl8, what equipment has to be at hand?", {"all": OBL8_TOOLS}),
    # product_parts
    ("product_parts", "What's on the bill of material for the STF4 seat track fitting? I need every part number.", {"ids": ["p5701", "p5702", "p5703", "p5704", "p5705", "p5706", "p5707"]}),
    ("product_parts", "Which part numbers go into one overhead bin latch?", {"ids": ["p5711", "p5712", "p5713", "p5714", "p5715", "p5716", "p5717", "p5718"]}),
    ("product_parts", "Pull the complete parts list for TTA2 please, every component number on it.", {"ids": ["p5721", "p5722", "p5723", "p5724", "p5725", "p5726", "p5717"]}),
    ("product_parts", "What components, by part number, does a PSU9 passenger service unit consume?", {"ids": ["p5731", "p5732", "p5733", "p5734", "p5735", "p5736", "p5704"]}),
    # before_after
    ("before_after", "What are the direct predecessors of Torque clamp bolt on the seat track fitting, the operations that must be finished right before it?", {"all": ["Bond anti-rattle pads", "Press locking stud"], "none": ["Pull-out test"]}),
    ("before_after", "Does the Press locking stud operation on the STF4 have to wait for Insert shear plunger to be done?", {"yes": False}),
    ("before_after", "Which operations must be complete, directly or further upstream, before op 50 Snap push button on the bin latch may start?", {"all": ["Load latch housing", "Insert pawl", "Press pivot pin", "Fit torsion spring"], "none": ["Fit cover plate", "Apply placard label", "Cycle test"]}),
    ("before_after", "What is the immediate successor of operation 60 on the obl8 routing sheet?", {"all": ["Apply placard label"], "none": ["Snap push button"]}),
    ("before_after", "On the tray table arm, what comes straight after the friction washers have been fitted?", {"all": ["Screw end cap"], "none": ["Insert pivot shaft"]}),
    ("before_after", "Which operations follow the gasper nozzle fitting on PSU9, all the way down to the end of the line?", {"all": ["Mount mask door", "Function test"], "none": ["Install reading lights", "Connect wiring harness", "Mount PSU panel"]}),
    ("before_after", "Before I can mount the mask door on the passenger service unit, which steps are its direct predecessors?", {"all": ["Fit gasper nozzles", "Connect wiring harness"], "none": ["Function test"]}),
    # times
    ("times", "What is the standard time of operation 60 on the obl8 routing?", {"pattern": r"\b45\b"}),
    ("times", "What's the total work content of one STF4 seat track fitting, summed over all steps?", {"pattern": r"\b405\b|6\.75 min"}),
    ("times", "How much time is allowed for the pull-out test on the seat track fitting?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "On PSU9, how long does connecting the wiring harness take?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "If I add up every operation time for the passenger service unit, what do I get?", {"pattern": r"\b480\b|\b8 min"}),
    ("times", "What's the total work content of the bin latch OBL8 routing?", {"pattern": r"\b285\b"}),
    ("times", "Time allowed for pressing the locking stud into the seat track fitting body?", {"pattern": r"\b40\b"}),
    # counts
    ("counts", "How many operations are on the obl8 routing sheet?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many steps does the TTA2 tray table arm instruction consist of?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct tools does the PSU9 work instruction need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many M4 screws go into one overhead bin latch?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "How many friction washers per tray table arm?", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "How many different part numbers are on the STF4 bill of material?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Which of our products use the arbor press?", prods(["STF4", "OBL8", "TTA2"], ["PSU9"])),
    ("products_using", "Where is the spring hook used, in which products?", prods(["STF4", "OBL8"], ["TTA2", "PSU9"])),
    ("products_using", "Which products need the torque driver at some operation?", prods(["OBL8", "TTA2", "PSU9"], ["STF4"])),
    ("products_using", "Which assemblies call for the snap fixture?", prods(["OBL8", "TTA2", "PSU9"], ["STF4"])),
    ("products_using", "Which products consume the M4 screws p5717?", prods(["OBL8", "TTA2"], ["STF4", "PSU9"])),
    ("products_using", "The anti-rattle pads: which products put them in?", prods(["STF4", "PSU9"], ["OBL8", "TTA2"])),
    # loose_step
    ("loose_step", "On the bin latch, which operation is the one where the little spring gets wound on?", {"all": ["Fit torsion spring"]}),
    ("loose_step", "On the seat track fitting, which step is it where the pads get glued onto the track face?", {"all": ["Bond anti-rattle pads"]}),
    ("loose_step", "Which tool is used on the tray table arm when the shaft gets slid through the bushings?", {"all": ["alignment mandrel"]}),
    ("loose_step", "On PSU9, which operation is the one that plugs the harness into the lights?", {"all": ["Connect wiring harness"]}),
    ("loose_step", "For the overhead bin latch, at which operation do we stick the label on?", {"all": ["Apply placard label"]}),
    ("loose_step", "What tool does the PSU9 call for where the air outlet nozzles get pressed in?", {"all": ["nozzle press"]}),
    # part_ref
    ("part_ref", "What is part p5713 used for?", {"all": ["pivot pin"]}),
    ("part_ref", "How many of p5733 go into one PSU9?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Which operation on the seat track fitting installs p5706?", {"all": ["Torque clamp bolt"]}),
    ("part_ref", "How many pieces of p5722 does the tray table arm take?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "In which step is p5736 fitted on the passenger service unit?", {"all": ["Mount mask door"]}),
    # refuse
    ("refuse", "What torque setting is specified for the clamp bolt on the seat track fitting?", {"refuse": True}),
    ("refuse", "What's the takt time for the overhead bin latch line, and how many operators does it need?", {"refuse": True}),
    ("refuse", "How long does the swing test take on the tray table arm?", {"refuse": True}),
    ("refuse", "Which adhesive type and cure time are specified for bonding the anti-rattle pads on STF4?", {"refuse": True}),
    ("refuse", "What pull-out load must the STF4 fitting withstand in the pull-out test?", {"refuse": True}),
    ("refuse", "Which supplier makes the reading lights fitted on PSU9?", {"refuse": True}),
    ("refuse", "What is the total work content of the tray table arm TTA2?", {"refuse": True}),
    ("refuse", "What is the first step on the galley cart brake GCB1, and who signs off its routing sheet?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q))
