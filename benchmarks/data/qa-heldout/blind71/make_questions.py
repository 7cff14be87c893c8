"""Write questions.jsonl of the blind71 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*want, absent=()):
    """A whole-word pattern that every product in `want` appears; `absent` products must not."""
    pat = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in want)
    exp = {"pattern": pat}
    if absent:
        exp["none"] = list(absent)
    return exp


Q = [
    # first_last (6)
    ("first_last", "evp2 - whats the very first op?", {"all": ["Load plug housing"]}),
    ("first_last", "last thing done on the wallbox door?", {"all": ["Door swing check"]}),
    ("first_last", "cable holster: which step do we start with", {"all": ["Mount holster body"]}),
    ("first_last", "what op finishes off cin3", {"pattern": r"high.?voltage test"}),
    ("first_last", "final step on chl5 pls", {"all": ["Visual check"]}),
    ("first_last", "wbd8, wat do we begin with", {"all": ["Place door panel"]}),
    # product_tools (5)
    ("product_tools", "which tools do i need for evp2",
     {"all": ["plug fixture", "crimping tool", "insertion tool", "soldering iron", "seal press", "torque driver",
              "insulation tester"]}),
    ("product_tools", "tool list for the wallbox door pls",
     {"all": ["door nest", "glue dispenser", "hinge press", "gasket roller", "torque driver", "label printer",
              "feeler gauge"]}),
    ("product_tools", "chl5: what tooling gets used across the whole holster?",
     {"all": ["assembly fixture", "seal press", "grommet pliers", "torque driver", "inspection lamp"]}),
    ("product_tools", "cin3 tools?",
     {"all": ["inlet fixture", "crimping tool", "insertion tool", "soldering iron", "seal press", "cap press",
              "insulation tester"]}),
    ("product_tools", "does wbd8 need a soldering iron anywhere", {"yes": False}),
    # product_parts (4)
    ("product_parts", "all the parts for evp2?", {"ids": ["p6801", "p6802", "p6803", "p6804", "p6805", "p6806", "p6807"]}),
    ("product_parts", "wallbox door bom",
     {"ids": ["p6821", "p6822", "p6823", "p6824", "p6825", "p6826", "p6827", "p6828", "p6805"]}),
    ("product_parts", "what parts go into the cable holster", {"ids": ["p6841", "p6842", "p6843", "p6844", "p6845", "p6805"]}),
    ("product_parts", "parts list cin3 thx", {"ids": ["p6861", "p6862", "p6863", "p6864", "p6865", "p6806"]}),
    # before_after (7)
    ("before_after", "evp2: what has to be done right before the cable seal gets pressed in?",
     {"all": ["Insert contact carrier", "Solder PP resistor"], "none": ["Screw grip shells", "Insulation test"]}),
    ("before_after", "on evp2 what comes directly after step 4",
     {"all": ["Press in cable seal"], "none": ["Screw grip shells", "Insert contact carrier", "Insulation test"]}),
    ("before_after", "wbd8 which ops have to be finished before op 60 can start? all of them not just the direct ones",
     {"all": ["Place door panel", "Bond viewing window", "Press hinge pins", "Fit door gasket", "Mount lock cylinder"],
      "none": ["Apply type label", "Door swing check"]}),
    ("before_after", "wallbox door: whats the next op once the hinge pins are pressed",
     {"all": ["Mount lock cylinder"], "none": ["Bond viewing window", "Fit door gasket"]}),
    ("before_after", "cin3 - what needs doing before mount sensor board",
     {"all": ["Seat DC contacts", "Solder temperature sensor"],
      "none": ["Fit rear seal", "Snap protective cap", "High-voltage test"]}),
    ("before_after", "chl5 which step is right after teh drain grommet goes in",
     {"all": ["Attach cable hook"], "none": ["Insert rubber liner", "Visual check"]}),
    ("before_after", "cin3: does soldering the temp sensor have to wait for the dc contacts to be crimped?",
     {"yes": False}),
    # times (7)
    ("times", "evp2 total time?", {"pattern": r"\b415\b"}),
    ("times", "hw long does screwing the grip shells take on the charging plug", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "wbd8 how long for bonding the window in", {"pattern": r"\b95\b"}),
    ("times", "total assembly time wallbox door", {"pattern": r"\b395\b"}),
    ("times", "time for op 60 on wbd8?", {"pattern": r"\b65\b"}),
    ("times", "cin3 soldering the ntc sensor, how many secs", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "whole cycle for cin3 if you add up all the steps?", {"pattern": r"\b405\b"}),
    # counts (6)
    ("counts", "how many steps in chl5", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "number of ops for cin3?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many different tools does the wallbox door need", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "qty of m4 screws in evp2?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "how many different part numbers does chl5 have", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "evp2 how many power contacts get crimped", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using (6)
    ("products_using", "which products use the torque driver", prods("evp2", "wbd8", "chl5", absent=["cin3"])),
    ("products_using", "what products need a seal press?", prods("evp2", "chl5", "cin3", absent=["wbd8"])),
    ("products_using", "where's the crimping tool used, which products", prods("evp2", "cin3", absent=["wbd8", "chl5"])),
    ("products_using", "which products have the m4 screws p6805 in them", prods("evp2", "wbd8", "chl5", absent=["cin3"])),
    ("products_using", "cable seal - what products is it used in?", prods("evp2", "cin3", absent=["wbd8", "chl5"])),
    ("products_using", "who uses an insulation tester? products pls", prods("evp2", "cin3", absent=["wbd8", "chl5"])),
    # loose_step (6)
    ("loose_step", "evp2 the bit where the shells get closed up and screwed, what tool?", {"all": ["torque driver"]}),
    ("loose_step", "wallbox door: when the rubber gasket is rolled in, which tool is that", {"all": ["gasket roller"]}),
    ("loose_step", "cin3 which step is the one where the cap gets clipped on", {"all": ["Snap protective cap"]}),
    ("loose_step", "holster - the step where the liner is pushed into the cavity, what tool do i use", {"all": ["seal press"]}),
    ("loose_step", "wbd8 when we stick the label on, how long is that", {"pattern": r"\b15\b"}),
    ("loose_step", "cin3 the step where the contacts get clicked into the chambers - how many seconds?", {"pattern": r"\b35\b"}),
    # part_ref (5)
    ("part_ref", "what is p6824 for", {"all": ["hinge pin"]}),
    ("part_ref", "how many of p6802 go into one evp2", {"pattern": r"\b5\b|\bfive\b"}),
    ("part_ref", "p6806 - what is it?", {"all": ["cable seal"]}),
    ("part_ref", "qty p6805 on chl5?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "which step uses part p6863", {"all": ["Solder temperature sensor"]}),
    # refuse (8)
    ("refuse", "how long does attaching the cable hook take on chl5", {"refuse": True}),
    ("refuse", "total time for the cable holster?", {"refuse": True}),
    ("refuse", "whats the torque spec for the grip shell screws on evp2", {"refuse": True}),
    ("refuse", "which supplier makes the viewing window for wbd8", {"refuse": True}),
    ("refuse", "what test voltage do we use for the cin3 high voltage test", {"refuse": True}),
    ("refuse", "what colour is the wallbox door panel", {"refuse": True}),
    ("refuse", "which glue type is in the adhesive cartridge?", {"refuse": True}),
    ("refuse", "crimp height for the dc contacts on cin3?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
