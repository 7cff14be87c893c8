"""Write questions.jsonl of the blind570 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
import re
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(yes, no=()):
    """Whole-word, any-order match of every product in yes; none of no named."""
    e = {"pattern": "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in yes)}
    if no:
        e["none"] = list(no)
    return e


Q = [
    # first_last
    ("first_last", "Name the very first operation on the RKN5 resistance knob.", {"all": ["Clamp knob housing"]}),
    ("first_last", "Which step closes out the MRK2 routine?", {"all": ["Function test"]}),
    ("first_last", "What does an operator do first when building crank arm CKA7?", {"all": ["Clamp crank arm"]}),
    ("first_last", "State the last job on the CKS3 crank arm.", {"all": ["Thread check"]}),
    ("first_last", "what's the final operation for RKN5", {"all": ["Torque check"]}),
    ("first_last", "Which operation opens the MRK2 work instruction?", {"all": ["Load knob base"]}),
    # product_tools
    ("product_tools", "Name every tool needed to assemble RKN5.",
     {"all": ["knob fixture", "arbor press", "grease brush", "hex key", "tweezers", "cap press", "torque gauge"],
      "none": ["torque wrench", "soft mallet"]}),
    ("product_tools", "Which tools does the MRK2 instruction call for?",
     {"all": ["knob fixture", "soft mallet", "hex key", "cable pliers", "cap press", "travel gauge"],
      "none": ["arbor press", "tweezers"]}),
    ("product_tools", "List the tools an operator needs at the CKA7 station.",
     {"all": ["crank fixture", "arbor press", "dosing pen", "torque wrench", "cap spanner", "label applicator",
              "thread gauge"], "none": ["hex key", "torque gauge"]}),
    ("product_tools", "What tooling is used on CKS3?",
     {"all": ["crank fixture", "arbor press", "torque wrench", "cap spanner", "thread gauge"],
      "none": ["dosing pen", "label applicator"]}),
    ("product_tools", "On CKA7, what do you screw the dust cap in with?", {"all": ["cap spanner"]}),
    # product_parts
    ("product_parts", "Give me all the part numbers that go into RKN5.",
     {"ids": ["p14840", "p14841", "p14842", "p14843", "p14844", "p14845"]}),
    ("product_parts", "Which parts, with their IDs, are used for MRK2?",
     {"ids": ["p14845", "p14846", "p14847", "p14848", "p14849", "p14857"]}),
    ("product_parts", "List every part in the CKA7 crank arm.",
     {"ids": ["p14850", "p14851", "p14852", "p14853", "p14854", "p14855", "p14856"]}),
    ("product_parts", "What parts does CKS3 consume?",
     {"ids": ["p14851", "p14853", "p14854", "p14855", "p14858", "p14859"]}),
    # before_after
    ("before_after", "What has to be finished before the lead screw can be screwed in on RKN5?",
     {"all": ["Press threaded insert", "Grease lead screw"], "none": ["Fit detent springs", "Snap knob cap", "Torque check"]}),
    ("before_after", "Does the RKN5 torque check depend on the lead screw having been greased?", {"yes": True}),
    ("before_after", "Which operations come directly after the clamping on CKA7?",
     {"all": ["Press pedal insert", "Apply thread locker"], "none": ["Tighten crank bolt", "Fit dust cap", "Final inspection"]}),
    ("before_after", "On CKA7, is the thread locker put on before the dust cap goes in?", {"yes": True}),
    ("before_after", "Before the dust cap can be fitted on CKS3, which steps need to be done?",
     {"all": ["Press pedal insert", "Tighten crank bolt"], "none": ["Thread check"]}),
    ("before_after", "Can the CKS3 crank bolt be tightened before the taper bushing has been pressed in?", {"yes": False}),
    ("before_after", "For MRK2, what's the next step once the magnet carrier is on?",
     {"all": ["Attach brake cable"], "none": ["Snap knob cap", "Function test"]}),
    # times
    ("times", "How long does pressing the threaded insert take on RKN5?", {"pattern": r"\b45\b"}),
    ("times", "State the time allowed for step 7 of RKN5.", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "What is the total assembly time of one RKN5 knob?", {"pattern": r"\b315\b|\b5\.25\s*min|\b5\s*min\w*\s*(and\s*)?15\s*s"}),
    ("times", "How many seconds does fitting the magnet carrier take on MRK2?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "Add up all the step times for MRK2 - what do you get?", {"pattern": r"\b330\b|\b5\.5\s*min"}),
    ("times", "How long is op 40 on the CKA7 routing sheet?", {"pattern": r"\b50(\.0)?\s*(s\b|sec)"}),
    ("times", "Total cycle time for the CKA7 crank arm?", {"pattern": r"\b240\b|\b4\s*min"}),
    # counts
    ("counts", "How many steps are in the RKN5 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations does CKS3 have?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools are used on CKA7?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Count the distinct part numbers in MRK2.", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many set screws does one MRK2 need?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "How many different tools does the CKS3 instruction use?", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using
    ("products_using", "Which products use the arbor press?", prods(["RKN5", "CKA7", "CKS3"], ["MRK2"])),
    ("products_using", "Which assemblies call for a hex key?", prods(["RKN5", "MRK2"], ["CKA7", "CKS3"])),
    ("products_using", "Name the products where the torque wrench is used.", prods(["CKA7", "CKS3"], ["RKN5", "MRK2"])),
    ("products_using", "In which products does part p14845 show up?", prods(["RKN5", "MRK2"], ["CKA7", "CKS3"])),
    ("products_using", "Which products take the crank bolt p14854?", prods(["CKA7", "CKS3"], ["RKN5", "MRK2"])),
    ("products_using", "Which of our products get loaded in the knob fixture?", prods(["RKN5", "MRK2"], ["CKA7", "CKS3"])),
    # loose_step
    ("loose_step", "In RKN5, which step is the one where the little balls and springs get dropped in?",
     {"all": ["Fit detent springs"]}),
    ("loose_step", "On MRK2, which operation is the one where the cable gets hooked on?", {"all": ["Attach brake cable"]}),
    ("loose_step", "For CKA7, what tool do you use when sticking the sticker on the side of the arm?",
     {"all": ["label applicator"]}),
    ("loose_step", "On CKS3, which step has you push the bushing into the spindle hole?", {"all": ["Press taper bushing"]}),
    ("loose_step", "How long is the bit on CKA7 where locking compound gets dabbed into the thread?", {"pattern": r"\b15\b"}),
    ("loose_step", "On MRK2, which step is where the shaft gets knocked through the bushing?", {"all": ["Insert knob shaft"]}),
    # part_ref
    ("part_ref", "What is p14842 used for?", {"all": ["lead screw"]}),
    ("part_ref", "How many of part p14843 go into one RKN5?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "What is part p14859?", {"all": ["bushing"]}),
    ("part_ref", "Which step installs p14857 on MRK2?", {"all": ["Attach brake cable"]}),
    ("part_ref", "Tell me what part p14856 is.", {"all": ["crank label"]}),
    # refuse
    ("refuse", "How long does it take to assemble one CKS3 crank arm?", {"refuse": True}),
    ("refuse", "What torque is the CKS3 crank bolt tightened to?", {"refuse": True}),
    ("refuse", "Which grease grade goes on the RKN5 lead screw?", {"refuse": True}),
    ("refuse", "How many magnets sit in the MRK2 magnet carrier?", {"refuse": True}),
    ("refuse", "Who supplies the crank arm blank for CKA7?", {"refuse": True}),
    ("refuse", "What is the time for step 8 of MRK2?", {"refuse": True}),
    ("refuse", "What colour is the RKN5 knob cap?", {"refuse": True}),
    ("refuse", "How much does one CKA7 crank label cost?", {"refuse": True}),
]

if __name__ == "__main__":
    for _, _, e in Q:
        if "pattern" in e:
            re.compile(e["pattern"])
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
