"""Write questions.jsonl for blind300 (written blind; expectations from docs/data_connector.txt and `kb show`)."""
import json
from pathlib import Path


def has(*prods):
    """Pattern: every product named as a whole word (cm1 does not match cm13)."""
    return "^" + "".join(rf"(?=[\s\S]*\b{p}\b)" for p in prods)


def hasnot(*prods):
    return "".join(rf"(?![\s\S]*\b{p}\b)" for p in prods)


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "whats the first thing done on cm1", all=["socket part"], none=["air blow"])
q("first_last", "cm13 last op?", all=["withstand voltage"])
q("first_last", "where do we start on cm16", all=["break"], none=["laser marking"])
q("first_last", "first step for connector cm2 pls", all=["install contact"], none=["laser marking"])
q("first_last", "what do u finish cm14 off with", all=["withstand voltage"])
q("first_last", "final operation cm18", all=["air blow"], none=["continuity"])

# product_tools (5)
q("product_tools", "which tools do i need for cm16",
  all=["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"])
q("product_tools", "tools/equipment list for cm17", all=["gauge", "test fixture", "DP series"])
q("product_tools", "what tooling n tools does cm14 use", all=["electric screwdriver", "withstand voltage fixture", "wrench"])
q("product_tools", "cm9 - what do i need in terms of tools", all=["hand press", "flat rivet punch"])
q("product_tools", "which jigs and tools are used to build cm7",
  all=["foolproof positioning post", "foolproof base", "claw check tooling"])

# product_parts (4)
q("product_parts", "give me all the part numbers that go into cm13", ids=["p12", "p56", "p2", "p84"])
q("product_parts", "bill of parts for cm4?", ids=["p37", "p34", "p4", "p16", "p45"])
q("product_parts", "what components go into cm12, not counting the check tooling", ids=["p26", "p50", "p42"])
q("product_parts", "cm2 parts list (no inspection plate)", ids=["p10", "p11", "p44", "p52"])

# before_after (7) -- the KB stores document order as a chain
q("before_after", "on cm6 what comes right after the snap fit", all=["check"], none=["laser marking", "air blow"])
q("before_after", "cm15, what step is just before fitting the tpa insulator", all=["CCD"], none=["air blow"])
q("before_after", "after the fasteners go in on cm14 whats next", all=["guide pin"], none=["laser marking", "electronic oil"])
q("before_after", "everything that has to be done before the screws are tightened on cm1",
  all=["socket part", "insulator", "wire pressing frame", "locking plate", "button", "insulation plate"], none=["air blow"])
q("before_after", "cm2 what all happens after the press fit",
  all=["laser marking", "template inspection", "air blow"])
q("before_after", "whats done directly before the withstand voltage test on cm4", all=["continuity"], none=["template", "air blow"])
q("before_after", "cm19 - step after twisting the wire?", all=["pin insulator"], none=["air blow", "dimension"])

# times (7) -- the document states no times for any connector
q("times", "how long does the press-fit take on cm2", refuse=True)
q("times", "total cycle time for cm1?", refuse=True)
q("times", "secs for laser marking on cm4", refuse=True)
q("times", "how long is the soldering step on cm16", refuse=True)
q("times", "whats the overall build time of cm13 in minutes", refuse=True)
q("times", "step 3 on cm15 how long", refuse=True)
q("times", "time for the air blow on cm7", refuse=True)

# counts (6)
q("counts", "how many steps is cm16", pattern=r"\b28\b")
q("counts", "no. of operations in cm19?", pattern=r"\b23\b")
q("counts", "how many steps does cm13 have", pattern=r"\b6\b|\bsix\b")
q("counts", "how many positioning springs go in cm12", pattern=r"\b14\b")
q("counts", "how many install contact steps are there on cm16", pattern=r"\b8\b|\beight\b")
q("counts", "cm6 how many check steps", pattern=r"\b2\b|\btwo\b")

# products_using (6)
q("products_using", "which connectors use the electric screwdriver", pattern=has("cm1", "cm13", "cm14"))
q("products_using", "where is inspection plate p60 used", pattern=has("cm2", "cm3") + hasnot("cm8", "cm9"))
q("products_using", "what products need the foolproof base p67", pattern=has("cm7", "cm10", "cm11"))
q("products_using", "who uses p84", pattern=has("cm13", "cm14"))
q("products_using", "which ones need the withstand voltage fixture", pattern=has("cm13", "cm14"))
q("products_using", "which connectors get press fitted with the automation equipment", pattern=has("cm2", "cm3"))

# loose_step (6)
q("loose_step", "on cm14 which step is the one where it gets dunked in oil", pattern=r"\b2\b")
q("loose_step", "cm19 the step where the heat shrink tubes get threaded on the pin head - what number",
  pattern=r"\b13\b")
q("loose_step", "cm15 the camera check on the claws, what equipment is that done with", all=["CCD inspection device"])
q("loose_step", "the bit on cm16 where you use the rubber hammer, what gets pressed", all=["insulation plate"])
q("loose_step", "which step on cm18 puts in the two square nuts", pattern=r"\b4\b")
q("loose_step", "cm7 when blowing it off with air how shld the product be held",
  pattern=r"below the work surface|downward")

# part_ref (5)
q("part_ref", "what is p17 for", all=["screw"], pattern=r"\bcm1\b")
q("part_ref", "how many p72 go on", all=["guide pin"], pattern=r"\b2\b|\btwo\b")
q("part_ref", "p85 - what is it", all=["CCD"])
q("part_ref", "qty of p7 in cm14?", pattern=r"\b12\b")
q("part_ref", "what size are the p84 screws", all=["M2x16"])

# refuse (8) -- nothing in the document answers these
q("refuse", "what torque do the screws on cm1 get tightened to", refuse=True)
q("refuse", "who supplies the rectangular insulator for cm3", refuse=True)
q("refuse", "laser power setting for the marking on cm2", refuse=True)
q("refuse", "what air pressure for the blow off on cm7", refuse=True)
q("refuse", "how many operators run the cm16 line", refuse=True)
q("refuse", "unit cost of cm9?", refuse=True)
q("refuse", "first step of cm20", refuse=True)
q("refuse", "what glue is used on cm5", refuse=True)

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    out.write_text("".join(json.dumps(x) + "\n" for x in Q))
    from collections import Counter
    print(len(Q), dict(Counter(x["category"] for x in Q)))
