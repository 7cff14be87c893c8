"""Write questions.jsonl of the blind367 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids):
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last
q("first_last", "Name the first operation on the door closer piston DCP6.", all=["Clamp piston body"])
q("first_last", "What do operators finish the DCP6 piston with?", all=["Laser mark"])
q("first_last", "Which job opens the PAB9 routing?", all=["Load bracket plate"])
q("first_last", "State the last thing done on the hold-open arm bracket HAB4.", all=["Function check"])
q("first_last", "How does work on the spring return piston SRP2 begin?", all=["Clamp piston tube"])
q("first_last", "SRP2 - what's the final operation before it's done?", all=["Leak test"])

# product_tools
q("product_tools", "Name every tool an operator needs to build DCP6.",
  all=["piston fixture", "arbor press", "seal installer", "pin punch", "grease brush", "leak tester", "laser marker"])
q("product_tools", "Which tools have to be at the station for the parallel arm bracket PAB9?",
  all=["bracket jig", "arbor press", "rivet gun", "torque wrench", "pin punch", "inspection lamp"])
q("product_tools", "List the tooling for HAB4.",
  all=["bracket jig", "nylon mallet", "torque wrench", "spring hook", "hex key", "angle gauge"], none=["rivet gun"])
q("product_tools", "What tools go into assembling the spring return piston?",
  all=["piston fixture", "spring compressor", "seal installer", "arbor press", "grease brush", "leak tester"])
q("product_tools", "Is a laser marker needed anywhere on SRP2?", yes=False)

# product_parts
q("product_parts", "Give me all the part numbers that go into DCP6.",
  ids=["p11460", "p11461", "p11462", "p11463", "p11464", "p11465"])
q("product_parts", "Which parts does the parallel arm bracket use?",
  ids=["p11464", "p11466", "p11467", "p11468", "p11469", "p11470", "p11471"])
q("product_parts", "State the bill of parts for the hold-open arm bracket HAB4.",
  ids=["p11471", "p11472", "p11473", "p11474", "p11475", "p11476"])
q("product_parts", "What parts are needed for one SRP2?",
  ids=["p11462", "p11465", "p11477", "p11478", "p11479"])

# before_after
q("before_after", "On DCP6, which operation comes straight after the check valve is pressed in?",
  all=["Pin rack insert"], none=["Fit piston seal"])
q("before_after", "What has to be finished before the DCP6 piston can be greased?",
  all=["Fit piston seal", "Pin rack insert"], none=["Leak test", "Laser mark"])
q("before_after", "Does fitting the piston seal on DCP6 have to wait until the rack insert is pinned?", yes=False)
q("before_after", "Name every operation that must be done, directly or indirectly, before the clamp screws get tightened on PAB9.",
  all=["Load bracket plate", "Press pivot bushing", "Rivet stop block", "Insert arm shaft"],
  none=["Drive retaining pin", "Visual inspection"])
q("before_after", "In SRP2, which operation directly follows pressing the end cap on?",
  all=["Lubricate seals"], none=["Leak test"])
q("before_after", "What must be done right before the hold-open spring is fitted on HAB4?",
  all=["Clamp bracket casting"], none=["Mount detent plate", "Insert friction pad"])
q("before_after", "Which operations on HAB4 come after the detent plate is mounted, all the way to the end?",
  all=["Adjust hold-open angle", "Function check"], none=["Fit hold-open spring"])

# times (seconds as stored; minute forms where natural)
q("times", "How long does step 4 on DCP6 take?", pattern=r"\b90\b|\b1\.5\s*min")
q("times", "What is the total assembly time for the door closer piston DCP6?", pattern=r"\b390\b|\b6\.5\s*min")
q("times", "How much time is allowed for the pressure check on the DCP6 piston?", pattern=r"\b120\b|\b2\s*min")
q("times", "State the time for riveting the stop block on PAB9.", pattern=r"\b55\b")
q("times", "PAB9 op 50 - how many seconds?", pattern=r"\b70\b")
q("times", "Add up all the operation times of the parallel arm bracket. What do you get?", pattern=r"\b300\b|\b5\s*min")
q("times", "Give the time for step 6 of SRP2.", pattern=r"\b90\b|\b1\.5\s*min")
q("times", "How long does one spring return piston take from start to finish?", pattern=r"\b255\b|\b4\.25\s*min")

# counts
q("counts", "How many steps are there in the DCP6 process?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many operations make up the hold-open arm bracket routing?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many different tools does PAB9 call for?", pattern=r"\b6\b|\bsix\b")
q("counts", "Count the distinct part numbers used on SRP2.", pattern=r"\b5\b|\bfive\b")
q("counts", "How many different parts are listed for the door closer piston?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many different part numbers appear on the PAB9 routing sheet?", pattern=r"\b7\b|\bseven\b")

# products_using
q("products_using", "Which products need the arbor press?", pattern=prods("DCP6", "PAB9", "SRP2"), none=["HAB4"])
q("products_using", "Where is the torque wrench used? Name the products.", pattern=prods("PAB9", "HAB4"),
  none=["DCP6", "SRP2"])
q("products_using", "Which products is the piston seal p11462 fitted to?", pattern=prods("DCP6", "SRP2"),
  none=["PAB9", "HAB4"])
q("products_using", "Which assemblies take clamp screws?", pattern=prods("PAB9", "HAB4"), none=["DCP6", "SRP2"])
q("products_using", "State the products that use a pin punch.", pattern=prods("DCP6", "PAB9"), none=["HAB4", "SRP2"])
q("products_using", "On which products is the bracket jig used?", pattern=prods("PAB9", "HAB4"), none=["DCP6", "SRP2"])
q("products_using", "Which product needs the laser marker?", pattern=prods("DCP6"), none=["PAB9", "HAB4", "SRP2"])

# loose_step
q("loose_step", "On DCP6, which step is the one where the little valve gets pushed into the crown?",
  all=["Press check valve"])
q("loose_step", "In PAB9, what tool do you use when the stop block gets fastened on?", all=["rivet gun"])
q("loose_step", "For HAB4, which part goes in at the stage where the arm's holding angle gets set?", ids=["p11476"])
q("loose_step", "How long does it take on SRP2 to get the spring into the tube?", pattern=r"\b50\b")
q("loose_step", "On DCP6, which tool drives the pins that hold the toothed rack?", all=["pin punch"])
q("loose_step", "On the PAB9 bracket, what is the operation called where the shaft gets pushed through the bushing?",
  all=["Insert arm shaft"])

# part_ref
q("part_ref", "What is p11469 used for?", all=["blind rivet", "PAB9"])
q("part_ref", "How many of part p11471 does PAB9 need?", pattern=r"\b4\b|\bfour\b")
q("part_ref", "How many p11464 go into one DCP6?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "Which part is p11476, and on which product is it fitted?", all=["adjusting screw", "HAB4"])
q("part_ref", "In which step of SRP2 does p11479 go on?", pattern=r"Press end cap|step\s*4\b")

# refuse (the documents do not say; no part ID in these questions)
q("refuse", "How long does it take to mount the detent plate on HAB4?", refuse=True)
q("refuse", "What is the total assembly time of the hold-open arm bracket HAB4?", refuse=True)
q("refuse", "What torque are the clamp screws on PAB9 tightened to?", refuse=True)
q("refuse", "What pressure does the SRP2 leak test run at?", refuse=True)
q("refuse", "Who supplies the piston seal for DCP6?", refuse=True)
q("refuse", "What is the first step of the door closer piston DCP9?", refuse=True)
q("refuse", "Which brand of hydraulic grease is specified for SRP2?", refuse=True)
q("refuse", "What happens at step 9 of DCP6?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    counts = {}
    for row in Q:
        counts[row["category"]] = counts.get(row["category"], 0) + 1
    print(len(Q), counts)
