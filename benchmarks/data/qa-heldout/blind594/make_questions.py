"""Write questions.jsonl of the blind594 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids):
    """Whole-word match of every product ID, anywhere in a multi-line answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


def num(n, *extra):
    return "|".join([rf"\b{n}\b"] + list(extra))


HSL4_TOOLS = ["housing fixture", "cylinder insertion tool", "needle-nose pliers", "spring hook",
              "torque screwdriver", "grease syringe", "label applicator", "cycle test rig"]
BCL2_TOOLS = ["bending fixture", "rivet nut press", "needle-nose pliers", "crimping pliers", "arbor press",
              "torque screwdriver", "force gauge"]
SSK8_TOOLS = ["housing fixture", "plunger press", "spring hook", "arbor press", "torque screwdriver",
              "label applicator", "sash test frame"]
BSC6_TOOLS = ["bending fixture", "rivet gun", "arbor press", "deburring tool", "force gauge"]

Q = [
    # first_last
    ("first_last", "What's the very first job when building the HSL4 sash lock?", {"all": ["Clamp lock housing"]}),
    ("first_last", "Which operation closes out the HSL4 routing?", {"all": ["Function test"]}),
    ("first_last", "On the baffle clip BCL2, where does the work start?", {"all": ["Load clip blank"]}),
    ("first_last", "What is the final thing done to an SSK8 before it leaves the bench?", {"all": ["Stop test"]}),
    ("first_last", "BSC6: which step comes first?", {"all": ["Load clip"], "none": ["Load clip blank"]}),
    ("first_last", "Last operation on the baffle spring clip BSC6, please.", {"all": ["Pull-off test"]}),
    # product_tools
    ("product_tools", "I'm doing a tool inventory for the HSL4 line. Which tools does the whole build use?",
     {"all": HSL4_TOOLS}),
    ("product_tools", "List every tool an operator handles while assembling BCL2.", {"all": BCL2_TOOLS}),
    ("product_tools", "What equipment is needed from start to finish on the sash stop lock SSK8?",
     {"all": SSK8_TOOLS}),
    ("product_tools", "Which tools show up anywhere in the BSC6 process?", {"all": BSC6_TOOLS}),
    ("product_tools", "Does anyone need a torque screwdriver to build BSC6?", {"yes": False}),
    # product_parts
    ("product_parts", "Give me all the part numbers that go into the HSL4.",
     {"ids": ["p15240", "p15241", "p15242", "p15243", "p15244", "p15245", "p15246"]}),
    ("product_parts", "Which parts are consumed when assembling one BCL2 baffle clip?",
     {"ids": ["p15245", "p15247", "p15248", "p15249", "p15250", "p15251"]}),
    ("product_parts", "What's on the bill of materials for SSK8?",
     {"ids": ["p15245", "p15246", "p15252", "p15253", "p15254", "p15255", "p15256", "p15257"]}),
    ("product_parts", "Parts list for the baffle spring clip BSC6?", {"ids": ["p15250", "p15258", "p15259"]}),
    # before_after
    ("before_after", "On HSL4, which steps feed directly into screwing the cover plate on?",
     {"all": ["Insert lock cylinder", "Hook return spring"],
      "none": ["Grease latch bolt", "Apply warning label", "Function test"]}),
    ("before_after", "Before anyone runs the HSL4 function test, what has to be completed?",
     {"all": ["Clamp lock housing", "Insert lock cylinder", "Fit latch bolt", "Hook return spring",
              "Screw cover plate", "Grease latch bolt", "Apply warning label"]}),
    ("before_after", "Which operations have to be done, directly or indirectly, before the return spring can be hooked on the HSL4?",
     {"all": ["Clamp lock housing", "Fit latch bolt"],
      "none": ["Insert lock cylinder", "Screw cover plate", "Function test"]}),
    ("before_after", "What comes immediately after op 10 on the BCL2 routing?",
     {"all": ["Press rivet nut", "Insert spring tongue"], "none": ["Screw to bracket", "Pull-off test"]}),
    ("before_after", "On BCL2, what all has to be finished before the bumpers can go on?",
     {"all": ["Load clip blank", "Press rivet nut", "Insert spring tongue", "Crimp tabs"],
      "none": ["Screw to bracket", "Pull-off test"]}),
    ("before_after", "For SSK8, which steps must be complete before the end cap is screwed down?",
     {"all": ["Clamp stop body", "Insert stop plunger", "Fit compression spring", "Mount release lever"],
      "none": ["Apply warning label", "Stop test"]}),
    ("before_after", "Once the rivets are set on BSC6, what's the next step?",
     {"all": ["Fit bumpers"], "none": ["Load clip", "Bend clip legs"]}),
    # times
    ("times", "How much time is allowed for step 5 on the HSL4?", {"pattern": num(90, r"1\.5 min")}),
    ("times", "What's the total assembly time for one HSL4 sash lock?", {"pattern": num(405, r"6\.75 min")}),
    ("times", "How many seconds does op 30 take on BCL2?", {"pattern": num(22)}),
    ("times", "Add up all the BCL2 operation times for me - what's the total?", {"pattern": num(157)}),
    ("times", "On BSC6, how long does pushing the rubber bumpers onto the legs take?",
     {"pattern": num(60, r"\b1 min")}),
    ("times", "End to end, how long does a BSC6 take to put together?", {"pattern": num(250, r"4 min 10")}),
    ("times", "How long does the key lock/unlock check at the end of HSL4 last?", {"pattern": num(120, r"\b2 min")}),
    # counts
    ("counts", "How many steps are there in the HSL4 routing?", {"pattern": num(8, r"\beight\b")}),
    ("counts", "Count the operations in the SSK8 instruction for me.", {"pattern": num(7, r"\bseven\b")}),
    ("counts", "How many ops does the BCL2 routing sheet have?", {"pattern": num(7, r"\bseven\b")}),
    ("counts", "How many different part numbers does SSK8 use?", {"pattern": num(8, r"\beight\b")}),
    ("counts", "How many distinct tools are needed for BSC6?", {"pattern": num(5, r"\bfive\b")}),
    ("counts", "Number of different tools on the HSL4 job?", {"pattern": num(8, r"\beight\b")}),
    # products_using
    ("products_using", "Which of our products need a torque screwdriver?",
     {"pattern": products("HSL4", "BCL2", "SSK8"), "none": ["BSC6"]}),
    ("products_using", "Where is the arbor press used - which products?",
     {"pattern": products("BCL2", "SSK8", "BSC6"), "none": ["HSL4"]}),
    ("products_using", "Which products have part p15245 in them?",
     {"pattern": products("HSL4", "BCL2", "SSK8"), "none": ["BSC6"]}),
    ("products_using", "The force gauge is going out for calibration. Which products does that affect?",
     {"pattern": products("BCL2", "BSC6"), "none": ["HSL4", "SSK8"]}),
    ("products_using", "Which products get a warning label stuck on them?",
     {"pattern": products("HSL4", "SSK8"), "none": ["BCL2", "BSC6"]}),
    ("products_using", "Needle-nose pliers: which assemblies call for them?",
     {"pattern": products("HSL4", "BCL2"), "none": ["SSK8", "BSC6"]}),
    # loose_step
    ("loose_step", "When the key cylinder gets pushed into the HSL4 housing, what tool is used?",
     {"all": ["cylinder insertion tool"]}),
    ("loose_step", "On BCL2, the bit where the tabs get squeezed down over the tongue - which tool does that?",
     {"all": ["crimping pliers"]}),
    ("loose_step", "In SSK8, when the lever goes onto its pivot, which parts are used?", {"ids": ["p15255", "p15256"]}),
    ("loose_step", "What do they use on BSC6 to clean up the rough cut edges?", {"all": ["deburring tool"]}),
    ("loose_step", "For the lubrication on the HSL4, what tool is needed?", {"all": ["grease syringe"]}),
    ("loose_step", "When the BCL2 clip gets fastened to the bracket, which parts go in?",
     {"ids": ["p15251", "p15245"]}),
    # part_ref
    ("part_ref", "What is p15243 for?", {"all": ["return spring"]}),
    ("part_ref", "How many of p15245 go into one HSL4?", {"pattern": num(4, r"\bfour\b")}),
    ("part_ref", "p15250 - what is it, and which products use it?",
     {"all": ["bumper"], "pattern": products("BCL2", "BSC6")}),
    ("part_ref", "In which SSK8 step is p15256 fitted?", {"all": ["Mount release lever"]}),
    ("part_ref", "How many p15259 rivets does a BSC6 need?", {"pattern": num(2, r"\btwo\b")}),
    # refuse
    ("refuse", "What torque should the cover plate screws on the HSL4 be tightened to?", {"refuse": True}),
    ("refuse", "Who is the supplier of the EPDM bumpers?", {"refuse": True}),
    ("refuse", "How long does the stop test on SSK8 take?", {"refuse": True}),
    ("refuse", "What does a finished BCL2 baffle clip weigh?", {"refuse": True}),
    ("refuse", "What's the first step in building the fume hood airflow monitor AFM2?", {"refuse": True}),
    ("refuse", "What does one lock cylinder cost?", {"refuse": True}),
    ("refuse", "What is the total assembly time of an SSK8 sash stop lock?", {"refuse": True}),
    ("refuse", "What pull force is applied during the HSL4 function test?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
