"""Write questions.jsonl of the blind368 held-out set (run from this folder).

    python make_questions.py

Every question is written by hand; expectations follow docs/ as `kb show <ID> --json` prints them
(times in seconds as stored; BRL6 400 s, CPI4 350 s, CPC8 315 s in total; RBK2 has no times).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

PRODUCTS = ("BRL6", "CPI4", "RBK2", "CPC8")


def products(*names):
    """Whole-word pattern: every named product appears; the other products must not."""
    look = "".join(rf"(?=.*\b{n}\b)" for n in names)
    return {"pattern": "(?s)^" + look, "none": [p for p in PRODUCTS if p not in names]}


BRL6_PARTS = ["p11480", "p11481", "p11482", "p11483", "p11484", "p11485", "p11486", "p11487"]
CPI4_PARTS = ["p11488", "p11489", "p11490", "p11491", "p11492", "p11493", "p11487", "p11494"]
RBK2_PARTS = ["p11495", "p11483", "p11496", "p11485", "p11497", "p11486", "p11487"]
CPC8_PARTS = ["p11498", "p11492", "p11497", "p11499", "p11494"]

Q = [
    # first_last
    ("first_last", "brl6 whats the 1st op?", {"all": ["Mount latch housing"]}),
    ("first_last", "what do we finish the release latch brl6 with", {"all": ["Latch function test"]}),
    ("first_last", "cpi4 - where does the line start, which op", {"all": ["Load port body"]}),
    ("first_last", "last job on the rack lock before it ships? rbk2", {"all": ["Key lock test"]}),
    ("first_last", "cpc8 kicks off w/ what", {"all": ["Mount cover frame"]}),
    ("first_last", "final step cpc8 cover pls", {"all": ["Apply QR label"]}),
    # product_tools
    ("product_tools", "need the full tool list for brl6, getting the cart ready",
     {"all": ["latch fixture", "bolt guide pliers", "spring hook", "arbor press", "pin punch", "torque driver",
              "latch gauge"]}),
    ("product_tools", "what tools does cpi4 need start to finish",
     {"all": ["port nest", "pin press", "crimp tool", "seal pusher", "torque driver", "hi-pot tester",
              "label printer"]}),
    ("product_tools", "rbk2 tooling? all of it",
     {"all": ["latch fixture", "arbor press", "pin punch", "spring hook", "torque driver", "latch gauge"],
      "none": ["bolt guide pliers"]}),
    ("product_tools", "which tools for the charge port cover cpc8",
     {"all": ["cover nest", "seal pusher", "spring hook", "snap fixture", "cycle tester", "label printer"]}),
    ("product_tools", "do we need a torque driver at all on cpc8?", {"yes": False}),
    # product_parts
    ("product_parts", "parts list for brl6? every part no.", {"ids": BRL6_PARTS}),
    ("product_parts", "what parts go into a cpi4", {"ids": CPI4_PARTS}),
    ("product_parts", "kitting rbk2 - which part numbers do i pull", {"ids": RBK2_PARTS}),
    ("product_parts", "cpc8 bom pls, just the parts", {"ids": CPC8_PARTS}),
    # before_after
    ("before_after", "brl6: what feeds straight into fitting the release lever",
     {"all": ["Fit compression spring", "Press lock cylinder"], "none": ["Screw cover plate", "Latch function test"]}),
    ("before_after", "on brl6 everything that has to be finished b4 the cover plate gets screwed down?",
     {"all": ["Mount latch housing", "Insert latch bolt", "Fit compression spring", "Press lock cylinder",
              "Fit release lever"], "none": ["Latch function test"]}),
    ("before_after", "cpi4 once hi-pot passes whats next", {"all": ["Apply QR label"], "none": ["Mount flange"]}),
    ("before_after", "op 60 on cpi4 - which ops have to be done right before it",
     {"all": ["Crimp wire harness", "Fit sealing gasket"], "none": ["Hi-pot test", "Apply QR label"]}),
    ("before_after", "rbk2 what has to happen before the torsion spring gets hooked in",
     {"all": ["Fit locking hook"], "none": ["Press lock cylinder", "Close cover", "Key lock test"]}),
    ("before_after", "which rbk2 step is waiting on the cylinder press",
     {"all": ["Close cover"], "none": ["Hook torsion spring", "Fit locking hook"]}),
    ("before_after", "cpc8 step straight after the lid seal?",
     {"all": ["Insert hinge spring"], "none": ["Mount lid", "Cycle test"]}),
    # times
    ("times", "how long's the lock cylinder press on brl6", {"pattern": r"\b60\b|\b1(\.0)?\s?min"}),
    ("times", "brl6 total time for one latch?", {"pattern": r"\b400\b|6\.67\s?min|6\s?min\w*\s?(and\s)?40"}),
    ("times", "brl6 step 6 how long", {"pattern": r"\b90\b|1\.5\s?min"}),
    ("times", "cpi4 op 30 cycle time in secs", {"pattern": r"\b45\b"}),
    ("times", "whats the total work content on a cpi4", {"pattern": r"\b350\b|5\.83|5\s?min\w*\s?(and\s)?50"}),
    ("times", "cpc8 lid seal - how many sec?", {"pattern": r"\b40\b"}),
    ("times", "add up cpc8 for me, whole thing how long", {"pattern": r"\b315\b|5\.25\s?min|5\s?min\w*\s?(and\s)?15"}),
    # counts
    ("counts", "how many steps in the brl6 routing", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "cpi4 - number of ops?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many different tools does rbk2 use", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "cpi4 how many distinct tools we talking", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many parts in a cpc8 all up", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "screw count on the brl6 cover plate?", {"pattern": r"\b4\b|\bfour\b"}),
    # products_using
    ("products_using", "torque driver - which products use it", products("BRL6", "CPI4", "RBK2")),
    ("products_using", "spring hook - what products need it", products("BRL6", "RBK2", "CPC8")),
    ("products_using", "which lines need the seal pusher", products("CPI4", "CPC8")),
    ("products_using", "p11487 goes into which products?", products("BRL6", "CPI4", "RBK2")),
    ("products_using", "where's the torsion spring p11497 used", products("RBK2", "CPC8")),
    ("products_using", "arbor press is down, which products are hit", products("BRL6", "RBK2")),
    # loose_step
    ("loose_step", "on brl6 the bit where the bolt gets its spring behind it, what tool", {"all": ["spring hook"]}),
    ("loose_step", "brl6 when we knock the pins in for the lever, how long is that", {"pattern": r"\b50\b"}),
    ("loose_step", "cpi4 squeezing the harness leads onto the pins - which tool", {"all": ["crimp tool"]}),
    ("loose_step", "rbk2 where the hook gets pinned on, what parts do i need", {"ids": ["p11496", "p11485"]}),
    ("loose_step", "cpc8 the step where the lid gets clipped on, tool?", {"all": ["snap fixture"]}),
    ("loose_step", "cpc8 the open/close x20 check - time?", {"pattern": r"\b150\b|2\.5\s?min"}),
    # part_ref
    ("part_ref", "what's p11484 for", {"all": ["release lever"]}),
    ("part_ref", "how many p11489 per cpi4", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p11498 - what is it and which product", {"all": ["cover frame", "CPC8"]}),
    ("part_ref", "qty of p11485 on brl6?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "which step takes p11491", {"all": ["Crimp wire harness"]}),
    # refuse
    ("refuse", "rbk2 total cycle time?", {"refuse": True}),
    ("refuse", "how long does the key test take on the rack lock", {"refuse": True}),
    ("refuse", "what torque for the brl6 cover screws", {"refuse": True}),
    ("refuse", "who supplies the port flange for cpi4", {"refuse": True}),
    ("refuse", "what grease goes on the bolt guide, brl6", {"refuse": True}),
    ("refuse", "hi-pot test voltage on cpi4?", {"refuse": True}),
    ("refuse", "whats the reject rate at the cpc8 cycle test", {"refuse": True}),
    ("refuse", "what colour is the cpc8 lid", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, expect in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": expect}, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
