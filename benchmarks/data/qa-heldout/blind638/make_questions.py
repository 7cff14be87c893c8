"""Write questions.jsonl of the blind638 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Products are matched as whole words.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def has(*ids):
    """A pattern that holds when every product ID appears as a whole word."""
    return "(?s)^" + "".join(rf"(?=.*\b{i.lower()}\b)" for i in ids)


KRP6_TOOLS = ["pedal fixture", "arbor press", "soft-face mallet", "spring hook", "torque driver", "grease gun",
              "travel gauge"]
PFL4_TOOLS = ["V-block nest", "epoxy dispenser", "curing oven", "arbor press", "torque driver", "O-ring cone",
              "pull tester", "laser marker"]
TRP2_TOOLS = ["pedal fixture", "arbor press", "soft-face mallet", "torque driver", "grease gun", "cable pliers",
              "travel gauge"]
PBF3_TOOLS = ["V-block nest", "epoxy dispenser", "spring tweezers", "button press", "O-ring cone", "pull tester"]

Q = [
    # first_last
    ("first_last", "whats the first op on krp6", {"all": ["Clamp base plate"]}),
    ("first_last", "pfl4 - what do we finish it off with?", {"all": ["Laser mark"]}),
    ("first_last", "trp2 last thing before it goes out?", {"all": ["Travel check"]}),
    ("first_last", "where does pbf3 start, which op", {"all": ["Clamp ferrule body"]}),
    ("first_last", "krp6 final step pls", {"all": ["Function check"]}),
    ("first_last", "1st job on the pfl4 line?", {"all": ["Load ferrule sleeve"]}),
    # product_tools
    ("product_tools", "what tools do i need for krp6", {"all": KRP6_TOOLS}),
    ("product_tools", "tool list for the push button ferrule?", {"all": PBF3_TOOLS}),
    ("product_tools", "trp2 which tools r used", {"all": TRP2_TOOLS}),
    ("product_tools", "pfl4 tooling, all of it please", {"all": PFL4_TOOLS}),
    ("product_tools", "setting up a bench for the hinged rudder pedal, what tools go on it",
     {"all": KRP6_TOOLS, "none": ["cable pliers"]}),
    # product_parts
    ("product_parts", "parts list krp6", {"ids": ["p15980", "p15981", "p15982", "p15983", "p15984", "p15985",
                                                  "p15986"]}),
    ("product_parts", "what parts go into a pfl4", {"ids": ["p15990", "p15991", "p15992", "p15993", "p15994",
                                                            "p15985", "p15995"]}),
    ("product_parts", "trp2 bom?", {"ids": ["p15988", "p15982", "p15989", "p15996", "p15997", "p15985",
                                            "p15984"]}),
    ("product_parts", "all the part numbers on the pbf3 ferrule", {"ids": ["p15999", "p15993", "p15994",
                                                                           "p15998", "p15987", "p15995"]}),
    # before_after
    ("before_after", "krp6: everything that has to be done before the cable clamp goes on",
     {"all": ["Insert pivot axle", "Press bushings", "Clamp base plate"],
      "none": ["Fit return spring", "Lubricate pivot", "Function check"]}),
    ("before_after", "on krp6 what needs finishing right before the pivot gets greased",
     {"all": ["Fit return spring", "Attach cable clamp"], "none": ["Function check"]}),
    ("before_after", "trp2 whats next once the hinge is greased",
     {"all": ["Clip cable clamp"], "none": ["Screw toe strap", "Mount hinge block"]}),
    ("before_after", "pfl4 can we put the seal ring on before the epoxy's cured?", {"yes": False}),
    ("before_after", "what follows op 40 on pfl4", {"all": ["Set tension screw"],
                                                    "none": ["Cure epoxy", "Bond shaft insert"]}),
    ("before_after", "pbf3 what has to happen just before the push button goes in",
     {"all": ["Insert button spring"], "none": ["Bond shaft insert", "Fit seal ring", "Pull-out test"]}),
    ("before_after", "pbf3 - all the ops that have to be done before the pull-out test",
     {"all": ["Clamp ferrule body", "Bond shaft insert", "Insert button spring", "Fit push button",
              "Fit seal ring"]}),
    # times
    ("times", "how long is step 5 on krp6", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "krp6 total time?", {"pattern": r"\b390\b|6\.5 min"}),
    ("times", "pfl4 how long does the cure take", {"pattern": r"\b240\b|\b4 min"}),
    ("times", "total cycle for pfl4, all ops added up", {"pattern": r"\b485\b"}),
    ("times", "pbf3 pull out test time?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "op 50 pfl4 how many secs", {"pattern": r"\b40\b"}),
    ("times", "whole pbf3 start to finish how long", {"pattern": r"\b300\b|\b5 min"}),
    # counts
    ("counts", "how many steps krp6", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "no. of ops on pfl4?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many diff tools does pbf3 need", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many lock screws go into one trp2", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "krp6 how many different part numbers", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "count of tools on pfl4", {"pattern": r"\b8\b|\beight\b"}),
    # products_using
    ("products_using", "which products use the torque driver", {"pattern": has("KRP6", "PFL4", "TRP2"),
                                                                 "none": ["PBF3"]}),
    ("products_using", "who needs the o-ring cone", {"pattern": has("PFL4", "PBF3"), "none": ["KRP6", "TRP2"]}),
    ("products_using", "which products take p15985", {"pattern": has("KRP6", "PFL4", "TRP2"), "none": ["PBF3"]}),
    ("products_using", "p15993 gets used on what", {"pattern": has("PFL4", "PBF3"), "none": ["KRP6", "TRP2"]}),
    ("products_using", "grease gun - which products is it for", {"pattern": has("KRP6", "TRP2"),
                                                                  "none": ["PFL4", "PBF3"]}),
    ("products_using", "what do we build that goes thru the curing oven", {"pattern": has("PFL4"),
                                                                          "none": ["KRP6", "TRP2", "PBF3"]}),
    # loose_step
    ("loose_step", "krp6 the bit where the spring gets hooked in, what tool", {"all": ["spring hook"]}),
    ("loose_step", "pfl4 when the lever gets pinned on, which parts", {"ids": ["p15991", "p15992"]}),
    ("loose_step", "trp2 which step is the one where the strap gets screwed down",
     {"pattern": r"screw toe strap|step 4"}),
    ("loose_step", "pbf3 where the spring drops into the bore - tool?", {"all": ["spring tweezers"]}),
    ("loose_step", "on trp2 snapping the cable clamp on, what do i use", {"all": ["cable pliers"]}),
    ("loose_step", "krp6 how long does greasing the axle ends take", {"pattern": r"\b25\b"}),
    # part_ref
    ("part_ref", "what is p15986", {"all": ["return spring"]}),
    ("part_ref", "how many p15982 on krp6", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p15994 whats that", {"all": ["epoxy"]}),
    ("part_ref", "how many of p15985 does a pfl4 take", {"pattern": r"\b1\b|\bone\b|\bsingle\b"}),
    ("part_ref", "p15998 - which step uses it", {"all": ["Insert button spring"]}),
    # refuse
    ("refuse", "trp2 how long is the grease step", {"refuse": True}),
    ("refuse", "total time for a trp2?", {"refuse": True}),
    ("refuse", "whats the torque spec on the krp6 lock screws", {"refuse": True}),
    ("refuse", "which epoxy brand do we buy for pfl4", {"refuse": True}),
    ("refuse", "cure temp for the pfl4 oven?", {"refuse": True}),
    ("refuse", "pbf3 pull-out force limit, whats the min", {"refuse": True}),
    ("refuse", "who supplies the pedal arms for krp6", {"refuse": True}),
    ("refuse", "what grease goes on the krp6 pivot", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    print(len(Q), "questions")
