"""Write questions.jsonl for held-out set blind73 (written blind: expectations from the document and `kb show`)."""
import json
from pathlib import Path


def allp(*prods):
    """Whole-word pattern that every product in prods is named (cm1 must not match cm13)."""
    return "".join(rf"(?=[\s\S]*\b{p}\b)" for p in prods)


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "what's the very first thing you do when building cm1?", all=["Install socket part"])
q("first_last", "Which operation finishes off the cm13 connector?", all=["Withstand voltage test"])
q("first_last", "How does the cm16 process start?", all=["Break off"])
q("first_last", "cm19 - first step please", pattern=r"break[- ]?off")
q("first_last", "What is the last operation done on cm14?", all=["Withstand voltage test"])
q("first_last", "On connector cm2, what do operators do first?", all=["Install contact"])

# product_tools (5)
q("product_tools", "Which tools do I need for cm17?", all=["go/no-go gauge", "test fixture", "DP series"])
q("product_tools", "what equipment is used on the cm13 line", all=["electric screwdriver", "withstand voltage fixture"])
q("product_tools", "List all the tools for connector cm16.",
  all=["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"])
q("product_tools", "Tools required to assemble cm18?",
  all=["feeler gauge", "pneumatic press", "hand press", "continuity tester"])
q("product_tools", "what tooling or machines does cm4 call for", all=["withstand voltage continuity tester"],
  pattern=r"\bpress\b")

# product_parts (4)
q("product_parts", "Give me every part number that goes into cm13.", ids=["p12", "p56", "p2", "p84"])
q("product_parts", "Which parts make up cm2? Leave out the inspection plate, just the components.",
  ids=["p10", "p11", "p52", "p44"])
q("product_parts", "what components are assembled in cm6 (not counting the check tooling)?",
  ids=["p27", "p47", "p58"])
q("product_parts", "Parts list for connector cm12, without the claw check tooling", ids=["p26", "p50", "p42"])

# before_after (7), document order
q("before_after", "On cm1, what comes right after the insulation button goes in?",
  all=["Install insulation plate"], none=["Install screws"])
q("before_after", "cm2: which step is directly before the laser marking?",
  all=["Press-fit"], none=["Template inspection"])
q("before_after", "In cm5 what is done immediately before they laser mark it?",
  all=["Template inspection"], none=["Install socket part"])
q("before_after", "For cm13, what's the step just ahead of the withstand voltage test?",
  all=["air blow"], none=["Snap-fit"])
q("before_after", "Everything that has to be done on cm15 before the plug TPA insulator is fitted?",
  all=["Laser marking", "Install positioning claw", "CCD inspection"], none=["air blow"])
q("before_after", "What's left to do on cm14 once the guide pins are in?",
  all=["air blow", "Withstand voltage test"], none=["Snap-fit", "electronic oil"])
q("before_after", "which steps come before the snap-fit on cm7",
  all=["Laser marking", "Install positioning spring", "Pre-snap claw check"], none=["Post-snap", "air blow"])

# times (7): the connector document states no times -> refusals
q("times", "How long does the press-fit take on cm2?", refuse=True)
q("times", "what's the total cycle time for cm1", refuse=True)
q("times", "How many seconds is the laser marking on cm4?", refuse=True)
q("times", "How many minutes does it take to build a cm16 connector overall?", refuse=True)
q("times", "time needed for the snap-fit step of cm10?", refuse=True)
q("times", "How long is step 6 of cm13?", refuse=True)
q("times", "cm8 air blow - how long does it last?", refuse=True)

# counts (6)
q("counts", "How many steps are there in the cm16 process?", pattern=r"\b28\b")
q("counts", "number of operations for cm18?", pattern=r"\b22\b")
q("counts", "How many steps does cm3 have?", pattern=r"\b5\b|\bfive\b")
q("counts", "how many positioning springs go into a cm12?", pattern=r"\b14\b")
q("counts", "cm14: how many threaded open socket parts are fitted?", pattern=r"\b12\b|\btwelve\b")
q("counts", "How many positioning claws does cm15 take?", pattern=r"\b3\b|\bthree\b")

# products_using (6)
q("products_using", "Which connectors need an electric screwdriver?", pattern=allp("cm1", "cm13", "cm14"))
q("products_using", "Where is the foolproof positioning post used?", pattern=allp("cm7", "cm10", "cm11"))
q("products_using", "what products use a hand press", pattern=allp("cm9", "cm16", "cm18", "cm19"))
q("products_using", "Which products have part p44 in them?", pattern=allp("cm1", "cm2", "cm3"))
q("products_using", "Which connectors are checked with inspection plate p63?", pattern=allp("cm8", "cm9"))
q("products_using", "Which products get tested on the withstand voltage fixture?", pattern=allp("cm13", "cm14"))

# loose_step (6)
q("loose_step", "On cm14 which step is the one where the part gets dipped in oil?", pattern=r"\b2\b")
q("loose_step", "cm16: at what step do they knock the insulation plate flush with the rubber hammer?", pattern=r"\b17\b")
q("loose_step", "which step number on cm19 is where the pin barb gets twisted round 180 degrees", pattern=r"\b15\b")
q("loose_step", "On cm15, the bit where they look at the claws under the CCD camera - which step is that?", pattern=r"\b3\b")
q("loose_step", "What tool tightens the M4 screws on cm1?", all=["electric screwdriver"])
q("loose_step", "For cm7, what step number is the spring check done before snapping?", pattern=r"\b3\b")

# part_ref (5)
q("part_ref", "what is p17?", all=["M4", "screw"])
q("part_ref", "What's p83 used for?", all=["electronic oil"])
q("part_ref", "how many p25 springs go into cm10?", pattern=r"\b6\b|\bsix\b")
q("part_ref", "p85 - what is it?", all=["CCD"])
q("part_ref", "What is part p72 and how many are fitted?", all=["guide pin"], pattern=r"\b2\b|\btwo\b")

# refuse (8): questions the document cannot answer, no part ID
q("refuse", "What torque are the pan head screws on cm13 tightened to?", refuse=True)
q("refuse", "Who supplies the positioning springs for cm12?", refuse=True)
q("refuse", "What air pressure is used for the high-pressure air blow on cm7?", refuse=True)
q("refuse", "What voltage is applied in the cm4 withstand voltage test?", refuse=True)
q("refuse", "Which workstation does cm9 get built on?", refuse=True)
q("refuse", "how much does a cm3 connector cost to make", refuse=True)
q("refuse", "What's the assembly sequence for connector cm25?", refuse=True)
q("refuse", "How many operators are on the cm17 line?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(x) + "\n" for x in Q))
print(len(Q), "questions ->", out)
