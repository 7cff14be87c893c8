"""Write questions.jsonl of the blind432 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_questions.py

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds as
stored). Product answers are checked with whole-word patterns (the ID or the kind).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

PRODUCT = {
    "SWC24": r"\bSWC24\b|swivel stage clip",
    "CFK17": r"\bCFK17\b|coaxial focus knob",
    "LSC58": r"\bLSC58\b|locking stage clip",
    "TFK9": r"\bTFK9\b|tension focus knob",
}


def products(*named):
    """A pattern: every named product appears (ID or kind), no other product does."""
    want = "".join(f"(?=.*(?:{PRODUCT[p]}))" for p in named)
    avoid = "".join(f"(?!.*(?:{PRODUCT[p]}))" for p in PRODUCT if p not in named)
    return {"pattern": f"(?s)^{want}{avoid}"}


def count(n, word):
    return {"pattern": rf"\b{n}\b|\b{word}\b"}


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "When I start a swivel stage clip SWC24 at the bench, what is the first operation I do?",
  all=["Clamp clip arm"])
q("first_last", "Which operation finishes off the coaxial focus knob CFK17 on its routing sheet?",
  all=["Measure turning torque"])
q("first_last", "Could you tell me what the opening step on the locking stage clip LSC58 is?",
  all=["Place clip body"])
q("first_last", "For LSC58, what is the last thing that gets done before the clip is finished?",
  all=["Test lock function"])
q("first_last", "What do I begin with when building the tension focus knob TFK9?",
  all=["Clamp knob body"])
q("first_last", "I'd like to know which operation wraps up the TFK9 work instruction.",
  all=["Check tension torque"])

# product_tools (5)
q("product_tools", "Please list every tool I need to have at hand to build the complete SWC24 swivel clip.",
  all=["holding fixture", "arbor press", "spring tweezers", "pad applicator", "torque screwdriver", "force gauge"])
q("product_tools", "What tools are called for across the whole CFK17 routing, from the first op to the last?",
  all=["knob fixture", "grease syringe", "spindle driver", "washer press", "knob press", "hex key", "torque gauge"],
  none=["arbor press", "pin spanner", "washer tweezers"])
q("product_tools", "Which tools does the locking stage clip LSC58 use over all of its steps?",
  all=["holding fixture", "spring tweezers", "spring hook", "torque screwdriver", "arbor press", "force gauge"])
q("product_tools", "I'm setting up a station for the tension focus knob TFK9. What tooling does the full job need?",
  all=["knob fixture", "grease syringe", "arbor press", "washer tweezers", "pin spanner", "hex key", "torque gauge"],
  none=["knob press", "spindle driver", "washer press"])
q("product_tools", "Which fixture does the coaxial focus knob CFK17 get built in?",
  all=["knob fixture"], none=["holding fixture"])

# product_parts (4)
q("product_parts", "Give me all the part numbers that go into one SWC24 swivel stage clip, please.",
  ids=["p12540", "p12541", "p12542", "p12543", "p12544", "p12545", "p12546"])
q("product_parts", "What parts, with their numbers, do I have to pick for a complete coaxial focus knob CFK17?",
  ids=["p12547", "p12548", "p12549", "p12550", "p12551", "p12552", "p12553"])
q("product_parts", "Which parts make up the locking stage clip LSC58, from the clip body to the release lever?",
  ids=["p12554", "p12555", "p12556", "p12545", "p12546", "p12557"])
q("product_parts", "Can you list the full parts list for TFK9, including the grease?",
  ids=["p12558", "p12548", "p12559", "p12550", "p12553", "p12552"])

# before_after (7)
q("before_after", "On SWC24, which steps have to be completed immediately before step 4, where the pivot pin is driven in?",
  all=["Press pivot bushing", "Insert leaf spring"], none=["Stick tip pad", "Screw clip to block", "Check holding force"])
q("before_after", "Once the tip pad has been stuck on the SWC24 clip in step 5, which step directly depends on it?",
  all=["Screw clip to block"], none=["Drive pivot pin", "Insert leaf spring", "Press pivot bushing"])
q("before_after", "Before op 50 on CFK17, fitting the coarse knob, which operations must be done, counting everything further upstream too?",
  all=["Seat knob hub", "Grease spindle thread", "Turn in fine spindle", "Press friction washers"],
  none=["Tighten set screws", "Press fine knob", "Measure turning torque"])
q("before_after", "After op 10 is done on the CFK17 routing, which operations can follow straight away?",
  all=["Grease spindle thread", "Press friction washers"], none=["Turn in fine spindle", "Fit coarse knob"])
q("before_after", "In LSC58, which steps all need to be complete before the release lever is pressed onto the cam shaft?",
  all=["Place clip body", "Insert locking cam", "Hook torsion spring", "Fasten to mounting block"],
  none=["Test lock function"])
q("before_after", "For TFK9, what comes after step 3, the bearing sleeve pressing, either directly or later down the line?",
  all=["Stack friction washers", "Screw on fine knob", "Lock set screw", "Check tension torque"],
  none=["Grease tension thread", "Clamp knob body"])
q("before_after", "Is it allowed on TFK9 to grease the tension thread only after the fine knob has been screwed on?",
  yes=False)

# times (7)
q("times", "How long is step 4 on the SWC24 swivel clip supposed to take?",
  pattern=r"\b60\b|\b1(\.0)? ?min")
q("times", "What is the total assembly time for one SWC24, adding up all its steps?",
  pattern=r"\b315\b|\b5\.25 ?min")
q("times", "How many seconds are planned for op 30 on CFK17, turning the fine spindle in?",
  pattern=r"\b40\b")
q("times", "Adding up the whole CFK17 routing sheet, what's the total work content?",
  pattern=r"\b255\b|\b4\.25 ?min")
q("times", "How much time is allowed for the lock function test at the end of LSC58?",
  pattern=r"\b120\b|\b2(\.0)? ?min")
q("times", "What does the locking stage clip LSC58 take in total, all six steps together?",
  pattern=r"\b310\b")
q("times", "On SWC24, how long does the holding force measurement with the test slide take?",
  pattern=r"\b90\b|\b1\.5 ?min")

# counts (6)
q("counts", "How many steps are there in the SWC24 routing?", **count(7, "seven"))
q("counts", "How many operations does the CFK17 routing sheet list altogether?", **count(8, "eight"))
q("counts", "How many different part numbers does the locking stage clip LSC58 use?", **count(6, "six"))
q("counts", "Counting each tool once, how many different tools does the tension focus knob TFK9 need?",
  **count(7, "seven"))
q("counts", "How many distinct tools are used for the swivel stage clip SWC24?", **count(6, "six"))
q("counts", "The LSC58 instruction sheet: how many numbered steps are in it?",
  **count(6, "six"))

# products_using (6)
q("products_using", "Which of our products are put in the holding fixture at some point?", **products("SWC24", "LSC58"))
q("products_using", "Which products need the arbor press?", **products("SWC24", "LSC58", "TFK9"))
q("products_using", "The torque gauge is going out for calibration. Which products does that affect?",
  **products("CFK17", "TFK9"))
q("products_using", "Which products use part p12546, the M2 screws?", **products("SWC24", "LSC58"))
q("products_using", "In which products is the fine knob p12553 fitted?", **products("CFK17", "TFK9"))
q("products_using", "We're running low on focus grease. Which products consume it?", **products("CFK17", "TFK9"))

# loose_step (6)
q("loose_step", "On SWC24, which step is the one where the little PTFE pad goes onto the nose of the clip?",
  pattern=r"Stick tip pad|\bstep 5\b")
q("loose_step", "On CFK17, what do I use to put the grease onto the thread of the spindle?",
  all=["grease syringe"])
q("loose_step", "For LSC58, which tool is used when the spring gets hung over the cam and the pin on the body?",
  all=["spring hook"])
q("loose_step", "On the TFK9, when the washers get piled onto the shoulder of the sleeve, how many of them go in?",
  **count(3, "three"))
q("loose_step", "On SWC24, after the bronze bushing has been pushed into the arm eye, which operation comes right after that?",
  all=["Drive pivot pin"], none=["Stick tip pad"])
q("loose_step", "In TFK9, which part number goes in at the step where the knob is screwed down onto the tension thread?",
  ids=["p12553"])

# part_ref (5)
q("part_ref", "What is part p12544 used for?", all=["tip pad"])
q("part_ref", "How many of p12546 go into one swivel stage clip SWC24?", **count(2, "two"))
q("part_ref", "How many pieces of p12550 does a single TFK9 need?", **count(3, "three"))
q("part_ref", "At which step of LSC58 does p12557 get fitted?", all=["Press release lever"])
q("part_ref", "Can you tell me what p12549 is?", all=["fine spindle"])

# refuse (8): the documents do not say
q("refuse", "How long does it take to assemble one tension focus knob TFK9 from start to finish?", refuse=True)
q("refuse", "What tightening torque should the M2 screws on the swivel stage clip get?", refuse=True)
q("refuse", "Which supplier delivers the friction washers for the focus knobs?", refuse=True)
q("refuse", "How long does pressing the bearing sleeve into the TFK9 knob body take?", refuse=True)
q("refuse", "What minimum holding force does the SWC24 have to reach in its final check?", refuse=True)
q("refuse", "What's the cycle time of the laser marking step on the coaxial focus knob?", refuse=True)
q("refuse", "Which grade of focus grease is specified for CFK17?", refuse=True)
q("refuse", "What material is the locking cam of LSC58 made of?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for item in Q:
            f.write(json.dumps(item, ensure_ascii=False) + "\n")
    cats = {}
    for item in Q:
        cats[item["category"]] = cats.get(item["category"], 0) + 1
    print(len(Q), cats)
