"""Write questions.jsonl of the blind428 held-out set (run from this folder).

    python make_questions.py

Facts come from docs/ as `kb show <ID> --json` reads them (times in seconds as stored):
WLK4 wiper linkage (8 steps, 475 s), WPS7 wiper pivot shaft (8 steps, ops 10-80, 310 s),
RSP3 rear wiper spindle (6 steps, document order, 185 s), WDC6 wiper drive crank (7 steps, no times).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def word(x: str) -> str:
    return rf"\b{x}\b"


WLK4_TOOLS = ["linkage fixture", "bushing press", "circlip pliers", "ball joint press", "torque wrench",
              "grease gun", "sweep angle gauge"]
WPS7_TOOLS = ["housing nest", "bushing press", "seal driver", "grease dispenser", "circlip pliers", "lever press",
              "torque wrench", "dial gauge"]
RSP3_TOOLS = ["housing nest", "bushing press", "grease dispenser", "circlip pliers", "seal driver", "torque gauge"]
WDC6_TOOLS = ["crank fixture", "ball joint press", "bushing press", "staking punch", "grease gun", "torque wrench",
              "crank gauge"]

Q = [
    # first_last (6)
    ("first_last", "what do u start with on the wlk4 linkage", {"all": ["Clamp linkage frame"]}),
    ("first_last", "last op for wps7?", {"all": ["End play check"]}),
    ("first_last", "rsp3 first thing to do", {"all": ["Clamp spindle housing"]}),
    ("first_last", "whats the final step on the drive crank wdc6", {"all": ["Check crank radius"]}),
    ("first_last", "which operation finishes off the wiper lnkage wlk4", {"all": ["Check sweep angle"]}),
    ("first_last", "wps7 pivot shaft - opening operation pls", {"all": ["Load pivot housing"]}),
    # product_tools (5)
    ("product_tools", "tools i need for wdc6", {"all": WDC6_TOOLS, "none": ["circlip pliers", "grease dispenser"]}),
    ("product_tools", "list all the tooling on rsp3", {"all": RSP3_TOOLS, "none": ["torque wrench", "grease gun"]}),
    ("product_tools", "what tools go into building the wlk4", {"all": WLK4_TOOLS, "none": ["grease dispenser", "seal driver"]}),
    ("product_tools", "wps7 tool list, all of them", {"all": WPS7_TOOLS, "none": ["grease gun", "ball joint press"]}),
    ("product_tools", "what equipment does the wiper drive crank need", {"all": WDC6_TOOLS, "none": ["circlip pliers"]}),
    # product_parts (4)
    ("product_parts", "what parts go into wlk4",
     {"ids": ["p12480", "p12481", "p12482", "p12483", "p12484", "p12485", "p12486", "p12487", "p12488"]}),
    ("product_parts", "parts list for the pivot shaft wps7",
     {"ids": ["p12487", "p12488", "p12489", "p12490", "p12491", "p12492", "p12493", "p12494"]}),
    ("product_parts", "gimme every part number in rsp3", {"ids": ["p12488", "p12490", "p12495", "p12496", "p12497"]}),
    ("product_parts", "bom for the wdc6 crank", {"ids": ["p12486", "p12487", "p12498", "p12499"]}),
    # before_after (7)
    ("before_after", "wlk4 what has to be done before fit drive rods",
     {"all": ["Insert pivot pins", "Press crank ball stud"],
      "none": ["Tighten pivot nuts", "Grease ball joints", "Check sweep angle"]}),
    ("before_after", "after tighten lever nut on wps7 whats next",
     {"all": ["End play check"], "none": ["Press drive lever", "Load pivot housing"]}),
    ("before_after", "wdc6 - which steps need to be finished before i can put the flange nut on",
     {"all": ["Stake hub", "Grease ball stud"], "none": ["Check crank radius"]}),
    ("before_after", "on wlk4 does greasing the ball joints have to wait till the pivot nuts are tightened",
     {"yes": False}),
    ("before_after", "rsp3 what comes right after insert spindle",
     {"all": ["Fit circlip"], "none": ["Press tailgate grommet", "Turning torque check"]}),
    ("before_after", "wps7 do the sinter bushings have to be pressed before the shaft seal is fitted", {"yes": False}),
    ("before_after", "wlk4 which steps cant start until the pivot bushings are pressed, all of them not just the next one",
     {"all": ["Insert pivot pins", "Fit drive rods", "Tighten pivot nuts", "Grease ball joints", "Check sweep angle"],
      "none": ["Press crank ball stud", "Clamp linkage frame"]}),
    # times (7)
    ("times", "how long does step 3 on wlk4 take", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "total time for the whole wlk4 linkage", {"pattern": r"\b475\b|\b7 ?min(utes?)?,? (and )?55\b"}),
    ("times", "wps7 time for pressing the drive lever on", {"pattern": r"\b50(\.0+)?\s*(s\b|sec)"}),
    ("times", "wps7 total cycle time", {"pattern": r"\b310\b|\b5 ?min(utes?)?,? (and )?10\b"}),
    ("times", "how many secs is the torque check on the rear spindle rsp3", {"pattern": word("50")}),
    ("times", "rsp3 step 4 time", {"pattern": word("15")}),
    ("times", "hw long for the sweep angle check on wlk4", {"pattern": r"\b120\b|\b2 ?min"}),
    # counts (6)
    ("counts", "how many steps in wlk4", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "number of ops on rsp3", {"pattern": r"\b(6|six)\b"}),
    ("counts", "how many different part numbers does wps7 have", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "count of tools used for wdc6", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "how many m6 flange nuts does the wlk4 linkage take", {"pattern": r"\b(2|two)\b"}),
    ("counts", "how many tools on the wps7 pivot shaft", {"pattern": r"\b(8|eight)\b"}),
    # products_using (6)
    ("products_using", "which products use the torque wrench",
     {"all": ["WLK4", "WPS7", "WDC6"], "none": ["RSP3"]}),
    ("products_using", "where is the grease dispenser used", {"all": ["WPS7", "RSP3"], "none": ["WLK4", "WDC6"]}),
    ("products_using", "what products need p12488", {"all": ["WLK4", "WPS7", "RSP3"], "none": ["WDC6"]}),
    ("products_using", "p12487 goes in which assemblies", {"all": ["WLK4", "WPS7", "WDC6"], "none": ["RSP3"]}),
    ("products_using", "who uses the ball joint press", {"all": ["WLK4", "WDC6"], "none": ["WPS7", "RSP3"]}),
    ("products_using", "sinter bushings p12490 - which products", {"all": ["WPS7", "RSP3"], "none": ["WLK4", "WDC6"]}),
    # loose_step (6)
    ("loose_step", "wlk4 the bit where the rods get snapped on", {"all": ["Fit drive rods"]}),
    ("loose_step", "on the pivot shaft wps7 which step puts the lip seal in", {"all": ["Fit shaft seal"]}),
    ("loose_step", "what tool do i use when the rubber grommet gets pressed onto the rear spindle", {"all": ["seal driver"]}),
    ("loose_step", "which step is the one where the hub rim gets punched in 3 spots, wdc6", {"all": ["Stake hub"]}),
    ("loose_step", "wps7 which op measures the axial play of the shaft", {"all": ["End play check"]}),
    ("loose_step", "linkage wlk4 - where do the nuts on the pivot pins get torqued up", {"all": ["Tighten pivot nuts"]}),
    # part_ref (5)
    ("part_ref", "what is p12496", {"all": ["wiper spindle"]}),
    ("part_ref", "how many of p12485 in the wlk4", {"pattern": r"\b(2|two)\b"}),
    ("part_ref", "p12493 which step is it used in", {"all": ["Fit thrust washer and circlip"]}),
    ("part_ref", "whats p12499 for", {"all": ["taper bushing"]}),
    ("part_ref", "how many p12490 do i need for rsp3", {"pattern": r"\b(2|two)\b"}),
    # refuse (8)
    ("refuse", "how long does staking the hub take on wdc6", {"refuse": True}),
    ("refuse", "total time for the drive crank wdc6", {"refuse": True}),
    ("refuse", "which supplier makes the wiper spindle for rsp3", {"refuse": True}),
    ("refuse", "whats the unit cost of the long drive rod", {"refuse": True}),
    ("refuse", "how many wlk4 linkages do we build per shift", {"refuse": True}),
    ("refuse", "what does the weight of the wps7 pivot shaft come to", {"refuse": True}),
    ("refuse", "first step on the washer pump wpu2", {"refuse": True}),
    ("refuse", "takt time for the pivot shaft line", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, expect in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": expect}) + "\n")


if __name__ == "__main__":
    main()
