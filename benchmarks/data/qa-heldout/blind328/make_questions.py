"""Write questions.jsonl of the blind328 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
Products: SBC4 (stepless burr carrier, Markdown), EBC6 (espresso burr carrier, xlsx, op codes 10-80),
HBL7 (hopper bayonet lock, docx, no times, document order), HSL9 (hopper slide lock, numbered .txt).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def allp(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


SBC4_TOOLS = ["assembly fixture", "arbor press", "grease dispenser", "ring spanner", "centring mandrel",
              "torque driver", "snap fixture", "dial gauge"]
EBC6_TOOLS = ["carrier nest", "arbor press", "gear mounting tool", "burr alignment jig", "torque driver",
              "hex key", "feeler gauge", "test motor stand"]
HBL7_TOOLS = ["assembly fixture", "pin press", "grease dispenser", "spring hook", "snap fixture", "test hopper"]
HSL9_TOOLS = ["frame fixture", "gate guide", "spring hook", "lube brush", "torque driver", "force gauge"]

Q = [
    # first_last
    ("first_last", "What's the very first thing you do when building an SBC4 burr carrier?",
     {"all": ["Clamp carrier housing"]}),
    ("first_last", "On the espresso burr carrier, which job is the last one before it leaves the bench?",
     {"all": ["Spin test"]}),
    ("first_last", "EBC6 - where do I start?", {"all": ["Load carrier plate"]}),
    ("first_last", "When we finish off a hopper bayonet lock, what's the final operation?",
     {"all": ["Twist test"]}),
    ("first_last", "what does the new guy do first on the HSL9 slide lock", {"all": ["Clamp lock frame"]}),
    ("first_last", "Which operation wraps up HSL9?", {"all": ["Slide force test"]}),
    # product_tools
    ("product_tools", "Can you list every tool needed to put together the stepless burr carrier SBC4?",
     {"all": SBC4_TOOLS}),
    ("product_tools", "I'm setting up the station for EBC6. Which tools should be laid out?",
     {"all": EBC6_TOOLS}),
    ("product_tools", "What tooling does the hopper bayonet lock use?", {"all": HBL7_TOOLS}),
    ("product_tools", "Tools for the HSL9 hopper slide lock, all of them please.", {"all": HSL9_TOOLS}),
    ("product_tools", "On HBL7, which tool gets picked up in more than one step?", {"all": ["pin press"]}),
    # product_parts
    ("product_parts", "Which part numbers go into the SBC4?",
     {"ids": ["p10820", "p10821", "p10822", "p10823", "p10824", "p10825", "p10826"]}),
    ("product_parts", "Give me the bill of materials for the espresso burr carrier, part numbers only.",
     {"ids": ["p10825", "p10827", "p10828", "p10829", "p10830", "p10831"]}),
    ("product_parts", "What parts do I need to kit for one hopper bayonet lock?",
     {"ids": ["p10832", "p10833", "p10834", "p10835", "p10836"]}),
    ("product_parts", "Which components end up in an HSL9?",
     {"ids": ["p10834", "p10825", "p10837", "p10838", "p10839"]}),
    # before_after
    ("before_after", "On SBC4, which steps lead straight into mounting the cone burr?",
     {"all": ["Screw in adjustment ring", "Insert burr holder"],
      "none": ["Fit indicator dial", "Check burr wobble"]}),
    ("before_after", "Once the adjustment thread on the SBC4 has been greased, what comes right after?",
     {"all": ["Screw in adjustment ring"],
      "none": ["Press thrust bearing", "Insert burr holder", "Fit indicator dial", "Check burr wobble"]}),
    ("before_after", "Before the micrometer knob can go on an EBC6, what all has to be done? I mean everything "
     "upstream, not only the last step.",
     {"all": ["Load carrier plate", "Press needle bearing", "Fit worm gear", "Insert lower burr", "Fasten lower burr"],
      "none": ["Set zero point", "Spin test"]}),
    ("before_after", "The lower burr screws on the espresso carrier are tight. What's the next operation?",
     {"all": ["Attach micrometer knob"], "none": ["Set zero point", "Spin test"]}),
    ("before_after", "On EBC6, which operations can only happen after the needle bearing is pressed in, "
     "directly or further down the line?",
     {"all": ["Fit worm gear", "Attach micrometer knob", "Set zero point", "Spin test"],
      "none": ["Insert lower burr", "Fasten lower burr", "Load carrier plate"]}),
    ("before_after", "For the slide lock, list everything that has to be finished before the end cap is screwed "
     "on, not just the step right before it.",
     {"all": ["Clamp lock frame", "Insert slide gate", "Fit detent spring", "Lubricate gate rails"],
      "none": ["Slide force test"]}),
    ("before_after", "On the bayonet lock, what do you do just after the detent spring is hooked in?",
     {"all": ["Snap release button"], "none": ["Press safety magnet", "Twist test"]}),
    # times
    ("times", "How long is step 4 on SBC4?", {"pattern": r"\b90\b|1[.,]5\s*min"}),
    ("times", "What's the total assembly time for one stepless burr carrier?",
     {"pattern": r"\b430\b|7\s*min\w*,?\s*(and\s*)?10\s*s"}),
    ("times", "Add up all the operation times on the espresso burr carrier for me.",
     {"pattern": r"\b295\b|4\s*min\w*,?\s*(and\s*)?55\s*s"}),
    ("times", "How many seconds are allowed for op 70 on EBC6?", {"pattern": r"\b15\b"}),
    ("times", "On EBC6, how long does laying in the flat burr and lining it up on the jig take?",
     {"pattern": r"\b45\b"}),
    ("times", "How much time do we get for hooking the spring onto the frame post on the HSL9?",
     {"pattern": r"\b30\b|0[.,]5\s*min|half a minute"}),
    ("times", "What does a whole HSL9 take, start to finish, in work content?",
     {"pattern": r"\b265\b|4\s*min\w*,?\s*(and\s*)?25\s*s"}),
    # counts
    ("counts", "How many steps are there in the SBC4 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many operations does the hopper bayonet lock have?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does HBL7 need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different part numbers are on the EBC6?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Counting every screw separately, how many pieces go into one HSL9?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many separate tools does the espresso burr carrier call for?",
     {"pattern": r"\b8\b|\beight\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?",
     {"pattern": allp("sbc4", "ebc6", "hsl9"), "none": ["HBL7"]}),
    ("products_using", "Which products does the arbor press get used for?",
     {"pattern": allp("sbc4", "ebc6"), "none": ["HBL7", "HSL9"]}),
    ("products_using", "Which of our assemblies need a spring hook?",
     {"pattern": allp("hbl7", "hsl9"), "none": ["SBC4", "EBC6"]}),
    ("products_using", "Which products take part p10825?",
     {"pattern": allp("sbc4", "ebc6", "hsl9"), "none": ["HBL7"]}),
    ("products_using", "The detent spring - which products is it fitted in?",
     {"pattern": allp("hbl7", "hsl9"), "none": ["SBC4", "EBC6"]}),
    ("products_using", "What products is the grease dispenser used on?",
     {"pattern": allp("sbc4", "hbl7"), "none": ["EBC6", "HSL9"]}),
    # loose_step
    ("loose_step", "On SBC4, what's the step called where the dial showing the grind setting gets clipped on?",
     {"all": ["Fit indicator dial"]}),
    ("loose_step", "Which EBC6 operation is the one where you zero the scale with the burrs just touching?",
     {"all": ["Set zero point"]}),
    ("loose_step", "On the bayonet lock, which step puts in the magnet for the hopper switch?",
     {"all": ["Press safety magnet"]}),
    ("loose_step", "In HSL9, what's the name of the step where the gate is pushed through its stroke against a gauge?",
     {"all": ["Slide force test"]}),
    ("loose_step", "What tool do I use on SBC4 for the bit where the ring gets screwed down onto the greased thread?",
     {"all": ["ring spanner"]}),
    ("loose_step", "HSL9: when the dry lube goes on the rails, what do I put it on with?",
     {"all": ["lube brush"]}),
    # part_ref
    ("part_ref", "What is p10830 for?", {"all": ["flat burr"], "pattern": r"\bebc6\b"}),
    ("part_ref", "How many of p10833 go into one HBL7?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "How many p10825 screws does the HSL9 take?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "What's part p10839?", {"all": ["end cap"]}),
    ("part_ref", "In which step does p10821 get fitted?", {"all": ["Press thrust bearing"]}),
    # refuse
    ("refuse", "What torque do the cone burr screws on SBC4 get tightened to?", {"refuse": True}),
    ("refuse", "How long does the twist test on the bayonet lock take?", {"refuse": True}),
    ("refuse", "Who supplies the flat burr for the espresso carrier?", {"refuse": True}),
    ("refuse", "Which brand of grease goes on the SBC4 adjustment thread?", {"refuse": True}),
    ("refuse", "What's the maximum peak force allowed in the HSL9 slide test?", {"refuse": True}),
    ("refuse", "How much burr run-out is acceptable on the stepless carrier?", {"refuse": True}),
    ("refuse", "How many EBC6 carriers do we build per shift?", {"refuse": True}),
    ("refuse", "What material is the HBL7 lock collar made of?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
