"""Write questions.jsonl of the blind247 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prod(*names: str) -> str:
    """Whole-word lookahead pattern: every given product (ID or kind) must be named."""
    return "(?s)" + "".join(rf"(?=.*\b({n})\b)" for n in names)


IEC4 = "IEC4|inverter wall enclosure"
SFH8 = "SFH8|heatsink fan module"
DFA3 = "DFA3|inverter front cover"
WBX6 = "WBX6|inverter fan shroud"

Q = [
    # first_last
    ("first_last", "iec4 first op?", {"all": ["Clamp enclosure shell"]}),
    ("first_last", "what do we wrap up sfh8 with", {"all": ["Spin test"]}),
    ("first_last", "dfa3 - what do they start on", {"all": ["Lay front cover"]}),
    ("first_last", "last thing done on the wbx6 shroud?", {"all": ["Airflow test"]}),
    ("first_last", "wbx6 step one is what", {"all": ["Clamp shroud"]}),
    ("first_last", "final op on the wall enclosure IEC4 before it ships?", {"all": ["Leak test"]}),
    # product_tools
    ("product_tools", "tools needed for iec4?",
     {"all": ["enclosure fixture", "gland wrench", "torque driver", "rivet press", "gasket roller", "leak tester"]}),
    ("product_tools", "what kit do i need at the bench for the heatsink fan module",
     {"all": ["heatsink nest", "paste dispenser", "torque driver", "snap fixture", "cable tie gun", "fan test bench"]}),
    ("product_tools", "list the tools for dfa3 pls",
     {"all": ["cover fixture", "glue dispenser", "arbor press", "gasket roller", "torque driver", "inspection lamp"]}),
    ("product_tools", "wbx6 tooling, all of it",
     {"all": ["shroud fixture", "filter tool", "gland wrench", "snap fixture", "anemometer"]}),
    ("product_tools", "gotta set up a station for SFH8, which tools",
     {"all": ["heatsink nest", "paste dispenser", "torque driver", "snap fixture", "cable tie gun", "fan test bench"]}),
    # product_parts
    ("product_parts", "parts list for iec4", {"ids": ["p2480", "p2481", "p2482", "p2483", "p2484", "p2485", "p2486"]}),
    ("product_parts", "what parts go into sfh8", {"ids": ["p2483", "p2487", "p2488", "p2489", "p2490", "p2491"]}),
    ("product_parts", "dfa3 bom?", {"ids": ["p2483", "p2492", "p2493", "p2494", "p2495", "p2496"]}),
    ("product_parts", "which part numbers do i pull for the fan shroud wbx6", {"ids": ["p2481", "p2497", "p2498", "p2499"]}),
    # before_after
    ("before_after", "iec4 lay door gasket, which steps have to be done right before it",
     {"all": ["Fit gland plate", "Rivet earth stud"], "none": ["Hang front door", "Leak test"]}),
    ("before_after", "on iec4 what's directly after riveting the earth stud",
     {"all": ["Lay door gasket"], "none": ["Press cable glands", "Fit gland plate", "Leak test"]}),
    ("before_after", "everything that has to be finished before we hang the door on iec4",
     {"all": ["Clamp enclosure shell", "Press cable glands", "Fit gland plate", "Rivet earth stud", "Lay door gasket"],
      "none": ["Leak test"]}),
    ("before_after", "dfa3 keypad - what does it wait on directly",
     {"all": ["Bond display window", "Press light pipe"], "none": ["Fasten display board", "Final inspection"]}),
    ("before_after", "dfa3 can the light pipe go in before the window is bonded?", {"yes": True}),
    ("before_after", "wbx6 what can follow once the shroud is clamped",
     {"all": ["Insert dust filter", "Press cable glands"], "none": ["Airflow test"]}),
    ("before_after", "what all has to be done before the airflow test on wbx6",
     {"all": ["Clamp shroud", "Insert dust filter", "Press cable glands", "Snap filter grille"]}),
    ("before_after", "sfh8 next op after the thermal paste?",
     {"all": ["Mount fans"], "none": ["Clip finger guards", "Route fan cables", "Spin test"]}),
    # times
    ("times", "how long is step 5 on iec4", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "iec4 total time?", {"pattern": r"\b570\b|\b9\.5 ?min"}),
    ("times", "sfh8 mounting the fans, how many secs", {"pattern": r"\b70\b"}),
    ("times", "time for op 50 on sfh8", {"pattern": r"\b40\b"}),
    ("times", "whole cycle for the heatsink fan module, how long", {"pattern": r"\b250\b"}),
    ("times", "wbx6 how long to get the glands pressed in", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "wbx6 total build time", {"pattern": r"\b330\b|\b5\.5 ?min"}),
    # counts
    ("counts", "how many steps on iec4", {"pattern": r"\b7\b"}),
    ("counts", "# of ops for dfa3", {"pattern": r"\b6\b"}),
    ("counts", "how many tools does wbx6 need", {"pattern": r"\b5\b"}),
    ("counts", "sfh8 how many different parts", {"pattern": r"\b6\b"}),
    ("counts", "fan shroud wbx6, number of steps?", {"pattern": r"\b5\b"}),
    ("counts", "count of tools on the wall enclosure iec4", {"pattern": r"\b6\b"}),
    # products_using
    ("products_using", "which products use the torque driver",
     {"pattern": prod(IEC4, SFH8, DFA3), "none": ["WBX6"]}),
    ("products_using", "gasket roller - what jobs need it", {"pattern": prod(IEC4, DFA3), "none": ["SFH8", "WBX6"]}),
    ("products_using", "who uses the gland wrench", {"pattern": prod(IEC4, WBX6), "none": ["SFH8", "DFA3"]}),
    ("products_using", "snap fixture is used on which products?", {"pattern": prod(SFH8, WBX6), "none": ["IEC4", "DFA3"]}),
    ("products_using", "the M4 screws, which builds take them", {"pattern": prod(IEC4, SFH8, DFA3), "none": ["WBX6"]}),
    ("products_using", "cable glands show up in which products", {"pattern": prod(IEC4, WBX6), "none": ["SFH8", "DFA3"]}),
    # loose_step
    ("loose_step", "iec4, the bit where the foam seal gets rolled into the door groove - which step", {"all": ["Lay door gasket"]}),
    ("loose_step", "sfh8 the step where the goop goes on the pad, what tool", {"all": ["paste dispenser"]}),
    ("loose_step", "dfa3 where the window gets glued in, what's that op called", {"all": ["Bond display window"]}),
    ("loose_step", "on wbx6 sliding the filter mat in, which tool", {"all": ["filter tool"]}),
    ("loose_step", "sfh8 which step is tying down the fan wires", {"all": ["Route fan cables"]}),
    ("loose_step", "iec4 the pressure decay check, how long does it run", {"pattern": r"\b180\b|\b3 ?min"}),
    # part_ref
    ("part_ref", "what's p2485 for", {"all": ["door gasket"]}),
    ("part_ref", "how many p2489 on a sfh8", {"pattern": r"\b2\b"}),
    ("part_ref", "p2494 goes in at which step", {"all": ["Press light pipe"]}),
    ("part_ref", "qty of p2481 on wbx6?", {"pattern": r"\b2\b"}),
    ("part_ref", "what is part p2499", {"all": ["filter grille"]}),
    # refuse
    ("refuse", "torque setting for the iec4 hinge screws?", {"refuse": True}),
    ("refuse", "what test pressure do we use on the iec4 leak test", {"refuse": True}),
    ("refuse", "how long does the dfa3 final inspection take", {"refuse": True}),
    ("refuse", "rpm limit for the sfh8 spin test?", {"refuse": True}),
    ("refuse", "min airflow in m3/h on the wbx6 test", {"refuse": True}),
    ("refuse", "who supplies the axial fans", {"refuse": True}),
    ("refuse", "which glue brand goes on the dfa3 window", {"refuse": True}),
    ("refuse", "cycle time for the battery pack BPK9?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
