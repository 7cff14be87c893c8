"""Write questions.jsonl of the blind700 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from collections import Counter
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids: str) -> str:
    """A pattern that every product ID appears as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


def step(name: str, number: int) -> str:
    return rf"{name}|\bstep {number}\b"


BIC3_TOOLS = ["deburring tool", "arbor press", "nut driver", "gasket roller", "trim cap fixture", "torque driver",
              "balance stand"]
DRC6_TOOLS = ["bench vise", "tap wrench", "torque driver", "pin punch", "clip pliers", "strap wrench", "thread gauge",
              "crimping tool"]
BIS5_TOOLS = ["forming fixture", "grommet pliers", "rivet gun", "spacer jig", "torque driver", "paint pen",
              "surface plate"]
DRP4_TOOLS = ["press nest", "arbor press", "pin punch", "hex key", "thread gauge", "bag sealer"]

Q = [
    # first_last
    ("first_last", "Name the first operation on the BIC3 blade iron.", {"all": ["Deburr casting"]}),
    ("first_last", "Fill in the blank: the BIC3 routing ends with ______.", {"all": ["Balance check"]}),
    ("first_last", "which task opens the DRC6 routing sheet?", {"all": ["Clamp coupler body"]}),
    ("first_last", "What's the very last job on a DRC6 coupler?", {"all": ["Attach safety cable"]}),
    ("first_last", "BIS5 - what do you start with?", {"all": ["Clamp iron blank"]}),
    ("first_last", "State the final step of the DRP4 process.", {"all": ["Bag coupler"]}),
    # product_tools
    ("product_tools", "List every tool an operator needs to build BIC3.", {"all": BIC3_TOOLS}),
    ("product_tools", "Which tools and fixtures show up on the DRC6 routing?", {"all": DRC6_TOOLS}),
    ("product_tools", "Name all the tooling used on the stamped steel blade iron BIS5.", {"all": BIS5_TOOLS}),
    ("product_tools", "what equipment does the DRP4 coupler call for", {"all": DRP4_TOOLS}),
    ("product_tools", "Is a torque driver needed anywhere in the DRP4 process?", {"yes": False}),
    # product_parts
    ("product_parts", "List the part numbers that go into BIC3.",
     {"ids": ["p17020", "p17022", "p17023", "p17024", "p17025", "p17026"]}),
    ("product_parts", "Which parts does the DRC6 coupler consume? Give the part numbers.",
     {"ids": ["p17021", "p17027", "p17028", "p17029", "p17030", "p17031"]}),
    ("product_parts", "Name every component of the BIS5 iron with its part number.",
     {"ids": ["p17020", "p17026", "p17032", "p17033", "p17034", "p17035", "p17036"]}),
    ("product_parts", "parts list for DRP4?", {"ids": ["p17021", "p17037", "p17038", "p17039"]}),
    # before_after
    ("before_after", "On BIC3, which steps lead directly into torquing the flange screws?",
     {"all": ["Insert blade bolts", "Snap trim cap"], "none": ["Balance check", "Deburr casting"]}),
    ("before_after", "State everything that has to be done on BIC3 before the balance check.",
     {"all": ["Deburr casting", "Press grommets", "Insert blade bolts", "Lay flange gasket", "Snap trim cap",
              "Torque flange screws"]}),
    ("before_after", "Once the hairpin clip is fitted on DRC6, which op follows straight after it?",
     {"all": ["Thread downrod"], "none": ["Check thread engagement", "Attach safety cable"]}),
    ("before_after", "Before the downrod can be screwed into the DRC6 coupler, what must already be done?",
     {"all": ["Clamp coupler body", "Chase set screw threads", "Drive set screws", "Insert clevis pin",
              "Fit hairpin clip"], "none": ["Check thread engagement", "Attach safety cable"]}),
    ("before_after", "What is the prerequisite for placing the blade spacers on BIS5?",
     {"all": ["Fit grommets"], "none": ["Rivet reinforcing plate", "Mount iron on motor"]}),
    ("before_after", "BIS5: after riveting the reinforcing plate, which step comes next?",
     {"all": ["Mount iron on motor"], "none": ["Place blade spacers", "Fit grommets"]}),
    ("before_after", "In DRP4, what do you do right after driving the cross pin?",
     {"all": ["Tighten set screw"], "none": ["Gauge threads", "Bag coupler", "Press nylon bushing"]}),
    # times
    ("times", "How long does step 2 of BIC3 take?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "How much time is allowed for spinning the BIC3 iron on the balance stand?",
     {"pattern": r"\b120\b|\b2 min"}),
    ("times", "State the total assembly time for one BIC3.", {"pattern": r"\b410\b|\b6 min\w* (and )?50"}),
    ("times", "How many seconds is op 40 on the DRC6 sheet?", {"pattern": r"\b30(\.0)?\s*(s\b|sec)"}),
    ("times", "Add up the standard times on DRC6 - what do you get?", {"pattern": r"\b260\b"}),
    ("times", "how long does checking the threads take on DRP4", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "Total time to put together one DRP4 coupler?", {"pattern": r"\b270\b|\b4\.5 min"}),
    # counts
    ("counts", "How many steps are on the BIC3 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Count the operations for DRC6.", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "DRP4 has how many steps?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does the BIS5 iron need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct part numbers go into DRP4?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many blind rivets hold the reinforcing plate on BIS5?", {"pattern": r"\b4\b|\bfour\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?",
     {"pattern": products("BIC3", "DRC6", "BIS5"), "none": ["DRP4"]}),
    ("products_using", "Name the products where an arbor press is used.",
     {"pattern": products("BIC3", "DRP4"), "none": ["DRC6", "BIS5"]}),
    ("products_using", "On which assemblies do we need the pin punch?",
     {"pattern": products("DRC6", "DRP4"), "none": ["BIC3", "BIS5"]}),
    ("products_using", "Which products take part p17020?",
     {"pattern": products("BIC3", "BIS5"), "none": ["DRC6", "DRP4"]}),
    ("products_using", "List the products that use M6 set screws.",
     {"pattern": products("DRC6", "DRP4"), "none": ["BIC3", "BIS5"]}),
    ("products_using", "Where do the flange screws p17026 get used?",
     {"pattern": products("BIC3", "BIS5"), "none": ["DRC6", "DRP4"]}),
    # loose_step
    ("loose_step", "On BIC3, which step is the one where the cork seal goes onto the motor face?",
     {"pattern": step("Lay flange gasket", 4)}),
    ("loose_step", "In DRC6, name the op where the clip gets pushed through the end of the pin.",
     {"pattern": step("Fit hairpin clip", 5)}),
    ("loose_step", "BIS5 - which step is the riveting one?", {"pattern": step("Rivet reinforcing plate", 3)}),
    ("loose_step", "What's the packing step on DRP4 called?", {"pattern": step("Bag coupler", 6)}),
    ("loose_step", "Which BIC3 step has you spin the iron to find its heavy side?",
     {"pattern": step("Balance check", 7)}),
    ("loose_step", "On DRC6, which operation cleans up the threads in the set screw holes?",
     {"pattern": step("Chase set screw threads", 2)}),
    # part_ref
    ("part_ref", "What is p17024 used for?", {"all": ["flange gasket"]}),
    ("part_ref", "How many of part p17023 go on one BIC3 iron?", {"pattern": r"(?<!step )\b3\b|\bthree\b"}),
    ("part_ref", "What is p17030 and in which step is it fitted?", {"all": ["downrod pipe", "Thread downrod"]}),
    ("part_ref", "Tell me what part p17034 is.", {"all": ["rivet"]}),
    ("part_ref", "how many p17035 does a BIS5 iron need", {"pattern": r"(?<!step )\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "What torque is the set screw on DRP4 tightened to?", {"refuse": True}),
    ("refuse", "How long does fitting the grommets take on BIS5?", {"refuse": True}),
    ("refuse", "State the total cycle time of the BIS5 blade iron.", {"refuse": True}),
    ("refuse", "Who supplies the rubber grommets?", {"refuse": True}),
    ("refuse", "What material is the DRC6 coupler body made of?", {"refuse": True}),
    ("refuse", "How many operators work the DRP4 press station?", {"refuse": True}),
    ("refuse", "What crimp height is specified for the safety cable ferrule on DRC6?", {"refuse": True}),
    ("refuse", "Name the first step for the downrod coupler DRC9.", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, expect in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": expect}) + "\n")
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
