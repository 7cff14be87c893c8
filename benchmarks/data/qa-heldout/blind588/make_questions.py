"""Write questions.jsonl of the blind588 held-out set (run from this folder).

Expectations follow the committed documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Products: CXS4 (Markdown), STS6 (docx, no times), BIS7 (prose,
document order), BDL3 (PDF, minutes).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

CXS4_TOOLS = ["stack fixture", "disc loading mandrel", "torque wrench", "torque driver", "bearing press",
              "shredder test rig"]
STS6_TOOLS = ["stack fixture", "disc loading mandrel", "comb setting gauge", "bearing press",
              "gear mounting sleeve", "shredder test rig"]
BIS7_TOOLS = ["housing nest", "microswitch press", "soldering iron", "lever fixture", "spring hook",
              "torque driver", "continuity tester"]
BDL3_TOOLS = ["body fixture", "snap-in fixture", "soldering iron", "bolt insertion tool", "spring hook",
              "torque driver", "feeler gauge", "door test rig"]

CXS4_PARTS = ["p15145", "p15146", "p15142", "p15147", "p15148", "p15149", "p15140", "p15141", "p15150"]
STS6_PARTS = ["p15151", "p15152", "p15142", "p15153", "p15141", "p15150"]
BIS7_PARTS = ["p15154", "p15143", "p15155", "p15156", "p15144", "p15157", "p15140"]
BDL3_PARTS = ["p15158", "p15143", "p15159", "p15144", "p15140"]

Q = [
    # first_last
    ("first_last", "Which operation opens the assembly of the cross-cut cutter stack CXS4?",
     {"all": ["Clamp cutter shaft"]}),
    ("first_last", "Is it correct that CXS4 is finished with the run-in test?", {"yes": True}),
    ("first_last", "Please state the operation with which work on the bin interlock switch BIS7 begins.",
     {"all": ["Load switch housing"]}),
    ("first_last", "What is the concluding operation of the BIS7 routing?", {"all": ["Switch function test"]}),
    ("first_last", "Is it correct that the STS6 instruction starts by stacking the cutter discs?", {"yes": False}),
    ("first_last", "For the record: what is the last step carried out on the bin door interlock BDL3?",
     {"all": ["Door function test"]}),
    # product_tools
    ("product_tools", "List every tool required to assemble CXS4.",
     {"all": CXS4_TOOLS, "none": ["gear mounting sleeve", "comb setting gauge"]}),
    ("product_tools", "Which tools does the work instruction for the strip-cut cutter stack STS6 call for?",
     {"all": STS6_TOOLS, "none": ["torque wrench", "torque driver"]}),
    ("product_tools", "Provide the complete list of tooling and equipment used on BIS7.",
     {"all": BIS7_TOOLS, "none": ["feeler gauge", "door test rig"]}),
    ("product_tools", "I need every piece of equipment named across all steps of BDL3.",
     {"all": BDL3_TOOLS, "none": ["continuity tester", "lever fixture"]}),
    ("product_tools", "Is it correct that a torque driver is used anywhere in the STS6 process?", {"yes": False}),
    # product_parts
    ("product_parts", "Which part numbers go into the cross-cut cutter stack?", {"ids": CXS4_PARTS}),
    ("product_parts", "Give all parts, with their numbers, that are consumed in building STS6.", {"ids": STS6_PARTS}),
    ("product_parts", "Enumerate the components of the bin interlock switch by part number.", {"ids": BIS7_PARTS}),
    ("product_parts", "What parts does the BDL3 bin door interlock require?", {"ids": BDL3_PARTS}),
    # before_after
    ("before_after", "Which operations must be complete before the shaft bearings may be pressed in on CXS4?",
     {"all": ["Tighten shaft nut", "Fit stripper comb"], "none": ["Press drive gear", "Run-in test"]}),
    ("before_after", "On CXS4, does the shaft nut have to be tightened before the run-in test takes place?",
     {"yes": True}),
    ("before_after", "Which steps feed directly into the run-in test of STS6?",
     {"all": ["Insert comb strips", "Mount drive gear"]}),
    ("before_after", "Is it correct that on STS6 the drive gear may only be mounted once the shaft bearings have been pressed?",
     {"yes": True}),
    ("before_after", "In the BIS7 sequence, what is done right after the lead wires have been soldered?",
     {"all": ["Fit actuator lever"], "none": ["Hook return spring", "Switch function test"]}),
    ("before_after", "List everything that has to be finished on BDL3 before the switch point can be set.",
     {"all": ["Mount interlock body", "Snap in microswitch", "Solder switch leads", "Insert latch bolt",
              "Fit return spring", "Close body"], "none": ["Door function test"]}),
    ("before_after", "Does the BDL3 instruction require the return spring to be fitted before the microswitch is snapped in?",
     {"yes": False}),
    # times
    ("times", "How long is step 2 of CXS4 allowed to take?", {"pattern": r"\b180\b|\b3(\.0)? ?min"}),
    ("times", "What is the total assembly time of the cross-cut cutter stack CXS4?",
     {"pattern": r"\b580\b|\b9 ?min(ute)?s?,? (and )?40"}),
    ("times", "What time is given for pressing the drive gear onto the CXS4 shaft?", {"pattern": r"\b35\b"}),
    ("times", "Please confirm the duration of soldering the lead wires on BIS7.",
     {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "What is the summed process time of all BIS7 operations?",
     {"pattern": r"\b225\b|\b3 ?min(ute)?s?,? (and )?45"}),
    ("times", "Is it correct that the door function test on BDL3 is planned at two minutes?", {"yes": True}),
    ("times", "State the overall work content of BDL3 in seconds.", {"pattern": r"\b510\b"}),
    # counts
    ("counts", "How many operations does the CXS4 routing contain?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "What is the number of steps in the STS6 assembly instruction?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct tools are used on CXS4?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Is it correct that the BDL3 work instruction comprises eight steps?", {"yes": True}),
    ("counts", "How many spacer rings are fitted on the strip-cut stack?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "How many different parts are listed for BIS7?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Which products make use of the torque driver?",
     {"all": ["CXS4", "BIS7", "BDL3"], "none": ["STS6"]}),
    ("products_using", "On which products is the bearing press used?",
     {"all": ["CXS4", "STS6"], "none": ["BIS7", "BDL3"]}),
    ("products_using", "In which assemblies does part p15143 appear?",
     {"all": ["BIS7", "BDL3"], "none": ["CXS4", "STS6"]}),
    ("products_using", "Which products call for a soldering iron?",
     {"all": ["BIS7", "BDL3"], "none": ["CXS4", "STS6"]}),
    ("products_using", "To which products is the drive gear fitted?",
     {"all": ["CXS4", "STS6"], "none": ["BIS7", "BDL3"]}),
    ("products_using", "Name every product that uses the M4 screws.",
     {"all": ["CXS4", "BIS7", "BDL3"], "none": ["STS6"]}),
    # loose_step
    ("loose_step", "On CXS4, the job where the discs are slid onto the shaft with spacers between them: which tool is used for it?",
     {"all": ["disc loading mandrel"]}),
    ("loose_step", "For the BIS7 switch, how long is allowed for the bit where the spring gets hooked between the lever and the post?",
     {"pattern": r"\b20\b"}),
    ("loose_step", "On BDL3, what tool is needed where the latch bolt goes into the body?",
     {"all": ["bolt insertion tool"]}),
    ("loose_step", "On STS6, the operation where the comb strips are pushed in between the discs: what must come immediately before it?",
     {"all": ["Stack cutter discs"]}),
    ("loose_step", "How much time does the stripper comb job on CXS4 take?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("loose_step", "On BDL3, when the switch has its trip gap adjusted, which instrument is used?",
     {"all": ["feeler gauge"]}),
    # part_ref
    ("part_ref", "What is part p15149 and in which product is it used?", {"all": ["stripper comb", "CXS4"]}),
    ("part_ref", "How many pieces of p15146 go into one CXS4?", {"pattern": r"\b14\b|\bfourteen\b"}),
    ("part_ref", "What is p15159?", {"all": ["latch bolt"]}),
    ("part_ref", "How many units of p15140 does the BIS7 switch take?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which operation on STS6 consumes part p15153?", {"all": ["Insert comb strips"]}),
    # refuse
    ("refuse", "What is the duration of the run-in test on STS6?", {"refuse": True}),
    ("refuse", "What torque value is specified for the torque driver when the BDL3 body is closed?", {"refuse": True}),
    ("refuse", "How many minutes does the strip-cut cutter stack take to assemble in total?", {"refuse": True}),
    ("refuse", "Who supplies the microswitch used in the bin interlock switch?", {"refuse": True}),
    ("refuse", "What is the unit cost of the cross-cut discs?", {"refuse": True}),
    ("refuse", "What particle size must the CXS4 run-in test achieve?", {"refuse": True}),
    ("refuse", "Which solder alloy is specified for the BIS7 lead wires?", {"refuse": True}),
    ("refuse", "What is the first operation for the paper tray assembly PTA2?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for category, question, expect in Q:
            fh.write(json.dumps({"category": category, "question": question, "expect": expect}) + "\n")


if __name__ == "__main__":
    main()
