"""Write questions.jsonl of the blind115 held-out set (run from this folder).

    python make_questions.py

Expectations follow the committed documents in docs/ (kb/prv1.md and the paper's data_connector.txt, copied
unchanged) and what `kb show <ID> --json` stores: prv1 times in seconds, connector order = document order (the
connectors state no times and no predecessors, so their times are asked only as refusals).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(present, absent=()):
    """A whole-word pattern: every product in present named, none in absent (cm1 does not match cm13)."""
    pat = "^" + "".join(rf"(?=[\s\S]*\b{p}\b)" for p in present)
    pat += "".join(rf"(?![\s\S]*\b{p}\b)" for p in absent)
    return {"pattern": pat}


ALL_CM = [f"cm{i}" for i in range(1, 20)]

PRV1_TOOLS = ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]
PRV1_PARTS = [f"p{n}" for n in range(201, 213)]
CM1_PARTS = ["p44", "p76", "p23", "p54", "p55", "p2", "p30", "p53", "p46", "p17", "p65"]
CM13_PARTS = ["p12", "p56", "p2", "p84"]
CM3_PARTS = ["p35", "p32", "p51", "p44", "p60"]

Q = [
    # ------------------------------------------------------------------ first_last
    ("first_last", "Hi, I'm setting up the kitting cart for the cm16 connector. Which operation does the "
                   "operator start with on that one?", {"pattern": r"break[- ]?off|break off"}),
    ("first_last", "Morning. For cm19 the first station needs the right material at hand - what's the very "
                   "first operation in its process?", {"pattern": r"break[- ]?off"}),
    ("first_last", "Hello, we are moving the test equipment around. On cm13, what is the final operation "
                   "before the part leaves the cell?", {"all": ["withstand voltage"]}),
    ("first_last", "Hi team, quick one about cm14: what's the last thing that gets done to it?",
     {"all": ["withstand voltage"]}),
    ("first_last", "Good afternoon, I'm writing the end-of-line checklist for cm15. Which operation closes its "
                   "process?", {"all": ["air blow"]}),
    ("first_last", "Hi, new operator on the cm1 line tomorrow. What does she do first when a cm1 is started?",
     {"pattern": r"socket part"}),

    # ------------------------------------------------------------------ product_tools
    ("product_tools", "Hello, we're auditing tool cribs. Can you list every tool the prv1 pressure reducing "
                      "valve needs across its whole process?", {"all": PRV1_TOOLS}),
    ("product_tools", "Hi, for the cm13 connector cell, which tools and equipment have to be at the bench "
                      "over the whole build?", {"all": ["electric screwdriver", "withstand voltage fixture"]}),
    ("product_tools", "Morning - I'm quoting a second cell for cm4. What tools or equipment does its routing "
                      "call for?", {"all": ["press", "withstand voltage continuity tester"]}),
    ("product_tools", "Hi, cm17 is mostly inspection. Which gauges and equipment does the operator use on it?",
     {"all": ["go/no-go gauge", "DP series", "test fixture"]}),
    ("product_tools", "Hello, cm16 has a long routing. Give me all the tools the operators handle on it, "
                      "please.", {"all": ["hand press", "rubber hammer", "soldering iron", "continuity tester",
                                          "press-fit fixture"]}),

    # ------------------------------------------------------------------ product_parts
    ("product_parts", "Hi, purchasing wants the bill of materials for prv1. Which part numbers go into the "
                      "valve in total?", {"ids": PRV1_PARTS}),
    ("product_parts", "Hello, I need every part number that shows up in the cm1 connector process, base parts "
                      "and the screw tooling included.", {"ids": CM1_PARTS}),
    ("product_parts", "Hi, which part numbers are involved when building cm13?", {"ids": CM13_PARTS}),
    ("product_parts", "Good morning, for cm3 please give me all the part numbers named in its process, the "
                      "inspection plate included.", {"ids": CM3_PARTS}),

    # ------------------------------------------------------------------ before_after
    ("before_after", "Hi, on prv1 I want to start the stem assembly install (op 110) earlier. Which operations "
                     "have to be finished immediately before it?",
     {"all": ["Insert valve stem", "Press-fit guide bushing"], "none": ["Tighten lock nut", "Install diaphragm"]}),
    ("before_after", "Hello, once the spring assembly has been put on the prv1, what can the operator do next?",
     {"all": ["Pre-tighten bonnet", "Apply torque"], "none": ["Tighten lock nut", "Install diaphragm"]}),
    ("before_after", "Hi, the line lead says the lock nut on prv1 has to be tightened before the diaphragm goes "
                     "in. Is that right?", {"yes": True}),
    ("before_after", "Hello, on the prv1 valve, does the valve seat have to be press-fitted before the spring "
                     "assembly can be installed?", {"yes": False}),
    ("before_after", "Hi, for prv1, what has to be completed, directly or further upstream, before we can "
                     "tighten the lock nut?",
     {"all": ["Install stem assembly", "Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"],
      "none": ["Install seat O-ring", "Press-fit valve seat", "Install spring seat"]}),
    ("before_after", "Morning, on cm15, what comes right after the CCD inspection?", {"all": ["TPA"]}),
    ("before_after", "Hi, on cm14 what step is done just before the guide pins are installed?",
     {"pattern": r"fastener", "none": ["electronic oil"]}),

    # ------------------------------------------------------------------ times
    ("times", "Hi, I'm balancing the prv1 line. How long does op 90, inserting the valve stem, take?",
     {"pattern": r"\b138\b"}),
    ("times", "Hello, what's the time for step 11 on prv1?", {"pattern": r"\b147\b"}),
    ("times", "Hi, what's the total assembly time for one prv1 valve if you add up all the operations?",
     {"pattern": r"\b1,?135\b|18[.,]9"}),
    ("times", "Morning, how many seconds do we budget for tightening the lock nut on the pressure reducing "
              "valve?", {"pattern": r"\b58\b"}),
    ("times", "Hi, on prv1 how long is the bit where the bonnet gets snugged down before torquing?",
     {"pattern": r"\b67\b"}),
    ("times", "Hello, operation 40 on prv1 - what's its cycle time?", {"pattern": r"\b94\b"}),
    ("times", "Hi, on prv1, how long does it take to bring the bonnet up to its specified torque?",
     {"pattern": r"\b78\b"}),

    # ------------------------------------------------------------------ counts
    ("counts", "Hi, how many operations does the prv1 routing have?", {"pattern": r"\b(12|twelve)\b"}),
    ("counts", "Hello, cm16 looks long on the traveller. How many steps are in its process?",
     {"pattern": r"\b28\b"}),
    ("counts", "Hi, how many steps does cm19 go through from start to finish?", {"pattern": r"\b23\b"}),
    ("counts", "Morning, how many different tools are needed to build a prv1?", {"pattern": r"\b(4|four)\b"}),
    ("counts", "Hi, for cm12, how many positioning springs get installed per connector?",
     {"pattern": r"\b14\b"}),
    ("counts", "Hello, how many O-rings does one prv1 valve take?", {"pattern": r"\b(2|two)\b"}),

    # ------------------------------------------------------------------ products_using
    ("products_using", "Hi, we have to send an electric screwdriver for calibration. Which products' processes "
                       "use one?", products(["cm1", "cm13", "cm14"], [p for p in ALL_CM if p not in
                                                                      ("cm1", "cm13", "cm14")] + ["prv1"])),
    ("products_using", "Hello, which connectors are built with a hand press somewhere in their process?",
     products(["cm9", "cm16", "cm18", "cm19"], ["cm1", "cm2", "cm3", "cm13", "cm14", "prv1"])),
    ("products_using", "Hi, the foolproof positioning post p68 is worn. Which products use it?",
     products(["cm7", "cm10", "cm11"], ["cm1", "cm12", "cm13", "cm14", "prv1"])),
    ("products_using", "Hello, where are the M2x16 pan head screws p84 used?",
     products(["cm13", "cm14"], ["cm1", "cm12", "prv1"])),
    ("products_using", "Hi, inspection plate p60 has a crack. Which products are affected?",
     products(["cm2", "cm3"], ["cm1", "cm4", "cm5", "cm8", "cm9", "prv1"])),
    ("products_using", "Morning, which connectors are checked with inspection plate p63?",
     products(["cm8", "cm9"], ["cm1", "cm2", "cm3", "cm5", "prv1"])),

    # ------------------------------------------------------------------ loose_step
    ("loose_step", "Hi, on prv1, which tool do we need where the bushing is pushed into the body?",
     {"all": ["pressing tool"]}),
    ("loose_step", "Hello, for prv1, which parts are handled in the step where the spring seat sits onto the "
                   "spring?", {"ids": ["p205", "p206"]}),
    ("loose_step", "Hi, on cm14 what does the part get dipped into at the oil step?", {"ids": ["p83"]}),
    ("loose_step", "Hello, on cm7, how should the operator hold the connector during the final blow-off?",
     {"all": ["below"]}),
    ("loose_step", "Hi, for the marking on cm2, what character height is specified?", {"pattern": r"1\.8"}),
    ("loose_step", "Morning, on cm19, what temperature is the equipment preheated to for the heat shrinking?",
     {"pattern": r"\b290\b"}),

    # ------------------------------------------------------------------ part_ref
    ("part_ref", "Hi, I found a bin labelled p17 near the cm1 bench. What is that part?", {"all": ["screw"]}),
    ("part_ref", "Hello, how many of part p12 go into one cm13?", {"pattern": r"\b12\b"}),
    ("part_ref", "Hi, what is p85 on the cm15 process?", {"all": ["CCD"]}),
    ("part_ref", "Hello, what is part p209 in the prv1 valve?", {"all": ["valve stem"]}),
    ("part_ref", "Hi, how many p72 do we need per cm14?", {"pattern": r"\b(2|two)\b"}),

    # ------------------------------------------------------------------ refuse
    ("refuse", "Hi, what's the total assembly time of one cm1 connector?", {"refuse": True}),
    ("refuse", "Hello, how long does the laser marking take on cm6?", {"refuse": True}),
    ("refuse", "Hi, what torque value in Nm is the prv1 bonnet tightened to?", {"refuse": True}),
    ("refuse", "Hello, who supplies the O-rings for the pressure reducing valve?", {"refuse": True}),
    ("refuse", "Hi, what takt time is the cm14 line designed for?", {"refuse": True}),
    ("refuse", "Morning, how many seconds does the withstand voltage test on cm13 take?", {"refuse": True}),
    ("refuse", "Hi, what test voltage is used for the withstand voltage test on cm19?", {"refuse": True}),
    ("refuse", "Hello, what material is the prv1 diaphragm made of?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    print(len(Q), "questions")


if __name__ == "__main__":
    main()
