"""Write questions.jsonl of the blind657 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show` prints them (times in seconds as stored).
Products are expected by whole-word lookahead patterns plus `none` for products that must not appear.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
ALL = ["cbd3", "owg6", "ows2", "bbc5"]


def prods(*names):
    pat = "(?s)" + "".join(rf"(?=.*\b{n}\b)" for n in names)
    return {"pattern": pat, "none": [p for p in ALL if p not in names]}


Q = [
    # first_last
    ("first_last", "whats the 1st op on cbd3?", {"all": ["Clamp band blank"]}),
    ("first_last", "owg6 - what do we finish on", {"all": ["Rotation torque check"]}),
    ("first_last", "last thing done on the oiler worm shaft?", {"all": ["Run-out check"]}),
    ("first_last", "bbc5 starts w/ what", {"all": ["Mount carrier plate"]}),
    ("first_last", "ows2 first step pls", {"all": ["Chuck shaft blank"]}),
    ("first_last", "whats the last op on a cbd3 band before it ships?", {"all": ["Band clearance check"]}),
    # product_tools
    ("product_tools", "tools needed for cbd3?",
     {"all": ["band fixture", "rivet press", "bending mandrel", "lining press", "spring hook", "feeler gauge"]}),
    ("product_tools", "which tools does the oil pump worm gear take",
     {"all": ["gear nest", "arbor press", "hand reamer", "shaft guide", "circlip pliers", "torque gauge"]}),
    ("product_tools", "tool list bbc5",
     {"all": ["assembly fixture", "rivet press", "alignment pin", "circlip pliers", "spring hook", "brake test rig"]}),
    ("product_tools", "what kit do i need at the ows2 bench, all tools",
     {"all": ["collet chuck", "seal press", "shaft guide", "arbor press", "torque driver", "dial gauge"]}),
    ("product_tools", "owg6 which tool gets used twice", {"all": ["arbor press"]}),
    # product_parts
    ("product_parts", "parts list for cbd3?", {"ids": ["p16300", "p16301", "p16302", "p16303", "p16304"]}),
    ("product_parts", "all the part nos on owg6 pls",
     {"ids": ["p16305", "p16306", "p16307", "p16308", "p16309", "p16310"]}),
    ("product_parts", "what parts go into the brake band carrier",
     {"ids": ["p16311", "p16312", "p16302", "p16313", "p16310", "p16314"]}),
    ("product_parts", "ows2 bom?",
     {"ids": ["p16315", "p16316", "p16309", "p16317", "p16307", "p16318", "p16319"]}),
    # before_after
    ("before_after", "cbd3: what has to be done directly b4 attaching the tension spring",
     {"all": ["Bend band loop", "Fit friction lining"], "none": ["Band clearance check"]}),
    ("before_after", "on cbd3 the friction lining step is waiting on what?",
     {"all": ["Clamp band blank"], "none": ["Rivet anchor lug", "Bend band loop", "Band clearance check"]}),
    ("before_after", "once the band loop is bent on cbd3 whats next",
     {"all": ["Attach tension spring"], "none": ["Clamp band blank", "Rivet anchor lug"]}),
    ("before_after", "everything that has to be finished before we fit the worm shaft on owg6?",
     {"all": ["Load gear blank", "Press bronze bushing", "Ream bushing bore", "Insert drive pin"],
      "none": ["Secure circlip", "Rotation torque check"]}),
    ("before_after", "owg6 can the drive pin go in before the bronze bushing is pressed?", {"yes": True}),
    ("before_after", "ows2 - after pressing the oil seal what comes next",
     {"all": ["Fit thrust washers"], "none": ["Chuck shaft blank"]}),
    ("before_after", "bbc5 whats done right before the circlip goes on",
     {"all": ["Insert pivot bolt"], "none": ["Hook release spring", "Actuation check"]}),
    # times
    ("times", "how long is step 4 on cbd3", {"pattern": r"\b50\b"}),
    ("times", "cbd3 total time?", {"pattern": r"\b325\b"}),
    ("times", "time for bending the loop on cbd3?", {"pattern": r"(\b60\b|\b1 ?min)"}),
    ("times", "owg6 whole cycle how long", {"pattern": r"(\b240\b|\b4 ?min)"}),
    ("times", "how long does reaming take on the worm gear", {"pattern": r"\b40\b"}),
    ("times", "ows2 mount drive gear, how many secs", {"pattern": r"(\b90\b|1\.5 ?min)"}),
    ("times", "total build time ows2?", {"pattern": r"\b350\b"}),
    # counts
    ("counts", "how many steps cbd3", {"pattern": r"\b6\b"}),
    ("counts", "# of ops on owg6?", {"pattern": r"\b7\b"}),
    ("counts", "how many different part numbers on ows2", {"pattern": r"\b7\b"}),
    ("counts", "how many tubular rivets does a bbc5 need", {"pattern": r"\b3\b"}),
    ("counts", "owg6 how many different tools", {"pattern": r"\b6\b"}),
    ("counts", "qty of thrust washers on owg6?", {"pattern": r"\b2\b"}),
    # products_using
    ("products_using", "which products use the rivet press", prods("cbd3", "bbc5")),
    ("products_using", "who needs circlip pliers", prods("owg6", "bbc5")),
    ("products_using", "where do we use the arbor press", prods("owg6", "ows2")),
    ("products_using", "which products need p16309?", prods("owg6", "ows2")),
    ("products_using", "what uses the spring hook", prods("cbd3", "bbc5")),
    ("products_using", "drive pin goes in which products", prods("owg6", "ows2")),
    # loose_step
    ("loose_step", "ows2 the bit where the seal gets pressed on, what tool", {"all": ["seal press"]}),
    ("loose_step", "cbd3 which step is the one where the lining goes on", {"all": ["Fit friction lining"]}),
    ("loose_step", "owg6 - the op where we size the bore, which one is it", {"all": ["Ream bushing bore"]}),
    ("loose_step", "bbc5 the spring hooking bit, what part goes in", {"ids": ["p16314"]}),
    ("loose_step", "ows2 where the gear gets pinned on the shaft, which tool", {"all": ["arbor press"]}),
    ("loose_step", "owg6 the bit where we read the drag torque, what tool?", {"all": ["torque gauge"]}),
    # part_ref
    ("part_ref", "whats p16304 for", {"pattern": r"tension spring"}),
    ("part_ref", "how many of p16302 on bbc5", {"pattern": r"\b3\b"}),
    ("part_ref", "p16319 - what is it", {"all": ["M4 screw"]}),
    ("part_ref", "p16310 used where?", prods("owg6", "bbc5")),
    ("part_ref", "how many p16309 does ows2 take", {"pattern": r"\b2\b"}),
    # refuse
    ("refuse", "how long does bbc5 take start to finish", {"refuse": True}),
    ("refuse", "what torque for the end cap screws on ows2?", {"refuse": True}),
    ("refuse", "who supplies the friction lining for cbd3", {"refuse": True}),
    ("refuse", "whats the takt on the cbd3 line", {"refuse": True}),
    ("refuse", "what grease goes on the owg6 worm shaft", {"refuse": True}),
    ("refuse", "bbc5 rivet step how many secs?", {"refuse": True}),
    ("refuse", "ream diameter for the owg6 bushing?", {"refuse": True}),
    ("refuse", "how many cbd3 did we build last shift", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
