"""Write questions.jsonl of the blind471 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
import re
from collections import Counter
from pathlib import Path

HERE = Path(__file__).resolve().parent


def W(*ids):
    """Pattern: every product ID as a whole word, in any order, over lines."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


CBR8_PARTS = ["p13200", "p13201", "p13203", "p13204", "p13205", "p13206"]
BBR4_PARTS = ["p13207", "p13208", "p13203", "p13209", "p13211", "p13204"]
HCS5_PARTS = ["p13212", "p13210", "p13213", "p13214", "p13215", "p13216", "p13217", "p13206"]
WHS2_PARTS = ["p13218", "p13210", "p13219", "p13206"]

Q = [
    # first_last (6)
    ("first_last", "whats the very first thing u do on cbr8?", {"all": ["Clamp roll core"]}),
    ("first_last", "cbr8 - which job closes it off at the end?", {"all": ["Balance check"]}),
    ("first_last", "On BBR4, what's the last step before it's done?", {"all": ["Runout check"]}),
    ("first_last", "where do I start with the hcs5 swivel", {"all": ["Load cuff body"]}),
    ("first_last", "hcs5 final op?", {"all": ["Leak test"]}),
    ("first_last", "what do we begin whs2 with", {"all": ["Load swivel nut"]}),
    # product_tools (5)
    ("product_tools", "what tools do i need to get for the cbr8 brush roll",
     {"all": ["roll fixture", "strip winder", "side cutter", "bearing press", "rubber mallet", "torque driver",
              "balancing stand"]}),
    ("product_tools", "Tools for bbr4, all of them please",
     {"all": ["roll fixture", "tufting gun", "bearing press", "circlip pliers", "rubber mallet", "balancing stand"]}),
    ("product_tools", "which tooling goes on the bench for hcs5?",
     {"all": ["swivel fixture", "O-ring cone", "grease brush", "spring hook", "arbor press", "circlip pliers",
              "torque driver", "leak tester"]}),
    ("product_tools", "list the tools whs2 uses",
     {"all": ["press fixture", "O-ring cone", "arbor press", "torque driver", "leak tester"]}),
    ("product_tools", "do I need a torque driver anywhere on bbr4?", {"yes": False}),
    # product_parts (4)
    ("product_parts", "what parts go into cbr8?", {"ids": CBR8_PARTS}),
    ("product_parts", "gimme the parts list for the bristle roll bbr4", {"ids": BBR4_PARTS}),
    ("product_parts", "Which part numbers do I pick for an hcs5?", {"ids": HCS5_PARTS}),
    ("product_parts", "parts needed for whs2", {"ids": WHS2_PARTS}),
    # before_after (7)
    ("before_after", "cbr8: what has to be finished before the end caps go on?",
     {"all": ["Trim strip ends", "Press bearings"], "none": ["Mount belt pulley", "Balance check"]}),
    ("before_after", "on cbr8 what comes right after trimming the strip ends",
     {"all": ["Fit end caps"], "none": ["Wind bristle strip"]}),
    ("before_after", "does the bristel strip have to be wound before the pulley goes on, cbr8?", {"yes": True}),
    ("before_after", "bbr4 - can i fit the drive cog before the tufts are in?", {"yes": False}),
    ("before_after", "hcs5, which ops must be done before pressing the sleeve in?",
     {"all": ["Grease O-rings", "Insert detent spring"],
      "none": ["Fit retaining ring", "Screw clamp plate", "Leak test"]}),
    ("before_after", "what happens after the retaining ring is on? (hcs5)",
     {"all": ["Screw clamp plate"], "none": ["Grease O-rings", "Insert detent spring"]}),
    ("before_after", "whs2 once the o-ring is fitted whats next", {"all": ["Join spigot"], "none": ["Load swivel nut"]}),
    # times (7)
    ("times", "how long for step 2 on cbr8?", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "total build time of a cbr8 roll?", {"pattern": r"\b370\b|6 ?min\w* (and )?10"}),
    ("times", "cbr8 how much time does the balancing take", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "time for op 40 hcs5", {"pattern": r"\b25\b"}),
    ("times", "hwo long does one hcs5 take all together", {"pattern": r"\b245\b|4 ?min\w* (and )?5\b"}),
    ("times", "On whs2 how long to push the spigot into the nut", {"pattern": r"\b60\b|\b1 ?min|one minute"}),
    ("times", "whs2 total time pls", {"pattern": r"\b235\b|3 ?min\w* (and )?55"}),
    # counts (6)
    ("counts", "how many steps has cbr8 got", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "number of operations for hcs5?", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "How many steps is the whs2 swivel?", {"pattern": r"\b(5|five)\b"}),
    ("counts", "bbr4 - how many steps in total", {"pattern": r"\b(6|six)\b"}),
    ("counts", "how many different tools does hcs5 need", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "cbr8 uses how many different part numbers?", {"pattern": r"\b(6|six)\b"}),
    # products_using (6)
    ("products_using", "which products use the torque driver?",
     {"pattern": W("cbr8", "hcs5", "whs2"), "none": ["bbr4"]}),
    ("products_using", "where else is the bearing press used, what products", {"pattern": W("cbr8", "bbr4"),
                                                                                 "none": ["hcs5", "whs2"]}),
    ("products_using", "what goes on the leak tester?", {"pattern": W("hcs5", "whs2"), "none": ["cbr8", "bbr4"]}),
    ("products_using", "which products need circlip pliers", {"pattern": W("bbr4", "hcs5"), "none": ["cbr8", "whs2"]}),
    ("products_using", "p13206 is used in which products?",
     {"pattern": W("cbr8", "hcs5", "whs2"), "none": ["bbr4"]}),
    ("products_using", "what products is p13210 fitted to", {"pattern": W("hcs5", "whs2"), "none": ["cbr8", "bbr4"]}),
    # loose_step (6)
    ("loose_step", "on cbr8 which step is the one where you wrap the bristles round the core?",
     {"pattern": r"wind bristle strip|step 2\b"}),
    ("loose_step", "what tool for the bit where the tufts get shot into the tube, bbr4", {"all": ["tufting gun"]}),
    ("loose_step", "hcs5 - which op is it where the sleeve gets pushed in till it clicks?",
     {"pattern": r"press in sleeve|op 50|step 5\b"}),
    ("loose_step", "whs2 how long does putting the locking screw in take", {"pattern": r"\b40\b"}),
    ("loose_step", "what do i use to grease teh o-rings on hcs5?", {"all": ["grease brush"]}),
    ("loose_step", "bbr4, which step is where the cog gets locked with the clip",
     {"pattern": r"fit drive cog|step 4\b"}),
    # part_ref (5)
    ("part_ref", "what's p13208 for?", {"all": ["bristle tuft"]}),
    ("part_ref", "how many p13208 go in?", {"pattern": r"\b24\b"}),
    ("part_ref", "what is part p13216", {"all": ["retaining ring"]}),
    ("part_ref", "which step uses p13201", {"all": ["Wind bristle strip"]}),
    ("part_ref", "how many of p13210 on a hcs5?", {"pattern": r"\b(2|two)\b"}),
    # refuse (8)
    ("refuse", "how long does it take to build a bbr4?", {"refuse": True}),
    ("refuse", "how long is the runout check on bbr4", {"refuse": True}),
    ("refuse", "what torque do the clamp plate screws on hcs5 get?", {"refuse": True}),
    ("refuse", "who supplies the bristle strip for cbr8", {"refuse": True}),
    ("refuse", "what test pressure for the whs2 leak test?", {"refuse": True}),
    ("refuse", "whats the max runout allowed on the cbr8 balance check", {"refuse": True}),
    ("refuse", "what colour are the bristle tufts on bbr4?", {"refuse": True}),
    ("refuse", "what hose diameter does the whs2 swival fit?", {"refuse": True}),
]


def main() -> None:
    for cat, q, exp in Q:
        if cat == "refuse":
            assert not re.search(r"\bp\d+\b", q, re.I), q
        if "pattern" in exp:
            re.compile(exp["pattern"])
    rows = [{"category": c, "question": q, "expect": e} for c, q, e in Q]
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for r in rows:
            fh.write(json.dumps(r, ensure_ascii=False) + "\n")
    print(len(rows), dict(Counter(r["category"] for r in rows)))


if __name__ == "__main__":
    main()
