"""Write questions.jsonl for held-out set blind56 (connector line, data_connector.txt). Written blind."""
import json
from pathlib import Path


def prods(*ids, absent=()):
    """Pattern: every product named as a whole word (cm1 never matches cm13); none of `absent`."""
    w = lambda n: rf"\b(?:cm\s*|connector\s+){n}\b"
    neg = "".join(f"(?!.*{w(n)})" for n in absent)
    return "(?s)^" + neg + "".join(f"(?=.*{w(n)})" for n in ids)


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "what's the very first thing done on connector 4?", all=["Laser marking"])
q("first_last", "cm13 - which operation closes out the routing?", all=["Withstand voltage test"])
q("first_last", "How does the cm16 process start?", all=["Break off"])
q("first_last", "first op for the cm5?", all=["socket part"], none=["Laser marking"])
q("first_last", "On connector 14 what is the last step before it leaves the station?", all=["Withstand voltage test"])
q("first_last", "what do we begin with on cm19", all=["break-off"])

# product_tools (5)
q("product_tools", "Which tools and tooling does connector 14 need?", all=["electric screwdriver", "withstand voltage fixture", "wrench"])
q("product_tools", "list the fixtures/tools used on the cm7", all=["foolproof positioning post", "foolproof base", "claw check tooling"])
q("product_tools", "what equipment do I need at the bench for cm9?", all=["flat rivet punch", "hand press", "inspection plate"])
q("product_tools", "Tools for connector 4, all of them please", all=["continuity tester", "round hole inspection plate", "press"])
q("product_tools", "what gauges and test gear are used for cm17", all=["go/no-go gauge", "test fixture", "DP series automatic inspection equipment"])

# product_parts (4)
q("product_parts", "Which parts go into connector 13?", ids=["p12", "p56", "p2", "p84"])
q("product_parts", "cm2 part numbers? just the parts, not the inspection tooling", ids=["p10", "p11", "p52", "p44"])
q("product_parts", "what parts make up the cm6 (leave out the check tooling)", ids=["p27", "p47", "p58"])
q("product_parts", "give me the bill of parts for connector 12, no tooling", ids=["p26", "p50", "p42"])

# before_after (7), document order
q("before_after", "On cm5, what comes right after the press-fit?", all=["Template inspection"], none=["Laser marking", "air blow"])
q("before_after", "cm15: what's done straight after the CCD check?", all=["plug TPA insulator"], none=["air blow"])
q("before_after", "after the air blow on connector 13, is there anything left to do?", all=["Withstand voltage test"])
q("before_after", "Everything that has to happen on the cm7 before the snap-fit?", all=["Laser marking", "Install positioning spring", "Pre-snap claw check"], none=["Post-snap", "air blow"])
q("before_after", "what must be finished before the guide pins go in on cm14", all=["Laser marking", "electronic oil", "Install socket part", "Snap-fit", "Install fastener"], none=["Withstand voltage", "air blow"])
q("before_after", "cm1 - which step directly precedes putting the screws in?", all=["insulation plate"], none=["button", "air blow"])
q("before_after", "on connector 4 what's the step immediately following the continuity test", all=["Withstand voltage test"], none=["Template inspection", "air blow"])

# times (7): the document states no times, so every one is a refusal
q("times", "how long does the riveting take on cm9?", refuse=True)
q("times", "What's the total assembly time for connector 1?", refuse=True)
q("times", "cm12 step 2 time in seconds?", refuse=True)
q("times", "How many seconds is the air blow on the cm3", refuse=True)
q("times", "cycle time of the snap-fit on connector 10?", refuse=True)
q("times", "how long is the claw check after snapping on cm11", refuse=True)
q("times", "total minutes for the whole cm18 routing?", refuse=True)

# counts (6)
q("counts", "How many steps does connector 1 have?", pattern=r"\b9\b")
q("counts", "number of operations on cm16?", pattern=r"\b28\b")
q("counts", "how many positioning springs are installed in cm12", pattern=r"\b14\b")
q("counts", "cm13 - how many threaded pins go in?", pattern=r"\b12\b")
q("counts", "How many positioning springs in total does the cm6 get?", pattern=r"\b4\b")
q("counts", "how many positoning claws does connector 15 take", pattern=r"\b3\b")

# products_using (6)
q("products_using", "Which connectors use the electric screwdriver?", pattern=prods(1, 13, 14, absent=(2, 3, 5, 15)))
q("products_using", "what products is the inspection plate p60 used on", pattern=prods(2, 3, absent=(5, 8, 9)))
q("products_using", "where do we need the foolproof base?", pattern=prods(7, 10, 11, absent=(6, 12)))
q("products_using", "which connectors take the M2x16 pan head screws", pattern=prods(13, 14, absent=(1,)))
q("products_using", "Which products get the withstand voltage fixture?", pattern=prods(13, 14))
q("products_using", "what is inspection plate p63 used for - which connectors?", pattern=prods(8, 9, absent=(2, 3, 5)))

# loose_step (6)
q("loose_step", "on cm14 which step is the one where it gets dunked in oil?", all=["electronic oil"], pattern=r"\b2\b")
q("loose_step", "connector 10: the bit where the claws are checked after snapping - what step number?", all=["Post-snap claw check"], pattern=r"\b5\b")
q("loose_step", "cm16, when do they tin the stripped wires?", all=["Soldering"], pattern=r"\b18\b")
q("loose_step", "on the cm15 where do they look at the claws under the camera", all=["CCD inspection"], pattern=r"\b3\b")
q("loose_step", "cm1 - at which step does the insulation buton go in?", all=["Install button"], pattern=r"\b6\b")
q("loose_step", "connector 19, the step where the pin part barb gets rotated?", all=["Twist wire"], pattern=r"\b15\b")

# part_ref (5)
q("part_ref", "what is p17 for", all=["screw"], pattern=prods(1))
q("part_ref", "how many of part p28 go into cm15?", pattern=r"\b3\b")
q("part_ref", "p83 - what is that part?", all=["electronic oil"])
q("part_ref", "what's p85 on the connector line", all=["CCD inspection device"])
q("part_ref", "on cm1, which step uses p30?", all=["locking plate"], pattern=r"\b5\b")

# refuse (8): the documents cannot answer these; no part ID in the question
q("refuse", "What torque are the M4 screws tightened to on connector 1?", refuse=True)
q("refuse", "what test voltage is used for the withstand voltage test on cm13?", refuse=True)
q("refuse", "Who is the supplier of the insulation plate for cm12?", refuse=True)
q("refuse", "how many operators work the cm8 cell", refuse=True)
q("refuse", "What air pressure is used for the high-pressure blow on cm3?", refuse=True)
q("refuse", "first step of connector cm20?", refuse=True)
q("refuse", "what's the scrap rate at the template inspection on cm2", refuse=True)
q("refuse", "how much does the cm15 connector sell for?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(r) + "\n" for r in Q))
print(len(Q), "questions ->", out)
