"""Write questions.jsonl of the blind136 held-out set (run from this folder).

Expectations follow the committed documents as `kb show` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def q(cat, text, **expect):
    return {"category": cat, "question": text, "expect": expect}


ASV4_TOOLS = ["body fixture", "O-ring pick", "sleeve press", "stem driver", "torque wrench", "torque driver",
              "air leak tester"]
PBC2_TOOLS = ["cartridge nest", "spool pusher", "O-ring pick", "disc tweezers", "arbor press", "torque wrench",
              "grease dispenser", "flow test rig"]
TMV3_TOOLS = ["body fixture", "element press", "spring hook", "seal press", "torque wrench", "temperature rig",
              "torque driver"]
FLV7_TOOLS = ["body fixture", "seal press", "pin pliers", "torque driver", "clip pliers", "height gauge",
              "air leak tester"]

QUESTIONS = [
    # first_last 6
    q("first_last", "first op on asv4?", all=["Clamp valve body"]),
    q("first_last", "What's the last thing done on the pressure balance cartridge?", all=["Flow balance test"]),
    q("first_last", "FLV7 starts with which step", all=["Mount valve body"]),
    q("first_last", "final step tmv3", all=["Fit knob"]),
    q("first_last", "Which operation closes out the float valve routing?", all=["Leak test"]),
    q("first_last", "pbc2 - what do we load first", all=["Load cartridge housing"]),
    # product_tools 5
    q("product_tools", "tools for asv4", all=ASV4_TOOLS),
    q("product_tools", "What tooling do I need at the stations for PBC2?", all=PBC2_TOOLS),
    q("product_tools", "list every tool used on the thermostatic mixing valve", all=TMV3_TOOLS),
    q("product_tools", "FLV7 tool list", all=FLV7_TOOLS),
    q("product_tools", "tools op 60 pbc2", all=["torque wrench"], none=["arbor press", "grease dispenser"]),
    # product_parts 4
    q("product_parts", "parts list asv4", ids=["p1050", "p1051", "p1052", "p1053", "p1054", "p1055", "p1056"]),
    q("product_parts", "Which parts go into the float valve?",
      ids=["p1070", "p1071", "p1072", "p1073", "p1056", "p1075", "p1076"]),
    q("product_parts", "bill of materials for PBC2 please",
      ids=["p1060", "p1061", "p1051", "p1063", "p1064", "p1065", "p1066", "p1067"]),
    q("product_parts", "what parts are fitted on a TMV3",
      ids=["p1080", "p1081", "p1082", "p1083", "p1084", "p1051", "p1085", "p1086", "p1056"]),
    # before_after 7
    q("before_after", "immediate preds of step 7 on ASV4",
      all=["Press compression sleeve", "Mount handle"], none=["Insert valve stem", "Tighten bonnet nut"]),
    q("before_after", "pbc2 op 60 - everything that has to be done before it, all the way back",
      all=["Load cartridge housing", "Insert balance spool", "Fit spool O-rings", "Insert ceramic discs",
           "Press stem retainer"], none=["Grease seals", "Flow balance test"]),
    q("before_after", "succ of fit return spring (tmv3)", all=["Screw top cap"],
      none=["Fit check valves", "Insert thermostat element"]),
    q("before_after", "On the ASV4, does the compression sleeve have to go on before the valve stem goes in?",
      yes=False),
    q("before_after", "TMV3: must the check valves be in before the temperature is set?", yes=True),
    q("before_after", "what comes right after op 40 on the pbc2", all=["Press stem retainer"],
      none=["Fit end cap", "Insert balance spool"]),
    q("before_after", "next step after fitting the pilot pin on FLV7", all=["Attach float arm"],
      none=["Set water level", "Leak test"]),
    # times 7
    q("times", "op 30 time? pbc2", pattern=r"\b45\b"),
    q("times", "asv4 step 5 duration", pattern=r"\b60\b|\b1\s*min"),
    q("times", "How long does setting the temperature take on the TMV3?", pattern=r"\b180\b|\b3\s*min"),
    q("times", "total time asv4", pattern=r"\b330\b|\b5\.5\s*min|5\s*min\w*\s*30"),
    q("times", "What's the total work content of the pressure balance cartridge?",
      pattern=r"\b315\b|\b5\.25\s*min|5\s*min\w*\s*15"),
    q("times", "time to put the check valves in, tmv3", pattern=r"\b90\b|\b1\.5\s*min"),
    q("times", "how long is the leak test on the angle stop", pattern=r"\b120\b|\b2\s*min"),
    # counts 6
    q("counts", "how many steps in pbc2", pattern=r"\b8\b|\beight\b"),
    q("counts", "number of operations FLV7", pattern=r"\b7\b|\bseven\b"),
    q("counts", "How many different tools does the mixing valve TMV3 need?", pattern=r"\b7\b|\bseven\b"),
    q("counts", "how many different part numbers on an ASV4", pattern=r"\b7\b|\bseven\b"),
    q("counts", "tool count pbc2", pattern=r"\b8\b|\beight\b"),
    q("counts", "How many operations are there on the thermostatic mixing valve?", pattern=r"\b7\b|\bseven\b"),
    # products_using 6
    q("products_using", "which products use the torque wrench", all=["ASV4", "PBC2", "TMV3"], none=["FLV7"]),
    q("products_using", "Where else is the M4 screw p1056 used?", all=["ASV4", "FLV7", "TMV3"], none=["PBC2"]),
    q("products_using", "products on the body fixture", all=["ASV4", "FLV7", "TMV3"], none=["PBC2"]),
    q("products_using", "Which products need the air leak tester?", all=["ASV4", "FLV7"], none=["PBC2", "TMV3"]),
    q("products_using", "who uses the O-ring pick", all=["ASV4", "PBC2"], none=["FLV7", "TMV3"]),
    q("products_using", "seal press - which valves", all=["FLV7", "TMV3"], none=["ASV4", "PBC2"]),
    # loose_step 6
    q("loose_step", "asv4, the bit where the brass sleeve gets pushed onto the outlet - which tool?",
      all=["sleeve press"]),
    q("loose_step", "the lube step on the cartridge PBC2, how long?", pattern=r"\b20\b"),
    q("loose_step", "tmv3 - when the wax element goes into the chamber, what tool do they use", all=["element press"]),
    q("loose_step", "FLV7, where they adjust the height the float shuts off at: tool?", all=["height gauge"]),
    q("loose_step", "on the angle stop, what has to be finished right before the handle goes on?",
      all=["Tighten bonnet nut"], none=["Leak test", "Insert valve stem"]),
    q("loose_step", "pbc2, laying the ceramics into the seat - which part is that?", ids=["p1063"]),
    # part_ref 5
    q("part_ref", "what is p1064 for", all=["stem retainer"]),
    q("part_ref", "how many of part p1066", pattern=r"\b2\b|\btwo\b"),
    q("part_ref", "p1081?", all=["thermostat element"]),
    q("part_ref", "Which step installs p1072?", all=["Fit pilot pin"]),
    q("part_ref", "qty of p1083 per TMV3", pattern=r"\b2\b|\btwo\b"),
    # refuse 8
    q("refuse", "How long does it take to build one FLV7?", refuse=True),
    q("refuse", "What torque is the pivot screw on the float valve tightened to?", refuse=True),
    q("refuse", "Which supplier makes the ceramic discs for the PBC2?", refuse=True),
    q("refuse", "unit cost of an ASV4?", refuse=True),
    q("refuse", "step time for clipping the float ball", refuse=True),
    q("refuse", "How many TMV3 are built per shift?", refuse=True),
    q("refuse", "what material is the tmv3 knob", refuse=True),
    q("refuse", "test pressure for the float valve leak test?", refuse=True),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for item in QUESTIONS:
            f.write(json.dumps(item, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(QUESTIONS), dict(Counter(i["category"] for i in QUESTIONS)))
