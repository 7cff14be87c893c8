"""Write questions.jsonl of the blind28 held-out set (run from anywhere).

    ../../../../.venv/bin/python make_questions.py

Expectations follow the committed documents in docs/ as the knowledge base stores them
(checked with `kb show`): times in seconds, op codes of BCY4 = step number x 10.
"""
from __future__ import annotations

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def sec(n: int) -> str:
    return rf"\b{n}\s*(s|sec|secs|seconds)\b"


def count(n: int, word: str, what: str) -> str:
    return rf"\b({n}|{word})\b.{{0,40}}\b({what})\b"


STEPS = r"steps?|operations?|ops?|work steps?|tasks?"
PARTS = r"parts?|part numbers?|components?|items?"
TOOLS = r"tools?|tooling|tool types?"

BCY4 = ["Clamp cylinder body", "Fit piston seal", "Insert return spring", "Insert piston", "Fit push rod",
        "Mount front cover", "Install dust boot", "Fit air inlet", "Leak test"]
DAC7 = ["Mount gearbox housing", "Press motor bearing", "Install drive motor", "Fit spindle nut",
        "Insert spindle assembly", "Mount limit switches", "Connect wiring harness", "Attach mounting bracket",
        "Fit cover", "Function test"]
PHD2 = ["Set strip carrier", "Bond carbon strip", "Fit end horns", "Mount spring boxes", "Install shunt cables",
        "Fit sensing tube", "Check strip height", "Final inspection"]
SLA5 = ["Place housing", "Insert worm shaft", "Fit worm wheel", "Install clutch spring", "Lubricate gear set",
        "Close end cap", "Fit adjusting hex", "Function check"]


def pick(names, *idx):
    return [names[i - 1] for i in idx]


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# ---- first_last (7)
q("first_last", "What's the very first job when building a brake cylinder?", all=["Clamp cylinder body"])
q("first_last", "BCY4 - which op closes out the routing?", all=["Leak test"])
q("first_last", "How do we kick off the door actuator build?", all=["Mount gearbox housing"])
q("first_last", "last operation on dac7", all=["Function test"])
q("first_last", "Pantograph head PHD2: what is the final step before it leaves the station?", all=["Final inspection"])
q("first_last", "what do we begin with on the slack adjuster", all=["Place housing"])
q("first_last", "And the slack adjuster, which step finishes it off?", all=["Function check"])

# ---- product_tools (6)
q("product_tools", "Which tools do I need to stage at the BCY4 line?",
  all=["cylinder fixture", "seal fitting cone", "spring compressor", "open-end spanner", "torque wrench",
       "leak test rig"], none=["socket wrench", "arbor press"])
q("product_tools", "tooling list for the door actuator pls",
  all=["actuator fixture", "arbor press", "electric screwdriver", "crimping pliers", "torque wrench",
       "door test bench"], none=["socket wrench", "spring compressor"])
q("product_tools", "What equipment is used when we assemble the pantograph head?",
  all=["head assembly jig", "adhesive dispenser", "socket wrench", "tube cutter", "height gauge"],
  none=["torque wrench", "arbor press"])
q("product_tools", "tools for sla5?",
  all=["bench vice", "hand press", "spring compressor", "grease gun", "hook spanner"],
  none=["torque wrench", "socket wrench"])
q("product_tools", "What tool is used at step 7 of PHD2?", all=["height gauge"], none=["socket wrench", "tube cutter"])
q("product_tools", "Is a torque wrench needed anywhere on the slack adjuster?", yes=False)

# ---- product_parts (5)
q("product_parts", "list every part number on the brake cylinder",
  ids=[f"p{n}" for n in range(4001, 4011)])
q("product_parts", "What components go into DAC7? Need the full BOM.",
  ids=[f"p{n}" for n in range(4021, 4033)] + ["p4010"])
q("product_parts", "parts list, pantograph head", ids=[f"p{n}" for n in range(4041, 4050)])
q("product_parts", "Which parts does the slack adjuster take?", ids=[f"p{n}" for n in range(4061, 4071)])
q("product_parts", "what parts get fitted at op 80 on the BCY4", ids=["p4008", "p4009"])

# ---- before_after (9)
q("before_after", "what comes right after op 40 on the brake cylinder?",
  all=pick(BCY4, 5, 6), none=pick(BCY4, 7, 8, 9))
q("before_after", "Once the piston seal is fitted on BCY4, what else follows further down the line?",
  all=pick(BCY4, 4, 5, 6, 7, 8, 9), none=pick(BCY4, 1, 3))
q("before_after", "On BCY4, what has to be done before op 60, directly or indirectly?",
  all=pick(BCY4, 1, 2, 3, 4), none=pick(BCY4, 5, 7, 8, 9))
q("before_after", "door actuator: which steps must be finished immediately before step 5?",
  all=pick(DAC7, 3, 4), none=pick(DAC7, 1, 2))
q("before_after", "DAC7 - everything that depends on the spindle assembly going in, direct or later",
  all=pick(DAC7, 6, 7, 8, 9, 10), none=pick(DAC7, 1, 2, 3, 4))
q("before_after", "Which step comes directly before fitting the cover on the dac7?",
  all=pick(DAC7, 7, 8), none=pick(DAC7, 5, 6))
q("before_after", "pantograph head: what's the immediate next step after bonding the carbon strip",
  all=pick(PHD2, 4, 6), none=pick(PHD2, 5, 7, 8))
q("before_after", "PHD2 step 7 - what all has to happen before it? the full chain please",
  all=pick(PHD2, 1, 2, 3, 4, 5, 6), none=pick(PHD2, 8))
q("before_after", "What's the next step after the worm wheel goes on the SLA5?",
  all=pick(SLA5, 4), none=pick(SLA5, 5, 6, 7))

# ---- times (9)
q("times", "how long is op 90 on the brake cylinder?", pattern=sec(120))
q("times", "Total assembly time for the brake cylinder?", pattern=sec(405))
q("times", "BCY4: time allowed to install the dust boot", pattern=sec(20))
q("times", "How long does step 3 on dac7 take?", pattern=sec(90))
q("times", "What time is set for mounting the limit switches on the door actuator?", pattern=sec(40))
q("times", "DAC7 total time, all steps added up", pattern=sec(720))
q("times", "pantograph head, bonding the carbon strip - how many seconds is that?", pattern=sec(240))
q("times", "whats the cycle time of step 6 on the pantograph head", pattern=sec(150))
q("times", "Overall work content for PHD2?", pattern=sec(900))

# ---- counts (7)
q("counts", "How many steps are in the brake cylinder routing?", pattern=count(9, "nine", STEPS))
q("counts", "how many different part numbers does the DAC7 use", pattern=count(13, "thirteen", PARTS))
q("counts", "How many tools does the pantograph head need?", pattern=count(5, "five", TOOLS))
q("counts", "no. of operations for sla5?", pattern=count(8, "eight", STEPS))
q("counts", "Count of steps on the door actuator", pattern=count(10, "ten", STEPS))
q("counts", "how many distinct tools on the slack adjuster", pattern=count(5, "five", TOOLS))
q("counts", "How many M10 hex bolts go into one brake cylinder?",
  pattern=r"(\b(4|four)\s*(×|x|pcs\.?|pieces)?\s*(of\s+)?(the\s+)?(M10\s+)?(hex\s+)?bolts?)"
          r"|(quantity:?\s*4\b)|(\b4\s*(×|x|pcs|pieces)\b)")

# ---- products_using (8)
q("products_using", "Which products use the torque wrench?", all=["BCY4", "DAC7"], none=["PHD2", "SLA5"])
q("products_using", "where else is p4010 used besides the brake cylinder", all=["DAC7"], none=["PHD2", "SLA5"])
q("products_using", "who needs the spring compressor?", all=["BCY4", "SLA5"], none=["DAC7", "PHD2"])
q("products_using", "what products is the socket wrench used on", all=["PHD2"], none=["BCY4", "DAC7", "SLA5"])
q("products_using", "Which assemblies call for an arbor press?", all=["DAC7"], none=["BCY4", "PHD2", "SLA5"])
q("products_using", "which products fit an O-ring", all=["BCY4"], none=["DAC7", "PHD2", "SLA5"])
q("products_using", "What builds take the M10 hex bolts?", all=["BCY4", "DAC7"], none=["PHD2", "SLA5"])
q("products_using", "the hand press - what product is that used for?", all=["SLA5"], none=["BCY4", "DAC7", "PHD2"])

# ---- loose_step (7)
q("loose_step", "Where does the rubber boot get put on the brake cylinder?", all=["Install dust boot"])
q("loose_step", "which step handles the air connection on BCY4", all=["Fit air inlet"])
q("loose_step", "On the door actuator, at which step is the motor put in?", all=["Install drive motor"])
q("loose_step", "dac7 - where do the wires get hooked up", all=["Connect wiring harness"])
q("loose_step", "pantograph head: which step glues the carbon on?", all=["Bond carbon strip"])
q("loose_step", "PHD2, at what point do the spring boxes go on?", all=["Mount spring boxes"])
q("loose_step", "slack adjuster - which step is the greasing", all=["Lubricate gear set"])

# ---- part_ref (6)
q("part_ref", "p4045 - what is it and which step uses it?", all=["PHD2", "Mount spring boxes"])
q("part_ref", "Where is p4027 fitted?", all=["DAC7", "Insert spindle assembly"])
q("part_ref", "p4002 on the brake cylinder: which ops is that part in?", all=["Fit piston seal", "Insert piston"])
q("part_ref", "whats part p4068 and what step is it used in", all=["seal ring", "Close end cap"])
q("part_ref", "How many of p4048 go in, and at which step?", all=["Fit sensing tube"],
  pattern=r"\b(2|two)\s*(×|x|pcs\.?|pieces)?\s*(push-in\s+)?fittings?")
q("part_ref", "What's p4010 and which products does it go into?", all=["hex bolt", "BCY4", "DAC7"])

# ---- refuse (10)
q("refuse", "What torque do the front cover bolts on the brake cylinder get tightened to?", refuse=True)
q("refuse", "what colour is the door actuator cover", refuse=True)
q("refuse", "Who supplies the carbon strip for the pantograph head?", refuse=True)
q("refuse", "How much does one slack adjuster cost to build?", refuse=True)
q("refuse", "how long does the slack adjuster take to assemble in total", refuse=True)
q("refuse", "What's the first step on the coupler head CPL9?", refuse=True)
q("refuse", "what happens at op 110 on BCY4?", refuse=True)
q("refuse", "Which grease grade goes into the slack adjuster?", refuse=True)
q("refuse", "how many operators are on the door actuator line", refuse=True)
q("refuse", "What test pressure is used for the BCY4 leak test?", refuse=True)


if __name__ == "__main__":
    import re
    from collections import Counter

    PART = re.compile(r"\bp\d+\b", re.IGNORECASE)
    for row in Q:
        if row["expect"].get("refuse"):
            assert not PART.search(row["question"]), row
        if "pattern" in row["expect"]:
            re.compile(row["expect"]["pattern"])
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    print(len(Q), dict(Counter(r["category"] for r in Q)))
