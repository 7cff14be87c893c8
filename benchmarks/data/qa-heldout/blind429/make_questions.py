"""Write questions.jsonl of the blind429 held-out set (run from this folder).

    /path/to/.venv/bin/python make_questions.py

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
Products are matched by whole-word ID or by kind; the other products are under `none` where a
product list is asked for.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

PRODUCTS = {
    "HDL6": "refrigerator door handle",
    "FZH8": "freezer drawer handle",
    "GLB7": "glass shelf bracket",
    "WSB2": "wire shelf bracket",
}


def prod(pid: str) -> str:
    return rf"(\b{pid}\b|{PRODUCTS[pid]})"


def products(*pids: str) -> dict:
    """Every product in pids named (by ID or kind), no other product named."""
    others = [p for p in PRODUCTS if p not in pids]
    return {
        "pattern": "(?s)^" + "".join(f"(?=.*{prod(p)})" for p in pids),
        "none": others + [PRODUCTS[p] for p in others],
    }


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last
q("first_last", "What is the last operation carried out on HDL6?", all=["Pull test"])
q("first_last", "Which operation starts the FZH8 routing?", all=["Load handle profile"])
q("first_last", "What is the final step for the freezer drawer handle?", all=["Final inspection"])
q("first_last", "With which operation does assembly of the glass shelf bracket GLB7 begin?", all=["Load bracket arm"])
q("first_last", "Please state the concluding operation of the GLB7 work instruction.", all=["Load test"],
  none=["Load bracket arm"])
q("first_last", "What is done first when building a WSB2 wire shelf bracket?", all=["Clamp wire frame"])

# product_tools
q("product_tools", "List every tool required to assemble HDL6.",
  all=["handle fixture", "adhesive dispenser", "arbor press", "torque driver", "badge roller", "pull tester"])
q("product_tools", "Which tools does the freezer drawer handle routing call for, across all of its operations?",
  all=["drawer handle fixture", "soft-face mallet", "clip pliers", "spacer jig", "torque driver", "pull tester",
       "feeler gauge"])
q("product_tools", "I need the complete tool list for GLB7, please.",
  all=["riveting nest", "rivet gun", "arbor press", "adhesive dispenser", "torque driver", "load test rig"])
q("product_tools", "What equipment has to be at the WSB2 station? Name each tool.",
  all=["bracket fixture", "rivet gun", "pad applicator", "torque driver", "deburring file", "load test rig"])
q("product_tools", "Is a rivet gun used anywhere in the FZH8 routing?", yes=False)

# product_parts
q("product_parts", "Give me the complete parts list for HDL6, with part numbers.",
  ids=["p12500", "p12501", "p12502", "p12503", "p12504", "p12505", "p12506"])
q("product_parts", "Which part numbers are consumed when the freezer drawer handle FZH8 is assembled?",
  ids=["p12507", "p12502", "p12508", "p12509", "p12519", "p12505"])
q("product_parts", "What parts go into GLB7? Include every part number.",
  ids=["p12510", "p12511", "p12513", "p12512", "p12515", "p12516", "p12514"])
q("product_parts", "Provide the bill of materials for the wire shelf bracket WSB2.",
  ids=["p12517", "p12518", "p12513", "p12512", "p12514"])

# before_after
q("before_after", "On HDL6, which operations feed directly into mounting the standoffs?",
  all=["Press end caps", "Press threaded inserts"], none=["Apply logo badge", "Pull test"])
q("before_after", "Which steps have to be complete, directly or indirectly, before the end caps can be pressed on HDL6?",
  all=["Load handle bar", "Bond grip insert"],
  none=["Press threaded inserts", "Mount standoffs", "Apply logo badge", "Pull test"])
q("before_after", "After op 10 on FZH8 is finished, which operations can start?",
  all=["Clip end caps", "Insert retaining clips"], none=["Pull test", "Final inspection"])
q("before_after", "Does FZH8 require the end caps to be clipped on before the spacers are fitted?", yes=False)
q("before_after", "List everything that must already be done before the mounting plate is fastened on the freezer drawer handle.",
  all=["Load handle profile", "Clip end caps", "Insert retaining clips", "Fit spacers"],
  none=["Pull test", "Final inspection"])
q("before_after", "On GLB7, what is done immediately before the safety latch is screwed on?",
  all=["Bond front stop"], none=["Load test"])
q("before_after", "In the WSB2 routing, which operation comes right after fitting the shelf pads?",
  all=["Deburr wire ends"], none=["Rivet rail hook", "Tighten hook screws"])
q("before_after", "What does the WSB2 load test directly depend on?",
  all=["Tighten hook screws", "Deburr wire ends"])

# times (seconds as stored; minute forms where natural)
q("times", "How long does step 2 of HDL6 take?", pattern=r"\b90\b|1\.5 min")
q("times", "What is the total assembly time for the refrigerator door handle HDL6?", pattern=r"\b420\b|\b7 min")
q("times", "How much time is budgeted for the pull test on HDL6?", pattern=r"\b150\b|2\.5 min")
q("times", "What is the summed time of all GLB7 operations?", pattern=r"\b290\b|4 min(utes)? (and )?50")
q("times", "How long does it take to glue the front stop in place on the glass shelf bracket?",
  pattern=r"\b90\b|1\.5 min")
q("times", "Is the safety latch screwing on GLB7 rated at 45 seconds?", yes=True)
q("times", "Does deburring the wire ends on WSB2 take two minutes?", yes=False)
q("times", "What is the total work content of WSB2?", pattern=r"\b390\b|6\.5 min")

# counts
q("counts", "How many operations make up the FZH8 routing?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many steps are there in the GLB7 work instruction?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many different tools are used on HDL6?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many distinct part numbers does WSB2 use?", pattern=r"\b5\b|\bfive\b")
q("counts", "How many different tools does the freezer drawer handle need?", pattern=r"\b7\b|\bseven\b")
q("counts", "Does the wire shelf bracket routing have six steps?", yes=True)

# products_using
q("products_using", "Which products use a torque driver?", **products("HDL6", "FZH8", "GLB7", "WSB2"))
q("products_using", "Which products need the arbor press?", **products("HDL6", "GLB7"))
q("products_using", "Where is the rivet gun used? Which products?", **products("GLB7", "WSB2"))
q("products_using", "Which products are the end caps p12502 fitted to?", **products("HDL6", "FZH8"))
q("products_using", "In which products do the self-tapping screws p12514 appear?", **products("GLB7", "WSB2"))
q("products_using", "Name the products that go through a pull tester.", **products("HDL6", "FZH8"))

# loose_step
q("loose_step", "Which HDL6 step is the one where the rubber grip gets glued into the channel?",
  all=["Bond grip insert"])
q("loose_step", "On the freezer drawer handle, which operation is it where the clips get pushed into the slots at the back?",
  all=["Insert retaining clips"])
q("loose_step", "In GLB7, what's the name of the step where the little latch goes on under the hook plate?",
  all=["Screw safety latch"])
q("loose_step", "On WSB2, which step covers filing down the sharp wire ends?", all=["Deburr wire ends"])
q("loose_step", "For HDL6, which operation is the one where the badge gets stuck on the front?",
  all=["Apply logo badge"])
q("loose_step", "Which operation of the GLB7 instruction has a test weight hung on the bracket?", all=["Load test"])

# part_ref
q("part_ref", "What is part p12519 used for?", all=["mounting plate"], pattern=prod("FZH8"))
q("part_ref", "How many p12512 pads are fitted on WSB2?", pattern=r"\b4\b|\bfour\b")
q("part_ref", "In which HDL6 operation is p12503 installed?", all=["Press threaded inserts"])
q("part_ref", "What is p12510?", all=["bracket arm"])
q("part_ref", "Is p12513 used in both of the shelf brackets?", yes=True)

# refuse: the documents do not say
q("refuse", "What tightening torque is specified for the M5 screws on HDL6?", refuse=True)
q("refuse", "How long does the pull test on the freezer drawer handle FZH8 take?", refuse=True)
q("refuse", "Who supplies the steel bracket arm for GLB7?", refuse=True)
q("refuse", "What colour is the logo badge on the door handle HDL6?", refuse=True)
q("refuse", "What Shore hardness do the rubber shelf pads on WSB2 have?", refuse=True)
q("refuse", "What revision level is the GLB7 work instruction at?", refuse=True)
q("refuse", "Which brand of adhesive is dosed when the front stop is bonded on GLB7?", refuse=True)
q("refuse", "How many operators are assigned to the WSB2 assembly cell?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
