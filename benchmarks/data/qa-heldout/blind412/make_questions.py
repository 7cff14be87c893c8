"""Write questions.jsonl of the blind412 held-out set (run from this folder).

    python make_questions.py

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def has(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)^" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


FDL7_TOOLS = ["lever fixture", "arbor press", "grease brush", "spring pliers", "torque driver", "hex key", "play gauge"]
SKL4_TOOLS = ["lever fixture", "arbor press", "pin pusher", "torque driver", "rubber mallet", "play gauge"]
BCA3_TOOLS = ["soft-jaw vise", "grease brush", "barrel driver", "pin spanner", "boot pick", "go/no-go gauge"]
ICA5_TOOLS = ["adjuster nest", "sleeve pusher", "grease brush", "pin spanner", "torque driver", "boot pick", "pull tester"]

FDL7_PARTS = [f"p{n}" for n in range(12220, 12229)]
SKL4_PARTS = ["p12229", "p12221", "p12230", "p12231", "p12222", "p12227", "p12232"]
BCA3_PARTS = ["p12233", "p12234", "p12235", "p12236"]
ICA5_PARTS = ["p12237", "p12238", "p12235", "p12239", "p12236"]

Q = [
    # first_last
    ("first_last", "What's the very first job on the FDL7 folding lever?", {"all": ["Clamp lever perch"]}),
    ("first_last", "fdl7 - what do we finish off with?", {"all": ["Function check"]}),
    ("first_last", "Where does the SKL4 routing start?", {"all": ["Load perch"]}),
    ("first_last", "Last op before an SKL4 shorty lever leaves the bench?", {"all": ["Lever play check"]}),
    ("first_last", "What's step one on the barrel adjuster BCA3?", {"all": ["Clamp adjuster body"]}),
    ("first_last", "Which operation closes out the ICA5 inline adjuster?", {"all": ["Pull test"]}),
    # product_tools
    ("product_tools", "Give me every tool the FDL7 line needs.", {"all": FDL7_TOOLS}),
    ("product_tools", "What tooling do I have to stage for a run of SKL4?", {"all": SKL4_TOOLS}),
    ("product_tools", "List the tools for building BCA3.", {"all": BCA3_TOOLS}),
    ("product_tools", "Which tools get used on the ICA5 inline cable adjuster?", {"all": ICA5_TOOLS}),
    ("product_tools", "Is a torque driver needed anywhere on the BCA3?", {"yes": False}),
    # product_parts
    ("product_parts", "Full parts list for FDL7, please.", {"ids": FDL7_PARTS}),
    ("product_parts", "Which part numbers go into the shorty lever SKL4?", {"ids": SKL4_PARTS}),
    ("product_parts", "What parts does BCA3 take?", {"ids": BCA3_PARTS}),
    ("product_parts", "Pull up the bill of parts for ICA5.", {"ids": ICA5_PARTS}),
    # before_after
    ("before_after", "On FDL7, which two jobs feed straight into putting the lever blade in?",
     {"all": ["Lubricate pivot", "Fit fold spring"], "none": ["Torque pivot nut", "Fit span dial", "Function check"]}),
    ("before_after", "Once the pivot bushing is pressed on FDL7, what's the next job?",
     {"all": ["Lubricate pivot"], "none": ["Fit fold spring"]}),
    ("before_after", "On the FDL7, does the fold spring have to wait until the pivot has been greased?", {"yes": False}),
    ("before_after", "SKL4 op 40 - what is it waiting on?",
     {"all": ["Press pivot bushing", "Fit nipple insert"], "none": ["Torque pivot nut", "Fit end cap", "Lever play check"]}),
    ("before_after", "What can start straight after the blade is mounted on SKL4?",
     {"all": ["Torque pivot nut", "Fit end cap"], "none": ["Lever play check", "Load perch"]}),
    ("before_after", "BCA3: barrel's screwed in, what comes right after?",
     {"all": ["Fit lock ring"], "none": ["Fit dust boot", "Thread check"]}),
    ("before_after", "Everything that has to be done on ICA5 before the cable ferrules get screwed in?",
     {"all": ["Load housing", "Insert adjuster sleeve", "Grease sleeve thread", "Fit lock rings"],
      "none": ["Fit dust boots", "Pull test"]}),
    ("before_after", "On ICA5, do the lock rings have to wait for the adjuster sleeve to go in?", {"yes": False}),
    # times
    ("times", "How long is one FDL7 start to finish?", {"pattern": r"\b440\b|7\s*min\w*\s*(and\s*)?20\s*s"}),
    ("times", "Time for step 4 on FDL7?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "How long does the final fold-out and play check on FDL7 take?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "Total assembly time for the SKL4 shorty lever?", {"pattern": r"\b240\b|\b4\s*min"}),
    ("times", "How many seconds is op 40 on SKL4?", {"pattern": r"\b45\b"}),
    ("times", "Add up the BCA3 routing for me - how long per adjuster?", {"pattern": r"\b190\b|3\s*min\w*\s*(and\s*)?10\s*s"}),
    ("times", "On BCA3, how long does screwing the barrel into the body take?", {"pattern": r"\b40\b"}),
    # counts
    ("counts", "How many steps are there on the FDL7?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "SKL4 - how many different parts?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many tools does the BCA3 routing call for?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Number of operations on ICA5?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many dust boots go on each ICA5?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "Count of distinct tools on FDL7?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Which products need the torque driver?", {"pattern": has("FDL7", "SKL4", "ICA5"), "none": ["BCA3"]}),
    ("products_using", "Where else is the grease brush used - which products?", {"pattern": has("FDL7", "BCA3", "ICA5"), "none": ["SKL4"]}),
    ("products_using", "What gets built on the lever fixture?", {"pattern": has("FDL7", "SKL4"), "none": ["BCA3", "ICA5"]}),
    ("products_using", "Which products take p12221?", {"pattern": has("FDL7", "SKL4"), "none": ["BCA3", "ICA5"]}),
    ("products_using", "p12235 shows up in which assemblies?", {"pattern": has("BCA3", "ICA5"), "none": ["FDL7", "SKL4"]}),
    ("products_using", "If the boot pick goes missing, which products are stuck?", {"pattern": has("BCA3", "ICA5"), "none": ["FDL7", "SKL4"]}),
    # loose_step
    ("loose_step", "FDL7, the bit where the pivot gets greased - what tool?", {"all": ["grease brush"]}),
    ("loose_step", "Which step number on BCA3 is where the rubber boot goes over the end of the barrel?",
     {"all": ["Fit dust boot"], "pattern": r"\b5\b"}),
    ("loose_step", "What do we knock the end cap on with, on the SKL4?", {"all": ["rubber mallet"]}),
    ("loose_step", "On ICA5, when the ferrules are screwed into the sleeve, which tool is that?", {"all": ["torque driver"]}),
    ("loose_step", "What's the step called on BCA3 where the bore gets gauged?", {"all": ["Thread check"]}),
    ("loose_step", "FDL7: what parts go in when the spring is put into the knuckle?", {"ids": ["p12224", "p12225", "p12226"]}),
    # part_ref
    ("part_ref", "What is p12231 used for?", {"all": ["nipple insert"]}),
    ("part_ref", "How many p12239 does one ICA5 need?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Where does p12228 go in?", {"all": ["span dial"]}),
    ("part_ref", "What's p12233?", {"all": ["adjuster body"]}),
    ("part_ref", "Which FDL7 step uses p12222?", {"all": ["Insert lever blade"]}),
    # refuse
    ("refuse", "How long does the pull test on ICA5 take?", {"refuse": True}),
    ("refuse", "What torque do the cable ferrules on ICA5 get tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the span dial for FDL7?", {"refuse": True}),
    ("refuse", "What's the target cycle time for the SKL4 line?", {"refuse": True}),
    ("refuse", "How many BCA3 did we build last shift?", {"refuse": True}),
    ("refuse", "What's the part number of the clutch cable that goes through the ICA5?", {"refuse": True}),
    ("refuse", "What colour is the SKL4 end cap anodised?", {"refuse": True}),
    ("refuse", "What does a finished FDL7 weigh?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
