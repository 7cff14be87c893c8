"""Write questions.jsonl of the blind609 held-out set (run from this folder).

Expectations follow the committed documents as `kb show <ID> --json` prints them (times in
seconds as stored; products matched as whole words).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

TOOLS = {
    "TVW26": ["stem fixture", "insert press", "air gun", "seal pick", "valve core tool", "leak test tank",
              "cap driver", "inspection lamp"],
    "TVR38": ["bend fixture", "seal pick", "valve core tool", "torque driver", "leak test tank", "cap driver",
              "angle gauge"],
    "HGW52": ["deburring tool", "lint-free cloth", "grip press", "adhesive brush", "air gun", "curing rack",
              "pull gauge"],
    "HGF17": ["grip fixture", "lint-free cloth", "air gun", "grip press", "snap pliers", "pull gauge",
              "label printer"],
}
PARTS = {
    "TVW26": ["p15500", "p15501", "p15502", "p15503", "p15504"],
    "TVR38": ["p15502", "p15504", "p15505", "p15506", "p15507", "p15508"],
    "HGW52": ["p15509", "p15510", "p15511", "p15512", "p15513"],
    "HGF17": ["p15510", "p15514", "p15515", "p15516", "p15517", "p15518"],
}
PRODUCTS = list(TOOLS)


def products(*names):
    """Whole-word look-aheads for the products that must be named; the others go in `none`."""
    pattern = "(?s)" + "".join(rf"(?=.*\b{n.lower()}\b)" for n in names)
    return {"pattern": pattern, "none": [p for p in PRODUCTS if p not in names]}


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "tvw26 - first op?", all=["Load valve body"])
q("first_last", "TVR38 starts with which operation", all=["Clamp elbow body"])
q("first_last", "right angle valve TVR38, what's the final op before it leaves the stn", all=["Check elbow angle"])
q("first_last", "hgw52 what do we kick off with", all=["Deburr handle tube"])
q("first_last", "Last thing done on HGW52??", all=["Pull-off test"])
q("first_last", "closing operation on the foam grip HGF17", all=["Wrap grip label"])

# product_tools (5)
q("product_tools", "full tool list for TVW26", all=TOOLS["TVW26"], none=["torque driver", "angle gauge", "bend fixture"])
q("product_tools", "tvr38 tooling req'd, all ops", all=TOOLS["TVR38"], none=["inspection lamp", "insert press", "stem fixture"])
q("product_tools", "Which tools does HGW52 need at the bench", all=TOOLS["HGW52"], none=["snap pliers", "label printer", "grip fixture"])
q("product_tools", "foam handle grip - what tooling do i need to stage", all=TOOLS["HGF17"], none=["deburring tool", "curing rack", "adhesive brush"])
q("product_tools", "tools for the snap-in tyre valve job?", all=TOOLS["TVW26"], none=["torque driver", "angle gauge"])

# product_parts (4)
q("product_parts", "BOM for tvw26 - every pn pls", ids=PARTS["TVW26"])
q("product_parts", "all parts going into a TVR38, part nos", ids=PARTS["TVR38"])
q("product_parts", "hgw52 parts list", ids=PARTS["HGW52"])
q("product_parts", "what pns do I pick for one HGF17", ids=PARTS["HGF17"])

# before_after (7)
q("before_after", "tvw26 op 50 - what has to be done first", all=["Blow out stem bore", "Fit core seal"],
  none=["Leak test", "Fit dust cap", "Visual inspection"])
q("before_after", "TVR38: once the rim nut is torqued, next op?", all=["Leak test"],
  none=["Clamp elbow body", "Fit rim washers"])
q("before_after", "HGW52 everything upstream of sliding the grip on (incl. indirect)",
  all=["Deburr handle tube", "Clean tube end", "Press end plug", "Apply grip adhesive"],
  none=["Cure adhesive", "Pull-off test"])
q("before_after", "hgf17 what op follows pressing the end cap", all=["Snap collar rings"],
  none=["Fit foam sleeve", "Load handle tube"])
q("before_after", "tvr38 can we leak test before the core is in? y/n", yes=False)
q("before_after", "HGW52 - does the end plug have to be in before the adhesive gets brushed on", yes=True)
q("before_after", "tvw26 ops after leak test, all of them", all=["Fit dust cap", "Visual inspection"],
  none=["Load valve body", "Fit core seal"])

# times (7)
q("times", "TVW26 op 60 time?", pattern=r"\b60\b|\b1(\.0)? ?min")
q("times", "tvw26 total cycle, all ops summed", pattern=r"\b185\b")
q("times", "how long does blowing the chips out of the bore take on tvw26", pattern=r"\b8\b")
q("times", "HGW52 how long is the glue left to cure", pattern=r"\b300\b|\b5(\.0)? ?min")
q("times", "hgw52 total work content in secs", pattern=r"\b585\b|9\.75 ?min|9 min 45")
q("times", "HGF17 step 3 duration", pattern=r"\b120\b|\b2(\.0)? ?min")
q("times", "whole foam grip hgf17, total time?", pattern=r"\b360\b|\b6(\.0)? ?min")

# counts (6)
q("counts", "how many steps on tvr38", pattern=r"\b7\b|\bseven\b")
q("counts", "no. of ops TVW26", pattern=r"\b8\b|\beight\b")
q("counts", "TVR38 - how many different part numbers", pattern=r"\b6\b|\bsix\b")
q("counts", "tool count hgf17", pattern=r"\b7\b|\bseven\b")
q("counts", "How many tools does TVW26 call for", pattern=r"\b8\b|\beight\b")
q("counts", "hgw52 qty of parts", pattern=r"\b5\b|\bfive\b")

# products_using (6)
q("products_using", "which products use the air gun", **products("TVW26", "HGW52", "HGF17"))
q("products_using", "seal pick - used on what", **products("TVW26", "TVR38"))
q("products_using", "pn p15510 goes into which products", **products("HGW52", "HGF17"))
q("products_using", "Dust cap p15504, which products", **products("TVW26", "TVR38"))
q("products_using", "products that need the pull gauge?", **products("HGW52", "HGF17"))
q("products_using", "torque driver is on which product(s)", **products("TVR38"))

# loose_step (6)
q("loose_step", "tvw26 - the check for cuts on the rubber body, which tool", all=["inspection lamp"])
q("loose_step", "TVR38 the step where the washers go over the shank, what tool", all=["seal pick"])
q("loose_step", "hgw52 pn used when the glue goes on the tube", ids=["p15512"])
q("loose_step", "hgf17 which step no. is the one where the foam gets blown open and pushed over the tube",
  pattern=r"\bstep 3\b|fit foam sleeve")
q("loose_step", "tvr38 spinning the hex nut down onto the shank - what tool", all=["torque driver"])
q("loose_step", "HGW52 the 200 N pull check, what do they use for it", all=["pull gauge"])

# part_ref (5)
q("part_ref", "what is p15503", all=["core seal"])
q("part_ref", "how many p15506 on one TVR38", pattern=r"\b2\b|\btwo\b")
q("part_ref", "p15517 qty per hgf17?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "whats p15511 for", all=["end plug"])
q("part_ref", "p15505 - what is it, which product", all=["elbow body", "TVR38"])

# refuse (8): the documents do not say
q("refuse", "torque spec for the dust cap on TVW26?", refuse=True)
q("refuse", "leak test pressure on the TVR38?", refuse=True)
q("refuse", "how long does the TVR38 leak test take", refuse=True)
q("refuse", "cure temp for the grip adhesive, hgw52", refuse=True)
q("refuse", "who supplies the foam sleeve for HGF17", refuse=True)
q("refuse", "hgf17 pull-off test force in N?", refuse=True)
q("refuse", "takt time for the handle line?", refuse=True)
q("refuse", "rim hole dia for tvw26", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for row in Q:
            f.write(json.dumps(row) + "\n")
    print(len(Q), "questions")
