"""Write questions.jsonl of the blind665 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*want: str, skip: tuple[str, ...] = ()) -> dict:
    """Every product of `want` named (by ID or kind, whole words), none of `skip` by ID."""
    names = {"IRB5": "inner mast roller bracket", "CRB9": "carriage roller bracket",
             "FLP6": "fork lock pin", "QFP3": "quick-release fork pin"}
    pat = "(?s)" + "".join(rf"(?=.*\b({p}|{names[p]})\b)" for p in want)
    e = {"pattern": pat}
    if skip:
        e["none"] = list(skip)
    return e


IRB5_TOOLS = ["bracket fixture", "bearing press", "soft-face mallet", "feeler gauge", "torque wrench", "grease gun"]
CRB9_TOOLS = ["bracket fixture", "bearing press", "pin driver", "soft-face mallet", "torque wrench",
              "feeler gauge", "grease gun"]
FLP6_TOOLS = ["bench vise", "pin pusher", "spring compressor", "circlip pliers", "arbor press", "torque wrench",
              "spring scale"]
QFP3_TOOLS = ["bench vise", "ball tweezers", "spring compressor", "circlip pliers", "hook spanner", "go/no-go gauge"]

Q = [
    # first_last
    ("first_last", "IRB5 first op?", {"all": ["Clamp bracket weldment"]}),
    ("first_last", "last thing done on crb9 before it leaves the stn", {"all": ["Grease side roller"]}),
    ("first_last", "flp6 - which op closes out the routing", {"all": ["Function test"]}),
    ("first_last", "QFP3 starts w/ what op", {"all": ["Clamp pin body"]}),
    ("first_last", "final op on the quick-release fork pin??", {"all": ["Release check"]}),
    ("first_last", "carriage roller bracket: what do we kick off with", {"all": ["Fix bracket casting"]}),
    # product_tools
    ("product_tools", "tools needed for irb5", {"all": IRB5_TOOLS}),
    ("product_tools", "carriage roller bracket - full tool list pls", {"all": CRB9_TOOLS}),
    ("product_tools", "FLP6 tooling, all of it", {"all": FLP6_TOOLS}),
    ("product_tools", "what tools does the quick release fork pin take", {"all": QFP3_TOOLS}),
    ("product_tools", "need to kit the stn for the inner mast roller bracket, which tools", {"all": IRB5_TOOLS}),
    # product_parts
    ("product_parts", "BOM for irb5? all pn", {"ids": ["p16440", "p16441", "p16442", "p16443", "p16444",
                                                       "p16445", "p16446", "p16447"]}),
    ("product_parts", "parts list crb9", {"ids": ["p16448", "p16449", "p16450", "p16451", "p16445", "p16447"]}),
    ("product_parts", "which parts go into the fork lock pin", {"ids": ["p16453", "p16454", "p16455", "p16457",
                                                                       "p16458", "p16456"]}),
    ("product_parts", "QFP3 part numbers needed", {"ids": ["p16459", "p16452", "p16455", "p16457", "p16456"]}),
    # before_after
    ("before_after", "irb5 op 6 bolt retaining plate - what has to be done immediately before it",
     {"all": ["Install shim pack", "Mount load roller"], "none": ["Grease and spin check"]}),
    ("before_after", "irb5: roller shaft has to be fitted before the load roller gets mounted, right?", {"yes": True}),
    ("before_after", "on crb9 what comes right after setting the roller clearance",
     {"all": ["Grease side roller"], "none": ["Bolt bracket to carriage", "Fit side roller"]}),
    ("before_after", "CRB9 everything that must be finished before fit side roller can start",
     {"all": ["Fix bracket casting", "Press needle bearing", "Insert eccentric pin"],
      "none": ["Bolt bracket to carriage", "Set roller clearance", "Grease side roller"]}),
    ("before_after", "flp6 op 60 thread pull knob, direct predecessors?",
     {"all": ["Install circlip", "Press guide bushing"], "none": ["Function test"]}),
    ("before_after", "FLP6 once the housing is clamped which ops can start straight away",
     {"all": ["Insert lock pin", "Press guide bushing"],
      "none": ["Fit compression spring", "Thread pull knob", "Function test"]}),
    ("before_after", "qfp3 next op after the detent balls go in",
     {"all": ["Insert plunger spring"], "none": ["Release check", "Clamp pin body"]}),
    # times
    ("times", "irb5 total assy time", {"pattern": r"\b435\b|\b7\.25 ?min"}),
    ("times", "how long is step 4 on IRB5", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "irb5 greasing + spin check, time?", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "CRB9 total time all ops", {"pattern": r"\b540\b|\b9 ?min"}),
    ("times", "crb9 how long to set the clearance on the roller", {"pattern": r"\b150\b|\b2\.5 ?min"}),
    ("times", "flp6 op 50 time", {"pattern": r"\b40\b"}),
    ("times", "fork lock pin sum of op times?", {"pattern": r"\b225\b|\b3\.75 ?min"}),
    # counts
    ("counts", "no. of steps irb5", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "qfp3 op count", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many diff tools on crb9", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many different parts go into FLP6", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many pn's does the irb5 routing call out", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "tool count for the quick-release fork pin", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "which products use the torque wrench", prods("IRB5", "CRB9", "FLP6", skip=("QFP3",))),
    ("products_using", "where is p16445 used", prods("IRB5", "CRB9", skip=("FLP6", "QFP3"))),
    ("products_using", "products w/ circlip pliers in the routing", prods("FLP6", "QFP3", skip=("IRB5", "CRB9"))),
    ("products_using", "grease gun - what products need it", prods("IRB5", "CRB9", skip=("FLP6", "QFP3"))),
    ("products_using", "p16456 goes into which products", prods("FLP6", "QFP3", skip=("IRB5", "CRB9"))),
    ("products_using", "who uses the bearing press", prods("IRB5", "CRB9", skip=("FLP6", "QFP3"))),
    # loose_step
    ("loose_step", "irb5 the bit where the shims go in behind the pad - what tool", {"all": ["feeler gauge"]}),
    ("loose_step", "crb9 which op is turning the eccentric to get the gap right", {"all": ["Set roller clearance"]}),
    ("loose_step", "on flp6 the op where the spring gets squeezed down over the pin, tool?",
     {"all": ["spring compressor"]}),
    ("loose_step", "qfp3 step where the balls get dropped in the cross hole - tool used", {"all": ["ball tweezers"]}),
    ("loose_step", "IRB5 pressing the bearing into the boss, how long does that take", {"pattern": r"\b45\b"}),
    ("loose_step", "crb9 bolting the bracket onto the carriage, qty of bolts", {"pattern": r"\b4\b|\bfour\b"}),
    # part_ref
    ("part_ref", "what is p16443 for", {"all": ["shim"]}),
    ("part_ref", "qty of p16445 on crb9", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "p16451 - what is it", {"all": ["eccentric pin"]}),
    ("part_ref", "how many p16452 in QFP3", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "pn p16458?", {"all": ["guide bushing"]}),
    # refuse (no part ID in any of them)
    ("refuse", "torque spec for the pull knob on flp6?", {"refuse": True}),
    ("refuse", "irb5 roller bearing - who's the supplier", {"refuse": True}),
    ("refuse", "what grease type goes in the crb9 side roller", {"refuse": True}),
    ("refuse", "qfp3 total cycle time?", {"refuse": True}),
    ("refuse", "how long does the release check take on QFP3", {"refuse": True}),
    ("refuse", "unit cost of the load roller, irb5", {"refuse": True}),
    ("refuse", "flp6 function test - min spring return force spec?", {"refuse": True}),
    ("refuse", "crb9 weld inspection criteria for the casting", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
