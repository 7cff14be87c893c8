"""Write questions.jsonl of the blind676 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` reads them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids):
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


SBH4_TOOLS = ["hub fixture", "arbor press", "spring tweezers", "torque driver", "spin test rig"]
BSM7_TOOLS = ["bracket nest", "snap fixture", "lever pliers", "spring hook", "harness comb",
              "torque driver", "soldering iron", "continuity tester"]
GBH9_TOOLS = ["gearbox fixture", "gear tweezers", "grease dispenser", "arbor press", "torque driver",
              "hub fixture", "spin test rig"]
TSM2_TOOLS = ["holder fixture", "snap fixture", "boot expander", "harness comb", "torque driver",
              "continuity tester"]

Q = [
    # first_last
    ("first_last", "sbh4 whats the 1st op", {"all": ["Seat hub body"]}),
    ("first_last", "last thing we do on bsm7?", {"all": ["Continuity test"]}),
    ("first_last", "gbh9 - where do we start", {"all": ["Mount gear housing"]}),
    ("first_last", "tsm2 final step pls", {"all": ["Click test"]}),
    ("first_last", "what wraps up gbh9", {"all": ["Noise test"]}),
    ("first_last", "which op kicks off the bsm7 line", {"all": ["Load mount bracket"]}),
    # product_tools
    ("product_tools", "tools for sbh4?", {"all": SBH4_TOOLS}),
    ("product_tools", "what kit do i need at the bsm7 station, all of it", {"all": BSM7_TOOLS}),
    ("product_tools", "what tools does the geared side brush hub need", {"all": GBH9_TOOLS}),
    ("product_tools", "tsm2 which tools r used", {"all": TSM2_TOOLS}),
    ("product_tools", "bsm7 - besides the torque driver what other tools", {"all": [t for t in BSM7_TOOLS if t != "torque driver"]}),
    # product_parts
    ("product_parts", "parts list sbh4", {"ids": ["p16620", "p16621", "p16622", "p16623", "p16624", "p16625"]}),
    ("product_parts", "what parts go into bsm7", {"ids": ["p16625", "p16626", "p16627", "p16628", "p16629", "p16630", "p16631"]}),
    ("product_parts", "gbh9 bom?", {"ids": ["p16623", "p16625", "p16632", "p16633", "p16634", "p16635", "p16636"]}),
    ("product_parts", "need every part no. for tsm2", {"ids": ["p16625", "p16630", "p16637", "p16638", "p16639"]}),
    # before_after
    ("before_after", "sbh4: what has to be done before the retaining cap goes on",
     {"all": ["Insert clutch spring", "Clip brush arms"], "none": ["Spin test"]}),
    ("before_after", "bsm7 what comes right after op 10",
     {"all": ["Insert microswitch", "Route wire harness"], "none": ["Continuity test", "Solder harness leads"]}),
    ("before_after", "on tsm2 can the harness get plugged in before the boot is on?", {"yes": True}),
    ("before_after", "bsm7 everything that has to be finished before we solder the leads",
     {"all": ["Load mount bracket", "Insert microswitch", "Fit actuator lever", "Hook return springs",
              "Route wire harness", "Screw bracket to chassis plate"], "none": ["Continuity test"]}),
    ("before_after", "gbh9 whats the next step after greasing",
     {"all": ["Press output shaft"], "none": ["Insert planet gears", "Mount gear housing"]}),
    ("before_after", "sbh4 which step is waiting on the brush arms being clipped",
     {"all": ["Fit retaining cap"], "none": ["Press drive bushing"]}),
    ("before_after", "tsm2 step 5 waits on what",
     {"all": ["Fit rubber boot", "Plug harness"], "none": ["Click test"]}),
    # times
    ("times", "how long's the spin test on sbh4", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "sbh4 total time start to finish?", {"pattern": r"\b330\b|\b5\.5 ?min"}),
    ("times", "bsm7 op 40 how long", {"pattern": r"\b45\b"}),
    ("times", "total cycle for bsm7 all ops added up", {"pattern": r"\b260\b"}),
    ("times", "tsm2 time to plug in the harness", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "whats the whole tsm2 build time", {"pattern": r"\b390\b|\b6\.5 ?min"}),
    ("times", "sbh4 step 2 time?", {"pattern": r"\b35\b"}),
    # counts
    ("counts", "how many steps in bsm7", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "sbh4 no. of ops?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many diff tools does gbh9 use", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "tsm2 how many part numbers", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "how many screws go in gbh9", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "qty of return springs on bsm7?", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "which products use the torque driver", {"pattern": products("SBH4", "BSM7", "GBH9", "TSM2")}),
    ("products_using", "who uses the arbor press", {"pattern": products("SBH4", "GBH9"), "none": ["BSM7", "TSM2"]}),
    ("products_using", "which builds need the continuity tester", {"pattern": products("BSM7", "TSM2"), "none": ["SBH4", "GBH9"]}),
    ("products_using", "where's p16625 used", {"pattern": products("SBH4", "BSM7", "GBH9", "TSM2")}),
    ("products_using", "p16623 goes in which products", {"pattern": products("SBH4", "GBH9"), "none": ["BSM7", "TSM2"]}),
    ("products_using", "what products take the wire harness", {"pattern": products("BSM7", "TSM2"), "none": ["SBH4", "GBH9"]}),
    # loose_step
    ("loose_step", "sbh4 the bit where the spring drops onto the bushing, which step is that", {"all": ["Insert clutch spring"]}),
    ("loose_step", "bsm7 the one where the harness gets laid in the channel - what op", {"all": ["Route wire harness"]}),
    ("loose_step", "gbh9 the step where the little gears go on their pins?", {"all": ["Insert planet gears"]}),
    ("loose_step", "tsm2 when the boot gets pulled over the plunger what tool do they use", {"all": ["boot expander"]}),
    ("loose_step", "bsm7 fastening the bracket down to the plate, what tool + how long",
     {"all": ["torque driver"], "pattern": r"\b35\b"}),
    ("loose_step", "sbh4 the wobble check, what rig is that on", {"all": ["spin test rig"]}),
    # part_ref
    ("part_ref", "what is p16634", {"all": ["gear grease"]}),
    ("part_ref", "how many p16629 on a bsm7", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p16638 whats that for", {"all": ["tact switch"]}),
    ("part_ref", "which step uses p16621", {"all": ["Press drive bushing"]}),
    ("part_ref", "p16633 qty?", {"pattern": r"\b3\b|\bthree\b"}),
    # refuse
    ("refuse", "how long does a gbh9 take total", {"refuse": True}),
    ("refuse", "gbh9 noise test how many sec", {"refuse": True}),
    ("refuse", "torque spec for the cap screws on sbh4?", {"refuse": True}),
    ("refuse", "who supplies the microswitch for bsm7", {"refuse": True}),
    ("refuse", "solder temp for the bsm7 leads?", {"refuse": True}),
    ("refuse", "whats a tsm2 cost per unit", {"refuse": True}),
    ("refuse", "tsm2 rubber boot - what material", {"refuse": True}),
    ("refuse", "sbh6 first op?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
