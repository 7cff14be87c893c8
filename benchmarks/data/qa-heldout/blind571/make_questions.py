"""Write questions.jsonl of the blind571 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Products: MB40 (smoke detector mounting base), RB22 (relay
detector base), HBD7 (hinged battery door), SBD3 (sliding battery door).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids: str) -> str:
    """A pattern that every product ID in ids appears as a whole word."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last
q("first_last", "What's the very first thing you do when building an MB40?", all=["Load base plate"])
q("first_last", "Which operation finishes off the smoke detector mounting base?", all=["Continuity check"])
q("first_last", "RB22 - where does the routing start?", all=["Clamp base housing"])
q("first_last", "last op on the relay detector base RB22?", all=["Relay function test"])
q("first_last", "What is the final step before an HBD7 door is done?", all=["Cycle test"])
q("first_last", "How does assembly of the sliding battery door begin?", all=["Load door slide"])

# product_tools
q("product_tools", "Give me the full tool list for the MB40 mounting base.",
  all=["base fixture", "arbor press", "torque screwdriver", "spring hook", "gasket roller", "snap fixture",
       "label applicator", "continuity tester"])
q("product_tools", "What equipment do I need at the line to build RB22?",
  all=["relay base nest", "arbor press", "ESD tweezers", "soldering station", "torque screwdriver",
       "snap fixture", "label applicator", "relay tester"])
q("product_tools", "Which tools are used across the whole HBD7 instruction?",
  all=["door nest", "arbor press", "pick tool", "spring hook", "gasket roller", "cycle test rig"])
q("product_tools", "tools for SBD3?",
  all=["slide fixture", "pick tool", "spring hook", "crimping pliers", "heat staking tool", "test frame"])
q("product_tools", "Do we need a torque screwdriver anywhere on the hinged battery door?", yes=False)

# product_parts
q("product_parts", "List every part number that goes into MB40.",
  ids=["p14860", "p14861", "p14862", "p14863", "p14864", "p14865", "p14866"])
q("product_parts", "What's on the bill of materials for the relay detector base?",
  ids=["p14867", "p14861", "p14868", "p14862", "p14869", "p14870", "p14866"])
q("product_parts", "Which parts do I have to stage for an HBD7?",
  ids=["p14871", "p14872", "p14873", "p14874", "p14875"])
q("product_parts", "what parts does the sliding battery door SBD3 consist of",
  ids=["p14876", "p14877", "p14874", "p14878", "p14879"])

# before_after
q("before_after", "On MB40, which steps have to be finished right before the rating label can go on?",
  all=["Drive terminal screws", "Bond ceiling gasket", "Snap tamper lever"], none=["Continuity check"])
q("before_after", "Everything that has to be done on MB40 before the tamper lever gets snapped in?",
  all=["Load base plate", "Fit locking spring"],
  none=["Press terminal block", "Drive terminal screws", "Bond ceiling gasket", "Apply rating label",
        "Continuity check"])
q("before_after", "Once the relay module is in on RB22, which operations directly depend on it?",
  all=["Solder relay pins", "Fit light guide"], none=["Clamp base housing", "Snap relay cover", "Relay function test"])
q("before_after", "For RB22, which operations come after pressing the terminal block, directly or further down the line?",
  all=["Solder relay pins", "Drive terminal screws", "Snap relay cover", "Apply rating label", "Relay function test"],
  none=["Insert relay module", "Fit light guide", "Clamp base housing"])
q("before_after", "What must be done immediately before the pull tab can be attached on SBD3?",
  all=["Fit latch spring", "Crimp battery contacts"], none=["Slide check"])
q("before_after", "Do the battery contacts on SBD3 have to wait until the detent ball is in?", yes=False)
q("before_after", "Does the MB40 continuity check have to wait for the ceiling gasket?", yes=True)
q("before_after", "On the HBD7, what's the next job once the hinge pins are pressed?",
  all=["Insert latch slider"], none=["Load door panel"])

# times
q("times", "How long do the terminal screws take on MB40?", pattern=r"\b90\b|1\.5 min")
q("times", "Total assembly time for one smoke detector mounting base MB40?", pattern=r"\b405\b|6 min 45|6:45|6\.75 min")
q("times", "What's the time for op 40 on RB22?", pattern=r"\b75\b")
q("times", "how long does a complete RB22 take to build, all steps added up", pattern=r"\b485\b|8 min 5\b|8:05")
q("times", "How much time is allowed for the cycle test on the hinged battery door?", pattern=r"\b150\b|2\.5 min")
q("times", "Step 2 of HBD7, how many seconds?", pattern=r"\b40\b")
q("times", "What does HBD7 add up to in total work content?", pattern=r"\b330\b|5\.5 min|5 min 30")

# counts
q("counts", "How many steps are in the MB40 routing?", pattern=r"\b(8|eight)\b")
q("counts", "how many operations does the relay detector base have", pattern=r"\b(9|nine)\b")
q("counts", "How many different tools does HBD7 call for?", pattern=r"\b(6|six)\b")
q("counts", "How many different part numbers are used on the sliding battery door?", pattern=r"\b(5|five)\b")
q("counts", "Count of distinct tools on RB22?", pattern=r"\b(8|eight)\b")
q("counts", "How many steps does SBD3 have?", pattern=r"\b(6|six)\b")

# products_using
q("products_using", "Which products need the arbor press?", pattern=both("MB40", "RB22", "HBD7"), none=["SBD3"])
q("products_using", "Which products is the spring hook used on?", pattern=both("MB40", "HBD7", "SBD3"),
  none=["RB22"])
q("products_using", "Which of our products use the pick tool?", pattern=both("HBD7", "SBD3"), none=["MB40", "RB22"])
q("products_using", "What products is part p14862 built into?", pattern=both("MB40", "RB22"), none=["HBD7", "SBD3"])
q("products_using", "p14874 shows up in which assemblies?", pattern=both("HBD7", "SBD3"), none=["MB40", "RB22"])
q("products_using", "Is the gasket roller shared between products? Which ones use it?", pattern=both("MB40", "HBD7"),
  none=["RB22", "SBD3"])

# loose_step
q("loose_step", "What tool handles the foam seal on the back of the MB40 plate?", all=["gasket roller"])
q("loose_step", "On RB22, how long is the soldering of the relay legs?", pattern=r"\b75\b")
q("loose_step", "Which tool is used when the little spring goes in behind the slider on HBD7?", all=["spring hook"])
q("loose_step", "For SBD3, which part goes on in the heat-staking step?", ids=["p14879"])
q("loose_step", "Which operation on MB40 is the one where the tamper arm clicks into place?", all=["Snap tamper lever"])
q("loose_step", "RB22: what part do I need when the LED light pipe gets pushed in?", ids=["p14869"])

# part_ref
q("part_ref", "What is p14863 for?", all=["locking spring"])
q("part_ref", "How many of p14862 go into one RB22?", pattern=r"\b(6|six)\b")
q("part_ref", "Where does part p14878 get fitted?", all=["battery contacts"], pattern=r"\bSBD3\b")
q("part_ref", "Which RB22 step uses p14869?", all=["Fit light guide"])
q("part_ref", "how many p14872 per HBD7 door", pattern=r"\b(2|two)\b")

# refuse
q("refuse", "How long does the slide check on SBD3 take?", refuse=True)
q("refuse", "What's the total build time for the sliding battery door?", refuse=True)
q("refuse", "What torque are the MB40 terminal screws tightened to?", refuse=True)
q("refuse", "Who supplies the relay module for RB22?", refuse=True)
q("refuse", "How many HBD7 doors does the line make per shift?", refuse=True)
q("refuse", "What colour is the door gasket on the HBD7?", refuse=True)
q("refuse", "What temperature is the heat staking tool set to for SBD3?", refuse=True)
q("refuse", "What's the first step for the smoke detector head SDH9?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for row in Q:
            f.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
