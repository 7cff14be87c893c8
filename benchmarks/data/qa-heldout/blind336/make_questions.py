"""Write questions.jsonl of the blind336 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` stores them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*names: str) -> str:
    """A pattern that every product ID in names appears as a whole word, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{n}\b)" for n in names)


KTM3_TOOLS = ["assembly fixture", "spring compressor", "socket driver", "grease gun", "rubber mallet",
              "torque wrench", "tilt test rig"]
MLT7_TOOLS = ["press nest", "arbor press", "grease gun", "spring compressor", "torque wrench", "circlip pliers",
              "tilt test rig"]
FSB5_TOOLS = ["inspection lamp", "arbor press", "torque wrench", "rubber mallet", "pull tester"]
NCB2_TOOLS = ["base fixture", "rubber mallet", "arbor press", "roll test track"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when you build a KTM3?", {"all": ["Clamp tilt housing"]}),
    ("first_last", "Which operation closes out the MLT7 routing?", {"all": ["Lock position test"]}),
    ("first_last", "How does the FSB5 base start, and what's the last thing before it leaves the station?",
     {"all": ["Inspect base casting", "Final inspection"]}),
    ("first_last", "NCB2 - which step comes first?", {"all": ["Load base"]}),
    ("first_last", "what's the final job on the nylon caster base", {"all": ["Roll test"]}),
    ("first_last", "For MLT7 and KTM3, what is the opening operation of each one?",
     {"all": ["Load mechanism frame", "Clamp tilt housing"]}),
    # product_tools
    ("product_tools", "List every tool needed to assemble the KTM3.", {"all": KTM3_TOOLS}),
    ("product_tools", "What tooling has to be at the stations for the multi-lock mechanism MLT7?", {"all": MLT7_TOOLS}),
    ("product_tools", "which tools go into putting together an NCB2?", {"all": NCB2_TOOLS}),
    ("product_tools", "Tools for FSB5, please.", {"all": FSB5_TOOLS}),
    ("product_tools", "Which tools do KTM3 and MLT7 have in common?",
     {"all": ["spring compressor", "grease gun", "torque wrench", "tilt test rig"],
      "none": ["socket driver", "circlip pliers", "press nest", "arbor press", "assembly fixture", "rubber mallet"]}),
    # product_parts
    ("product_parts", "Give me the full parts list for KTM3 with part numbers.",
     {"ids": ["p10940", "p10941", "p10942", "p10943", "p10945", "p10946", "p10947", "p10948"]}),
    ("product_parts", "Which part numbers go into one MLT7?",
     {"ids": ["p10940", "p10946", "p10949", "p10952", "p10953", "p10954", "p10955", "p10956"]}),
    ("product_parts", "What parts does the five-star caster base consume?",
     {"ids": ["p10940", "p10944", "p10950", "p10951", "p10959"]}),
    ("product_parts", "Which parts do the two caster bases, FSB5 and NCB2, share?", {"ids": ["p10944", "p10950"]}),
    # before_after
    ("before_after", "Which steps feed straight into step 6 of the KTM3?",
     {"all": ["Fit tension knob", "Mount seat plate"], "none": ["Tilt function check"]}),
    ("before_after", "In MLT7, what comes directly after Press lock rack?",
     {"all": ["Install lock pawl"], "none": ["Fit spring cartridge", "Load mechanism frame"]}),
    ("before_after", "Everything that has to be done, directly or indirectly, before the FSB5 pull-out test?",
     {"all": ["Insert casters", "Inspect base casting"],
      "none": ["Press taper bushing", "Screw on hub cover", "Final inspection"]}),
    ("before_after", "On FSB5, do the casters have to be in before the hub cover is screwed on?", {"yes": False}),
    ("before_after", "Which MLT7 operations depend on fitting the spring cartridge, all the way down the line?",
     {"all": ["Bolt on seat plate", "Attach release lever", "Lock position test"],
      "none": ["Press lock rack", "Install lock pawl", "Load mechanism frame"]}),
    ("before_after", "In NCB2, what is done just before the casters are fitted?",
     {"all": ["Press taper bushing"], "none": ["Roll test"]}),
    ("before_after", "KTM3: once the pivot bushings are greased, what's the next operation?",
     {"all": ["Mount seat plate"], "none": ["Insert torsion spring", "Fit tension knob"]}),
    # times
    ("times", "How long does step 4 of KTM3 take?", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "What's the total assembly time for the MLT7?", {"pattern": r"\b345\b|\b5\.75\b"}),
    ("times", "how many seconds is the roll test on the nylon base", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "Time for bolting the seat plate on in MLT7?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "KTM3 and NCB2 together: how much work time is that if I add both routings up?",
     {"pattern": r"\b795\b|\b13\.25\b"}),
    ("times", "How long does it take to get the torsion spring in on a KTM3?", {"pattern": r"\b75\b|\b1\.25 ?min"}),
    ("times", "What's the cycle time of op 40 on the multi-lock mechanism?", {"pattern": r"\b65\b"}),
    # counts
    ("counts", "How many steps are in the FSB5 instruction?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many twin-wheel casters does one NCB2 take?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many different tools does MLT7 use?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations do KTM3 and MLT7 have between them?", {"pattern": r"\b14\b|\bfourteen\b"}),
    ("counts", "how many M8 hex screws go into a KTM3", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "Number of distinct part numbers on the NCB2?", {"pattern": r"\b4\b|\bfour\b"}),
    # products_using
    ("products_using", "Which products need the torque wrench?",
     {"pattern": prods("KTM3", "MLT7", "FSB5"), "none": ["NCB2"]}),
    ("products_using", "Where is the arbor press used - on which products?",
     {"pattern": prods("MLT7", "FSB5", "NCB2"), "none": ["KTM3"]}),
    ("products_using", "Which of our products are assembled with a rubber mallet?",
     {"pattern": prods("KTM3", "FSB5", "NCB2"), "none": ["MLT7"]}),
    ("products_using", "Which products is part p10940 in?",
     {"pattern": prods("KTM3", "MLT7", "FSB5"), "none": ["NCB2"]}),
    ("products_using", "Which assemblies take the twin-wheel casters?",
     {"pattern": prods("FSB5", "NCB2"), "none": ["KTM3", "MLT7"]}),
    ("products_using", "Tilt test rig: which products is it needed for?",
     {"pattern": prods("KTM3", "MLT7"), "none": ["FSB5", "NCB2"]}),
    # loose_step
    ("loose_step", "In KTM3, which step is the one where the spring gets squeezed onto the pivot tube?",
     {"all": ["Insert torsion spring"]}),
    ("loose_step", "MLT7: what's the step called where the toothed rack is pushed into the frame?",
     {"all": ["Press lock rack"]}),
    ("loose_step", "Which FSB5 operation is the one where they yank on each caster to see it holds?",
     {"all": ["Pull-out test"]}),
    ("loose_step", "On the nylon base, what tool do we use when the sleeves get knocked into the legs?",
     {"all": ["rubber mallet"]}),
    ("loose_step", "How long is the KTM3 step where the lever gets screwed down?", {"pattern": r"\b120\b|\b2 ?min"}),
    ("loose_step", "MLT7 - which parts go in at the point where the pawl and its spring are fitted?",
     {"ids": ["p10953", "p10954"]}),
    # part_ref
    ("part_ref", "What is p10947?", {"all": ["pivot pin"]}),
    ("part_ref", "How many of p10958 does an NCB2 need?", {"pattern": r"\b5\b|\bfive\b"}),
    ("part_ref", "what's part p10955 for", {"all": ["spring cartridge"]}),
    ("part_ref", "Which step fits p10959, and on which product?", {"all": ["Screw on hub cover", "FSB5"]}),
    ("part_ref", "p10945 - what is it and how many go into a KTM3?",
     {"all": ["pivot bushing"], "pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "What torque are the M8 screws on the KTM3 tightened to?", {"refuse": True}),
    ("refuse", "How long does the FSB5 pull-out test take?", {"refuse": True}),
    ("refuse", "What colour is the NCB2 nylon base?", {"refuse": True}),
    ("refuse", "Who supplies the twin-wheel casters?", {"refuse": True}),
    ("refuse", "What's the total assembly time for the FSB5?", {"refuse": True}),
    ("refuse", "Which grease type is specified for the pivot bushings on the KTM3?", {"refuse": True}),
    ("refuse", "What is the rated load capacity of the FSB5 base in kilograms?", {"refuse": True}),
    ("refuse", "How many MLT7 units does the line build per shift?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
