"""Write questions.jsonl of the blind279 held-out set (run from this folder)."""

import json
from pathlib import Path


def prods(*want, absent=()):
    p = "^" + "".join(rf"(?=[\s\S]*\b{w.lower()}\b)" for w in want)
    e = {"pattern": p}
    if absent:
        e["none"] = list(absent)
    return e


Q = [
    # first_last
    ("first_last", "What's the first thing done when building the HVG7 spray gun?", {"all": ["Clamp gun body"]}),
    ("first_last", "Which operation finishes off HVG7?", {"all": ["Spray pattern test"]}),
    ("first_last", "How does assembly of the GFC2 cup start?", {"all": ["Place cup body"]}),
    ("first_last", "what is the final step on the gravity feed cup GFC2", {"all": ["Leak test"]}),
    ("first_last", "Where do we begin on SPG9?", {"all": ["Clamp gun body"]}),
    ("first_last", "Last operation for the suction feed gun SPG9?", {"all": ["Spray pattern test"]}),
    # product_tools
    ("product_tools", "Which tools does HVG7 use?", {"all": ["gun body fixture", "seat press", "needle guide", "valve driver", "trigger pin press", "torque wrench", "spray test booth"]}),
    ("product_tools", "List the tooling I need to put together a GFC2 cup.", {"all": ["cup nest", "filter pusher", "seat press", "torque wrench", "micro tweezers", "leak test rig"]}),
    ("product_tools", "What equipment goes into the SPG9 assembly?", {"all": ["gun body fixture", "needle guide", "valve driver", "trigger pin press", "torque wrench", "spray test booth"]}),
    ("product_tools", "Does the GFC2 cup need the seat press anywhere?", {"yes": True}),
    ("product_tools", "Is a torque wrench used when building SPG9?", {"yes": True}),
    # product_parts
    ("product_parts", "What parts make up the HVG7 gun?", {"ids": ["p10000", "p10001", "p10002", "p10003", "p10004", "p10005", "p10006", "p10007", "p10008", "p10009"]}),
    ("product_parts", "Give me the full parts list for GFC2.", {"ids": ["p10010", "p10011", "p10005", "p10012", "p10013"]}),
    ("product_parts", "Which components are used to build SPG9?", {"ids": ["p10014", "p10002", "p10003", "p10015", "p10006", "p10007", "p10016", "p10017", "p10018", "p10005"]}),
    ("product_parts", "Which parts get fitted in step 5 of HVG7?", {"ids": ["p10006", "p10007"]}),
    # before_after
    ("before_after", "What has to be done right before the trigger is mounted on HVG7?", {"all": ["Fit fluid needle", "Install air valve"], "none": ["Screw on air cap", "Spray pattern test"]}),
    ("before_after", "Which step comes directly after Press nozzle seat on HVG7?", {"all": ["Fit fluid needle"], "none": ["Screw on air cap", "Spray pattern test"]}),
    ("before_after", "On SPG9, what needs to be finished immediately before the spray pattern test can start?", {"all": ["Attach suction cup", "Screw on air cap"], "none": ["Clamp gun body"]}),
    ("before_after", "What steps follow mounting the trigger on SPG9?", {"all": ["Attach suction cup", "Screw on air cap"], "none": ["Fit fluid needle", "Install air regulator"]}),
    ("before_after", "On GFC2, which operation comes right after the outlet seal is fitted?", {"all": ["Screw on cup lid"], "none": ["Insert mesh filter", "Place cup body"]}),
    ("before_after", "For HVG7, list everything that has to be complete before the air cap is screwed on, not only the step just before it.", {"all": ["Clamp gun body", "Press nozzle seat", "Fit fluid needle", "Install air valve", "Mount trigger"], "none": ["Spray pattern test"]}),
    ("before_after", "What must be done before the air regulator goes in on SPG9?", {"all": ["Clamp gun body"], "none": ["Fit fluid needle", "Mount trigger"]}),
    # times
    ("times", "How long does step 3 take on HVG7?", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "What's the total assembly time for one HVG7?", {"pattern": r"\b370\b"}),
    ("times", "How many seconds is the leak test on GFC2?", {"pattern": r"\b40\b"}),
    ("times", "overall time to build a GFC2 cup?", {"pattern": r"\b148\b"}),
    ("times", "How long is the spray pattern test on the HVG7 gun?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "Time allowed for fitting the drip check valve on GFC2?", {"pattern": r"\b18\b"}),
    ("times", "How long is step 4 of HVG7?", {"pattern": r"\b50\b"}),
    # counts
    ("counts", "How many steps are there in the HVG7 routing?", {"pattern": r"\b(7|seven)\b"}),
    ("counts", "How many operations does GFC2 have?", {"pattern": r"\b(6|six)\b"}),
    ("counts", "How many different parts go into SPG9?", {"pattern": r"\b(10|ten)\b"}),
    ("counts", "How many distinct tools does the GFC2 cup need?", {"pattern": r"\b(6|six)\b"}),
    ("counts", "How many PTFE seals go into one HVG7?", {"pattern": r"\b(2|two)\b"}),
    ("counts", "Count of tools used on SPG9?", {"pattern": r"\b(6|six)\b"}),
    # products_using
    ("products_using", "Which products use the torque wrench?", prods("HVG7", "GFC2", "SPG9")),
    ("products_using", "Where is the seat press used?", prods("HVG7", "GFC2", absent=["SPG9"])),
    ("products_using", "Which products have a fluid needle in them?", prods("HVG7", "SPG9", absent=["GFC2"])),
    ("products_using", "Which products need PTFE seals?", prods("HVG7", "GFC2", "SPG9")),
    ("products_using", "What gets tested in the spray test booth?", prods("HVG7", "SPG9", absent=["GFC2"])),
    ("products_using", "Which products is the valve driver needed for?", prods("HVG7", "SPG9", absent=["GFC2"])),
    # loose_step
    ("loose_step", "On HVG7, which step is the one where the needle goes in from the back?", {"all": ["Fit fluid needle"]}),
    ("loose_step", "In GFC2, the bit where the filter gets pushed into the outlet - what tool is used?", {"all": ["filter pusher"]}),
    ("loose_step", "For SPG9, what tool do I use when the cup gets screwed onto the inlet?", {"all": ["torque wrench"]}),
    ("loose_step", "On HVG7, which parts go in when the trigger gets pinned?", {"ids": ["p10006", "p10007"]}),
    ("loose_step", "GFC2: how long does screwing the lid on take?", {"pattern": r"\b30\b"}),
    ("loose_step", "What part is pushed into the vent hole of the GFC2 lid?", {"ids": ["p10013"]}),
    # part_ref
    ("part_ref", "What is p10005?", {"all": ["PTFE seal"]}),
    ("part_ref", "How many of p10007 go into HVG7?", {"pattern": r"\b(1|one)\b"}),
    ("part_ref", "what's part p10013 on the GFC2?", {"all": ["drip check valve"]}),
    ("part_ref", "Which step of SPG9 uses p10017?", {"all": ["Attach suction cup"]}),
    ("part_ref", "How many p10005 are needed in SPG9?", {"pattern": r"\b(2|two)\b"}),
    # refuse
    ("refuse", "What torque is the air cap tightened to on HVG7?", {"refuse": True}),
    ("refuse", "How long does it take to mount the trigger on SPG9?", {"refuse": True}),
    ("refuse", "What colour is the GFC2 cup body moulded in?", {"refuse": True}),
    ("refuse", "Who supplies the needle springs?", {"refuse": True}),
    ("refuse", "What air pressure is used for the leak test on GFC2?", {"refuse": True}),
    ("refuse", "How many operators work on the HVG7 line?", {"refuse": True}),
    ("refuse", "What is the unit cost of an SPG9 spray gun?", {"refuse": True}),
    ("refuse", "What material are the test panels in the SPG9 spray test?", {"refuse": True}),
]

with open(Path(__file__).resolve().parent / "questions.jsonl", "w") as f:
    for c, q, e in Q:
        f.write(json.dumps({"category": c, "question": q, "expect": e}) + "\n")
