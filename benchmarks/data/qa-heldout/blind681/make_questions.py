"""Write questions.jsonl of the blind681 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*yes, no=()):
    """Whole-word pattern requiring every product in `yes`; the others must not be named."""
    pat = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in yes)
    return {"pattern": pat, "none": list(no)}


ALL = ("SSH52", "TSH36", "CWA17", "BWA23")


def others(*yes):
    return prods(*yes, no=[p for p in ALL if p not in yes])


Q = [
    # first_last
    ("first_last", "what do i start with on SSH52?", {"all": ["Load hub body"]}),
    ("first_last", "Very first job when building a TSH36 hub?", {"all": ["Clamp hub housing"]}),
    ("first_last", "cwa17 - which operation opens the routing", {"all": ["Load axle pin"]}),
    ("first_last", "whats the last thing done to the cutlery rack axle before its finished", {"all": ["Bag axle"]}),
    ("first_last", "How does BWA23 end, what's the final step?", {"all": ["Roll check"]}),
    ("first_last", "tsh36 last operaton?", {"all": ["Leak test"]}),
    # product_tools
    ("product_tools", "Which tools do I need at the bench for SSH52?",
     {"all": ["hub nest", "arbor press", "O-ring cone", "shaft guide", "snap fixture", "leak test rig"],
      "none": ["circlip pliers", "spin gauge"]}),
    ("product_tools", "list every tool for tsh36 pls",
     {"all": ["assembly fixture", "arbor press", "grease brush", "O-ring cone", "tube guide", "spring hook",
              "circlip pliers", "leak test rig"], "none": ["snap fixture", "spin gauge"]}),
    ("product_tools", "what equipment goes into making the cutlery rack wheel axle",
     {"all": ["V-block fixture", "washer guide", "snap fixture", "arbor press", "circlip pliers", "spin gauge",
              "bag sealer"], "none": ["leak test rig", "crimping pliers"]}),
    ("product_tools", "Tools used on BWA23?",
     {"all": ["crimp fixture", "roller guide", "crimping pliers", "circlip pliers", "snap fixture", "spin gauge"],
      "none": ["arbor press", "leak test rig"]}),
    ("product_tools", "I'm on the telescopic spray arm hub today, what tools should I grab?",
     {"all": ["assembly fixture", "arbor press", "grease brush", "O-ring cone", "tube guide", "spring hook",
              "circlip pliers", "leak test rig"]}),
    # product_parts
    ("product_parts", "what parts go into SSH52", {"ids": ["p16700", "p16701", "p16702", "p16703", "p16704", "p16705"]}),
    ("product_parts", "Give me the full parts list for the telescopic hub TSH36",
     {"ids": ["p16704", "p16706", "p16707", "p16708", "p16709", "p16710", "p16712"]}),
    ("product_parts", "which part numbers do i need to build a CWA17?",
     {"ids": ["p16711", "p16712", "p16713", "p16714", "p16715", "p16716"]}),
    ("product_parts", "bwa23 bill of materials?", {"ids": ["p16712", "p16717", "p16718", "p16719"]}),
    # before_after
    ("before_after", "On SSH52, what has to be done right before the cap gets snapped on?",
     {"all": ["Fit neck O-rings", "Press satellite gear"], "none": ["Leak test"]}),
    ("before_after", "ssh52: once the bushing is pressed in, which step does that unlock?",
     {"all": ["Insert drive shaft"], "none": ["Fit neck O-rings", "Load hub body"]}),
    ("before_after", "Everything that must be finished before the telescopic tube can go in on TSH36?",
     {"all": ["Clamp hub housing", "Press guide sleeve", "Grease seal groove", "Seat O-ring"],
      "none": ["Hook return spring", "Lock tube with circlip", "Leak test"]}),
    ("before_after", "tsh36 does the o-ring have to wait for the guide sleeve to be pressed?", {"yes": False}),
    ("before_after", "What follows the spin check on CWA17?", {"all": ["Bag axle"], "none": ["Fit end circlips"]}),
    ("before_after", "cwa17 - what all needs doing befor the end circlips go on",
     {"all": ["Load axle pin", "Slide on spacer washers", "Clip holder bracket", "Press rack wheels"],
      "none": ["Spin check", "Bag axle"]}),
    ("before_after", "BWA23, after I crimp the rod ends what do I do straight after?",
     {"all": ["Fit retaining clips"], "none": ["Clip onto basket rail", "Roll check"]}),
    # times (seconds as stored)
    ("times", "how long is step 5 on SSH52?", {"pattern": r"\b60\b|\b1(\.0)?\s*min"}),
    ("times", "Total assembly time for the satellite spray arm hub?",
     {"pattern": r"\b340\b|5\s*min\w*,?\s*(and\s*)?40\s*s|5:40"}),
    ("times", "ssh52 how much time for the water leak test", {"pattern": r"\b120\b|\b2(\.0)?\s*min"}),
    ("times", "CWA17 op 40, how many seconds?", {"pattern": r"\b35\b"}),
    ("times", "how long does one cwa17 take all together", {"pattern": r"\b160\b|2\s*min\w*,?\s*(and\s*)?40\s*s|2:40"}),
    ("times", "bwa23 - time for squashing the rod ends?", {"pattern": r"\b90\b|1\.5\s*min"}),
    ("times", "What's the total work content of BWA23?",
     {"pattern": r"\b390\b|6\.5\s*min|6\s*min\w*,?\s*(and\s*)?30\s*s|6:30"}),
    # counts
    ("counts", "how many steps has SSH52 got", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "number of operations in TSH36?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does BWA23 use?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "cwa17 how many different part numbers", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many tools are needed for the telescopic spray arm hub", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many parts (different ones) go on the lower basket wheel axle?", {"pattern": r"\b4\b|\bfour\b"}),
    # products_using
    ("products_using", "which products use the arbor press?", others("SSH52", "TSH36", "CWA17")),
    ("products_using", "what do we build with the circlip pliers", others("TSH36", "CWA17", "BWA23")),
    ("products_using", "Where is the snap fixture used?", others("SSH52", "CWA17", "BWA23")),
    ("products_using", "wich products go through the leak test rig", others("SSH52", "TSH36")),
    ("products_using", "Which assemblies take the EPDM O-ring?", others("SSH52", "TSH36")),
    ("products_using", "p16712 is used in which products?", others("TSH36", "CWA17", "BWA23")),
    # loose_step
    ("loose_step", "on ssh52 which step is where the gear gets pushed onto the shaft?", {"all": ["Press satellite gear"]}),
    ("loose_step", "TSH36, the bit where you hook the spring on - what tool is that?", {"all": ["spring hook"]}),
    ("loose_step", "cwa17 what do i use to put the bracket on the pin", {"all": ["snap fixture"]}),
    ("loose_step", "BWA23 when the rollers go onto the rod, which part number is that?", {"ids": ["p16718"]}),
    ("loose_step", "what tool for the greasing bit on the telescopic hub", {"all": ["grease brush"]}),
    ("loose_step", "Which step on the basket wheel axle is the one where the rod ends get squeezed?",
     {"all": ["Crimp rod ends"]}),
    # part_ref
    ("part_ref", "what is p16715 for?", {"all": ["holder bracket"]}),
    ("part_ref", "how many p16718 go on one BWA23", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "In which step does p16703 get fitted?", {"all": ["Press satellite gear"]}),
    ("part_ref", "whats p16708", {"all": ["grease"]}),
    ("part_ref", "How many of p16704 does SSH52 need?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse (the documents cannot answer; no part ID)
    ("refuse", "What torque do the hub cap screws on SSH52 get?", {"refuse": True}),
    ("refuse", "how long does it take to build a TSH36", {"refuse": True}),
    ("refuse", "What pressure is the TSH36 leak test run at?", {"refuse": True}),
    ("refuse", "who supplies the rack wheels for cwa17?", {"refuse": True}),
    ("refuse", "what colour are the rollers on the lower basket axle", {"refuse": True}),
    ("refuse", "tsh36 step 6 how many seconds?", {"refuse": True}),
    ("refuse", "How many BWA23 axles are we supposed to make per shift?", {"refuse": True}),
    ("refuse", "which glue goes on the satellite hub cap?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
