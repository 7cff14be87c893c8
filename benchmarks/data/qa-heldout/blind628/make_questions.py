"""Write questions.jsonl of the blind628 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
Products: GKC4 refrigerator door gasket clip, GKC9 corner gasket clip, IAU3 ice bucket auger (no times),
IAU6 ice maker auger (op codes 10-80).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*alts):
    """A pattern that needs every alternative group somewhere in the answer (whole words)."""
    return "(?s)^" + "".join(rf"(?=.*\b({a})\b)" for a in alts)


GKC4 = r"gkc4|door gasket clip"
GKC9 = r"gkc9|corner gasket clip"
IAU3 = r"iau3|ice bucket auger"
IAU6 = r"iau6|ice maker auger"

Q = [
    # first_last
    ("first_last", "um whats the very first thing you do when you build a gkc4", {"all": ["Load clip body"]}),
    ("first_last", "ok so on gkc9 what's the last thing that happens before it's done", {"all": ["Gauge corner clip"]}),
    ("first_last", "iau3 where do i start like what's op one", {"all": ["Place auger housing"]}),
    ("first_last", "what does the ice bucket auger end with", {"all": ["Rotation check"]}),
    ("first_last", "uh for iau6 which operation kicks the whole thing off", {"all": ["Mount auger"]}),
    ("first_last", "and the final step on the ice maker auger iau6 is what", {"all": ["Spin test"]}),
    # product_tools
    ("product_tools", "what tools do i need to set out for gkc4 all of them",
     {"all": ["clip nest", "clip press", "tab bending pliers", "hand roller", "go/no-go gauge", "label printer"]}),
    ("product_tools", "um list me every tool on the corner gasket clip line gkc9",
     {"all": ["corner nest", "clip press", "pin punch", "magnet placer", "heat staking tool", "go/no-go gauge"]}),
    ("product_tools", "which tools get used building iau3",
     {"all": ["assembly fixture", "arbor press", "rod guide", "torque driver", "grease dispenser", "torque gauge"]}),
    ("product_tools", "hey what tooling does the iau6 auger need start to finish",
     {"all": ["V-block fixture", "arbor press", "seal installer", "grease dispenser", "torque driver", "runout gauge"]}),
    ("product_tools", "so which tools do iau3 and iau6 like both have in common",
     {"all": ["arbor press", "torque driver", "grease dispenser"],
      "none": ["V-block fixture", "seal installer", "runout gauge", "rod guide", "torque gauge", "assembly fixture"]}),
    # product_parts
    ("product_parts", "give me all the part numbers that go into gkc4",
     {"ids": ["p15820", "p15821", "p15822", "p15823", "p15824"]}),
    ("product_parts", "um what parts do i have to kit for the corner clip gkc9",
     {"ids": ["p15825", "p15821", "p15826", "p15827"]}),
    ("product_parts", "whats the full parts list for the ice bucket auger",
     {"ids": ["p15835", "p15831", "p15836", "p15837", "p15833", "p15838", "p15839"]}),
    ("product_parts", "which parts are in iau6 like every one of them",
     {"ids": ["p15828", "p15829", "p15830", "p15831", "p15832", "p15833", "p15834"]}),
    # before_after
    ("before_after", "um what has to be done before we gauge the clip on gkc4",
     {"all": ["Bend retaining tabs", "Bond foam pad", "Fit retaining barb"], "none": ["Apply batch label"]}),
    ("before_after", "so once the clip body's loaded on gkc4 what can go on right after that",
     {"all": ["Insert spring inserts", "Bond foam pad", "Fit retaining barb"],
      "none": ["Bend retaining tabs", "Gauge clip", "Apply batch label"]}),
    ("before_after", "what needs to be finished before the end cap goes on iau6",
     {"all": ["Install shaft seal", "Grease bearings", "Mount crusher blades"], "none": ["Spin test"]}),
    ("before_after", "does the drive coupling have to be pressed before the end cap gets fitted on iau6", {"yes": True}),
    ("before_after", "on iau3 can the ice breaker plate go in before the shaft seal's pressed",
     {"yes": True}),
    ("before_after", "gkc9 what's the step right after you drive the locking pins",
     {"all": ["Place magnet segment"], "none": ["Insert spring insert", "Load corner clip body"]}),
    ("before_after", "on the ice bucket auger like everything that has to be done before the gear teeth get greased",
     {"all": ["Place auger housing", "Press shaft seal", "Insert auger rod", "Mount drive gear"],
      "none": ["Fit ice breaker plate", "Close housing", "Rotation check"]}),
    # times
    ("times", "how long does one gkc4 take altogether", {"pattern": r"\b300\b|\b5(\.0)? ?min|\bfive minutes\b"}),
    ("times", "uh step six on gkc4 how long is that one", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "whats the total time for the corner gasket clip", {"pattern": r"\b280\b|\b4 ?min(ute)?s?,? (and )?40"}),
    ("times", "gkc9 step three how many seconds", {"pattern": r"\b50\b"}),
    ("times", "what's the total build time on iau6 in seconds", {"pattern": r"\b425\b"}),
    ("times", "how long does the spin test run on the ice maker auger", {"pattern": r"\b120\b|\b2 ?min|\btwo minutes\b"}),
    ("times", "um how much time do we give greasing the bearings on iau6", {"pattern": r"\b25\b"}),
    # counts
    ("counts", "how many steps are there on gkc4", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "the ice bucket auger how many operations is that", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "how many tools does gkc9 use", {"pattern": r"\b(6|six)\b"}),
    ("counts", "um how many different part numbers are on the corner clip gkc9", {"pattern": r"\b(4|four)\b"}),
    ("counts", "how many crusher blades go on one iau6", {"pattern": r"\b(3|three)\b"}),
    ("counts", "iau3 how many different tools do i need like not counting repeats", {"pattern": r"\b(6|six)\b"}),
    # products_using
    ("products_using", "which products use the clip press",
     {"pattern": both(GKC4, GKC9), "none": ["IAU3", "IAU6"]}),
    ("products_using", "um where do we use the go no go gauge which products",
     {"pattern": both(GKC4, GKC9), "none": ["IAU3", "IAU6"]}),
    ("products_using", "what products need the arbor press",
     {"pattern": both(IAU3, IAU6), "none": ["GKC4", "GKC9"]}),
    ("products_using", "which products is part p15821 in",
     {"pattern": both(GKC4, GKC9), "none": ["IAU3", "IAU6"]}),
    ("products_using", "the shaft seal p15831 what products does that go on",
     {"pattern": both(IAU3, IAU6), "none": ["GKC4", "GKC9"]}),
    ("products_using", "uh which products actually use the label printer",
     {"pattern": both(GKC4), "none": ["GKC9", "IAU3", "IAU6"]}),
    # loose_step
    ("loose_step", "what tool is it for the bit where you fold the little tabs over the springs on gkc4",
     {"all": ["tab bending pliers"]}),
    ("loose_step", "on gkc9 the part where the plastic lip gets melted over the magnet what do i use for that",
     {"all": ["heat staking tool"]}),
    ("loose_step", "iau6 which op is it where the blades get screwed onto the tip",
     {"pattern": r"mount crusher blades|\bop(eration)? ?60\b"}),
    ("loose_step", "iau3 when the lid gets snapped shut what part goes in there", {"ids": ["p15839"]}),
    ("loose_step", "um the step where you turn the gear and check it's not too stiff on iau3 what tool",
     {"all": ["torque gauge"]}),
    ("loose_step", "on iau6 what do i use to slide the seal over the coupling", {"all": ["seal installer"]}),
    # part_ref
    ("part_ref", "what's p15826 for", {"all": ["locking pin"]}),
    ("part_ref", "how many of p15833 go in one iau6", {"pattern": r"\b(4|four)\b"}),
    ("part_ref", "p15830 what is that part", {"all": ["bearing"]}),
    ("part_ref", "which step uses p15837", {"all": ["Fit ice breaker plate"]}),
    ("part_ref", "um how many p15821 does a gkc4 take", {"pattern": r"\b(2|two)\b"}),
    # refuse
    ("refuse", "how long does the whole ice bucket auger take to build", {"refuse": True}),
    ("refuse", "on iau3 how many seconds is the rotation check", {"refuse": True}),
    ("refuse", "what torque do the m4 screws get on the crusher blades", {"refuse": True}),
    ("refuse", "um what do the crusher blades cost each", {"refuse": True}),
    ("refuse", "who supplies the foam pads for gkc4", {"refuse": True}),
    ("refuse", "what temperature should the heat staking tool be set to on gkc9", {"refuse": True}),
    ("refuse", "whats the max runout we allow on the iau6 spin test", {"refuse": True}),
    ("refuse", "how many gasket clips are we supposed to make per shift", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
