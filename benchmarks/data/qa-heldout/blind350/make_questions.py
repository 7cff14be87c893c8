"""Write questions.jsonl of the blind350 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids):
    """Whole-word pattern: every product named, in any order, across lines."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


ALL = ["SCT5", "TCT4", "RCD6", "CDS9"]


def using(*ids):
    return {"pattern": prods(*ids), "none": [p for p in ALL if p not in ids]}


Q = [
    # first_last
    ("first_last", "whats the 1st op on sct5?", {"all": ["Clamp housing"]}),
    ("first_last", "tct4 - what do we finish off with", {"all": ["Click test"]}),
    ("first_last", "last thing done on the rcd6 drum b4 it ships?", {"all": ["Check runout"]}),
    ("first_last", "cds9 starts w/ what", {"all": ["Clamp drum hub"]}),
    ("first_last", "final op for SCT5 pls", {"all": ["Tension check"]}),
    ("first_last", "how do we kick off a tct4", {"all": ["Seat knob housing"]}),
    # product_tools
    ("product_tools", "tools needed for cds9?",
     {"all": ["hub fixture", "bearing press", "assembly pliers", "torque driver", "runout gauge"]}),
    ("product_tools", "which tools do i need on the tct4 bench",
     {"all": ["assembly nest", "arbor press", "spring hook", "circlip pliers", "pin press", "tension test rig"]}),
    ("product_tools", "sct5 full tool list",
     {"all": ["holding fixture", "hex driver", "nut runner", "gear tweezers", "circlip pliers", "torque driver",
              "tension test rig"]}),
    ("product_tools", "what tooling has to be at the rcd6 cell",
     {"all": ["drum fixture", "bearing press", "washer tweezers", "grease gun", "sprocket mandrel",
              "circlip pliers", "balancing machine", "runout gauge"]}),
    ("product_tools", "tct4 step 6 uses which tool?", {"all": ["pin press"]}),
    # product_parts
    ("product_parts", "all parts for sct5 w/ part nos",
     {"ids": ["p11180", "p11181", "p11182", "p11183", "p11184", "p11185", "p11186"]}),
    ("product_parts", "parts list tct4?",
     {"ids": ["p11185", "p11187", "p11188", "p11189", "p11190", "p11191"]}),
    ("product_parts", "rcd6 bom pls", {"ids": ["p11185", "p11192", "p11193", "p11194", "p11195"]}),
    ("product_parts", "what goes into a cds9, part numbers",
     {"ids": ["p11186", "p11193", "p11196", "p11197", "p11198", "p11199"]}),
    # before_after
    ("before_after", "sct5: what has to be done before the cover plate goes on?",
     {"all": ["Fit tensioner nut", "Install circlip"], "none": ["Tension check"]}),
    ("before_after", "whats right after insert adjuster gear on sct5",
     {"all": ["Install circlip"], "none": ["Thread adjusting screw", "Fit tensioner nut"]}),
    ("before_after", "sct5 does the nut have to be on before the gear goes in the pocket?", {"yes": False}),
    ("before_after", "rcd6 - what needs finishing b4 we can balance the drum",
     {"all": ["Grease bearing", "Install circlip"], "none": ["Check runout"]}),
    ("before_after", "rcd6 after op 50 whats next", {"all": ["Install circlip"], "none": ["Fit thrust washers"]}),
    ("before_after", "cds9 what all depends on the needle bearing going in, incl later stuff",
     {"all": ["Fit pump drive worm", "Fasten lock washer", "Check runout"],
      "none": ["Press spur sprocket", "Clamp drum hub"]}),
    ("before_after", "tct4 which step comes just before the circlip one",
     {"all": ["Mount tensioning wheel"], "none": ["Press in tensioner pins", "Click test"]}),
    # times
    ("times", "time for the cover plate screwing on sct5?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "sct5 total time start to finish", {"pattern": r"\b390\b|\b6\.5\s*min"}),
    ("times", "rcd6 op 70 how long", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "how many secs to grease the bearing on rcd6", {"pattern": r"\b25\b"}),
    ("times", "total work content rcd6?", {"pattern": r"\b290\b"}),
    ("times", "cds9 step 4 time", {"pattern": r"\b30\b|\b0\.5\s*min"}),
    ("times", "how many mins does a whole cds9 take", {"pattern": r"\b420\b|\b7(\.0)?\s*min"}),
    # counts
    ("counts", "how many steps sct5", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "# of ops on rcd6?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many different part numbers on cds9", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "tct4 - how many diff tools", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "steps in tct4 total?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many thrust washers go in an rcd6", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "which products use the torque driver", using("SCT5", "CDS9")),
    ("products_using", "who needs circlip pliers, which builds", using("SCT5", "TCT4", "RCD6")),
    ("products_using", "what products take p11193", using("RCD6", "CDS9")),
    ("products_using", "wheres p11185 used", using("SCT5", "TCT4", "RCD6")),
    ("products_using", "tension test rig - what products go on it", using("SCT5", "TCT4")),
    ("products_using", "which of our products use the m5 screws", using("SCT5", "CDS9")),
    # loose_step
    ("loose_step", "sct5 the bit where the nut gets run down the screw - what tool", {"all": ["nut runner"]}),
    ("loose_step", "rcd6 the step where they spin it and take material off the heavy side, whats that op called", {"all": ["Balance drum"]}),
    ("loose_step", "tct4 the step where the spring gets hooked in, which step no?", {"pattern": r"\b3\b"}),
    ("loose_step", "cds9 how long is the bit where the oil pump worm goes in", {"pattern": r"\b30\b|\b0\.5\s*min"}),
    ("loose_step", "on tct4 when the wheel gets pressed onto the splines, what part no is that", {"ids": ["p11188"]}),
    ("loose_step", "sct5 that rig test at the very end, how long", {"pattern": r"\b120\b|\b2\s*min"}),
    # part_ref
    ("part_ref", "whats p11190 for", {"all": ["detent spring"]}),
    ("part_ref", "how many p11186 on a cds9", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "p11195 - which step uses it", {"all": ["Fit thrust washers"]}),
    ("part_ref", "what is p11198", {"all": ["pump drive worm"]}),
    ("part_ref", "sct5 which step does p11184 go in at", {"all": ["Screw cover plate"]}),
    # refuse
    ("refuse", "how long is the click test on tct4?", {"refuse": True}),
    ("refuse", "what torque for the cover plate screws on sct5", {"refuse": True}),
    ("refuse", "what grease do we use on the rcd6 bearing, which spec", {"refuse": True}),
    ("refuse", "who supplies the rim sprocket", {"refuse": True}),
    ("refuse", "max runout allowed on cds9?", {"refuse": True}),
    ("refuse", "how many sct5 do we need to make per shift", {"refuse": True}),
    ("refuse", "how many steps in the ECD2 drum", {"refuse": True}),
    ("refuse", "whats a needle bearing cost us", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
