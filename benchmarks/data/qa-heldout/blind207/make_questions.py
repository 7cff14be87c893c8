"""Write questions.jsonl of the blind207 held-out set (run from this folder).

    python make_questions.py

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds
as stored). Products: RDC7 rear derailleur cage (md), CSX8 crank spider (xlsx), TSH2 trigger
shifter (docx), CGD5 chain guide (prose txt, no times, document order).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

RDC7_TOOLS = ["cage fixture", "bushing press", "spring hook", "pulley holder", "torque wrench", "cage alignment gauge"]
CSX8_TOOLS = ["spline fixture", "chainring jig", "torque wrench", "seal press", "lockring tool", "dial indicator",
              "laser marker"]
TSH2_TOOLS = ["housing fixture", "bushing press", "spool setting tool", "spring hook", "circlip pliers",
              "shift test rig"]
CGD5_TOOLS = ["guide fixture", "grease brush", "roller press", "glue dispenser", "torque wrench", "feeler gauge"]

Q = [
    # first_last
    ("first_last", "Just got handed the RDC7 cage traveler. What's the very first thing I do on it?",
     {"all": ["Clamp outer plate"], "none": ["Spin check"]}),
    ("first_last", "rdc7 derailleur cage - what's the final op before it goes in the bin?",
     {"all": ["Spin check"], "none": ["Clamp outer plate"]}),
    ("first_last", "Last thing that happens to a CSX8 spider on the line?",
     {"all": ["Laser mark"], "none": ["Load spider"]}),
    ("first_last", "Starting my first TSH2 trigger shifter today, which step kicks it off?",
     {"all": ["Mount shifter housing"], "none": ["Shift test"]}),
    ("first_last", "where do you begin on the CGD5 chain guide",
     {"all": ["Mount backplate"], "none": ["Check chain gap"]}),
    ("first_last", "The chain guide CGD5, how does it finish up? Which step is the closer?",
     {"all": ["Check chain gap"], "none": ["Mount backplate"]}),

    # product_tools
    ("product_tools", "I'm kitting out a bench for RDC7 cages. What tools do I need to have on it?",
     {"all": RDC7_TOOLS}),
    ("product_tools", "Full tool list for building the crank spider CSX8, please.",
     {"all": CSX8_TOOLS}),
    ("product_tools", "what gear do i need to pull off the tool wall for the TSH2 shifter",
     {"all": TSH2_TOOLS}),
    ("product_tools", "Chain guide CGD5: which tools get used over the whole job?",
     {"all": CGD5_TOOLS}),
    ("product_tools", "Is a torque wrench all I need for the CSX8, or what else does the spider build call for? Give me every tool.",
     {"all": CSX8_TOOLS}),

    # product_parts
    ("product_parts", "Pulling a kit for one RDC7 derailleur cage. Which part numbers go in the tray?",
     {"ids": ["p9180", "p9181", "p9182", "p9183", "p9184", "p9185", "p9186", "p9198"]}),
    ("product_parts", "Bill of materials for the CSX8 crank spider - all the part numbers?",
     {"ids": ["p9187", "p9188", "p9189", "p9190", "p9191", "p9198"]}),
    ("product_parts", "what parts end up inside a TSH2 trigger shifter",
     {"ids": ["p9192", "p9185", "p9193", "p9194", "p9195", "p9196"]}),
    ("product_parts", "Which parts does the CGD5 chain guide need? Part numbers please.",
     {"ids": ["p9197", "p9199", "p9198", "p9184"]}),

    # before_after
    ("before_after", "On the RDC7, what has to be done immediately before I torque the pulley bolts?",
     {"all": ["Hook return spring", "Fit inner plate"], "none": ["Spin check"]}),
    ("before_after", "RDC7 again: I want to lay the inner plate on. Everything that has to be finished before that, all the way back?",
     {"all": ["Seat guide pulley", "Seat tension pulley", "Clamp outer plate"],
      "none": ["Press pivot bushing", "Hook return spring", "Torque pulley bolts", "Spin check"]}),
    ("before_after", "Which RDC7 step is directly waiting on the guide pulley being seated?",
     {"all": ["Fit inner plate"], "none": ["Press pivot bushing", "Hook return spring", "Clamp outer plate"]}),
    ("before_after", "On a CSX8, the dust seal - what needs doing before I can press it in?",
     {"all": ["Load spider"], "none": ["Fit chainring", "Tighten chainring bolts", "Screw on lockring"]}),
    ("before_after", "Before the lockring goes on the CSX8 spider, what's all gotta be done first, including the earlier stuff?",
     {"all": ["Load spider", "Fit chainring", "Tighten chainring bolts", "Press dust seal"],
      "none": ["Runout check", "Laser mark"]}),
    ("before_after", "TSH2 shifter: which steps have to be done right before the circlip can go in?",
     {"all": ["Insert ratchet spool", "Fit indexing pawl"], "none": ["Shift test"]}),
    ("before_after", "Once the indexing pawl is in on the TSH2, what steps are still left after it, through to the end?",
     {"all": ["Fit circlip", "Shift test"], "none": ["Mount shifter housing", "Press pivot bushing", "Insert ratchet spool"]}),
    ("before_after", "On the chain guide CGD5, what step comes right before bolting the guide onto the mount?",
     {"all": ["Apply threadlocker"], "none": ["Check chain gap"]}),

    # times
    ("times", "How long is step 3 on the RDC7 cage?",
     {"pattern": r"\b90\b|\b1[.,]5 ?min"}),
    ("times", "Planning my shift - how much time does one whole RDC7 cage take?",
     {"pattern": r"\b315\b|\b5[.,]25 ?min|5 ?min\w* (and )?15"}),
    ("times", "On the CSX8, how long should cranking down the chainring bolts take?",
     {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "Total build time for one CSX8 crank spider?",
     {"pattern": r"\b335\b"}),
    ("times", "CSX8 op 40, what's the time on that one?",
     {"pattern": r"\b30\b"}),
    ("times", "TSH2: how long do I get for dropping the pawl and its little spring in?",
     {"pattern": r"\b90\b|\b1[.,]5 ?min"}),
    ("times", "Add it all up for me: what's the total time on a TSH2 trigger shifter?",
     {"pattern": r"\b330\b|\b5[.,]5 ?min"}),

    # counts
    ("counts", "How many steps is the RDC7 cage build?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different part numbers go into a CSX8?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many tools does the TSH2 use all told",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "The CGD5 chain guide - how many operations has it got?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Count of distinct tools on the crank spider CSX8 line?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations are there on the trigger shifter TSH2?",
     {"pattern": r"\b6\b|\bsix\b"}),

    # products_using
    ("products_using", "Our torque wrench is off for calibration. Which products can't we build without it?",
     {"all": ["RDC7", "CSX8", "CGD5"], "none": ["TSH2"]}),
    ("products_using", "Which products go through the bushing press?",
     {"all": ["RDC7", "TSH2"], "none": ["CSX8", "CGD5"]}),
    ("products_using", "Where do we use the spring hook - which products?",
     {"all": ["RDC7", "TSH2"], "none": ["CSX8", "CGD5"]}),
    ("products_using", "We're almost out of threadlocker. Which products need it?",
     {"all": ["RDC7", "CSX8", "CGD5"], "none": ["TSH2"]}),
    ("products_using", "Which products are the p9184 bolts used on?",
     {"all": ["RDC7", "CGD5"], "none": ["CSX8", "TSH2"]}),
    ("products_using", "Which of our products get checked with the dial indicator?",
     {"all": ["CSX8"], "none": ["RDC7", "TSH2", "CGD5"]}),

    # loose_step
    ("loose_step", "On the RDC7, which step is the one where you wind the spring into the cage?",
     {"all": ["Hook return spring"]}),
    ("loose_step", "RDC7 - the bit where the second plate gets dropped over the two pulleys, what step is that?",
     {"all": ["Fit inner plate"]}),
    ("loose_step", "Which op on the CSX8 is where the serial number gets zapped onto the arm?",
     {"all": ["Laser mark"]}),
    ("loose_step", "On the spider, the bit where we check the ring for wobble - which op is it and what do I use?",
     {"all": ["Runout check", "dial indicator"]}),
    ("loose_step", "On the TSH2, which step is where the snap ring goes on?",
     {"all": ["Fit circlip"]}),
    ("loose_step", "chain guide - the step where the roller pin gets greased up, what's it called?",
     {"all": ["Grease roller axle"]}),

    # part_ref
    ("part_ref", "Found a bag of p9189 on the bench. What are they and what are they for?",
     {"all": ["chainring bolt"]}),
    ("part_ref", "How many of p9184 go into one CGD5?",
     {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "p9186 - what is it and which product does it go in?",
     {"all": ["return spring", "RDC7"]}),
    ("part_ref", "In which step does p9199 get fitted?",
     {"all": ["Fit guide roller"]}),
    ("part_ref", "Where does p9185 get used?",
     {"all": ["RDC7", "TSH2"]}),

    # refuse
    ("refuse", "How long does it take to build one CGD5 chain guide, start to finish?", {"refuse": True}),
    ("refuse", "What torque do the mounting bolts on the CGD5 chain guide get?", {"refuse": True}),
    ("refuse", "What grease do we put in the RDC7 pivot bushing?", {"refuse": True}),
    ("refuse", "Who supplies the chainrings for the CSX8?", {"refuse": True}),
    ("refuse", "On the chain guide, how long is the greasing step supposed to take?", {"refuse": True}),
    ("refuse", "What's the takt time for the TSH2 shifter line?", {"refuse": True}),
    ("refuse", "What tooth count is the chainring on the CSX8 spider?", {"refuse": True}),
    ("refuse", "What's the biggest cassette cog the RDC7 long cage is rated for?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, expect in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": expect}, ensure_ascii=False) + "\n")


if __name__ == "__main__":
    main()
