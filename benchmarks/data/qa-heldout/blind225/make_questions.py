"""Write questions.jsonl of the blind225 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "What's the very first thing the operator does when building a BFH4 bump feed head?", all=["Place housing shell"])
q("first_last", "Which operation closes out the BFH4 routing?", all=["Spin test"])
q("first_last", "On the HTG8 tip guard, what op starts the job?", all=["Load guard body"])
q("first_last", "What is the last thing done to an HTG8 before it leaves the station?", all=["Final inspection"])
q("first_last", "How does the leaf blower coupling LBC2 assembly begin?", all=["Mount coupling body"])
q("first_last", "Which step finishes the LBC2 coupling?", all=["Leak test"])

# product_tools (5)
q("product_tools", "Can you list every tool I need at the bench to build BFH4?",
  all=["housing fixture", "eyelet press", "spring tweezers", "line winder", "snap fixture", "spin test stand"])
q("product_tools", "Which tools does the HTG8 hedge cutter tip guard call for?",
  all=["guard nest", "rivet nut tool", "snap fixture", "torque driver", "strap tensioner", "label printer", "fit gauge"])
q("product_tools", "I'm setting up a station for LBC2 - what tooling has to be there?",
  all=["housing fixture", "O-ring cone", "arbor press", "snap fixture", "torque driver", "label printer", "leak tester"])
q("product_tools", "Does the BFH4 line head need a torque driver anywhere?", yes=False)
q("product_tools", "Is a label printer used on the tip guard HTG8?", yes=True)

# product_parts (4)
q("product_parts", "What parts go into a BFH4 bump feed head?", ids=["p7280", "p7281", "p7282", "p7283", "p7284", "p7285"])
q("product_parts", "Give me the full parts list for HTG8.", ids=["p7286", "p7287", "p7288", "p7289", "p7290", "p7291", "p7292"])
q("product_parts", "Which part numbers does the leaf blower tube coupling LBC2 consume?",
  ids=["p7290", "p7292", "p7293", "p7294", "p7295", "p7296", "p7297", "p7298"])
q("product_parts", "What is the base part of the HTG8 tip guard?", ids=["p7286"])

# before_after (7)
q("before_after", "On BFH4, what has to be finished before the trimmer line can be wound?",
  all=["Press line eyelets", "Seat line spool"], none=["Snap bump knob", "Spin test"])
q("before_after", "What comes right after the bump spring goes in on BFH4?", all=["Seat line spool"], none=["Spin test", "Snap bump knob"])
q("before_after", "For BFH4, does pressing the eyelets have to happen before the bump knob is snapped on?", yes=True)
q("before_after", "Which ops must be done on HTG8 before op 50, the retaining strap, can start?",
  all=["Clip tip protector", "Mount clamp bracket"], none=["Apply warning label", "Final inspection"])
q("before_after", "What does op 30 on the HTG8 guard, clipping the tip protector, have to wait for?",
  all=["Load guard body"], none=["Set rivet nuts", "Mount clamp bracket", "Fit retaining strap"])
q("before_after", "In the LBC2 instruction, what step follows inserting the O-ring?", all=["Press seal sleeve"], none=["Leak test"])
q("before_after", "What needs to be done on LBC2 before the retaining ring is screwed on?",
  all=["Mount coupling body", "Insert O-ring", "Press seal sleeve", "Fit latch button"], none=["Leak test", "Apply warning label"])

# times (7)
q("times", "How long does winding the line take on BFH4?", pattern=r"\b120\b|\b2 min")
q("times", "What's the time for step 7 of BFH4?", pattern=r"\b90\b|\b1\.5 min")
q("times", "What is the total work content of one BFH4 head?", pattern=r"\b345\b")
q("times", "How many seconds is op 20 on HTG8?", pattern=r"\b60\b")
q("times", "Roughly how long does it take to put the clamp bracket on the HTG8 guard?", pattern=r"\b40\b")
q("times", "Add up all the HTG8 step times for me - what's the total?", pattern=r"\b210\b")
q("times", "How long does step 2 of BFH4 take?", pattern=r"\b45\b")

# counts (6)
q("counts", "How many steps are in the BFH4 routing?", pattern=r"\b(7|seven)\b")
q("counts", "How many different tools does the HTG8 tip guard use?", pattern=r"\b(7|seven)\b")
q("counts", "How many distinct part numbers are on the LBC2 coupling?", pattern=r"\b(8|eight)\b")
q("counts", "How many rivet nuts go into one HTG8?", pattern=r"\b(4|four)\b")
q("counts", "How many M5 screws does the LBC2 retaining ring take?", pattern=r"\b(3|three)\b")
q("counts", "How many operations does the LBC2 instruction list?", pattern=r"\b(7|seven)\b")

# products_using (6)
q("products_using", "Which products need the snap fixture?", all=["BFH4", "HTG8", "LBC2"])
q("products_using", "What products use a torque driver?", pattern=r"(?s)(?=.*\bHTG8\b)(?=.*\bLBC2\b)", none=["BFH4"])
q("products_using", "Where else is the housing fixture used besides the coupling?", pattern=r"\bBFH4\b", none=["HTG8"])
q("products_using", "Which assemblies consume the M5 screws p7290?", pattern=r"(?s)(?=.*\bHTG8\b)(?=.*\bLBC2\b)", none=["BFH4"])
q("products_using", "The warning label p7292 - which products is it on?", pattern=r"(?s)(?=.*\bHTG8\b)(?=.*\bLBC2\b)", none=["BFH4"])
q("products_using", "Which products use the label printer?", pattern=r"(?s)(?=.*\bHTG8\b)(?=.*\bLBC2\b)", none=["BFH4"])

# loose_step (6)
q("loose_step", "On the bump feed head, which step is the one where the little metal eyelets get pushed into the sides?", all=["Press line eyelets"])
q("loose_step", "In LBC2, what's the step where the felt sleeve is pressed in flush?", all=["Press seal sleeve"])
q("loose_step", "Which HTG8 op is the one where the strap gets threaded through?", all=["Fit retaining strap"])
q("loose_step", "On BFH4, what tool is used where the knob clicks on over the spool?", all=["snap fixture"])
q("loose_step", "For the LBC2 coupling, what's the step where they pressurise it and check it holds?", all=["Leak test"])
q("loose_step", "What tool do I use on HTG8 for the bit where the rubber cap goes on the end of the guard?", all=["snap fixture"])

# part_ref (5)
q("part_ref", "What is p7284 used for?", all=["trimmer line"])
q("part_ref", "How many of part p7297 does one LBC2 need?", pattern=r"\b(2|two)\b")
q("part_ref", "Which step on HTG8 uses p7289?", all=["Mount clamp bracket"])
q("part_ref", "What is part p7294?", all=["O-ring"])
q("part_ref", "In which BFH4 step is p7282 fitted?", all=["Insert bump spring"])

# refuse (8)
q("refuse", "What torque should the M5 screws on the HTG8 bracket be tightened to?", refuse=True)
q("refuse", "How long does the leak test on the LBC2 coupling take?", refuse=True)
q("refuse", "What diameter trimmer line goes on the BFH4 spool?", refuse=True)
q("refuse", "Who is the supplier of the LBC2 O-ring?", refuse=True)
q("refuse", "What leak rate is the pass limit for the coupling?", refuse=True)
q("refuse", "What speed does the spin test motor run at for BFH4, in rpm?", refuse=True)
q("refuse", "What is the total assembly time of the LBC2 coupling?", refuse=True)
q("refuse", "How much does one HTG8 tip guard cost to build?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for item in Q:
            f.write(json.dumps(item) + "\n")
    print(len(Q), "questions")
