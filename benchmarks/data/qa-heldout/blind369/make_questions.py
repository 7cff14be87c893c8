"""Write questions.jsonl of the blind369 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID> --json` reads them
(times in seconds as stored). Products: SWR3 (top-hung door roller), SCD9 (soft-close damper),
BGR6 (bottom guide roller), SCA4 (soft-close activator, no times).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids: str) -> str:
    """A pattern that holds when every product ID appears as a whole word, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "What's the very first thing you do when building an SWR3 roller?", all=["Clamp roller bracket"])
q("first_last", "How does the SCD9 routing finish - which op is the last one?", all=["Cycle test"])
q("first_last", "Which step gets the BGR6 assembly going?", all=["Clamp guide housing"])
q("first_last", "last job on the SCA4 activator before it's done?", all=["Trigger check"])
q("first_last", "Where do I start when I put together a soft-close damper SCD9?", all=["Load damper housing"])
q("first_last", "What is the final operation for the bottom guide roller?", all=["Roll test"])

# product_tools (5)
q("product_tools", "Which tools do I need to assemble the SWR3 top roller?",
  all=["bracket fixture", "bearing press", "riveting press", "hex key", "clip pliers", "grease dispenser", "test track"])
q("product_tools", "Can you list all the tooling used on the SCD9 damper line?",
  all=["damper nest", "oil dispenser", "rod press", "spring hook", "slider jig", "snap fixture", "torque driver",
       "damper tester"])
q("product_tools", "What equipment has to be at the station to build BGR6?",
  all=["bracket fixture", "bearing press", "riveting press", "spring plunger", "snap fixture", "test track"],
  none=["hex key", "clip pliers", "grease dispenser"])
q("product_tools", "tools for SCA4, all of them please",
  all=["bracket fixture", "pin press", "buffer pliers", "spring hook", "torque driver", "trigger gauge"])
q("product_tools", "Is a torque driver used anywhere in the BGR6 guide roller assembly?", yes=False)

# product_parts (4)
q("product_parts", "What parts go into the SWR3 roller? I need the full parts list.",
  ids=["p11500", "p11501", "p11502", "p11503", "p11504", "p11505"])
q("product_parts", "Give me every part number that the soft-close damper SCD9 uses.",
  ids=["p11506", "p11507", "p11508", "p11509", "p11510", "p11511", "p11512", "p11513"])
q("product_parts", "Which components are needed for one bottom guide roller BGR6?",
  ids=["p11501", "p11502", "p11503", "p11514", "p11515", "p11516"])
q("product_parts", "What's on the bill of materials for the SCA4 activator?",
  ids=["p11510", "p11513", "p11517", "p11518", "p11519"])

# before_after (7)
q("before_after", "On SWR3, which steps lead directly into attaching the anti-jump clip?",
  all=["Rivet wheel axles", "Fit height adjuster"], none=["Grease axles", "Roll test"])
q("before_after", "For SWR3, what all has to be done, start to finish, before the axles get greased?",
  all=["Clamp roller bracket", "Press wheel bearings", "Rivet wheel axles", "Fit height adjuster",
       "Attach anti-jump clip"], none=["Roll test"])
q("before_after", "Once the wheel bearings are pressed on SWR3, what's the next step?",
  all=["Rivet wheel axles"], none=["Fit height adjuster", "Attach anti-jump clip"])
q("before_after", "What comes straight after op 40 in the SCD9 routing?",
  all=["Fit catch slider"], none=["Insert piston rod", "Fill damper cylinder"])
q("before_after", "Before the damper is mounted into the housing on SCD9, which operations have to be finished? "
  "I mean all of them, not just the one right before.",
  all=["Load damper housing", "Fill damper cylinder", "Insert piston rod", "Hook tension spring", "Fit catch slider"],
  none=["Screw cover plate", "Cycle test"])
q("before_after", "Which SCA4 steps depend on the return spring being hooked in, directly or further down the line?",
  all=["Set mounting screws", "Trigger check"], none=["Press activator pin", "Fit rubber buffer"])
q("before_after", "In BGR6, what do we do just before the snap cover goes on?",
  all=["Insert guide spring"], none=["Rivet wheel axle", "Roll test"])

# times (7)
q("times", "How long does step 3 of SWR3 take?", pattern=r"\b90\b|\b1[.,]5 ?min")
q("times", "What's the total assembly time for one SWR3 roller?", pattern=r"\b330\b|\b5[.,]5 ?min")
q("times", "Roll test on the SWR3 - how many seconds is that?", pattern=r"\b120\b")
q("times", "What time is allowed for op 70 on the SCD9?", pattern=r"\b30\b")
q("times", "Add up all the operations of SCD9 - how long does the whole damper take?", pattern=r"\b185\b")
q("times", "How much time does putting the spring into the BGR6 guide roller take?", pattern=r"\b20\b")
q("times", "total cycle time for the bottom guide roller BGR6?", pattern=r"\b235\b")

# counts (6)
q("counts", "How many steps are in the SWR3 routing?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many different part numbers does the SCD9 damper have?", pattern=r"\b8\b|\beight\b")
q("counts", "Number of operations for BGR6?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many distinct tools does the SCA4 work instruction call for?", pattern=r"\b6\b|\bsix\b")
q("counts", "Counting every single piece (quantities included), how many parts go into one SWR3?",
  pattern=r"\b9\b|\bnine\b")
q("counts", "how many different tools are used to build an SCD9?", pattern=r"\b8\b|\beight\b")

# products_using (6)
q("products_using", "Which products are clamped in the bracket fixture?",
  pattern=products("SWR3", "BGR6", "SCA4"), none=["SCD9"])
q("products_using", "What do we build that needs the torque driver?",
  pattern=products("SCD9", "SCA4"), none=["SWR3", "BGR6"])
q("products_using", "Which assemblies use part p11501?",
  pattern=products("SWR3", "BGR6"), none=["SCD9", "SCA4"])
q("products_using", "Where are the countersunk screws used - which products?",
  pattern=products("SCD9", "SCA4"), none=["SWR3", "BGR6"])
q("products_using", "Which products go through the snap fixture?",
  pattern=products("SCD9", "BGR6"), none=["SWR3", "SCA4"])
q("products_using", "Which of our products get run on the test track?",
  pattern=products("SWR3", "BGR6"), none=["SCD9", "SCA4"])

# loose_step (6)
q("loose_step", "On SWR3, what tool is used for the bit where the clip that stops the door jumping out of the "
  "track goes on?", all=["clip pliers"])
q("loose_step", "Which SCD9 step is the one where the oil goes into the cylinder?", all=["Fill damper cylinder"])
q("loose_step", "What's the part number of the seal that goes in with the piston rod on SCD9?", all=["p11509"])
q("loose_step", "On the bottom guide roller, how long does it take to rivet the wheel into the fork?",
  pattern=r"\b60\b|\b1 ?min")
q("loose_step", "Which tool do I use when the rubber cap goes over the pin head on SCA4?", all=["buffer pliers"])
q("loose_step", "On SCA4, which step is the one where the spring gets hooked between the lug and the lever?",
  all=["Hook return spring"])

# part_ref (5)
q("part_ref", "What is p11515 for?", all=["compression spring", "BGR6"])
q("part_ref", "How many p11503 go into one SWR3?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "what's part p11519?", all=["rubber buffer"])
q("part_ref", "In which step of SCD9 is p11507 used?", all=["Fill damper cylinder"])
q("part_ref", "What is part p11514, and what role does it have in the assembly?", all=["guide housing", "base"])

# refuse (8): the documents do not say; no part ID in the question
q("refuse", "How long does it take to assemble one SCA4 activator?", refuse=True)
q("refuse", "What torque are the cover plate screws on SCD9 tightened to?", refuse=True)
q("refuse", "Who supplies the nylon wheels?", refuse=True)
q("refuse", "What closing time does the SCD9 cycle test have to stay under?", refuse=True)
q("refuse", "How many SWR3 rollers does the line turn out per shift?", refuse=True)
q("refuse", "What material is the BGR6 guide housing made of?", refuse=True)
q("refuse", "What viscosity is the silicone damping oil for SCD9?", refuse=True)
q("refuse", "What's the first step on the SCD7 damper?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
