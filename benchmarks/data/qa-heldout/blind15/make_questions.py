"""Write questions.jsonl of the blind15 held-out set (run from this folder: python3 make_questions.py).

Expectations follow the committed documents in docs/ as the knowledge base holds them (checked with
`assemplanner kb show`): times in seconds, counts as tolerant patterns, part lists as exact `ids`,
before/after with `none` for steps that must not be named.
"""
from __future__ import annotations

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

PRODUCTS = ["FCU7", "DAC4", "ZVL5", "CDP2"]


def others(*keep: str) -> list[str]:
    return [p for p in PRODUCTS if p not in keep]


def steps_pat(n: int) -> str:
    return rf"\b{n}\b.*(steps?|operations?|ops?|tasks?|jobs?)\b"


def parts_pat(n: int) -> str:
    return rf"\b{n}\b.*(parts?|part numbers?|components?|items?)\b"


def tools_pat(n: int) -> str:
    return rf"\b{n}\b.*(tools?|tooling)\b"


def secs(n: int) -> str:
    return rf"\b{n}\s*(s|sec|secs|seconds?)\b"


Q: list[tuple[str, str, dict]] = []


def q(category: str, question: str, **expect) -> None:
    Q.append((category, question, expect))


# ----------------------------------------------------------------------------------- first_last (7)
q("first_last", "We're setting up the first station of the fan coil line tomorrow. What's the very first "
  "operation on the FCU7?", all=["Place chassis"])
q("first_last", "I'm writing the traveller card for the damper actuator DAC4 and need the operation it "
  "finishes with - which one is it?", all=["Stroke test"], none=["Leak and stroke test"])
q("first_last", "A new operator starts on the zone valve ZVL5 on Monday. Which job does he begin with?",
  all=["Clamp valve body"])
q("first_last", "QA wants a checklist at the end of the condensate pump routing. Which operation closes out "
  "CDP2?", all=["Function test"])
q("first_last", "On the FCU7, what is the last thing that happens before the unit leaves the cell?",
  all=["Run test"])
q("first_last", "We start building CDP2 pumps next week - what comes first on that one?",
  all=["Fit pump motor"])
q("first_last", "We're moving the end-of-line station for the zone valve, so I need to know what it ends "
  "with. Last step on ZVL5?", all=["Leak and stroke test"])

# ----------------------------------------------------------------------------------- product_tools (6)
q("product_tools", "I'm preparing the shadow board for the damper actuator. Which tools does the DAC4 need?",
  all=["assembly nest", "grease dispenser", "electric screwdriver", "spring winding tool", "circlip pliers",
       "ESD tweezers", "actuator test bench"])
q("product_tools", "The tool crib asks what they have to issue for the ZVL5 zone valve cell. Can you list "
  "its tools?", all=["bench vice", "O-ring tool", "seat press", "torque wrench", "Allen key", "leak tester"])
q("product_tools", "We're ordering a second tooling set for the condensate pump. What does CDP2 take?",
  all=["housing fixture", "arbor press", "tweezers", "hose clamp pliers", "wire stripper", "water test tank"])
q("product_tools", "List the tools for the fan coil unit FCU7, please - the board for that cell is being made "
  "this week.", all=["assembly trolley", "rubber mallet", "electric screwdriver", "hex key set",
                     "crimping pliers", "hose clamp pliers", "test rig"])
q("product_tools", "Before we move the torque wrenches to the other hall: does the zone valve need one anywhere?",
  yes=True)
q("product_tools", "The CDP2 bench has a pair of crimping pliers lying around. Does that pump actually need "
  "them, or can they go back to the crib?", yes=False)

# ----------------------------------------------------------------------------------- product_parts (5)
q("product_parts", "We're kitting tomorrow for the damper actuator. Which part numbers go into the DAC4 kit?",
  ids=["p3304", "p3321", "p3322", "p3323", "p3324", "p3325", "p3326", "p3327", "p3328", "p3329"])
q("product_parts", "Stores needs the part numbers for the ZVL5. What does the zone valve consist of?",
  ids=[f"p{n}" for n in range(3341, 3351)])
q("product_parts", "For the condensate pump pick list I need every part number it uses - all of them for CDP2.",
  ids=[f"p{n}" for n in range(3361, 3370)] + ["p3314"])
q("product_parts", "We're setting up kanban for the fan coil unit. Give me the complete component list of the "
  "FCU7.", ids=[f"p{n}" for n in range(3301, 3315)])
q("product_parts", "I'm checking the bins at the DAC4 cover station. Which parts are used in step 7 of the "
  "damper actuator?", ids=["p3328", "p3329", "p3304"])

# ----------------------------------------------------------------------------------- before_after (9)
q("before_after", "On the fan coil unit, which operations have to be finished directly before op 80 can start?",
  all=["Fit EC motor", "Mount control box"], none=["Mount fan deck", "Place chassis", "Install water coil"])
q("before_after", "For the FCU7 line balance I need everything that must be done before Wire fan motor, "
  "directly or indirectly.", all=["Fit EC motor", "Mount fan deck", "Mount control box", "Place chassis"],
  none=["Mount drain pan", "Install water coil", "Install filter rack", "Fit drain hose", "Run test"])
q("before_after", "In the DAC4, once the gear train is in, which steps can start straight after it?",
  all=["Fit return spring", "Fit limit switch board"],
  none=["Install shaft clamp", "Close cover", "Stroke test"])
q("before_after", "Damper actuator, step 6: which steps have to be complete before it, including the "
  "indirect ones?", all=["Insert gear train", "Place housing base"],
  none=["Mount synchronous motor", "Fit return spring", "Install shaft clamp", "Close cover"])
q("before_after", "On the zone valve, what directly precedes Screw in bonnet? Two lines feed it, I think.",
  all=["Insert spindle", "Fit ball and seats"], none=["Clamp valve body", "Mount actuator bracket"])
q("before_after", "If the bonnet step on the ZVL5 (step 4) is on hold, what does that block? I mean all the "
  "steps after it, to the end.", all=["Mount actuator bracket", "Attach actuator head", "Leak and stroke test"],
  none=["Insert spindle", "Fit ball and seats", "Clamp valve body"])
q("before_after", "FCU7 op 20 - which ops can start right after it is done? Only the direct ones, please.",
  all=["Install water coil", "Fit drain hose"], none=["Install filter rack", "Run test", "Mount fan deck"])
q("before_after", "For the condensate pump, which step comes right after the float switch goes in?",
  all=["Fit reservoir"], none=["Connect outlet tube", "Wire alarm contact", "Function test"])
q("before_after", "On the CDP2, what has to be done before op 40 in total? We want to pre-assemble up to "
  "there.", all=["Fit pump motor", "Attach impeller", "Install float switch"],
  none=["Connect outlet tube", "Wire alarm contact", "Function test"])

# ----------------------------------------------------------------------------------- times (9)
q("times", "Working on the FCU7 line balance: how long does op 30 take?", pattern=secs(120))
q("times", "I've only got a guess for the gear train step on the damper actuator. What's its time in the "
  "instruction?", pattern=secs(90))
q("times", "The DAC4 spring station keeps falling behind. How long is the return spring job meant to take there?", pattern=secs(45))
q("times", "Total assembly time for the damper actuator DAC4 - I need it for the takt calculation.",
  pattern=secs(480))
q("times", "Zone valve ZVL5, step 2: how many seconds is that allowed?", pattern=secs(90))
q("times", "If I add up all the step times on the ZVL5, what do I get?", pattern=secs(390))
q("times", "What does the whole FCU7 routing add up to in time? Comparing it against the old unit.",
  pattern=secs(710))
q("times", "Attach actuator head on the zone valve looks very short to me - how long is it?", pattern=secs(15))
q("times", "On the fan coil unit, what's the time for wiring the fan motor? That station is our bottleneck.",
  pattern=secs(80))

# ----------------------------------------------------------------------------------- counts (7)
q("counts", "Planning the stations for the fan coil unit: how many operations are in the FCU7 routing?",
  pattern=steps_pat(10))
q("counts", "How many different part numbers does the damper actuator use? Purchasing wants the count.",
  pattern=parts_pat(10))
q("counts", "For the tool budget - how many tools does the ZVL5 need in total?", pattern=tools_pat(6))
q("counts", "We're quoting a second CDP2 line. How many steps does that pump have?", pattern=steps_pat(7))
q("counts", "How many distinct tools does the FCU7 need? I'm sizing the shadow board.", pattern=tools_pat(7))
q("counts", "The FCU7 bill looks long. How many part numbers are on it?", pattern=parts_pat(14))
q("counts", "DAC4: how many work steps are there from start to finish?", pattern=steps_pat(8))

# ----------------------------------------------------------------------------------- products_using (8)
q("products_using", "We're sending an electric screwdriver out for calibration. Which of our products use one?",
  all=["FCU7", "DAC4"], none=others("FCU7", "DAC4"))
q("products_using", "Which products are the hose clamp pliers used on? We only have two pairs.",
  all=["FCU7", "CDP2"], none=others("FCU7", "CDP2"))
q("products_using", "Part p3304 is on allocation this month. Which products need it?",
  all=["FCU7", "DAC4"], none=others("FCU7", "DAC4"))
q("products_using", "The p3314 hose clips are on backorder - which products are they fitted to?", all=["FCU7", "CDP2"],
  none=others("FCU7", "CDP2"))
q("products_using", "Which product needs the torque wrench? I want to know before I lend it out.",
  all=["ZVL5"], none=others("ZVL5"))
q("products_using", "We only have one spring winding tool in the plant. Which products depend on it?",
  all=["DAC4"], none=others("DAC4"))
q("products_using", "Stores is short of the self-tapping screws. Which products are they screwed into?", all=["FCU7", "DAC4"],
  none=others("FCU7", "DAC4"))
q("products_using", "The arbor press is due for maintenance next week - which products press anything with it?",
  all=["CDP2"], none=others("CDP2"))

# ----------------------------------------------------------------------------------- loose_step (7)
q("loose_step", "Where does the G4 filter get fitted on the fan coil unit? I need the step.",
  all=["Install filter rack"])
q("loose_step", "The clock springs for the damper actuator arrived. Which step handles them?", all=["Fit return spring"])
q("loose_step", "I've got a box of PTFE seats for the zone valve - at which step do they go in?", all=["Fit ball and seats"])
q("loose_step", "On the condensate pump, at which step does the discharge line get pushed on?",
  all=["Connect outlet tube"])
q("loose_step", "Which FCU7 step is the motor cable routed in? An operator asked me.", all=["Wire fan motor"])
q("loose_step", "DAC4 - where do the end stops get checked?", all=["Stroke test"], none=["Leak and stroke test"])
q("loose_step", "On the zone valve, which step does the pressure check? The leak tester needs a new hose.",
  all=["Leak and stroke test"])

# ----------------------------------------------------------------------------------- part_ref (6)
q("part_ref", "I found a bag of p3327 at the actuator cell. What is it?", all=["limit switch board"])
q("part_ref", "p3343 - in which zone valve step is it used, and how many go into one valve?",
  all=["Insert spindle"], pattern=r"(\b2\s*(×|x|pcs|pieces)?\s*O-rings?|quantity\W*2\b|\btwo\b|\b2 per\b)")
q("part_ref", "Which product and which step is p3312 for? It has no label on the bin.",
  all=["FCU7", "Wire fan motor"])
q("part_ref", "Quick one: what is p3366, and in which step of the pump does it go?",
  all=["reservoir", "Fit reservoir"])
q("part_ref", "At the FCU7 fan deck station, how many p3304 screws go into one unit?", pattern=r"\b6\b")
q("part_ref", "What role does p3341 have in the zone valve build?", all=["base"])

# ----------------------------------------------------------------------------------- refuse (10)
q("refuse", "What tightening torque do we set on the torque wrench for the ZVL5 bonnet?", refuse=True)
q("refuse", "A customer asked what colour the FCU7 chassis is coated in. Do we know?", refuse=True)
q("refuse", "Purchasing wants to know who supplies the EC motor for the fan coil unit.", refuse=True)
q("refuse", "Controlling is reviewing the DAC4 - what does its synchronous motor cost us?", refuse=True)
q("refuse", "How long does the impeller step take on the condensate pump? I need it for the balance.",
  refuse=True)
q("refuse", "We might take on the heat recovery ventilator HRV3. What's its first step?", refuse=True)
q("refuse", "For the DAC4 audit: which tool is used in its step 12?", refuse=True)
q("refuse", "Which operator qualification is required for the zone valve leak test?", refuse=True)
q("refuse", "Which grease grade goes into the DAC4 gear train? The dispenser is running low.", refuse=True)
q("refuse", "What test pressure do we use for the ZVL5 leak test?", refuse=True)


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, text, expect in Q:
            fh.write(json.dumps({"category": cat, "question": text, "expect": expect}) + "\n")
    counts: dict[str, int] = {}
    for cat, _, _ in Q:
        counts[cat] = counts.get(cat, 0) + 1
    print(len(Q), counts)
