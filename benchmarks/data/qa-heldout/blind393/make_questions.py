"""Write questions.jsonl of the blind393 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
Products: BWU5 bobbin winder unit (Markdown), TGB7 thread guide bar (xlsx), BWT3 bobbin winder
tension assembly (docx, no times), TGC4 pretension thread guide (prose text, document order).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def w(*names: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{n}\b)" for n in names)


BWU5_TOOLS = ["holding fixture", "arbor press", "alignment pin", "ring expander", "torque screwdriver",
              "spring hook", "winder test stand"]
TGB7_TOOLS = ["bar nest", "arbor press", "spring hook", "torque screwdriver", "polishing pen", "snap fixture",
              "thread tension gauge"]
BWT3_TOOLS = ["torque screwdriver", "assembly mandrel", "tweezers", "spring hook", "nut driver",
              "thread tension gauge"]
TGC4_TOOLS = ["holding fixture", "arbor press", "tweezers", "torque screwdriver", "thread tension gauge"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building the bobbin winder unit?",
     {"all": ["Mount winder bracket"]}),
    ("first_last", "Which operation closes out TGB7?", {"all": ["Thread path check"]}),
    ("first_last", "How does the work instruction for BWT3 start, what's step one?", {"all": ["Mount tension stud"]}),
    ("first_last", "last step on the pretension thread guide?", {"all": ["Check thread drag"]}),
    ("first_last", "What do we finish a BWU5 with before it leaves the station?", {"all": ["Winding function test"]}),
    ("first_last", "first op on the thread guide bar", {"all": ["Load guide bar"]}),
    # product_tools
    ("product_tools", "Which tools do I need to build the bobbin winder unit BWU5?",
     {"all": BWU5_TOOLS, "none": ["thread tension gauge", "tweezers", "bar nest"]}),
    ("product_tools", "Give me the full tool list for the thread guide bar.",
     {"all": TGB7_TOOLS, "none": ["holding fixture", "tweezers", "nut driver"]}),
    ("product_tools", "what tooling has to be at the station for BWT3?",
     {"all": BWT3_TOOLS, "none": ["arbor press", "holding fixture"]}),
    ("product_tools", "Which tools get used across the whole TGC4 assembly?",
     {"all": TGC4_TOOLS, "none": ["spring hook", "nut driver", "bar nest"]}),
    ("product_tools", "Is a nut driver needed anywhere on the bobbin winder unit?", {"yes": False}),
    # product_parts
    ("product_parts", "List all the parts that go into a BWU5.",
     {"ids": ["p11900", "p11901", "p11902", "p11903", "p11904", "p11905", "p11906", "p11907"]}),
    ("product_parts", "What components make up the thread guide bar TGB7?",
     {"ids": ["p11908", "p11909", "p11910", "p11911", "p11905", "p11912"]}),
    ("product_parts", "Which part numbers do I have to stock for the bobbin winder tension assembly?",
     {"ids": ["p11913", "p11914", "p11915", "p11916", "p11917", "p11918"]}),
    ("product_parts", "bill of materials for the pretension thread guide?",
     {"ids": ["p11919", "p11909", "p11916", "p11911", "p11905"]}),
    # before_after
    ("before_after", "On the BWU5, which steps have to be finished right before the friction wheel is attached?",
     {"all": ["Insert winder spindle", "Fit rubber drive ring"], "none": ["Fit stop latch", "Winding function test"]}),
    ("before_after", "Before I can put the winder spindle in, what has to be done already?",
     {"all": ["Mount winder bracket", "Press spindle bushing"],
      "none": ["Fit rubber drive ring", "Attach friction wheel", "Fit stop latch"]}),
    ("before_after", "What comes after mounting the guide plate on TGB7?",
     {"all": ["Polish thread path", "Clip thread cutter"],
      "none": ["Hook take-up spring", "Press guide eyelets", "Load guide bar"]}),
    ("before_after", "On the thread guide bar, does the thread cutter have to be clipped on before the thread path gets polished?",
     {"yes": False}),
    ("before_after", "For BWT3, everything that must be done before the adjusting nut can be screwed on?",
     {"all": ["Mount tension stud", "Fit tension discs", "Insert felt pad", "Set tension spring"],
      "none": ["Adjust thread tension"]}),
    ("before_after", "Once the felt pad is in on the BWT3, which step does it lead straight into?",
     {"all": ["Screw on adjusting nut"], "none": ["Set tension spring", "Fit tension discs"]}),
    ("before_after", "TGC4: what is done right after the eyelets are pressed?",
     {"all": ["Insert felt pad"], "none": ["Check thread drag", "Clamp guide housing"]}),
    # times
    ("times", "How long does step 4 of the BWU5 take?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "What's the total assembly time for one bobbin winder unit?",
     {"pattern": r"\b335\b|5 min\w* (and )?35"}),
    ("times", "how many seconds is op 20 on the thread guide bar?", {"pattern": r"\b50\b"}),
    ("times", "Add up all the operation times for TGB7, what do you get?", {"pattern": r"\b235\b"}),
    ("times", "How long should fastening the guide plate on the pretension thread guide take?",
     {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "Total build time of a TGC4?", {"pattern": r"\b225\b"}),
    ("times", "How much time is planned for the winding test at the end of BWU5?", {"pattern": r"\b120\b|\b2 min"}),
    # counts
    ("counts", "How many steps are there in the BWU5 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Number of operations on the tension assembly BWT3?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does TGC4 need?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many ceramic eyelets go into one thread guide bar?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many distinct part numbers are in the TGB7 routing?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many tension discs per BWT3", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "Which of our products use the arbor press?",
     {"pattern": w("BWU5", "TGB7", "TGC4"), "none": ["BWT3"]}),
    ("products_using", "Where is the thread tension gauge needed, on which products?",
     {"pattern": w("TGB7", "BWT3", "TGC4"), "none": ["BWU5"]}),
    ("products_using", "What products is part p11905 used in?",
     {"pattern": w("BWU5", "TGB7", "TGC4"), "none": ["BWT3"]}),
    ("products_using", "Which assemblies get a felt pad?",
     {"pattern": w("BWT3", "TGC4"), "none": ["BWU5", "TGB7"]}),
    ("products_using", "Which products need a spring hook?",
     {"pattern": w("BWU5", "TGB7", "BWT3"), "none": ["TGC4"]}),
    ("products_using", "The holding fixture, which products is it used for?",
     {"pattern": w("BWU5", "TGC4"), "none": ["TGB7", "BWT3"]}),
    # loose_step
    ("loose_step", "On the BWU5, what tool do I use for the bit where the rubber ring gets stretched onto the wheel?",
     {"all": ["ring expander"]}),
    ("loose_step", "The step on TGB7 where the burrs get taken off the thread path, how long is that?",
     {"pattern": r"\b35\b"}),
    ("loose_step", "Which step on the BWT3 is the one where the spring goes on top of the discs?",
     {"all": ["Set tension spring"]}),
    ("loose_step", "TGC4, when the felt gets laid into the slot, what tool is that done with?",
     {"all": ["tweezers"]}),
    ("loose_step", "what parts go in at the step where the latch spring gets hooked in on the bobbin winder unit?",
     {"ids": ["p11906", "p11907"]}),
    ("loose_step", "What do I need to clip the little cutting blade onto the end of the guide bar?",
     {"all": ["snap fixture"]}),
    # part_ref
    ("part_ref", "What is p11904?", {"all": ["rubber drive ring"]}),
    ("part_ref", "How many p11909 go into a TGB7?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "what's part p11918 for?", {"all": ["adjusting nut"]}),
    ("part_ref", "How many of p11905 does one BWU5 need?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which step installs p11912?", {"all": ["Clip thread cutter"]}),
    # refuse
    ("refuse", "How long does it take to adjust the thread tension on BWT3?", {"refuse": True}),
    ("refuse", "What's the total assembly time of the bobbin winder tension assembly?", {"refuse": True}),
    ("refuse", "What torque are the M3 screws on the bobbin winder unit tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the ceramic eyelets for the thread guides?", {"refuse": True}),
    ("refuse", "What is the target cycle time for the thread guide bar line?", {"refuse": True}),
    ("refuse", "What material is the thread guide bar made of?", {"refuse": True}),
    ("refuse", "What's the first step for the bobbin case BCS2?", {"refuse": True}),
    ("refuse", "How much does the winder test stand cost?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
