"""Write questions.jsonl of the blind558 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` reads them: times in seconds as
stored, part lists as exact ID sets, products by whole-word patterns.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids):
    """A whole-word pattern that needs every product ID, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


KPT8_TOOLS = ["arbor press", "kingpin driver", "grease gun", "truck jig", "torque wrench"]
KPR6_TOOLS = ["truck jig", "arbor press", "rubber mallet", "torque wrench", "feeler gauge"]
RPW5_TOOLS = ["band saw", "drill press", "countersink", "deburring tool", "hand roller", "hex key", "label printer"]
RPS2_TOOLS = ["band saw", "drill press", "CNC router", "deburring tool", "hand roller", "hex key", "baseplate gauge"]

Q = [
    # first_last
    ("first_last", "What's the opening operation on KPT8?", {"all": ["Press pivot cup"], "none": ["Torque kingpin nut"]}),
    ("first_last", "KPR6 - what do we finish it off with?", {"all": ["Check hanger play"], "none": ["Clamp baseplate"]}),
    ("first_last", "Which job closes out the RPW5 routing?", {"all": ["Bag and label"], "none": ["Cut wedge blank"]}),
    ("first_last", "First thing the operator does on a shock riser pad RPS2?", {"all": ["Cut pad blank"], "none": ["Final inspection"]}),
    ("first_last", "last op on the hollow kingpin truck before it leaves the bench?", {"all": ["Torque kingpin nut"]}),
    ("first_last", "Where does the reverse kingpin build KPR6 start?", {"all": ["Clamp baseplate"], "none": ["Check hanger play"]}),
    # product_tools
    ("product_tools", "Which tools do I need to stage at the bench for KPT8?", {"all": KPT8_TOOLS, "none": ["rubber mallet", "feeler gauge"]}),
    ("product_tools", "tool list for KPR6 please", {"all": KPR6_TOOLS, "none": ["kingpin driver", "grease gun"]}),
    ("product_tools", "What tooling goes into making the wedge riser pad?", {"all": RPW5_TOOLS, "none": ["CNC router", "baseplate gauge"]}),
    ("product_tools", "RPS2: every tool the line has to have ready?", {"all": RPS2_TOOLS, "none": ["label printer", "countersink"]}),
    ("product_tools", "Apart from the truck jig, what other tools does KPR6 call for?", {"all": ["arbor press", "rubber mallet", "torque wrench", "feeler gauge"], "none": ["kingpin driver", "grease gun"]}),
    # product_parts
    ("product_parts", "Give me the full parts list for KPT8 with part numbers.", {"ids": [f"p{n}" for n in range(14640, 14650)]}),
    ("product_parts", "Which part numbers end up in a KPR6?", {"ids": ["p14650", "p14651", "p14641", "p14643", "p14644", "p14652", "p14647", "p14648", "p14649"]}),
    ("product_parts", "What parts get used up building one wedge riser pad RPW5?", {"ids": ["p14654", "p14655", "p14656", "p14657", "p14658"]}),
    ("product_parts", "Parts for RPS2 - numbers too?", {"ids": ["p14659", "p14655", "p14656", "p14657", "p14653"]}),
    # before_after
    ("before_after", "On KPT8, what does Mount hanger wait on directly?", {"all": ["Grease pivot cup", "Fit bottom bushing"], "none": ["Fit top bushing", "Torque kingpin nut"]}),
    ("before_after", "On KPT8, does greasing the pivot cup have to happen before the bottom bushing is fitted?", {"yes": False}),
    ("before_after", "KPR6: which steps all have to be done before the bottom bushing can be stacked?", {"all": ["Clamp baseplate", "Press kingpin"], "none": ["Insert pivot cup", "Seat hanger"]}),
    ("before_after", "Once the hanger is seated on KPR6, what's still left to do?", {"all": ["Cap with barrel bushing", "Tighten kingpin nut", "Check hanger play"], "none": ["Clamp baseplate", "Stack bottom bushing"]}),
    ("before_after", "What is RPS2's Fit mounting bolts step waiting for?", {"all": ["Deburr holes", "Bond shock insert"], "none": ["Final inspection"]}),
    ("before_after", "What's next on RPW5 after the holes are countersunk?", {"all": ["Deburr edges"], "none": ["Bond shock pad"]}),
    ("before_after", "Before the shock insert can be bonded on RPS2, what needs to be finished, all the way back?", {"all": ["Cut pad blank", "Mill cushion pocket"], "none": ["Drill mounting holes", "Deburr holes"]}),
    # times
    ("times", "How long is step 5 on KPT8?", {"pattern": r"\b45\b"}),
    ("times", "Total assembly time for KPT8, all steps added up?", {"pattern": r"\b310\b|\b5:10\b|\b5\s*min\w*,?\s*(and\s*)?10\s*s"}),
    ("times", "How many seconds does torquing the kingpin nut take on KPT8?", {"pattern": r"\b90\b"}),
    ("times", "RPS2 - what's the time on milling the cushion pocket?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "Time for op 50 on RPW5?", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "Add up the RPW5 routing - what's the total work content?", {"pattern": r"\b260\b|\b4:20\b|\b4\s*min\w*,?\s*(and\s*)?20\s*s"}),
    ("times", "Sum of all the step times for one RPS2?", {"pattern": r"\b405\b|\b6:45\b|\b6\s*min\w*,?\s*(and\s*)?45\s*s"}),
    # counts
    ("counts", "How many operations are there in KPR6?", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "step count on RPW5?", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "How many different tools does the RPS2 build use?", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "How many distinct part numbers are on KPT8?", {"pattern": r"\b(10|ten)\b"}),
    ("counts", "Number of different tools on the reverse kingpin assembly KPR6?", {"pattern": r"\b(5|five)\b"}),
    ("counts", "How many different part numbers does RPW5 take?", {"pattern": r"\b(5|five)\b"}),
    # products_using
    ("products_using", "Which products use the truck jig?", {"pattern": both("KPT8", "KPR6"), "none": ["RPW5", "RPS2"]}),
    ("products_using", "Where else besides RPW5 do we use the hex key?", {"pattern": r"\bRPS2\b", "none": ["KPT8", "KPR6"]}),
    ("products_using", "Which builds consume part p14641?", {"pattern": both("KPT8", "KPR6"), "none": ["RPW5", "RPS2"]}),
    ("products_using", "Who uses contact adhesive p14656?", {"pattern": both("RPW5", "RPS2"), "none": ["KPT8", "KPR6"]}),
    ("products_using", "which of our products need the drill press", {"pattern": both("RPW5", "RPS2"), "none": ["KPT8", "KPR6"]}),
    ("products_using", "Which products call for a torque wrench?", {"pattern": both("KPT8", "KPR6"), "none": ["RPW5", "RPS2"]}),
    # loose_step
    ("loose_step", "On KPT8, the bit where the nut gets cranked down - which tool is that?", {"all": ["torque wrench"]}),
    ("loose_step", "KPR6: when the hanger gets tapped into place, what does the operator grab?", {"all": ["rubber mallet"]}),
    ("loose_step", "How long does cutting the recess for the rubber insert take on RPS2?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("loose_step", "RPW5, gluing the rubber onto the bottom of the wedge - what parts go in there?", {"ids": ["p14655", "p14656"]}),
    ("loose_step", "On KPR6, for the check where you rock the hanger and look at the gap, what tool is used?", {"all": ["feeler gauge"]}),
    ("loose_step", "Which operation on RPW5 puts the chamfer on the holes for the flat-head bolts?", {"all": ["Countersink holes"]}),
    # part_ref
    ("part_ref", "What is p14646 for?", {"pattern": r"grease"}),
    ("part_ref", "How many of p14657 go into one RPS2?", {"pattern": r"\b(8|eight)\b"}),
    ("part_ref", "p14652 - what is it and which step puts it on?", {"all": ["reverse hanger", "Seat hanger"]}),
    ("part_ref", "Which step on RPW5 uses p14658?", {"all": ["Bag and label"]}),
    ("part_ref", "What's p14650?", {"all": ["reverse baseplate"]}),
    # refuse
    ("refuse", "What's the total assembly time for KPR6?", {"refuse": True}),
    ("refuse", "What torque does the kingpin nut get on KPT8?", {"refuse": True}),
    ("refuse", "Which durometer bushings go into the KPR6?", {"refuse": True}),
    ("refuse", "What drill size are the RPW5 mounting holes?", {"refuse": True}),
    ("refuse", "Who supplies our rubber shock pads?", {"refuse": True}),
    ("refuse", "What does a wedge riser pad cost us to make?", {"refuse": True}),
    ("refuse", "How many RPS2 pads come off the line per shift?", {"refuse": True}),
    ("refuse", "What size hex key for the RPS2 mounting bolts?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
