"""Write questions.jsonl of the blind345 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them: times in seconds as stored
(with the minute form where a minute answer is natural), counts and products by whole-word patterns,
part lists as exact ID sets, before/after with `none` for operations that must not be named.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids):
    """Whole-word pattern requiring every product ID, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


ALL_PRODUCTS = ("FJL3", "HSC5", "QRC8", "FHK2")


def using(question, *ids):
    return ("products_using", question,
            {"pattern": prods(*ids), "none": [p for p in ALL_PRODUCTS if p not in ids]})


Q = [
    # first_last (6)
    ("first_last", "What's the very first thing done when assembling the FJL3 latch?", {"all": ["Mount hinge block"]}),
    ("first_last", "Which operation finishes off an FJL3?", {"all": ["Cycle test"]}),
    ("first_last", "How does the build of the HSC5 stem clamp start?", {"all": ["Place clamp body"]}),
    ("first_last", "What's the last job on the handlebar stem clamp HSC5?", {"all": ["Check bolt torque"]}),
    ("first_last", "On QRC8, which step comes at the very end?", {"all": ["Adjust closing force"]}),
    ("first_last", "Where does FHK2 assembly begin?", {"all": ["Clamp hook plate"]}),
    # product_tools (5)
    ("product_tools", "What tools will I need to build the e-scooter fold joint latch?",
     {"all": ["fold fixture", "arbor press", "alignment pin", "spring hook", "torque wrench", "circlip pliers",
              "latch cycle tester"]}),
    ("product_tools", "List every tool used on the HSC5 line.",
     {"all": ["clamp fixture", "rubber mallet", "torque wrench", "cap press"]}),
    ("product_tools", "Which tools does the quick-release clamp QRC8 call for?",
     {"all": ["collar fixture", "arbor press", "rubber mallet", "cam pin driver", "circlip pliers", "force gauge"]}),
    ("product_tools", "what equipment do I have to set out at the station before starting on FHK2?",
     {"all": ["hook fixture", "arbor press", "spring hook", "hex key", "nut runner", "hook gauge"]}),
    ("product_tools", "Can you give me the complete tool list for FJL3?",
     {"all": ["fold fixture", "arbor press", "alignment pin", "spring hook", "torque wrench", "circlip pliers",
              "latch cycle tester"]}),
    # product_parts (4)
    ("product_parts", "Which parts go into FJL3?",
     {"ids": ["p11100", "p11101", "p11102", "p11103", "p11104", "p11105", "p11106", "p11107"]}),
    ("product_parts", "What are all the part numbers on the HSC5 bill of materials?",
     {"ids": ["p11108", "p11109", "p11110", "p11111", "p11112"]}),
    ("product_parts", "what components does one QRC8 consume?",
     {"ids": ["p11113", "p11114", "p11115", "p11116", "p11107"]}),
    ("product_parts", "Give me the parts list for the stem fold hook.",
     {"ids": ["p11117", "p11118", "p11119", "p11111", "p11106"]}),
    # before_after (7)
    ("before_after", "On FJL3, which operations all have to be completed before the pivot nut can be tightened, "
                     "not just the one right before it?",
     {"all": ["Mount hinge block", "Press pivot bushings", "Insert pivot bolt"],
      "none": ["Fit locking pawl", "Fit retaining clip", "Cycle test"]}),
    ("before_after", "FJL3: what comes directly after the pivot bushings are pressed in?",
     {"all": ["Insert pivot bolt"], "none": ["Fit locking pawl", "Tighten pivot nut", "Cycle test"]}),
    ("before_after", "Which QRC8 steps follow immediately once the split collar is mounted?",
     {"all": ["Press cam bushing", "Insert tension rod"], "none": ["Fit retaining clip", "Adjust closing force"]}),
    ("before_after", "For QRC8, what needs doing before the cam lever can be fitted?",
     {"all": ["Press cam bushing", "Insert tension rod"], "none": ["Fit retaining clip", "Adjust closing force"]}),
    ("before_after", "On FHK2, what is done right after op 40?",
     {"all": ["Tighten pivot nut"], "none": ["Fit hook spring", "Engagement test"]}),
    ("before_after", "In the HSC5 sequence, what's done just before the top cap goes on?",
     {"all": ["Drive clamp bolts"], "none": ["Check bolt torque", "Fit shim"]}),
    ("before_after", "Does setting the mounting bolts on FHK2 have to wait until the hook spring is fitted?",
     {"yes": False}),
    # times (7)
    ("times", "How long does it take to press the bushings into the hinge on FJL3?", {"pattern": r"\b35\b"}),
    ("times", "What's the time for step 3 of FJL3?", {"pattern": r"\b60\b|\b1(\.0)?\s*min"}),
    ("times", "Adding up all steps, what is the total assembly time of FJL3?", {"pattern": r"\b360\b|\b6(\.0)?\s*min"}),
    ("times", "How many seconds does driving the clamp bolts take on HSC5?", {"pattern": r"\b95\b"}),
    ("times", "what's the total work content for one HSC5?", {"pattern": r"\b225\b|\b3\.75\s*min|\b3\s*min\w*\W+45\b"}),
    ("times", "How long is op 20 on FHK2?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "How much time does a complete FHK2 take to assemble?", {"pattern": r"\b390\b|\b6\.5\s*min"}),
    # counts (6)
    ("counts", "How many steps are in the FJL3 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations does the HSC5 process have?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different parts does QRC8 use?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many tools are needed for the stem fold hook FHK2?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many M6 clamp bolts go into one HSC5?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many distinct tools does the FJL3 latch use?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using (6)
    using("Which products use the arbor press?", "FJL3", "QRC8", "FHK2"),
    using("Where else is the torque wrench used, which products?", "FJL3", "HSC5"),
    using("Which of our products need a rubber mallet?", "HSC5", "QRC8"),
    using("What products is the spring hook used on?", "FJL3", "FHK2"),
    using("Which assemblies take the M6 clamp bolts p11111?", "HSC5", "FHK2"),
    using("Which products contain a retaining clip?", "FJL3", "QRC8"),
    # loose_step (6)
    ("loose_step", "In FJL3, which step is the one where the pawl and its spring get put in the slot?",
     {"all": ["Fit locking pawl"]}),
    ("loose_step", "On HSC5, what do we use to knock the shim into the bore?", {"all": ["rubber mallet"]}),
    ("loose_step", "For QRC8, which tool is used when the lever's closing force gets set?", {"all": ["force gauge"]}),
    ("loose_step", "Which FHK2 operation is the one where the spring is hung between the hook tail and the plate?",
     {"all": ["Fit hook spring"]}),
    ("loose_step", "On HSC5, which tool holds the faceplate when it's put over the bar seat?",
     {"all": ["clamp fixture"]}),
    ("loose_step", "On FJL3, what part number goes in at the step where the clip is snapped into the pawl pin groove?",
     {"ids": ["p11107"]}),
    # part_ref (5)
    ("part_ref", "What is p11105 used for?", {"all": ["torsion spring"]}),
    ("part_ref", "How many of p11111 does one HSC5 need?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Which step of QRC8 uses p11115?", {"all": ["Fit cam lever"]}),
    ("part_ref", "What is part p11118?", {"all": ["catch hook"]}),
    ("part_ref", "how many p11101 go into an FJL3?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse (8): the documents do not say; no part ID in the question
    ("refuse", "What torque should the clamp bolts on HSC5 be tightened to?", {"refuse": True}),
    ("refuse", "How long does it take to assemble one QRC8?", {"refuse": True}),
    ("refuse", "How many seconds does fitting the cam lever take on QRC8?", {"refuse": True}),
    ("refuse", "To what torque is the pivot nut on FHK2 tightened?", {"refuse": True}),
    ("refuse", "Who supplies the latch lever used in FJL3?", {"refuse": True}),
    ("refuse", "How many FHK2 units do we build per shift?", {"refuse": True}),
    ("refuse", "What's the first step in building the scooter deck hinge SDH4?", {"refuse": True}),
    ("refuse", "Which grease goes on the HSC5 clamp bolts?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    print(len(Q), "questions")
