"""Write questions.jsonl of the blind530 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
import re
from pathlib import Path

HERE = Path(__file__).resolve().parent


def using(*ids: str) -> str:
    """A pattern matching an answer that names every product in ids as a whole word."""
    return "(?s)^" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


MNT4_TOOLS = ["housing fixture", "spring compressor", "arbor press", "wing jig", "torque driver", "hex key",
              "release tester"]
CBA8_TOOLS = ["brake fixture", "spring compressor", "arbor press", "snap fixture", "cap pliers", "torque driver"]
LST3_TOOLS = ["housing fixture", "spring compressor", "arbor press", "grease gun", "torque driver", "release tester"]
RBA5_TOOLS = ["brake fixture", "spring hook", "arbor press", "cap pliers", "width gauge", "brake test rig"]

Q = [
    # first_last
    ("first_last", "whats the very first thing I do on MNT4?", {"all": ["Clamp toe housing"]}),
    ("first_last", "last job on the carbon brake arm?", {"all": ["Fasten mounting screws"]}),
    ("first_last", "how does LST3 start", {"all": ["Mount toe body"]}),
    ("first_last", "what do we end rba5 with", {"all": ["Function test"]}),
    ("first_last", "final step for mnt4?", {"all": ["Release check"]}),
    ("first_last", "where do I begin with the retractable brake arm?", {"all": ["Clamp brake frame"]}),
    # product_tools
    ("product_tools", "which tools do I need for MNT4?", {"all": MNT4_TOOLS}),
    ("product_tools", "tools for CBA8 pls", {"all": CBA8_TOOLS}),
    ("product_tools", "what do I have to grab from the tool board to build the low-stack toe piece?",
     {"all": LST3_TOOLS}),
    ("product_tools", "list every tool rba5 uses", {"all": RBA5_TOOLS}),
    ("product_tools", "do I need a torque driver anywhere on RBA5?", {"yes": False}),
    # product_parts
    ("product_parts", "what parts go into MNT4?",
     {"ids": ["p14180", "p14181", "p14182", "p14183", "p14184", "p14185", "p14186", "p14187"]}),
    ("product_parts", "parts list for the carbon brake arm",
     {"ids": ["p14188", "p14189", "p14190", "p14191", "p14192", "p14193", "p14185"]}),
    ("product_parts", "which bits do I pick for an LST3?",
     {"ids": ["p14194", "p14181", "p14195", "p14196", "p14197", "p14185"]}),
    ("product_parts", "what is rba5 made of, part-wise", {"ids": ["p14198", "p14199", "p14191", "p14193"]}),
    # before_after
    ("before_after", "on MNT4 what has to be done right before the toe wings go on?",
     {"all": ["Insert main spring", "Press pivot pin"], "none": ["Mount AFD plate", "Set adjustment screw"]}),
    ("before_after", "mnt4: once the AFD plate is on, what's next?",
     {"all": ["Screw on cover cap"], "none": ["Fit toe wings", "Set adjustment screw"]}),
    ("before_after", "everything that must be finished before I screw the cover cap down on MNT4?",
     {"all": ["Clamp toe housing", "Insert main spring", "Press pivot pin", "Fit toe wings", "Mount AFD plate",
              "Set adjustment screw"], "none": ["Release check"]}),
    ("before_after", "cba8 - what needs doing before I clip the rubber caps on?",
     {"all": ["Fit carbon arms"], "none": ["Insert torsion spring", "Press axle pin", "Snap brake pedal"]}),
    ("before_after", "what follows the torsion spring on the carbon brake arm?",
     {"all": ["Press axle pin"], "none": ["Clip rubber caps", "Fit carbon arms"]}),
    ("before_after", "do the toe pins have to be in before greasing the jaw on LST3?", {"yes": True}),
    ("before_after", "on rba5, what comes right after pressing the axle pin in?",
     {"all": ["Clip rubber caps"], "none": ["Insert retraction spring", "Clamp brake frame"]}),
    # times
    ("times", "how long is op 40 on MNT4?", {"pattern": r"\b50\b"}),
    ("times", "total build time for one MNT4?", {"pattern": r"\b325\b|5\s*min\w*\s*(and\s*)?25"}),
    ("times", "how long does it take to get the carbon arms fitted on cba8", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "whole carbon brake arm, how many seconds all together?",
     {"pattern": r"\b280\b|4\s*min\w*\s*(and\s*)?40"}),
    ("times", "time for step 7 of CBA8?", {"pattern": r"\b90\b|1\.5\s*min"}),
    ("times", "how long to assemble an RBA5 start to finish", {"pattern": r"\b190\b|3\s*min\w*\s*(and\s*)?10"}),
    ("times", "rba5 - how long for hooking the spring in?", {"pattern": r"\b35\b"}),
    # counts
    ("counts", "how many steps in MNT4?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "number of operations on the carbon brake arm?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many different tools does LST3 need", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many part numbers are on rba5?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "how many screws go into a CBA8 in total?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "count of tools for mnt4?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "which products need the torque driver?",
     {"pattern": using("MNT4", "CBA8", "LST3"), "none": ["RBA5"]}),
    ("products_using", "where does the arbor press get used?", {"pattern": using("MNT4", "CBA8", "LST3", "RBA5")}),
    ("products_using", "who uses the cap pliers", {"pattern": using("CBA8", "RBA5"), "none": ["MNT4", "LST3"]}),
    ("products_using", "what has the main spring p14181 in it?",
     {"pattern": using("MNT4", "LST3"), "none": ["CBA8", "RBA5"]}),
    ("products_using", "which builds take M4 screws?", {"pattern": using("MNT4", "CBA8", "LST3"), "none": ["RBA5"]}),
    ("products_using", "release tester - which products go on it?",
     {"pattern": using("MNT4", "LST3"), "none": ["CBA8", "RBA5"]}),
    # loose_step
    ("loose_step", "MNT4, which step is where you wind in the screw for the release setting?",
     {"all": ["Set adjustment screw"]}),
    ("loose_step", "cba8: the step where the pedal clicks on, what's it called?", {"all": ["Snap brake pedal"]}),
    ("loose_step", "the bit where you put grease on the LST3, what tool is that?", {"all": ["grease gun"]}),
    ("loose_step", "what do I use to set how wide the arms open on rba5?", {"all": ["width gauge"]}),
    ("loose_step", "on mnt4 the slidey plate under the toe, how long does that take?", {"pattern": r"\b35\b"}),
    ("loose_step", "on the carbon brake arm, which step puts the screws through the base plate?",
     {"all": ["Fasten mounting screws"]}),
    # part_ref
    ("part_ref", "what is p14183?", {"all": ["toe wing"]}),
    ("part_ref", "how many p14193 does the RBA5 take?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p14196 - what's that?", {"all": ["grease"]}),
    ("part_ref", "which step uses p14186?", {"all": ["Set adjustment screw"]}),
    ("part_ref", "how many of p14185 go in an MNT4", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "how long does it take to build an LST3?", {"refuse": True}),
    ("refuse", "what torque do the mounting screws on the carbon brake arm get?", {"refuse": True}),
    ("refuse", "who supplies the carbon arms?", {"refuse": True}),
    ("refuse", "what DIN value do I set the adjustment screw to on MNT4?", {"refuse": True}),
    ("refuse", "what size hex key do I need?", {"refuse": True}),
    ("refuse", "how much does an RBA5 cost to make?", {"refuse": True}),
    ("refuse", "what's the first step for the heel piece?", {"refuse": True}),
    ("refuse", "how many toe pieces do we build per shift?", {"refuse": True}),
]


def main() -> None:
    from collections import Counter

    for _, text, expect in Q:
        if expect.get("refuse"):
            assert not re.search(r"\bp\d+\b", text, re.I), text
        if "pattern" in expect:
            re.compile(expect["pattern"])
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, text, expect in Q:
            f.write(json.dumps({"category": cat, "question": text, "expect": expect}, ensure_ascii=False) + "\n")
    print(len(Q), dict(Counter(c for c, _, _ in Q)))


if __name__ == "__main__":
    main()
