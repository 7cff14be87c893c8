"""Write questions.jsonl of the blind462 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` reads them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

BSW27_TOOLS = ["assembly fixture", "ESD tweezers", "soldering iron", "hinge pin press", "gland wrench",
               "torque driver", "leak test rig"]
FLH61_TOOLS = ["weld nest", "float gauge", "magnet press", "ultrasonic welder", "snap fixture", "leak test rig"]
EBS44_TOOLS = ["assembly fixture", "ESD tweezers", "gland wrench", "soldering iron", "dispensing gun",
               "laser marker", "torque driver", "switch tester"]
FCH38_TOOLS = ["weld nest", "arbor press", "dispensing gun", "float gauge", "ultrasonic welder", "snap fixture",
               "torque driver"]

BSW27_PARTS = ["p13040", "p13041", "p13042", "p13043", "p13044", "p13045", "p13046"]
FLH61_PARTS = ["p13047", "p13048", "p13049", "p13050", "p13051"]
EBS44_PARTS = ["p13052", "p13053", "p13044", "p13054", "p13055", "p13057", "p13045"]
FCH38_PARTS = ["p13058", "p13059", "p13049", "p13048", "p13056", "p13051", "p13045"]

PRODUCTS = ["BSW27", "FLH61", "EBS44", "FCH38"]


def users(*ids):
    return {"all": list(ids), "none": [p for p in PRODUCTS if p not in ids]}


Q = [
    # first_last
    ("first_last", "bsw27 - 1st op?", {"all": ["Clamp switch base"]}),
    ("first_last", "last op on FLH61 before it leaves the stn", {"all": ["Pressure test"]}),
    ("first_last", "ebs44 what op do we kick off with", {"all": ["Mount enclosure"]}),
    ("first_last", "FCH38 final op", {"all": ["Float travel check"]}),
    ("first_last", "what closes out the BSW27 routing", {"all": ["Leak test"]}),
    ("first_last", "flh61 starting operation pls", {"all": ["Load lower shell"]}),
    # product_tools
    ("product_tools", "tool list for BSW27, all stns", {"all": BSW27_TOOLS}),
    ("product_tools", "FLH61 - what tooling do i need on the bench", {"all": FLH61_TOOLS}),
    ("product_tools", "ebs44 full tool list", {"all": EBS44_TOOLS}),
    ("product_tools", "which tools go into an fch38 build", {"all": FCH38_TOOLS}),
    ("product_tools", "BSW27 tooling for steps 4 thru 7 only",
     {"all": ["hinge pin press", "gland wrench", "torque driver", "leak test rig"],
      "none": ["soldering iron", "ESD tweezers", "assembly fixture"]}),
    # product_parts
    ("product_parts", "all pn's on BSW27", {"ids": BSW27_PARTS}),
    ("product_parts", "FLH61 parts list w/ part numbers", {"ids": FLH61_PARTS}),
    ("product_parts", "EBS44 bom?", {"ids": EBS44_PARTS}),
    ("product_parts", "what parts get built into fch38", {"ids": FCH38_PARTS}),
    # before_after
    ("before_after", "BSW27 op right after solder lead wires?",
     {"all": ["Fit cable gland"], "none": ["Hang float arm"]}),
    ("before_after", "ebs44: what has to be done before connect pigtail can start",
     {"all": ["Place sensor board", "Fit cable gland"],
      "none": ["Pot electronics", "Mark serial", "Screw lid", "Function test"]}),
    ("before_after", "FCH38 op 70 waits on which ops",
     {"all": ["Weld cage cap", "Snap strainer grid"], "none": ["Float travel check"]}),
    ("before_after", "flh61 whats next once the magnet is pressed in",
     {"all": ["Weld upper shell"], "none": ["Snap strainer grid", "Pressure test"]}),
    ("before_after", "EBS44 everything that has to be finished before screw lid, incl. upstream",
     {"all": ["Mount enclosure", "Place sensor board", "Fit cable gland", "Connect pigtail", "Pot electronics",
              "Mark serial"], "none": ["Function test"]}),
    ("before_after", "fch38 - next op after bond magnet",
     {"all": ["Thread float"], "none": ["Snap strainer grid", "Weld cage cap"]}),
    ("before_after", "bsw27 which ops come after hang float arm, all the way to the end",
     {"all": ["Screw cover", "Leak test"],
      "none": ["Insert reed switch"]}),
    # times
    ("times", "BSW27 step 3 time?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "tot cycle time FLH61", {"pattern": r"\b240\b|\b4\s*min"}),
    ("times", "how long is the leak test on bsw27", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "fch38 op 30 std time", {"pattern": r"\b50\b"}),
    ("times", "FCH38 total work content across all ops", {"pattern": r"\b260\b"}),
    ("times", "flh61 how long to weld the top shell on", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "BSW27 overall time, sum of all steps", {"pattern": r"\b410\b"}),
    # counts
    ("counts", "how many ops on ebs44", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "BSW27 qty of M3 screws in the cover", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "# of different tools for fch38", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "flh61 step count", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many different pn's on BSW27", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "EBS44 pigtail wire qty", {"pattern": r"\b3\b|\bthree\b"}),
    # products_using
    ("products_using", "which products use the torque driver", users("BSW27", "EBS44", "FCH38")),
    ("products_using", "leak test rig - what products run on it", users("BSW27", "FLH61")),
    ("products_using", "who uses p13045", users("BSW27", "EBS44", "FCH38")),
    ("products_using", "p13049 ring magnet goes on which assys", users("FLH61", "FCH38")),
    ("products_using", "ultrasonic welder needed for which products", users("FLH61", "FCH38")),
    ("products_using", "where is the dispensing gun used, which products", users("EBS44", "FCH38")),
    # loose_step
    ("loose_step", "BSW27 which step is the one where the reed goes into the pocket",
     {"all": ["Insert reed switch"]}),
    ("loose_step", "ebs44 the potting bit - what tool", {"all": ["dispensing gun"]}),
    ("loose_step", "which op is it where the float gets slid over the rod on fch38", {"all": ["Thread float"]}),
    ("loose_step", "FLH61 - step where the foam gets laid in the shell, tool?", {"all": ["float gauge"]}),
    ("loose_step", "ebs44 serial no. engraving step, what does it use", {"all": ["laser marker"]}),
    ("loose_step", "bsw27 when the leads get soldered on, which pn goes in", {"ids": ["p13042"]}),
    # part_ref
    ("part_ref", "what is p13059 for", {"all": ["guide rod"]}),
    ("part_ref", "qty of p13054 per unit", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "p13056 - which product and which op", {"all": ["FCH38", "cage cap"]}),
    ("part_ref", "pn p13042 how many per switch", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p13047 what part is that", {"all": ["lower housing shell"]}),
    # refuse
    ("refuse", "torque spec for the BSW27 cover screws?", {"refuse": True}),
    ("refuse", "FLH61 weld amplitude setting", {"refuse": True}),
    ("refuse", "ebs44 how long does the function test take", {"refuse": True}),
    ("refuse", "cure time of the potting on EBS44?", {"refuse": True}),
    ("refuse", "who's the supplier for the reed switch on bsw27", {"refuse": True}),
    ("refuse", "FCH38 float cage material", {"refuse": True}),
    ("refuse", "total cycle time for ebs44", {"refuse": True}),
    ("refuse", "acceptable leak rate on the flh61 pressure test", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    print(len(Q), "questions")
