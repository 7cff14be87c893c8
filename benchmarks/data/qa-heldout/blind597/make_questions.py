"""Write questions.jsonl of the blind597 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
PRODUCTS = ("KSP12", "DTA8", "KRC3", "QDA6")


def products(*names: str) -> dict:
    """Every named product as a whole word, and none of the others."""
    pattern = "(?s)" + "".join(rf"(?=.*\b{n}\b)" for n in names)
    return {"pattern": pattern, "none": [p for p in PRODUCTS if p not in names]}


KSP12_TOOLS = ["bracket fixture", "arbor press", "pin punch", "magnetic pick-up tool", "spring hook tool",
               "torque wrench", "spring force gauge"]
DTA8_TOOLS = ["dropout fixture", "arbor press", "pin punch", "nut setter", "torque wrench", "grease brush",
              "laser marker", "hanger alignment gauge"]
KRC3_TOOLS = ["cartridge nest", "grease brush", "assembly tweezers", "magnetic pick-up tool", "arbor press",
              "crimping tool", "stroke gauge"]
QDA6_TOOLS = ["dropout fixture", "deburring tool", "pin punch", "arbor press", "torque wrench", "digital caliper"]

Q = [
    # first_last
    ("first_last", "Which operation opens the assembly routing of KSP12?", {"all": ["Clamp base bracket"]}),
    ("first_last", "What is the final operation carried out on the thru-axle dropout adapter DTA8?",
     {"all": ["Hanger alignment check"]}),
    ("first_last", "With which step does the KRC3 work instruction begin?", {"all": ["Load cartridge housing"]}),
    ("first_last", "Please state the concluding operation for QDA6.", {"all": ["Dimension check"]}),
    ("first_last", "Does the QDA6 process start with deburring the skewer slot?", {"yes": False}),
    ("first_last", "Which operation completes the kickstand return spring cartridge?", {"all": ["Stroke test"]}),
    # product_tools
    ("product_tools", "List every tool required to assemble KSP12.", {"all": KSP12_TOOLS}),
    ("product_tools", "Which tools does the DTA8 routing call for?", {"all": DTA8_TOOLS}),
    ("product_tools", "What tooling is needed across the whole KRC3 instruction?", {"all": KRC3_TOOLS}),
    ("product_tools", "Name the tools used on the quick-release dropout adapter.", {"all": QDA6_TOOLS}),
    ("product_tools", "Is a torque wrench used anywhere in the KRC3 process?", {"yes": False}),
    # product_parts
    ("product_parts", "Give me the complete parts list for KSP12, with part numbers.",
     {"ids": ["p15300", "p15301", "p15302", "p15303", "p15304", "p15305", "p15306", "p15307"]}),
    ("product_parts", "Which parts go into a DTA8?",
     {"ids": ["p15310", "p15311", "p15312", "p15313", "p15314", "p15304", "p15315"]}),
    ("product_parts", "What components make up the KRC3 spring cartridge?",
     {"ids": ["p15315", "p15316", "p15317", "p15318", "p15319", "p15305"]}),
    ("product_parts", "Which part numbers are consumed when building QDA6?",
     {"ids": ["p15308", "p15309", "p15314", "p15304"]}),
    # before_after
    ("before_after", "On KSP12, what has to be completed immediately before the cover plate is screwed on?",
     {"all": ["Fit detent ball", "Hook return spring"], "none": ["Snap-back test", "Clamp base bracket"]}),
    ("before_after", "Which operations, directly or indirectly, must be finished before the return spring can be "
     "hooked on KSP12?",
     {"all": ["Clamp base bracket", "Press pivot bushings", "Insert anchor pin"],
      "none": ["Fit detent ball", "Screw cover plate", "Snap-back test"]}),
    ("before_after", "What comes directly after op 20 on DTA8?",
     {"all": ["Seat axle nut"], "none": ["Insert alignment pins", "Mount derailleur hanger"]}),
    ("before_after", "Before the derailleur hanger may be mounted on DTA8, which operations must already be done?",
     {"all": ["Insert alignment pins", "Seat axle nut"],
      "none": ["Grease axle sleeve", "Laser mark adapter", "Hanger alignment check"]}),
    ("before_after", "Does inserting the spring plunger in KRC3 depend on the detent ball having been fitted first?",
     {"yes": True}),
    ("before_after", "Once the housing bore of KRC3 has been greased, which operations remain downstream of it?",
     {"all": ["Insert compression spring", "Insert spring plunger", "Crimp end cap", "Stroke test"],
      "none": ["Fit detent ball", "Load cartridge housing"]}),
    ("before_after", "In QDA6, what operation follows right after the skewer guide is pressed in?",
     {"all": ["Tighten plate screws"], "none": ["Dimension check", "Insert alignment pins"]}),
    # times
    ("times", "How long does step 5 of KSP12 take?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "What is the total assembly time of KSP12?", {"pattern": r"\b370\b|\b6\s*min\w*\s*(and\s*)?10\b|\b6:10\b"}),
    ("times", "What standard time is allotted to op 50 on DTA8?", {"pattern": r"\b40\b"}),
    ("times", "How much time is planned for greasing the axle sleeve on DTA8?", {"pattern": r"\b15\b"}),
    ("times", "Summed over all operations, how long does DTA8 take to build?",
     {"pattern": r"\b225\b|\b3\s*min\w*\s*(and\s*)?45\b|\b3:45\b"}),
    ("times", "Is the tightening of the plate screws on QDA6 specified at 90 seconds?", {"yes": True}),
    ("times", "Give the overall work content for QDA6.", {"pattern": r"\b285\b|\b4\s*min\w*\s*(and\s*)?45\b|\b4:45\b"}),
    # counts
    ("counts", "How many steps are in the KSP12 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations does DTA8 have?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does the KRC3 instruction use?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different part numbers appear in QDA6?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many M5 socket screws are needed for one DTA8?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "Count the operations on the quick-release dropout adapter.", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "Which products use the arbor press?", products("KSP12", "DTA8", "KRC3", "QDA6")),
    ("products_using", "Which products require a pin punch?", products("KSP12", "DTA8", "QDA6")),
    ("products_using", "In which products is the magnetic pick-up tool used?", products("KSP12", "KRC3")),
    ("products_using", "Which products use part p15304?", products("KSP12", "DTA8", "QDA6")),
    ("products_using", "Which assemblies contain assembly grease?", products("DTA8", "KRC3")),
    ("products_using", "On which products is the dropout fixture used?", products("DTA8", "QDA6")),
    # loose_step
    ("loose_step", "On KSP12, what tool is used when the return spring gets stretched onto the leg eyelet?",
     {"all": ["spring hook tool"]}),
    ("loose_step", "Which parts are fitted at the point where the hanger gets bolted onto DTA8?",
     {"ids": ["p15312", "p15304"]}),
    ("loose_step", "For KRC3, which step is the one where the little ball goes into the side hole of the housing?",
     {"all": ["Fit detent ball"]}),
    ("loose_step", "What tool do we use to take the burrs off the skewer slot on QDA6?", {"all": ["deburring tool"]}),
    ("loose_step", "How long should engraving the batch code onto DTA8 take?", {"pattern": r"\b30\b"}),
    ("loose_step", "Which parts go in when the small ball and its spring are dropped into the detent bore on KSP12?",
     {"ids": ["p15305", "p15306"]}),
    # part_ref
    ("part_ref", "What is p15317 used for?", {"all": ["compression spring"]}),
    ("part_ref", "How many of part p15314 does DTA8 require?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which step of KSP12 installs p15301?", {"all": ["Hook return spring"]}),
    ("part_ref", "What is part p15310?", {"all": ["adapter body"]}),
    ("part_ref", "Is p15309 the base part of QDA6?", {"yes": False}),
    # refuse
    ("refuse", "To what torque must the M5 socket screws on KSP12 be tightened?", {"refuse": True}),
    ("refuse", "How long does it take to crimp the end cap on KRC3?", {"refuse": True}),
    ("refuse", "What is the spring rate of the main return spring in KSP12?", {"refuse": True}),
    ("refuse", "Which laser power setting is used when marking DTA8?", {"refuse": True}),
    ("refuse", "What tolerance applies to the dropout spacing measured on QDA6?", {"refuse": True}),
    ("refuse", "How many operators are assigned to the QDA6 station?", {"refuse": True}),
    ("refuse", "Which grease brand or grade is the approved assembly grease for KRC3?", {"refuse": True}),
    ("refuse", "Who supplies the alignment pins used on QDA6?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for category, question, expect in Q:
            f.write(json.dumps({"category": category, "question": question, "expect": expect}) + "\n")
    print(len(Q), "questions")
