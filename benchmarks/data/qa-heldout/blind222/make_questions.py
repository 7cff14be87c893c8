"""Write questions.jsonl of the blind222 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in
seconds as stored; minute forms accepted where an engineer would naturally get minutes).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

WWL6_TOOLS = ["profile fixture", "cleaning brush", "torque driver", "reflector clip tool", "open-end spanner",
              "lens guide", "lux meter"]
FLD9_TOOLS = ["housing nest", "torque driver", "gasket roller", "gland spanner", "ratchet wrench", "leak tester"]
BLL4_TOOLS = ["torque driver", "gland spanner", "cable puller", "module seating tool", "terminal screwdriver",
              "dome press", "strap wrench", "insulation tester"]
EXS5_TOOLS = ["assembly fixture", "torque driver", "connector pliers", "lux meter"]

Q = [
    # first_last (6)
    ("first_last", "We're setting up the WWL6 station tomorrow. What's the very first thing the operator does on that luminaire?",
     {"all": ["Clamp extrusion"]}),
    ("first_last", "On the floodlight FLD9, which operation closes out the routing?",
     {"all": ["Leak test"]}),
    ("first_last", "How does assembly of the bollard light begin?",
     {"all": ["Fix base flange"]}),
    ("first_last", "What is the last thing done to an EXS5 before it leaves the bench?",
     {"all": ["Emergency light test"]}),
    ("first_last", "Which step starts off the exit sign build?",
     {"all": ["Mount sign housing"]}),
    ("first_last", "And for BLL4, what's the final operation in the work instruction?",
     {"all": ["Insulation test"]}),
    # product_tools (5)
    ("product_tools", "I need to kit out the tool board for the wall washer WWL6. Which tools does its routing call for?",
     {"all": WWL6_TOOLS}),
    ("product_tools", "List every tool used on the LED floodlight, please.",
     {"all": FLD9_TOOLS}),
    ("product_tools", "What tooling has to be at the bench to build a BLL4 from start to finish?",
     {"all": BLL4_TOOLS}),
    ("product_tools", "Which tools are needed for the EXS5 exit sign?",
     {"all": EXS5_TOOLS}),
    ("product_tools", "On the bollard light, once the lamp module has been connected, which tools are used in the remaining steps?",
     {"all": ["dome press", "strap wrench", "insulation tester"],
      "none": ["cable puller", "module seating tool", "gland spanner"]}),
    # product_parts (4)
    ("product_parts", "Give me the complete parts list, with part numbers, for the WWL6 wall washer.",
     {"ids": ["p8180", "p8181", "p8182", "p8183", "p8184", "p8185", "p8186"]}),
    ("product_parts", "Which parts go into the FLD9 floodlight?",
     {"ids": ["p8185", "p8186", "p8187", "p8188", "p8189", "p8190", "p8191", "p8192"]}),
    ("product_parts", "Purchasing wants to know what part numbers the bollard light consumes. Can you list them?",
     {"ids": ["p8185", "p8186", "p8193", "p8194", "p8195", "p8196"]}),
    ("product_parts", "What components are used to build one exit sign EXS5?",
     {"ids": ["p8181", "p8189", "p8197", "p8198", "p8199"]}),
    # before_after (7)
    ("before_after", "Which operations feed straight into fitting the end caps on the WWL6?",
     {"all": ["Install cable gland", "Slide in lens"], "none": ["Light output test"]}),
    ("before_after", "Once the cable gland is in on the wall washer, what is the next operation it leads to?",
     {"all": ["Fit end caps"], "none": ["Clean heat-sink channel"]}),
    ("before_after", "Before op 60 on the floodlight can start, which operations must have been completed, going all the way back to the beginning?",
     {"all": ["Load housing", "Mount LED module", "Insert gasket", "Install driver", "Fit cable gland"],
      "none": ["Attach mounting bracket", "Leak test"]}),
    ("before_after", "Does the gasket on the FLD9 have to be in before the driver gets installed?",
     {"yes": False}),
    ("before_after", "On the bollard, which step has to wait for both the supply cable being pulled and the lamp module being seated?",
     {"all": ["Connect lamp module"]}),
    ("before_after", "Which operations of BLL4 depend directly on the base flange being fixed?",
     {"all": ["Install cable gland", "Seat lamp module"], "none": ["Pull supply cable"]}),
    ("before_after", "In the EXS5 instruction, what immediately follows fitting the LED board?",
     {"all": ["Install emergency driver"], "none": ["Insert pictogram panel"]}),
    # times (7)
    ("times", "How long does mounting the LED boards take on the WWL6?",
     {"pattern": r"\b120\b|\b2(\.0)?\s*min"}),
    ("times", "What's the total assembly time for one wall washer luminaire, all steps added up?",
     {"pattern": r"\b600\b|\b10(\.0)?\s*min"}),
    ("times", "Step 6 on the WWL6: how much time is allowed for it?",
     {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "How many seconds does op 50 of the floodlight take?",
     {"pattern": r"\b65\b"}),
    ("times", "If one operator builds a whole FLD9 alone, how much work content is that in total?",
     {"pattern": r"\b490\b|\b8\s*min\w*\s*(and\s*)?10\s*s"}),
    ("times", "What time is booked for locking the dome ring on the bollard light?",
     {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "Add up the step times of BLL4 for me. What's the total?",
     {"pattern": r"\b470\b"}),
    # counts (6)
    ("counts", "How many steps are there in the WWL6 routing?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many operations does it take to build the exit sign?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does the bollard light need?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Count the distinct part numbers on the FLD9 for me.",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many M4 screws go into one floodlight?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "The EXS5 instruction names some tools more than once. How many different tools are there really?",
     {"pattern": r"\b4\b|\bfour\b"}),
    # products_using (6)
    ("products_using", "Which products use the torque driver?",
     {"all": ["WWL6", "FLD9", "BLL4", "EXS5"]}),
    ("products_using", "Which of our luminaires need the lux meter at some point?",
     {"all": ["WWL6", "EXS5"], "none": ["FLD9", "BLL4"]}),
    ("products_using", "The gland spanner is being recalibrated next week. Which products will that hold up?",
     {"all": ["FLD9", "BLL4"], "none": ["WWL6", "EXS5"]}),
    ("products_using", "Which products take the M4 screws p8185?",
     {"all": ["WWL6", "FLD9", "BLL4"], "none": ["EXS5"]}),
    ("products_using", "Which products is the LED driver p8189 built into?",
     {"all": ["FLD9", "EXS5"], "none": ["WWL6", "BLL4"]}),
    ("products_using", "If the cable glands run out, which products can't be finished?",
     {"all": ["WWL6", "FLD9", "BLL4"], "none": ["EXS5"]}),
    # loose_step (6)
    ("loose_step", "On the WWL6, which step is the one where the supply cable gets fed in at the end face?",
     {"all": ["Install cable gland"]}),
    ("loose_step", "In the floodlight routing, what's the op where the seal gets rolled into the front groove, and what tool does it use?",
     {"all": ["Insert gasket", "gasket roller"]}),
    ("loose_step", "Which step on the bollard is the one where the wires get clamped in the terminal block?",
     {"all": ["Connect lamp module"]}),
    ("loose_step", "What tool do they use on the bollard when the dome gets pushed on over the head?",
     {"all": ["dome press"]}),
    ("loose_step", "On the exit sign, which step has the operator slide the running-man sign into the frame, and which part does that step use?",
     {"all": ["Insert pictogram panel", "p8199"]}),
    ("loose_step", "For the wall washer, where in the sequence does the diffusing lens get pushed into the grooves? Which step number is that?",
     {"all": ["Slide in lens"], "pattern": r"\b6\b|\bsixth\b"}),
    # part_ref (5)
    ("part_ref", "What is p8184 used for?",
     {"all": ["end cap", "WWL6"]}),
    ("part_ref", "How many of p8181 go into one wall washer?",
     {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "What is part p8198, and in which step is it fitted?",
     {"all": ["battery pack", "Connect battery pack"]}),
    ("part_ref", "Which part is p8191 and which product is it for?",
     {"all": ["glass", "FLD9"]}),
    ("part_ref", "Which step of the bollard light uses p8195?",
     {"all": ["Seat lamp module"]}),
    # refuse (8)
    ("refuse", "How long does the emergency light test on the EXS5 take?",
     {"refuse": True}),
    ("refuse", "What torque should the frame ring screws on the floodlight be tightened to?",
     {"refuse": True}),
    ("refuse", "What test voltage is applied in the bollard's insulation test, and what's the pass limit?",
     {"refuse": True}),
    ("refuse", "Who supplies the frosted lens for the wall washer?",
     {"refuse": True}),
    ("refuse", "How many hours does the exit sign run on its battery once the mains fails?",
     {"refuse": True}),
    ("refuse", "How many steps does the downlight spring clip take to assemble?",
     {"refuse": True}),
    ("refuse", "What colour temperature are the LED boards in the WWL6?",
     {"refuse": True}),
    ("refuse", "How much thermal paste goes on the FLD9 heat sink before the module is screwed down?",
     {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")


if __name__ == "__main__":
    main()
