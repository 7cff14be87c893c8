"""Write questions.jsonl of the blind204 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids):
    """A whole-word pattern that every product ID in ids appears in the answer, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "Which operation opens the routing of the syringe pump carriage SPK3?", all=["Mount carriage block"])
q("first_last", "what's the final operation on PTE8", all=["Ejection force test"])
q("first_last", "TRG9 tube rack gripper - what do the operators do first?", all=["Mount gripper base"])
q("first_last", "How does the VXH5 vortex mixer head sequence end, i.e. which operation is last?", all=["Shake test"])
q("first_last", "Last op in the SPK3 operation sequence?", all=["Travel test"])
q("first_last", "Starting operation for the pipette tip ejector routing?", all=["Seat ejector housing"])

# product_tools (5)
q("product_tools", "List every tool or resource the SPK3 carriage routing calls for.",
  all=["carriage fixture", "arbor press", "torque screwdriver", "spring hook", "glue dispenser", "pump test rig"])
q("product_tools", "What resources do I have to set up at the work centre to build PTE8?",
  all=["assembly fixture", "rod inserter", "spring hook", "arbor press", "snap fixture", "torque screwdriver", "force gauge"])
q("product_tools", "tools needed for the tube rack gripper, please", 
  all=["gripper fixture", "guide press", "jaw assembly jig", "torque screwdriver", "force gauge"])
q("product_tools", "Which fixtures and hand tools show up in the VXH5 work instruction?",
  all=["assembly fixture", "arbor press", "torque screwdriver", "spring hook", "snap fixture", "vibration tester"])
q("product_tools", "Is a glue dispenser one of the resources on the SPK3 routing?", yes=True)

# product_parts (4)
q("product_parts", "Give me the complete BOM for SPK3 - all the component numbers.",
  ids=["p7740", "p7741", "p7742", "p7743", "p7744", "p7745", "p7746", "p7747"])
q("product_parts", "Which part numbers go into a pipette tip ejector PTE8?",
  ids=["p7750", "p7751", "p7752", "p7753", "p7754", "p7755", "p7743"])
q("product_parts", "Component list for TRG9?",
  ids=["p7770", "p7771", "p7772", "p7745", "p7774", "p7743"])
q("product_parts", "What components does the vortex mixer head consume over its whole routing?",
  ids=["p7760", "p7761", "p7762", "p7763", "p7764", "p7765", "p7743"])

# before_after (7)
q("before_after", "On SPK3, what has to be finished before the half-nut lever can be attached?",
  all=["Fit lead-screw nut", "Fit plunger clamp"], none=["Glue force sensor", "Travel test"])
q("before_after", "Which operation comes straight after the ejector collar is pressed on PTE8?",
  all=["Mount push button"], none=["Seat ejector housing", "Insert ejector rod"])
q("before_after", "PTE8: does pressing the ejector collar have to wait until the ejector rod is in?", yes=False)
q("before_after", "TRG9 - everything that must already be done before the micro servo gets mounted?",
  all=["Mount gripper base", "Insert jaw guide", "Fit gripper jaws"], none=["Grip test"])
q("before_after", "SPK3: what follows once the force sensor is glued?", all=["Travel test"],
  none=["Press linear bushings", "Mount carriage block"])
q("before_after", "VXH5, what is done right before the rubber cup is snapped on?", all=["Hook in damping springs"],
  none=["Shake test"])
q("before_after", "Which SPK3 operations come after fitting the lead-screw nut, all the way to the end of the line?",
  all=["Attach half-nut lever", "Glue force sensor", "Travel test"], none=["Mount carriage block"])

# times (7)
q("times", "How long does attaching the half-nut lever take on SPK3?", pattern=r"\b120\b|\b2(\.0)?\s*min")
q("times", "Standard time of op 20 on the pipette tip ejector?", pattern=r"\b25\b")
q("times", "What's the total work content for SPK3, all steps added up?",
  pattern=r"\b440\b|7\s*min(utes?)?\s*(and\s*)?20\s*s")
q("times", "total assembly time for the tube rack gripper", pattern=r"\b360\b|\b6(\.0)?\s*min")
q("times", "How long is the grip test on TRG9?", pattern=r"\b60\b|\b1(\.0)?\s*min")
q("times", "Cycle time of the step where the force sensor gets bonded on SPK3?", pattern=r"\b35\b")
q("times", "If I sum ops 10 through 70 of PTE8, what total time do I get?",
  pattern=r"\b210\b|\b3\.5\s*min|3\s*min(utes?)?\s*(and\s*)?30\s*s")

# counts (6)
q("counts", "How many operations are there in the SPK3 routing?", pattern=r"\b7\b|\bseven\b")
q("counts", "Number of steps for TRG9?", pattern=r"\b5\b|\bfive\b")
q("counts", "How many distinct tools does the PTE8 ejector need?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many different part numbers are on the VXH5 bill of materials?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many M3 screws does one SPK3 carriage need in total?", pattern=r"\b6\b|\bsix\b")
q("counts", "how many damping springs go into one vortex mixer head", pattern=r"\b3\b|\bthree\b")

# products_using (6)
q("products_using", "Which products use the snap fixture?", pattern=prods("PTE8", "VXH5"), none=["SPK3", "TRG9"])
q("products_using", "Where is a force gauge needed - which products?", pattern=prods("PTE8", "TRG9"),
  none=["SPK3", "VXH5"])
q("products_using", "Which routings call for the arbor press?", pattern=prods("SPK3", "PTE8", "VXH5"), none=["TRG9"])
q("products_using", "Which products consume part p7745?", pattern=prods("SPK3", "TRG9"), none=["PTE8", "VXH5"])
q("products_using", "On which assemblies do the operators need a spring hook?", pattern=prods("SPK3", "PTE8", "VXH5"),
  none=["TRG9"])
q("products_using", "Which products have p7743 in their BOM?", pattern=prods("SPK3", "PTE8", "TRG9", "VXH5"))

# loose_step (6)
q("loose_step", "On SPK3, which step is the one where the bushings get pressed in?", all=["Press linear bushings"])
q("loose_step", "PTE8: what's the operation where the spring goes onto the rod called?", all=["Fit return spring"])
q("loose_step", "In TRG9, the step where the servo gets screwed to the base - which step number is it?",
  pattern=r"\b4\b")
q("loose_step", "VXH5: which tool do they use when the counterweight is fastened?", all=["torque screwdriver"])
q("loose_step", "SPK3, the bit where the pusher gets its sensor stuck on - what number is that step?", pattern=r"\b6\b")
q("loose_step", "For PTE8, the check where a tip is ejected ten times - what equipment does it use?",
  all=["force gauge"])

# part_ref (5)
q("part_ref", "What is p7746 used for?", all=["half-nut lever"])
q("part_ref", "How many of p7772 go into one TRG9?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "Which operation fits p7753?", all=["Press ejector collar"])
q("part_ref", "what is part p7764 and in which operation is it installed?", all=["cup carrier", "Hook in damping springs"])
q("part_ref", "p7741 - what is it and how many per carriage?", all=["linear bushing"], pattern=r"\b2\b|\btwo\b")

# refuse (8): the documents cannot answer these
q("refuse", "How long does the shake test take on the vortex mixer head?", refuse=True)
q("refuse", "What is the total assembly time for VXH5?", refuse=True)
q("refuse", "To what torque are the half-nut lever screws on SPK3 tightened?", refuse=True)
q("refuse", "Which supplier delivers the micro servo for the tube rack gripper?", refuse=True)
q("refuse", "What lot size is PTE8 produced in?", refuse=True)
q("refuse", "What does one pipette tip ejector cost to build?", refuse=True)
q("refuse", "Which cyanoacrylate grade and cure time are specified for bonding the SPK3 force sensor?", refuse=True)
q("refuse", "What is the first operation of the microplate sealer MPS2?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for row in Q:
            f.write(json.dumps(row) + "\n")
    from collections import Counter
    print(len(Q), Counter(r["category"] for r in Q))
