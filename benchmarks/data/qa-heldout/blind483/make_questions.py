"""Write questions.jsonl of the blind483 held-out set (run from this folder).

Every expectation follows the committed documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Products: SCY4 two-bolt saddle clamp, SPH8 setback seatpost head,
ISH3 inline seatpost head (no times), SBC5 single-bolt saddle clamp (document order).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(yes, no=()):
    """Whole-word product IDs: every one of `yes` named, none of `no`."""
    pat = "(?s)^" + "".join(rf"(?=.*\b{p}\b)" for p in yes)
    return {"pattern": pat, "none": list(no)}


Q = [
    # first_last
    ("first_last", "what's the first thing I do on an SCY4?", {"all": ["Fix head casting"], "none": ["Slip test"]}),
    ("first_last", "SPH8 - which op is the last one?", {"all": ["Final inspection"], "none": ["Load head forging"]}),
    ("first_last", "how does the ISH3 build start", {"all": ["Clamp head body"], "none": ["Visual check"]}),
    ("first_last", "Where do I begin with SBC5?", {"all": ["Load clamp body"], "none": ["Slip test"]}),
    ("first_last", "what do we finish the two-bolt saddle clamp with", {"all": ["Slip test"], "none": ["Fix head casting"]}),
    ("first_last", "on ISH3 what's the very last job before it leaves the bench?", {"all": ["Visual check"], "none": ["Clamp head body"]}),
    # product_tools
    ("product_tools", "which tools do I need to build SCY4?",
     {"all": ["head fixture", "arbor press", "grease brush", "alignment pin", "rail gauge", "torque wrench", "slip test rig"]}),
    ("product_tools", "tools for the setback seatpost head?",
     {"all": ["head nest", "arbor press", "pin pusher", "hex key", "plate jig", "torque wrench", "laser marker", "tilt gauge"]}),
    ("product_tools", "What do I have to have at my bench for ISH3, tool-wise?",
     {"all": ["post vise", "arbor press", "grease brush", "rail gauge", "torque driver", "cap pusher", "inspection loupe"],
      "none": ["torque wrench"]}),
    ("product_tools", "list the tools on the SBC5 clamp",
     {"all": ["clamp fixture", "grease brush", "rail gauge", "torque wrench", "paint marker", "slip test rig"]}),
    ("product_tools", "which tool gets used twice on ISH3?", {"all": ["rail gauge"], "none": ["post vise", "cap pusher"]}),
    # product_parts
    ("product_parts", "what parts go into SCY4?", {"ids": ["p13400", "p13401", "p13402", "p13403", "p13404", "p13405"]}),
    ("product_parts", "give me all the part numbers for SPH8",
     {"ids": ["p13402", "p13406", "p13407", "p13408", "p13409", "p13410", "p13411"]}),
    ("product_parts", "parts list for the inline seatpost head please",
     {"ids": ["p13401", "p13403", "p13412", "p13413", "p13414", "p13415", "p13416"]}),
    ("product_parts", "What parts do I pick for an SBC5?", {"ids": ["p13403", "p13417", "p13418", "p13419"]}),
    # before_after
    ("before_after", "on SCY4, which steps lead straight into tightening the bolts?",
     {"all": ["Press barrel nuts", "Grease clamp bolts", "Fit upper cradle"],
      "none": ["Slip test", "Fix head casting", "Set lower cradle"]}),
    ("before_after", "SPH8: everything that has to be finished before the clamp plates go on?",
     {"all": ["Load head forging", "Press pivot bushings", "Insert tilt pin", "Fit micro-adjust screw"],
      "none": ["Torque clamp bolts", "Laser mark", "Final inspection"]}),
    ("before_after", "Does the micro-adjust screw have to go in before the tilt pin on SPH8?", {"yes": False}),
    ("before_after", "what comes after the bolt caps on ISH3?", {"all": ["Visual check"], "none": ["Clamp head body", "Grease yoke seat"]}),
    ("before_after", "ISH3 - what do I do just before I put the yoke in?",
     {"all": ["Grease yoke seat"], "none": ["Press barrel nuts", "Fit rail cradles"]}),
    ("before_after", "once the cradle halves are in on SBC5, what's next?",
     {"all": ["Fit clamp bolt"], "none": ["Slip test", "Load clamp body"]}),
    ("before_after", "is the lower cradle needed before the bolts get torqued on SCY4?", {"yes": True}),
    # times
    ("times", "how long is step 5 on SCY4?", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "total build time for one SCY4?", {"pattern": r"\b390\b|\b6\.5 ?min"}),
    ("times", "How long does op 60 take on the SPH8?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "time for putting the micro adjust screw in, SPH8", {"pattern": r"\b60(\.0)? ?s|\b60 sec|\b1(\.0)? ?min"}),
    ("times", "whole SPH8 head, how long all together?", {"pattern": r"\b465\b|\b7\.75 ?min"}),
    ("times", "SBC5 - how many seconds to paint the witness line?", {"pattern": r"\b10\b"}),
    ("times", "How long does it take to put an SBC5 together?", {"pattern": r"\b235\b|3 ?min(utes)? 55"}),
    # counts
    ("counts", "how many steps has the SBC5?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "number of steps in ISH3?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many tools does SCY4 need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many different tools are used on ISH3", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many different part numbers are on SPH8?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many steps for the two-bolt saddle clamp", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "which products need the arbor press?", products(["SCY4", "SPH8", "ISH3"], ["SBC5"])),
    ("products_using", "where do we use a torque wrench?", products(["SCY4", "SPH8", "SBC5"], ["ISH3"])),
    ("products_using", "Which clamps go on the slip test rig?", products(["SCY4", "SBC5"], ["SPH8", "ISH3"])),
    ("products_using", "what products is the rail gauge used for", products(["SCY4", "ISH3", "SBC5"], ["SPH8"])),
    ("products_using", "which products take the M5 clamp bolts p13402?", products(["SCY4", "SPH8"], ["ISH3", "SBC5"])),
    ("products_using", "the assembly grease p13403 - what products is it in?", products(["SCY4", "ISH3", "SBC5"], ["SPH8"])),
    # loose_step
    ("loose_step", "on SPH8, which step is the one where the lot code gets lasered on?", {"all": ["Laser mark"]}),
    ("loose_step", "ISH3: what tool for pushing the rubber caps onto the bolts?", {"all": ["cap pusher"]}),
    ("loose_step", "SCY4, the bit where the nuts get pressed into the head - which part number is that?", {"all": ["p13401"]}),
    ("loose_step", "what step number is drawing the line over the bolt head on SBC5?", {"pattern": r"\b5\b|\bfifth\b"}),
    ("loose_step", "SPH8 - what do I use to screw in the fine adjust screw?", {"all": ["hex key"]}),
    ("loose_step", "on ISH3 where do I grease the spot the yoke sits in?", {"all": ["Grease yoke seat"]}),
    # part_ref
    ("part_ref", "what is p13408 for?", {"all": ["tilt pin"]}),
    ("part_ref", "how many p13415 go into one ISH3?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "what's p13419?", {"all": ["M6"]}),
    ("part_ref", "How many of part p13401 does an SCY4 need?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "which step is p13411 used in?", {"all": ["Mount clamp plates"]}),
    # refuse
    ("refuse", "how long does it take to build an ISH3?", {"refuse": True}),
    ("refuse", "what torque do the titanium bolts on ISH3 get?", {"refuse": True}),
    ("refuse", "what colour paint marker do we use on SBC5?", {"refuse": True}),
    ("refuse", "who supplies the head forging for SPH8?", {"refuse": True}),
    ("refuse", "how many SPH8 heads do we make per shift?", {"refuse": True}),
    ("refuse", "how heavy is a finished SCY4 clamp?", {"refuse": True}),
    ("refuse", "what power is the laser set to for marking SPH8?", {"refuse": True}),
    ("refuse", "what rail diameter does the single-bolt saddle clamp take?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
