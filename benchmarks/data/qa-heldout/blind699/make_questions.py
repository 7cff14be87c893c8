"""Write questions.jsonl of the blind699 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(yes, no=()):
    """A pattern that needs every product of `yes` (by ID or kind), and `none` strings for `no`."""
    kinds = {"bta5": "bucket tooth", "lpr2": "lock pin retainer", "cta7": "corner tooth", "fpr6": "flex pin"}
    pat = "(?s)^" + "".join(rf"(?=.*(\b{p}\b|{kinds[p]}))" for p in yes)
    out = {"pattern": pat}
    if no:
        out["none"] = [s for p in no for s in (p.upper(), kinds[p])]
    return out


BTA5_TOOLS = ["welding fixture", "hydraulic press", "MIG welding torch", "rubber mallet", "pin driver",
              "torque wrench", "magnetic yoke"]
LPR2_TOOLS = ["retainer nest", "spring tweezers", "arbor press", "hydraulic press", "snap ring pliers",
              "torque wrench", "stamping punch", "push gauge"]
CTA7_TOOLS = ["welding fixture", "MIG welding torch", "angle grinder", "rubber mallet", "pin driver",
              "torque wrench", "spray gun"]
FPR6_TOOLS = ["holding fixture", "hydraulic press", "washer tongs", "snap ring pliers", "grease brush",
              "compression tester"]

Q = [
    # first_last
    ("first_last", "BTA5 first op?", {"all": ["Clamp adapter nose"]}),
    ("first_last", "lpr2 - what's the very last op before it goes in the bin", {"all": ["Function check"]}),
    ("first_last", "cta7 which op starts the job", {"all": ["Clamp adapter body"]}),
    ("first_last", "Corner adapter CTA7, what do we finish on", {"all": ["Paint adapter"]}),
    ("first_last", "FPR6 final step pls", {"all": ["Compression test"]}),
    ("first_last", "what do we open with on the lock pin retainer", {"all": ["Load retainer housing"]}),
    # product_tools
    ("product_tools", "tools needed for BTA5, full list", {"all": BTA5_TOOLS}),
    ("product_tools", "LPR2 tool list for the stn", {"all": LPR2_TOOLS}),
    ("product_tools", "what tooling do i need laid out to build a cta7", {"all": CTA7_TOOLS}),
    ("product_tools", "fpr6 every tool used across the routing?", {"all": FPR6_TOOLS}),
    ("product_tools", "bucket tooth adapter - which tools does it call for", {"all": BTA5_TOOLS}),
    # product_parts
    ("product_parts", "pn list for BTA5",
     {"ids": ["p17000", "p17001", "p17002", "p17003", "p17004", "p17005"]}),
    ("product_parts", "LPR2 bom, all part numbers",
     {"ids": ["p17006", "p17007", "p17008", "p17009", "p17010", "p17011", "p17012"]}),
    ("product_parts", "which parts go into a cta7?",
     {"ids": ["p17013", "p17014", "p17002", "p17003", "p17015", "p17012"]}),
    ("product_parts", "flex pin retainer parts w/ pn",
     {"ids": ["p17016", "p17017", "p17018", "p17010", "p17019"]}),
    # before_after
    ("before_after", "BTA5: what has to be done before the retainer pin gets driven in",
     {"all": ["Weld cap seam", "Insert rubber lock"], "none": ["Bolt side plates", "Magnetic particle inspection"]}),
    ("before_after", "lpr2 op 50, what comes right after it",
     {"all": ["Fasten cover"], "none": ["Stamp part number", "Function check", "Press bushing", "Fit plunger"]}),
    ("before_after", "bta5 - does the rubber lock insert have to wait for the wear cap press?", {"yes": False}),
    ("before_after", "everything that needs finishing before op 60 on LPR2, not just the one before",
     {"all": ["Load retainer housing", "Insert compression spring", "Fit plunger", "Press bushing",
              "Seat retaining ring"], "none": ["Stamp part number", "Function check"]}),
    ("before_after", "cta7 what op follows grind tacks",
     {"all": ["Insert rubber locks"], "none": ["Tack lip plate", "Clamp adapter body"]}),
    ("before_after", "FPR6 step 4 waits on which steps",
     {"all": ["Press elastomer core", "Fit end washers"], "none": ["Grease pin", "Compression test"]}),
    ("before_after", "BTA5 all ops downstream of pressing the wear cap",
     {"all": ["Weld cap seam", "Drive retainer pin", "Bolt side plates", "Magnetic particle inspection"],
      "none": ["Insert rubber lock", "Clamp adapter nose"]}),
    # times
    ("times", "how long is step 3 on bta5", {"pattern": r"\b180\b|\b3(\.0)? ?min"}),
    ("times", "BTA5 total time, all steps added up", {"pattern": r"\b565\b|\b9 ?min(utes?)?,? (and )?25"}),
    ("times", "lpr2 time for pressing in the bushing?", {"pattern": r"\b45\b"}),
    ("times", "total cycle for LPR2 summed over every op", {"pattern": r"\b245\b"}),
    ("times", "FPR6 how long does the compression test take", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "fpr6 sum of step times?", {"pattern": r"\b390\b|\b6\.5 ?min"}),
    ("times", "Time on LPR2 op 20", {"pattern": r"\b15\b"}),
    # counts
    ("counts", "how many steps bta5", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "no. of ops on the LPR2 sheet", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "cta7 how many different tools", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "FPR6 - count of distinct pn", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "how many different part numbers on a BTA5", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "number of tools for fpr6", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "which products use the hydraulic press", prods(["bta5", "lpr2", "fpr6"], ["cta7"])),
    ("products_using", "torque wrench - what products need it", prods(["bta5", "lpr2", "cta7"], ["fpr6"])),
    ("products_using", "snap ring pliers used on which assemblies?", prods(["lpr2", "fpr6"], ["bta5", "cta7"])),
    ("products_using", "p17003 goes in which products", prods(["bta5", "cta7"], ["lpr2", "fpr6"])),
    ("products_using", "who uses pn p17012", prods(["lpr2", "cta7"], ["bta5", "fpr6"])),
    ("products_using", "retaining ring p17010 shows up on what products", prods(["lpr2", "fpr6"], ["bta5", "cta7"])),
    # loose_step
    ("loose_step", "bta5 the bit where the cap gets welded all round - what tool", {"all": ["MIG welding torch"]}),
    ("loose_step", "LPR2, where the ring gets clipped in over the plunger, what do they use", {"all": ["snap ring pliers"]}),
    ("loose_step", "which step is the grinding on cta7", {"pattern": r"Grind tacks|\b3\b"}),
    ("loose_step", "FPR6 greasing the outside of the pin, how long", {"pattern": r"\b30\b|\b0\.5 ?min|half a min"}),
    ("loose_step", "bta5 crack check at the end, tool?", {"all": ["magnetic yoke"]}),
    ("loose_step", "pn of the rubber bits tapped into the bores on cta7", {"ids": ["p17002"]}),
    # part_ref
    ("part_ref", "what is p17009", {"all": ["bronze bushing"]}),
    ("part_ref", "qty p17012 on lpr2?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "p17018 - what is it", {"all": ["end washer"]}),
    ("part_ref", "BTA5 which op uses p17001", {"all": ["Press wear cap"]}),
    ("part_ref", "how many p17003 per CTA7", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "cta7 how long does a build take", {"refuse": True}),
    ("refuse", "torque spec for the side bolts on bta5?", {"refuse": True}),
    ("refuse", "weld wire diameter for the cap seam, BTA5", {"refuse": True}),
    ("refuse", "which stn is the FPR6 compression test done at", {"refuse": True}),
    ("refuse", "supplier for the fpr6 elastomer core", {"refuse": True}),
    ("refuse", "primer drying time on cta7 before it can be moved", {"refuse": True}),
    ("refuse", "spring rate of the LPR2 compression spring", {"refuse": True}),
    ("refuse", "first op on BTA9?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
