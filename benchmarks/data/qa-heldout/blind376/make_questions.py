"""Write questions.jsonl of the blind376 held-out set (run from this folder): python make_questions.py

Facts checked against `kb show <ID> --json` after `kb ingest docs/` in a private store.
SHD6 sheet winch drum (Markdown): 7 steps, 405 s, 1->2->3->6, 1->4->5->6, 6->7.
PSQ4 pawl spring cassette (xlsx, ops 10-70): 7 steps, 230 s, 10->20, 10->30, 20+30->40->50->60->70.
HWD2 halyard winch drum (docx): 8 steps, no times, document order.
PCR5 pawl spring carrier (numbered text): 7 steps, 280 s, 1->2->3->4->6, 1->5->6, 6->7.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def w(pid: str) -> str:
    return rf"\b{pid}\b"


def both(*pids: str) -> str:
    """Every product named, as whole words, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in pids)


SHD6_TOOLS = ["assembly spindle", "bearing press", "grease brush", "pawl tweezers", "spring hook",
              "torque driver", "click-test stand"]
PSQ4_TOOLS = ["cassette nest", "spring hook", "pin press", "pawl tweezers", "grease brush", "snap fixture",
              "spring force gauge"]
HWD2_TOOLS = ["drum fixture", "bearing press", "grease brush", "pawl tweezers", "torque driver", "hex key",
              "cap spanner", "click-test stand"]
PCR5_TOOLS = ["carrier nest", "pin press", "pawl tweezers", "spring hook", "washer pusher", "circlip pliers",
              "spring force gauge"]

Q = [
    # first_last
    ("first_last", "Starting an SHD6 sheet winch drum from a bare barrel — what's the very first thing I do?",
     {"all": ["Mount drum barrel"]}),
    ("first_last", "On the PSQ4 pawl spring cassette, which operation closes out the routing?",
     {"all": ["Check spring preload"]}),
    ("first_last", "Got an HWD2 halyard drum to build. Which step do I begin with?",
     {"all": ["Clamp drum shell"]}),
    ("first_last", "What's the last job on the HWD2 before it leaves the station?",
     {"all": ["Rotation check"]}),
    ("first_last", "PCR5 pawl spring carrier, first op?",
     {"all": ["Load carrier plate"]}),
    ("first_last", "Once the SHD6 drum is all together, what's the final operation on it?",
     {"all": ["Spin test"]}),
    # product_tools
    ("product_tools", "I'm laying out the bench for the SHD6 sheet winch drum. Which tools will I need, all of them?",
     {"all": SHD6_TOOLS}),
    ("product_tools", "Tool list for the pawl spring carrier PCR5, please.",
     {"all": PCR5_TOOLS}),
    ("product_tools", "What tooling does the HWD2 halyard drum call for from start to finish?",
     {"all": HWD2_TOOLS}),
    ("product_tools", "Setting up to build PSQ4 cassettes tomorrow - what tools have to be on the bench?",
     {"all": PSQ4_TOOLS}),
    ("product_tools", "Our pin press is out for repair. Do I need it to build an SHD6 drum?",
     {"yes": False}),
    # product_parts
    ("product_parts", "Kitting the SHD6 sheet winch drum: which part numbers do I have to pull from stores?",
     {"ids": ["p11620", "p11621", "p11622", "p11623", "p11624", "p11625", "p11626"]}),
    ("product_parts", "What parts go into one PSQ4 pawl spring cassette?",
     {"ids": ["p11627", "p11624", "p11628", "p11623", "p11622", "p11629"]}),
    ("product_parts", "Give me every part in the HWD2 halyard winch drum build.",
     {"ids": ["p11630", "p11631", "p11622", "p11623", "p11624", "p11632", "p11626", "p11633", "p11634"]}),
    ("product_parts", "Bill of materials for the PCR5 carrier?",
     {"ids": ["p11635", "p11628", "p11636", "p11637", "p11638", "p11639"]}),
    # before_after
    ("before_after", "On the SHD6, what does installing the ratchet ring wait on directly?",
     {"all": ["Grease bearings", "Fit pawl springs"], "none": ["Spin test"]}),
    ("before_after", "SHD6 question: the bearing press is busy. Can I go ahead and fit the pawl springs before the "
     "roller bearings are pressed in?",
     {"yes": True}),
    ("before_after", "PSQ4 cassette, the pawls are placed (op 40). What comes right after that?",
     {"all": ["Apply grease"], "none": ["Snap cover plate", "Check spring preload"]}),
    ("before_after", "Before I can set the pawls onto the pivot pins in a PSQ4 cassette, what all has to be done?",
     {"all": ["Load cassette frame", "Insert pawl springs", "Press pivot pins"],
      "none": ["Apply grease", "Snap cover plate", "Check spring preload"]}),
    ("before_after", "Which operations on the PCR5 carrier must be finished before the circlip can go in?",
     {"all": ["Load carrier plate", "Press pivot pins", "Hang pawls", "Set leaf springs", "Fit thrust washer"],
      "none": ["Check spring preload"]}),
    ("before_after", "On a PCR5, does the thrust washer have to wait until the pawls are hung?",
     {"yes": False}),
    ("before_after", "HWD2: I've just mounted the gear ring. What's my next step?",
     {"all": ["Fit rope stripper"], "none": ["Screw on top cap", "Rotation check"]}),
    # times
    ("times", "How long should pressing the roller bearings take on the SHD6?",
     {"pattern": r"\b45\b"}),
    ("times", "Step 6 on the SHD6, the ratchet ring with its screws - how much time is allowed for that?",
     {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "If I add up every step of one SHD6 drum, what's the total assembly time?",
     {"pattern": r"\b405\b|6\.75 min|6 min(utes)? 45"}),
    ("times", "What's the total work content of a PSQ4 cassette, all ops together?",
     {"pattern": r"\b230\b|3 min(utes)? 50"}),
    ("times", "PSQ4 routing, how long is op 20?",
     {"pattern": r"\b50\b"}),
    ("times", "How long does it take to set the leaf springs on the PCR5?",
     {"pattern": r"\b60\b|\b1 min(ute)?\b"}),
    ("times", "What do all the PCR5 carrier steps add up to, time-wise?",
     {"pattern": r"\b280\b|4 min(utes)? 40"}),
    # counts
    ("counts", "How many steps are in the HWD2 instruction?",
     {"pattern": r"\b(8|eight)\b"}),
    ("counts", "How many operations make up the PSQ4 routing sheet?",
     {"pattern": r"\b(7|seven)\b"}),
    ("counts", "How many different part numbers are in the SHD6 kit?",
     {"pattern": r"\b(7|seven)\b"}),
    ("counts", "Counting distinct tools, how many does the HWD2 need?",
     {"pattern": r"\b(8|eight)\b"}),
    ("counts", "How many pawl springs go into one PSQ4 cassette?",
     {"pattern": r"\b(4|four)\b"}),
    ("counts", "How many countersunk screws hold the ratchet ring on an SHD6?",
     {"pattern": r"\b(4|four)\b"}),
    # products_using
    ("products_using", "Which of our products need the pin press?",
     {"pattern": both("PSQ4", "PCR5"), "none": ["SHD6", "HWD2"]}),
    ("products_using", "The bearing press is down for calibration. Which builds does that hold up?",
     {"pattern": both("SHD6", "HWD2"), "none": ["PSQ4", "PCR5"]}),
    ("products_using", "What products is the spring force gauge used on?",
     {"pattern": both("PSQ4", "PCR5"), "none": ["SHD6", "HWD2"]}),
    ("products_using", "We're short on p11626 screws. Which products take them?",
     {"pattern": both("SHD6", "HWD2"), "none": ["PSQ4", "PCR5"]}),
    ("products_using", "Winch grease p11622 - which assemblies use it?",
     {"pattern": both("SHD6", "PSQ4", "HWD2"), "none": ["PCR5"]}),
    ("products_using", "Which products go on the click-test stand at some point?",
     {"pattern": both("SHD6", "HWD2"), "none": ["PSQ4", "PCR5"]}),
    # loose_step
    ("loose_step", "On the SHD6, which step is the bit where the little springs get hooked in behind the pawls?",
     {"all": ["Fit pawl springs"]}),
    ("loose_step", "PCR5: the step where a washer gets slid onto the hub from underneath - what's it called and "
     "what tool does it use?",
     {"all": ["Fit thrust washer", "washer pusher"]}),
    ("loose_step", "On the PSQ4, which op is the one where the lid gets clicked on?",
     {"all": ["Snap cover plate"]}),
    ("loose_step", "HWD2 - at which step do I bolt on the stripper arm?",
     {"all": ["Fit rope stripper"]}),
    ("loose_step", "On the SHD6 there's the part where you turn the drum by hand and listen for the clicking. "
     "How long is that supposed to take?",
     {"pattern": r"\b120\b|\b2 min"}),
    ("loose_step", "In the PCR5 carrier, what's the step called where the pins for the pawls get pushed into "
     "the plate?",
     {"all": ["Press pivot pins"]}),
    # part_ref
    ("part_ref", "Found a bag labelled p11631 on the bench. What is it for?",
     {"all": ["needle bearing"], "pattern": w("HWD2")}),
    ("part_ref", "How many of p11636 does one PCR5 need?",
     {"pattern": r"\b(3|three)\b"}),
    ("part_ref", "What's part p11625 and where does it go?",
     {"all": ["ratchet ring"], "pattern": w("SHD6")}),
    ("part_ref", "Which step uses p11639?",
     {"all": ["Fit circlip"]}),
    ("part_ref", "p11629 - what is it, and which product is it for?",
     {"all": ["cover plate"], "pattern": w("PSQ4")}),
    # refuse
    ("refuse", "How long does fitting the rope stripper on the HWD2 take?", {"refuse": True}),
    ("refuse", "What's the total assembly time of an HWD2 halyard drum?", {"refuse": True}),
    ("refuse", "What torque do the countersunk screws on the SHD6 ratchet ring get tightened to?", {"refuse": True}),
    ("refuse", "When checking spring preload on a PSQ4, what force reading counts as a pass?", {"refuse": True}),
    ("refuse", "What size circlip does the PCR5 take, shaft diameter?", {"refuse": True}),
    ("refuse", "Which brand and NLGI grade is the winch grease supposed to be?", {"refuse": True}),
    ("refuse", "How many PSQ4 cassettes is one operator expected to build per shift?", {"refuse": True}),
    ("refuse", "What's the first step for the self-tailer jaw unit STJ3?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, question, expect in Q:
            f.write(json.dumps({"category": cat, "question": question, "expect": expect}, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
