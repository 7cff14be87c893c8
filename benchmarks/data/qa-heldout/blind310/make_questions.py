"""Write questions.jsonl of the blind310 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prod(yes, no):
    """Whole-word pattern for every product in `yes`; `none` for the others."""
    pat = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in yes)
    return {"pattern": pat, "none": list(no)}


Q = [
    # first_last (6)
    ("first_last", "What's the very first thing you do when building an HBC2 caster?", {"all": ["Mount caster horn"]}),
    ("first_last", "Once the HBC2 is put together, what's the last job before it leaves the bench?", {"all": ["Swivel and brake test"]}),
    ("first_last", "Where does the twin-wheel caster TWC8 start?", {"all": ["Place caster stem"]}),
    ("first_last", "how does SRL7 finish up, what's the final step", {"all": ["Latch function test"]}),
    ("first_last", "First op on the SRQ5 quick-release latch?", {"all": ["Clamp rail bracket"]}),
    ("first_last", "And on TWC8, which operation closes it out?", {"all": ["Roll test"]}),
    # product_tools (5)
    ("product_tools", "What tools do I need to have at hand for the HBC2 caster?",
     {"all": ["caster fixture", "bearing press", "arbor press", "torque wrench", "torque driver", "caster test rig"]}),
    ("product_tools", "List every tool used on the twin-wheel caster.",
     {"all": ["caster fixture", "bearing press", "rubber mallet", "torque wrench", "snap fixture", "caster test rig"]}),
    ("product_tools", "Which tools does a new starter need to know for the SRL7 side-rail latch?",
     {"all": ["latch fixture", "bolt pusher", "spring hook", "arbor press", "torque driver", "force gauge"]}),
    ("product_tools", "tools for SRQ5?",
     {"all": ["latch fixture", "arbor press", "spring hook", "torque driver", "grease gun", "force gauge"]}),
    ("product_tools", "On HBC2, which presses get used?", {"all": ["bearing press", "arbor press"]}),
    # product_parts (4)
    ("product_parts", "Give me all the part numbers that go into an HBC2.",
     {"ids": ["p10520", "p10521", "p10522", "p10523", "p10524", "p10525", "p10526", "p10527", "p10528"]}),
    ("product_parts", "What parts does the twin-wheel caster TWC8 take?",
     {"ids": ["p10529", "p10521", "p10530", "p10525", "p10526", "p10531"]}),
    ("product_parts", "Which components make up the SRL7 latch?",
     {"ids": ["p10532", "p10533", "p10534", "p10535", "p10536", "p10537", "p10528"]}),
    ("product_parts", "parts list for SRQ5 please",
     {"ids": ["p10538", "p10535", "p10534", "p10539", "p10528"]}),
    # before_after (7)
    ("before_after", "On HBC2, what has to be done right before the brake pedal can go on?",
     {"all": ["kingpin", "Mount wheel"], "none": ["Swivel and brake test"]}),
    ("before_after", "After the wheel bearings are pressed into the hub on HBC2, what's the next job?",
     {"all": ["Mount wheel"], "none": ["kingpin"]}),
    ("before_after", "Before I can put the kingpin into an HBC2, what all has to be finished first?",
     {"all": ["Mount caster horn", "swivel bearing"], "none": ["wheel bearings", "Mount wheel", "brake pedal"]}),
    ("before_after", "Which steps feed straight into fitting the release lever on SRL7?",
     {"all": ["return spring", "pivot pin"], "none": ["cover cap", "function test"]}),
    ("before_after", "On the SRL7, once the latch bolt is slid in, what do I do next?",
     {"all": ["Fit return spring"], "none": ["Press pivot pin", "cover cap"]}),
    ("before_after", "What needs to be in place before the release knob goes on the SRQ5?",
     {"all": ["pivot pin", "return springs"], "none": ["Grease latch", "Force test"]}),
    ("before_after", "TWC8: after the axle bolt is tightened, what comes right after?",
     {"all": ["Clip thread guards"], "none": ["Roll test"]}),
    # times (7)
    ("times", "How long is step 5 on the HBC2?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "What's the total build time for one HBC2 caster?", {"pattern": r"\b425\b"}),
    ("times", "How much time do we give pushing the kingpin in on HBC2?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "Add up all the TWC8 steps - how long is that?", {"pattern": r"\b200\b"}),
    ("times", "twc8 step 3, how many seconds?", {"pattern": r"\b40\b"}),
    ("times", "How long does the pull test at the end of SRQ5 take?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "What does one SRQ5 latch take in total, start to finish?", {"pattern": r"\b330\b"}),
    # counts (6)
    ("counts", "How many steps are in the HBC2 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations does SRQ5 have?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different part numbers are on the SRL7?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does the TWC8 line use?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many screws go in with the release knob on SRQ5?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "Count the distinct tools on SRL7 for me.", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using (6)
    ("products_using", "Which products use the bearing press?", prod(["HBC2", "TWC8"], ["SRL7", "SRQ5"])),
    ("products_using", "Where else is the torque driver needed, which products?", prod(["HBC2", "SRL7", "SRQ5"], ["TWC8"])),
    ("products_using", "What gets tested on the caster test rig?", prod(["HBC2", "TWC8"], ["SRL7", "SRQ5"])),
    ("products_using", "Which builds call for p10528?", prod(["HBC2", "SRL7", "SRQ5"], ["TWC8"])),
    ("products_using", "Is p10534 used in more than one product? Which ones?", prod(["SRL7", "SRQ5"], ["HBC2", "TWC8"])),
    ("products_using", "Which products get clamped in the latch fixture?", prod(["SRL7", "SRQ5"], ["HBC2", "TWC8"])),
    # loose_step (6)
    ("loose_step", "On HBC2, the bit where the two bearings get pushed into the wheel hub, what tool is that?",
     {"all": ["bearing press"], "none": ["arbor press"]}),
    ("loose_step", "TWC8, when you knock the wheel halves on, what do you hit them with?", {"all": ["rubber mallet"]}),
    ("loose_step", "Which SRL7 step is the one where the spring gets hooked between the bolt and the post?",
     {"all": ["return spring"], "pattern": r"\b3\b"}),
    ("loose_step", "For the dab of grease on the SRQ5 tongue, what tool do we use?", {"all": ["grease gun"]}),
    ("loose_step", "SRL7: when the cap gets snapped over the housing, what tool holds it?",
     {"all": ["latch fixture"], "none": ["snap fixture"]}),
    ("loose_step", "On the twin-wheel caster, the guards that clip over the wheel sides - what part and how many?",
     {"ids": ["p10531"], "pattern": r"\b2\b|\btwo\b"}),
    # part_ref (5)
    ("part_ref", "What is p10523 for?", {"all": ["wheel bearing"]}),
    ("part_ref", "How many of p10534 go into one SRQ5?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "what's part p10539", {"all": ["release knob"]}),
    ("part_ref", "In which TWC8 step does p10530 get fitted?", {"all": ["Fit twin wheels"]}),
    ("part_ref", "Where does p10537 go?", {"all": ["cover cap"]}),
    # refuse (8)
    ("refuse", "How long does it take to build one SRL7 latch in total?", {"refuse": True}),
    ("refuse", "What torque should the axle bolt on the HBC2 be tightened to?", {"refuse": True}),
    ("refuse", "What's the pass limit for the release force on the SRQ5 force test?", {"refuse": True}),
    ("refuse", "Which grease type do we put on the SRQ5 latch tongue?", {"refuse": True}),
    ("refuse", "What does the polyurethane wheel on HBC2 cost?", {"refuse": True}),
    ("refuse", "How long should the SRL7 function test take?", {"refuse": True}),
    ("refuse", "Who supplies the wheel halves for the twin-wheel caster?", {"refuse": True}),
    ("refuse", "What load rating is the HBC2 caster certified for?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
