"""Write questions.jsonl of the blind563 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID>` prints them (times in seconds).
"""

import json
import re
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*yes: str) -> str:
    """A pattern that matches only when every product ID appears as a whole word (any order)."""
    return "(?s)" + "".join(rf"(?=.*\b{p.lower()}\b)" for p in yes)


Q = [
    # first_last 6
    ("first_last", "What's the very first thing you do on TWB4?", {"all": ["Clamp wall plate"]}),
    ("first_last", "how does the TSB3 swivel bracket job finish?", {"all": ["Swivel test"]}),
    ("first_last", "First op on the thermostat knob TKN8?", {"all": ["Load knob body"]}),
    ("first_last", "what's the final step on tkn8", {"all": ["Click test"]}),
    ("first_last", "Where do I start with the TDK6 dial knob?", {"all": ["Mount dial shell"]}),
    ("first_last", "And the last job on TDK6, what is it?", {"all": ["torque check"]}),
    # product_tools 5
    ("product_tools", "What tools do I need for the TWB4 wall bracket?",
     {"all": ["bracket fixture", "insert press", "rubber mallet", "hex key", "rosette press", "counting scale",
              "go/no-go gauge"]}),
    ("product_tools", "which tools get used on TSB3",
     {"all": ["bracket fixture", "grease brush", "arbor press", "washer guide", "circlip pliers", "hex key",
              "torque gauge"]}),
    ("product_tools", "tools for tkn8?",
     {"all": ["knob nest", "insert press", "snap fixture", "pad printer", "spring tweezers", "hex key",
              "test spindle"]}),
    ("product_tools", "What should I have on the bench, tool-wise, to build a TDK6?",
     {"all": ["dial fixture", "insert press", "arbor press", "spring tweezers", "snap fixture", "torque gauge"]}),
    ("product_tools", "Do I need a hex key for the dial knob TDK6?", {"yes": False}),
    # product_parts 4
    ("product_parts", "What parts go into TWB4?",
     {"ids": ["p14720", "p14721", "p14722", "p14723", "p14724", "p14725", "p14726", "p14727"]}),
    ("product_parts", "list all the parts for the swivel bracket TSB3 please",
     {"ids": ["p14723", "p14724", "p14728", "p14729", "p14730", "p14731", "p14732"]}),
    ("product_parts", "Which parts does the TKN8 knob use?",
     {"ids": ["p14724", "p14733", "p14734", "p14735", "p14736", "p14737"]}),
    ("product_parts", "what bits make up a TDK6?",
     {"ids": ["p14734", "p14736", "p14737", "p14738", "p14739"]}),
    # before_after 7
    ("before_after", "On TWB4, what has to be finished right before the cover rosette goes on?",
     {"all": ["Press threaded inserts", "Mount rail clamp"], "none": ["Bag wall fixings", "Final inspection"]}),
    ("before_after", "TWB4: what comes after bagging the fixings?",
     {"all": ["Final inspection"], "none": ["Press threaded inserts", "Fit stand-off tube"]}),
    ("before_after", "Everything that must be done before the centre cap can be pressed into TKN8?",
     {"all": ["Load knob body", "Press brass insert", "Clip pointer ring", "Pad-print scale",
              "Insert detent spring", "Drive grub screw"], "none": ["Click test"]}),
    ("before_after", "in tkn8, what follows once the brass insert is pressed in?",
     {"all": ["Insert detent spring"], "none": ["Clip pointer ring", "Pad-print scale"]}),
    ("before_after", "what do I do just before the circlip on TSB3?",
     {"all": ["Fit friction washers"], "none": ["Attach rail clamp", "Swivel test"]}),
    ("before_after", "Can I fit the detent springs on TDK6 before the brass insert is pressed in?", {"yes": False}),
    ("before_after", "On TDK6, which step has to wait for the scale disc to be in?",
     {"all": ["Close centre cap"], "none": ["Fit detent springs", "Press brass insert", "Mount dial shell"]}),
    # times 7
    ("times", "How long does step 4 of TWB4 take?", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "total time for the TWB4 bracket?", {"pattern": r"\b310\b|\b5 ?min(utes)?,? (and )?10 ?s"}),
    ("times", "How long is the final check on TWB4?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "how long does greasing the pin take on the swivel bracket TSB3", {"pattern": r"\b20\b"}),
    ("times", "What's the whole assembly time of TSB3?", {"pattern": r"\b225\b|\b3 ?min(utes)?,? (and )?45 ?s"}),
    ("times", "TKN8 op 40, how many seconds?", {"pattern": r"\b45\b"}),
    ("times", "How long does a TKN8 knob take to put together in total?",
     {"pattern": r"\b200\b|\b3 ?min(utes)?,? (and )?20 ?s"}),
    # counts 6
    ("counts", "How many steps are there in TWB4?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many operations on the TKN8 routing sheet", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many steps has the TDK6 instruction got?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does TKN8 need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many wood screws go in the TWB4 fixing bag?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "how many different part numbers are on TWB4?", {"pattern": r"\b8\b|\beight\b"}),
    # products_using 6
    ("products_using", "Which products use the insert press?",
     {"pattern": prods("TWB4", "TKN8", "TDK6"), "none": ["TSB3"]}),
    ("products_using", "where's the hex key needed?",
     {"pattern": prods("TWB4", "TSB3", "TKN8"), "none": ["TDK6"]}),
    ("products_using", "Which products need part p14724?",
     {"pattern": prods("TWB4", "TSB3", "TKN8"), "none": ["TDK6"]}),
    ("products_using", "which of our products use the spring tweezers",
     {"pattern": prods("TKN8", "TDK6"), "none": ["TWB4", "TSB3"]}),
    ("products_using", "What gets built with the arbor press?",
     {"pattern": prods("TSB3", "TDK6"), "none": ["TWB4", "TKN8"]}),
    ("products_using", "Which brackets have the rail clamp in them?",
     {"pattern": prods("TWB4", "TSB3"), "none": ["TKN8", "TDK6"]}),
    # loose_step 6
    ("loose_step", "On TWB4, what do I use to knock the tube onto the plate?", {"all": ["rubber mallet"]}),
    ("loose_step", "TSB3: which tool for putting the little clip into the groove on the pin?",
     {"all": ["circlip pliers"]}),
    ("loose_step", "in TKN8, which step is the one where the numbers get printed on?",
     {"pattern": r"pad-? ?print"}),
    ("loose_step", "what part goes in at the clicky spring bit on tkn8?", {"ids": ["p14736"]}),
    ("loose_step", "TDK6, what do I push the printed disc in with?", {"all": ["arbor press"]}),
    ("loose_step", "Which TWB4 step is it where the plugs and screws get bagged up?",
     {"all": ["Bag wall fixings"]}),
    # part_ref 5
    ("part_ref", "what is p14731?", {"all": ["friction washer"]}),
    ("part_ref", "how many p14721 go into one TWB4?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which step uses p14735?", {"all": ["Clip pointer ring"]}),
    ("part_ref", "What's p14739 for?", {"all": ["scale disc"]}),
    ("part_ref", "p14726, which product is that in?", {"pattern": prods("TWB4"), "none": ["TSB3", "TKN8", "TDK6"]}),
    # refuse 8
    ("refuse", "How long does it take to build a TDK6?", {"refuse": True}),
    ("refuse", "What's the step time for setting the end stops on TDK6?", {"refuse": True}),
    ("refuse", "What torque do I tighten the grub screw to on the swivel bracket?", {"refuse": True}),
    ("refuse", "What colour is the TKN8 knob?", {"refuse": True}),
    ("refuse", "Who supplies the wall plugs for TWB4?", {"refuse": True}),
    ("refuse", "Which grease goes on the TSB3 pivot pin?", {"refuse": True}),
    ("refuse", "What friction torque does TSB3 have to reach in the swivel test?", {"refuse": True}),
    ("refuse", "How do you put together the towel warmer heating element?", {"refuse": True}),
]


def main() -> None:
    for cat, q, exp in Q:
        assert cat != "refuse" or not re.search(r"\bp\d+\b", q, re.I), q
        if "pattern" in exp:
            re.compile(exp["pattern"])
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    counts: dict[str, int] = {}
    for cat, _, _ in Q:
        counts[cat] = counts.get(cat, 0) + 1
    print(len(Q), counts)


if __name__ == "__main__":
    main()
