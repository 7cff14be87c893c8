"""Write questions.jsonl of the blind315 held-out set (run from this folder).

Every expectation follows the committed documents in docs/ as `kb show` prints them
(times in seconds as stored). Products are matched as whole words.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def has(*products, without=()):
    """A pattern: every product named (whole word), none of `without`."""
    look = "".join(rf"(?=.*\b{p}\b)" for p in products)
    neg = "".join(rf"(?!.*\b{p}\b)" for p in without)
    return "(?s)^" + neg + look


Q = [
    # first_last
    ("first_last", "What's the very first thing you do when building a GRH3?", {"all": ["Press stator onto axle"]}),
    ("first_last", "Which operation closes out the DDF7 front hub motor?", {"all": ["Run test"]}),
    ("first_last", "How does the BBT6 torque sensor build start?", {"all": ["Clamp sensor sleeve"]}),
    ("first_last", "What's the last operation on GRH3 before it leaves the line?", {"all": ["Run-in test"]}),
    ("first_last", "first op for ddf7?", {"all": ["Press bearings onto axle"]}),
    ("first_last", "What do we finish the BBT6 with?", {"all": ["Calibrate sensor"]}),
    # product_tools
    ("product_tools", "Which tools do I need at hand to build GRH3?",
     {"all": ["hydraulic press", "sensor tweezers", "soldering iron", "gear fixture", "clutch press",
              "torque driver", "motor test bench"]}),
    ("product_tools", "List every tool used on the DDF7 routing.",
     {"all": ["hydraulic press", "stator fixture", "sensor tweezers", "magnet jig", "torque driver",
              "soldering iron", "motor test bench"]}),
    ("product_tools", "What tooling does the bottom-bracket sensor BBT6 call for?",
     {"all": ["sleeve fixture", "gauge applicator", "soldering iron", "hydraulic press", "dispensing gun",
              "torque calibration rig"]}),
    ("product_tools", "Is a torque driver used anywhere on BBT6?", {"yes": False}),
    ("product_tools", "Does the GRH3 build need the hydraulic press?", {"yes": True}),
    # product_parts
    ("product_parts", "What parts go into GRH3?",
     {"ids": ["p10600", "p10601", "p10602", "p10603", "p10604", "p10605", "p10606", "p10607"]}),
    ("product_parts", "Give me the full parts list for the DDF7 motor, with part numbers.",
     {"ids": ["p10608", "p10609", "p10610", "p10602", "p10611", "p10612", "p10613", "p10607", "p10614"]}),
    ("product_parts", "Which components do I have to pick for one BBT6?",
     {"ids": ["p10615", "p10616", "p10617", "p10609", "p10618"]}),
    ("product_parts", "On DDF7, which parts are fitted in the Close side covers step?", {"ids": ["p10613", "p10607"]}),
    # before_after
    ("before_after", "What has to be done directly before Close hub shell on GRH3?",
     {"all": ["Solder phase wires", "Insert freewheel clutch"], "none": ["Run-in test"]}),
    ("before_after", "Which step comes right after Mount stator on DDF7?",
     {"all": ["Fit hall sensors"], "none": ["Bond rotor magnets", "Close side covers"]}),
    ("before_after", "On the GRH3, can the planetary gears be mounted before the hall sensors are in?", {"yes": True}),
    ("before_after", "Everything that must be finished before DDF7's side covers can be closed?",
     {"all": ["Press bearings onto axle", "Mount stator", "Fit hall sensors", "Bond rotor magnets"],
      "none": ["Solder motor connector", "Run test"]}),
    ("before_after", "What happens after Pot electronics on BBT6?",
     {"all": ["Calibrate sensor"], "none": ["Press spindle bearings", "Clamp sensor sleeve"]}),
    ("before_after", "For BBT6, which step immediately precedes pressing the spindle bearings?",
     {"all": ["Solder gauge leads"], "none": ["Pot electronics", "Calibrate sensor"]}),
    ("before_after", "Once the freewheel clutch is in on GRH3, what's the next operation?",
     {"all": ["Close hub shell"], "none": ["Run-in test", "Mount planetary gears"]}),
    # times
    ("times", "How long does Solder phase wires take on GRH3?", {"pattern": r"\b120\b|\b2(\.0)?\s*min"}),
    ("times", "What's the total assembly time for GRH3, all steps added up?",
     {"pattern": r"\b605\b|\b10\s*min(ute)?s?,?\s*(and\s*)?5\s*s"}),
    ("times", "How many seconds is step 4 of DDF7?", {"pattern": r"\b300\b"}),
    ("times", "How long does the run-in on the GRH3 last?", {"pattern": r"\b180\b|\b3\s*min"}),
    ("times", "Total work content of the DDF7 in seconds?", {"pattern": r"\b840\b"}),
    ("times", "What time is allowed for closing the side covers on DDF7?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "GRH3 step 2 - how long?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    # counts
    ("counts", "How many steps are in the GRH3 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Number of operations for BBT6?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does DDF7 use?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct part numbers are on the BBT6?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many M4 shell screws go into one DDF7?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many separate part numbers does a GRH3 use?", {"pattern": r"\b8\b|\beight\b"}),
    # products_using
    ("products_using", "Which products use the hydraulic press?", {"pattern": has("grh3", "ddf7", "bbt6")}),
    ("products_using", "Which of our builds need a soldering iron?", {"pattern": has("grh3", "ddf7", "bbt6")}),
    ("products_using", "Where is the torque driver used?", {"pattern": has("grh3", "ddf7", without=("bbt6",))}),
    ("products_using", "Which products get run on the motor test bench?",
     {"pattern": has("grh3", "ddf7", without=("bbt6",))}),
    ("products_using", "What products is p10609 used in?", {"pattern": has("ddf7", "bbt6", without=("grh3",))}),
    ("products_using", "Which motors take the hall sensors p10602?",
     {"pattern": has("grh3", "ddf7", without=("bbt6",))}),
    # loose_step
    ("loose_step", "On GRH3, what tool is used for the bit where the clutch gets pushed into the carrier?",
     {"all": ["clutch press"]}),
    ("loose_step", "DDF7: which step is the one where the magnets get glued into the shell?",
     {"all": ["Bond rotor magnets"]}),
    ("loose_step", "For BBT6, what do I use to fill the pocket with potting?", {"all": ["dispensing gun"]}),
    ("loose_step", "BBT6: when the gauges get stuck onto the sleeve, what tool is that done with?",
     {"all": ["gauge applicator"]}),
    ("loose_step", "On the DDF7, how long does soldering the cable onto the connector take?",
     {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("loose_step", "What parts go in at the GRH3 step where the gears are put on the carrier pins?",
     {"ids": ["p10604"]}),
    # part_ref
    ("part_ref", "What is p10605 for?", {"all": ["freewheel clutch"]}),
    ("part_ref", "How many of p10611 go into a DDF7?", {"pattern": r"\b46\b"}),
    ("part_ref", "what is part p10618", {"all": ["potting compound"]}),
    ("part_ref", "How many p10607 does the GRH3 take?", {"pattern": r"\b6\b|\bsix\b"}),
    ("part_ref", "Which step uses p10616?", {"all": ["Bond strain gauges"]}),
    # refuse
    ("refuse", "How long does the calibration step on BBT6 take?", {"refuse": True}),
    ("refuse", "How many seconds does potting the electronics on BBT6 take?", {"refuse": True}),
    ("refuse", "What torque should the GRH3 shell screws be tightened to?", {"refuse": True}),
    ("refuse", "Which adhesive brand is used for the rotor magnets on DDF7?", {"refuse": True}),
    ("refuse", "How many GRH3 motors do we build per shift?", {"refuse": True}),
    ("refuse", "What is the rated power of the DDF7?", {"refuse": True}),
    ("refuse", "Which station is the BBT6 assembled at?", {"refuse": True}),
    ("refuse", "Who supplies the hall sensors?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
