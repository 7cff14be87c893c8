"""Write questions.jsonl of the blind306 held-out set (run from this folder).

Facts from docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

W = lambda x: r"\b" + x + r"\b"  # noqa: E731

Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "What's the very first thing done on the FMR8 mast roller?", all=["Clamp roller shaft"])
q("first_last", "How does the MCA5 chain anchor routing finish up?", all=["Proof load test"])
q("first_last", "Which operation opens the CAB7 instruction?", all=["Clamp anchor bolt"])
q("first_last", "What's the final operation on the MRS3 side roller?", all=["Lubricate roller"])
q("first_last", "For FMR8 and MCA5, what does each one end with?", all=["Grease and spin test", "Proof load test"])
q("first_last", "where do we start on mca5", all=["Fix anchor block"])

# product_tools (5)
q("product_tools", "List every tool the FMR8 roller needs.",
  all=["shaft fixture", "bearing press", "seal press", "circlip pliers", "torque wrench", "grease gun"])
q("product_tools", "What equipment has to be at the station to build an MCA5?",
  all=["anchor fixture", "pillar drill", "hand reamer", "torque wrench", "pin press", "circlip pliers", "load test rig"])
q("product_tools", "Which tools are used on the chain anchor bolt CAB7?",
  all=["bench vice", "clevis spanner", "pin press", "washer tongs", "torque wrench", "paint marker"])
q("product_tools", "tools for the mast side roller MRS3?",
  all=["holding fixture", "bearing press", "roller mandrel", "circlip pliers", "setting gauge", "grease gun"])
q("product_tools", "Which tools do FMR8 and MRS3 have in common?",
  all=["bearing press", "circlip pliers", "grease gun"],
  none=["shaft fixture", "seal press", "torque wrench", "holding fixture", "roller mandrel", "setting gauge"])

# product_parts (4)
q("product_parts", "Give me all the part numbers that go into FMR8.",
  ids=["p10440", "p10441", "p10442", "p10443", "p10444", "p10445"])
q("product_parts", "What parts make up the mast chain anchor MCA5?",
  ids=["p10450", "p10451", "p10452", "p10453", "p10454"])
q("product_parts", "Bill of materials for CAB7, please.",
  ids=["p10454", "p10455", "p10456", "p10457", "p10458"])
q("product_parts", "Which parts does the MRS3 side roller consist of?",
  ids=["p10443", "p10446", "p10447", "p10448"])
q("product_parts", "Which part numbers are common to MCA5 and CAB7?", ids=["p10454"])

# before_after (7)
q("before_after", "On FMR8, what has to be finished before the seal rings can go in?",
  all=["Press inner bearing", "Press outer bearing"], none=["Install retaining rings", "Press on roller tyre",
  "Screw in grease nipple", "Grease and spin test"])
q("before_after", "What comes straight after the anchor pin is fitted on MCA5?",
  all=["Secure cotter pins"], none=["Fit lock nuts", "Proof load test", "Drill pin bore"])
q("before_after", "For MCA5, which steps must be done before we can fit the anchor pin?",
  all=["Ream pin bore", "Insert threaded stud"], none=["Secure cotter pins", "Fit lock nuts", "Proof load test"])
q("before_after", "What directly follows fitting the seal rings on the FMR8?",
  all=["Install retaining rings", "Screw in grease nipple"],
  none=["Press on roller tyre", "Grease and spin test", "Press inner bearing"])
q("before_after", "In CAB7, what's done right before the lock nuts are tightened?",
  all=["Fit spring washers"], none=["Paint lock mark", "Insert clevis pin"])
q("before_after", "Everything that has to happen before the spin test on FMR8 - which operations?",
  all=["Clamp roller shaft", "Press inner bearing", "Press outer bearing", "Fit seal rings",
       "Install retaining rings", "Press on roller tyre", "Screw in grease nipple"])
q("before_after", "MRS3: what's the next step once the retaining ring is on?",
  all=["Adjust eccentric"], none=["Press needle bearing", "Fit side roller"])

# times (7)
q("times", "How long does step 6 of FMR8 take?", pattern=W("90") + r"|1\.5\s*min")
q("times", "Total assembly time for the MCA5 anchor?", pattern=W("305"))
q("times", "How much time is planned for drilling the pin bore on MCA5?", pattern=W("50"))
q("times", "What's the combined work content of FMR8 and MRS3 together?", pattern=W("630") + r"|10\.5\s*min")
q("times", "How long does it take to adjust the eccentric on the side roller?", pattern=W("60") + r"|\b1\s*min")
q("times", "Overall time to build one MRS3?", pattern=W("200"))
q("times", "How many seconds for the FMR8 grease nipple step?", pattern=W("25"))

# counts (6)
q("counts", "How many steps are in the FMR8 routing?", pattern=W("8") + "|eight")
q("counts", "Number of operations on CAB7?", pattern=W("6") + "|six")
q("counts", "How many distinct tools does MCA5 call for?", pattern=W("7") + "|seven")
q("counts", "How many different part numbers are in the MRS3 side roller?", pattern=W("4") + "|four")
q("counts", "Between MCA5 and CAB7, how many steps is that altogether?", pattern=W("14") + "|fourteen")
q("counts", "How many lock nuts does one CAB7 take?", pattern=W("2") + "|two")

# products_using (6)
prods = ["FMR8", "MCA5", "CAB7", "MRS3"]


def using(text, yes):
    pat = "".join(f"(?=.*{W(p)})" for p in yes)
    q("products_using", text, pattern=r"(?s)^" + pat, none=[p for p in prods if p not in yes])


using("Which products need the torque wrench?", ["FMR8", "MCA5", "CAB7"])
using("Where do we use the grease gun?", ["FMR8", "MRS3"])
using("What products is the pin press used for?", ["MCA5", "CAB7"])
using("Which assemblies go through the bearing press?", ["FMR8", "MRS3"])
using("Which products take part p10454?", ["MCA5", "CAB7"])
using("Is the retaining ring p10443 used in more than one product? Which ones?", ["FMR8", "MRS3"])

# loose_step (6)
q("loose_step", "On FMR8, which step is the one where the steel tyre gets pushed over the bearings?",
  all=["Press on roller tyre"])
q("loose_step", "In MCA5, what's the step where the cross hole is sized with a reamer, and which op number is it?",
  all=["Ream pin bore"], pattern=W("30") + "|" + W("3"))
q("loose_step", "The bit on CAB7 where someone paints a line over the nut - what tool does that need?",
  all=["paint marker"])
q("loose_step", "On MRS3, which tool is used when the needle bearing is pushed into the roller?",
  all=["bearing press"])
q("loose_step", "For MCA5, how long does the pull test at proof load take?", pattern=W("90"))
q("loose_step", "Which part goes on when the clevis gets screwed onto the bolt in CAB7?", ids=["p10456"])

# part_ref (5)
q("part_ref", "What is p10444?", all=["tyre"])
q("part_ref", "How many of p10453 does an MCA5 need?", pattern=W("2") + "|two")
q("part_ref", "What is part p10458 and how many go in?", all=["spring washer"], pattern=W("2") + "|two")
q("part_ref", "In which step of MRS3 is p10448 fitted?", all=["Fit side roller"])
q("part_ref", "How many p10441 bearings in total go into one FMR8?", pattern=W("2") + "|two")

# refuse (8)
q("refuse", "What torque are the lock nuts on CAB7 tightened to?", refuse=True)
q("refuse", "How long does it take to assemble a CAB7?", refuse=True)
q("refuse", "Who is the supplier of the FMR8 roller tyre?", refuse=True)
q("refuse", "What proof load in kN is applied during the MCA5 test?", refuse=True)
q("refuse", "What does the eccentric bolt on MRS3 cost?", refuse=True)
q("refuse", "Which grease grade goes into the FMR8?", refuse=True)
q("refuse", "How many MCA5 anchors do we build per shift?", refuse=True)
q("refuse", "What drill diameter is used for the pin bore?", refuse=True)

if __name__ == "__main__":
    out = Path(__file__).resolve().parent / "questions.jsonl"
    out.write_text("".join(json.dumps(x) + "\n" for x in Q))
    from collections import Counter
    print(len(Q), Counter(x["category"] for x in Q))
