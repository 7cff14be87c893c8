"""Write questions.jsonl of the blind358 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` stores them (times in seconds).
Product IDs are matched as whole words; part lists by the exact set of part IDs.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def w(*ids):
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


def n(num, word):
    return rf"\b{num}\b|\b{word}\b"


Q = [
    # first_last (6)
    ("first_last", "what's the last thing done on RGC5 before it leaves the station?", {"all": ["Leak test"]}),
    ("first_last", "PRX3 - which op do we start with?", {"all": ["Clamp rod blank"]}),
    ("first_last", "Final operation on the rod-eye piston rod PRX3?", {"all": ["Laser mark"]}),
    ("first_last", "New operator on CEB7, what does she do first?", {"all": ["Fix rear cap housing"]}),
    ("first_last", "how does the CEB7 cap sequence end?", {"all": ["Cushion leak test"]}),
    ("first_last", "Which step finishes off the hollow piston rod HPR4?", {"all": ["Flow check"]}),
    # product_tools (5)
    ("product_tools", "I'm setting up a bench for RGC5, which tools do I need there?",
     {"all": ["cap fixture", "arbor press", "seal insertion tool", "O-ring cone", "grease brush", "leak tester"]}),
    ("product_tools", "list all the tooling the PRX3 routing calls for",
     {"all": ["rod vice", "arbor press", "ring expander", "torque wrench", "band pliers", "dial gauge",
              "laser marker"]}),
    ("product_tools", "What tools go with the CEB7 rear cap job?",
     {"all": ["cap fixture", "arbor press", "hex key", "O-ring cone", "torque wrench", "leak tester"]}),
    ("product_tools", "tools for building HPR4?",
     {"all": ["rod vice", "arbor press", "assembly mandrel", "seal insertion tool", "torque wrench",
              "flow meter"]}),
    ("product_tools", "Do the RGC5 people need a torque wrench at all?", {"yes": False}),
    # product_parts (4)
    ("product_parts", "Give me the full parts list for the rod-side end cap RGC5.",
     {"ids": ["p11320", "p11321", "p11322", "p11323", "p11324"]}),
    ("product_parts", "what parts does PRX3 consume?",
     {"ids": ["p11327", "p11328", "p11329", "p11330", "p11331", "p11332", "p11333"]}),
    ("product_parts", "Kitting CEB7 for tomorrow - which part numbers go in the kit?",
     {"ids": ["p11334", "p11335", "p11336", "p11325", "p11322", "p11326"]}),
    ("product_parts", "Which components make up an HPR4?",
     {"ids": ["p11338", "p11339", "p11328", "p11337", "p11331"]}),
    # before_after (7)
    ("before_after", "On RGC5, what has to be done right before the rod seal goes in?",
     {"all": ["Press guide bushing"], "none": ["Fit O-ring", "Press wiper ring", "Grease seals", "Leak test"]}),
    ("before_after", "Everything that needs to be finished on RGC5 before anyone greases the seals?",
     {"all": ["Clamp cap body", "Press guide bushing", "Fit rod seal", "Fit O-ring", "Press wiper ring"],
      "none": ["Leak test"]}),
    ("before_after", "PRX3: once op 20 is done, which ops can start straight after it?",
     {"all": ["Fit magnet ring", "Tighten piston nut"],
      "none": ["Fit guide bands", "Screw on rod eye", "Check runout", "Laser mark"]}),
    ("before_after", "The runout check on PRX3 is waiting - what feeds directly into it?",
     {"all": ["Fit guide bands", "Screw on rod eye"], "none": ["Laser mark"]}),
    ("before_after", "Does the rod eye on PRX3 have to wait until the piston nut is tightened?", {"yes": False}),
    ("before_after", "On CEB7, list every step that must be complete before the tie-rod studs are screwed in",
     {"all": ["Fix rear cap housing", "Insert cushion seal", "Screw in cushioning needle", "Fit tube O-ring"],
      "none": ["Cushion leak test"]}),
    ("before_after", "HPR4 lip seals are on. What's next?", {"all": ["Tighten piston nut"], "none": ["Flow check"]}),
    # times (7)
    ("times", "How long is step 3 on RGC5?", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "what's the total work content of one RGC5 end cap?", {"pattern": r"\b405\b"}),
    ("times", "Op 60 on PRX3, how many seconds is it planned at?", {"pattern": r"\b45\b"}),
    ("times", "how long should snapping the magnet ring in take on PRX3?", {"pattern": r"\b25\b"}),
    ("times", "Total assembly time for a PRX3 rod?", {"pattern": r"\b290\b"}),
    ("times", "The lip seal fitting on HPR4 keeps running over - what's the time it's supposed to take?",
     {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "Sum of all step times on HPR4?", {"pattern": r"\b280\b"}),
    # counts (6)
    ("counts", "How many operations are there on RGC5?", {"pattern": n(7, "seven")}),
    ("counts", "number of ops in the PRX3 routing sheet?", {"pattern": n(8, "eight")}),
    ("counts", "HPR4 has how many steps?", {"pattern": n(6, "six")}),
    ("counts", "How many different tools does the CEB7 instruction use?", {"pattern": n(6, "six")}),
    ("counts", "how many part numbers are on the RGC5 routing?", {"pattern": n(5, "five")}),
    ("counts", "How many distinct tools are called out for PRX3?", {"pattern": n(7, "seven")}),
    # products_using (6)
    ("products_using", "The torque wrench is going out for calibration. Which products does that hit?",
     {"pattern": w("PRX3", "CEB7", "HPR4"), "none": ["RGC5"]}),
    ("products_using", "which of our products need the arbor press?", {"pattern": w("RGC5", "PRX3", "CEB7", "HPR4")}),
    ("products_using", "The cap fixture is needed on which products?", {"pattern": w("RGC5", "CEB7"), "none": ["PRX3", "HPR4"]}),
    ("products_using", "We're short on p11331. Which products use it?",
     {"pattern": w("PRX3", "HPR4"), "none": ["RGC5", "CEB7"]}),
    ("products_using", "what products is the O-ring p11322 fitted to?",
     {"pattern": w("RGC5", "CEB7"), "none": ["PRX3", "HPR4"]}),
    ("products_using", "If the rod vice breaks, which products stop?",
     {"pattern": w("PRX3", "HPR4"), "none": ["RGC5", "CEB7"]}),
    # loose_step (6)
    ("loose_step", "On RGC5 which step is it where the grease gets brushed on?", {"all": ["Grease seals"]}),
    ("loose_step", "what do we use on PRX3 to put the batch code on?", {"all": ["laser marker"]}),
    ("loose_step", "CEB7, the job where the needle goes into the side port - which parts does it need?",
     {"ids": ["p11336", "p11325"]}),
    ("loose_step", "What tool is used on HPR4 when air gets blown through the rod?", {"all": ["flow meter"]}),
    ("loose_step", "Which op number on PRX3 is the one where the bands get wrapped round the piston?",
     {"pattern": r"\b50\b|step 5\b"}),
    ("loose_step", "RGC5 - tool for snapping the rod seal into its groove?", {"all": ["seal insertion tool"]}),
    # part_ref (5)
    ("part_ref", "what is p11329?", {"all": ["guide band"]}),
    ("part_ref", "How many p11326 go on one CEB7?", {"pattern": n(4, "four")}),
    ("part_ref", "which step fits part p11339?", {"all": ["Press end plug"]}),
    ("part_ref", "What's p11333 used for on PRX3?", {"all": ["thread locker"]}),
    ("part_ref", "how many of p11337 per HPR4 rod?", {"pattern": n(2, "two")}),
    # refuse (8)
    ("refuse", "What torque should the piston nut on PRX3 be tightened to?", {"refuse": True}),
    ("refuse", "How long does the cushion leak test on CEB7 take?", {"refuse": True}),
    ("refuse", "What's the cycle time for a complete CEB7?", {"refuse": True}),
    ("refuse", "what air pressure do we set for the HPR4 flow check?", {"refuse": True}),
    ("refuse", "Who supplies the wiper rings for RGC5?", {"refuse": True}),
    ("refuse", "Which grease grade is specified for the RGC5 seals?", {"refuse": True}),
    ("refuse", "Show me the steps for the piston rod PRX9.", {"refuse": True}),
    ("refuse", "What's the maximum runout we accept on PRX3?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")


if __name__ == "__main__":
    main()
