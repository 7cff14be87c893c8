"""Write questions.jsonl of the blind59 held-out set (run from this folder).

Expectations follow the committed documents as `kb show <ID>` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

DHM4_TOOLS = ["handle fixture", "pin press", "spring hook", "seal roller", "clip pliers", "cable clip tool",
              "torque driver", "handle test rig"]
FFL6_TOOLS = ["housing nest", "pin press", "spring hook", "snap fixture", "hose pliers", "seal roller",
              "torque driver", "force gauge"]
SRD2_TOOLS = ["drive fixture", "pin press", "grease dispenser", "torque driver", "ESD tweezers", "motor test bench"]
DHM4_PARTS = [f"p{n}" for n in range(6001, 6011)]
FFL6_PARTS = [f"p{n}" for n in range(6021, 6029)] + ["p6010"]
SRD2_PARTS = [f"p{n}" for n in range(6041, 6050)]

Q = [
    # first_last
    ("first_last", "Which operation opens the routing for the door handle module DHM4?", {"all": ["Mount handle carrier"]}),
    ("first_last", "Confirm that the final operation on DHM4 is the function test.", {"yes": True}),
    ("first_last", "What is the very first thing done when building the fuel filler flap FFL6?", {"all": ["Load filler housing"]}),
    ("first_last", "FFL6 finishes with which operation?", {"all": ["Opening force test"]}),
    ("first_last", "Is it correct that the sunroof drive SRD2 starts by inserting the worm shaft?", {"yes": False}),
    ("first_last", "Please name the last step of the SRD2 work instruction.", {"all": ["End-of-line test"]}),
    # product_tools
    ("product_tools", "List every tool needed to build DHM4.", {"all": DHM4_TOOLS}),
    ("product_tools", "Which tools and fixtures does the FFL6 routing call for?", {"all": FFL6_TOOLS}),
    ("product_tools", "For the audit file, give me the complete tool list of the sunroof drive.", {"all": SRD2_TOOLS}),
    ("product_tools", "Does the SRD2 assembly require a torque driver at any point?", {"yes": True}),
    ("product_tools", "Is a force gauge used anywhere on the door handle module?", {"yes": False}),
    # product_parts
    ("product_parts", "Which parts go into DHM4?", {"ids": DHM4_PARTS}),
    ("product_parts", "Give the full parts list for the fuel filler flap.", {"ids": FFL6_PARTS}),
    ("product_parts", "What components are consumed in assembling the SRD2 sunroof drive?", {"ids": SRD2_PARTS}),
    ("product_parts", "Which part is the base part of FFL6?", {"ids": ["p6021"]}),
    # before_after
    ("before_after", "Which operations come directly before Connect Bowden cable on DHM4?",
     {"all": ["Fit return spring", "Mount lock cylinder"], "none": ["Function test", "Screw handle cover"]}),
    ("before_after", "Confirm that on DHM4 the foam gasket has to be pressed in before the lock cylinder is mounted.", {"yes": True}),
    ("before_after", "Is it correct that on DHM4 the return spring must be fitted before the foam gasket is pressed?", {"yes": False}),
    ("before_after", "Which operations feed directly into op 60 on FFL6?",
     {"all": ["Fit torsion spring", "Snap push-push latch", "Connect drain hose"],
      "none": ["Screw mounting bracket", "Opening force test"]}),
    ("before_after", "What follows immediately after rolling in the seal ring on the fuel filler flap?",
     {"all": ["Screw mounting bracket"], "none": ["Opening force test"]}),
    ("before_after", "In SRD2, what comes right after greasing the gear train?",
     {"all": ["Mount DC motor"], "none": ["Fit Hall sensor board", "Press output gear"]}),
    ("before_after", "List everything that has to be completed before the Hall sensor board is fitted on SRD2.",
     {"all": ["Place gear housing", "Insert worm shaft", "Press output gear", "Grease gear train", "Mount DC motor"],
      "none": ["Close housing cover", "End-of-line test"]}),
    # times
    ("times", "How long does step 7 of DHM4 take?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "What is the total assembly time of the door handle module?", {"pattern": r"\b455\b"}),
    ("times", "How many seconds are allowed for the function test on DHM4?", {"pattern": r"\b120\b"}),
    ("times", "What is the standard time of the seal ring operation on FFL6?", {"pattern": r"\b40 ?s\b|\b40 sec"}),
    ("times", "Total work content of FFL6, please.", {"pattern": r"\b240\b|\b4 min"}),
    ("times", "Time for op 20 on the fuel filler flap?", {"pattern": r"\b35\b"}),
    ("times", "How long does the bit where the foam gasket goes into the carrier groove take on DHM4?",
     {"pattern": r"\b60\b|\b1 min"}),
    # counts
    ("counts", "How many steps does DHM4 have?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools are used on FFL6?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many distinct part numbers does the SRD2 instruction list?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "How many M5 screws are needed for one fuel filler flap?", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "How many distinct tools does the sunroof drive need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different part numbers appear in the DHM4 routing?", {"pattern": r"\b10\b|\bten\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?", {"all": ["DHM4", "FFL6", "SRD2"]}),
    ("products_using", "Which products need the spring hook?", {"all": ["DHM4", "FFL6"], "none": ["SRD2"]}),
    ("products_using", "Where is the seal roller used?", {"all": ["DHM4", "FFL6"], "none": ["SRD2"]}),
    ("products_using", "Which products consume the M5 screws p6010?", {"all": ["DHM4", "FFL6"], "none": ["SRD2"]}),
    ("products_using", "On which products is a pin press called for?", {"all": ["DHM4", "FFL6", "SRD2"]}),
    ("products_using", "Which product needs the ESD tweezers?", {"all": ["SRD2"], "none": ["DHM4", "FFL6"]}),
    # loose_step
    ("loose_step", "In DHM4, which step is the one where the cable gets clipped onto the lever?",
     {"pattern": r"connect bowden cable|step 6\b"}),
    ("loose_step", "What tool is used on FFL6 where the hose is pushed onto the spigot?", {"all": ["hose pliers"]}),
    ("loose_step", "On the sunroof drive, which part goes in where the gears are greased?", {"ids": ["p6045"]}),
    ("loose_step", "Which tool do they use on DHM4 when the lock cylinder is clipped in?", {"all": ["clip pliers"]}),
    ("loose_step", "For the SRD2 step where the circuit board is plugged onto the motor, which tool is needed?",
     {"all": ["ESD tweezers"]}),
    ("loose_step", "On FFL6, what has to happen right before the flap latch is snapped into its pocket?",
     {"all": ["Load filler housing"], "none": ["Press hinge pin", "Roll in seal ring"]}),
    # part_ref
    ("part_ref", "What is p6008 used for?", {"pattern": r"bowden cable"}),
    ("part_ref", "How many of p6047 go into one SRD2 in total?", {"pattern": r"\b6\b|\bsix\b"}),
    ("part_ref", "In which operation is p6027 installed?", {"pattern": r"roll in seal ring|op 60\b|step 6\b"}),
    ("part_ref", "Which product is p6044 part of?", {"all": ["SRD2"], "none": ["DHM4", "FFL6"]}),
    ("part_ref", "How many pieces of p6010 does DHM4 take?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "What tightening torque is specified for the cover screws on DHM4?", {"refuse": True}),
    ("refuse", "Which supplier delivers the Bowden cable for the door handle?", {"refuse": True}),
    ("refuse", "How long does mounting the DC motor take on SRD2?", {"refuse": True}),
    ("refuse", "What is the total assembly time of the sunroof drive?", {"refuse": True}),
    ("refuse", "What opening force limit must the FFL6 flap meet in the final test?", {"refuse": True}),
    ("refuse", "Which operator qualification is required for the DHM4 function test?", {"refuse": True}),
    ("refuse", "How many fuel filler flaps does the line produce per shift?", {"refuse": True}),
    ("refuse", "Which tools are needed to assemble the tailgate lock TGL1?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q))
