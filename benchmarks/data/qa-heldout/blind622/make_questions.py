"""Write questions.jsonl of the blind622 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Product names in patterns are whole words.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids):
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)^" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "RPL6 what is first operation?", all=["Clamp latch housing"])
q("first_last", "With which step the RPL6 latch is finish?", all=["Function test"])
q("first_last", "for the caster brake CLB4, where we start?", all=["Load caster fork"])
q("first_last", "last thing to do on CLB4 please", all=["Brake test"])
q("first_last", "What operation close the work on steer-lock caster SLC8?", all=["Swivel lock check"])
q("first_last", "rrh5 handle - the very first step is which one?", all=["Load handle grip"])

# product_tools (5)
q("product_tools", "Which tools I need for building RPL6?",
  all=["rail fixture", "arbor press", "needle-nose pliers", "spring hook", "button insertion jig",
       "torque driver", "latch test gauge"], none=["grease gun", "circlip pliers"])
q("product_tools", "give me all tool for the central lock caster brake",
  all=["brake fixture", "arbor press", "cam mandrel", "grease gun", "needle-nose pliers", "circlip pliers",
       "torque driver", "brake test rig"], none=["spring hook", "pin punch"])
q("product_tools", "SLC8 tools list?",
  all=["assembly fixture", "grease gun", "pin punch", "spring hook", "circlip pliers", "torque driver",
       "swivel check gauge"], none=["arbor press", "cam mandrel"])
q("product_tools", "what tooling is used on the rail drop handle?",
  all=["handle nest", "button insertion jig", "spring hook", "torque driver", "latch test gauge"],
  none=["arbor press", "grease gun"])
q("product_tools", "For the side rail pivot latch, which tools must be ready at the station?",
  all=["rail fixture", "arbor press", "needle-nose pliers", "spring hook", "button insertion jig",
       "torque driver", "latch test gauge"], none=["handle nest"])

# product_parts (4)
q("product_parts", "What parts go into RPL6, all of them?",
  ids=["p15720", "p15721", "p15722", "p15723", "p15724", "p15725", "p15726"])
q("product_parts", "parts list for clb4",
  ids=["p15727", "p15728", "p15729", "p15730", "p15731", "p15732", "p15733", "p15734"])
q("product_parts", "Which components I must pick for one steer-lock caster?",
  ids=["p15735", "p15731", "p15736", "p15737", "p15733", "p15738", "p15725"])
q("product_parts", "RRH5 is made from which parts?", ids=["p15739", "p15724", "p15723", "p15725"])

# before_after (7)
q("before_after", "On RPL6, what steps are just before the cover plate screwing? only the direct ones",
  all=["Hook return spring", "Insert release button"], none=["Press pivot pin", "Function test"])
q("before_after", "RPL6: everything that must be done already before hooking the return spring, also indirect",
  all=["Clamp latch housing", "Press pivot pin", "Fit latch pawl"],
  none=["Insert release button", "Screw cover plate"])
q("before_after", "In CLB4 must the wheel axle be pressed before the brake cam is inserted?", yes=False)
q("before_after", "clb4 which all steps need to be finished before fit brake shoe can start?",
  all=["Load caster fork", "Press wheel axle", "Insert brake cam", "Grease cam track"],
  none=["Fit retaining ring", "Tighten stem nut"])
q("before_after", "SLC8, the retaining ring step waits directly on which steps?",
  all=["Grease swivel race", "Fit pin spring"], none=["Insert locking pin", "Mount steer pedal"])
q("before_after", "What comes right after clamping the swivel housing on SLC8?",
  all=["Grease swivel race", "Insert locking pin"], none=["Fit pin spring"])
q("before_after", "rrh5 after the release button is inserted, next step is?",
  all=["Fit return spring"], none=["Load handle grip"])

# times (7)
q("times", "how long take step 6 of RPL6?", pattern=r"\b90\b|\b1\.5 ?min")
q("times", "Total time for one RPL6 latch?", pattern=r"\b360\b|\b6 ?min")
q("times", "Op 40 on CLB4, how many seconds?", pattern=r"\b20\b")
q("times", "what is the sum of all times of the caster brake CLB4?", pattern=r"\b270\b|\b4\.5 ?min")
q("times", "Pull test of RRH5 - duration?", pattern=r"\b90\b|\b1\.5 ?min")
q("times", "How much time the whole rail drop handle needs?", pattern=r"\b215\b")
q("times", "on CLB4 the pressing of the axle take how long?", pattern=r"\b45\b")

# counts (6)
q("counts", "How many steps has RPL6?", pattern=r"\b7\b|\bseven\b")
q("counts", "number of operations in CLB4 routing?", pattern=r"\b8\b|\beight\b")
q("counts", "SLC8 use how many different tools?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many different part numbers are in RRH5?", pattern=r"\b4\b|\bfour\b")
q("counts", "count of tools for clb4", pattern=r"\b8\b|\beight\b")
q("counts", "rail drop handle RRH5 have how many steps?", pattern=r"\b5\b|\bfive\b")

# products_using (6)
q("products_using", "Which products are using the torque driver?",
  pattern=products("RPL6", "CLB4", "SLC8", "RRH5"))
q("products_using", "spring hook is needed for what products?",
  pattern=products("RPL6", "SLC8", "RRH5"), none=["CLB4"])
q("products_using", "where do we use the grease gun, which product?",
  pattern=products("CLB4", "SLC8"), none=["RPL6", "RRH5"])
q("products_using", "which products take the M5 button-head screws?",
  pattern=products("RPL6", "SLC8", "RRH5"), none=["CLB4"])
q("products_using", "Retaining ring is in which products?",
  pattern=products("CLB4", "SLC8"), none=["RPL6", "RRH5"])
q("products_using", "the latch test gauge, which products need it?",
  pattern=products("RPL6", "RRH5"), none=["CLB4", "SLC8"])

# loose_step (6)
q("loose_step", "In RPL6 which step is the one where the pin is pushed through the lugs?",
  all=["Press pivot pin"])
q("loose_step", "what tool i need on CLB4 when the ring gets snapped in the groove of the stem?",
  all=["circlip pliers"])
q("loose_step", "SLC8, the step where the pedal is put on with screws, what parts there?",
  ids=["p15738", "p15725"])
q("loose_step", "rrh5 how long is the bit where the grip cover get closed?", pattern=r"\b60\b|\b1 ?min")
q("loose_step", "clb4: the brake shoe is set under the cam in which step?", all=["Fit brake shoe"])
q("loose_step", "RPL6 the check where you push the button ten times, with which tool?",
  all=["latch test gauge"])

# part_ref (5)
q("part_ref", "what is p15730?", all=["brake cam"])
q("part_ref", "How many p15725 go in one SLC8?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "On RRH5 in which step the p15723 is put in?", all=["Fit return spring"])
q("part_ref", "Is p15720 the base part of RPL6?", yes=True)
q("part_ref", "p15738 what part is this and where it is fitted?", all=["steer pedal"])

# refuse (8)
q("refuse", "How long does one SLC8 take in total?", refuse=True)
q("refuse", "How long it takes to drive the locking pin in on SLC8?", refuse=True)
q("refuse", "What torque value for the stem nut on CLB4, in Nm?", refuse=True)
q("refuse", "how heavy is the RPL6 latch when finished?", refuse=True)
q("refuse", "Who is supplier of the tread wheel for the caster brake?", refuse=True)
q("refuse", "what colour has the release button on RPL6?", refuse=True)
q("refuse", "Show me the steps for foot pedal HBX9", refuse=True)
q("refuse", "Who approved revision B of the RPL6 routing?", refuse=True)


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
