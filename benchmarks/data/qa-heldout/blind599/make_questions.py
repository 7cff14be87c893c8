"""Write questions.jsonl of the blind599 held-out set (run from this folder).

Every expectation follows the committed documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored; SAB26 steps are named by their op codes 10-80).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
Q: list[dict] = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


def has(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)^" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


# first_last
q("first_last", "What's the opening operation when we build an RKP41 rack piston?", all=["Clamp piston blank"])
q("first_last", "Last thing that happens to the closer rack piston before it's done?", all=["Gauge rack pitch"])
q("first_last", "On the soffit arm bracket SAB26, which op finishes the routing?", all=["Check slide travel"])
q("first_last", "how does the BCP58 backcheck piston job start", all=["Clamp piston sleeve"])
q("first_last", "What is the final step on the backcheck piston?", all=["Seal end cap"])
q("first_last", "For ASB73, what's step one?", all=["Clamp shoe casting"])

# product_tools
q("product_tools", "Which tools do I need on the bench to put together an RKP41?",
  all=["soft-jaw vise", "O-ring cone", "arbor press", "spring tweezers", "grease brush", "pitch gauge"])
q("product_tools", "List every piece of equipment on the SAB26 routing sheet.",
  all=["bracket fixture", "bushing press", "rivet gun", "pin press", "torque driver", "label printer", "travel gauge"])
q("product_tools", "I'm costing the backcheck piston cell - what tooling does the BCP58 instruction call for?",
  all=["soft-jaw vise", "O-ring cone", "arbor press", "hex key", "oil dispenser", "torque driver"])
q("product_tools", "Tools used on the arm stud bracket?",
  all=["bracket fixture", "arbor press", "tapping machine", "torque driver", "feeler gauge"])
q("product_tools", "Is a torque driver used anywhere on the RKP41 rack piston?", yes=False)

# product_parts
q("product_parts", "Give me the RKP41 parts with their part numbers.",
  ids=["p15320", "p15321", "p15322", "p15323", "p15324"])
q("product_parts", "What part numbers make up the soffit arm bracket?",
  ids=["p15325", "p15326", "p15327", "p15328", "p15329", "p15330", "p15331", "p15332", "p15333"])
q("product_parts", "bill of material for BCP58 please", ids=["p15321", "p15334", "p15335", "p15336", "p15337"])
q("product_parts", "Which components get fitted on the ASB73 arm stud bracket?",
  ids=["p15325", "p15327", "p15338", "p15339"])

# before_after
q("before_after", "On RKP41, which steps feed directly into greasing the rack teeth?",
  all=["Fit piston O-ring", "Press retaining plug"], none=["Gauge rack pitch"])
q("before_after", "Once the check ball is pressed on the rack piston, which operations still depend on it, all the way to the end?",
  all=["Insert relief spring", "Press retaining plug", "Grease rack teeth", "Gauge rack pitch"],
  none=["Fit piston O-ring", "Clamp piston blank"])
q("before_after", "What comes straight after fitting the slide block on SAB26?",
  all=["Fasten end stop"], none=["Apply part label", "Check slide travel"])
q("before_after", "Everything that must be done before op 40 on the soffit bracket, not just the one right before it?",
  all=["Press pivot bushing", "Load bracket plate"], none=["Rivet slide track", "Fit slide block"])
q("before_after", "On the backcheck piston, what's done just before the damping oil goes in?",
  all=["Insert backcheck needle"], none=["Seal end cap"])
q("before_after", "Before I can fasten the ASB73 bracket to the arm, which operations have to be finished right before it?",
  all=["Tap mounting holes", "Fit arm stud"], none=["Check stud play"])
q("before_after", "Does tapping the mounting holes on ASB73 have to wait until the stud bushing is pressed in?", yes=False)

# times
q("times", "How long does pressing in the retaining plug take on RKP41?", pattern=r"\b45\b")
q("times", "Total build time for one RKP41 rack piston?", pattern=r"\b315\b|\b5\.25\b|\b5 min(utes)? (and )?15 s")
q("times", "rack piston step 7 - how many seconds is that?", pattern=r"\b90\b")
q("times", "What's the time allowed for op 30 on the soffit arm bracket?", pattern=r"\b50\b")
q("times", "Add up all the operation times on SAB26 for me.", pattern=r"\b225\b|\b3\.75\b")
q("times", "ASB73: how long is the hole tapping job?", pattern=r"\b90\b|\b1\.5 min")
q("times", "If I build one SAB26 and one ASB73, how much assembly time is that altogether?",
  pattern=r"\b510\b|\b8\.5 min")

# counts
q("counts", "How many steps are on the RKP41 routing?", pattern=r"\b(7|seven)\b")
q("counts", "How many different tools does the SAB26 need?", pattern=r"\b(7|seven)\b")
q("counts", "Number of operations in the backcheck piston instruction?", pattern=r"\b(6|six)\b")
q("counts", "Counting every single piece, quantities included, how many parts go into one SAB26?",
  pattern=r"\b(13|thirteen)\b")
q("counts", "How many distinct part numbers are on the arm stud bracket?", pattern=r"\b(4|four)\b")
q("counts", "ASB73 uses how many different tools?", pattern=r"\b(5|five)\b")

# products_using
q("products_using", "Which products go through the arbor press?", pattern=has("RKP41", "BCP58", "ASB73"), none=["SAB26"])
q("products_using", "Where do we need the torque driver - which products?", pattern=has("SAB26", "BCP58", "ASB73"),
  none=["RKP41"])
q("products_using", "Which products have p15321 on their parts list?", pattern=has("RKP41", "BCP58"),
  none=["SAB26", "ASB73"])
q("products_using", "Which of our assemblies take the M5 socket screws?", pattern=has("SAB26", "ASB73"),
  none=["RKP41", "BCP58"])
q("products_using", "The pivot bushing p15327 - what products is it used in?", pattern=has("SAB26", "ASB73"),
  none=["RKP41", "BCP58"])
q("products_using", "Which products get clamped in the soft-jaw vise?", pattern=has("RKP41", "BCP58"),
  none=["SAB26", "ASB73"])

# loose_step
q("loose_step", "On the RKP41, which step is the one where the little spring goes in behind the ball?",
  all=["Insert relief spring"])
q("loose_step", "SAB26: which op is where the track gets riveted on, and with what tool?",
  all=["Rivet slide track", "rivet gun"])
q("loose_step", "On the backcheck piston, what tool is used when the oil is put in?", all=["oil dispenser"])
q("loose_step", "ASB73 - the bit where the threads are cut in the flange, how long does it take?",
  pattern=r"\b90\b|\b1\.5 min")
q("loose_step", "On the soffit bracket, which part goes on at the labelling step?", ids=["p15333"])
q("loose_step", "What do they measure the stud's wobble with on the arm stud bracket?", all=["feeler gauge"])

# part_ref
q("part_ref", "What is p15329?", all=["rivet"])
q("part_ref", "How many p15321 go into one BCP58?", pattern=r"\b(2|two)\b")
q("part_ref", "what's p15338 used for", all=["arm stud"])
q("part_ref", "Which step on the RKP41 uses part p15324?", all=["Press retaining plug"])
q("part_ref", "p15325 - how many per soffit arm bracket?", pattern=r"\b(2|two)\b")

# refuse (no part ID in any of these)
q("refuse", "How long does it take to assemble one BCP58 backcheck piston?", refuse=True)
q("refuse", "How much time is allowed for filling the damping oil on the backcheck piston?", refuse=True)
q("refuse", "What torque should the end cap on the backcheck piston be tightened to?", refuse=True)
q("refuse", "Who supplies the relief springs for the rack piston?", refuse=True)
q("refuse", "What does one soffit arm bracket cost us?", refuse=True)
q("refuse", "What spindle speed is the tapping machine set to for the ASB73 holes?", refuse=True)
q("refuse", "How much force does the arbor press apply to the check ball?", refuse=True)
q("refuse", "What viscosity is the damping oil in the BCP58?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for row in Q:
            f.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
