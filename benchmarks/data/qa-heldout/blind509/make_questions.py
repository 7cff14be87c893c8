"""Write questions.jsonl for the held-out set blind509 (written blind; see README.md).

Documents: docs/data_connector.txt (the paper's connector document, copied unchanged). It states no
times and no predecessors, so times are asked only as refusals and before/after only in document order.
"""
import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(need, avoid=()):
    """A pattern: every product in need named as a whole word, none of avoid."""
    pat = "(?s)"
    pat += "".join(rf"(?=.*\b{p}\b)" for p in need)
    pat += "".join(rf"(?!.*\b{p}\b)" for p in avoid)
    return pat


REFUSE = {"refuse": True}

Q = [
    # first_last
    ("first_last", "whats the very first thing you do on cm1?", {"all": ["Install socket part"]}),
    ("first_last", "cm16 - where does it start?", {"pattern": r"break.?off"}),
    ("first_last", "last job on cm13?", {"all": ["Withstand voltage test"]}),
    ("first_last", "Which step finishes off cm2?", {"pattern": r"air blow"}),
    ("first_last", "what do I do first when I build a cm19", {"pattern": r"carrier tape"}),
    ("first_last", "How does cm3 begin?", {"all": ["Install contact"]}),
    # product_tools
    ("product_tools", "which tools do I need for cm1?", {"all": ["electric screwdriver"]}),
    ("product_tools", "What tools are used on cm14?", {"all": ["electric screwdriver", "wrench", "withstand voltage fixture"]}),
    ("product_tools", "list the tools for cm16 please", {"all": ["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"]}),
    ("product_tools", "what gauges and equipment does cm17 call for", {"all": ["go/no-go gauge", "test fixture", "DP series"]}),
    ("product_tools", "tools for the cm18 job?", {"all": ["feeler gauge", "pneumatic press", "hand press", "continuity tester"]}),
    # product_parts
    ("product_parts", "what parts actually go into cm3?", {"ids": ["p35", "p32", "p51", "p44"]}),
    ("product_parts", "Which components make up cm12?", {"ids": ["p26", "p50", "p42"]}),
    ("product_parts", "parts list for cm13", {"ids": ["p12", "p56", "p2", "p84"]}),
    ("product_parts", "what bits get built into a cm7", {"ids": ["p29", "p8", "p13"]}),
    # before_after (document order: the document gives no predecessors)
    ("before_after", "on cm1 what comes right after the locking plate goes in?",
     {"all": ["button"], "none": ["Install screws", "Install insulation plate", "air blow"]}),
    ("before_after", "what all has to be done on cm1 before the screws get tightened?",
     {"all": ["socket part", "insulator", "wire pressing frame", "locking plate", "button", "insulation plate"],
      "none": ["air blow"]}),
    ("before_after", "what happens just before the snap fit on cm6?",
     {"all": ["check"], "none": ["laser marking", "air blow", "claw check tooling"]}),
    ("before_after", "cm14: after dipping it in the electronic oil, what's next?",
     {"all": ["socket part"], "none": ["snap-fit", "laser marking", "guide pin"]}),
    ("before_after", "Everything that needs doing on cm13 before the withstand voltage test?",
     {"all": ["laser marking", "snap-fit", "fastener", "air blow"], "pattern": r"positioning spring|threaded pin"}),
    ("before_after", "once the contacts are pressed in flush on cm8, what's still left to do?",
     {"all": ["template inspection", "air blow"], "none": ["laser marking", "install socket part"]}),
    ("before_after", "is the laser marking on cm2 done before the press-fit?", {"yes": False}),
    # times (the document states no times: refusals)
    ("times", "How long does the press-fit take on cm2?", REFUSE),
    ("times", "total cycle time for cm1?", REFUSE),
    ("times", "how many seconds is step 3 of cm6", REFUSE),
    ("times", "How long should the laser marking on cm9 take me?", REFUSE),
    ("times", "cm16 total build time in minutes?", REFUSE),
    ("times", "what's the time for snapping the insulator together on cm10", REFUSE),
    ("times", "how long do I blow air on cm19 at the end?", REFUSE),
    # counts
    ("counts", "how many steps does cm16 have?", {"pattern": r"\b28\b"}),
    ("counts", "Number of operations in cm18?", {"pattern": r"\b22\b"}),
    ("counts", "how many springs go in a cm12", {"pattern": r"\b14\b"}),
    ("counts", "how many positioning springs does cm7 take?", {"pattern": r"\b6\b"}),
    ("counts", "How many claws are fitted on cm15?", {"pattern": r"\b3\b"}),
    ("counts", "how many different part numbers are on cm13?", {"pattern": r"\b4\b"}),
    # products_using
    ("products_using", "which connectors use the foolproof base?", {"pattern": prods(["cm7", "cm10", "cm11"])}),
    ("products_using", "What products need an electric screwdriver?", {"pattern": prods(["cm1", "cm13", "cm14"])}),
    ("products_using", "where else are the M2x16 pan head screws used, which connectors?", {"pattern": prods(["cm13", "cm14"])}),
    ("products_using", "which connectors get checked with inspection plate p63?", {"pattern": prods(["cm8", "cm9"], ["cm2", "cm3"])}),
    ("products_using", "what products is p44 used in", {"pattern": prods(["cm1", "cm2", "cm3"])}),
    ("products_using", "Which connectors need a hand press?", {"pattern": prods(["cm9", "cm16", "cm18", "cm19"])}),
    # loose_step
    ("loose_step", "on cm1, what step number is it where the screws get done up?", {"pattern": r"\b8\b"}),
    ("loose_step", "what do I use to put the guide pins in on cm14?", {"all": ["wrench"]}),
    ("loose_step", "cm19 heat shrinking - what temp do I preheat to?", {"pattern": r"\b290\b"}),
    ("loose_step", "what temperature for tinning the wires on cm16?", {"pattern": r"\b420\b"}),
    ("loose_step", "On cm7, what do I check the spring direction with after it's snapped together?", {"pattern": r"\bp59\b"}),
    ("loose_step", "where exactly does the laser mark go on cm2?", {"pattern": r"5\s*(±|\+/-|\+-)\s*1"}),
    # part_ref
    ("part_ref", "what is p17?", {"pattern": r"slot screw"}),
    ("part_ref", "whats p85 for", {"all": ["CCD"]}),
    ("part_ref", "how many p27 does cm6 need altogether?", {"pattern": r"\b4\b"}),
    ("part_ref", "What is part p83?", {"all": ["electronic oil"]}),
    ("part_ref", "how many of p12 go into cm13", {"pattern": r"\b12\b"}),
    # refuse (the documents cannot answer; no part ID in the question)
    ("refuse", "what torque do the screws on cm1 get tightened to?", REFUSE),
    ("refuse", "Who supplies the rectangular insulator for cm3?", REFUSE),
    ("refuse", "how much does a cm5 cost to make?", REFUSE),
    ("refuse", "what voltage is the withstand voltage test on cm13?", REFUSE),
    ("refuse", "how many operators work on the cm8 line?", REFUSE),
    ("refuse", "What's the assembly process for cm20?", REFUSE),
    ("refuse", "what colour is the insulator on cm12?", REFUSE),
    ("refuse", "what air pressure do we use for the blow-off on cm7?", REFUSE),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")


if __name__ == "__main__":
    main()
