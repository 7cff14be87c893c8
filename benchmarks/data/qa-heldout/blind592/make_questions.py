"""Write questions.jsonl of the blind592 held-out set (run from this folder).

    python make_questions.py

The only document is docs/data_connector.txt, the paper's connector file copied unchanged: 19 connectors
cm1-cm19, steps in document order, no times, no predecessors. Expectations follow that text and what
`kb show cmN --json` stores (document-order chains; no step times anywhere, so every time question is a refusal).
"""

import json
from pathlib import Path

ALL = [f"cm{i}" for i in range(1, 20)]


def products(*want: str) -> dict:
    """A pattern: every product in `want` named as a whole word, no other cm product named."""
    need = "".join(rf"(?=[\s\S]*\b{p}\b)" for p in want)
    others = [p[2:] for p in ALL if p not in want]
    return {"pattern": "^" + need + r"(?![\s\S]*\bcm(?:" + "|".join(others) + r")\b)"}


def q(category: str, question: str, **expect) -> dict:
    return {"category": category, "question": question, "expect": expect}


REFUSE = {"refuse": True}

QUESTIONS = [
    # first_last (6)
    q("first_last", "what's the very first thing done on cm16?", all=["Break off"]),
    q("first_last", "First op for CM19?", pattern=r"carrier tape break[- ]?off"),
    q("first_last", "which step closes out cm13", all=["Withstand voltage test"]),
    q("first_last", "how does the cm14 job end, what's the last operation", all=["Withstand voltage test"]),
    q("first_last", "cm1 - what do we start with and what's the final step?",
      all=["Install socket part", "High-pressure air blow"]),
    q("first_last", "What kicks off cm2 and what finishes it", all=["Install contact", "High-pressure air blow"]),
    # product_tools (5)
    q("product_tools", "tools needed for cm13?", all=["electric screwdriver", "withstand voltage fixture"]),
    q("product_tools", "What tools does the cm16 line need, all of them",
      all=["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"]),
    q("product_tools", "which gauges / test gear are used on cm17", all=["go/no-go gauge", "test fixture", "DP series"]),
    q("product_tools", "cm14: list every tool used", all=["electric screwdriver", "wrench", "withstand voltage fixture"]),
    q("product_tools", "what tooling do I need to have at hand for cm10?",
      all=["foolproof positioning post", "foolproof base", "claw check tooling"]),
    # product_parts (4)
    q("product_parts", "what parts go into cm13", ids=["p12", "p56", "p2", "p84"]),
    q("product_parts", "give me every part number that appears in the cm1 process",
      ids=["p44", "p76", "p23", "p54", "p55", "p2", "p30", "p53", "p46", "p17", "p65"]),
    q("product_parts", "Part numbers for cm12, check tooling included", ids=["p26", "p50", "p42", "p73"]),
    q("product_parts", "which parts are built into cm2? leave out the inspection tooling",
      ids=["p10", "p11", "p52", "p44"]),
    # before_after (7)
    q("before_after", "on cm2 what comes right after laser marking?", all=["Template inspection"], none=["Press-fit"]),
    q("before_after", "cm5: which step is just before the laser marking", all=["Template inspection"],
      none=["Press-fit"]),
    q("before_after", "Everything that has to be finished before the snap-fit on cm6?",
      all=["Laser marking", "Install positioning spring", "Check"], none=["High-pressure air blow"]),
    q("before_after", "once the guide pins are in on cm14, what's still left to do",
      all=["High-pressure air blow", "Withstand voltage test"], none=["Install fastener", "Snap-fit"]),
    q("before_after", "what step comes directly before the post-snap check in cm12", all=["Snap-fit"],
      none=["Install positioning spring"]),
    q("before_after", "what needs doing on cm15 before the TPA insulator goes in",
      all=["Laser marking", "Install positioning claw", "CCD inspection"], none=["High-pressure air blow"]),
    q("before_after", "cm13 - which op is immediately before the withstand voltage test",
      all=["High-pressure air blow"], none=["Install fastener"]),
    # times (7) - the document gives no times: all refusals
    q("times", "how long does step 3 on cm2 take?", **REFUSE),
    q("times", "total cycle time for a cm1?", **REFUSE),
    q("times", "How many seconds is the snap-fit on cm6", **REFUSE),
    q("times", "what's the total build time for cm14 and how long is the oil dip", **REFUSE),
    q("times", "time for the first soldering step on cm16?", **REFUSE),
    q("times", "cm10 laser marking - how long does it take", **REFUSE),
    q("times", "how long should the air blow at the end of cm7 last", **REFUSE),
    # counts (6)
    q("counts", "how many steps in cm16", pattern=r"\b28\b|twenty[- ]eight"),
    q("counts", "Number of operations on cm18?", pattern=r"\b22\b|twenty[- ]two"),
    q("counts", "how many positioning springs go into a cm12", pattern=r"\b14\b|fourteen"),
    q("counts", "cm13 - how many threaded pins per connector?", pattern=r"\b12\b|twelve"),
    q("counts", "total positioning springs fitted on cm6, both steps together", pattern=r"\b4\b|four"),
    q("counts", "how many different tools does cm17 use", pattern=r"\b3\b|three"),
    # products_using (6)
    q("products_using", "which connectors use the electric screwdriver?", **products("cm1", "cm13", "cm14")),
    q("products_using", "What products need a hand press", **products("cm9", "cm16", "cm18", "cm19")),
    q("products_using", "where do the p84 screws get used", **products("cm13", "cm14")),
    q("products_using", "which connectors is the foolproof base p67 used on?", **products("cm7", "cm10", "cm11")),
    q("products_using", "inspection plate p63 - which products use it", **products("cm8", "cm9")),
    q("products_using", "Which connectors get checked with inspection plate p60", **products("cm2", "cm3")),
    # loose_step (6)
    q("loose_step", "on cm14 which step is the oil dip", all=["electronic oil"], pattern=r"\b2\b"),
    q("loose_step", "cm16 - the bit where the insulation plate gets knocked flush with a hammer, what step no. is that?",
      all=["insulation plate"], pattern=r"\b17\b"),
    q("loose_step", "which step on cm7 clips the socket insulator onto the plate", all=["Snap-fit"], pattern=r"\b4\b"),
    q("loose_step", "cm19: when do they turn the pin barb round, which step", all=["Twist wire"], pattern=r"\b15\b"),
    q("loose_step", "the camera check of the claws on cm15 - what step is it", all=["CCD inspection"],
      pattern=r"\b3\b"),
    q("loose_step", "which step on cm1 tightens the screws and what do they use for it",
      all=["electric screwdriver"], pattern=r"\b8\b"),
    # part_ref (5)
    q("part_ref", "what is p17?", all=["M4", "screw"]),
    q("part_ref", "how many of p12 go in", pattern=r"\b12\b|twelve"),
    q("part_ref", "What's p83 for", all=["electronic oil"]),
    q("part_ref", "p72 - what is it and which connector is it on", all=["guide pin"], pattern=r"\bcm14\b"),
    q("part_ref", "how many p28 claws are fitted", pattern=r"\b3\b|three"),
    # refuse (8) - the document does not say; no part ID in these questions
    q("refuse", "what torque do the screws on cm1 get tightened to?", **REFUSE),
    q("refuse", "what voltage is the withstand voltage test on cm13 run at", **REFUSE),
    q("refuse", "part number of the hex nuts on cm13?", **REFUSE),
    q("refuse", "Who supplies the positioning springs for cm12", **REFUSE),
    q("refuse", "what's the first step on cm20", **REFUSE),
    q("refuse", "what laser power do we mark cm2 with", **REFUSE),
    q("refuse", "how many operators does the cm18 line need", **REFUSE),
    q("refuse", "which station does the cm9 laser marking sit at and how many stations are there", **REFUSE),
]


def main() -> None:
    out = Path(__file__).with_name("questions.jsonl")
    with open(out, "w", encoding="utf-8") as fh:
        for row in QUESTIONS:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    print(f"{len(QUESTIONS)} questions -> {out}")


if __name__ == "__main__":
    main()
