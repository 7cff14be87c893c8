"""Write questions.jsonl of the blind9 held-out set (run from anywhere: python make_questions.py).

Expectations follow the committed documents in docs/ (checked with `kb show`): times in seconds as the
knowledge base stores them, counts as tolerant patterns, part lists as exact `ids`, before/after
questions with `none` for the steps that must not be named. Scoring rules: HELDOUT_RULES in
assemplanner/bench/qa.py.
"""
from __future__ import annotations

import json
from pathlib import Path

OUT = Path(__file__).resolve().parent / "questions.jsonl"


def secs(n: int) -> dict:
    return {"pattern": rf"\b{n}\s*(s|sec|secs|second|seconds)\b"}


def count(n: int, words: str) -> dict:
    return {"pattern": rf"\b{n}\b.*({words})"}


STEPS = "steps|step|operations|ops|work steps"
TOOLS = "tools|tool|tooling"
PARTS = "parts|part numbers|components|items"

HTR4_TOOLS = ["holding fixture", "arbor press", "grease dispenser", "electric screwdriver", "torque wrench",
              "crimping pliers", "test battery pack"]
LBW3_TOOLS = ["assembly nest", "electric screwdriver", "arbor press", "crimping pliers", "ESD tweezers",
              "airflow test bench"]
SMX2_TOOLS = ["mixer fixture", "torque wrench", "grease dispenser", "nut runner", "arbor press", "circlip pliers",
              "run-in test stand"]
SIR6_TOOLS = ["soleplate nest", "seal press", "electric screwdriver", "crimping pliers", "hi-pot tester"]

HTR4_PARTS = [f"p{n}" for n in range(2701, 2714)]
LBW3_PARTS = [f"p{n}" for n in range(2721, 2730)] + ["p2713"]
SMX2_PARTS = [f"p{n}" for n in range(2741, 2756) if n != 2746] + ["p2764"]
SIR6_PARTS = [f"p{n}" for n in range(2761, 2771)]

Q: list[tuple[str, str, dict]] = [
    # first_last (7)
    ("first_last", "last op on the hedge trimmer", {"all": ["Run test"]}),
    ("first_last", "lbw3 first op", {"all": ["Place housing half"]}),
    ("first_last", "what closes out the leaf blower line", {"all": ["Airflow test"]}),
    ("first_last", "smx2 - what do we start with", {"all": ["Mount head housing"]}),
    ("first_last", "final step stand mixer", {"all": ["Run-in test"]}),
    ("first_last", "steam iron, first thing done", {"all": ["Place soleplate"]}),
    ("first_last", "whats the last task on sir6", {"all": ["Hi-pot test"]}),
    # product_tools (6)
    ("product_tools", "tooling for htr4", {"all": HTR4_TOOLS}),
    ("product_tools", "which tools does the leaf blower need", {"all": LBW3_TOOLS, "none": ["nut runner", "torque wrench"]}),
    ("product_tools", "smx2 tool list", {"all": SMX2_TOOLS, "none": ["electric screwdriver", "crimping pliers"]}),
    ("product_tools", "what tools on the steam iron line", {"all": SIR6_TOOLS, "none": ["torque wrench", "arbor press"]}),
    ("product_tools", "is a torque wrench needed for smx2", {"yes": True}),
    ("product_tools", "tool at op 50 on the blower", {"all": ["ESD tweezers"]}),
    # product_parts (5)
    ("product_parts", "parts list htr4", {"ids": HTR4_PARTS}),
    ("product_parts", "bom leaf blower", {"ids": LBW3_PARTS}),
    ("product_parts", "what components go into smx2", {"ids": SMX2_PARTS}),
    ("product_parts", "sir6 part numbers", {"ids": SIR6_PARTS}),
    ("product_parts", "parts fitted at step 8 on the stand mixer", {"ids": ["p2751", "p2752", "p2753"]}),
    # before_after (9)
    ("before_after", "htr4 step 8 - what comes directly before",
     {"all": ["Fit blade guard", "Wire trigger switch"], "none": ["Attach blade set", "Install motor", "Insert crank gear"]}),
    ("before_after", "hedge trimmer: everything that has to be done before the blade guard goes on",
     {"all": ["Attach blade set", "Install motor", "Insert crank gear", "Press motor pinion", "Mount gearbox housing"],
      "none": ["Wire trigger switch", "Close handle shells", "Run test"]}),
    ("before_after", "after install motor on htr4 whats next",
     {"all": ["Attach blade set", "Wire trigger switch"], "none": ["Fit blade guard", "Close handle shells", "Run test"]}),
    ("before_after", "lbw3 op 60 - all ops that must be finished before it",
     {"all": ["Place housing half", "Mount fan motor", "Press impeller", "Lay wiring harness", "Fit speed controller"],
      "none": ["Attach blower tube", "Airflow test"]}),
    ("before_after", "op 30 on the leaf blower, what comes straight after",
     {"all": ["Close housing"], "none": ["Attach blower tube", "Airflow test"]}),
    ("before_after", "smx2 what follows right after join head to pedestal",
     {"all": ["Fit tilt lock lever", "Mount bowl clamp plate"], "none": ["Run-in test"]}),
    ("before_after", "stand mixer step 5 immediate predecessors",
     {"all": ["Install motor", "Mount speed control board"], "none": ["Mount head housing"]}),
    ("before_after", "everything downstream of install water tank on the iron",
     {"all": ["Close rear cover", "Fit temperature dial", "Hi-pot test"],
      "none": ["Connect power cord", "Mount thermostat", "Fit chamber seal", "Place soleplate"]}),
    ("before_after", "sir6 step 6 direct predecessors",
     {"all": ["Install water tank", "Connect power cord"], "none": ["Fit chamber seal", "Mount thermostat", "Place soleplate"]}),
    # times (9)
    ("times", "std time step 5 htr4", secs(90)),
    ("times", "how long to install the motor on the hedge trimmer", secs(60)),
    ("times", "lbw3 op 80 duration", secs(150)),
    ("times", "press impeller takes how long", secs(45)),
    ("times", "leaf blower total build time", secs(585)),
    ("times", "smx2 planetary gearbox fit, secs", secs(90)),
    ("times", "total work content stand mixer", secs(700)),
    ("times", "cycle time for the run-in test", secs(180)),
    ("times", "hedge trimmer overall assembly time", secs(470)),
    # counts (7)
    ("counts", "how many steps htr4", count(9, STEPS)),
    ("counts", "no. of ops on lbw3", count(8, STEPS)),
    ("counts", "how many different part numbers on smx2", count(15, PARTS)),
    ("counts", "how many tools does the steam iron need", count(5, TOOLS)),
    ("counts", "number of distinct tools on the hedge trimmer", count(7, TOOLS)),
    ("counts", "qty of self-tapping screws at op 60 on the blower", {"all": ["self-tapping"], "pattern": r"\b8\b"}),
    ("counts", "how many steps on the iron", count(8, STEPS)),
    # products_using (8)
    ("products_using", "which products use the grease dispenser", {"all": ["HTR4", "SMX2"], "none": ["LBW3", "SIR6"]}),
    ("products_using", "torque wrench - on which products", {"all": ["HTR4", "SMX2"], "none": ["LBW3", "SIR6"]}),
    ("products_using", "what do we build with the electric screwdriver", {"all": ["HTR4", "LBW3", "SIR6"], "none": ["SMX2"]}),
    ("products_using", "p2713 gets fitted in which products", {"all": ["HTR4", "LBW3"], "none": ["SMX2", "SIR6"]}),
    ("products_using", "which units take the m3 screws", {"all": ["SMX2", "SIR6"], "none": ["HTR4", "LBW3"]}),
    ("products_using", "crimping pliers needed on which lines", {"all": ["HTR4", "LBW3", "SIR6"], "none": ["SMX2"]}),
    ("products_using", "arbor press, what products is it used on", {"all": ["HTR4", "LBW3", "SMX2"], "none": ["SIR6"]}),
    ("products_using", "which products require circlip pliers", {"all": ["SMX2"], "none": ["HTR4", "LBW3", "SIR6"]}),
    # loose_step (7)
    ("loose_step", "where does the impeller get fitted on lbw3", {"all": ["Press impeller"]}),
    ("loose_step", "which step handles the power cord on the iron", {"all": ["Connect power cord"]}),
    ("loose_step", "hedge trimmer - where do the blades go on", {"all": ["Attach blade set"]}),
    ("loose_step", "smx2 when does the hinge pin go in", {"all": ["Join head to pedestal"]}),
    ("loose_step", "which op puts the nozzle on the leaf blower", {"all": ["Attach blower tube"]}),
    ("loose_step", "steam iron, step where the dial is pushed on", {"all": ["Fit temperature dial"]}),
    ("loose_step", "where's the safety lever hooked in on htr4", {"all": ["Wire trigger switch"]}),
    # part_ref (6)
    ("part_ref", "p2706 what is it", {"all": ["blade set", "HTR4"]}),
    ("part_ref", "p2755 goes in at which step", {"all": ["SMX2"], "pattern": r"(Run-in test|step 10)"}),
    ("part_ref", "where does p2725 go", {"all": ["battery socket", "LBW3"], "pattern": r"(Lay wiring harness|op 40|step 4)"}),
    ("part_ref", "p2764?", {"all": ["M3 screw", "SMX2", "SIR6"]}),
    ("part_ref", "pcs of p2708 per trimmer", {"all": ["shoulder bolt"], "pattern": r"\b3\b"}),
    ("part_ref", "p2768 which product", {"all": ["SIR6", "strain relief"]}),
    # refuse (9): not stated in the documents; no part ID in any of them
    ("refuse", "tightening torque for the shoulder bolts on htr4", {"refuse": True}),
    ("refuse", "what colour is the smx2 head cover", {"refuse": True}),
    ("refuse", "who supplies the brushless motor for the leaf blower", {"refuse": True}),
    ("refuse", "unit cost of the soleplate on the steam iron", {"refuse": True}),
    ("refuse", "how long does the hi-pot test take on sir6", {"refuse": True}),
    ("refuse", "lawn mower lmw9 last op", {"refuse": True}),
    ("refuse", "what happens at step 14 on the hedge trimmer", {"refuse": True}),
    ("refuse", "test voltage for the hi-pot test on the iron", {"refuse": True}),
    ("refuse", "grease type for the planetary gearbox smx2", {"refuse": True}),
]


def main() -> None:
    with OUT.open("w", encoding="utf-8") as f:
        for cat, q, expect in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": expect}, ensure_ascii=False) + "\n")


if __name__ == "__main__":
    main()
