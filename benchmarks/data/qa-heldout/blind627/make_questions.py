"""Write questions.jsonl of the blind627 held-out set (run from this folder).

    python make_questions.py

Every expectation follows the committed documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Products are matched as whole words (or their kind), part lists
with `ids`, and before/after questions name the operations that must not appear in `none`.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def has(*alts_per_item: str) -> str:
    """A pattern that needs every item (each a regex alternative) somewhere in the answer."""
    return "(?s)" + "".join(f"(?=.*(?:{a}))" for a in alts_per_item)


CLP = r"\bCLP27\b|clutch lever perch"
BMC = r"\bBMC62\b|front brake master cylinder cap"
HSP = r"\bHSP14\b|hot-start lever perch"
MCC = r"\bMCC35\b|rear brake master cylinder cap"

Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "I've got a fitter on the line who's about to start a batch of CLP27 clutch perches. "
  "Which operation does he open with?", all=["Clamp perch body"])
q("first_last", "Technician building the CLP27 perch asks what the very last thing on the routing is "
  "before the part leaves his bench.", all=["free-play check"])
q("first_last", "Caller from the brake cap cell: on the BMC62 front master cylinder cap, what's step one?",
  all=["Load cap shell"])
q("first_last", "Same caller, BMC62 again. He wants to know which operation closes out the routing.",
  all=["Vacuum leak check"], none=["Apply logo badge"])
q("first_last", "Someone assembling the hot-start perch HSP14 wants to confirm what the final operation is.",
  all=["Hot-start function check"])
q("first_last", "A new starter on the rear cap MCC35 asked me where the job actually begins - "
  "what's the first operation?", all=["Load cap body"])

# product_tools (5)
q("product_tools", "The tool crib is kitting a station for CLP27 tomorrow. Could you list every tool "
  "the clutch lever perch routing calls for?",
  all=["perch fixture", "arbor press", "pin punch", "adjuster wrench", "torque wrench", "hex key",
       "free-play gauge"], none=["cap nest", "spring hook", "cable pull gauge"])
q("product_tools", "Setting up a second BMC62 line. He says he needs the full list of tools for that cap, "
  "start to finish.",
  all=["cap nest", "O-ring pick", "arbor press", "diaphragm pusher", "screw setter", "badge roller",
       "vacuum leak tester"], none=["staking press", "laser marker"])
q("product_tools", "Tech on the HSP14 hot-start perch: what tooling does he need at hand for the whole build?",
  all=["perch fixture", "arbor press", "spring hook", "pin punch", "torque wrench", "hex key",
       "cable pull gauge"], none=["adjuster wrench", "free-play gauge"])
q("product_tools", "For the MCC35 rear brake cap, which tools get used across all the operations?",
  all=["cap nest", "diaphragm pusher", "staking press", "laser marker", "vacuum leak tester"],
  none=["arbor press", "O-ring pick", "screw setter"])
q("product_tools", "Quick one from the HSP14 bench: does that perch need a torque wrench anywhere in the process?",
  yes=True)

# product_parts (4)
q("product_parts", "Stores wants to pick a complete kit for one CLP27. Which part numbers go into it?",
  ids=["p15800", "p15801", "p15802", "p15803", "p15804", "p15805", "p15807", "p15808"])
q("product_parts", "Planner on the phone: give me all the parts that make up a BMC62 cap, with their numbers.",
  ids=["p15810", "p15814", "p15813", "p15811", "p15812", "p15806", "p15816", "p15815"])
q("product_parts", "He's building hot-start perches (HSP14) and asks which components he should have on "
  "the rack for it.", ids=["p15817", "p15801", "p15818", "p15819", "p15803", "p15807", "p15805"])
q("product_parts", "What parts does the MCC35 rear master cylinder cap consist of?",
  ids=["p15809", "p15811", "p15812"])

# before_after (7)
q("before_after", "On CLP27 the fitter is at the pivot nut tightening. He wants to know which steps feed "
  "directly into that one.", all=["Mount lever blade", "cable adjuster"],
  none=["Fit clamp half", "free-play check"])
q("before_after", "CLP27 again: before the clamp half can go on, what all has to be finished, "
  "counting everything upstream and not just the step right before?",
  all=["Clamp perch body", "Press pivot bushing", "Mount lever blade", "cable adjuster", "Tighten pivot nut"],
  none=["free-play check"])
q("before_after", "On the BMC62 cap, the diaphragm plate step - what must be done immediately ahead of it?",
  all=["Press sight window", "Insert diaphragm"],
  none=["Pre-fit cap screws", "logo badge", "Vacuum leak check"])
q("before_after", "BMC62: the operator asks whether he has to wait for the sight window to be pressed "
  "before he puts the rubber diaphragm in.", yes=False)
q("before_after", "Tech on HSP14 says he's ready to mount the hot-start lever. Which operations need to be "
  "done before that one?", all=["Press pivot bushing", "Insert return spring"],
  none=["Tighten pivot bolt", "Fit clamp half", "function check"])
q("before_after", "HSP14: once the return spring is in, what operations still depend on it, right through "
  "to the end of the routing?",
  all=["Mount hot-start lever", "Tighten pivot bolt", "Fit clamp half", "Hot-start function check"],
  none=["Press pivot bushing"])
q("before_after", "She's on MCC35 and has just staked the plate rim. What does she do next?",
  all=["Laser mark"], none=["Insert diaphragm", "Fit diaphragm plate", "Load cap body"])

# times (7)
q("times", "The time-study guy wants the standard time for step 3 of CLP27.", pattern=r"\b60\b|\b1(\.0)? ?min")
q("times", "How long does one CLP27 perch take to build if you add up all the steps?",
  pattern=r"\b300\b|\b5(\.0)? ?min")
q("times", "On the BMC62 routing, what time is allowed for op 60?", pattern=r"\b35\b")
q("times", "Line balancing question: total assembly time for a BMC62 cap, please.", pattern=r"\b205\b")
q("times", "For the BMC62 - the bit at the end where they pull a vacuum on the cap and watch for a drop, "
  "how many seconds is that given?", pattern=r"\b45\b")
q("times", "On MCC35, how long is the operation where the cap rim gets rolled over the plate?",
  pattern=r"\b60\b|\b1(\.0)? ?min")
q("times", "He's asking for the overall work content of one MCC35 rear cap, all operations together.",
  pattern=r"\b190\b")

# counts (6)
q("counts", "How many steps are on the CLP27 clutch perch routing?", pattern=r"\b7\b|\bseven\b")
q("counts", "The crib wants to know how many different tools the BMC62 cap needs.", pattern=r"\b7\b|\bseven\b")
q("counts", "Number of distinct tools used on the MCC35?", pattern=r"\b5\b|\bfive\b")
q("counts", "For HSP14, how many different part numbers are there in the build?", pattern=r"\b7\b|\bseven\b")
q("counts", "Caller wants a quick count: how many operations does the MCC35 rear cap go through?",
  pattern=r"\b6\b|\bsix\b")
q("counts", "How many separate part numbers are listed for the BMC62?", pattern=r"\b8\b|\beight\b")

# products_using (6)
q("products_using", "Maintenance has to take the arbor press down for a day. Which products use it?",
  pattern=has(CLP, BMC, HSP), none=["MCC35", "rear brake master cylinder cap"])
q("products_using", "The vacuum leak tester is out for calibration - which of our products are affected?",
  pattern=has(BMC, MCC), none=["CLP27", "clutch lever perch", "HSP14", "hot-start lever perch"])
q("products_using", "Which products need the torque wrench?", pattern=has(CLP, HSP), none=["BMC62", "front brake master cylinder cap", "MCC35", "rear brake master cylinder cap"])
q("products_using", "Purchasing is short on pivot bushings. He wants to know which products they go into.",
  pattern=has(CLP, HSP), none=["BMC62", "front brake master cylinder cap", "MCC35", "rear brake master cylinder cap"])
q("products_using", "Which assemblies is part p15812 used in?", pattern=has(BMC, MCC), none=["CLP27", "clutch lever perch", "HSP14", "hot-start lever perch"])
q("products_using", "Somebody found a spring hook on the floor. Which product's routing uses a spring hook?",
  pattern=has(HSP), none=["CLP27", "clutch lever perch", "BMC62", "front brake master cylinder cap", "MCC35", "rear brake master cylinder cap"])

# loose_step (6)
q("loose_step", "On CLP27, the bit where they screw the adjuster in and then back it off a couple of turns - "
  "what tool is that done with?", all=["adjuster wrench"])
q("loose_step", "CLP27: for the check where the lever gets pulled all the way through its travel, "
  "what do they measure with?", all=["free-play gauge"])
q("loose_step", "BMC62 - the step where the little seal ring gets stretched into the groove round the window. "
  "Which op number is that?", pattern=r"\b20\b")
q("loose_step", "BMC62: when the screws get pushed through the shell and the washers slipped on, "
  "which parts does he need for that?", ids=["p15806", "p15816"])
q("loose_step", "HSP14 - the part of the job where the spring gets dropped into the plunger bore. "
  "What tool is used there?", all=["spring hook"])
q("loose_step", "On the MCC35 cap, the step where the DOT 4 marking goes onto the face - what machine does that?",
  all=["laser marker"])

# part_ref (5)
q("part_ref", "Someone found a bin labelled p15804 and wants to know what it is.", all=["cable adjuster"])
q("part_ref", "How many of p15805 go into one CLP27?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "On the BMC62, how many p15816 per cap?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "Tech asks in which step of HSP14 part p15818 gets fitted.", all=["Insert return spring"])
q("part_ref", "What is p15809 and which product is it for?", all=["cap body"], pattern=MCC)

# refuse (8)
q("refuse", "Time study again: what's the total build time for one HSP14 hot-start perch?", refuse=True)
q("refuse", "On HSP14, how many seconds are allowed for putting the return spring in?", refuse=True)
q("refuse", "CLP27 fitter wants the tightening torque for the M6 clamp screws.", refuse=True)
q("refuse", "Who is the supplier of the sight window on the BMC62?", refuse=True)
q("refuse", "Finance asks what one MCC35 rear cap costs to make.", refuse=True)
q("refuse", "The HSP14 note says to grease the plunger bore - he wants to know which grease, exactly.",
  refuse=True)
q("refuse", "For the BMC62 leak check, what vacuum level in mbar is the tester supposed to pull?", refuse=True)
q("refuse", "What alloy is the CLP27 perch body forged from?", refuse=True)


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for row in Q:
            f.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
