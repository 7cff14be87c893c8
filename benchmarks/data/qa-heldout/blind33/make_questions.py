"""Write questions.jsonl for the blind33 held-out set (python3 make_questions.py).

The documents (docs/data_connector.txt, a copy of the paper's connector document, 19 connectors
cm1..cm19, prose layout) give no times and no predecessors: steps follow document order, so
before/after questions are by step number and operation name, and there is no "times" category.
Expectations follow `kb show` of the committed document (see README.md).
"""

import json
from pathlib import Path

ALL = [f"cm{i}" for i in range(1, 20)]


def products(*ids: str) -> dict:
    """A pattern naming exactly these connectors (word-bounded, so cm1 is not cm13), none of the others."""
    pos = "".join(rf"(?=.*\b{i}\b)" for i in ids)
    others = [p[2:] for p in ALL if p not in ids]
    neg = rf"(?!.*\bcm(?:{'|'.join(others)})\b)"
    return {"pattern": r"(?s)\A" + pos + neg}


def count(n: int, *nouns: str, word: str = "") -> dict:
    num = rf"(?:{n}|{word})" if word else str(n)
    noun = "|".join(nouns)
    return {"pattern": rf"\b{num}\b.*(?:{noun})|(?:{noun})\W{{1,4}}{num}\b"}


def pid(product: str) -> str:
    return rf"\b{product}\b"


Q: list[tuple[str, str, dict]] = []


def q(category: str, question: str, **expect) -> None:
    Q.append((category, question, expect))


# ------------------------------------------------------------------ first_last (8)
q("first_last", "What's the first operation on cm4?", all=["Laser marking"])
q("first_last", "cm1 - which step starts the build?", all=["Install socket part"])
q("first_last", "Where does the cm16 process begin?", all=["Break off"])
q("first_last", "Can you tell me what the operator does first when building connector cm19?",
  all=["Carrier tape break-off"])
q("first_last", "Last step for cm13?", all=["Withstand voltage test"])
q("first_last", "We're rebalancing the cm14 cell. What is the final operation before the part leaves the station?",
  all=["Withstand voltage test"])
q("first_last", "what kicks off the cm2 routing", all=["Install contact"])
q("first_last", "How does the cm18 process end?", all=["High-pressure air blow"])

# ------------------------------------------------------------------ product_tools (6)
q("product_tools", "What tools does cm1 need?", all=["electric screwdriver"])
q("product_tools", "Which tools are used on connector cm13?", all=["electric screwdriver", "withstand voltage fixture"])
q("product_tools", "I'm kitting the station for cm17 - what equipment and gauges does it call for?",
  all=["go/no-go gauge", "test fixture", "automatic inspection equipment"])
q("product_tools", "tools for cm9", all=["hand press"])
q("product_tools", "Please list the tools needed to assemble cm16.",
  all=["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"])
q("product_tools", "Which tools show up in the cm18 routing?",
  all=["feeler gauge", "pneumatic press", "hand press", "continuity tester"])

# ------------------------------------------------------------------ product_parts (5)
q("product_parts", "Which part numbers appear in the cm1 routing?",
  ids=["p44", "p76", "p23", "p54", "p55", "p2", "p30", "p53", "p46", "p65", "p17"])
q("product_parts", "List the parts of connector cm13 with their part numbers.", ids=["p12", "p56", "p2", "p84"])
q("product_parts", "What components make up cm4?", ids=["p37", "p16", "p34", "p4", "p45"])
q("product_parts", "For cm3, give me every part number in the routing, the inspection plate included.",
  ids=["p35", "p51", "p32", "p44", "p60"])
q("product_parts", "all part numbers on cm12, fixtures and check tooling too", ids=["p26", "p50", "p42", "p73"])

# ------------------------------------------------------------------ before_after (12)
q("before_after", "On cm2, what comes right after the press-fit?", all=["Laser marking"],
  none=["Template inspection", "air blow"])
q("before_after", "Which operation is done immediately before laser marking on cm5?", all=["Template inspection"],
  none=["Install socket part", "air blow"])
q("before_after", "What follows step 4 on cm6?", all=["Snap-fit"], none=["air blow", "Install positioning spring"])
q("before_after", "cm14: which step sits directly ahead of installing the guide pins?", all=["Install fastener"],
  none=["Snap-fit", "Install socket part", "Laser marking"])
q("before_after", "In cm13, what's done just before the withstand voltage test?", all=["High-pressure air blow"],
  none=["Install fastener", "Snap-fit"])
q("before_after", "Which steps have to be finished on cm3 before the template inspection can start?",
  all=["Install contact", "Press-fit"], none=["air blow"])
q("before_after", "Everything that happens on cm15 after the CCD inspection, please.",
  all=["Install plug TPA insulator", "High-pressure air blow"], none=["Laser marking", "positioning claw"])
q("before_after", "cm12 - all the steps that come before step 4", all=["Laser marking", "Install positioning spring", "Check"],
  none=["Post-snap check", "air blow"])
q("before_after", "After the press-fit on cm8, what is the next operation?", all=["Template inspection"],
  none=["Install socket part", "air blow", "Laser marking"])
q("before_after", "What is the next step on cm4 once the pin part is installed?", all=["Install positioning plate"],
  none=["Continuity test", "Withstand voltage test", "Laser marking"])
q("before_after", "Which operations remain on cm17 after step 3?",
  all=["Continuity withstand voltage test", "CCD inspection", "High-pressure air blow"],
  none=["Laser marking", "Thread inspection"])
q("before_after", "On cm5, is the laser marking done before the template inspection?", yes=False)

# ------------------------------------------------------------------ counts (8)
q("counts", "How many steps does cm16 have?", **count(28, "step", "operation"))
q("counts", "Number of operations in the cm19 routing?", **count(23, "step", "operation"))
q("counts", "how many work steps for cm3", **count(5, "step", "operation", word="five"))
q("counts", "How many different part numbers does cm1 use?", **count(11, "part", "component", word="eleven"))
q("counts", "Count the part numbers on connector cm13 for me.", **count(4, "part", "component", word="four"))
q("counts", "How many tools are needed for cm17?", **count(3, "tool", word="three"))
q("counts", "cm13 - number of tools?", **count(2, "tool", word="two"))
q("counts", "How many connectors are covered by the process documents?",
  **count(19, "connector", "product", word="nineteen"))

# ------------------------------------------------------------------ products_using (9)
q("products_using", "Which connectors get screwed together with an electric screwdriver?",
  **products("cm1", "cm13", "cm14"))
q("products_using", "Where is the hand press used?", **products("cm9", "cm16", "cm18", "cm19"))
q("products_using", "Which products need the withstand voltage fixture?", **products("cm13", "cm14"))
q("products_using", "What gets pressed with the automation equipment?", **products("cm2", "cm3"))
q("products_using", "Which products use part p44?", **products("cm1", "cm2", "cm3"))
q("products_using", "p84 goes into which connectors?", **products("cm13", "cm14"))
q("products_using", "If we run short of p25, which products are affected?", **products("cm10", "cm11"))
q("products_using", "which connectors is the foolproof positioning post p68 used on", **products("cm7", "cm10", "cm11"))
q("products_using", "Which connectors are pressed on a pneumatic press?", **products("cm8", "cm18"))

# ------------------------------------------------------------------ loose_step (8)
q("loose_step", "On cm15, where do the claws go in?", all=["Install positioning claw"])
q("loose_step", "Which step puts the guide pins into cm14?", all=["Install guide pin"])
q("loose_step", "cm14: when does the part get dipped in oil?", all=["Immerse in electronic oil"])
q("loose_step", "At which step of cm19 are the shrink tubes slid onto the pin head?", all=["Apply heat shrink tube"])
q("loose_step", "Where are the stripped wires tinned on cm16?", all=["Soldering"])
q("loose_step", "In the cm1 process, which operation tightens the M4 slot screws down?", all=["Install screws"])
q("loose_step", "Which step joins the socket insulator to the insulation plate on cm6?", all=["Snap-fit"])
q("loose_step", "Where does the TPA go on, on cm15?", all=["Install plug TPA insulator"])

# ------------------------------------------------------------------ part_ref (7)
q("part_ref", "What is p53?", all=["insulation button"], pattern=pid("cm1"))
q("part_ref", "What's p85 and on which connector is it used?", all=["CCD inspection"], pattern=pid("cm15"))
q("part_ref", "Where does p72 get used, and what is it?", all=["guide pin"], pattern=pid("cm14"))
q("part_ref", "Which step of cm14 uses p83?", all=["Immerse in electronic oil"])
q("part_ref", "Tell me about part p49.", all=["TPA insulator"], pattern=pid("cm15"))
q("part_ref", "In which step of cm1 is p17 used?", all=["Install screws"])
q("part_ref", "p31 - what is it and where is it used?", all=["sheet part"], pattern=pid("cm19"))

# ------------------------------------------------------------------ refuse (9)
q("refuse", "What torque are the M4 screws on cm1 tightened to?", refuse=True)
q("refuse", "What colour is the insulation button on cm1?", refuse=True)
q("refuse", "Who supplies the positioning springs for cm12?", refuse=True)
q("refuse", "What does a cm6 connector cost?", refuse=True)
q("refuse", "What's the cycle time of cm8?", refuse=True)
q("refuse", "What is the first step of connector cm27?", refuse=True)
q("refuse", "What happens in step 12 of cm3?", refuse=True)
q("refuse", "How warm is the electronic oil bath on cm14 kept?", refuse=True)
q("refuse", "How many operators staff the cm9 line?", refuse=True)


def main() -> None:
    out = Path(__file__).with_name("questions.jsonl")
    with open(out, "w", encoding="utf-8") as fh:
        for category, question, expect in Q:
            fh.write(json.dumps({"category": category, "question": question, "expect": expect}, ensure_ascii=False) + "\n")
    cats: dict[str, int] = {}
    for c, _, _ in Q:
        cats[c] = cats.get(c, 0) + 1
    print(len(Q), cats)


if __name__ == "__main__":
    main()
