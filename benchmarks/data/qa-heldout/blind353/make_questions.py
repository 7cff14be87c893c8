"""Write questions.jsonl of the blind353 held-out set (run from this folder).

    python make_questions.py

The document is the paper's own connector file (docs/data_connector.txt, copied unchanged): 19 connectors
cm1-cm19, unnumbered prose steps, no times and no predecessors (the knowledge base stores document order
as a chain). Times are therefore asked only as refusals, and before/after only in document-order terms.
Expectations follow the document and what `kb show <ID> --json` prints.
"""

import json
import re
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids: str) -> dict:
    """A pattern that names exactly these connectors, whole words (cm1 does not match cm13)."""
    nums = [i.lower().removeprefix("cm") for i in ids]
    must = "".join(rf"(?=.*\bcm{n}\b)" for n in nums)
    others = "|".join(rf"{n}\b" for n in nums)
    return {"pattern": rf"(?s)^{must}(?!.*\bcm(?!(?:{others}))\d+\b)"}


REFUSE = {"refuse": True}

Q = [
    # first_last -------------------------------------------------------------------------------
    ("first_last", "whats the very first thing we do on cm16", {"all": ["break off"]}),
    ("first_last", "cm19 starts w/ which op", {"all": ["carrier tape"]}),
    ("first_last", "last op on connector cm13?", {"all": ["withstand voltage test"]}),
    ("first_last", "what do we finish cm14 off with", {"all": ["withstand voltage test"]}),
    ("first_last", "first step for cm2 pls", {"all": ["install contact"], "none": ["laser marking"]}),
    ("first_last", "cm18 final operation", {"all": ["air blow"]}),
    # product_tools ----------------------------------------------------------------------------
    ("product_tools", "what tools do i need at the bench for cm14",
     {"all": ["electric screwdriver", "withstand voltage fixture", "wrench"]}),
    ("product_tools", "list every tool / gauge used on cm17",
     {"all": ["no-go gauge", "test fixture", "automatic inspection equipment"]}),
    ("product_tools", "tooling for the whole cm10 build",
     {"all": ["foolproof positioning post", "foolproof base", "claw check tooling"]}),
    ("product_tools", "which tools and fixtures does cm9 take",
     {"all": ["hand press", "flat rivet punch", "inspection plate"]}),
    ("product_tools", "cm4 - all the equipment needed start to finish",
     {"all": ["press", "continuity tester", "inspection plate"]}),
    # product_parts ----------------------------------------------------------------------------
    ("product_parts", "full parts list for cm13", {"ids": ["p12", "p56", "p2", "p84"]}),
    ("product_parts", "what components go into cm2, just the parts not the inspection plate",
     {"ids": ["p10", "p11", "p52", "p44"]}),
    ("product_parts", "which part numbers get built into cm6 (not the check tooling)",
     {"ids": ["p27", "p47", "p58"]}),
    ("product_parts", "cm3 parts pls, no fixtures", {"ids": ["p35", "p32", "p51", "p44"]}),
    # before_after (document order: the KB stores each connector as a chain) ------------------
    ("before_after", "on cm12 what comes right after the snap fit",
     {"all": ["post-snap check"], "none": ["laser marking"]}),
    ("before_after", "everything that has to be done before the guide pins go in on cm14",
     {"all": ["laser marking", "immerse", "install socket part", "snap-fit", "install fastener"],
      "none": ["withstand voltage", "air blow"]}),
    ("before_after", "cm15 whats the step just before the tpa insulator gets fitted",
     {"all": ["ccd inspection"], "none": ["laser marking", "air blow"]}),
    ("before_after", "cm1 once the button is in whats next", {"all": ["insulation plate"], "none": ["locking plate"]}),
    ("before_after", "what all follows the snap-fit on cm13",
     {"all": ["install fastener", "air blow", "withstand voltage"],
      "none": ["laser marking", "install positioning spring"]}),
    ("before_after", "what steps need to be finished before the ccd check on cm17",
     {"all": ["laser marking", "thread inspection", "terminal inspection", "continuity withstand voltage test"],
      "none": ["air blow"]}),
    ("before_after", "cm8 after pressing the contacts in, next op?",
     {"all": ["template inspection"], "none": ["laser marking", "install socket part"]}),
    # times: the document states no times, so every time question is a refusal ----------------
    ("times", "how long does step 3 on cm2 take", REFUSE),
    ("times", "total build time for cm1?", REFUSE),
    ("times", "secs for the snap fit on cm6", REFUSE),
    ("times", "whats the cycle time of cm10", REFUSE),
    ("times", "how many minutes is the soldering on cm16", REFUSE),
    ("times", "time for the laser marking on cm4", REFUSE),
    ("times", "how long does the withstand voltage test run on cm13", REFUSE),
    # counts -----------------------------------------------------------------------------------
    ("counts", "how many steps in cm16", {"pattern": r"\b28\b"}),
    ("counts", "no. of operations for cm18", {"pattern": r"\b22\b"}),
    ("counts", "how many positioning springs go in cm12", {"pattern": r"\b14\b"}),
    ("counts", "cm13 how many threaded pins", {"pattern": r"\b12\b"}),
    ("counts", "qty of positioning claws on cm15", {"pattern": r"\b3\b"}),
    ("counts", "how many positioning springs altogether on cm6", {"pattern": r"\b4\b"}),
    # products_using ---------------------------------------------------------------------------
    ("products_using", "which connectors use the electric screwdriver", products("cm1", "cm13", "cm14")),
    ("products_using", "what products need a hand press", products("cm9", "cm16", "cm18", "cm19")),
    ("products_using", "where is inspection plate p63 used", products("cm8", "cm9")),
    ("products_using", "which builds use the foolproof base p67", products("cm7", "cm10", "cm11")),
    ("products_using", "what connectors take the p84 pan head screws", products("cm13", "cm14")),
    ("products_using", "p25 springs go into which connectors", products("cm10", "cm11")),
    # loose_step -------------------------------------------------------------------------------
    ("loose_step", "cm14 the step where the part gets dunked in oil, what step # is that",
     {"all": ["immerse"], "pattern": r"\b2\b"}),
    ("loose_step", "on cm7 the blow out at the end where u hold it under the bench, what do i use",
     {"all": ["air gun"]}),
    ("loose_step", "cm19 when we twist the wire how far does the barb get turned", {"pattern": r"\b180\b"}),
    ("loose_step", "cm16 the bit where the insulation plate gets knocked flush, what tool",
     {"all": ["rubber hammer"]}),
    ("loose_step", "cm12 where the insulator clips onto the plate, which parts are in that step",
     {"ids": ["p50", "p42"]}),
    ("loose_step", "cm18 the nut pressing, what machine does that", {"all": ["pneumatic press"]}),
    ("loose_step", "cm2 marking - how tall should the characters be", {"pattern": r"1\.8"}),
    # part_ref ---------------------------------------------------------------------------------
    ("part_ref", "what is p17 for", {"all": ["screw"]}),
    ("part_ref", "how many p72 do i need", {"all": ["guide pin"], "pattern": r"\b2\b"}),
    ("part_ref", "where does p83 get used", {"all": ["oil"], "pattern": r"\bcm14\b"}),
    ("part_ref", "p29 qty?", {"all": ["spring"], "pattern": r"\b6\b"}),
    ("part_ref", "whats p85", {"all": ["ccd"]}),
    # refuse: the documents cannot answer these -------------------------------------------------
    ("refuse", "what torque do the screws on cm1 get tightened to", REFUSE),
    ("refuse", "who supplies the locking plate for cm1", REFUSE),
    ("refuse", "laser power setting for the marking on cm2?", REFUSE),
    ("refuse", "what test voltage do we use for the withstand test on cm13", REFUSE),
    ("refuse", "how many operators run the cm18 line", REFUSE),
    ("refuse", "whats the air pressure for the high pressure blow on cm3", REFUSE),
    ("refuse", "first step for connector cm25", REFUSE),
    ("refuse", "shelf life of the electronic oil used on cm14", REFUSE),
]


def main() -> None:
    pid = re.compile(r"\bp\d+\b", re.IGNORECASE)
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, expect in Q:
            if expect.get("refuse"):
                assert not pid.search(q), q
            if "pattern" in expect:
                re.compile(expect["pattern"])
            fh.write(json.dumps({"category": cat, "question": q, "expect": expect}, ensure_ascii=False) + "\n")
    print(len(Q), "questions")


if __name__ == "__main__":
    main()
