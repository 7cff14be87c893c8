"""Write questions.jsonl of the blind397 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Written blind: no engine answer was seen.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


MRA3_TOOLS = ["soft-jaw vise", "rubber mallet", "hex key", "arbor press", "dosing pen", "torque wrench", "torque gauge"]
CLC6_TOOLS = ["clamp fixture", "arbor press", "rubber mallet", "adjuster spanner", "trim pliers", "torque wrench",
              "grease brush", "cable tension gauge"]
FMB8_TOOLS = ["bracket fixture", "arbor press", "dosing pen", "nut runner", "angle gauge"]
LPC5_TOOLS = ["clamp fixture", "arbor press", "rubber mallet", "adjuster spanner", "torque wrench", "feeler gauge"]

Q = [
    # first_last
    ("first_last", "Name the first operation on the bar-end mirror adapter MRA3.", {"all": ["Clamp adapter body"]}),
    ("first_last", "Which step closes out the clutch lever clamp CLC6?", {"all": ["Function check"]}),
    ("first_last", "What's the very first thing an operator does when building FMB8?", {"all": ["Clamp bracket plate"]}),
    ("first_last", "State the last operation in the LPC5 work instruction.", {"all": ["Check lever free play"]}),
    ("first_last", "what does the CLC6 routing start with", {"all": ["Load clamp body"]}),
    ("first_last", "Which operation finishes off the fairing mirror bracket?", {"all": ["Final inspection"]}),
    # product_tools
    ("product_tools", "List every tool needed to build MRA3.", {"all": MRA3_TOOLS}),
    ("product_tools", "Which tools does the brake lever perch LPC5 call for?", {"all": LPC5_TOOLS}),
    ("product_tools", "Name all the tools an operator needs to put together a CLC6 clutch lever clamp.", {"all": CLC6_TOOLS}),
    ("product_tools", "What tools go into assembling FMB8?", {"all": FMB8_TOOLS}),
    ("product_tools", "Does the fairing mirror bracket FMB8 need a torque wrench anywhere?", {"yes": False}),
    # product_parts
    ("product_parts", "Which parts go into MRA3? Give the part numbers.",
     {"ids": ["p11960", "p11961", "p11962", "p11963", "p11964", "p11965", "p11966"]}),
    ("product_parts", "Name every part number on the CLC6 bill of materials.",
     {"ids": ["p11967", "p11968", "p11969", "p11970", "p11971", "p11972", "p11973", "p11974"]}),
    ("product_parts", "What parts does the fairing mirror bracket FMB8 consume?",
     {"ids": ["p11975", "p11976", "p11963", "p11964", "p11977", "p11966"]}),
    ("product_parts", "List the components of LPC5 with their part numbers.",
     {"ids": ["p11978", "p11968", "p11979", "p11970", "p11973", "p11974"]}),
    # before_after
    ("before_after", "What must be finished before step 6 on MRA3, mounting the swivel ball, can start?",
     {"all": ["Fit expansion bolt", "Apply threadlocker"], "none": ["Check swivel torque"]}),
    ("before_after", "Which operation directly follows Press thread insert on MRA3?",
     {"all": ["Apply threadlocker"], "none": ["Insert expander wedge", "Fit expansion bolt"]}),
    ("before_after", "Before the clamp cap goes on in CLC6 (op 60), which operations have to be complete?",
     {"all": ["Insert clutch lever", "Clip clutch switch"], "none": ["Grease pivot", "Function check"]}),
    ("before_after", "On CLC6, does the clutch switch have to be clipped in before the pivot gets greased?", {"yes": True}),
    ("before_after", "Is pressing the pivot bushing a prerequisite for screwing in the cable adjuster on the CLC6?",
     {"yes": False}),
    ("before_after", "Which FMB8 steps have to be done before the mirror stem can be mounted?",
     {"all": ["Press rubber grommets", "Apply threadlocker"], "none": ["Final inspection"]}),
    ("before_after", "Once the lever span is set on LPC5, what's the next step?",
     {"all": ["Mount clamp cap"], "none": ["Clamp perch body", "Press pivot bushing", "Fit brake lever"]}),
    # times (seconds as stored; the minute form where the document gives minutes)
    ("times", "How long does step 4 of MRA3 take?", {"pattern": r"\b60\b|\b1(\.0)?\s*min"}),
    ("times", "What's the time allowed for mounting the swivel ball on the MRA3?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "State the total assembly time of the bar-end mirror adapter MRA3.",
     {"pattern": r"\b320\b|\b5\s*min\w*\s*(and\s*)?20\s*s"}),
    ("times", "How many seconds does op 60 of CLC6 take?", {"pattern": r"\b50\b"}),
    ("times", "how long is greasing the pivot on the clutch lever clamp", {"pattern": r"\b15\b"}),
    ("times", "Add up all the step times for LPC5. What's the total?",
     {"pattern": r"\b275\b|\b4\s*min\w*\s*(and\s*)?35\s*s"}),
    ("times", "How much time does fitting the brake lever take on LPC5?", {"pattern": r"\b60\b|\b1(\.0)?\s*min"}),
    # counts
    ("counts", "How many steps are in the MRA3 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations does CLC6 have?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does FMB8 need?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many distinct parts are on the LPC5 perch?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many rubber grommets go into one FMB8?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "Count the tools used on the clutch lever clamp.", {"pattern": r"\b8\b|\beight\b"}),
    # products_using
    ("products_using", "Which products use the arbor press?", {"pattern": prods("MRA3", "CLC6", "FMB8", "LPC5")}),
    ("products_using", "Which products need a torque wrench?",
     {"pattern": prods("MRA3", "CLC6", "LPC5"), "none": ["FMB8"]}),
    ("products_using", "On which products is the dosing pen used?",
     {"pattern": prods("MRA3", "FMB8"), "none": ["CLC6", "LPC5"]}),
    ("products_using", "Which products take the pivot bushing p11968?",
     {"pattern": prods("CLC6", "LPC5"), "none": ["MRA3", "FMB8"]}),
    ("products_using", "Where is part p11966 used? Name the products.",
     {"pattern": prods("MRA3", "FMB8"), "none": ["CLC6", "LPC5"]}),
    ("products_using", "Which products get built in the clamp fixture?",
     {"pattern": prods("CLC6", "LPC5"), "none": ["MRA3", "FMB8"]}),
    # loose_step
    ("loose_step", "On MRA3, which tool is used for the bit where the rubber wedge gets knocked onto the plug?",
     {"all": ["rubber mallet"]}),
    ("loose_step", "What tool do I use on CLC6 where the clutch switch gets clicked into its pocket?",
     {"all": ["trim pliers"]}),
    ("loose_step", "For FMB8, which step number is the one where the grommets are pushed into the plate?",
     {"pattern": r"\b2\b"}),
    ("loose_step", "On the brake lever perch, what tool do you use when you turn the span adjuster to the middle?",
     {"all": ["adjuster spanner"]}),
    ("loose_step", "How long does the CLC6 step take where the cable adjuster is screwed into the body?",
     {"pattern": r"\b30\b"}),
    ("loose_step", "Which tool drives the stem into the boss on FMB8?", {"all": ["nut runner"]}),
    # part_ref
    ("part_ref", "What is p11962 used for?", {"all": ["expansion bolt"]}),
    ("part_ref", "How many of part p11974 does one LPC5 need?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "What part is p11976?", {"all": ["grommet"]}),
    ("part_ref", "Which step of CLC6 uses p11971?", {"all": ["Screw cable adjuster"]}),
    ("part_ref", "How many p11966 go into one MRA3?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse (the documents cannot answer; no part ID in the question)
    ("refuse", "How long does it take to assemble FMB8?", {"refuse": True}),
    ("refuse", "What torque are the CLC6 clamp screws tightened to?", {"refuse": True}),
    ("refuse", "Which supplier makes the MRA3 adapter body?", {"refuse": True}),
    ("refuse", "What colour is the powder coat on the fairing mirror bracket?", {"refuse": True}),
    ("refuse", "How many LPC5 perches are built per shift?", {"refuse": True}),
    ("refuse", "Which grease type is specified for the CLC6 pivot?", {"refuse": True}),
    ("refuse", "What is the assembly time of the handlebar riser HR2?", {"refuse": True}),
    ("refuse", "What free-play tolerance does the LPC5 lever have to meet?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
