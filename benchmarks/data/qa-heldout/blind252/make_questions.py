"""Write questions.jsonl for held-out set blind252 (written blind; see README.md)."""
import json
from pathlib import Path


def prods(*names):
    """Whole-word pattern: every named connector appears, no other cmN does."""
    pos = "".join(rf"(?=.*\b{n}\b)" for n in names)
    others = "|".join(rf"{n[2:]}\b" for n in names)
    return rf"(?s)^{pos}(?!.*\bcm(?!{others})\d+\b)"


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "What's the very first thing you do when building cm1?", all=["socket part"])
q("first_last", "cm13 - which operation closes out the process?", all=["withstand voltage"])
q("first_last", "How does the cm16 job start?", all=["break"])
q("first_last", "Last operation on the cm14 connector?", all=["withstand voltage"])
q("first_last", "For cm19, what's step one?", all=["carrier tape"])
q("first_last", "what do you begin with on cm3", all=["install contact"])

# product_tools (5)
q("product_tools", "Which fixtures and tooling do I need to set out for cm7?",
  all=["foolproof positioning post", "foolproof base", "claw check tooling"])
q("product_tools", "What tools get used across the whole cm14 assembly?",
  all=["electric screwdriver", "wrench", "withstand voltage fixture"])
q("product_tools", "List the gauges and test equipment used on cm17.",
  all=["go/no-go gauge", "test fixture", "DP series"])
q("product_tools", "What equipment and tooling does cm9 call for?",
  all=["hand press", "flat rivet punch", "inspection plate"])
q("product_tools", "Which tools does the cm13 process use?",
  all=["electric screwdriver", "withstand voltage fixture"])

# product_parts (4)
q("product_parts", "Which component parts go into cm3? Part numbers please.", ids=["p35", "p51", "p32", "p44"])
q("product_parts", "What parts make up the cm6 connector (not the check tooling)?", ids=["p27", "p47", "p58"])
q("product_parts", "give me the bill of parts for cm10, just the components", ids=["p25", "p9", "p48"])
q("product_parts", "Which parts are assembled in cm2?", ids=["p10", "p11", "p52", "p44"])

# before_after (7) - document order only
q("before_after", "On cm15, what's done right after the CCD inspection?", all=["TPA"], none=["laser marking"])
q("before_after", "In cm7, which step comes immediately before the snap-fit?", all=["pre-snap"], none=["post-snap"])
q("before_after", "What follows the snap-fit on cm10?", all=["post-snap"], none=["pre-snap", "laser marking"])
q("before_after", "On cm2, what has to be finished before the laser marking?",
  all=["install contact", "press-fit"], none=["template inspection", "air blow"])
q("before_after", "cm4: what's the step just before the withstand voltage test?",
  all=["continuity"], none=["template inspection"])
q("before_after", "Once the snap-fit is done on cm13, what's left to do?",
  all=["fastener", "air blow", "withstand voltage"], none=["laser marking"])
q("before_after", "Before the screws go in on cm1, which operations must already be complete?",
  all=["socket part", "insulator", "wire pressing frame", "locking plate", "button", "insulation plate"],
  none=["air blow"])

# times (7) - the document states no step times: refusals
q("times", "How long does it take to assemble a cm1 from start to finish?", refuse=True)
q("times", "What's the cycle time for the snap-fit on cm10?", refuse=True)
q("times", "How many seconds does step 3 of cm2 take?", refuse=True)
q("times", "how long is the laser marking on cm9", refuse=True)
q("times", "Roughly how much time should I budget for the CCD inspection in cm15?", refuse=True)
q("times", "What's the total work content of the cm8 routing in minutes?", refuse=True)
q("times", "How long does fitting the guide pins take on cm14?", refuse=True)

# counts (6)
q("counts", "How many steps are there in the cm16 process?", pattern=r"\b28\b")
q("counts", "How many positioning springs go into a cm12?", pattern=r"\b14\b")
q("counts", "How many threaded open socket parts does cm14 take?", pattern=r"\b12\b")
q("counts", "Number of positioning claws fitted in cm15?", pattern=r"\b3\b")
q("counts", "In total, how many positioning springs are installed on cm6?", pattern=r"\b4\b")
q("counts", "how many operations does cm18 have", pattern=r"\b22\b")

# products_using (6)
q("products_using", "Which connectors need an electric screwdriver?", pattern=prods("cm1", "cm13", "cm14"))
q("products_using", "Where is the foolproof base used?", pattern=prods("cm7", "cm10", "cm11"))
q("products_using", "Which products are checked with inspection plate p63?", pattern=prods("cm8", "cm9"))
q("products_using", "What connectors use part p25?", pattern=prods("cm10", "cm11"))
q("products_using", "Which connectors involve a hand press somewhere?", pattern=prods("cm9", "cm16", "cm18", "cm19"))
q("products_using", "Which products use the p84 screws?", pattern=prods("cm13", "cm14"))

# loose_step (6)
q("loose_step", "On cm19, how long does the heat-shrink machine have to warm up before use?",
  pattern=r"\b10\s*min|\b600\b")
q("loose_step", "What temperature do they tin the stripped wires at on cm16?", all=["420", "450"])
q("loose_step", "What does the part get dipped into on cm14?", all=["electronic oil"])
q("loose_step", "How should I hold the connector when blowing it off with the air gun on cm7?",
  all=["rotat"], pattern=r"down")
q("loose_step", "For the marking on cm2, how tall should the characters be?", all=["1.8"])
q("loose_step", "On cm18, what's the gap requirement when you check with the 1.6 mm feeler gauge?",
  pattern=r"0\.5\s*(-|–|to)\s*1\.5")

# part_ref (5)
q("part_ref", "What is p17 used for in cm1?", all=["screw"])
q("part_ref", "what's p85?", all=["CCD"])
q("part_ref", "How many of p72 does cm14 need?", all=["guide pin"], pattern=r"\b2\b|\btwo\b")
q("part_ref", "What is part p83 in the connector docs?", all=["electronic oil"])
q("part_ref", "p70 - what is it and where is it used?", all=["wrench"], pattern=r"\bcm14\b")

# refuse (8) - not in the documents, no part ID in the question
q("refuse", "What torque should the M4 slot screws on cm1 be tightened to?", refuse=True)
q("refuse", "What test voltage is applied in the cm13 withstand voltage test?", refuse=True)
q("refuse", "Which laser marking machine model do we use for cm6?", refuse=True)
q("refuse", "How many operators are staffed on the cm16 line?", refuse=True)
q("refuse", "What's the maximum contact resistance allowed in the cm18 continuity test?", refuse=True)
q("refuse", "What air pressure is the high-pressure air blow on cm7 set to?", refuse=True)
q("refuse", "Who is the supplier of the positioning springs for cm12?", refuse=True)
q("refuse", "What solder alloy is used for the soldering on cm16?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(r, ensure_ascii=False) + "\n" for r in Q), encoding="utf-8")
if __name__ == "__main__":
    from collections import Counter
    print(len(Q), Counter(r["category"] for r in Q))
