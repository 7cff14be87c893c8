"""Write questions.jsonl of the blind404 held-out set (run from this folder).

Every expectation follows the committed documents in docs/ as `kb show <ID> --json` reads them
(times in seconds as stored; MCM2 has no times and no After column, so it runs in document order).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

SJB6_TOOLS = ["holding fixture", "diode pliers", "soldering iron", "gland spanner", "torque screwdriver",
              "glue dispenser", "hipot tester"]
MCF9_TOOLS = ["cable stripper", "MC4 crimping tool", "insertion pin", "seal expander", "MC4 spanner",
              "pull tester", "label printer"]
MCM2_TOOLS = ["cable stripper", "MC4 crimping tool", "insertion pin", "seal expander", "MC4 spanner", "cap press"]
PJB5_TOOLS = ["holding fixture", "arbor press", "gland spanner", "resistance welder", "glue dispenser",
              "curing oven", "torque screwdriver", "leakage tester"]

Q = [
    # first_last
    ("first_last", "what is first thing to do on SJB6?", {"all": ["Place housing"]}),
    ("first_last", "PJB5 last step is which one", {"all": ["Wet leakage test"]}),
    ("first_last", "MCM2 start with what operation?", {"all": ["Strip cable"]}),
    ("first_last", "which operation finish the MCF9 connector", {"all": ["Apply polarity label"]}),
    ("first_last", "last job for the male connector MCM2 please", {"all": ["Fit dust cap"]}),
    ("first_last", "junction box SJB6, what we do at the very end?", {"all": ["Insulation test"]}),
    # product_tools
    ("product_tools", "which tools I need for MCF9?", {"all": MCF9_TOOLS}),
    ("product_tools", "give me tool list of PJB5", {"all": PJB5_TOOLS}),
    ("product_tools", "what tools are used on SJB6 all together", {"all": SJB6_TOOLS}),
    ("product_tools", "MCM2 need which tooling at the station?", {"all": MCM2_TOOLS}),
    ("product_tools", "on SJB6 which tool is used in two steps?",
     {"all": ["torque screwdriver"], "none": ["glue dispenser", "hipot tester", "diode pliers"]}),
    # product_parts
    ("product_parts", "all parts of SJB6 with the numbers please",
     {"ids": ["p12080", "p12081", "p12082", "p12083", "p12084", "p12085", "p12086"]}),
    ("product_parts", "what parts go into the female connector MCF9?",
     {"ids": ["p12083", "p12087", "p12088", "p12089", "p12090", "p12091"]}),
    ("product_parts", "MCM2 bill of material?",
     {"ids": ["p12083", "p12092", "p12093", "p12090", "p12089", "p12094"]}),
    ("product_parts", "list me every part for PJB5",
     {"ids": ["p12095", "p12096", "p12081", "p12082", "p12097", "p12098", "p12099"]}),
    # before_after
    ("before_after", "on SJB6 which steps come directly before step 5?",
     {"all": ["Solder diode legs", "Fit cable glands"], "none": ["Dispense sealant", "Close lid", "Insulation test"]}),
    ("before_after", "MCF9: when Tighten sealing nut is done, what is the next step?",
     {"all": ["Pull test"], "none": ["Strip cable", "Crimp female contact", "Thread nut and seal"]}),
    ("before_after", "PJB5 before we weld the ribbon tabs, what all must be done already?",
     {"all": ["Mount back plate", "Press diode carrier", "Fit cable glands"],
      "none": ["Pot with resin", "Cure resin", "Fit cover", "Wet leakage test"]}),
    ("before_after", "MCM2 what is the step right after Insert male contact",
     {"all": ["Fit cable seal"], "none": ["Strip cable", "Crimp male contact", "Fit dust cap"]}),
    ("before_after", "must Crimp female contact be done before Thread nut and seal on MCF9?", {"yes": False}),
    ("before_after", "SJB6 which steps have to wait for the Dispense sealant, all of them?",
     {"all": ["Close lid", "Insulation test"], "none": ["Connect output cables", "Place housing", "Solder diode legs"]}),
    ("before_after", "PJB5, what can start right after Mount back plate is finish?",
     {"all": ["Press diode carrier", "Fit cable glands"], "none": ["Weld ribbon tabs", "Pot with resin", "Fit cover"]}),
    # times
    ("times", "how long is step 3 of SJB6?", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "total time for MCF9", {"pattern": r"\b108\b"}),
    ("times", "PJB5 the curing, how much time it take?", {"pattern": r"\b300\b|\b5 ?min"}),
    ("times", "whole assembly time of the SJB6 box?", {"pattern": r"\b525\b"}),
    ("times", "MCF9 op 60 time is what", {"pattern": r"\b25\b"}),
    ("times", "time for putting sealant in the SJB6 groove", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "PJB5 all steps together, how many seconds?", {"pattern": r"\b870\b"}),
    # counts
    ("counts", "how many steps has SJB6", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "number of operations in MCF9?", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "MCM2 has how many parts?", {"pattern": r"\b(6|six)\b"}),
    ("counts", "how many different tools for PJB5", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "SJB6 needs how many tool types?", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "how many ribbon tabs go in one PJB5", {"pattern": r"\b(4|four)\b"}),
    # products_using
    ("products_using", "which product use the gland spanner?",
     {"all": ["SJB6", "PJB5"], "none": ["MCF9", "MCM2"]}),
    ("products_using", "where is p12083 used", {"all": ["SJB6", "MCF9", "MCM2"], "none": ["PJB5"]}),
    ("products_using", "the MC4 crimping tool, which products need it?",
     {"all": ["MCF9", "MCM2"], "none": ["SJB6", "PJB5"]}),
    ("products_using", "cable seal p12090 goes in what products", {"all": ["MCF9", "MCM2"], "none": ["SJB6", "PJB5"]}),
    ("products_using", "which assemblies is the glue dispenser for?", {"all": ["SJB6", "PJB5"], "none": ["MCF9", "MCM2"]}),
    ("products_using", "bypass diodes p12081 are in which products", {"all": ["SJB6", "PJB5"], "none": ["MCF9", "MCM2"]}),
    # loose_step
    ("loose_step", "SJB6 which step is it where they fill the lid groove with silicone?", {"all": ["Dispense sealant"]}),
    ("loose_step", "on MCF9 the bit where nut and seal slide over the cable, what tool?", {"all": ["seal expander"]}),
    ("loose_step", "PJB5 when the box go into water, what step is this", {"all": ["Wet leakage test"]}),
    ("loose_step", "MCM2, pushing the pin in the insulator till it click, with which tool?", {"all": ["insertion pin"]}),
    ("loose_step", "SJB6 the step where lid goes on, which part number is used?", {"ids": ["p12086"]}),
    ("loose_step", "PJB5 filling the resin up to the mark, what tool for that", {"all": ["glue dispenser"]}),
    # part_ref
    ("part_ref", "what is p12084 for?", {"all": ["terminal screw"]}),
    ("part_ref", "how many p12097 in PJB5?", {"pattern": r"\b(4|four)\b"}),
    ("part_ref", "p12081 how many pieces on SJB6", {"pattern": r"\b(3|three)\b"}),
    ("part_ref", "p12094 is which part?", {"all": ["dust cap"]}),
    ("part_ref", "in which step p12088 is put in?", {"all": ["Insert female contact"]}),
    # refuse
    ("refuse", "how long does MCM2 take in total?", {"refuse": True}),
    ("refuse", "MCM2 crimping the male contact, how many seconds?", {"refuse": True}),
    ("refuse", "what torque for the sealing nut on MCF9?", {"refuse": True}),
    ("refuse", "which supplier make the bypass diodes?", {"refuse": True}),
    ("refuse", "what voltage we use in the SJB6 insulation test?", {"refuse": True}),
    ("refuse", "how many operators work on the PJB5 line?", {"refuse": True}),
    ("refuse", "curing oven temperature for PJB5?", {"refuse": True}),
    ("refuse", "what does the MC4 crimping tool cost?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    print(len(Q))
