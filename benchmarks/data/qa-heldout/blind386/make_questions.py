"""Write questions.jsonl of the blind386 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids: str) -> str:
    """A pattern that every product ID appears as a whole word (any order, across lines)."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


GRV82_TOOLS = ["valve fixture", "cone press", "spring hook", "nut driver", "torque driver", "knob press", "leak tester"]
PZI35_TOOLS = ["assembly nest", "insertion pliers", "spring hook", "snap fixture", "crimping pliers", "spark tester"]
ESM19_TOOLS = ["assembly fixture", "ESD tweezers", "torque driver", "soldering iron", "crimping pliers",
               "snap fixture", "spark tester"]
RBV63_TOOLS = ["valve fixture", "cone press", "torque driver", "spring pliers", "open-end wrench", "knob press",
               "leak tester"]

Q = [
    # first_last
    ("first_last", "whats the first thing u do on grv82", {"all": ["Clamp valve body"]}),
    ("first_last", "last op on the pzi35 line?", {"all": ["Spark test"]}),
    ("first_last", "esm19 - which step do we start with", {"all": ["Mount module housing"]}),
    ("first_last", "rbv63 final operation", {"all": ["Leak test"]}),
    ("first_last", "how does the piezo igniter asembly begin", {"all": ["Place igniter housing"]}),
    ("first_last", "what's the very end of the electronic spark igniter build", {"all": ["Spark test"]}),
    # product_tools
    ("product_tools", "which tools do i need at the grv82 station", {"all": GRV82_TOOLS}),
    ("product_tools", "tool list for the piezo igniter pls", {"all": PZI35_TOOLS}),
    ("product_tools", "esm19 what tools r used, all of them", {"all": ESM19_TOOLS}),
    ("product_tools", "rbv63 full tooling", {"all": RBV63_TOOLS, "none": ["spring hook", "nut driver"]}),
    ("product_tools", "do we need the soldering iron for esm19 at all", {"yes": True}),
    # product_parts
    ("product_parts", "list every part number on grv82",
     {"ids": ["p11780", "p11781", "p11782", "p11783", "p11784", "p11785", "p11786"]}),
    ("product_parts", "parts for pzi35?", {"ids": ["p11787", "p11788", "p11789", "p11790", "p11791"]}),
    ("product_parts", "what parts go into the electronic spark igniter",
     {"ids": ["p11791", "p11792", "p11793", "p11794", "p11795", "p11796"]}),
    ("product_parts", "rbv63 bom",
     {"ids": ["p11781", "p11782", "p11785", "p11786", "p11797", "p11798", "p11799"]}),
    # before_after
    ("before_after", "what comes directly before the stem cap goes on, grv82",
     {"all": ["Fit return spring", "Screw in orifice"], "none": ["Press control knob", "Leak test"]}),
    ("before_after", "grv82 once the orifice is screwed in whats next",
     {"all": ["Mount stem cap"], "none": ["Press control knob", "Leak test"]}),
    ("before_after", "on grv82 can i screw the orifice in before the return spring is fitted", {"yes": True}),
    ("before_after", "rbv63: everything that must be done before press control knob, not just the direct ones",
     {"all": ["Clamp valve body", "Insert valve cone", "Mount magnet unit", "Fit return spring",
              "Attach thermocouple"], "none": ["Leak test"]}),
    ("before_after", "what does attach thermocouple wait on directly in rbv63",
     {"all": ["Mount magnet unit"], "none": ["Fit return spring", "Insert valve cone"]}),
    ("before_after", "esm19 whats the step right after soldering the battery wires",
     {"all": ["Connect ignition leads"], "none": ["Snap front cover", "Spark test"]}),
    ("before_after", "in esm19 does the circuit board have to go in before the battery holder", {"yes": False}),
    ("before_after", "pzi35 whats the step just before crimping the lead",
     {"all": ["Snap push button"], "none": ["Spark test"]}),
    # times
    ("times", "how long is step 5 on grv82", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "grv82 total time for all the steps", {"pattern": r"\b330\b|\b5\.5 ?min"}),
    ("times", "grv82 pressing the knob on how many sec", {"pattern": r"\b15\b"}),
    ("times", "time for op 30 on rbv63?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "rbv63 total assembly time, all ops added up", {"pattern": r"\b420\b|\b7(\.0)? ?min"}),
    ("times", "pzi35 how many seconds does the crimping take", {"pattern": r"\b30\b"}),
    ("times", "total cycle time piezo igniter", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    # counts
    ("counts", "how many steps grv82", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "pzi35 number of operations", {"pattern": r"\b(6|six)\b"}),
    ("counts", "how many diferent tools does esm19 use", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "how many different part numbers in rbv63", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "how many ignition leads go on one esm19", {"pattern": r"\b(4|four)\b"}),
    ("counts", "number of tools for the piezo igniter", {"pattern": r"\b(6|six)\b"}),
    # products_using
    ("products_using", "which products use the torque driver",
     {"pattern": prods("GRV82", "ESM19", "RBV63"), "none": ["PZI35"]}),
    ("products_using", "spring hook - which products is it used on",
     {"pattern": prods("GRV82", "PZI35"), "none": ["RBV63", "ESM19"]}),
    ("products_using", "crimping pliers - what products need them",
     {"pattern": prods("PZI35", "ESM19"), "none": ["GRV82", "RBV63"]}),
    ("products_using", "which products take the m4 screws p11785",
     {"pattern": prods("GRV82", "RBV63"), "none": ["PZI35", "ESM19"]}),
    ("products_using", "the ignition lead, what products is it built into",
     {"pattern": prods("PZI35", "ESM19"), "none": ["GRV82", "RBV63"]}),
    ("products_using", "tapered valve cone used in which products?",
     {"pattern": prods("GRV82", "RBV63"), "none": ["PZI35", "ESM19"]}),
    # loose_step
    ("loose_step", "grv82 the bit where the brass nozzle gets screwed into the outlet, what tool", {"all": ["nut driver"]}),
    ("loose_step", "on rbv63 when the flame failure magnet gets bolted on which step is that",
     {"all": ["Mount magnet unit"]}),
    ("loose_step", "pzi35 which part goes in when the button gets popped into the housing", {"ids": ["p11790"]}),
    ("loose_step", "esm19 where the board slides into the guides, what do i use for that", {"all": ["ESD tweezers"]}),
    ("loose_step", "rbv63 step where u thread the thermocouple in, how long", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("loose_step", "esm19 the cover snapping on at the end - whats the part", {"ids": ["p11796"]}),
    # part_ref
    ("part_ref", "what is p11783 for", {"all": ["orifice"]}),
    ("part_ref", "how many of p11791 does esm19 take", {"pattern": r"\b(4|four)\b"}),
    ("part_ref", "p11798 what is it", {"all": ["magnet unit"]}),
    ("part_ref", "which step uses p11789", {"all": ["Fit hammer spring"]}),
    ("part_ref", "qty of p11785 on rbv63", {"pattern": r"\b(2|two)\b"}),
    # refuse
    ("refuse", "how long does an esm19 take to build", {"refuse": True}),
    ("refuse", "what torque do the stem cap screws get on grv82", {"refuse": True}),
    ("refuse", "who supplies the piezo element", {"refuse": True}),
    ("refuse", "what colour is the control knob on grv82", {"refuse": True}),
    ("refuse", "how much does one rbv63 cost", {"refuse": True}),
    ("refuse", "how long is the soldering step on esm19", {"refuse": True}),
    ("refuse", "whats the part number of the grease for the valve cone", {"refuse": True}),
    ("refuse", "which product uses the hot air gun", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, expect in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": expect}, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
