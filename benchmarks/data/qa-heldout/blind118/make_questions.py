"""Write questions.jsonl of the blind118 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID>` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(yes, no=()):
    """Whole-word pattern: every product in yes named, none of no."""
    neg = "".join(rf"(?!.*\b{p}\b)" for p in no)
    pos = "".join(rf"(?=.*\b{p}\b)" for p in yes)
    return {"pattern": rf"(?s)^{neg}{pos}"}


Q = [
    # first_last
    ("first_last", "PFT9 build sheet - what's the very first thing the operator does?", {"all": ["Mount fitting body"]}),
    ("first_last", "Re: PFT9 end of line. Which operation closes out the routing?", {"all": ["Leak test"]}),
    ("first_last", "VMN6 manifold: where does assembly start - which operation comes first?", {"all": ["Load manifold base"]}),
    ("first_last", "Last operation before a VMN6 manifold leaves the cell?", {"all": ["Leak test"]}),
    ("first_last", "QEV3 quick exhaust valve - which step opens the sequence?", {"all": ["Clamp valve housing"]}),
    ("first_last", "Ticket 4471 / QEV3: what do we finish the valve with?", {"all": ["Leak test"]}),
    # product_tools
    ("product_tools", "Tool crib request for PFT9: list every tool the routing calls for.",
     {"all": ["collet fixture", "O-ring cone", "arbor press", "grip ring pliers", "sealant dispenser", "seal mandrel", "leak tester"]}),
    ("product_tools", "Setting up a station for VMN6 - which tools and fixtures do I need over the whole routing?",
     {"all": ["manifold fixture", "arbor press", "gasket locating pins", "torque driver", "socket wrench", "connector pliers", "leak tester"]}),
    ("product_tools", "QEV3 kitting: what tooling is used across all of its steps?",
     {"all": ["vice fixture", "O-ring cone", "diaphragm mandrel", "torque driver", "socket wrench", "leak tester"]}),
    ("product_tools", "Re: QEV3 tooling - does any step of the quick exhaust valve use the arbor press?", {"yes": False}),
    ("product_tools", "PFT9: is the torque driver needed anywhere on the push-in fitting?", {"yes": False}),
    # product_parts
    ("product_parts", "BOM check PFT9 - give me all part numbers that go into one fitting.",
     {"ids": ["p1750", "p1751", "p1752", "p1753", "p1754", "p1755", "p1756"]}),
    ("product_parts", "Which part numbers are consumed building one VMN6 manifold?",
     {"ids": ["p1760", "p1761", "p1762", "p1763", "p1764", "p1765", "p1766", "p1767"]}),
    ("product_parts", "QEV3 material list please: every part ID used in the assembly.",
     {"ids": ["p1780", "p1781", "p1782", "p1751", "p1764", "p1766"]}),
    ("product_parts", "VMN6 - which part is the base / reference part everything gets built on?", {"ids": ["p1760"]}),
    # before_after
    ("before_after", "PFT9 release sleeve: what has to be completed (directly or indirectly) before the release sleeve can be fitted?",
     {"all": ["Mount fitting body", "Install tube O-ring", "Press release collet", "Snap grip ring"],
      "none": ["Apply thread sealant", "Fit stud seal", "Leak test"]}),
    ("before_after", "PFT9 - which operation has to wait directly on pressing the release collet?",
     {"all": ["Snap grip ring"], "none": ["Install tube O-ring", "Apply thread sealant", "Fit stud seal"]}),
    ("before_after", "PFT9 routing question: does the grip ring have to be on before the stud seal can go on?", {"yes": False}),
    ("before_after", "VMN6 op 70 (multipole plug): list everything upstream of it in the precedence, not only the direct predecessor.",
     {"all": ["Load manifold base", "Lay valve gaskets", "Mount solenoid valves"],
      "none": ["Press end plugs", "Install push-in fittings", "Mount silencers"]}),
    ("before_after", "VMN6: once the end plugs are pressed in, which operations does that directly release?",
     {"all": ["Install push-in fittings", "Mount silencers"],
      "none": ["Lay valve gaskets", "Mount solenoid valves", "Connect multipole plug"]}),
    ("before_after", "Re: VMN6 leak test - which ops are its immediate predecessors?",
     {"all": ["Install push-in fittings", "Mount silencers", "Connect multipole plug"],
      "none": ["Press end plugs", "Lay valve gaskets"]}),
    ("before_after", "QEV3: after the cover screws are torqued, what operations are still left to do?",
     {"all": ["Screw in silencer", "Leak test"],
      "none": ["Place cover", "Insert lip diaphragm", "Fit port O-rings", "Clamp valve housing"]}),
    # times
    ("times", "QEV3 step 5 - how long is allowed for it?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "Total standard time for one QEV3, all steps added up?", {"pattern": r"\b390\b|\b6\.5 min"}),
    ("times", "VMN6 op 40 cycle: what time is booked for mounting the solenoid valves?", {"pattern": r"\b140\b"}),
    ("times", "Re: VMN6 line balance - what's the summed work content of the whole manifold routing?", {"pattern": r"\b604\b"}),
    ("times", "On VMN6, how long does it take to screw the silencers in?", {"pattern": r"\b30\s*(s|sec|secs|seconds)\b"}),
    ("times", "QEV3: time for getting the lip diaphragm into the bore?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "How much time does the QEV3 leak test take?", {"pattern": r"\b120\b|\b2 min"}),
    # counts
    ("counts", "PFT9 - how many operations are on the routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "QEV3: number of steps from start to finish?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct tools does the VMN6 routing need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Count of different tools on PFT9?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "VMN6 - how many different part numbers are on the manifold?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many screws go into a single QEV3?", {"pattern": r"\b4\b|\bfour\b"}),
    # products_using
    ("products_using", "Leak tester calibration is due - which products' routings use the leak tester?", prods(["PFT9", "QEV3", "VMN6"])),
    ("products_using", "We're moving the arbor press. Which products depend on it?", prods(["PFT9", "VMN6"], ["QEV3"])),
    ("products_using", "Torque driver out for repair: what products are affected?", prods(["VMN6", "QEV3"], ["PFT9"])),
    ("products_using", "Supplier change on O-ring p1751 - where is that O-ring used?", prods(["PFT9", "QEV3"], ["VMN6"])),
    ("products_using", "Which of our products take a silencer?", prods(["VMN6", "QEV3"], ["PFT9"])),
    ("products_using", "The O-ring cone is worn - which products use one?", prods(["PFT9", "QEV3"], ["VMN6"])),
    # loose_step
    ("loose_step", "PFT9: the step where the sealing compound goes on the male thread - what tool does it use?", {"all": ["sealant dispenser"]}),
    ("loose_step", "PFT9 - what's the name of the op where the toothed steel ring gets clipped onto the collet?", {"all": ["Snap grip ring"]}),
    ("loose_step", "VMN6: for the bit where the electrical connector gets plugged onto the coil pins, which tool?", {"all": ["connector pliers"]}),
    ("loose_step", "VMN6 - when the valves get screwed down onto the gaskets, how many screws are used?", {"pattern": r"\b8\b|\beight\b"}),
    ("loose_step", "QEV3: the step where the rubber lip seal goes into the housing - what tool is that done with?", {"all": ["diaphragm mandrel"]}),
    ("loose_step", "On the QEV3, which part number gets screwed into the exhaust as the muffler?", {"ids": ["p1766"]}),
    # part_ref
    ("part_ref", "What is p1753 and which product is it in?", {"all": ["grip ring"], "pattern": r"\bPFT9\b"}),
    ("part_ref", "VMN6: how many of p1765 per manifold?", {"pattern": r"\b8\b|\beight\b"}),
    ("part_ref", "p1762 - what is it, and how many does one VMN6 take?", {"all": ["gasket"], "pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "In which operation is p1781 fitted?", {"all": ["Insert lip diaphragm"]}),
    ("part_ref", "Quantity of p1764 in one QEV3?", {"pattern": r"\b4\b|\bfour\b"}),
    # refuse
    ("refuse", "PFT9 capacity study: what is the total assembly time of one push-in fitting?", {"refuse": True}),
    ("refuse", "How many seconds does pressing the release collet take on PFT9?", {"refuse": True}),
    ("refuse", "VMN6: what torque do the solenoid valve screws get tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the solenoid valves used on VMN6?", {"refuse": True}),
    ("refuse", "What does the QEV3 cover cost per piece?", {"refuse": True}),
    ("refuse", "QEV5 - what's the first operation?", {"refuse": True}),
    ("refuse", "What's the maximum allowed leak rate in the PFT9 leak test?", {"refuse": True}),
    ("refuse", "What material is the VMN6 multipole connector housing made of?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
