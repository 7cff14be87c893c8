"""Write questions.jsonl of the blind96 held-out set (run from this folder).

Every expectation follows the committed documents as `kb show <ID> --json` prints them
(times in seconds as stored). Products: BBH4 (brake block holder, op codes 10-80), PSU6
(pantograph spring unit, steps 1-9), CPN3 (coupler pin, steps 1-7, no times), AED8 (axle
earthing device, steps 1-7, document order).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

BBH4_TOOLS = ["holder fixture", "hydraulic press", "hand reamer", "torque wrench", "soft-face hammer",
              "split-pin pliers", "feeler gauge"]
PSU6_TOOLS = ["assembly fixture", "grease gun", "spring compressor", "torque wrench", "split-pin pliers",
              "spring test press"]
CPN3_TOOLS = ["bore brush", "hydraulic press", "grease gun", "soft-face hammer", "torque wrench",
              "split-pin pliers", "knuckle gauge"]
AED8_TOOLS = ["bench fixture", "brush setting gauge", "spring hook", "torque wrench", "crimping tool",
              "insulation tester"]

BBH4_PARTS = ["p8401", "p8402", "p8403", "p8404", "p8405", "p8406", "p8407", "p8408", "p8409", "p8410"]
PSU6_PARTS = ["p8421", "p8422", "p8423", "p8424", "p8425", "p8426", "p8427", "p8428", "p8410", "p8420"]
CPN3_PARTS = ["p8441", "p8442", "p8443", "p8444", "p8445", "p8446", "p8447", "p8420", "p8410"]
AED8_PARTS = ["p8461", "p8462", "p8463", "p8464", "p8465", "p8466", "p8467", "p8468", "p8469", "p8420"]

PSU6_STEPS = ["Mount spring housing", "Grease guide rod", "Fit lower spring seat", "Compress main springs",
              "Insert spring stack", "Fit upper seat and nut", "Lock castle nut", "Mount end bracket"]


def products(*yes, no=()):
    """A pattern naming every product in `yes` as a whole word, with `none` for the others."""
    pattern = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in yes)
    out = {"pattern": pattern}
    if no:
        out["none"] = list(no)
    return out


Q = [
    # first_last
    ("first_last", "WO: BBH4 brake block holder - what's the first op on the routing?", {"all": ["Clamp holder casting"]}),
    ("first_last", "last seq on PSU6?", {"all": ["Preload test"]}),
    ("first_last", "coupler pin CPN3, which operation do we kick off with", {"all": ["Clean pin bore"]}),
    ("first_last", "What's the final op before an AED8 earthing device is signed off?", {"all": ["Insulation test"]}),
    ("first_last", "BBH4 closing operation pls", {"all": ["Final check"]}),
    ("first_last", "First thing done on the pantograph spring unit?", {"all": ["Mount spring housing"]}),
    # product_tools
    ("product_tools", "Tooling req'd for BBH4 - need the full list for the kit cart", {"all": BBH4_TOOLS}),
    ("product_tools", "PSU6: list every tool / fixture the routing calls for", {"all": PSU6_TOOLS}),
    ("product_tools", "what tools do I have to book out for the CPN3 coupler pin job", {"all": CPN3_TOOLS}),
    ("product_tools", "AED8 TOOLING REQ'D?", {"all": AED8_TOOLS}),
    ("product_tools", "Does the BBH4 job need a grease gun anywhere?", {"yes": False}),
    # product_parts
    ("product_parts", "Parts list for BBH4 w/ part nos.", {"ids": BBH4_PARTS}),
    ("product_parts", "Give me the full BOM for the PSU6 spring unit", {"ids": PSU6_PARTS}),
    ("product_parts", "WO CPN3 - which parts do stores need to pick?", {"ids": CPN3_PARTS}),
    ("product_parts", "all components that go into an AED8", {"ids": AED8_PARTS}),
    # before_after
    ("before_after", "BBH4: what has to be finished before op 50 (insert hanger pin) can start?",
     {"all": ["Ream bushings", "Bolt wear plate"], "none": ["Fit brake block", "Final check"]}),
    ("before_after", "On BBH4 which ops come straight after op 50?",
     {"all": ["Secure hanger pin", "Fit brake block"], "none": ["Final check", "Clamp holder casting"]}),
    ("before_after", "Everything that must be done on PSU6 before the preload test, incl. indirect",
     {"all": PSU6_STEPS}),
    ("before_after", "PSU6 - does compressing the main springs depend on the guide rod being greased first?",
     {"yes": False}),
    ("before_after", "CPN3 coupler pin: what needs doing before the pin is driven in?",
     {"all": ["Press wear bush", "Grease coupler pin"],
      "none": ["Bolt retainer plate", "Fit split pin", "Check knuckle swing"]}),
    ("before_after", "what comes right after seq 4 on CPN3",
     {"all": ["Bolt retainer plate", "Fit split pin"], "none": ["Clean pin bore", "Grease coupler pin"]}),
    ("before_after", "AED8 - next op once the brush shunts are connected?",
     {"all": ["Attach earth cable"], "none": ["Hook pressure springs"]}),
    # times
    ("times", "std time op 30 BBH4?", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "Total std time for a BBH4, all ops added up", {"pattern": r"\b480\b|\b8(\.0)? ?min"}),
    ("times", "How long does the spring compression take on the PSU6?", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "PSU6 total work content in secs", {"pattern": r"\b610\b"}),
    ("times", "whats the overall time to build one AED8", {"pattern": r"\b565\b"}),
    ("times", "AED8 step 5 std time?", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "BBH4 - how long is allowed for the split pin op?", {"pattern": r"\b20\b"}),
    # counts
    ("counts", "how many ops on the BBH4 routing", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "No. of steps PSU6?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "How many different tools does the CPN3 job use?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "AED8 - how many carbon brushes go in each unit?", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "How many distinct part numbers are on the PSU6 BOM?", {"pattern": r"\b10\b|\bten\b"}),
    ("counts", "qty of hanger bushings pressed in on a BBH4?", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "which products need the hydraulic press?", products("BBH4", "CPN3", no=("PSU6", "AED8"))),
    ("products_using", "grease gun - which assemblies is it used on?", products("PSU6", "CPN3", no=("BBH4", "AED8"))),
    ("products_using", "WHICH ASSEMBLIES CALL UP SPLIT PIN P8410", products("BBH4", "PSU6", "CPN3", no=("AED8",))),
    ("products_using", "p8420 M12 hex bolts - used on which products?", products("PSU6", "CPN3", "AED8", no=("BBH4",))),
    ("products_using", "Which jobs need a torque wrench booked?", products("BBH4", "PSU6", "CPN3", "AED8")),
    ("products_using", "soft-face hammer: what products is it used on", products("BBH4", "CPN3", no=("PSU6", "AED8"))),
    # loose_step
    ("loose_step", "BBH4, the bit where the brake block gets slid on and keyed - what tool?", {"all": ["soft-face hammer"]}),
    ("loose_step", "PSU6 - when the springs get lowered into the housing, what tooling is used?", {"all": ["spring compressor"]}),
    ("loose_step", "CPN3: what's the op called where the bush goes into the knuckle bore?", {"all": ["Press wear bush"]}),
    ("loose_step", "AED8 - which parts are used where the lug gets crimped onto the cable?", {"ids": ["p8466", "p8467"]}),
    ("loose_step", "on the pantograph spring unit, the step where they grease the rod - what parts are used?", {"ids": ["p8422", "p8423"]}),
    ("loose_step", "AED8 when the lid goes on - what parts get fitted at that op?", {"ids": ["p8468", "p8469", "p8420"]}),
    # part_ref
    ("part_ref", "what is p8427 for?", {"all": ["castle nut"]}),
    ("part_ref", "How many of p8402 per BBH4?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p8444 - what is it and which job uses it", {"all": ["graphite grease"], "pattern": r"\bCPN3\b|Grease coupler pin"}),
    ("part_ref", "qty p8420 on CPN3?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which op on the AED8 uses p8465?", {"all": ["Connect brush shunts"]}),
    # refuse (no part ID in any of these)
    ("refuse", "std time for seq 2 on CPN3?", {"refuse": True}),
    ("refuse", "What torque do the wear plate bolts on BBH4 get?", {"refuse": True}),
    ("refuse", "Which supplier do we buy the AED8 carbon brushes from?", {"refuse": True}),
    ("refuse", "WO: routing for brake block holder BBH5, first op?", {"refuse": True}),
    ("refuse", "How many operators are on the PSU6 line?", {"refuse": True}),
    ("refuse", "Total std time to build a CPN3 coupler pin?", {"refuse": True}),
    ("refuse", "What's the pass limit for the insulation resistance on AED8?", {"refuse": True}),
    ("refuse", "PSU6 preload test - what preload value in kN is acceptable?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
