"""Write questions.jsonl of the blind331 held-out set (run from this folder).

    python make_questions.py

Every question is written by hand; expectations follow the documents in docs/ as `kb show` reads
them (times in seconds as stored). Product names use whole-word patterns.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def w(pid: str) -> str:
    return rf"\b{pid}\b"


def every(*pids: str) -> str:
    return "(?s)" + "".join(f"(?=.*{w(p)})" for p in pids)


OBV27_STEPS = ["Clamp damper frame", "Press blade bearings", "Fit edge seals", "Mount blades",
               "Connect linkage bar", "Bolt locking quadrant", "Closure test"]
JSK14_STEPS = ["Cut jackshaft", "Deburr tube ends", "Press shaft bearings", "Clamp drive arms",
               "Fit actuator crank", "Connect push rods", "Secure ball joints", "Free-play check"]

Q = [
    # first_last
    ("first_last", "What's the opening operation when building the OBV27 volume damper?",
     {"all": ["Clamp damper frame"]}),
    ("first_last", "Which step closes out the OBV27 routing?", {"all": ["Closure test"]}),
    ("first_last", "jsk14 - what do you start with?", {"all": ["Cut jackshaft"]}),
    ("first_last", "What is the final operation on the jackshaft linkage kit JSK14?",
     {"pattern": r"free.?play check"}),
    ("first_last", "For the airfoil damper blade AFB53, what's the last thing done before it leaves the bench?",
     {"all": ["Check blade twist"]}),
    ("first_last", "Where does assembly of the clevis linkage CLV52 begin?", {"all": ["Clamp bracket"]}),

    # product_tools
    ("product_tools", "List every tool I need to have at the station to build OBV27.",
     {"all": ["frame jig", "bearing press", "seal roller", "rubber mallet", "circlip pliers",
              "torque wrench", "feeler gauge"]}),
    ("product_tools", "What tooling does the JSK14 routing call for, across all ops?",
     {"all": ["band saw", "deburring tool", "bearing press", "torque wrench", "hex key",
              "open-end spanner", "circlip pliers", "feeler gauge"]}),
    ("product_tools", "Which tools are used to make an AFB53 blade?",
     {"all": ["band saw", "arbor press", "rivet gun", "seal roller", "feeler gauge"],
      "none": ["bearing press", "torque wrench"]}),
    ("product_tools", "Tools for the actuator clevis linkage, please - all of them.",
     {"all": ["bench vice", "arbor press", "open-end spanner", "circlip pliers", "vernier caliper"],
      "none": ["bearing press"]}),
    ("product_tools", "Is a torque wrench needed anywhere in the CLV52 assembly?", {"yes": False}),

    # product_parts
    ("product_parts", "Give me the complete parts list for the opposed-blade damper OBV27.",
     {"ids": ["p10860", "p10861", "p10862", "p10863", "p10864", "p10865", "p10866", "p10867"]}),
    ("product_parts", "Which part numbers go into a JSK14 kit?",
     {"ids": ["p10870", "p10861", "p10871", "p10867", "p10872", "p10873", "p10874", "p10865"]}),
    ("product_parts", "What parts are consumed when assembling AFB53?",
     {"ids": ["p10875", "p10876", "p10877", "p10868", "p10862"]}),
    ("product_parts", "bill of materials for CLV52?",
     {"ids": ["p10878", "p10861", "p10879", "p10869", "p10865"]}),

    # before_after
    ("before_after", "On OBV27, which operations have to be finished before the blades can be mounted?",
     {"all": ["Press blade bearings", "Fit edge seals"],
      "none": ["Connect linkage bar", "Bolt locking quadrant", "Closure test"]}),
    ("before_after", "What follows directly once the blades are mounted in OBV27?",
     {"all": ["Connect linkage bar", "Bolt locking quadrant"],
      "none": ["Clamp damper frame", "Press blade bearings", "Fit edge seals"]}),
    ("before_after", "Everything that must be done on OBV27 before the closure test can start - the whole chain, not just the last step.",
     {"all": OBV27_STEPS[:6]}),
    ("before_after", "What does op 50 on JSK14 wait for?",
     {"all": ["Press shaft bearings", "Clamp drive arms"],
      "none": ["Connect push rods", "Secure ball joints", "Free-play check"]}),
    ("before_after", "Once the push rods are connected on the jackshaft kit, which operations are still left?",
     {"all": ["Secure ball joints", "Free-play check"],
      "none": JSK14_STEPS[:5]}),
    ("before_after", "AFB53: after the end caps are riveted on, what's the next operation?",
     {"all": ["Fit edge seal"], "none": ["Cut extrusion", "Insert blade axle"]}),
    ("before_after", "Before the clevis can be pinned to the bracket on CLV52, what has to be complete?",
     {"all": ["Press pivot bearing", "Screw on clevis"], "none": ["Set rod length"]}),

    # times
    ("times", "How long is step 2 of OBV27 supposed to take?", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "What's the total assembly time for one OBV27 damper?", {"pattern": r"\b665\b"}),
    ("times", "Time allowed for bolting on the locking quadrant (OBV27)?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "jsk14 op 60 - how many seconds?", {"pattern": r"\b80(\.0)? ?(s\b|sec)|\b1 ?min(ute)?s?,? (and )?20 ?s"}),
    ("times", "Add up the work content of the whole JSK14 routing for me.", {"pattern": r"\b365\b"}),
    ("times", "How much time does riveting the end caps take on the airfoil blade?",
     {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "Sum of all step times for AFB53?", {"pattern": r"\b245\b"}),

    # counts
    ("counts", "How many operations are in the OBV27 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does JSK14 use?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Number of distinct part numbers on the AFB53 blade?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many steps does the clevis linkage CLV52 instruction have?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many nylon blade bearings get pressed into one OBV27 frame?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many blind rivets does a single AFB53 take?", {"pattern": r"\b8\b|\beight\b"}),

    # products_using
    ("products_using", "Which products need the circlip pliers?",
     {"pattern": every("OBV27", "JSK14", "CLV52"), "none": ["AFB53"]}),
    ("products_using", "Where is the band saw used - which products?",
     {"pattern": every("JSK14", "AFB53"), "none": ["OBV27", "CLV52"]}),
    ("products_using", "What products call for a seal roller?",
     {"pattern": every("OBV27", "AFB53"), "none": ["JSK14", "CLV52"]}),
    ("products_using", "Which assemblies use the nylon bearing p10861?",
     {"pattern": every("OBV27", "JSK14", "CLV52"), "none": ["AFB53"]}),
    ("products_using", "Which products use the M6 hex bolts?",
     {"pattern": every("OBV27", "JSK14"), "none": ["AFB53", "CLV52"]}),
    ("products_using", "Is the arbor press shared between products? Which ones use it?",
     {"pattern": every("AFB53", "CLV52"), "none": ["OBV27", "JSK14"]}),

    # loose_step
    ("loose_step", "On OBV27, what's the step where the little nylon bushings get pushed into the sides of the frame called?",
     {"all": ["Press blade bearings"]}),
    ("loose_step", "JSK14: for cleaning up the sawn ends of the tube, what tool do they use?",
     {"all": ["deburring tool"]}),
    ("loose_step", "When the caps get riveted onto the ends of the AFB53 blade, which parts are fitted?",
     {"ids": ["p10877", "p10868"]}),
    ("loose_step", "On the clevis linkage, what do you measure the eye-to-eye length with?",
     {"all": ["vernier caliper"]}),
    ("loose_step", "Which step number on OBV27 is the one where the hand lever quadrant is bolted on?",
     {"pattern": r"\b6\b|\bsixth\b"}),
    ("loose_step", "How long does it take to put the actuator crank on the jackshaft?",
     {"pattern": r"\b35\b"}),

    # part_ref
    ("part_ref", "what is p10864 for?", {"all": ["linkage bar"]}),
    ("part_ref", "How many of part p10874 does one JSK14 need?", {"pattern": r"\b4\b|\bfour\b", "all": ["ball joint"]}),
    ("part_ref", "In which AFB53 step is p10876 fitted?", {"all": ["Insert blade axle"]}),
    ("part_ref", "What's p10879?", {"all": ["threaded clevis"]}),
    ("part_ref", "Quantity of p10865 per OBV27 damper?", {"pattern": r"\b4\b|\bfour\b"}),

    # refuse
    ("refuse", "What torque are the quadrant bolts on OBV27 tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the airfoil extrusion for the AFB53 blade?", {"refuse": True}),
    ("refuse", "What's the total assembly time of the CLV52 clevis linkage?", {"refuse": True}),
    ("refuse", "Which grease type goes on the CLV52 clevis pin?", {"refuse": True}),
    ("refuse", "What length is the JSK14 jackshaft tube cut to, in millimetres?", {"refuse": True}),
    ("refuse", "What is the maximum free play allowed at the JSK14 crank?", {"refuse": True}),
    ("refuse", "What leakage class is the OBV27 damper rated for?", {"refuse": True}),
    ("refuse", "What's the first operation on the multi-blade damper MBD77?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")


if __name__ == "__main__":
    main()
