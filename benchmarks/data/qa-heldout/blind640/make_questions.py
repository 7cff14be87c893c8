"""Write questions.jsonl of the blind640 held-out set (run from this folder).

Facts (as the documents say and `kb show <ID> --json` stores them):
  FSC5 flush cleat base (Markdown): 1 Clamp flush housing 20 s | 2 Apply flange gasket 45 s (1) |
    3 Insert torsion spring 30 s (1) | 4 Place cleat horn 25 s (3) | 5 Press pivot pin 60 s (4) |
    6 Fit trim ring 90 s (2; 5) | 7 Function test 40 s (6); total 310 s; parts p16020-p16026 (4x p16025).
  PUB6 pull-up cleat base (docx, no times): 1 Clamp base casting | 2 Press guide bushings (1) |
    3 Drop lift springs (1) | 4 Insert cleat top (2, 3) | 5 Fit retaining clips (4) | 6 Seal base flange (5) |
    7 Pull test (6); parts p16027 p16028(2) p16029(2) p16030 p16031(2) p16036.
  RFH6 rail fender hook mount (xlsx, min): op10 Load clamp body 30 s | op20 Fit rubber liner 60 s (10) |
    op30 Place hook arm 30 s (10) | op40 Press pivot bushing 90 s (30) | op50 Drive clamp screws 120 s (20; 40) |
    op60 Load test 60 s (50); total 390 s; parts p16032-p16035, 4x p16025.
  SFH2 stanchion fender hook mount (prose, document order): Clamp stanchion collar 20 s | Fit nylon washers 30 s |
    Mount fender hook 45 s | Snap pin clip 15 s | Seal collar seam 35 s | Swing test 60 s; total 205 s;
    parts p16037 p16038(2) p16039 p16022 p16031 p16036.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


FSC5_TOOLS = ["deck fixture", "hand roller", "spring hook", "alignment mandrel", "arbor press", "torque driver",
              "flush gauge"]
PUB6_TOOLS = ["deck fixture", "arbor press", "spring hook", "alignment mandrel", "circlip pliers", "sealant gun",
              "spring balance"]
RFH6_TOOLS = ["clamp nest", "hand roller", "alignment mandrel", "bushing press", "torque driver", "test weight"]
SFH2_TOOLS = ["deck fixture", "flat tweezers", "arbor press", "circlip pliers", "sealant gun", "travel gauge"]

Q = [
    # first_last
    ("first_last", "what is first thing to do on FSC5?", {"all": ["Clamp flush housing"]}),
    ("first_last", "the flush cleat base, which operation is done at the very end?", {"all": ["Function test"]}),
    ("first_last", "PUB6 what step we finish with", {"all": ["Pull test"]}),
    ("first_last", "For RFH6 wich op I start?", {"all": ["Load clamp body"]}),
    ("first_last", "last operation on rail fender hook mount please", {"all": ["Load test"]}),
    ("first_last", "SFH2 - how does the job begin, what is step one?", {"all": ["Clamp stanchion collar"]}),
    # product_tools
    ("product_tools", "which tools I need for FSC5?", {"all": FSC5_TOOLS}),
    ("product_tools", "give me all tool for the pull-up cleat base PUB6", {"all": PUB6_TOOLS}),
    ("product_tools", "RFH6 what equipment is used in all the steps?", {"all": RFH6_TOOLS, "none": ["arbor press"]}),
    ("product_tools", "tools list of the stanchion fender hook mount", {"all": SFH2_TOOLS}),
    ("product_tools", "which tools FSC5 and RFH6 are using both?",
     {"all": ["hand roller", "alignment mandrel", "torque driver"],
      "none": ["deck fixture", "arbor press", "spring hook", "flush gauge", "clamp nest", "bushing press",
               "test weight"]}),
    # product_parts
    ("product_parts", "what parts go into FSC5, all of them", {"ids": [f"p160{n}" for n in range(20, 27)]}),
    ("product_parts", "PUB6 part list?", {"ids": ["p16027", "p16028", "p16029", "p16030", "p16031", "p16036"]}),
    ("product_parts", "which part numbers is needed to build one rail fender hook mount",
     {"ids": ["p16032", "p16033", "p16034", "p16035", "p16025"]}),
    ("product_parts", "SFH2 need which components?",
     {"ids": ["p16037", "p16038", "p16039", "p16022", "p16031", "p16036"]}),
    # before_after
    ("before_after", "on FSC5, which steps come directly before Fit trim ring?",
     {"all": ["Apply flange gasket", "Press pivot pin"], "none": ["Function test", "Place cleat horn"]}),
    ("before_after", "FSC5: before I can press the pivot pin, everything that must be done already?",
     {"all": ["Clamp flush housing", "Insert torsion spring", "Place cleat horn"],
      "none": ["Apply flange gasket", "Fit trim ring", "Function test"]}),
    ("before_after", "PUB6 after Drop lift springs what is the next step",
     {"all": ["Insert cleat top"], "none": ["Press guide bushings", "Pull test"]}),
    ("before_after", "PUB6, can Press guide bushings and Drop lift springs be done in any order?", {"yes": True}),
    ("before_after", "RFH6 op 50 need which ops finished just before it?",
     {"all": ["Fit rubber liner", "Press pivot bushing"], "none": ["Load test", "Place hook arm"]}),
    ("before_after", "in RFH6 must the rubber liner be fitted before Press pivot bushing?", {"yes": False}),
    ("before_after", "SFH2 - when the fender hook is mounted, which steps are still left to do?",
     {"all": ["Snap pin clip", "Seal collar seam", "Swing test"],
      "none": ["Fit nylon washers", "Clamp stanchion collar"]}),
    # times
    ("times", "how long is step 6 on FSC5", {"pattern": r"\b90\b|\b1[.,]5\s*min"}),
    ("times", "total time for one flush cleat base FSC5?", {"pattern": r"\b310\b"}),
    ("times", "FSC5 pressing the pin, how much time it takes", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "time of op 40 in RFH6?", {"pattern": r"\b90\b|\b1[.,]5\s*min"}),
    ("times", "RFH6 all steps together how many seconds?", {"pattern": r"\b390\b|\b6[.,]5\s*min"}),
    ("times", "snap the clip on the pin in SFH2 - how many second?", {"pattern": r"\b15\b"}),
    ("times", "whole SFH2 assembly takes how long", {"pattern": r"\b205\b"}),
    # counts
    ("counts", "how many steps has FSC5", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "number of operations in the RFH6 routing?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "PUB6 uses how many different parts?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "SFH2, how many tools in total?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how much part numbers are there in the flush cleat base", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "for PUB6 how many tool we need?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "which products use the arbor press?",
     {"pattern": both("FSC5", "PUB6", "SFH2"), "none": ["RFH6"]}),
    ("products_using", "hand roller is used on what products",
     {"pattern": both("FSC5", "RFH6"), "none": ["PUB6", "SFH2"]}),
    ("products_using", "where we need the circlip pliers?",
     {"pattern": both("PUB6", "SFH2"), "none": ["FSC5", "RFH6"]}),
    ("products_using", "in which product is the marine sealant used",
     {"pattern": both("PUB6", "SFH2"), "none": ["FSC5", "RFH6"]}),
    ("products_using", "the alignment mandrel, which products need it?",
     {"pattern": both("FSC5", "PUB6", "RFH6"), "none": ["SFH2"]}),
    ("products_using", "which products have the M6 countersunk screws?",
     {"pattern": both("FSC5", "RFH6"), "none": ["PUB6", "SFH2"]}),
    # loose_step
    ("loose_step", "FSC5 the bit where the spring go into the pocket, which step is that?",
     {"all": ["Insert torsion spring"]}),
    ("loose_step", "on PUB6 when we put the sealant round the flange, what tool?", {"all": ["sealant gun"]}),
    ("loose_step", "RFH6 where the weight is hanged on the hook - what op is it?", {"all": ["Load test"]}),
    ("loose_step", "SFH2, sliding the washers on the boss, which tool i use for this?", {"all": ["flat tweezers"]}),
    ("loose_step", "FSC5 the step where the stainless ring goes over the flange, what parts it need?",
     {"ids": ["p16026", "p16025"]}),
    ("loose_step", "RFH6 which step is closing the clamp on the rail?", {"all": ["Drive clamp screws"]}),
    # part_ref
    ("part_ref", "what is p16033 for?", {"all": ["rubber liner"]}),
    ("part_ref", "how many p16025 go in one RFH6", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "p16028 how many pieces in PUB6?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "what part is p16022", {"all": ["pivot pin"]}),
    ("part_ref", "in SFH2 which step use p16039?", {"all": ["Mount fender hook"]}),
    # refuse
    ("refuse", "how long take the PUB6 in total?", {"refuse": True}),
    ("refuse", "what torque for the countersunk screws on FSC5?", {"refuse": True}),
    ("refuse", "how much cost the cleat horn?", {"refuse": True}),
    ("refuse", "who is supplier of the rubber liner for RFH6?", {"refuse": True}),
    ("refuse", "SFH2 marine sealant, how many hours it must cure?", {"refuse": True}),
    ("refuse", "the test weight on RFH6 is how many kg?", {"refuse": True}),
    ("refuse", "what is first step of bollard cover DKL9?", {"refuse": True}),
    ("refuse", "how many FSC5 we make in one shift?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
