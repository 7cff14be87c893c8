"""Write questions.jsonl of the blind338 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` reads them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids):
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


OGT5_TOOLS = ["tuner fixture", "arbor press", "gear tweezers", "rivet press", "torque screwdriver",
              "grease syringe", "torque gauge"]
CTS2_TOOLS = ["strip fixture", "arbor press", "gear tweezers", "torque screwdriver", "button press", "torque gauge"]
RBS3_TOOLS = ["saddle vise", "hand reamer", "arbor press", "torque screwdriver", "hex key", "oil pen",
              "inspection loupe"]
PZS8_TOOLS = ["saddle vise", "radius sanding block", "bonding clamp", "soldering iron", "polishing wheel",
              "oscilloscope"]

Q = [
    # first_last
    ("first_last", "ogt5 whats the 1st op?", {"all": ["Mount baseplate"]}),
    ("first_last", "last thing we do on the OGT5 tuner before it's done?", {"all": ["Torque check"]}),
    ("first_last", "cts2 - what do we kick off with", {"all": ["Load side plate"]}),
    ("first_last", "final op on the classical strip (cts2)?", {"all": ["Turn test"]}),
    ("first_last", "rbs3 first step pls", {"all": ["Load saddle body"]}),
    ("first_last", "what does pzs8 end on", {"all": ["Signal test"]}),
    # product_tools
    ("product_tools", "full tool list for ogt5?", {"all": OGT5_TOOLS}),
    ("product_tools", "what tooling do i need at the cts2 bench", {"all": CTS2_TOOLS}),
    ("product_tools", "rbs3 - which tools, all of em", {"all": RBS3_TOOLS}),
    ("product_tools", "tools for the piezo saddle pzs8?", {"all": PZS8_TOOLS}),
    ("product_tools", "pzs8: is any tool used on more than one step?", {"yes": True, "all": ["bonding clamp"]}),
    # product_parts
    ("product_parts", "all part numbers for ogt5", {"ids": ["p10980", "p10981", "p10982", "p10983", "p10984", "p10985"]}),
    ("product_parts", "cts2 parts w/ p/ns?", {"ids": ["p10987", "p10988", "p10989", "p10983", "p10985", "p10991"]}),
    ("product_parts", "what parts go into an rbs3", {"ids": ["p10992", "p10993", "p10994", "p10995", "p10996", "p10997"]}),
    ("product_parts", "pzs8 BOM? just the parts", {"ids": ["p10998", "p10999", "p10986", "p10990"]}),
    # before_after
    ("before_after", "ogt5: what has to be done directly before the gear wheel gets riveted",
     {"all": ["Press string post", "Fit worm gear"], "none": ["Attach button", "Grease gears", "Torque check"]}),
    ("before_after", "cts2 after fit worms, what can go right after",
     {"all": ["Mesh gear wheels", "Press buttons"], "none": ["Insert rollers", "Load side plate"]}),
    ("before_after", "cts2 everything that's gotta be finished before the turn test?",
     {"all": ["Load side plate", "Insert rollers", "Fit worms", "Mesh gear wheels", "Drive gear screws", "Press buttons"]}),
    ("before_after", "ogt5 - does greasing need the button on first?", {"yes": True}),
    ("before_after", "pzs8 can i polish the top before the piezo strip is bonded on?", {"yes": True}),
    ("before_after", "on pzs8 what all has to happen before the height shim goes in (whole chain)",
     {"all": ["Clamp saddle blank", "Bond piezo strip", "Solder lead wire"], "none": ["Sand top radius", "Polish saddle top"]}),
    ("before_after", "rbs3 whats the op just before we oil the roller",
     {"all": ["Set height screws"], "none": ["Roll check"]}),
    # times
    ("times", "how long is step 4 on ogt5", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "ogt5 torque check, how many secs?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "ogt5 add up all the step times - total?", {"pattern": r"\b315\b|\b5\.25 ?min|\b5 ?min(utes)? (and )?15"}),
    ("times", "cts2 time for pushing the rollers thru the plate", {"pattern": r"\b50\b"}),
    ("times", "cts2 sum of all step times?", {"pattern": r"\b275\b|\b4 ?min(utes)? (and )?35"}),
    ("times", "rbs3 op 30 cycle time", {"pattern": r"\b40\b"}),
    ("times", "total time for all ops on rbs3", {"pattern": r"\b195\b|\b3\.25 ?min|\b3 ?min(utes)? (and )?15"}),
    # counts
    ("counts", "how many steps is ogt5", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "# of different tools on cts2?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "pzs8 how many different parts", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "rbs3 - how many tools total", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "cts2 how many pieces go in one strip if u count every screw, button etc", {"pattern": r"\b16\b|\bsixteen\b"}),
    ("counts", "how many pzs8 steps use the bonding clamp", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "who uses the arbor press?", {"pattern": both("ogt5", "cts2", "rbs3"), "none": ["PZS8"]}),
    ("products_using", "which products need the saddle vise", {"pattern": both("rbs3", "pzs8"), "none": ["OGT5", "CTS2"]}),
    ("products_using", "p10983 goes in what products", {"pattern": both("ogt5", "cts2"), "none": ["RBS3", "PZS8"]}),
    ("products_using", "gear tweezers - which builds use em", {"pattern": both("ogt5", "cts2"), "none": ["RBS3", "PZS8"]}),
    ("products_using", "torque screwdriver is on which products?", {"pattern": both("ogt5", "cts2", "rbs3"), "none": ["PZS8"]}),
    ("products_using", "anything besides pzs8 need the soldering iron?", {"pattern": r"\bpzs8\b", "none": ["OGT5", "CTS2", "RBS3"]}),
    # loose_step
    ("loose_step", "ogt5 what tool for the bit where the knob goes on the worm", {"all": ["torque screwdriver"]}),
    ("loose_step", "cts2 the step where the gears get meshed w/ the worms - name + how long?",
     {"all": ["Mesh gear wheels"], "pattern": r"\b60\b|\b1 ?min"}),
    ("loose_step", "rbs3 when we drip oil on the axle ends, which op is that", {"all": ["Oil roller"]}),
    ("loose_step", "pzs8 gluing the pickup to the underside, what tool", {"all": ["bonding clamp"]}),
    ("loose_step", "rbs3 the step where the wheel gets pinned in the slot - how long", {"pattern": r"\b40\b"}),
    ("loose_step", "pzs8 shining up the top, which step # is that", {"pattern": r"polish saddle top|\b5\b"}),
    # part_ref
    ("part_ref", "whats p10991 for", {"all": ["pearloid button"]}),
    ("part_ref", "how many p10985 in one cts2?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "p10997 - what is it and how many", {"all": ["height screw"], "pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p10999 what's that", {"all": ["piezo strip"]}),
    ("part_ref", "where does p10990 go in on pzs8", {"pattern": r"fit height shim|\bstep 6\b"}),
    # refuse
    ("refuse", "pzs8 how long does the signal test take", {"refuse": True}),
    ("refuse", "total cycle time for a pzs8?", {"refuse": True}),
    ("refuse", "torque spec in Nm for the button screw on ogt5?", {"refuse": True}),
    ("refuse", "what grit do we sand the pzs8 radius with", {"refuse": True}),
    ("refuse", "how much did the rivet press cost", {"refuse": True}),
    ("refuse", "who supplies the string posts", {"refuse": True}),
    ("refuse", "what string gauge do we use for the cts2 turn test", {"refuse": True}),
    ("refuse", "hbt7 first op?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
