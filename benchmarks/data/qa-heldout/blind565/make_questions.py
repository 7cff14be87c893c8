"""Write questions.jsonl of the blind565 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids: str) -> str:
    """A pattern that every product ID appears as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


WGC4_TOOLS = ["frame fixture", "rivet press", "gate pliers", "laser marker", "keeper pliers", "gate test rig"]
SKG2_TOOLS = ["frame fixture", "spring tweezers", "gate pliers", "rivet press", "sleeve driver", "laser marker",
              "keeper pliers", "gate test rig"]
BDH3_TOOLS = ["hinge fixture", "spring tweezers", "rivet press", "torque driver", "swing test rig"]
CBH6_TOOLS = ["hinge fixture", "cam tweezers", "spring tweezers", "rivet press", "torque driver", "grease gun",
              "brake test rig"]

Q = [
    # first_last
    ("first_last", "wgc4 what is the first step?", {"all": ["Clamp frame"]}),
    ("first_last", "With which operation we finish the WGC4 carabiner?", {"all": ["Gate function test"]}),
    ("first_last", "skg2 carabiner, where I start?", {"all": ["Load keylock frame"]}),
    ("first_last", "last thing to do on the BDH3 hinge is what?", {"all": ["Hinge swing test"]}),
    ("first_last", "cbh6 begin with which operation", {"all": ["Clamp housing"]}),
    ("first_last", "what is the final operation for CBH6 please", {"all": ["Brake function test"]}),
    # product_tools
    ("product_tools", "Which tools I need for build WGC4?",
     {"all": WGC4_TOOLS, "none": ["spring tweezers", "sleeve driver", "torque driver"]}),
    ("product_tools", "give me all tool for the SKG2 screwgate",
     {"all": SKG2_TOOLS, "none": ["torque driver", "hinge fixture"]}),
    ("product_tools", "bdh3 tools list?",
     {"all": BDH3_TOOLS, "none": ["gate pliers", "laser marker", "grease gun"]}),
    ("product_tools", "what tools are used on the cbh6 hinge line",
     {"all": CBH6_TOOLS, "none": ["gate pliers", "swing test rig"]}),
    ("product_tools", "Is a torque driver needed for WGC4?", {"yes": False}),
    # product_parts
    ("product_parts", "what parts go in WGC4, with the part numbers",
     {"ids": ["p14760", "p14761", "p14762", "p14768"]}),
    ("product_parts", "All parts of skg2?",
     {"ids": ["p14762", "p14764", "p14765", "p14766", "p14767", "p14768"]}),
    ("product_parts", "bdh3 which part numbers I need",
     {"ids": ["p14770", "p14771", "p14772", "p14773", "p14774", "p14775"]}),
    ("product_parts", "list the parts for the CBH6 belay hinge",
     {"ids": ["p14772", "p14773", "p14774", "p14776", "p14777", "p14778", "p14779"]}),
    # before_after
    ("before_after", "On WGC4 what must be done before we peen the rivet?",
     {"all": ["Fit wire gate"], "none": ["Laser mark", "Fit rope keeper", "Gate function test"]}),
    ("before_after", "wgc4: after the laser marking, which step come next?",
     {"all": ["Fit rope keeper"], "none": ["Peen rivet", "Fit wire gate", "Insert gate rivet"]}),
    ("before_after", "skg2 step 7 the rope keeper, it waits for which steps?",
     {"all": ["Thread locking sleeve", "Laser mark frame"], "none": ["Lock cycle test"]}),
    ("before_after", "SKG2: do we have to fit the solid gate before the laser marking?", {"yes": False}),
    ("before_after", "bdh3 before pressing the hinge pin, what has to be ready?",
     {"all": ["Fit side plate", "Insert torsion spring"], "none": ["Tighten stop screw", "Hinge swing test"]}),
    ("before_after", "What steps come after fit side plate in BDH3, all of them till the end?",
     {"all": ["Press hinge pin", "Tighten stop screw", "Hinge swing test"], "none": ["Insert torsion spring"]}),
    ("before_after", "cbh6 what is done just before lubricate hinge?",
     {"all": ["Screw release handle"], "none": ["Brake function test"]}),
    # times
    ("times", "how long take step 3 on WGC4?", {"pattern": r"\b60\b|\b1 ?min"}),
    ("times", "total time for WGC4, all steps together?", {"pattern": r"\b350\b"}),
    ("times", "SKG2 the lock cycle test, how many seconds?", {"pattern": r"\b90\b"}),
    ("times", "skg2 whole assembly time please", {"pattern": r"\b340\b"}),
    ("times", "time of the step where the torsion spring is hooked on the cam, CBH6?", {"pattern": r"\b45\b"}),
    ("times", "cbh6 how long for greasing the hinge", {"pattern": r"\b15\b"}),
    ("times", "what is total time of CBH6?", {"pattern": r"\b420\b|\b7 ?min"}),
    # counts
    ("counts", "how many steps has WGC4?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "SKG2 number of operations?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many different part numbers are in BDH3?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how much tools does WGC4 use?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "bdh3 how many tool are needed", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many spacer washers go in CBH6?", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "which products use the rivet press?", {"pattern": products("WGC4", "SKG2", "BDH3", "CBH6")}),
    ("products_using", "spring tweezers is used on which product?",
     {"pattern": products("SKG2", "BDH3", "CBH6"), "none": ["WGC4"]}),
    ("products_using", "where we use the laser marker, on what products?",
     {"pattern": products("WGC4", "SKG2"), "none": ["BDH3", "CBH6"]}),
    ("products_using", "torque driver needed in which products",
     {"pattern": products("BDH3", "CBH6"), "none": ["WGC4", "SKG2"]}),
    ("products_using", "which products have part p14772 inside?",
     {"pattern": products("BDH3", "CBH6"), "none": ["WGC4", "SKG2"]}),
    ("products_using", "the rope keeper, it is in what products?",
     {"pattern": products("WGC4", "SKG2"), "none": ["BDH3", "CBH6"]}),
    # loose_step
    ("loose_step", "wgc4, the bit where the wire loop gets hooked on, what tool for that?", {"all": ["gate pliers"]}),
    ("loose_step", "in SKG2 when the sleeve is screwed on the gate, which tool?", {"all": ["sleeve driver"]}),
    ("loose_step", "BDH3 the step where the spring goes in the knuckle pocket, which number is it?",
     {"all": ["Insert torsion spring"], "pattern": r"\b3\b"}),
    ("loose_step", "cbh6 - where they put the release handle on, the tool?", {"all": ["torque driver"]}),
    ("loose_step", "WGC4 the marking of the strength on the spine, how long it takes?", {"pattern": r"\b45\b"}),
    ("loose_step", "SKG2, at the step where the small spring is dropped in the gate, what part number?",
     {"ids": ["p14765"]}),
    # part_ref
    ("part_ref", "what is p14761?", {"all": ["wire gate"]}),
    ("part_ref", "how many p14774 are in bdh3?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p14772 in CBH6 goes in which step?", {"all": ["Fit torsion spring"]}),
    ("part_ref", "What is part p14767 for?", {"all": ["locking sleeve"]}),
    ("part_ref", "p14779, what part is this and for which product?", {"all": ["handle screw"], "pattern": r"\bCBH6\b"}),
    # refuse
    ("refuse", "How long does it take to build BDH3?", {"refuse": True}),
    ("refuse", "what torque for the stop screw on bdh3?", {"refuse": True}),
    ("refuse", "WGC4 gate opening force, how much newton?", {"refuse": True}),
    ("refuse", "who is the supplier of the wire gate?", {"refuse": True}),
    ("refuse", "How much cost one keylock frame for SKG2?", {"refuse": True}),
    ("refuse", "SKG2 breaking strength in kN?", {"refuse": True}),
    ("refuse", "Which grease type for the cbh6 hinge?", {"refuse": True}),
    ("refuse", "how long is the hinge swing test on BDH3?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
