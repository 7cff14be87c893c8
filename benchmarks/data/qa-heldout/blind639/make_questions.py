"""Write questions.jsonl of the blind639 held-out set (run from this folder).

Every question is written by hand; expectations follow the documents in docs/ as `kb show <ID> --json`
prints them (times in seconds as stored). Products: PSC29 (pivot stage clip, Markdown), FFK43 (fine focus
knob, Excel), LFC31 (leaf stage clip, prose text, document order), VFK25 (vernier focus knob, PDF, no times).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*yes, no=()):
    """A whole-word pattern for every product in yes (any order, across lines) and a none list for no."""
    pat = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in yes)
    e = {"pattern": pat}
    if no:
        e["none"] = list(no)
    return e


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "I've got an installer on the phone who's about to start a batch of PSC29 pivot clips. "
  "What's the very first thing he should do?", all=["Fix base plate"])
q("first_last", "Customer is setting up the fine focus knob FFK43 for the first time and wants to know "
  "which operation the routing starts with.", all=["Mount knob hub"])
q("first_last", "Same FFK43 customer again - once everything else is done, what's the final operation on that knob?",
  all=["Running torque test"])
q("first_last", "A technician building the leaf stage clip LFC31 asks where to begin. Which step opens the job?",
  all=["Place clip body"])
q("first_last", "For the leaf clip LFC31, what does the technician wrap up with at the end?",
  all=["Check clamping force"])
q("first_last", "The installer has the vernier focus knob VFK25 work instruction open but the last page is smudged. "
  "What operation closes out the VFK25?", all=["Torque test"], none=["Running torque test"])

# product_tools (5)
q("product_tools", "Someone is kitting a bench for the PSC29 pivot stage clip. Can you list every tool they'll need for the whole build?",
  all=["holding fixture", "arbor press", "fine tweezers", "torque screwdriver", "nut driver", "force gauge"])
q("product_tools", "Caller wants the complete tool list for assembling an FFK43 fine focus knob, start to finish.",
  all=["spindle fixture", "arbor press", "grease syringe", "spindle driver", "torque screwdriver", "grip expander",
       "torque tester"])
q("product_tools", "Which tools does the LFC31 leaf clip call for? The installer wants to pull them all before starting.",
  all=["holding fixture", "fine tweezers", "torque screwdriver", "bending pliers", "force gauge"])
q("product_tools", "An installer is moving the VFK25 vernier knob build to a new station - what tooling does the "
  "whole VFK25 process use?",
  all=["spindle fixture", "arbor press", "scale roller", "grease syringe", "spindle driver", "torque screwdriver",
       "torque tester"])
q("product_tools", "Quick one from a customer: do they need an arbor press anywhere on the LFC31 leaf stage clip?",
  yes=False)

# product_parts (4)
q("product_parts", "The stores clerk is picking parts for one PSC29 pivot stage clip. Which part numbers go into it?",
  ids=["p16000", "p16001", "p16002", "p16003", "p16004", "p16005", "p16006", "p16007"])
q("product_parts", "For a single FFK43 fine focus knob, what are all the parts on the routing? Part numbers please.",
  ids=["p16010", "p16011", "p16012", "p16013", "p16014", "p16015", "p16016", "p16017"])
q("product_parts", "Installer wants a parts list for the leaf stage clip LFC31 - every part number that's used.",
  ids=["p16004", "p16006", "p16008", "p16009"])
q("product_parts", "We're preparing kits for the VFK25. Which parts does one vernier focus knob need?",
  ids=["p16011", "p16012", "p16013", "p16015", "p16016", "p16018", "p16019"])

# before_after (7)
q("before_after", "On the PSC29, the installer is ready to push the rubber cap onto the arm. Which operations have to be "
  "finished immediately before that one?", all=["Fit spring arm", "Fit thumb nut"],
  none=["Screw mounting bracket", "Check clamping force"])
q("before_after", "PSC29 again: before the knurled thumb nut can go on, what all has to be done already, counting "
  "everything upstream?", all=["Fix base plate", "Screw mounting bracket"],
  none=["Press pivot pin", "Fit spring arm", "Push on tip cap"])
q("before_after", "A fitter on the FFK43 line wants to fit the graduated ring while a colleague is still putting the "
  "spindle in. Does fitting the graduated ring have to wait until the fine spindle is in?", yes=False)
q("before_after", "For FFK43 op 60, the knob cap, what are the operations that feed straight into it?",
  all=["Insert fine spindle", "Fit graduated ring"], none=["Fit rubber grip", "Running torque test"])
q("before_after", "The FFK43 fitter asks: what has to happen, all the way back to the start, before the fine spindle "
  "gets screwed in?", all=["Mount knob hub", "Press bearing bush", "Grease spindle thread"],
  none=["Fit graduated ring", "Fix knob cap"])
q("before_after", "On the VFK25 vernier knob, once the scale foil has been rolled on, which operation comes next?",
  all=["Fix knob cap"], none=["Grease spindle"])
q("before_after", "Leaf clip LFC31: the tip cap is on. What's the next job after that?",
  all=["Set spring preload"], none=["Screw leaf spring", "Check clamping force"])

# times (7)
q("times", "How long should step 4 on the PSC29 pivot clip take? The installer thinks they're too slow on it.",
  pattern=r"\b90\b|\b1\.5\s*min")
q("times", "What's the total assembly time for one PSC29, adding up all the steps?", pattern=r"\b390\b|\b6\.5\s*min")
q("times", "Customer says checking the clip force at the end of the PSC29 feels long - what time is allowed for it?",
  pattern=r"\b120\b|\b2\s*min")
q("times", "On the FFK43 routing, what's the standard time for op 50?", pattern=r"\b30\b")
q("times", "Add it all up for me: how much work time is in one FFK43 fine focus knob?", pattern=r"\b270\b|\b4\.5\s*min")
q("times", "For the LFC31, how long is the bit where they bend the leaf spring to get its preload?", pattern=r"\b40\b")
q("times", "What's the whole cycle time for the leaf stage clip LFC31, all steps together?",
  pattern=r"\b255\b|\b4\.25\s*min")

# counts (6)
q("counts", "How many steps are there in the PSC29 pivot stage clip routing?", pattern=r"\b(7|seven)\b")
q("counts", "The FFK43 fine focus knob sheet - how many operations does it have in total?", pattern=r"\b(8|eight)\b")
q("counts", "Caller is counting steps on the leaf clip LFC31 write-up. How many are there?", pattern=r"\b(6|six)\b")
q("counts", "How many different tools does the VFK25 build use?", pattern=r"\b(7|seven)\b")
q("counts", "Stores asked how many different part numbers one PSC29 pivot clip takes.", pattern=r"\b(8|eight)\b")
q("counts", "When the knob cap goes on the FFK43, how many set screws does the installer need?", pattern=r"\b(2|two)\b")

# products_using (6)
q("products_using", "We're recalibrating our torque screwdrivers next week. Which products will that hold up?",
  **products("PSC29", "FFK43", "LFC31", "VFK25"))
q("products_using", "The arbor press is going in for repair - which of our products need it?",
  **products("PSC29", "FFK43", "VFK25", no=["LFC31"]))
q("products_using", "Our only force gauge is out for calibration. Which builds use the force gauge?", **products("PSC29", "LFC31", no=["FFK43", "VFK25"]))
q("products_using", "Purchasing is short on part p16004. Which of our products is it used in?",
  **products("PSC29", "LFC31", no=["FFK43", "VFK25"]))
q("products_using", "An installer wants to know which products use the bearing bush p16011.",
  **products("FFK43", "VFK25", no=["PSC29", "LFC31"]))
q("products_using", "The rubber tip caps are on backorder. Which assemblies use them?",
  **products("PSC29", "LFC31", no=["FFK43", "VFK25"]))

# loose_step (6)
q("loose_step", "PSC29 question: for the part where the washers and the arm are slid onto the pin, which parts are used?",
  ids=["p16002", "p16003"])
q("loose_step", "On the pivot clip PSC29, when the thumb nut gets run onto the stud, what tool is it done with?",
  all=["nut driver"])
q("loose_step", "FFK43: the operation where the rubber grip gets stretched over the cap - what op number is that?",
  pattern=r"\b70\b|\bstep\s*7\b")
q("loose_step", "On the leaf clip LFC31, when the screws are driven through the spring into the body, what tool do they use?",
  all=["torque screwdriver"])
q("loose_step", "For the VFK25, the bit where the scale foil is wrapped round the skirt of the knob - which tool is that?",
  all=["scale roller"])
q("loose_step", "Which step number on the VFK25 is the one where the spindle gets screwed into the bush?",
  all=["Insert fine spindle"], pattern=r"\b5\b")

# part_ref (5)
q("part_ref", "An installer found a bag labelled p16014 on the bench. What is that part and where does it go?",
  all=["graduated scale ring"], pattern=r"\bFFK43\b|Fit graduated ring")
q("part_ref", "How many of part p16003 go into one PSC29?", pattern=r"\b(2|two)\b")
q("part_ref", "Someone in goods-in is asking about a reel labelled p16018. What part is that?", all=["vernier scale foil"])
q("part_ref", "Customer asks which operation uses part p16009.", all=["Lay leaf spring"])
q("part_ref", "An installer has a handful of p16005 left over. What is that part used for?", all=["thumb nut"])

# refuse (8): the documents do not answer these
q("refuse", "On the VFK25 vernier knob, how long is the greasing step supposed to take?", refuse=True)
q("refuse", "What's the total build time for one VFK25?", refuse=True)
q("refuse", "What torque should the set screws on the FFK43 knob cap be tightened to?", refuse=True)
q("refuse", "For the PSC29 clamping force check, what force reading counts as a pass?", refuse=True)
q("refuse", "A customer is asking for the tool list of the FFK44 focus knob. What tools does it need?", refuse=True)
q("refuse", "Who is the supplier for the rubber tip caps?", refuse=True)
q("refuse", "What material is the pivot pin on the PSC29 made of?", refuse=True)
q("refuse", "On the LFC31, what angle should the leaf spring be bent to for the preload?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for item in Q:
            f.write(json.dumps(item, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(x["category"] for x in Q)))
