"""Write questions.jsonl for the held-out set blind532 (written blind; see README.md).

The document is the paper's own connector file (docs/data_connector.txt, copied unchanged): 19 connectors
cm1-cm19, steps in document order, no times, no stated predecessors. Expectations follow what
`kb show <ID> --json` stores (precedence = document order; no step times anywhere).
"""
from __future__ import annotations

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(required: list[str], excluded: tuple[str, ...] = ()) -> str:
    """A pattern: every required product named as a whole word, no excluded one (cm1 must not match cm13)."""
    ahead = "".join(rf"(?=.*\b{p}\b)" for p in required)
    behind = "".join(rf"(?!.*\b{p}\b)" for p in excluded)
    return rf"(?s)^{ahead}{behind}"


Q: list[tuple[str, str, dict]] = [
    # --- first_last (6) ---------------------------------------------------------------------------
    ("first_last",
     "I've got a technician on the cm16 bench who's new to it. He wants to know what the very first thing is he should be doing on that connector.",
     {"pattern": r"break[- ]off"}),
    ("first_last",
     "Customer line here about connector cm13 - they say the routing ends oddly. What's the final operation listed for cm13?",
     {"all": ["withstand voltage test"]}),
    ("first_last",
     "Quick one from the floor: cm19, where does the process start?",
     {"pattern": r"carrier tape break[- ]off"}),
    ("first_last",
     "The tech on cm14 asked me which operation closes out the job, i.e. the last thing done before it leaves the station.",
     {"all": ["withstand voltage test"]}),
    ("first_last",
     "Operator starting a fresh batch of cm1 connectors asks what op comes first.",
     {"all": ["install socket part"]}),
    ("first_last",
     "For the cm15 plug connector, what's the wrap-up step at the end of the sequence?",
     {"pattern": r"air blow"}),

    # --- product_tools (5) ------------------------------------------------------------------------
    ("product_tools",
     "A technician is kitting out a cell for cm14 and needs the full list of tools and tooling the whole process calls for.",
     {"all": ["electric screwdriver", "wrench", "withstand voltage fixture"]}),
    ("product_tools",
     "What equipment and gauges does someone need at hand to run all of cm17?",
     {"all": ["go/no-go gauge", "test fixture", "DP series"]}),
    ("product_tools",
     "He's asking which tools get used anywhere in the cm16 build, start to finish.",
     {"all": ["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"]}),
    ("product_tools",
     "Setting up for cm9 tomorrow - which tools, punches and inspection plates will the operator need across the whole routing?",
     {"all": ["hand press", "flat rivet punch", "inspection plate"]}),
    ("product_tools",
     "The caller wants every tool or test device used on connector cm4.",
     {"all": ["continuity tester", "round hole inspection plate"]}),

    # --- product_parts (4) ------------------------------------------------------------------------
    ("product_parts",
     "Stores need a pick list for cm13. Which parts (part numbers please) go into that connector?",
     {"ids": ["p12", "p56", "p2", "p84"]}),
    ("product_parts",
     "Technician says he's missing something on cm2. Can you list all the component parts that make up cm2, not the tooling?",
     {"ids": ["p10", "p11", "p44", "p52"]}),
    ("product_parts",
     "What components are consumed building one cm10? Part numbers only, fixtures and check tooling aside.",
     {"ids": ["p25", "p9", "p48"]}),
    ("product_parts",
     "I need the bill of materials for cm6 - which parts get assembled into it?",
     {"ids": ["p27", "p47", "p58"]}),

    # --- before_after (7) -------------------------------------------------------------------------
    ("before_after",
     "On cm15 the operator is about to fit the plug TPA insulator. He wants to be sure everything ahead of it has been done - which operations have to come before that?",
     {"all": ["laser marking", "install positioning claw", "ccd inspection"], "none": ["air blow"]}),
    ("before_after",
     "For cm3, what is the step immediately before the template inspection?",
     {"all": ["press-fit"], "none": ["install contact", "air blow"]}),
    ("before_after",
     "Tech on cm13 has just finished the snap-fit and asks what he does next.",
     {"all": ["install fastener"], "none": ["laser marking", "install positioning spring"]}),
    ("before_after",
     "She says she's got to the snap-fit on cm7. What all has to be finished before she snaps it together?",
     {"all": ["laser marking", "install positioning spring", "pre-snap claw check"], "none": ["post-snap", "air blow"]}),
    ("before_after",
     "On cm14, once the part has come out of the electronic oil, which operation follows straight after?",
     {"all": ["install socket part"], "none": ["laser marking", "snap-fit"]}),
    ("before_after",
     "cm8: after the press-fit is done, what's left to do on the connector?",
     {"all": ["template inspection", "air blow"], "none": ["laser marking", "install socket part"]}),
    ("before_after",
     "The cm10 operator wants to know which operation sits directly ahead of the post-snap claw check.",
     {"all": ["snap-fit"], "none": ["laser marking", "install positioning spring", "air blow"]}),

    # --- times (7): the connector file states no times at all -> refusals ------------------------
    ("times",
     "How many seconds should the screw tightening step on cm1 take? The tech is trying to hit cycle time.",
     {"refuse": True}),
    ("times",
     "What's the total build time for one cm2 connector?",
     {"refuse": True}),
    ("times",
     "Caller asks how long the post-snap claw check on cm7 is supposed to last.",
     {"refuse": True}),
    ("times",
     "Planning wants the overall cycle time of cm16, all steps added up. Do we have it?",
     {"refuse": True}),
    ("times",
     "On cm14, how long is the part meant to stay in the oil bath?",
     {"refuse": True}),
    ("times",
     "He'd like the standard time for step 21 of cm18, the GAP value test.",
     {"refuse": True}),
    ("times",
     "How many minutes does the spring installation on cm12 take, step 2?",
     {"refuse": True}),

    # --- counts (6) -------------------------------------------------------------------------------
    ("counts",
     "How many steps are in the cm16 routing altogether?",
     {"pattern": r"\b28\b"}),
    ("counts",
     "The tech says the cm18 sheet looks long - how many operations does it have in total?",
     {"pattern": r"\b22\b"}),
    ("counts",
     "Count of process steps for cm1, please.",
     {"pattern": r"\b9\b"}),
    ("counts",
     "On cm12, how many positioning springs get installed?",
     {"pattern": r"\b14\b"}),
    ("counts",
     "The operator on cm7 wants to know how many springs he should have ready per connector.",
     {"pattern": r"\b6\b"}),
    ("counts",
     "How many threaded pins does one cm13 take?",
     {"pattern": r"\b12\b"}),

    # --- products_using (6) -----------------------------------------------------------------------
    ("products_using",
     "Our electric screwdriver is going out for calibration. Which connectors use one?",
     {"pattern": products(["cm1", "cm13", "cm14"], ("cm2", "cm16", "cm18"))}),
    ("products_using",
     "Which of the connector builds need a hand press somewhere in them?",
     {"pattern": products(["cm9", "cm16", "cm18", "cm19"], ("cm1", "cm2", "cm3", "cm13", "cm14"))}),
    ("products_using",
     "A customer is asking which products have part p44 in their process.",
     {"pattern": products(["cm1", "cm2", "cm3"], ("cm4", "cm5", "cm8"))}),
    ("products_using",
     "The foolproof base p67 is cracked. Which connectors are affected if we pull it?",
     {"pattern": products(["cm7", "cm10", "cm11"], ("cm6", "cm12", "cm13"))}),
    ("products_using",
     "Where is inspection plate p63 used - which products?",
     {"pattern": products(["cm8", "cm9"], ("cm2", "cm3", "cm5"))}),
    ("products_using",
     "The withstand voltage fixture is down for repair. Which connectors can't be finished without it?",
     {"pattern": products(["cm13", "cm14"])}),

    # --- loose_step (6) ---------------------------------------------------------------------------
    ("loose_step",
     "On cm14 there's a bit where they dunk the part in some oil. What exactly do they dip it in?",
     {"pattern": r"electronic oil|\bp83\b"}),
    ("loose_step",
     "For cm1, when they do the screws - what fixture do the assemblies sit in?",
     {"pattern": r"screw bottoming tooling|\bp65\b"}),
    ("loose_step",
     "cm15 - the step where they look at the claws under the camera: what device is that done with?",
     {"pattern": r"CCD inspection device|\bp85\b"}),
    ("loose_step",
     "On cm7, for the claw check once it's been snapped together, which tooling do they use?",
     {"pattern": r"\bp59\b", "none": ["p64", "p73", "p76"]}),
    ("loose_step",
     "On cm19 which step number is the one where they tilt the part and smooth the shrink tubing down flush?",
     {"pattern": r"\b14\b"}),
    ("loose_step",
     "He's asking what they hit the insulation plate with on cm16 to knock it flush with the end face.",
     {"all": ["rubber hammer"]}),

    # --- part_ref (5) -----------------------------------------------------------------------------
    ("part_ref",
     "Technician found a bag labelled p17 near the cm1 station. What is p17 and what's it for?",
     {"pattern": r"screw"}),
    ("part_ref",
     "On cm6, how many of p27 go into one connector in total?",
     {"pattern": r"\b4\b"}),
    ("part_ref",
     "What's p85? Someone asked whether it's a part or a piece of equipment.",
     {"pattern": r"CCD"}),
    ("part_ref",
     "cm14 uses p72 - what are they and how many per connector?",
     {"all": ["guide pin"], "pattern": r"\b2\b"}),
    ("part_ref",
     "What does p53 do on the cm1?",
     {"pattern": r"button"}),

    # --- refuse (8): the document does not say; no part ID in the question -----------------------
    ("refuse",
     "What torque are the M4 screws on cm1 supposed to be tightened to?",
     {"refuse": True}),
    ("refuse",
     "Which laser power setting do they use for the marking on cm4?",
     {"refuse": True}),
    ("refuse",
     "What air pressure should the high-pressure blow on cm7 run at?",
     {"refuse": True}),
    ("refuse",
     "What test voltage is applied in the withstand voltage test on cm13?",
     {"refuse": True}),
    ("refuse",
     "Who supplies the sheet contacts used in cm3?",
     {"refuse": True}),
    ("refuse",
     "A customer asks what the first operation is on connector cm25.",
     {"refuse": True}),
    ("refuse",
     "How much does one finished cm5 cost?",
     {"refuse": True}),
    ("refuse",
     "During the terminal test on cm19 they gently pull the wire - what pull force in newtons is the limit?",
     {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    print(len(Q), "questions")


if __name__ == "__main__":
    main()
