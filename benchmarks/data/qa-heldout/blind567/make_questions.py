"""Write questions.jsonl of the blind567 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(yes, no):
    """Whole-word pattern: every product in `yes` named; `none` for the others."""
    pat = "(?s)" + "".join(rf"(?=.*\b{p.lower()}\b)" for p in yes)
    return {"pattern": pat, "none": list(no)}


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "whats the 1st op on mba3", all=["Load adapter casting"])
q("first_last", "oba6 last thing we do before it leaves the cell?", all=["Paint mark"])
q("first_last", "shl4 - what do we kick off with", all=["Clamp lever arm"])
q("first_last", "final step on whl7??", all=["Check notch engagement"])
q("first_last", "mba3 ends on which op", all=["Spray rust inhibitor"])
q("first_last", "new guy on oba6, what does he do first", all=["Load adapter body"])

# product_tools (5)
q("product_tools", "which tools do i need for mba3, all of em",
  all=["spindle fixture", "arbor press", "soft-face mallet", "fin locating jig", "torque wrench",
       "balancing machine", "spray booth"])
q("product_tools", "tool list for oba6 pls",
  all=["adapter nest", "arbor press", "sleeve pusher", "dowel fixture", "torque wrench", "circlip pliers",
       "dial indicator", "paint marker"])
q("product_tools", "setting up the shl4 station, what tools go on the bench",
  all=["lever fixture", "bushing press", "spring hook", "pin pusher", "E-clip applicator", "soft-face mallet",
       "notch gauge"])
q("product_tools", "wheel height adjuster lever - what tooling does it take",
  all=["lever fixture", "arbor press", "grease gun", "spring hook", "E-clip applicator", "soft-face mallet",
       "notch gauge"])
q("product_tools", "does whl7 need the torque wrench at all", yes=False)

# product_parts (4)
q("product_parts", "parts list mba3", ids=["p14800", "p14801", "p14802", "p14803", "p14804", "p14805"])
q("product_parts", "what parts go into an oba6", ids=["p14805", "p14806", "p14807", "p14808", "p14809", "p14810"])
q("product_parts", "shl4 bom? need the part numbers",
  ids=["p14811", "p14812", "p14813", "p14814", "p14815", "p14816", "p14817"])
q("product_parts", "kitting whl7 tmrw, which parts do i pull", ids=["p14813", "p14816", "p14817", "p14818", "p14819"])

# before_after (7)
q("before_after", "mba3 what has to be done right before bolting the stiffener plate on",
  all=["Insert shear key", "Fit mulching fins"], none=["Balance check", "Spray rust inhibitor"])
q("before_after", "on mba3 do the fins have to wait for the shear key", yes=False)
q("before_after", "oba6 once op 50 is done whats next",
  all=["Fit retaining ring"],
  none=["Load adapter body", "Press needle bearing", "Insert spacer sleeve", "Fit offset plate"])
q("before_after", "everything that must be finished before the runout check on oba6",
  all=["Load adapter body", "Press needle bearing", "Insert spacer sleeve", "Fit offset plate",
       "Torque flange bolts", "Fit retaining ring"], none=["Paint mark"])
q("before_after", "shl4 which ops all have to be done before the e-clip can go on",
  all=["Clamp lever arm", "Press pivot bushing", "Fit detent spring", "Insert pivot pin"],
  none=["Fit handle grip", "Check height notches"])
q("before_after", "shl4 does fitting the detent spring have to wait for the pivot bushing press", yes=False)
q("before_after", "whl7 what comes after greasing the stud",
  all=["Fit detent spring"], none=["Load lever plate", "Press axle stud"])

# times (7), seconds as stored
q("times", "how long is step 6 on mba3", pattern=r"\b120\b|\b2 ?min")
q("times", "total time for one mba3?", pattern=r"\b375\b|6\.25 ?min|6 ?min(ute)?s? (and )?15")
q("times", "oba6 op 50 how many sec", pattern=r"\b55\b")
q("times", "oba6 how long all in, whole routing", pattern=r"\b245\b|4 ?min(ute)?s? (and )?5 ?s")
q("times", "whl7 time for the bit where the grip gets pushed on the end", pattern=r"\b60\b|\b1 ?min")
q("times", "whats the full cycle on whl7 if one guy builds it", pattern=r"\b300\b|\b5 ?min")
q("times", "how many secs to press the needle bearing in on oba6", pattern=r"\b40\b")

# counts (6)
q("counts", "how many steps in oba6", pattern=r"\b8\b|\beight\b")
q("counts", "mba3 how many ops total", pattern=r"\b7\b|\bseven\b")
q("counts", "number of different parts on shl4?", pattern=r"\b7\b|\bseven\b")
q("counts", "how many tools does whl7 need", pattern=r"\b7\b|\bseven\b")
q("counts", "how many e-clips go on a whl7", pattern=r"\b2\b|\btwo\b")
q("counts", "oba6 - count of distinct tools?", pattern=r"\b8\b|\beight\b")

# products_using (6)
q("products_using", "which products use the arbor press", **prods(["MBA3", "OBA6", "WHL7"], ["SHL4"]))
q("products_using", "torque wrench is needed on what products", **prods(["MBA3", "OBA6"], ["SHL4", "WHL7"]))
q("products_using", "p14805 goes in which products", **prods(["MBA3", "OBA6"], ["SHL4", "WHL7"]))
q("products_using", "who uses the detent spring p14813", **prods(["SHL4", "WHL7"], ["MBA3", "OBA6"]))
q("products_using", "soft-face mallet - which lines need it", **prods(["MBA3", "SHL4", "WHL7"], ["OBA6"]))
q("products_using", "any product using the notch gauge?", **prods(["SHL4", "WHL7"], ["MBA3", "OBA6"]))

# loose_step (6)
q("loose_step", "mba3 the bit where the key gets tapped into the bushing, what tool", all=["soft-face mallet"])
q("loose_step", "oba6 when we slide the sleeve thru the bearing, which op is that", all=["Insert spacer sleeve"])
q("loose_step", "shl4 the step where the pin goes thru the bracket, what parts", ids=["p14814", "p14815"])
q("loose_step", "whl7 where the lever gets clicked thru all the notches, how long", pattern=r"\b90\b|1\.5 ?min")
q("loose_step", "oba6 the dial indicator check - what step is it", all=["Runout check"])
q("loose_step", "mba3 putting the fins on, what does that come right after",
  all=["Load adapter casting"], none=["Insert shear key", "Press drive bushing"])

# part_ref (5)
q("part_ref", "what is p14804", all=["mulching fin"])
q("part_ref", "how many p14816 on whl7", pattern=r"\b2\b|\btwo\b")
q("part_ref", "p14809 whats that for", all=["offset plate"])
q("part_ref", "where does p14819 go", all=["axle stud"])
q("part_ref", "qty of p14805 in oba6?", pattern=r"\b4\b|\bfour\b")

# refuse (8): the documents cannot answer; no part ID in the question
q("refuse", "how long does shl4 take start to finish", refuse=True)
q("refuse", "shl4 time to press the pivot bushing?", refuse=True)
q("refuse", "what torque do the flange bolts get on oba6, nm", refuse=True)
q("refuse", "max runout allowed on the oba6 blade face?", refuse=True)
q("refuse", "mba3 balance tolerance in grams?", refuse=True)
q("refuse", "who supplies the mulching fins", refuse=True)
q("refuse", "what colour paint for the mark on oba6", refuse=True)
q("refuse", "first step on the rear bagger latch rbl2?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
