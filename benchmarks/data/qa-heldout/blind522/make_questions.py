"""Write questions.jsonl of the blind522 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def q(category, question, **expect):
    return {"category": category, "question": question, "expect": expect}


QUESTIONS = [
    # first_last (6)
    q("first_last", "Name the first operation on the oscillating bobbin case OBC6.", all=["Clamp case body"]),
    q("first_last", "What's the very last thing done to a front-loading bobbin case FLB4?", all=["Pack in blister"]),
    q("first_last", "Which operation opens the CPF2 routing sheet?", all=["Load foot sole"]),
    q("first_last", "State the final step when building the pintuck presser foot.", all=["Final inspection"]),
    q("first_last", "cording presser foot - what operation closes the job?", all=["Mark lot code"]),
    q("first_last", "How does the FLB4 job start? Which operation comes first?", all=["Fix case shell"]),
    # product_tools (5)
    q("product_tools", "Name every tool an operator needs for OBC6.",
      all=["case fixture", "spring hook", "torque screwdriver", "tweezers", "riveting press", "tension gauge"]),
    q("product_tools", "Which tools have to be at the bench to put together a front-loading bobbin case?",
      all=["case fixture", "spring hook", "torque screwdriver", "arbor press", "oil pen", "tension gauge",
           "blister sealer"]),
    q("product_tools", "List the tooling used across the whole CPF2 routing.",
      all=["sole nest", "pin press", "tweezers", "spring hook", "torque screwdriver", "snap fixture",
           "hinge gauge", "laser marker"]),
    q("product_tools", "what tools does PNT7 use", all=["sole nest", "pin press", "polishing wheel", "spring hook",
                                                      "snap fixture", "inspection magnifier"]),
    q("product_tools", "Which equipment is called for in the oscillating bobbin case instruction, start to finish?",
      all=["case fixture", "spring hook", "torque screwdriver", "tweezers", "riveting press", "tension gauge"]),
    # product_parts (4)
    q("product_parts", "Give all the part numbers that go into one OBC6.",
      ids=["p14040", "p14041", "p14042", "p14043", "p14044", "p14045", "p14046"]),
    q("product_parts", "Which parts are consumed building the front-loading bobbin case FLB4?",
      ids=["p14047", "p14041", "p14042", "p14048", "p14049", "p14046", "p14058", "p14059"]),
    q("product_parts", "State the complete parts list for the cording presser foot.",
      ids=["p14050", "p14051", "p14052", "p14053", "p14054", "p14055", "p14046", "p14056"]),
    q("product_parts", "What parts do I need to pick for a PNT7?",
      ids=["p14057", "p14051", "p14052", "p14054", "p14056"]),
    # before_after (7)
    q("before_after", "On OBC6, which steps must be finished directly before the thread guide can be mounted?",
      all=["Drive tension screw", "Rivet latch pin"], none=["Thread tension check"]),
    q("before_after", "Once the latch lever is in on the OBC6 case, what is the next step for it?",
      all=["Rivet latch pin"], none=["Fit tension spring", "Drive tension screw", "Thread tension check"]),
    q("before_after", "Which operations have to be done, directly or further back, before the snap-on adapter "
      "goes onto the CPF2 foot?",
      all=["Load foot sole", "Press hinge pin", "Fit cord guides", "Set leaf spring", "Mount cord threader"],
      none=["Swing check", "Mark lot code"]),
    q("before_after", "Does setting the leaf spring on CPF2 have to wait for the cord guides to be fitted?", yes=False),
    q("before_after", "What comes right after polishing the grooves on PNT7?",
      all=["Attach snap-on adapter"], none=["Set leaf spring", "Press hinge pin"]),
    q("before_after", "Name every step that has to be complete before the final inspection of the pintuck foot.",
      all=["Seat grooved sole", "Press hinge pin", "Polish grooves", "Set leaf spring", "Attach snap-on adapter"]),
    q("before_after", "In FLB4, which operation immediately precedes the tension test?",
      all=["Oil latch hinge"], none=["Pack in blister"]),
    # times (7)
    q("times", "How long does step 5 of OBC6 take?", pattern=r"\b60\b|\b1(\.0)? ?min"),
    q("times", "State the total assembly time for the oscillating bobbin case.",
      pattern=r"\b315\b|\b5\.25 ?min|\b5 ?min(utes)? (and )?15"),
    q("times", "What time is allowed for oiling the latch hinge on FLB4?", pattern=r"\b10\b"),
    q("times", "Add up all the step times for FLB4 - what is the total?", pattern=r"\b290\b"),
    q("times", "How much time does op 20 on the cording foot take?", pattern=r"\b30\b"),
    q("times", "What is the total work content of CPF2?", pattern=r"\b240\b|\b4(\.0)? ?min"),
    q("times", "How long should the pull-off tension test on the front-loading case take?",
      pattern=r"\b90\b|\b1\.5 ?min"),
    # counts (6)
    q("counts", "How many steps are there in the OBC6 routing?", pattern=r"\b7\b|\bseven\b"),
    q("counts", "How many operations does the pintuck presser foot instruction list?", pattern=r"\b6\b|\bsix\b"),
    q("counts", "How many different tools does the CPF2 sheet call for?", pattern=r"\b8\b|\beight\b"),
    q("counts", "How many cord guides go into one cording foot?", pattern=r"\b3\b|\bthree\b"),
    q("counts", "Count the distinct part numbers used on FLB4.", pattern=r"\b8\b|\beight\b"),
    q("counts", "How many M2 screws does one oscillating bobbin case take?", pattern=r"\b2\b|\btwo\b"),
    # products_using (6)
    q("products_using", "Which products use the spring hook?", all=["OBC6", "FLB4", "CPF2", "PNT7"]),
    q("products_using", "Name the products that need the torque screwdriver.",
      all=["OBC6", "FLB4", "CPF2"], none=["PNT7"]),
    q("products_using", "On which products is the tension gauge used?", all=["OBC6", "FLB4"], none=["CPF2", "PNT7"]),
    q("products_using", "Which products take the M2 screws p14046?", all=["OBC6", "FLB4", "CPF2"], none=["PNT7"]),
    q("products_using", "Where is the pin press needed - for which products?", all=["CPF2", "PNT7"],
      none=["OBC6", "FLB4"]),
    q("products_using", "Which products get a snap-on adapter fitted?", all=["CPF2", "PNT7"], none=["OBC6", "FLB4"]),
    # loose_step (6)
    q("loose_step", "On OBC6, what tool is used for the bit where the pin gets riveted through the lever?",
      all=["riveting press"]),
    q("loose_step", "FLB4: what tool puts the drop of oil on the hinge?", all=["oil pen"]),
    q("loose_step", "On CPF2, how long does the part where the lot number is lasered onto the shank take?",
      pattern=r"\b45\b"),
    q("loose_step", "PNT7: which tool is used for smoothing the grooves on the underside?", all=["polishing wheel"]),
    q("loose_step", "For the front-loading case, what parts go in when it all gets sealed up in the blister?",
      ids=["p14058", "p14059"]),
    q("loose_step", "On the cording foot, which parts are used where the threader is screwed to the front of the sole?",
      ids=["p14055", "p14046"]),
    # part_ref (5)
    q("part_ref", "What is p14044?", all=["latch pin"]),
    q("part_ref", "How many of p14053 does one CPF2 need?", pattern=r"\b3\b|\bthree\b"),
    q("part_ref", "What is part p14057 and which product is it used in?", all=["grooved sole", "PNT7"]),
    q("part_ref", "In which FLB4 step does p14048 get fitted?", all=["Press latch plate"]),
    q("part_ref", "How many p14046 go into a single FLB4?", pattern=r"\b2\b|\btwo\b"),
    # refuse (8)
    q("refuse", "How long does it take to assemble one pintuck presser foot PNT7?", refuse=True),
    q("refuse", "How long does polishing the grooves on the pintuck foot take?", refuse=True),
    q("refuse", "What torque is the tension screw on OBC6 driven to?", refuse=True),
    q("refuse", "Who supplies the cord threader for the cording foot?", refuse=True),
    q("refuse", "What does a finished FLB4 bobbin case cost?", refuse=True),
    q("refuse", "Name the first operation for the walking foot WLK9.", refuse=True),
    q("refuse", "What material is the CPF2 foot sole made of?", refuse=True),
    q("refuse", "What pull-off force must the FLB4 tension test read to pass?", refuse=True),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for item in QUESTIONS:
            f.write(json.dumps(item, ensure_ascii=False) + "\n")
