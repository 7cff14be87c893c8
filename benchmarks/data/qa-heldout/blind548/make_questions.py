"""Write questions.jsonl of the blind548 held-out set (run from this folder).

Expectations follow docs/ as read by `kb show <ID> --json` (times in seconds as stored).
Product lists use whole-word lookahead patterns (so DXG54 never matches a longer ID) and `none`
for the products that must not be named.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*names: str) -> str:
    return "(?s)" + "".join(rf"(?=.*\b{n}\b)" for n in names)


ALL = ("PUR58", "DXG54", "SRM38", "TFR63")


def using(*names: str) -> dict:
    return {"pattern": products(*names), "none": [p for p in ALL if p not in names]}


Q = [
    # first_last
    ("first_last", "What's the very first thing done when building a PUR58 pickup roller?", {"all": ["Clamp roller shaft"]}),
    ("first_last", "Which operation closes out the duplex gate DXG54?", {"all": ["Function test"]}),
    ("first_last", "final operation on the separation roller module SRM38?", {"all": ["Check drag torque"]}),
    ("first_last", "How does the TFR63 feed roller build start, which step is first?", {"all": ["Load feed shaft"]}),
    ("first_last", "What do we finish the tray feed roller TFR63 with?", {"all": ["Run-out check"]}),
    ("first_last", "Which step opens the DXG54 routing sheet?", {"all": ["Load gate frame"]}),
    # product_tools
    ("product_tools", "List every tool I need at the station to build PUR58.",
     {"all": ["shaft fixture", "arbor press", "tyre mounting cone", "E-ring applicator", "torque gauge"]}),
    ("product_tools", "what tooling does the DXG54 duplex gate line need?",
     {"all": ["gate nest", "arbor press", "spring hook", "snap fixture", "E-ring applicator", "torque driver",
              "cable tie gun", "gate test rig"]}),
    ("product_tools", "Which tools show up in the SRM38 work instruction?",
     {"all": ["assembly fixture", "arbor press", "spring hook", "torque driver", "torque gauge"]}),
    ("product_tools", "For costing the TFR63 cell, what tools have to be on the bench?",
     {"all": ["shaft fixture", "tyre mounting cone", "E-ring applicator", "bushing press", "dial gauge"]}),
    ("product_tools", "Does the TFR63 feed roller use the arbor press anywhere?", {"yes": False}),
    # product_parts
    ("product_parts", "Give me the part numbers on the PUR58 bill of materials.",
     {"ids": ["p14480", "p14481", "p14482", "p14483", "p14484", "p14485"]}),
    ("product_parts", "Which part numbers go into one duplex gate DXG54?",
     {"ids": ["p14484", "p14490", "p14491", "p14492", "p14493", "p14494", "p14495", "p14496"]}),
    ("product_parts", "what parts does the separation roller module consume? numbers please",
     {"ids": ["p14486", "p14487", "p14488", "p14489", "p14495", "p14497", "p14498"]}),
    ("product_parts", "Parts list for TFR63 by part number", {"ids": ["p14481", "p14484", "p14497", "p14499"]}),
    # before_after
    ("before_after", "On PUR58, what has to be finished right before the drive gear gets fitted?",
     {"all": ["Mount rubber tyres", "Insert one-way clutch"], "none": ["Spin test"]}),
    ("before_after", "What comes directly after the pivot pin goes in on DXG54?",
     {"all": ["Fit torsion spring"], "none": ["Attach solenoid", "Function test"]}),
    ("before_after", "Name every operation that must be complete, directly or indirectly, before op 50 (securing the pivot pin) on DXG54.",
     {"all": ["Load gate frame", "Insert pivot pin", "Fit torsion spring", "Snap gate flap"],
      "none": ["Attach solenoid", "Route solenoid lead", "Function test"]}),
    ("before_after", "SRM38: which steps are the immediate prerequisites for screwing on the cover plate?",
     {"all": ["Hook pressure spring", "Seat roller in bracket"], "none": ["Check drag torque"]}),
    ("before_after", "In SRM38, does the torque limiter have to be fitted before the drag torque check can be done?", {"yes": True}),
    ("before_after", "On the PUR58, does the one-way clutch have to be in before the rubber tyres can go on?", {"yes": False}),
    ("before_after", "tfr63 - what's the next step once the tyre is locked?",
     {"all": ["Press bushings"], "none": ["Run-out check", "Load feed shaft"]}),
    # times
    ("times", "How long does step 3 on PUR58 take?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "Total assembly time for one PUR58 pickup roller?", {"pattern": r"\b280\b|4 min(utes)? 40"}),
    ("times", "What's the standard time for fitting the torsion spring on the duplex gate?", {"pattern": r"\b40\b"}),
    ("times", "Add up the whole DXG54 routing for me: how many seconds per gate?", {"pattern": r"\b260\b"}),
    ("times", "how long is the run-out check on TFR63", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "If I sum every TFR63 step, what's the total in seconds?", {"pattern": r"\b225\b"}),
    ("times", "The two arbor press steps on PUR58, how much time do they take together?", {"pattern": r"\b85\b"}),
    # counts
    ("counts", "How many steps are in the DXG54 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many distinct tools does PUR58 need?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "Count the operations in the SRM38 instruction for me.", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many E-rings go into one duplex gate?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "How many different part numbers does the separation roller module SRM38 use?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "number of steps for the TFR63 tray feed roller?", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using
    ("products_using", "Which products use the arbor press?", using("PUR58", "DXG54", "SRM38")),
    ("products_using", "Where is part p14484 used, which products?", using("PUR58", "DXG54", "TFR63")),
    ("products_using", "Which of our assemblies need a torque driver?", using("DXG54", "SRM38")),
    ("products_using", "What products is the tyre mounting cone used on?", using("PUR58", "TFR63")),
    ("products_using", "which products are built with the M3 self-tapping screws", using("DXG54", "SRM38")),
    ("products_using", "The bearing bushings - which products take them?", using("SRM38", "TFR63")),
    # loose_step
    ("loose_step", "On PUR58, the step where the tyres get stretched over the hubs: what is it called and what tool does it use?",
     {"all": ["Mount rubber tyres", "tyre mounting cone"]}),
    ("loose_step", "In the duplex gate routing, what's the step called where the solenoid wire gets tied down?",
     {"all": ["Route solenoid lead"]}),
    ("loose_step", "For SRM38, what tool is used when the spring goes onto the bracket post?", {"all": ["spring hook"]}),
    ("loose_step", "How long does it take to put the E-ring on the TFR63 roller?", {"pattern": r"\b20\b"}),
    ("loose_step", "DXG54: which parts go in at the step where the solenoid gets mounted?", {"ids": ["p14494", "p14495"]}),
    ("loose_step", "PUR58, the bit where the clutch gets pressed into the gear: which tool?", {"all": ["arbor press"]}),
    # part_ref
    ("part_ref", "What is p14493?", {"all": ["gate flap"]}),
    ("part_ref", "How many of p14482 go into one PUR58?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "what's part p14498 and which product is it used in?", {"all": ["cover plate", "SRM38"]}),
    ("part_ref", "Is p14497 used in the TFR63 feed roller?", {"yes": True}),
    ("part_ref", "Which step of DXG54 uses p14496?", {"all": ["Route solenoid lead"]}),
    # refuse
    ("refuse", "What torque should the torque driver be set to on SRM38?", {"refuse": True}),
    ("refuse", "How long does the drag torque check on SRM38 take?", {"refuse": True}),
    ("refuse", "What does one PUR58 pickup roller cost?", {"refuse": True}),
    ("refuse", "Who supplies the rubber tyres?", {"refuse": True}),
    ("refuse", "What is the first step of the fuser unit FU12?", {"refuse": True}),
    ("refuse", "What's the total assembly time of the separation roller module?", {"refuse": True}),
    ("refuse", "What material is the DXG54 gate flap moulded from?", {"refuse": True}),
    ("refuse", "What Shore A hardness do the TFR63 tyres have?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
