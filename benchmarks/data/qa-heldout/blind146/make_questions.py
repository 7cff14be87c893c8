"""Write questions.jsonl of the blind146 held-out set (run from this folder, any Python 3).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "On the cell holder module CHM4, which operation opens the routing?", all=["Load lower holder frame"])
q("first_last", "What is the very last thing that happens to a CHM4 before it leaves the station?", all=["Insulation test"])
q("first_last", "bcv2 - which op does the busbar cover build start with?", all=["Load cover shell"])
q("first_last", "Which operation closes out the BCV2 busbar cover routing?", all=["Final inspection"])
q("first_last", "When I start a BMS board mount BMB8, what do I do first?", all=["Place mounting bracket"])
q("first_last", "For the degassing vent DVA5, what's the final operation in the work instruction?", all=["Leak test"])

# product_tools (5)
q("product_tools", "List every tool and fixture I need to stage at the line to build the CHM4 cell holder module.",
  all=["holder nest", "cell gripper", "frame press", "pad applicator", "laser welder", "torque driver", "hipot tester"])
q("product_tools", "Which tools are called out on the busbar cover BCV2 routing sheet?",
  all=["cover nest", "clip tool", "grommet pliers", "insert press", "seal roller", "torque driver", "label applicator",
       "inspection lamp"])
q("product_tools", "What equipment does the BMB8 instruction require, start to finish?",
  all=["assembly fixture", "insert press", "alignment jig", "torque driver", "connector seating tool", "BMS tester"])
q("product_tools", "Give me the complete tool list for assembling DVA5.",
  all=["vent fixture", "membrane tweezers", "ultrasonic welder", "O-ring cone", "frame press", "leak tester"])
q("product_tools", "Is a torque driver used anywhere on the degassing vent DVA5?", yes=False)

# product_parts (4)
q("product_parts", "Which part numbers make up the CHM4 bill of materials?",
  ids=["p5160", "p5161", "p5162", "p5163", "p5164", "p5165"])
q("product_parts", "Give me every part going into the busbar cover BCV2, with part numbers.",
  ids=["p5170", "p5171", "p5172", "p5173", "p5174", "p5175", "p5165"])
q("product_parts", "What components are consumed when building one BMS board mount BMB8?",
  ids=["p5180", "p5181", "p5182", "p5183", "p5184", "p5165"])
q("product_parts", "parts list for the DVA5 vent please", ids=["p5190", "p5191", "p5192", "p5193"])

# before_after (7)
q("before_after", "On CHM4, which operations feed directly into step 5, the nickel strip welding?",
  all=["Fit upper holder frame", "Apply thermal pad"], none=["Fasten holder screws", "Insulation test"])
q("before_after", "Does the thermal pad on CHM4 have to wait until the cells are in the holder?", yes=False)
q("before_after", "Before the holder screws can be driven in on the cell holder module, what all has to be completed, "
  "including the indirect prerequisites?",
  all=["Load lower holder frame", "Insert cylindrical cells", "Fit upper holder frame", "Apply thermal pad",
       "Weld nickel strips"], none=["Insulation test"])
q("before_after", "BCV2: once the threaded inserts are pressed, which operation is next in line directly after it?",
  all=["Mount cover seal"], none=["Clip busbar insulators", "Fit sense-wire grommet"])
q("before_after", "On the busbar cover, is the sense-wire grommet (op 30) a prerequisite for pressing the threaded inserts?",
  yes=False)
q("before_after", "For the DVA5 vent, must the membrane weld be finished before the vent cap gets pressed on?", yes=True)
q("before_after", "What's the operation right after the BMS board is screwed down on BMB8?",
  all=["Connect sense harness"], none=["Press standoffs", "Place mounting bracket", "Lay insulation sheet"])

# times (7)
q("times", "How long is step 5 on the CHM4 routing?", pattern=r"\b180\b|\b3(\.0)? ?min")
q("times", "Summing all operations, what is the total work content of one CHM4 cell holder module?", pattern=r"\b535\b")
q("times", "What's the allotted time for op 50 on BCV2?", pattern=r"\b60\b|\b1(\.0)? ?min")
q("times", "Total cycle time of the busbar cover, all ops added up?", pattern=r"\b260\b")
q("times", "How many seconds does the DVA5 leak test take?", pattern=r"\b120\b")
q("times", "If one operator runs every DVA5 step back to back, how long does a vent take in total?",
  pattern=r"\b390\b|\b6\.5 ?min")
q("times", "On BCV2, how much time is budgeted for sticking the high-voltage sticker on?", pattern=r"\b10\b")

# counts (6)
q("counts", "How many steps are on the CHM4 routing?", pattern=r"\b7\b|\bseven\b")
q("counts", "Number of operations in the BCV2 routing sheet?", pattern=r"\b8\b|\beight\b")
q("counts", "How many different tools does the BMB8 build use?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many distinct part numbers does the DVA5 degassing vent have?", pattern=r"\b4\b|\bfour\b")
q("counts", "How many cylindrical cells go into one CHM4 module?", pattern=r"\b12\b|\btwelve\b")
q("counts", "How many screws hold the BMS board down on the BMB8 mount?", pattern=r"\b4\b|\bfour\b")

# products_using (6)
q("products_using", "Which of our products need a torque driver?", all=["CHM4", "BCV2", "BMB8"], none=["DVA5"])
q("products_using", "Where is p5165 used - which products?", all=["CHM4", "BCV2", "BMB8"], none=["DVA5"])
q("products_using", "Which products have an insert press in their routing?", all=["BCV2", "BMB8"], none=["CHM4", "DVA5"])
q("products_using", "What builds call for the frame press?", all=["CHM4", "DVA5"], none=["BCV2", "BMB8"])
q("products_using", "Which product is tested on the hipot tester?", all=["CHM4"], none=["BCV2", "BMB8", "DVA5"])
q("products_using", "Which products use M3 screws?", all=["CHM4", "BCV2", "BMB8"], none=["DVA5"])

# loose_step (6)
q("loose_step", "On CHM4, what do we lay the thermal interface pad down with?", all=["pad applicator"])
q("loose_step", "In the BCV2 routing, which operation is the one where the foam gasket goes into the groove around the edge?",
  all=["Mount cover seal"])
q("loose_step", "What tool is used to push the grommet in for the sense wires on the busbar cover?", all=["grommet pliers"])
q("loose_step", "DVA5: what do we bond the membrane rim to the housing with?", all=["ultrasonic welder"])
q("loose_step", "On the BMS mount, which step is it where the harness gets plugged onto the board header?",
  all=["Connect sense harness"])
q("loose_step", "When the 21700s are loaded into the frame pockets on CHM4, what tool handles them?", all=["cell gripper"])

# part_ref (5)
q("part_ref", "What is p5164 for?", all=["nickel strip"])
q("part_ref", "How many pieces of p5161 are needed per module?", pattern=r"\b12\b|\btwelve\b")
q("part_ref", "what is part p5192", all=["O-ring"])
q("part_ref", "How many p5165 screws does the busbar cover take?", pattern=r"\b6\b|\bsix\b")
q("part_ref", "In which operation is p5183 installed?", all=["Mount BMS board"])

# refuse (8): the documents do not answer these
q("refuse", "What torque are the M3 holder screws on CHM4 tightened to?", refuse=True)
q("refuse", "What laser power and pulse duration are used to weld the nickel strips on the cell holder module?", refuse=True)
q("refuse", "What is the total cycle time of one BMS board mount BMB8?", refuse=True)
q("refuse", "Who supplies the 21700 cells for CHM4, and which cell chemistry are they?", refuse=True)
q("refuse", "What test voltage and leakage current limit does the CHM4 hipot test apply?", refuse=True)
q("refuse", "What leak rate is the pass/fail limit for the DVA5 pressure decay test?", refuse=True)
q("refuse", "Which firmware version is flashed on the BMS board during the BMB8 functional test?", refuse=True)
q("refuse", "How many operators staff the BCV2 busbar cover line per shift?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for row in Q:
            f.write(json.dumps(row) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
