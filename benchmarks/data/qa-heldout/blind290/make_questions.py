"""Write questions.jsonl of the blind290 held-out set (run from this folder).

Expectations follow docs/ as `kb show` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def P(*ids):
    """Whole-word pattern requiring every product ID."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last (6)
    ("first_last", "I'm starting a fresh KWG8 head at the gearbox cell, what do I do first?", {"all": ["Press worm bearing"]}),
    ("first_last", "whats the last op on the worm gear mixer head before it goes off the line", {"all": ["Run-in test"]}),
    ("first_last", "New at the lift gearbox station. Which operation opens the MBX6 build?", {"all": ["Load lift housing"]}),
    ("first_last", "MBX6 - what's the final thing we do to it?", {"all": ["Stroke test"]}),
    ("first_last", "On the splash guard bowl BSC9, where does the job begin?", {"all": ["Load bowl shell"]}),
    ("first_last", "bowl BSC9 finishing step?", {"all": ["Visual inspection"]}),
    # product_tools (5)
    ("product_tools", "I'm kitting the bench for KWG8, which tools do I need for the whole job?",
     {"all": ["bearing press", "shaft guide", "grease dispenser", "carrier fixture", "torque driver", "run-in stand"]}),
    ("product_tools", "List every tool used to build the bowl lift gearbox MBX6 please",
     {"all": ["lift fixture", "shaft guide", "bearing press", "pinion tool", "grease dispenser", "torque driver", "lift test gauge"]}),
    ("product_tools", "Setting up for the splash guard bowl. what tooling does BSC9 call for?",
     {"all": ["bowl nest", "spot welder", "rivet tool", "torque driver", "snap fixture", "inspection lamp"]}),
    ("product_tools", "Quick one: does the KWG8 mixer head need the pinion tool anywhere?", {"yes": False}),
    ("product_tools", "I'm on bowls today. Do I need a torque driver for BSC9?", {"yes": True}),
    # product_parts (4)
    ("product_parts", "Pulling parts for one KWG8, which part numbers go into it?",
     {"ids": ["p10180", "p10181", "p10182", "p10183", "p10184", "p10185", "p10186", "p10187", "p10188"]}),
    ("product_parts", "What parts does the bowl lift gearbox consume, all of them?",
     {"ids": ["p10183", "p10188", "p10189", "p10190", "p10191", "p10192", "p10193"]}),
    ("product_parts", "I need the full parts list for the BSC9 bowl", 
     {"ids": ["p10194", "p10195", "p10196", "p10197", "p10198", "p10199", "p10188"]}),
    ("product_parts", "Which part is the base part everything is built on for MBX6?", {"ids": ["p10189"]}),
    # before_after (7)
    ("before_after", "I'm at the press for the worm wheel on KWG8. What has to be finished right before I can press it on?",
     {"all": ["Grease worm", "Fit planetary carrier"], "none": ["Close gear cover", "Run-in test"]}),
    ("before_after", "On KWG8 can I fit the planetary carrier before the worm has been greased?", {"yes": True}),
    ("before_after", "gear cover is closed on the KWG8, what comes next?", {"all": ["Run-in test"], "none": ["Mount worm wheel"]}),
    ("before_after", "MBX6: everything that needs doing before grease gear train, directly or not?",
     {"all": ["Load lift housing", "Insert lift screw", "Press screw bushings", "Fit drive pinion"],
      "none": ["Mount lift arm", "Stroke test"]}),
    ("before_after", "Does fitting the drive pinion on MBX6 have to wait until the lift screw is in?", {"yes": False}),
    ("before_after", "Just riveted the handle on a BSC9 bowl, what's my next step?",
     {"all": ["Fit base clamp"], "none": ["Weld handle bracket", "Load bowl shell"]}),
    ("before_after", "On the lift gearbox, which step directly follows fitting the drive pinion?",
     {"all": ["Grease gear train"], "none": ["Press screw bushings", "Insert lift screw"]}),
    # times (7)
    ("times", "How long is step 4 on the KWG8 routing?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "Whats the total assembly time for one worm gear mixer head", {"pattern": r"\b440\b"}),
    ("times", "KWG8 run in test, how much time is planned for it?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "I'm pressing the bushings on MBX6 - how many seconds do I get for that?", {"pattern": r"\b45\b"}),
    ("times", "Add up all the MBX6 steps, what's the cycle time?", {"pattern": r"\b265\b"}),
    ("times", "how long does the stroke test on the bowl lift gearbox take", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "On MBX6, the greasing of the gears, how long is that one?", {"pattern": r"\b35\b"}),
    # counts (6)
    ("counts", "How many steps in the KWG8 routing altogether?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations does it take to build a BSC9 bowl?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Number of different tools on the MBX6 job?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct part numbers are on the worm gear mixer head?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "count of tools for the splash guard bowl?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different parts go into BSC9?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using (6)
    ("products_using", "Our torque driver is going for calibration. Which products will that hold up?",
     {"pattern": P("KWG8", "MBX6", "BSC9")}),
    ("products_using", "Which products are built with the bearing press?",
     {"pattern": P("KWG8", "MBX6"), "none": ["BSC9"]}),
    ("products_using", "We're low on gear grease, which assemblies use it?",
     {"pattern": P("KWG8", "MBX6"), "none": ["BSC9"]}),
    ("products_using", "what products need the M4 screws", {"pattern": P("KWG8", "MBX6", "BSC9")}),
    ("products_using", "Is the shaft guide used on more than one product? which ones?",
     {"pattern": P("KWG8", "MBX6"), "none": ["BSC9"]}),
    ("products_using", "Which product uses the spot welder?", {"pattern": P("BSC9"), "none": ["KWG8", "MBX6"]}),
    # loose_step (6)
    ("loose_step", "On KWG8, which step is the one where grease goes on the worm?", {"all": ["Grease worm"]}),
    ("loose_step", "the bit on the bowl where the splash guard gets clipped onto the rim - what tool is that?", {"all": ["snap fixture"]}),
    ("loose_step", "When the cover screws go in on the mixer head KWG8, what do I use?", {"all": ["torque driver"]}),
    ("loose_step", "BSC9, when they weld the bracket on, which part is that?", {"ids": ["p10195"]}),
    ("loose_step", "MBX6 when the arm goes on the screw nut, how many screws go in?", {"pattern": r"\b4\b|\bfour\b"}),
    ("loose_step", "On KWG8 the step where the planet gears go in - how long is it?", {"pattern": r"\b90\b|1\.5 min"}),
    # part_ref (5)
    ("part_ref", "What is p10191 used for?", {"all": ["bushing"]}),
    ("part_ref", "How many of p10185 go into one KWG8?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "On the bowl BSC9, how many p10188 do I fit?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "what's p10199?", {"all": ["splash guard"]}),
    ("part_ref", "Which step installs p10186?", {"all": ["Mount worm wheel"]}),
    # refuse (8)
    ("refuse", "How long does the handle bracket weld take on the splash guard bowl?", {"refuse": True}),
    ("refuse", "What's the total cycle time of BSC9?", {"refuse": True}),
    ("refuse", "What torque do the gear cover screws on KWG8 get tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the gear grease we use on the mixer heads?", {"refuse": True}),
    ("refuse", "What's the gear ratio of the worm drive in KWG8?", {"refuse": True}),
    ("refuse", "How many MBX6 gearboxes are we supposed to make per shift?", {"refuse": True}),
    ("refuse", "What welding current is the spot welder set to for the bowl?", {"refuse": True}),
    ("refuse", "Who signed off revision B of the KWG8 routing?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
