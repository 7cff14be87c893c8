"""Write questions.jsonl of the blind535 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def has(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


TLK3_TOOLS = ["tube fixture", "arbor press", "wedge tool", "grease dispenser", "torque driver", "pull tester"]
FLC6_TOOLS = ["clamp nest", "lever jig", "arbor press", "grease dispenser", "torque driver", "force gauge"]
QRH5_TOOLS = ["plate fixture", "jaw pliers", "torque driver", "pin punch", "adhesive dispenser", "go/no-go gauge"]
LHP7_TOOLS = ["plate fixture", "arbor press", "adhesive dispenser", "torque driver", "leveling gauge"]

Q = [
    # first_last
    ("first_last", "um whats the very first thing we do on the tlk3 leg lock",
     {"all": ["Clamp upper leg tube"], "none": ["Pull test"]}),
    ("first_last", "ok so tlk3 when its done what is like the last thing that happens to it",
     {"all": ["Pull test"]}),
    ("first_last", "flc6 where do we start uh first operation",
     {"all": ["Load clamp body"], "none": ["Cycle test"]}),
    ("first_last", "so whats the final op on the flip lock clamp",
     {"all": ["Cycle test"]}),
    ("first_last", "qrh5 like what do we kick off with",
     {"all": ["Fix clamp base"], "none": ["Function check"]}),
    ("first_last", "hey for the leveling head plate what step do we wrap up with",
     {"all": ["Level check"]}),
    # product_tools
    ("product_tools", "what tools do i need um for the whole tlk3 job", {"all": TLK3_TOOLS}),
    ("product_tools", "list me every tool on the flip lock clamp line", {"all": FLC6_TOOLS}),
    ("product_tools", "uh which tools get used anywhere on qrh5", {"all": QRH5_TOOLS}),
    ("product_tools", "lhp7 what tooling has to be at the station", {"all": LHP7_TOOLS}),
    ("product_tools", "gimme all the tools for building the twist leg lock", {"all": TLK3_TOOLS}),
    # product_parts
    ("product_parts", "what parts go into tlk3 like all of them",
     {"ids": ["p14260", "p14261", "p14262", "p14263", "p14264", "p14265", "p14266"]}),
    ("product_parts", "um the parts list for flc6 please",
     {"ids": ["p14267", "p14268", "p14269", "p14264", "p14270", "p14271"]}),
    ("product_parts", "which parts does the quick release clamp take",
     {"ids": ["p14272", "p14273", "p14274", "p14271", "p14276", "p14275", "p14266"]}),
    ("product_parts", "lhp7 what components do we have to pull from stock for it",
     {"ids": ["p14277", "p14278", "p14276", "p14271", "p14279", "p14266"]}),
    # before_after
    ("before_after", "what has to be done before we can insert the lower tube into the upper one on tlk3",
     {"all": ["Fit compression wedge", "Grease collar threads"], "none": ["Screw lock sleeve", "Pull test"]}),
    ("before_after", "after we grease the collar threads on tlk3 what comes next",
     {"all": ["Insert lower tube"], "none": ["Press collar insert", "Clamp upper leg tube"]}),
    ("before_after", "can we mount the bubble level on qrh5 before the jaw stop is staked",
     {"yes": False}),
    ("before_after", "um everything that needs finishing before attach release plate on qrh5 like all of it",
     {"all": ["Fix clamp base", "Insert locking jaw", "Fit knob spindle", "Stake jaw stop", "Mount bubble level"],
      "none": ["Function check"]}),
    ("before_after", "on lhp7 which steps come straight after mounting the base disc",
     {"all": ["Press leveling ball", "Fit bubble level"], "none": ["Level check"]}),
    ("before_after", "does the friction screw have to be tightened before the top plate goes on the lhp7",
     {"yes": True}),
    ("before_after", "flc6 what do we gotta do before greasing the cam face",
     {"all": ["Press pivot pin"], "none": ["Fit tension nut", "Cycle test"]}),
    # times
    ("times", "how long does the pull test take on tlk3", {"pattern": r"\b120\b|\b2 min|\btwo min"}),
    ("times", "um step three on tlk3 how many seconds is that", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "if you add up all the step times on tlk3 whats the total",
     {"pattern": r"\b405\b|6\.75 min"}),
    ("times", "how long is the bit where the pivot pin gets pressed in on the flip lock clamp",
     {"pattern": r"\b35\b"}),
    ("times", "flc6 total work time all the ops added together", {"pattern": r"\b187\b"}),
    ("times", "how long does the level check take on lhp7", {"pattern": r"\b150\b|2\.5 min"}),
    ("times", "whats the total time on lhp7 with every step added up", {"pattern": r"\b540\b|\b9 min|\bnine min"}),
    # counts
    ("counts", "how many steps are there on tlk3", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "flc6 um how many operations in total", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many different tools does qrh5 need", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many distinct part numbers show up on lhp7", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "like how many steps does the quick release clamp have", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "leveling head plate how many different tools are used", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using
    ("products_using", "which products use the torque driver", {"pattern": has("TLK3", "FLC6", "QRH5", "LHP7")}),
    ("products_using", "um where do we use the arbor press like which products",
     {"pattern": has("TLK3", "FLC6", "LHP7"), "none": ["QRH5"]}),
    ("products_using", "which products need the grease dispenser",
     {"pattern": has("TLK3", "FLC6"), "none": ["QRH5", "LHP7"]}),
    ("products_using", "what products is part p14266 used in",
     {"pattern": has("TLK3", "QRH5", "LHP7"), "none": ["FLC6"]}),
    ("products_using", "which products take a wave washer",
     {"pattern": has("FLC6", "QRH5", "LHP7"), "none": ["TLK3"]}),
    ("products_using", "the bubble level uh which products is that in",
     {"pattern": has("QRH5", "LHP7"), "none": ["TLK3", "FLC6"]}),
    # loose_step
    ("loose_step", "tlk3 the bit where the rubber sleeve gets screwed on which step is that",
     {"all": ["Screw lock sleeve"]}),
    ("loose_step", "on the flip lock clamp what tool do we use when the lever gets dropped into the yoke",
     {"all": ["lever jig"]}),
    ("loose_step", "qrh5 the step where we glue the little level vial in what is it called",
     {"all": ["Mount bubble level"]}),
    ("loose_step", "lhp7 when the ball gets pushed into the disc socket what part goes in there",
     {"ids": ["p14278"]}),
    ("loose_step", "tlk3 the part where we put grease on the collar how long is that",
     {"pattern": r"\b30\b"}),
    ("loose_step", "qrh5 the bit where we lock the jaw so it cant slide out what tool do we use",
     {"all": ["pin punch"]}),
    # part_ref
    ("part_ref", "what is p14262 for", {"all": ["compression wedge"]}),
    ("part_ref", "how many of part p14266 go into one qrh5", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p14270 what is that and where does it go", {"all": ["tension nut"]}),
    ("part_ref", "um part p14278 which step uses it", {"all": ["Press leveling ball"]}),
    ("part_ref", "which product is p14260 in", {"pattern": r"\bTLK3\b"}),
    # refuse
    ("refuse", "how long does it take to build one qrh5", {"refuse": True}),
    ("refuse", "what torque do we set the driver to for the lock sleeve on tlk3", {"refuse": True}),
    ("refuse", "whos the supplier for the cam levers", {"refuse": True}),
    ("refuse", "what does one leveling head plate cost us", {"refuse": True}),
    ("refuse", "how many tlk3 are we supposed to build per shift", {"refuse": True}),
    ("refuse", "which adhesive brand goes in the bubble level recess", {"refuse": True}),
    ("refuse", "how long is the function check on qrh5 supposed to take", {"refuse": True}),
    ("refuse", "whats the clamp force spec for flc6 in newtons", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
