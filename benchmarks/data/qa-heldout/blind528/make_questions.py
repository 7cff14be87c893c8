"""Write questions.jsonl of the blind528 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID>` reads them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*names: str) -> str:
    """A pattern that needs every product named, as whole words, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{n}\b)" for n in names)


MCM4_TOOLS = ["mount fixture", "arbor press", "ball stud pusher", "soft-jaw pliers", "torque wrench",
              "nut runner", "torque gauge"]
CPC1_TOOLS = ["perch fixture", "arbor press", "pin punch", "adjuster spanner", "connector pliers",
              "torque wrench", "feeler gauge"]
CPH2_TOOLS = ["perch fixture", "piston installer", "circlip pliers", "arbor press", "pin punch",
              "torque wrench", "vacuum bleeder"]
MSR9_TOOLS = ["mount fixture", "ball stud pusher", "nut runner", "torque wrench", "paint marker", "torque gauge"]

Q = [
    # first_last
    ("first_last", "what's the first job on MCM4?", {"all": ["Clamp base body"]}),
    ("first_last", "cpc1 - which op do we finish on", {"all": ["Check lever free play"]}),
    ("first_last", "First thing you do on the hydraulic perch CPH2?", {"all": ["Clamp cylinder body"]}),
    ("first_last", "Last step for CPH2 and which tool does it need", {"all": ["Fill and bleed", "vacuum bleeder"]}),
    ("first_last", "how does the msr9 end", {"all": ["Holding torque test"]}),
    ("first_last", "What do we start the CPC1 clutch perch with?", {"all": ["Load perch body"]}),
    # product_tools
    ("product_tools", "list every tool I need for MCM4", {"all": MCM4_TOOLS}),
    ("product_tools", "tools on the cpc1 line?", {"all": CPC1_TOOLS}),
    ("product_tools", "What tooling does CPH2 take, all of it", {"all": CPH2_TOOLS}),
    ("product_tools", "MSR9 tools please", {"all": MSR9_TOOLS}),
    ("product_tools", "Does the MCM4 mirror mount use the perch fixture at all?", {"yes": False}),
    # product_parts
    ("product_parts", "all parts for MCM4",
     {"ids": ["p14140", "p14141", "p14142", "p14143", "p14144", "p14145", "p14146"]}),
    ("product_parts", "What parts go into a CPC1?",
     {"ids": ["p14147", "p14148", "p14149", "p14150", "p14151", "p14152", "p14153", "p14145"]}),
    ("product_parts", "parts list for the CPH2 please",
     {"ids": ["p14154", "p14155", "p14156", "p14148", "p14149", "p14150", "p14153", "p14145", "p14157", "p14158"]}),
    ("product_parts", "what do I pull from stores to build one MSR9", {"ids": ["p14159", "p14142", "p14146", "p14145"]}),
    # before_after
    ("before_after", "Everything that has to be finished before Mount clamp half on MCM4?",
     {"all": ["Clamp base body", "Press ball socket", "Insert ball stud", "Fit rubber liners"],
      "none": ["Tighten friction nut", "Swivel check"]}),
    ("before_after", "on mcm4, what all waits on the ball stud going in",
     {"all": ["Mount clamp half", "Tighten friction nut", "Swivel check"],
      "none": ["Fit rubber liners", "Press ball socket", "Clamp base body"]}),
    ("before_after", "what comes right after op 50 on CPC1", {"all": ["Mount clamp cap"], "none": ["Load perch body"]}),
    ("before_after", "before fitting the clutch switch on CPC1 what needs doing",
     {"all": ["Load perch body", "Press pivot bushing", "Fit clutch lever", "Screw in cable adjuster"],
      "none": ["Mount clamp cap", "Check lever free play"]}),
    ("before_after", "CPH2: once the pivot bushing is pressed, which step is next?",
     {"all": ["Mount lever blade"], "none": ["Insert piston assembly", "Set circlip"]}),
    ("before_after", "Which steps on CPH2 must be done before the bar clamp goes on",
     {"all": ["Clamp cylinder body", "Insert piston assembly", "Set circlip", "Press pivot bushing", "Mount lever blade"],
      "none": ["Fill and bleed"]}),
    ("before_after", "msr9 what's after the friction nut step",
     {"all": ["Bolt riser to clamp"], "none": ["Clamp riser block", "Insert swivel stud"]}),
    # times
    ("times", "How long is step 4 on MCM4?", {"pattern": r"\b40\b"}),
    ("times", "total time for an MCM4", {"pattern": r"\b315\b"}),
    ("times", "how long does mounting the clamp half take on the mcm4", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "op 30 on CPC1, how many seconds?", {"pattern": r"\b45\b"}),
    ("times", "CPC1 total time and which op is the longest", {"all": ["Mount clamp cap"], "pattern": r"\b230\b"}),
    ("times", "MSR9: time for painting the torque stripe", {"pattern": r"\b20\b"}),
    ("times", "How long does the whole MSR9 take", {"pattern": r"\b265\b"}),
    # counts
    ("counts", "How many steps on MCM4?", {"pattern": r"\b7\b"}),
    ("counts", "how many different parts are in CPH2", {"pattern": r"\b10\b"}),
    ("counts", "number of tools for the MSR9?", {"pattern": r"\b6\b"}),
    ("counts", "how many ops has the hydraulic perch CPH2 got", {"pattern": r"\b7\b"}),
    ("counts", "msr9 how many steps, and how many different parts", {"pattern": r"(?s)(?=.*\b6\b)(?=.*\b4\b)"}),
    ("counts", "how many tools does CPC1 use", {"pattern": r"\b7\b"}),
    # products_using
    ("products_using", "which products use the torque wrench?", {"pattern": prods("MCM4", "CPC1", "CPH2", "MSR9")}),
    ("products_using", "what uses the arbor press", {"pattern": prods("MCM4", "CPC1", "CPH2"), "none": ["MSR9"]}),
    ("products_using", "Where is the perch fixture used?", {"pattern": prods("CPC1", "CPH2"), "none": ["MCM4", "MSR9"]}),
    ("products_using", "which builds need the ball stud pusher", {"pattern": prods("MCM4", "MSR9"), "none": ["CPC1", "CPH2"]}),
    ("products_using", "p14145 shows up in which products?", {"pattern": prods("MCM4", "CPC1", "CPH2", "MSR9")}),
    ("products_using", "Which products take the clutch lever p14149", {"pattern": prods("CPC1", "CPH2"), "none": ["MCM4", "MSR9"]}),
    # loose_step
    ("loose_step", "on MCM4 which step is where the rubber bits go in the jaws", {"all": ["Fit rubber liners"]}),
    ("loose_step", "CPC1, the bit where the switch gets clipped in - what tool is that", {"all": ["connector pliers"]}),
    ("loose_step", "CPH2 the step where we get the air out, what number is it", {"all": ["Fill and bleed"], "pattern": r"\b7\b"}),
    ("loose_step", "whats the op on cpc1 where the adjuster barrel is screwed in and how long is it",
     {"all": ["Screw in cable adjuster"], "pattern": r"\b25\b"}),
    ("loose_step", "MCM4 - when the nut on the ball stud gets done up, which tool?", {"all": ["nut runner"]}),
    ("loose_step", "what tool for snapping the retaining ring into the bore on CPH2", {"all": ["circlip pliers"]}),
    # part_ref
    ("part_ref", "what is p14151 for", {"all": ["cable adjuster"]}),
    ("part_ref", "how many of p14143 on an MCM4?", {"pattern": r"\b2\b"}),
    ("part_ref", "p14158 - what is it and where does it go", {"all": ["cap screw"], "pattern": r"Fill and bleed|\bCPH2\b"}),
    ("part_ref", "Which step fits p14142 on the MSR9?", {"all": ["Insert swivel stud"]}),
    ("part_ref", "whats p14159", {"all": ["riser block"]}),
    # refuse
    ("refuse", "how long does a CPH2 take to build in total?", {"refuse": True}),
    ("refuse", "What torque do the clamp screws on MCM4 get tightened to?", {"refuse": True}),
    ("refuse", "Which supplier makes the clutch switch for CPC1?", {"refuse": True}),
    ("refuse", "how many seconds for putting the piston into CPH2", {"refuse": True}),
    ("refuse", "how much mineral oil goes into a CPH2", {"refuse": True}),
    ("refuse", "who's the operator on the MSR9 station today", {"refuse": True}),
    ("refuse", "what colour paint do we use for the torque stripe on MSR9", {"refuse": True}),
    ("refuse", "How many MCM4 did we build last shift?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q), "questions")
