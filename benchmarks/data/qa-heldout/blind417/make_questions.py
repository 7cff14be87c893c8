"""Write questions.jsonl of the blind417 held-out set (run from this folder).

Every expectation follows the committed documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Products: CTC4 (Markdown), TMC2 (xlsx), AER9 (CSV, document order),
ASC6 (numbered text, no times).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(yes, no):
    """Whole-word match of every product in `yes` (any order, any line); `no` must not appear."""
    pat = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in yes)
    return {"pattern": pat, "none": list(no)}


CTC4_TOOLS = ["holding fixture", "seal press", "disc tweezers", "grease dispenser", "torque wrench", "leak tester"]
TMC2_TOOLS = ["holding fixture", "element gripper", "spring hook", "O-ring cone", "torque wrench", "thermostat test rig"]
AER9_TOOLS = ["aerator nest", "seal press", "screen tweezers", "insert pusher", "flow meter"]
ASC6_TOOLS = ["holding fixture", "O-ring cone", "grease dispenser", "spool pusher", "torque wrench", "leak tester"]

Q = [
    # first_last (6)
    ("first_last", "ctc4 whats the very first thing i do", {"all": ["Load housing"]}),
    ("first_last", "ctc4 last op before it leaves the cell?", {"all": ["Leak test"]}),
    ("first_last", "tmc2 which step do i kick off with", {"all": ["Load cartridge body"]}),
    ("first_last", "tmc2 what does the routing end on", {"all": ["Calibrate temperature"]}),
    ("first_last", "aer9 final operaton", {"all": ["Flow check"]}),
    ("first_last", "asc6 where do i start on this one", {"all": ["Load cartridge shell"]}),
    # product_tools (5)
    ("product_tools", "ctc4 what tools do i need at the bench, all of them", {"all": CTC4_TOOLS}),
    ("product_tools", "tmc2 tool list pls", {"all": TMC2_TOOLS}),
    ("product_tools", "aer9 which tools get used", {"all": AER9_TOOLS, "none": ["torque wrench"]}),
    ("product_tools", "asc6 every tool for the whole job", {"all": ASC6_TOOLS}),
    ("product_tools", "aer9 do i need a torque wrench for it", {"yes": False}),
    # product_parts (4)
    ("product_parts", "ctc4 all parts with part numbers",
     {"ids": ["p12300", "p12301", "p12302", "p12303", "p12304", "p12305", "p12306", "p12307"]}),
    ("product_parts", "tmc2 what parts go into it",
     {"ids": ["p12306", "p12308", "p12309", "p12310", "p12311", "p12312"]}),
    ("product_parts", "aer9 parts to pick for one aerator", {"ids": ["p12313", "p12314", "p12315", "p12316", "p12317"]}),
    ("product_parts", "asc6 bom?", {"ids": ["p12304", "p12306", "p12307", "p12318", "p12319"]}),
    # before_after (7)
    ("before_after", "ctc4 step 6 what comes directly before it",
     {"all": ["Press base seal", "Insert spindle"], "none": ["Leak test"]}),
    ("before_after", "tmc2 everything that has to be finished before the adjusting spindle gets screwed in",
     {"all": ["Load cartridge body", "Insert wax element", "Fit return spring", "Fit body O-rings",
              "Mount regulating piston"], "none": ["Calibrate temperature"]}),
    ("before_after", "tmc2 done the body o rings, whats next",
     {"all": ["Screw in adjusting spindle"], "none": ["Insert wax element", "Fit return spring"]}),
    ("before_after", "ctc4 does base seal have to go in before the fixed disc", {"yes": False}),
    ("before_after", "asc6 what needs doing before i push the spool in",
     {"all": ["Fit spool O-rings", "Grease shell bore"], "none": ["Screw on top cap", "Leak test"]}),
    ("before_after", "aer9 after the mesh screens what do i do", {"all": ["Click in jet insert"],
                                                               "none": ["Set housing", "Press flow restrictor"]}),
    ("before_after", "ctc4 which steps all come after greasing the moving disc, right to the end",
     {"all": ["Insert spindle", "Screw on top cap", "Leak test"],
      "none": ["Load housing", "Insert fixed disc"]}),
    # times (7)
    ("times", "ctc4 how long is step 6", {"pattern": r"\b90\b|\b1[.,]5 ?min"}),
    ("times", "tmc2 calibration time?", {"pattern": r"\b180\b|\b3 ?min"}),
    ("times", "aer9 total time for one piece", {"pattern": r"\b110\b|\b1 ?min\w* (and )?50 ?s"}),
    ("times", "ctc4 whole cycle time start to finish", {"pattern": r"\b400\b|\b6 ?min\w* (and )?40 ?s"}),
    ("times", "tmc2 how long to put the piston on", {"pattern": r"\b45\b|\b0[.,]75 ?min"}),
    ("times", "aer9 step 3 secs", {"pattern": r"\b25\b"}),
    ("times", "tmc2 sum of all op times", {"pattern": r"\b450\b|\b7[.,]5 ?min|\b7 ?min\w* (and )?30 ?s"}),
    # counts (6)
    ("counts", "ctc4 how many steps in total", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "aer9 no. of operations", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "tmc2 how many different tools", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "asc6 how many o-rings go in altogether", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "ctc4 how many diffrent part numbers", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "aer9 how many tools do i have to set out", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using (6)
    ("products_using", "which products use the torque wrench", prods(["ctc4", "tmc2", "asc6"], ["aer9"])),
    ("products_using", "seal press is used on what products", prods(["ctc4", "aer9"], ["tmc2", "asc6"])),
    ("products_using", "where does p12306 get used, which cartridges", prods(["ctc4", "tmc2", "asc6"], ["aer9"])),
    ("products_using", "what products need the leak tester", prods(["ctc4", "asc6"], ["tmc2", "aer9"])),
    ("products_using", "p12307 goes into which products", prods(["ctc4", "asc6"], ["tmc2", "aer9"])),
    ("products_using", "o-ring cone which products", prods(["tmc2", "asc6"], ["ctc4", "aer9"])),
    # loose_step (6)
    ("loose_step", "ctc4 the bit where the seal gets pushed into the groove at the bottom", {"all": ["Press base seal"]}),
    ("loose_step", "tmc2 step where the wax thing drops in", {"all": ["Insert wax element"]}),
    ("loose_step", "aer9 which step do the screens get layed in", {"all": ["Stack mesh screens"]}),
    ("loose_step", "asc6 when do we smear the grease in the bore", {"all": ["Grease shell bore"]}),
    ("loose_step", "tmc2 the step where u set the water to 38 degrees", {"all": ["Calibrate temperature"]}),
    ("loose_step", "aer9 what tool for clicking the jet thing in", {"all": ["insert pusher"]}),
    # part_ref (5)
    ("part_ref", "what is p12314 for", {"all": ["flow restrictor"]}),
    ("part_ref", "tmc2 how many of p12306", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "p12319 which step uses it", {"all": ["Fit spool O-rings"]}),
    ("part_ref", "asc6 p12307 what part is that", {"all": ["top cap"]}),
    ("part_ref", "aer9 how many p12315 per aerator", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse (8)
    ("refuse", "asc6 how long does the leak test take", {"refuse": True}),
    ("refuse", "asc6 cycle time for the whole cartridge?", {"refuse": True}),
    ("refuse", "tmc2 what torque on the adjusting spindle", {"refuse": True}),
    ("refuse", "ctc4 who supplies the ceramic discs", {"refuse": True}),
    ("refuse", "tmc2 leak test pressure?", {"refuse": True}),
    ("refuse", "aer9 which grease goes on the o-rings", {"refuse": True}),
    ("refuse", "ctc4 how much does one cartridge cost", {"refuse": True}),
    ("refuse", "xr55 cartridge cycle time", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
