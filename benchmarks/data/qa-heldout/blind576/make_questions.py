"""Write questions.jsonl of the blind576 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
products_using patterns are whole-word lookaheads with (?s), so every product named must appear
in any order, plus `none` for products that must not be named.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

GGN3_TOOLS = ["nozzle holding fixture", "ball tweezers", "micro tweezers", "sealant dispenser",
              "nozzle socket wrench", "arbor press", "boot spreader", "glue flow test stand"]
TFM8_TOOLS = ["feed assembly fixture", "trigger alignment gauge", "arbor press", "spring hook",
              "electric screwdriver", "stroke test gauge"]
QCN6_TOOLS = ["nozzle holding fixture", "ball tweezers", "arbor press", "circlip pliers", "sealant dispenser",
              "nozzle socket wrench", "boot spreader", "bayonet check gauge"]
TFU2_TOOLS = ["feed assembly fixture", "micro tweezers", "spring hook", "trigger alignment gauge", "arbor press",
              "electric screwdriver", "stroke test gauge"]

GGN3_PARTS = ["p14940", "p14941", "p14942", "p14943", "p14944", "p14945", "p14946"]
TFM8_PARTS = ["p14947", "p14948", "p14949", "p14950", "p14951", "p14952", "p14953", "p14954"]
QCN6_PARTS = ["p14955", "p14941", "p14956", "p14957", "p14943", "p14944", "p14946"]
TFU2_PARTS = ["p14958", "p14959", "p14950", "p14951", "p14948", "p14949", "p14952", "p14953"]

PRODUCTS = ["GGN3", "TFM8", "QCN6", "TFU2"]


def using(*ids: str) -> dict:
    pat = "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)
    return {"pattern": pat, "none": [p for p in PRODUCTS if p not in ids]}


Q = [
    # first_last
    ("first_last", "Which job starts the GGN3 nozzle build?", {"all": ["Clamp nozzle body"]}),
    ("first_last", "What's the very last thing done on TFM8 before it leaves the cell?",
     {"all": ["Feed stroke test"]}),
    ("first_last", "On the quick-change nozzle QCN6, what's the opening operation?",
     {"all": ["Clamp adapter body"]}),
    ("first_last", "qcn6 - final step?", {"all": ["Bayonet lock check"]}),
    ("first_last", "What do we finish the TFU2 feed with?", {"all": ["Stroke test"]}),
    ("first_last", "first op on the ratchet trigger feed TFU2", {"all": ["Mount feed frame"]}),
    # product_tools
    ("product_tools", "List every tool I need at the station for GGN3.", {"all": GGN3_TOOLS}),
    ("product_tools", "What tooling does TFM8 call for?",
     {"all": TFM8_TOOLS, "none": ["micro tweezers", "nozzle holding fixture"]}),
    ("product_tools", "Which tools go into building the quick-change nozzle?",
     {"all": QCN6_TOOLS, "none": ["glue flow test stand", "spring hook"]}),
    ("product_tools", "tools for tfu2?", {"all": TFU2_TOOLS, "none": ["nozzle socket wrench", "boot spreader"]}),
    ("product_tools", "For the hot glue gun nozzle, which fixtures, presses and hand tools have to be there?",
     {"all": GGN3_TOOLS, "none": ["spring hook", "circlip pliers"]}),
    # product_parts
    ("product_parts", "Which part numbers go into GGN3?", {"ids": GGN3_PARTS}),
    ("product_parts", "Give me the bill of materials for TFM8.", {"ids": TFM8_PARTS}),
    ("product_parts", "What parts does the quick-change nozzle QCN6 consume?", {"ids": QCN6_PARTS}),
    ("product_parts", "Part list for TFU2 please", {"ids": TFU2_PARTS}),
    # before_after
    ("before_after", "In GGN3, what has to be done right before the nozzle tip is screwed on?",
     {"all": ["Fit ball spring", "Apply thread sealant"],
      "none": ["Press heater sleeve", "Fit silicone boot", "Flow test"]}),
    ("before_after", "Everything that must be finished before the heater sleeve goes on in GGN3, all the way back?",
     {"all": ["Clamp nozzle body", "Insert check ball", "Fit ball spring", "Apply thread sealant",
              "Screw nozzle tip"], "none": ["Fit silicone boot", "Flow test"]}),
    ("before_after", "Can the thread sealant on GGN3 go on before the check ball is in?", {"yes": True}),
    ("before_after", "Which op on TFM8 has to wait for both op 30 and op 40?", {"all": ["Hook return spring"]}),
    ("before_after", "Once the bayonet ring is fitted on QCN6, which operation is next in line for it?",
     {"all": ["Apply thread sealant"], "none": ["Bayonet lock check"]}),
    ("before_after", "What's still left to do on QCN6 after the nozzle tip is screwed on?",
     {"all": ["Fit silicone boot", "Bayonet lock check"],
      "none": ["Apply thread sealant", "Press valve seat", "Clamp adapter body"]}),
    ("before_after", "On TFU2, which steps have to be done before the pivot pin gets pressed?",
     {"all": ["Mount feed frame", "Fit clamp jaws", "Install feed pawl", "Insert trigger lever"],
      "none": ["Hook return spring", "Screw down frame", "Stroke test"]}),
    # times
    ("times", "How long does step 6 on GGN3 take?", {"pattern": r"\b45\b"}),
    ("times", "standard time for fitting the silicone boot on GGN3?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "What's the total work content of GGN3 in seconds?", {"pattern": r"\b430\b"}),
    ("times", "TFM8 op 40, how many seconds is that?", {"pattern": r"\b90\b"}),
    ("times", "Total cycle of the trigger feed mechanism with all ops added up?",
     {"pattern": r"\b450\b|\b7\.5 min"}),
    ("times", "How long is the feed pawl install on TFU2?", {"pattern": r"\b50\b"}),
    ("times", "If I put the first three steps of TFU2 on one station, how much time is that in total?",
     {"pattern": r"\b115\b"}),
    # counts
    ("counts", "How many operations does GGN3 have?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "number of steps in TFM8", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different part numbers are used on TFU2?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many distinct tools does QCN6 need?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many housing screws does one TFM8 take?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many tools does TFU2 need if the spring hook is counted once?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Which products use the arbor press?", using("GGN3", "TFM8", "QCN6", "TFU2")),
    ("products_using", "Where is the spring hook used?", using("TFM8", "TFU2")),
    ("products_using", "Which builds need the boot spreader?", using("GGN3", "QCN6")),
    ("products_using", "Which products consume the check ball p14941?", using("GGN3", "QCN6")),
    ("products_using", "housing screws p14953 - which products are they in?", using("TFM8", "TFU2")),
    ("products_using", "Micro tweezers: which products need them?", using("GGN3", "TFU2")),
    # loose_step
    ("loose_step", "In GGN3, which step is the one where the little spring goes on top of the ball?",
     {"all": ["Fit ball spring"]}),
    ("loose_step", "On GGN3, the bit where we heat it up and check it doesn't drip - how long is that?",
     {"pattern": r"\b120\b|\b2 min"}),
    ("loose_step", "On TFM8, what tool is used when the cover gets screwed on?", {"all": ["electric screwdriver"]}),
    ("loose_step", "Which QCN6 step is the one where the locking ring snaps into the collar groove?",
     {"all": ["Fit bayonet ring"]}),
    ("loose_step", "On TFU2, what's the step called where the jaws that grip the glue stick go in?",
     {"all": ["Fit clamp jaws"]}),
    ("loose_step", "how long does putting the pawl and its little spring in take on TFM8?",
     {"pattern": r"\b90\b|\b1\.5 min"}),
    # part_ref
    ("part_ref", "What is p14945 for?", {"all": ["heater sleeve"]}),
    ("part_ref", "How many of part p14959 go into one TFU2?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p14953, how many per TFM8 unit?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Which step uses p14957, and in which product?", {"all": ["Fit bayonet ring", "QCN6"]}),
    ("part_ref", "What's p14958?", {"all": ["feed frame"]}),
    # refuse
    ("refuse", "How long does pressing the valve seat take on QCN6?", {"refuse": True}),
    ("refuse", "What temperature does the GGN3 flow test run at?", {"refuse": True}),
    ("refuse", "What torque is the nozzle tip tightened to on GGN3?", {"refuse": True}),
    ("refuse", "Who supplies the stick clamp jaws for TFU2?", {"refuse": True}),
    ("refuse", "What does the TFM8 housing cover cost per piece?", {"refuse": True}),
    ("refuse", "Which grease goes on the pawl post of TFM8?", {"refuse": True}),
    ("refuse", "How many TFU2 feeds are built per shift?", {"refuse": True}),
    ("refuse", "What's the total assembly time of QCN6?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
