"""Write questions.jsonl of the blind426 held-out set (run from this folder).

Facts come from the documents in docs/ as `kb show <ID> --json` reads them (times in seconds):
IPS2 (Markdown, 8 steps, 405 s, branch after 1 into 2 / 5, join at 7), NZT6 (xlsx, ops 10-90, 9 steps,
245 s, branch after op 10 into 20 / 40, join at op 60), ASH8 (numbered text, 8 steps, no times, document order).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)^" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


IPS2_TOOLS = ["head fixture", "arbor press", "nipple guide", "washer cone", "spring hook", "torque driver",
              "spray test stand"]
NZT6_TOOLS = ["turret nest", "spring hook", "disc locator", "O-ring cone", "arbor press", "dial fixture",
              "torque driver", "air gun", "leak tester"]
ASH8_TOOLS = ["body fixture", "screen pusher", "O-ring cone", "riser guide", "arbor press", "torque driver",
              "arc key", "spray test stand"]
IPS2_PARTS = ["p12440", "p12441", "p12442", "p12443", "p12444", "p12445", "p12446"]
NZT6_PARTS = ["p12447", "p12448", "p12449", "p12450", "p12451", "p12452", "p12453", "p12459"]
ASH8_PARTS = ["p12454", "p12455", "p12459", "p12456", "p12457", "p12458", "p12453"]

Q = [
    # first_last
    ("first_last", "What's the first thing you do when building an IPS2?", {"all": ["Clamp bearing housing"]}),
    ("first_last", "Which operation closes out the IPS2 impulse sprinkler?", {"all": ["Spray test"]}),
    ("first_last", "Where does the NZT6 turret routing start?", {"all": ["Load turret base"]}),
    ("first_last", "what is the final step on nozzle turret NZT6", {"all": ["Leak test"]}),
    ("first_last", "How does assembly of the ASH8 begin?", {"all": ["Load spray body"]}),
    ("first_last", "Last operation for the adjustable arc spray head?", {"all": ["Spray test"]}),
    # product_tools
    ("product_tools", "Which tools do I need to build IPS2?", {"all": IPS2_TOOLS}),
    ("product_tools", "List every tool used on the NZT6 line.", {"all": NZT6_TOOLS}),
    ("product_tools", "What tooling does the ASH8 spray head call for?", {"all": ASH8_TOOLS}),
    ("product_tools", "I'm setting up a bench for the impulse sprinkler head - what tools should be on it?",
     {"all": IPS2_TOOLS}),
    ("product_tools", "Is a leak tester needed anywhere on the adjustable arc spray head?", {"yes": False}),
    # product_parts
    ("product_parts", "What parts go into IPS2?", {"ids": IPS2_PARTS}),
    ("product_parts", "Give me the parts list for NZT6 with part numbers.", {"ids": NZT6_PARTS}),
    ("product_parts", "Which components are needed to build an ASH8?", {"ids": ASH8_PARTS}),
    ("product_parts", "what's the bill of materials for the multi-pattern nozzle turret", {"ids": NZT6_PARTS}),
    # before_after
    ("before_after", "Once the bearing sleeve is pressed in on IPS2, what's the next operation?",
     {"all": ["Insert swivel nipple"], "none": ["Spray test", "Tighten bearing nut"]}),
    ("before_after", "Which operations feed directly into Tighten bearing nut on IPS2?",
     {"all": ["Fit friction washers", "Screw in range nozzle"], "none": ["Spray test"]}),
    ("before_after", "On IPS2, does the drive arm have to be mounted before the swivel nipple goes in?",
     {"yes": False}),
    ("before_after", "What has to be done before the selector dial is snapped on the NZT6?",
     {"all": ["Insert pattern disc", "Press inlet stem"], "none": ["Leak test", "Drive retaining screw",
                                                                   "Blow out ports"]}),
    ("before_after", "After the inlet O-ring is fitted on NZT6, which step follows?",
     {"all": ["Press inlet stem"], "none": ["Fit detent spring", "Leak test", "Insert riser"]}),
    ("before_after", "On ASH8, what happens right before the arc nozzle is mounted?",
     {"all": ["Press wiper seal"], "none": ["Spray test", "Adjust spray arc"]}),
    ("before_after", "Which steps come after Fit detent spring on NZT6, all the way to the end?",
     {"all": ["Insert pattern disc", "Snap selector dial", "Drive retaining screw", "Blow out ports", "Leak test"],
      "none": ["Load turret base", "Fit inlet O-ring", "Press inlet stem"]}),
    # times (seconds as stored; a minute form where natural)
    ("times", "How long does step 5 of IPS2 take?", {"pattern": r"\b90\b|\b1[.,]5\s*min"}),
    ("times", "What's the total assembly time for one IPS2?", {"pattern": r"\b405\b|\b6[.,]75\s*min|\b6\s*min\w*\s*(and\s*)?45\b"}),
    ("times", "How much time is allowed for the spray test on the impulse sprinkler head?",
     {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "How long does op 50 take on the NZT6?", {"pattern": r"\b35\b"}),
    ("times", "how many seconds for the NZT6 leak test", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "If I add up all the NZT6 operation times, what do I get?", {"pattern": r"\b245\b"}),
    ("times", "How long does it take to press the sleeve into the bearing housing on IPS2?",
     {"pattern": r"\b35\b"}),
    # counts
    ("counts", "How many steps are in the IPS2 routing?", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "How many different tools does IPS2 need?", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "How many different parts does the ASH8 take?", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "How many operations make up the NZT6 turret process?", {"pattern": r"\b(9|nine)\b"}),
    ("counts", "How many part numbers are on the NZT6 sheet?", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "How many IPS2 steps use the torque driver?", {"pattern": r"\b(2|two)\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?", {"pattern": products("IPS2", "NZT6", "ASH8")}),
    ("products_using", "Where is the spring hook used?", {"pattern": products("IPS2", "NZT6"), "none": ["ASH8"]}),
    ("products_using", "Which products get tested on the spray test stand?",
     {"pattern": products("IPS2", "ASH8"), "none": ["NZT6"]}),
    ("products_using", "Which product needs the leak tester?", {"pattern": products("NZT6"), "none": ["IPS2", "ASH8"]}),
    ("products_using", "Which assemblies use part p12459?", {"pattern": products("NZT6", "ASH8"), "none": ["IPS2"]}),
    ("products_using", "What products is the retaining screw p12453 fitted to?",
     {"pattern": products("NZT6", "ASH8"), "none": ["IPS2"]}),
    # loose_step
    ("loose_step", "On the ASH8, which step is the one where the seal gets pressed into the cap?",
     {"all": ["Press wiper seal"]}),
    ("loose_step", "Which IPS2 step is where the arm spring gets hooked in?", {"all": ["Mount drive arm"]}),
    ("loose_step", "In NZT6, what step drops the little ball in?", {"all": ["Fit detent spring"]}),
    ("loose_step", "Which tool is used where the dial clicks into place on NZT6?", {"all": ["dial fixture"]}),
    ("loose_step", "What do we use to set how wide the ASH8 sprays?", {"all": ["arc key"]}),
    ("loose_step", "Which part goes in when the nozzle gets screwed into the barrel on IPS2?", {"ids": ["p12445"]}),
    # part_ref
    ("part_ref", "What is p12443 used for?", {"all": ["friction washer"]}),
    ("part_ref", "How many of p12443 go into one IPS2?", {"pattern": r"\b(2|two)\b"}),
    ("part_ref", "Which step fits p12451?", {"all": ["Press inlet stem"]}),
    ("part_ref", "What is part p12454?", {"all": ["spray body"]}),
    ("part_ref", "Where does p12458 go in?", {"all": ["Mount arc nozzle"]}),
    # refuse: the documents do not say
    ("refuse", "How long does it take to assemble one ASH8?", {"refuse": True}),
    ("refuse", "What torque is the bearing nut on IPS2 tightened to?", {"refuse": True}),
    ("refuse", "What pressure is the ASH8 spray test run at?", {"refuse": True}),
    ("refuse", "Who supplies the friction washers?", {"refuse": True}),
    ("refuse", "What does the GDR3 gear-drive rotor assembly start with?", {"refuse": True}),
    ("refuse", "Which adhesive is used to seal the NZT6 inlet stem?", {"refuse": True}),
    ("refuse", "How many IPS2 heads are built per shift?", {"refuse": True}),
    ("refuse", "What colour is the NZT6 selector dial?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(c for c, _, _ in Q)))
