"""Write questions.jsonl of the blind635 held-out set (run from this folder).

Every expectation follows docs/ as `kb show <ID> --json` prints it (times in seconds as stored).
Products: WMV3 (Markdown), SPH6 (Word, no times), PGB2 (Excel, op codes 10-70), BGB9 (prose, document order).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

# whole-word product patterns: the ID or the kind
P = {
    "WMV3": r"\b(WMV3|water mist extinguisher valve head)\b",
    "SPH6": r"\b(SPH6|stored-pressure extinguisher valve head)\b",
    "PGB2": r"\b(PGB2|pressure gauge bezel)\b",
    "BGB9": r"\b(BGB9|bayonet gauge bezel)\b",
}
NOT = {
    "WMV3": ["WMV3", "water mist"],
    "SPH6": ["SPH6", "stored-pressure"],
    "PGB2": ["PGB2", "pressure gauge bezel"],
    "BGB9": ["BGB9", "bayonet"],
}


def products(yes, no):
    pattern = "(?s)" + "".join(f"(?=.*{P[p]})" for p in yes)
    return {"pattern": pattern, "none": [w for p in no for w in NOT[p]]}


WMV3_TOOLS = ["valve fixture", "O-ring cone", "stem guide", "arbor press", "torque wrench", "seal pliers",
              "leak test bench"]
SPH6_TOOLS = ["valve fixture", "O-ring cone", "stem guide", "riveting press", "torque wrench", "seal pliers",
              "leak test bench"]
PGB2_TOOLS = ["crimp nest", "gasket roller", "suction lifter", "arbor press", "crimping press", "ionising air gun",
              "inspection lamp"]
BGB9_TOOLS = ["bezel nest", "gasket roller", "suction lifter", "arbor press", "crimping press", "spray test booth"]

WMV3_PARTS = [f"p{n}" for n in range(15940, 15950)]
SPH6_PARTS = ["p15950", "p15951", "p15942", "p15943", "p15952", "p15953", "p15947", "p15945", "p15954", "p15948",
              "p15949"]
PGB2_PARTS = ["p15955", "p15956", "p15957", "p15958"]
BGB9_PARTS = ["p15959", "p15956", "p15957", "p15958"]

Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "What's the very first operation when building a WMV3 valve head?", all=["Clamp valve body"])
q("first_last", "Which operation closes out the WMV3 routing?", all=["Leak test"])
q("first_last", "On the stored-pressure valve head SPH6, what do we start with?", all=["Clamp head body"])
q("first_last", "Last step on the PGB2 bezel?", all=["Visual inspection"])
q("first_last", "What does the operator do first on BGB9?", all=["Load bayonet bezel"])
q("first_last", "How does the BGB9 bayonet bezel assembly finish - what's the final operation?", all=["Splash test"])

# product_tools (5)
q("product_tools", "Give me every tool the WMV3 valve head assembly needs.", all=WMV3_TOOLS)
q("product_tools", "Which tools have to be at the station to build SPH6?", all=SPH6_TOOLS,
  none=["arbor press", "crimping press"])
q("product_tools", "List all the equipment used across the PGB2 routing.", all=PGB2_TOOLS, none=["torque wrench"])
q("product_tools", "What tooling does the bayonet gauge bezel BGB9 call for?", all=BGB9_TOOLS,
  none=["ionising air gun", "inspection lamp", "crimp nest"])
q("product_tools", "Which tool does WMV3 use that SPH6 doesn't need at all?", all=["arbor press"],
  none=["riveting press", "valve fixture", "torque wrench", "seal pliers"])

# product_parts (4)
q("product_parts", "What's the complete part list for WMV3, with part numbers?", ids=WMV3_PARTS)
q("product_parts", "Which part numbers go into the SPH6 valve head?", ids=SPH6_PARTS)
q("product_parts", "Bill of materials for PGB2 please - all parts.", ids=PGB2_PARTS)
q("product_parts", "Which parts does BGB9 consume?", ids=BGB9_PARTS)

# before_after (7)
q("before_after", "On WMV3, everything that has to be finished before step 6 can start?",
  all=["Clamp valve body", "Fit stem O-ring", "Insert valve stem", "Press siphon tube"],
  none=["Screw pressure gauge", "Insert safety pin", "Leak test"])
q("before_after", "Which steps feed directly into the WMV3 leak test?",
  all=["Screw pressure gauge", "Insert safety pin"], none=["Mount operating lever", "Press siphon tube"])
q("before_after", "Once the siphon tube is pressed on WMV3, which operations still depend on it, all the way down?",
  all=["Mount operating lever", "Insert safety pin", "Leak test"],
  none=["Fit stem O-ring", "Insert valve stem", "Screw pressure gauge"])
q("before_after", "SPH6: what must be complete before the safety pin goes in? I need the whole chain.",
  all=["Clamp head body", "Assemble valve pin", "Insert valve pin", "Rivet carry handle"],
  none=["Screw pressure gauge", "Fit discharge hose", "Leak test"])
q("before_after", "Which SPH6 operations can start as soon as the head body is clamped?",
  all=["Assemble valve pin", "Screw pressure gauge", "Fit discharge hose"],
  none=["Insert valve pin", "Rivet carry handle", "Leak test"])
q("before_after", "For PGB2, what has to be done before the bezel lip is crimped (op 50), including indirect predecessors?",
  all=["Load bezel ring", "Fit window gasket", "Insert gauge window", "Press mounting clips"],
  none=["Clean window", "Visual inspection"])
q("before_after", "On BGB9, what comes right after the gauge window is inserted?", all=["Press mounting clips"],
  none=["Crimp bezel lip", "Splash test"])

# times (7)
q("times", "How long is step 6 on WMV3?", pattern=r"\b90\b|\b1\.5 ?min")
q("times", "Total assembly time for one WMV3, in seconds?", pattern=r"\b430\b")
q("times", "How much time is allowed for the nitrogen leak check on the water mist valve head?",
  pattern=r"\b120\b|\b2 ?min")
q("times", "What's the summed work content of PGB2?", pattern=r"\b175\b")
q("times", "PGB2 - how many seconds for crimping the bezel lip?", pattern=r"\b35\b")
q("times", "Add up all the step times of the BGB9 bezel for me.", pattern=r"\b300\b|\b5 ?min")
q("times", "How long does step 4 of BGB9 take in seconds?", pattern=r"\b60\b|\b1 ?min")

# counts (6)
q("counts", "How many steps are in the WMV3 routing?", pattern=r"\b8\b|\beight\b")
q("counts", "Number of operations for BGB9?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many different tools does the PGB2 line need?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many distinct part numbers make up SPH6?", pattern=r"\b11\b|\beleven\b")
q("counts", "How many mounting clips does one BGB9 take?", pattern=r"\b4\b|\bfour\b")
q("counts", "In how many WMV3 steps is the arbor press used?", pattern=r"\b2\b|\btwo\b")

# products_using (6)
q("products_using", "Which products use the arbor press?", **products(["WMV3", "PGB2", "BGB9"], ["SPH6"]))
q("products_using", "Where do we need the crimping press - which products?", **products(["PGB2", "BGB9"], ["WMV3", "SPH6"]))
q("products_using", "Which assemblies call for a torque wrench?", **products(["WMV3", "SPH6"], ["PGB2", "BGB9"]))
q("products_using", "Which products is part p15947 used in?", **products(["WMV3", "SPH6"], ["PGB2", "BGB9"]))
q("products_using", "The window gasket p15956 - which products consume it?", **products(["PGB2", "BGB9"], ["WMV3", "SPH6"]))
q("products_using", "Which products need the riveting press?",
  **products(["SPH6"], ["WMV3", "PGB2", "BGB9"]))

# loose_step (6)
q("loose_step", "On WMV3, what tool is used for the bit where the pivot pins get pressed in?", all=["arbor press"],
  none=["torque wrench", "seal pliers"])
q("loose_step", "SPH6: what parts are involved when the hose gets put on?", ids=["p15954"])
q("loose_step", "Which PGB2 operation blows the dust off the window?", all=["Clean window"])
q("loose_step", "For the water spray check on BGB9, what equipment is used?", all=["spray test booth"])
q("loose_step", "When the O-ring is rolled onto the stem on WMV3, which parts are handled?", ids=["p15941", "p15943"])
q("loose_step", "What tool fastens the carry handle on SPH6?", all=["riveting press"])

# part_ref (5)
q("part_ref", "What is p15944 for?", all=["siphon tube"], pattern=P["WMV3"])
q("part_ref", "How many of p15958 go into one PGB2?", pattern=r"\b3\b|\bthree\b")
q("part_ref", "How many p15947 does a WMV3 need?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "In which SPH6 step is p15953 fitted?", all=["Rivet carry handle"])
q("part_ref", "What's p15959?", all=["bayonet bezel"])

# refuse (8): the documents cannot answer these
q("refuse", "How long does the leak test on SPH6 take?", refuse=True)
q("refuse", "What's the total assembly time of the SPH6 valve head?", refuse=True)
q("refuse", "What torque is the pressure gauge tightened to on WMV3?", refuse=True)
q("refuse", "Which nitrogen test pressure does the WMV3 leak test use?", refuse=True)
q("refuse", "Who supplies the gauge window for the PGB2 bezel?", refuse=True)
q("refuse", "How many PGB2 bezels does the line turn out per shift?", refuse=True)
q("refuse", "What material is the BGB9 bayonet bezel made from?", refuse=True)
q("refuse", "Which tool fits the burst disc on SPH6?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
