"""Write questions.jsonl of the blind269 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
QDF4 total 365 s, TPC7 170 s, HEF3 235 s (document order, no After), RSJ5 no times.
"""

import json
from pathlib import Path


def has_all(*products):
    return "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in products)


Q = [
    # first_last
    ("first_last", "What's the very first thing done when building a QDF4?", {"all": ["Clamp coupler body"]}),
    ("first_last", "last operation on the TPC7 test point coupling?", {"all": ["Leak test"]}),
    ("first_last", "hef3 - which op starts it off?", {"all": ["Cut hose"]}),
    ("first_last", "Which operation closes out the rotary swivel joint RSJ5?", {"all": ["Leak test"]}),
    ("first_last", "What is the final step on the HEF3 hose end fitting?", {"all": ["protective caps"]}),
    ("first_last", "Where does the RSJ5 build begin?", {"all": ["Mount swivel housing"]}),
    # product_tools
    ("product_tools", "I have to order tooling for the QDF4 line - what tools does the whole routing call for?",
     {"all": ["body fixture", "assembly pliers", "seal press", "ball loader", "circlip pliers", "leak test bench"]}),
    ("product_tools", "list the tooling for tpc7 please",
     {"all": ["vise fixture", "ball loader", "spring hook", "seal press", "torque wrench", "leak test bench"]}),
    ("product_tools", "Which tools are needed to make one HEF3 from start to finish?",
     {"all": ["hose saw", "skiving tool", "ferrule pusher", "nipple mandrel", "crimping machine", "torque wrench", "cap press"]}),
    ("product_tools", "What equipment does the RSJ5 swivel joint assembly use, all steps?",
     {"all": ["housing fixture", "bearing press", "seal press", "arbor press", "circlip pliers", "torque wrench", "leak test bench"]}),
    ("product_tools", "Is a crimping machine needed for HEF3?", {"yes": True}),
    # product_parts
    ("product_parts", "Give me every part number on the QDF4 bill of materials.",
     {"ids": ["p5860", "p5861", "p5862", "p5863", "p5864", "p5865", "p5866"]}),
    ("product_parts", "Which parts do I need to stock to build TPC7?",
     {"ids": ["p5867", "p5868", "p5869", "p5863", "p5870"]}),
    ("product_parts", "what components go into a hef3 hose end?",
     {"ids": ["p5871", "p5872", "p5873", "p5874", "p5863", "p5875"]}),
    ("product_parts", "Parts list for the rotary swivel joint RSJ5?",
     {"ids": ["p5876", "p5877", "p5878", "p5879", "p5866", "p5870"]}),
    # before_after
    ("before_after", "What has to be finished before the retaining ring is snapped on the QDF4?",
     {"all": ["Press O-rings", "Fit locking sleeve"], "none": ["Pressure test"]}),
    ("before_after", "On TPC7, what comes straight after op 30?", {"all": ["Screw dust cap"]}),
    ("before_after", "Which RSJ5 steps depend on the shaft seals being pressed in, directly or further down the line?",
     {"all": ["Insert rotor shaft", "Fit retaining ring", "Screw dust cap", "Leak test"],
      "none": ["Mount swivel housing"]}),
    ("before_after", "Does the locking sleeve step on QDF4 need the valve poppet to be fitted first?", {"yes": False}),
    ("before_after", "Everything that must be done before the dust cap is screwed onto TPC7?",
     {"all": ["Clamp test point body", "Insert check ball", "Fit valve spring", "Press O-ring"], "none": ["Leak test"]}),
    ("before_after", "HEF3: what do I do right after skiving the hose?", {"all": ["Fit ferrule"]}),
    ("before_after", "What needs doing just before the rotor shaft goes into the RSJ5?",
     {"all": ["Press ball bearings", "Press shaft seals"], "none": ["Fit retaining ring", "Leak test"]}),
    # times
    ("times", "How long does step 4 of QDF4 take?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "total assembly time for one QDF4 coupling?", {"pattern": r"\b365\b"}),
    ("times", "How long is the crimping on the HEF3?", {"pattern": r"\b40\b"}),
    ("times", "TPC7 overall cycle time if you add up all the ops?", {"pattern": r"\b170\b"}),
    ("times", "How much time is allowed for the QDF4 pressure test?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "What's the HEF3 total, from cutting the hose to capping it?", {"pattern": r"\b235\b"}),
    ("times", "How many seconds for op 40 on the test point coupling?", {"pattern": r"\b30\b"}),
    # counts
    ("counts", "How many steps are in the QDF4 routing?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "number of operations for hef3?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does the RSJ5 assembly need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct part numbers go into a TPC7?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many locking balls per QDF4 unit?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many different part numbers does the RSJ5 use?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "Which products use the O-ring p5863?",
     {"pattern": has_all("qdf4", "tpc7", "hef3"), "none": ["RSJ5"]}),
    ("products_using", "Apart from RSJ5, where else is the dust cap p5870 fitted?", {"pattern": r"\btpc7\b"}),
    ("products_using", "Which of our products need a torque wrench?",
     {"pattern": has_all("tpc7", "hef3", "rsj5"), "none": ["QDF4"]}),
    ("products_using", "who uses the seal press?",
     {"pattern": has_all("qdf4", "tpc7", "rsj5"), "none": ["HEF3"]}),
    ("products_using", "On which products is a ball loader used?",
     {"pattern": has_all("qdf4", "tpc7"), "none": ["HEF3", "RSJ5"]}),
    ("products_using", "Which assemblies is the retaining ring p5866 built into?",
     {"pattern": has_all("qdf4", "rsj5"), "none": ["TPC7", "HEF3"]}),
    # loose_step
    ("loose_step", "On the QDF4, which tool is used for the bit where the O-rings go into the face?",
     {"all": ["seal press"]}),
    ("loose_step", "HEF3 - what part goes in when the nipple is pushed into the hose?", {"ids": ["p5873"]}),
    ("loose_step", "For RSJ5, which step number is the one where the bearings get pressed in?",
     {"pattern": r"\b2\b"}),
    ("loose_step", "TPC7: how long does it take to drop the ball into the seat?", {"pattern": r"\b20\b"}),
    ("loose_step", "What tool strips the outer cover off the hose on HEF3?", {"all": ["skiving tool"]}),
    ("loose_step", "In the swivel joint job, which part number goes on when the ring is clipped onto the shaft?",
     {"ids": ["p5866"]}),
    # part_ref
    ("part_ref", "What is p5865 used for?", {"all": ["locking ball"]}),
    ("part_ref", "how many of p5877 go into one RSJ5?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p5875 - what is it, and how many per HEF3?", {"all": ["protective cap"], "pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "How many p5863 are needed for one QDF4?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "What's part p5872?", {"all": ["crimp ferrule"]}),
    # refuse
    ("refuse", "What's the unit price of the QDF4 locking sleeve?", {"refuse": True}),
    ("refuse", "How long does the leak test on the RSJ5 take?", {"refuse": True}),
    ("refuse", "What torque is the TPC7 dust cap tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the hydraulic hose for HEF3?", {"refuse": True}),
    ("refuse", "What is the total assembly time of the rotary swivel joint?", {"refuse": True}),
    ("refuse", "What test pressure is used for the TPC7 leak test?", {"refuse": True}),
    ("refuse", "Which crimp diameter is set for the HEF3 ferrule?", {"refuse": True}),
    ("refuse", "How many QDF4 couplings do we build per shift?", {"refuse": True}),
]

if __name__ == "__main__":
    out = Path(__file__).resolve().parent / "questions.jsonl"
    with out.open("w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
