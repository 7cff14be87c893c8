"""Write questions.jsonl of the blind12 held-out set (run from this folder: python make_questions.py).

Every expectation follows the committed documents in docs/ (times in seconds, as the knowledge
base stores them). Expect keys are those of HELDOUT_RULES in assemplanner/bench/qa.py.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

OCH4_PARTS = [f"p30{n:02d}" for n in range(1, 13)]                      # p3001-p3012
MXT7_PARTS = [f"p30{n:02d}" for n in range(20, 30)]                     # p3020-p3029
NST2_PARTS = [f"p30{n:02d}" for n in range(40, 52)] + ["p3006"]         # p3040-p3051 + shared screw
SHV5_PARTS = [f"p30{n:02d}" for n in range(60, 71)] + ["p3022"]         # p3060-p3070 + shared O-ring

OCH4_TOOLS = ["rubber mallet", "hex key", "cordless screwdriver"]
MXT7_TOOLS = ["tap body fixture", "open-end spanner", "aerator key", "flat-blade screwdriver", "leak test bench"]
NST2_TOOLS = ["rubber mallet", "flat-blade screwdriver", "tack hammer", "hex key", "electric screwdriver"]
SHV5_TOOLS = ["soft-jaw vice", "cartridge insertion tool", "torque wrench", "arbor press", "open-end spanner",
              "Torx driver", "test rig"]

PRODUCTS = ["OCH4", "MXT7", "NST2", "SHV5"]


def others(*keep):
    return [p for p in PRODUCTS if p not in keep]


def step(name, number, code=None):
    """A pattern accepting the operation name, the step number or the op code."""
    alts = [name, rf"\bstep #?{number}\b"]
    if code is not None:
        alts.append(rf"\bop\.? ?{code}\b")
    return "|".join(alts)


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (7)
q("first_last", "what's the first op on the mixer tap MXT7?", all=["Mount tap body"])
q("first_last", "Last step for SHV5?", all=["Final leak test"])
q("first_last", "how does the office chair build end - which operation is the last one?", all=["Function check"])
q("first_last", "NST2: what do we start with?", all=["Lay out side panel"])
q("first_last", "final operation on the bedside table?", all=["Fit drawer"])
q("first_last", "Which step kicks off the shower valve assembly?", all=["Clamp valve body"])
q("first_last", "mxt7 - what's the closing operation?", all=["Leak test"])

# product_tools (6)
q("product_tools", "What tools do I need for OCH4?", all=OCH4_TOOLS, none=["electric screwdriver", "flat-blade"])
q("product_tools", "tooling list for the mixer tap?", all=MXT7_TOOLS, none=["Torx", "hex key"])
q("product_tools", "which tools are used on the bedside table NST2?", all=NST2_TOOLS, none=["cordless", "Torx"])
q("product_tools", "SHV5 — what tools does the station need?", all=SHV5_TOOLS, none=["hex key", "rubber mallet"])
q("product_tools", "what tool is used for op 50 on MXT7?", all=["flat-blade screwdriver"], none=["open-end spanner"])
q("product_tools", "tool for step 8 of the chair?", all=["rubber mallet"], none=["hex key", "cordless"])

# product_parts (5)
q("product_parts", "List all part numbers for OCH4", ids=OCH4_PARTS)
q("product_parts", "which parts go into the mixer tap?", ids=MXT7_PARTS)
q("product_parts", "BOM for NST2?", ids=NST2_PARTS)
q("product_parts", "parts list SHV5 pls", ids=SHV5_PARTS)
q("product_parts", "what parts are fitted in step 3 of the bedside table?", ids=["p3042", "p3043", "p3044"])

# before_after (9)
q("before_after", "What comes right after op 40 on OCH4?",
  all=["Attach backrest bracket", "Fit armrests"], none=["Mount backrest", "Join seat to base"])
q("before_after", "Join seat to base on OCH4 — which ops have to be done before it, directly or indirectly?",
  all=["Prepare base", "Insert castors", "Fit gas lift", "Mount tilt mechanism", "Attach backrest bracket",
       "Fit armrests", "Mount backrest"], none=["Function check"])
q("before_after", "what's directly before op 80 on the mixer tap?",
  all=["Fit aerator", "Press in indicator cap", "Connect supply hoses"],
  none=["Fit lever handle", "Tighten cartridge nut"])
q("before_after", "MXT7: after Insert cartridge, what's the next step?",
  all=["Tighten cartridge nut"], none=["Fit lever handle", "Press in indicator cap"])
q("before_after", "SHV5 step 4 - what does it wait on?",
  all=["Insert thermostatic cartridge", "Insert flow cartridge"], none=["Clamp valve body", "Press in check valves"])
q("before_after", "which steps come after step 4 on the shower valve, all the way to the end?",
  all=["Fit temperature handle", "Fit flow handle", "Calibrate temperature", "Final leak test"],
  none=["Mount inlet elbows", "Press in check valves"])
q("before_after", "on NST2 what's the step after Nail back panel?",
  all=["Screw on legs"], none=["Install drawer runners", "Fit drawer"])
q("before_after", "what comes b4 step 7 on the bedside table?",
  all=["Screw on legs"], none=["Nail back panel", "Fit drawer"])
q("before_after", "SHV5: which steps depend on the check valves being pressed in, directly or indirectly?",
  all=["Mount inlet elbows", "Calibrate temperature", "Final leak test"],
  none=["Fit temperature handle", "Fit flow handle", "Tighten retaining nuts"])

# times (9)
q("times", "how long does op 60 take on the office chair?", pattern=r"\b120\b")
q("times", "Time for Mount tilt mechanism on OCH4?", pattern=r"\b90\b")
q("times", "total assembly time for the chair?", pattern=r"\b485\b")
q("times", "how long is step #5 on MXT7?", pattern=r"\b30\b")
q("times", "How many seconds is Fit aerator on mxt7?", pattern=r"\b12\b")
q("times", "total time MXT7?", pattern=r"\b265\b")
q("times", "SHV5 step 9: how long?", pattern=r"\b180\b")
q("times", "how long does the flow cartridge insertion take on the shower valve?", pattern=r"\b75\b")
q("times", "What's the total work content of SHV5 in seconds?", pattern=r"\b825\b")

# counts (7)
q("counts", "How many steps in OCH4?", pattern=r"\b9\b.*(steps|operations|ops)")
q("counts", "# of different part numbers on the mixer tap?", pattern=r"\b10\b.*(parts|part numbers|components)")
q("counts", "how many different tools does SHV5 need?", pattern=r"\b7\b.*(tools|tooling)")
q("counts", "how many ops on the bedside table?", pattern=r"\b8\b.*(steps|operations|ops)")
q("counts", "how many distinct part numbers in NST2?", pattern=r"\b13\b.*(parts|part numbers|components)")
q("counts", "how many tools for the office chair?", pattern=r"\b3\b.*(tools|tooling)")
q("counts", "How many castors go on the chair?", pattern=r"\b5\b")

# products_using (8)
q("products_using", "which products use the hex key?", all=["OCH4", "NST2"], none=others("OCH4", "NST2"))
q("products_using", "which products use part p3006?", all=["OCH4", "NST2"], none=others("OCH4", "NST2"))
q("products_using", "what products need an open-end spanner?", all=["MXT7", "SHV5"], none=others("MXT7", "SHV5"))
q("products_using", "which products is the rubber mallet used on?", all=["OCH4", "NST2"], none=others("OCH4", "NST2"))
q("products_using", "P3022 O-rings - which products fit them?", all=["MXT7", "SHV5"], none=others("MXT7", "SHV5"))
q("products_using", "which products are assembled w/ a flat-blade screwdriver?", all=["MXT7", "NST2"],
  none=others("MXT7", "NST2"))
q("products_using", "what uses the torque wrench?", all=["SHV5"], none=others("SHV5"))
q("products_using", "which assemblies need the tack hammer?", all=["NST2"], none=others("NST2"))

# loose_step (7)
q("loose_step", "where do the castors go on in the chair build?", pattern=step("Insert castors", 2, 20))
q("loose_step", "which step handles the grub screw on MXT7?", pattern=step("Fit lever handle", 5, 50))
q("loose_step", "when do the panel pins go in on the bedside table?", pattern=step("Nail back panel", 5))
q("loose_step", "SHV5: where does the PTFE tape come in?", pattern=step("Mount inlet elbows", 6))
q("loose_step", "which op does the hose hookup on the mixer tap?", pattern=step("Connect supply hoses", 7, 70))
q("loose_step", "when are the legs attached to NST2?", pattern=step("Screw on legs", 6))
q("loose_step", "where does the safety button get fitted on SHV5?", pattern=step("Fit temperature handle", 7))

# part_ref (6)
q("part_ref", "what is p3005?", all=["tilt mechanism"])
q("part_ref", "P3064 - what's that and where is it used?", all=["check valve", "SHV5"])
q("part_ref", "what does part p3047 go into?", all=["NST2"])
q("part_ref", "which step uses P3027?", pattern=step("Press in indicator cap", 6, 60))
q("part_ref", "what is part p3044?", all=["cam lock"])
q("part_ref", "what's p3011?", all=["knob"])

# refuse (9): not stated in the documents; no part ID in any of them
q("refuse", "What torque do the retaining nuts on SHV5 get tightened to?", refuse=True)
q("refuse", "what colour is the lever handle on the mixer tap?", refuse=True)
q("refuse", "who supplies the gas lift cylinder for OCH4?", refuse=True)
q("refuse", "what's the unit cost of the bedside table?", refuse=True)
q("refuse", "How long does it take to assemble the bedside table NST2?", refuse=True)
q("refuse", "what's the first step of the bar stool BST9?", refuse=True)
q("refuse", "what tool is used in step 14 of MXT7?", refuse=True)
q("refuse", "what wood is the NST2 top panel made of?", refuse=True)
q("refuse", "which grease goes on the cartridge O-rings of the shower valve?", refuse=True)


if __name__ == "__main__":
    import re

    for item in Q:
        if item["category"] == "refuse":
            assert not re.search(r"\bp\d+\b", item["question"], re.I), item
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for item in Q:
            fh.write(json.dumps(item, ensure_ascii=False) + "\n")
    counts = {}
    for item in Q:
        counts[item["category"]] = counts.get(item["category"], 0) + 1
    print(len(Q), counts)
