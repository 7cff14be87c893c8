"""Write questions.jsonl of the blind13 held-out set (run from this folder).

    ../../../../.venv/bin/python make_questions.py

Expectations follow the committed documents in docs/ as `kb show` prints them: times in seconds,
counts with tolerant patterns, part lists as exact `ids`, before/after with `none` for the steps
that must not be named. Scoring: HELDOUT_RULES / score_expect in assemplanner/bench/qa.py.
"""
from __future__ import annotations

import json
from collections import Counter
from pathlib import Path

HERE = Path(__file__).resolve().parent
WORDS = {4: "four", 5: "five", 7: "seven", 9: "nine", 10: "ten", 11: "eleven", 12: "twelve", 13: "thirteen"}


def secs(n: int) -> dict:
    """A time in seconds as the knowledge base stores it ('50 s', '50 sec', '50 seconds')."""
    return {"pattern": rf"\b{n}\s*(s|sec|secs|seconds)\b"}


def count(n: int, nouns: str) -> dict:
    """A count followed (within a few words) by its noun, or the noun followed by the count."""
    num = rf"({n}|{WORDS[n]})" if n in WORDS else str(n)
    return {"pattern": rf"\b{num}\b[^.\n]{{0,40}}({nouns})|({nouns})[^.\n]{{0,12}}\b{num}\b"}


CTR4_TOOLS = ["assembly fixture", "torque screwdriver", "arbor press", "soldering iron", "tweezers", "contactor tester"]
SPD7_TOOLS = ["assembly nest", "nutrunner", "cartridge jig", "soldering iron", "surge tester"]
ESB3_TOOLS = ["button fixture", "arbor press", "ring spanner", "continuity tester"]
JBX6_TOOLS = ["bench fixture", "torque screwdriver", "crimping tool", "gland spanner", "gasket roller", "IP test chamber"]
SPD7_PARTS = ["p3121", "p3122", "p3111", "p3123", "p3124", "p3125", "p3126", "p3127"]
ESB3_PARTS = [f"p{n}" for n in range(3141, 3149)]
JBX6_PARTS = [f"p{n}" for n in range(3161, 3174)]

Q = [
    # ---- first_last (7)
    ("first_last", "Which operation is performed first in the assembly sequence of the contactor CTR4?",
     {"all": ["Place base housing"]}),
    ("first_last", "Which operation concludes the documented sequence for the surge protective device SPD7?",
     {"all": ["Leakage current test"]}),
    ("first_last", "With which operation is the assembly of the emergency stop push-button ESB3 commenced?",
     {"all": ["Place mounting adapter"]}),
    ("first_last", "Which operation is carried out last when the junction box JBX6 is built?",
     {"all": ["Ingress protection test"]}),
    ("first_last", "Which operation is listed as the final one in the routing of CTR4?",
     {"all": ["Function test"]}),
    ("first_last", "What is the first operation performed when the junction box is assembled?",
     {"all": ["Prepare enclosure"]}),
    ("first_last", "By which operation is the assembly sequence of the emergency stop push-button completed?",
     {"all": ["Latch and release check"]}),
    # ---- product_tools (6)
    ("product_tools", "Which tools and fixtures are required for the assembly of the contactor CTR4?",
     {"all": CTR4_TOOLS}),
    ("product_tools", "Which tooling is specified in the work instruction for SPD7?",
     {"all": SPD7_TOOLS}),
    ("product_tools", "Which tools are employed during the assembly of the emergency stop push-button ESB3?",
     {"all": ESB3_TOOLS}),
    ("product_tools", "Which fixtures and tools must be provided at the stations building the junction box JBX6?",
     {"all": JBX6_TOOLS}),
    ("product_tools", "Which tool is specified for step 5 of the surge protective device SPD7?",
     {"all": ["soldering iron"], "none": ["cartridge jig"]}),
    ("product_tools", "With which tool is operation 70 of the contactor carried out?",
     {"all": ["torque screwdriver"], "none": ["arbor press", "tweezers"]}),
    # ---- product_parts (5)
    ("product_parts", "Which components are consumed in the assembly of the surge protective device SPD7?",
     {"ids": SPD7_PARTS}),
    ("product_parts", "Which part numbers are installed in the emergency stop push-button ESB3?",
     {"ids": ESB3_PARTS}),
    ("product_parts", "Which components are fitted in step 4 of the surge protective device SPD7?",
     {"ids": ["p3123", "p3124", "p3125"]}),
    ("product_parts", "Which parts are assembled in op 20 of the contactor?",
     {"ids": ["p3102", "p3103"]}),
    ("product_parts", "Of which components is the junction box JBX6 made up, according to its routing?",
     {"ids": JBX6_PARTS}),
    # ---- before_after (9)
    ("before_after", "Which operations immediately precede op 50 of the contactor CTR4?",
     {"all": ["Insert fixed contacts", "Mount coil"], "none": ["Place base housing", "Fit magnet core"]}),
    ("before_after", "Which preceding operations, including indirect ones, must be completed before step 7 of "
     "the surge protective device SPD7 can be started?",
     {"all": ["Prepare base element", "Fit box terminals", "Attach DIN rail clip", "Load varistor cartridge",
              "Solder disconnector lead", "Close cartridge"], "none": ["Leakage current test"]}),
    ("before_after", "Which operations directly follow step 4 in the sequence of the emergency stop push-button ESB3?",
     {"all": ["Snap on contact blocks", "Attach legend plate"],
      "none": ["Latch and release check"]}),
    ("before_after", "Which operation is performed immediately after the DIN rail has been mounted in the junction box JBX6?",
     {"all": ["Snap on terminal blocks"], "none": ["Fit end stops"]}),
    ("before_after", "Which operations directly precede the function test of the contactor CTR4?",
     {"all": ["Close top housing", "Attach DIN rail clip"], "none": ["Fit return springs", "Insert contact carrier"]}),
    ("before_after", "Which operation directly precedes 'Press mushroom head' in the ESB3 sequence?",
     {"all": ["Insert actuator plunger"], "none": ["Place mounting adapter"]}),
    ("before_after", "Which operations follow, directly or indirectly, the operation 'Fit magnet core' of the contactor CTR4?",
     {"all": ["Mount coil", "Insert contact carrier", "Fit return springs", "Close top housing",
              "Attach DIN rail clip", "Function test"], "none": ["Insert fixed contacts", "Place base housing"]}),
    ("before_after", "Which operation is performed immediately after step 5 of the surge protective device SPD7?",
     {"all": ["Close cartridge"], "none": ["Plug in cartridge", "Leakage current test"]}),
    ("before_after", "Which operations, direct and indirect, are required to precede op 60 of the contactor?",
     {"all": ["Insert contact carrier", "Insert fixed contacts", "Mount coil", "Fit magnet core", "Place base housing"],
      "none": ["Close top housing", "Attach DIN rail clip", "Function test"]}),
    # ---- times (9)
    ("times", "What standard time is allotted to op 40 of the contactor CTR4?", secs(50)),
    ("times", "How much time is allowed for loading the varistor cartridge of the surge protective device?", secs(90)),
    ("times", "What is the total work content of the junction box JBX6?", secs(840)),
    ("times", "What is the total assembly time of the contactor CTR4?", secs(300)),
    ("times", "How much work content is documented for SPD7 in total?", secs(385)),
    ("times", "How long is step 7 of the junction box routing expected to take?", secs(150)),
    ("times", "What duration is specified for the leakage current test of SPD7?", secs(120)),
    ("times", "What time is allocated to the operation 'Close cartridge' in the SPD7 work instruction?", secs(30)),
    ("times", "What standard time applies to the installation of the earth terminal in the junction box?", secs(60)),
    # ---- counts (7)
    ("counts", "Of how many operations does the assembly sequence of the contactor CTR4 consist?",
     count(9, "steps|operations")),
    ("counts", "How many distinct components are installed in the junction box JBX6?",
     count(13, "parts|part numbers|components")),
    ("counts", "How many different tools are required for the surge protective device SPD7?",
     count(5, "tools|tooling|fixtures")),
    ("counts", "How many steps are documented for the emergency stop push-button ESB3?",
     count(7, "steps|operations")),
    ("counts", "How many terminal blocks are fitted in the junction box?", {"pattern": r"\b(12|twelve)\b"}),
    ("counts", "How many different part numbers are listed for the contactor CTR4?",
     count(11, "parts|part numbers|components")),
    ("counts", "How many housing screws are driven in op 70 of the contactor?", {"pattern": r"\b(4|four)\b"}),
    # ---- products_using (8)
    ("products_using", "Which products require the torque screwdriver?",
     {"all": ["CTR4", "JBX6"], "none": ["SPD7", "ESB3"]}),
    ("products_using", "In which products is part p3111 installed?",
     {"all": ["CTR4", "SPD7"], "none": ["ESB3", "JBX6"]}),
    ("products_using", "Which products are assembled with the aid of a soldering iron?",
     {"all": ["CTR4", "SPD7"], "none": ["ESB3", "JBX6"]}),
    ("products_using", "For which products is the arbor press employed?",
     {"all": ["CTR4", "ESB3"], "none": ["SPD7", "JBX6"]}),
    ("products_using", "Which products make use of the cartridge jig?",
     {"all": ["SPD7"], "none": ["CTR4", "ESB3", "JBX6"]}),
    ("products_using", "To which products is the DIN rail clip fitted?",
     {"all": ["CTR4", "SPD7"], "none": ["ESB3", "JBX6"]}),
    ("products_using", "In the assembly of which products is the gland spanner used?",
     {"all": ["JBX6"], "none": ["CTR4", "SPD7", "ESB3"]}),
    ("products_using", "Which products are checked with the continuity tester?",
     {"all": ["ESB3"], "none": ["CTR4", "SPD7", "JBX6"]}),
    # ---- loose_step (7)
    ("loose_step", "At which point in the contactor sequence are the springs placed between the armature and the core?",
     {"all": ["Fit return springs"]}),
    ("loose_step", "Which step of the surge protective device SPD7 handles the soldering of the disconnector?",
     {"all": ["Solder disconnector lead"]}),
    ("loose_step", "Where in the junction box routing do the cable glands get fitted?",
     {"all": ["Insert cable glands"]}),
    ("loose_step", "In which operation of the emergency stop push-button is the sealing gasket installed?",
     {"all": ["Screw on front ring"]}),
    ("loose_step", "At which step is the coil put over the magnet core in the contactor?",
     {"all": ["Mount coil"]}),
    ("loose_step", "Which operation of the junction box covers the earth bonding?",
     {"all": ["Install earth terminal"]}),
    ("loose_step", "In which operation is the status window fitted on the surge protective device?",
     {"all": ["Close cartridge"]}),
    # ---- part_ref (6)
    ("part_ref", "In which product and in which operation is part p3124 used?",
     {"all": ["SPD7", "Load varistor cartridge"]}),
    ("part_ref", "In which product and step is part p3165 installed, and in what quantity?",
     {"all": ["JBX6", "Snap on terminal blocks"], "pattern": r"\b(12|twelve)\b"}),
    ("part_ref", "What component is designated p3107, and in which operation of the contactor is it fitted?",
     {"all": ["armature", "Insert contact carrier"]}),
    ("part_ref", "Which product and operation call for part p3146?",
     {"all": ["ESB3", "Screw on front ring"]}),
    ("part_ref", "Which component does part number p3101 denote, and which role is assigned to it?",
     {"all": ["base housing", "CTR4"],
     "pattern": r"\b(base|reference)( \(reference\))? part\b|\brole\b[^.\n]{0,20}\bbase\b"}),
    ("part_ref", "In which operation of the junction box is part p3170 installed?",
     {"all": ["Insert cable glands"]}),
    # ---- refuse (10)
    ("refuse", "What tightening torque is specified for the housing screws of the contactor CTR4?", {"refuse": True}),
    ("refuse", "What colour is specified for the mushroom head of the emergency stop push-button ESB3?", {"refuse": True}),
    ("refuse", "By which supplier is the varistor disc for the surge protective device SPD7 provided?", {"refuse": True}),
    ("refuse", "What is the unit cost of the cable glands used in the junction box JBX6?", {"refuse": True}),
    ("refuse", "Which operations are required for the assembly of the motor starter MST2?", {"refuse": True}),
    ("refuse", "Which operation is carried out in step 12 of the contactor CTR4?", {"refuse": True}),
    ("refuse", "Which test voltage is applied during the leakage current test of SPD7?", {"refuse": True}),
    ("refuse", "How long does the latch and release check of the emergency stop push-button take?", {"refuse": True}),
    ("refuse", "Which IP rating is the junction box JBX6 certified to after the ingress protection test?", {"refuse": True}),
    ("refuse", "Which operator qualification is required for soldering the coil leads of the contactor?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, question, expect in Q:
            fh.write(json.dumps({"category": cat, "question": question, "expect": expect}) + "\n")
    counts = Counter(c for c, _, _ in Q)
    print(len(Q), dict(counts))


if __name__ == "__main__":
    main()
