"""Write questions.jsonl of the blind111 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def every(*ids):
    """A whole-word regex that needs every product ID, in any order (across lines)."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


SBV4_PARTS = ["p9801", "p9802", "p9803", "p9804", "p9805", "p9810", "p9807", "p9808", "p9809"]
TPH8_PARTS = ["p9821", "p9822", "p9823", "p9824", "p9825", "p9826", "p9810", "p9828"]
LHK2_PARTS = ["p9841", "p9842", "p9810", "p9843", "p9830", "p9844", "p9845"]
WFP3_PARTS = ["p9861", "p9862", "p9863", "p9864", "p9865", "p9866", "p9867", "p9868", "p9869", "p9830"]

Q = [
    # first_last (6)
    ("first_last", "stove burner valve - what do we start with?", {"all": ["Clamp valve body"]}),
    ("first_last", "SBV4 last op before it leaves the bench?", {"all": ["Leak test"]}),
    ("first_last", "which operation opens the TPH8 routing", {"all": ["Load hub shell"]}),
    ("first_last", "Final step on the water filter pump?", {"all": ["Flow test"]}),
    ("first_last", "lantern hanger: first thing the operator does", {"all": ["Clamp hanger arm"]}),
    ("first_last", "how does LHK2 end, what's the closing step", {"all": ["Load check"]}),
    # product_tools (5)
    ("product_tools", "list the tools for the stove burner valve",
     {"all": ["valve fixture", "spindle driver", "seat press", "torque driver", "nozzle wrench", "leak tester"]}),
    ("product_tools", "Tools I need at the station for TPH8?",
     {"all": ["hub nest", "socket press", "guide tool", "rivet press", "cord needle", "torque driver",
              "loop pliers", "pull tester"]}),
    ("product_tools", "show all tooling for the lantern hanger",
     {"all": ["bench vise", "bench drill", "torque driver", "ring pliers", "rubber mallet", "test weight rig"]}),
    ("product_tools", "We're setting up a WFP3 cell tomorrow, which tools does it take?",
     {"all": ["pump fixture", "piston press", "valve pliers", "torque driver", "pin press", "hose clamp pliers",
              "ring pliers", "flow test bench"]}),
    ("product_tools", "is there a tool the stove valve and the tent pole hub both use? which one",
     {"all": ["torque driver"], "none": ["leak tester", "pull tester", "seat press", "socket press"]}),
    # product_parts (4)
    ("product_parts", "parts list for SBV4 please", {"ids": SBV4_PARTS}),
    ("product_parts", "what goes into a tent pole hub, all the parts", {"ids": TPH8_PARTS}),
    ("product_parts", "Show me the BOM of the lantern hanger.", {"ids": LHK2_PARTS}),
    ("product_parts", "which parts do I have to kit for one water filter pump?", {"ids": WFP3_PARTS}),
    # before_after (7)
    ("before_after", "What has to be done on the stove valve before the hose adapter goes on?",
     {"all": ["Fit control knob", "Mount jet nozzle"], "none": ["Leak test"]}),
    ("before_after", "SBV4: once the valve seat is pressed, what's the very next op?",
     {"all": ["Mount jet nozzle"], "none": ["Fit control knob", "Leak test"]}),
    ("before_after", "before threading the shock cord on the tent hub, which ops must be finished?",
     {"all": ["Fit shock-cord guide", "Set centre rivet"], "none": ["Close hub cap", "Pull test"]}),
    ("before_after", "Does the centre rivet on TPH8 have to go in before the pole sockets?", {"yes": False}),
    ("before_after", "list everything that must already be done before we close the hub cap on TPH8",
     {"all": ["Load hub shell", "Insert pole sockets", "Fit shock-cord guide", "Set centre rivet", "Thread shock cord"],
      "none": ["Attach guy-line loops", "Pull test"]}),
    ("before_after", "Can the hoses on the WFP3 be connected before the pump handle is attached?", {"yes": False}),
    ("before_after", "lantern hanger, what do we do straight after drilling the pivot hole",
     {"all": ["Fit swivel joint"], "none": ["Clamp hanger arm", "Attach snap hook"]}),
    # times (7)
    ("times", "how long is step 3 on SBV4?", {"pattern": r"\b60\b|\b1 ?min"}),
    ("times", "total assembly time of the stove burner valve", {"pattern": r"\b365\b"}),
    ("times", "op 50 on the tent pole hub, how many seconds?", {"pattern": r"\b90\b"}),
    ("times", "What does a whole TPH8 take, start to finish, in work content?", {"pattern": r"\b315\b"}),
    ("times", "time for step 4 of the water filter pump", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "How long do we give the flow test on WFP3?", {"pattern": r"\b180\b|\b3 ?min"}),
    ("times", "sum of all step times for the water filter pump?", {"pattern": r"\b660\b|\b11 ?min"}),
    # counts (6)
    ("counts", "number of steps in the SBV4 routing", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations does the tent pole hub have?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many different tools does the lantern hanger need", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "WFP3 - how many different part numbers are on it?", {"pattern": r"\b10\b|\bten\b"}),
    ("counts", "How many pole sockets per tent hub?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "count the steps in the lantern hanger instruction", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using (6)
    ("products_using", "which products need the torque driver?",
     {"pattern": every("sbv4", "tph8", "lhk2", "wfp3")}),
    ("products_using", "which products are the ring pliers used on?",
     {"pattern": every("lhk2", "wfp3"), "none": ["SBV4", "TPH8"]}),
    ("products_using", "which products take p9810", {"pattern": every("sbv4", "tph8", "lhk2"), "none": ["WFP3"]}),
    ("products_using", "split ring p9830 - what products is it fitted to?",
     {"pattern": every("lhk2", "wfp3"), "none": ["SBV4", "TPH8"]}),
    ("products_using", "the leak tester, which product is it for?",
     {"pattern": r"\bsbv4\b", "none": ["TPH8", "LHK2", "WFP3"]}),
    ("products_using", "list every product that gets an M3 stainless screw",
     {"pattern": every("sbv4", "tph8", "lhk2"), "none": ["WFP3"]}),
    # loose_step (6)
    ("loose_step", "stove valve: which step is the one where the brass seat gets pushed into the outlet?",
     {"pattern": r"Press valve seat|\bstep 3\b"}),
    ("loose_step", "tent hub - what tool for the bit where the cord gets pulled through all the sockets?",
     {"all": ["cord needle"]}),
    ("loose_step", "on the lantern hanger, the step where the rubber cap gets tapped on, what tool do we use?",
     {"all": ["rubber mallet"]}),
    ("loose_step", "water pump, where the handle gets pinned on: which parts go in there?",
     {"ids": ["p9866", "p9867"]}),
    ("loose_step", "SBV4, putting the washers on the nozzle and screwing it in - how long is that?",
     {"pattern": r"\b40\b"}),
    ("loose_step", "TPH8 what comes right before hooking in the guy lines?",
     {"all": ["Close hub cap"], "none": ["Pull test"]}),
    # part_ref (5)
    ("part_ref", "what is p9822?", {"all": ["pole socket"]}),
    ("part_ref", "how many of p9808 go into one SBV4", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p9865 - which step is it used in?", {"all": ["Screw in filter cartridge"]}),
    ("part_ref", "whats p9841 for", {"all": ["hanger arm"]}),
    ("part_ref", "Qty of p9810 in a tent pole hub?", {"pattern": r"\b3\b|\bthree\b"}),
    # refuse (8)
    ("refuse", "How long does the lantern hanger take to build?", {"refuse": True}),
    ("refuse", "What torque do we set for the hose adapter on the stove valve?", {"refuse": True}),
    ("refuse", "who supplies the shock cord for the tent hub", {"refuse": True}),
    ("refuse", "cycle time of step 5 on the lantern hanger?", {"refuse": True}),
    ("refuse", "What colour is the carry strap on the water filter pump?", {"refuse": True}),
    ("refuse", "how many tent pole hubs did we build last week", {"refuse": True}),
    ("refuse", "At what pressure is the SBV4 leak test run?", {"refuse": True}),
    ("refuse", "What flow rate must the WFP3 reach to pass the flow test?", {"refuse": True}),
]

if __name__ == "__main__":
    import re
    from collections import Counter

    part = re.compile(r"\bp\d+\b", re.IGNORECASE)
    for c, q, e in Q:
        assert not (e.get("refuse") and part.search(q)), q
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for c, q, e in Q:
            f.write(json.dumps({"category": c, "question": q, "expect": e}) + "\n")
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
