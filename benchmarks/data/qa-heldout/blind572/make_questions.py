"""Write questions.jsonl of the blind572 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
ALL4 = ["FBR4", "DVC6", "FSH2", "DVB5"]

Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "fbr4 - first op on the routing?", all=["Clamp bracket body"])
q("first_last", "DVC6 last thing done before it leaves the stn", all=["Clamp function test"])
q("first_last", "what op closes out FSH2", all=["Inspect shoe"])
q("first_last", "dvb5 starts w/ which operation", all=["Clamp bar blank"])
q("first_last", "Finder bracket FBR4: final step pls", all=["Alignment check"])
q("first_last", "dovetail clamp dvc6, op that kicks the job off?", all=["Load clamp body"])

# product_tools (5)
q("product_tools", "tool list for FBR4",
  all=["bracket fixture", "insert press", "hex key", "O-ring pick", "torque screwdriver", "alignment gauge"])
q("product_tools", "what tooling do i need at the bench to build dvc6, all ops",
  all=["clamp nest", "insert press", "soft-face mallet", "grease brush", "torque screwdriver", "hex key",
       "laser marker", "test dovetail bar"])
q("product_tools", "FSH2 tools req'd?",
  all=["shoe fixture", "insert press", "torque screwdriver", "glue dispenser", "dovetail gauge"])
q("product_tools", "Dovetail bar - which tools get used across the whole build",
  all=["bar fixture", "insert press", "torque screwdriver", "strip roller", "dovetail gauge"])
q("product_tools", "does fsh2 need the 2.5 hex key anywhere", yes=False)

# product_parts (4)
q("product_parts", "full parts list fbr4 w/ pn",
  ids=["p14880", "p14881", "p14882", "p14883", "p14884", "p14885", "p14886"])
q("product_parts", "DVC6 BOM - every pn that goes in",
  ids=["p14886", "p14887", "p14888", "p14889", "p14890", "p14892", "p14893", "p14894"])
q("product_parts", "parts to kit for one finder shoe FSH2?",
  ids=["p14881", "p14895", "p14896", "p14897"])
q("product_parts", "dvb5 components, all of them",
  ids=["p14881", "p14886", "p14888", "p14891", "p14898", "p14899"])

# before_after (7)
q("before_after", "FBR4 mount shoe foot - which ops feed it directly",
  all=["Drive alignment screws", "Seat rear O-ring"], none=["Alignment check"])
q("before_after", "fbr4: everything that has to be finished before the alignment check can start",
  all=["Clamp bracket body", "Press front inserts", "Drive alignment screws", "Fit spring plunger",
       "Seat rear O-ring", "Mount shoe foot"])
q("before_after", "on fbr4 what op is next once the spring plunger is in",
  all=["Seat rear O-ring"], none=["Press front inserts", "Drive alignment screws", "Alignment check"])
q("before_after", "dvc6 op 50, what are its immediate predecessors",
  all=["Fit moving jaw", "Grease knob thread"], none=["Fasten base plate", "Insert safety screw"])
q("before_after", "DVC6 - does grease knob thread have to wait for the dowel pins to be pressed?", yes=False)
q("before_after", "dvb5 which ops have to be done before fit end stops",
  all=["Press dowel pins", "Press threaded inserts"], none=["Apply grip strip", "Final inspection"])
q("before_after", "FSH2 op right before the felt pad gets glued?",
  all=["Turn in thumb screw"], none=["Inspect shoe", "Place shoe body"])

# times (7), seconds as stored
q("times", "fbr4 step 6 time?", pattern=r"\b90\b|\b1\.5 min")
q("times", "how long does the o-ring go take on FBR4", pattern=r"\b25\b")
q("times", "total work content fbr4, all steps added up", pattern=r"\b390\b|\b6\.5 min")
q("times", "std time op 60 dvc6", pattern=r"\b45\b")
q("times", "DVC6 sum of op times?", pattern=r"\b280\b")
q("times", "fsh2 - secs for gluing the felt in", pattern=r"\b60\b|\b1 min")
q("times", "Finder shoe total assy time", pattern=r"\b165\b")

# counts (6)
q("counts", "no. of ops on the DVC6 sheet", pattern=r"\b9\b|\bnine\b")
q("counts", "how many steps in dvb5", pattern=r"\b6\b|\bsix\b")
q("counts", "FSH2 how many different parts", pattern=r"\b4\b|\bfour\b")
q("counts", "count of distinct pns on fbr4", pattern=r"\b7\b|\bseven\b")
q("counts", "dvc6 - how many different tools total", pattern=r"\b8\b|\beight\b")
q("counts", "Number of tools the dovetail bar build needs?", pattern=r"\b5\b|\bfive\b")

# products_using (6)
q("products_using", "which products go through the insert press", all=ALL4)
q("products_using", "hex key 2.5 mm - used on which builds?", all=["FBR4", "DVC6"], none=["FSH2", "DVB5"])
q("products_using", "what uses the dovetail gauge", all=["FSH2", "DVB5"], none=["FBR4", "DVC6"])
q("products_using", "p14886 where used", all=["FBR4", "DVC6", "DVB5"], none=["FSH2"])
q("products_using", "brass insert p14881 - which products call for it", all=["FBR4", "FSH2", "DVB5"], none=["DVC6"])
q("products_using", "which assys take the dowel pins", all=["DVC6", "DVB5"], none=["FBR4", "FSH2"])

# loose_step (6)
q("loose_step", "fbr4 the bit where the rubber ring goes into the back ring, which step is that",
  all=["Seat rear O-ring"])
q("loose_step", "DVC6 where the thread gets greased up - which op", all=["Grease knob thread"])
q("loose_step", "fsh2 gluing the felt down, what tool", all=["glue dispenser"])
q("loose_step", "dvb5 - sticking the rubber strip on, what pn is that", ids=["p14891"])
q("loose_step", "on fbr4 the step turning in the nylon-tip screws: pn + qty", ids=["p14882"], pattern=r"\b3\b|\bthree\b")
q("loose_step", "dvc6 screwing the knob in, how many sec", pattern=r"\b40\b")

# part_ref (5)
q("part_ref", "what is p14883 for", all=["spring plunger"])
q("part_ref", "qty of p14881 on dvb5", pattern=r"\b4\b|\bfour\b")
q("part_ref", "pn p14893 - what is it and which op", all=["base plate", "Fasten base plate"])
q("part_ref", "FBR4 how many p14886 per unit", pattern=r"\b2\b|\btwo\b")
q("part_ref", "p14897?", all=["felt pad"])

# refuse (8): the documents do not say
q("refuse", "torque spec for the cap screws on fbr4?", refuse=True)
q("refuse", "dvb5 fit end stops cycle time", refuse=True)
q("refuse", "who supplies the thread grease for DVC6", refuse=True)
q("refuse", "what colour is the felt pad on the finder shoe", refuse=True)
q("refuse", "dvc6 op 70 runs on which stn", refuse=True)
q("refuse", "scrap rate at the dvc6 clamp function test?", refuse=True)
q("refuse", "finder bracket FBR9 first op", refuse=True)
q("refuse", "weight of a finished DVB5 bar", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
