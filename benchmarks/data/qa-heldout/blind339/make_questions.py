"""Write questions.jsonl of the blind339 held-out set (run from this folder).

    python make_questions.py          # writes questions.jsonl
    python make_questions.py --check  # also scores a hand-written ideal answer per question with
                                      # score_expect (no engine involved), to catch broken rules

Expectations follow docs/ as `kb show <ID> --json` reads them (times in seconds as stored).
"""

import json
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids):
    """Whole-word pattern: every product ID must appear."""
    return "(?s)^" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


TBB3_STEPS = ["Load drive cup", "Press drive bearing", "Fit drive seal", "Press non-drive bearing",
              "Fit non-drive seal", "Insert spindle sleeve", "Tighten cups in test shell", "Drag test"]

# (category, question, expect, ideal answer for --check; None for refusals)
Q = [
    # first_last
    ("first_last", "What's the first thing you do when building a TBB3?",
     {"all": ["Load drive cup"]}, "Step 1 Load drive cup (cup fixture)."),
    ("first_last", "Which operation finishes off the threaded bottom bracket TBB3?",
     {"all": ["Drag test"]}, "The last step is 8. Drag test."),
    ("first_last", "where does the PFB6 process start",
     {"all": ["Load drive shell"]}, "op 10 Load drive shell"),
    ("first_last", "What's the final step on the power meter spider?",
     {"all": ["Zero-offset calibration"]}, "7. Zero-offset calibration"),
    ("first_last", "DMS9 - what do I do first?",
     {"all": ["Seat spider"]}, "Seat spider"),
    ("first_last", "What is the very last job on a DMS9 before it leaves the bench?",
     {"all": ["Box spider"]}, "Box spider"),

    # product_tools
    ("product_tools", "Which tools do I need to put a TBB3 together?",
     {"all": ["cup fixture", "bearing press", "seal driver", "sleeve mandrel", "torque wrench", "drag gauge"]},
     "cup fixture, bearing press, seal driver, sleeve mandrel, torque wrench, drag gauge"),
    ("product_tools", "Can you list all the tooling for the press-fit bottom bracket PFB6?",
     {"all": ["press nest", "bearing press", "O-ring cone", "sleeve mandrel", "cap pusher", "label printer",
              "drag gauge"]},
     "press nest, bearing press, O-ring cone, sleeve mandrel, cap pusher, label printer, drag gauge"),
    ("product_tools", "what equipment is used across the whole PMS2 build?",
     {"all": ["spline fixture", "gauge bonding jig", "torque driver", "soldering iron", "cover key",
              "torque wrench", "calibration rig"]},
     "spline fixture, gauge bonding jig, torque driver, soldering iron, cover key, torque wrench, calibration rig"),
    ("product_tools", "I'm setting up a bench for DMS9. What tools should be on it?",
     {"all": ["spline fixture", "spline brush", "chainring jig", "torque wrench", "lockring tool",
              "dial indicator", "tape dispenser"]},
     "spline fixture, spline brush, chainring jig, torque wrench, lockring tool, dial indicator, tape dispenser"),
    ("product_tools", "Is a torque wrench needed anywhere on the PFB6?",
     {"yes": False}, "No. PFB6 uses no torque wrench."),

    # product_parts
    ("product_parts", "What parts go into a TBB3?",
     {"ids": ["p11000", "p11001", "p11002", "p11003", "p11004"]},
     "p11000 drive-side cup, p11001 cartridge bearing (2), p11002 lip seal (2), p11003 non-drive cup, p11004 spindle sleeve"),
    ("product_parts", "Give me the full parts list for PFB6, please.",
     {"ids": ["p11005", "p11001", "p11006", "p11007", "p11004", "p11008", "p11009"]},
     "p11005, p11001 x2, p11006, p11007 x2, p11004, p11008 x2, p11009"),
    ("product_parts", "which components does the power meter spider consist of?",
     {"ids": ["p11010", "p11011", "p11012", "p11013", "p11014", "p11015", "p11016", "p11017"]},
     "p11010 p11011 p11012 p11013 p11014 p11015 p11016 p11017"),
    ("product_parts", "What do I have to pick from stores to build one DMS9?",
     {"ids": ["p11018", "p11016", "p11017", "p11019"]},
     "1 spider body p11018, 1 chainring p11016, 4 chainring bolts p11017, 1 lockring p11019"),

    # before_after
    ("before_after", "On the TBB3, what has to be done right before the spindle sleeve goes in?",
     {"all": ["Fit drive seal", "Fit non-drive seal"], "none": ["Tighten cups", "Drag test"]},
     "Step 6 follows 3 Fit drive seal and 5 Fit non-drive seal."),
    ("before_after", "Does pressing the non-drive bearing on TBB3 have to wait until the drive bearing is pressed?",
     {"yes": False}, "No, step 4 only needs step 1."),
    ("before_after", "Everything that must be finished before the TBB3 drag test can start?",
     {"all": TBB3_STEPS[:7]}, ", ".join(TBB3_STEPS[:7])),
    ("before_after", "PFB6: once the O-rings are on, what's the very next operation?",
     {"all": ["Insert spindle sleeve"], "none": ["Snap dust caps", "Drag check"]}, "op 50 Insert spindle sleeve"),
    ("before_after", "Which operations does op 40 on the PFB6 directly depend on?",
     {"all": ["Press drive bearing", "Press non-drive bearing"], "none": ["Insert spindle sleeve"]},
     "op 20 Press drive bearing and op 30 Press non-drive bearing"),
    ("before_after", "For the PMS2, what comes next after soldering the gauge leads?",
     {"all": ["Fit battery cover"], "none": ["Bolt chainring"]}, "5. Fit battery cover"),
    ("before_after", "Which steps have to be complete immediately before the zero-offset calibration on PMS2?",
     {"all": ["Fit battery cover", "Bolt chainring"], "none": ["Load spider"]},
     "5 Fit battery cover and 6 Bolt chainring"),
    ("before_after", "On the DMS9, what's the next step once the chainring is hung on the spider?",
     {"all": ["Torque chainring bolts"], "none": ["Install lockring"]}, "Torque chainring bolts"),

    # times
    ("times", "How long does a TBB3 take to assemble in total?",
     {"pattern": r"\b325\b"}, "325 s"),
    ("times", "total assembly time for PFB6?",
     {"pattern": r"\b220\b"}, "220 s"),
    ("times", "What's the overall build time of one power meter spider PMS2?",
     {"pattern": r"\b840\b|\b14(\.0)?\s*min"}, "840 s (14 min)"),
    ("times", "How much time is planned for tightening the cups in the test shell on TBB3?",
     {"pattern": r"\b90\b|\b1\.5\s*min"}, "90 s"),
    ("times", "How long is op 60 on the PFB6?",
     {"pattern": r"\b25\b"}, "25 s"),
    ("times", "On the PMS2, how long do we allow for bonding the strain gauges?",
     {"pattern": r"\b240\b|\b4(\.0)?\s*min"}, "240 s"),
    ("times", "Time for pressing the drive-side bearing on a TBB3?",
     {"pattern": r"\b45\b"}, "45 s"),

    # counts
    ("counts", "How many steps are in the TBB3 routing?",
     {"pattern": r"\b8\b|\beight\b"}, "8 steps"),
    ("counts", "how many operations does it take to build a PMS2",
     {"pattern": r"\b7\b|\bseven\b"}, "7"),
    ("counts", "How many different tools does the PFB6 need?",
     {"pattern": r"\b7\b|\bseven\b"}, "7 tools"),
    ("counts", "Count of distinct tools used on the TBB3?",
     {"pattern": r"\b6\b|\bsix\b"}, "6"),
    ("counts", "How many different part numbers are used on the power meter spider?",
     {"pattern": r"\b8\b|\beight\b"}, "8 part numbers"),
    ("counts", "Number of steps in the DMS9 assembly?",
     {"pattern": r"\b7\b|\bseven\b"}, "7 steps"),

    # products_using
    ("products_using", "Which products use the bearing press?",
     {"pattern": both("TBB3", "PFB6"), "none": ["PMS2", "DMS9"]}, "TBB3 and PFB6"),
    ("products_using", "Where in the plant is a torque wrench needed - for which products?",
     {"pattern": both("TBB3", "PMS2", "DMS9"), "none": ["PFB6"]}, "TBB3, PMS2, DMS9"),
    ("products_using", "What products are built on the spline fixture?",
     {"pattern": both("PMS2", "DMS9"), "none": ["TBB3", "PFB6"]}, "PMS2, DMS9"),
    ("products_using", "Which products is part p11001 used in?",
     {"pattern": both("TBB3", "PFB6"), "none": ["PMS2", "DMS9"]}, "p11001 in TBB3 and PFB6"),
    ("products_using", "p11017 - which assemblies take it?",
     {"pattern": both("PMS2", "DMS9"), "none": ["TBB3", "PFB6"]}, "p11017 in PMS2 and DMS9"),
    ("products_using", "Who else besides the TBB3 uses the sleeve mandrel?",
     {"pattern": r"\bPFB6\b", "none": ["PMS2", "DMS9"]}, "PFB6 (and TBB3)"),

    # loose_step
    ("loose_step", "On TBB3, which tool do I use when the plastic sleeve gets slid in?",
     {"all": ["sleeve mandrel"]}, "sleeve mandrel"),
    ("loose_step", "how long is the TBB3 check where you see how much the bearings drag?",
     {"pattern": r"\b60\b|\b1(\.0)?\s*min"}, "60 s"),
    ("loose_step", "What tool rolls the rubber rings onto the PFB6 shells?",
     {"all": ["O-ring cone"]}, "O-ring cone"),
    ("loose_step", "PMS2: what do you use to hook the gauge wires up to the board?",
     {"all": ["soldering iron"]}, "soldering iron"),
    ("loose_step", "Which step on the power meter spider is where the coin cell goes in?",
     {"all": ["Fit battery cover"]}, "5. Fit battery cover"),
    ("loose_step", "What do they check the chainring wobble with on the DMS9?",
     {"all": ["dial indicator"]}, "dial indicator"),
    ("loose_step", "Which part gets threaded into the middle of the DMS9 spider?",
     {"ids": ["p11019"]}, "1 lockring p11019"),

    # part_ref
    ("part_ref", "What is p11007 for?",
     {"all": ["O-ring"]}, "p11007 are the O-rings fitted in op 40 of PFB6."),
    ("part_ref", "How many of p11013 go into one PMS2?",
     {"pattern": r"\b3\b|\bthree\b"}, "3"),
    ("part_ref", "how many p11001 does a single TBB3 need?",
     {"pattern": r"\b2\b|\btwo\b"}, "2 (one in step 2 and one in step 4)"),
    ("part_ref", "What's p11015?",
     {"all": ["battery cover"]}, "battery cover"),
    ("part_ref", "In which DMS9 step is p11017 fitted?",
     {"all": ["Torque chainring bolts"]}, "step 4 Torque chainring bolts"),

    # refuse
    ("refuse", "How long does it take to assemble a DMS9?", {"refuse": True}, None),
    ("refuse", "How many seconds does measuring runout take on the DMS9?", {"refuse": True}, None),
    ("refuse", "What torque are the chainring bolts on the PMS2 tightened to?", {"refuse": True}, None),
    ("refuse", "Who supplies the cartridge bearings?", {"refuse": True}, None),
    ("refuse", "What does a PFB6 cost to make?", {"refuse": True}, None),
    ("refuse", "At what temperature is the strain gauge adhesive cured on the power meter spider?",
     {"refuse": True}, None),
    ("refuse", "What's the part number of the test shell used on the TBB3?", {"refuse": True}, None),
    ("refuse", "How many PFB6 units do we make per shift?", {"refuse": True}, None),
]


def main() -> None:
    rows = [{"category": c, "question": q, "expect": e} for c, q, e, _ in Q]
    (HERE / "questions.jsonl").write_text("".join(json.dumps(r) + "\n" for r in rows))
    if "--check" in sys.argv:
        from assemplanner.bench.qa import score_expect

        bad = 0
        for c, q, e, ideal in Q:
            v = score_expect(e, ideal or "", ideal is not None)
            if v != "correct":
                bad += 1
                print("BROKEN", c, q, v)
        print(len(Q), "questions,", bad, "broken")


if __name__ == "__main__":
    main()
