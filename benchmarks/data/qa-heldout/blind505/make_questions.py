"""Write questions.jsonl of the blind505 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID> --json` reads them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*present: str, absent: tuple[str, ...] = ()) -> dict:
    """Whole-word product IDs that must all appear (any order, across lines), and IDs that must not."""
    pat = "(?s)" + "".join(rf"(?=.*\b{p.lower()}\b)" for p in present)
    out: dict = {"pattern": pat}
    if absent:
        out["none"] = list(absent)
    return out


Q = [
    # first_last
    ("first_last", "first op on vgw2?", {"all": ["Press bearings"]}),
    ("first_last", "UGW6 - what do we kick off with", {"all": ["Deburr groove"]}),
    ("first_last", "ugw6 last op before it leaves the stn", {"all": ["Spin test"]}),
    ("first_last", "tgr9 starting operation", {"all": ["Clamp guide bracket"]}),
    ("first_last", "what's the final check on TGR9", {"all": ["Check roller gap"]}),
    ("first_last", "Cgb4 which op closes out the routing", {"all": ["Roll test"]}),
    # product_tools
    ("product_tools", "tools reqd for vgw2",
     {"all": ["bearing press", "spacer mandrel", "axle guide pin", "bracket jig", "torque wrench", "spin test rig"]}),
    ("product_tools", "ugw6 full tool list pls",
     {"all": ["deburring tool", "bearing press", "axle guide pin", "bracket jig", "torque wrench", "nipple socket",
              "grease gun", "spin test rig"]}),
    ("product_tools", "what tooling has to be at the bench for TGR9",
     {"all": ["bracket jig", "bearing press", "pin punch", "circlip pliers", "torque wrench", "feeler gauge"]}),
    ("product_tools", "CGB4 tools?",
     {"all": ["carriage fixture", "bearing press", "nipple socket", "torque wrench", "grease gun", "test rail"]}),
    ("product_tools", "any grease gun needed on vgw2 at all", {"yes": False}),
    # product_parts
    ("product_parts", "all pns on VGW2",
     {"ids": ["p13760", "p13761", "p13762", "p13763", "p13764", "p13765", "p13766", "p13767"]}),
    ("product_parts", "ugw6 parts list w/ qty",
     {"ids": ["p13768", "p13761", "p13763", "p13769", "p13767", "p13766", "p13770"]}),
    ("product_parts", "bom for tgr9 track guide",
     {"ids": ["p13771", "p13772", "p13773", "p13774", "p13775", "p13776", "p13777"]}),
    ("product_parts", "which part numbers go into a cgb4 carriage",
     {"ids": ["p13778", "p13779", "p13761", "p13770", "p13763", "p13766"]}),
    # before_after
    ("before_after", "vgw2: op directly after insert axle bolt?",
     {"all": ["Mount bracket plates"], "none": ["Tighten lock nut", "Spin test"]}),
    ("before_after", "VGW2 step 4 - what has to be finished right before it",
     {"all": ["Insert spacer tube", "Press dust seals"], "none": ["Mount bracket plates", "Tighten lock nut"]}),
    ("before_after", "vgw2 does the spacer tube have to wait for the dust seals", {"yes": False}),
    ("before_after", "tgr9 mount rollers prereqs",
     {"all": ["Press roller bushings", "Drive in roller pins"], "none": ["Fit circlips", "Bolt adjusting plate"]}),
    ("before_after", "TGR9 everything that must be done before circlips go on, all the way back",
     {"all": ["Clamp guide bracket", "Press roller bushings", "Drive in roller pins", "Mount rollers"],
      "none": ["Bolt adjusting plate", "Check roller gap"]}),
    ("before_after", "cgb4 press roller bearings done, next op?",
     {"all": ["Bolt roller axles"], "none": ["Grease rollers", "Roll test", "Clamp carriage housing"]}),
    ("before_after", "on ugw6 what op comes just ahead of fitting the grease nipple",
     {"all": ["Tighten lock nut"], "none": ["Grease bearings", "Spin test"]}),
    ("before_after", "CGB4 - list every op downstream of fit grease nipple",
     {"all": ["Bolt roller axles", "Grease rollers", "Roll test"],
      "none": ["Press roller bearings", "Clamp carriage housing"]}),
    # times
    ("times", "vgw2 step 5 time", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "how long is the seal pressing on VGW2", {"pattern": r"\b35\b"}),
    ("times", "total time for one vgw2 wheel", {"pattern": r"\b320\b"}),
    ("times", "Ugw6 total cycle, all ops", {"pattern": r"\b260\b"}),
    ("times", "ugw6 greasing the bearings - secs?", {"pattern": r"\b25\b"}),
    ("times", "cgb4 op 4 duration", {"pattern": r"\b150\b|2\.5 ?min"}),
    ("times", "CGB4 work content total", {"pattern": r"\b510\b|8\.5 ?min"}),
    # counts
    ("counts", "how many ops on ugw6", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "no. of steps cgb4", {"pattern": r"\b(6|six)\b"}),
    ("counts", "TGR9 step count?", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "tgr9 - how many different tools", {"pattern": r"\b(6|six)\b"}),
    ("counts", "count of distinct pns on vgw2", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "UGW6 number of tools total", {"pattern": r"\b(8|eight)\b"}),
    # products_using
    ("products_using", "which products need the bearing press", prods("vgw2", "ugw6", "tgr9", "cgb4")),
    ("products_using", "spin test rig - used on what", prods("vgw2", "ugw6", absent=("TGR9", "CGB4"))),
    ("products_using", "p13770 goes in which assemblies", prods("ugw6", "cgb4", absent=("VGW2", "TGR9"))),
    ("products_using", "what uses pn p13767", prods("vgw2", "ugw6", absent=("TGR9", "CGB4"))),
    ("products_using", "bracket jig is needed for which products", prods("vgw2", "ugw6", "tgr9", absent=("CGB4",))),
    ("products_using", "Products built w/ p13763?", prods("vgw2", "ugw6", "cgb4", absent=("TGR9",))),
    # loose_step
    ("loose_step", "vgw2 which op is the one where the dust caps get pushed over the bearings",
     {"all": ["Press dust seals"]}),
    ("loose_step", "ugw6 - screwing the grease fitting into the bolt head, what tool", {"all": ["nipple socket"]}),
    ("loose_step", "TGR9 op where the retaining rings get snapped on the pins?", {"all": ["Fit circlips"]}),
    ("loose_step", "cgb4 the bit where it gets run down a length of rail - how long",
     {"pattern": r"\b120\b|\b2 ?min"}),
    ("loose_step", "Vgw2 wobble/noise check uses which tool", {"all": ["spin test rig"]}),
    ("loose_step", "tgr9 the op where bushes get pressed into the nylon wheels - pns used in it",
     {"ids": ["p13772", "p13773"]}),
    # part_ref
    ("part_ref", "what is p13774 for", {"all": ["roller pin"]}),
    ("part_ref", "qty p13779 per cgb4", {"pattern": r"\b(4|four)\b"}),
    ("part_ref", "p13764 - what is it", {"all": ["dust seal"]}),
    ("part_ref", "UGW6 how many of p13767", {"pattern": r"\b(2|two)\b"}),
    ("part_ref", "which op fits p13776", {"all": ["Bolt adjusting plate"]}),
    # refuse
    ("refuse", "tgr9 total std time?", {"refuse": True}),
    ("refuse", "torque spec for the lock nut on vgw2, Nm", {"refuse": True}),
    ("refuse", "what grease grade goes in the ugw6 bearings", {"refuse": True}),
    ("refuse", "supplier for the cgb4 polyamide rollers", {"refuse": True}),
    ("refuse", "how long does the circlip op take on TGR9", {"refuse": True}),
    ("refuse", "cgb4 max gate weight it's rated for", {"refuse": True}),
    ("refuse", "unit cost ugw6", {"refuse": True}),
    ("refuse", "tgr9 roller gap tolerance in mm?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
