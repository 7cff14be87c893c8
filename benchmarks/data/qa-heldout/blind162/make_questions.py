"""Write questions.jsonl of the blind162 held-out set (run from this folder).

    python make_questions.py

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

HAJ6_TOOLS = ["holding fixture", "grease dispenser", "arbor press", "clip press", "torque driver", "adjuster test rig"]
FLB9_TOOLS = ["bracket nest", "rivet nut tool", "bushing press", "torque driver", "hex key", "label printer",
              "inspection gauge"]
TLS7_TOOLS = ["assembly fixture", "contact pliers", "seal ring cone", "grease dispenser", "clip press",
              "bulb gripper", "continuity tester"]
DRM5_TOOLS = ["module fixture", "paste dispenser", "torque driver", "seal ring cone", "guide press",
              "connector pliers", "photometer"]

HAJ6_PARTS = ["p9740", "p9741", "p9742", "p9743", "p9744", "p9745", "p9746"]
FLB9_PARTS = ["p9750", "p9751", "p9752", "p9753", "p9754", "p9755", "p9756", "p9757", "p9745"]
TLS7_PARTS = ["p9760", "p9761", "p9762", "p9763", "p9764"]
DRM5_PARTS = ["p9770", "p9771", "p9772", "p9773", "p9774", "p9775", "p9776", "p9777", "p9762"]

Q = [
    # first_last
    ("first_last", "hey assistant, what's the very first thing we do when we build a HAJ6?", {"all": ["Mount housing"]}),
    ("first_last", "Tell me the last operation on the fog lamp bracket FLB9.", {"all": ["Final inspection"]}),
    ("first_last", "I'd like to know how the job on the TLS7 tail light socket starts", {"all": ["Load socket body"]}),
    ("first_last", "give me the final step for DRM5 please", {"all": ["Light output test"]}),
    ("first_last", "Which operation wraps up the headlamp adjuster?", {"all": ["Travel test"]}),
    ("first_last", "show me where the FLB9 routing begins", {"all": ["Load bracket"]}),
    # product_tools
    ("product_tools", "Tell me every tool I need on the HAJ6 line.", {"all": HAJ6_TOOLS}),
    ("product_tools", "give me the complete list of tools for the fog lamp bracket", {"all": FLB9_TOOLS}),
    ("product_tools", "hey assistant, what tooling does TLS7 call for", {"all": TLS7_TOOLS}),
    ("product_tools", "Could you show me which tools have to be at the station for DRM5?", {"all": DRM5_TOOLS}),
    ("product_tools", "I need the tools for the tail light socket, all of them please", {"all": TLS7_TOOLS}),
    # product_parts
    ("product_parts", "list all the parts that go into the HAJ6", {"ids": HAJ6_PARTS}),
    ("product_parts", "Give me the bill of parts for the fog lamp bracket, part numbers please.", {"ids": FLB9_PARTS}),
    ("product_parts", "hey, what parts do I have to stage for a TLS7?", {"ids": TLS7_PARTS}),
    ("product_parts", "Show me every part number used on the daytime running light module", {"ids": DRM5_PARTS}),
    # before_after
    ("before_after", "Tell me everything that has to be done before the motor gets installed on HAJ6.",
     {"all": ["Mount housing", "Insert worm shaft", "Press gear wheel", "Fit ball sockets"],
      "none": ["Snap connector cover", "Travel test"]}),
    ("before_after", "on the HAJ6, which steps feed straight into installing the motor?",
     {"all": ["Press gear wheel", "Fit ball sockets"], "none": ["Snap connector cover", "Travel test"]}),
    ("before_after", "What can start as soon as op 10 is done on the fog lamp bracket?",
     {"all": ["Set rivet nuts", "Fit rubber bushings"], "none": ["Final inspection"]}),
    ("before_after", "give me all the operations on FLB9 that have to wait for the rubber bushings to be fitted",
     {"all": ["Mount pivot bolt", "Attach lamp carrier", "Set aim screw", "Apply part label", "Final inspection"],
      "none": ["Set rivet nuts", "Load bracket"]}),
    ("before_after", "I'd like to know everything that must be finished before we can join the housing on the DRM5",
     {"all": ["Load heat sink", "Apply thermal paste", "Mount LED board", "Prepare housing", "Fit light guide"],
      "none": ["Connect wiring harness", "Light output test"]}),
    ("before_after", "what comes right after fitting the light guide on DRM5?",
     {"all": ["Join housing"], "none": ["Apply thermal paste", "Mount LED board", "Load heat sink"]}),
    ("before_after", "On the tail light socket, tell me the step that follows once the seal ring is on.",
     {"all": ["Grease contacts"], "none": ["Load socket body", "Insert contact springs"]}),
    # times
    ("times", "How long does step 3 take on the HAJ6?", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "tell me the total assembly time for the headlamp adjuster", {"pattern": r"\b400\b|\b6 ?min\w* (and )?40"}),
    ("times", "give me the time for op 50 on FLB9", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "Hey assistant, what's the total work content of the fog lamp bracket?", {"pattern": r"\b465\b|\b7\.75 ?min"}),
    ("times", "how long do we spend sticking the label on the fog lamp bracket", {"pattern": r"\b15\b|\b0\.25 ?min"}),
    ("times", "the bit on DRM5 where the thermal paste goes on, how long is that?", {"pattern": r"\b35\b"}),
    ("times", "What does one DRM5 take from start to finish, all steps added up?", {"pattern": r"\b365\b"}),
    # counts
    ("counts", "How many steps is the HAJ6 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "count the operations on FLB9 for me", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many different part numbers go into the TLS7", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "Tell me how many tools the DRM5 needs.", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "I'd like to know how many rivet nuts the fog lamp bracket takes", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "how many distinct part numbers are on the fog lamp bracket routing?", {"pattern": r"\b9\b|\bnine\b"}),
    # products_using
    ("products_using", "which products use the torque driver?", {"all": ["HAJ6", "FLB9", "DRM5"], "none": ["TLS7"]}),
    ("products_using", "show me the products that need the clip press", {"all": ["HAJ6", "TLS7"], "none": ["FLB9", "DRM5"]}),
    ("products_using", "Which of our products have p9745 in them?", {"all": ["HAJ6", "FLB9"], "none": ["TLS7", "DRM5"]}),
    ("products_using", "tell me where the seal ring p9762 gets used", {"all": ["TLS7", "DRM5"], "none": ["HAJ6", "FLB9"]}),
    ("products_using", "the grease dispenser - which lines use it?", {"all": ["HAJ6", "TLS7"], "none": ["FLB9", "DRM5"]}),
    ("products_using", "Which products need the photometer, please?", {"all": ["DRM5"], "none": ["HAJ6", "FLB9", "TLS7"]}),
    # loose_step
    ("loose_step", "hey, on the HAJ6 which step is the one where the gear gets pushed onto the shaft?", {"all": ["Press gear wheel"]}),
    ("loose_step", "on the fog lamp bracket, which op is it where we set the aiming height?", {"all": ["Set aim screw"]}),
    ("loose_step", "tell me about the bit where the bulb goes in on the tail light socket", {"all": ["Insert bulb"]}),
    ("loose_step", "DRM5: the step where we plug the harness in, what tool is that?", {"all": ["connector pliers"]}),
    ("loose_step", "On TLS7, when the spring tips get their grease, which tool do I use?", {"all": ["grease dispenser"]}),
    ("loose_step", "which step on the DRM5 is the one where the paste gets dosed?", {"all": ["Apply thermal paste"]}),
    # part_ref
    ("part_ref", "what is p9743 for?", {"all": ["ball socket"]}),
    ("part_ref", "how many of p9745 go into one HAJ6?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "tell me what part p9776 is", {"all": ["housing screw"]}),
    ("part_ref", "hey assistant, which step uses p9756?", {"all": ["Set aim screw"]}),
    ("part_ref", "I'd like to know how many p9761 a TLS7 needs", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "what torque do we tighten the HAJ6 motor screws to?", {"refuse": True}),
    ("refuse", "Who supplies the LED board for the DRM5?", {"refuse": True}),
    ("refuse", "How long does the continuity test take on the TLS7?", {"refuse": True}),
    ("refuse", "tell me the total assembly time for the tail light socket", {"refuse": True}),
    ("refuse", "What does the W5W bulb cost us?", {"refuse": True}),
    ("refuse", "show me the assembly process for the rear fog lamp RFL2", {"refuse": True}),
    ("refuse", "how many operators are staffed on the DRM5 station?", {"refuse": True}),
    ("refuse", "What colour is the seal ring on the tail light socket?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
