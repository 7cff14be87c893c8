"""Write questions.jsonl of the blind233 held-out set (run from this folder). Facts from docs/ and `kb show`."""

import json
from pathlib import Path

Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


DTA5_PARTS = ["p1540", "p1541", "p1542", "p1543", "p1544", "p1545"]
OPV9_PARTS = ["p1546", "p1547", "p1548", "p1549", "p1550", "p1551", "p1552"]
PFH2_PARTS = ["p1553", "p1554", "p1555", "p1556", "p1557", "p1545", "p1558"]

# first_last 6
q("first_last", "For the audit file, which operation opens the DTA5 routing?", all=["Place tray body"])
q("first_last", "Kindly state the final operation performed on the overpressure valve cartridge OPV9.", all=["Set opening pressure"])
q("first_last", "What is the very first thing the operator does when building the PFH2 portafilter handle?", all=["Clamp portafilter body"])
q("first_last", "Please identify the concluding step of the drip tray float assembly DTA5.", all=["Leak test"])
q("first_last", "With which operation does work on OPV9 begin?", all=["Load valve body"])
q("first_last", "Which step closes out the PFH2 instruction?", all=["Final inspection"])

# product_tools 5
q("product_tools", "Please list every tool called for in the DTA5 routing.",
  all=["tray fixture", "float tweezers", "snap tool", "seal press", "torque driver", "leak test rig"])
q("product_tools", "What equipment does an operator need at the station to assemble OPV9 completely?",
  all=["valve nest", "tweezers", "O-ring pick", "seal press", "spring hook", "torque driver", "pressure test bench"])
q("product_tools", "Kindly enumerate the tools used across the whole portafilter handle PFH2 instruction.",
  all=["handle fixture", "O-ring pick", "spout wrench", "circlip pliers", "torque driver", "basket press", "inspection gauge"])
q("product_tools", "Which tooling is required for the drip tray float assembly, from start to finish?",
  all=["tray fixture", "float tweezers", "snap tool", "seal press", "torque driver", "leak test rig"])
q("product_tools", "For the tool calibration audit, which instruments and tools appear in the OPV9 work instruction?",
  all=["valve nest", "O-ring pick", "seal press", "spring hook", "torque driver", "pressure test bench"])

# product_parts 4
q("product_parts", "Please list all part numbers that go into DTA5.", ids=DTA5_PARTS)
q("product_parts", "Which components, by part number, make up the overpressure valve cartridge OPV9?", ids=OPV9_PARTS)
q("product_parts", "Kindly provide the complete parts list for the PFH2 portafilter handle.", ids=PFH2_PARTS)
q("product_parts", "What parts are consumed when the OPV9 cartridge is built?", ids=OPV9_PARTS)

# before_after 7
q("before_after", "On DTA5, which operations have to be finished before the grid cover can be fitted?",
  all=["Place tray body", "Insert float", "Clip indicator rod", "Press drain seal"], none=["Leak test"])
q("before_after", "What comes directly after the filter screen is pressed in on OPV9?",
  all=["Insert relief spring"], none=["Screw in adjuster cap", "Set opening pressure", "Fit O-ring"])
q("before_after", "Kindly confirm which steps immediately precede the insertion of the relief spring in OPV9.",
  all=["Fit O-ring", "Press filter screen"], none=["Screw in adjuster cap", "Set opening pressure"])
q("before_after", "In the DTA5 routing, what must already be done before the drain seal is pressed in?",
  all=["Place tray body"], none=["Insert float", "Clip indicator rod", "Fit grid cover", "Leak test"])
q("before_after", "Which operation follows step 6 on OPV9?", all=["Set opening pressure"])
q("before_after", "For PFH2, what step is carried out right after the double spout has been screwed in?",
  all=["Insert basket spring"], none=["Fit spout gasket"])
q("before_after", "Please list every OPV9 operation that has to be complete before the adjuster cap is screwed in.",
  all=["Load valve body", "Insert poppet", "Fit O-ring", "Press filter screen", "Insert relief spring"],
  none=["Set opening pressure"])

# times 7
q("times", "How long is allowed for the leak test on DTA5?", pattern=r"\b120\b|\b2 min")
q("times", "What is the total standard time for assembling the drip tray float assembly DTA5?", pattern=r"\b355\b")
q("times", "Please state the duration of step 4 in the OPV9 work instruction.", pattern=r"\b60\b|\b1 min")
q("times", "Kindly confirm the overall time needed to build one OPV9 valve cartridge.", pattern=r"\b400\b")
q("times", "How much time does the operator get to roll the O-ring into the poppet groove on OPV9?", pattern=r"\b45\b")
q("times", "What time is given for fitting the grid cover on DTA5?", pattern=r"\b90\b|1\.5 min")
q("times", "How many seconds does setting the opening pressure on OPV9 take?", pattern=r"\b180\b")

# counts 6
q("counts", "How many operations does the DTA5 routing contain?", pattern=r"\b6\b|\bsix\b")
q("counts", "Please state the number of steps in the PFH2 instruction.", pattern=r"\b7\b|\bseven\b")
q("counts", "How many distinct part numbers are used on OPV9?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many different tools does the DTA5 drip tray float assembly call for?", pattern=r"\b6\b|\bsix\b")
q("counts", "What is the step count for the overpressure valve cartridge?", pattern=r"\b7\b|\bseven\b")
q("counts", "Kindly tell me how many separate tools appear in the PFH2 portafilter handle instruction.", pattern=r"\b7\b|\bseven\b")

# products_using 6
ALL3 = r"(?=.*\bDTA5\b)(?=.*\bOPV9\b)(?=.*\bPFH2\b)"
q("products_using", "Which products require the torque driver?", pattern=ALL3)
q("products_using", "For the audit, please list every product in which the seal press is used.",
  pattern=r"(?=.*\bDTA5\b)(?=.*\bOPV9\b)", none=["PFH2"])
q("products_using", "Please list the products whose instructions call for an O-ring pick.",
  pattern=r"(?=.*\bOPV9\b)(?=.*\bPFH2\b)", none=["DTA5"])
q("products_using", "Which assemblies use the M3 screws p1545?", pattern=r"(?=.*\bDTA5\b)(?=.*\bPFH2\b)", none=["OPV9"])
q("products_using", "Is the seal press used on the PFH2 portafilter handle?", yes=False)
q("products_using", "Kindly confirm: is the torque driver used in the OPV9 instruction?", yes=True)

# loose_step 6
q("loose_step", "Which step is the one where the float's indicator gets clipped on, on DTA5?", all=["Clip indicator rod"])
q("loose_step", "On PFH2, which tool is used when the basket retaining spring is snapped into its groove?", all=["circlip pliers"])
q("loose_step", "In OPV9, what is the part used at the stage where the spring goes on top of the poppet?", ids=["p1549"])
q("loose_step", "Which tool is specified for putting the wooden handle on the PFH2 tang?", all=["torque driver"])
q("loose_step", "On the drip tray, what tool does the bit where the silicone seal goes into the drain port use?", all=["seal press"])
q("loose_step", "How long does the part of the OPV9 job where the brass body goes into the nest take?", pattern=r"\b15\b")

# part_ref 5
q("part_ref", "What is part p1557 used for?", all=["wooden handle"])
q("part_ref", "How many of p1545 are needed per DTA5?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "Kindly state which operation installs p1548.", all=["Fit O-ring"])
q("part_ref", "Is p1540 the base part of the drip tray float assembly?", yes=True)
q("part_ref", "In which step of PFH2 is p1555 fitted?", all=["Screw double spout"])

# refuse 8
q("refuse", "What torque value is specified for the grid cover screws on the drip tray?", refuse=True)
q("refuse", "Please state the assembly time for the PFH2 portafilter handle.", refuse=True)
q("refuse", "Who is the approving quality engineer named on the OPV9 work instruction?", refuse=True)
q("refuse", "What is the supplier of the wooden handle for the portafilter?", refuse=True)
q("refuse", "What spring rate does the relief spring on the overpressure valve have?", refuse=True)
q("refuse", "How long does the final inspection of the portafilter handle take?", refuse=True)
q("refuse", "Which steam wand model is fitted to the portafilter handle assembly?", refuse=True)
q("refuse", "What is the unit cost of the drain seal used in the drip tray?", refuse=True)

if __name__ == "__main__":
    with open(Path(__file__).resolve().parent / "questions.jsonl", "w") as f:
        for x in Q:
            f.write(json.dumps(x) + "\n")
    from collections import Counter
    print(len(Q), Counter(x["category"] for x in Q))
