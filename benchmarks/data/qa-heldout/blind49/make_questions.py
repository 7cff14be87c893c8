"""Write questions.jsonl for held-out set blind49 (written blind; see README.md)."""
import json
from pathlib import Path


def prods(*want, absent=()):
    """Whole-word pattern: every product in want named, none of absent (cm1 never matches cm13)."""
    pos = "".join(rf"(?=.*\b{p}\b)" for p in want)
    neg = "".join(rf"(?!.*\b{p}\b)" for p in absent)
    return {"pattern": "(?s)^" + neg + pos}


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (connectors: document order; prv1: op numbering)
q("first_last", "what's the very first thing done on cm16?", all=["break off"])
q("first_last", "Which operation closes out the cm13 connector?", all=["withstand voltage test"])
q("first_last", "On connector 14, what's the final step before it leaves the station?", all=["withstand voltage test"])
q("first_last", "Where does the prv1 valve assembly begin, which op?", all=["seat O-ring"])
q("first_last", "first op for cm19 please", all=["break-off"])
q("first_last", "What do we end with on the cm7 connector?", all=["air blow"])

# product_tools
q("product_tools", "Which tools do I need at the station to build the whole pressure reducing valve prv1?",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "list the tools for cm17", all=["go/no-go gauge", "test fixture", "DP series automatic inspection equipment"])
q("product_tools", "What tooling and equipment does connector 13 call for?", all=["electric screwdriver", "withstand voltage fixture"])
q("product_tools", "I'm setting up for cm16 - what tools should be on the bench?",
  all=["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"])
q("product_tools", "Tools used across the cm14 process?", all=["electric screwdriver", "withstand voltage fixture", "wrench"])

# product_parts (exact part-ID sets)
q("product_parts", "Give me every part number that goes into prv1.",
  ids=[f"p{n}" for n in range(201, 213)])
q("product_parts", "what parts does the cm13 connector consist of?", ids=["p12", "p56", "p2", "p84"])
q("product_parts", "Parts list for connector 4?", ids=["p37", "p34", "p16", "p4", "p45"])
q("product_parts", "Which part numbers show up in the cm1 build?",
  ids=["p44", "p76", "p23", "p54", "p55", "p2", "p30", "p53", "p46", "p65", "p17"])

# before_after (prv1: the After column; connectors: document order only)
q("before_after", "What has to be finished right before the diaphragm can go on in prv1?",
  all=["Tighten lock nut"], none=["Install spring seat", "Pre-tighten bonnet", "Apply torque"])
q("before_after", "Before we put the spring assembly on the prv1, which operations need to be done?",
  all=["Install diaphragm", "Install spring seat"], none=["Apply torque", "Pre-tighten bonnet", "Tighten lock nut"])
q("before_after", "once the spring assembly is in on prv1, what can be done next?",
  all=["Pre-tighten bonnet", "Apply torque"], none=["Tighten lock nut", "Install diaphragm"])
q("before_after", "For prv1, everything that has to happen beforehand so the stem assembly can be fitted into the body - all of it, not just the last step.",
  all=["Insert valve stem", "Install stem O-ring", "Press-fit guide bushing"],
  none=["Install diaphragm", "Tighten lock nut", "seat O-ring", "Install spring"])
q("before_after", "what step follows putting the o-ring on the valve stem (prv1)?",
  all=["Insert valve stem"], none=["Press-fit guide bushing", "Tighten lock nut"])
q("before_after", "On cm7, what comes straight after the snap-fit?",
  all=["Post-snap claw check"], none=["Pre-snap"])
q("before_after", "In the connector 15 sequence, which step is done just before the TPA insulator goes in?",
  all=["CCD inspection"], none=["air blow"])

# times (prv1 only; seconds as stored)
q("times", "How long does it take to insert the valve stem into the core on prv1?", pattern=r"\b138\b")
q("times", "time for pressing the guide bushing into the valve body?", pattern=r"\b102\b")
q("times", "What's the total assembly time for one prv1, all ops added up?", pattern=r"\b1135\b|\b18[.,]9\b")
q("times", "prv1 step 7 - how many seconds?", pattern=r"\b78\b")
q("times", "How much time is budgeted for putting the diaphragm in place?", pattern=r"\b71\b")
q("times", "how long does tightening the lock nut take", pattern=r"\b58\b")
q("times", "Duration of the 11th step on the pressure reducing valve?", pattern=r"\b147\b")

# counts
q("counts", "How many operations are there in the prv1 process?", pattern=r"\b12\b")
q("counts", "number of steps for cm16?", pattern=r"\b28\b")
q("counts", "How many steps does the connector 19 routing have?", pattern=r"\b23\b")
q("counts", "How many positioning springs get installed in cm12?", pattern=r"\b14\b")
q("counts", "How many different tools does prv1 use?", pattern=r"\b4\b|\bfour\b")
q("counts", "the cm7 connector: how many steps in total?", pattern=r"\b6\b|\bsix\b")

# products_using
q("products_using", "Which products need the electric screwdriver?", **prods("cm1", "cm13", "cm14", absent=("prv1",)))
q("products_using", "What connectors is the foolproof base used on?", **prods("cm7", "cm10", "cm11", absent=("cm12", "cm6")))
q("products_using", "which builds use a hand press", **prods("cm9", "cm16", "cm18", "cm19", absent=("prv1",)))
q("products_using", "Where are the M2x16 pan head screws used - which connectors?", **prods("cm13", "cm14", absent=("cm1",)))
q("products_using", "Which connectors get checked with inspection plate p63?", **prods("cm8", "cm9", absent=("cm2", "cm3")))
q("products_using", "Which products is the withstand voltage fixture needed for?", **prods("cm13", "cm14", absent=("prv1",)))

# loose_step (step found by loose wording of its operation)
q("loose_step", "On the valve, what tool do you use when the bushing gets pushed into the body?", all=["pressing tool"])
q("loose_step", "which part numbers are involved when the o-ring goes onto the stem of prv1?", ids=["p208", "p209"])
q("loose_step", "cm7: for the claw check they do after snapping the halves together, what tooling is used?", pattern=r"\bp59\b")
q("loose_step", "On connector 14, what gets used in the step where the part is dipped in oil?", pattern=r"\bp83\b")
q("loose_step", "cm15 - when they look at the claws under the camera, what device is that?", pattern=r"\bp85\b|CCD inspection device")
q("loose_step", "what do they knock the insulation plate flush with on cm16?", all=["rubber hammer"])

# part_ref (part asked by number; IDs used once in the documents only)
q("part_ref", "what is p17 for?", all=["screw"], pattern=r"\bcm1\b")
q("part_ref", "how many of part p29 go in?", pattern=r"\b6\b|\bsix\b")
q("part_ref", "What's p211?", all=["guide bushing"])
q("part_ref", "Which operations use p203?", all=["Press-fit valve seat", "Press-fit guide bushing", "Install stem assembly"])
q("part_ref", "qty of p28 needed?", pattern=r"\b3\b|\bthree\b")

# refuse (the documents hold no answer; no part ID asked)
q("refuse", "How long does laser marking take on cm7?", refuse=True)
q("refuse", "What's the total cycle time for connector 16?", refuse=True)
q("refuse", "how many seconds is the snap-fit on cm10", refuse=True)
q("refuse", "How long should the air blow last on the cm19 connector?", refuse=True)
q("refuse", "What torque value (Nm) is the prv1 bonnet tightened to?", refuse=True)
q("refuse", "Who supplies the O-rings for the prv1?", refuse=True)
q("refuse", "what air pressure do we set for the blow-off on cm7?", refuse=True)
q("refuse", "What does one cm3 connector cost to make?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(x) + "\n" for x in Q))
print(len(Q), "questions ->", out)
