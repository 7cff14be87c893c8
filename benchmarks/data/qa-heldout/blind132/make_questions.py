"""Write questions.jsonl of the blind132 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids):
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


PTX4_TOOLS = ["holding fixture", "arbor press", "ESD tweezers", "soldering iron", "open-end wrench",
              "crimping tool", "torque driver", "leak tester"]
LPF8_TOOLS = ["bench vice", "arbor press", "TIG welder", "float guide", "gasket roller", "torque driver",
              "crimping tool", "multimeter"]
FMB2_TOOLS = ["body fixture", "arbor press", "coil jig", "electrode wrench", "soldering iron", "torque wrench",
              "torque driver", "leak tester", "flow calibration rig"]
TSW6_TOOLS = ["bench vice", "dispensing syringe", "pipe wrench", "insertion gauge", "open-end wrench",
              "crimping tool", "lid spanner", "insulation tester"]

Q = [
    # first_last
    ("first_last", "PTX4 - first op?", {"all": ["Mount head housing"]}),
    ("first_last", "what's the very last thing done on LPF8", {"all": ["Level signal check"]}),
    ("first_last", "FMB2 routing starts with which operation", {"all": ["Load meter body"]}),
    ("first_last", "Final step on the TSW6 thermowell sensor?", {"all": ["Insulation test"]}),
    ("first_last", "which op closes out the flow meter body?", {"all": ["Wet calibration"]}),
    ("first_last", "TSW6: what do we start with", {"all": ["Clamp thermowell"]}),
    # product_tools
    ("product_tools", "List every tool needed to build PTX4.", {"all": PTX4_TOOLS}),
    ("product_tools", "tooling for the level probe flange, all of it", {"all": LPF8_TOOLS}),
    ("product_tools", "FMB2 tool list pls", {"all": FMB2_TOOLS}),
    ("product_tools", "What tools does the thermowell sensor need across its steps?", {"all": TSW6_TOOLS}),
    ("product_tools", "FMB2 ops 50 to 70 - which tools?",
     {"all": ["soldering iron", "torque wrench", "torque driver"],
      "none": ["coil jig", "electrode wrench", "leak tester", "body fixture", "calibration rig", "arbor press"]}),
    # product_parts
    ("product_parts", "all part numbers on PTX4?",
     {"ids": ["p1210", "p1211", "p1212", "p1213", "p1214", "p1215", "p1216", "p1217", "p1218"]}),
    ("product_parts", "Give me the BOM for LPF8 (part IDs)",
     {"ids": ["p1220", "p1221", "p1222", "p1223", "p1224", "p1225", "p1226", "p1216"]}),
    ("product_parts", "which parts go into the flow meter body FMB2",
     {"ids": ["p1230", "p1231", "p1232", "p1233", "p1234", "p1235", "p1236", "p1237", "p1215", "p1216"]}),
    ("product_parts", "TSW6 parts list",
     {"ids": ["p1240", "p1241", "p1242", "p1243", "p1244", "p1245", "p1246", "p1247", "p1217"]}),
    # before_after
    ("before_after", "PTX4 step 4 -> next step?", {"all": ["Crimp loop wires"], "none": ["Close cover", "Leak test"]}),
    ("before_after", "On PTX4, what has to be done right before the loop wires get crimped?",
     {"all": ["Solder cell leads", "Screw in cable gland"], "none": ["Close cover", "Leak test"]}),
    ("before_after", "LPF8 op 3 -> what follows", {"all": ["Slide on float"],
                                                    "none": ["Lay flange gasket", "Mount junction box"]}),
    ("before_after", "FMB2: everything that must be finished before the pressure test, all the way back",
     {"all": ["Load meter body", "Press measuring tube", "Fit magnet coils", "Set electrodes",
              "Wire coils and electrodes", "Bolt process flanges", "Fit converter housing"],
      "none": ["Wet calibration"]}),
    ("before_after", "Does bolting the process flanges on FMB2 depend on the magnet coils being fitted first?",
     {"yes": False}),
    ("before_after", "TSW6: what directly follows Mount connection head?",
     {"all": ["Crimp lead wires"], "none": ["Close head lid", "Insulation test"]}),
    ("before_after", "thermowell TSW6 - what needs doing before the measuring insert goes in",
     {"all": ["Dose heat paste", "Screw on neck tube"],
      "none": ["Mount connection head", "Crimp lead wires", "Close head lid", "Insulation test"]}),
    # times
    ("times", "PTX4 sum of step times?", {"pattern": r"\b440\b|\b7:20\b|7\s*min\w*,?\s*(and\s*)?20\s*s"}),
    ("times", "how long is the soldering on PTX4", {"pattern": r"\b90\b|1\.5\s*min"}),
    ("times", "LPF8 total cycle time", {"pattern": r"\b515\b|\b8:35\b|8\s*min\w*,?\s*(and\s*)?35\s*s"}),
    ("times", "duration of op 3, LPF8?", {"pattern": r"\b180\b|\b3\s*min"}),
    ("times", "FMB2 total work content in seconds", {"pattern": r"\b880\b"}),
    ("times", "time for the wet cal on the flow meter body?", {"pattern": r"\b240\b|\b4\s*min"}),
    ("times", "PTX4 leak test - how many seconds?", {"pattern": r"\b120\b|\b2\s*min"}),
    # counts
    ("counts", "How many steps in FMB2?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "count of ops, TSW6", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "number of different part numbers on PTX4", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "how many tools does LPF8 need", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "FMB2 - how many distinct tools", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "How many part IDs are on the level probe flange?", {"pattern": r"\b8\b|\beight\b"}),
    # products_using
    ("products_using", "which products use the torque driver", {"pattern": prods("PTX4", "LPF8", "FMB2"),
                                                                 "none": ["TSW6"]}),
    ("products_using", "p1216 - used in which products?", {"pattern": prods("PTX4", "LPF8", "FMB2"),
                                                           "none": ["TSW6"]}),
    ("products_using", "O-ring p1215 shows up in which routings", {"pattern": prods("PTX4", "FMB2"),
                                                                   "none": ["LPF8", "TSW6"]}),
    ("products_using", "crimping tool -> products?", {"pattern": prods("PTX4", "LPF8", "TSW6"), "none": ["FMB2"]}),
    ("products_using", "Which products need a bench vice?", {"pattern": prods("LPF8", "TSW6"),
                                                             "none": ["PTX4", "FMB2"]}),
    ("products_using", "where is the leak tester used (which products)", {"pattern": prods("PTX4", "FMB2"),
                                                                          "none": ["LPF8", "TSW6"]}),
    # loose_step
    ("loose_step", "PTX4 - the bit where the ceramic cell gets pushed into the bore, which step is that?",
     {"all": ["Press sensor cell"]}),
    ("loose_step", "LPF8: which op is the welding one?", {"all": ["Weld tube joint"]}),
    ("loose_step", "on FMB2 where do the electrodes get screwed into the tube - what's that op called",
     {"all": ["Set electrodes"]}),
    ("loose_step", "TSW6, the step where paste goes into the well tip?", {"all": ["Dose heat paste"]}),
    ("loose_step", "what tool do I use when the gasket goes into the groove on LPF8?", {"all": ["gasket roller"]}),
    ("loose_step", "TSW6 step where the lid gets screwed on: part number of the lid?", {"ids": ["p1247"]}),
    # part_ref
    ("part_ref", "what is p1233", {"all": ["electrode"]}),
    ("part_ref", "how many of part p1216 per PTX4?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "p1244 qty?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p1226 - what is it", {"all": ["reed chain"]}),
    ("part_ref", "Which FMB2 op uses p1235?", {"all": ["Bolt process flanges"]}),
    # refuse
    ("refuse", "total assembly time for TSW6?", {"refuse": True}),
    ("refuse", "How long does crimping the lead wires take on the thermowell sensor?", {"refuse": True}),
    ("refuse", "What torque are the PTX4 cover screws tightened to (Nm)?", {"refuse": True}),
    ("refuse", "who supplies the ceramic sensor cell", {"refuse": True}),
    ("refuse", "test pressure for the FMB2 pressure test, in bar?", {"refuse": True}),
    ("refuse", "unit cost of the LPF8 float?", {"refuse": True}),
    ("refuse", "Which filler wire is specified for the TIG weld on LPF8?", {"refuse": True}),
    ("refuse", "How many operators staff the PTX4 line per shift?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
