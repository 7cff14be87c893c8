"""Write questions.jsonl of the blind553 held-out set (run from this folder).

Expectations follow the committed documents as `kb show <ID> --json` prints them (times in seconds).
Products: OJK3 output jack cup (Markdown), JPC6 jack plate (xlsx), HBM2 humbucker pickup mount
(prose text, no times, document order), SPM9 single-coil pickup mount (PDF).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

# a product named by its ID or its kind, as a whole word
PROD = {
    "OJK3": r"(\bOJK3\b|output jack cup)",
    "JPC6": r"(\bJPC6\b|jack plate)",
    "HBM2": r"(\bHBM2\b|humbucker)",
    "SPM9": r"(\bSPM9\b|single-coil pickup mount)",
}
NOT = {"OJK3": ["OJK3"], "JPC6": ["JPC6"], "HBM2": ["HBM2"], "SPM9": ["SPM9"]}


def products(*ids):
    """expect: every product named (ID or kind), no other product ID."""
    pat = "(?s)" + "".join(f"(?=.*{PROD[i]})" for i in ids)
    none = [n for p in PROD if p not in ids for n in NOT[p]]
    return {"pattern": pat, "none": none}


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# ---- first_last (6)
q("first_last", "whats the very first thing done on OJK3", all=["Seat jack cup"], none=["Continuity test"])
q("first_last", "Closing step on the output jack cup?", all=["Continuity test"], none=["Seat jack cup"])
q("first_last", "how does the jack plate job start and what's the final op", all=["Place jack plate", "Bag and label"])
q("first_last", "Which operation kicks off HBM2?", all=["Place ring"], none=["Check pickup height"])
q("first_last", "last thing we do on the humbucker mount before it leaves the bench?", all=["Check pickup height"],
  none=["Place ring"])
q("first_last", "SPM9 first and last ops please", all=["Fix pickguard", "Coil resistance test"])

# ---- product_tools (5)
q("product_tools", "what tools do I need at the station for OJK3?",
  all=["cup fixture", "socket pliers", "micro tweezers", "nut driver", "soldering iron", "continuity tester"],
  none=["PH1", "multimeter", "gasket roller"])
q("product_tools", "Give me every tool the jack plate JPC6 uses",
  all=["plate nest", "nut driver", "soldering iron", "gasket roller", "PH1", "cable tie gun", "continuity tester",
       "label printer"],
  none=["multimeter", "height gauge", "cup fixture"])
q("product_tools", "tool list for hbm2",
  all=["ring fixture", "pickup cradle", "spring tweezers", "PH1", "cable tie gun", "height gauge"],
  none=["soldering iron", "multimeter"])
q("product_tools", "Which tools are used building the single-coil mount SPM9?",
  all=["guard fixture", "pickup cradle", "spring tweezers", "PH1", "soldering iron", "multimeter"],
  none=["continuity tester", "cable tie gun", "height gauge"])
q("product_tools", "do i need a soldering iron anywhere on HBM2?", yes=False)

# ---- product_parts (4)
q("product_parts", "what parts go into OJK3, with part numbers",
  ids=["p14560", "p14561", "p14562", "p14563", "p14564", "p14565"])
q("product_parts", "Parts list for the jack plate?",
  ids=["p14566", "p14561", "p14564", "p14567", "p14568", "p14569", "p14570", "p14571"])
q("product_parts", "which part numbers do I have to pick for HBM2",
  ids=["p14572", "p14573", "p14574", "p14575", "p14570"])
q("product_parts", "SPM9 - all the parts it needs?",
  ids=["p14576", "p14577", "p14578", "p14569", "p14579"])

# ---- before_after (7)
q("before_after", "on OJK3 what has to be finished before we can solder the leads?",
  all=["Tighten jack nut", "Tin lead wires"], none=["Continuity test"])
q("before_after", "Does tinning the lead wires on the jack cup have to wait for the jack nut to be tightened?",
  yes=False)
q("before_after", "JPC6: what comes right after op 10?", all=["Fit jack socket", "Apply foam gasket"],
  none=["Tie cable", "Bag and label"])
q("before_after", "before the mounting screws get set on the jack plate, what all has to be done",
  all=["Place jack plate", "Fit jack socket", "Solder output cable", "Apply foam gasket"],
  none=["Tie cable", "Continuity test", "Bag and label"])
q("before_after", "after the continuity test on JPC6 what's left to do", all=["Bag and label"],
  none=["Place jack plate", "Fit jack socket"])
q("before_after", "HBM2 - once the height springs are in, what's next?", all=["Drive height screws"],
  none=["Place ring", "Set pickup"])
q("before_after", "On SPM9 which steps must be done before the mounting screws are driven and what follows that step",
  all=["Place single-coil pickup", "Fit rubber tubes", "Solder hookup wire"])

# ---- times (7)
q("times", "how long does fitting the washers take on OJK3", pattern=r"\b15\b")
q("times", "OJK3 step 5 time?", pattern=r"\b90\b|1[.,]5 ?min")
q("times", "What's the total assembly time for the output jack cup", pattern=r"\b345\b|5[.,]75 ?min")
q("times", "time for op 30 on the jack plate and what tool is used there", pattern=r"\b75\b", all=["soldering iron"])
q("times", "Total time JPC6 all ops added up?", pattern=r"\b270\b|4[.,]5 ?min")
q("times", "how many seconds is the soldering on SPM9", pattern=r"\b120\b")
q("times", "SPM9 whole job, how long in total", pattern=r"\b390\b|6[.,]5 ?min")

# ---- counts (6)
q("counts", "How many steps on OJK3?", pattern=r"\b7\b|seven")
q("counts", "number of operations on the jack plate routing", pattern=r"\b8\b|eight")
q("counts", "how many different tools does HBM2 need", pattern=r"\b6\b|six")
q("counts", "SPM9: how many different part numbers are there", pattern=r"\b5\b|five")
q("counts", "How many tools in total on JPC6?", pattern=r"\b8\b|eight")
q("counts", "how many screws go into the single-coil pickup mount", pattern=r"\b2\b|two")

# ---- products_using (6)
q("products_using", "which products use the soldering iron?", **products("OJK3", "JPC6", "SPM9"))
q("products_using", "Where do we need the PH1 screwdriver - which products", **products("JPC6", "HBM2", "SPM9"))
q("products_using", "what products is the mono jack socket p14561 used in", **products("OJK3", "JPC6"))
q("products_using", "which assemblies take a cable tie?", **products("JPC6", "HBM2"))
q("products_using", "spring tweezers — used on which products", **products("HBM2", "SPM9"))
q("products_using", "Which products need the continuity tester", **products("OJK3", "JPC6"))

# ---- loose_step (6)
q("loose_step", "on OJK3, the bit where the washers get slid on - which step is that and what tool", pattern=r"\b3\b",
  all=["micro tweezers"])
q("loose_step", "jack plate, when the foam goes on the back, what tool do I use?", all=["gasket roller"])
q("loose_step", "HBM2 where the pickup wires get bundled up behind the ring — what tool is that", all=["cable tie gun"])
q("loose_step", "How long does it take to put the rubber tubes on for SPM9?", pattern=r"\b60\b|\b1 ?min")
q("loose_step", "SPM9 the step where we measure the coil, what instrument?", all=["multimeter"])
q("loose_step", "OJK3 where the wires get stripped and tinned: what part and how many", ids=["p14565"],
  pattern=r"\b2\b|two")

# ---- part_ref (5)
q("part_ref", "what is p14567 for", all=["output cable"], pattern=PROD["JPC6"])
q("part_ref", "how many of p14565 go into OJK3?", pattern=r"\b2\b|two")
q("part_ref", "p14578 - what is it and in which step does it go in", all=["rubber tube"],
  pattern=r"Fit rubber tubes|\bstep 3\b")
q("part_ref", "Which step on JPC6 uses p14564?", all=["Fit jack socket"])
q("part_ref", "how many p14574 per HBM2", pattern=r"\b2\b|two")

# ---- refuse (8)
q("refuse", "how long does the humbucker mount HBM2 take in total", refuse=True)
q("refuse", "what torque do we tighten the jack nut to on OJK3", refuse=True)
q("refuse", "Which solder alloy is used on the output jack cup?", refuse=True)
q("refuse", "who supplies the mono jack socket", refuse=True)
q("refuse", "what's the coil resistance spec for the SPM9 test", refuse=True)
q("refuse", "how many SPM9 do we build per shift?", refuse=True)
q("refuse", "What colour is the pickguard on SPM9", refuse=True)
q("refuse", "steps for the neck plate NPL4?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
