"""Write questions.jsonl of the blind226 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

BCL4_OPS = ["Mount clamp body", "Press pivot pin", "Fit return springs", "Bond jaw pads",
            "Fit boss head", "Adjust jaw opening", "Grip test"]
FHR2_OPS = ["Place base plate", "Screw in support rod", "Fit ring collar", "Bend holder arms",
            "Weld arms to ring", "Bolt ring to collar", "Coat arms", "Load test"]
FRG8_OPS = ["Clamp ring blank", "Rivet boss arm", "Fit cork liner", "Insert wing screw",
            "Check ring bore", "Engrave size mark"]
TTC6_OPS = ["Load tong frame", "Insert coil spring", "Crimp spring seat", "Slip on jaw pads", "Function test"]
PRODUCTS = ["BCL4", "FHR2", "FRG8", "TTC6"]


def others(ops, keep):
    return [o for o in ops if o not in keep]


def prod(*names):
    return {"pattern": "(?s)" + "".join(f"(?=.*\\b{n}\\b)" for n in names),
            "none": [p for p in PRODUCTS if p not in names]}


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "What's the very first thing you do when building the burette clamp BCL4?", all=["Mount clamp body"])
q("first_last", "Which operation finishes off BCL4?", all=["Grip test"])
q("first_last", "On the flask holder, what step comes first?", all=["Place base plate"])
q("first_last", "Last operation for FHR2 please", all=["Load test"])
q("first_last", "How does the funnel ring FRG8 job start?", all=["Clamp ring blank"])
q("first_last", "What do we end TTC6 with?", all=["Function test"])

# product_tools (5)
q("product_tools", "List every tool I need at the bench for the burette clamp BCL4.",
  all=["holding fixture", "rivet press", "spring hook", "glue dispenser", "torque driver", "jaw gauge",
       "test burette"])
q("product_tools", "Which tools are used to assemble FHR2?",
  all=["assembly nest", "torque driver", "bending jig", "spot welder", "spray gun", "test flask"])
q("product_tools", "What tooling does the funnel ring need?",
  all=["holding fixture", "rivet press", "liner roller", "hex key", "bore gauge", "engraving pen"])
q("product_tools", "tools for TTC6?",
  all=["assembly nest", "spring hook", "crimping pliers", "pad mandrel", "test tube gauge"])
q("product_tools", "I'm setting up a station for the test tube clamp. Which tools should be laid out?",
  all=["assembly nest", "spring hook", "crimping pliers", "pad mandrel", "test tube gauge"])

# product_parts (4)
q("product_parts", "Give me all the part numbers that go into BCL4.",
  ids=["p7380", "p7381", "p7382", "p7383", "p7384", "p7385", "p7386"])
q("product_parts", "Which parts does the flask holder FHR2 consist of?",
  ids=["p7380", "p7387", "p7388", "p7389", "p7390", "p7391", "p7392", "p7393"])
q("product_parts", "What components do I have to pick for one FRG8?", ids=["p7394", "p7395", "p7396", "p7397"])
q("product_parts", "Parts list for the test tube clamp?", ids=["p7381", "p7398", "p7399"])

# before_after (7)
q("before_after", "On BCL4, what has to be finished before I can adjust the jaw opening?",
  all=["Fit return springs", "Bond jaw pads"], none=["Fit boss head", "Grip test"])
q("before_after", "Which BCL4 steps wait directly on the pivot pin being pressed?",
  all=["Fit return springs", "Bond jaw pads"], none=["Fit boss head", "Adjust jaw opening", "Grip test"])
q("before_after", "For FHR2, which operations must be done before the ring gets bolted to the collar? All of them, not just the direct ones.",
  all=["Place base plate", "Screw in support rod", "Fit ring collar", "Bend holder arms", "Weld arms to ring"],
  none=["Coat arms", "Load test"])
q("before_after", "What comes right after op 40 on the flask holder?", all=["Weld arms to ring"],
  none=["Fit ring collar", "Bolt ring to collar", "Coat arms", "Load test"])
q("before_after", "FRG8: what do I need to have done before checking the ring bore?",
  all=["Fit cork liner", "Insert wing screw"], none=["Engrave size mark"])
q("before_after", "On the funnel ring, which steps directly depend on clamping the ring blank?",
  all=["Rivet boss arm", "Fit cork liner"], none=["Insert wing screw", "Check ring bore", "Engrave size mark"])
q("before_after", "What step of TTC6 follows the spring seat crimp?", all=["Slip on jaw pads"],
  none=["Load tong frame", "Insert coil spring", "Function test"])

# times (7)
q("times", "How long does bonding the jaw pads take on BCL4?", pattern=r"\b90\b|1\.5 min")
q("times", "What is the time for step 5 of the burette clamp?", pattern=r"\b120\b|\b2 min")
q("times", "Total assembly time for BCL4?", pattern=r"\b455\b")
q("times", "How many seconds is op 40 on FHR2?", pattern=r"\b75\b")
q("times", "What's the overall time to build one flask holder?", pattern=r"\b350\b")
q("times", "How long is the crimping of the spring seat on the test tube clamp?", pattern=r"\b60\b|\b1 min")
q("times", "Sum of all step times for TTC6?", pattern=r"\b285\b")

# counts (6)
q("counts", "How many steps does BCL4 have?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many operations are in the flask holder routing?", pattern=r"\b8\b|\beight\b")
q("counts", "Number of steps for the funnel ring?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many different parts go into the burette clamp?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many distinct tools does FHR2 use?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many wire arms does one FHR2 take?", pattern=r"\b4\b|\bfour\b")

# products_using (6)
q("products_using", "Which products use the torque driver?", **prod("BCL4", "FHR2"))
q("products_using", "Where is the holding fixture needed?", **prod("BCL4", "FRG8"))
q("products_using", "Which of our products need the rivet press?", **prod("BCL4", "FRG8"))
q("products_using", "What products is the spring hook used on?", **prod("BCL4", "TTC6"))
q("products_using", "Which assemblies use the silicone jaw pads?", **prod("BCL4", "TTC6"))
q("products_using", "Is the assembly nest used on more than one product? Which ones?", **prod("FHR2", "TTC6"))

# loose_step (6)
q("loose_step", "On the burette clamp, which step is the one where the pads get glued onto the jaws?",
  all=["Bond jaw pads"])
q("loose_step", "BCL4: what tool do I use for the bit where the springs are hooked in?", all=["spring hook"])
q("loose_step", "On the flask holder, how long does the spot welding take?", pattern=r"\b60\b|\b1 min")
q("loose_step", "What tool sprays the coating on FHR2?", all=["spray gun"])
q("loose_step", "FRG8 — which tool is used when the cork goes into the groove?", all=["liner roller"])
q("loose_step", "On the test tube clamp, what's the step where the pads are pushed over the tips?",
  all=["Slip on jaw pads"])

# part_ref (5)
q("part_ref", "What is p7384?", all=["pivot pin"])
q("part_ref", "How many of p7385 go into one BCL4?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "Which step uses p7392 and how many are needed?", all=["Bolt ring to collar"], pattern=r"\b2\b|\btwo\b")
q("part_ref", "What is part p7396 used for?", all=["cork liner"])
q("part_ref", "In which step does p7399 go in?", all=["Insert coil spring"])

# refuse (8)
q("refuse", "How long does it take to assemble the funnel ring?", refuse=True)
q("refuse", "What torque should the thumb screw on the burette clamp be tightened to?", refuse=True)
q("refuse", "Who supplies the cork liners?", refuse=True)
q("refuse", "What does one flask holder cost to make?", refuse=True)
q("refuse", "How long must the glue on the burette clamp pads cure before the grip test?", refuse=True)
q("refuse", "What spring rate does the coil spring in the test tube clamp have?", refuse=True)
q("refuse", "How many flask holders do we build per shift?", refuse=True)
q("refuse", "What colour is the PTFE coating on the flask holder?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    print(len(Q))
