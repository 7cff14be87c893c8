"""Write questions.jsonl of the blind450 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
Products: FLK7 (four-light cluster light kit), CMT4 (hugger canopy mount), LKX2 (dome light kit,
no times), SCM6 (sloped ceiling canopy mount, document order).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def has_all(*words):
    """A pattern that needs every product ID as a whole word, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{w}\b)" for w in words)


FLK7_TOOLS = ["kit fixture", "socket press", "wire hook", "torque screwdriver", "wire stripper",
              "shade collar wrench", "continuity tester"]
CMT4_TOOLS = ["canopy nest", "rivet press", "torque screwdriver", "grommet tool", "snap fixture",
              "pull tester", "label printer"]
LKX2_TOOLS = ["kit fixture", "socket press", "nut driver", "wire stripper", "continuity tester", "finial wrench"]
SCM6_TOOLS = ["canopy nest", "arbor press", "torque screwdriver", "grommet tool", "pull tester"]

Q = [
    # first_last
    ("first_last", "whats the 1st op on flk7?", {"all": ["Mount fitter plate"], "none": ["Lamp test"]}),
    ("first_last", "flk7 - what do we finish off with", {"all": ["Lamp test"], "none": ["Mount fitter plate"]}),
    ("first_last", "cmt4 starts w/ what", {"all": ["Load canopy shell"], "none": ["Bag and label"]}),
    ("first_last", "last op on the hugger mount before it's done?", {"all": ["Bag and label"], "none": ["Load canopy shell"]}),
    ("first_last", "lkx2 wraps up with which step", {"all": ["Attach dome glass"], "none": ["Clamp fitter body"]}),
    ("first_last", "scm6 what goes first pls", {"all": ["Load canopy"], "none": ["Pull test", "Load canopy shell"]}),
    # product_tools
    ("product_tools", "tools needed for flk7?", {"all": FLK7_TOOLS}),
    ("product_tools", "what do i need to stage toolwise for cmt4", {"all": CMT4_TOOLS}),
    ("product_tools", "dome light kit - full tool list?", {"all": LKX2_TOOLS}),
    ("product_tools", "which tools go on the sloped ceiling canopy line", {"all": SCM6_TOOLS}),
    ("product_tools", "4-light cluster kit, what tools r used", {"all": FLK7_TOOLS}),
    # product_parts
    ("product_parts", "parts list for flk7 pls", {"ids": ["p12840", "p12841", "p12842", "p12843", "p12844", "p12845"]}),
    ("product_parts", "every part number that goes into cmt4?",
     {"ids": ["p12843", "p12846", "p12847", "p12848", "p12849", "p12850", "p12851", "p12852"]}),
    ("product_parts", "what parts do we kit for lkx2", {"ids": ["p12841", "p12844", "p12853", "p12854", "p12855", "p12856"]}),
    ("product_parts", "scm6 bom?", {"ids": ["p12843", "p12849", "p12850", "p12857", "p12858", "p12859"]}),
    # before_after
    ("before_after", "flk7: what has to be done right before splicing the leads",
     {"all": ["Route socket leads", "Fit switch housing cap"], "none": ["Attach glass shades", "Lamp test"]}),
    ("before_after", "on flk7 once the fitter plate is mounted what can start next",
     {"all": ["Insert sockets", "Fit switch housing cap"], "none": ["Attach glass shades", "Lamp test"]}),
    ("before_after", "cmt4 - everything that needs finishing before op 50 mounting ring goes on",
     {"all": ["Load canopy shell", "Rivet hanger bracket", "Fit ground screw", "Insert grommets"],
      "none": ["Snap trim ring", "Pull test", "Bag and label"]}),
    ("before_after", "does the grommet step on cmt4 have to wait for the rivet step?", {"yes": False}),
    ("before_after", "lkx2 what must be done b4 join leads",
     {"all": ["Install socket", "Fit pull chain switch"], "none": ["Continuity check", "Attach dome glass"]}),
    ("before_after", "lkx2 after the continuity check whats next", {"all": ["Attach dome glass"], "none": ["Join leads"]}),
    ("before_after", "scm6 which step comes after the ground screw goes in",
     {"all": ["Insert grommets"], "none": ["Press ball seat", "Pull test"]}),
    # times
    ("times", "how long is step 2 on flk7", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "flk7 total assy time?", {"pattern": r"\b485\b"}),
    ("times", "cmt4 op 20 time", {"pattern": r"\b55\b"}),
    ("times", "whole cmt4 takes how long start to finish", {"pattern": r"\b280\b"}),
    ("times", "how many secs for the pull test on scm6", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "scm6 total time all steps?", {"pattern": r"\b255\b"}),
    ("times", "flk7 how long does splicing the leads take", {"pattern": r"\b120\b|\b2 ?min"}),
    # counts
    ("counts", "how many steps in flk7", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "# of ops on cmt4?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many diff tools does scm6 need", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "lkx2 how many part numbers total", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many sockets go in one flk7", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "lkx2 step count?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "which products use the torque screwdriver", {"pattern": has_all("flk7", "cmt4", "scm6"), "none": ["lkx2"]}),
    ("products_using", "wire stripper - what products need it", {"pattern": has_all("flk7", "lkx2"), "none": ["cmt4", "scm6"]}),
    ("products_using", "p12843 screws go into which products?", {"pattern": has_all("flk7", "cmt4", "scm6"), "none": ["lkx2"]}),
    ("products_using", "what products run on the pull tester", {"pattern": has_all("cmt4", "scm6"), "none": ["flk7", "lkx2"]}),
    ("products_using", "where is the E12 socket p12841 used", {"pattern": has_all("flk7", "lkx2"), "none": ["cmt4", "scm6"]}),
    ("products_using", "which products get the rubber grommets", {"pattern": has_all("cmt4", "scm6"), "none": ["flk7", "lkx2"]}),
    # loose_step
    ("loose_step", "cmt4 the bit where the rivets get popped in, which op is that", {"pattern": r"rivet hanger bracket|\bop 20\b"}),
    ("loose_step", "flk7 when the wires get fed thru the arms what tool do they use", {"all": ["wire hook"]}),
    ("loose_step", "lkx2 - which step is where the chain switch goes in", {"all": ["Fit pull chain switch"]}),
    ("loose_step", "scm6 where they hang it and yank on it, how long is that", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("loose_step", "cmt4 snapping the decorative ring on, what tool", {"all": ["snap fixture"]}),
    ("loose_step", "lkx2 putting the glass dome on, what parts", {"ids": ["p12855", "p12856"]}),
    # part_ref
    ("part_ref", "whats p12848 for", {"all": ["pop rivet"]}),
    ("part_ref", "how many p12845 per flk7", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "p12858 - which step uses it?", {"all": ["Press ball seat"]}),
    ("part_ref", "qty of p12850 on cmt4?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "what is p12854", {"all": ["pull chain switch"]}),
    # refuse
    ("refuse", "whats the total time for lkx2", {"refuse": True}),
    ("refuse", "torque spec for the mounting ring screws on cmt4?", {"refuse": True}),
    ("refuse", "who supplies the glass shades for flk7", {"refuse": True}),
    ("refuse", "how long does the continuity check take on lkx2", {"refuse": True}),
    ("refuse", "what wattage bulbs does flk7 take", {"refuse": True}),
    ("refuse", "scm6 target cycle time on the line?", {"refuse": True}),
    ("refuse", "how many stations is cmt4 run on", {"refuse": True}),
    ("refuse", "what color is the cmt4 trim ring", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    print(len(Q))
