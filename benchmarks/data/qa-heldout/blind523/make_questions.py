"""Write questions.jsonl of the blind523 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` reads them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(users, others):
    pat = "(?s)" + "".join(rf"(?=.*\b{u}\b)" for u in users)
    return {"pattern": pat, "none": others}


SRL2_TOOLS = ["rail fixture", "bolt guide", "spring hook", "arbor press", "torque driver", "force gauge"]
CBL8_TOOLS = ["brake fixture", "arbor press", "spring hook", "torque driver", "label applicator", "brake test rig"]
CSL6_TOOLS = ["assembly fixture", "plunger guide", "spring hook", "arbor press", "clip pliers", "force gauge"]
RHL5_TOOLS = ["rail fixture", "arbor press", "spring tweezers", "sleeve mandrel", "torque driver", "force gauge"]

Q = [
    # first_last
    ("first_last", "what do we kick off srl2 with", {"all": ["Clamp latch housing"]}),
    ("first_last", "last op on the caster brake lock?", {"all": ["Brake hold test"]}),
    ("first_last", "csl6 - whats step one", {"all": ["Clamp swivel housing"]}),
    ("first_last", "what's the final thing done on csl6 before it ships", {"all": ["Swivel lock check"]}),
    ("first_last", "rhl5 where do i start", {"all": ["Mount rail bracket"]}),
    ("first_last", "how does rhl5 end, last step pls", {"all": ["Height latch test"]}),
    # product_tools
    ("product_tools", "tools needed for srl2?", {"all": SRL2_TOOLS}),
    ("product_tools", "what kit do i need to set up for cbl8", {"all": CBL8_TOOLS}),
    ("product_tools", "list all tools on the caster swivel lock", {"all": CSL6_TOOLS}),
    ("product_tools", "rhl5 tooling - everything pls", {"all": RHL5_TOOLS}),
    ("product_tools", "which tools does the side rail latch job use", {"all": SRL2_TOOLS}),
    # product_parts
    ("product_parts", "full parts list srl2", {"ids": ["p14060", "p14061", "p14062", "p14063", "p14064", "p14065", "p14066"]}),
    ("product_parts", "what parts go into cbl8", {"ids": ["p14064", "p14065", "p14067", "p14068", "p14069", "p14070", "p14071", "p14072"]}),
    ("product_parts", "parts for the caster swivel lock?", {"ids": ["p14062", "p14073", "p14074", "p14075", "p14076"]}),
    ("product_parts", "need the bom for rhl5, all part numbers", {"ids": ["p14062", "p14065", "p14077", "p14078", "p14079"]}),
    # before_after
    ("before_after", "srl2: what has to be done right before the cover plate gets screwed on",
     {"all": ["Fit bolt springs", "Mount release lever"], "none": ["Latch force test"]}),
    ("before_after", "on srl2 what comes straight after pressing the pivot pin",
     {"all": ["Mount release lever"], "none": ["Insert latch bolt", "Fit bolt springs"]}),
    ("before_after", "everything that has to be finished before the latch force test on srl2",
     {"all": ["Clamp latch housing", "Insert latch bolt", "Fit bolt springs", "Press pivot pin",
              "Mount release lever", "Screw cover plate"]}),
    ("before_after", "cbl8 op 60 - which ops feed into it directly",
     {"all": ["Fit brake shoe", "Hook return spring", "Press pedal pivot"],
      "none": ["Stick pedal label", "Brake hold test"]}),
    ("before_after", "brake cam's in on cbl8, whats next",
     {"all": ["Fit brake shoe", "Hook return spring"], "none": ["Press pedal pivot", "Brake hold test"]}),
    ("before_after", "csl6 what do i need done before pressing the detent ring",
     {"all": ["Clamp swivel housing"], "none": ["Insert lock plunger", "Fit plunger spring", "Snap retaining clips"]}),
    ("before_after", "rhl5 grip sleeve is slid on - what do i do next",
     {"all": ["Screw grip sleeve"], "none": ["Insert detent pin", "Fit pin spring"]}),
    # times
    ("times", "how long is step 4 on srl2", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "srl2 total time?", {"pattern": r"\b410\b"}),
    ("times", "how long does screwing the cover plate take on the side rail latch", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "secs to hook the return spring on cbl8?", {"pattern": r"\b35\b"}),
    ("times", "whole caster brake lock, how long start to finish", {"pattern": r"\b345\b"}),
    ("times", "rhl5 total build time", {"pattern": r"\b330\b"}),
    ("times", "time for sliding the grip sleeve on rhl5", {"pattern": r"\b20\b"}),
    # counts
    ("counts", "how many steps is srl2", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "no. of ops on cbl8?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many diff tools does csl6 need", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many different parts in rhl5", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "how many m4 screws go in a cbl8", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "rhl5 step count", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "which products use the arbor press", prods(["srl2", "cbl8", "csl6", "rhl5"], [])),
    ("products_using", "who else needs the rail fixture", prods(["srl2", "rhl5"], ["CBL8", "CSL6"])),
    ("products_using", "spring hook - which jobs use it", prods(["srl2", "cbl8", "csl6"], ["RHL5"])),
    ("products_using", "what products take the m4 screws p14065", prods(["srl2", "cbl8", "rhl5"], ["CSL6"])),
    ("products_using", "pivot pin p14064 goes in which products", prods(["srl2", "cbl8"], ["CSL6", "RHL5"])),
    ("products_using", "force gauge is needed on which builds", prods(["srl2", "csl6", "rhl5"], ["CBL8"])),
    # loose_step
    ("loose_step", "srl2 the bit where the springs go in behind the bolt - which step",
     {"all": ["Fit bolt springs"]}),
    ("loose_step", "cbl8 where the pedal gets pinned on, whats that op called", {"all": ["Press pedal pivot"]}),
    ("loose_step", "csl6 the clip step, what tool", {"all": ["clip pliers"]}),
    ("loose_step", "rhl5 when the pin gets pushed into the bracket - what tool do they use", {"all": ["arbor press"]}),
    ("loose_step", "which tool for the sticker on cbl8", {"all": ["label applicator"]}),
    ("loose_step", "srl2 hanging the lever on the pin is which step no.",
     {"all": ["Mount release lever"], "pattern": r"\b5\b"}),
    # part_ref
    ("part_ref", "what's p14069 for", {"all": ["brake shoe"]}),
    ("part_ref", "how many p14076 on a csl6", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p14062 what is it", {"all": ["compression spring"]}),
    ("part_ref", "qty of p14065 in rhl5?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "p14077 whats that part", {"all": ["rail bracket"]}),
    # refuse
    ("refuse", "how long does csl6 take in total", {"refuse": True}),
    ("refuse", "what torque do the m4 screws on srl2 get", {"refuse": True}),
    ("refuse", "who supplies the brake shoes for cbl8", {"refuse": True}),
    ("refuse", "whats the spec release force on the srl2 latch test", {"refuse": True}),
    ("refuse", "how many beds do we build a shift", {"refuse": True}),
    ("refuse", "which grease for the plunger bore on csl6", {"refuse": True}),
    ("refuse", "what colour is the cbl8 pedal label", {"refuse": True}),
    ("refuse", "price of the torque driver?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    print(len(Q))
