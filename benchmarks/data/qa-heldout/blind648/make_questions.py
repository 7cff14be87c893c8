"""Write questions.jsonl of the blind648 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

TFR3_PARTS = ["p16140", "p16141", "p16142", "p16143", "p16144", "p16145"]
TRR6_PARTS = ["p16146", "p16142", "p16147", "p16148", "p16145", "p16149"]
DCM5_PARTS = ["p16150", "p16151", "p16152", "p16153", "p16154"]
DIM8_PARTS = ["p16155", "p16156", "p16151", "p16157", "p16158", "p16154", "p16159"]


def products(yes, no):
    return {"all": yes, "none": no}


Q = [
    # first_last
    ("first_last", "Which operation starts off the TFR3 front roller?", {"all": ["Load roller tube"], "none": ["Check runout"]}),
    ("first_last", "what's the last thing done on TFR3 before it leaves the station", {"all": ["Check runout"]}),
    ("first_last", "How does the TRR6 routing begin?", {"all": ["Load idler tube"]}),
    ("first_last", "Final operation for the rear roller TRR6?", {"all": ["Check runout"], "none": ["Load idler tube"]}),
    ("first_last", "What is the very first job when building a deck cushion mount DCM5?", {"all": ["Place mount bracket"], "none": ["Compression check"]}),
    ("first_last", "Which step closes out the DIM8 isolator mount?", {"all": ["Load test"], "none": ["Load base plate"]}),
    # product_tools
    ("product_tools", "Which tools do I need at the station to build TFR3?",
     {"all": ["V-block fixture", "arbor press", "shaft guide sleeve", "bearing press", "circlip pliers", "dial indicator"],
      "none": ["rubber mallet", "torque wrench"]}),
    ("product_tools", "List the tooling for the rear belt roller TRR6.",
     {"all": ["V-block fixture", "bearing press", "rubber mallet", "spacer gauge", "circlip pliers", "torque wrench", "dial indicator"]}),
    ("product_tools", "what equipment gets used across the whole DCM5 build",
     {"all": ["mounting fixture", "adhesive dispenser", "arbor press", "torque wrench", "trimming knife", "force gauge"]}),
    ("product_tools", "Tools called for on the DIM8 routing sheet, all of them please",
     {"all": ["mounting fixture", "bushing press", "cushion locator", "bolt feeder", "snap fixture", "torque wrench",
              "label printer", "force gauge"]}),
    ("product_tools", "Is there a tool on TFR3 that's needed in more than one step? Which one?",
     {"all": ["arbor press"], "none": ["bearing press", "circlip pliers", "dial indicator", "shaft guide sleeve"]}),
    # product_parts
    ("product_parts", "What parts go into TFR3?", {"ids": TFR3_PARTS}),
    ("product_parts", "Give me the bill of materials for the TRR6 roller", {"ids": TRR6_PARTS}),
    ("product_parts", "which part numbers do I have to kit for one DCM5?", {"ids": DCM5_PARTS}),
    ("product_parts", "Every component used on DIM8, with part numbers", {"ids": DIM8_PARTS}),
    # before_after
    ("before_after", "What has to be done on TFR3 before the drive shaft can go in?",
     {"all": ["Press left end cap", "Press pulley end cap"], "none": ["Press shaft bearings", "Fit retaining rings", "Check runout"]}),
    ("before_after", "List every operation that must be finished on TFR3 before the retaining rings can be snapped in.",
     {"all": ["Load roller tube", "Press left end cap", "Press pulley end cap", "Insert drive shaft", "Press shaft bearings"],
      "none": ["Check runout"]}),
    ("before_after", "Once the bracket is sitting in the fixture on DCM5, which steps can start straight away?",
     {"all": ["Bond cushion pad", "Press threaded stud"], "none": ["Trim adhesive flash", "Compression check"]}),
    ("before_after", "On DCM5, does bonding the cushion pad have to wait for the threaded stud to be pressed?", {"yes": False}),
    ("before_after", "Can the cover cap on DIM8 be snapped on before the rubber bushings are pressed in?", {"yes": False}),
    ("before_after", "DIM8: what follows directly once the elastomer cushion is seated?",
     {"all": ["Snap cover cap"], "none": ["Insert shoulder bolts", "Load test"]}),
    ("before_after", "On TRR6, which operation comes right before the tension bolts are screwed in?",
     {"all": ["Fit retaining rings"], "none": ["Check runout", "Load idler tube"]}),
    # times
    ("times", "How long is step 5 on TFR3?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "total assembly time for one TFR3, in seconds", {"pattern": r"\b425\b"}),
    ("times", "How much time does the runout check take on the rear roller TRR6?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "What's the work content of TRR6 end to end?", {"pattern": r"\b335\b"}),
    ("times", "How much time is booked for op 60 on DIM8?", {"pattern": r"\b55\b"}),
    ("times", "If I add up all the DIM8 operation times, what do I get?", {"pattern": r"\b290\b"}),
    ("times", "On TFR3, how long do the two end cap pressings take together?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    # counts
    ("counts", "How many steps are there in the TFR3 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "number of operations on DIM8?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does TRR6 use?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct part numbers are on the DCM5 instruction?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "Counting quantities, how many individual pieces go into one DIM8?", {"pattern": r"\b10\b|\bten\b"}),
    ("counts", "how many tools does the deck cushion mount DCM5 need", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "Which products use the torque wrench?", products(["TRR6", "DCM5", "DIM8"], ["TFR3"])),
    ("products_using", "Where is part p16142 used?", products(["TFR3", "TRR6"], ["DCM5", "DIM8"])),
    ("products_using", "Which of our products need the arbor press?", products(["TFR3", "DCM5"], ["TRR6", "DIM8"])),
    ("products_using", "which assemblies take an elastomer cushion", products(["DCM5", "DIM8"], ["TFR3", "TRR6"])),
    ("products_using", "What products is the force gauge used on?", products(["DCM5", "DIM8"], ["TFR3", "TRR6"])),
    ("products_using", "The M8 lock nut p16154 - which products is it fitted to?", products(["DCM5", "DIM8"], ["TFR3", "TRR6"])),
    # loose_step
    ("loose_step", "On TFR3, which step number is the one where the pulley end goes into the tube?",
     {"all": ["pulley end cap"], "pattern": r"\b3\b"}),
    ("loose_step", "What tool do you use on TRR6 when knocking the axle through the bearings?", {"all": ["rubber mallet"]}),
    ("loose_step", "In DCM5, which tool is used where the glue squeeze-out is cut away?", {"all": ["trimming knife"]}),
    ("loose_step", "How long does it take on DIM8 to stick the label on?", {"pattern": r"\b15\b"}),
    ("loose_step", "Which parts are used when the cap gets clipped over the cushion on DIM8?", {"ids": ["p16158"]}),
    ("loose_step", "what's the time for the bit where the tension bolts get screwed into the rear roller's axle?",
     {"pattern": r"\b45\b"}),
    # part_ref
    ("part_ref", "What is p16144 for?", {"all": ["pulley end cap"]}),
    ("part_ref", "How many of part p16156 does DIM8 need?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which step installs p16147?", {"all": ["Insert idler axle"]}),
    ("part_ref", "what is part p16153", {"all": ["flat washer"]}),
    ("part_ref", "How many p16142 does one TFR3 take?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "How long does step 3 of DCM5 take?", {"refuse": True}),
    ("refuse", "What torque are the tension bolts on TRR6 tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the knurled roller tube for TFR3?", {"refuse": True}),
    ("refuse", "What is the total cycle time of DCM5?", {"refuse": True}),
    ("refuse", "How much does a deep-groove ball bearing cost us?", {"refuse": True}),
    ("refuse", "What belt speed is the TFR3 front roller rated for?", {"refuse": True}),
    ("refuse", "How many minutes does the adhesive need to flash off on DCM5 before trimming?", {"refuse": True}),
    ("refuse", "How many DIM8 mounts do we build per shift?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for category, question, expect in Q:
            f.write(json.dumps({"category": category, "question": question, "expect": expect}, ensure_ascii=False) + "\n")


if __name__ == "__main__":
    main()
