"""Write questions.jsonl of the blind387 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def q(category, question, **expect):
    return {"category": category, "question": question, "expect": expect}


QUESTIONS = [
    # first_last (6)
    q("first_last", "What's the very first thing done when building an MBK5?", all=["Clamp bracket plate"]),
    q("first_last", "Which operation finishes off the CTS8 tensioner?", all=["Bag tensioner"]),
    q("first_last", "Where does assembly of the MBD2 bracket start?", all=["Mount bracket body"]),
    q("first_last", "what do we end with on the MBD2?", all=["Final inspection"]),
    q("first_last", "First op on the CTR6 routing?", all=["Load base plate"]),
    q("first_last", "Which op closes out the CTR6 routing?", all=["Check ratchet action"]),
    # product_tools (5)
    q("product_tools", "Which tools do I need to build MBK5?",
      all=["bracket fixture", "arbor press", "grease brush", "pin punch", "torque driver", "assembly pliers",
           "pull tester"]),
    q("product_tools", "What tooling goes into assembling the CTS8 chain tensioner?",
      all=["assembly fixture", "spring tweezers", "assembly pliers", "grease brush", "electric screwdriver",
           "chain gauge", "bag sealer"]),
    q("product_tools", "List the tools used on the MBD2, please.",
      all=["assembly fixture", "arbor press", "ring pliers", "torque driver", "cable hook", "assembly pliers"],
      none=["pull tester", "ratchet fixture"]),
    q("product_tools", "I'm setting up a station for CTR6 - what tools should be there?",
      all=["ratchet fixture", "arbor press", "spring hook", "assembly pliers", "torque driver", "chain gauge"]),
    q("product_tools", "Give me every tool the motorized blind bracket needs.",
      all=["bracket fixture", "arbor press", "grease brush", "pin punch", "torque driver", "assembly pliers",
           "pull tester"]),
    # product_parts (4)
    q("product_parts", "What parts make up the MBK5?",
      ids=["p11800", "p11801", "p11802", "p11803", "p11804", "p11805"]),
    q("product_parts", "Which components are needed for one CTS8?",
      ids=["p11806", "p11807", "p11808", "p11809", "p11810", "p11811"]),
    q("product_parts", "Can you give me the bill of materials for the MBD2 bracket?",
      ids=["p11812", "p11813", "p11814", "p11815", "p11816", "p11803"]),
    q("product_parts", "all the parts I have to kit for a CTR6?",
      ids=["p11817", "p11818", "p11819", "p11807", "p11809", "p11811"]),
    # before_after (7)
    q("before_after", "On MBK5, what has to be done right before the cover cap gets snapped on?",
      all=["Insert locking pin", "Fit mounting clip"], none=["Pull-out test"]),
    q("before_after", "Once the motor bushing is pressed into the MBK5 plate, what's the next operation?",
      all=["Grease bushing"], none=["Fit mounting clip"]),
    q("before_after", "Which steps must all be finished before the motor head plate can be fixed on MBD2?",
      all=["Mount bracket body", "Press drive adapter", "Fit damping ring"],
      none=["Route motor cable", "Attach end cap", "Final inspection"]),
    q("before_after", "Straight after the head plate is screwed down on the MBD2, which operations can start?",
      all=["Route motor cable", "Attach end cap"], none=["Final inspection"]),
    q("before_after", "Before I can check the ratchet action on a CTR6, what all has to be completed?",
      all=["Load base plate", "Press pivot pin", "Fit ratchet pawl", "Hook tension spring", "Mount chain guides",
           "Fix guide screws"]),
    q("before_after", "Is it OK to mount the chain guides on the CTR6 before the pivot pin has been pressed in?",
      yes=True),
    q("before_after", "On the CTS8, what's done right after the chain guide is snapped in?",
      all=["Lubricate slider"], none=["Check chain travel", "Bag tensioner"]),
    # times (7)
    q("times", "How long does step 5 of MBK5 take?", pattern=r"\b90\b|\b1\.5 min"),
    q("times", "What's the total assembly time for an MBK5?", pattern=r"\b370\b|\b6:10\b|\b6 min\w* (and )?10 s"),
    q("times", "how much time is allowed for the pull-out test?", pattern=r"\b120\b|\b2 min"),
    q("times", "Total time to build one CTS8?", pattern=r"\b245\b|\b4:05\b|\b4 min\w* (and )?5 s"),
    q("times", "How long does the greasing of the slider take on the CTS8?", pattern=r"\b15\b"),
    q("times", "Standard time for op 50 on the CTR6?", pattern=r"\b75\b|\b1\.25 min"),
    q("times", "What does a CTR6 add up to in assembly time?", pattern=r"\b390\b|\b6\.5 min"),
    # counts (6)
    q("counts", "How many steps are in the CTS8 process?", pattern=r"\b8\b|\beight\b"),
    q("counts", "How many operations does the MBD2 have?", pattern=r"\b7\b|\bseven\b"),
    q("counts", "How many different parts go into the MBK5?", pattern=r"\b6\b|\bsix\b"),
    q("counts", "How many tools does the CTR6 routing call for?", pattern=r"\b6\b|\bsix\b"),
    q("counts", "How many M5 screws does one MBD2 take?", pattern=r"\b4\b|\bfour\b"),
    q("counts", "Number of distinct tools for building a CTS8?", pattern=r"\b7\b|\bseven\b"),
    # products_using (6)
    q("products_using", "Which products use the arbor press?", all=["MBK5", "MBD2", "CTR6"], none=["CTS8"]),
    q("products_using", "Where in our products is the chain gauge used?", all=["CTS8", "CTR6"], none=["MBK5", "MBD2"]),
    q("products_using", "Which products is part p11803 used in?", all=["MBK5", "MBD2"], none=["CTS8", "CTR6"]),
    q("products_using", "What products need the tension spring p11807?", all=["CTS8", "CTR6"], none=["MBK5", "MBD2"]),
    q("products_using", "Which of the products need a grease brush?", all=["MBK5", "CTS8"], none=["MBD2", "CTR6"]),
    q("products_using", "Which products get built on the assembly fixture?", all=["CTS8", "MBD2"],
      none=["MBK5", "CTR6"]),
    # loose_step (6)
    q("loose_step", "On MBK5, what tool do you use for the bit where the pin gets knocked into the bushing?",
      all=["pin punch"]),
    q("loose_step", "In the CTS8 job, which step is the one where the tensioner goes into a bag?",
      all=["Bag tensioner"]),
    q("loose_step", "On the MBD2, what do I use to get the rubber ring over the hub?", all=["ring pliers"]),
    q("loose_step", "For the CTR6, what gets hooked in between the pawl and the base plate?", all=["tension spring"]),
    q("loose_step", "How long does greasing the bushing take on the MBK5?", pattern=r"\b20\b"),
    q("loose_step", "Which MBD2 step is the one where the cable gets clipped into its channel?",
      all=["Route motor cable"]),
    # part_ref (5)
    q("part_ref", "What is p11813?", all=["drive adapter"]),
    q("part_ref", "How many of part p11809 go into a CTR6?", pattern=r"\b2\b|\btwo\b"),
    q("part_ref", "what's p11805 for?", all=["cover cap"]),
    q("part_ref", "Which step installs p11818?", all=["Press pivot pin"]),
    q("part_ref", "What role does p11812 play in the MBD2?", all=["bracket body", "base"]),
    # refuse (8)
    q("refuse", "How long does it take to assemble an MBD2?", refuse=True),
    q("refuse", "What torque do the M5 screws on the MBD2 head plate get tightened to?", refuse=True),
    q("refuse", "Which grease type goes on the CTS8 slider rails?", refuse=True),
    q("refuse", "What pull-out force does the MBK5 locking pin have to hold?", refuse=True),
    q("refuse", "Who supplies the ratchet pawl for the CTR6?", refuse=True),
    q("refuse", "How many seconds does routing the motor cable on the MBD2 take?", refuse=True),
    q("refuse", "How many CTR6 tensioners do we build per shift?", refuse=True),
    q("refuse", "What colour is the cover cap on the MBK5?", refuse=True),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in QUESTIONS:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    print(len(QUESTIONS), "questions")
