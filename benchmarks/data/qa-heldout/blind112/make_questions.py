"""Write questions.jsonl of the blind112 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Products: HQC2, CLH9, ITH6, BTD3.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def has(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "".join(rf"(?=[\s\S]*\b{i}\b)" for i in ids)


HQC2_TOOLS = ["body fixture", "tube press", "micro tweezers", "O-ring cone", "torque driver", "leak tester"]
CLH9_TOOLS = ["head fixture", "paste dispenser", "ESD tweezers", "torque driver", "lens suction cup",
              "soldering iron", "radiometer"]
ITH6_TOOLS = ["tray fixture", "handle press", "clip pliers", "torque driver", "laser marker", "pull tester"]
BTD3_TOOLS = ["body fixture", "piston guide", "O-ring cone", "valve key", "torque driver", "snap fixture",
              "analytical balance"]

Q = [
    # first_last (6)
    ("first_last", "For the audit file: which operation opens the HQC2 routing?", {"all": ["Clamp coupling body"]}),
    ("first_last", "Please confirm the final operation on the curing light head CLH9.", {"all": ["Irradiance test"]}),
    ("first_last", "What is the very first thing done on ITH6, op 10?", {"all": ["Load tray frame"]}),
    ("first_last", "Which operation closes out the impression tray handle routing?", {"all": ["Pull test"]}),
    ("first_last", "On the bottle-top dispenser BTD3, what does the operator start with?",
     {"all": ["Clamp valve block"]}),
    ("first_last", "Is it correct that BTD3 ends with a volume check? Name the last operation please.",
     {"all": ["Check dispensed volume"]}),
    # product_tools (5)
    ("product_tools", "List every tool the HQC2 coupling routing calls for.", {"all": HQC2_TOOLS}),
    ("product_tools", "I need the complete tooling list for the handpiece coupling, all steps included.",
     {"all": HQC2_TOOLS}),
    ("product_tools", "Which tools have to be at the station to build one CLH9 curing light head?",
     {"all": CLH9_TOOLS}),
    ("product_tools", "Please confirm the full set of tools used across the ITH6 routing sheet.",
     {"all": ITH6_TOOLS}),
    ("product_tools", "What tools does the BTD3 assembly instruction require, from start to finish?",
     {"all": BTD3_TOOLS}),
    # product_parts (4)
    ("product_parts", "Give me the part numbers that go into one HQC2, base part included.",
     {"ids": ["p9910", "p9911", "p9912", "p9913", "p9914", "p9915", "p9916"]}),
    ("product_parts", "Which part numbers make up the curing light head CLH9?",
     {"ids": ["p9920", "p9921", "p9922", "p9923", "p9924", "p9925", "p9916"]}),
    ("product_parts", "For the bill of materials check: all parts consumed by the impression tray handle ITH6?",
     {"ids": ["p9930", "p9931", "p9932", "p9933", "p9916"]}),
    ("product_parts", "Please list each part number used in assembling BTD3.",
     {"ids": ["p9940", "p9941", "p9942", "p9943", "p9944", "p9945", "p9913"]}),
    # before_after (7)
    ("before_after", "Everything that must be finished, directly or indirectly, before the swivel sleeve goes on HQC2?",
     {"all": ["Clamp coupling body", "Insert drive air tube", "Insert water tubes", "Fit O-rings",
              "Press light guide rod"], "none": ["Leak test"]}),
    ("before_after", "Is it correct that on CLH9 the flex cable has to be routed before the lens holder can be fitted?",
     {"yes": False}),
    ("before_after", "What are the immediate prerequisites for soldering the flex cable on the CLH9?",
     {"all": ["Place LED board", "Route flex cable"],
      "none": ["Irradiance test", "Insert collimating lens", "Fit lens holder"]}),
    ("before_after", "Once the LED board has been placed on CLH9, which operations are allowed to follow it directly?",
     {"all": ["Fit lens holder", "Solder flex cable"], "none": ["Insert collimating lens", "Irradiance test"]}),
    ("before_after", "Please confirm: on BTD3 the discharge valve may be mounted before the piston seals are fitted.",
     {"yes": True}),
    ("before_after", "Which steps on the bottle-top dispenser have to be done before the volume scale is attached?",
     {"all": ["Fit piston seals", "Mount discharge valve"], "none": ["Fit discharge tube", "Check dispensed volume"]}),
    ("before_after", "On the ITH6 sheet, what operation comes right after op 30?",
     {"all": ["Fit grip sleeve"], "none": ["Drive retaining screws"]}),
    # times (7)
    ("times", "How long is step 6 of HQC2 allowed to take?", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "Please confirm the total work content of the HQC2 coupling, all steps summed.",
     {"pattern": r"\b405\b|6\.75 ?min"}),
    ("times", "How much time is booked for the HQC2 pressure test at the end?", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "What is the standard time for soldering the flex cable on CLH9?", {"pattern": r"\b60\b|\b1 ?min"}),
    ("times", "Sum of all step times for the curing light head, please.", {"pattern": r"\b305\b"}),
    ("times", "Time allowance for op 40 on the impression tray handle?", {"pattern": r"\b45\b"}),
    ("times", "Please state the overall time of the ITH6 routing in seconds.", {"pattern": r"\b210\b"}),
    # counts (6)
    ("counts", "How many operations does the CLH9 work instruction contain?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Number of steps in the BTD3 bottle-top dispenser assembly?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct tools does HQC2 need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Count the different part numbers on the CLH9 for me.", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools are named on the ITH6 routing sheet?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many O-rings are fitted in one handpiece coupling HQC2?", {"pattern": r"\b3\b|\bthree\b"}),
    # products_using (6)
    ("products_using", "Which products in the documents use the torque driver?",
     {"pattern": has("HQC2", "CLH9", "ITH6", "BTD3")}),
    ("products_using", "Is the body fixture shared between products? Which ones use it?",
     {"pattern": has("HQC2", "BTD3"), "none": ["CLH9", "ITH6"]}),
    ("products_using", "Which assemblies call for the O-ring cone?",
     {"pattern": has("HQC2", "BTD3"), "none": ["CLH9", "ITH6"]}),
    ("products_using", "Where is part p9916 used? Name the products.",
     {"pattern": has("HQC2", "CLH9", "ITH6"), "none": ["BTD3"]}),
    ("products_using", "Please confirm which products consume part number p9913.",
     {"pattern": has("HQC2", "BTD3"), "none": ["CLH9", "ITH6"]}),
    ("products_using", "Which product needs ESD tweezers?",
     {"pattern": has("CLH9"), "none": ["HQC2", "ITH6", "BTD3"]}),
    # loose_step (6)
    ("loose_step", "On HQC2, the step where the glass rod is pushed into the top bore: which step number is that and what tool?",
     {"all": ["tube press"], "pattern": r"\b5\b"}),
    ("loose_step", "In the curing light head, the bit where the paste goes onto the LED seat: which step is it?",
     {"all": ["Apply thermal paste"], "pattern": r"\b2\b"}),
    ("loose_step", "Which tool is used on ITH6 when the tray size gets marked on the handle?",
     {"all": ["laser marker"]}),
    ("loose_step", "For BTD3, when the water strokes are weighed, what equipment is used?",
     {"all": ["analytical balance"]}),
    ("loose_step", "How long does the 4 bar pressurising check on the coupling HQC2 take?",
     {"pattern": r"\b120\b|\b2 ?min"}),
    ("loose_step", "On CLH9, the job of threading the cable through the neck: which tool does the operator use?",
     {"all": ["ESD tweezers"]}),
    # part_ref (5)
    ("part_ref", "What is p9914 and what is it for?", {"all": ["light guide rod"]}),
    ("part_ref", "How many pieces of p9912 go into one HQC2?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "In which operation is p9924 installed?", {"all": ["Insert collimating lens"]}),
    ("part_ref", "Please confirm the quantity of p9942 per bottle-top dispenser.", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "What is part p9932, and with which tool is it fitted?", {"all": ["locking clip", "clip pliers"]}),
    # refuse (8)
    ("refuse", "What is the total assembly time of the bottle-top dispenser BTD3?", {"refuse": True}),
    ("refuse", "How long should fitting the piston seals on BTD3 take?", {"refuse": True}),
    ("refuse", "To what torque are the swivel sleeve screws on HQC2 tightened?", {"refuse": True}),
    ("refuse", "What tip temperature is specified for the soldering iron on CLH9?", {"refuse": True}),
    ("refuse", "Which supplier delivers the silicone grip sleeve for ITH6?", {"refuse": True}),
    ("refuse", "What is the acceptable leak rate in the HQC2 leak test?", {"refuse": True}),
    ("refuse", "What minimum irradiance in mW/cm2 must the CLH9 reach to pass?", {"refuse": True}),
    ("refuse", "Who approved revision B of the handpiece coupling routing?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
