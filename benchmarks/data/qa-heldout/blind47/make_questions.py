"""Write questions.jsonl of the blind47 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids):
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "With which operation HMR4 assembly is beginning?", {"all": ["Mount stator carrier"]}),
    ("first_last", "What is last thing we do on TQS8?", {"all": ["Calibrate torque signal"]}),
    ("first_last", "torque sensor TQS8, which step come first", {"all": ["Clamp sensor spindle"]}),
    ("first_last", "For battery mount BMC6 the final operation is what?", {"all": ["Lock function check"]}),
    ("first_last", "MDU5 start with which work step?", {"all": ["Mount left housing half"]}),
    ("first_last", "Please tell me the ending step of the mid-drive unit MDU5.", {"all": ["Leak test"]}),
    # product_tools
    ("product_tools", "Which tools I need for assemble HMR4?",
     {"all": ["hub fixture", "arbor press", "torque driver", "gear gripper", "joining press", "seal press", "motor test bench"]}),
    ("product_tools", "Give me all tooling of TQS8 please",
     {"all": ["soft-jaw vise", "gauge bonding clamp", "soldering iron", "arbor press", "magnet ring tool", "torque driver", "calibration rig"]}),
    ("product_tools", "what tools are used at BMC6 over all steps",
     {"all": ["rail fixture", "nut inserter", "lock press", "torque driver", "cable tie gun", "pad roller", "dummy battery"]}),
    ("product_tools", "For MDU5, list of the tools which are needed?",
     {"all": ["housing fixture", "lifting gripper", "arbor press", "torque driver", "ESD tweezers", "leak tester"]}),
    ("product_tools", "The rear hub motor, with what tools it is built?",
     {"all": ["hub fixture", "arbor press", "torque driver", "gear gripper", "joining press", "seal press", "motor test bench"]}),
    # product_parts
    ("product_parts", "Which parts go into HMR4, all of them?",
     {"ids": ["p5201", "p5202", "p5203", "p5204", "p5205", "p5206", "p5207", "p5208", "p5209", "p5210"]}),
    ("product_parts", "part list for torque sensor TQS8",
     {"ids": ["p5221", "p5222", "p5223", "p5224", "p5225", "p5226", "p5227", "p5204"]}),
    ("product_parts", "What components BMC6 is consisting of?",
     {"ids": ["p5231", "p5232", "p5233", "p5234", "p5235", "p5236", "p5237", "p5238", "p5209"]}),
    ("product_parts", "Tell all parts needed in MDU5 mid-drive",
     {"ids": ["p5241", "p5242", "p5243", "p5244", "p5245", "p5246", "p5206", "p5204"]}),
    # before_after
    ("before_after", "HMR4: what has to be finished directly before Join rotor and stator?",
     {"all": ["Fit hall sensor board", "Insert planetary gear set"], "none": ["Fit side cover", "Seal cable exit"]}),
    ("before_after", "Before install in housing on TQS8, which steps all must be done already?",
     {"all": ["Clamp sensor spindle", "Bond strain gauges", "Solder gauge bridge", "Press spindle bearing", "Fit magnet ring"],
      "none": ["Calibrate torque signal"]}),
    ("before_after", "In MDU5 what is coming directly after Install crank axle?",
     {"all": ["Connect motor phases"], "none": ["Close housing", "Leak test"]}),
    ("before_after", "BMC6, after the lock cylinder is fitted, what is next step?",
     {"all": ["Mount contact block"], "none": ["Insert rail nuts", "Place mounting rail"]}),
    ("before_after", "Must Press rotor bearings on HMR4 be done before Fit hall sensor board?", {"yes": False}),
    ("before_after", "Which steps of TQS8 need to wait until the spindle bearing is pressed?",
     {"all": ["Fit magnet ring", "Install in housing", "Calibrate torque signal"],
      "none": ["Bond strain gauges"]}),
    ("before_after", "What all must be done before mount controller board at MDU5?",
     {"all": ["Mount left housing half", "Insert motor module"], "none": ["Install crank axle", "Connect motor phases"]}),
    # times
    ("times", "How long takes step 5 of HMR4?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "TQS8 the gluing of strain gauges, how much time it needs?", {"pattern": r"\b180\b|\b3 min"}),
    ("times", "Total time for whole TQS8 assembly?", {"pattern": r"\b735\b|\b12\.25 min"}),
    ("times", "how many seconds is HMR4 all together", {"pattern": r"\b700\b"}),
    ("times", "BMC6 step 3 time?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "What is sum of times of the battery mount BMC6?", {"pattern": r"\b390\b|\b6\.5 min"}),
    ("times", "For the end test on the motor bench at HMR4, how long it is?", {"pattern": r"\b150\b|\b2\.5 min"}),
    # counts
    ("counts", "How much steps has HMR4?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "Number of tools in TQS8?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "MDU5 consists of how many operations?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different part numbers are in BMC6?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "how much tools need MDU5", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many strain gauges are bonded on TQS8?", {"pattern": r"\b4\b|\bfour\b"}),
    # products_using
    ("products_using", "Which products are using the torque driver?",
     {"pattern": products("hmr4", "tqs8", "bmc6", "mdu5")}),
    ("products_using", "In what products we need arbor press?",
     {"pattern": products("hmr4", "tqs8", "mdu5"), "none": ["BMC6"]}),
    ("products_using", "Part p5204 is going into which products?",
     {"pattern": products("hmr4", "tqs8", "mdu5"), "none": ["BMC6"]}),
    ("products_using", "Where is p5206 used, in which product?",
     {"pattern": products("hmr4", "mdu5"), "none": ["TQS8", "BMC6"]}),
    ("products_using", "p5209 needed by what products?",
     {"pattern": products("hmr4", "bmc6"), "none": ["TQS8", "MDU5"]}),
    ("products_using", "Which product has soldering iron in it?",
     {"pattern": products("tqs8"), "none": ["HMR4", "BMC6", "MDU5"]}),
    # loose_step
    ("loose_step", "HMR4, when rotor housing comes down over the stator, which tool for this?", {"all": ["joining press"]}),
    ("loose_step", "On TQS8 which step is it where the wires get soldered onto the board?", {"all": ["Solder gauge bridge"]}),
    ("loose_step", "BMC6: the rubber things stuck under the rail, with which tool?", {"all": ["pad roller"]}),
    ("loose_step", "MDU5 step with plugging of the phase wires, what tool is used there?", {"all": ["ESD tweezers"]}),
    ("loose_step", "What tool do I take for closing the cable exit on HMR4?", {"all": ["seal press"]}),
    ("loose_step", "TQS8, in which step the cadence magnet is put on?", {"all": ["Fit magnet ring"]}),
    # part_ref
    ("part_ref", "what is p5207 for?", {"all": ["planetary gear set"]}),
    ("part_ref", "How much of p5222 goes in the TQS8?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "p5246, which part is this and how many are used?", {"all": ["housing screws"], "pattern": r"\b8\b|\beight\b"}),
    ("part_ref", "In which step p5210 is used?", {"all": ["Seal cable exit"]}),
    ("part_ref", "how many pieces p5232 need for BMC6", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "How long is total assembly time of MDU5?", {"refuse": True}),
    ("refuse", "MDU5 leak test takes how many seconds?", {"refuse": True}),
    ("refuse", "Which torque in Nm for the side cover screws on HMR4?", {"refuse": True}),
    ("refuse", "Who is supplier of the wound stator?", {"refuse": True}),
    ("refuse", "What costs one TQS8 torque sensor?", {"refuse": True}),
    ("refuse", "For which voltage the HMR4 motor is rated?", {"refuse": True}),
    ("refuse", "At what temperature must the gauge adhesive cure?", {"refuse": True}),
    ("refuse", "First step of the charger CHG7, what is it?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    print(len(Q))
