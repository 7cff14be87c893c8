"""Write questions.jsonl of the blind623 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_questions.py

Expectations follow the documents in docs/ as `kb show <ID>` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


KIND = {"SVX3": "crossover servo saver", "FST8": "front shock tower", "RST5": "rear shock tower",
        "ASV6": "adjustable servo saver"}


def prods(*yes: str) -> str:
    """A pattern that needs every product in yes, by its ID as a whole word or its full kind, anywhere."""
    return "(?s)" + "".join(rf"(?=.*(?:\b{p}\b|{KIND[p]}))" for p in yes)


def notp(*no: str) -> list[str]:
    """The none rule for products that must not be named: the ID and the full kind."""
    return [x for p in no for x in (p, KIND[p])]


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last
q("first_last", "Name the first operation on the crossover servo saver SVX3.", all=["Load saver arm"])
q("first_last", "What's the very last job on an SVX3 before it leaves the bench?", all=["Check return force"])
q("first_last", "FST8 front shock tower: which operation opens the routing?", all=["Fix tower plate"])
q("first_last", "State the final operation on the front shock tower.", all=["Apply batch label"])
q("first_last", "What does the rear shock tower RST5 instruction finish with?", all=["Final inspection"])
q("first_last", "Where do you start when building an ASV6?", all=["Insert output hub"])

# product_tools
q("product_tools", "List every tool needed to build the crossover servo saver.",
  all=["saver fixture", "arbor press", "horn alignment pin", "spring compressor", "grease syringe",
       "hex driver", "force gauge"])
q("product_tools", "What tooling do I have to lay out at the station for FST8?",
  all=["tower fixture", "arbor press", "thread locker dispenser", "ball stud wrench", "hex driver",
       "height gauge", "label printer"])
q("product_tools", "Name all the tools used on the rear shock tower.",
  all=["tower fixture", "arbor press", "ball stud wrench", "hex driver", "pressure roller", "alignment gauge"])
q("product_tools", "Which tools does the adjustable servo saver ASV6 call for?",
  all=["soft-jaw vice", "grease syringe", "spring compressor", "nut driver", "hex driver", "force gauge"])
q("product_tools", "On the front shock tower one tool is used in two different operations. Which one?",
  all=["hex driver"])

# product_parts
q("product_parts", "Give me the full parts list for SVX3.",
  ids=["p15740", "p15741", "p15742", "p15743", "p15744", "p15745"])
q("product_parts", "Which part numbers go into a front shock tower FST8?",
  ids=["p15744", "p15746", "p15747", "p15748", "p15749", "p15750", "p15751"])
q("product_parts", "List the components of the rear shock tower with their part numbers.",
  ids=["p15744", "p15747", "p15752", "p15753", "p15754", "p15755"])
q("product_parts", "What parts do I need to pick for one adjustable servo saver?",
  ids=["p15742", "p15756", "p15757", "p15758", "p15759"])

# before_after
q("before_after", "What has to be finished right before the spring pack is installed on SVX3?",
  all=["Compress spring pack", "Grease pivot"], none=["Tighten retaining screws", "Check return force"])
q("before_after", "On SVX3, is it OK to grease the pivot before the saver horn is on?", yes=False)
q("before_after", "Which operations must be done before the ball studs are screwed into the FST8 plate?",
  all=["Press threaded inserts", "Apply thread locker"], none=["Mount body posts", "Attach tower brace"])
q("before_after", "FST8: what comes straight after the tower brace is attached?",
  all=["Measure stud height"], none=["Apply batch label"])
q("before_after", "Which FST8 operations directly depend on pressing the threaded inserts?",
  all=["Screw in ball studs", "Mount body posts"], none=["Attach tower brace"])
q("before_after", "Before the foam bumper goes on the rear tower, what needs doing?",
  all=["Press pivot bushings"], none=["Screw in ball studs", "Fit wing stays", "Final inspection"])
q("before_after", "Name every operation that has to be complete before the final inspection of RST5.",
  all=["Mount rear tower", "Press pivot bushings", "Screw in ball studs", "Fit wing stays", "Stick foam bumper"])
q("before_after", "Which step comes next on ASV6 once the spring preload is set?",
  all=["Lock set screws"], none=["Check return force"])

# times
q("times", "How long does step 4 on SVX3 take?", pattern=r"\b90\b|\b1\.5 min")
q("times", "What's the total assembly time for the crossover servo saver?", pattern=r"\b430\b")
q("times", "How many seconds are allowed for pressing the threaded inserts on the front tower?",
  pattern=r"\b50\b")
q("times", "Add up all the ops on FST8 - what total time do you get?", pattern=r"\b320\b")
q("times", "Fill in the blank: checking the return force on the ASV6 takes ____.", pattern=r"\b120\b|\b2 min")
q("times", "State the overall build time of one adjustable servo saver.", pattern=r"\b365\b")
q("times", "How long is op 60 on the front shock tower?", pattern=r"\b70\b")

# counts
q("counts", "How many steps are there in the SVX3 routing?", pattern=r"\b8\b|\beight\b")
q("counts", "Count the operations in the rear shock tower work instruction.", pattern=r"\b6\b|\bsix\b")
q("counts", "How many shock ball studs does one FST8 need?", pattern=r"\b2\b|\btwo\b")
q("counts", "How many different tools are used on the crossover servo saver?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many distinct part numbers are on the FST8 routing?", pattern=r"\b7\b|\bseven\b")
q("counts", "ASV6 uses how many different parts?", pattern=r"\b5\b|\bfive\b")

# products_using
q("products_using", "Which products use the arbor press?", pattern=prods("SVX3", "FST8", "RST5"), none=notp("ASV6"))
q("products_using", "Where is the spring compressor needed - which products?", pattern=prods("SVX3", "ASV6"),
  none=notp("FST8", "RST5"))
q("products_using", "Name the products that part p15744 is built into.", pattern=prods("SVX3", "FST8", "RST5"),
  none=notp("ASV6"))
q("products_using", "List the products that take shock ball studs.", pattern=prods("FST8", "RST5"),
  none=notp("SVX3", "ASV6"))
q("products_using", "Which of our products need the tower fixture?", pattern=prods("FST8", "RST5"),
  none=notp("SVX3", "ASV6"))
q("products_using", "p15742 shows up in which products?", pattern=prods("SVX3", "ASV6"), none=notp("FST8", "RST5"))

# loose_step
q("loose_step", "On SVX3, what tool is used for the bit where the bushings get pushed into the arm?",
  all=["arbor press"])
q("loose_step", "In the front tower routing, which operation is the one where you dab locking compound on the studs?",
  all=["Apply thread locker"])
q("loose_step", "RST5: what do I use to squash the foam pad onto the back of the tower?", all=["pressure roller"])
q("loose_step", "How long should winding the nut down to set the preload take on the ASV6?",
  pattern=r"\b90\b|\b1\.5 min")
q("loose_step", "Which step on the crossover saver is the one where the spring gets squeezed onto its collar?",
  all=["Compress spring pack"])
q("loose_step", "On FST8, which parts go on when the brace gets bolted to the plate?", ids=["p15744", "p15750"])

# part_ref
q("part_ref", "What is p15745?", all=["flanged bushing"])
q("part_ref", "How many p15759 go into one ASV6?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "Tell me what part p15747 is.", all=["ball stud"])
q("part_ref", "Which step of the rear shock tower uses p15753?", all=["Press pivot bushings"])
q("part_ref", "How many of p15744 does the front shock tower take?", pattern=r"\b4\b|\bfour\b")

# refuse
q("refuse", "What torque should the M3 cap screws on SVX3 be tightened to?", refuse=True)
q("refuse", "Which grease type is specified for the ASV6 hub splines?", refuse=True)
q("refuse", "How thick is the carbon plate on the front shock tower?", refuse=True)
q("refuse", "How long does the final inspection of RST5 take?", refuse=True)
q("refuse", "Who supplies the foam bumper for the rear shock tower?", refuse=True)
q("refuse", "What return force in newtons must the crossover servo saver reach?", refuse=True)
q("refuse", "What colour is the ASV6 output hub anodised?", refuse=True)
q("refuse", "How many operators staff the FST8 line?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for row in Q:
            f.write(json.dumps(row, ensure_ascii=False) + "\n")
    cats = {}
    for row in Q:
        cats[row["category"]] = cats.get(row["category"], 0) + 1
    print(len(Q), cats)
