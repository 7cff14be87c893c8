"""Write questions.jsonl of the blind24 held-out set (run from this folder).

    ../../../../.venv/bin/python make_questions.py

Expectations follow the committed documents in docs/ (times in seconds as the knowledge base
stores them; counts as tolerant patterns; part lists as exact `ids`; `none` for steps that must
not be named). Scoring rules: HELDOUT_RULES in assemplanner/bench/qa.py.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

OPH3_PARTS = [f"p{n}" for n in range(3801, 3811)]
BPX5_PARTS = [f"p{n}" for n in range(3821, 3834)]
AWN7_PARTS = [f"p{n}" for n in range(3841, 3856)]
NVL4_PARTS = [f"p{n}" for n in range(3861, 3868)] + ["p3832"]

OPH3_TOOLS = ["hydraulic press", "assembly mandrel", "torque wrench", "grease gun", "soft-face mallet", "balancing stand"]
BPX5_TOOLS = ["housing fixture", "arbor press", "side cutters", "crimping tool", "electric screwdriver",
              "open-end wrench", "test tank"]
AWN7_TOOLS = ["bench jig", "torque wrench", "lifting hoist", "bearing press", "soft-face mallet", "open-end wrench",
              "crimping tool", "load test rig"]
NVL4_TOOLS = ["assembly nest", "electric screwdriver", "soldering iron", "grommet pliers", "hand press",
              "light test box"]

ALL4 = ["OPH3", "BPX5", "AWN7", "NVL4"]


def using(*ids):
    return {"all": list(ids), "none": [p for p in ALL4 if p not in ids]}


def count(n, words):
    return {"pattern": rf"\b{n}\b.*({words})"}


Q = [
    # first_last
    ("first_last", "what's the very first job when we start a propeller hub", {"all": ["Press rubber bushing"]}),
    ("first_last", "how does the bilge pump build finish up", {"all": ["Water test"]}),
    ("first_last", "where do the guys start on an AWN7", {"all": ["Set up base frame"]}),
    ("first_last", "last op before an anchor winch leaves the cell?", {"all": ["Load test"]}),
    ("first_last", "NVL4 - what do we kick off with", {"all": ["Prepare housing"]}),
    ("first_last", "final thing we do on the nav light", {"all": ["Beam test"]}),
    ("first_last", "what wraps up the OPH3 routing", {"all": ["Balance check"]}),
    # product_tools
    ("product_tools", "what tooling do I need at the station for OPH3", {"all": OPH3_TOOLS}),
    ("product_tools", "what tools and fixtures do the bilge pump operators need", {"all": BPX5_TOOLS}),
    ("product_tools", "which tools does the winch build call for", {"all": AWN7_TOOLS}),
    ("product_tools", "nav light, what tools have to be at the bench", {"all": NVL4_TOOLS}),
    ("product_tools", "do we need a soldering iron anywhere on the bilge pump", {"yes": False}),
    ("product_tools", "on NVL4, what do they use to hook the cable up to the board", {"all": ["soldering iron"]}),
    # product_parts
    ("product_parts", "which part numbers go into an OPH3", {"ids": OPH3_PARTS}),
    ("product_parts", "give me the parts list for the bilge pump", {"ids": BPX5_PARTS}),
    ("product_parts", "what components make up the anchor winch", {"ids": AWN7_PARTS}),
    ("product_parts", "part numbers I have to stock for the navigation light", {"ids": NVL4_PARTS}),
    ("product_parts", "BPX5 step 7 - which parts get fitted there", {"ids": ["p3830", "p3831", "p3832"]}),
    # before_after
    ("before_after", "on the prop hub, what has to be done immediately before the propeller can go on",
     {"all": ["Fit thrust washer", "Install zinc anode", "Grease spline bore"],
      "none": ["Press rubber bushing", "Insert spline sleeve"]}),
    ("before_after", "winch: which ops come straight after op 50",
     {"all": ["Fit clutch cone", "Mount chain stripper"], "none": ["Fit capstan drum", "Load test"]}),
    ("before_after", "bilge pump step 5, what all has to be finished before it, right back to the start",
     {"all": ["Mount pump housing", "Insert motor", "Press impeller", "Attach float switch"],
      "none": ["Snap on strainer base", "Fit discharge cap"]}),
    ("before_after", "which steps feed directly into the load test on AWN7",
     {"all": ["Fit capstan drum", "Mount chain stripper", "Wire motor"],
      "none": ["Fit clutch cone", "Mount drive motor", "Install chain gypsy"]}),
    ("before_after", "once the thrust washer is seated on OPH3, what's the next op",
     {"all": ["Mount propeller"], "none": ["Secure propeller nut", "Balance check"]}),
    ("before_after", "everything that comes after the spline sleeve goes in on the hub, all the way to the end",
     {"all": ["Fit thrust washer", "Grease spline bore", "Mount propeller", "Secure propeller nut", "Balance check"],
      "none": ["Install zinc anode", "Press rubber bushing"]}),
    ("before_after", "on the nav light, everything that needs doing before the lens goes in",
     {"all": ["Prepare housing", "Fit LED board", "Solder supply cable", "Seal cable entry"],
      "none": ["Fit bezel", "Beam test"]}),
    ("before_after", "bilge pump - once the float switch is clipped on, what comes directly after",
     {"all": ["Connect wiring"], "none": ["Fit discharge cap", "Water test", "Press impeller"]}),
    ("before_after", "AWN7 op 90, what's the op that has to be done just before it",
     {"all": ["Mount drive motor"], "none": ["Mount gearbox", "Set up base frame", "Load test"]}),
    # times
    ("times", "how long is op 10 on the propeller hub", {"pattern": r"\b90\b"}),
    ("times", "time allowed for balancing the OPH3", {"pattern": r"\b120\b"}),
    ("times", "AWN7, how many seconds is op 100", {"pattern": r"\b240\b"}),
    ("times", "how long does it take to put the clutch cone on the winch", {"pattern": r"\b60\b"}),
    ("times", "bilge pump step 5 duration?", {"pattern": r"\b70\b"}),
    ("times", "how much time is booked for the tank test on the pump", {"pattern": r"\b90\b"}),
    ("times", "total build time for one propeller hub", {"pattern": r"\b490\b"}),
    ("times", "what's the total work content on a BPX5", {"pattern": r"\b425\b"}),
    ("times", "add up all the op times on the anchor winch - what do you get", {"pattern": r"\b1,?140\b"}),
    # counts
    ("counts", "how many steps are on the OPH3 routing", count(8, r"step|operation|\bops?\b")),
    ("counts", "how many different part numbers does the bilge pump use", count(13, r"part|component|item")),
    ("counts", "number of tools needed for the anchor winch?", count(8, r"tool")),
    ("counts", "how many operations in the navigation light instruction", count(7, r"step|operation|\bops?\b")),
    ("counts", "AWN7 - how many distinct parts", count(15, r"part|component|item")),
    ("counts", "how many tools at the bilge pump station", count(7, r"tool")),
    ("counts", "how many hex bolts go into one winch altogether", {"pattern": r"\b6\b"}),
    # products_using
    ("products_using", "which products need the torque wrench", using("OPH3", "AWN7")),
    ("products_using", "what do we build with the crimping tool", using("BPX5", "AWN7")),
    ("products_using", "the soft-face mallet - which builds is it used on", using("OPH3", "AWN7")),
    ("products_using", "who uses the electric screwdriver, which products", using("BPX5", "NVL4")),
    ("products_using", "which products is p3832 fitted into", using("BPX5", "NVL4")),
    ("products_using", "if the open-end wrench goes missing, which products are held up", using("BPX5", "AWN7")),
    ("products_using", "what products get pressed on the arbor press", using("BPX5")),
    ("products_using", "which products take the hex bolts", using("AWN7")),
    # loose_step
    ("loose_step", "at which step does the sacrificial anode get put on the prop hub", {"all": ["Install zinc anode"]}),
    ("loose_step", "which step does the crimping on the bilge pump", {"all": ["Connect wiring"]}),
    ("loose_step", "when does the chain wheel go onto the winch shaft", {"all": ["Install chain gypsy"]}),
    ("loose_step", "which step covers checking the pump's flow", {"all": ["Water test"]}),
    ("loose_step", "where does the lens get pressed in on the NVL4", {"all": ["Fit lens"]}),
    ("loose_step", "which op puts the cotter pin in on the hub", {"all": ["Secure propeller nut"]}),
    ("loose_step", "at what point do the motor cables get connected up on the winch", {"all": ["Wire motor"]}),
    # part_ref
    ("part_ref", "p3847 - what is it and how many per winch", {"all": ["shaft bearing"], "pattern": r"\b2\b"}),
    ("part_ref", "where is p3825 used", {"all": ["BPX5", "float switch"]}),
    ("part_ref", "which operations call for p3843", {"all": ["Mount gearbox", "Mount chain stripper"]}),
    ("part_ref", "what part is p3866", {"all": ["Fresnel lens"]}),
    ("part_ref", "how many of p3806 go on one hub", {"all": ["anode screw"], "pattern": r"\b2\b"}),
    ("part_ref", "which step on the nav light takes p3864", {"all": ["Seal cable entry"]}),
    # refuse
    ("refuse", "what torque do we tighten the prop nut to on the OPH3", {"refuse": True}),
    ("refuse", "what colour is the lens on the navigation light", {"refuse": True}),
    ("refuse", "who supplies the motor for the bilge pump", {"refuse": True}),
    ("refuse", "what does an anchor winch cost us to build", {"refuse": True}),
    ("refuse", "how heavy is a finished AWN7", {"refuse": True}),
    ("refuse", "what's the routing for the kayak rudder KRD2", {"refuse": True}),
    ("refuse", "how long does step 12 take on the bilge pump", {"refuse": True}),
    ("refuse", "how many operators run the nav light line", {"refuse": True}),
    ("refuse", "what voltage does the bilge pump motor run on", {"refuse": True}),
]

if __name__ == "__main__":
    with (HERE / "questions.jsonl").open("w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
