"""Write questions.jsonl of the blind547 held-out set (run from this folder).

Expectations follow the committed documents as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def uses(*products, absent=()):
    """Whole-word pattern: every product named (any order); `none` for the products that do not use it."""
    pat = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in products)
    e = {"pattern": pat}
    if absent:
        e["none"] = list(absent)
    return e


SAP9_TOOLS = ["pedal fixture", "arbor press", "hex key", "rivet gun", "spring hook", "travel gauge"]
FSB4_TOOLS = ["hull jig", "orbital sander", "arbor press", "soft mallet", "gland spanner", "epoxy dispenser",
              "hex key", "spring scale"]
TFB3_TOOLS = ["tube cutter", "soft mallet", "rivet gun", "spring hook", "hex key", "track gauge"]
RSB5_TOOLS = ["hull jig", "arbor press", "soft mallet", "gland spanner", "epoxy dispenser", "hex key"]

SAP9_PARTS = [f"p{n}" for n in range(14460, 14469)]
FSB4_PARTS = ["p14470", "p14471", "p14472", "p14473", "p14474", "p14475", "p14465"]
TFB3_PARTS = ["p14476", "p14477", "p14464", "p14466", "p14478", "p14467", "p14465"]
RSB5_PARTS = ["p14469", "p14471", "p14472", "p14479", "p14473", "p14474", "p14475", "p14465"]

Q = [
    # first_last
    ("first_last", "whats the 1st thing we do on sap9", {"all": ["Clamp swing arm"]}),
    ("first_last", "fsb4 last op?", {"all": ["Blade drop test"]}),
    ("first_last", "how does tfb3 kick off", {"all": ["Cut slide tube"]}),
    ("first_last", "wat do u finish rsb5 with", {"all": ["Close the box"]}),
    ("first_last", "rsb5 opening step pls", {"all": ["Mount box body"]}),
    ("first_last", "sap9 wraps up with which step", {"all": ["Swing check"]}),
    # product_tools
    ("product_tools", "list every tool for sap9", {"all": SAP9_TOOLS}),
    ("product_tools", "tools i need staged for the fsb4 line?", {"all": FSB4_TOOLS}),
    ("product_tools", "what tooling does tfb3 take, all of it", {"all": TFB3_TOOLS}),
    ("product_tools", "rsb5 tools??", {"all": RSB5_TOOLS}),
    ("product_tools", "which tools for the swing-arm pedal build", {"all": SAP9_TOOLS}),
    # product_parts
    ("product_parts", "all part numbers on sap9", {"ids": SAP9_PARTS}),
    ("product_parts", "fsb4 parts list?", {"ids": FSB4_PARTS}),
    ("product_parts", "what parts go into a tfb3", {"ids": TFB3_PARTS}),
    ("product_parts", "parts for the retrofit skeg box, every one", {"ids": RSB5_PARTS}),
    # before_after
    ("before_after", "sap9 what comes right after the pivot bolt",
     {"all": ["Attach cable clevis"], "none": ["Swing check"]}),
    ("before_after", "on fsb4 what has to be done b4 we bond the box to the hull",
     {"all": ["Sand bond flange", "Fit cable gland"], "none": ["Fit cover plate", "Blade drop test"]}),
    ("before_after", "fsb4 everything that has to happen before the gland goes in, all the way back",
     {"all": ["Hang skeg blade", "Press pivot pin", "Place box shell"], "none": ["Sand bond flange", "Bond box to hull"]}),
    ("before_after", "tfb3 what needs doing before op 50",
     {"all": ["Rivet foot plate", "Set lock button"], "none": ["Slide test"]}),
    ("before_after", "tfb3 can the lock button go in before the foot plate is riveted on", {"yes": True}),
    ("before_after", "rsb5 whats next after hanging the blade",
     {"all": ["Insert blade stop"], "none": ["Fit skeg pivot pin"]}),
    ("before_after", "sap9 what has to be done before riveting the foot plate",
     {"all": ["Clamp swing arm"], "none": ["Press pivot bushing", "Fit pivot bolt"]}),
    # times
    ("times", "how long is step 4 on sap9", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "sap9 total time, all steps added up?", {"pattern": r"\b405\b|\b6\.75\s*min|\b6\s*min\w*\s*(and\s*)?45"}),
    ("times", "fsb4 how many secs to bed the box in epoxy", {"pattern": r"\b90\b"}),
    ("times", "fsb4 add up every step time, whats the total", {"pattern": r"\b375\b|\b6\.25\s*min|\b6\s*min\w*\s*(and\s*)?15"}),
    ("times", "tfb3 slide test takes how long", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "time for op 20 tfb3", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "tfb3 sum of all the op times in mins?", {"pattern": r"\b390\b|\b6\.5\s*min"}),
    # counts
    ("counts", "how many steps in sap9", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "fsb4 no. of ops?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many diff tools on tfb3", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "rsb5 how many different part numbers", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many pop rivets does one sap9 take", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "count of operations on the retrofit skeg box?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "which products use the rivet gun", uses("sap9", "tfb3", absent=("FSB4", "RSB5"))),
    ("products_using", "who uses p14465", uses("sap9", "fsb4", "tfb3", "rsb5")),
    ("products_using", "where else does the foot plate p14464 go besides sap9", uses("tfb3", absent=("FSB4", "RSB5"))),
    ("products_using", "what builds need the gland spanner", uses("fsb4", "rsb5", absent=("SAP9", "TFB3"))),
    ("products_using", "arbor press - which products", uses("sap9", "fsb4", "rsb5", absent=("TFB3",))),
    ("products_using", "any product that takes the epoxy cartridge?", uses("fsb4", "rsb5", absent=("SAP9", "TFB3"))),
    # loose_step
    ("loose_step", "sap9 the bit where the bushing gets pressed into the arm, which step is that",
     {"all": ["Press pivot bushing"]}),
    ("loose_step", "fsb4 the sanding job, what tool", {"all": ["orbital sander"]}),
    ("loose_step", "tfb3 when the liner gets pushed in the tube, whats the part no", {"all": ["p14477"]}),
    ("loose_step", "rsb5 which step is filling the seam w epoxy", {"all": ["Pot the seam"]}),
    ("loose_step", "on fsb4 the check where u pull the cable and watch the blade drop - tool?",
     {"all": ["spring scale"]}),
    ("loose_step", "sap9 which step hooks the rudder cable on", {"all": ["Attach cable clevis"]}),
    # part_ref
    ("part_ref", "whats p14468 for", {"all": ["return spring"]}),
    ("part_ref", "how many of p14466 on tfb3", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p14479 is what?", {"all": ["blade stop"]}),
    ("part_ref", "which fsb4 step uses p14473", {"all": ["Fit cable gland"]}),
    ("part_ref", "how many p14465 does fsb4 need", {"pattern": r"\b4\b|\bfour\b"}),
    # refuse (no part ID in the question)
    ("refuse", "torque spec for the pivot bolt on sap9?", {"refuse": True}),
    ("refuse", "who supplies the skeg blades", {"refuse": True}),
    ("refuse", "how long does a whole rsb5 take", {"refuse": True}),
    ("refuse", "rsb5 how long to press the pivot pin", {"refuse": True}),
    ("refuse", "whats a tfb3 cost us", {"refuse": True}),
    ("refuse", "sap9 step 9?", {"refuse": True}),
    ("refuse", "what does a finished fsb4 weigh", {"refuse": True}),
    ("refuse", "last step on the kayak seat back?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
