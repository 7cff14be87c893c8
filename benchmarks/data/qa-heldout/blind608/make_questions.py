"""Write questions.jsonl of the blind608 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored; product IDs EDM4, TTH2, GTH6, CDB9 are no substring of one another).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

S60 = r"\b60\b|\b1(\.0)?\s*min"
S90 = r"\b90\b|\b1\.5\s*min"
S120 = r"\b120\b|\b2(\.0)?\s*min"

Q = [
    # first_last
    ("first_last", "Which operation do we start EDM4 with?",
     {"all": ["Seat clamp base"], "none": ["Check swivel torque"]}),
    ("first_last", "What's the last thing done on the TTH2 thumb throttle before it leaves the line?",
     {"all": ["Signal test"], "none": ["Load lower shell"]}),
    ("first_last", "first job on the GTH6 twist throttle?",
     {"all": ["Fit throttle body"], "none": ["Press end cap"]}),
    ("first_last", "How does the CDB9 bracket routing end - what's the final operation?",
     {"all": ["Release test"], "none": ["Clamp bracket arm"]}),
    ("first_last", "On TTH2, what gets done at op 10, the very first op?",
     {"all": ["Load lower shell"], "none": ["Signal test"]}),
    ("first_last", "Which operation closes out the GTH6 assembly?",
     {"all": ["Press end cap"], "none": ["Fit throttle body"]}),
    # product_tools
    ("product_tools", "Which tools do I need to stage at the EDM4 station?",
     {"all": ["mount fixture", "shim roller", "torque driver", "arbor press", "clip pliers", "torque gauge"]}),
    ("product_tools", "List every tool used to build TTH2.",
     {"all": ["housing nest", "soldering iron", "gland pliers", "magnet inserter", "spring hook",
              "lever fixture", "torque driver", "throttle tester"]}),
    ("product_tools", "what tooling does the GTH6 twist throttle housing take",
     {"all": ["handlebar mandrel", "magnet inserter", "soldering iron", "spring hook", "grip press", "arbor press"]}),
    ("product_tools", "Tools for the CDB9 stem bracket, all of them please.",
     {"all": ["mount fixture", "shim roller", "torque driver", "grease brush", "torque wrench", "release gauge"]}),
    ("product_tools", "Which tools does TTH2 have in common with GTH6?",
     {"all": ["soldering iron", "magnet inserter", "spring hook"],
      "none": ["torque driver", "arbor press", "housing nest", "grip press"]}),
    # product_parts
    ("product_parts", "Which part numbers go into EDM4?",
     {"ids": ["p15480", "p15481", "p15482", "p15483", "p15484", "p15485", "p15486"]}),
    ("product_parts", "Give me the complete parts list for the TTH2 throttle housing.",
     {"ids": ["p15480", "p15487", "p15488", "p15489", "p15490", "p15491", "p15492", "p15493"]}),
    ("product_parts", "What parts does GTH6 consume?",
     {"ids": ["p15488", "p15491", "p15494", "p15495", "p15496", "p15497"]}),
    ("product_parts", "bill of materials for CDB9?",
     {"ids": ["p15480", "p15482", "p15498", "p15499"]}),
    # before_after
    ("before_after", "On EDM4, which steps feed directly into clipping the cable guide?",
     {"all": ["Close clamp cap", "Mount display cradle"], "none": ["Check swivel torque"]}),
    ("before_after", "Before I can close the clamp cap on EDM4, which operations must all be done?",
     {"all": ["Fit rubber shims", "Seat clamp base"],
      "none": ["Press swivel joint", "Mount display cradle", "Clip cable guide", "Check swivel torque"]}),
    ("before_after", "What comes right after the swivel joint is pressed in on the EDM4 mount?",
     {"all": ["Mount display cradle"], "none": ["Fit rubber shims", "Close clamp cap", "Check swivel torque"]}),
    ("before_after", "Which ops are the immediate predecessors of op 60 on TTH2?",
     {"all": ["Fit cable gland", "Hook torsion spring"],
      "none": ["Screw housing cover", "Signal test"]}),
    ("before_after", "Does inserting the magnet on TTH2 have to wait for the sensor board to be soldered?",
     {"yes": False}),
    ("before_after", "Everything that has to be finished before the stem bolts get tightened on CDB9?",
     {"all": ["Clamp bracket arm", "Fit rubber shims", "Mount quick-release plate", "Grease plate rails"],
      "none": ["Release test"]}),
    ("before_after", "GTH6: once the sensor board is soldered, what's the next operation?",
     {"all": ["Install return spring"], "none": ["Press end cap", "Fit throttle body"]}),
    # times
    ("times", "How long is step 4 on EDM4?", {"pattern": S90}),
    ("times", "What's the total work content of EDM4 in seconds?", {"pattern": r"\b380\b"}),
    ("times", "how much time do steps 2 and 3 of EDM4 take together", {"pattern": r"\b70\b"}),
    ("times", "Cycle time for op 20 on TTH2?", {"pattern": S60}),
    ("times", "How long does the signal test on the thumb throttle TTH2 take?", {"pattern": r"\b55\b"}),
    ("times", "Add up all the TTH2 operation times for me.", {"pattern": r"\b285\b"}),
    ("times", "How long does soldering the sensor board take on GTH6?", {"pattern": S90}),
    ("times", "If I sum every step of GTH6, what total do I get?", {"pattern": r"\b265\b"}),
    # counts
    ("counts", "How many steps are in the EDM4 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations does TTH2 have?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Number of distinct parts in GTH6?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many different tools does the CDB9 bracket need", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many tools get called up for TTH2 in total?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many part numbers are on the EDM4 build?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?",
     {"all": ["EDM4", "TTH2", "CDB9"], "none": ["GTH6"]}),
    ("products_using", "Where is the soldering iron used - which products?",
     {"all": ["TTH2", "GTH6"], "none": ["EDM4", "CDB9"]}),
    ("products_using", "Which assemblies take part p15480?",
     {"all": ["EDM4", "TTH2", "CDB9"], "none": ["GTH6"]}),
    ("products_using", "Which products is the magnet p15491 fitted in?",
     {"all": ["TTH2", "GTH6"], "none": ["EDM4", "CDB9"]}),
    ("products_using", "Which of our builds need the shim roller?",
     {"all": ["EDM4", "CDB9"], "none": ["TTH2", "GTH6"]}),
    ("products_using", "what products is the arbor press needed for",
     {"all": ["EDM4", "GTH6"], "none": ["TTH2", "CDB9"]}),
    # loose_step
    ("loose_step", "In EDM4, what tool do we use for the bit where the ball joint is pushed into the arm socket?",
     {"all": ["arbor press"]}),
    ("loose_step", "Which operation on TTH2 is the one where the lever spring gets its leg hooked behind the stop?",
     {"all": ["Hook torsion spring"]}),
    ("loose_step", "For GTH6, how long is the part where the spring gets hooked between the drum and the body stop?",
     {"pattern": r"\b40\b"}),
    ("loose_step", "On CDB9, what does the operator use when putting grease on the plate rails?",
     {"all": ["grease brush"]}),
    ("loose_step", "TTH2 - which tool is used for pushing the gland into the shell exit?",
     {"all": ["gland pliers"]}),
    ("loose_step", "The EDM4 step where we check how tight the swivel holds: how long is it?",
     {"pattern": S120}),
    # part_ref
    ("part_ref", "What is p15493 for?", {"all": ["cable gland"]}),
    ("part_ref", "How many p15480 screws go into one TTH2?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "How many of part p15480 does an EDM4 take altogether?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "In which step of GTH6 is p15496 fitted?", {"all": ["Install return spring"]}),
    ("part_ref", "what's p15499 and which product is it in", {"all": ["quick-release plate", "CDB9"]}),
    # refuse
    ("refuse", "How long does the release test take on CDB9?", {"refuse": True}),
    ("refuse", "What torque are the TTH2 cover screws tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the hall sensor board?", {"refuse": True}),
    ("refuse", "What's the planned hourly output of the EDM4 line?", {"refuse": True}),
    ("refuse", "Which station is GTH6 built on?", {"refuse": True}),
    ("refuse", "What grade of grease goes on the CDB9 rails?", {"refuse": True}),
    ("refuse", "How much does the EDM4 display cradle cost?", {"refuse": True}),
    ("refuse", "What hall output voltage should TTH2 read at full throttle?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    counts: dict[str, int] = {}
    for cat, _, _ in Q:
        counts[cat] = counts.get(cat, 0) + 1
    print(len(Q), counts)


if __name__ == "__main__":
    main()
