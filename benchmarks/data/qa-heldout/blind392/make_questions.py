"""Write questions.jsonl of the blind392 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


HUB4_TOOLS = ["hub fixture", "bearing press", "spacer mandrel", "seal driver", "torque wrench",
              "rubber mallet", "spin test rig"]
HUB8_TOOLS = ["press plate", "bearing press", "rubber mallet", "circlip pliers", "torque wrench", "feeler gauge"]
LGB6_TOOLS = ["bending fixture", "hole punch", "press brake", "deburring tool", "rubber mallet", "torque wrench",
              "spray gun", "go/no-go gauge"]
LGB2_TOOLS = ["brace jig", "rivet press", "pin punch", "pillar drill", "torque wrench"]

Q = [
    # first_last
    ("first_last", "whats the 1st op on hub4?", {"all": ["Clamp hub shell"]}),
    ("first_last", "lgb6 - what do we finish off with", {"all": ["Final inspection"]}),
    ("first_last", "hub8 last step??", {"all": ["Check free rotation"]}),
    ("first_last", "where does LGB2 start, which op", {"all": ["Clamp upper arm"]}),
    ("first_last", "new guy on the twin wheel hub HUB8, what does he do first", {"all": ["Mount hub body"]}),
    ("first_last", "final thing done to a hub4 before it goes in the bin?", {"all": ["Spin test"]}),
    # product_tools
    ("product_tools", "tools needed for hub4? all of em", {"all": HUB4_TOOLS}),
    ("product_tools", "pls list every tool on the lgb6 line", {"all": LGB6_TOOLS}),
    ("product_tools", "what kit do i need at the station for LGB2", {"all": LGB2_TOOLS}),
    ("product_tools", "twin-wheel axle hub - which tools does it use", {"all": HUB8_TOOLS}),
    ("product_tools", "do we need circlip pliers for hub4 at all?", {"yes": False}),
    # product_parts
    ("product_parts", "parts list for hub4 w/ part nos", {"ids": ["p11880", "p11881", "p11882", "p11883", "p11884", "p11885"]}),
    ("product_parts", "what parts go into an lgb2", {"ids": ["p11896", "p11897", "p11898", "p11899", "p11893", "p11894"]}),
    ("product_parts", "hub8 BOM?", {"ids": ["p11886", "p11887", "p11888", "p11889", "p11890", "p11884"]}),
    ("product_parts", "gimme all the part numbers on LGB6", {"ids": ["p11891", "p11892", "p11893", "p11894", "p11895"]}),
    # before_after
    ("before_after", "on hub4 what has to be done right before the outer bearing gets pressed",
     {"all": ["Press inner bearing", "Insert spacer tube"], "none": ["Fit grease seals", "Spin test"]}),
    ("before_after", "lgb6 op 60 bolting - everything that needs finishing before it?",
     {"all": ["Load brace strip", "Punch bolt holes", "Bend brace ends", "Deburr holes", "Fit rubber foot"],
      "none": ["Touch up paint", "Final inspection"]}),
    ("before_after", "riveted the hinge on lgb2, whats next",
     {"all": ["Insert spring pin"], "none": ["Drill mounting holes", "Fold test"]}),
    ("before_after", "hub8 circlips are in, what comes straight after",
     {"all": ["Screw in grease nipple"], "none": ["Fit thrust washers", "Insert axle sleeve"]}),
    ("before_after", "can the lad drill the mounting holes on lgb2 before the hinge is riveted?", {"yes": True}),
    ("before_after", "lgb6: does deburring have to wait for the bend to be done?", {"yes": False}),
    ("before_after", "what all comes after the seals on hub4",
     {"all": ["Screw in grease nipple", "Fit dust cap", "Spin test"], "none": ["Press outer bearing", "Insert spacer tube"]}),
    # times
    ("times", "how long is step 4 on hub4", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "total build time hub4?", {"pattern": r"\b330\b|\b5\.5 ?min"}),
    ("times", "lgb6 op 30 std time", {"pattern": r"\b50\b"}),
    ("times", "hub4 spin test - how many secs", {"pattern": r"\b90\b"}),
    ("times", "whats the full cycle on an lgb2 added up", {"pattern": r"\b390\b|\b6\.5 ?min"}),
    ("times", "how long to bolt the folding brace onto the frame", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "lgb6 start to finish, how long in total", {"pattern": r"\b260\b"}),
    # counts
    ("counts", "how many steps in hub4", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "no. of ops on lgb2?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many different tools does lgb6 need", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "hub8 - how many different part numbers", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "step count for hub8?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "LGB2 how many distinct tools at the station", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using
    ("products_using", "which products use the torque wrench", {"pattern": products("hub4", "hub8", "lgb6", "lgb2")}),
    ("products_using", "who needs the rubber mallet", {"pattern": products("hub4", "hub8", "lgb6"), "none": ["LGB2"]}),
    ("products_using", "bearing press - what products is it used on?", {"pattern": products("hub4", "hub8"), "none": ["LGB6", "LGB2"]}),
    ("products_using", "grease nipple p11884 goes in which products", {"pattern": products("hub4", "hub8"), "none": ["LGB6", "LGB2"]}),
    ("products_using", "what uses the M8 carriage bolts", {"pattern": products("lgb6", "lgb2"), "none": ["HUB4", "HUB8"]}),
    ("products_using", "brace jig, which product(s)?", {"pattern": products("lgb2"), "none": ["HUB4", "HUB8", "LGB6"]}),
    # loose_step
    ("loose_step", "on hub4 which step is the one where the seals get knocked in", {"all": ["Fit grease seals"]}),
    ("loose_step", "lgb6 the bit where the rubber boot goes on the end - what tool", {"all": ["rubber mallet"]}),
    ("loose_step", "lgb2 - the pin that locks the hinge, which op is that", {"all": ["Insert spring pin"]}),
    ("loose_step", "hub8 where the washers slide on, what step no.", {"pattern": r"\b4\b|\bfour\b"}),
    ("loose_step", "lgb6 the painting job, how long's that", {"pattern": r"\b40\b", "none": ["Deburr"]}),
    ("loose_step", "hub4 when the little cap gets tapped on, what part no is the cap", {"ids": ["p11885"]}),
    # part_ref
    ("part_ref", "whats p11887 for", {"all": ["bushing"]}),
    ("part_ref", "how many p11893 on one lgb6", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p11898?", {"all": ["hinge rivet"]}),
    ("part_ref", "which step uses p11883", {"all": ["Insert spacer tube"]}),
    ("part_ref", "qty of p11882 per hub4", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "what torque do we set for the hub4 grease nipple", {"refuse": True}),
    ("refuse", "how long does a hub8 take to build", {"refuse": True}),
    ("refuse", "who supplies the ball bearings for hub4", {"refuse": True}),
    ("refuse", "what colour is the touch up paint on lgb6", {"refuse": True}),
    ("refuse", "rivet press force for lgb2?", {"refuse": True}),
    ("refuse", "what rpm on the pillar drill for lgb2", {"refuse": True}),
    ("refuse", "cycle time on step 3 of hub8", {"refuse": True}),
    ("refuse", "which grease do we pack hub4 with", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    print(len(Q), "questions")
