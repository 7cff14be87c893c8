"""Write questions.jsonl of the blind177 held-out set (run from this folder).

Questions are typed in upper case, terse, like an old terminal or telex. Expectations follow the
documents in docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
Totals: BCH7 345 s, PFB3 260 s, FDG5 390 s, TTU8 has no times.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

Q = [
    # first_last
    ("first_last", "FIRST OP BCH7?", {"all": ["Clamp holder body"]}),
    ("first_last", "LAST OPERATION ON PFB3 PLS", {"all": ["Height check"]}),
    ("first_last", "TTU8 - WHAT DO WE START WITH", {"all": ["Mount tension stud"]}),
    ("first_last", "FINAL STEP FDG5?", {"all": ["Lubricate pivots"]}),
    ("first_last", "WHAT CLOSES OUT THE TTU8 JOB", {"all": ["Calibrate tension"]}),
    ("first_last", "PFB3 OPENING OP", {"all": ["Clamp presser bar"]}),
    # product_tools
    ("product_tools", "TOOLS REQD FOR BCH7",
     {"all": ["holder fixture", "arbor press", "latch pliers", "spring hook", "torque driver", "tension gauge"]}),
    ("product_tools", "LIST ALL TOOLING PFB3",
     {"all": ["bar vise", "arbor press", "spring compressor", "ring pliers", "cam alignment gauge",
              "torque driver", "snap fixture", "height gauge"]}),
    ("product_tools", "TTU8 TOOL LIST",
     {"all": ["stud driver", "disc tweezers", "pin pusher", "spring hook", "ring pliers", "tension gauge"]}),
    ("product_tools", "WHAT TOOLS DOES FDG5 CALL FOR",
     {"all": ["feed bar fixture", "shaft press", "torque driver", "follower pliers", "height gauge", "oil dispenser"]}),
    ("product_tools", "TOOL FOR STEP 4 FDG5", {"all": ["follower pliers"]}),
    # product_parts
    ("product_parts", "PARTS LIST BCH7",
     {"ids": ["p6060", "p6062", "p6063", "p6064", "p6065", "p6066", "p6067"]}),
    ("product_parts", "ALL COMPONENTS FOR TTU8",
     {"ids": ["p6061", "p6080", "p6081", "p6082", "p6083", "p6084", "p6085", "p6086"]}),
    ("product_parts", "BOM FDG5", {"ids": ["p6060", "p6090", "p6091", "p6092", "p6093", "p6094"]}),
    ("product_parts", "PFB3 - GIVE ME EVERY PART NO",
     {"ids": ["p6061", "p6070", "p6071", "p6072", "p6073", "p6074", "p6075", "p6076"]}),
    # before_after
    ("before_after", "ALL OPS THAT HAVE TO BE FINISHED BEFORE PRESS POSITION FINGER ON BCH7, INCL INDIRECT",
     {"all": ["Clamp holder body", "Press pivot pin", "Fit latch lever", "Insert tension spring", "Screw spring plate"],
      "none": ["Check bobbin tension"]}),
    ("before_after", "DIRECT PREDECESSORS OF OP 60 PFB3",
     {"all": ["Install retaining ring", "Mount lifter cam"], "none": ["Attach presser foot", "Height check"]}),
    ("before_after", "WHAT CAN GO RIGHT AFTER OP 10 ON PFB3",
     {"all": ["Press guide bushing", "Mount lifter cam"], "none": ["Height check", "Attach presser foot"]}),
    ("before_after", "PFB3: CAN LIFTER CAM GO ON BEFORE THE GUIDE BUSHING IS PRESSED?", {"yes": True}),
    ("before_after", "FDG5 EVERYTHING UPSTREAM OF ADJUST FEED HEIGHT",
     {"all": ["Clamp feed bar", "Press rock shaft", "Mount feed dog", "Fit cam follower"],
      "none": ["Lubricate pivots"]}),
    ("before_after", "TTU8 NEXT OP AFTER RELEASE PIN IS IN",
     {"all": ["Hook check spring"], "none": ["Calibrate tension", "Secure tension dial"]}),
    ("before_after", "WHAT FOLLOWS STEP 3 IN BCH7",
     {"all": ["Press position finger"], "none": ["Insert tension spring", "Check bobbin tension"]}),
    # times
    ("times", "CYCLE TIME STEP 5 BCH7", {"pattern": r"\b60\b|\b1(\.0)?\s*min"}),
    ("times", "HOW LONG IS THE ROCK SHAFT PRESSING ON FDG5", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "TOTAL TIME PFB3", {"pattern": r"\b260\b"}),
    ("times", "BCH7 TOTAL WORK CONTENT SECS", {"pattern": r"\b345\b"}),
    ("times", "FDG5 SUM OF ALL OP TIMES", {"pattern": r"\b390\b|\b6\.5\s*min"}),
    ("times", "TIME FOR OP 80 PFB3", {"pattern": r"\b50\b"}),
    ("times", "SECS TO CHECK BOBBIN TENSION, BCH7", {"pattern": r"\b120\b|\b2\s*min"}),
    # counts
    ("counts", "NO. OF STEPS BCH7", {"pattern": r"\b7\b"}),
    ("counts", "HOW MANY OPS ON PFB3 ROUTING", {"pattern": r"\b8\b"}),
    ("counts", "TTU8 STEP COUNT?", {"pattern": r"\b7\b"}),
    ("counts", "HOW MANY DIFFERENT TOOLS FDG5", {"pattern": r"\b6\b"}),
    ("counts", "HOW MANY DISTINCT PART NOS IN TTU8", {"pattern": r"\b8\b"}),
    ("counts", "NUMBER OF TOOLS PFB3 NEEDS", {"pattern": r"\b8\b"}),
    # products_using
    ("products_using", "WHICH PRODUCTS USE A TORQUE DRIVER",
     {"all": ["BCH7", "PFB3", "FDG5"], "none": ["TTU8"]}),
    ("products_using", "WHERE IS THE ARBOR PRESS USED", {"all": ["BCH7", "PFB3"], "none": ["FDG5", "TTU8"]}),
    ("products_using", "WHAT USES P6060", {"all": ["BCH7", "FDG5"], "none": ["PFB3", "TTU8"]}),
    ("products_using", "P6061 GOES INTO WHICH ASSYS", {"all": ["PFB3", "TTU8"], "none": ["BCH7", "FDG5"]}),
    ("products_using", "PRODUCTS NEEDING A HEIGHT GAUGE", {"all": ["PFB3", "FDG5"], "none": ["BCH7", "TTU8"]}),
    ("products_using", "WHO USES THE TENSION GAUGE", {"all": ["BCH7", "TTU8"], "none": ["PFB3", "FDG5"]}),
    # loose_step
    ("loose_step", "BCH7 - WHEN THE SPRING PLATE GETS SCREWED DOWN, WHAT TOOL", {"all": ["torque driver"]}),
    ("loose_step", "TTU8: WHICH STEP PUTS THE DISCS ON THE STUD", {"all": ["Fit tension discs"]}),
    ("loose_step", "PFB3 WHEN DO THEY SNAP THE FOOT ON - OP NO?", {"pattern": r"\b70\b|\bstep 7\b"}),
    ("loose_step", "FDG5 OILING STEP - HOW LONG", {"pattern": r"\b30\b|\b0\.5\s*min"}),
    ("loose_step", "WHAT GOES IN WHEN THE PIN IS PRESSED THRU THE LATCH BOSSES BCH7", {"ids": ["p6063"]}),
    ("loose_step", "TTU8 THE DIAL LOCKING OP - PARTS?", {"ids": ["p6086", "p6061"]}),
    # part_ref
    ("part_ref", "WHAT IS P6074", {"all": ["clamp block"]}),
    ("part_ref", "QTY P6082 PER UNIT", {"pattern": r"\b2\b"}),
    ("part_ref", "P6060 HOW MANY PER BCH7", {"pattern": r"\b2\b"}),
    ("part_ref", "WHAT IS P6093 FOR", {"all": ["cam follower"]}),
    ("part_ref", "WHICH OP FITS P6072", {"all": ["Fit pressure spring"]}),
    # refuse
    ("refuse", "TORQUE SPEC FOR THE SPRING PLATE SCREWS ON BCH7?", {"refuse": True}),
    ("refuse", "TTU8 CALIBRATION - REQD TENSION IN GRAMS", {"refuse": True}),
    ("refuse", "CYCLE TIME OP 3 TTU8", {"refuse": True}),
    ("refuse", "TOTAL ASSY TIME TTU8", {"refuse": True}),
    ("refuse", "WHO SUPPLIES THE PRESSER BAR", {"refuse": True}),
    ("refuse", "UNIT COST OF A FEED DOG", {"refuse": True}),
    ("refuse", "FOOT LIFT HEIGHT SPEC PFB3 IN MM", {"refuse": True}),
    ("refuse", "FIRST OP OF NEEDLE BAR ASSY NBR4", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    print(len(Q), "questions")
