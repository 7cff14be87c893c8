"""Write questions.jsonl of the blind325 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids):
    """Whole-word pattern: every product ID in ids appears in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


SGR4_TOOLS = ["roller fixture", "arbor press", "circlip pliers", "torque wrench", "dial indicator"]
CRC6_TOOLS = ["carriage jig", "arbor press", "staking punch", "torque wrench", "rubber mallet", "test rail"]
GRM9_TOOLS = ["alignment rail", "scribing gauge", "pillar drill", "deburring tool", "rubber mallet",
              "torque wrench", "straight edge"]
TGR2_TOOLS = ["bench vice", "arbor press", "hand reamer", "staking punch", "torque wrench", "feeler gauge"]

Q = [
    # first_last
    ("first_last", "Name the first operation when building an SGR4.", {"all": ["Clamp wheel"]}),
    ("first_last", "What's the last thing done on the cantilever roller carriage?", {"all": ["Roll test"]}),
    ("first_last", "With which operation does the GRM9 kit assembly start?", {"all": ["Place rack section"]}),
    ("first_last", "State the final step for the top guide roller bracket TGR2.", {"all": ["Check roller gap"]}),
    ("first_last", "Which operation closes out the gear rack mounting kit?", {"all": ["Check straightness"]}),
    ("first_last", "what does the operator do first on crc6", {"all": ["Fix housing"]}),
    # product_tools
    ("product_tools", "Name every tool needed to assemble SGR4.",
     {"all": SGR4_TOOLS, "none": ["staking punch", "bench vice"]}),
    ("product_tools", "Which tools does the GRM9 rack kit call for?",
     {"all": GRM9_TOOLS, "none": ["arbor press", "feeler gauge"]}),
    ("product_tools", "List the tooling used on the top guide roller bracket.",
     {"all": TGR2_TOOLS, "none": ["circlip pliers", "carriage jig"]}),
    ("product_tools", "What equipment do I need at the bench to put a CRC6 together?",
     {"all": CRC6_TOOLS, "none": ["bench vice", "dial indicator"]}),
    ("product_tools", "Is a pillar drill needed for the gear rack mounting kit?", {"yes": True}),
    # product_parts
    ("product_parts", "List all the parts, with their numbers, that go into SGR4.",
     {"ids": ["p10760", "p10761", "p10762", "p10763", "p10764", "p10765", "p10766"]}),
    ("product_parts", "Which part numbers are on the CRC6 carriage bill of materials?",
     {"ids": ["p10761", "p10765", "p10767", "p10768", "p10769", "p10770", "p10771", "p10772"]}),
    ("product_parts", "Give me the parts list for the gear rack mounting kit.",
     {"ids": ["p10773", "p10774", "p10775", "p10776", "p10777"]}),
    ("product_parts", "What parts does a TGR2 guide roller bracket use up?",
     {"ids": ["p10761", "p10769", "p10776", "p10777", "p10778", "p10779"]}),
    # before_after
    ("before_after", "What has to be finished directly before the axle bolt goes in on the SGR4 roller?",
     {"all": ["Fit circlip", "grease nipple"], "none": ["Tighten lock nut", "Spin test"]}),
    ("before_after", "On SGR4, which step comes right after Press bearings?",
     {"all": ["Fit circlip"], "none": ["Tighten lock nut", "Spin test"]}),
    ("before_after", "List every operation that has to be complete, directly or indirectly, before the end covers "
     "can be fitted on CRC6.",
     {"all": ["Fix housing", "Press roller bearings", "Mount rollers", "Stake axles", "Fit pivot pin",
              "Mount base plate"], "none": ["Roll test"]}),
    ("before_after", "Does fitting the pivot pin on the CRC6 carriage depend on the rollers being mounted first?",
     {"yes": False}),
    ("before_after", "What does TGR2 need done immediately before Mount guide rollers?",
     {"all": ["Press roller bearings", "Ream axle holes"], "none": ["Stake axle ends", "Check roller gap"]}),
    ("before_after", "Once the axle ends are staked on TGR2, what's the next operation?",
     {"all": ["Fit fixing bolts"], "none": ["Check roller gap"]}),
    ("before_after", "In the GRM9 instruction, which step follows deburring the holes?",
     {"all": ["Fit spacer sleeves"], "none": ["Bolt on brackets", "Check straightness"]}),
    # times
    ("times", "How long does Press bearings take on SGR4?", {"pattern": r"\b90\b|\b1[.,]5\s*min"}),
    ("times", "What is the total assembly time of one SGR4 gate roller?", {"pattern": r"\b385\b"}),
    ("times", "How many minutes does step 2 of CRC6 take?", {"pattern": r"\b180\b|\b3\s*min"}),
    ("times", "Total time to build one CRC6 carriage?", {"pattern": r"\b810\b|\b13[.,]5\s*min"}),
    ("times", "How long is the reaming of the axle holes on the top guide roller bracket?", {"pattern": r"\b40\b"}),
    ("times", "Add up all the TGR2 step times - what do you get?", {"pattern": r"\b215\b"}),
    ("times", "State the time allowed for step 6 on the SGR4 roller.", {"pattern": r"\b60\b|\b1\s*min"}),
    # counts
    ("counts", "How many steps does the CRC6 routing have?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many operations make up the GRM9 assembly?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools are used on TGR2?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Count the distinct part numbers in the SGR4 routing.", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Tell me how many distinct tools the gear rack mounting kit needs.", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many separate part numbers show up on the cantilever roller carriage?",
     {"pattern": r"\b8\b|\beight\b"}),
    # products_using
    ("products_using", "Which products use a torque wrench?",
     {"pattern": prods("SGR4", "CRC6", "GRM9", "TGR2")}),
    ("products_using", "Name the products that need the arbor press.",
     {"pattern": prods("SGR4", "CRC6", "TGR2"), "none": ["GRM9"]}),
    ("products_using", "On which products is the rubber mallet used?",
     {"pattern": prods("CRC6", "GRM9"), "none": ["SGR4", "TGR2"]}),
    ("products_using", "Where is the staking punch needed - which products?",
     {"pattern": prods("CRC6", "TGR2"), "none": ["SGR4", "GRM9"]}),
    ("products_using", "Which products take part p10761?",
     {"pattern": prods("SGR4", "CRC6", "TGR2"), "none": ["GRM9"]}),
    ("products_using", "Name every product that p10765 goes into.",
     {"pattern": prods("SGR4", "CRC6"), "none": ["GRM9", "TGR2"]}),
    # loose_step
    ("loose_step", "On SGR4, which step is the one where the little grease fitting gets screwed into the hub?",
     {"all": ["Screw in grease nipple"]}),
    ("loose_step", "What tool is used on CRC6 when the carriage gets pushed along a rail to see the wheels turn?",
     {"all": ["test rail"]}),
    ("loose_step", "For GRM9, which tool do you use when the burrs are taken off the holes?",
     {"all": ["deburring tool"]}),
    ("loose_step", "On the TGR2 bracket, how long is allowed for measuring the space between the two rollers?",
     {"pattern": r"\b20\b"}),
    ("loose_step", "In CRC6, what part goes in when the pin is pressed through the middle of the housing?",
     {"all": ["pivot pin"]}),
    ("loose_step", "Which SGR4 step snaps the retaining ring into the hub, and with what tool?",
     {"all": ["Fit circlip", "circlip pliers"]}),
    # part_ref
    ("part_ref", "What is p10770 used for?", {"all": ["pivot pin"]}),
    ("part_ref", "How many of p10761 go into one CRC6?", {"pattern": r"\b8\b|\beight\b"}),
    ("part_ref", "What is part p10775 and how many of them are needed?",
     {"all": ["spacer sleeve"], "pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "Which step of TGR2 installs p10779?", {"all": ["Press roller bearings"]}),
    ("part_ref", "Tell me what p10763 is.", {"all": ["axle bolt"]}),
    # refuse
    ("refuse", "What torque are the flange nuts on the GRM9 kit tightened to?", {"refuse": True}),
    ("refuse", "How long does drilling the mounting holes on GRM9 take?", {"refuse": True}),
    ("refuse", "Who supplies the V-groove wheel for SGR4?", {"refuse": True}),
    ("refuse", "What is the unit price of a CRC6 carriage?", {"refuse": True}),
    ("refuse", "What load rating in kilograms does the TGR2 guide roller bracket have?", {"refuse": True}),
    ("refuse", "Which type of grease goes into the SGR4 grease nipple?", {"refuse": True}),
    ("refuse", "What colour are the nylon rollers on the cantilever roller carriage?", {"refuse": True}),
    ("refuse", "What is the daily production target for TGR2 brackets?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
