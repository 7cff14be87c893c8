"""Write questions.jsonl of the blind705 held-out set (run from this folder).

Every expectation follows the committed documents as `kb show <ID> --json` prints them
(times in seconds as stored). Products: BHB7, ETR5, ETR8, RHB3.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*want, absent=()):
    """A whole-word pattern requiring every product in want; the absent ones go to none."""
    pat = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in want)
    e = {"pattern": pat}
    if absent:
        e["none"] = list(absent)
    return e


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "What's the first thing that happens on a BHB7 hinge bridge?", all=["Clamp bridge casting"])
q("first_last", "Which operation finishes the ETR5 twist ring off?", all=["Twist test"])
q("first_last", "RHB3 - what do we start with?", all=["Load bridge body"])
q("first_last", "last job on the ETR8 eyecup ring before it leaves the station?", all=["Check locking clicks"])
q("first_last", "What is the final operation on the roof prism hinge bridge?", all=["Apply serial label"])
q("first_last", "Where does the ETR8 build begin, which step comes first?", all=["Seat ring housing"])

# product_tools (5)
q("product_tools", "I'm setting up a bench for BHB7. Which tools do I need to put out?",
  all=["bridge fixture", "grease dispenser", "hinge press", "washer tweezers", "wheel mandrel",
       "torque screwdriver", "hinge torque gauge", "inspection loupe"])
q("product_tools", "list every tool used to assemble ETR5",
  all=["ring nest", "grease dispenser", "ball feeder", "eyecup stretcher", "snap press", "circlip pliers",
       "twist torque tester"], none=["collar wrench", "click tester"])
q("product_tools", "What tooling does the RHB3 bridge need, start to finish?",
  all=["bridge fixture", "hinge press", "spindle wrench", "torque screwdriver", "hinge torque gauge",
       "label applicator"], none=["wheel mandrel", "inspection loupe"])
q("product_tools", "We're moving the ETR8 job to another cell tomorrow - what tools have to go with it?",
  all=["housing nest", "grease dispenser", "ball feeder", "collar wrench", "eyecup stretcher", "lock ring press",
       "click tester"], none=["circlip pliers", "snap press"])
q("product_tools", "Do the ETR8 operators need circlip pliers at all?", yes=False)

# product_parts (4)
q("product_parts", "Which part numbers go into a BHB7?",
  ids=["p17100", "p17101", "p17102", "p17103", "p17104", "p17105"])
q("product_parts", "kitting list for ETR5 please - all the parts", ids=["p17110", "p17111", "p17112", "p17113", "p17114"])
q("product_parts", "What parts are needed to build one RHB3 roof prism bridge?",
  ids=["p17105", "p17106", "p17107", "p17108", "p17109", "p17115", "p17116"])
q("product_parts", "Stores wants the full parts list for the ETR8 locking eyecup ring.",
  ids=["p17111", "p17112", "p17117", "p17118", "p17119"])

# before_after (7)
q("before_after", "On BHB7, which operations have to be finished right before the hinge cap can be screwed on?",
  all=["Press hinge axle", "Fit focus wheel"], none=["Set hinge torque", "Final inspection"])
q("before_after", "Once the hinge axle is pressed in on BHB7, what's the next operation?",
  all=["Screw hinge cap"], none=["Final inspection"])
q("before_after", "Focus wheel station on BHB7 is waiting - what all has to be done before the focus wheel can go on?",
  all=["Insert friction washers", "Clamp bridge casting"], none=["Grease hinge axle", "Press hinge axle"])
q("before_after", "Snapping the inner sleeve into ETR5 - which ops does it wait for?",
  all=["Insert detent balls", "Fit rubber eyecup"], none=["Fit retaining clip", "Twist test"])
q("before_after", "After the detent balls are in on ETR5, what's left to do all the way to the end?",
  all=["Snap inner sleeve", "Fit retaining clip", "Twist test"], none=["Load twist ring"])
q("before_after", "RHB3: what does fitting the hinge pin depend on?",
  all=["Press hinge bushings"], none=["Insert focus spindle", "Fasten bridge cover"])
q("before_after", "For ETR8, what comes straight after the twist collar is screwed on?",
  all=["Fit rubber eyecup"], none=["Press lock ring"])

# times (7)
q("times", "How long is step 6 on BHB7?", pattern=r"\b90\b|\b1\.5 ?min")
q("times", "What's the total assembly time for one BHB7 hinge bridge?", pattern=r"\b460\b|\b7 ?min\w* (and )?40")
q("times", "How long should stretching the eyecup over the collar take on ETR5?", pattern=r"\b45\b")
q("times", "add up the times for the whole ETR5 routing - what do you get?", pattern=r"\b210\b|\b3\.5 ?min")
q("times", "ETR8 step 6 is running slow, what's its standard time?", pattern=r"\b90\b|\b1\.5 ?min")
q("times", "How much time does one ETR8 take in total?", pattern=r"\b305\b")
q("times", "time allowed for greasing the detent track on the ETR5?", pattern=r"\b25\b")

# counts (6)
q("counts", "How many steps are there in the BHB7 routing?", pattern=r"\b(8|eight)\b")
q("counts", "how many operations does the ETR8 instruction have", pattern=r"\b(7|seven)\b")
q("counts", "How many different tools does RHB3 use?", pattern=r"\b(6|six)\b")
q("counts", "Number of tools on the ETR5 routing?", pattern=r"\b(7|seven)\b")
q("counts", "How many distinct part numbers are in the RHB3 instruction?", pattern=r"\b(7|seven)\b")
q("counts", "How many friction washers go into each BHB7?", pattern=r"\b(2|two)\b")

# products_using (6)
q("products_using", "Which products use the grease dispenser?", **prods("BHB7", "ETR5", "ETR8", absent=["RHB3"]))
q("products_using", "The hinge torque gauge is out for calibration - which products does that hit?",
  **prods("BHB7", "RHB3", absent=["ETR5", "ETR8"]))
q("products_using", "Where is part p17105 used?", **prods("BHB7", "RHB3", absent=["ETR5", "ETR8"]))
q("products_using", "We're short on rubber eyecups p17112. Which products are affected?",
  **prods("ETR5", "ETR8", absent=["BHB7", "RHB3"]))
q("products_using", "what products is the ball feeder needed for", **prods("ETR5", "ETR8", absent=["BHB7", "RHB3"]))
q("products_using", "Which of our products need the torque screwdriver?", **prods("BHB7", "RHB3", absent=["ETR5", "ETR8"]))

# loose_step (6)
q("loose_step", "On BHB7, what tool is used for the bit where the cap gets screwed down?",
  all=["torque screwdriver"], none=["wheel mandrel"])
q("loose_step", "ETR5: which part goes in when the sleeve gets clicked into the ring?", ids=["p17113"])
q("loose_step", "For RHB3, what do we thread the spindle in with?", all=["spindle wrench"])
q("loose_step", "Which step number on ETR8 is the one where the lock ring gets pressed in?", pattern=r"\b6\b|\bsixth\b")
q("loose_step", "BHB7, the greasing job - which part is that done on?", ids=["p17101"])
q("loose_step", "On the RHB3, when they swing the barrels to check the friction, what gauge do they use?",
  all=["hinge torque gauge"])

# part_ref (5)
q("part_ref", "What is p17102 for?", all=["friction washer"])
q("part_ref", "How many of p17111 go into one ETR5?", pattern=r"\b(3|three)\b")
q("part_ref", "how many p17105 screws does an RHB3 take", pattern=r"\b(4|four)\b")
q("part_ref", "Part p17119 - which operation uses it?", all=["Press lock ring"])
q("part_ref", "What's p17116?", all=["serial label"])

# refuse (8): the documents do not say
q("refuse", "How long does it take to build one RHB3?", refuse=True)
q("refuse", "What's the standard time for pressing the hinge bushings on RHB3?", refuse=True)
q("refuse", "What torque do the cap screws on the BHB7 hinge cap get tightened to?", refuse=True)
q("refuse", "Who supplies the rubber eyecups?", refuse=True)
q("refuse", "What does an ETR8 sell for?", refuse=True)
q("refuse", "Which grease type goes in the ETR5 detent track?", refuse=True)
q("refuse", "What tightening torque is specified for the twist collar on ETR8?", refuse=True)
q("refuse", "How many operators are needed to staff the BHB7 line?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
