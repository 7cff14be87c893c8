"""Write questions.jsonl of the blind686 held-out set (run from this folder).

Expectations follow the committed documents as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last
q("first_last", "whats the first thing u do on mba62", all=["Clamp adapter casting"])
q("first_last", "tba27 last op", all=["Apply warning label"])
q("first_last", "how does dhl41 finish up", all=["Function check"])
q("first_last", "where do i start with the axle lever ahl53", all=["Fix lever arm"])
q("first_last", "final step on the mba62 adapter pls", all=["Runout check"])
q("first_last", "dhl41 starts with which operation", all=["Clamp lever blank"])

# product_tools
q("product_tools", "what tools do i need for mba62",
  all=["spindle fixture", "arbor press", "soft mallet", "locating pins", "torque wrench", "grease gun", "dial indicator"])
q("product_tools", "list evry tool on the tba27 routing",
  all=["hub nest", "arbor press", "circlip pliers", "locating pins", "rivet gun", "torque wrench", "blade balancer",
       "hand roller"])
q("product_tools", "tooling for dhl41?",
  all=["bending fixture", "arbor press", "rivet gun", "spring hook", "soft mallet", "notch gauge"])
q("product_tools", "which tools get used building ahl53, all of them",
  all=["lever fixture", "arbor press", "rivet gun", "spring hook", "soft mallet", "torque wrench", "notch gauge"])
q("product_tools", "gimme the tool list for the twin blade adapter",
  all=["hub nest", "arbor press", "circlip pliers", "locating pins", "rivet gun", "torque wrench", "blade balancer",
       "hand roller"])

# product_parts
q("product_parts", "what parts go into mba62",
  ids=["p16780", "p16781", "p16782", "p16783", "p16784", "p16785", "p16786"])
q("product_parts", "bom for ahl53",
  ids=["p16799", "p16795", "p16796", "p16792", "p16797", "p16798", "p16785", "p16784"])
q("product_parts", "parts list dhl41 w/ part numbers",
  ids=["p16794", "p16795", "p16796", "p16792", "p16797", "p16798"])
q("product_parts", "which parts does the twin blade adapter need",
  ids=["p16787", "p16788", "p16789", "p16790", "p16791", "p16792", "p16785", "p16793"])

# before_after
q("before_after", "mba62 what has to be done right before fit grease nipple",
  all=["Insert shear key", "Bolt stiffener plate"], none=["Runout check"])
q("before_after", "can i rivet the wear plates on tba27 before the blade carrier is mounted", yes=False)
q("before_after", "tba27 what comes straight after press upper bearing",
  all=["Fit circlip"], none=["Mount blade carrier", "Rivet wear plates", "Load adapter hub"])
q("before_after", "everything that must be finished before the latch test on ahl53",
  all=["Fix lever arm", "Press pivot bushings", "Rivet detent plate", "Hook return spring", "Fit hand grip",
       "Fasten pivot bolt"])
q("before_after", "on ahl53 has the return spring got to be hooked before the pivot bolt gets fastened", yes=True)
q("before_after", "dhl41 whats the next step after fit return spring",
  all=["Slide on hand grip"], none=["Rivet detent plate", "Press pivot bushing", "Clamp lever blank"])
q("before_after", "ahl53 which steps does fasten pivot bolt wait on directly",
  all=["Rivet detent plate", "Fit hand grip"], none=["Latch test"])

# times
q("times", "how long is step 5 on mba62", pattern=r"\b90\b|\b1\.5 ?min")
q("times", "total time for mba62", pattern=r"\b360\b|\b6 ?min")
q("times", "mba62 the grease nipple step takes how long", pattern=r"\b40\b")
q("times", "what does the whole tba27 add up to time wise", pattern=r"\b285\b|\b4\.75 ?min")
q("times", "ahl53 riveting the detent plate, how many secs", pattern=r"\b120\b|\b2 ?min")
q("times", "whats the total work content on ahl53", pattern=r"\b420\b|\b7 ?min")
q("times", "op 60 on tba27 time", pattern=r"\b50\b")

# counts
q("counts", "how many steps in mba62", pattern=r"\b7\b|\bseven\b")
q("counts", "number of ops on tba27", pattern=r"\b8\b|\beight\b")
q("counts", "dhl41 how many steps is it", pattern=r"\b6\b|\bsix\b")
q("counts", "how many different part numbers on dhl41", pattern=r"\b6\b|\bsix\b")
q("counts", "how many tools does ahl53 need", pattern=r"\b7\b|\bseven\b")
q("counts", "count of distinct tools for the mower blade adapter", pattern=r"\b7\b|\bseven\b")

# products_using
q("products_using", "which products use the rivet gun",
  pattern=products("TBA27", "DHL41", "AHL53"), none=["MBA62"])
q("products_using", "who uses the torque wrench", pattern=products("MBA62", "TBA27", "AHL53"), none=["DHL41"])
q("products_using", "what products need p16785", pattern=products("MBA62", "TBA27", "AHL53"), none=["DHL41"])
q("products_using", "return spring p16797 is in which products",
  pattern=products("DHL41", "AHL53"), none=["MBA62", "TBA27"])
q("products_using", "where do we use locating pins", pattern=products("MBA62", "TBA27"), none=["DHL41", "AHL53"])
q("products_using", "arbor press, used on what products", pattern=products("MBA62", "TBA27", "DHL41", "AHL53"))

# loose_step
q("loose_step", "mba62 the bit where you tap the little key in, which tool", all=["soft mallet"])
q("loose_step", "tba27 the step where the clip snaps in over the bearing, whats it called", all=["Fit circlip"])
q("loose_step", "tba27 when the wear plates get riveted onto the arms, how long is that", pattern=r"\b70\b")
q("loose_step", "dhl41 where the rubber grip gets pushed on the end, what part is that", ids=["p16798"])
q("loose_step", "on tba27 the balancing one, what tool", all=["blade balancer"])
q("loose_step", "ahl53 when the bolt w/ the washer goes thru the bushings, tool?", all=["torque wrench"])

# part_ref
q("part_ref", "what is p16782 for", all=["shear key"])
q("part_ref", "how many of p16792 go into tba27", pattern=r"\b6\b|\bsix\b")
q("part_ref", "p16795 how many on ahl53", pattern=r"\b2\b|\btwo\b")
q("part_ref", "whats p16799", all=["axle lever arm"])
q("part_ref", "which step uses p16793", all=["Apply warning label"])

# refuse (no part ID in any of these)
q("refuse", "how long does dhl41 take in total", refuse=True)
q("refuse", "what torque do the flange bolts on mba62 get", refuse=True)
q("refuse", "which supplier makes the grease nipples", refuse=True)
q("refuse", "whats the max runout allowed on mba62", refuse=True)
q("refuse", "how many tba27 do we build per shift", refuse=True)
q("refuse", "what grease type goes in the mba62 nipple", refuse=True)
q("refuse", "steps for the height adjuster lever hal38", refuse=True)
q("refuse", "what rivet diameter is used on dhl41", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for row in Q:
            f.write(json.dumps(row) + "\n")
    print(len(Q), "questions")
