"""Write questions.jsonl of the blind502 held-out set (run from this folder).

Every expectation follows the committed documents in docs/ as `kb show <ID>` prints them
(times in seconds as stored). Products: MWL52 (Markdown), TTC71 (xlsx), MDH38 (numbered text,
no times), TMC44 (PDF, document order).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids):
    """Whole-word pattern that every product ID in ids appears in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


MWL52_TOOLS = ["housing fixture", "hook press", "spring hook tool", "switch inserter", "torque screwdriver",
               "latch test rig"]
TTC71_TOOLS = ["coupler nest", "arbor press", "assembly pliers", "clip applicator", "grease dispenser",
               "torque screwdriver", "dial gauge"]
MDH38_TOOLS = ["door fixture", "hook press", "assembly pliers", "spring hook tool", "inspection lamp"]
TMC44_TOOLS = ["adapter fixture", "arbor press", "assembly pliers", "hex key", "grease dispenser",
               "test motor stand"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building the MWL52 door latch?",
     {"all": ["Mount latch housing"]}),
    ("first_last", "How does the TTC71 routing end, what's the final operation?", {"all": ["Runout check"]}),
    ("first_last", "Which step closes out the MDH38 door hook?", {"all": ["Visual check"]}),
    ("first_last", "On TMC44, what operation do you start with?", {"all": ["Place motor adapter"]}),
    ("first_last", "what's the last op on the MWL52 latch", {"all": ["Actuation test"]}),
    ("first_last", "Where does assembly of TTC71 begin?", {"all": ["Load coupler hub"]}),
    # product_tools
    ("product_tools", "Which tools do I need at the bench to build MWL52?", {"all": MWL52_TOOLS}),
    ("product_tools", "List every tool used on the turntable coupler TTC71.", {"all": TTC71_TOOLS}),
    ("product_tools", "What tooling does the microwave door hook call for?", {"all": MDH38_TOOLS}),
    ("product_tools", "tools for TMC44?", {"all": TMC44_TOOLS}),
    ("product_tools", "Is a torque screwdriver needed anywhere on MDH38?", {"yes": False}),
    # product_parts
    ("product_parts", "What parts go into MWL52?",
     {"ids": ["p13720", "p13721", "p13722", "p13723", "p13724", "p13725", "p13726"]}),
    ("product_parts", "Bill of materials for TTC71, please.",
     {"ids": ["p13730", "p13731", "p13732", "p13733", "p13734", "p13736", "p13726"]}),
    ("product_parts", "Which part numbers are used to build MDH38?",
     {"ids": ["p13727", "p13728", "p13729", "p13737", "p13723"]}),
    ("product_parts", "what components does the TMC44 motor coupler consume",
     {"ids": ["p13738", "p13731", "p13739", "p13735"]}),
    # before_after
    ("before_after", "Which steps feed directly into fastening the latch cover on MWL52?",
     {"all": ["Hook tension springs", "Mount interlock switches"], "none": ["Actuation test"]}),
    ("before_after", "Can I snap the retaining clip on TTC71 before the D-shaft bushing is in?", {"yes": False}),
    ("before_after", "On TTC71, list everything that has to be done before Snap retaining clip, all the way back to the start.",
     {"all": ["Load coupler hub", "Press drive insert", "Insert rubber damper", "Fit D-shaft bushing"],
      "none": ["Grease drive lugs", "Fasten cover plate", "Runout check"]}),
    ("before_after", "Once op 10 is finished on TTC71, which operations can start next?",
     {"all": ["Press drive insert", "Insert rubber damper"], "none": ["Fit D-shaft bushing", "Runout check"]}),
    ("before_after", "Does attaching the release lever on MDH38 have to wait for the pivot pin to be pressed?",
     {"yes": False}),
    ("before_after", "What has to be done immediately before the springs get hung on MDH38?",
     {"all": ["Fit door hooks", "Attach release lever"], "none": ["Visual check"]}),
    ("before_after", "On TMC44, what comes right after the set screws are tightened?",
     {"all": ["Apply grease"], "none": ["Spin test"]}),
    # times
    ("times", "How long does step 5 of MWL52 take?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "What's the total assembly time for MWL52?", {"pattern": r"\b430\b|\b7 min\w* (and )?10 s"}),
    ("times", "How much time is planned for fitting the D-shaft bushing on TTC71?", {"pattern": r"\b40\b"}),
    ("times", "Total time for one TTC71 coupler?", {"pattern": r"\b270\b|\b4\.5 min"}),
    ("times", "How long does the spin test on TMC44 run?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "Add up all the TMC44 step times for me.", {"pattern": r"\b265\b"}),
    ("times", "How many seconds is op 70 on TTC71?", {"pattern": r"\b35\b"}),
    # counts
    ("counts", "How many steps does MWL52 have?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations are on the TTC71 routing sheet?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does the MDH38 door hook need?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many distinct part numbers go into TMC44?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "how many steps are in the TMC44 work instruction", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Number of different parts in TTC71?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Which products need a torque screwdriver?",
     {"pattern": both("MWL52", "TTC71"), "none": ["MDH38", "TMC44"]}),
    ("products_using", "Which products is the arbor press used on?",
     {"pattern": both("TTC71", "TMC44"), "none": ["MWL52", "MDH38"]}),
    ("products_using", "Which assemblies use the assembly pliers?",
     {"pattern": both("TTC71", "MDH38", "TMC44"), "none": ["MWL52"]}),
    ("products_using", "Which products use part p13723?",
     {"pattern": both("MWL52", "MDH38"), "none": ["TTC71", "TMC44"]}),
    ("products_using", "What products is the drive insert p13731 built into?",
     {"pattern": both("TTC71", "TMC44"), "none": ["MWL52", "MDH38"]}),
    ("products_using", "Is the spring hook tool used on more than one product? Which ones?",
     {"pattern": both("MWL52", "MDH38"), "none": ["TTC71", "TMC44"]}),
    # loose_step
    ("loose_step", "On MWL52, which step is the one where the switches get clipped in?",
     {"pattern": r"Mount interlock switches|\bstep 5\b"}),
    ("loose_step", "Which TTC71 step is it where the rubber ring gets worked into the groove?",
     {"pattern": r"Insert rubber damper|\bop 30\b"}),
    ("loose_step", "At which step of MDH38 do the hooks get slid onto the pin?",
     {"pattern": r"Fit door hooks|\bstep 3\b"}),
    ("loose_step", "What tool is used when the grease goes on the spider jaws in TMC44?",
     {"all": ["grease dispenser"]}),
    ("loose_step", "How long is the bit where the TTC71 coupler gets spun on the mandrel?",
     {"pattern": r"\b60\b|\b1 min"}),
    ("loose_step", "On MWL52, what parts go in at the step where the cover is screwed down?",
     {"ids": ["p13725", "p13726"]}),
    # part_ref
    ("part_ref", "What is p13724 used for?", {"all": ["MWL52", "interlock"]}),
    ("part_ref", "How many p13726 does one MWL52 take?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "In which step does p13735 get installed?", {"all": ["Tighten set screws"]}),
    ("part_ref", "how many of part p13729 go into MDH38", {"pattern": r"\b2\b|\btwo\b|\bboth\b"}),
    ("part_ref", "Which step uses p13733 and how long does it take?",
     {"all": ["Fit D-shaft bushing"], "pattern": r"\b40\b"}),
    # refuse
    ("refuse", "How long does it take to assemble MDH38?", {"refuse": True}),
    ("refuse", "What torque are the latch cover screws on MWL52 tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the interlock switches for the door latch?", {"refuse": True}),
    ("refuse", "What's the target cycle time for the TTC71 line?", {"refuse": True}),
    ("refuse", "How much does one TMC44 cost to build?", {"refuse": True}),
    ("refuse", "What's the allowed axial runout tolerance on TTC71?", {"refuse": True}),
    ("refuse", "How many seconds does the visual check at the end of MDH38 take?", {"refuse": True}),
    ("refuse", "What are the assembly steps for the turntable coupler TTC72?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
