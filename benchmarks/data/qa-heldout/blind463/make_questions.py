"""Write questions.jsonl of the blind463 held-out set (run from this folder).

    python make_questions.py

Expectations follow the documents in docs/ as `kb show <ID> --json` reads them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*yes):
    """A whole-word pattern that needs every product in yes; the others go in none."""
    every = ("LTF3", "SHF6", "WAB5", "LAB2")
    pat = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in yes)
    return {"pattern": pat, "none": [p for p in every if p not in yes]} if len(yes) < 4 else {"pattern": pat}


Q = [
    # first_last (6)
    ("first_last", "Could you tell me which operation starts off the LTF3 liner frame?", {"all": ["Clamp frame"]}),
    ("first_last", "What's the very last thing we do on the SHF6 shader frame before it leaves the bench?",
     {"all": ["Run-in test"]}),
    ("first_last", "Which step does the WAB5 weighted bar begin with?", {"all": ["Deburr bar blank"]}),
    ("first_last", "And what is the final operation on WAB5?", {"all": ["Check spring alignment"]}),
    ("first_last", "For LAB2, what is the first operation on the routing sheet?", {"all": ["Clamp bar"]}),
    ("first_last", "How does the LTF3 build end, i.e. which operation closes it out?", {"all": ["Tune and run"]}),
    # product_tools (5)
    ("product_tools", "Could you list all the tools needed to build an LTF3 frame?",
     {"all": ["frame fixture", "arbor press", "hex driver", "thumb wrench", "soldering iron", "power supply"],
      "none": ["nut driver", "riveting tool"]}),
    ("product_tools", "Which tools does the SHF6 shader frame call for, start to finish?",
     {"all": ["frame fixture", "nut driver", "hex driver", "thumb wrench", "soldering iron", "power supply"],
      "none": ["arbor press", "riveting tool"]}),
    ("product_tools", "I'm setting up a bench for WAB5 - what tooling has to be there?",
     {"all": ["deburring tool", "arbor press", "hex driver", "riveting tool", "alignment gauge"],
      "none": ["soldering iron", "O-ring tool"]}),
    ("product_tools", "What tools are used across the LAB2 lightweight bar routing?",
     {"all": ["bar vise", "hex driver", "riveting tool", "O-ring tool", "alignment gauge"],
      "none": ["arbor press", "deburring tool"]}),
    ("product_tools", "Do we need an arbor press anywhere on LAB2?", {"yes": False}),
    # product_parts (4)
    ("product_parts", "Please send me every part that goes into LTF3, with part numbers.",
     {"ids": ["p13060", "p13061", "p13062", "p13063", "p13064", "p13065", "p13066", "p13067", "p13068"]}),
    ("product_parts", "What's the full parts list for the SHF6?",
     {"ids": ["p13069", "p13061", "p13070", "p13071", "p13064", "p13065", "p13066", "p13067", "p13068"]}),
    ("product_parts", "Could you tell me which parts the WAB5 armature bar is made from?",
     {"ids": ["p13072", "p13073", "p13074", "p13068", "p13075", "p13076"]}),
    ("product_parts", "Which components do I have to kit for one LAB2?",
     {"ids": ["p13077", "p13074", "p13068", "p13075", "p13079", "p13076", "p13078"]}),
    # before_after (7)
    ("before_after", "On LTF3, what has to be finished immediately before the coil leads get soldered?",
     {"all": ["Mount coils", "Fit contact screw"], "none": ["Fit capacitor", "Mount armature bar", "Tune and run"]}),
    ("before_after", "Once the coil leads are soldered on an LTF3, what can follow directly?",
     {"all": ["Fit capacitor", "Mount armature bar"],
      "none": ["Clamp frame", "Press binding post", "Mount coils", "Fit contact screw"]}),
    ("before_after", "Which operations all have to be done, directly or indirectly, before the capacitor is soldered on SHF6?",
     {"all": ["Clamp shader frame", "Fit binding post", "Mount coil pair", "Set contact screw", "Wire coils"],
      "none": ["Hang armature bar", "Run-in test"]}),
    ("before_after", "On LAB2, what does op 50, fitting the O-ring, wait for?",
     {"all": ["Fit back spring", "Rivet contact point"], "none": ["Check alignment"]}),
    ("before_after", "Does the back spring on LAB2 have to be fitted before the contact rivet is set?", {"yes": False}),
    ("before_after", "On WAB5, what gets done straight after the weights are pressed on?",
     {"all": ["Fit front spring"], "none": ["Deburr bar blank"]}),
    ("before_after", "On SHF6, does hanging the armature bar have to wait until the capacitor is soldered?", {"yes": True}),
    # times (7)
    ("times", "How long does mounting the coils take on the LTF3?", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "What's the total assembly time of one LTF3 frame?",
     {"pattern": r"\b555\b|\b9 ?min\w* (and )?15 ?s|\b9\.25 ?min"}),
    ("times", "Could you tell me the time for step 5 of SHF6?", {"pattern": r"\b80\b"}),
    ("times", "Adding up all of SHF6's steps, how long is one frame?", {"pattern": r"\b470\b|\b7 ?min\w* (and )?50 ?s"}),
    ("times", "How much time is allowed for riveting the contact point on WAB5?", {"pattern": r"\b50\b"}),
    ("times", "What does a complete WAB5 bar take in assembly time?", {"pattern": r"\b350\b|\b5 ?min\w* (and )?50 ?s"}),
    ("times", "How many seconds is the lead soldering on LTF3?", {"pattern": r"\b90\b|1\.5 ?min"}),
    # counts (6)
    ("counts", "How many steps are in the LTF3 routing?", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "How many operations does LAB2 have in total?", {"pattern": r"\b(6|six)\b"}),
    ("counts", "How many different part numbers go into an LAB2?", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "How many different tools does the SHF6 use?", {"pattern": r"\b(6|six)\b"}),
    ("counts", "Could you tell me how many tools a WAB5 needs altogether?", {"pattern": r"\b(5|five)\b"}),
    ("counts", "How many distinct part numbers are on the SHF6 parts list?", {"pattern": r"\b(9|nine)\b"}),
    # products_using (6)
    ("products_using", "Which of our products use the arbor press?", prods("LTF3", "WAB5")),
    ("products_using", "Where is the riveting tool needed - which products?", prods("WAB5", "LAB2")),
    ("products_using", "Which products need a hex driver at some point?", prods("LTF3", "SHF6", "WAB5", "LAB2")),
    ("products_using", "Which products is capacitor p13066 fitted to?", prods("LTF3", "SHF6")),
    ("products_using", "Could you tell me which builds use the front spring p13074?", prods("WAB5", "LAB2")),
    ("products_using", "The spring screws p13068 - what products call for them?", prods("LTF3", "SHF6", "WAB5", "LAB2")),
    # loose_step (6)
    ("loose_step", "Which step on LTF3 is the one where the capacitor gets soldered across the coils?",
     {"all": ["Fit capacitor"]}),
    ("loose_step", "On SHF6, what tool do we use when the armature bar springs get screwed down to the spring deck?",
     {"all": ["hex driver"], "none": ["soldering iron", "power supply", "nut driver"]}),
    ("loose_step", "Which WAB5 operation is the one where the silver rivet goes through the front spring?",
     {"all": ["Rivet contact point"]}),
    ("loose_step", "On LAB2, which operation rolls the rubber ring over the needle nipple, and with what tool?",
     {"all": ["Fit O-ring", "O-ring tool"]}),
    ("loose_step", "How long is the bit at the end of LTF3 where the contact gap is set and the frame is run?",
     {"pattern": r"\b120\b|\b2 ?min"}),
    ("loose_step", "What parts go in when the binding post is put through the frame on SHF6?",
     {"ids": ["p13061", "p13070"]}),
    # part_ref (5)
    ("part_ref", "What is p13076 used for?", {"all": ["silver contact rivet"]}),
    ("part_ref", "How many of p13073 go on each WAB5?", {"pattern": r"(?<!step )\b(2|two)\b"}),
    ("part_ref", "Could you tell me what part p13070 is?", {"all": ["post nut"]}),
    ("part_ref", "How many p13063 does one LTF3 take?", {"pattern": r"\b(2|two)\b"}),
    ("part_ref", "In which operation is p13079 fitted on LAB2?", {"all": ["Fit back spring"]}),
    # refuse (8)
    ("refuse", "How long does clamping the bar take on LAB2?", {"refuse": True}),
    ("refuse", "What torque should the coil screws on the LTF3 be tightened to?", {"refuse": True}),
    ("refuse", "Which supplier do we buy the WAB5 brass weights from?", {"refuse": True}),
    ("refuse", "What soldering temperature is specified for the SHF6 wiring?", {"refuse": True}),
    ("refuse", "How many LTF3 frames does the line turn out per shift?", {"refuse": True}),
    ("refuse", "What's the first operation on the RTF9 rotary frame?", {"refuse": True}),
    ("refuse", "What stroke length in millimetres does the SHF6 shader run at?", {"refuse": True}),
    ("refuse", "How heavy is each brass weight on the WAB5, in grams?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
