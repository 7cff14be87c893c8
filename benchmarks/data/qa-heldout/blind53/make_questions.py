"""Write questions.jsonl of the blind53 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

BSK4_TOOLS = ["electric screwdriver", "soldering iron", "ESD tweezers", "glue dispenser", "seal press", "audio analyzer"]
SDB2_TOOLS = ["assembly nest", "ESD tweezers", "soldering iron", "seal press", "battery jig", "electric screwdriver",
              "programming station", "test station"]
PBK6_TOOLS = ["assembly fixture", "cell press", "ESD tweezers", "spot welder", "soldering iron", "electric screwdriver",
              "battery tester"]
ECC3_TOOLS = ["assembly nest", "glue dispenser", "ESD tweezers", "pin press", "battery tester"]

BSK4_PARTS = ["p5601", "p5602", "p5603", "p5604", "p5605", "p5606", "p5607", "p5608"]
SDB2_PARTS = ["p5621", "p5622", "p5623", "p5624", "p5625", "p5626", "p5627", "p5603"]
PBK6_PARTS = ["p5641", "p5607", "p5643", "p5644", "p5645", "p5646", "p5603"]
ECC3_PARTS = ["p5661", "p5662", "p5663", "p5664", "p5665", "p5666"]

Q = [
    # first_last
    ("first_last", "what do you do first on the BSK4 speaker?", {"all": ["Mount driver"]}),
    ("first_last", "last thing done on the doorbell sdb2?", {"all": ["Function test"]}),
    ("first_last", "how does the PBK6 power bank start", {"all": ["Place cell holder"]}),
    ("first_last", "whats the final step for ECC3", {"all": ["Charge check"]}),
    ("first_last", "first op on sdb2", {"all": ["Place back plate"]}),
    ("first_last", "what's the power bank PBK6 finished off with?", {"all": ["Charge test"]}),
    # product_tools
    ("product_tools", "which tools do i need for the bsk4?", {"all": BSK4_TOOLS}),
    ("product_tools", "what equipment is used building the smart doorbell SDB2", {"all": SDB2_TOOLS}),
    ("product_tools", "tools for pbk6 please", {"all": PBK6_TOOLS}),
    ("product_tools", "what do I need on the bench to put together an ECC3 case", {"all": ECC3_TOOLS}),
    ("product_tools", "on ecc3 which tool gets used twice?", {"all": ["pin press"]}),
    # product_parts
    ("product_parts", "what parts go into the bsk4", {"ids": BSK4_PARTS}),
    ("product_parts", "list all the part numbers for SDB2", {"ids": SDB2_PARTS}),
    ("product_parts", "which parts does the power bank pbk6 use", {"ids": PBK6_PARTS}),
    ("product_parts", "parts list of the earbud case ECC3?", {"ids": ECC3_PARTS}),
    # before_after
    ("before_after", "what has to be done right before the sound test on bsk4",
     {"all": ["Close housing"], "none": ["Glue passive radiator"]}),
    ("before_after", "before i close up the housing on BSK4 what needs to be finished",
     {"all": ["Connect battery", "Press rubber seal"], "none": ["Sound test"]}),
    ("before_after", "whats the next step after the glue bit on bsk4",
     {"all": ["Press rubber seal"], "none": ["Solder driver leads", "Connect battery"]}),
    ("before_after", "on the doorbell what do i have to do just before putting the battery in",
     {"all": ["Press weather gasket"], "none": ["Fit camera module", "Solder button flex"]}),
    ("before_after", "sdb2 - what happens after the firmware is flashed?",
     {"all": ["Function test"], "none": ["Close housing"]}),
    ("before_after", "which steps all have to be done before soldering the board leads on the power bank",
     {"all": ["Insert cells", "Mount charge board", "Weld nickel strips", "Place cell holder"],
      "none": ["Close case", "Charge test"]}),
    ("before_after", "ecc3, what comes after putting the battery in?",
     {"all": ["Press pogo pins"], "none": ["Glue magnets"]}),
    # times
    ("times", "how long does step 4 take on bsk4", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "total time to build one BSK4?", {"pattern": r"\b485\b"}),
    ("times", "how long is the firmware flashing on the doorbell", {"pattern": r"\b75\b"}),
    ("times", "whats the overall assembly time of sdb2", {"pattern": r"\b335\b"}),
    ("times", "time for putting the lid on the ecc3?", {"pattern": r"\b50\b"}),
    ("times", "how long does the whole ECC3 take", {"pattern": r"\b290\b"}),
    ("times", "how many seconds is the sound test on the speaker bsk4", {"pattern": r"\b120\b"}),
    # counts
    ("counts", "how many steps on the power bank PBK6", {"pattern": r"\b7\b"}),
    ("counts", "how many different parts go into sdb2?", {"pattern": r"\b8\b"}),
    ("counts", "number of tools for ecc3", {"pattern": r"\b5\b"}),
    ("counts", "how many steps has the doorbell got", {"pattern": r"\b8\b"}),
    ("counts", "how many M3 screws does the bsk4 use altogether", {"pattern": r"\b10\b"}),
    ("counts", "how many tools does the speaker need", {"pattern": r"\b6\b"}),
    # products_using
    ("products_using", "which products use the ESD tweezers?", {"all": ["BSK4", "SDB2", "PBK6", "ECC3"]}),
    ("products_using", "where do we use the electric screwdriver",
     {"all": ["BSK4", "SDB2", "PBK6"], "none": ["ECC3"]}),
    ("products_using", "what products need the glue dispenser", {"all": ["BSK4", "ECC3"], "none": ["SDB2", "PBK6"]}),
    ("products_using", "which products have p5603 in them", {"all": ["BSK4", "SDB2", "PBK6"], "none": ["ECC3"]}),
    ("products_using", "battery tester - which products is it for?", {"all": ["PBK6", "ECC3"], "none": ["BSK4", "SDB2"]}),
    ("products_using", "is the seal press used on more than one product? which ones",
     {"all": ["BSK4", "SDB2"], "none": ["PBK6", "ECC3"]}),
    # loose_step
    ("loose_step", "on bsk4 which step is the one where the seal ring gets pushed in", {"all": ["Press rubber seal"]}),
    ("loose_step", "the welding on the power bank, what tool is that", {"all": ["spot welder"]}),
    ("loose_step", "in the doorbell which step is where the software goes on", {"all": ["Flash firmware"]}),
    ("loose_step", "ecc3 the magnet gluing - what part goes in there", {"ids": ["p5662"]}),
    ("loose_step", "what tool for the soldering on sdb2", {"all": ["soldering iron"]}),
    ("loose_step", "bsk4 the bit where you plug the battery in, which parts?", {"ids": ["p5607"]}),
    # part_ref
    ("part_ref", "what is p5626", {"all": ["battery pack"]}),
    ("part_ref", "how many of p5664 go in the ecc3", {"pattern": r"\b4\b"}),
    ("part_ref", "what's part p5644 for?", {"all": ["nickel strip"]}),
    ("part_ref", "how many p5607 in the power bank", {"pattern": r"\b4\b"}),
    ("part_ref", "where does p5608 get fitted", {"all": ["rubber seal"]}),
    # refuse
    ("refuse", "what torque do the screws on the bsk4 get?", {"refuse": True}),
    ("refuse", "how many doorbells do we build per shift", {"refuse": True}),
    ("refuse", "how long does the nickel strip welding take on pbk6", {"refuse": True}),
    ("refuse", "what colour is the ecc3 lid", {"refuse": True}),
    ("refuse", "who supplies the camera module for the doorbell?", {"refuse": True}),
    ("refuse", "what's the battery capacity of the power bank", {"refuse": True}),
    ("refuse", "what temperature should the soldering iron be on for the speaker", {"refuse": True}),
    ("refuse", "total build time for the power bank?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
