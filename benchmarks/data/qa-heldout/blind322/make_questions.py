"""Write questions.jsonl of the blind322 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*present):
    """A whole-word pattern: every product in present must be named."""
    return "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in present)


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "I'm setting up the station for KBC4 this morning - what's the very first job on it?", all=["Load base housing"])
q("first_last", "On the kettle body connector KBC7, what's the last thing done before the part leaves the station?", all=["Continuity test"])
q("first_last", "LHG2 flip lid hinge: which operation does the process end with?", all=["Cycle test"])
q("first_last", "where does the LHS5 spout flap build start", all=["Load spout flap"])
q("first_last", "Final operation on LHS5 please?", all=["Check flap return"])
q("first_last", "Starting a new batch of KBC7 - which op do I do first?", all=["Load connector body"])

# product_tools (5)
q("product_tools", "I'm stocking the tool board for the KBC4 base connector. Which tools does the whole build need?",
  all=["base fixture", "pin press", "contact pliers", "cable clamp pliers", "soldering iron", "torque driver", "hipot tester"])
q("product_tools", "List every tool used to put a KBC7 together.",
  all=["connector nest", "pin press", "contact pliers", "clip pliers", "seal press", "soldering iron", "torque driver", "continuity tester"])
q("product_tools", "What tooling has to be at the bench for the LHG2 lid hinge, start to finish?",
  all=["hinge fixture", "spring hook", "arbor press", "pin press", "torque driver", "lid cycle tester"])
q("product_tools", "Which tools will I need for the spout flap hinge LHS5?",
  all=["flap nest", "seal press", "spring hook", "pin press", "force gauge"])
q("product_tools", "Quick one: is a soldering iron needed anywhere on the LHG2 hinge?", yes=False)

# product_parts (4)
q("product_parts", "Kitting KBC4 - give me all the part numbers that go into it.",
  ids=["p10720", "p10721", "p10722", "p10723", "p10724", "p10725", "p10726"])
q("product_parts", "Which parts does a KBC7 body connector consist of?",
  ids=["p10727", "p10728", "p10729", "p10730", "p10731", "p10732", "p10726"])
q("product_parts", "I need the complete parts list for the LHG2 flip lid hinge.",
  ids=["p10733", "p10734", "p10735", "p10736", "p10737", "p10738", "p10726"])
q("product_parts", "What parts get used building the LHS5?",
  ids=["p10739", "p10731", "p10734", "p10736"])

# before_after (7)
q("before_after", "On KBC4, before the two ring contacts can go in, what's everything that has to be done already?",
  all=["Insert centre pin", "Load base housing"], none=["Route mains cable", "Solder contact leads", "Screw bottom cover", "Hipot test"])
q("before_after", "The lead soldering on KBC4 - which operations does it wait on directly?",
  all=["Fit ring contacts", "Route mains cable"], none=["Screw bottom cover", "Hipot test"])
q("before_after", "Once the steam thermostat is clipped onto the KBC7 body, what operation follows it?",
  all=["Press seal ring"], none=["Insert contact sleeve", "Fit spring contacts"])
q("before_after", "KBC7: can I go ahead and solder the thermostat leads while the seal ring still isn't pressed in?", yes=False)
q("before_after", "For the LHG2 hinge, what does pressing the hinge pin have to wait for?",
  all=["Insert torsion spring", "Fit rotary damper"], none=["Fit release button", "Screw hinge cover", "Cycle test"])
q("before_after", "On LHG2, does the torsion spring have to be in before the rotary damper can be fitted?", yes=False)
q("before_after", "LHS5: after the seal is pressed into the flap rim, what's the next step?",
  all=["Insert torsion spring"], none=["Press hinge pin", "Check flap return"])

# times (7)
q("times", "How long does the hipot test take on a KBC4?", pattern=r"\b120\b|\b2(\.0)? ?min")
q("times", "What's the total assembly time for one KBC4 base connector?", pattern=r"\b420\b|\b7(\.0)? ?min")
q("times", "KBC7 op 30 - how many seconds is that?", pattern=r"\b45\b")
q("times", "Adding up every op, how long does one KBC7 take from loading the body to the continuity test?",
  pattern=r"\b270\b|\b4\.5 ?min")
q("times", "How much time is planned for fitting the rotary damper on LHG2?", pattern=r"\b60\b|\b1(\.0)? ?min")
q("times", "If one person does every step, how long does one LHG2 lid hinge take in total?", pattern=r"\b400\b")
q("times", "How long should I budget for step 4 on the KBC4?", pattern=r"\b50\b")

# counts (6)
q("counts", "How many steps are in the KBC7 routing?", pattern=r"\b(8|eight)\b")
q("counts", "How many operations does the LHS5 spout flap go through?", pattern=r"\b(5|five)\b")
q("counts", "How many different tools does the LHG2 hinge call for?", pattern=r"\b(6|six)\b")
q("counts", "How many screws go into one KBC4?", pattern=r"\b(4|four)\b")
q("counts", "Count of distinct part numbers in the KBC4 build?", pattern=r"\b(7|seven)\b")
q("counts", "how many steps has the LHG2 work instruction got", pattern=r"\b(7|seven)\b")

# products_using (6)
q("products_using", "Our torque driver is going out for calibration - which products use it?",
  pattern=prods("KBC4", "KBC7", "LHG2"), none=["LHS5"])
q("products_using", "If the pin press goes down, which products are affected?",
  pattern=prods("KBC4", "KBC7", "LHG2", "LHS5"))
q("products_using", "Which of our products need the spring hook?",
  pattern=prods("LHG2", "LHS5"), none=["KBC4", "KBC7"])
q("products_using", "We're low on the self-tapping screws. Which products take them?",
  pattern=prods("KBC4", "KBC7", "LHG2"), none=["LHS5"])
q("products_using", "Which products is the silicone seal ring fitted to?",
  pattern=prods("KBC7", "LHS5"), none=["KBC4", "LHG2"])
q("products_using", "Where do we use a soldering iron - on which products?",
  pattern=prods("KBC4", "KBC7"), none=["LHG2", "LHS5"])

# loose_step (6)
q("loose_step", "On KBC7, which step is the one where the rubber ring gets squeezed into the groove round the body?",
  all=["Press seal ring"])
q("loose_step", "KBC4 - at the point where the power cord gets laid into the strain relief, what tool do I grab?",
  all=["cable clamp pliers"])
q("loose_step", "LHG2: the step where the little button that opens the lid gets snapped in - what's it called, and which part goes in?",
  all=["Fit release button", "p10737"])
q("loose_step", "On the spout flap, when we check how hard it pulls itself shut, what tool is used?", all=["force gauge"])
q("loose_step", "KBC7, the job where the thermostat wires get joined to the contacts - how long is that?", pattern=r"\b50\b")
q("loose_step", "For LHG2, the open-and-close endurance run on the lid - which step number is that?", pattern=r"\b7\b")

# part_ref (5)
q("part_ref", "What is p10735 for?", all=["rotary damper"])
q("part_ref", "How many of p10729 go into one KBC7?", pattern=r"\b(3|three)\b")
q("part_ref", "Where is p10724 used?", all=["cable clamp", "KBC4"])
q("part_ref", "what's p10739 on the LHS5", all=["spout flap"])
q("part_ref", "Which step fits part p10728, and on what product?", all=["Insert contact sleeve", "KBC7"])

# refuse (8): the documents do not say
q("refuse", "What torque do the bottom cover screws on KBC4 get tightened to?", refuse=True)
q("refuse", "What test voltage is applied during the KBC4 hipot test?", refuse=True)
q("refuse", "How many minutes should one LHS5 spout flap take to assemble?", refuse=True)
q("refuse", "Who is the supplier of the steam thermostat on KBC7?", refuse=True)
q("refuse", "Which grease do we use on the LHG2 hinge boss?", refuse=True)
q("refuse", "What's the pass limit for the closing force when checking the LHS5 flap?", refuse=True)
q("refuse", "What's the first operation on the KBC9 base connector?", refuse=True)
q("refuse", "What solder alloy and iron temperature are specified for the KBC4 lead soldering?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for row in Q:
            f.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
