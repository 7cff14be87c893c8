"""Write questions.jsonl of the blind254 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*want, absent=()):
    """Whole-word pattern: every product in `want` named (any order); `absent` goes to `none`."""
    pat = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in want)
    e = {"pattern": pat}
    if absent:
        e["none"] = list(absent)
    return e


Q = [
    # first_last (6)
    ("first_last", "whats the very first thing u do on the qam5 arm?", {"all": ["Clamp arm tube"]}),
    ("first_last", "how does the fps7 prop set end, like what's the last op", {"all": ["Apply rotation label"]}),
    ("first_last", "qrh2 - where do I start?", {"all": ["Seat hub base"]}),
    ("first_last", "last thing done on the msd6 before it's finished?", {"all": ["Flex check"]}),
    ("first_last", "What's the final step on QAM5?", {"all": ["Spin test"]}),
    ("first_last", "first operation for the fps7 folding props?", {"all": ["Clamp prop yoke"]}),
    # product_tools (5)
    ("product_tools", "what tools do i need to grab for qam5",
     {"all": ["arm fixture", "adhesive dispenser", "grommet pliers", "wire puller", "torque driver",
              "soldering iron", "motor test stand"]}),
    ("product_tools", "list the tooling for the fps7 prop set",
     {"all": ["yoke nest", "blade gauge", "torque driver", "prop balancer", "label printer"]}),
    ("product_tools", "which tools does the qrh2 hub use overall?",
     {"all": ["shaft jig", "grommet pliers", "torque driver", "circlip pliers", "test prop gauge"]}),
    ("product_tools", "tools for msd6 pls", {"all": ["plate fixture", "grommet pliers", "torque driver", "flex gauge"]}),
    ("product_tools", "do I need a soldering iron anywhere on the msd6 damper?", {"yes": False}),
    # product_parts (4)
    ("product_parts", "what parts go into qam5?", {"ids": ["p4480", "p4481", "p4482", "p4483", "p4485", "p4486"]}),
    ("product_parts", "give me the full parts list for fps7",
     {"ids": ["p4487", "p4488", "p4489", "p4490", "p4491", "p4492", "p4493"]}),
    ("product_parts", "wat parts does the qrh2 hub need", {"ids": ["p4494", "p4495", "p4496", "p4486", "p4497"]}),
    ("product_parts", "bill of materials for the msd6 damper?", {"ids": ["p4498", "p4499", "p4484", "p4486"]}),
    # before_after (7)
    ("before_after", "on qam5 what has to be done right before the motor gets screwed on?",
     {"all": ["Insert vibration grommets", "Route motor wires"], "none": ["Solder motor leads", "Spin test"]}),
    ("before_after", "what comes directly after clamping the arm tube on qam5?",
     {"all": ["Bond motor plate", "Route motor wires"], "none": ["Solder motor leads", "Spin test"]}),
    ("before_after", "fps7: which ops need to be finished before the pivot bolts go in",
     {"all": ["Fit left blade", "Fit right blade"], "none": ["Balance blades", "Apply rotation label"]}),
    ("before_after", "after the blades are balanced on fps7, whats next",
     {"all": ["Apply rotation label"], "none": ["Insert pivot bolts", "Clamp prop yoke"]}),
    ("before_after", "for qrh2 what do i do once the release collar is on",
     {"all": ["Drive set screws"], "none": ["Seat hub base", "Insert locking springs"]}),
    ("before_after", "does routing the motor wires on qam5 have to happen before the spin test?", {"yes": True}),
    ("before_after", "msd6 - can i fit the top plate before the damper balls are pressed in?", {"yes": False}),
    # times (7)
    ("times", "how long does step 6 on qam5 take", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "whats the total time for the whole fps7 prop set", {"pattern": r"\b175\b"}),
    ("times", "time for the bit where the grommets get pushed into the motor plate (qam5)?", {"pattern": r"\b45\b"}),
    ("times", "msd6 total cycle time?", {"pattern": r"\b330\b|\b5\.5 ?min"}),
    ("times", "how long is op 50 on fps7", {"pattern": r"\b60\b|\b1 ?min"}),
    ("times", "qam5 total assembley time, all steps added up", {"pattern": r"\b425\b"}),
    ("times", "how long does it take to screw the top plate down on the msd6", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    # counts (6)
    ("counts", "how many steps in qam5", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many operations does the fps7 routing have", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "msd6 has how many steps?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "how many different tools do you need for qrh2", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "number of distinct tools on the qam5 mount?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many different part numbers does fps7 use", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using (6)
    ("products_using", "which products use the torque driver?", prods("QAM5", "FPS7", "QRH2", "MSD6")),
    ("products_using", "where else do we use the grommet pliers", prods("QAM5", "QRH2", "MSD6", absent=["FPS7"])),
    ("products_using", "what products need part p4486", prods("QAM5", "QRH2", "MSD6", absent=["FPS7"])),
    ("products_using", "which product uses the label printer thing", prods("FPS7", absent=["QAM5", "QRH2", "MSD6"])),
    ("products_using", "is the soldering iron used on anything apart from qam5?", {"yes": False}),
    ("products_using", "what uses the shaft jig", prods("QRH2", absent=["QAM5", "FPS7", "MSD6"])),
    # loose_step (6)
    ("loose_step", "on qam5 theres a step where the epoxy goes on, which one is that", {"all": ["Bond motor plate"]}),
    ("loose_step", "the bit where the wire loom gets pulled thru the arm tube - what's that step called?",
     {"all": ["Route motor wires"]}),
    ("loose_step", "fps7, the step where tape gets stuck on the lighter blade?", {"all": ["Balance blades"]}),
    ("loose_step", "qrh2: which step puts the clip into the groove", {"all": ["Snap retaining clip"]}),
    ("loose_step", "what's the step on msd6 where you push on the top plate to see if it springs back",
     {"all": ["Flex check"]}),
    ("loose_step", "in qrh2 what tool do they use when the springs get pressed into the pockets",
     {"all": ["grommet pliers"]}),
    # part_ref (5)
    ("part_ref", "what is p4492 for", {"all": ["tape"]}),
    ("part_ref", "how many of p4483 does qam5 take", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "p4495 - what is it?", {"all": ["locking spring"]}),
    ("part_ref", "which step uses p4484", {"all": ["Fit top plate"]}),
    ("part_ref", "how many p4486 go in the qrh2", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse (8)
    ("refuse", "how long does the release check on qrh2 take", {"refuse": True}),
    ("refuse", "whats the total assembly time for the quick release hub qrh2?", {"refuse": True}),
    ("refuse", "what torque setting do the motor screws on qam5 get", {"refuse": True}),
    ("refuse", "who's the supplier for the carbon arm tube", {"refuse": True}),
    ("refuse", "what grit of sandpaper do we use to rough up the arm tube?", {"refuse": True}),
    ("refuse", "how much does the brushless motor cost", {"refuse": True}),
    ("refuse", "what rpm is the spin test run at on qam5", {"refuse": True}),
    ("refuse", "what temperature should the soldering iron be set to for the motor leads", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
