"""Write questions.jsonl of the blind172 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored;
a minute form is accepted where a minute answer is natural).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

MRB4_TOOLS = ["bracket fixture", "bearing press", "rubber mallet", "feeler gauge", "torque wrench", "grease gun", "dial gauge"]
HPU8_TOOLS = ["assembly stand", "torque wrench", "hex key", "oil dispenser", "crimping tool", "pressure test rig"]
STT6_TOOLS = ["tiller fixture", "cable puller", "crimping tool", "torque wrench", "grease gun", "switch tester"]
MRB4_PARTS = ["p8680", "p8681", "p8682", "p8683", "p8684", "p8685", "p8686", "p8687"]
HPU8_PARTS = ["p8688", "p8689", "p8690", "p8691", "p8692", "p8693", "p8694", "p8695", "p8696"]
STT6_PARTS = ["p8697", "p8698", "p8696", "p8699", "p8690", "p8686", "p8687"]

Q = [
    # first_last
    ("first_last", "What's the very first thing you do when building the mast roller bracket MRB4?", {"all": ["Clamp bracket plate"]}),
    ("first_last", "Which operation closes out MRB4?", {"all": ["Check roller play"]}),
    ("first_last", "hpu8 - what's the opening op?", {"all": ["Mount pump motor"]}),
    ("first_last", "What is the final operation on the hydraulic pump unit?", {"all": ["Pressure test"]}),
    ("first_last", "On the steering tiller STT6, which step do we start with?", {"all": ["Clamp tiller arm"]}),
    ("first_last", "last step for STT6?", {"all": ["Function test"]}),
    # product_tools
    ("product_tools", "List every tool I need to build MRB4.", {"all": MRB4_TOOLS}),
    ("product_tools", "Which tools does the hydraulic pump unit HPU8 call for?", {"all": HPU8_TOOLS}),
    ("product_tools", "What tooling has to be at the station to put together the STT6 tiller?", {"all": STT6_TOOLS}),
    ("product_tools", "Does MRB4 need a torque wrench anywhere?", {"yes": True}),
    ("product_tools", "Is a bearing press used on the steering tiller?", {"yes": False}),
    # product_parts
    ("product_parts", "Which parts go into MRB4?", {"ids": MRB4_PARTS}),
    ("product_parts", "Give me the full parts list for the hydraulic pump unit.", {"ids": HPU8_PARTS}),
    ("product_parts", "what part numbers does STT6 use", {"ids": STT6_PARTS}),
    ("product_parts", "Which parts are fitted when the manifold block is mounted on HPU8?", {"ids": ["p8692", "p8693"]}),
    # before_after
    ("before_after", "What has to be finished before the axle nut on MRB4 can be tightened?",
     {"all": ["Insert roller axle", "Set side shims"], "none": ["Grease roller", "Check roller play"]}),
    ("before_after", "On MRB4, does setting the side shims depend on pressing the roller bearing?", {"yes": False}),
    ("before_after", "Before we attach the oil tank on HPU8, which ops must be done, all the way back to the start?",
     {"all": ["Fit gear pump", "Install relief valve", "Mount manifold block", "Mount pump motor"],
      "none": ["Fill hydraulic oil", "Connect motor leads", "Pressure test"]}),
    ("before_after", "Once the oil tank is on the HPU8, what can be started next?",
     {"all": ["Fill hydraulic oil", "Connect motor leads"], "none": ["Fit gear pump", "Mount manifold block"]}),
    ("before_after", "Does installing the relief valve on the pump unit have to wait for the gear pump to be fitted?", {"yes": False}),
    ("before_after", "On STT6, what comes just before greasing the pivot?", {"all": ["Fit pivot washers"], "none": ["Function test"]}),
    ("before_after", "Is the handle head on the tiller mounted after the cable lugs are crimped?", {"yes": True}),
    # times
    ("times", "How long does step 2 of MRB4 take, in minutes?", {"pattern": r"\b90\b|\b1[.,]5\b"}),
    ("times", "What's the total time to build one MRB4, in minutes?",
     {"pattern": r"\b395\b|\b6[.,]58\b|\b6[.,]6\b|6 min\w* (and )?35"}),
    ("times", "Is the roller play check on MRB4 under two minutes?", {"yes": False}),
    ("times", "How many minutes does the pressure test on HPU8 take?", {"pattern": r"\b120\b|\b2(?:[.,]0)? ?min"}),
    ("times", "HPU8 from start to finish - how long in total, in minutes?", {"pattern": r"\b525\b|\b8[.,]75\b"}),
    ("times", "how long is op 50 on the pump unit, in min", {"pattern": r"\b80\b|\b1[.,]33?\b"}),
    ("times", "How long does filling the oil take on HPU8?", {"pattern": r"\b90\b|\b1[.,]5 ?min"}),
    # counts
    ("counts", "How many steps are there in MRB4?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations are on the HPU8 routing sheet?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does the steering tiller need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct parts go into HPU8?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "How many side shims are laid on the MRB4 bracket?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many tools are used on the mast roller bracket?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Which products use a torque wrench?", {"all": ["MRB4", "HPU8", "STT6"]}),
    ("products_using", "Where is the grease gun used?", {"pattern": r"\bMRB4\b.*\bSTT6\b|\bSTT6\b.*\bMRB4\b", "none": ["HPU8"]}),
    ("products_using", "Which products need the crimping tool?", {"pattern": r"\bHPU8\b.*\bSTT6\b|\bSTT6\b.*\bHPU8\b", "none": ["MRB4"]}),
    ("products_using", "Which assemblies use part p8690?", {"pattern": r"\bHPU8\b.*\bSTT6\b|\bSTT6\b.*\bHPU8\b", "none": ["MRB4"]}),
    ("products_using", "What products is the grease nipple p8687 fitted to?", {"pattern": r"\bMRB4\b.*\bSTT6\b|\bSTT6\b.*\bMRB4\b", "none": ["HPU8"]}),
    ("products_using", "Which product uses the hex key?", {"pattern": r"\bHPU8\b", "none": ["MRB4", "STT6"]}),
    # loose_step
    ("loose_step", "On MRB4, which step is the one where the bearing gets pressed into the roller?", {"all": ["Press roller bearing"]}),
    ("loose_step", "what tool do I use on MRB4 when I'm greasing the bearing?", {"all": ["grease gun"]}),
    ("loose_step", "HPU8: the op where the oil gets poured in - what number is it?", {"pattern": r"\b(60|6)\b"}),
    ("loose_step", "On the pump unit, the step where the leads get hooked up to the solenoid - which tool is that?", {"all": ["crimping tool"]}),
    ("loose_step", "STT6: the bit where the cable is threaded through the arm tube, what tool do I grab?", {"all": ["cable puller"]}),
    ("loose_step", "On the tiller, which step has the washers slid onto the pivot pin?", {"all": ["Fit pivot washers"]}),
    # part_ref
    ("part_ref", "What is p8693?", {"all": ["O-ring"]}),
    ("part_ref", "How many of part p8684 go into MRB4?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Which step uses p8691?", {"all": ["Install relief valve"]}),
    ("part_ref", "what's part p8699?", {"all": ["handle head"]}),
    ("part_ref", "how many p8696 does the pump unit need", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "What torque is the relief valve tightened to on HPU8?", {"refuse": True}),
    ("refuse", "Which grade of hydraulic oil goes into the pump unit?", {"refuse": True}),
    ("refuse", "What does one HPU8 cost to build?", {"refuse": True}),
    ("refuse", "Who supplies the mast roller for MRB4?", {"refuse": True}),
    ("refuse", "How many minutes does the function test on STT6 take?", {"refuse": True}),
    ("refuse", "How long does the whole STT6 tiller take to assemble, in minutes?", {"refuse": True}),
    ("refuse", "How many MRB4 brackets does the line turn out per shift?", {"refuse": True}),
    ("refuse", "What colour is the oil tank on the hydraulic pump unit?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
