"""Write questions.jsonl for held-out set blind137 (written blind; see README.md)."""
import json
from pathlib import Path


def prods(*ids):
    """Whole-word pattern: every listed connector named, no other cmN named."""
    need = "".join(rf"(?=[\s\S]*\b{i}\b)" for i in ids)
    nums = "|".join(i[2:] for i in ids)
    return rf"^{need}(?![\s\S]*\bcm(?!(?:{nums})\b)\d+\b)"


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


R = {"refuse": True}

# first_last
q("first_last", "What's the very first thing done when building cm16?", pattern=r"break[- ]?off")
q("first_last", "cm13 - which operation closes out the process?", all=["withstand voltage test"])
q("first_last", "Last op on the cm14 routing?", all=["withstand voltage test"])
q("first_last", "How does cm3 start, what's step one?", all=["install contact"])
q("first_last", "which operation opens the cm1 sequence", all=["install socket part"])
q("first_last", "What do they finish cm18 with?", pattern=r"air[- ]blow")

# product_tools
q("product_tools", "List every tool or fixture needed for cm13.", all=["electric screwdriver", "withstand voltage fixture"])
q("product_tools", "what equipment do I need on the bench for cm17?", all=["go/no-go gauge", "test fixture", "DP series automatic inspection equipment"])
q("product_tools", "Which tools are used across the whole cm16 process?", all=["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"])
q("product_tools", "Tooling for cm14, all of it please", all=["electric screwdriver", "wrench", "withstand voltage fixture"])
q("product_tools", "What tools does cm4 call for?", all=["continuity tester", "round hole inspection plate"])

# product_parts
q("product_parts", "Give me all the part numbers that go into cm13.", ids=["p12", "p56", "p2", "p84"])
q("product_parts", "Every part number in the cm3 document, tooling included?", ids=["p35", "p32", "p51", "p44", "p60"])
q("product_parts", "which part numbers (parts and tooling) show up for cm12", ids=["p26", "p50", "p42", "p73"])
q("product_parts", "cm8: list all numbered parts and tools", ids=["p40", "p41", "p15", "p66", "p63"])

# before_after (document order; the KB stores a chain in document order)
q("before_after", "On cm15, what comes right after the CCD inspection?", all=["TPA"], none=["laser marking", "air blow"])
q("before_after", "cm4: which step sits immediately before the continuity test?", all=["positioning plate"], none=["withstand voltage test", "laser marking"])
q("before_after", "Before the guide pins go into cm14, what all has to be done already?",
  all=["laser marking", "electronic oil", "socket part", "snap-fit", "fastener"], none=["air blow", "withstand voltage test"])
q("before_after", "After the snap-fit on cm13, what steps are left until the end?",
  all=["fastener", "air blow", "withstand voltage"], none=["laser marking", "positioning spring"])
q("before_after", "cm7 - what's the next operation once the pre-snap claw check is done?", all=["snap-fit"], none=["post-snap", "laser marking"])
q("before_after", "On cm2, is the laser marking done before the template inspection?", yes=True)
q("before_after", "In cm5 does laser marking come ahead of the template inspection?", yes=False)

# times: the connector document states no times (cm19's 10 min preheat avoided), so refusals only
q("times", "How long does the press-fit on cm3 take?", **R)
q("times", "What's the total cycle time for cm16?", **R)
q("times", "how many seconds is step 4 of cm18", **R)
q("times", "Duration of the snap-fit step on cm10?", **R)
q("times", "How many minutes does the high-pressure air blow take on cm7?", **R)
q("times", "Total assembly time of cm1 in minutes, roughly?", **R)
q("times", "What's the standard time for installing the guide pins on cm14?", **R)

# counts
q("counts", "How many steps are in the cm16 process?", pattern=r"\b28\b")
q("counts", "number of operations for cm18?", pattern=r"\b22\b")
q("counts", "How many steps does cm19 have in total", pattern=r"\b23\b")
q("counts", "How many positioning springs get installed in cm7?", pattern=r"\b6\b")
q("counts", "cm13 - how many threaded pins go in?", pattern=r"\b12\b")
q("counts", "How many positioning claws does cm15 need?", pattern=r"\b3\b")

# products_using
q("products_using", "Which connectors need the electric screwdriver?", pattern=prods("cm1", "cm13", "cm14"))
q("products_using", "The foolproof base p67 - which connectors is it used on?", pattern=prods("cm7", "cm10", "cm11"))
q("products_using", "Which products use inspection plate p63?", pattern=prods("cm8", "cm9"))
q("products_using", "What connectors are built with a hand press?", pattern=prods("cm9", "cm16", "cm18", "cm19"))
q("products_using", "p84 pan head screws - which connectors take them?", pattern=prods("cm13", "cm14"))
q("products_using", "Which connectors have part number p44 anywhere in their process?", pattern=prods("cm1", "cm2", "cm3"))

# loose_step
q("loose_step", "On cm14, which step number is the one where the part gets dipped in oil?", all=["electronic oil"], pattern=r"\b2\b")
q("loose_step", "For cm1, what do they tighten the screws with?", all=["electric screwdriver"])
q("loose_step", "cm19: what actually happens in the bit where they twist the wire?", pattern=r"\b180\b")
q("loose_step", "on cm16, what do they knock the insulation plate flush with?", all=["rubber hammer"])
q("loose_step", "What device is used for the camera check on cm15?", pattern=r"\bp85\b|CCD inspection device")
q("loose_step", "cm18 - when the signal contacts get pressed in, which fixture is used?", pattern=r"\bp82\b|signal contact assembly fixture")

# part_ref
q("part_ref", "what is p17 for", all=["screw"], pattern=r"\bM4\b")
q("part_ref", "How many p72 go into cm14?", pattern=r"\b2\b")
q("part_ref", "What's p85?", all=["CCD"])
q("part_ref", "what is p83 used for?", all=["electronic oil"])
q("part_ref", "p49 - what is it and which connector is it in?", all=["TPA"], pattern=r"\bcm15\b")

# refuse (no part ID in the question)
q("refuse", "What torque should the screws on cm1 be tightened to?", **R)
q("refuse", "How many operators staff the cm16 line?", **R)
q("refuse", "What's the unit cost of a cm9 connector?", **R)
q("refuse", "Who supplies the rectangular insulator for cm3?", **R)
q("refuse", "What press force does the press-fit on cm2 need?", **R)
q("refuse", "What's the scrap rate on cm11?", **R)
q("refuse", "Which laser power setting is used for the marking on cm4?", **R)
q("refuse", "What test voltage is applied in the withstand voltage test on cm13?", **R)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(x) + "\n" for x in Q))
print(len(Q))
