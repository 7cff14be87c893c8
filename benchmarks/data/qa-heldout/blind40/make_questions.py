"""Write questions.jsonl of the blind40 held-out set (run from this folder: python make_questions.py).

Expectations follow the committed documents in docs/ as `kb show` lists them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def sec(n: int) -> str:
    return rf"\b{n}\s*(s|sec|secs|seconds?)\b"


def cnt(n: int, words: str) -> str:
    return rf"\b{n}\b.*({words})"


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last 6
q("first_last", "What's the very first job when we build an HDV7?", all=["Mount valve body"])
q("first_last", "Which operation closes out the directional valve routing?", all=["Leak and function test"])
q("first_last", "On the pressure switch, what do we start with?", all=["Place housing"])
q("first_last", "What's the last thing done on PSW4 before it leaves the station?", all=["Calibrate switch point"])
q("first_last", "How does the quick coupling assembly begin - which step is first?", all=["Clamp coupler body"])
q("first_last", "Final operation on the air filter regulator AFR6?", all=["Set and test"])

# product_tools 5
q("product_tools", "What tooling do I need to have at the station for the pressure switch PSW4?",
  all=["assembly nest", "tweezers", "assembly pliers", "electric screwdriver", "pressure calibrator"])
q("product_tools", "List the tools used on QCP9.",
  all=["bench vice", "tweezers", "spring guide", "O-ring tool", "ball loading magnet", "arbor press",
       "circlip pliers", "test nipple gauge"])
q("product_tools", "Which tools does the AFR6 filter regulator call for?",
  all=["body fixture", "insertion mandrel", "bowl wrench", "hex key", "assembly pliers", "torque wrench",
       "open-end wrench", "air test bench"])
q("product_tools", "For planning the HDV7 cell: what equipment and hand tools are used across the routing?",
  all=["valve body fixture", "spool insertion sleeve", "O-ring tool", "assembly pliers", "torque wrench",
       "coil alignment gauge", "electric screwdriver", "hex key", "hydraulic test bench"])
q("product_tools", "What tool is used at op 60 of the directional valve?", all=["coil alignment gauge"])

# product_parts 4
q("product_parts", "Give me the part numbers that go into the directional valve HDV7.",
  ids=[f"p46{n:02d}" for n in range(1, 11)])
q("product_parts", "What components make up the pressure switch?",
  ids=[f"p46{n}" for n in range(21, 29)] + ["p4603"])
q("product_parts", "Bill of materials for QCP9, please - which parts are used?",
  ids=[f"p46{n}" for n in range(41, 49)])
q("product_parts", "Which parts are fitted at op 70 on the AFR6?", ids=["p4669", "p4670"])

# before_after 8
q("before_after", "On HDV7, which operations feed directly into op 40?",
  all=["Insert spool", "Fit port O-rings"], none=["Mount valve body"])
q("before_after", "Once the housing is placed on the pressure switch, what can be done straight after it?",
  all=["Insert diaphragm", "Mount microswitch"], none=["Insert piston", "Fit setpoint spring"])
q("before_after", "Everything that has to be finished before we fit the bonnet on the AFR6?",
  all=["Install regulating diaphragm", "Mount regulator body"],
  none=["Insert filter element", "Fit deflector", "Mount filter bowl", "Fit drain valve"])
q("before_after", "What must be complete immediately before the coil nuts are tightened on the directional valve?",
  all=["Attach connector plugs", "Fit manual override"], none=["Leak and function test", "Fit solenoid coils"])
q("before_after", "QCP9: after loading the locking balls, what's the next step?",
  all=["Slide on locking sleeve"], none=["Fit retaining ring", "Connect check"])
q("before_after", "Which steps of PSW4 come before closing the cover, directly or indirectly?",
  all=["Place housing", "Insert diaphragm", "Insert piston", "Fit setpoint spring", "Screw in adjusting screw",
       "Mount microswitch"], none=["Calibrate switch point"])
q("before_after", "What follows op 40 directly on the air filter regulator?",
  all=["Fit drain valve"], none=["Set and test", "Fit bonnet"])
q("before_after", "On the HDV7, what waits on the end caps being mounted - the immediate successors only?",
  all=["Fit solenoid coils", "Fit manual override"], none=["Tighten coil nuts", "Attach connector plugs"])

# times 8
q("times", "How long is op 50 on the HDV7?", pattern=sec(90))
q("times", "Total assembly time for one directional valve HDV7?", pattern=sec(515))
q("times", "How much time is planned for calibrating the switch point on the pressure switch?", pattern=sec(90))
q("times", "PSW4 step 6 - what's the standard time?", pattern=sec(35))
q("times", "Time allowed for inserting the filter element on AFR6?", pattern=sec(45))
q("times", "How long does the regulating diaphragm installation take on the filter regulator?", pattern=sec(75))
q("times", "What's the overall work content of the AFR6?", pattern=sec(510))
q("times", "Sum of all step times for the pressure switch?", pattern=sec(285))

# counts 6
q("counts", "How many operations are there in the HDV7 routing?", pattern=cnt(10, "steps?|operations?|ops"))
q("counts", "How many different part numbers does PSW4 use?", pattern=cnt(9, "parts|part numbers|components"))
q("counts", "Number of steps to build a quick coupling?", pattern=cnt(8, "steps?|operations?"))
q("counts", "How many distinct tools are needed for the air filter regulator?", pattern=cnt(8, "tools?|tooling"))
q("counts", "How many part numbers are on the AFR6?", pattern=cnt(11, "parts|part numbers|components"))
q("counts", "Count of different tools across the directional valve routing?", pattern=cnt(9, "tools?|tooling"))

# products_using 7
q("products_using", "Which of our products need the torque wrench?", all=["HDV7", "AFR6"], none=["PSW4", "QCP9"])
q("products_using", "Where do we use the assembly pliers?", all=["HDV7", "PSW4", "AFR6"], none=["QCP9"])
q("products_using", "Which products get built with an electric screwdriver?",
  all=["HDV7", "PSW4"], none=["QCP9", "AFR6"])
q("products_using", "What products are the tweezers used on?", all=["PSW4", "QCP9"], none=["HDV7", "AFR6"])
q("products_using", "If the O-ring tool breaks, which products are affected?",
  all=["HDV7", "QCP9"], none=["PSW4", "AFR6"])
q("products_using", "Which products is part p4603 fitted to?", all=["HDV7", "PSW4"], none=["QCP9", "AFR6"])
q("products_using", "Who needs the hex key - which products?", all=["HDV7", "AFR6"], none=["PSW4", "QCP9"])

# loose_step 6
q("loose_step", "Where do the locking balls go in on the QCP9?", pattern=r"(Load locking balls|step 5\b)")
q("loose_step", "Which step on the directional valve handles the DIN connectors?",
  pattern=r"(Attach connector plugs|op 70\b|step 7\b)")
q("loose_step", "At what point is the switch point set on the pressure switch?",
  pattern=r"(Calibrate switch point|step 8\b)")
q("loose_step", "Where does the condensate drain get fitted on the AFR6?",
  pattern=r"(Fit drain valve|op 50\b|step 5\b)")
q("loose_step", "When do the solenoids go onto the HDV7?", pattern=r"(Fit solenoid coils|op 60\b|step 6\b)")
q("loose_step", "Which operation puts the circlip on the quick coupling?", pattern=r"(Fit retaining ring|step 7\b)")

# part_ref 6
q("part_ref", "What is part p4645 and which product is it in?", all=["locking ball", "QCP9"])
q("part_ref", "p4606 - what is it and at which step of HDV7 is it fitted?",
  all=["socket head screw"], pattern=r"(Mount end caps|op 50\b|step 5\b)")
q("part_ref", "Tell me about p4667.", all=["regulating diaphragm", "AFR6"])
q("part_ref", "How many of p4670 go into one AFR6?", pattern=r"\b4\b")
q("part_ref", "Where is p4626 used (product and operation)?",
  all=["microswitch", "PSW4"], pattern=r"(Mount microswitch|step 6\b)")
q("part_ref", "What's p4608?", all=["connector plug", "HDV7"])

# refuse 9
q("refuse", "What torque do the end cap screws on the HDV7 get?", refuse=True)
q("refuse", "What colour is the locking sleeve on the quick coupling?", refuse=True)
q("refuse", "Who supplies the filter element for the AFR6?", refuse=True)
q("refuse", "What does the microswitch in the pressure switch cost?", refuse=True)
q("refuse", "What's the first operation on the HPU2 power unit?", refuse=True)
q("refuse", "What happens in step 14 of the pressure switch?", refuse=True)
q("refuse", "Which hydraulic oil grade is used to oil the spool on the directional valve?", refuse=True)
q("refuse", "What test pressure is used for the connect check on QCP9?", refuse=True)
q("refuse", "What material is the coupler body of the quick coupling made of?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for row in Q:
            f.write(json.dumps(row) + "\n")
    print(len(Q), "questions")
