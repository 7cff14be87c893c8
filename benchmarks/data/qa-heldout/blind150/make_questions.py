"""Write questions.jsonl of the blind150 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(yes, no=()):
    """Whole-word pattern: every product in yes named, none in no."""
    pat = "(?s)^" + "".join(rf"(?=.*\b{p}\b)" for p in yes) + "".join(rf"(?!.*\b{p}\b)" for p in no)
    return {"pattern": pat}


Q = [
    # first_last
    ("first_last", "impeller housing - what's the first op?", {"all": ["Clamp housing"]}),
    ("first_last", "rwh3 final op?", {"all": ["Leak test"]}),
    ("first_last", "thermostat cover TCV8, what do u start with", {"all": ["Load cover"]}),
    ("first_last", "tcv8 - closing operation on the sheet", {"all": ["Pressure test"]}),
    ("first_last", "fuel filter head: which step ends the job", {"all": ["Leak test"]}),
    ("first_last", "xel5 elbow, first job on the bench?", {"all": ["Deburr flange"]}),
    # product_tools
    ("product_tools", "RWH3 - full tool list pls",
     {"all": ["housing fixture", "seal press", "arbor press", "shaft guide", "impeller tool", "torque driver",
              "leak tester"]}),
    ("product_tools", "what tools do I need laid out for the fuel filter head",
     {"all": ["housing fixture", "torque wrench", "screwdriver", "O-ring pick", "filter strap wrench", "leak tester"]}),
    ("product_tools", "tcv8 tooling?",
     {"all": ["cover nest", "insertion jig", "O-ring pick", "torque wrench", "torque driver", "leak tester"]}),
    ("product_tools", "mixing elbow - which tools get used",
     {"all": ["deburring tool", "flange fixture", "torque wrench", "leak tester"]}),
    ("product_tools", "impeller housing, any torque wrench needed anywhere?", {"yes": False}),
    # product_parts
    ("product_parts", "parts list for RWH3",
     {"ids": ["p5570", "p5571", "p5572", "p5573", "p5574", "p5575", "p5576", "p5577", "p5578"]}),
    ("product_parts", "tcv8 what part nos go in", {"ids": ["p5578", "p5579", "p5580", "p5581", "p5582", "p5583"]}),
    ("product_parts", "FFH2 bill of parts?", {"ids": ["p5581", "p5584", "p5585", "p5586", "p5587"]}),
    ("product_parts", "xel5 - which part numbers do I pick", {"ids": ["p5578", "p5588", "p5589"]}),
    # before_after
    ("before_after", "rwh3: what has to be finished directly before the impeller goes on?",
     {"all": ["Insert pump shaft"], "none": ["Screw cover plate", "Leak test", "Fit drive pulley"]}),
    ("before_after", "impeller housing - everything that must be done before the shaft is slid in, all of it",
     {"all": ["Clamp housing", "Press lip seal", "Press ball bearing"],
      "none": ["Fit impeller", "Fit drive pulley", "Screw cover plate"]}),
    ("before_after", "RWH3 can the pulley go on before the cover plate is screwed down?", {"yes": True}),
    ("before_after", "tcv8 what comes right after the o-ring",
     {"all": ["Mount hose spigot"], "none": ["Screw in temperature sender", "Insert thermostat"]}),
    ("before_after", "thermostat cover - does the temp sender need the thermostat in first?", {"yes": False}),
    ("before_after", "ffh2 o-ring seated, what's next",
     {"all": ["Spin on cartridge"], "none": ["Screw in hose barbs", "Fit bleed screw"]}),
    ("before_after", "mixing elbow: gasket is down, then what?",
     {"all": ["Bolt elbow"], "none": ["Deburr flange"]}),
    # times
    ("times", "rwh3 step 6 time?", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "how long is pressing the bearing in on the impeller housing", {"pattern": r"\b60\b|\b1 ?min"}),
    ("times", "RWH3 total cycle time", {"pattern": r"\b455\b"}),
    ("times", "tcv8 op 40, how many secs", {"pattern": r"\b35\b"}),
    ("times", "thermostat cover total work content?", {"pattern": r"\b205\b"}),
    ("times", "XEL5 all steps added up - how long", {"pattern": r"\b305\b"}),
    ("times", "elbow deburring takes how long", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    # counts
    ("counts", "how many steps on rwh3", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "ffh2 no. of ops?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "tcv8 - how many different tools", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "impeller housing: count of distinct tools", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "xel5 step count", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "how many distinct part numbers in the thermostat cover", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "which products use the leak tester", prods(["RWH3", "TCV8", "FFH2", "XEL5"])),
    ("products_using", "torque wrench - on what products?", prods(["TCV8", "FFH2", "XEL5"], ["RWH3"])),
    ("products_using", "who uses the torque driver", prods(["RWH3", "TCV8"], ["FFH2", "XEL5"])),
    ("products_using", "housing fixture gets used on which products", prods(["RWH3", "FFH2"], ["TCV8", "XEL5"])),
    ("products_using", "p5578 m6 screws, which assemblies take them", prods(["RWH3", "TCV8", "XEL5"], ["FFH2"])),
    ("products_using", "o-ring pick needed for what products?", prods(["TCV8", "FFH2"], ["RWH3", "XEL5"])),
    # loose_step
    ("loose_step", "impeller housing - the bit where the seal gets pressed in, what tool", {"all": ["seal press"]}),
    ("loose_step", "tcv8 when the thermostat drops into the pocket - how long is that", {"pattern": r"\b25\b"}),
    ("loose_step", "filter head: spinning the filter on, which tool?", {"all": ["filter strap wrench"]}),
    ("loose_step", "fuel filter head, what part goes in at the bleed step", {"ids": ["p5586"]}),
    ("loose_step", "xel5 - where the elbow gets bolted down, how many screws", {"pattern": r"\b4\b|\bfour\b"}),
    ("loose_step", "thermostat cover: screwing the sender in, what do I use", {"all": ["torque wrench"]}),
    # part_ref
    ("part_ref", "what's p5574 for", {"all": ["impeller"]}),
    ("part_ref", "how many of p5578 on rwh3", {"pattern": r"\b6\b|\bsix\b"}),
    ("part_ref", "p5581 - which step fits it on the tcv8", {"all": ["Fit O-ring"]}),
    ("part_ref", "p5587 what is it", {"all": ["filter cartridge"]}),
    ("part_ref", "p5583 - which product is that in", {"pattern": r"\bTCV8\b"}),
    # refuse
    ("refuse", "impeller housing - torque spec for the cover screws in Nm?", {"refuse": True}),
    ("refuse", "rwh3 which glycerine brand for the vanes", {"refuse": True}),
    ("refuse", "TCV8 thermostat opening temp?", {"refuse": True}),
    ("refuse", "fuel filter head step 3 - how long does it take", {"refuse": True}),
    ("refuse", "ffh2 total cycle time?", {"refuse": True}),
    ("refuse", "xel5 what's the exhaust gasket made of", {"refuse": True}),
    ("refuse", "tcv8 test pressure in bar for the pressure test", {"refuse": True}),
    ("refuse", "how many mixing elbows per shift do we build", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q))
