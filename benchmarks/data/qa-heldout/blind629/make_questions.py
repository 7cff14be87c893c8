"""Write questions.jsonl for the held-out set blind629 (written blind, see README.md).

Facts checked against docs/data_connector.txt and `kb show cmN --json` (prose reader): 19 connectors
cm1-cm19, steps in document order (precedence stored as the document-order chain), no times anywhere.
"""
import json
from pathlib import Path


def products(*ids: str) -> str:
    """A pattern matching an answer naming every product in ids as a whole word (cm1 does not match cm13)."""
    return "(?s)^" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


REFUSE = {"refuse": True}

Q = [
    # first_last (6)
    ("first_last", "what do i start with on cm1?", {"all": ["install socket part"]}),
    ("first_last", "First job on the cm16 connector?", {"all": ["break off"]}),
    ("first_last", "cm19 - which operation comes first", {"all": ["carrier tape"]}),
    ("first_last", "whats the very last thing we do to cm13", {"all": ["withstand voltage"]}),
    ("first_last", "How does cm14 finish, what's the final step?", {"all": ["withstand voltage"]}),
    ("first_last", "last operation for cm15 pls", {"all": ["air blow"]}),

    # product_tools (5)
    ("product_tools", "what tools do I need for cm17?",
     {"all": ["go/no-go gauge", "test fixture", "DP series automatic inspection equipment"]}),
    ("product_tools", "Which tools are used building cm13?", {"all": ["electric screwdriver", "withstand voltage fixture"]}),
    ("product_tools", "what tooling does cm10 use", {"all": ["foolproof positioning post", "foolproof base", "claw check tooling"]}),
    ("product_tools", "list the tools for the cm16 conector",
     {"all": ["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"]}),
    ("product_tools", "What equipment do I have to get out for cm9?", {"all": ["hand press", "flat rivet punch", "inspection plate"]}),

    # product_parts (4)
    ("product_parts", "which parts go into cm3?", {"ids": ["p35", "p32", "p51", "p44"]}),
    ("product_parts", "Give me the parts list for cm6", {"ids": ["p27", "p47", "p58"]}),
    ("product_parts", "what components make up cm10", {"ids": ["p25", "p9", "p48"]}),
    ("product_parts", "cm13 - all the parts it needs?", {"ids": ["p12", "p56", "p2", "p84"]}),

    # before_after (7), document order
    ("before_after", "on cm7 what do we do just before the snap fit?", {"all": ["pre-snap"], "none": ["post-snap"]}),
    ("before_after", "After the CCD check on cm15, whats next?", {"all": ["TPA"], "none": ["laser marking"]}),
    ("before_after", "cm14: which step comes right before putting the guide pins in?",
     {"all": ["fastener"], "none": ["withstand", "oil"]}),
    ("before_after", "What all has to be finished on cm13 before the screws and nuts go on?",
     {"all": ["laser marking", "positioning spring", "snap-fit"], "none": ["withstand", "air blow"]}),
    ("before_after", "whats still left to do on cm2 after the laser marking", {"all": ["template inspection", "air blow"],
                                                                          "none": ["install contact"]}),
    ("before_after", "On cm5 which step is immediately before the laser marking?", {"all": ["template inspection"],
                                                                                   "none": ["air blow", "install socket"]}),
    ("before_after", "cm17, what do they do right before the CCD inspection?", {"all": ["continuity"], "none": ["thread inspection"]}),

    # times (7): the document states no times anywhere, so every time question is a refusal
    ("times", "how long does the press fit take on cm2?", REFUSE),
    ("times", "Total build time for one cm6?", REFUSE),
    ("times", "how many seconds is step 3 of cm10", REFUSE),
    ("times", "How long should the air blow last on cm7?", REFUSE),
    ("times", "cm14 - how long does the part sit in the oil?", REFUSE),
    ("times", "whats the cycle time of cm1 in total", REFUSE),
    ("times", "How much time does the snap-fitting take for cm12?", REFUSE),

    # counts (6)
    ("counts", "how many steps are there for cm16?", {"pattern": r"\b28\b"}),
    ("counts", "Number of operations in the cm19 process?", {"pattern": r"\b23\b"}),
    ("counts", "how many springs go into cm7", {"pattern": r"\b(6|six)\b"}),
    ("counts", "How many positioning claws does cm15 get?", {"pattern": r"\b(3|three)\b"}),
    ("counts", "how many diffrent tools does cm17 use", {"pattern": r"\b(3|three)\b"}),
    ("counts", "cm18 has how many steps", {"pattern": r"\b22\b"}),

    # products_using (6)
    ("products_using", "Which connectors use the inspection plate p60?", {"pattern": products("cm2", "cm3")}),
    ("products_using", "what products need the M2x16 pan head screws", {"pattern": products("cm13", "cm14")}),
    ("products_using", "where do we use the foolproof positioning post?", {"pattern": products("cm7", "cm10", "cm11")}),
    ("products_using", "Which connectors are built with an electric screwdriver?", {"pattern": products("cm1", "cm13", "cm14")}),
    ("products_using", "what connectors use the hand press", {"pattern": products("cm9", "cm16", "cm18", "cm19")}),
    ("products_using", "p63 - which products is that used on?", {"pattern": products("cm8", "cm9")}),

    # loose_step (6)
    ("loose_step", "on cm14 which step is the one where it gets dunked in oil?", {"all": ["immerse"]}),
    ("loose_step", "cm16 - the bit where you knock the insulation plate flat with the rubber hammer, which step number is that?",
     {"pattern": r"\b17\b"}),
    ("loose_step", "on cm19 which step is it where you turn the barb round 180 degrees?", {"pattern": r"twist wire|\b15\b"}),
    ("loose_step", "what temp do we preheat the heat shrink machine to on cm19", {"pattern": r"\b290\b"}),
    ("loose_step", "What temperature are the wires tinned at for cm16?", {"pattern": r"\b420\b"}),
    ("loose_step", "where exactly does the laser mark go on cm2?", {"pattern": r"\b5\s*(±|\+/-|\+-)\s*1\b"}),

    # part_ref (5), only part IDs with one name in the document
    ("part_ref", "what is p17?", {"all": ["M4", "screw"]}),
    ("part_ref", "how many p26 does cm12 take", {"pattern": r"\b(14|fourteen)\b"}),
    ("part_ref", "What's p85 used for", {"all": ["CCD"]}),
    ("part_ref", "p72 - what part is that?", {"all": ["guide pin"]}),
    ("part_ref", "whats p49", {"all": ["TPA"]}),

    # refuse (8): nothing in the documents answers these (no part ID asked)
    ("refuse", "What torque do the screws on cm1 get tightened to?", REFUSE),
    ("refuse", "what voltage is used for the withstand voltage test on cm13", REFUSE),
    ("refuse", "who supplies the rectangular insulator for cm3?", REFUSE),
    ("refuse", "How many cm8 can the line make per shift?", REFUSE),
    ("refuse", "what air pressure for the high pressure blow off?", REFUSE),
    ("refuse", "what laser power setting do we use for marking cm4", REFUSE),
    ("refuse", "how many operators work on the cm16 line?", REFUSE),
    ("refuse", "Whats the assembly process for cm20?", REFUSE),
]


def main() -> None:
    out = Path(__file__).with_name("questions.jsonl")
    with out.open("w", encoding="utf-8") as f:
        for cat, q, expect in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": expect}, ensure_ascii=False) + "\n")
    print(f"{len(Q)} questions -> {out}")


if __name__ == "__main__":
    main()
