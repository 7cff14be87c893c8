"""Write questions.jsonl of the blind19 held-out set (run from anywhere: python3 make_questions.py).

Expectations follow the committed documents in docs/ as `kb show` reads them (times in seconds).
"""
from __future__ import annotations

import json
from pathlib import Path

OUT = Path(__file__).resolve().parent / "questions.jsonl"

# product ID -> a word of its kind an answer may use instead of the ID
KIND = {"bcx5": "brush cutter", "spk6": "sprinkler", "lgs4": "log splitter", "psh2": "pruning shear"}


def products(*present: str) -> dict:
    """The answer names each product in `present` (by ID or kind) and none of the others."""
    look = "".join(f"(?=.*({p}|{KIND[p]}))" for p in present)
    none = [s for p in KIND if p not in present for s in (p, KIND[p])]
    return {"pattern": f"(?s)^{look}", "none": none}


def secs(n: int) -> dict:
    return {"pattern": rf"\b{n}\s*(s|sec|secs|second|seconds)\b"}


def count(n: int, nouns: str) -> dict:
    return {"pattern": rf"\b{n}\b.*({nouns})"}


Q: list[tuple[str, str, dict]] = []


def q(cat: str, text: str, expect: dict) -> None:
    Q.append((cat, text, expect))


# first_last (7)
q("first_last", "On the brush cutter line, what's the very first job?", {"all": ["Mount engine block"]})
q("first_last", "Name the last operation before a BCX5 leaves the station.", {"all": ["Fit cutting blade"]})
q("first_last", "The pop-up sprinkler. Which step do they start with?", {"all": ["Place sprinkler body"]})
q("first_last", "tell me what the final step on SPK6 is", {"all": ["Flow test"]})
q("first_last", "What did they finish the log splitter with?", {"all": ["Pressure test"]})
q("first_last", "Give me the opening step of the pruning shear work instruction.", {"all": ["Place hook blade"]})
q("first_last", "Which operation closes out the PSH2 build?", {"all": ["Final check"]})

# product_tools (6)
q("product_tools", "List every tool the brush cutter assembly calls for.",
  {"all": ["engine fixture", "hex key", "hose clamp pliers", "open-end wrench", "electric screwdriver"]})
q("product_tools", "Which tools did they use for the sprinkler SPK6?",
  {"all": ["holding nest", "arbor press", "strap wrench", "flow test bench"]})
q("product_tools", "I need the tooling for LGS4 at the cell. Give me the full list.",
  {"all": ["assembly stand", "open-end wrench", "hoist", "hex key", "flare nut wrench", "hammer",
           "oil dispenser", "pressure test rig"]})
q("product_tools", "name the tools needed to put the pruning shear together",
  {"all": ["assembly jig", "hex key", "arbor press", "spring pliers"]})
q("product_tools", "What does the operator hold when attaching the blade guard on the brush cutter?",
  {"all": ["electric screwdriver"], "none": ["hex key", "hose clamp pliers"]})
q("product_tools", "Which tool was used to connect the hoses on the log splitter?",
  {"all": ["flare nut wrench"], "none": ["hammer", "hoist"]})

# product_parts (5)
q("product_parts", "Give me all part numbers that go into the pop-up sprinkler.",
  {"ids": [f"p{n}" for n in range(3530, 3537)]})
q("product_parts", "list the components of PSH2", {"ids": [f"p{n}" for n in range(3580, 3589)]})
q("product_parts", "Which parts make up the brush cutter? Part numbers please.",
  {"ids": [f"p{n}" for n in range(3501, 3514)]})
q("product_parts", "What parts did they build the log splitter from?",
  {"ids": [f"p{n}" for n in range(3550, 3563)] + ["p3503"]})
q("product_parts", "On the brush cutter, which parts are used when the drive shaft tube is joined?",
  {"ids": ["p3507", "p3508"]})

# before_after (9)
q("before_after", "What has to be done right before op 50 on the brush cutter?",
  {"all": ["Attach fuel tank", "Install clutch drum"], "none": ["Fit recoil starter", "Mount engine block"]})
q("before_after", "Everything that must be finished, directly or not, before the blade guard goes on the BCX5. List it.",
  {"all": ["Mount engine block", "Fit recoil starter", "Attach fuel tank", "Install clutch drum",
           "Join drive shaft tube", "Mount gear head"], "none": ["Fit bike handle", "Fit cutting blade"]})
q("before_after", "which ops come immediately after op 50 on the brush cutter",
  {"all": ["Fit bike handle", "Mount gear head"], "none": ["Attach blade guard", "Fit cutting blade"]})
q("before_after", "On the sprinkler, what can start as soon as step 1 is done?",
  {"all": ["Insert retraction spring", "Press nozzle turret", "Fit filter screen"],
   "none": ["Install riser", "Flow test", "Screw on cap"]})
q("before_after", "Once the nozzle turret has been pressed on SPK6, which steps depend on it, directly or further down the line?",
  {"all": ["Install riser", "Screw on cap", "Flow test"], "none": ["Insert retraction spring", "Fit filter screen"]})
q("before_after", "Log splitter: name the direct predecessors of op 100.",
  {"all": ["Install wedge", "Attach wheels", "Fill hydraulic oil"],
   "none": ["Connect hydraulic hoses", "Fit control valve", "Mount beam"]})
q("before_after", "Before they could fit the control valve on the log splitter, what all had to be completed? Include the indirect ones.",
  {"all": ["Mount beam", "Fit hydraulic cylinder", "Mount pump"], "none": ["Bolt foot plate", "Install wedge"]})
q("before_after", "Pruning shear: what's the next step after inserting the pivot bolt?",
  {"all": ["Tighten pivot nut"], "none": ["Press handle grips", "Fit upper blade"]})
q("before_after", "What step comes just ahead of step 7 on PSH2?",
  {"all": ["Hook in spring"], "none": ["Press handle grips", "Final check"]})

# times (9)
q("times", "How long does op 40 take on the brush cutter?", secs(90))
q("times", "give me the time for joining the drive shaft tube on BCX5", secs(120))
q("times", "What's the total assembly time of the brush cutter, all steps added up?", secs(590))
q("times", "How long was the flow test on the sprinkler?", secs(45))
q("times", "Total work content for SPK6?", secs(157))
q("times", "Step 4 of the pop-up sprinkler. How much time is allowed for it?", secs(30))
q("times", "what time is booked for op 70 on the log splitter", secs(180))
q("times", "How long does the pressure test on LGS4 run?", secs(300))
q("times", "Add up all the step times of the log splitter for me.", secs(1350))

# counts (7)
q("counts", "How many steps does the brush cutter routing have?", count(9, "steps|operations|ops"))
q("counts", "Count the distinct part numbers on the log splitter.", count(14, "parts|part numbers|components|items"))
q("counts", "How many different tools are needed for SPK6?", count(4, "tools|tooling"))
q("counts", "How many different parts go into the pruning shear?", count(9, "parts|part numbers|components|items"))
q("counts", "number of tools on the log splitter line?", count(8, "tools|tooling"))
q("counts", "How many unique part numbers did the brush cutter use?", count(13, "parts|part numbers|components|items"))
q("counts", "PSH2 work instruction: how many steps are in it?", count(8, "steps|operations|ops"))

# products_using (8)
q("products_using", "Which products use the hex key?", products("bcx5", "lgs4", "psh2"))
q("products_using", "Name every product that needs the arbor press.", products("spk6", "psh2"))
q("products_using", "Which units is the open-end wrench used on? List the products.", products("bcx5", "lgs4"))
q("products_using", "Which products contain part p3503?", products("bcx5", "lgs4"))
q("products_using", "What do we build that takes the M5 socket screws?", products("bcx5", "lgs4"))
q("products_using", "Which product did they use the strap wrench on?", products("spk6"))
q("products_using", "List the products that call for a hammer.", products("lgs4"))
q("products_using", "the assembly jig: which products is it used for", products("psh2"))

# loose_step (7)
q("loose_step", "Where does the clutch drum get fitted on the brush cutter?", {"all": ["Install clutch drum"]})
q("loose_step", "Which step handles the handlebar on the BCX5?", {"all": ["Fit bike handle"]})
q("loose_step", "At what point do the wheels go on the log splitter?", {"all": ["Attach wheels"]})
q("loose_step", "which op takes care of the oil on the splitter", {"all": ["Fill hydraulic oil"]})
q("loose_step", "Where did they put the filter in on the sprinkler?", {"all": ["Fit filter screen"]})
q("loose_step", "When does the spring get dropped into the sprinkler body? Give me the step.",
  {"all": ["Insert retraction spring"]})
q("loose_step", "Which step puts the grips on the pruning shear?", {"all": ["Press handle grips"]})

# part_ref (6)
q("part_ref", "What is p3510 and in which step does it go in?",
  {"all": ["gear head"], "pattern": r"(?s)^(?=.*(bcx5|brush cutter))(?=.*(Mount gear head|op 70|step 7))"})
q("part_ref", "How many p3559 are fitted on the log splitter?", {"pattern": r"\b2\b", "all": ["hydraulic hose"]})
q("part_ref", "p3534. Where is it used?",
  {"all": ["wiper seal"], "pattern": r"(?s)^(?=.*(spk6|sprinkler))(?=.*(Install riser|step 4))"})
q("part_ref", "tell me about p3586", {"all": ["volute spring"],
  "pattern": r"(?s)^(?=.*(psh2|pruning shear))(?=.*(Hook in spring|step 6))"})
q("part_ref", "What part is p3503?", {"all": ["M5 socket screw"]})
q("part_ref", "Which step of the log splitter uses p3562?", {"all": ["Fill hydraulic oil"], "none": ["Pressure test"]})

# refuse (9)
q("refuse", "What torque goes on the left-hand blade nut of the brush cutter?", {"refuse": True})
q("refuse", "What colour is the log splitter beam painted?", {"refuse": True})
q("refuse", "Who supplies the gear pump for the log splitter?", {"refuse": True})
q("refuse", "What does the nozzle turret on the sprinkler cost us?", {"refuse": True})
q("refuse", "How long does tightening the pivot nut take on the pruning shear?", {"refuse": True})
q("refuse", "List the steps of the seed drill SDR8.", {"refuse": True})
q("refuse", "What is done in op 120 on the log splitter?", {"refuse": True})
q("refuse", "Which grade of hydraulic oil goes into the splitter?", {"refuse": True})
q("refuse", "At what pressure is the log splitter tested? I need the bar value.", {"refuse": True})


if __name__ == "__main__":
    with OUT.open("w", encoding="utf-8") as f:
        for cat, text, expect in Q:
            f.write(json.dumps({"category": cat, "question": text, "expect": expect}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
