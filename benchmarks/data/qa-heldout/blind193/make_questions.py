"""Write questions.jsonl for held-out set blind193 (written blind, from docs/data_connector.txt and kb show)."""
import json
from pathlib import Path


def only(*want, avoid=()):
    """Whole-word pattern: every product in want named, none in avoid (cm1 must not match cm13)."""
    look = "".join(rf"(?=.*\b{w}\b)" for w in want) + "".join(rf"(?!.*\b{a}\b)" for a in avoid)
    return "(?s)^" + look


Q = [
    # first_last
    ("first_last", "Please state the very first operation carried out in the process for connector cm16.",
     {"all": ["Break off"]}),
    ("first_last", "With which operation does the assembly process of cm13 conclude?",
     {"all": ["Withstand voltage test"]}),
    ("first_last", "Please confirm that connector cm4 begins with laser marking.", {"yes": True}),
    ("first_last", "Please confirm that laser marking is the final operation listed for connector cm5.",
     {"yes": False}),
    ("first_last", "For the record, what is the opening step of the cm19 connector process?",
     {"pattern": r"break[- ]?off"}),
    ("first_last", "Kindly tell me which operation closes out the cm14 routing.",
     {"all": ["Withstand voltage test"]}),
    # product_tools
    ("product_tools", "Please list every tool or piece of equipment named in the cm17 assembly process.",
     {"all": ["go/no-go gauge", "test fixture", "DP series automatic inspection equipment"]}),
    ("product_tools", "Which tools does the operator need across the whole of connector cm13?",
     {"all": ["electric screwdriver", "withstand voltage fixture"]}),
    ("product_tools", "For audit purposes, please name all the tooling used when building cm10.",
     {"all": ["foolproof positioning post", "foolproof base", "claw check tooling"]}),
    ("product_tools", "What tools and fixtures are called for in the cm14 process, from start to finish?",
     {"all": ["electric screwdriver", "withstand voltage fixture", "wrench"]}),
    ("product_tools", "Please enumerate the tools that appear in the process document for connector cm9.",
     {"all": ["hand press", "flat rivet punch", "inspection plate"]}),
    # product_parts
    ("product_parts", "Please give me the complete list of part numbers that go into connector cm13.",
     {"ids": ["p12", "p56", "p2", "p84"]}),
    ("product_parts", "Which part numbers appear anywhere in the cm1 assembly process? Please list all of them.",
     {"ids": ["p44", "p76", "p23", "p54", "p55", "p2", "p30", "p53", "p46", "p65", "p17"]}),
    ("product_parts", "Leaving the inspection plate aside, which component part numbers are assembled in cm3?",
     {"ids": ["p35", "p51", "p32", "p44"]}),
    ("product_parts", "Excluding the claw check tooling, please list the part numbers that make up connector cm12.",
     {"ids": ["p26", "p50", "p42"]}),
    # before_after
    ("before_after", "In the cm15 process, which operation comes immediately after the CCD inspection?",
     {"all": ["Install plug TPA insulator"], "none": ["Install positioning claw", "Laser marking"]}),
    ("before_after", "Please identify the operation that directly precedes the fastener installation on cm13.",
     {"all": ["Snap-fit"], "none": ["Laser marking", "air blow"]}),
    ("before_after", "Before the screws are tightened on cm1, which operations must already have been completed?",
     {"all": ["Install socket part", "Install insulator", "Install wire pressing frame", "Install locking plate",
              "Install button", "Install insulation plate"], "none": ["air blow"]}),
    ("before_after", "What is the next operation once the guide pins have been installed on cm14?",
     {"all": ["High-pressure air blow"], "none": ["Withstand voltage", "Install fastener"]}),
    ("before_after", "Please list every operation that remains to be done on cm14 after the snap-fit.",
     {"all": ["Install fastener", "Install guide pin", "High-pressure air blow", "Withstand voltage test"],
      "none": ["Immerse", "Laser marking", "Install socket part"]}),
    ("before_after", "Please confirm that on cm7 the pre-snap claw check is performed before the snap-fit.",
     {"yes": True}),
    ("before_after", "Which operations of cm17 take place ahead of the CCD inspection?",
     {"all": ["Laser marking", "Thread inspection", "Terminal inspection", "Continuity withstand voltage test"],
      "none": ["air blow"]}),
    # times (the connector document states no times: all refusals)
    ("times", "How many seconds does step 3 of connector cm2 take?", {"refuse": True}),
    ("times", "Please state the total cycle time for assembling one cm1 connector.", {"refuse": True}),
    ("times", "How long should the operator allow for the snap-fit on cm6?", {"refuse": True}),
    ("times", "What is the standard time for the laser marking operation on cm12?", {"refuse": True}),
    ("times", "Please tell me the combined duration of all the steps of cm18.", {"refuse": True}),
    ("times", "How much time is budgeted for the press-fit of the contacts on cm8?", {"refuse": True}),
    ("times", "In minutes, how long does the whole cm15 process last?", {"refuse": True}),
    # counts
    ("counts", "How many steps does the cm16 assembly process comprise?", {"pattern": r"\b28\b"}),
    ("counts", "Please confirm the number of operations listed for connector cm19.", {"pattern": r"\b23\b"}),
    ("counts", "How many steps are there in total for cm3?", {"pattern": r"\b5\b"}),
    ("counts", "How many positioning springs are fitted into the insulation plate on cm12?", {"pattern": r"\b14\b"}),
    ("counts", "What quantity of threaded open socket parts is installed on cm14?", {"pattern": r"\b12\b"}),
    ("counts", "How many positioning claws are mounted on the pickup rod for cm15?", {"pattern": r"\b3\b"}),
    # products_using
    ("products_using", "Which connectors require an electric screwdriver?",
     {"pattern": only("cm1", "cm13", "cm14", avoid=("cm2", "cm16", "cm18", "cm19"))}),
    ("products_using", "Please list every product whose process uses the foolproof base p67.",
     {"pattern": only("cm7", "cm10", "cm11", avoid=("cm1", "cm12", "cm6"))}),
    ("products_using", "On which connectors is inspection plate p63 used?",
     {"pattern": only("cm8", "cm9", avoid=("cm2", "cm3", "cm5"))}),
    ("products_using", "Which products call for a withstand voltage fixture?",
     {"pattern": only("cm13", "cm14", avoid=("cm1", "cm16", "cm19"))}),
    ("products_using", "Please name all the connectors in which a hand press is used.",
     {"pattern": only("cm9", "cm16", "cm18", "cm19", avoid=("cm1", "cm8"))}),
    ("products_using", "In which connector processes are the M2x16 pan head screws p84 fitted?",
     {"pattern": only("cm13", "cm14", avoid=("cm1",))}),
    # loose_step
    ("loose_step", "At which step of cm16 is the insulation plate knocked flush with the end face using a rubber hammer?",
     {"pattern": r"\b17\b"}),
    ("loose_step", "On cm14, what is the part number of the oil the part gets dipped in?",
     {"pattern": r"\bp83\b"}),
    ("loose_step", "When the heat shrink equipment is warmed up on cm19, to what temperature should it be set?",
     {"pattern": r"\b290\b"}),
    ("loose_step", "Which step number of cm7 is the one where the product is held below the work surface and blown while rotating?",
     {"pattern": r"\b6\b"}),
    ("loose_step", "In the marking step of cm2, what character height is specified?",
     {"pattern": r"1\.8"}),
    ("loose_step", "For the cm18 step where the gap between the resistor cylinder and the small board is checked, which gauges are used?",
     {"all": ["0.5 mm feeler gauge", "1.6 mm feeler gauge"]}),
    # part_ref
    ("part_ref", "What is part p17, and in which connector is it used?",
     {"all": ["M4 composite slot screw"], "pattern": r"\bcm1\b"}),
    ("part_ref", "Please tell me what p85 is.", {"all": ["CCD inspection device"]}),
    ("part_ref", "How many of part p72 are installed, and on which product?",
     {"pattern": r"(?s)(?=.*\b2\b)(?=.*\bcm14\b)"}),
    ("part_ref", "What is p49 used for?", {"all": ["plug TPA insulator"]}),
    ("part_ref", "Please confirm what kind of component p83 is.", {"all": ["electronic oil"]}),
    # refuse (no part ID in any of these)
    ("refuse", "What tightening torque is specified for the screws on cm1?", {"refuse": True}),
    ("refuse", "What test voltage is applied during the withstand voltage test on cm13?", {"refuse": True}),
    ("refuse", "Who is the responsible process engineer for connector cm9?", {"refuse": True}),
    ("refuse", "Which supplier delivers the rectangular insulators for cm3?", {"refuse": True}),
    ("refuse", "What is the unit cost of a finished cm15 connector?", {"refuse": True}),
    ("refuse", "How many operators are assigned to the cm18 line?", {"refuse": True}),
    ("refuse", "Please state the first operation for connector cm25.", {"refuse": True}),
    ("refuse", "What laser power setting is used when marking cm6?", {"refuse": True}),
]

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    with out.open("w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q), "questions ->", out)
