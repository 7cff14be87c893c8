"""Write questions.jsonl of the blind271 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


TMK3_TOOLS = ["tube fixture", "insertion press", "ESD tweezers", "crimping pliers", "arbor press",
              "torque driver", "limit setting tool", "motor test bench"]
RBK8_TOOLS = ["bracket fixture", "arbor press", "riveting tool", "pin pusher", "clip pliers", "torque driver",
              "pull tester"]
WBM4_TOOLS = ["housing nest", "insertion press", "soldering iron", "crimping pliers", "ESD tweezers",
              "torque driver", "test remote"]
TMK3_PARTS = ["p5940", "p5941", "p5942", "p5943", "p5944", "p5945", "p5946"]
RBK8_PARTS = ["p5945", "p5947", "p5948", "p5949", "p5950", "p5951", "p5952", "p5953"]
WBM4_PARTS = ["p5943", "p5954", "p5955", "p5956", "p5957", "p5958", "p5959"]

Q = [
    # first_last
    ("first_last", "What's the first thing done on the TMK3?", {"all": ["Clamp motor tube"]}),
    ("first_last", "Which operation finishes off the RBK8 bracket?", {"all": ["Pull test"]}),
    ("first_last", "How does the WBM4 assembly start?", {"all": ["Place battery housing"]}),
    ("first_last", "last step on the battery blind motor?", {"all": ["Pair remote"]}),
    ("first_last", "What do we end the tubular motor TMK3 with?", {"all": ["Load run test"]}),
    ("first_last", "RBK8 - what do we begin with?", {"all": ["Load bracket plate"]}),
    # product_tools
    ("product_tools", "Which tools do I need to build a TMK3?", {"all": TMK3_TOOLS}),
    ("product_tools", "List every tool used on the roller blind bracket.", {"all": RBK8_TOOLS}),
    ("product_tools", "what tooling does WBM4 take", {"all": WBM4_TOOLS}),
    ("product_tools", "If one cell builds both RBK8 and WBM4, which tools must it have?",
     {"all": sorted(set(RBK8_TOOLS) | set(WBM4_TOOLS))}),
    ("product_tools", "Which tools do the TMK3 and the WBM4 have in common?",
     {"all": ["insertion press", "ESD tweezers", "crimping pliers", "torque driver"],
      "none": ["arbor press", "soldering iron", "tube fixture", "housing nest", "test remote", "motor test bench"]}),
    # product_parts
    ("product_parts", "Which parts go into the TMK3?", {"ids": TMK3_PARTS}),
    ("product_parts", "Give me the parts list for RBK8.", {"ids": RBK8_PARTS}),
    ("product_parts", "What parts does the battery blind motor use?", {"ids": WBM4_PARTS}),
    ("product_parts", "I need to kit one TMK3 and one WBM4 - which part numbers do I pick?",
     {"ids": sorted(set(TMK3_PARTS) | set(WBM4_PARTS))}),
    # before_after
    ("before_after", "What has to be done on the TMK3 before the head end cap gets screwed on?",
     {"all": ["Clamp motor tube", "Insert gear motor", "Fit limit switch module", "Crimp power leads",
              "Press drive adapter"], "none": ["Set end limits", "Load run test"]}),
    ("before_after", "On RBK8, what comes right after pressing the bearing bush?",
     {"all": ["Insert locking pin"], "none": ["Snap safety clip", "Mount wall plate", "Pull test", "Rivet clip spring"]}),
    ("before_after", "Which steps feed straight into mounting the wall plate on the RBK8?",
     {"all": ["Rivet clip spring", "Snap safety clip"], "none": ["Pull test"]}),
    ("before_after", "Does fitting the limit switch module on TMK3 have to wait for the gear motor to go in?",
     {"yes": False}),
    ("before_after", "TMK3: once the drive adapter is pressed on, which operations still follow from it?",
     {"all": ["Screw head end cap", "Set end limits", "Load run test"],
      "none": ["Crimp power leads", "Fit limit switch module", "Clamp motor tube"]}),
    ("before_after", "What's done just before the housing gets closed on the WBM4?",
     {"all": ["Fit radio receiver"], "none": ["Pair remote"]}),
    ("before_after", "Which RBK8 steps depend on the clip spring being riveted first?",
     {"all": ["Mount wall plate", "Pull test"], "none": ["Insert locking pin", "Snap safety clip", "Press bearing bush"]}),
    # times
    ("times", "How long does inserting the gear motor take on TMK3?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "total assembly time for a TMK3?", {"pattern": r"\b585\b|\b9\.75 min|\b9 min(utes)? (and )?45"}),
    ("times", "What's the time for step 3 of the RBK8?", {"pattern": r"\b35\b"}),
    ("times", "How many seconds is the pull test on the bracket?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "Add up the RBK8 step times for me.", {"pattern": r"\b213\b"}),
    ("times", "How long does setting the end stops take on the TMK3?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "If we build one TMK3 and one RBK8, how much work time is that altogether?",
     {"pattern": r"\b798\b|\b13\.3 min"}),
    # counts
    ("counts", "How many steps does the TMK3 have?", {"pattern": r"\b8\b"}),
    ("counts", "number of operations on WBM4?", {"pattern": r"\b7\b"}),
    ("counts", "How many different tools does the RBK8 line need?", {"pattern": r"\b7\b"}),
    ("counts", "How many M4 screws go into one RBK8?", {"pattern": r"\b2\b"}),
    ("counts", "How many different part numbers are on the WBM4?", {"pattern": r"\b7\b"}),
    ("counts", "Counting TMK3, RBK8 and WBM4 together, how many steps is that?", {"pattern": r"\b22\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?", {"pattern": both("TMK3", "RBK8", "WBM4")}),
    ("products_using", "Where do we need the arbor press?", {"pattern": both("TMK3", "RBK8"), "none": ["WBM4"]}),
    ("products_using", "Which products need the crimping pliers?",
     {"pattern": both("TMK3", "WBM4"), "none": ["RBK8"]}),
    ("products_using", "What products are the M4 screws p5945 used in?",
     {"pattern": both("TMK3", "RBK8"), "none": ["WBM4"]}),
    ("products_using", "which products take part p5943", {"pattern": both("TMK3", "WBM4"), "none": ["RBK8"]}),
    ("products_using", "Which of our products need ESD tweezers?", {"pattern": both("TMK3", "WBM4"), "none": ["RBK8"]}),
    # loose_step
    ("loose_step", "On the RBK8, which step is the one where the pin gets pushed through the bush?",
     {"all": ["Insert locking pin"]}),
    ("loose_step", "TMK3: what's the step where the wires get their terminals put on?", {"all": ["Crimp power leads"]}),
    ("loose_step", "Which WBM4 operation is the USB-C socket soldering?", {"all": ["Solder charging socket"]}),
    ("loose_step", "Which step on the TMK3 programs the top and bottom stop positions?", {"all": ["Set end limits"]}),
    ("loose_step", "What tool is used when the safety clip gets snapped on at RBK8?", {"all": ["clip pliers"]}),
    ("loose_step", "What do we use in the WBM4 step where the receiver board is clipped in?", {"all": ["ESD tweezers"]}),
    # part_ref
    ("part_ref", "What is p5951 for?", {"all": ["locking pin"]}),
    ("part_ref", "How many of p5959 does a WBM4 need?", {"pattern": r"\b3\b"}),
    ("part_ref", "what's part p5944", {"all": ["drive adapter"]}),
    ("part_ref", "How many p5943 go into one TMK3?", {"pattern": r"\b4\b"}),
    ("part_ref", "In which step is p5950 used, and on what product?", {"all": ["Rivet clip spring", "RBK8"]}),
    # refuse
    ("refuse", "How long does it take to assemble a WBM4?", {"refuse": True}),
    ("refuse", "What torque are the TMK3 end cap screws tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the gear motor for the TMK3?", {"refuse": True}),
    ("refuse", "What does a finished RBK8 bracket weigh?", {"refuse": True}),
    ("refuse", "What's the unit cost of the battery blind motor?", {"refuse": True}),
    ("refuse", "What supply voltage does the TMK3 motor run on?", {"refuse": True}),
    ("refuse", "How many RBK8 brackets do we make per shift?", {"refuse": True}),
    ("refuse", "Which operator is certified to do the pull test?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
