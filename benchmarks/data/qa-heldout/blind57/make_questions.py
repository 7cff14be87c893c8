"""Write questions.jsonl of the blind57 held-out set (run from this folder): python make_questions.py"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

SDC3_PARTS = ["p5801", "p5802", "p5803", "p5804", "p5805", "p5806", "p5807", "p5808", "p5809"]
SRG5_PARTS = ["p5821", "p5822", "p5823", "p5809", "p5824", "p5825", "p5826", "p5827", "p5828", "p5829"]
SPT7_PARTS = ["p5841", "p5842", "p5843", "p5844", "p5845", "p5846", "p5809", "p5847"]

Q = [
    # first_last (6)
    ("first_last", "Q: first op on SDC3?", {"all": ["Mount clamp housing"]}),
    ("first_last", "SDC3 clamp asm - what's the final operation before it ships?", {"all": ["Function test"]}),
    ("first_last", "Which operation is SRG5 started with?", {"all": ["Load regulator body"]}),
    ("first_last", "suction regulator: last thing done on the routing?", {"all": ["Leak test"]}),
    ("first_last", "Opening step of the spirometer turbine head work instruction, please", {"all": ["Seat turbine housing"]}),
    ("first_last", "SPT7 - what does the operator finish off with?", {"all": ["Calibration check"]}),
    # product_tools (5)
    ("product_tools", "Q: tools for SDC3?", {"all": ["assembly fixture", "lead screw driver", "arbor press", "spring hook",
                                                  "ESD tweezers", "torque driver", "force gauge"]}),
    ("product_tools", "Tooling list needed at the bench to build a suction regulator SRG5", {"all": ["body nest", "diaphragm tool",
                                                  "torque driver", "arbor press", "hex key", "push tool", "leak tester"]}),
    ("product_tools", "which tools are utilised across the whole SPT7 instruction?", {"all": ["holding fixture", "ESD tweezers",
                                                  "arbor press", "torque driver", "push tool", "calibration syringe"]}),
    ("product_tools", "What kit does the operator need for the spirometer head, every op?", {"all": ["holding fixture", "ESD tweezers",
                                                  "arbor press", "torque driver", "push tool", "calibration syringe"]}),
    ("product_tools", "syringe driver clamp: list every tool used on it", {"all": ["assembly fixture", "lead screw driver", "arbor press",
                                                  "spring hook", "ESD tweezers", "torque driver", "force gauge"]}),
    # product_parts (4)
    ("product_parts", "Full parts list (pn + qty) for SDC3 pls", {"ids": SDC3_PARTS}),
    ("product_parts", "Which components go into the SRG5 suction regulator?", {"ids": SRG5_PARTS}),
    ("product_parts", "BOM for spirometer turbine head SPT7?", {"ids": SPT7_PARTS}),
    ("product_parts", "What parts are consumed building one suction regulator?", {"ids": SRG5_PARTS}),
    # before_after (7)
    ("before_after", "SDC3: what has to be finished before the syringe sensor can be fitted?",
     {"all": ["Fit half-nut", "Mount clamp lever"], "none": ["Close cover", "Function test"]}),
    ("before_after", "On SDC3, which op comes straight after the clamp spring is installed?",
     {"all": ["Mount clamp lever"], "none": ["Insert lead screw", "Close cover"]}),
    ("before_after", "SRG5 - what must be done before the hose barb is attached?",
     {"all": ["Install control knob", "Fit overflow filter"], "none": ["Leak test"]}),
    ("before_after", "Once the vacuum gauge has been pressed in on SRG5, what's the next op?",
     {"all": ["Fit overflow filter"], "none": ["Fit bonnet", "Install control knob", "Leak test"]}),
    ("before_after", "SPT7: what is the very next op once the rotor has been fitted?",
     {"all": ["Press outlet grille"], "none": ["Calibration check", "Insert stator vane"]}),
    ("before_after", "Which SRG5 ops need to be complete, directly or further back, before the control knob goes on?",
     {"all": ["Load regulator body", "Insert diaphragm", "Fit bonnet"],
      "none": ["Press vacuum gauge", "Fit overflow filter", "Attach hose barb", "Leak test"]}),
    ("before_after", "SDC3 - everything upstream of the clamp lever being mounted?",
     {"all": ["Mount clamp housing", "Install clamp spring"],
      "none": ["Insert lead screw", "Fit half-nut", "Fit syringe sensor", "Close cover", "Function test"]}),
    # times (7)
    ("times", "How long does step 2 on SDC3 take?", {"pattern": r"\b45\b"}),
    ("times", "SDC3 function test - time allowed?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "Total cycle time for one SDC3 clamp, all steps added up", {"pattern": r"\b360\b|\b6\s*min"}),
    ("times", "Labour time booked against op 30 on SRG5?", {"pattern": r"\b50\b"}),
    ("times", "How long is allowed for the leak test on the suction regulator?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "SRG5 total work content in seconds?", {"pattern": r"\b345\b"}),
    ("times", "time for the bit on SDC3 where the sensor is clipped into the lever", {"pattern": r"\b60\b|\b1\s*min"}),
    # counts (6)
    ("counts", "No. of steps on SDC3?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many operations are there in the SPT7 instruction?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many distinct tools does the suction regulator need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Count of different part numbers on SPT7", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "SRG5: how many ops in the routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many separate tools are used on the spirometer turbine head?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using (6)
    ("products_using", "Which products use the torque driver?", {"all": ["SDC3", "SRG5", "SPT7"]}),
    ("products_using", "push tool - which products is it needed on?",
     {"pattern": r"(?=.*\bSRG5\b)(?=.*\bSPT7\b)", "none": ["SDC3"]}),
    ("products_using", "ESD tweezers - which assemblies call for them?",
     {"pattern": r"(?=.*\bSDC3\b)(?=.*\bSPT7\b)", "none": ["SRG5"]}),
    ("products_using", "Where is the arbor press used - which products?", {"all": ["SDC3", "SRG5", "SPT7"]}),
    ("products_using", "Which products are the M2 screws fitted to?", {"all": ["SDC3", "SRG5", "SPT7"]}),
    ("products_using", "Which product is the force gauge needed for?", {"pattern": r"\bSDC3\b", "none": ["SRG5", "SPT7"]}),
    # loose_step (6)
    ("loose_step", "SDC3 - the op where the lead screw gets threaded in: what tool?", {"all": ["lead screw driver"]}),
    ("loose_step", "On the regulator, which step is it where the diaphragm is laid over the chamber?", {"all": ["Insert diaphragm"]}),
    ("loose_step", "SRG5: the bit where the PTFE tape goes on the thread - which op is that?", {"all": ["Attach hose barb"]}),
    ("loose_step", "SPT7 - what tool for clipping the IR board over the rotor window?", {"all": ["torque driver"]}),
    ("loose_step", "Which SPT7 step is the one where the grille gets pressed on?", {"all": ["Press outlet grille"]}),
    ("loose_step", "SDC3 when the cover is closed up, which parts are used?", {"ids": ["p5808", "p5809"]}),
    # part_ref (5)
    ("part_ref", "what is p5806?", {"all": ["pivot pin"]}),
    ("part_ref", "How many of pn p5809 go into one SDC3?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "p5844 - what part is it and what qty on SPT7?", {"all": ["jewel bearing"], "pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "In which op is p5827 fitted on SRG5?", {"all": ["Fit overflow filter"]}),
    ("part_ref", "What is part p5822 used for?", {"all": ["diaphragm"]}),
    # refuse (8)
    ("refuse", "What torque setting is used on the clamp cover screws of SDC3?", {"refuse": True}),
    ("refuse", "How long does the calibration check on the spirometer head take?", {"refuse": True}),
    ("refuse", "What colour is the SDC3 clamp cover?", {"refuse": True}),
    ("refuse", "Which supplier provides the silicone diaphragm for the suction regulator?", {"refuse": True}),
    ("refuse", "What leak rate is the acceptance limit in the SRG5 leak test?", {"refuse": True}),
    ("refuse", "What glove size should operators wear on the SDC3 line?", {"refuse": True}),
    ("refuse", "What is the unit cost of the IR sensor board?", {"refuse": True}),
    ("refuse", "Which ISO cleanroom class is the spirometer head assembled in?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
