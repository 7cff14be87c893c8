"""Write questions.jsonl of the blind618 held-out set (run from this folder). Expectations follow the
documents in docs/ as `kb show <ID> --json` prints them (times in seconds as stored)."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*yes, no=()):
    """Whole-word product IDs that must all appear (pattern) and the ones that must not (none)."""
    pat = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in yes)
    return {"pattern": pat, "none": list(no)}


HRJ4_TOOLS = ["headrest fixture", "arbor press", "grease brush", "disc alignment pin", "torque wrench", "torque gauge"]
ITA8_TOOLS = ["arm fixture", "arbor press", "spring compressor", "torque wrench", "hose clip pliers", "test weight set"]
HTL3_TOOLS = ["headrest fixture", "arbor press", "tweezers", "spring hook", "torque screwdriver", "test gauge"]
TSJ5_TOOLS = ["arm fixture", "arbor press", "grease brush", "circlip pliers", "torque wrench", "spring scale"]

Q = [
    # first_last (6)
    ("first_last", "whats the very first thing i do on HRJ4?", {"all": ["Clamp joint housing"]}),
    ("first_last", "ITA8 - which step is the last one", {"all": ["Load test"]}),
    ("first_last", "how do I start the htl3 tilt lock", {"all": ["Seat lock body"]}),
    ("first_last", "What's the final step on HTL3 before it goes out?", {"all": ["Release function check"]}),
    ("first_last", "first op for the swivel joint TSJ5?", {"all": ["Clamp swivel housing"]}),
    ("first_last", "what do we end hrj4 with", {"all": ["Holding torque check"]}),
    # product_tools (5)
    ("product_tools", "which tools do i need for HRJ4", {"all": HRJ4_TOOLS}),
    ("product_tools", "list every tool used on the ITA8 arm pls", {"all": ITA8_TOOLS}),
    ("product_tools", "What tools go with the tray arm swivel joint?", {"all": TSJ5_TOOLS}),
    ("product_tools", "tools for htl3?", {"all": HTL3_TOOLS, "none": ["torque wrench"]}),
    ("product_tools", "I'm on the headrest friction joint today, what tools should be at my bench", {"all": HRJ4_TOOLS}),
    # product_parts (4)
    ("product_parts", "what parts go into HRJ4", {"ids": ["p15660", "p15661", "p15662", "p15663", "p15664", "p15665"]}),
    ("product_parts", "give me the whole parts list for ita8",
     {"ids": ["p15665", "p15666", "p15667", "p15668", "p15669", "p15670", "p15671", "p15672"]}),
    ("product_parts", "Which parts does the headrest tilt lock need?",
     {"ids": ["p15661", "p15673", "p15674", "p15675", "p15676", "p15677"]}),
    ("product_parts", "parts for TSJ5?", {"ids": ["p15665", "p15667", "p15678", "p15679"]}),
    # before_after (7)
    ("before_after", "on hrj4 what has to be done right before I can stack the brake discs",
     {"all": ["Clamp joint housing"], "none": ["Press friction bushings", "Insert tilt shaft"]}),
    ("before_after", "HRJ4: before mounting the release lever, what ALL has to be finished already? not just the step right before",
     {"all": ["Clamp joint housing", "Press friction bushings", "Insert tilt shaft", "Stack brake discs"],
      "none": ["Holding torque check"]}),
    ("before_after", "What comes directly after the housing is clamped on HRJ4?",
     {"all": ["Press friction bushings", "Stack brake discs"], "none": ["Insert tilt shaft", "Mount release lever"]}),
    ("before_after", "ita8 which steps have to be done before joining the upper arm",
     {"all": ["Press pivot bearing", "Hook gas spring"], "none": ["Route suction hose", "Mount tray holder", "Load test"]}),
    ("before_after", "After the upper arm is on (ITA8), what can I do next?",
     {"all": ["Route suction hose", "Mount tray holder"], "none": ["Hook gas spring", "Press pivot bearing"]}),
    ("before_after", "tsj5 what do i need done before fitting the detent ring",
     {"all": ["Grease detent groove"], "none": ["Press pivot bearing", "Bolt swivel to arm"]}),
    ("before_after", "on the HTL3 whats next after I hook the pawl spring on",
     {"all": ["Close cover plate"], "none": ["Insert locking pawl", "Seat lock body"]}),
    # times (7)
    ("times", "how long does stacking the brake discs take on HRJ4", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "total time for one hrj4?", {"pattern": r"\b285\b"}),
    ("times", "ITA8 op 50 how many seconds", {"pattern": r"\b70\b"}),
    ("times", "How long is the whole ITA8 routing", {"pattern": r"\b335\b"}),
    ("times", "time for the swing test on tsj5", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "TSJ5 total assembly time?", {"pattern": r"\b300\b|\b5 min"}),
    ("times", "how long to hook the gas spring in on the ITA8", {"pattern": r"\b55\b"}),
    # counts (6)
    ("counts", "how many steps has ita8", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "number of steps for the TSJ5 swivel joint?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many brake disks go into one HRJ4", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools do I use on HTL3?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many hose clips on the ita8 arm", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "how many diffrent parts are in ITA8", {"pattern": r"\b8\b|\beight\b"}),
    # products_using (6)
    ("products_using", "which products use the arbor press", prods("HRJ4", "HTL3", "ITA8", "TSJ5")),
    ("products_using", "where do we use the torque wrench?", prods("HRJ4", "ITA8", "TSJ5", no=["HTL3"])),
    ("products_using", "Which products need the grease brush", prods("HRJ4", "TSJ5", no=["ITA8", "HTL3"])),
    ("products_using", "what gets built on the headrest fixture", prods("HRJ4", "HTL3", no=["ITA8", "TSJ5"])),
    ("products_using", "which products is p15665 used in", prods("HRJ4", "ITA8", "TSJ5", no=["HTL3"])),
    ("products_using", "what products have the pivot bearing in them", prods("ITA8", "TSJ5", no=["HRJ4", "HTL3"])),
    # loose_step (6)
    ("loose_step", "on ita8 what tool for the bit where the hose gets laid in the arm channel", {"all": ["hose clip pliers"]}),
    ("loose_step", "HRJ4 which step number is it where the shaft gets slid thru the bushings", {"pattern": r"\b3\b"}),
    ("loose_step", "what part goes in when you hook the little spring onto the pawl pin (htl3)", {"ids": ["p15675"]}),
    ("loose_step", "tsj5: how long does the greasing of the groove take", {"pattern": r"\b20\b"}),
    ("loose_step", "which tool when I put the three screws in the cover on HTL3", {"all": ["torque screwdriver"]}),
    ("loose_step", "ITA8 the part where you hang a weight on it and watch it doesnt drift - what tool",
     {"all": ["test weight set"]}),
    # part_ref (5)
    ("part_ref", "what is p15663", {"pattern": r"brake disc"}),
    ("part_ref", "how many of p15671 do I need", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "which step uses p15679?", {"all": ["Fit detent ring"]}),
    ("part_ref", "p15677 how many per htl3", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "whats part p15668", {"pattern": r"gas spring"}),
    # refuse (8)
    ("refuse", "what torque do the clamp screws on the release lever get tightened to?", {"refuse": True}),
    ("refuse", "how long does closing the cover plate on HTL3 take", {"refuse": True}),
    ("refuse", "total cycle time of the htl3 tilt lock?", {"refuse": True}),
    ("refuse", "which grease do we put on the tilt shaft, brand or type", {"refuse": True}),
    ("refuse", "who supplies the gas spring for ita8", {"refuse": True}),
    ("refuse", "what revision is the ITA8 routing sheet", {"refuse": True}),
    ("refuse", "tsj5 what's the part number of the arm bracket the swivel gets bolted to", {"refuse": True}),
    ("refuse", "how much does the suction hose weigh", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
