"""Write questions.jsonl of the blind250 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show` stores them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids):
    """Whole-word, order-free match of every product ID (answers may span lines)."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "What's the first job on a SWC4 coupler?", {"all": ["Press rivet pin"]}),
    ("first_last", "swc4 - what do we finish on?", {"all": ["Swivel check"]}),
    ("first_last", "Where do I start when building a DCP7?", {"all": ["Clamp coupler body"]}),
    ("first_last", "Last thing done to the DCP7 before it leaves the bench?", {"all": ["Slip test"]}),
    ("first_last", "GCL9 girder clamp, opening operation?", {"all": ["Place clamp plate"]}),
    ("first_last", "What's the final step on gcl9?", {"all": ["Wire load tag"]}),
    # product_tools
    ("product_tools", "What tools do I need to put a SWC4 together?",
     {"all": ["rivet press", "swivel jig", "hinge jig", "nut runner", "torque wrench"]}),
    ("product_tools", "List me every tool on the DCP7 job.",
     {"all": ["assembly fixture", "hinge jig", "marking stamp", "nut runner", "grease brush", "slip test rig"]}),
    ("product_tools", "Which kit has to be at the station for the girder clamp GCL9?",
     {"all": ["clamp fixture", "washer tongs", "alignment gauge", "nut runner", "rivet press", "torque wrench",
              "side cutters"]}),
    ("product_tools", "Do I need a torque wrench for the DCP7?", {"yes": False}),
    ("product_tools", "Is a swivel jig used anywhere on SWC4?", {"yes": True}),
    # product_parts
    ("product_parts", "What parts go into a SWC4?", {"ids": ["p3080", "p3081", "p3082", "p3083", "p3084", "p3085"]}),
    ("product_parts", "Give me the parts list for DCP7.", {"ids": ["p3086", "p3083", "p3084", "p3085", "p3087"]}),
    ("product_parts", "what do I have to pick for one GCL9, all the parts",
     {"ids": ["p3088", "p3089", "p3090", "p3091", "p3085", "p3092", "p3093", "p3094"]}),
    ("product_parts", "Does the SWC4 get thread grease p3087?", {"yes": False}),
    # before_after
    ("before_after", "On SWC4, what comes straight after pressing the rivet pin?",
     {"all": ["Fit upper body", "Insert T-bolts"], "none": ["Swivel check"]}),
    ("before_after", "Everything that has to be done on a SWC4 before the nuts can be run on?",
     {"all": ["Press rivet pin", "Fit upper body", "Peen rivet head", "Insert T-bolts", "Fit hinge caps"],
      "none": ["Swivel check"]}),
    ("before_after", "Which steps feed directly into Run on nuts on DCP7?",
     {"all": ["Stamp load class", "Hang hinge caps"], "none": ["Grease threads", "Slip test"]}),
    ("before_after", "Once the nuts are on a DCP7, what's still left to do?",
     {"all": ["Grease threads", "Slip test"], "none": ["Stamp load class", "Hang hinge caps"]}),
    ("before_after", "Does stamping the load class on the DCP7 have to wait for the T-bolts to go in?", {"yes": False}),
    ("before_after", "GCL9: after the spring washer is on, what's the very next step?",
     {"all": ["Set swivel jaw"], "none": ["Torque nut", "Wire load tag"]}),
    ("before_after", "On the girder clamp GCL9, is the nut run on before the coupler half gets riveted?", {"yes": True}),
    # times
    ("times", "How long is step 3 on SWC4?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "Total build time for one SWC4?", {"pattern": r"\b380\b|6\.3\d? min|6 min 20"}),
    ("times", "How much time does greasing the threads take on DCP7?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "What's the whole DCP7 going to take me, start to finish?", {"pattern": r"\b450\b|7\.5 min"}),
    ("times", "How many seconds for hanging the hinge caps on a SWC4?", {"pattern": r"\b50\b"}),
    ("times", "DCP7 slip test - how long is it?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "Time for putting the T-bolts in on SWC4?", {"pattern": r"\b45\b"}),
    # counts
    ("counts", "How many steps in the SWC4 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations does the GCL9 have?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does DCP7 use?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Number of tools for GCL9?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many parts in a GCL9 girder clamp?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many tools on the SWC4 job, all told?", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using
    ("products_using", "Which products need the nut runner?", {"pattern": both("SWC4", "DCP7", "GCL9")}),
    ("products_using", "Where do we use the rivet press?", {"pattern": both("SWC4", "GCL9"), "none": ["DCP7"]}),
    ("products_using", "What products is the hinge jig for?", {"pattern": both("SWC4", "DCP7"), "none": ["GCL9"]}),
    ("products_using", "Which couplers take the T-bolts p3083?", {"pattern": both("SWC4", "DCP7"), "none": ["GCL9"]}),
    ("products_using", "What uses flange nut p3085?", {"pattern": both("SWC4", "DCP7", "GCL9")}),
    ("products_using", "Which jobs need a torque wrench?", {"pattern": both("SWC4", "GCL9"), "none": ["DCP7"]}),
    # loose_step
    ("loose_step", "On SWC4, what tool do I use for hammering over the rivet head?", {"all": ["rivet press"]}),
    ("loose_step", "What step number is the bit where they stamp the class mark on the DCP7?",
     {"pattern": r"\b3\b"}),
    ("loose_step", "GCL9 - what do I need to tie the load tag on?", {"all": ["side cutters"]}),
    ("loose_step", "Which part goes on when the jaw is set on the GCL9?", {"ids": ["p3091"]}),
    ("loose_step", "SWC4, hanging the caps on the bolts - what tool?", {"all": ["hinge jig"]}),
    ("loose_step", "What do I tighten the GCL9 nut up to 40 Nm with?", {"all": ["torque wrench"]}),
    # part_ref
    ("part_ref", "What's p3090?", {"all": ["spring washer"]}),
    ("part_ref", "How many p3083 go into one DCP7?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p3087 - which step uses it?", {"all": ["Grease threads"]}),
    ("part_ref", "What is p3093 for?", {"all": ["rivet"]}),
    ("part_ref", "how many of p3084 on a SWC4", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "How long does it take to build a GCL9?", {"refuse": True}),
    ("refuse", "What's the safe working load of the GCL9 girder clamp?", {"refuse": True}),
    ("refuse", "Who supplies the T-bolts for the couplers?", {"refuse": True}),
    ("refuse", "How many SWC4 are we meant to make a shift?", {"refuse": True}),
    ("refuse", "What grade of steel is the DCP7 body forged from?", {"refuse": True}),
    ("refuse", "How much does one DCP7 cost us?", {"refuse": True}),
    ("refuse", "What's the zinc coating thickness on the swivel coupler SWC4?", {"refuse": True}),
    ("refuse", "Which brand of grease do we use on DCP7?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q))
