"""Write questions.jsonl of the blind21 held-out set (run from this folder).

    ../../../../.venv/bin/python make_questions.py

The document in docs/ is a copy of the paper's own benchmarks/data/assemplanner-paper/QA/data_connector.txt
(19 connectors cm1..cm19, prose layout, no times, no predecessors: steps follow document order).
Expectations follow that document and what `kb show cmN` lists for it (see README.md).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

NUMBER_WORDS = {2: "two", 4: "four", 5: "five", 14: "fourteen", 19: "nineteen", 22: "twenty-two",
                23: "twenty-three", 28: "twenty-eight"}


def count(n: int, nouns: str) -> dict:
    """A tolerant count: '28 steps', '4 distinct part numbers', 'Steps: 28', 'twenty-eight operations'."""
    num = f"(?:{n}|{NUMBER_WORDS[n]})" if n in NUMBER_WORDS else str(n)
    return {"pattern": rf"\b{num}\b\W+(?:[\w-]+\W+){{0,3}}?(?:{nouns})|(?:{nouns})[^.\n]{{0,20}}?:\s*{num}\b"}


def has_ids(*ids: str) -> dict:
    """All these part IDs named, each as a whole ID (p7 is not satisfied by p72); others allowed."""
    return {"pattern": "(?s)^" + "".join(rf"(?=.*\b{i}\b)" for i in ids)}


def products(*ids: str) -> dict:
    """Exactly these products named (cm1 is not satisfied by cm13, and no other cmN may be named)."""
    nums = "|".join(i[2:] for i in ids)
    look = "".join(rf"(?=.*\b{i}\b)" for i in ids)
    return {"pattern": rf"(?s)^{look}(?!.*\bcm(?!(?:{nums})\b)\d+\b)"}


Q: list[tuple[str, str, dict]] = []


def q(category: str, question: str, **expect) -> None:
    Q.append((category, question, expect))


# first_last ---------------------------------------------------------------------------------------
q("first_last", "What's the very first job on cm16?", all=["Break off"], none=["Laser marking"])
q("first_last", "Which operation starts connector 19?", all=["Carrier tape break-off"])
q("first_last", "Last operation on cm13?", all=["Withstand voltage test"])
q("first_last", "What do we finish cm14 with before it leaves the bench?", all=["Withstand voltage test"])
q("first_last", "Could you tell me which step comes first when building cm1?", all=["Install socket part"],
  none=["Laser marking"])
q("first_last", "cm2 - what's the opening step?", all=["Install contact"], none=["Laser marking"])
q("first_last", "What is the final operation for cm15?", all=["High-pressure air blow"])
q("first_last", "Where does cm5 start, which operation?", all=["Install socket part"], none=["Laser marking"])

# product_tools ------------------------------------------------------------------------------------
q("product_tools", "Which tools do I need for cm13?", all=["electric screwdriver", "withstand voltage fixture"])
q("product_tools", "What equipment does the cm17 job use?", all=["go/no-go gauge", "DP series"])
q("product_tools", "Tools for connector 16?",
  all=["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"])
q("product_tools", "What tooling and fixtures does cm7 call for?",
  all=["foolproof positioning post", "foolproof base", "claw check tooling"])
q("product_tools", "I'm setting up a station for cm14, what tools and tooling should be laid out?",
  all=["electric screwdriver", "withstand voltage fixture", "wrench", "positioning plate"])
q("product_tools", "what do we use on cm2 besides our hands", all=["automation equipment", "inspection plate"])

# product_parts ------------------------------------------------------------------------------------
q("product_parts", "Which part numbers go into cm13?", ids=["p12", "p56", "p2", "p84"])
q("product_parts", "Can you give me the full parts list for connector 1, part numbers please?",
  ids=["p44", "p23", "p76", "p55", "p2", "p54", "p30", "p53", "p46", "p65", "p17"])
q("product_parts", "What parts get built into cm14? Not the tooling, just the parts.",
  **has_ids("p83", "p7", "p57", "p3", "p84", "p72"))
q("product_parts", "Components for cm10?", **has_ids("p25", "p9", "p48"))
q("product_parts", "What do I have to pull from stores to assemble cm3?", **has_ids("p35", "p32", "p51", "p44"))

# before_after (document order: step n directly follows step n-1) -----------------------------------
q("before_after", "On cm15, what's done right after the CCD inspection?", all=["Install plug TPA insulator"],
  none=["High-pressure air blow"])
q("before_after", "Which step comes directly before step 4 on cm15?", all=["CCD inspection"],
  none=["Install positioning claw", "Laser marking"])
q("before_after", "What is the step immediately ahead of installing the guide pins on cm14?",
  all=["Install fastener"], none=["Snap-fit", "Immerse", "Laser marking", "Install socket part"])
q("before_after", "Which steps have to be finished before the snap-fit on cm7?",
  all=["Laser marking", "Install positioning spring", "Pre-snap claw check"],
  none=["Post-snap", "High-pressure air blow"])
q("before_after", "Once the fasteners are in on cm13, what's still left to do?",
  all=["High-pressure air blow", "Withstand voltage test"],
  none=["Snap-fit", "Laser marking", "Install positioning spring"])
q("before_after", "cm2: what comes next after step 3?", all=["Laser marking"],
  none=["Template inspection", "High-pressure air blow"])
q("before_after", "Everything that happens before the CCD inspection on cm17, please.",
  all=["Laser marking", "Thread inspection", "Terminal inspection", "Continuity withstand voltage test"],
  none=["High-pressure air blow"])
q("before_after", "What follows the withstand voltage test on cm4, directly?", all=["Template inspection"],
  none=["High-pressure air blow"])
q("before_after", "On connector 1, which step is done just before the insulation plate goes on?",
  all=["Install button"],
  none=["Install locking plate", "Install wire pressing frame", "Install socket part", "Install screws"])
q("before_after", "Which steps come after step 2 on connector 10?",
  all=["Pre-snap claw check", "Snap-fit", "Post-snap claw check", "High-pressure air blow"],
  none=["Laser marking"])
q("before_after", "What's the next operation after step 12 of cm19?", all=["Apply heat shrink tube"],
  none=["Twist wire"])

# counts -------------------------------------------------------------------------------------------
q("counts", "How many steps in cm16?", **count(28, r"steps?|operations?"))
q("counts", "How many operations does connector 18 have?", **count(22, r"steps?|operations?"))
q("counts", "Number of steps for cm19?", **count(23, r"steps?|operations?"))
q("counts", "How long is the cm15 routing, how many steps?", **count(5, r"steps?|operations?"))
q("counts", "How many different part numbers does cm13 use?",
  **count(4, r"parts?|part numbers?|components?"))
q("counts", "How many positioning springs go into cm12?", **count(14, r"positioning springs?|springs?"))
q("counts", "How many tools does cm13 need?", **count(2, r"tools?"))
q("counts", "How many connectors are covered in the process documents?",
  **count(19, r"connectors?|products?"))

# products_using -----------------------------------------------------------------------------------
q("products_using", "Which connectors use the electric screwdriver?", **products("cm1", "cm13", "cm14"))
q("products_using", "Where do we need the hand press?", **products("cm9", "cm16", "cm18", "cm19"))
q("products_using", "Which products get tested on the withstand voltage fixture?", **products("cm13", "cm14"))
q("products_using", "Which jobs run on the automation equipment?", **products("cm2", "cm3"))
q("products_using", "Which connectors are pressed with a pneumatic press?", **products("cm8", "cm18"))
q("products_using", "Which connectors take the p84 screws?", **products("cm13", "cm14"))
q("products_using", "The foolproof positioning post p68: which products is it used on?",
  **products("cm7", "cm10", "cm11"))
q("products_using", "What products is p44 fitted in?", **products("cm1", "cm2", "cm3"))
q("products_using", "Is inspection plate p63 used on more than one connector? Which ones?",
  **products("cm8", "cm9"))
q("products_using", "Who uses the rubber hammer?", **products("cm16"))

# loose_step ---------------------------------------------------------------------------------------
q("loose_step", "Where does the locking plate get fitted on cm1?", all=["Install locking plate"])
q("loose_step", "Which step on cm15 handles the TPA insulator?", all=["Install plug TPA insulator"])
q("loose_step", "When does the part get dipped in oil on cm14?", all=["Immerse in electronic oil"])
q("loose_step", "In which step are the stripped wires tinned on cm16?", all=["Soldering"], pattern=r"\b18\b")
q("loose_step", "Where do the heat shrink tubes go on, connector 19?", all=["Apply heat shrink tube"])
q("loose_step", "At which step do we run the M6 go/no-go gauge on cm17?", all=["Thread inspection"])
q("loose_step", "Which step puts the screws and hex nuts on cm13?", all=["Install fastener"])
q("loose_step", "Where is the insulation plate hammered flush on cm16?", all=["Press-fit insulation plate"])
q("loose_step", "At what step does the pin part barb get turned 180 degrees on cm19?", all=["Twist wire"])

# part_ref -----------------------------------------------------------------------------------------
q("part_ref", "What is part p17?", all=["M4 composite slot screw"])
q("part_ref", "p49 - what is it and which connector is it in?", all=["plug TPA insulator", "cm15"])
q("part_ref", "What's p72 and where does it go?", all=["guide pin", "cm14"])
q("part_ref", "What does part number p83 stand for?", all=["electronic oil"])
q("part_ref", "In the snap-fit on cm6, is p58 the base part?", yes=False)
q("part_ref", "What is p85 used for?", all=["CCD inspection device"])
q("part_ref", "Which step of cm1 uses p53?", all=["Install button"])

# refuse (no part ID in any of these) ---------------------------------------------------------------
q("refuse", "What torque do the M4 slot screws on cm1 get tightened to?", refuse=True)
q("refuse", "What colour is the insulation button on cm1?", refuse=True)
q("refuse", "Who supplies the positioning springs for cm12?", refuse=True)
q("refuse", "What does one cm7 cost to build?", refuse=True)
q("refuse", "What are the steps for cm23?", refuse=True)
q("refuse", "What happens at step 12 of connector 7?", refuse=True)
q("refuse", "How long does the laser marking take on cm9?", refuse=True)
q("refuse", "What test voltage is used in the withstand voltage test on cm14?", refuse=True)
q("refuse", "What material is the rectangular insulator of cm3 made of?", refuse=True)
q("refuse", "How many operators are needed on the cm18 line?", refuse=True)


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for category, question, expect in Q:
            f.write(json.dumps({"category": category, "question": question, "expect": expect}) + "\n")
    counts: dict[str, int] = {}
    for category, _, _ in Q:
        counts[category] = counts.get(category, 0) + 1
    print(len(Q), counts)


if __name__ == "__main__":
    main()
