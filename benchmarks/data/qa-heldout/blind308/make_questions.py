"""Write questions.jsonl of the blind308 held-out set (run from this folder).

Expectations follow the committed documents as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*want: str) -> str:
    """A pattern that needs every product ID as a whole word, in any order."""
    return "^" + "".join(rf"(?=[\s\S]*\b{p.lower()}\b)" for p in want)


ALL = ["SDX4", "MCX7", "ECX2", "SBU3"]


def using(*want: str) -> dict:
    return {"pattern": prods(*want), "none": [p for p in ALL if p not in want]}


Q = [
    # first_last
    ("first_last", "whats the first thing we do on sdx4", {"all": ["Mount housing"]}),
    ("first_last", "last op on the mcx7 clamp?", {"all": ["Bag clamp"]}),
    ("first_last", "sbu3 which step kicks it off", {"all": ["Clamp brake housing"]}),
    ("first_last", "ecx2 - what do i finish with", {"all": ["Continuity check"]}),
    ("first_last", "final step for teh slew drive sdx4", {"all": ["Backlash test"]}),
    ("first_last", "how does the ecx2 build start", {"all": ["Load end clamp body"]}),
    # product_tools
    ("product_tools", "tools needed for sdx4 pls",
     {"all": ["assembly stand", "bearing press", "alignment mandrel", "chain hoist", "torque wrench",
              "grease gun", "dial indicator"]}),
    ("product_tools", "what tooling does the brake unit sbu3 need",
     {"all": ["brake fixture", "disc guide", "spring fork", "torque wrench", "grease gun", "brake test rig"]}),
    ("product_tools", "list every tool on ecx2",
     {"all": ["clamp fixture", "rubber mallet", "nut runner", "crimping pliers", "continuity tester"]}),
    ("product_tools", "mcx7 which tools",
     {"all": ["clamp fixture", "pad press", "pin press", "nut runner", "torque wrench", "continuity tester",
              "bag sealer"]}),
    ("product_tools", "what do i need on the bench to build the rail grounding clamp, tools only",
     {"all": ["clamp fixture", "rubber mallet", "nut runner", "crimping pliers", "continuity tester"]}),
    # product_parts
    ("product_parts", "all the parts in sdx4",
     {"ids": ["p10480", "p10481", "p10482", "p10483", "p10484", "p10485", "p10486"]}),
    ("product_parts", "parts list mcx7", {"ids": ["p10491", "p10492", "p10493", "p10494", "p10495", "p10499"]}),
    ("product_parts", "what parts go into the slew brake unit",
     {"ids": ["p10485", "p10487", "p10488", "p10489", "p10490"]}),
    ("product_parts", "ecx2 bom?", {"ids": ["p10493", "p10494", "p10496", "p10497", "p10498"]}),
    # before_after
    ("before_after", "what has to be done right before bolting the slewing ring on sdx4",
     {"all": ["Press shaft seal", "Fit slewing ring"], "none": ["Grease gear", "Backlash test"]}),
    ("before_after", "sdx4 after greasing whats next", {"all": ["Backlash test"], "none": ["Press worm bearings"]}),
    ("before_after", "do i need the worm shaft in before fitting the slewing ring on sdx4", {"yes": False}),
    ("before_after", "everything that must be finished before the shaft seal goes in, sdx4",
     {"all": ["Mount housing", "Press worm bearings", "Insert worm shaft"],
      "none": ["Fit slewing ring", "Grease gear"]}),
    ("before_after", "mcx7 what needs doing before op 50",
     {"all": ["Press EPDM pads", "Insert grounding pins", "Thread slot nut"], "none": ["Continuity check", "Bag clamp"]}),
    ("before_after", "the very next step once the friction discs are stacked on sbu3?",
     {"all": ["Mount brake cover"], "none": ["Lubricate splines", "Release test"]}),
    ("before_after", "ecx2 what do i have to get done before crimping the bonding strap",
     {"all": ["Load end clamp body", "Fit end cap", "Insert bolt and slot nut"], "none": ["Continuity check"]}),
    # times
    ("times", "how long is step 6 on sdx4", {"pattern": r"\b240\b|\b4 min"}),
    ("times", "time for pressing the worm bearings sdx4", {"pattern": r"\b90\b|\b1\.5 min", "none": ["Backlash test"]}),
    ("times", "total time mcx7", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "sbu3 whole cycle time?", {"pattern": r"\b510\b|\b8\.5 min"}),
    ("times", "how many secs does the release test take on sbu3", {"pattern": r"\b180\b"}),
    ("times", "op 30 on mcx7 how long", {"pattern": r"\b20\b"}),
    ("times", "whole sdx4 start to finish takes how long", {"pattern": r"\b835\b|\b13 min 55|\b13\.9\d* min"}),
    # counts
    ("counts", "how many steps in sdx4", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "no of operations for ecx2", {"pattern": r"\b(5|five)\b"}),
    ("counts", "how many springs go in the sbu3", {"pattern": r"\b(6|six)\b"}),
    ("counts", "how many diff tools does mcx7 use", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "count of distinct part numbers on sbu3", {"pattern": r"\b(5|five)\b"}),
    ("counts", "how many m10 bolts on the slew drive sdx4", {"pattern": r"\b(12|twelve)\b"}),
    # products_using
    ("products_using", "which products use the torque wrench", using("SDX4", "MCX7", "SBU3")),
    ("products_using", "where is the grease gun used", using("SDX4", "SBU3")),
    ("products_using", "who uses part p10485", using("SDX4", "SBU3")),
    ("products_using", "what builds need the continuity tester", using("MCX7", "ECX2")),
    ("products_using", "slot nut p10494 goes in what products", using("MCX7", "ECX2")),
    ("products_using", "which product is the bearing press for", using("SDX4")),
    # loose_step
    ("loose_step", "sdx4 the bit where the seal gets pushed into the worm bore", {"all": ["Press shaft seal"]}),
    ("loose_step", "on the slew drive which step drops the big ring on with the hoist", {"all": ["Fit slewing ring"]}),
    ("loose_step", "mcx7 step where the rubber pads go in the jaws", {"all": ["Press EPDM pads"]}),
    ("loose_step", "sbu3 when do the springs get put in, which step", {"all": ["Insert compression springs"]}),
    ("loose_step", "ecx2 the one with the mallet knocking the cap on", {"all": ["Fit end cap"]}),
    ("loose_step", "which sbu3 step is the 24v check", {"all": ["Release test"]}),
    # part_ref
    ("part_ref", "what is p10488 for", {"all": ["friction disc"]}),
    ("part_ref", "how many of p10489 do i need", {"pattern": r"\b(6|six)\b"}),
    ("part_ref", "p10497 whats that", {"all": ["end cap"]}),
    ("part_ref", "which step uses p10495", {"all": ["Insert grounding pins"]}),
    ("part_ref", "qty of p10483 per drive", {"pattern": r"\b(2|two)\b"}),
    # refuse
    ("refuse", "how long does an ecx2 take to build", {"refuse": True}),
    ("refuse", "what torque for the m10 bolts on sdx4", {"refuse": True}),
    ("refuse", "which grease type goes in the sdx4 gear chamber", {"refuse": True}),
    ("refuse", "whos the supplier of the epdm pads", {"refuse": True}),
    ("refuse", "max backlash allowed on sdx4?", {"refuse": True}),
    ("refuse", "resistance limit for the continuity check on mcx7", {"refuse": True}),
    ("refuse", "how many mcx7 clamps ship in one carton", {"refuse": True}),
    ("refuse", "whats the holding torque rating of the sbu3 brake", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
