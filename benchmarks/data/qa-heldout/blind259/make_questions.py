"""Write questions.jsonl of the blind259 held-out set (run from this folder): python make_questions.py

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

ALL3 = r"(?s)(?=.*\bPPH3\b)(?=.*\bSDR8\b)(?=.*\bFSV5\b)"

Q = [
    # first_last
    ("first_last", "State the first operation performed in the assembly of PPH3.", {"all": ["Mount pump housing"]}),
    ("first_last", "Identify the final step of the SDR8 syringe driver routing.", {"all": ["Calibrate force sensor"]}),
    ("first_last", "Which operation opens the FSV5 clamp assembly instruction?", {"all": ["Place clamp body"]}),
    ("first_last", "Please identify the concluding operation for the peristaltic pump head.", {"all": ["Flow test"]}),
    ("first_last", "With which operation does assembly of the anti-free-flow clamp finish?", {"all": ["Occlusion check"]}),
    ("first_last", "State the initial operation carried out on the syringe driver mechanism.", {"all": ["Load drive frame"]}),
    # product_tools
    ("product_tools", "List every tool required to assemble PPH3.",
     {"all": ["housing fixture", "bearing press", "rotor tweezers", "plate pliers", "torque driver", "flow tester"]}),
    ("product_tools", "Identify all tooling used across the SDR8 routing.",
     {"all": ["drive nest", "screw fixture", "torque driver", "snap fixture", "force gauge"]}),
    ("product_tools", "Which tools does the FSV5 anti-free-flow clamp call for?",
     {"all": ["assembly fixture", "pin press", "spring hook", "torque driver", "flow tester"]}),
    ("product_tools", "Verify that SDR8 requires a torque driver.", {"yes": True}),
    ("product_tools", "State the tool specified for step 4 of FSV5.", {"all": ["assembly fixture"]}),
    # product_parts
    ("product_parts", "Identify all parts, by part number, that go into PPH3.",
     {"ids": ["p4880", "p4881", "p4882", "p4883", "p4884", "p4885", "p4886"]}),
    ("product_parts", "State the complete parts list of the syringe driver mechanism SDR8.",
     {"ids": ["p4885", "p4887", "p4888", "p4889", "p4890", "p4891"]}),
    ("product_parts", "Which components are consumed in building FSV5?",
     {"ids": ["p4885", "p4892", "p4893", "p4894", "p4895", "p4896"]}),
    ("product_parts", "What is the base part of SDR8?", {"ids": ["p4887"], "all": ["drive frame"]}),
    # before_after
    ("before_after", "What must be completed immediately before the motor flange is screwed on for PPH3?",
     {"all": ["Insert roller rotor", "Fit pressure plate"], "none": ["Flow test", "Press rotor bearing"]}),
    ("before_after", "Which operation follows directly after Fit pressure plate on PPH3?",
     {"all": ["Screw motor flange"], "none": ["Flow test"]}),
    ("before_after", "Identify every operation that must precede Attach force sensor in SDR8, directly or indirectly.",
     {"all": ["Load drive frame", "Fit lead screw", "Install half-nut", "Mount plunger clamp arm"],
      "none": ["Calibrate force sensor"]}),
    ("before_after", "Does installing the half-nut on SDR8 depend on the lead screw having been fitted first?", {"yes": True}),
    ("before_after", "On FSV5, what step comes right after the return springs are fitted?",
     {"all": ["Snap occluder lever"], "none": ["Screw cover plate", "Occlusion check"]}),
    ("before_after", "State all operations of FSV5, direct or transitive, that have to be finished before Screw cover plate can begin.",
     {"all": ["Place clamp body", "Insert slide pin", "Fit return springs", "Snap occluder lever"], "none": ["Occlusion check"]}),
    ("before_after", "Name the step that comes directly before the flow test on PPH3.",
     {"all": ["Screw motor flange"], "none": ["Mount pump housing"]}),
    # times
    ("times", "State the duration of step 3 of PPH3.", {"pattern": r"\b90\b|1\.5\s*min"}),
    ("times", "How long does the flow test on the pump head take?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "What is the total assembly time for PPH3?", {"pattern": r"\b375\b|6\.25\s*min"}),
    ("times", "State the cycle time of Install half-nut for SDR8.", {"pattern": r"\b40\b"}),
    ("times", "Identify the summed time of all SDR8 operations.", {"pattern": r"\b205\b"}),
    ("times", "How much time is allotted to calibrating the force sensor on SDR8?", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "What time does the routing give for step 1 of PPH3?", {"pattern": r"\b20\b"}),
    # counts
    ("counts", "State the number of distinct tools needed for PPH3.", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does the SDR8 routing require?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many pinch rollers are fitted to the PPH3 rotor?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many return springs go into FSV5?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "State the number of operations in the FSV5 instruction.", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct part numbers make up SDR8?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?", {"pattern": ALL3}),
    ("products_using", "Identify the products that require a flow tester.",
     {"pattern": r"(?s)(?=.*\bPPH3\b)(?=.*\bFSV5\b)", "none": ["SDR8"]}),
    ("products_using", "Which products contain part p4885?", {"pattern": ALL3}),
    ("products_using", "Which product is the force gauge used on?", {"pattern": r"\bSDR8\b", "none": ["PPH3", "FSV5"]}),
    ("products_using", "Is the bearing press used in any product other than PPH3?", {"yes": False, "none": ["SDR8", "FSV5"]}),
    ("products_using", "Identify every product that needs a spring hook.", {"pattern": r"\bFSV5\b", "none": ["PPH3", "SDR8"]}),
    # loose_step
    ("loose_step", "In PPH3, what tool is used at the point where the rotor bearing goes into the housing bore?",
     {"all": ["bearing press"]}),
    ("loose_step", "For SDR8, identify the step in which the clamp arm gets snapped onto the pivot.",
     {"all": ["Mount plunger clamp arm"]}),
    ("loose_step", "What part is fitted on FSV5 in the step where the lever is clipped on?", {"ids": ["p4895"]}),
    ("loose_step", "How long is the bit on SDR8 where the lead screw goes into the frame bearings?", {"pattern": r"\b35\b"}),
    ("loose_step", "Which tool is used on FSV5 when the slide pin is pushed through the body?", {"all": ["pin press"]}),
    ("loose_step", "State the parts used on PPH3 where the motor flange gets bolted on.", {"ids": ["p4885", "p4886"]}),
    # part_ref
    ("part_ref", "What is part p4883 used for?", {"all": ["pinch roller"]}),
    ("part_ref", "How many of p4885 are needed per PPH3?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "State the quantity of p4885 used in SDR8.", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "In which product and at which operation is p4891 installed?", {"all": ["SDR8", "Attach force sensor"]}),
    ("part_ref", "Identify part p4894.", {"all": ["return spring"]}),
    # refuse
    ("refuse", "State the time for the occlusion check of FSV5.", {"refuse": True}),
    ("refuse", "What is the total assembly time of the anti-free-flow clamp?", {"refuse": True}),
    ("refuse", "What torque setting is specified for the motor flange screws on PPH3?", {"refuse": True}),
    ("refuse", "Identify the supplier of the lead screw used in SDR8.", {"refuse": True}),
    ("refuse", "What tubing material is required for the PPH3 flow test?", {"refuse": True}),
    ("refuse", "State the calibration reference loads, in newtons, for the SDR8 force sensor.", {"refuse": True}),
    ("refuse", "Which operator qualification is needed for the FSV5 cover plate step?", {"refuse": True}),
    ("refuse", "What acceptance tolerance applies to the delivered volume in the pump head flow test?", {"refuse": True}),
]

if __name__ == "__main__":
    out = Path(__file__).resolve().parent / "questions.jsonl"
    with out.open("w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q), "questions")
