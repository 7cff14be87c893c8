"""Write questions.jsonl of the blind64 held-out set (run from this folder).

Expectations follow docs/ as `kb show` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def words(*ids):
    """A pattern that matches when every product ID appears as a whole word."""
    return "^" + "".join(rf"(?=[\s\S]*\b{i}\b)" for i in ids)


CEC4 = ["Load end cap", "Press guide bushing", "Insert rod seal", "Fit wiper ring",
        "Screw cushioning needle", "Fit tie rod nuts", "Leak test"]
VEJ2 = ["Clamp ejector body", "Press venturi nozzle", "Insert silencer", "Fit check valve",
        "Screw cover plate", "Vacuum test"]

Q = [
    # first_last
    ("first_last", "um so what do you do first like on the cec4 end cap", {"all": ["Load end cap"]}),
    ("first_last", "ok whats the very last thing they do on the gripper pgr5 before it goes out the door",
     {"all": ["Function test"]}),
    ("first_last", "fru7 you know the service unit where do we start on that one", {"all": ["Mount regulator body"]}),
    ("first_last", "what do they finish the vej2 ejector off with", {"all": ["Vacuum test"]}),
    ("first_last", "the end cap cec4 um the last op on it like what is it", {"all": ["Leak test"]}),
    ("first_last", "first thing the guys do when a vej2 comes on the bench", {"all": ["Clamp ejector body"]}),
    # product_tools
    ("product_tools", "what tools do i need for the cec4 end cap like all of them",
     {"all": ["assembly fixture", "arbor press", "seal insertion tool", "torque driver", "leak tester"]}),
    ("product_tools", "um tell me every bit of tooling that the pgr5 gripper line uses",
     {"all": ["holding fixture", "arbor press", "spring hook", "jaw gauge", "torque driver",
              "sensor setting tool", "pneumatic test stand"]}),
    ("product_tools", "so for fru7 which tools do we have to set out at the station you know the whole lot",
     {"all": ["assembly fixture", "diaphragm tweezers", "spring hook", "torque driver", "bowl wrench",
              "open-end wrench", "leak tester"]}),
    ("product_tools", "list me the tools for building the vacuum ejector vej2",
     {"all": ["holding fixture", "arbor press", "insertion mandrel", "valve tweezers", "torque driver",
              "vacuum gauge"]}),
    ("product_tools", "whats the tooling on the end cap cec4 i need to order a second set",
     {"all": ["assembly fixture", "arbor press", "seal insertion tool", "torque driver", "leak tester"]}),
    # product_parts
    ("product_parts", "what parts go into cec4 like the whole bill", {"ids": [f"p63{n:02d}" for n in range(1, 8)]}),
    ("product_parts", "um give me all the parts for the pgr5 gripper", {"ids": [f"p63{n:02d}" for n in range(11, 19)]}),
    ("product_parts", "which components do we kit for the fru7 service unit",
     {"ids": [f"p63{n:02d}" for n in range(21, 30)]}),
    ("product_parts", "vej2 what parts do i have to pick for one of those",
     {"ids": ["p6331", "p6332", "p6306", "p6333", "p6334", "p6335", "p6317"]}),
    # before_after
    ("before_after", "what has to be done before they fit the tie rod nuts on cec4 like all of it not just the one before",
     {"all": CEC4[:5], "none": ["Leak test"]}),
    ("before_after", "right after the rod seal goes in on the end cap what comes next",
     {"all": ["Fit wiper ring"], "none": ["Leak test", "Screw cushioning needle", "Load end cap"]}),
    ("before_after", "um what has to be finished right before they close the cover on pgr5 you know the ops it waits on",
     {"all": ["Fit return spring", "Mount jaws"], "none": ["Insert position sensor", "Function test"]}),
    ("before_after", "does the jaw mounting on pgr5 need the piston to be in first", {"yes": False}),
    ("before_after", "after the check valve disc goes in on the ejector whats the next op",
     {"all": ["Screw cover plate"], "none": ["Insert silencer", "Clamp ejector body"]}),
    ("before_after", "what all has to happen before the vacuum test on vej2 everything",
     {"all": VEJ2[:5]}),
    ("before_after", "on fru7 what do they do right after the bonnet gets screwed on",
     {"all": ["Attach filter bowl"], "none": ["Insert diaphragm", "Pressure test"]}),
    # times
    ("times", "how long does screwing in the cushioning needle take on cec4", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "whats the total time for one cec4 end cap like start to finish", {"pattern": r"\b340\b|5 min\w* 40"}),
    ("times", "how many seconds is op 40 on the gripper", {"pattern": r"\b50\b"}),
    ("times", "pgr5 um whats the whole thing add up to time wise", {"pattern": r"\b255\b|4 min\w* 15"}),
    ("times", "the venturi nozzle press on vej2 how long is that one", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "total build time for the vacuum ejector", {"pattern": r"\b390\b|6\.5 min|6 min\w* 30"}),
    ("times", "vej2 step 6 how long does it take", {"pattern": r"\b120\b|\b2 min"}),
    # counts
    ("counts", "how many steps is the cec4 routing", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "um how many different parts are in the fru7 unit", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "how many different tools does vej2 need", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many screws go into the cover on the gripper pgr5", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "so the ejector vej2 how many operations is that", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "like how many tools in total for the end cap", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using
    ("products_using", "which products use the torque driver", {"pattern": words("cec4", "pgr5", "fru7", "vej2")}),
    ("products_using", "where do we use the arbor press um which products",
     {"pattern": words("cec4", "pgr5", "vej2"), "none": ["FRU7"]}),
    ("products_using", "what gets tested on the leak tester you know which units",
     {"pattern": words("cec4", "fru7"), "none": ["PGR5", "VEJ2"]}),
    ("products_using", "the spring hook which products is it used on",
     {"pattern": words("pgr5", "fru7"), "none": ["CEC4", "VEJ2"]}),
    ("products_using", "which assemblies take the 6x1 o-ring", {"pattern": words("cec4", "vej2"), "none": ["PGR5", "FRU7"]}),
    ("products_using", "if we run out of the M3 screws which products are stuck",
     {"pattern": words("pgr5", "vej2"), "none": ["CEC4", "FRU7"]}),
    # loose_step
    ("loose_step", "the bit where the wiper thing gets snapped in on cec4 which step is that",
     {"all": ["Fit wiper ring"], "pattern": r"\b4\b"}),
    ("loose_step", "on the gripper the part where they shove the sensor in um what tool is that",
     {"all": ["sensor setting tool"]}),
    ("loose_step", "fru7 when they put the bowl on what parts go in there", {"ids": ["p6326", "p6327"]}),
    ("loose_step", "the bit on vej2 where the silencer goes into the exhaust what tool do they use",
     {"all": ["insertion mandrel"]}),
    ("loose_step", "on the end cap the step where the bushing gets pressed in how long is it", {"pattern": r"\b45\b"}),
    ("loose_step", "pgr5 where they slide the jaws into the slot what comes right after that",
     {"all": ["Close cover"], "none": ["Load gripper body"]}),
    # part_ref
    ("part_ref", "what is p6307 for", {"all": ["tie rod nut"], "pattern": r"\bcec4\b"}),
    ("part_ref", "how many of p6315 do we need per gripper", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p6322 um what is that thing and where does it go", {"all": ["diaphragm"], "pattern": r"\bfru7\b"}),
    ("part_ref", "part p6334 which product is that on", {"pattern": r"\bvej2\b"}),
    ("part_ref", "which step uses p6329", {"all": ["Mount pressure gauge"]}),
    # refuse
    ("refuse", "how long does the pressure test take on fru7", {"refuse": True}),
    ("refuse", "whats the total cycle time for the air service unit fru7", {"refuse": True}),
    ("refuse", "what torque do they set the driver to for the cushioning needle on cec4", {"refuse": True}),
    ("refuse", "who supplies the gripper jaws for pgr5", {"refuse": True}),
    ("refuse", "how much does a vej2 ejector cost us to build", {"refuse": True}),
    ("refuse", "what grease type goes on the seals of the end cap", {"refuse": True}),
    ("refuse", "how many grippers do we build per shift like the target", {"refuse": True}),
    ("refuse", "which operator is certified on the leak tester", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
