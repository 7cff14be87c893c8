"""Write questions.jsonl of the blind202 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` stores them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

KTB2_TOOLS = ["base fixture", "connector press", "cable clip pliers", "crimp tool", "torque driver",
              "hand roller", "hipot tester"]
RCL7_TOOLS = ["lid nest", "gasket roller", "snap press", "tweezers", "grease dispenser", "torque driver",
              "arbor press", "leak tester"]
FLI6_TOOLS = ["interlock fixture", "grease dispenser", "rod guide", "spring hook", "snap press",
              "ESD tweezers", "continuity tester"]
SPH9_TOOLS = ["hinge fixture", "torque driver", "plate lifter", "crimp tool", "arbor press", "hipot tester"]

KTB2_PARTS = ["p9240", "p9241", "p9242", "p9243", "p9244", "p9245", "p9246", "p9270"]
RCL7_PARTS = ["p9250", "p9251", "p9252", "p9253", "p9254", "p9255", "p9256", "p9270", "p9272"]
FLI6_PARTS = ["p9260", "p9261", "p9262", "p9263", "p9264", "p9272"]
SPH9_PARTS = ["p9265", "p9266", "p9267", "p9268", "p9269", "p9270", "p9273", "p9274", "p9275"]

Q = [
    # first_last
    ("first_last", "whats the first op on the kettle base ktb2", {"all": ["Load base housing"]}),
    ("first_last", "rcl7 last step?", {"all": ["Leak check"]}),
    ("first_last", "how does fli6 start", {"all": ["Clamp lid frame"]}),
    ("first_last", "final operation on the sandwich press sph9 pls", {"all": ["Hipot test"]}),
    ("first_last", "what do we finish the lid interlock fli6 with", {"all": ["Interlock function test"]}),
    ("first_last", "sph9 - what gets done first", {"all": ["Place lower housing"]}),
    # product_tools
    ("product_tools", "list every tool for ktb2", {"all": KTB2_TOOLS}),
    ("product_tools", "which tools do i need at the station for the rice cooker lid rcl7", {"all": RCL7_TOOLS}),
    ("product_tools", "fli6 tooling pls, all of it", {"all": FLI6_TOOLS}),
    ("product_tools", "tools used on sph9?", {"all": SPH9_TOOLS}),
    ("product_tools", "does sph9 need a crimp tool", {"yes": True}),
    # product_parts
    ("product_parts", "all parts for ktb2 w/ part numbers", {"ids": KTB2_PARTS}),
    ("product_parts", "rcl7 parts list", {"ids": RCL7_PARTS}),
    ("product_parts", "what parts go into the food processor interlock fli6", {"ids": FLI6_PARTS}),
    ("product_parts", "part nos for the sandwich press sph9 pls", {"ids": SPH9_PARTS}),
    # before_after
    ("before_after", "on ktb2 what has to be done directly before screw cover plate",
     {"all": ["Route mains cable", "Crimp earth lead"], "none": ["Fit rubber feet", "Hipot test"]}),
    ("before_after", "rcl7: what comes straight after op 30",
     {"all": ["Fit valve weight"], "none": ["Fit lid gasket", "Grease hinge seats", "Place inner lid"]}),
    ("before_after", "everything that must be finished before the hinge pin gets pressed on rcl7",
     {"all": ["Place inner lid", "Fit lid gasket", "Insert steam valve", "Fit valve weight",
              "Grease hinge seats", "Mount outer lid"], "none": ["Leak check"]}),
    ("before_after", "sph9 what all needs doing before join upper lid, incl indirect",
     {"all": ["Place lower housing", "Fit hinge brackets", "Mount heating plate", "Connect thermostat"],
      "none": ["Fit lid handle", "Hipot test"]}),
    ("before_after", "after connect thermostat on sph9 whats next",
     {"all": ["Join upper lid"], "none": ["Place lower housing", "Mount heating plate", "Fit hinge brackets"]}),
    ("before_after", "fli6 which step follows fit return spring",
     {"all": ["Snap latch cam"], "none": ["Insert actuator rod", "Grease rod channel", "Clamp lid frame"]}),
    ("before_after", "ktb2 - which ops depend on press power connector, the whole chain downstream",
     {"all": ["Crimp earth lead", "Screw cover plate", "Fit rubber feet", "Hipot test"],
      "none": ["Load base housing", "Route mains cable"]}),
    # times
    ("times", "time for step 3 on ktb2", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "total time to build one kettle base ktb2", {"pattern": r"\b390\b|6\.5 ?min"}),
    ("times", "how long is the leak check on rcl7", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "rcl7 total cycle time?", {"pattern": r"\b285\b|4\.75 ?min"}),
    ("times", "sph9 how long does hooking up the thermostat take", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "sandwich press sph9 total time pls", {"pattern": r"\b495\b|8\.25 ?min"}),
    ("times", "how many secs for op 60 on the rice cooker lid", {"pattern": r"\b40\b"}),
    # counts
    ("counts", "how many steps in fli6", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "no. of ops on rcl7", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many different tools on sph9", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many distinct part numbers in ktb2", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many rubber feet go on a ktb2", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "count of tools the kettle base ktb2 takes", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "which products use the torque driver",
     {"all": ["KTB2", "RCL7", "SPH9"], "none": ["FLI6"]}),
    ("products_using", "where's the hipot tester used, which products",
     {"all": ["KTB2", "SPH9"], "none": ["RCL7", "FLI6"]}),
    ("products_using", "what products need the snap press",
     {"all": ["RCL7", "FLI6"], "none": ["KTB2", "SPH9"]}),
    ("products_using", "which products is p9270 used in",
     {"all": ["KTB2", "RCL7", "SPH9"], "none": ["FLI6"]}),
    ("products_using", "food-grade grease p9272 goes in which products",
     {"all": ["RCL7", "FLI6"], "none": ["KTB2", "SPH9"]}),
    ("products_using", "crimp tool - what products",
     {"all": ["KTB2", "SPH9"], "none": ["RCL7", "FLI6"]}),
    # loose_step
    ("loose_step", "ktb2, the bit where the feet get pushed in underneath - what tool", {"all": ["hand roller"]}),
    ("loose_step", "rcl7 the op where the gasket gets worked into the groove, what op no", {"pattern": r"\b20\b"}),
    ("loose_step", "on the sandwich press, the step where the axle goes through the hinge - how long",
     {"pattern": r"\b45\b"}),
    ("loose_step", "fli6 what tool for hooking the spring in", {"all": ["spring hook"]}),
    ("loose_step", "rcl7 when the valve weight gets dropped on, what part no is that", {"ids": ["p9253"]}),
    ("loose_step", "sph9 where the handle gets screwed on - which parts", {"ids": ["p9274", "p9275"]}),
    # part_ref
    ("part_ref", "what is p9244 for", {"all": ["earth lead"]}),
    ("part_ref", "how many p9246 on ktb2", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "qty of p9270 in rcl7", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "which step uses p9263", {"all": ["Snap latch cam"]}),
    ("part_ref", "p9256 whats that", {"all": ["torsion spring"]}),
    # refuse
    ("refuse", "what torque for the cover plate screws on ktb2", {"refuse": True}),
    ("refuse", "how long does fli6 take in total", {"refuse": True}),
    ("refuse", "who supplies the steam valve for rcl7", {"refuse": True}),
    ("refuse", "whats the hipot test voltage on sph9", {"refuse": True}),
    ("refuse", "how many kettle bases do we build per shift", {"refuse": True}),
    ("refuse", "cost of the lid gasket on the rice cooker lid?", {"refuse": True}),
    ("refuse", "time for the seat safety switch step on fli6", {"refuse": True}),
    ("refuse", "what temp does the rcl7 leak check run at", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
