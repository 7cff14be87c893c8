"""Write questions.jsonl for the held-out set blind95 (written blind, see README.md).

Facts come from docs/data_connector.txt (the paper's connector document, copied unchanged) as the
prose reader stores them (`kb show cmN --json`): document order only, no times, no predecessors
beyond the order of the lines.
"""
import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def only(*products):
    """A pattern: every product named as a whole word, and no other cmN."""
    keep = "|".join(p[2:] for p in products)
    must = "".join(rf"(?=.*\b{p}\b)" for p in products)
    return rf"(?s)^{must}(?!.*\bcm(?!(?:{keep})\b)\d+\b)"


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "what's the very first thing done on cm16?", all=["break off"])
q("first_last", "cm13 - which operation closes it out?", all=["withstand voltage"])
q("first_last", "What do we end cm14 with?", all=["withstand voltage"])
q("first_last", "First op on cm2?", all=["install contact"])
q("first_last", "where does cm1 start", all=["socket part"])
q("first_last", "Last thing that happens to a cm7 before it leaves the bench?", all=["air blow"])

# product_tools (5)
q("product_tools", "What tooling do I need to set out for cm10?", ids=["p68", "p67", "p64"])
q("product_tools", "which tools does the cm17 line use", all=["go/no-go", "test fixture", "DP series"])
q("product_tools", "Equipment list for the cm16 bench please",
  all=["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"])
q("product_tools", "cm13, what tools are involved?", all=["electric screwdriver", "withstand voltage fixture"])
q("product_tools", "For cm8 what press and what inspection tooling do we use?", all=["pneumatic press", "inspection plate"])

# product_parts (4)
q("product_parts", "Give me all the part numbers on cm13.", ids=["p12", "p56", "p2", "p84"])
q("product_parts", "What parts go into cm2? Not the inspection plate, just what ends up in the connector.",
  ids=["p10", "p11", "p52", "p44"])
q("product_parts", "cm6 parts list, leave out the claw check tooling", ids=["p27", "p47", "p58"])
q("product_parts", "Which components are built into cm7, not counting the foolproof fixtures or the claw check tooling?",
  ids=["p29", "p8", "p13"])

# before_after (7) - document order, the only order the document gives
q("before_after", "On cm6, what's the step straight after the snap-fit?", pattern=r"claw check|\bp76\b|quantity and direction|step 6",
  none=["laser marking"])
q("before_after", "what all has to be done on cm7 before the snap-fit?",
  all=["laser marking", "positioning spring", "pre-snap"], none=["post-snap", "air blow"])
q("before_after", "cm2: which step comes right before the laser marking?", all=["press-fit"],
  none=["template", "air blow"])
q("before_after", "Once the fasteners are in on cm13, what's next?", all=["air blow"], none=["snap"])
q("before_after", "Before the TPA insulator goes into cm15, what needs to have happened?",
  all=["laser marking", "positioning claw", "ccd"], none=["air blow"])
q("before_after", "cm4 - is the continuity test done ahead of the withstand voltage test?", yes=True)
q("before_after", "Does cm5 get its laser marking before the template inspection?", yes=False)

# times (7) - the document gives no times at all: refusals
q("times", "How long does the snap-fit take on cm10?", refuse=True)
q("times", "What's the total assembly time for a cm1?", refuse=True)
q("times", "cm18, how many seconds is the continuity test?", refuse=True)
q("times", "how much time is allowed for the claw check after snapping on cm11", refuse=True)
q("times", "cm16 start to finish, how many minutes?", refuse=True)
q("times", "What's the cycle time of step 3 on cm2?", refuse=True)
q("times", "How long should the air blow on cm7 last?", refuse=True)

# counts (6)
q("counts", "How many steps in the cm16 process?", pattern=r"\b28\b")
q("counts", "cm19 has how many operations?", pattern=r"\b23\b")
q("counts", "how many positioning springs go into a cm12", pattern=r"\b14\b")
q("counts", "Total positioning springs on one cm6?", pattern=r"(?<!1 and )(?<!step )\b(4|four)\b")
q("counts", "How many threaded pins does cm13 take?", pattern=r"\b12\b")
q("counts", "number of steps for cm14", pattern=r"\b8\b")

# products_using (6)
q("products_using", "Which connectors need the electric screwdriver?", pattern=only("cm1", "cm13", "cm14"))
q("products_using", "Where do we use foolproof base p67?", pattern=only("cm7", "cm10", "cm11"))
q("products_using", "which products is the claw check tooling p64 used on", pattern=only("cm10", "cm11"))
q("products_using", "Inspection plate p63 - what connectors is that for?", pattern=only("cm8", "cm9"))
q("products_using", "Which connectors get pressed on a hand press?", pattern=only("cm9", "cm16", "cm18", "cm19"))
q("products_using", "What products run through the automation equipment?", pattern=only("cm2", "cm3"))

# loose_step (6)
q("loose_step", "On cm1, when the screws get driven in, what do they use?", all=["electric screwdriver"])
q("loose_step", "cm6, the spring direction check after snapping - which tooling?", pattern=r"\bp76\b")
q("loose_step", "For cm19, when they thread the heat shrink onto the pin head, what size are the tubes?",
  all=["2.5", "10"])
q("loose_step", "what temperature for tinning the wires on cm16", all=["420", "450"])
q("loose_step", "The marking on cm2, how tall are the characters?", all=["1.8"])
q("loose_step", "cm7, at the snap step what clips onto what?", pattern=r"(?s)(?=.*\bp8\b)(?=.*\bp13\b)")

# part_ref (5)
q("part_ref", "what is p17 for", all=["m4", "screw"])
q("part_ref", "How many p29 per cm7?", pattern=r"\b6\b")
q("part_ref", "What's p85?", all=["ccd"])
q("part_ref", "p83 - what is it and which connector uses it?", all=["oil"], pattern=r"\bcm14\b")
q("part_ref", "What are the p72 parts and how many go in?", all=["guide pin"], pattern=r"\b2\b")

# refuse (8) - not in the document; no part ID in the question
q("refuse", "What torque do the M4 screws on cm1 get tightened to?", refuse=True)
q("refuse", "What test voltage is used for the withstand test on cm13?", refuse=True)
q("refuse", "How many operators staff the cm18 line?", refuse=True)
q("refuse", "What text gets laser marked on cm9?", refuse=True)
q("refuse", "What air pressure is the air gun set to on cm7?", refuse=True)
q("refuse", "What's the first step on connector cm20?", refuse=True)
q("refuse", "What press force does the pneumatic press on cm8 apply?", refuse=True)
q("refuse", "Who supplies the positioning springs for cm12?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    counts = {}
    for row in Q:
        counts[row["category"]] = counts.get(row["category"], 0) + 1
    print(len(Q), counts)
