"""Write questions.jsonl of the blind198 held-out set (run from this folder)."""
import json
from pathlib import Path

Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "Morning - quick one: what's the very first thing the operator does on the DCH4 closer body?", all=["Load closer body"])
q("first_last", "On the touch bar TBP8, which operation closes out the build?", all=["Function check"])
q("first_last", "Hi, new starter on the LRT2 cell asks where the job starts. First op?", all=["Load retractor housing"])
q("first_last", "Hi Sam, the closer and the retractor both end with a test - which one exactly? Last operation on DCH4 and on LRT2, please.", all=["Leak test", "Stroke test"])
q("first_last", "We're re-laying out the panic bar station. Which job comes first on TBP8?", all=["Mount base channel"])
q("first_last", "Good afternoon. For the touch bar and the closer body, what is the opening operation of each (TBP8, DCH4)?", all=["Mount base channel", "Load closer body"])

# product_tools (5)
q("product_tools", "Can you list every tool the DCH4 hydraulic closer routing calls for? I'm doing the tooling budget.",
  all=["closer fixture", "piston press", "spring compressor", "seal press", "oil dosing unit", "torque driver", "valve key", "leak tester"])
q("product_tools", "What tools do I need at the bench to build a TBP8 touch bar?",
  all=["assembly fixture", "rubber mallet", "spring hook", "torque driver", "force gauge"])
q("product_tools", "Hello, procurement wants the full tool list for the latch retractor LRT2, please.",
  all=["retractor nest", "grease gun", "slide gauge", "spring hook", "pin press", "torque driver", "force gauge"])
q("product_tools", "Which tool is used on step 4 of the DCH4 routing?", all=["seal press"])
q("product_tools", "On the LRT2, what tool do they use to put the cam lever on?", all=["pin press"])

# product_parts (4)
q("product_parts", "Give me all part numbers that go into one DCH4 closer body.",
  ids=["p7660", "p7661", "p7662", "p7663", "p7664", "p7665", "p7666", "p7667"])
q("product_parts", "Hi - stores is kitting TBP8. Which parts do they need to pick?",
  ids=["p7670", "p7671", "p7672", "p7673", "p7666", "p7674", "p7675"])
q("product_parts", "What's the bill of materials for the latch retractor LRT2?",
  ids=["p7680", "p7687", "p7681", "p7682", "p7683", "p7684", "p7685", "p7686"])
q("product_parts", "Which parts get fitted in the DCH4 end cap step?", ids=["p7665", "p7666"])

# before_after (7)
q("before_after", "On DCH4, what has to be finished before the oil goes in?",
  all=["Fit main spring", "Press shaft seals"], none=["Screw end caps", "Leak test"])
q("before_after", "TBP8: what comes straight after the bell cranks are mounted?",
  all=["Attach latch retractor"], none=["Function check", "Fit return springs"])
q("before_after", "Before we mount the bell cranks on the touch bar, which steps must already be done?",
  all=["Install push pad", "Fit return springs"], none=["Attach latch retractor", "Snap end caps"])
q("before_after", "For LRT2, what step follows greasing the slide track?", all=["Insert slide"], none=["Stroke test"])
q("before_after", "The seal press guy is idle a lot. On DCH4, which step does he actually have to wait for before pressing the shaft seals?",
  all=["Load closer body"], none=["Fit main spring", "Fill hydraulic oil"])
q("before_after", "Audit prep: on TBP8, list everything that has to be done, directly or further up the chain, before the end caps are snapped on.", all=["Mount base channel", "Install push pad", "Fit return springs", "Mount bell cranks", "Attach latch retractor"], none=["Function check"])
q("before_after", "Once the oil is filled on DCH4, what is still left to do after that, all the way to the end?", all=["Screw end caps", "Set valve screws", "Leak test"], none=["Insert piston", "Press shaft seals", "Load closer body"])

# times (7)
q("times", "How long does filling the hydraulic oil take on the DCH4?", pattern=r"\b120\b|\b2 ?min")
q("times", "Hey, what's the total work content of a DCH4 closer body, all steps summed?", pattern=r"\b455\b")
q("times", "Time for step 5 on the LRT2 sheet?? need it for the balance chart", pattern=r"\b40\b")
q("times", "What's the overall assembly time for one latch retractor LRT2?", pattern=r"\b215\b")
q("times", "How many seconds is the leak test on DCH4?", pattern=r"\b90\b")
q("times", "On LRT2, how long is spent hooking the spring in?", pattern=r"\b25\b")
q("times", "Quick check for the line balance: what's the time on DCH4 step 3, the spring fitting?", pattern=r"\b60\b|\b1 ?min")

# counts (6)
q("counts", "Morning! Planning is asking how many steps the DCH4 routing has, can you tell me?", pattern=r"\b8\b|\beight\b")
q("counts", "Number of operations on the TBP8 touch bar?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many M5 screws does one DCH4 need?", pattern=r"\b4\b|\bfour\b")
q("counts", "Hi, how many return springs go into a TBP8?", pattern=r"\b2\b|\btwo\b")
q("counts", "How many distinct tools does the LRT2 instruction use?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many different part numbers are on the DCH4 routing?", pattern=r"\b8\b|\beight\b")

# products_using (6)
q("products_using", "Which of our products need a torque driver?", pattern=r"(?s)(?=.*\bDCH4\b)(?=.*\bTBP8\b)(?=.*\bLRT2\b)")
q("products_using", "Where else is the spring hook used - which products?", pattern=r"(?s)(?=.*\bTBP8\b)(?=.*\bLRT2\b)")
q("products_using", "Which products is the force gauge needed for?", pattern=r"(?s)(?=.*\bTBP8\b)(?=.*\bLRT2\b)")
q("products_using", "We're changing supplier for the M5 screws p7666. Which products are affected?", pattern=r"(?s)(?=.*\bDCH4\b)(?=.*\bTBP8\b)")
q("products_using", "Is the grease gun used on anything besides the latch retractor?", pattern=r"\bLRT2\b", none=["DCH4", "TBP8"])
q("products_using", "Which product uses the oil dosing unit?", pattern=r"\bDCH4\b", none=["TBP8", "LRT2"])

# loose_step (6)
q("loose_step", "On the closer, which step is the one where the seals get pushed into the pinion bores?", all=["Press shaft seals"])
q("loose_step", "TBP8: the bit where you tap the pad in with the mallet - what step is that?", all=["Install push pad"])
q("loose_step", "LRT2 - which step is where the lid gets screwed on?", all=["Screw cover plate"])
q("loose_step", "On DCH4, the part where they tweak the speed valve - which operation is that?", all=["Set valve screws"])
q("loose_step", "Which TBP8 step is the one where the plastic caps get pushed onto the ends?", all=["Snap end caps"])
q("loose_step", "On LRT2, which step puts the slide into its track?", all=["Insert slide"])

# part_ref (5)
q("part_ref", "What is p7664 used for?", all=["oil"])
q("part_ref", "How many of part p7673 go into one touch bar?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "What's p7684?", all=["lever pin"])
q("part_ref", "Which step fits p7672?", all=["Fit return springs"])
q("part_ref", "Hi, how many p7686 per LRT2?", pattern=r"\b2\b|\btwo\b")

# refuse (8)
q("refuse", "Thanks for the sheets. What takt time is the DCH4 line supposed to run at?", refuse=True)
q("refuse", "What torque are the DCH4 end cap screws tightened to?", refuse=True)
q("refuse", "What does the hydraulic oil for the closer cost per litre?", refuse=True)
q("refuse", "How many TBP8 touch bars do we ship per week?", refuse=True)
q("refuse", "Who's the supplier of the LRT2 tension spring?", refuse=True)
q("refuse", "What's the total assembly time for a TBP8?", refuse=True)
q("refuse", "What pull force must the LRT2 stroke test reach to pass?", refuse=True)
q("refuse", "Which grade of aluminium is the touch bar base channel made of?", refuse=True)

Path(__file__).resolve().parent.joinpath("questions.jsonl").write_text(
    "".join(json.dumps(x) + "\n" for x in Q), encoding="utf-8")
print(len(Q))
