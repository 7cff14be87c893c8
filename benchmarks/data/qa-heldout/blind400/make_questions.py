"""Write questions.jsonl of the blind400 held-out set (run from this folder). Facts follow docs/ and `kb show`."""

import json
from pathlib import Path

Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last
q("first_last", "I'm setting up the TPC5 caliper station tomorrow. Which operation does the routing start with?", all=["Load caliper body"])
q("first_last", "Before I sign off a TPC5 caliper, what is the very last thing the routing has us do to it?", all=["Leak test"])
q("first_last", "When a new HBL3 lever comes onto the bench, what's the first job done on it?", all=["Mount lever body"])
q("first_last", "For the HBL3 lever assembly, which operation closes out the sequence?", all=["Function test"])
q("first_last", "I'm laying out kits for the FPC9 four-piston caliper. What operation is performed first?", all=["Load inboard half"])
q("first_last", "Which step finishes off the FPC9 caliper before it leaves the cell?", all=["Leak test"])

# product_tools
q("product_tools", "I need to order a tool board for TPC5. Could you list every tool the whole routing calls for?",
  all=["caliper fixture", "seal pick", "piston press", "torque wrench", "pad tool", "pin punch", "pressure tester"],
  none=["lever tester", "bleed kit", "torque driver", "lever fixture"])
q("product_tools", "What tools will the operator need across all the steps of the HBL3 lever assembly?",
  all=["lever fixture", "seal pick", "piston press", "torque driver", "pin punch", "torque wrench", "bleed kit", "lever tester"],
  none=["caliper fixture", "pressure tester", "pad tool"])
q("product_tools", "We're duplicating the FPC9 station on a second line. Which tools does that caliper's build use?",
  all=["caliper fixture", "seal pick", "piston press", "torque wrench", "pad tool", "pin punch", "pressure tester"],
  none=["lever tester", "bleed kit", "torque driver", "lever fixture"])
q("product_tools", "On TPC5, what tool is used in step 5?", all=["torque wrench"], none=["pad tool", "torque driver"])
q("product_tools", "Our bleed station is being reworked, so I'd like to know: what tool does HBL3 use to fill and bleed the lever?",
  all=["bleed kit"], none=["lever tester"])

# product_parts
q("product_parts", "For the TPC5 bill of materials, which part numbers go into the caliper?",
  ids=["p12020", "p12021", "p12022", "p12023", "p12024", "p12025", "p12026", "p12027", "p12028"])
q("product_parts", "Please give me all the parts that are built into an HBL3 lever, with their numbers.",
  ids=["p12030", "p12031", "p12032", "p12033", "p12034", "p12035", "p12036", "p12037", "p12038", "p12024", "p12025"])
q("product_parts", "I'm checking stock for FPC9. Which parts does its assembly consume?",
  ids=["p12039", "p12021", "p12022", "p12023", "p12029", "p12026", "p12027", "p12028"])
q("product_parts", "What parts are fitted in the banjo fitting step of TPC5?", ids=["p12024", "p12025"])

# before_after
q("before_after", "On TPC5 the pads can't go in too early. Which operations have to be finished immediately before the brake pads are inserted?",
  all=["Fit bleed nipple", "Install banjo fitting"], none=["Leak test", "Fit pad retaining pin"])
q("before_after", "Once the caliper body of TPC5 is loaded in the fixture, which operations can start right after it?",
  all=["Insert piston seals", "Install banjo fitting"], none=["Leak test", "Fit pad retaining pin", "Insert brake pads"])
q("before_after", "To plan the buffer on TPC5: everything that must be done, directly or indirectly, before the pad retaining pin can be fitted?",
  all=["Load caliper body", "Insert piston seals", "Press pistons", "Fit bleed nipple", "Install banjo fitting", "Insert brake pads"],
  none=["Leak test"])
q("before_after", "On FPC9, what has to be completed just before the two caliper halves are joined?",
  all=["Press pistons", "Fit bleed nipple"], none=["Insert brake pads", "Leak test", "Fit pad retaining pin"])
q("before_after", "In the FPC9 instruction, which step directly waits on the bleed nipple being fitted?",
  all=["Join caliper halves"], none=["Insert piston seals", "Press pistons", "Load inboard half"])
q("before_after", "On the HBL3 lever, what comes next after the lever blade has been mounted?",
  all=["Connect hose"], none=["Function test", "Install reservoir cap"])
q("before_after", "Which HBL3 operation is done right before the lever is filled and bled?",
  all=["Connect hose"], none=["Function test", "Mount lever body"])

# times
q("times", "For the line balance I need the total work content of one TPC5 caliper. How long is it altogether?",
  pattern=r"\b375\b|6\.25\s*min|6\s*min(utes)?\s*(and\s*)?15")
q("times", "How much time does pressing the pistons take on TPC5?", pattern=r"\b60\b|\b1\s*min")
q("times", "The TPC5 leak test looks like the bottleneck to me. How long is it supposed to run?", pattern=r"\b120\b|\b2\s*min")
q("times", "If I add up all the HBL3 steps, what total time do I get?", pattern=r"\b335\b")
q("times", "What's the time allowed for step 7 of HBL3?", pattern=r"\b90\b|1\.5\s*min")
q("times", "On the HBL3, how long does the operator get for the part where the reservoir gets its cap screwed on?", pattern=r"\b40\b")
q("times", "How many seconds are planned for mounting the banjo bolt and washers on TPC5?", pattern=r"\b40\b")

# counts
q("counts", "How many steps are there in the TPC5 caliper routing?", pattern=r"\b8\b|\beight\b")
q("counts", "I'm budgeting tools for HBL3. How many different tools does it need in total?", pattern=r"\b8\b|\beight\b")
q("counts", "How many ceramic pistons go into one FPC9 caliper?", pattern=r"\b4\b|\bfour\b")
q("counts", "How many different part numbers appear in the TPC5 routing?", pattern=r"\b9\b|\bnine\b")
q("counts", "Counting each tool once, how many tools does the FPC9 assembly use?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many distinct parts does the HBL3 lever have on its routing?", pattern=r"\b11\b|\beleven\b")

# products_using
q("products_using", "We only have two caliper fixtures in the plant. Which products are built in one?",
  all=["TPC5", "FPC9"], none=["HBL3"])
q("products_using", "Purchasing asked me which of our products consume the crush washers p12025.",
  all=["TPC5", "HBL3"], none=["FPC9"])
q("products_using", "If the seal pick breaks, which products are affected?", all=["TPC5", "HBL3", "FPC9"])
q("products_using", "Which products need the pressure tester somewhere in their assembly?",
  all=["TPC5", "FPC9"], none=["HBL3"])
q("products_using", "The torque driver is going out for calibration. Which products use it?",
  all=["HBL3"], none=["TPC5", "FPC9"])
q("products_using", "Which products are the ceramic pistons p12022 fitted to?", all=["TPC5", "FPC9"], none=["HBL3"])

# loose_step
q("loose_step", "On TPC5, which step is the one where the friction pads get slid in together with their spring?", all=["Insert brake pads"])
q("loose_step", "In HBL3, which operation is the one where the oil goes in and the air bubbles are chased out?", all=["Fill and bleed"])
q("loose_step", "For FPC9, what is the step called where the outboard half is bolted onto the other half?", all=["Join caliper halves"])
q("loose_step", "On TPC5, which step is it where the seals first go into the bores, before any piston is in?", all=["Insert piston seals"])
q("loose_step", "In the HBL3 routing, which step is it where the rubber cup gets put onto the piston?", all=["Fit primary cup"])
q("loose_step", "I keep hearing about the HBL3 step where the lever you actually pull gets put on its pivot. Which step is that?", all=["Mount lever blade"])

# part_ref
q("part_ref", "I found a bin labelled p12027 at the caliper line. What is that part?", all=["pad spring"])
q("part_ref", "How many of p12021 does one FPC9 caliper take?", pattern=r"\b4\b|\bfour\b")
q("part_ref", "At which HBL3 step is p12038 installed?", all=["Mount lever blade"])
q("part_ref", "How many pieces of p12025 go into one HBL3?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "What is part p12039?", all=["inboard caliper half"])

# refuse (no part IDs)
q("refuse", "How long does it take to assemble one FPC9 caliper from start to finish?", refuse=True)
q("refuse", "What torque should the bleed nipple on TPC5 be tightened to?", refuse=True)
q("refuse", "How many millilitres of mineral oil go into an HBL3 lever when it is filled?", refuse=True)
q("refuse", "What cycle time is planned for fitting the bleed nipple on FPC9?", refuse=True)
q("refuse", "Who supplies the ceramic pistons we use in the calipers?", refuse=True)
q("refuse", "How many operators are meant to staff the HBL3 lever line?", refuse=True)
q("refuse", "Are the FPC9 brake pads resin or sintered compound?", refuse=True)
q("refuse", "At what hydraulic pressure is the HBL3 function test run?", refuse=True)

if __name__ == "__main__":
    out = Path(__file__).resolve().parent / "questions.jsonl"
    out.write_text("".join(json.dumps(x) + "\n" for x in Q), encoding="utf-8")
    from collections import Counter
    print(len(Q), Counter(x["category"] for x in Q))
