"""Write questions.jsonl of the blind154 held-out set (run from this folder)."""

import json
from pathlib import Path

WTN8 = ["p9100", "p9101", "p9102", "p9103", "p9104", "p9105", "p9106", "p9107"]
GEC3 = ["p9110", "p9111", "p9112", "p9113", "p9114", "p9103", "p9115", "p9116", "p9117", "p9118", "p9119"]
FRH5 = ["p9120", "p9121", "p9122", "p9123", "p9124", "p9103", "p9125", "p9126", "p9127", "p9128"]
GHC7 = ["p9130", "p9131", "p9132", "p9133", "p9134", "p9135", "p9136"]


def w(name):
    return r"\b" + name + r"\b"


def allof(*names):
    return "".join(f"(?=[\\s\\S]*\\b{n}\\b)" for n in names)


Q = [
    # first_last (6)
    ("first_last", "What's the very first op on the WTN8 torch neck?", {"all": ["Clamp neck tube"]}),
    ("first_last", "GEC3 earth clamp - which operation closes out the routing?", {"all": ["Continuity test"]}),
    ("first_last", "what do they start with when building FRH5", {"all": ["Mount holder plate"]}),
    ("first_last", "Last thing done on the GHC7 coupling before it ships?", {"all": ["Leak test"]}),
    ("first_last", "Op 10 on the earth clamp, what is it?", {"all": ["Place lower jaw"]}),
    ("first_last", "Final step of the wire feed roller holder work instruction?", {"all": ["Feed check"]}),
    # product_tools (5)
    ("product_tools", "List every tool I need at the station for the MIG torch neck WTN8.",
     {"all": ["neck fixture", "arbor press", "sleeve mandrel", "liner pusher", "torque driver",
              "open-end wrench", "nozzle fixture", "leak tester"]}),
    ("product_tools", "Which tooling is called out on the GEC3 routing sheet?",
     {"all": ["clamp nest", "arbor press", "spring hook", "torque driver", "crimping tool",
              "torque wrench", "grip press", "milliohm meter"]}),
    ("product_tools", "tools for FRH5?",
     {"all": ["assembly fixture", "arbor press", "roller gauge", "torque driver", "spring hook",
              "circlip pliers", "test wire spool"]}),
    ("product_tools", "What equipment does the gas hose coupling GHC7 work instruction use?",
     {"all": ["bench vice", "arbor press", "O-ring cone", "torque wrench", "sleeve mandrel", "leak tester"]}),
    ("product_tools", "earth clamp: what tools do I have to order for the line?",
     {"all": ["clamp nest", "crimping tool", "grip press", "milliohm meter", "torque wrench"]}),
    # product_parts (4)
    ("product_parts", "Full BOM with P/Ns for WTN8 please", {"ids": WTN8}),
    ("product_parts", "Which part numbers go into the GEC3 earth clamp?", {"ids": GEC3}),
    ("product_parts", "I need all PNs consumed on the wire feed roller holder FRH5.", {"ids": FRH5}),
    ("product_parts", "parts list for GHC7 gas hose coupling, part no. and qty", {"ids": GHC7}),
    # before_after (7)
    ("before_after", "On WTN8, what has to be finished right before the gas diffuser goes on?",
     {"all": ["Fit insulator sleeve", "Screw rear connector"], "none": ["Mount gas nozzle", "Gas leak test"]}),
    ("before_after", "WTN8: after the wire liner is in, which op follows directly?",
     {"all": ["Screw rear connector"], "none": ["Fit gas diffuser", "Press contact tip holder", "Fit insulator sleeve"]}),
    ("before_after", "For the earth clamp, what comes right after fitting the jaw spring?",
     {"all": ["Attach copper strap"], "none": ["Crimp cable lug", "Insert pivot pin"]}),
    ("before_after", "FRH5 - which steps must be done before the idler roller can be set, all of them, not only the direct ones?",
     {"all": ["Mount holder plate", "Press roller bearings", "Fit drive roller", "Mount pressure arm",
              "Insert tension spring"], "none": ["Fit wire inlet guide", "Feed check"]}),
    ("before_after", "What does the tension spring step on FRH5 wait for directly?",
     {"all": ["Mount pressure arm"], "none": ["Press roller bearings", "Fit drive roller", "Set idler roller"]}),
    ("before_after", "GHC7: what has to happen before the locking sleeve is fitted?",
     {"all": ["Fit O-rings", "Screw hose nipple"], "none": ["Leak test"]}),
    ("before_after", "On the coupling GHC7, which steps come directly after clamping the body?",
     {"all": ["Press check valve", "Fit O-rings"], "none": ["Screw hose nipple", "Fit locking sleeve", "Leak test"]}),
    # times (7)
    ("times", "How long is step 4 on WTN8?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "Total assembly time for one WTN8 torch neck?", {"pattern": r"\b365\b"}),
    ("times", "What's the time allowed for crimping the cable lug on GEC3?", {"pattern": r"\b30\b"}),
    ("times", "Sum of all op times on the earth clamp routing?", {"pattern": r"\b235\b"}),
    ("times", "GHC7 leak test duration?", {"pattern": r"\b180\b|\b3 min"}),
    ("times", "how much time does the whole gas hose coupling take, start to finish, summed over steps",
     {"pattern": r"\b540\b|\b9 min"}),
    ("times", "On the torch neck, how many seconds for pushing the nozzle on?", {"pattern": r"\b15\b"}),
    # counts (6)
    ("counts", "How many operations on the WTN8 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Number of steps in the GHC7 instruction?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different part numbers does the earth clamp GEC3 use?", {"pattern": r"\b11\b|\beleven\b"}),
    ("counts", "How many distinct tools are needed for FRH5?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many pcs of p9132 per GHC7 coupling?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "Count of M5 screws p9103 in one torch neck WTN8?", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using (6)
    ("products_using", "Where-used for P/N p9103?", {"pattern": allof("WTN8", "GEC3", "FRH5"), "none": ["GHC7"]}),
    ("products_using", "Which products need the torque wrench?", {"pattern": allof("GEC3", "GHC7"), "none": ["WTN8", "FRH5"]}),
    ("products_using", "Which assemblies use a leak tester?", {"pattern": allof("WTN8", "GHC7"), "none": ["GEC3", "FRH5"]}),
    ("products_using", "Spring hook - which products is it used on?", {"pattern": allof("GEC3", "FRH5"), "none": ["WTN8", "GHC7"]}),
    ("products_using", "what products go through the arbor press", {"pattern": allof("WTN8", "GEC3", "FRH5", "GHC7")}),
    ("products_using", "Is the sleeve mandrel shared between products? Which ones use it?",
     {"pattern": allof("WTN8", "GHC7"), "none": ["GEC3", "FRH5"]}),
    # loose_step (6)
    ("loose_step", "On WTN8, which step is the one where the contact tip holder gets pressed into the tube?",
     {"all": ["Press contact tip holder"]}),
    ("loose_step", "Earth clamp: what tool is used where the cable gets bolted to the strap?", {"all": ["torque wrench"]}),
    ("loose_step", "FRH5, the bit where the circlip goes on the idler - what tool?", {"all": ["circlip pliers"]}),
    ("loose_step", "GHC7: in the step with the PTFE tape on the nipple thread, which tool do they use?",
     {"all": ["torque wrench"]}),
    ("loose_step", "which step number on GEC3 is the one where the grips are pushed onto the handles",
     {"pattern": r"\b70\b|\b7\b"}),
    ("loose_step", "On the torch neck, what part is used when they put the liner through?", {"ids": ["p9104"]}),
    # part_ref (5)
    ("part_ref", "What is p9113?", {"all": ["torsion spring"]}),
    ("part_ref", "PN p9121 - what is it and how many per FRH5?", {"all": ["ball bearing"], "pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "which step uses part no. p9135?", {"all": ["Fit locking sleeve"]}),
    ("part_ref", "p9106 - what's that part?", {"all": ["gas diffuser"]}),
    ("part_ref", "how many p9119 go on one earth clamp", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse (8)
    ("refuse", "What torque do the M5 screws on the torch neck get tightened to?", {"refuse": True}),
    ("refuse", "How long does the feed check on FRH5 take?", {"refuse": True}),
    ("refuse", "Who is the supplier of the copper strap for the earth clamp?", {"refuse": True}),
    ("refuse", "What's the unit cost of the gas hose coupling?", {"refuse": True}),
    ("refuse", "What test pressure is used in the GHC7 leak test?", {"refuse": True}),
    ("refuse", "Total cycle time for the wire feed roller holder FRH5?", {"refuse": True}),
    ("refuse", "What crimp height is specified for the cable lug on GEC3?", {"refuse": True}),
    ("refuse", "Which welding wire diameter is the FRH5 drive roller grooved for?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(Path(__file__).resolve().parent / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
