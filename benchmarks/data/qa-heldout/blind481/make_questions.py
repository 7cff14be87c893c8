"""Write questions.jsonl of the blind481 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_questions.py

Every expectation follows the documents in docs/ as `kb show <ID> --json` reads them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def has_all(*ids):
    """A pattern that needs every product ID as a whole word, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "What's the very first thing we do when building an FTX4 fan tray?", all=["Load tray frame"])
q("first_last", "Which operation closes out the FTX4 routing?", all=["Spin test"])
q("first_last", "FTB6 - where does assembly start?", all=["Load blower housing"])
q("first_last", "what's the final step on the blower tray FTB6", all=["Apply rating label"])
q("first_last", "First op for the PV string terminal block TBK3?", all=["Load insulating base"])
q("first_last", "Which step finishes off a TBD5 terminal block?", all=["Final visual check"])

# product_tools (5)
q("product_tools", "I'm kitting the FTX4 station, which tools do I need for the whole tray?",
  all=["tray fixture", "torque driver", "guard clip tool", "cable tie gun", "crimping tool", "ESD tweezers",
       "fan test rig"])
q("product_tools", "List all the tooling for the inverter blower tray.",
  all=["tray fixture", "torque driver", "arbor press", "filter frame jig", "cable tie gun", "vibration meter",
       "label printer"])
q("product_tools", "What equipment does the PV string terminal block need across all its ops?",
  all=["rail holder", "arbor press", "clip inserter", "torque driver", "fuse inserter", "continuity tester",
       "marker applicator"])
q("product_tools", "tools used on TBD5?",
  all=["assembly nest", "arbor press", "torque driver", "insulation tester", "marker applicator", "magnifier lamp"])
q("product_tools", "Does the FTB6 build need a crimping tool anywhere?", yes=False)

# product_parts (4)
q("product_parts", "Give me the full parts list for FTX4.",
  ids=["p13360", "p13361", "p13362", "p13363", "p13364", "p13365", "p13366"])
q("product_parts", "Which part numbers go into one FTB6 blower tray?",
  ids=["p13364", "p13365", "p13367", "p13368", "p13369", "p13370", "p13371", "p13372"])
q("product_parts", "what components does TBK3 consume?",
  ids=["p13373", "p13374", "p13375", "p13376", "p13377", "p13378"])
q("product_parts", "Bill of materials for the AC output terminal block, please.",
  ids=["p13374", "p13376", "p13377", "p13379"])

# before_after (8)
q("before_after", "On FTX4, what does step 6 wait for directly?",
  all=["Fit finger guards", "Crimp connector"], none=["Spin test"])
q("before_after", "Which FTX4 steps have to be done, directly or further back, before the connector can be crimped?",
  all=["Route fan harness", "Load tray frame"],
  none=["Mount fans", "Fit finger guards", "Plug fan leads", "Spin test"])
q("before_after", "Right after the fans are mounted on FTX4, what's next?",
  all=["Fit finger guards"], none=["Route fan harness", "Crimp connector", "Spin test"])
q("before_after", "Once the inlet ring is pressed in on FTB6, which step can follow it?",
  all=["Insert filter mat"], none=["Connect motor cable", "Mount blower motor", "Apply rating label"])
q("before_after", "What does the vibration check on FTB6 have to wait for?",
  all=["Insert filter mat", "Connect motor cable"], none=["Apply rating label"])
q("before_after", "Which FTB6 operations can only happen after the blower motor is mounted, counting knock-on ones?",
  all=["Connect motor cable", "Vibration check", "Apply rating label"],
  none=["Press inlet ring", "Insert filter mat", "Load blower housing"])
q("before_after", "For TBK3, what all has to be finished before op 50 may start, including indirect predecessors?",
  all=["Fit fuse clips", "Load insulating base"],
  none=["Insert busbar", "Mount screw clamps", "Continuity test", "Clip marker strip"])
q("before_after", "TBD5: which step comes next after the insulation test?",
  all=["Clip marker strip"], none=["Load terminal housing", "Insert phase busbars"])

# times (7)
q("times", "How long is the spin test on FTX4?", pattern=r"\b150\b|\b2\.5 ?min")
q("times", "What's the total work content of one FTX4 tray, all steps added up?", pattern=r"\b495\b")
q("times", "Step 2 on FTB6, how much time does it take?", pattern=r"\b180\b|\b3 ?min")
q("times", "How many seconds do we budget for sliding the filter mat in on the blower tray FTB6?", pattern=r"\b35\b")
q("times", "Sum of all step times for FTB6?", pattern=r"\b465\b")
q("times", "How long does op 40 take on TBK3?", pattern=r"\b60\b|\b1 ?min")
q("times", "What's the total assembly time of a TBK3 terminal block?", pattern=r"\b220\b")

# counts (6)
q("counts", "How many steps are there in the FTX4 routing?", pattern=r"\b7\b")
q("counts", "How many operations does the TBD5 instruction have?", pattern=r"\b6\b")
q("counts", "How many different tools are used to build FTB6?", pattern=r"\b7\b")
q("counts", "Number of distinct tools at the TBK3 line?", pattern=r"\b7\b")
q("counts", "How many distinct part numbers does the FTB6 blower tray have?", pattern=r"\b8\b")
q("counts", "How many M4 screws does one FTX4 take?", pattern=r"\b8\b")

# products_using (6)
q("products_using", "Which products need the torque driver?", pattern=has_all("FTX4", "FTB6", "TBK3", "TBD5"))
q("products_using", "Where else is the tray fixture used, which products?", pattern=has_all("FTX4", "FTB6"),
  none=["TBK3", "TBD5"])
q("products_using", "which of our products use the arbor press", pattern=has_all("FTB6", "TBK3", "TBD5"),
  none=["FTX4"])
q("products_using", "What products is p13365 built into?", pattern=has_all("FTX4", "FTB6"), none=["TBK3", "TBD5"])
q("products_using", "Which assemblies take the marker strip p13376?", pattern=has_all("TBK3", "TBD5"),
  none=["FTX4", "FTB6"])
q("products_using", "Which products use cable ties?", pattern=has_all("FTX4", "FTB6"), none=["TBK3", "TBD5"])

# loose_step (6)
q("loose_step", "On FTX4, what tool is used for the bit where the guards get clipped over the fans?",
  all=["guard clip tool"])
q("loose_step", "In FTX4, which step is the one where the wires get crimped into the plug housing?",
  all=["Crimp connector"])
q("loose_step", "FTB6: what do we use when the blower gets bolted onto the flange?", all=["torque driver"])
q("loose_step", "For the blower tray, which step measures how much the blower shakes?", all=["Vibration check"])
q("loose_step", "What tool does the operator use to push the string fuses into their clips on TBK3?",
  all=["fuse inserter"])
q("loose_step", "On TBD5, what's the step where the phases are checked against each other at high voltage?",
  all=["Insulation test"])

# part_ref (5)
q("part_ref", "What is p13369 for?", all=["inlet ring"])
q("part_ref", "How many p13375 go into a TBK3?", pattern=r"\b4\b")
q("part_ref", "Which step uses part p13366?", all=["Crimp connector"])
q("part_ref", "what's p13379", all=["terminal housing"])
q("part_ref", "In TBD5, how many of p13374 are fitted?", pattern=r"\b3\b")

# refuse (8): nothing in the documents answers these
q("refuse", "How long does the insulation test on TBD5 take?", refuse=True)
q("refuse", "What torque should the M4 screws on the FTX4 be tightened to?", refuse=True)
q("refuse", "Who supplies the radial blower for FTB6?", refuse=True)
q("refuse", "What does one TBK3 terminal block cost?", refuse=True)
q("refuse", "How many operators work on line C for the blower tray?", refuse=True)
q("refuse", "How heavy is a finished FTX4 fan tray?", refuse=True)
q("refuse", "Which steps of the inverter DC choke DCH2 need a press?", refuse=True)
q("refuse", "What current rating do the string fuses in TBK3 have?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for row in Q:
            f.write(json.dumps(row, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
