"""Write questions.jsonl of the blind582 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(yes, no):
    """Whole-word product pattern: every ID in yes named, none of no."""
    look = "".join(rf"(?=.*\b{p}\b)" for p in yes) + "".join(rf"(?!.*\b{p}\b)" for p in no)
    return {"pattern": rf"(?is)^{look}"}


Q = [
    # first_last
    ("first_last", "pjp4 pump piston - 1st op?", {"all": ["Clamp piston rod"]}),
    ("first_last", "PSF6 fork, what op kicks the routing off", {"all": ["Load fork weldment"]}),
    ("first_last", "last op on psf6 before it leaves the stn?", {"all": ["Grease and spin check"]}),
    ("first_last", "tsf2 tandem fork starts with which step", {"all": ["Clamp fork yoke"]}),
    ("first_last", "TSF2 final operation", {"all": ["Lubricate pivot"]}),
    ("first_last", "what do we finish the psp3 stacker piston with", {"all": ["Leak test"]}),
    # product_tools
    ("product_tools", "full tool list for pjp4 pls",
     {"all": ["soft-jaw vise", "seal pick", "spring compressor", "circlip pliers", "test bore gauge"]}),
    ("product_tools", "psf6 - every tool/fixture needed across all ops",
     {"all": ["fork fixture", "arbor press", "rubber mallet", "circlip pliers", "torque wrench", "grease gun"]}),
    ("product_tools", "Tooling for TSF2 build?",
     {"all": ["fork fixture", "arbor press", "alignment drift", "torque wrench", "grease gun"],
      "none": ["rubber mallet", "circlip pliers"]}),
    ("product_tools", "what tools do i need to kit up for psp3",
     {"all": ["soft-jaw vise", "seal pick", "chamfer gauge", "circlip pliers", "leak test rig"],
      "none": ["spring compressor", "test bore gauge"]}),
    ("product_tools", "tools used on the pallet jack pump piston (not the stacker one)",
     {"all": ["soft-jaw vise", "seal pick", "spring compressor", "circlip pliers", "test bore gauge"],
      "none": ["chamfer gauge", "leak test rig"]}),
    # product_parts
    ("product_parts", "parts list pjp4, pn's only is fine",
     {"ids": ["p15040", "p15041", "p15042", "p15043", "p15044", "p15045"]}),
    ("product_parts", "PSF6 bom - all part numbers used",
     {"ids": ["p15045", "p15046", "p15047", "p15048", "p15049", "p15050", "p15051", "p15052"]}),
    ("product_parts", "which pns go into the tandem steering fork tsf2",
     {"ids": ["p15050", "p15052", "p15053", "p15054", "p15055", "p15056", "p15057"]}),
    ("product_parts", "psp3 parts w/ qty", {"ids": ["p15041", "p15045", "p15058", "p15059"]}),
    # before_after
    ("before_after", "pjp4: what has to be finished right before seat retaining washer",
     {"all": ["Fit wiper ring", "Slide on return spring"], "none": ["Install circlip", "Stroke test"]}),
    ("before_after", "pjp4 - everything that must be done before the return spring can go on",
     {"all": ["Clamp piston rod", "Fit U-cup seal"], "none": ["Fit wiper ring", "Seat retaining washer"]}),
    ("before_after", "psf6 what op follows op 20 directly",
     {"all": ["Insert king pin"], "none": ["Install wheel axle", "Mount steer wheel"]}),
    ("before_after", "PSF6 all ops upstream of fit axle circlips (op 50)?",
     {"all": ["Load fork weldment", "Install wheel axle", "Mount steer wheel"],
      "none": ["Press king pin bushing", "Insert king pin", "Screw in grease nipple"]}),
    ("before_after", "tsf2 axle bolts torqued - next op?",
     {"all": ["Screw in grease nipple"], "none": ["Fit roller wheels", "Mount rocker arm"]}),
    ("before_after", "psp3 does the chamfer check have to wait for the u-cup seals to be fitted?", {"yes": False}),
    ("before_after", "on psp3 which ops feed straight into the circlip step",
     {"all": ["Check entry chamfer", "Fit backup rings"], "none": ["Leak test"]}),
    # times
    ("times", "pjp4 total assy time?", {"pattern": r"\b305\b"}),
    ("times", "time for step 4 on pjp4", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "PSF6 op 40 std time", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "psf6 whole routing, how long start to finish (sum of ops)", {"pattern": r"\b345\b|\b5\.75 ?min"}),
    ("times", "psf6 how long to push the king pin itself in (not the bushing)", {"pattern": r"\b30\b|\b0\.5 ?min"}),
    ("times", "tsf2 fitting the roller wheels takes how long", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "TSF2 total build time in sec", {"pattern": r"\b365\b"}),
    # counts
    ("counts", "how many ops on pjp4", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "no. of steps psf6 routing", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "psp3 - how many different part numbers", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "count of distinct tools for tsf2", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "how many diff tools does psf6 use", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "pjp4 total number of parts", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "which products need circlip pliers", prods(["pjp4", "psf6", "psp3"], ["tsf2"])),
    ("products_using", "p15045 used on what products?", prods(["pjp4", "psf6", "psp3"], ["tsf2"])),
    ("products_using", "seal pick - which builds use it", prods(["pjp4", "psp3"], ["psf6", "tsf2"])),
    ("products_using", "where is pn p15052 used", prods(["psf6", "tsf2"], ["pjp4", "psp3"])),
    ("products_using", "fork fixture is used for which products", prods(["psf6", "tsf2"], ["pjp4", "psp3"])),
    ("products_using", "what products take the u-cup seal p15041", prods(["pjp4", "psp3"], ["psf6", "tsf2"])),
    # loose_step
    ("loose_step", "pjp4 which op is the one where the seal gets worked into the groove",
     {"all": ["Fit U-cup seal"]}),
    ("loose_step", "pjp4 pn of the washer that sits on top of the spring", {"ids": ["p15044"]}),
    ("loose_step", "psf6 - tool for knocking the axle thru the fork legs?",
     {"all": ["rubber mallet"], "none": ["arbor press"]}),
    ("loose_step", "PSF6 the op where the wheel gets put on the axle, what parts go in", {"ids": ["p15049", "p15050"]}),
    ("loose_step", "tsf2 what do we use to get the rocker pinned in between the yoke eyes",
     {"all": ["alignment drift"]}),
    ("loose_step", "psp3 the burr check at the piston nose, what's that op called", {"all": ["Check entry chamfer"]}),
    # part_ref
    ("part_ref", "what is p15047 for", {"all": ["king pin bushing"]}),
    ("part_ref", "qty of p15050 on tsf2?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "p15059 - what part is that and where does it go in", {"all": ["backup ring"]}),
    ("part_ref", "how many p15045 per psf6", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "pn p15057 belongs to which product / op", {"all": ["TSF2", "axle bolt"]}),
    # refuse
    ("refuse", "psp3 leak test - how long does it take", {"refuse": True}),
    ("refuse", "torque value for the tsf2 axle bolts in Nm?", {"refuse": True}),
    ("refuse", "what oil grade goes in the pjp4 test bore", {"refuse": True}),
    ("refuse", "psf6 steer wheel supplier?", {"refuse": True}),
    ("refuse", "leak test pressure for psp3, bar", {"refuse": True}),
    ("refuse", "which stn runs op 5 of pjp4", {"refuse": True}),
    ("refuse", "PSF7 first op?", {"refuse": True}),
    ("refuse", "psp3 total cycle time", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, expect in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": expect}) + "\n")
    print(len(Q), "questions")


if __name__ == "__main__":
    main()
