"""Write questions.jsonl of the blind65 held-out set (run from this folder). Expectations follow the
documents in docs/ as `kb show <ID> --json` prints them (times in seconds as stored)."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def every(*ids: str) -> str:
    """Whole-word pattern: the answer names every product in ids (any order, any line)."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


FTR4_TOOLS = ["tray fixture", "torque driver", "cable tie gun", "snap fixture", "connector press", "fan tester"]
BSM9_TOOLS = ["housing nest", "cell press", "pad applicator", "laser welder", "torque driver", "insulation tester"]
CBX7_TOOLS = ["assembly fixture", "torque driver", "fuse insertion tool", "MC4 spanner", "crimp tool", "insulation tester"]
DCS5_TOOLS = ["holding jig", "contact press", "shaft gauge", "crimp tool", "torque driver", "insulation tester"]

Q = [
    # first_last
    ("first_last", "Which operation is first on FTR4?", {"all": ["Place tray frame"]}),
    ("first_last", "With what we finish the battery module BSM9?", {"all": ["End-of-line test"]}),
    ("first_last", "The combiner box CBX7, what is done at the very end of it?", {"all": ["Insulation test"]}),
    ("first_last", "How begins the assembly of DCS5?", {"all": ["Seat switch body"]}),
    ("first_last", "Last operation for fan tray FTR4 please", {"all": ["Fan run test"]}),
    ("first_last", "BSM9 is starting with which step?", {"all": ["Load module housing"]}),
    # product_tools
    ("product_tools", "Which tools I need for FTR4?", {"all": FTR4_TOOLS}),
    ("product_tools", "All the tools for the battery module, please list them", {"all": BSM9_TOOLS}),
    ("product_tools", "What tooling is used on CBX7 in total?", {"all": CBX7_TOOLS}),
    ("product_tools", "For the DC isolator switch which tools must be at the station?", {"all": DCS5_TOOLS}),
    ("product_tools", "inverter fan tray - what tools does it take to build it", {"all": FTR4_TOOLS}),
    # product_parts
    ("product_parts", "Give me all parts of FTR4 with their numbers",
     {"ids": ["p6401", "p6402", "p6403", "p6404", "p6405", "p6406"]}),
    ("product_parts", "Which parts go into battery module BSM9?",
     {"ids": ["p6420", "p6421", "p6422", "p6423", "p6424", "p6425", "p6426", "p6427", "p6405"]}),
    ("product_parts", "Parts list of CBX7, complete",
     {"ids": ["p6440", "p6441", "p6442", "p6443", "p6444", "p6445", "p6446", "p6447", "p6448", "p6403"]}),
    ("product_parts", "what components has the DCS5 switch",
     {"ids": ["p6460", "p6461", "p6462", "p6463", "p6464", "p6465"]}),
    # before_after
    ("before_after", "What must be finished before of step 5 on FTR4?",
     {"all": ["Route fan cables", "Fit finger guards"], "none": ["Fan run test"]}),
    ("before_after", "On FTR4 need the finger guards the fans mounted first?", {"yes": False}),
    ("before_after", "BSM9: when the busbars are welded, which operation comes next?", {"all": ["Mount BMS board"]}),
    ("before_after", "Which operations of BSM9 must be done before the thermal pad is applied?",
     {"all": ["Load module housing"], "none": ["Insert cells", "Insert cell holders", "Weld busbars"]}),
    ("before_after", "DCS5, before to mount the handle, what has to be done?",
     {"all": ["Fit rotary shaft", "Crimp terminals"], "none": ["Insulation test"]}),
    ("before_after", "For DCS5 is the crimping of terminals depending on the rotary shaft being fitted?", {"yes": False}),
    ("before_after", "CBX7: what follows directly after Install MC4 connectors?",
     {"all": ["Wire strings"], "none": ["Close front cover"]}),
    # times
    ("times", "How long takes step 2 of FTR4?", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "Total time of FTR4, all steps together?", {"pattern": r"\b345\b|5 ?min\w* (and )?45"}),
    ("times", "BSM9 how much time for the welding of the busbars?", {"pattern": r"\b150\b|2\.5 ?min"}),
    ("times", "Sum of all the times of the battery module?", {"pattern": r"\b630\b|10\.5 ?min"}),
    ("times", "The crimping on DCS5, how many seconds it takes?", {"pattern": r"\b120\b"}),
    ("times", "DCS5 complete, how long in total?", {"pattern": r"\b290\b"}),
    ("times", "In FTR4 the run test of the fans takes how long?", {"pattern": r"\b90\b|1\.5 ?min"}),
    # counts
    ("counts", "How much steps has BSM9?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different part numbers are in DCS5?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools are used for CBX7?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How much lithium cells go in one BSM9?", {"pattern": r"\b16\b|\bsixteen\b"}),
    ("counts", "Number of steps for the fan tray FTR4?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "CBX7, how much MC4 connectors are needed?", {"pattern": r"\b8\b|\beight\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?", {"pattern": every("FTR4", "BSM9", "CBX7", "DCS5")}),
    ("products_using", "The insulation tester, in which products it is needed?",
     {"pattern": every("BSM9", "CBX7", "DCS5"), "none": ["FTR4"]}),
    ("products_using", "Where we use the crimp tool?", {"pattern": every("CBX7", "DCS5"), "none": ["FTR4", "BSM9"]}),
    ("products_using", "Which products need the M4 screws?", {"pattern": every("FTR4", "BSM9"), "none": ["CBX7", "DCS5"]}),
    ("products_using", "Cable ties are used in what products?", {"pattern": every("FTR4", "CBX7"), "none": ["BSM9", "DCS5"]}),
    ("products_using", "For which product is the cell press?", {"pattern": every("BSM9"), "none": ["FTR4", "CBX7", "DCS5"]}),
    # loose_step
    ("loose_step", "On BSM9 which operation is the one where the laser joins the cells together?", {"all": ["Weld busbars"]}),
    ("loose_step", "FTR4: the step where the cables get tied down, what tool is it?", {"all": ["cable tie gun"]}),
    ("loose_step", "In CBX7 where the fuses are put in, which step number is this?", {"pattern": r"\b3\b"}),
    ("loose_step", "DCS5 the bit where the red handle is pushed on the shaft, how long?", {"pattern": r"\b25\b"}),
    ("loose_step", "BSM9, laying the pad on the floor of housing - with which tool?", {"all": ["pad applicator"]}),
    ("loose_step", "FTR4 after the guards are clipped over the fan holes, what comes?", {"all": ["Plug connector board"]}),
    # part_ref
    ("part_ref", "What is p6422 for?", {"all": ["lithium cell"]}),
    ("part_ref", "How many of part p6444 we need?", {"pattern": r"\b8\b|\beight\b"}),
    ("part_ref", "p6463 is used in which step?", {"all": ["Crimp terminals"]}),
    ("part_ref", "part p6404, how much pieces?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "What part is p6446 and where it goes?", {"all": ["surge arrester"]}),
    # refuse
    ("refuse", "What torque for the lid screws on BSM9?", {"refuse": True}),
    ("refuse", "Which supplier delivers the axial fans of FTR4?", {"refuse": True}),
    ("refuse", "How much costs one DC isolator switch DCS5?", {"refuse": True}),
    ("refuse", "What is the power setting of the laser welder for BSM9?", {"refuse": True}),
    ("refuse", "Which ampere rating have the string fuses in CBX7?", {"refuse": True}),
    ("refuse", "How long takes the insulation test on CBX7?", {"refuse": True}),
    ("refuse", "How many operators work on the FTR4 station?", {"refuse": True}),
    ("refuse", "What IP protection class has the combiner box CBX7?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    print(len(Q))
