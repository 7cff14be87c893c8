"""Write questions.jsonl of the blind593 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
Products: RCH3 (hose reel crank handle, .md), BSI6 (brass swivel inlet, .xlsx), QCH9 (quick-release
crank handle, prose .txt, document order), SIE2 (swivel inlet elbow, .pdf, no times).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids):
    """A pattern that matches when every product ID appears as a whole word."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


def pair(a, b):
    """Both numbers (or words), in either order, as whole words."""
    return rf"(?s)\b({a})\b.*\b({b})\b|\b({b})\b.*\b({a})\b"


def near(*pairs):
    """Each (product ID, number) pair appears within 40 characters on one line, in either order."""
    looks = []
    for pid, num in pairs:
        looks.append(rf"(?=.*(\b{pid}\b[^\n]{{0,40}}\b({num})\b|\b({num})\b[^\n]{{0,40}}\b{pid}\b))")
    return "(?s)" + "".join(looks)


RCH3_TOOLS = ["handle fixture", "arbor press", "torque driver", "grip mandrel", "snap fixture", "spin gauge"]
BSI6_TOOLS = ["soft-jaw vice", "O-ring cone", "spindle press", "torque driver", "circlip pliers", "strap wrench",
              "leak test rig", "capping tool"]
QCH9_TOOLS = ["hinge fixture", "spring tweezers", "arbor press", "grip mandrel", "torque driver", "snap fixture",
              "fold test gauge"]
SIE2_TOOLS = ["elbow fixture", "O-ring cone", "insertion pin", "circlip pliers", "capping tool", "leak test rig"]

RCH3_PARTS = ["p15220", "p15221", "p15222", "p15223", "p15224", "p15225", "p15226"]
BSI6_PARTS = ["p15227", "p15228", "p15229", "p15230", "p15231", "p15232", "p15235"]
QCH9_PARTS = ["p15236", "p15237", "p15238", "p15239", "p15221", "p15224", "p15225"]

Q = [
    # first_last (6)
    ("first_last", "What's the very first job on the RCH3 hose reel crank handle?", {"all": ["Clamp crank arm"]}),
    ("first_last", "Which operation closes out the BSI6 routing?", {"all": ["Cap inlet"]}),
    ("first_last", "quick-release crank handle QCH9: where does assembly start?", {"all": ["Clamp folding arm"]}),
    ("first_last", "What's the last thing we do on a swivel inlet elbow?", {"all": ["Pressure test"]}),
    ("first_last", "For RCH3 and QCH9, what's the final operation on each of them?",
     {"all": ["Spin test", "Fold test"]}),
    ("first_last", "Which steps open the SIE2 and the BSI6 processes?",
     {"all": ["Clamp elbow body", "Load inlet body"]}),

    # product_tools (5)
    ("product_tools", "Which tools does the RCH3 crank handle need, start to finish?", {"all": RCH3_TOOLS}),
    ("product_tools", "List every piece of equipment used on the brass swivel inlet.", {"all": BSI6_TOOLS}),
    ("product_tools", "What tools should I stage at the cell for SIE2 elbows?",
     {"all": SIE2_TOOLS, "none": ["strap wrench", "spindle press", "torque driver"]}),
    ("product_tools", "tool list for QCH9 please", {"all": QCH9_TOOLS}),
    ("product_tools", "Which tools do the two crank handles, RCH3 and QCH9, have in common?",
     {"all": ["arbor press", "torque driver", "grip mandrel", "snap fixture"],
      "none": ["handle fixture", "spin gauge", "hinge fixture", "spring tweezers", "fold test gauge"]}),

    # product_parts (4)
    ("product_parts", "Which part numbers go into an RCH3?", {"ids": RCH3_PARTS}),
    ("product_parts", "Give me the full parts list for the quick-release crank handle.", {"ids": QCH9_PARTS}),
    ("product_parts", "What parts are consumed building one BSI6 swivel inlet?", {"ids": BSI6_PARTS}),
    ("product_parts", "Which parts do BSI6 and SIE2 share?", {"ids": ["p15229", "p15231", "p15235"]}),

    # before_after (7)
    ("before_after", "On RCH3, what has to be finished immediately before the end cap gets snapped on?",
     {"all": ["Drive set screws", "Fit grip sleeve"], "none": ["Spin test", "Clamp crank arm"]}),
    ("before_after", "BSI6: once the leak test is passed, what's next?",
     {"all": ["Cap inlet"], "none": ["Fit swivel nut"]}),
    ("before_after", "Everything that has to be done on the BSI6 before the swivel nut can go on?",
     {"all": ["Load inlet body", "Fit spindle O-rings", "Insert swivel spindle", "Screw hose connector",
              "Set circlip"], "none": ["Leak test", "Cap inlet"]}),
    ("before_after", "In the SIE2 instruction, which step follows fitting the inlet O-ring?",
     {"all": ["Secure circlip"], "none": ["Insert flow restrictor", "Pressure test"]}),
    ("before_after", "On RCH3, does the hub insert have to be pressed before the grip axle goes in?",
     {"yes": False}),
    ("before_after", "What gets done ahead of pressing the hinge pin on QCH9?",
     {"all": ["Clamp folding arm", "Insert button spring", "Fit release button"],
      "none": ["Fit grip sleeve", "Fold test", "Snap end cap"]}),
    ("before_after", "Once the spindle O-rings are on a BSI6, which later operations depend on that step?",
     {"all": ["Insert swivel spindle", "Set circlip", "Fit swivel nut", "Leak test", "Cap inlet"],
      "none": ["Screw hose connector", "Load inlet body"]}),

    # times (7)
    ("times", "How long is step 3 on the RCH3?", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "Total assembly time for one brass swivel inlet?",
     {"pattern": r"\b340\b|\b5 ?min(utes?)?,? (and )?40"}),
    ("times", "How much time does the fold test eat up on QCH9?", {"pattern": r"\b150\b|\b2\.5 ?min"}),
    ("times", "BSI6 op 20 - how many seconds is that?", {"pattern": r"\b50\b"}),
    ("times", "How long does pressing the hub insert take on the hose reel crank handle?",
     {"pattern": r"\b45\b"}),
    ("times", "Fitting the grip sleeve: how long on RCH3 versus on QCH9?", {"pattern": pair("35", "40")}),
    ("times", "Which crank handle takes longer to assemble overall, RCH3 or QCH9?",
     {"all": ["QCH9"], "pattern": pair("370", "305")}),

    # counts (6)
    ("counts", "How many steps does the RCH3 have?", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "How many operations on BSI6, and how many on SIE2?", {"pattern": pair("8|eight", "6|six")}),
    ("counts", "How many different tools does the brass swivel inlet call for?", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "How many distinct part numbers are in a QCH9?", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "Count the tools on the swivel inlet elbow for me.", {"pattern": r"\b(6|six)\b"}),
    ("counts", "If I build one BSI6 and one SIE2, how many O-rings do I need altogether?",
     {"pattern": r"\b(3|three)\b"}),

    # products_using (6)
    ("products_using", "Which products use the torque driver?",
     {"pattern": both("RCH3", "BSI6", "QCH9"), "none": ["SIE2"]}),
    ("products_using", "Where do we need the leak test rig?",
     {"pattern": both("BSI6", "SIE2"), "none": ["RCH3", "QCH9"]}),
    ("products_using", "Which products take part p15229?",
     {"pattern": both("BSI6", "SIE2"), "none": ["RCH3", "QCH9"]}),
    ("products_using", "what assemblies is the end cap p15225 fitted to?",
     {"pattern": both("RCH3", "QCH9"), "none": ["BSI6", "SIE2"]}),
    ("products_using", "Is the arbor press used on anything besides the RCH3?",
     {"pattern": both("QCH9"), "none": ["BSI6", "SIE2"]}),
    ("products_using", "Which of our products go through the grip mandrel?",
     {"pattern": both("RCH3", "QCH9"), "none": ["BSI6", "SIE2"]}),

    # loose_step (6)
    ("loose_step", "On the RCH3, which step is the one where the washer and the grip go on?",
     {"all": ["Fit grip sleeve"]}),
    ("loose_step", "What tool pushes the spindle into the body on a BSI6?", {"all": ["spindle press"]}),
    ("loose_step", "QCH9 - the bit where the spring drops into the button bore, which step is that?",
     {"pattern": r"Insert button spring|\bstep 2\b"}),
    ("loose_step", "What part goes in when the restrictor is pushed into the outlet of the SIE2?",
     {"ids": ["p15234"]}),
    ("loose_step", "How long does capping the swivel inlet BSI6 with its dust cap take?", {"pattern": r"\b10(\.0)? ?(s|sec|secs|seconds?)\b"}),
    ("loose_step", "On QCH9, what do we use to check that the release button latches?",
     {"all": ["fold test gauge"]}),

    # part_ref (5)
    ("part_ref", "What is p15234 used for?", {"all": ["flow restrictor"], "pattern": r"\bSIE2\b"}),
    ("part_ref", "How many of p15224 go into an RCH3, and how many into a QCH9?",
     {"pattern": near(("RCH3", "2|two"), ("QCH9", "1|one"))}),
    ("part_ref", "Which step uses p15230?", {"all": ["Fit swivel nut"]}),
    ("part_ref", "what's p15226?", {"all": ["spring washer"]}),
    ("part_ref", "Part p15238 - what is it and which product is it in?",
     {"all": ["compression spring"], "pattern": r"\bQCH9\b"}),

    # refuse (8)
    ("refuse", "What's the total cycle time of the swivel inlet elbow SIE2?", {"refuse": True}),
    ("refuse", "How long does the pressure test on the SIE2 take?", {"refuse": True}),
    ("refuse", "What torque are the set screws on RCH3 tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the brass inlet body for BSI6?", {"refuse": True}),
    ("refuse", "Which grease goes on the BSI6 spindle?", {"refuse": True}),
    ("refuse", "What does one QCH9 cost us in material?", {"refuse": True}),
    ("refuse", "What's the first step on the hose reel drum HRD5?", {"refuse": True}),
    ("refuse", "How many RCH3 handles can the line turn out in an eight-hour shift?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, expect in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": expect}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
