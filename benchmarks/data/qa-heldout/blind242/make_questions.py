"""Write questions.jsonl of the blind242 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored: FSD9 475 s, VDM8 340 s, RCD3 480 s, MDA5 no times).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(yes, no=()):
    """Whole-word pattern: every product in yes named (any order); `none` for the others."""
    pat = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in yes)
    e = {"pattern": pat}
    if no:
        e["none"] = list(no)
    return e


Q = [
    # first_last
    ("first_last", "Hi Marta, I'm setting up the frame jig at cell H2 for the fire and smoke dampers. Which operation does FSD9 start with?", {"all": ["Mount damper frame"]}),
    ("first_last", "Morning Tom, quick one while I write the FSD9 check sheet: what's the very last thing we do on that damper before it leaves the cell?", {"all": ["Cycle test"]}),
    ("first_last", "Hello, the new operator on the VAV line asked me where the VDM8 routing begins. What is op 10, the first job on it?", {"all": ["Load casing"]}),
    ("first_last", "Hi Jens, I'm planning the end-of-line station for the VDM8 VAV damper. Which operation closes out its routing?", {"all": ["Leak test"]}),
    ("first_last", "Hey, putting together the MDA5 actuator traveller. Which step finishes the assembly of that spring-return actuator?", {"all": ["Stroke test"]}),
    ("first_last", "Hi Sofia, I'm laying out the round damper bench. What's the first operation on RCD3 according to the work instruction?", {"all": ["Clamp spigot body"]}),
    # product_tools
    ("product_tools", "Hi Lars, I need to order a tool board for the FSD9 cell. Could you list every tool the fire and smoke damper routing calls for?",
     {"all": ["frame jig", "soft mallet", "rivet gun", "seal roller", "link pliers", "torque driver", "cycle test stand"]}),
    ("product_tools", "Hello, tool crib audit next week. Which tools do we need to build one VDM8 VAV damper from start to finish?",
     {"all": ["assembly nest", "rivet gun", "blade gauge", "sensor press", "torque driver", "tube cutter", "leak test rig"]}),
    ("product_tools", "Hi Nadia, for the MDA5 actuator bench, what tools does the assembly instruction need altogether?",
     {"all": ["assembly fixture", "motor gripper", "gear gauge", "spring winder", "torque driver", "stroke test bench"]}),
    ("product_tools", "Morning, I'm kitting out the RCD3 station. Can you give me the full set of tools used across the round control damper instruction?",
     {"all": ["spigot clamp", "bushing press", "rivet gun", "blade gauge", "seal pusher", "leak test rig"]}),
    ("product_tools", "Hi Ben, we're short of torque drivers this week. Does the MDA5 actuator assembly actually need one?", {"yes": True}),
    # product_parts
    ("product_parts", "Hi Carla, logistics wants the bill of material for the FSD9 damper. Which part numbers go into it?",
     {"ids": ["p1980", "p1981", "p1982", "p1983", "p1984", "p1985", "p1990", "p1991"]}),
    ("product_parts", "Hello, I'm setting up kanban bins for the VAV damper VDM8. What parts does it use, by part number please?",
     {"ids": ["p1986", "p1987", "p1988", "p1989", "p1990", "p1991", "p1992", "p1993"]}),
    ("product_parts", "Hi Oskar, could you list the part numbers that the MDA5 spring-return actuator is built from?",
     {"ids": ["p1994", "p1995", "p1996", "p1997", "p1991"]}),
    ("product_parts", "Morning Eva, purchasing asked which parts the round control damper RCD3 needs. What are the part numbers?",
     {"ids": ["p1998", "p1987", "p1990", "p1988", "p1999"]}),
    # before_after
    ("before_after", "Hi Marta, on the FSD9 the fusible link keeps getting hooked too early. Which operations have to be finished immediately before Hook fusible link?",
     {"all": ["Rivet damper blades", "Fit intumescent seal"], "none": ["Bolt actuator bracket", "Cycle test"]}),
    ("before_after", "Hello, for FSD9 I want to know everything that must already be done, directly or further back, before we bolt on the actuator bracket.",
     {"all": ["Mount damper frame", "Insert blade shafts", "Rivet damper blades", "Fit intumescent seal", "Hook fusible link"], "none": ["Cycle test"]}),
    ("before_after", "Hi Jens, on VDM8, is it OK to press the flow sensor in before the damper blade has been inserted?",
     {"yes": True}),
    ("before_after", "Hey, on the VAV damper VDM8, what has to be completed right before the actuator is mounted?",
     {"all": ["Insert damper blade", "Fit flow sensor"], "none": ["Connect pressure tubes", "Leak test"]}),
    ("before_after", "Hi Sofia, RCD3 question: once the blade bearings are pressed in, which operation follows directly after that?",
     {"all": ["Insert damper blade"], "none": ["Rivet blade stop", "Leak test"]}),
    ("before_after", "Morning, for the round damper RCD3, list all the steps that need to be complete, directly or indirectly, before Set blade position can start.",
     {"all": ["Clamp spigot body", "Press blade bearings", "Rivet blade stop", "Insert damper blade", "Fit shaft seal"], "none": ["Leak test"]}),
    ("before_after", "Hi Nadia, in the MDA5 instruction, what's the step done just before the return spring gets wound?",
     {"all": ["Fit gear train"], "none": ["Close housing", "Stroke test"]}),
    # times
    ("times", "Hi Lars, balancing the FSD9 cell. How long is step 3 on that damper?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "Hello, what's the total work content of one FSD9 fire and smoke damper, all steps added up?", {"pattern": r"\b475\b"}),
    ("times", "Hi Jens, the leak test on the VDM8 is our bottleneck I think. What time does the routing give for it?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "Morning, for capacity planning I need the summed assembly time of the VAV damper VDM8. What does it come to?", {"pattern": r"\b340\b"}),
    ("times", "Hi Sofia, how much time is allowed for step 7 of the RCD3 round damper?", {"pattern": r"\b150\b|2\.5 min"}),
    ("times", "Hey Eva, what's the total time to assemble one RCD3 if you add every step together?", {"pattern": r"\b480\b|\b8 min"}),
    ("times", "Hi Ben, on RCD3, how long should it take to push the lip seal over the shaft end?", {"pattern": r"\b30\b|0\.5 min"}),
    # counts
    ("counts", "Hi Carla, how many steps are in the FSD9 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Hello, how many different tools does the VDM8 VAV damper need in total?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Hi Oskar, just counting stations: how many steps does the MDA5 actuator instruction have?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Morning, how many distinct tools are used on the RCD3 round control damper? The blade gauge shows up twice, count it once.", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Hi Jens, how many different part numbers make up one VDM8?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Hey Sofia, how many operations does RCD3 go through from clamping to the final test?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Hi Lars, we're recalibrating the torque drivers. Which of our damper and actuator products use a torque driver?",
     prods(["FSD9", "VDM8", "MDA5"], ["RCD3"])),
    ("products_using", "Hello, the rivet gun is going out for repair. Which products will be affected?",
     prods(["FSD9", "VDM8", "RCD3"], ["MDA5"])),
    ("products_using", "Hi Nadia, which products get tested on the leak test rig?",
     prods(["VDM8", "RCD3"], ["FSD9", "MDA5"])),
    ("products_using", "Morning, I found a worn blade gauge. Which products is it used on?",
     prods(["VDM8", "RCD3"], ["FSD9", "MDA5"])),
    ("products_using", "Hi Eva, supplier changed the blind rivets p1990. Which products do they go into?",
     prods(["FSD9", "VDM8", "RCD3"], ["MDA5"])),
    ("products_using", "Hey, quality hold on blade bearings p1987. Which products use that part?",
     prods(["VDM8", "RCD3"], ["FSD9", "MDA5"])),
    # loose_step
    ("loose_step", "Hi Marta, on FSD9, the bit where the intumescent strip gets rolled into the groove of the frame: what tool is used there?", {"all": ["seal roller"]}),
    ("loose_step", "Hello, for the fire damper, when we hang the link that melts in a fire between the linkage and the frame, which tool do we use?", {"all": ["link pliers"]}),
    ("loose_step", "Hi Jens, on the VAV damper, the job where the tubes from the sensor get pushed onto the actuator: what tool does that need?", {"all": ["tube cutter"]}),
    ("loose_step", "Morning, on VDM8, when the flow cross goes into the inlet, what tool is that done with?", {"all": ["sensor press"]}),
    ("loose_step", "Hi Oskar, in the MDA5 instruction, the part where the spring gets wound up and hooked in: which tool does it call for?", {"all": ["spring winder"]}),
    ("loose_step", "Hi Sofia, on RCD3, after we turn the blade against its stop and lock it, what is the next operation?", {"all": ["Leak test"]}),
    # part_ref
    ("part_ref", "Hi Ben, I found a bag labelled p1984 in the FSD9 area. What is that part?", {"all": ["fusible link"]}),
    ("part_ref", "Hello, how many of p1991 go into one FSD9?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Hi Eva, kitting question: how many p1990 rivets does one RCD3 take?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Morning Nadia, what is part p1997 on the actuator?", {"all": ["return spring"]}),
    ("part_ref", "Hi Jens, in which VDM8 operation do we use p1993?", {"all": ["Connect pressure tubes"]}),
    # refuse
    ("refuse", "Hi Oskar, what is the total assembly time of the MDA5 actuator?", {"refuse": True}),
    ("refuse", "Hello, how long does inserting the motor take on the MDA5?", {"refuse": True}),
    ("refuse", "Hi Marta, what torque should the actuator bracket screws on the FSD9 be tightened to?", {"refuse": True}),
    ("refuse", "Morning, who supplies the brushless motor for the MDA5 actuator?", {"refuse": True}),
    ("refuse", "Hi Sofia, what leakage limit must an RCD3 meet to pass the leak test?", {"refuse": True}),
    ("refuse", "Hey Jens, what does a finished VDM8 VAV damper weigh?", {"refuse": True}),
    ("refuse", "Hi Eva, what spigot diameter is the RCD3 round control damper made in?", {"refuse": True}),
    ("refuse", "Hello Lars, what does one fusible link for the fire damper cost us?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
