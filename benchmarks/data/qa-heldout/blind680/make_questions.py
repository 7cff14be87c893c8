"""Write questions.jsonl of the blind680 held-out set (run from this folder).

    python make_questions.py

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
import re
from pathlib import Path

HERE = Path(__file__).resolve().parent
PRODUCTS = ("ACV26", "PSB73", "RCV59", "SWB17")


def products(*named: str) -> dict:
    """Every named product as a whole word, none of the others."""
    pattern = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in named)
    return {"pattern": pattern, "none": [p for p in PRODUCTS if p not in named]}


def p(*nums: int) -> list[str]:
    return [f"p{n}" for n in nums]


Q = [
    # first_last
    ("first_last", "What's the very first thing done when building ACV26?", {"all": ["Clamp valve body"]}),
    ("first_last", "Which operation closes out the ACV26 routing?", {"all": ["Leak test"]}),
    ("first_last", "where does the PSB73 bracket job start", {"all": ["Load bracket blank"]}),
    ("first_last", "last op on PSB73?", {"all": ["Final inspection"]}),
    ("first_last", "RCV59 - what do we begin with?", {"all": ["Clamp valve housing"]}),
    ("first_last", "What's the final operation on the switch wall bracket SWB17?", {"all": ["Function check"]}),
    # product_tools
    ("product_tools", "List every tool I need on the bench to assemble ACV26.",
     {"all": ["valve vise", "O-ring pick", "arbor press", "assembly tweezers", "sealant applicator",
              "torque wrench", "leak test bench"]}),
    ("product_tools", "Which tools does the PSB73 routing sheet call for?",
     {"all": ["bracket fixture", "arbor press", "grommet pliers", "torque driver", "open-end wrench",
              "sealant applicator", "test manifold"]}),
    ("product_tools", "what tooling has to be at the station for RCV59",
     {"all": ["valve vise", "assembly tweezers", "arbor press", "torque wrench", "leak test bench"]}),
    ("product_tools", "Give me all the tools used to put together a SWB17.",
     {"all": ["bracket fixture", "arbor press", "grommet pliers", "torque driver", "laser marker", "test manifold"]}),
    ("product_tools", "Is a torque wrench needed anywhere in the SWB17 process?", {"yes": False}),
    # product_parts
    ("product_parts", "What parts go into ACV26?", {"ids": p(16680, 16681, 16682, 16683, 16684, 16685, 16690)}),
    ("product_parts", "Parts list for the PSB73 pressure switch bracket, please.",
     {"ids": p(16690, 16691, 16692, 16693, 16694, 16695, 16696, 16697)}),
    ("product_parts", "Which part numbers do I have to kit for one RCV59?",
     {"ids": p(16681, 16684, 16686, 16687, 16688, 16689, 16698)}),
    ("product_parts", "bill of parts for SWB17", {"ids": p(16692, 16693, 16694, 16695, 16699)}),
    # before_after
    ("before_after", "On ACV26, what does step 6 wait for directly?",
     {"all": ["Insert poppet", "Apply thread sealant"], "none": ["Leak test"]}),
    ("before_after", "Once the valve body is clamped on ACV26, which operations can start right away?",
     {"all": ["Fit seat O-ring", "Apply thread sealant"],
      "none": ["Press valve seat", "Screw spring cap", "Leak test"]}),
    ("before_after", "PSB73: what comes right after op 40?",
     {"all": ["Connect unloader tube", "Seal switch port"], "none": ["Load bracket blank", "Final inspection"]}),
    ("before_after", "Everything that has to be complete before the terminal cover goes on PSB73?",
     {"all": ["Load bracket blank", "Press clinch nuts", "Fit rubber grommets", "Mount pressure switch",
              "Connect unloader tube", "Seal switch port"], "none": ["Final inspection"]}),
    ("before_after", "What is step 6 of RCV59 waiting on?",
     {"all": ["Press bleed pin", "Set poppet spring"], "none": ["Leak test"]}),
    ("before_after", "Does pressing the bleed pin on RCV59 have to wait until the check ball is placed?",
     {"yes": False}),
    ("before_after", "On SWB17, which step follows once the grommets are fitted?",
     {"all": ["Mount pressure switch"], "none": ["Mark bracket", "Function check"]}),
    # times
    ("times", "How long does step 3 of ACV26 take?", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "what's the time for screwing on the spring cap, ACV26", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "Total assembly time for one ACV26?", {"pattern": r"\b385\b"}),
    ("times", "How many seconds is op 40 on PSB73?", {"pattern": r"\b55\b"}),
    ("times", "If I add up all the op times on PSB73, what do I get?", {"pattern": r"\b264\b"}),
    ("times", "How long is step 4 of SWB17?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "What's the total work content of SWB17?", {"pattern": r"\b285\b"}),
    # counts
    ("counts", "How many steps are there in the ACV26 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations does PSB73 have?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "PSB73 - number of different tools?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different parts does RCV59 use?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many steps has SWB17", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does the RCV59 instruction list?", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using
    ("products_using", "Which products use the arbor press?", products("ACV26", "PSB73", "RCV59", "SWB17")),
    ("products_using", "Which products need part p16681?", products("ACV26", "RCV59")),
    ("products_using", "What products call for the thread sealant?", products("ACV26", "PSB73")),
    ("products_using", "which assemblies use a torque driver", products("PSB73", "SWB17")),
    ("products_using", "The poppet spring p16684 - which products is it used in?", products("ACV26", "RCV59")),
    ("products_using", "On which products is the test manifold needed?", products("PSB73", "SWB17")),
    # loose_step
    ("loose_step", "ACV26: which tool for the bit where the seat gets pressed into the body?", {"all": ["arbor press"]}),
    ("loose_step", "On ACV26, what part goes in when the O-ring is rolled into its groove?", {"ids": p(16681)}),
    ("loose_step", "PSB73, the step where the tube gets hooked up to the switch - what tool do they use?",
     {"all": ["open-end wrench"]}),
    ("loose_step", "RCV59: which step is it where the check ball gets placed?",
     {"all": ["Place check ball"], "pattern": r"\b3\b"}),
    ("loose_step", "What do they use to engrave the switch setting on SWB17?", {"all": ["laser marker"]}),
    ("loose_step", "PSB73: which parts are fitted where the cover clicks on over the terminals?", {"ids": p(16697)}),
    # part_ref
    ("part_ref", "What is p16689 for?", {"all": ["bleed pin"]}),
    ("part_ref", "How many of part p16692 go into a PSB73?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "p16693 - what is it, and how many does SWB17 take?",
     {"all": ["grommet"], "pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which step of ACV26 uses p16683?", {"all": ["Insert poppet"]}),
    ("part_ref", "what's part p16698", {"all": ["hex cap"]}),
    # refuse
    ("refuse", "How long does the leak test on RCV59 take?", {"refuse": True}),
    ("refuse", "What torque is the hex cap on RCV59 tightened to?", {"refuse": True}),
    ("refuse", "Which supplier makes the pressure switch used on PSB73?", {"refuse": True}),
    ("refuse", "How many SWB17 brackets are built per shift?", {"refuse": True}),
    ("refuse", "What's the target cycle time for the ACV26 line?", {"refuse": True}),
    ("refuse", "What is the first step for PSB74?", {"refuse": True}),
    ("refuse", "Which operator certification is needed to run the leak test on ACV26?", {"refuse": True}),
    ("refuse", "What grease goes on the O-ring in ACV26?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, expect in Q:
            if expect.get("refuse"):
                assert not re.search(r"\bp\d+\b", q, re.I), q
            fh.write(json.dumps({"category": cat, "question": q, "expect": expect}, ensure_ascii=False) + "\n")


if __name__ == "__main__":
    main()
