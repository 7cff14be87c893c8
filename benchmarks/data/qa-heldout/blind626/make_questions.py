"""Write questions.jsonl of the blind626 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids: str) -> str:
    """A pattern that needs every product ID, as whole words, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last
q("first_last", "What's the very first thing done when building a TGS5?", all=["Clamp housing"])
q("first_last", "Which operation closes out the SLB3 routing?", all=["Pull-out test"])
q("first_last", "On the locking tuner gear LKG7, what do we start with?", all=["Mount gear housing"])
q("first_last", "last step on slr4?", all=["Function test"])
q("first_last", "What's the final job before a tuner gear set leaves the bench?", all=["Backlash check"])
q("first_last", "Where does assembly of the strap lock receiver begin?", all=["Load receiver body"])

# product_tools
q("product_tools", "Which tools do I need to have at the bench for TGS5?",
  all=["housing fixture", "shaft guide", "gear press", "grease dispenser", "torque driver", "backlash gauge"])
q("product_tools", "List every tool the SLB3 strap lock button routing calls for.",
  all=["collet fixture", "groove roller", "spring tweezers", "ball placer", "arbor press", "washer jig",
       "torque driver", "pull tester"])
q("product_tools", "I'm stocking the tool cart for the locking tuner gear - what has to be on it?",
  all=["housing fixture", "shaft guide", "gear press", "pin pusher", "torque driver", "thumbwheel key",
       "string tension gauge"])
q("product_tools", "what equipment does the SLR4 receiver need",
  all=["receiver nest", "spring tweezers", "arbor press", "staking punch", "laser marker", "test button gauge"])
q("product_tools", "On LKG7, which tools get used in all the steps that have to be done before the housing is closed?",
  all=["housing fixture", "shaft guide", "gear press", "pin pusher"],
  none=["thumbwheel key", "string tension gauge"])

# product_parts
q("product_parts", "Give me the full parts list for TGS5 with part numbers.",
  ids=["p15780", "p15781", "p15782", "p15783", "p15784", "p15785", "p15787"])
q("product_parts", "Which part numbers go into a strap lock button SLB3?",
  ids=["p15788", "p15789", "p15790", "p15791", "p15792", "p15793"])
q("product_parts", "What parts get used up building one LKG7?",
  ids=["p15794", "p15781", "p15795", "p15796", "p15797", "p15787", "p15785", "p15798"])
q("product_parts", "parts for the strap lock receiver?", ids=["p15786", "p15789", "p15799"])

# before_after
q("before_after", "Before the worm gear can be pressed on in TGS5, which steps have to be finished immediately before it?",
  all=["Press bushing", "Grease gear cavity"], none=["Fit cover plate", "Backlash check"])
q("before_after", "What is step 4 on the tuner gear set waiting for?",
  all=["Clamp housing"], none=["Insert worm shaft", "Press bushing", "Press worm gear"])
q("before_after", "Op 50 on SLB3 - what has to be done directly before it can start?",
  all=["Roll locking groove", "Place locking balls"], none=["Fit felt washer", "Pull-out test"])
q("before_after", "Give me everything that must already be complete before the felt washer goes on an SLB3.",
  all=["Load button blank", "Roll locking groove", "Insert coil spring", "Place locking balls", "Press release plunger"],
  none=["Drive mounting screw", "Pull-out test"])
q("before_after", "What comes right after the locking pin is put in on the LKG7?",
  all=["Close housing"], none=["Mount gear housing", "Press gear wheel"])
q("before_after", "Which LKG7 steps can't start until the worm shaft is in, directly or further down the line?",
  all=["Close housing", "Fit thumbwheel", "Lock test"], none=["Press gear wheel", "Insert locking pin"])
q("before_after", "For the SLR4, which operations all need to be done before the latch guide gets staked?",
  all=["Load receiver body", "Insert latch spring", "Slide in latch"], none=["Mark lot number", "Function test"])

# times (seconds as stored)
q("times", "How long does step 3 on TGS5 take?", pattern=r"\b40\b")
q("times", "What's the time allowed for greasing the gear cavity on the tuner gear set?", pattern=r"\b30\b")
q("times", "Total assembly time for one TGS5?", pattern=r"\b320\b|\b5\s*min(ute)?s?\W{0,5}(and\s*)?20\s*s")
q("times", "How many seconds is the pull-out test on the strap lock button?", pattern=r"\b40\b")
q("times", "what's the total work content of SLB3 in seconds", pattern=r"\b200\b")
q("times", "How long does the SLR4 function test run?", pattern=r"\b120\b|\b2\s*min")
q("times", "Add up all the SLR4 step times for me.", pattern=r"\b255\b|\b4\s*min(ute)?s?\W{0,5}(and\s*)?15\s*s")

# counts
q("counts", "How many steps are in the TGS5 routing?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many operations does the strap lock button go through?", pattern=r"\b8\b|\beight\b")
q("counts", "How many distinct tools does LKG7 call for?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many different parts does the SLR4 use?", pattern=r"\b3\b|\bthree\b")
q("counts", "How many locking balls go into one SLB3?", pattern=r"\b2\b|\btwo\b")
q("counts", "Number of different tools on the tuner gear set?", pattern=r"\b6\b|\bsix\b")

# products_using (whole-word product IDs)
q("products_using", "Which products use the torque driver?", pattern=both("TGS5", "SLB3", "LKG7"), none=["SLR4"])
q("products_using", "Where is the gear press used?", pattern=both("TGS5", "LKG7"), none=["SLB3", "SLR4"])
q("products_using", "Which of our products need the spring tweezers?", pattern=both("SLB3", "SLR4"), none=["TGS5", "LKG7"])
q("products_using", "Which assemblies use part p15789?", pattern=both("SLB3", "SLR4"), none=["TGS5", "LKG7"])
q("products_using", "What products is the worm shaft p15781 fitted in?", pattern=both("TGS5", "LKG7"), none=["SLB3", "SLR4"])
q("products_using", "The arbor press is going out for repair - which products does that hit?",
  pattern=both("SLB3", "SLR4"), none=["TGS5", "LKG7"])

# loose_step
q("loose_step", "On TGS5, which step is the one where the grease goes into the housing?",
  pattern=r"grease gear cavity|\bstep 4\b")
q("loose_step", "In the SLB3 routing, what tool is used where the little balls get set into the side holes?",
  all=["ball placer"])
q("loose_step", "What part number goes in at the LKG7 step where the pin gets pushed down the post?", ids=["p15797"])
q("loose_step", "On the strap lock receiver, which step number is the one where the lot gets lasered on?",
  pattern=r"\b5\b|\bfifth\b")
q("loose_step", "How long does the bit on TGS5 take where the cover goes on and the screws get driven in?",
  pattern=r"\b45\b")
q("loose_step", "SLR4: the step where the guide lips are closed over the slide - what tool does that?",
  all=["staking punch"])

# part_ref
q("part_ref", "What is p15791 for?", all=["locking ball"])
q("part_ref", "How many of p15785 go into a TGS5?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "Where is p15787 used?", all=["cover plate"], pattern=both("TGS5", "LKG7"))
q("part_ref", "what's p15799", all=["latch slide"])
q("part_ref", "Which step fits p15782 on the tuner gear set?", pattern=r"press bushing|\bstep 3\b")

# refuse (the documents do not answer; no part ID in the question)
q("refuse", "What torque are the cover plate screws on the TGS5 tightened to?", refuse=True)
q("refuse", "How long does the lock test on LKG7 take?", refuse=True)
q("refuse", "What's the total assembly time of an LKG7?", refuse=True)
q("refuse", "What pull force is used in the SLR4 function test?", refuse=True)
q("refuse", "Who supplies the coil spring?", refuse=True)
q("refuse", "What colour is the felt washer on the strap lock button?", refuse=True)
q("refuse", "Which revision is the SLB3 routing at?", refuse=True)
q("refuse", "What does it cost to assemble one TGS5?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for row in Q:
            f.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
