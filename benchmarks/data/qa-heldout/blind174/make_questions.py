"""Write questions.jsonl of the blind174 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

CHF6_TOOLS = ["header fixture", "pillar drill", "deburring tool", "brazing torch", "open-end wrench",
              "O-ring tool", "pressure test rig", "torque wrench"]
PSV3_TOOLS = ["valve fixture", "seat press", "O-ring tool", "torque wrench", "Torx screwdriver", "tape dispenser",
              "pressure test rig"]
TAH5_TOOLS = ["bench vice", "thread ring gauge", "tape dispenser", "torque wrench", "Torx screwdriver", "multimeter"]
STB2_TOOLS = ["assembly fixture", "open-end wrench", "Torx screwdriver", "terminal screwdriver", "O-ring tool",
              "insulation tester"]


def w(s: str) -> str:
    return r"\b" + s + r"\b"


Q = [
    # first_last
    ("first_last", "What's the very first thing done on the collector header fitting CHF6?", {"all": ["Clamp header tube"]}),
    ("first_last", "chf6 routing - what's the final op?", {"all": ["Torque compression nuts"]}),
    ("first_last", "Which operation does the pump station valve start with?", {"all": ["Load valve body"]}),
    ("first_last", "Last thing that happens to a PSV3 before it leaves the cell?", {"all": ["Leak test"]}),
    ("first_last", "What is the closing step on the TAH5 anode holder?", {"all": ["Check continuity"]}),
    ("first_last", "Where do we begin when building an STB2 box?", {"all": ["Prepare housing"]}),
    # product_tools
    ("product_tools", "Which tools do I need to have at the station to build CHF6?", {"all": CHF6_TOOLS}),
    ("product_tools", "List every tool the PSV3 valve routing calls for.", {"all": PSV3_TOOLS, "none": ["multimeter", "bench vice"]}),
    ("product_tools", "tools for the tank anode holder?", {"all": TAH5_TOOLS, "none": ["pressure test rig"]}),
    ("product_tools", "What tooling does the sensor terminal box STB2 need?", {"all": STB2_TOOLS, "none": ["torque wrench"]}),
    ("product_tools", "Do we need a brazing torch for the CHF6 header?", {"yes": True}),
    # product_parts
    ("product_parts", "Give me the full BOM for CHF6 with part numbers.", {"ids": ["p8883", "p8884", "p8885", "p8886", "p8887", "p8880"]}),
    ("product_parts", "Which PNs go into the pump station valve?", {"ids": ["p8888", "p8889", "p8890", "p8880", "p8891", "p8892", "p8893", "p8881", "p8882"]}),
    ("product_parts", "I need to order material for TAH5 - what part numbers are on it?", {"ids": ["p8894", "p8882", "p8895", "p8896", "p8897", "p8881"]}),
    ("product_parts", "parts list of STB2 please", {"ids": ["p8898", "p8899", "p8881", "p8880"]}),
    # before_after
    ("before_after", "What has to be finished right before the pressure test on CHF6?",
     {"all": ["Braze riser stubs", "Fit compression ends", "Insert sensor port O-ring"], "none": ["Torque compression nuts"]}),
    ("before_after", "Once the riser holes are drilled on CHF6, which step follows?",
     {"all": ["Braze riser stubs"], "none": ["Deburr tube ends", "Fit compression ends", "Insert sensor port O-ring"]}),
    ("before_after", "Before I can put the compression ends on the CHF6, what needs doing first?",
     {"all": ["Deburr tube ends"], "none": ["Drill riser holes", "Braze riser stubs", "Insert sensor port O-ring", "Pressure test"]}),
    ("before_after", "On PSV3, what must be complete before the stem goes in?",
     {"all": ["Insert ball and seats", "Fit stem O-rings"], "none": ["Screw in check valve", "Tape outlet thread", "Mount lever handle", "Leak test"]}),
    ("before_after", "Everything that has to be done, directly or indirectly, before the PSV3 leak test?",
     {"all": ["Load valve body", "Insert ball and seats", "Fit stem O-rings", "Install stem", "Screw in check valve",
              "Mount lever handle", "Tape outlet thread"]}),
    ("before_after", "TAH5: what comes right after the thread gets taped?",
     {"all": ["Screw in anode rod"], "none": ["Gauge boss thread", "Clamp holder boss", "Check continuity"]}),
    ("before_after", "On the sensor terminal box, what has to happen before the lid can be closed?",
     {"all": ["Fasten housing to bracket", "Connect sensor leads", "Insert lid O-ring"], "none": ["Insulation test"]}),
    # times
    ("times", "How long does brazing the riser stubs take on CHF6?", {"pattern": w("180") + "|" + w(r"3\s*min")}),
    ("times", "Total cycle time for one CHF6?", {"pattern": w("660") + "|" + w(r"11\s*min")}),
    ("times", "What's the time on step 6 of PSV3?", {"pattern": w("35")}),
    ("times", "How many seconds is the leak test on the pump station valve?", {"pattern": w("90")}),
    ("times", "psv3 total time, all ops added up", {"pattern": w("375")}),
    ("times", "How long does it take to screw the anode rod into the TAH5 boss?", {"pattern": w("90") + "|" + r"1\.5\s*min"}),
    ("times", "Sum of all step times for the tank anode holder?", {"pattern": w("270") + "|" + r"4\.5\s*min"}),
    # counts
    ("counts", "How many operations are in the CHF6 routing?", {"pattern": w("8")}),
    ("counts", "How many steps does TAH5 have?", {"pattern": w("6")}),
    ("counts", "How many M5 screws in total go into one STB2?", {"pattern": w("6")}),
    ("counts", "How many different tools does the pump station valve need?", {"pattern": w("7")}),
    ("counts", "Total piece count for a CHF6 - every part quantity summed up?", {"pattern": w("14")}),
    ("counts", "How many distinct part numbers are on the PSV3 bill of materials?", {"pattern": w("9")}),
    # products_using
    ("products_using", "Which products use the torque wrench?", {"all": ["CHF6", "PSV3", "TAH5"], "none": ["STB2"]}),
    ("products_using", "Where-used for p8881?", {"all": ["PSV3", "TAH5", "STB2"], "none": ["CHF6"]}),
    ("products_using", "Which assemblies need the pressure test rig?", {"all": ["CHF6", "PSV3"], "none": ["TAH5", "STB2"]}),
    ("products_using", "What is the PTFE thread tape used on?", {"all": ["PSV3", "TAH5"], "none": ["CHF6", "STB2"]}),
    ("products_using", "Which products have the EPDM O-ring in their BOM?", {"all": ["CHF6", "PSV3", "STB2"], "none": ["TAH5"]}),
    ("products_using", "Is the open-end wrench used on more than one product? Which ones?", {"all": ["CHF6", "STB2"], "none": ["PSV3", "TAH5"]}),
    # loose_step
    ("loose_step", "Which tool do you use on CHF6 when the burrs are taken off the tube ends?", {"all": ["deburring tool"]}),
    ("loose_step", "On PSV3, what parts go in at the point where the ball is dropped between the seats?", {"ids": ["p8889", "p8890"]}),
    ("loose_step", "Anode holder: what instrument is used where you check the resistance between rod and boss?", {"all": ["multimeter"]}),
    ("loose_step", "STB2 - which step is it where the wires get clamped into the terminal block?", {"all": ["Connect sensor leads"]}),
    ("loose_step", "For the pump station valve, how long is the step where the handle gets screwed on?", {"pattern": w("35")}),
    ("loose_step", "What tool is used on CHF6 where the whole header gets pressurised and checked for leaks?", {"all": ["pressure test rig"]}),
    # part_ref
    ("part_ref", "What is p8895?", {"all": ["anode rod"]}),
    ("part_ref", "How many of p8884 go into a CHF6?", {"pattern": w("4")}),
    ("part_ref", "what's part p8892 for", {"all": ["check valve insert"]}),
    ("part_ref", "Qty per STB2 of p8899?", {"pattern": w("2")}),
    ("part_ref", "Which step is p8887 fitted in?", {"all": ["Fit compression ends"]}),
    # refuse
    ("refuse", "How long does the insulation test on STB2 take?", {"refuse": True}),
    ("refuse", "What torque are the CHF6 compression nuts tightened to?", {"refuse": True}),
    ("refuse", "What's the unit price of the magnesium anode rod?", {"refuse": True}),
    ("refuse", "Who supplies the brass valve body for the pump station valve?", {"refuse": True}),
    ("refuse", "Which copper grade is the CHF6 header tube made from?", {"refuse": True}),
    ("refuse", "What is the first step for the expansion vessel EV9?", {"refuse": True}),
    ("refuse", "What's the shelf life of the PTFE thread tape?", {"refuse": True}),
    ("refuse", "How many pump station valves are built per shift?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
