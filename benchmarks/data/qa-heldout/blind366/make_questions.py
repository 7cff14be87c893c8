"""Write questions.jsonl of the blind366 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
Products: RHR3 retractable hose reel (xlsx, op codes 10-80), PSN6 pistol spray nozzle (pdf, minutes),
FSN2 fan spray nozzle (Markdown, s and min), DPN9 dial spray nozzle (numbered text, no times, document order).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(a: str, b: str) -> str:
    """A pattern that needs both alternatives somewhere in the answer, in any order."""
    return rf"(?s)^(?=.*(?:{a}))(?=.*(?:{b}))"


RHR3_TOOLS = ["assembly fixture", "spring winder", "arbor press", "torque driver", "torque wrench", "leak test rig"]
PSN6_TOOLS = ["nozzle fixture", "O-ring pick", "arbor press", "torque wrench", "cover press", "leak test rig"]
FSN2_TOOLS = ["nozzle fixture", "arbor press", "O-ring pick", "washer pusher", "angle gauge", "flow test bench"]
DPN9_TOOLS = ["nozzle fixture", "O-ring pick", "arbor press", "dial fitting tool", "torque driver", "torque wrench",
              "leak test rig"]

Q = [
    # ---------------------------------------------------------------- first_last (6)
    ("first_last", "What's the very first thing that gets done when we build an RHR3 reel?",
     {"all": ["Mount rear shell"]}),
    ("first_last", "which op closes out the RHR3 routing", {"all": ["Retraction test"]}),
    ("first_last", "On the pistol nozzle PSN6, what do the operators start with?", {"all": ["Clamp pistol body"]}),
    ("first_last", "Last job on an FSN2 before it leaves the bench?", {"all": ["Flow test"]}),
    ("first_last", "How does the DPN9 dial nozzle finish up, what's the final step?", {"all": ["Pattern test"]}),
    ("first_last", "I need the opening operation for both FSN2 and DPN9.",
     {"all": ["Load barrel", "Clamp nozzle body"]}),
    # ---------------------------------------------------------------- product_tools (5)
    ("product_tools", "List every tool the RHR3 hose reel line needs.",
     {"all": RHR3_TOOLS, "none": ["nozzle fixture", "cover press"]}),
    ("product_tools", "What tooling should be at the station for the fan spray nozzle?",
     {"all": FSN2_TOOLS, "none": ["leak test rig", "torque wrench"]}),
    ("product_tools", "dpn9 - which tools does it call for, all of them", {"all": DPN9_TOOLS}),
    ("product_tools", "Give me the tools needed to put a PSN6 together.",
     {"all": PSN6_TOOLS, "none": ["spring winder", "washer pusher"]}),
    ("product_tools", "Which tools do PSN6 and DPN9 have in common?",
     {"all": ["nozzle fixture", "O-ring pick", "arbor press", "torque wrench", "leak test rig"]}),
    # ---------------------------------------------------------------- product_parts (4)
    ("product_parts", "Can I get the full parts list for the retractable reel, with part numbers?",
     {"ids": ["p11440", "p11441", "p11442", "p11443", "p11444", "p11445", "p11446", "p11447"]}),
    ("product_parts", "What parts go into an FSN2?", {"ids": ["p11456", "p11457", "p11446", "p11454"]}),
    ("product_parts", "Which part numbers are on the DPN9 build?",
     {"ids": ["p11458", "p11446", "p11450", "p11451", "p11459", "p11444", "p11453"]}),
    ("product_parts", "The pistol nozzle and the dial nozzle - which parts do they share?",
     {"ids": ["p11446", "p11450", "p11451", "p11453"]}),
    # ---------------------------------------------------------------- before_after (7)
    ("before_after", "On RHR3, what comes directly before op 60?",
     {"all": ["Fit guide arm", "Connect inlet swivel"], "none": ["Pre-tension spring", "Retraction test"]}),
    ("before_after", "Could the guide arm on RHR3 be fitted before the spring cassette goes in?", {"yes": True}),
    ("before_after", "Once the drum has been pressed on for RHR3, what's still left to do after it, right to the end?",
     {"all": ["Connect inlet swivel", "Close housing", "Pre-tension spring", "Retraction test"],
      "none": ["Fit guide arm", "Install spring cassette", "Mount rear shell"]}),
    ("before_after", "Everything that has to be finished before the grip cover goes on a PSN6, indirect ones included?",
     {"all": ["Clamp pistol body", "Insert valve stem", "Fit trigger", "Fit hose connector"],
      "none": ["Screw on spray head", "Spray test"]}),
    ("before_after", "Once the PSN6 body is clamped, which operations can start straight away?",
     {"all": ["Insert valve stem", "Screw on spray head", "Fit hose connector"],
      "none": ["Fit trigger", "Snap grip cover", "Spray test"]}),
    ("before_after", "What needs to be done immediately before the flow test on FSN2?",
     {"all": ["Seat hose washer", "Set fan angle"]}),
    ("before_after", "On DPN9, which step follows mounting the trigger?",
     {"all": ["Fit pattern dial"], "none": ["Attach hose connector", "Pattern test"]}),
    # ---------------------------------------------------------------- times (7)
    ("times", "How long does op 20 on RHR3 take?", {"pattern": r"\b45\b"}),
    ("times", "Total assembly time for one RHR3 hose reel?",
     {"pattern": r"\b305\b|\b5\s*min\w*\s*(and\s*)?5\s*s"}),
    ("times", "How much time is allowed for fitting the trigger on the pistol nozzle?",
     {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "If I add up PSN6 and FSN2, what's the combined work content?",
     {"pattern": r"\b655\b|\b10\s*min\w*\s*(and\s*)?55\s*s"}),
    ("times", "how long does screwing the spray head on take for PSN6", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "FSN2 step 5, how many seconds is that?", {"pattern": r"\b60\b"}),
    ("times", "What's the total cycle time of a PSN6?", {"pattern": r"\b420\b|\b7\s*min"}),
    # ---------------------------------------------------------------- counts (6)
    ("counts", "How many steps are in the RHR3 routing?", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "How many operations does FSN2 have, and how many does DPN9 have?",
     {"pattern": both(r"\b(6|six)\b", r"\b(7|seven)\b")}),
    ("counts", "How many M5 screws does one RHR3 take altogether?", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "Number of different tools the DPN9 needs?", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "How many distinct part numbers make up a PSN6?", {"pattern": r"\b(9|nine)\b"}),
    ("counts", "how many tools at the FSN2 bench", {"pattern": r"\b(6|six)\b"}),
    # ---------------------------------------------------------------- products_using (6)
    ("products_using", "Which products use the torque driver?",
     {"all": ["RHR3", "DPN9"], "none": ["PSN6", "FSN2"]}),
    ("products_using", "Where is the O-ring p11446 used?", {"all": ["RHR3", "PSN6", "FSN2", "DPN9"]}),
    ("products_using", "Which of our products need the leak test rig?",
     {"all": ["RHR3", "PSN6", "DPN9"], "none": ["FSN2"]}),
    ("products_using", "What products is the flat washer fitted in?",
     {"all": ["PSN6", "FSN2"], "none": ["RHR3", "DPN9"]}),
    ("products_using", "Which products are built on the nozzle fixture?",
     {"all": ["PSN6", "FSN2", "DPN9"], "none": ["RHR3"]}),
    ("products_using", "p11444 - which products is that screw going into?",
     {"all": ["RHR3", "DPN9"], "none": ["PSN6", "FSN2"]}),
    # ---------------------------------------------------------------- loose_step (6)
    ("loose_step", "On the reel, which op is it where the front half of the case goes on?",
     {"all": ["Close housing"]}),
    ("loose_step", "RHR3: the step where the spring gets wound up and the ratchet locked - which op is that and how long?",
     {"all": ["Pre-tension spring"], "pattern": r"\b25\b"}),
    ("loose_step", "On PSN6, the bit where the rubber sleeve goes over the handle - what step is that and what tool?",
     {"all": ["Snap grip cover", "cover press"]}),
    ("loose_step", "FSN2, where they pop the washer in: what step number is that?",
     {"all": ["Seat hose washer"], "pattern": r"\b4\b"}),
    ("loose_step", "On DPN9, when the dial gets clicked onto the front, which tool do they use?",
     {"all": ["dial fitting tool"]}),
    ("loose_step", "PSN6 - the operation where the lever gets pinned onto the body, which parts does it take?",
     {"ids": ["p11450", "p11451"]}),
    # ---------------------------------------------------------------- part_ref (5)
    ("part_ref", "What is p11441?", {"all": ["recoil spring cassette"]}),
    ("part_ref", "How many of p11444 go in at op 60 on RHR3?", {"pattern": r"\b(6|six)\b"}),
    ("part_ref", "what's p11457 and which step fits it", {"all": ["Press fan insert"]}),
    ("part_ref", "p11452 - what is it, and which product is it for?", {"all": ["spray head", "PSN6"]}),
    ("part_ref", "Which tool installs p11459?", {"all": ["dial fitting tool"]}),
    # ---------------------------------------------------------------- refuse (8)
    ("refuse", "How long does it take to assemble one DPN9?", {"refuse": True}),
    ("refuse", "What torque is the inlet swivel on RHR3 tightened to?", {"refuse": True}),
    ("refuse", "What water pressure is the PSN6 spray test run at?", {"refuse": True}),
    ("refuse", "What angle in degrees is the FSN2 fan set to?", {"refuse": True}),
    ("refuse", "Who supplies the brass barrels for the fan nozzle?", {"refuse": True}),
    ("refuse", "How many steps does the oscillating lawn sprinkler have?", {"refuse": True}),
    ("refuse", "How long is the hose that the RHR3 reel holds?", {"refuse": True}),
    ("refuse", "Which revision is the DPN9 assembly instruction at?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for category, question, expect in Q:
            fh.write(json.dumps({"category": category, "question": question, "expect": expect}) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
