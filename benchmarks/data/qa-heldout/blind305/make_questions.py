"""Write questions.jsonl for held-out set blind305 (written blind; see README.md)."""
import json
from pathlib import Path


def prods(*names):
    """Regex that needs every product as a whole word, in any order."""
    return "^" + "".join(rf"(?=[\s\S]*\b{n}\b)" for n in names)


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "what do I do first when I start a cm1?", all=["socket part"])
q("first_last", "On cm4, what's the opening job before anything gets fitted?", all=["laser marking"])
q("first_last", "first thing to do on the cm16 connector?", all=["break"])
q("first_last", "What's the final operation for cm13 - the very last thing?", all=["withstand voltage"])
q("first_last", "cm14: which step closes out the whole job?", all=["withstand voltage"])
q("first_last", "when I'm finishing off a cm15, what's the last thing I do to it?", all=["air blow"])

# product_tools (5)
q("product_tools", "Which tools do I need to have at my bench to build the pressure reducing valve prv1?",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "what tools and fixtures get used across the cm14 build?",
  all=["electric screwdriver", "wrench", "positioning plate", "withstand voltage fixture"])
q("product_tools", "Tools for cm13 please - what am I going to be using?",
  all=["electric screwdriver", "withstand voltage fixture"])
q("product_tools", "For cm7, what jigs or tooling are involved from start to end?",
  all=["foolproof positioning post", "foolproof base", "claw check tooling"])
q("product_tools", "cm8 - what kit do I use on it?", all=["pneumatic press", "inspection plate"])

# product_parts (4)
q("product_parts", "Give me every part number that goes into the prv1 valve.",
  ids=["p201", "p202", "p203", "p204", "p205", "p206", "p207", "p208", "p209", "p210", "p211", "p212"])
q("product_parts", "What parts make up a cm13? part numbers are fine", ids=["p12", "p56", "p2", "p84"])
q("product_parts", "which components end up in cm3? I don't mean the inspection plate, just the real parts",
  ids=["p35", "p32", "p51", "p44"])
q("product_parts", "List the bits that get built into cm5 (leave out the inspection plate)",
  ids=["p36", "p52", "p43"])

# before_after (7)  prv1: real precedence; connectors: document order (the KB chains them)
q("before_after", "On the valve, what has to be done right before the diaphragm can go on?",
  all=["lock nut"], none=["spring seat", "Press-fit valve seat"])
q("before_after", "prv1: once the spring assembly and bonnet are on, what can I do next?",
  all=["Pre-tighten", "torque"])
q("before_after", "Everything that needs finishing before I can push the stem assembly through into the body on prv1?",
  all=["Insert valve stem", "stem O-ring", "guide bushing"],
  none=["seat O-ring", "Press-fit valve seat", "spring seat", "diaphragm"])
q("before_after", "Does the bonnet pre-tightening on prv1 have to wait for the valve seat to be pressed in?", yes=False)
q("before_after", "cm7 - after snapping the insulator onto the plate, what's the next step?", all=["post-snap"])
q("before_after", "on cm2 what comes just before the laser marking?", all=["press-fit"], none=["template"])
q("before_after", "For cm14, which step is done immediately before the guide pins go in?", all=["fastener"])

# times (7)  prv1 only (the connectors state no times)
q("times", "How long should it take to slide the valve stem into the core?", pattern=r"\b138\b")
q("times", "what's the time for op 30 on prv1?", pattern=r"\b71\b")
q("times", "Total assembly time for one prv1, adding all the operations up?",
  pattern=r"\b1,?135\b|\b18\.9\b")
q("times", "how many seconds is the final torque-up of the bonnet on the valve?", pattern=r"\b78\b")
q("times", "Time allowed for getting the O-ring onto the valve seat?", pattern=r"\b124\b")
q("times", "prv1, how long does screwing down the lock nut take?", pattern=r"\b58\b")
q("times", "Which is the longest single job on prv1, and how long is it?",
  all=["stem assembly"], pattern=r"\b147\b")

# counts (6)
q("counts", "how many steps are there in the cm19 process?", pattern=r"\b23\b")
q("counts", "How many operations does the prv1 valve have?", pattern=r"\b12\b")
q("counts", "How many positioning springs go into one cm7?", pattern=r"\b6\b")
q("counts", "cm6 - how many positioning springs altogether?", pattern=r"\b4\b")
q("counts", "number of springs I fit in a cm12?", pattern=r"\b14\b")
q("counts", "How many different tools does the prv1 build need?", pattern=r"\b4\b|\bfour\b")

# products_using (6)
q("products_using", "Which connectors need the electric screwdriver?", pattern=prods("cm1", "cm13", "cm14"))
q("products_using", "Where do the p84 pan head screws get used?", pattern=prods("cm13", "cm14"))
q("products_using", "Which products is part p44 used in?", pattern=prods("cm1", "cm2", "cm3"))
q("products_using", "what products use the foolproof base?", pattern=prods("cm7", "cm10", "cm11"))
q("products_using", "The inspection plate p63 - which connectors is that checked on?", pattern=prods("cm8", "cm9"))
q("products_using", "Which product needs an O-ring tool?", pattern=r"\bprv1\b")

# loose_step (6)
q("loose_step", "On prv1, which op number is the one where the bushing gets shoved into the body?",
  pattern=r"\b100\b")
q("loose_step", "where does the stem get its rubber ring on the valve - which step is that?",
  pattern=r"stem O-ring|\bop\s*80\b|\b80\b")
q("loose_step", "the bit on cm14 where the part gets dunked in oil - what's that step called and what oil?",
  all=["immerse"], ids=["p83"])
q("loose_step", "on cm19, when I shrink the tubing with heat, what temperature does the machine need?",
  pattern=r"\b290\b")
q("loose_step", "How hot for tinning the stripped wire ends on cm16?", pattern=r"\b420\b")
q("loose_step", "when I blow the cm7 out with the air gun, how am I supposed to hold it?",
  pattern=r"below|downward")

# part_ref (5)
q("part_ref", "what is p17 and where does it go?", all=["screw"], pattern=r"\bcm1\b")
q("part_ref", "how many of part p29 do I need?", pattern=r"\b6\b")
q("part_ref", "What's p212?", all=["lock nut"])
q("part_ref", "p72 - what is it and how many per connector?", all=["guide pin"], pattern=r"\b2\b")
q("part_ref", "what do we use p83 for?", all=["oil"])

# refuse (8): nothing in the documents answers these
q("refuse", "How long does the laser marking take on cm4?", refuse=True)
q("refuse", "what's the total cycle time for a cm19?", refuse=True)
q("refuse", "How many seconds for the snap-fit on cm6?", refuse=True)
q("refuse", "What torque value, in Nm, does the bonnet get tightened to on the valve?", refuse=True)
q("refuse", "who supplies the insulation plate for cm12?", refuse=True)
q("refuse", "How much does one pressure reducing valve cost to build?", refuse=True)
q("refuse", "how many operators work on the cm16 line?", refuse=True)
q("refuse", "How long does pressing the contacts flush take on cm8?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(x) + "\n" for x in Q))
print(len(Q), "questions ->", out)
