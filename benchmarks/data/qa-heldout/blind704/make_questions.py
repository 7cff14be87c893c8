"""Write questions.jsonl of the blind704 held-out set (run from this folder).

Every expectation follows docs/ as `kb show <ID> --json` prints it (times in seconds as stored):
MBS52 (Markdown, 7 steps, 370 s), BLL37 (xlsx, ops 10-80, 245 s), WWS61 (numbered text, 7 steps,
no times, document order).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def only(*ids):
    """A pattern that needs every product ID as a whole word, in any order."""
    return "(?s)^" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


MBS_TOOLS = ["vee-block fixture", "arbor press", "washer guide", "seal press", "circlip pliers",
             "grease brush", "dial indicator"]
BLL_TOOLS = ["lever fixture", "arbor press", "magnetic pick-up", "spring hook", "hex driver",
             "circlip pliers", "torque wrench", "lift test rig"]
WWS_TOOLS = ["vee-block fixture", "arbor press", "wire guide comb", "crimping tool", "circlip pliers",
             "balancing stand"]
MBS_PARTS = ["p17080", "p17081", "p17082", "p17083", "p17084", "p17085"]
BLL_PARTS = ["p17086", "p17087", "p17088", "p17089", "p17090", "p17091", "p17084", "p17092"]
WWS_PARTS = ["p17093", "p17081", "p17094", "p17095", "p17096", "p17084"]

Q = [
    # first_last
    ("first_last", "whats the first thing u do on MBS52?", {"all": ["Clamp beater shaft"]}),
    ("first_last", "Bowl lift lever BLL37 - which op do I start with", {"all": ["Load lever casting"]}),
    ("first_last", "how does the whip shaft WWS61 get started", {"all": ["Clamp whip shaft"]}),
    ("first_last", "last job on BLL37?", {"all": ["Function check"]}),
    ("first_last", "What's the very last operaton for the beater shaft MBS52", {"all": ["Runout check"]}),
    ("first_last", "wws61 finishes with what step", {"all": ["Balance check"]}),
    # product_tools
    ("product_tools", "what tools do i need for MBS52", {"all": MBS_TOOLS}),
    ("product_tools", "Give me every tool used building the bowl lift lever", {"all": BLL_TOOLS}),
    ("product_tools", "which tools on wws61?", {"all": WWS_TOOLS}),
    ("product_tools", "do I need a torque wrench for BLL37", {"yes": True}),
    ("product_tools", "is there a dial indicator anywhere in the WWS61 process?", {"yes": False}),
    # product_parts
    ("product_parts", "what parts go into MBS52", {"ids": MBS_PARTS}),
    ("product_parts", "parts list for bll37 please", {"ids": BLL_PARTS}),
    ("product_parts", "Which components does the wire whip shaft take?", {"ids": WWS_PARTS}),
    ("product_parts", "on WWS61 which part do I need more than one of", {"ids": ["p17095"]}),
    # before_after
    ("before_after", "MBS52: after the drive pin is pressed in, what's next?",
     {"all": ["Fit retaining clip"], "none": ["Grease spline", "Runout check", "Fit thrust washers"]}),
    ("before_after", "what has to be done directly before the circlip goes on in MBS52",
     {"all": ["Press drive pin", "Press lip seal"], "none": ["Grease spline", "Runout check"]}),
    ("before_after", "on the lift lever, what step comes right after dropping the detent ball in?",
     {"all": ["Fit detent spring"], "none": ["Press pivot bushing", "Load lever casting"]}),
    ("before_after", "list all the ops that must be finshed before mounting the pivot shaft on BLL37",
     {"all": ["Load lever casting", "Press pivot bushing", "Insert detent ball", "Fit detent spring",
              "Drive set screw"], "none": ["Fit lever knob", "Function check"]}),
    ("before_after", "does pressing the pivot bushing on BLL37 have to wait for the detent spring?",
     {"yes": False}),
    ("before_after", "WWS61 what do i do after crimping the ferrule",
     {"all": ["Fit retaining clip"], "none": ["Insert whip wires", "Press whip hub"]}),
    ("before_after", "which steps are still left once the whip wires are in on WWS61?",
     {"all": ["Crimp ferrule", "Fit retaining clip", "Balance check"],
      "none": ["Press whip hub", "Press drive pin"]}),
    # times
    ("times", "how long is step 4 on MBS52?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "How much time does the runout check on the beater shaft take", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "total time to build one MBS52?", {"pattern": r"\b370\b|\b6\s*min\w*\s*(and\s*)?10\s*s"}),
    ("times", "how many secs to press the drive pin in MBS52", {"pattern": r"\b45\b"}),
    ("times", "BLL37 set screw - how long to drive it in?", {"pattern": r"\b30\b"}),
    ("times", "whats the overall time for the bowl lift lever", {"pattern": r"\b245\b"}),
    ("times", "op 60 on BLL37, how long does that take", {"pattern": r"\b40\b"}),
    # counts
    ("counts", "how many steps in MBS52", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "number of operations on the bowl lift lever?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does WWS61 use?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many whip wires go into one WWS61", {"pattern": r"\b11\b|\beleven\b"}),
    ("counts", "BLL37 - how many parts altogether?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many thrust washers does the beater shaft get", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "which products use the arbor press?", {"pattern": only("MBS52", "BLL37", "WWS61")}),
    ("products_using", "where is the circlip p17084 used", {"pattern": only("MBS52", "BLL37", "WWS61")}),
    ("products_using", "what products need the vee block fixture", {"pattern": only("MBS52", "WWS61"), "none": ["BLL37"]}),
    ("products_using", "which products is the drive pin p17081 fitted to?", {"pattern": only("MBS52", "WWS61"), "none": ["BLL37"]}),
    ("products_using", "what do we build with the circlip pliers", {"pattern": only("MBS52", "BLL37", "WWS61")}),
    ("products_using", "Which product uses a torque wrench", {"pattern": only("BLL37"), "none": ["MBS52", "WWS61"]}),
    # loose_step
    ("loose_step", "on MBS52 what tool do i use when the seal gets pushed onto the shaft", {"all": ["seal press"]}),
    ("loose_step", "MBS52, the bit where you spin it and check for wobble - what tool is that?", {"all": ["dial indicator"]}),
    ("loose_step", "BLL37: when the little ball goes in, what do I pick it up with", {"pattern": r"magnetic pick-?\s?up"}),
    ("loose_step", "lift lever, the step where the bronze bush is pressed into the eye - which part is that?", {"ids": ["p17087"]}),
    ("loose_step", "on the whip shaft, which part gets squeezed over the wire ends?", {"ids": ["p17096"]}),
    ("loose_step", "WWS61 what tool to push the hub on the shaft", {"all": ["arbor press"]}),
    # part_ref
    ("part_ref", "what is p17083 for", {"all": ["lip seal"]}),
    ("part_ref", "how many of p17095 do i need", {"pattern": r"\b11\b|\beleven\b"}),
    ("part_ref", "whats part p17089?", {"all": ["detent spring"]}),
    ("part_ref", "p17082 - how many go on per shaft?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "in which step does p17091 go in", {"all": ["Mount pivot shaft"]}),
    # refuse
    ("refuse", "how long does it take to build a WWS61?", {"refuse": True}),
    ("refuse", "what torque is the set screw on the lift lever tightened to", {"refuse": True}),
    ("refuse", "who supplies the lip seals for the beater shaft?", {"refuse": True}),
    ("refuse", "what grade of steel is the MBS52 shaft made from", {"refuse": True}),
    ("refuse", "how many whip shafts can one person make per shift", {"refuse": True}),
    ("refuse", "what's the part number of the test chuck on MBS52?", {"refuse": True}),
    ("refuse", "how long does crimping the ferrule take on the whip shaft", {"refuse": True}),
    ("refuse", "what colour is the knob on BLL37?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
