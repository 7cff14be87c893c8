"""Write questions.jsonl of the blind253 held-out set (run from this folder). Expectations follow docs/ and `kb show`."""

import json
from pathlib import Path

CDC4_TOOLS = ["nest fixture", "arbor press", "grease dispenser", "alignment pin", "O-ring installer", "leak test bench"]
TMC5_TOOLS = ["holding jig", "parts tweezers", "spring hook", "arbor press", "torque driver", "O-ring installer",
              "calibration rig"]
PCA7_TOOLS = ["assembly fixture", "arbor press", "screen tweezers", "washer pick", "flow test rig"]
SVA3_TOOLS = ["soft-jaw vice", "ball joint press", "screen tweezers", "O-ring installer", "torque driver",
              "flow test rig"]

Q = [
    # first_last
    ("first_last", "What's the very first operation on the CDC4 cartridge?", {"all": ["Clamp housing"]}),
    ("first_last", "Which step closes out the CDC4 routing?", {"all": ["Leak test"]}),
    ("first_last", "On TMC5, which operation comes first in the routing sheet?", {"all": ["Load body"]}),
    ("first_last", "What is the final operation for the thermostatic cartridge TMC5?",
     {"all": ["Calibrate outlet temperature"]}),
    ("first_last", "How does the PCA7 assembly end - what's the last step?", {"all": ["Flow test"]}),
    ("first_last", "Where does assembly of SVA3 start?", {"all": ["Clamp swivel body"]}),
    # product_tools
    ("product_tools", "List every tool needed to build CDC4.", {"all": CDC4_TOOLS}),
    ("product_tools", "Which tools does the TMC5 routing call for? I need the complete list.", {"all": TMC5_TOOLS}),
    ("product_tools", "What tooling is required at the PCA7 station, all of it?", {"all": PCA7_TOOLS}),
    ("product_tools", "Give me the full tool list for the swivel spray aerator SVA3.", {"all": SVA3_TOOLS}),
    ("product_tools", "Does the CDC4 routing use a torque driver anywhere?", {"yes": False}),
    # product_parts
    ("product_parts", "Which part numbers go into CDC4?",
     {"ids": ["p4360", "p4361", "p4362", "p4363", "p4364", "p4365", "p4367"]}),
    ("product_parts", "List all parts of TMC5 by part number.",
     {"ids": ["p4368", "p4369", "p4370", "p4371", "p4372", "p4365"]}),
    ("product_parts", "What parts does the PCA7 aerator consume?",
     {"ids": ["p4373", "p4374", "p4375", "p4376", "p4377"]}),
    ("product_parts", "Give me every part ID in the SVA3 bill of materials.",
     {"ids": ["p4378", "p4379", "p4375", "p4365", "p4366"]}),
    # before_after
    ("before_after", "What has to be finished directly before the base seal is pressed in on CDC4?",
     {"all": ["Fit stator disc", "Fit O-rings"], "none": ["Leak test"]}),
    ("before_after", "Which operations must all be complete, directly or indirectly, before the CDC4 leak test can start?",
     {"all": ["Clamp housing", "Insert stem", "Grease rotor disc", "Fit stator disc", "Fit O-rings",
              "Press base seal"]}),
    ("before_after", "What immediately follows greasing the rotor disc on CDC4?",
     {"all": ["Fit stator disc"], "none": ["Leak test"]}),
    ("before_after", "What comes directly before op 50 on TMC5?",
     {"all": ["Fit return spring", "Insert shuttle valve"], "none": ["Fit O-ring"]}),
    ("before_after", "Once the shuttle valve is in on TMC5, which operation follows it?",
     {"all": ["Screw adjusting spindle"], "none": ["Insert wax element"]}),
    ("before_after", "Before the insert cap can be snapped on PCA7, which steps have to be done? "
     "I want the full chain, not just the immediate ones.",
     {"all": ["Mount aerator housing", "Insert flow regulator", "Fit mesh screens", "Fit sealing washer"],
      "none": ["Flow test"]}),
    ("before_after", "On SVA3, what is done right after the O-ring is fitted?",
     {"all": ["Screw spray head"], "none": ["Clamp swivel body"]}),
    # times
    ("times", "How long does the CDC4 leak test take?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "What's the total assembly time for CDC4?", {"pattern": r"\b330\b|\b5\.5 min"}),
    ("times", "Time for op 40 on TMC5?", {"pattern": r"\b35\b"}),
    ("times", "Add up all the step times for TMC5 - what's the total?", {"pattern": r"\b255\b|\b4\.25 min"}),
    ("times", "How many seconds does it take to screw the spray head onto SVA3?", {"pattern": r"\b90\b"}),
    ("times", "What is SVA3's total work content?", {"pattern": r"\b240\b|\b4 min"}),
    ("times", "On CDC4, how long is step 3?", {"pattern": r"\b40\b"}),
    # counts
    ("counts", "How many steps are in the CDC4 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations does PCA7 have?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct tools does TMC5 need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many EPDM O-rings go into one CDC4?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "How many different part numbers are in SVA3?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "Count the distinct tools used on PCA7 for me.", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using
    ("products_using", "Which products use the arbor press?",
     {"all": ["CDC4", "TMC5", "PCA7"], "none": ["SVA3"]}),
    ("products_using", "Where is the O-ring installer needed - which products?",
     {"all": ["CDC4", "TMC5", "SVA3"], "none": ["PCA7"]}),
    ("products_using", "Which assemblies need the torque driver?",
     {"all": ["TMC5", "SVA3"], "none": ["CDC4", "PCA7"]}),
    ("products_using", "Which products is the flow test rig used on?",
     {"all": ["PCA7", "SVA3"], "none": ["CDC4", "TMC5"]}),
    ("products_using", "Which products consume part p4365?",
     {"all": ["CDC4", "TMC5", "SVA3"], "none": ["PCA7"]}),
    ("products_using", "Which products take the mesh screens p4375?",
     {"all": ["PCA7", "SVA3"], "none": ["CDC4", "TMC5"]}),
    # loose_step
    ("loose_step", "On CDC4, which step is the one where the second ceramic disc is laid on the first with the ports lined up?",
     {"all": ["Fit stator disc"]}),
    ("loose_step", "In CDC4, which step is the bit where the grease goes on the disc?", {"all": ["Grease rotor disc"]}),
    ("loose_step", "In TMC5, which operation is the one where the water temperature gets set?",
     {"all": ["Calibrate outlet temperature"]}),
    ("loose_step", "Which tool do I need for the bit on TMC5 where the wax element is dropped in?",
     {"all": ["parts tweezers"]}),
    ("loose_step", "On PCA7, what's the step with the washer going into the thread?", {"all": ["Fit sealing washer"]}),
    ("loose_step", "In SVA3, which step is where water is run through to check the spray?",
     {"all": ["Spray pattern test"]}),
    # part_ref
    ("part_ref", "What is p4374?", {"all": ["flow regulator"]}),
    ("part_ref", "What is part p4370, and which product is it in?", {"all": ["return spring", "TMC5"]}),
    ("part_ref", "How many of p4375 does PCA7 need?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which step installs p4364?", {"all": ["Press base seal"]}),
    ("part_ref", "What's p4379, and in which step is it fitted?", {"all": ["ball joint", "Insert ball joint"]}),
    # refuse
    ("refuse", "What torque is the adjusting spindle on TMC5 tightened to?", {"refuse": True}),
    ("refuse", "What pressure is the CDC4 leak test run at?", {"refuse": True}),
    ("refuse", "How long does the flow test on PCA7 take?", {"refuse": True}),
    ("refuse", "What flow rate must the PCA7 aerator reach to pass its test?", {"refuse": True}),
    ("refuse", "Which grade of silicone grease is specified for CDC4?", {"refuse": True}),
    ("refuse", "What is the takt time of the faucet cartridge line?", {"refuse": True}),
    ("refuse", "How many CDC4 cartridges are built per shift?", {"refuse": True}),
    ("refuse", "To what outlet temperature is TMC5 calibrated?", {"refuse": True}),
]

if __name__ == "__main__":
    out = Path(__file__).resolve().parent / "questions.jsonl"
    with out.open("w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q))
