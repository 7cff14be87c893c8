"""Write questions.jsonl of the blind475 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Products: KNS4 (Markdown), KDB9 (docx, no times),
TRE6 (xlsx, op codes 10-80), TRA2 (numbered text, document order).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*yes, no=()):
    """Whole-word pattern that needs every product in `yes`; `none` for those in `no`."""
    pat = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in yes)
    e = {"pattern": pat}
    if no:
        e["none"] = list(no)
    return e


Q = [
    # first_last (6)
    ("first_last", "kns4 - what op do we start on?", {"all": ["Load knuckle forging"]}),
    ("first_last", "last thing done on a KDB9 before it leaves the bench?", {"all": ["Grease kingpin"]}),
    ("first_last", "tre6 routing - what op kicks it off", {"all": ["Load housing"]}),
    ("first_last", "what finishes off a TRE6", {"all": ["Fit castle nut"]}),
    ("first_last", "new guy on TRA2, what does he do first", {"all": ["Clamp adjusting sleeve"]}),
    ("first_last", "final op tra2?", {"all": ["Tighten sleeve clamp"]}),
    # product_tools (5)
    ("product_tools", "tools I need staged for KNS4, all of em",
     {"all": ["knuckle fixture", "arbor press", "hand reamer", "socket wrench", "torque wrench", "rubber mallet"]}),
    ("product_tools", "kdb9 tool list pls",
     {"all": ["knuckle fixture", "arbor press", "torque wrench", "brass drift", "socket wrench", "grease gun"]}),
    ("product_tools", "what tooling does the TRE6 line use",
     {"all": ["rod end fixture", "ball joint press", "socket wrench", "snap ring pliers", "grease gun",
              "boot installer", "torque wrench"]}),
    ("product_tools", "which tools for building tra2s?",
     {"all": ["bench vise", "open-end wrench", "length gauge", "grease gun", "boot installer",
              "needle-nose pliers", "torque wrench"]}),
    ("product_tools", "does tra2 need a socket wrench anywhere?", {"yes": False}),
    # product_parts (4)
    ("product_parts", "full parts list for KNS4",
     {"ids": ["p13260", "p13261", "p13262", "p13264", "p13265", "p13266", "p13267", "p13270"]}),
    ("product_parts", "what parts go into a kdb9", {"ids": ["p13261", "p13262", "p13268", "p13269", "p13270", "p13271"]}),
    ("product_parts", "TRE6 - which part numbers do I need on the line?",
     {"ids": ["p13262", "p13263", "p13264", "p13272", "p13273", "p13274", "p13275", "p13276"]}),
    ("product_parts", "parts for tra2?", {"ids": ["p13263", "p13264", "p13273", "p13275", "p13277", "p13278", "p13279"]}),
    # before_after (7)
    ("before_after", "on KNS4 what has to be finished right before the kingpin goes in",
     {"all": ["Ream bushings", "Install grease fitting"], "none": ["Torque spindle nut", "Fit dust cap"]}),
    ("before_after", "kns4: what needs doing before they press the wheel spindle?",
     {"all": ["Load knuckle forging"], "none": ["Press kingpin bushings", "Ream bushings", "Fit dust cap"]}),
    ("before_after", "everything that has to be done on kns4 before the spindle nut gets torqued",
     {"all": ["Load knuckle forging", "Press kingpin bushings", "Ream bushings", "Press wheel spindle",
              "Install grease fitting", "Insert kingpin"], "none": ["Fit dust cap"]}),
    ("before_after", "kdb9 after the steering arm's bolted on, what's next",
     {"all": ["Fit caliper bolts"], "none": ["Fit kingpin", "Press kingpin bushings"]}),
    ("before_after", "TRE6 op 40 done, what op follows it?",
     {"all": ["Fit retaining ring"], "none": ["Press ball seat", "Insert ball stud"]}),
    ("before_after", "ok to grease a tre6 before the retaining ring is in?", {"yes": False}),
    ("before_after", "tra2 - once the joint's greased what comes next",
     {"all": ["Fit dust boot"], "none": ["Clamp adjusting sleeve", "Thread on jam nuts", "Screw in rod end"]}),
    # times (7)
    ("times", "kns4 step 3 how long", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "total build time on one KNS4?", {"pattern": r"\b430\b"}),
    ("times", "how long to press the bushings in on the kns4", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "TRE6 op 70 time?", {"pattern": r"\b28\b"}),
    ("times", "whats the tre6 add up to, time wise", {"pattern": r"\b243\b"}),
    ("times", "on tra2 how many secs is pinning the castle nut", {"pattern": r"\b35\b"}),
    ("times", "TRA2 full cycle, all steps added", {"pattern": r"\b300\b|\b5(\.0)? ?min"}),
    # counts (6)
    ("counts", "how many steps is kns4", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "# of different tools on KDB9?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "tre6 how many part numbers total", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "number of ops in the tra2 process?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many caliper bolts per kdb9", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "count of distinct tools for TRE6", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using (6)
    ("products_using", "which products use the torque wrench", prods("KNS4", "KDB9", "TRE6", "TRA2")),
    ("products_using", "grease gun - what products is it on?", prods("KDB9", "TRE6", "TRA2", no=("KNS4",))),
    ("products_using", "who needs the arbor press, which products", prods("KNS4", "KDB9", no=("TRE6", "TRA2"))),
    ("products_using", "p13262 is in which products", prods("KNS4", "KDB9", "TRE6", no=("TRA2",))),
    ("products_using", "what builds take cotter pin p13264?", prods("KNS4", "TRE6", "TRA2", no=("KDB9",))),
    ("products_using", "castle nuts, which products use them", prods("TRE6", "TRA2", no=("KNS4", "KDB9"))),
    # loose_step (6)
    ("loose_step", "kns4 the bit where the spindle gets pressed into the knuckle, which step",
     {"pattern": r"Press wheel spindle|\bstep 4\b"}),
    ("loose_step", "on kns4 where they tap the cap on over the nut - what step is that",
     {"pattern": r"Fit dust cap|\bstep 8\b"}),
    ("loose_step", "kdb9: step where the pin gets driven thru the bushings?",
     {"pattern": r"Fit kingpin|\bstep 4\b"}),
    ("loose_step", "tre6 the snap ring step, which op is it", {"pattern": r"Fit retaining ring|\bop 50\b"}),
    ("loose_step", "TRE6 which op pushes the seat bearing into the socket", {"pattern": r"Press ball seat|\bop 20\b"}),
    ("loose_step", "tra2 where do they set the length", {"pattern": r"Screw in rod end|\bstep 3\b"}),
    # part_ref (5)
    ("part_ref", "what's p13276 for", {"all": ["retaining ring"]}),
    ("part_ref", "how many p13278 go on a tra2", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p13269 - which step uses it?", {"all": ["Fit caliper bolts"]}),
    ("part_ref", "what is p13265", {"all": ["wheel spindle"]}),
    ("part_ref", "qty of p13261 in one kns4?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse (8)
    ("refuse", "how long does fitting the kingpin take on kdb9", {"refuse": True}),
    ("refuse", "kdb9 total cycle time?", {"refuse": True}),
    ("refuse", "what torque on the kns4 spindle nut, ft-lb?", {"refuse": True}),
    ("refuse", "which grease do we use in the tre6 socket", {"refuse": True}),
    ("refuse", "first op on the TRE9?", {"refuse": True}),
    ("refuse", "who supplies the ball studs", {"refuse": True}),
    ("refuse", "tra2 set length in mm?", {"refuse": True}),
    ("refuse", "how many KNS4 do we build per shift", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
