"""Write questions.jsonl for the blind149 held-out set (written blind: no engine answers seen)."""
import json
from pathlib import Path

ALL_PRODUCTS = ["prv1"] + [f"cm{i}" for i in range(1, 20)]


def products(want, exclude=()):
    """A whole-word pattern: every product in want named, none in exclude."""
    pos = "".join(rf"(?=.*\b{p}\b)" for p in want)
    neg = "".join(rf"(?!.*\b{p}\b)" for p in exclude)
    return "(?s)^" + pos + neg


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (connectors: document order; prv1 has several start and end steps, so not asked)
q("first_last", "uh what do we kick off cm nineteen with", all=["carrier tape"])
q("first_last", "so on cm16 whats the very first thing you do", all=["break off"])
q("first_last", "last operation on cm13 what is it", all=["withstand voltage"], none=["air blow"])
q("first_last", "okay for cm fourteen what's the final step at the end", all=["withstand voltage"], none=["air blow"])
q("first_last", "cm2 first job what is it", all=["install contact"], none=["laser marking"])
q("first_last", "hey um what do they start cm1 off with", all=["socket part"], none=["laser marking"])

# product_tools
q("product_tools", "what tools am i gonna need for the whole prv1 valve",
  all=["o-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "which tools are used anywhere on cm thirteen", all=["screwdriver", "withstand voltage fixture"])
q("product_tools", "tools for cm1 what do i grab", all=["electric screwdriver"])
q("product_tools", "what tooling and equipment goes into building cm14 like all of it", all=["screwdriver", "wrench"])
q("product_tools", "cm9 which tools do i need for that one", all=["hand press", "rivet punch"])

# product_parts
q("product_parts", "give me every part number in the prv1 valve",
  ids=[f"p{i}" for i in range(201, 213)])
q("product_parts", "all the part numbers that show up for cm1 the whole list",
  ids=["p44", "p76", "p23", "p54", "p55", "p2", "p30", "p53", "p46", "p65", "p17"])
q("product_parts", "what part numbers are on cm15 including the tooling and the rod",
  ids=["p28", "p24", "p1", "p85", "p49"])
q("product_parts", "list me all the numbers for cm six parts and the check tooling too",
  ids=["p27", "p47", "p58", "p76"])

# before_after (prv1 from its After column; connectors only in document order)
q("before_after", "what has to be finished right before the spring assembly goes in on prv1",
  all=["diaphragm", "spring seat"], none=["press-fit valve seat", "pre-tighten", "apply torque"])
q("before_after", "on the valve everything that has to happen before we put the diaphragm on all the way back",
  all=["lock nut", "stem assembly", "insert valve stem", "guide bushing", "stem o-ring"],
  none=["seat o-ring", "press-fit valve seat", "spring seat", "pre-tighten", "apply torque"])
q("before_after", "prv1 once the spring assembly is on what can i do next",
  all=["pre-tighten", "torque"], none=["lock nut", "guide bushing"])
q("before_after", "does the valve seat press fit have to wait on anything",
  all=["seat o-ring"], none=["stem o-ring", "guide bushing"])
q("before_after", "for the lock nut on prv1 what's the step that has to be done directly before it",
  all=["stem assembly"], none=["diaphragm", "pre-tighten", "spring seat"])
q("before_after", "do i actually need the valve seat pressed in before i can fit the diaphragm on prv1", yes=False)
q("before_after", "cm5 what do they do just before the air blow", all=["laser marking"], none=["press-fit"])
q("before_after", "on cm fifteen after the ccd check whats next", all=["tpa"], none=["positioning claw"])

# times (prv1 stores seconds; connectors state none)
q("times", "how long does op ninety take on the valve", pattern=r"\b138\b")
q("times", "um the step where the guide bushing gets pressed in how many seconds", pattern=r"\b102\b")
q("times", "whats the total assembly time for prv1 all twelve ops added up",
  pattern=r"\b1,?135\b|18 min\w* (and )?55")
q("times", "time for applying the torque on the bonnet", pattern=r"\b78\b")
q("times", "prv1 step five how long", pattern=r"\b72\b")
q("times", "both o-ring steps together how much time is that on the valve", pattern=r"\b226\b|3 min\w* (and )?46")
q("times", "how many seconds does the laser marking take on cm4", refuse=True)

# counts
q("counts", "how many operations are there in prv1", pattern=r"\b(12|twelve)\b")
q("counts", "how many different tools does the prv1 valve use", pattern=r"\b(4|four)\b")
q("counts", "cm sixteen how many steps is that", pattern=r"\b(28|twenty[- ]eight)\b")
q("counts", "number of steps on cm19", pattern=r"\b(23|twenty[- ]three)\b")
q("counts", "how many positioning springs go into cm twelve", pattern=r"\b(14|fourteen)\b")
q("counts", "so cm1 how many steps total", pattern=r"\b(9|nine)\b")

# products_using
q("products_using", "which connectors need the electric screwdriver",
  pattern=products(["cm1", "cm13", "cm14"], ["cm2", "cm19", "prv1"]))
q("products_using", "what products use inspection plate p60", pattern=products(["cm2", "cm3"], ["cm8", "cm9", "cm5"]))
q("products_using", "um which ones use the foolproof base",
  pattern=products(["cm7", "cm10", "cm11"], ["cm6", "cm12"]))
q("products_using", "which products get done on a hand press",
  pattern=products(["cm9", "cm16", "cm18", "cm19"], ["cm8", "prv1"]))
q("products_using", "where do we use the o-ring tool which product",
  pattern=r"(?s)^(?!.*\bcm\d+\b).*\bprv1\b")
q("products_using", "which connectors take the p84 pan head screws", pattern=products(["cm13", "cm14"], ["cm1"]))

# loose_step
q("loose_step", "on the valve the bit where the seal goes onto the stem what tool is that", all=["o-ring tool"])
q("loose_step", "what op number is the one where you torque down the bonnet", pattern=r"\b(70|seventy)\b")
q("loose_step", "cm15 when they look at the claws under the camera what device do they use", pattern=r"\bp85\b")
q("loose_step", "cm19 the heat shrink preheat what temperature", pattern=r"\b290\b")
q("loose_step", "cm16 how hot for tinning the stripped wires", pattern=r"\b420\b")
q("loose_step", "for cm eight the part where the contacts get pushed flush what do they press with",
  all=["pneumatic press"])

# part_ref
q("part_ref", "what is p17 for", all=["screw"])
q("part_ref", "how many of p27 go into cm6 altogether", pattern=r"\b(4|four)\b")
q("part_ref", "what's p212", all=["lock nut"])
q("part_ref", "p29 how many in cm seven", pattern=r"\b(6|six)\b")
q("part_ref", "which products is p44 in", pattern=products(["cm1", "cm2", "cm3"], ["cm4", "cm5"]))

# refuse (no part ID in the question)
q("refuse", "what torque value do i set for the bonnet on prv1", refuse=True)
q("refuse", "whats the cycle time for cm nine", refuse=True)
q("refuse", "who supplies the diaphragm for the valve", refuse=True)
q("refuse", "what voltage do they run the withstand voltage test at on cm13", refuse=True)
q("refuse", "how many operators work the cm16 line", refuse=True)
q("refuse", "what colour is the o-ring on the valve seat", refuse=True)
q("refuse", "how much does a finished prv1 weigh", refuse=True)
q("refuse", "what torque for the pan head screws on cm fourteen", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(x) + "\n" for x in Q))
if __name__ == "__main__":
    from collections import Counter
    print(len(Q), Counter(x["category"] for x in Q))
