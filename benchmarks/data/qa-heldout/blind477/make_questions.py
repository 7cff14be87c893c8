"""Write questions.jsonl of the blind477 held-out set (run from this folder).

Every expectation follows the committed documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Products: WBA6, TVS3, TVP8, WTA2.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prod(*ids):
    """Every product named as a whole word, in any order, across lines."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # ---------------------------------------------------------------- first_last (6)
    ("first_last", "wba6 whats the very last thing we do", {"all": ["spin check"]}),
    ("first_last", "schrader valve tvs3, where do i start", {"all": ["load valve stem"]}),
    ("first_last", "final op on tvs3 pls", {"all": ["fit dust cap"]}),
    ("first_last", "first job on the presta valve", {"all": ["clamp valve body"]}),
    ("first_last", "wta2 what step opens the routing", {"all": ["clamp axle tube"]}),
    ("first_last", "what do we finish the twin wheel axle with", {"all": ["press on hub caps"]}),
    # ---------------------------------------------------------------- product_tools (5)
    ("product_tools", "list all the tools for wba6",
     {"all": ["bearing press", "grease gun", "alignment pin", "rubber mallet", "torque wrench", "play gauge"]}),
    ("product_tools", "what tooling do i need at the bench for the schrader valve",
     {"all": ["stem holder fixture", "grommet press", "valve core tool", "leak test tank", "nut runner", "cap driver"]}),
    ("product_tools", "tvp8 tools needed, all of them",
     {"all": ["collet fixture", "o-ring cone", "valve core tool", "leak test tank", "torque wrench", "cap driver"]}),
    ("product_tools", "gimme every tool the twin-wheel axle uses",
     {"all": ["axle fixture", "mig welder", "spray gun", "bearing press", "grease gun", "rubber mallet", "torque wrench"]}),
    ("product_tools", "on wta2 is there a tool thats used in two diferent steps, which one",
     {"all": ["rubber mallet"], "none": ["bearing press", "grease gun", "torque wrench", "spray gun", "mig welder",
                                          "axle fixture"]}),
    # ---------------------------------------------------------------- product_parts (4)
    ("product_parts", "wba6 part numbers, full list", {"ids": ["p13300", "p13301", "p13302", "p13303", "p13304", "p13306"]}),
    ("product_parts", "which parts go into tvs3", {"ids": ["p13307", "p13308", "p13309", "p13310", "p13311"]}),
    ("product_parts", "bom for the presta valve", {"ids": ["p13311", "p13312", "p13313", "p13314", "p13315"]}),
    ("product_parts", "all parts on wta2 with numbers",
     {"ids": ["p13301", "p13302", "p13303", "p13304", "p13305", "p13316", "p13317", "p13318", "p13319"]}),
    # ---------------------------------------------------------------- before_after (7)
    ("before_after", "wba6 what has to be done before we can drive the axle shaft in",
     {"all": ["grease bearings", "insert spacer tube"], "none": ["fit flat washers", "tighten axle nuts", "spin check"]}),
    ("before_after", "greased the bearings on wba6, whats next", {"all": ["drive in axle shaft"], "none": ["spin check"]}),
    ("before_after", "tvp8 can i run the leak test before the o-rings are on?", {"yes": False}),
    ("before_after", "which steps can start straight after clamping the presta valve body",
     {"all": ["fit sealing o-rings", "insert valve core"], "none": ["fit rim nut", "fit dust cap"]}),
    ("before_after", "everything that must be finished before mounting the hubs on the tube, wta2",
     {"all": ["clamp axle tube", "weld mounting brackets", "prime welds", "press hub bearings", "grease hubs"],
      "none": ["tighten axle nuts", "press on hub caps"]}),
    ("before_after", "wta2 does op 30 have to wait for the hub bearing pressing", {"yes": False}),
    ("before_after", "schrader valve: what comes right before the leak test",
     {"all": ["insert valve core"], "none": ["fit mounting nut", "fit dust cap"]}),
    # ---------------------------------------------------------------- times (7)
    ("times", "how long is step 1 on wba6", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "total build time wba6", {"pattern": r"\b325\b|\b5 ?min(utes)? (and )?25\b|\b5:25\b"}),
    ("times", "tvs3 leak test takes how long", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "whats the total time for a schrader valve", {"pattern": r"\b215\b|\b3 ?min(utes)? (and )?35\b|\b3:35\b"}),
    ("times", "time for op 20 wta2", {"pattern": r"\b240\b|\b4 ?min"}),
    ("times", "how long does one twin wheel axle take start to finish",
     {"pattern": r"\b795\b|\b13 ?min(utes)? (and )?15\b|\b13:15\b|\b13\.25\b"}),
    ("times", "on wba6 how many secs to do up the axle nuts", {"pattern": r"\b60\b|\b1 ?min"}),
    # ---------------------------------------------------------------- counts (6)
    ("counts", "how many steps in wba6", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "no of operations for tvp8", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "wta2 step count", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many diffrent tools does wta2 need", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many different part numbers are on the wba6 axle", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "count of distinct parts in the schrader valve", {"pattern": r"\b5\b|\bfive\b"}),
    # ---------------------------------------------------------------- products_using (6)
    ("products_using", "which products use the bearing press",
     {"pattern": prod("wba6", "wta2"), "none": ["tvs3", "tvp8"]}),
    ("products_using", "where do we need a torque wrench",
     {"pattern": prod("wba6", "tvp8", "wta2"), "none": ["tvs3"]}),
    ("products_using", "valve core tool - what products", {"pattern": prod("tvs3", "tvp8"), "none": ["wba6", "wta2"]}),
    ("products_using", "p13304 is used on which products", {"pattern": prod("wba6", "wta2"), "none": ["tvs3", "tvp8"]}),
    ("products_using", "what builds take the knurled rim nut p13311", {"pattern": prod("tvs3", "tvp8"), "none": ["wba6", "wta2"]}),
    ("products_using", "who uses a nut runner", {"pattern": prod("tvs3"), "none": ["tvp8", "wba6", "wta2"]}),
    # ---------------------------------------------------------------- loose_step (6)
    ("loose_step", "wba6 which step number is it where the shaft gets knocked thru the bearings", {"pattern": r"\b4\b"}),
    ("loose_step", "tvs3 the bit where the rubber boot goes over the stem, what tool", {"all": ["grommet press"]}),
    ("loose_step", "presta valve when the o rings go on what do i use", {"all": ["o-ring cone"]}),
    ("loose_step", "how long is the painting step on wta2", {"pattern": r"\b120\b|\b2 ?min"}),
    ("loose_step", "wta2 the welding job, what parts does it take", {"ids": ["p13318"]}),
    ("loose_step", "wba6 when we check the hub spins free whats the tool for that", {"all": ["play gauge"]}),
    # ---------------------------------------------------------------- part_ref (5)
    ("part_ref", "what is p13314 for", {"all": ["o-ring"]}),
    ("part_ref", "how many p13302 go in one wta2", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "p13317 gets fitted in which step", {"all": ["press on hub caps"]}),
    ("part_ref", "whats p13308", {"all": ["valve core"]}),
    ("part_ref", "qty of p13305 on the twin wheel axle", {"pattern": r"\b2\b|\btwo\b"}),
    # ---------------------------------------------------------------- refuse (8)
    ("refuse", "how long does it take to build a presta valve", {"refuse": True}),
    ("refuse", "what torque do we set for the rim nut on tvp8", {"refuse": True}),
    ("refuse", "who supplies the ball bearings", {"refuse": True}),
    ("refuse", "what pressure do we leak test the presta valve at", {"refuse": True}),
    ("refuse", "how many wba6 do we build per shift", {"refuse": True}),
    ("refuse", "whats the shelf life of the zinc primer", {"refuse": True}),
    ("refuse", "which weld wire goes in the mig welder for wta2", {"refuse": True}),
    ("refuse", "takt time for the garden tools line?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
