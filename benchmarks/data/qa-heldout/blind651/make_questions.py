"""Write questions.jsonl of the blind651 held-out set (run from this folder).

    python make_questions.py

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored; products as whole-word patterns; part lists as exact ID sets).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids):
    """Whole-word pattern that needs every product ID somewhere in the answer (any order, any line)."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last (6)
    ("first_last", "I'm picking up the TEC3 collar build halfway through a shift, what's the very last thing done on it before it leaves the bench?",
     {"all": ["Stroke test"]}),
    ("first_last", "Where does the PPR7 routing start, which op goes first?",
     {"all": ["Load plunger shaft"]}),
    ("first_last", "On the piston plunger PPR7, what's the final operation on the sheet?",
     {"all": ["Check stroke length"]}),
    ("first_last", "New operator on the LPC2 line asked me what she does first. What's the opening step?",
     {"all": ["Clamp collar shell"]}),
    ("first_last", "MPB2 plunger bar, what do you begin with?",
     {"all": ["Clamp bar"], "none": ["Clamp rods"]}),
    ("first_last", "what finishes off the multichannel plunger bar",
     {"all": ["Leak test"]}),

    # product_tools (5)
    ("product_tools", "I'm kitting the ejector bench for a run of TEC3 tomorrow. Which tools do I have to put out?",
     {"all": ["collar fixture", "guide pin", "spring hook", "arbor press", "snap fixture", "torque driver", "force gauge"]}),
    ("product_tools", "List every tool the piston plunger needs, please.",
     {"all": ["V-block nest", "seal cone", "grease dispenser", "arbor press", "spring hook", "torque driver", "dial gauge"]}),
    ("product_tools", "What tooling does the LPC2 collar use from start to finish?",
     {"all": ["collar fixture", "ESD tweezers", "spring hook", "arbor press", "torque driver", "lock gauge"]}),
    ("product_tools", "Setting up for the multichannel plunger bar - which tools and test gear will I need at the station?",
     {"all": ["bar fixture", "rod inserter", "seal cone", "grease dispenser", "torque driver", "leak tester"]}),
    ("product_tools", "On PPR7, the stop washer has to be pressed onto the shaft shoulder. What do I use for that?",
     {"all": ["arbor press"]}),

    # product_parts (4)
    ("product_parts", "Stores wants the full part list for one TEC3 ejector collar. Which part numbers go into it?",
     {"ids": ["p16200", "p16201", "p16202", "p16203", "p16204", "p16205"]}),
    ("product_parts", "what parts do I need to pull for a PPR7 plunger",
     {"ids": ["p16206", "p16207", "p16208", "p16209", "p16210", "p16211", "p16212"]}),
    ("product_parts", "Can you give me all the components of the locking ejector collar LPC2 with their numbers?",
     {"ids": ["p16213", "p16214", "p16215", "p16216", "p16217", "p16205"]}),
    ("product_parts", "Which parts are consumed building an MPB2 bar?",
     {"ids": ["p16218", "p16219", "p16207", "p16208", "p16205"]}),

    # before_after (7)
    ("before_after", "On TEC3 the release lever gets snapped on at some point. What has to be finished directly before that can happen?",
     {"all": ["Fit ejector spring", "Press guide bushings"], "none": ["Tighten lever screws", "Stroke test"]}),
    ("before_after", "TEC3: my rod station is down. Do the guide bushings have to wait until the ejector rod is in?",
     {"yes": False}),
    ("before_after", "For PPR7, which ops must be done before the plunger button can be mounted?",
     {"all": ["Grease seal", "Fit return spring"], "none": ["Check stroke length"]}),
    ("before_after", "PPR7 return spring - what all has to have happened before it goes on, counting everything upstream?",
     {"all": ["Press stop washer", "Load plunger shaft"],
      "none": ["Fit piston seal", "Grease seal", "Mount plunger button", "Check stroke length"]}),
    ("before_after", "Before I close up the LPC2 with its cover plate, which steps need to be done right before it?",
     {"all": ["Fit cam spring", "Press ejector sleeve"], "none": ["Lock test"]}),
    ("before_after", "Once the locking cam is sitting in the LPC2 shell, what's the next job that depends on it?",
     {"all": ["Fit cam spring"], "none": ["Press ejector sleeve", "Lock test"]}),
    ("before_after", "On the plunger bar MPB2, the piston rods are in. What comes right after that?",
     {"all": ["Fit seals"], "none": ["Grease seals", "Leak test"]}),

    # times (7)
    ("times", "How long is step 4 on the TEC3 routing?",
     {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "If I build one TEC3 start to finish on my own, how much time is that in total?",
     {"pattern": r"\b320\b|5 ?min(ute)?s?,? (and )?20"}),
    ("times", "How many seconds are planned for putting the grease on the seal of the PPR7?",
     {"pattern": r"\b25\b"}),
    ("times", "What's the total work content of a PPR7 piston plunger?",
     {"pattern": r"\b215\b"}),
    ("times", "PPR7 op 70, how long does it take?",
     {"pattern": r"\b50\b"}),
    ("times", "The leak check at the end of MPB2 seems slow. What time is it given?",
     {"pattern": r"\b150\b|2\.5 ?min"}),
    ("times", "Add it up for me: total assembly time for one multichannel plunger bar?",
     {"pattern": r"\b475\b"}),

    # counts (6)
    ("counts", "How many steps are on the TEC3 routing?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many operations does the LPC2 instruction have",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Tool count for a PPR7 build: how many different tools are involved?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct part numbers go into the MPB2?",
     {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "We're short on piston rods. How many does one MPB2 bar take?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "The TEC3 flange gets guide bushings pressed in. How many of them per collar?",
     {"pattern": r"\b2\b|\btwo\b"}),

    # products_using (6)
    ("products_using", "Our torque driver is going out for calibration. Which products will that hold up?",
     {"pattern": products("TEC3", "PPR7", "LPC2", "MPB2")}),
    ("products_using", "Which of our products need the spring hook?",
     {"pattern": products("TEC3", "PPR7", "LPC2"), "none": ["MPB2"]}),
    ("products_using", "The seal cone is cracked. What builds use it?",
     {"pattern": products("PPR7", "MPB2"), "none": ["TEC3", "LPC2"]}),
    ("products_using", "The collar fixture needs new clamp pads. Which products is it used on?",
     {"pattern": products("TEC3", "LPC2"), "none": ["PPR7", "MPB2"]}),
    ("products_using", "Which products take part p16205?",
     {"pattern": products("TEC3", "LPC2", "MPB2"), "none": ["PPR7"]}),
    ("products_using", "If we run out of silicone grease, which products can't be finished?",
     {"pattern": products("PPR7", "MPB2"), "none": ["TEC3", "LPC2"]}),

    # loose_step (6)
    ("loose_step", "On TEC3, which step is the one where the lever gets clipped onto the pivot?",
     {"pattern": r"Snap release lever"}),
    ("loose_step", "On PPR7, what tool do they use where the PTFE ring is rolled onto the shaft?",
     {"all": ["seal cone"]}),
    ("loose_step", "LPC2, at which step does the sleeve get pushed into the shell bore?",
     {"pattern": r"Press ejector sleeve"}),
    ("loose_step", "How long does the greasing on the MPB2 bar take?",
     {"pattern": r"\b45\b"}),
    ("loose_step", "Which PPR7 operation is the one where they measure how far the button travels?",
     {"pattern": r"Check stroke length"}),
    ("loose_step", "On TEC3, the screws that go through the lever bracket, what do I drive them with?",
     {"all": ["torque driver"]}),

    # part_ref (5)
    ("part_ref", "Found a bag labelled p16203 on the bench. What is it and where does it go?",
     {"all": ["guide bushing"], "pattern": r"\bTEC3\b"}),
    ("part_ref", "how many p16219 go into one MPB2",
     {"pattern": r"\b8\b|\beight\b"}),
    ("part_ref", "Which step on LPC2 uses p16214?",
     {"pattern": r"Insert locking cam"}),
    ("part_ref", "What's p16209?",
     {"all": ["stop washer"]}),
    ("part_ref", "How many of p16205 does an LPC2 take?",
     {"pattern": r"\b2\b|\btwo\b"}),

    # refuse (8)
    ("refuse", "How long should the lock test on the LPC2 take?",
     {"refuse": True}),
    ("refuse", "What torque do the lever screws on TEC3 get tightened to?",
     {"refuse": True}),
    ("refuse", "What's the spring rate of the return spring on the PPR7 plunger?",
     {"refuse": True}),
    ("refuse", "Who supplies the piston seals for the MPB2 bar?",
     {"refuse": True}),
    ("refuse", "Planning needs a number: total build time of one locking ejector collar?",
     {"refuse": True}),
    ("refuse", "What leak rate is acceptable on the MPB2 leak test?",
     {"refuse": True}),
    ("refuse", "What's the first step for the bottle-top dispenser EDX4?",
     {"refuse": True}),
    ("refuse", "What ejection force does a TEC3 have to reach in the stroke test to pass?",
     {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")


if __name__ == "__main__":
    main()
